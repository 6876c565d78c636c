//! The triangulation checks every mesher test applies.

use std::collections::BTreeSet;

use chimesh::front::{Domain, MeshOutput};
use chimesh::geom;
use chimesh::Mesh;
use glam::DVec2;

fn pos(mesh: &Mesh, v: chimesh::VertexId) -> DVec2 {
    mesh.position(v).truncate()
}

/// Panics unless `mesh` is valid and clean, made of anticlockwise planar
/// triangles whose areas sum to `area`, with one or two faces on every edge.
#[allow(dead_code)]
fn check_planar_triangles(mesh: &Mesh, area: f64) {
    let report = mesh.validate();
    assert!(report.is_ok(), "invalid mesh: {report}");
    let problems = mesh.problems();
    assert!(problems.is_clean(), "mesh problems: {problems:?}");
    let mut sum = 0.0;
    for f in mesh.faces() {
        let vs: Vec<_> = mesh.face_vertices(f).collect();
        assert_eq!(vs.len(), 3, "face {f} is not a triangle");
        let (a, b, c) = (pos(mesh, vs[0]), pos(mesh, vs[1]), pos(mesh, vs[2]));
        assert!(
            geom::orient2d(a, b, c) > 0.0,
            "face {f} is not anticlockwise: {a} {b} {c}"
        );
        sum += geom::triangle_area(a, b, c);
    }
    assert!(
        ((sum - area) / area).abs() < 1e-9,
        "areas sum to {sum}, expected {area}"
    );
    for e in mesh.edges() {
        let n = mesh.edge_face_count(e);
        assert!(n == 1 || n == 2, "edge {e} has {n} faces");
    }
}

/// Panics with a description unless `out` is a valid triangulation of `domain`.
#[allow(dead_code)]
pub fn check_triangulation(domain: &Domain, out: &MeshOutput) {
    let mesh = &out.mesh;
    check_planar_triangles(mesh, domain.area());
    // Boundary edges are exactly the discretized boundary (free half-edges run against it).
    let mut expected = BTreeSet::new();
    let mut first = 0u32;
    for l in &out.boundary {
        let n = l.len() as u32;
        for i in 0..n {
            let (a, b) = (first + i, first + (i + 1) % n);
            expected.insert((b, a));
            assert_eq!(
                pos(mesh, chimesh::VertexId::new(a as usize)),
                l[i as usize],
                "boundary vertex {a} moved"
            );
        }
        first += n;
    }
    let actual: BTreeSet<(u32, u32)> = mesh
        .halfedges()
        .filter(|&h| mesh.face(h).is_none())
        .map(|h| (mesh.origin(h).index() as u32, mesh.dest(h).index() as u32))
        .collect();
    assert_eq!(
        actual, expected,
        "boundary edges differ from the discretized boundary"
    );
    // Every input vertex is a mesh vertex.
    let positions: BTreeSet<(u64, u64)> = mesh
        .positions()
        .iter()
        .map(|p| (p.x.to_bits(), p.y.to_bits()))
        .collect();
    for l in domain.loops() {
        for p in l {
            assert!(
                positions.contains(&(p.x.to_bits(), p.y.to_bits())),
                "input vertex {p} missing"
            );
        }
    }
    assert_eq!(
        mesh.euler_characteristic(),
        1 - domain.holes.len() as i64,
        "χ ≠ 1 − holes"
    );
    assert!(
        mesh.vertices().all(|v| !mesh.is_isolated(v)),
        "isolated vertex"
    );
}

