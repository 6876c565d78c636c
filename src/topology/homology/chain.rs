//! The cellular chain complex of a mesh as stored.
//!
//! Vertices are the 0-cells (isolated ones included), the mesh's edges the
//! 1-cells, each directed from its smaller vertex id to its larger, and the
//! faces the 2-cells, attached along their cycle of sides: a side counts +1
//! on its edge when it runs from the smaller vertex to the larger and −1
//! otherwise, so ∂(face) sums its sides with signs. A side whose two ends
//! are the same vertex (a degenerate face's loop) has no direction to
//! compare; it counts +1. That is one fixed convention, documented because
//! it matters only for complexes that have loops, which the mesh cannot
//! store with more than one loop per vertex anyway.
//!
//! The homology of X equals that of X/T for a spanning forest T of the
//! 1-skeleton (T is contractible), so [`reduced_boundary`] drops the rows of
//! the forest's edges: the quotient has one vertex per component, ∂₁ = 0,
//! and everything left is in ∂₂ restricted to the other edges.

use crate::{FaceId, HalfEdgeId, Mesh};

use super::sparse::SparseMatrix;

/// +1 when side `h` runs along its edge's canonical direction (or is a loop).
pub(crate) fn side_sign(mesh: &Mesh, h: HalfEdgeId) -> i64 {
    if mesh.origin(h) <= mesh.dest(h) {
        1
    } else {
        -1
    }
}

/// ∂₂ with one row per edge for which `keep_row[e]` is set (renumbered in
/// edge order) and one column per face.
pub(crate) fn boundary_2(mesh: &Mesh, keep_row: impl Fn(usize) -> bool) -> SparseMatrix<i64> {
    let mut n_rows = 0u32;
    let row_of: Vec<u32> = (0..mesh.n_edges())
        .map(|e| {
            if !keep_row(e) {
                return u32::MAX;
            }
            n_rows += 1;
            n_rows - 1
        })
        .collect();
    let mut rows: Vec<Vec<(u32, i64)>> = vec![Vec::new(); n_rows as usize];
    for f in mesh.faces() {
        for h in mesh.face_halfedges(f) {
            let r = row_of[mesh.edge(h).index()];
            if r != u32::MAX {
                add_entry(&mut rows[r as usize], f, side_sign(mesh, h));
            }
        }
    }
    for row in &mut rows {
        row.retain(|&(_, v)| v != 0);
    }
    SparseMatrix {
        n_cols: mesh.n_faces(),
        rows,
    }
}

/// Faces arrive in increasing order, so a repeat of the same face is the
/// row's last entry.
fn add_entry(row: &mut Vec<(u32, i64)>, f: FaceId, sign: i64) {
    let col = f.index() as u32;
    match row.last_mut() {
        Some((c, v)) if *c == col => *v += sign,
        _ => row.push((col, sign)),
    }
}

/// ∂₂ of X/T: the rows of the spanning-forest edges removed.
pub(crate) fn reduced_boundary(mesh: &Mesh, in_forest: &[bool]) -> SparseMatrix<i64> {
    boundary_2(mesh, |e| !in_forest[e])
}

/// ∂₁ in full, one row per vertex, one column per edge (for tests that check
/// the forest reduction against the unreduced complex).
#[cfg(test)]
pub(crate) fn boundary_1(mesh: &Mesh) -> SparseMatrix<i64> {
    let mut rows: Vec<Vec<(u32, i64)>> = vec![Vec::new(); mesh.n_vertices()];
    for e in mesh.edges() {
        let (a, b) = mesh.edge_vertices(e);
        if a != b {
            rows[a.index()].push((e.index() as u32, -1));
            rows[b.index()].push((e.index() as u32, 1));
        }
    }
    SparseMatrix {
        n_cols: mesh.n_edges(),
        rows,
    }
}
