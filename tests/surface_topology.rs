//! `chimesh surface` against issue 4's ground-truth table, through the
//! topology report (closed forms at every resolution, exact elimination at
//! the coarser ones and at the smallest accepted grid).

use chimesh::surface::{self, SurfaceKind, SurfaceOptions};
use chimesh::topology::{report, report_exact, HomologyMethod, TopologyReport};

struct Truth {
    boundary_loops: usize,
    orientable: bool,
    genus: Option<u64>,
    crosscaps: Option<u64>,
    name: &'static str,
    homology: [&'static str; 3],
    betti_z2: [u64; 3],
    betti_q: [u64; 3],
}

/// Issue 4's table, row by row.
fn truth(kind: SurfaceKind) -> Truth {
    let row =
        |boundary_loops, orientable, genus, crosscaps, name, homology, betti_z2, betti_q| Truth {
            boundary_loops,
            orientable,
            genus,
            crosscaps,
            name,
            homology,
            betti_z2,
            betti_q,
        };
    match kind {
        SurfaceKind::Disk => row(
            1,
            true,
            Some(0),
            None,
            "disk",
            ["Z", "0", "0"],
            [1, 0, 0],
            [1, 0, 0],
        ),
        SurfaceKind::Cylinder => row(
            2,
            true,
            Some(0),
            None,
            "cylinder",
            ["Z", "Z", "0"],
            [1, 1, 0],
            [1, 1, 0],
        ),
        SurfaceKind::Mobius => row(
            1,
            false,
            None,
            Some(1),
            "Möbius band",
            ["Z", "Z", "0"],
            [1, 1, 0],
            [1, 1, 0],
        ),
        SurfaceKind::Torus => row(
            0,
            true,
            Some(1),
            None,
            "torus",
            ["Z", "Z^2", "Z"],
            [1, 2, 1],
            [1, 2, 1],
        ),
        SurfaceKind::Klein => row(
            0,
            false,
            None,
            Some(2),
            "Klein bottle",
            ["Z", "Z + Z/2", "0"],
            [1, 2, 1],
            [1, 1, 0],
        ),
        SurfaceKind::Rp2 => row(
            0,
            false,
            None,
            Some(1),
            "projective plane",
            ["Z", "Z/2", "0"],
            [1, 1, 1],
            [1, 0, 0],
        ),
        SurfaceKind::Sphere => row(
            0,
            true,
            Some(0),
            None,
            "sphere",
            ["Z", "0", "Z"],
            [1, 0, 1],
            [1, 0, 1],
        ),
    }
}

fn assert_matches(kind: SurfaceKind, r: &TopologyReport, ctx: &str) {
    let t = truth(kind);
    assert_eq!(
        r.euler_characteristic,
        kind.euler_characteristic(),
        "{ctx}: χ"
    );
    assert_eq!(r.components, 1, "{ctx}");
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
            let s = surface::build(kind, &SurfaceOptions { h, flat: false }).unwrap();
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
            let s = surface::build(kind, &SurfaceOptions { h, flat: false }).unwrap();
            let r = report_exact(&s.mesh);
            assert_eq!(r.homology_method, HomologyMethod::Exact);
            assert_matches(kind, &r, &format!("{kind} at h = {h}, exact"));
        }
    }
    let sphere = surface::build(
        SurfaceKind::Sphere,
        &SurfaceOptions {
            h: 0.5,
            flat: false,
        },
    )
    .unwrap();
    assert_matches(
        SurfaceKind::Sphere,
        &report_exact(&sphere.mesh),
        "sphere at h = 0.5, exact",
    );
}
