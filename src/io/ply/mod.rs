//! PLY: the element/property table kept from a file, and its reader and
//! writer. Every element and property survives a round trip with its
//! declared type; only `vertex` x/y/z and `face` vertex indices are lifted
//! into [`Document::positions`](super::Document) and
//! [`Document::faces`](super::Document), and the table remembers where they
//! sat and how they were typed.

mod column;
mod header;
mod locate;
mod read;
mod strips;
mod write;

pub use column::{Column, Scalar, TypeName};
pub(crate) use locate::locate_face;
#[cfg(test)]
pub(crate) use read::read_ply;
pub(crate) use read::read_ply_with;
pub use strips::Strips;
pub(crate) use write::{complete_table, write_ply};

/// A property's declared type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PropertyKind {
    Scalar(TypeName),
    List { count: TypeName, item: TypeName },
}

/// Where a property's values live.
#[derive(Clone, Debug, PartialEq)]
pub enum PropertyData {
    /// One value per element.
    Scalar(Column),
    /// A list per element: element `i` owns `values[offsets[i]..offsets[i + 1]]`.
    List { offsets: Vec<u32>, values: Column },
    /// Coordinate `axis` (0 = x, 1 = y, 2 = z) of `Document::positions`.
    Position(usize),
    /// The corner list of `Document::faces`.
    FaceIndices,
}

#[derive(Clone, Debug, PartialEq)]
pub struct PlyProperty {
    pub name: String,
    pub kind: PropertyKind,
    pub data: PropertyData,
}

/// One `element` of the header with its data. For the element holding
/// positions (or faces) the count is `positions.len()` (or `faces.len()`)
/// at write time.
#[derive(Clone, Debug, PartialEq)]
pub struct PlyElement {
    pub name: String,
    pub count: usize,
    pub properties: Vec<PlyProperty>,
}

impl PlyElement {
    pub fn property(&self, name: &str) -> Option<&PlyProperty> {
        self.properties.iter().find(|p| p.name == name)
    }
    pub(crate) fn holds_positions(&self) -> bool {
        self.properties
            .iter()
            .any(|p| matches!(p.data, PropertyData::Position(_)))
    }
    pub(crate) fn holds_faces(&self) -> bool {
        self.properties
            .iter()
            .any(|p| matches!(p.data, PropertyData::FaceIndices))
    }
}

/// All elements of a PLY file in header order, and its `obj_info` lines.
/// Empty for a document that did not come from PLY: the writer then uses
/// `double x, y, z` and `list uchar int vertex_indices` (uint counts for
/// polygons of more than 255 corners).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlyTable {
    pub elements: Vec<PlyElement>,
    pub obj_info: Vec<String>,
    /// The `tristrips` element, decoded into triangles of the face list.
    pub strips: Option<Strips>,
}

impl PlyTable {
    pub fn element(&self, name: &str) -> Option<&PlyElement> {
        self.elements.iter().find(|e| e.name == name)
    }
    pub fn element_mut(&mut self, name: &str) -> Option<&mut PlyElement> {
        self.elements.iter_mut().find(|e| e.name == name)
    }
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty() && self.obj_info.is_empty() && self.strips.is_none()
    }
}

/// The three PLY encodings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    Ascii,
    BinaryLe,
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
