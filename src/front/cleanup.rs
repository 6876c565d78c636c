//! After the front has closed: edge flips around thin triangles.
//!
//! Where two fronts meet, the gap between them is closed with whatever
//! vertices are there, and a few triangles come out thin. Flipping a
//! diagonal so that the two triangles beside it get a larger smallest angle
//! is Lawson's flip towards the Delaunay diagonal of that quad; it never
//! moves a vertex or changes V, E or F, so the Euler audit still holds, and
//! it only ever touches the neighbourhood of a thin triangle, so it costs
//! O(bad triangles), not O(N).

mod insert;

use super::quality::triangle_corners;
use crate::geom;
use crate::mesh::{FaceId, HalfEdgeId, Mesh};

/// Triangles with a smaller angle than this (degrees) get a repair attempt.
pub const THIN_DEGREES: f64 = 30.0;

/// What [`clean_thin_triangles`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CleanupCounts {
    /// Diagonal flips.
    pub flips: usize,
    /// Steiner points inserted (face split plus Lawson flips).
    pub insertions: usize,
}

/// Repairs every triangle thinner than [`THIN_DEGREES`] ([`clean_below`] at the default).
pub fn clean_thin_triangles(mesh: &mut Mesh) -> CleanupCounts {
    clean_below(mesh, THIN_DEGREES)
}

/// Repairs every triangle with an angle below `degrees` (at most 60): flips the side
/// whose flip raises the pair's smallest angle most, and where no flip
/// helps, inserts Steiner points (see the `insert` module). Each step raises the
/// smallest angle of the triangles it replaces, so this ends; the work
/// bound is a second guard. Boundary edges and vertices are never touched.
pub fn clean_below(mesh: &mut Mesh, degrees: f64) -> CleanupCounts {
    let cos_thin = degrees.to_radians().cos();
    let thin = |mesh: &Mesh, f: FaceId| {
        let [a, b, c] = triangle_corners(mesh, f);
        !geom::min_angle_at_least(a, b, c, cos_thin)
    };
    let mut work: Vec<FaceId> = mesh.faces().filter(|&f| thin(mesh, f)).collect();
    work.reverse();
    let mut budget = 16 * work.len() + 64;
    let mut counts = CleanupCounts::default();
    while let Some(f) = work.pop() {
        if budget == 0 {
            break;
        }
        budget -= 1;
        if !thin(mesh, f) {
            continue;
        }
        if let Some(h) = best_flip(mesh, f) {
            let other = mesh.face(mesh.twin(h));
            if mesh.flip_edge(h).is_ok() {
                counts.flips += 1;
                work.extend(other);
                work.push(f);
            }
        } else if let Some(made) = insert::insert_points(mesh, f, degrees) {
            counts.insertions += made.len();
            for v in made {
                let star: Vec<FaceId> = mesh.outgoing(v).filter_map(|h| mesh.face(h)).collect();
                work.extend(star.into_iter().rev());
            }
        }
    }
    counts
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
        assert_eq!(clean_thin_triangles(&mut m).flips, 1);
        assert!(m.validate().is_ok());
        let v = |i| crate::mesh::VertexId::new(i);
        assert!(m.find_halfedge(v(1), v(3)).is_some() || m.find_halfedge(v(3), v(1)).is_some());
        // Nothing left to improve: a second pass flips nothing.
        assert_eq!(clean_thin_triangles(&mut m).flips, 0);
    }

    #[test]
    fn a_non_convex_quad_is_never_flipped() {
        // The flip would make a triangle on the wrong side (an overlap).
        let p = [(0.0, 0.0), (1.0, 0.0), (0.2, 0.2), (0.0, 1.0)];
        let pts = p.map(|(x, y)| DVec3::new(x, y, 0.0)).to_vec();
        let mut m = Mesh::from_triangles(pts, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        let before = m.clone();
        assert_eq!(clean_thin_triangles(&mut m).flips, 0);
        assert_eq!(m, before);
    }

    fn boundary_edges(m: &Mesh) -> Vec<(usize, usize)> {
        let mut e: Vec<(usize, usize)> = m
            .boundary_loops()
            .iter()
            .flat_map(|l| l.halfedges.clone())
            .map(|h| (m.origin(h).index(), m.dest(h).index()))
            .collect();
        e.sort_unstable();
        e
    }

    fn worst_angle(m: &Mesh) -> f64 {
        m.faces()
            .map(|f| {
                let [a, b, c] = triangle_corners(m, f);
                assert!(geom::orient2d(a, b, c) > 0.0, "face {f} not anticlockwise");
                geom::triangle_min_angle(a, b, c).to_degrees()
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn insertions_repair_what_flips_cannot_and_keep_the_boundary() {
        use crate::front::{mesh_polygon, Domain, MeshOptions};
        let opts = MeshOptions {
            cleanup: false,
            ..MeshOptions::new(0.05)
        };
        let raw = mesh_polygon(&Domain::lshape(), &opts).unwrap().mesh;
        let mut m = raw.clone();
        let counts = clean_thin_triangles(&mut m);
        assert!(counts.insertions > 0, "{counts:?}");
        assert!(m.validate().is_ok(), "{:?}", m.validate());
        // Each insertion: +1 V, +3 E, +2 F; flips change nothing.
        let k = counts.insertions;
        assert_eq!(m.n_vertices(), raw.n_vertices() + k);
        assert_eq!(m.n_edges(), raw.n_edges() + 3 * k);
        assert_eq!(m.n_faces(), raw.n_faces() + 2 * k);
        assert_eq!(m.euler_characteristic(), raw.euler_characteristic());
        // No vertex moved; the boundary is the same edges.
        assert_eq!(&m.positions()[..raw.n_vertices()], raw.positions());
        assert_eq!(boundary_edges(&m), boundary_edges(&raw));
        let area = |m: &Mesh| -> f64 {
            m.faces()
                .map(|f| {
                    let [a, b, c] = triangle_corners(m, f);
                    geom::triangle_area(a, b, c)
                })
                .sum()
        };
        assert!((area(&m) - area(&raw)).abs() < 1e-12);
        let (before, after) = (worst_angle(&raw), worst_angle(&m));
        assert!(
            before < THIN_DEGREES && after >= THIN_DEGREES,
            "{before}° → {after}°"
        );
        // Deterministic, and a second pass finds nothing to do.
        let mut again = raw.clone();
        assert_eq!(clean_thin_triangles(&mut again), counts);
        assert_eq!(again, m);
        assert_eq!(clean_thin_triangles(&mut m), CleanupCounts::default());
    }
}