/// Panics unless `out` is a valid triangulation of the PSLG `g`, of total
/// area `area` and Euler characteristic `chi`, conforming to every input
/// segment: the constraint edges on each segment cover it exactly.
#[allow(dead_code)]
pub fn check_pslg_mesh(
    g: &chimesh::front::Pslg,
    out: &chimesh::front::PslgOutput,
    area: f64,
    chi: i64,
) {
    let mesh = &out.out.mesh;
    check_planar_triangles(mesh, area);
    assert_eq!(mesh.euler_characteristic(), chi, "χ");
    // Conformity: the constraint edges lying on each input segment add up
    // to its length, and every free (boundary) edge is a constraint.
    let constraint: Vec<(DVec2, DVec2)> = mesh
        .edges()
        .filter(|&e| *mesh.data().constraint.get(e))
        .map(|e| {
            let (a, b) = mesh.edge_vertices(e);
            (pos(mesh, a), pos(mesh, b))
        })
        .collect();
    for (k, s) in g.segments.iter().enumerate() {
        let (a, b) = (g.vertices[s.a].p, g.vertices[s.b].p);
        let covered: f64 = constraint
            .iter()
            .filter(|(p, q)| near_segment(a, b, *p) && near_segment(a, b, *q))
            .map(|(p, q)| p.distance(*q))
            .sum();
        let len = a.distance(b);
        // A segment in a hole is not meshed: nothing or all of it.
        assert!(
            covered < 1e-9 || (covered - len).abs() < 1e-9 * len.max(1.0),
            "segment {k} ({a}–{b}, length {len}) is covered by constraint edges of length {covered}"
        );
    }
    for h in mesh.halfedges().filter(|&h| mesh.face(h).is_none()) {
        assert!(
            *mesh.data().constraint.get(mesh.edge(h)),
            "boundary edge {h} is no constraint"
        );
    }
    // Every input vertex on a kept segment is a mesh vertex, unmoved.
    let positions: BTreeSet<(u64, u64)> = mesh
        .positions()
        .iter()
        .map(|p| (p.x.to_bits(), p.y.to_bits()))
        .collect();
    for s in &g.segments {
        for v in [s.a, s.b] {
            let p = g.vertices[v].p;
            let on_kept = constraint.iter().any(|(x, y)| *x == p || *y == p);
            assert!(!on_kept || positions.contains(&(p.x.to_bits(), p.y.to_bits())));
        }
    }
    assert!(
        mesh.vertices().all(|v| !mesh.is_isolated(v)),
        "isolated vertex"
    );
}

/// Whether `p` lies on segment ab up to rounding (discretized points are
/// computed, not exact).
fn near_segment(a: DVec2, b: DVec2, p: DVec2) -> bool {
    let ab = b - a;
    let t = (p - a).dot(ab) / ab.length_squared();
    (-1e-12..=1.0 + 1e-12).contains(&t) && (a + ab * t).distance(p) <= 1e-12 * ab.length().max(1.0)
}

/// Every face's region is `expected(centroid)`.
#[allow(dead_code)]
pub fn check_regions(out: &chimesh::front::PslgOutput, expected: &dyn Fn(DVec2) -> u32) {
    let mesh = &out.out.mesh;
    for f in mesh.faces() {
        let c = mesh.face_vertices(f).map(|v| pos(mesh, v)).sum::<DVec2>() / 3.0;
        assert_eq!(*mesh.data().region.get(f), expected(c), "face {f} at {c}");
    }
}

/// No triangle above its region's max area, nor above `global`.
#[allow(dead_code)]
pub fn check_area_limits(out: &chimesh::front::PslgOutput, global: Option<f64>) {
    let mesh = &out.out.mesh;
    for f in mesh.faces() {
        let vs: Vec<_> = mesh.face_vertices(f).map(|v| pos(mesh, v)).collect();
        let area = geom::triangle_area(vs[0], vs[1], vs[2]);
        let r = *mesh.data().region.get(f);
        let own = (r > 0)
            .then(|| out.regions[r as usize - 1].max_area)
            .filter(|&a| a > 0.0);
        for limit in own.into_iter().chain(global) {
            assert!(area <= limit, "face {f} has area {area} > {limit}");
        }
    }
}

