//! Connected components of the complex, and a spanning forest of its
//! 1-skeleton for the exact homology path.
//!
//! An isolated vertex is its own component. Components are numbered by their
//! smallest vertex id, so the numbering is deterministic.

use petgraph::unionfind::UnionFind;

use crate::{Mesh, VertexId};

/// The connected components of a mesh's faces and edges, as a component per vertex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Components {
    of_vertex: Vec<u32>,
    count: usize,
}

impl Components {
    /// The components of `mesh` (linear time).
    pub fn of(mesh: &Mesh) -> Self {
        let mut uf = UnionFind::<u32>::new(mesh.n_vertices());
        // Half-edges in storage order: a face's sides are consecutive, so
        // this walks memory sequentially (edge by edge would jump around).
        for h in mesh.halfedges() {
            uf.union(mesh.origin(h).raw(), mesh.dest(h).raw());
        }
        let mut label_of_root = vec![u32::MAX; mesh.n_vertices()];
        let mut count = 0u32;
        let of_vertex = (0..mesh.n_vertices() as u32)
            .map(|v| {
                let root = uf.find_mut(v) as usize;
                if label_of_root[root] == u32::MAX {
                    label_of_root[root] = count;
                    count += 1;
                }
                label_of_root[root]
            })
            .collect();
        Self {
            of_vertex,
            count: count as usize,
        }
    }

    /// Components from a label per vertex, labels `0..count` numbered by
    /// smallest vertex.
    pub(super) fn from_labels(of_vertex: Vec<u32>, count: usize) -> Self {
        Self { of_vertex, count }
    }

    /// How many components.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The component of `v`, in 0..count.
    pub fn of_vertex(&self, v: VertexId) -> usize {
        self.of_index(v.index())
    }

    /// The component of the vertex with index `v`.
    pub(super) fn of_index(&self, v: usize) -> usize {
        self.of_vertex[v] as usize
    }
}

/// Per edge: whether it is in the spanning forest that merging the edges in
/// id order builds (an edge is kept when it joins two trees).
pub fn spanning_forest(mesh: &Mesh) -> Vec<bool> {
    let mut uf = UnionFind::<u32>::new(mesh.n_vertices());
    mesh.edges()
        .map(|e| {
            let (a, b) = mesh.edge_vertices(e);
            uf.union(a.raw(), b.raw())
        })
        .collect()
}
