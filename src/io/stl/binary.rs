//! Binary STL: an 80-byte header, a `u32` count, 50-byte records.

use super::{ascii, Solid, StlData, StlEncoding, MAX_FACETS};
use crate::io::error::{IoError, Location};
use crate::io::warning::{refusal, Quirks, WarningKind};

pub(super) const HEADER: usize = 80;
/// Header and count.
pub(super) const PREAMBLE: usize = HEADER + 4;
pub(super) const RECORD: usize = 50;

/// The facet count of a binary file, when `head` holds it.
fn count(head: &[u8]) -> Option<u32> {
    let bytes = head.get(HEADER..PREAMBLE)?;
    Some(u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]))
}

/// The length in bytes a binary file's count says it has.
pub(super) fn claimed_len(head: &[u8]) -> Option<u64> {
    count(head).map(|n| PREAMBLE as u64 + RECORD as u64 * u64::from(n))
}

/// Whether a file of `len` bytes starting with `head` is exactly as long
/// as its count says.
pub(super) fn size_matches(head: &[u8], len: u64) -> bool {
    claimed_len(head) == Some(len)
}

/// Reads a binary file (see the module docs for size checks).
pub(super) fn read(bytes: &[u8], file: &str, quirks: &mut Quirks) -> Result<StlData, IoError> {
    let Some(n) = count(bytes) else {
        return Err(IoError::Syntax {
            file: file.to_string(),
            at: Location::Byte(bytes.len()),
            expected: format!(
                "an 84-byte binary STL preamble (80-byte header, facet count) or `solid` \
                 (ASCII STL); the file has {} bytes",
                bytes.len()
            ),
            found: "the end of the file".to_string(),
        });
    };
    let body = &bytes[PREAMBLE..];
    check_size(n, body.len(), file, quirks)?;
    let n = n as usize;
    let mut data = StlData {
        header: Some(header(bytes)),
        encoding: StlEncoding::Binary,
        corners: crate::huge::vec_with_capacity(3 * n),
        normals: crate::huge::vec_with_capacity(n),
        attributes: crate::huge::vec_with_capacity(n),
        solids: vec![Solid {
            name: String::new(),
            facets: 0..n as u32,
        }],
        warnings: Vec::new(),
    };
    decode(body, n, &mut data);
    if let Some(at) = first_non_finite(&data.corners) {
        let byte = PREAMBLE + at / 3 * RECORD + 12 + at % 3 * 12;
        note_non_finite(quirks, file, Location::Byte(byte), &data.corners, at)?;
    }
    Ok(data)
}

/// The header bytes (the caller has checked there are 84).
fn header(bytes: &[u8]) -> [u8; HEADER] {
    let mut h = [0; HEADER];
    h.copy_from_slice(&bytes[..HEADER]);
    h
}

/// Refuses a count the body cannot hold (before anything is allocated)
/// or beyond [`MAX_FACETS`]; notes bytes after the last record.
fn check_size(n: u32, body: usize, file: &str, quirks: &mut Quirks) -> Result<(), IoError> {
    let needed = RECORD as u64 * u64::from(n);
    if needed > body as u64 {
        return Err(IoError::TooManyElements {
            file: file.to_string(),
            at: PREAMBLE,
            element: "facet".to_string(),
            count: u64::from(n),
            min_bytes: RECORD,
            available: body,
        });
    }
    if u64::from(n) > MAX_FACETS {
        return Err(IoError::Invalid {
            file: file.to_string(),
            at: Some(Location::Byte(HEADER)),
            message: format!(
                "{n} facets: more than the {MAX_FACETS} whose corners 32-bit vertex ids can number"
            ),
        });
    }
    let extra = body - needed as usize;
    if extra == 0 {
        return Ok(());
    }
    let at = Some(Location::Byte(PREAMBLE + needed as usize));
    let detail = format!(
        "the count says {n} facets ({} bytes), the file has {} bytes",
        PREAMBLE as u64 + needed,
        PREAMBLE + body
    );
    quirks.note_many(
        WarningKind::TrailingBytes,
        at,
        extra,
        Some(detail.as_bytes()),
        || refusal(file, WarningKind::TrailingBytes, at, &detail),
    )
}

/// Decodes the first `n` 50-byte records of `body` (the caller has
/// checked it holds them) into the soup's arrays. The arrays are sized
/// first and filled through zipped iterators over fixed-size records, so
/// the loop has no capacity or bounds checks: pushing record by record
/// cost a third of a whole `convert` (316 instructions a record).
fn decode(body: &[u8], n: usize, data: &mut StlData) {
    data.normals.resize(n, [0.0; 3]);
    data.corners.resize(3 * n, [0.0; 3]);
    data.attributes.resize(n, 0);
    let records = body
        .chunks_exact(RECORD)
        .filter_map(|r| <&[u8; RECORD]>::try_from(r).ok());
    let out = data
        .normals
        .iter_mut()
        .zip(data.corners.chunks_exact_mut(3))
        .zip(data.attributes.iter_mut());
    for (r, ((normal, corners), attribute)) in records.zip(out) {
        let f = |i: usize| f32::from_le_bytes([r[i], r[i + 1], r[i + 2], r[i + 3]]);
        let triple = |i: usize| [f(i), f(i + 4), f(i + 8)];
        *normal = triple(0);
        corners[0] = triple(12);
        corners[1] = triple(24);
        corners[2] = triple(36);
        *attribute = u16::from_le_bytes([r[48], r[49]]);
    }
}

