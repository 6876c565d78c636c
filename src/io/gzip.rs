//! gzip around any format: a wrapper, not a format. Reading decompresses
//! into memory and hands the bytes to the usual readers; writing compresses
//! the writer's bytes. The inner format comes from the name under the
//! `.gz` (`scan.ply.gz`) or, when the name says nothing, from the
//! decompressed bytes.
//!
//! Decompression streams: the gzip trailer's size field is never trusted
//! (it is the size modulo 2³², and a hostile file can say anything), so
//! memory grows only with bytes actually produced, up to a limit.

use std::io::{Read, Write};
use std::path::Path;

use flate2::bufread::MultiGzDecoder;

use super::source::{Source, HEAD};
use super::{IoError, Location};

/// The two bytes every gzip member starts with.
const MAGIC: [u8; 2] = [0x1f, 0x8b];

/// gzip's default level: `gzip` itself and most tools write it.
const LEVEL: u32 = 6;

/// How a file's bytes are wrapped around its format.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Compression {
    /// Plain bytes.
    #[default]
    None,
    /// gzip (`.gz`).
    Gzip,
}

impl Compression {
    /// [`Compression::Gzip`] for a name ending in `.gz` (any case).
    pub fn from_path(path: &Path) -> Compression {
        let gz = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("gz"));
        if gz {
            Compression::Gzip
        } else {
            Compression::None
        }
    }
}

/// Whether `bytes` start like a gzip member.
pub(crate) fn is_gzip(bytes: &[u8]) -> bool {
    bytes.starts_with(&MAGIC)
}

/// `raw` as the readers need it: decompressed when it starts with the gzip
/// magic (whatever the name says), as it is otherwise. A name ending in
/// `.gz` (`named`) whose bytes are not gzip is refused, as `gzip -d` does.
/// `sniff` judges the first decompressed bytes before the rest is made.
pub(crate) fn decoded(
    raw: Source,
    name: &str,
    named: Compression,
    sniff: impl Fn(&[u8]) -> Result<(), IoError>,
) -> Result<Source, IoError> {
    match named {
        _ if is_gzip(&raw) => Ok(Source::Read(decompress(&raw, name, limit(), sniff)?)),
        Compression::Gzip if !raw.is_empty() => Err(IoError::Syntax {
            file: name.to_string(),
            at: Location::Byte(0),
            expected: "the gzip magic bytes 1f 8b (the name ends in .gz)".to_string(),
            found: format!("{:02x?}", &raw[..raw.len().min(2)]),
        }),
        _ => Ok(raw),
    }
}

/// Half of the memory available now: the readers need about as much again
/// for the document. No limit where nothing can be read (not Linux).
fn limit() -> u64 {
    crate::memory::available().map_or(u64::MAX, |a| a.bytes / 2)
}

/// Decompresses every gzip member in `bytes`, refusing more than `limit`
/// bytes of output. A corrupt or truncated stream is an error at the byte
/// of `bytes` the decoder had reached.
pub(crate) fn decompress(
    bytes: &[u8],
    name: &str,
    limit: u64,
    sniff: impl Fn(&[u8]) -> Result<(), IoError>,
) -> Result<Vec<u8>, IoError> {
    let mut decoder = MultiGzDecoder::new(bytes);
    let corrupt = |decoder: &MultiGzDecoder<&[u8]>, source| IoError::Gzip {
        file: name.to_string(),
        at: bytes.len() - decoder.get_ref().len(),
        source,
    };
    // Deflate rarely does better than 1:8 on meshes; the guess only saves
    // a few reallocations and is capped by the limit.
    let guess = bytes.len().saturating_mul(8).min(limit_usize(limit));
    let mut out = Vec::with_capacity(guess);
    let head = (&mut decoder).take(HEAD as u64).read_to_end(&mut out);
    head.map_err(|e| corrupt(&decoder, e))?;
    sniff(&out)?;
    let rest = (&mut decoder)
        .take(limit.saturating_sub(out.len() as u64).saturating_add(1))
        .read_to_end(&mut out);
    rest.map_err(|e| corrupt(&decoder, e))?;
    if out.len() as u64 > limit {
        return Err(IoError::TooLarge {
            file: name.to_string(),
            limit,
        });
    }
    Ok(out)
}

