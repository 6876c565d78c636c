//! Defect counts for the report: the numbers of [`Mesh::problems`].

use crate::Mesh;

/// How many of each defect the mesh has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DefectCounts {
    /// Faces with a repeated vertex.
    pub degenerate_faces: usize,
    /// Faces with the same vertex set as an earlier one.
    pub duplicate_faces: usize,
    /// Edges on more than two faces.
    pub non_manifold_edges: usize,
    /// Vertices whose faces form more than one fan.
    pub non_manifold_vertices: usize,
    /// Vertices on no face.
    pub isolated_vertices: usize,
    /// Interior edges whose two faces run the same way along it.
    pub inconsistently_oriented_edges: usize,
}

impl DefectCounts {
    /// The counts of `mesh` (from [`Mesh::problems`](crate::Mesh::problems), linear time).
    pub fn of(mesh: &Mesh) -> Self {
        let p = mesh.problems();
        Self {
            degenerate_faces: p.degenerate_faces.len(),
            duplicate_faces: p.duplicate_faces.len(),
            non_manifold_edges: p.non_manifold_edges.len(),
            non_manifold_vertices: p.non_manifold_vertices.len(),
            isolated_vertices: p.isolated_vertices.len(),
            inconsistently_oriented_edges: p.inconsistently_oriented_edges.len(),
        }
    }

    /// Surfaces and points only: what the closed forms need (isolated
    /// vertices are points).
    pub fn cellular_surface(&self) -> bool {
        self.non_manifold_edges == 0
            && self.non_manifold_vertices == 0
            && self.degenerate_faces == 0
            && self.duplicate_faces == 0
    }

    /// The winding as stored agrees across every edge with two faces.
    pub fn consistently_oriented(&self) -> bool {
        self.inconsistently_oriented_edges == 0
    }
}
