//! PLY: its reader and writer, over the neutral
//! [`AttributeTable`](super::attributes::AttributeTable). Every element and
//! property survives a round trip with its declared type; only `vertex`
//! x/y/z and `face` vertex indices are lifted into
//! [`Document::positions`](super::Document) and
//! [`Document::faces`](super::Document), and the table remembers where they
//! sat and how they were typed. PLY's own extras (`obj_info`, strips) are
//! [`PlyExtras`].

mod header;
mod locate;
mod read;
mod strips;
mod write;

pub(crate) use locate::locate_face;
#[cfg(test)]
pub(crate) use read::read_ply;
pub(crate) use read::read_ply_with;
pub use strips::Strips;
pub(crate) use write::{complete_table, default_face_element, write_ply};

/// What only PLY holds: its `obj_info` header lines and the bookkeeping
/// of a decoded `tristrips` element. Elements and properties themselves
/// live in the neutral [`AttributeTable`](crate::io::attributes::AttributeTable).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlyExtras {
    /// `obj_info` header lines, without the keyword.
    pub obj_info: Vec<String>,
    /// The `tristrips` element, decoded into triangles of the face list.
    pub strips: Option<Strips>,
}

impl PlyExtras {
    /// Whether nothing is held.
    pub fn is_empty(&self) -> bool {
        self.obj_info.is_empty() && self.strips.is_none()
    }
}

/// The three PLY encodings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// `format ascii 1.0`.
    Ascii,
    /// `format binary_little_endian 1.0`.
    BinaryLe,
    /// `format binary_big_endian 1.0`.
    BinaryBe,
}

impl Encoding {
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            Encoding::Ascii => "ascii",
            Encoding::BinaryLe => "binary_little_endian",
            Encoding::BinaryBe => "binary_big_endian",
        }
    }
}