fn limit_usize(limit: u64) -> usize {
    usize::try_from(limit).unwrap_or(usize::MAX)
}

/// `bytes` as one gzip member at level 6, deterministically: no file name
/// and mtime 0 in the header, so equal input gives equal files.
pub(crate) fn compress(bytes: &[u8], name: &str) -> Result<Vec<u8>, IoError> {
    let mut encoder = flate2::GzBuilder::new().mtime(0).write(
        Vec::with_capacity(bytes.len() / 2),
        flate2::Compression::new(LEVEL),
    );
    encoder
        .write_all(bytes)
        .and_then(|()| encoder.finish())
        .map_err(|source| IoError::Write {
            file: name.to_string(),
            source,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(_: &[u8]) -> Result<(), IoError> {
        Ok(())
    }

    #[test]
    fn round_trip_is_deterministic_and_has_no_mtime_or_name() {
        let data: Vec<u8> = (0..100_000u32)
            .flat_map(|i| (i % 251).to_le_bytes())
            .collect();
        let a = compress(&data, "a").unwrap();
        assert_eq!(a, compress(&data, "b").unwrap());
        assert!(is_gzip(&a));
        assert_eq!(a[3], 0, "no FNAME or other flags");
        assert_eq!(&a[4..8], &[0, 0, 0, 0], "mtime 0");
        assert_eq!(decompress(&a, "a", u64::MAX, ok).unwrap(), data);
    }

    #[test]
    fn concatenated_members_decompress_as_one_stream() {
        let mut two = compress(b"ply\n", "x").unwrap();
        two.extend(compress(b"end\n", "x").unwrap());
        assert_eq!(decompress(&two, "x", u64::MAX, ok).unwrap(), b"ply\nend\n");
    }

    #[test]
    fn truncated_and_corrupt_streams_name_the_file_and_the_byte() {
        let data = vec![7u8; 10_000];
        let full = compress(&data, "t").unwrap();
        let cut = &full[..full.len() - 5];
        let err = decompress(cut, "t.ply.gz", u64::MAX, ok).unwrap_err();
        let text = err.to_string();
        assert!(
            text.starts_with(&format!("t.ply.gz: byte {} of the gzip data:", cut.len())),
            "{text}"
        );
        let mut bad = full.clone();
        bad[12] ^= 0xff;
        let err = decompress(&bad, "t.ply.gz", u64::MAX, ok).unwrap_err();
        assert!(matches!(err, IoError::Gzip { .. }), "{err}");
    }

    #[test]
    fn output_past_the_limit_is_refused_not_allocated() {
        let zeros = compress(&vec![0u8; 1 << 20], "z").unwrap();
        let err = decompress(&zeros, "z.gz", 4096, ok).unwrap_err();
        assert!(
            matches!(err, IoError::TooLarge { limit: 4096, .. }),
            "{err}"
        );
        assert_eq!(
            decompress(&zeros, "z.gz", 1 << 20, ok).unwrap().len(),
            1 << 20
        );
    }

    #[test]
    fn the_sniff_sees_the_first_decompressed_bytes() {
        let zeros = compress(&vec![0u8; 1 << 16], "z").unwrap();
        let seen = std::cell::Cell::new(0);
        let sniff = |head: &[u8]| {
            seen.set(head.len());
            Err(IoError::Empty { file: "z".into() })
        };
        assert!(decompress(&zeros, "z", u64::MAX, sniff).is_err());
        assert_eq!(seen.get(), HEAD);
    }

    #[test]
    fn a_gz_name_over_plain_bytes_is_refused() {
        let raw = Source::Read(b"ply\n".to_vec());
        let Err(err) = decoded(raw, "x.ply.gz", Compression::Gzip, ok) else {
            panic!("plain bytes under a .gz name were accepted");
        };
        assert!(err.to_string().contains("gzip magic"), "{err}");
        let raw = Source::Read(b"ply\n".to_vec());
        assert!(decoded(raw, "x.ply", Compression::None, ok).is_ok());
    }
}
