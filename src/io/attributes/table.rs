//! The typed store every reader fills and every writer reads: elements
//! (`vertex`, `face`, and any other a file declares) of named properties,
//! each column kept with its declared scalar type.

use super::column::{Column, Scalar, TypeName};
use super::crosswalk::Semantic;
use crate::FaceList;

/// "No value" in a per-corner index ([`CornerPool::index`]) and in OBJ's
/// per-point indices.
pub const NO_INDEX: u32 = u32::MAX;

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
    /// One value per face corner, by index into a pool (a face property).
    Corner(CornerPool),
}

/// A per-corner attribute: a pool of values and, per face corner, which
/// one it has. This is how OBJ stores `vt` and `vn` (a UV seam or a flat
/// normal is two corners of one vertex with different values, so
/// positions alone keep defining connectivity), and what MeshLab's
/// per-corner face list `texcoord` and per-vertex values are, seen per
/// corner: every format's per-corner data is one of these.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CornerPool {
    /// One column per channel (x y z; u v, optionally w), one value per pool entry.
    pub pool: Vec<Column>,
    /// Per face corner (parallel to `faces.indices()`): the pool entry,
    /// or [`NO_INDEX`] for a corner without one.
    pub index: Vec<u32>,
}

impl CornerPool {
    /// Entries in the pool.
    pub fn len(&self) -> usize {
        self.pool.first().map_or(0, Column::len)
    }

    /// Whether the pool has no entry.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Channel `k` of entry `r`, if both exist.
    pub fn value(&self, r: u32, k: usize) -> Option<f64> {
        let c = self.pool.get(k)?;
        ((r as usize) < c.len()).then(|| c.get_f64(r as usize))
    }

    /// The first `channels` channels of entry `r` (`None` for [`NO_INDEX`]
    /// or past the pool).
    pub fn entry(&self, r: u32, channels: usize) -> Option<Vec<f64>> {
        (0..channels.min(self.pool.len()))
            .map(|k| self.value(r, k))
            .collect()
    }

    /// Per-vertex values seen per corner: entry `v` for a corner of vertex `v`.
    pub fn per_vertex(pool: Vec<Column>, faces: &FaceList) -> Self {
        Self {
            pool,
            index: faces.indices().to_vec(),
        }
    }

    /// MeshLab's per-corner face list (`channels` values per corner, or an
    /// empty list for a face without), if every list has that form.
    pub fn from_corner_list(
        offsets: &[u32],
        values: &Column,
        faces: &FaceList,
        channels: usize,
    ) -> Option<Self> {
        let lists = offsets.windows(2);
        let fits = offsets.len() == faces.len() + 1
            && faces
                .iter()
                .zip(lists)
                .all(|(f, w)| w[1] == w[0] || (w[1] - w[0]) as usize == channels * f.len());
        if !fits {
            return None;
        }
        let mut index = Vec::with_capacity(faces.n_corners());
        let mut next = 0u32;
        for (f, w) in faces.iter().zip(offsets.windows(2)) {
            for _ in 0..f.len() {
                if w[1] == w[0] {
                    index.push(NO_INDEX);
                } else {
                    index.push(next);
                    next += 1;
                }
            }
        }
        let pool = (0..channels)
            .map(|k| values.gather((0..next as usize).map(|i| channels * i + k)))
            .collect();
        Some(Self { pool, index })
    }

    /// The pool entry of every corner, or [`NO_INDEX`] (none for a pool
    /// without an index, as OBJ gives no corner a `vt` when no face has one).
    pub fn at(&self, corner: usize) -> u32 {
        self.index.get(corner).copied().unwrap_or(NO_INDEX)
    }

    /// MeshLab's per-corner face list of the pool's first `channels`
    /// channels, `channels` values per corner, and the number of faces
    /// with a corner without a value (written as 0: every face gets its
    /// list, since trimesh and MeshLab size it from the face's degree and
    /// misread the rest of the file after an empty one).
    pub(crate) fn to_corner_list(
        &self,
        faces: &FaceList,
        channels: usize,
    ) -> (Vec<u32>, Vec<f64>, usize) {
        let mut offsets = Vec::with_capacity(faces.len() + 1);
        offsets.push(0u32);
        let mut values = Vec::with_capacity(channels * faces.n_corners());
        let mut lacking = 0;
        for w in faces.offsets().windows(2) {
            let mut any_lacking = false;
            for c in w[0] as usize..w[1] as usize {
                let r = self.at(c);
                any_lacking |= r as usize >= self.len();
                values.extend((0..channels).map(|k| self.value(r, k).unwrap_or(0.0)));
            }
            lacking += usize::from(any_lacking);
            offsets.push(values.len() as u32);
        }
        (offsets, values, lacking)
    }

    /// The declared type of a pool read as a PLY list of `item` values.
    pub(crate) fn list_kind(&self, item: Scalar) -> PropertyKind {
        PropertyKind::List {
            count: TypeName::new(Scalar::U8),
            item: TypeName::new(item),
        }
    }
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
    /// The per-corner attribute of meaning `s` (stored under its name,
    /// `normal` or `texcoord`).
    pub fn corner(&self, s: Semantic) -> Option<&CornerPool> {
        match self.property(s.name()).map(|p| &p.data) {
            Some(PropertyData::Corner(c)) => Some(c),
            _ => None,
        }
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
    /// The element holding the face corner lists.
    pub fn face(&self) -> Option<&Element> {
        self.elements.iter().find(|e| e.holds_faces())
    }
    /// The per-corner attribute of meaning `s` on the face element.
    pub fn corner(&self, s: Semantic) -> Option<&CornerPool> {
        self.face()?.corner(s)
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
