//! Defect counts for the report: the numbers of [`Mesh::problems`].

use crate::Mesh;

/// How many of each defect the mesh has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DefectCounts {
    pub degenerate_faces: usize,
    pub duplicate_faces: usize,
    pub non_manifold_edges: usize,
    pub non_manifold_vertices: usize,
    pub isolated_vertices: usize,
    pub inconsistently_oriented_edges: usize,
}

impl DefectCounts {
    pub fn of(mesh: &Mesh) -> Self {
        let p = mesh.problems();
        Self {
            degenerate_faces: p.degenerate_faces.len(),
            duplicate_faces: p.duplicate_faces.len(),
            non_manifold_edges: p.non_manifold_edges.len(),
            non_manifold_vertices: p.non_manifold_vertices.len(),
            isolated_vertices: p.unreferenced_vertices.len(),
            inconsistently_oriented_edges: p.inconsistently_oriented_edges.len(),
        }
    }
}
