//! Cell and boundary-loop counts per connected component.

use crate::mesh::BoundaryLoop;
use crate::Mesh;

use super::components::Components;

/// The counts of one component.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ComponentCensus {
    pub vertices: u64,
    pub edges: u64,
    pub faces: u64,
    pub boundary_loops: u64,
}

impl ComponentCensus {
    pub fn euler_characteristic(&self) -> i64 {
        self.vertices as i64 - self.edges as i64 + self.faces as i64
    }

    pub fn is_point(&self) -> bool {
        self.vertices == 1 && self.edges == 0 && self.faces == 0
    }
}

/// Each edge, face and loop belongs to the component of its first vertex.
pub fn census(
    mesh: &Mesh,
    components: &Components,
    loops: &[BoundaryLoop],
) -> Vec<ComponentCensus> {
    let mut out = vec![ComponentCensus::default(); components.count()];
    for v in mesh.vertices() {
        out[components.of_vertex(v)].vertices += 1;
    }
    for e in mesh.edges() {
        // Both ends are in one component; the origin is one lookup away.
        out[components.of_vertex(mesh.origin(mesh.edge_halfedge(e)))].edges += 1;
    }
    for f in mesh.faces() {
        out[components.of_vertex(mesh.origin(mesh.face_halfedge(f)))].faces += 1;
    }
    for l in loops {
        if let Some(&h) = l.halfedges.first() {
            out[components.of_vertex(mesh.origin(h))].boundary_loops += 1;
        }
    }
    out
}
