//! `chimesh surface` against issue 4's ground-truth table, through the
//! topology report (closed forms at every resolution, exact elimination at
//! the coarser ones and at the smallest accepted grid).

use crate::ground_truth;

use chimesh::surface::{self, SurfaceKind, SurfaceOptions};
use chimesh::topology::{report, report_exact, HomologyMethod, TopologyReport};
use ground_truth::Truth;

/// Issue 4's table, row by row.
fn truth(kind: SurfaceKind) -> Truth {
    ground_truth::truth(kind.name())
}

fn assert_matches(kind: SurfaceKind, r: &TopologyReport, ctx: &str) {
    let t = truth(kind);
    assert_eq!(
        r.euler_characteristic,
        kind.euler_characteristic(),
        "{ctx}: χ"
    );
    assert_eq!(r.components, 1, "{ctx}");
    assert_eq!(r.euler_characteristic, t.euler, "{ctx}: χ");
    assert_eq!(r.boundary_loops, t.boundary_loops, "{ctx}: boundary loops");
    assert!(r.manifold, "{ctx}: manifold");
    assert_eq!(
        (
            r.non_manifold_edges,
            r.non_manifold_vertices,
            r.degenerate_faces,
            r.duplicate_faces
        ),
        (0, 0, 0, 0),
        "{ctx}"
    );
    assert_eq!(r.orientable, Some(t.orientable), "{ctx}: orientable");
    // The square is wound counter-clockwise, so an orientable quotient is
    // stored consistently oriented and a non-orientable one cannot be.
    assert_eq!(r.consistently_oriented, t.orientable, "{ctx}");
    assert_eq!(r.genus, t.genus, "{ctx}: genus");
    assert_eq!(r.crosscaps, t.crosscaps, "{ctx}: crosscaps");
    assert_eq!(r.surface, Some(vec![t.name.to_string()]), "{ctx}");
    assert_eq!(
        r.homology_z,
        t.homology.map(String::from),
        "{ctx}: homology"
    );
    assert_eq!(r.betti_z2, t.betti_z2, "{ctx}: Betti Z/2");
    assert_eq!(r.betti_q, t.betti_q, "{ctx}: Betti Q");
}

#[test]
fn the_ground_truth_table_at_every_resolution() {
    for kind in SurfaceKind::ALL {
        for h in [0.2, 0.1, 0.05, 0.02] {
            let s = surface::build(kind, &SurfaceOptions::default().h(h)).unwrap();
            let ctx = format!("{kind} at h = {h}");
            let r = report(&s.mesh);
            assert_eq!(r.homology_method, HomologyMethod::ClosedForm, "{ctx}");
            assert_eq!(
                (r.vertices, r.edges, r.faces),
                (
                    s.mesh.n_vertices(),
                    s.mesh.n_edges(),
                    s.square.triangles.len()
                ),
                "{ctx}"
            );
            assert_matches(kind, &r, &ctx);
        }
    }
}

#[test]
fn exact_homology_agrees_on_the_coarsest_accepted_grids() {
    // The smallest accepted grid is where a gluing mistake would show first;
    // the exact path does not trust the closed forms.
    for kind in SurfaceKind::ALL {
        for h in [1.0 / 3.0, 0.25, 0.2, 0.1] {
            let s = surface::build(kind, &SurfaceOptions::default().h(h)).unwrap();
            let r = report_exact(&s.mesh);
            assert_eq!(r.homology_method, HomologyMethod::Exact);
            assert_matches(kind, &r, &format!("{kind} at h = {h}, exact"));
        }
    }
    let sphere = surface::build(SurfaceKind::Sphere, &SurfaceOptions::default().h(0.5)).unwrap();
    assert_matches(
        SurfaceKind::Sphere,
        &report_exact(&sphere.mesh),
        "sphere at h = 0.5, exact",
    );
}