/// The index of the first corner with a NaN or infinite coordinate.
pub(super) fn first_non_finite(corners: &[[f32; 3]]) -> Option<usize> {
    // One branch-free pass; the search for which one runs only on a find.
    let all_finite = corners
        .iter()
        .fold(true, |ok, c| ok & c.iter().all(|x| x.is_finite()));
    if all_finite {
        None
    } else {
        corners
            .iter()
            .position(|c| c.iter().any(|x| !x.is_finite()))
    }
}

/// Notes (or, strict, refuses) the non-finite corners, the first of which,
/// `corners[first]`, sits at `at`.
pub(super) fn note_non_finite(
    quirks: &mut Quirks,
    file: &str,
    at: Location,
    corners: &[[f32; 3]],
    first: usize,
) -> Result<(), IoError> {
    let c = corners[first];
    let detail = format!("{} {} {}", c[0], c[1], c[2]);
    let count = corners[first..]
        .iter()
        .filter(|c| c.iter().any(|x| !x.is_finite()))
        .count();
    let kind = WarningKind::NonFiniteCoordinate;
    quirks.note_many(kind, Some(at), count, Some(detail.as_bytes()), || {
        refusal(file, kind, Some(at), &detail)
    })
}

/// Whether a binary header would be mistaken for ASCII STL by readers
/// that look only at the first word.
pub(super) fn header_looks_ascii(h: &[u8; HEADER]) -> bool {
    ascii::starts_with_solid(h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::warning::ReadOptions;

    fn file(header: &[u8], count: u32, records: usize, extra: usize) -> Vec<u8> {
        let mut b = header.to_vec();
        b.resize(HEADER, b' ');
        b.extend_from_slice(&count.to_le_bytes());
        b.resize(PREAMBLE + records * RECORD + extra, 0);
        b
    }

    fn read(bytes: &[u8], strict: bool) -> Result<StlData, IoError> {
        super::super::read(bytes, "b.stl", &ReadOptions::default().strict(strict))
    }

    #[test]
    fn a_header_starting_with_solid_is_still_binary_by_its_size() {
        let d = read(&file(b"solid part", 2, 2, 0), false).unwrap();
        assert_eq!(d.encoding, StlEncoding::Binary);
        assert_eq!((d.corners.len(), d.normals.len()), (6, 2));
        assert_eq!(&d.header.unwrap()[..10], b"solid part");
    }

    #[test]
    fn a_count_the_file_cannot_hold_names_both_numbers() {
        let e = read(&file(b"x", 1_000_000_000, 3, 0), false).unwrap_err();
        assert_eq!(
            e.to_string(),
            "b.stl: byte 84: the header declares 1000000000 `facet` elements of at least 50 \
             bytes each, but only 150 bytes follow"
        );
    }

    #[test]
    fn bytes_after_the_last_record_warn_or_refuse() {
        let bytes = file(b"x", 1, 1, 7);
        let d = read(&bytes, false).unwrap();
        assert_eq!(d.normals.len(), 1);
        let w = &d.warnings[0];
        assert_eq!(
            (w.kind, w.byte, w.count),
            (WarningKind::TrailingBytes, Some(134), 7)
        );
        assert!(w
            .to_string()
            .contains("the count says 1 facets (134 bytes), the file has 141"));
        assert!(matches!(read(&bytes, true), Err(IoError::Strict(_))));
    }

    #[test]
    fn a_file_shorter_than_the_preamble_is_refused() {
        let e = read(&[1, 2, 3], false).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("b.stl: byte 3: expected an 84-byte"),
            "{e}"
        );
    }

    #[test]
    fn non_finite_corners_warn_at_their_byte() {
        let mut bytes = file(b"x", 2, 2, 0);
        let at = PREAMBLE + RECORD + 24 + 4;
        bytes[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        let d = read(&bytes, false).unwrap();
        assert_eq!(d.warnings[0].kind, WarningKind::NonFiniteCoordinate);
        assert_eq!(d.warnings[0].byte, Some(PREAMBLE + RECORD + 24));
        assert!(d.corners[4][1].is_nan());
        assert!(matches!(read(&bytes, true), Err(IoError::Strict(_))));
    }

    #[test]
    fn records_decode_little_endian() {
        let mut bytes = file(b"x", 1, 1, 0);
        for (i, v) in (1..=12).map(|v| v as f32).enumerate() {
            bytes[PREAMBLE + 4 * i..][..4].copy_from_slice(&v.to_le_bytes());
        }
        bytes[PREAMBLE + 48..PREAMBLE + 50].copy_from_slice(&0x8123u16.to_le_bytes());
        let d = read(&bytes, false).unwrap();
        assert_eq!(d.normals, [[1.0, 2.0, 3.0]]);
        assert_eq!(
            d.corners,
            [[4.0, 5.0, 6.0], [7.0, 8.0, 9.0], [10.0, 11.0, 12.0]]
        );
        assert_eq!(d.attributes, [0x8123]);
    }
}
