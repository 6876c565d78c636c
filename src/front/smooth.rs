//! Laplacian smoothing that never harms: each interior vertex moves to the
//! mean of its neighbours only if every triangle of its star stays
//! anticlockwise (exact test) and the star's worst angle does not drop.
//! After the passes, the few vertices next to a triangle still below
//! [`POLISH_DEGREES`] get an angle-based polish (a pattern search that
//! moves a vertex only where its star's worst angle rises): Laplacian
//! averaging cannot lift a seam where a vertex has too few or too many
//! neighbours. Topology is never touched, and vertices the mesh marks
//! fixed (on a constraint, or input points) never move.

use glam::DVec2;

use super::quality::triangle_corners;
use crate::geom;
use crate::mesh::{Mesh, VertexId};

/// Runs `passes` Gauss–Seidel passes in vertex-id order (deterministic);
/// returns how many moves were accepted.
pub fn smooth(mesh: &mut Mesh, passes: u32) -> usize {
    let interior: Vec<VertexId> = mesh
        .vertices()
        .filter(|&v| !mesh.is_boundary_vertex(v) && !*mesh.data().fixed.get(v))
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
    if passes > 0 {
        moved += polish(mesh, &mut star);
    }
    moved
}

/// Triangles below this (degrees) after the Laplacian passes get their
/// interior vertices polished.
pub const POLISH_DEGREES: f64 = 45.0;

/// Pattern search on the interior vertices of triangles thinner than
/// [`POLISH_DEGREES`]: eight directions at shrinking steps, each move kept
/// only if the star stays anticlockwise and its worst angle strictly rises.
/// Returns the moves made.
fn polish(mesh: &mut Mesh, star: &mut Vec<(VertexId, VertexId)>) -> usize {
    let cos_polish = POLISH_DEGREES.to_radians().cos();
    let mut targets: Vec<VertexId> = Vec::new();
    for f in mesh.faces() {
        let [a, b, c] = triangle_corners(mesh, f);
        if !geom::min_angle_at_least(a, b, c, cos_polish) {
            targets.extend(
                mesh.face_vertices(f)
                    .filter(|&v| !mesh.is_boundary_vertex(v) && !*mesh.data().fixed.get(v)),
            );
        }
    }
    targets.sort();
    targets.dedup();
    let directions: Vec<DVec2> = (0..8)
        .map(|k| {
            let t = k as f64 * std::f64::consts::FRAC_PI_4;
            DVec2::new(t.cos(), t.sin())
        })
        .collect();
    let mut moved = 0;
    for &v in &targets {
        collect_star(mesh, v, star);
        if star.is_empty() {
            continue;
        }
        let mut here = mesh.position(v).truncate();
        let scale = star
            .iter()
            .map(|&(a, _)| mesh.position(a).truncate().distance(here))
            .fold(f64::INFINITY, f64::min);
        let mut worst = worst_angle(mesh, star, here);
        for step in [0.2, 0.1, 0.05, 0.025, 0.0125].map(|f| f * scale) {
            // Keep stepping while some direction helps (bounded).
            for _ in 0..8 {
                let best = directions
                    .iter()
                    .map(|&d| here + d * step)
                    .filter(|&p| positive(mesh, star, p))
                    .map(|p| (worst_angle(mesh, star, p), p))
                    .fold(None, |b: Option<(f64, DVec2)>, c| match b {
                        Some(b) if b.0 >= c.0 => Some(b),
                        _ => Some(c),
                    });
                match best {
                    Some((w, p)) if w > worst + 1e-12 => {
                        here = p;
                        worst = w;
                        moved += 1;
                    }
                    _ => break,
                }
            }
        }
        mesh.set_position(v, here.extend(0.0));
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

/// Every triangle of the star anticlockwise with `v` at `p` (exact).
fn positive(mesh: &Mesh, star: &[(VertexId, VertexId)], p: DVec2) -> bool {
    star.iter().all(|&(b, c)| {
        geom::orient2d(p, mesh.position(b).truncate(), mesh.position(c).truncate()) > 0.0
    })
}

fn accept(mesh: &Mesh, star: &[(VertexId, VertexId)], old: DVec2, new: DVec2) -> bool {
    positive(mesh, star, new) && worst_angle(mesh, star, new) >= worst_angle(mesh, star, old)
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;

    /// A hexagon fanned round a centre vertex that sits far off-centre.
    fn off_centre_fan(centre: DVec2) -> Mesh {
        let mut pts: Vec<DVec3> = (0..6)
            .map(|k| {
                let t = k as f64 * std::f64::consts::PI / 3.0;
                DVec3::new(t.cos(), t.sin(), 0.0)
            })
            .collect();
        pts.push(centre.extend(0.0));
        let tris: Vec<[u32; 3]> = (0..6).map(|k| [6, k, (k + 1) % 6]).collect();
        Mesh::from_triangles(pts, &tris).unwrap()
    }

    fn star_worst(mesh: &Mesh) -> f64 {
        let mut star = Vec::new();
        let v = VertexId::new(6);
        collect_star(mesh, v, &mut star);
        worst_angle(mesh, &star, mesh.position(v).truncate())
    }

    #[test]
    fn polish_raises_the_worst_angle_and_keeps_every_triangle_anticlockwise() {
        let mut mesh = off_centre_fan(DVec2::new(0.6, 0.1));
        let before = star_worst(&mesh);
        let moves = polish(&mut mesh, &mut Vec::new());
        assert!(moves > 0);
        assert!(
            star_worst(&mesh) > before + 0.1,
            "{before} → {}",
            star_worst(&mesh)
        );
        for f in mesh.faces() {
            let p: Vec<DVec2> = mesh
                .face_vertices(f)
                .map(|v| mesh.position(v).truncate())
                .collect();
            assert!(geom::orient2d(p[0], p[1], p[2]) > 0.0);
        }
        // Boundary vertices never move.
        assert_eq!(mesh.position(VertexId::new(0)), DVec3::X);
    }

    #[test]
    fn smoothing_never_lowers_the_worst_angle() {
        let mut mesh = off_centre_fan(DVec2::new(0.3, -0.2));
        let before = star_worst(&mesh);
        smooth(&mut mesh, 2);
        assert!(star_worst(&mesh) >= before);
    }
}
