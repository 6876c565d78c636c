//! The quality report of a planar triangle mesh.

use glam::DVec2;
use serde::Serialize;

use crate::geom;
use crate::mesh::{HalfEdgeId, Mesh};
use crate::render::Histogram;

/// Shape and size statistics; angles in degrees.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QualityReport {
    pub triangles: usize,
    pub vertices: usize,
    pub euler_characteristic: i64,
    pub min_angle: f64,
    pub max_angle: f64,
    /// Fraction of triangles with an angle below 30°.
    pub below_30: f64,
    /// q = 4√3·area / Σℓ² (1 for equilateral).
    pub mean_q: f64,
    pub min_q: f64,
    /// Edge length / h: mean, 5th and 95th percentile.
    pub edge_mean: f64,
    pub edge_p5: f64,
    pub edge_p95: f64,
    /// Sum of the triangle areas.
    pub area: f64,
    /// Triangles by smallest angle in 5° bins (the same bins as
    /// [`crate::render::min_angle_histogram`], measured in the plane).
    #[serde(skip)]
    pub min_angle_histogram: Histogram,
}

/// The corners of the triangle whose first side is `h`.
fn corners(mesh: &Mesh, h: HalfEdgeId) -> [DVec2; 3] {
    let p = |x: HalfEdgeId| mesh.position(mesh.origin(x)).truncate();
    let n = mesh.next(h);
    [p(h), p(n), p(mesh.next(n))]
}

impl QualityReport {
    /// Measures `mesh` (triangles; positions in the z = 0 plane) against
    /// target size `h`. One pass, two atan2 per triangle: this runs on every
    /// mesher call, so it is part of what the benchmark times.
    pub fn measure(mesh: &Mesh, h: f64) -> QualityReport {
        let (mut min_a, mut max_a, mut below, mut sum_q, mut min_q, mut area) =
            (f64::INFINITY, 0.0f64, 0usize, 0.0, f64::INFINITY, 0.0);
        let mut histogram = Histogram::empty();
        for f in mesh.faces() {
            let [a, b, c] = corners(mesh, mesh.face_halfedge(f));
            let (lo, hi) = (
                geom::triangle_min_angle(a, b, c),
                geom::triangle_max_angle(a, b, c),
            );
            min_a = min_a.min(lo);
            max_a = max_a.max(hi);
            let lo_deg = lo.to_degrees();
            below += usize::from(lo_deg < 30.0);
            histogram.add((a != b && b != c && c != a).then_some(lo_deg));
            let q = geom::triangle_quality(a, b, c);
            sum_q += q;
            min_q = min_q.min(q);
            area += geom::triangle_area(a, b, c);
        }
        let mut lens: Vec<f64> = mesh
            .edges()
            .map(|e| {
                let (u, v) = mesh.edge_vertices(e);
                mesh.position(u).distance(mesh.position(v)) / h
            })
            .collect();
        let nf = mesh.n_faces().max(1) as f64;
        let ne = lens.len().max(1) as f64;
        let edge_mean = lens.iter().sum::<f64>() / ne;
        let (edge_p5, edge_p95) = (percentile(&mut lens, 0.05), percentile(&mut lens, 0.95));
        let empty = mesh.n_faces() == 0;
        QualityReport {
            triangles: mesh.n_faces(),
            vertices: mesh.n_vertices(),
            euler_characteristic: mesh.euler_characteristic(),
            min_angle: if empty { 0.0 } else { min_a.to_degrees() },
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

/// The nearest-rank percentile (deterministic; reorders `xs`).
fn percentile(xs: &mut [f64], p: f64) -> f64 {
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
    fn percentiles_are_nearest_rank() {
        let mut xs: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(percentile(&mut xs, 0.05), 5.0);
        assert_eq!(percentile(&mut xs, 0.95), 95.0);
    }
}
