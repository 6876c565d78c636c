//! Geomview's Object File Format: `[ST][C][N][4][n]OFF`, a count line,
//! one line per vertex and one per face (its degree, its vertex indices
//! and an optional colour); or, after `OFF BINARY`, the same in
//! big-endian binary.
//!
//! OFF has no properties of its own beyond what its header keyword says,
//! so a document read from OFF keeps its colours, normals and texture
//! coordinates in the attribute layer ([`attributes::land`](super::attributes))
//! under their crosswalk names, and the writer reads any document's
//! attributes back through the same table. The header variant needs no
//! extra field: the writer derives it from what the document holds.

mod binary;
mod read;
mod write;

pub(crate) use read::{locate_face, looks_off, read_off_with};
pub(crate) use write::write_off;

/// The header keyword's optional prefixes, `[ST][C][N][4][n]OFF`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Header {
    /// `ST`: texture coordinates after each vertex's colour.
    pub texcoords: bool,
    /// `C`: a colour after each vertex's normal.
    pub colors: bool,
    /// `N`: a normal after each vertex's coordinates.
    pub normals: bool,
    /// `4`: a homogeneous coordinate after x y z (kept as the vertex property `w`).
    pub homogeneous: bool,
    /// `n`: a dimension line before the counts.
    pub dimension: bool,
    /// Each vertex's colour comes before its normal: MeshLab writes its
    /// prefixes as `N`, `C`, `ST` (`NCOFF`, `NCSTOFF`) and the values in
    /// that keyword's colour-then-normal order (its own reader then takes
    /// the colour for the normal: chimesh reads what the writer meant).
    /// Never written: chimesh writes Geomview's order.
    pub color_first: bool,
}

impl Header {
    /// The keyword spelling these prefixes.
    pub fn keyword(self) -> String {
        let mut k = String::new();
        for (on, p) in [
            (self.texcoords, "ST"),
            (self.colors, "C"),
            (self.normals, "N"),
            (self.homogeneous, "4"),
            (self.dimension, "n"),
        ] {
            if on {
                k.push_str(p);
            }
        }
        k + "OFF"
    }
}
