//! STL: triangle soups from CAD tools and 3D printers.
//!
//! # The format
//!
//! *Binary*: an 80-byte header (free bytes), a little-endian `u32` facet
//! count `n`, then `n` records of 50 bytes: the facet normal and the three
//! corners as little-endian `f32` triples, and a 2-byte "attribute byte
//! count" that tools use for colour. A valid file is exactly `84 + 50·n`
//! bytes long.
//!
//! *ASCII*: one or more blocks
//!
//! ```text
//! solid NAME
//!   facet normal nx ny nz
//!     outer loop
//!       vertex x y z
//!       vertex x y z
//!       vertex x y z
//!     endloop
//!   endfacet
//! endsolid NAME
//! ```
//!
//! # Decisions
//!
//! - **Which encoding.** A binary header may itself begin with `solid`
//!   (SolidWorks and others write the part name there), so the word decides
//!   nothing alone. As trimesh and assimp do, the size equation decides
//!   first: a file of exactly `84 + 50·n` bytes is binary. Otherwise a file
//!   whose first word is `solid` (any case, after blanks) and whose first
//!   512 bytes hold no NUL byte is ASCII; anything else is binary, and its
//!   count is checked against its size.
//! - **Size against count.** A binary file too short for its count is
//!   refused before anything is allocated, naming both numbers; one with
//!   bytes after its last record is read with a
//!   [`WarningKind::TrailingBytes`](super::WarningKind::TrailingBytes)
//!   warning (refused under strict reading).
//! - **ASCII syntax.** Keywords in any case; any run of spaces, tabs, CR and
//!   LF between tokens; a solid's name is the rest of its line, spaces
//!   included (trimmed); `endsolid` may repeat the name, another one or
//!   none. A facet of other than three vertices and a missing `endloop` are
//!   errors with the line.
//! - **Non-finite coordinates** (NaN, ±inf) are kept as stored and warned
//!   about once ([`WarningKind::NonFiniteCoordinate`](super::WarningKind::NonFiniteCoordinate));
//!   strict reading refuses them.
//! - **Solids.** [`StlData::solids`] partitions the facets in file order. A
//!   binary file is one solid with an empty name (its header is kept raw in
//!   [`StlData::header`]).
//! - **Welding** ([`weld`]): corners with bitwise-equal coordinates become
//!   one vertex, except that `-0.0` and `0.0` are the same coordinate (they
//!   are the same point; exporters write either for a point on a plane).
//!   The vertex keeps the bits of its first corner; vertices are numbered in
//!   order of first occurrence, so the result depends only on the file.
//!   NaN coordinates weld only with the same NaN bits. [`soup`] is the
//!   unwelded form (`--no-weld`).
//! - **Colours** ([`facet_colors`]): see there for the two conventions.
//!   The raw attribute bytes are always kept in [`StlData::attributes`].
//!
//! # Example
//!
//! ```
//! use chimesh::io::stl::{self, StlMesh};
//! use chimesh::io::ReadOptions;
//!
//! let positions = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
//! // Numbered as they first occur, so welding gives them back as they were.
//! let triangles = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
//! let bytes = stl::write_binary(&StlMesh::new(&positions, &triangles)).unwrap();
//! assert_eq!(bytes.len(), 84 + 50 * 4);
//!
//! let data = stl::read(&bytes, "tetra.stl", &ReadOptions::default()).unwrap();
//! assert_eq!(data.corners.len(), 12);
//! let welded = stl::weld(&data.corners).unwrap();
//! assert_eq!(welded.positions, positions);
//! assert_eq!(welded.triangles, triangles);
//! ```

mod ascii;
mod binary;
mod color;
mod document;
mod export;
mod weld;
mod write;

use std::ops::Range;

use super::error::{self, IoError};
use super::warning::{Quirks, ReadOptions, Warning};

pub use color::{facet_colors, ColorConvention, FacetColors};
pub(crate) use document::read_stl_with;
pub use document::ATTRIBUTE;
pub(crate) use export::write_stl;
pub use weld::{soup, weld, WeldError, Welded};
pub use write::{facet_normal, write_ascii, write_binary, StlMesh, StlWriteError, BINARY_HEADER};

/// How an STL file is encoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StlEncoding {
    /// `solid … endsolid` text.
    Ascii,
    /// An 80-byte header, a count and 50 bytes per facet.
    Binary,
}

/// One `solid … endsolid` block: its name and the facets it holds.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Solid {
    /// The rest of the `solid` line, trimmed (lossy UTF-8); empty for none.
    pub name: String,
    /// Indices into [`StlData::normals`] (facet `f`'s corners are
    /// `corners[3f..3f + 3]`).
    pub facets: Range<u32>,
}

/// What an STL file holds, as stored: a triangle soup.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct StlData {
    /// The 80 header bytes of a binary file; `None` for ASCII.
    pub header: Option<[u8; 80]>,
    /// How the file was encoded.
    pub encoding: StlEncoding,
    /// Three per facet, in file order.
    pub corners: Vec<[f32; 3]>,
    /// One per facet, as stored (not recomputed, not normalised).
    pub normals: Vec<[f32; 3]>,
    /// The binary attribute field, one per facet; empty for ASCII.
    pub attributes: Vec<u16>,
    /// Consecutive blocks covering all facets in order.
    pub solids: Vec<Solid>,
    /// Quirks read past (see the module docs), one per kind.
    pub warnings: Vec<Warning>,
}