/// The corners of the PSLG `g` inside the meshed area of `mesh`: at each
/// input vertex, the angles between consecutive segments round it whose
/// bisector points into a triangle (a slit's tip, one segment, is no
/// corner). Returned as (vertex position, corner angle in degrees).
#[allow(dead_code)]
pub fn input_corners(g: &chimesh::front::Pslg, mesh: &Mesh) -> Vec<(DVec2, f64)> {
    let tris: Vec<[DVec2; 3]> = mesh
        .faces()
        .map(|f| {
            let v: Vec<DVec2> = mesh.face_vertices(f).map(|v| pos(mesh, v)).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    let inside = |p: DVec2| {
        tris.iter().any(|&[a, b, c]| {
            geom::orient2d(a, b, p) > 0.0
                && geom::orient2d(b, c, p) > 0.0
                && geom::orient2d(c, a, p) > 0.0
        })
    };
    let mut corners = Vec::new();
    for (i, v) in g.vertices.iter().enumerate() {
        let mut dirs: Vec<f64> = g
            .segments
            .iter()
            .filter_map(|s| match (s.a == i, s.b == i) {
                (true, false) => Some(g.vertices[s.b].p),
                (false, true) => Some(g.vertices[s.a].p),
                _ => None,
            })
            .map(|q| (q.y - v.p.y).atan2(q.x - v.p.x))
            .collect();
        if dirs.len() < 2 {
            continue;
        }
        dirs.sort_by(f64::total_cmp);
        for k in 0..dirs.len() {
            let (from, to) = (dirs[k], dirs[(k + 1) % dirs.len()]);
            let mut gap = to - from;
            if gap <= 0.0 {
                gap += std::f64::consts::TAU;
            }
            let mid = from + 0.5 * gap;
            // Close enough to stay in the first ring of triangles round v.
            let probe = v.p + DVec2::new(mid.cos(), mid.sin()) * 1e-7;
            if inside(probe) {
                corners.push((v.p, gap.to_degrees()));
            }
        }
    }
    corners
}

/// What [`check_min_angles`] measured.
#[allow(dead_code)]
#[derive(Debug)]
pub struct AngleFigures {
    /// The smallest input corner (degrees; 360 if there is none).
    pub input_min: f64,
    /// The smallest triangle angle anywhere.
    pub mesh_min: f64,
    /// The smallest triangle angle among triangles with no vertex within
    /// the given radius of a corner smaller than the target.
    pub far_min: f64,
}

/// Panics unless no triangle angle of `out` is below the smallest input
/// corner (when that is below `target`) or below `target` otherwise, and
/// every triangle with an angle below `target` lies near a corner smaller
/// than `target`: a vertex within `reach(corner angle)` of it.
#[allow(dead_code)]
pub fn check_min_angles(
    g: &chimesh::front::Pslg,
    out: &chimesh::front::PslgOutput,
    target: f64,
    reach: &dyn Fn(f64) -> f64,
) -> AngleFigures {
    let mesh = &out.out.mesh;
    let corners = input_corners(g, mesh);
    let input_min = corners.iter().map(|c| c.1).fold(360.0, f64::min);
    let small: Vec<(DVec2, f64)> = corners.iter().copied().filter(|c| c.1 < target).collect();
    let (mut mesh_min, mut far_min) = (f64::INFINITY, f64::INFINITY);
    // Angles are computed, not exact: a close of an input corner of α makes
    // α up to rounding.
    let bound = input_min.min(target) - 1e-9;
    for f in mesh.faces() {
        let v: Vec<DVec2> = mesh.face_vertices(f).map(|v| pos(mesh, v)).collect();
        let a = geom::triangle_min_angle(v[0], v[1], v[2]).to_degrees();
        mesh_min = mesh_min.min(a);
        assert!(
            a >= bound,
            "face {f} ({:?}) has a {a:.3}° angle, below the bound {bound:.3}° (input corners from {input_min:.3}°)",
            v
        );
        let near = v.iter().any(|&p| {
            small
                .iter()
                .any(|&(c, alpha)| p.distance(c) <= reach(alpha))
        });
        if !near {
            far_min = far_min.min(a);
            assert!(
                a >= target - 1e-9,
                "face {f} ({v:?}), far from every corner below {target}°, has a {a:.3}° angle"
            );
        }
    }
    AngleFigures {
        input_min,
        mesh_min,
        far_min,
    }
}
