//! Where record `i` of the face element starts (or, for a triangle decoded
//! from `tristrips`, where its strip window starts), found by walking the
//! file again. Only error paths call this: the readers keep no place per
//! record.

use super::header::{parse_header, Header, PropertyDecl};
use super::read::{raw_i64, read_elements};
use super::strips::{self, ELEMENT};
use super::Encoding;
use crate::io::attributes::PropertyKind;
use crate::io::error::Location;
use crate::io::warning::Quirks;
use crate::io::ReadOptions;

/// The line (ascii) or byte (binary) where face `face` starts; `None` when
/// the file has no such face or does not parse that far. Faces past the
/// `face` element's are triangles of the `tristrips` element.
pub(crate) fn locate_face(bytes: &[u8], face: usize) -> Option<Location> {
    let header = parse_header(bytes, "", &mut Quirks::new("", &ReadOptions::default())).ok()?;
    let k = header.elements.iter().position(|e| e.name == "face");
    match k {
        Some(k) if (face as u64) < header.elements[k].count => {
            record_start(bytes, &header, k, face as u64)
        }
        _ => locate_strip_triangle(bytes, &header, face),
    }
}

/// Where the strip window of decoded triangle `face` starts: the line of its
/// record (ascii) or the byte of the window's first index (binary).
fn locate_strip_triangle(bytes: &[u8], header: &Header, face: usize) -> Option<Location> {
    let (elements, faces) = read_elements(bytes)?;
    let target = face.checked_sub(faces)?;
    let k = elements
        .iter()
        .position(|e| e.name == ELEMENT && strips::each_triangle(e, |_, _| {}).is_some())?;
    let mut n = 0;
    let mut found = None;
    strips::each_triangle(&elements[k], |record, t| {
        if n == target {
            found = Some((record, t.position));
        }
        n += 1;
    })?;
    let (record, position) = found?;
    let decl = &header.elements[k];
    let p = decl
        .properties
        .iter()
        .position(|p| p.name == "vertex_indices")?;
    let PropertyKind::List { count, item } = decl.properties[p].kind else {
        return None;
    };
    let within = |start: usize| {
        let big = header.encoding == Encoding::BinaryBe;
        let list = skip_properties(bytes, start, &decl.properties[..p], big)?;
        Some(list + count.scalar.size() + position * item.scalar.size())
    };
    record_start(bytes, header, k, record as u64).and_then(|at| match at {
        Location::Byte(b) => within(b).map(Location::Byte),
        line => Some(line),
    })
}

/// The line (ascii) or byte (binary) where record `i` of element `k` starts.
fn record_start(bytes: &[u8], header: &Header, k: usize, i: u64) -> Option<Location> {
    let (before, decl) = (&header.elements[..k], &header.elements[k]);
    if header.encoding == Encoding::Ascii {
        // One record per line, blank lines skipped; elements without
        // properties have no records to read (as the reader sees them).
        let records: u64 = before
            .iter()
            .filter(|e| !e.properties.is_empty())
            .map(|e| e.count)
            .sum();
        let target = usize::try_from(records + i).ok()?;
        return nth_record_line(&bytes[header.body_start..], header.body_line, target);
    }
    let big = header.encoding == Encoding::BinaryBe;
    let mut pos = header.body_start;
    for e in before {
        pos = skip_records(bytes, pos, &e.properties, e.count, big)?;
    }
    skip_records(bytes, pos, &decl.properties, i, big).map(Location::Byte)
}

/// The line number of the `n`-th (from 0) non-blank line of `body`, whose
/// first line is `first_line`.
fn nth_record_line(body: &[u8], first_line: usize, n: usize) -> Option<Location> {
    let blank = |l: &&[u8]| l.iter().all(|b| matches!(b, b' ' | b'\t' | b'\r'));
    body.split(|&b| b == b'\n')
        .enumerate()
        .filter(|(_, l)| !blank(l))
        .nth(n)
        .map(|(i, _)| Location::Line(first_line + i))
}

/// The offset after `n` binary records of `properties` starting at `pos`.
fn skip_records(
    bytes: &[u8],
    mut pos: usize,
    properties: &[PropertyDecl],
    n: u64,
    big: bool,
) -> Option<usize> {
    for _ in 0..n {
        pos = skip_properties(bytes, pos, properties, big)?;
    }
    Some(pos)
}

/// The offset after the values of `properties` of one record at `pos`.
fn skip_properties(
    bytes: &[u8],
    mut pos: usize,
    properties: &[PropertyDecl],
    big: bool,
) -> Option<usize> {
    for p in properties {
        pos += match p.kind {
            PropertyKind::Scalar(t) => t.scalar.size(),
            PropertyKind::List { count, item } => {
                let size = count.scalar.size();
                let len = raw_i64(count.scalar, bytes.get(pos..pos + size)?, big);
                size + usize::try_from(len).ok()?.checked_mul(item.scalar.size())?
            }
        };
    }
    (pos <= bytes.len()).then_some(pos)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n\
                          element empty 5\nelement face 3\nproperty list uchar int vertex_indices\n\
                          end_header\n";

    #[test]
    fn ascii_faces_are_found_past_blank_lines() {
        let text = format!(
            "ply\nformat ascii 1.0\n{HEADER}0 0 0\n\n  \r\n1 1 1\n3 0 1 2\n\n0\n4 0 1 0 1\n"
        );
        let at = |f| locate_face(text.as_bytes(), f);
        assert_eq!(at(0), Some(Location::Line(15)));
        assert_eq!(at(1), Some(Location::Line(17)));
        assert_eq!(at(2), Some(Location::Line(18)));
        assert_eq!(at(3), None);
    }

    #[test]
    fn binary_faces_are_found_by_walking_list_counts() {
        for big in [false, true] {
            let order = if big { "big" } else { "little" };
            let mut b = format!("ply\nformat binary_{order}_endian 1.0\n{HEADER}").into_bytes();
            let body = b.len() + 24;
            b.resize(body, 0);
            for face in [&[0, 1][..], &[], &[1, 0, 1]] {
                b.push(face.len() as u8);
                for &v in face {
                    b.extend(if big {
                        i32::to_be_bytes(v)
                    } else {
                        i32::to_le_bytes(v)
                    });
                }
            }
            let at = |f| locate_face(&b, f);
            assert_eq!(at(0), Some(Location::Byte(body)));
            assert_eq!(at(1), Some(Location::Byte(body + 9)));
            assert_eq!(at(2), Some(Location::Byte(body + 10)));
            b.truncate(body + 4);
            assert_eq!(locate_face(&b, 2), None, "a truncated body");
        }
    }
}