impl StlData {
    /// How many facets (triangles) the file holds.
    pub fn facet_count(&self) -> usize {
        self.normals.len()
    }
}

/// Most facets a file may hold: every corner must get a 32-bit vertex id,
/// as the mesh's ids are 32-bit.
pub const MAX_FACETS: u64 = u32::MAX as u64 / 3;

/// How many leading bytes decide between text and binary data.
const TEXT_PROBE: usize = 512;

/// Reads STL `bytes` (binary or ASCII, decided as the module docs say);
/// `file` names the input in errors and warnings.
///
/// # Errors
/// [`IoError::Empty`] for no bytes; [`IoError::TooManyElements`] for a
/// binary count the file cannot hold; [`IoError::Syntax`] with the line for
/// bad ASCII; [`IoError::Strict`] for a quirk when `options` are strict.
pub fn read(bytes: &[u8], file: &str, options: &ReadOptions) -> Result<StlData, IoError> {
    if bytes.is_empty() {
        return Err(IoError::Empty {
            file: file.to_string(),
        });
    }
    let mut quirks = Quirks::new(file, options);
    let mut data = if is_ascii(bytes) {
        ascii::read(bytes, file, &mut quirks)?
    } else {
        binary::read(bytes, file, &mut quirks)?
    };
    data.warnings = quirks.finish();
    Ok(data)
}

/// Whether `bytes` (the whole file) are ASCII STL by the rule in the module docs.
fn is_ascii(bytes: &[u8]) -> bool {
    !binary::size_matches(bytes, bytes.len() as u64) && starts_like_ascii(bytes)
}

/// The first word is `solid` and the first bytes are text.
fn starts_like_ascii(head: &[u8]) -> bool {
    let probe = &head[..head.len().min(TEXT_PROBE)];
    ascii::starts_with_solid(probe) && memchr::memchr(0, probe).is_none()
}

/// Whether a file of `len` bytes beginning with `head` (at least its first
/// 84 bytes, when it has them) looks like STL: the binary size equation
/// holds, or it starts like ASCII STL. For sniffing a stream before it is
/// read to the end.
pub fn looks_like_stl(head: &[u8], len: u64) -> bool {
    binary::size_matches(head, len) || starts_like_ascii(head)
}

/// Where facet `facet` of the STL file `bytes` starts: the byte of its
/// record, or the line of its `facet` keyword; `None` when there is no
/// such facet. For errors found after reading (the error path only).
pub(crate) fn locate_facet(bytes: &[u8], facet: usize) -> Option<error::Location> {
    if !is_ascii(bytes) {
        let at = binary::PREAMBLE + binary::RECORD * facet;
        let n = binary::claimed_len(bytes)?;
        return ((at + binary::RECORD) as u64 <= n).then_some(error::Location::Byte(at));
    }
    let mut seen = 0;
    for (line, text) in bytes.split(|&b| b == b'\n').enumerate() {
        let words = text.split(|b| b.is_ascii_whitespace());
        for _ in words.filter(|w| w.eq_ignore_ascii_case(b"facet")) {
            if seen == facet {
                return Some(error::Location::Line(line + 1));
            }
            seen += 1;
        }
    }
    None
}

/// Whether a stream whose first bytes are `head` may be STL when the
/// reader is told it is (`--from stl`): ASCII by its first word; binary when
/// the stream `ended` within `head` (the reader then judges its size) or
/// its count does not end it before the bytes already seen. Binary STL may
/// be any bytes, so the count is what keeps `/dev/zero` (count 0, so 84
/// bytes) from being read until memory runs out.
pub fn stream_may_be_stl(head: &[u8], ended: bool) -> bool {
    let claims = binary::claimed_len(head);
    starts_like_ascii(head) || ended || claims.is_some_and(|n| n >= head.len() as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sniffs_both_encodings_and_rejects_others() {
        assert!(looks_like_stl(b"  SOLID part\n facet", 20));
        assert!(looks_like_stl(b"solid", 5));
        assert!(!looks_like_stl(b"solidify", 8));
        assert!(!looks_like_stl(b"ply\nformat", 10));
        let mut binary = vec![b'x'; 84];
        binary[80..84].copy_from_slice(&2u32.to_le_bytes());
        assert!(looks_like_stl(&binary, 184));
        assert!(!looks_like_stl(&binary, 185));
        // A stream: binary when its count reaches past the bytes seen.
        assert!(stream_may_be_stl(&binary, false));
        assert!(!stream_may_be_stl(&[0; 1024], false));
        assert!(stream_may_be_stl(&[0; 100], true));
    }

    #[test]
    fn an_empty_file_is_refused() {
        let e = read(b"", "e.stl", &ReadOptions::default()).unwrap_err();
        assert_eq!(e.to_string(), "e.stl: the file is empty");
    }
}
