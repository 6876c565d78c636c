//! Every kind at several resolutions: a valid, simplicial, correctly
//! glued surface with the topology of issue 4's table, checked with what the
//! half-edge core offers (counts, χ, boundary loops, problems, flipped twins)
//! and an orientability check by 2-colouring faces across twins.

use chimesh::surface::{self, SimplicialDefect, SurfaceError, SurfaceKind, SurfaceOptions};

#[path = "surface_support/mod.rs"]
mod support;
use support::{connected, orientable};

const RESOLUTIONS: [f64; 4] = [0.2, 0.1, 0.05, 0.02];

fn check(kind: SurfaceKind, h: f64) {
    let s = surface::build(kind, &SurfaceOptions { h, flat: false })
        .unwrap_or_else(|e| panic!("{kind} at h = {h}: {e}"));
    let m = &s.mesh;
    let ctx = format!("{kind} at h = {h} (n = {})", s.n);
    assert!(m.validate().is_ok(), "{ctx}: {}", m.validate());
    assert_eq!(
        m.n_faces(),
        s.square.triangles.len(),
        "{ctx}: a face was lost"
    );
    assert_eq!(m.n_vertices(), s.classes.n_classes(), "{ctx}");
    assert_eq!(
        m.euler_characteristic(),
        kind.euler_characteristic(),
        "{ctx}: χ"
    );
    assert_eq!(
        m.boundary_loops().len(),
        kind.boundary_loops(),
        "{ctx}: boundary loops"
    );
    assert_eq!(orientable(m), kind.is_orientable(), "{ctx}: orientability");
    assert!(connected(m), "{ctx}: connected");
    let p = m.problems();
    assert!(
        p.degenerate_faces.is_empty(),
        "{ctx}: {:?}",
        p.degenerate_faces
    );
    assert!(
        p.duplicate_faces.is_empty(),
        "{ctx}: {:?}",
        p.duplicate_faces
    );
    assert!(
        p.non_manifold_edges.is_empty(),
        "{ctx}: {:?}",
        p.non_manifold_edges
    );
    assert!(
        p.non_manifold_vertices.is_empty(),
        "{ctx}: {:?}",
        p.non_manifold_vertices
    );
    assert!(p.unreferenced_vertices.is_empty(), "{ctx}");
    // Flipped twins exactly where the gluing reverses orientation.
    // (Free half-edges of a Möbius band's boundary loop may carry the bit too;
    // only edges with a face on both sides are seams.)
    let flipped = m
        .edges()
        .filter(|&e| m.edge_face_count(e) == 2 && m.is_twin_flipped(m.edge_halfedge(e)))
        .count();
    assert_eq!(
        flipped > 0,
        !kind.is_orientable(),
        "{ctx}: {flipped} flipped twins"
    );
    assert_eq!(p.inconsistently_oriented_edges.len(), flipped, "{ctx}");
    let spread = s.class_spread();
    assert!(spread < 1e-12, "{ctx}: a class spans {spread}");
}

#[test]
fn every_kind_at_every_resolution() {
    for kind in SurfaceKind::ALL {
        for h in RESOLUTIONS {
            check(kind, h);
        }
    }
}

#[test]
fn boundary_loop_lengths() {
    // Disk: the square's perimeter; cylinder: two circles of n edges;
    // Möbius band: one loop of 2n edges (the two halves join up).
    for h in RESOLUTIONS {
        let n = |k| surface::build(k, &SurfaceOptions { h, flat: false }).unwrap();
        let lens = |k| {
            let s = n(k);
            let mut l: Vec<usize> = s.mesh.boundary_loops().iter().map(|b| b.len()).collect();
            l.sort();
            (s.n as usize, l)
        };
        let (k, disk) = lens(SurfaceKind::Disk);
        assert_eq!(disk, vec![4 * k]);
        let (k, cyl) = lens(SurfaceKind::Cylinder);
        assert_eq!(cyl, vec![k, k]);
        let (k, mob) = lens(SurfaceKind::Mobius);
        assert_eq!(mob, vec![2 * k]);
    }
}

#[test]
fn flat_keeps_the_square_coordinates_of_the_smallest_member() {
    for kind in SurfaceKind::ALL {
        let s = surface::build(
            kind,
            &SurfaceOptions {
                h: 0.25,
                flat: true,
            },
        )
        .unwrap();
        for c in s.classes.classes() {
            let p = s.square.points[s.classes.representative(c) as usize];
            assert_eq!(
                s.mesh.position(chimesh::VertexId::new(c.index())),
                p.extend(0.0),
                "{kind}"
            );
        }
    }
}

/// The smallest n per kind at which the grid glues simplicially, and that
/// every n from there on up to 40 works while every smaller n is refused
/// with a pointer to it.
#[test]
fn coarse_resolutions_are_refused_with_the_largest_h_that_works() {
    let expected_min = [
        (SurfaceKind::Disk, 1),
        (SurfaceKind::Cylinder, 3),
        (SurfaceKind::Mobius, 3),
        (SurfaceKind::Torus, 3),
        (SurfaceKind::Klein, 3),
        (SurfaceKind::Rp2, 3),
        (SurfaceKind::Sphere, 2),
    ];
    for (kind, n_min) in expected_min {
        for n in 1..=40u32 {
            let h = 1.0 / f64::from(n);
            let got = surface::build(kind, &SurfaceOptions { h, flat: false });
            if n >= n_min {
                let s = got.unwrap_or_else(|e| panic!("{kind} at n = {n}: {e}"));
                assert_eq!(s.n, n);
            } else {
                match got {
                    Err(SurfaceError::TooCoarse { suggestion, .. }) => {
                        assert_eq!(suggestion, Some(n_min), "{kind} n = {n}")
                    }
                    other => panic!("{kind} at n = {n}: expected TooCoarse, got {other:?}"),
                }
            }
        }
    }
}

#[test]
fn the_coarse_error_message_names_the_defect_and_the_largest_h() {
    let err = surface::build(
        SurfaceKind::Torus,
        &SurfaceOptions {
            h: 0.5,
            flat: false,
        },
    )
    .unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("h = 0.5 (2 segments per side) is too coarse for the torus"),
        "{text}"
    );
    assert!(
        text.contains("the largest h that works is 1/3 = 0.333"),
        "{text}"
    );
    assert!(
        matches!(
            err,
            SurfaceError::TooCoarse {
                defect: SimplicialDefect::DoubleEdge { .. },
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn invalid_h_is_refused() {
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-4] {
        let err =
            surface::build(SurfaceKind::Disk, &SurfaceOptions { h, flat: false }).unwrap_err();
        assert!(matches!(err, SurfaceError::InvalidH { .. }), "{h}: {err:?}");
    }
}
