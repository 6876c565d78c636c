//! The triangulation checks every mesher test applies.

use std::collections::BTreeSet;

use chimesh::front::{Domain, MeshOutput};
use chimesh::geom;
use chimesh::Mesh;
use glam::DVec2;

fn pos(mesh: &Mesh, v: chimesh::VertexId) -> DVec2 {
    mesh.position(v).truncate()
}

/// Panics with a description unless `out` is a valid triangulation of `domain`.
pub fn check_triangulation(domain: &Domain, out: &MeshOutput) {
    let mesh = &out.mesh;
    let report = mesh.validate();
    assert!(report.is_ok(), "invalid mesh: {report}");
    let problems = mesh.problems();
    assert!(problems.is_clean(), "mesh problems: {problems:?}");
    let mut area = 0.0;
    for f in mesh.faces() {
        let vs: Vec<_> = mesh.face_vertices(f).collect();
        assert_eq!(vs.len(), 3, "face {f} is not a triangle");
        let (a, b, c) = (pos(mesh, vs[0]), pos(mesh, vs[1]), pos(mesh, vs[2]));
        assert!(
            geom::orient2d(a, b, c) > 0.0,
            "face {f} is not anticlockwise: {a} {b} {c}"
        );
        area += geom::triangle_area(a, b, c);
    }
    let want = domain.area();
    assert!(
        ((area - want) / want).abs() < 1e-9,
        "areas sum to {area}, domain has {want}"
    );
    for e in mesh.edges() {
        let n = mesh.edge_face_count(e);
        assert!(n == 1 || n == 2, "edge {e} has {n} faces");
    }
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
