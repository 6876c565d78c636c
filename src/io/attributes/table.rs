//! The typed store every reader fills and every writer reads: elements
//! (`vertex`, `face`, and any other a file declares) of named properties,
//! each column kept with its declared scalar type.

use super::column::{Column, TypeName};

/// A property's declared type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PropertyKind {
    /// One value per element, of this type.
    Scalar(TypeName),
    /// A list per element: its length's type and its items' type.
    List {
        /// The length's type.
        count: TypeName,
        /// The items' type.
        item: TypeName,
    },
}

/// Where a property's values live.
#[derive(Clone, Debug, PartialEq)]
pub enum PropertyData {
    /// One value per element.
    Scalar(Column),
    /// A list per element: element `i` owns `values[offsets[i]..offsets[i + 1]]`.
    List {
        /// Where each element's list starts, one more than the elements.
        offsets: Vec<u32>,
        /// Every list's items, concatenated.
        values: Column,
    },
    /// Coordinate `axis` (0 = x, 1 = y, 2 = z) of `Document::positions`.
    Position(usize),
    /// The corner list of `Document::faces`.
    FaceIndices,
}

/// One named property of an element.
#[derive(Clone, Debug, PartialEq)]
pub struct Property {
    /// Its name as declared.
    pub name: String,
    /// Its declared type.
    pub kind: PropertyKind,
    /// Its values.
    pub data: PropertyData,
}

/// One element with its data. For the element holding positions (or
/// faces) the count is `positions.len()` (or `faces.len()`) at write time.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Its name as declared (`vertex`, `face`, `edge`, …).
    pub name: String,
    /// How many elements.
    pub count: usize,
    /// Its properties, in declaration order.
    pub properties: Vec<Property>,
}

impl Element {
    /// The property named `name`.
    pub fn property(&self, name: &str) -> Option<&Property> {
        self.properties.iter().find(|p| p.name == name)
    }
    /// The values of the scalar property `name`, if the element has one.
    pub fn scalar(&self, name: &str) -> Option<&Column> {
        match self.property(name).map(|p| &p.data) {
            Some(PropertyData::Scalar(c)) => Some(c),
            _ => None,
        }
    }
    /// Appends the scalar property `name`, declared as its column's type.
    pub(crate) fn push_scalar(&mut self, name: &str, values: Column) {
        self.properties.push(Property {
            name: name.into(),
            kind: PropertyKind::Scalar(TypeName::new(values.scalar())),
            data: PropertyData::Scalar(values),
        });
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

/// All elements of a document in file order (for PLY, header order).
/// Empty for a document whose file had nothing beyond positions and faces:
/// the PLY writer then uses `double x, y, z` and `list uchar int
/// vertex_indices` (uint counts for polygons of more than 255 corners).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AttributeTable {
    /// The elements in declaration order.
    pub elements: Vec<Element>,
}

impl AttributeTable {
    /// The element holding positions (`vertex` in every format).
    pub fn vertex(&self) -> Option<&Element> {
        self.elements.iter().find(|e| e.holds_positions())
    }
    /// The element named `name`.
    pub fn element(&self, name: &str) -> Option<&Element> {
        self.elements.iter().find(|e| e.name == name)
    }
    /// The element named `name`, to change.
    pub fn element_mut(&mut self, name: &str) -> Option<&mut Element> {
        self.elements.iter_mut().find(|e| e.name == name)
    }
    /// Whether the table has no element.
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }
}
