//! Per-element data on the mesh (geometry-central's `VertexData<T>` idea):
//! one dense array per kind of element, indexed by its typed id, so a value
//! can only be read with the kind of handle it belongs to. An array is
//! shorter than its element count until something is stored near its end;
//! every read past the end yields the array's default, so elements added by
//! the incremental build, splits or the bulk builder need no bookkeeping.

use std::marker::PhantomData;

use super::{EdgeId, FaceId, VertexId};

/// Values of type `T`, one per element of the kind `I` names.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementData<I, T> {
    values: Vec<T>,
    default: T,
    kind: PhantomData<I>,
}

/// One value per vertex.
pub type VertexData<T> = ElementData<VertexId, T>;
/// One value per (undirected) edge.
pub type EdgeData<T> = ElementData<EdgeId, T>;
/// One value per face.
pub type FaceData<T> = ElementData<FaceId, T>;

/// An element id as an array index.
pub trait ElementIndex: Copy {
    /// The element's index into per-element arrays.
    fn element_index(self) -> usize;
}

impl ElementIndex for VertexId {
    fn element_index(self) -> usize {
        self.index()
    }
}
impl ElementIndex for EdgeId {
    fn element_index(self) -> usize {
        self.index()
    }
}
impl ElementIndex for FaceId {
    fn element_index(self) -> usize {
        self.index()
    }
}

impl<I: ElementIndex, T: Clone + PartialEq> ElementData<I, T> {
    /// An array whose every element reads `default` until set.
    pub fn new(default: T) -> Self {
        ElementData {
            values: Vec::new(),
            default,
            kind: PhantomData,
        }
    }

    /// The value of element `id` (the default when never set).
    pub fn get(&self, id: I) -> &T {
        self.values.get(id.element_index()).unwrap_or(&self.default)
    }

    /// Sets the value of element `id`, growing the array with defaults.
    pub fn set(&mut self, id: I, value: T) {
        let i = id.element_index();
        if i >= self.values.len() {
            if value == self.default {
                return;
            }
            self.values.resize(i + 1, self.default.clone());
        }
        self.values[i] = value;
    }

    /// Whether no element holds anything but the default.
    pub fn is_default(&self) -> bool {
        self.values.iter().all(|v| *v == self.default)
    }
}

impl<I: ElementIndex, T: Clone + PartialEq + Default> Default for ElementData<I, T> {
    fn default() -> Self {
        ElementData::new(T::default())
    }
}

/// The data the mesh carries for planar meshing: which edges are
/// constraints (flips refuse them), which vertices must not move, boundary
/// markers as Triangle files carry them, and a region id per face (faces
/// made by splitting a face inherit its region). All default to "nothing".
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    /// Edges that must stay: input segments and their subdivisions.
    pub constraint: EdgeData<bool>,
    /// Triangle's segment boundary marker per edge (0: none).
    pub edge_marker: EdgeData<i64>,
    /// Vertices that smoothing must not move (on a constraint or an input point).
    pub fixed: VertexData<bool>,
    /// Triangle's vertex boundary marker per vertex (0: none).
    pub vertex_marker: VertexData<i64>,
    /// Region index per face (0 when the domain has no regions).
    pub region: FaceData<u32>,
}

impl MeshData {
    /// Whether the mesh carries no data at all: no constraint, fixed
    /// vertex, marker or region (a mesh read from a file, a glued surface).
    pub fn is_empty(&self) -> bool {
        self.constraint.is_default()
            && self.edge_marker.is_default()
            && self.fixed.is_default()
            && self.vertex_marker.is_default()
            && self.region.is_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_default_past_the_end_and_grows_on_set() {
        let mut d: EdgeData<i64> = EdgeData::new(-1);
        assert_eq!(*d.get(EdgeId::new(5)), -1);
        d.set(EdgeId::new(3), -1);
        assert!(d.is_default());
        d.set(EdgeId::new(3), 7);
        assert_eq!(*d.get(EdgeId::new(3)), 7);
        assert_eq!(*d.get(EdgeId::new(2)), -1);
        assert_eq!(*d.get(EdgeId::new(4)), -1);
        assert!(!d.is_default());
    }
}
