//! After the front has closed: edge flips around thin triangles.
//!
//! Where two fronts meet, the gap between them is closed with whatever
//! vertices are there, and a few triangles come out thin. Flipping a
//! diagonal so that the two triangles beside it get a larger smallest angle
//! is Lawson's flip towards the Delaunay diagonal of that quad; it never
//! moves a vertex or changes V, E or F, so the Euler audit still holds, and
//! it only ever touches the neighbourhood of a thin triangle, so it costs
//! O(bad triangles), not O(N).

use glam::DVec2;

use crate::geom;
use crate::mesh::{FaceId, HalfEdgeId, Mesh};

/// Triangles with a smaller angle than this (degrees) get a flip attempt.
pub const THIN_DEGREES: f64 = 30.0;

/// Flips diagonals around every triangle thinner than [`THIN_DEGREES`] while
/// a flip raises the smallest angle of its pair; returns the flips made.
/// Each flip raises the sorted angle vector of the mesh, so this ends; the
/// work bound is a second guard.
pub fn flip_thin_triangles(mesh: &mut Mesh) -> usize {
    let cos_thin = THIN_DEGREES.to_radians().cos();
    let thin = |mesh: &Mesh, f: FaceId| {
        let [a, b, c] = corners(mesh, mesh.face_halfedge(f));
        !geom::min_angle_at_least(a, b, c, cos_thin)
    };
    let mut work: Vec<FaceId> = mesh.faces().filter(|&f| thin(mesh, f)).collect();
    work.reverse();
    let mut budget = 16 * work.len() + 64;
    let mut flips = 0;
    while let Some(f) = work.pop() {
        if budget == 0 {
            break;
        }
        budget -= 1;
        if !thin(mesh, f) {
            continue;
        }
        let Some(h) = best_flip(mesh, f) else {
            continue;
        };
        let other = mesh.face(mesh.twin(h));
        if mesh.flip_edge(h).is_err() {
            continue;
        }
        flips += 1;
        work.extend(other);
        work.push(f);
    }
    flips
}

/// The side of triangle `f` whose flip raises the pair's smallest angle the
/// most (ties: the first side from the face's start), if any does.
fn best_flip(mesh: &Mesh, f: FaceId) -> Option<HalfEdgeId> {
    let mut best: Option<(f64, HalfEdgeId)> = None;
    for h in mesh.face_halfedges(f) {
        let Some(gain) = flip_gain(mesh, h) else {
            continue;
        };
        if gain > 0.0 && best.is_none_or(|(g, _)| gain > g) {
            best = Some((gain, h));
        }
    }
    best.map(|(_, h)| h)
}

/// How much flipping `h` raises the smallest angle of its two triangles
/// (radians), when the flip is allowed: an interior edge of a strictly
/// convex quad (exact test) whose new diagonal does not exist yet.
fn flip_gain(mesh: &Mesh, h: HalfEdgeId) -> Option<f64> {
    let (c, d) = mesh.flip_opposites(h).ok()?;
    if mesh.find_halfedge(c, d).is_some() {
        return None;
    }
    let p = |v| mesh.position(v).truncate();
    let (pa, pb, pc, pd) = (p(mesh.origin(h)), p(mesh.dest(h)), p(c), p(d));
    if geom::orient2d(pd, pc, pa) <= 0.0 || geom::orient2d(pc, pd, pb) <= 0.0 {
        return None;
    }
    let before = geom::triangle_min_angle(pa, pb, pc).min(geom::triangle_min_angle(pb, pa, pd));
    let after = geom::triangle_min_angle(pd, pc, pa).min(geom::triangle_min_angle(pc, pd, pb));
    // A margin far above rounding, so a flip never undoes an equal one.
    (after > before + 1e-9).then_some(after - before)
}

fn corners(mesh: &Mesh, h: HalfEdgeId) -> [DVec2; 3] {
    let p = |x: HalfEdgeId| mesh.position(mesh.origin(x)).truncate();
    let n = mesh.next(h);
    [p(h), p(n), p(mesh.next(n))]
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;

    #[test]
    fn a_thin_pair_is_flipped_to_the_fat_diagonal() {
        // A flat rhombus split along its long diagonal: two 10°-ish slivers.
        let p = [(0.0, 0.0), (1.0, -0.1), (2.0, 0.0), (1.0, 0.1)];
        let pts = p.map(|(x, y)| DVec3::new(x, y, 0.0)).to_vec();
        let mut m = Mesh::from_triangles(pts, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        // Along the long diagonal each triangle has ~5.7° angles; across, ~11.4°.
        assert_eq!(flip_thin_triangles(&mut m), 1);
        assert!(m.validate().is_ok());
        let v = |i| crate::mesh::VertexId::new(i);
        assert!(m.find_halfedge(v(1), v(3)).is_some() || m.find_halfedge(v(3), v(1)).is_some());
        // Nothing left to improve: a second pass flips nothing.
        assert_eq!(flip_thin_triangles(&mut m), 0);
    }

    #[test]
    fn a_non_convex_quad_is_never_flipped() {
        // The flip would make a triangle on the wrong side (an overlap).
        let p = [(0.0, 0.0), (1.0, 0.0), (0.2, 0.2), (0.0, 1.0)];
        let pts = p.map(|(x, y)| DVec3::new(x, y, 0.0)).to_vec();
        let mut m = Mesh::from_triangles(pts, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        let before = m.clone();
        assert_eq!(flip_thin_triangles(&mut m), 0);
        assert_eq!(m, before);
    }
}
