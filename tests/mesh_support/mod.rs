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
