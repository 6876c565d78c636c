//! The quality report of a planar triangle mesh.

use glam::DVec2;

use crate::geom::{self, AngleTerms};
use crate::mesh::quality::Histogram;
use crate::mesh::{FaceId, HalfEdgeId, Mesh};

/// Shape and size statistics; angles in degrees.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct QualityReport {
    /// Triangles measured.
    pub triangles: usize,
    /// Vertices of the mesh.
    pub vertices: usize,
    /// χ = V − E + F.
    pub euler_characteristic: i64,
    /// The smallest angle of any triangle, in degrees.
    pub min_angle: f64,
    /// The largest angle of any triangle, in degrees.
    pub max_angle: f64,
    /// Fraction of triangles with an angle below 30°.
    pub below_30: f64,
    /// q = 4√3·area / Σℓ² (1 for equilateral).
    pub mean_q: f64,
    /// The smallest q.
    pub min_q: f64,
    /// Edge length / h: mean, 5th and 95th percentile.
    pub edge_mean: f64,
    /// The 5th percentile of edge length / h.
    pub edge_p5: f64,
    /// The 95th percentile.
    pub edge_p95: f64,
    /// Sum of the triangle areas.
    pub area: f64,
    /// Triangles by smallest angle in 5° bins (the same bins as
    /// [`crate::mesh::quality::min_angle_histogram`], measured in the plane).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub min_angle_histogram: Histogram,
}

/// The corners of triangle `f` in the plane, from its first vertex (the
/// mesher's faces are all triangles).
#[inline]
pub(crate) fn triangle_corners(mesh: &Mesh, f: FaceId) -> [DVec2; 3] {
    let p = |x: HalfEdgeId| mesh.position(mesh.origin(x)).truncate();
    let h = mesh.face_halfedge(f);
    let n = mesh.next(h);
    [p(h), p(n), p(mesh.next(n))]
}

impl QualityReport {
    /// Measures `mesh` (triangles; positions in the z = 0 plane) against
    /// target size `h`. One pass; angles are ordered by their cotangents and
    /// only triangles outside the top histogram bin need an atan2: this runs
    /// on every mesher call, so it is part of what the benchmark times.
    pub fn measure(mesh: &Mesh, h: f64) -> QualityReport {
        let (mut below, mut sum_q, mut min_q, mut area) = (0usize, 0.0, f64::INFINITY, 0.0);
        // The smallest and largest angle so far, as (cot, terms).
        let mut smallest: Option<(f64, AngleTerms)> = None;
        let mut largest: Option<(f64, AngleTerms)> = None;
        let mut histogram = Histogram::empty();
        let cot_30 = 1.0 / 30f64.to_radians().tan();
        // Above 55.001° a triangle is in the 55–60° bin however its angle rounds.
        let cot_top = 1.0 / 55.001f64.to_radians().tan();
        for f in mesh.faces() {
            let [a, b, c] = triangle_corners(mesh, f);
            let t = AngleTerms::of(a, b, c);
            let (cot_min, cot_max) = (t.cot_min(), t.cot_max());
            if smallest.is_none_or(|(s, _)| cot_min > s) {
                smallest = Some((cot_min, t));
            }
            if largest.is_none_or(|(l, _)| cot_max < l) {
                largest = Some((cot_max, t));
            }
            below += usize::from(cot_min > cot_30);
            if a == b || b == c || c == a {
                histogram.add(None);
            } else if cot_min < cot_top {
                histogram.add_to_bin(TOP_BIN);
            } else {
                histogram.add(Some(t.min_angle().to_degrees()));
            }
            let q = geom::triangle_quality(a, b, c);
            sum_q += q;
            min_q = min_q.min(q);
            area += geom::triangle_area(a, b, c);
        }
        let min_a = smallest.map_or(0.0, |(_, t)| t.min_angle());
        let max_a = largest.map_or(0.0, |(_, t)| t.max_angle());
        let mut lens: Vec<f64> = mesh.edges().map(|e| mesh.edge_length(e) / h).collect();
        let nf = mesh.n_faces().max(1) as f64;
        let ne = lens.len().max(1) as f64;
        let edge_mean = lens.iter().sum::<f64>() / ne;
        let (edge_p5, edge_p95) = (percentile(&mut lens, 0.05), percentile(&mut lens, 0.95));
        let empty = mesh.n_faces() == 0;
        QualityReport {
            triangles: mesh.n_faces(),
            vertices: mesh.n_vertices(),
            euler_characteristic: mesh.euler_characteristic(),
            min_angle: min_a.to_degrees(),
            max_angle: max_a.to_degrees(),
            below_30: below as f64 / nf,
            mean_q: sum_q / nf,
            min_q: if empty { 0.0 } else { min_q },
            edge_mean,
            edge_p5,
            edge_p95,
            area,
            min_angle_histogram: histogram,
        }
    }
}

/// The histogram bin of 55–60°, where a triangle's smallest angle can be at most.
const TOP_BIN: usize = 11;

/// The nearest-rank percentile (deterministic; reorders `xs`).
pub(crate) fn percentile(xs: &mut [f64], p: f64) -> f64 {
    if xs.is_empty() {
        return 0.0;
    }
    let k = ((p * xs.len() as f64).ceil() as usize).clamp(1, xs.len()) - 1;
    *xs.select_nth_unstable_by(k, f64::total_cmp).1
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn one_equilateral_triangle() {
        let s = 3f64.sqrt() / 2.0;
        let mesh = Mesh::from_triangles(
            vec![DVec3::ZERO, DVec3::X, DVec3::new(0.5, s, 0.0)],
            &[[0, 1, 2]],
        )
        .unwrap();
        let q = QualityReport::measure(&mesh, 1.0);
        assert_eq!(q.triangles, 1);
        assert!((q.min_angle - 60.0).abs() < 1e-9 && (q.max_angle - 60.0).abs() < 1e-9);
        assert!((q.mean_q - 1.0).abs() < 1e-12);
        assert_eq!(q.below_30, 0.0);
        assert!((q.edge_p5 - 1.0).abs() < 1e-12 && (q.edge_p95 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_top_bin_is_55_to_60_degrees() {
        assert_eq!(Histogram::bin_of(55.002), TOP_BIN);
        assert_eq!(Histogram::bin_of(60.0), TOP_BIN);
        assert_eq!(Histogram::bin_of(55.0), TOP_BIN - 1);
    }

    #[test]
    fn percentiles_are_nearest_rank() {
        let mut xs: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(percentile(&mut xs, 0.05), 5.0);
        assert_eq!(percentile(&mut xs, 0.95), 95.0);
    }
}
