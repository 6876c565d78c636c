//! Tree–cotree (Eppstein): a basis of H₁(·; Z/2) of a surface in
//! O(n α(n)).
//!
//! T is a spanning forest of the vertices; C a spanning forest of the faces
//! across the edges not in T, with one extra node per bordered component
//! that every boundary edge reaches (so the dual spans a surface with
//! boundary too). Each edge in neither closes one generator with T:
//! E − (V − 1) − (F − 1) = 2 − χ of them on a closed component, one fewer
//! with the outside node, b₁ in both cases. The dual walk never asks which
//! way a face runs, so non-orientable surfaces need nothing special: a
//! flipped twin is an edge like any other.

use petgraph::unionfind::UnionFind;

use crate::{EdgeId, Mesh};

use super::super::components::Components;
use super::forest::RootedForest;

/// The primal forest and the edges left over by the cotree, ascending.
pub(crate) fn tree_cotree(mesh: &Mesh, components: &Components) -> (RootedForest, Vec<EdgeId>) {
    let forest = RootedForest::bfs(mesh, |_| true);
    let in_tree = forest.in_forest(mesh.n_edges());
    let n_faces = mesh.n_faces();
    // Dual nodes: the faces, then one outside node per component.
    let mut dual = UnionFind::<u32>::new(n_faces + components.count());
    let mut leftover = Vec::new();
    for e in mesh.edges().filter(|e| !in_tree[e.index()]) {
        let h = mesh.edge_halfedge(e);
        let node = |h| match mesh.face(h) {
            Some(f) => f.index() as u32,
            None => (n_faces + components.of_vertex(mesh.origin(h))) as u32,
        };
        let (a, b) = (node(h), node(mesh.twin(h)));
        if !dual.union(a, b) {
            leftover.push(e);
        }
    }
    (forest, leftover)
}
