//! Issue 4's ground-truth table: the unit square meshed and glued, at every
//! resolution where the quotient is simplicial, through both the closed
//! forms and the exact elimination.

use crate::ground_truth;
use crate::topology_support;

use chimesh::surface::SurfaceKind;
use chimesh::topology::{report, report_exact, HomologyMethod, TopologyReport};
use ground_truth::Truth;
use topology_support::glued_square;

fn truth(kind: SurfaceKind) -> Truth {
    ground_truth::truth(kind.name())
}

fn check(kind: SurfaceKind, n: usize, r: &TopologyReport) {
    let t = truth(kind);
    let ctx = format!("{kind:?} n={n}");
    assert_eq!(r.euler_characteristic, t.euler, "{ctx}");
    assert_eq!(r.boundary_loops, t.boundary_loops, "{ctx}");
    assert_eq!(r.components, 1, "{ctx}");
    assert_eq!(r.orientable, Some(t.orientable), "{ctx}");
    assert_eq!(r.genus, t.genus, "{ctx}");
    assert_eq!(r.crosscaps, t.crosscaps, "{ctx}");
    assert_eq!(
        r.surface.as_deref(),
        Some(&[t.name.to_string()][..]),
        "{ctx}"
    );
    assert_eq!(r.homology_z, t.homology.map(String::from), "{ctx}");
    assert_eq!(r.betti_z2, t.betti_z2, "{ctx}");
    assert_eq!(r.betti_q, t.betti_q, "{ctx}");
}

#[test]
fn ground_truth_at_every_simplicial_resolution() {
    for kind in SurfaceKind::ALL {
        let mut simplicial = 0;
        for n in 1..=12 {
            let m = glued_square(kind, n);
            let fast = report(&m);
            if !fast.manifold {
                // Coarse quotients are not simplicial; from n = 4 every gluing is.
                assert!(n < 4, "{kind:?} n={n} should be simplicial: {fast:?}");
                continue;
            }
            simplicial += 1;
            assert_eq!(fast.homology_method, HomologyMethod::ClosedForm);
            check(kind, n, &fast);
            let exact = report_exact(&m);
            assert_eq!(exact.homology_method, HomologyMethod::Exact);
            check(kind, n, &exact);
        }
        assert!(
            simplicial >= 9,
            "{kind:?}: only {simplicial} simplicial resolutions"
        );
    }
}

#[test]
fn every_face_of_the_non_orientable_grids_is_kept() {
    // OpenMesh drops n of the 2n² faces of a Möbius or Klein grid; chimesh
    // keeps all of them, so V − E + F is the surface's.
    for kind in [SurfaceKind::Mobius, SurfaceKind::Klein, SurfaceKind::Rp2] {
        let r = report(&glued_square(kind, 8));
        assert_eq!(r.faces, 128, "{kind:?}");
        assert_eq!(r.euler_characteristic, truth(kind).euler, "{kind:?}");
        assert!(!r.consistently_oriented, "{kind:?}");
    }
}

#[test]
fn orientable_gluings_are_stored_consistently_wound() {
    for kind in [
        SurfaceKind::Disk,
        SurfaceKind::Cylinder,
        SurfaceKind::Torus,
        SurfaceKind::Sphere,
    ] {
        assert!(
            report(&glued_square(kind, 6)).consistently_oriented,
            "{kind:?}"
        );
    }
}
