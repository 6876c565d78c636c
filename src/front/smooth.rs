//! Laplacian smoothing that never harms: each interior vertex moves to the
//! mean of its neighbours only if every triangle of its star stays
//! anticlockwise (exact test) and the star's worst angle does not drop.
//! Topology is never touched.

use glam::DVec2;

use crate::geom;
use crate::mesh::{Mesh, VertexId};

/// Runs `passes` Gauss–Seidel passes in vertex-id order (deterministic);
/// returns how many moves were accepted.
pub fn smooth(mesh: &mut Mesh, passes: u32) -> usize {
    let interior: Vec<VertexId> = mesh
        .vertices()
        .filter(|&v| !mesh.is_boundary_vertex(v))
        .collect();
    let mut star: Vec<(VertexId, VertexId)> = Vec::new();
    let mut moved = 0;
    for _ in 0..passes {
        for &v in &interior {
            collect_star(mesh, v, &mut star);
            if star.is_empty() {
                continue;
            }
            let old = mesh.position(v).truncate();
            let mean = star
                .iter()
                .map(|&(a, _)| mesh.position(a).truncate())
                .sum::<DVec2>()
                / star.len() as f64;
            if mean == old {
                continue;
            }
            if accept(mesh, &star, old, mean) {
                mesh.set_position(v, mean.extend(0.0));
                moved += 1;
            }
        }
    }
    moved
}

/// The opposite sides (b, c) of the triangles (v, b, c) around `v`.
fn collect_star(mesh: &Mesh, v: VertexId, star: &mut Vec<(VertexId, VertexId)>) {
    star.clear();
    for h in mesh.outgoing(v) {
        if mesh.face(h).is_some() {
            let n = mesh.next(h);
            star.push((mesh.dest(h), mesh.dest(n)));
        }
    }
}

fn worst_angle(mesh: &Mesh, star: &[(VertexId, VertexId)], p: DVec2) -> f64 {
    star.iter()
        .map(|&(b, c)| {
            geom::triangle_min_angle(p, mesh.position(b).truncate(), mesh.position(c).truncate())
        })
        .fold(f64::INFINITY, f64::min)
}

fn accept(mesh: &Mesh, star: &[(VertexId, VertexId)], old: DVec2, new: DVec2) -> bool {
    let positive = star.iter().all(|&(b, c)| {
        geom::orient2d(
            new,
            mesh.position(b).truncate(),
            mesh.position(c).truncate(),
        ) > 0.0
    });
    positive && worst_angle(mesh, star, new) >= worst_angle(mesh, star, old)
}
