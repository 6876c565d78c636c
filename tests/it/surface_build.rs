//! Every kind at several resolutions: a valid, simplicial, correctly
//! glued surface with the topology of issue 4's table, checked with what the
//! half-edge core offers (counts, χ, boundary loops, problems, flipped twins)
//! and an orientability check by 2-colouring faces across twins.

use chimesh::surface::{
    self, FrontMesher, GridMesher, SimplicialDefect, SquareMesh, SquareMesher, SurfaceError,
    SurfaceKind, SurfaceOptions,
};

use crate::surface_support as support;
use glam::DVec2;
use support::{connected, orientable};

const RESOLUTIONS: [f64; 4] = [0.2, 0.1, 0.05, 0.02];

fn check(kind: SurfaceKind, h: f64, mesher: &dyn SquareMesher) {
    let s = surface::build_with(kind, &SurfaceOptions::default().h(h), mesher)
        .unwrap_or_else(|e| panic!("{kind} at h = {h} ({}): {e}", mesher.name()));
    let m = &s.mesh;
    let ctx = format!("{kind} at h = {h} (n = {}, {})", s.n, mesher.name());
    assert!(m.validate().is_ok(), "{ctx}: {}", m.validate());
    assert_eq!(
        m.n_faces(),
        s.square.triangles.len(),
        "{ctx}: a face was lost"
    );
    assert_eq!(m.n_vertices(), s.classes.count(), "{ctx}");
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
    assert!(p.isolated_vertices.is_empty(), "{ctx}");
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
    let meshers: [&dyn SquareMesher; 2] = [&FrontMesher { smooth: 0 }, &GridMesher];
    for mesher in meshers {
        for kind in SurfaceKind::ALL {
            for h in RESOLUTIONS {
                check(kind, h, mesher);
            }
        }
    }
}

#[test]
fn boundary_loop_lengths() {
    // Disk: the square's perimeter; cylinder: two circles of n edges;
    // Möbius band: one loop of 2n edges (the two halves join up).
    for h in RESOLUTIONS {
        let n = |k| surface::build(k, &SurfaceOptions::default().h(h)).unwrap();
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
        let s = surface::build(kind, &SurfaceOptions::default().h(0.25).flat(true)).unwrap();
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
            let got = surface::build(kind, &SurfaceOptions::default().h(h));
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
    let err = surface::build(SurfaceKind::Torus, &SurfaceOptions::default().h(0.5)).unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("h = 0.5 (2 segments per side) is too coarse for the torus"),
        "{text}"
    );
    assert!(
        text.contains("the largest h that works is 1/3 = 0.333"),
        "{text}"
    );
    // The message names the first defect found (which one depends on the mesher).
    let SurfaceError::TooCoarse { defect, .. } = &err else {
        panic!("{err:?}")
    };
    assert!(text.contains(&defect.to_string()), "{text}");
    assert!(
        !matches!(defect, SimplicialDefect::DuplicateFace { .. }) || text.contains("same three")
    );
}

#[test]
fn invalid_h_is_refused() {
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-4] {
        let err = surface::build(SurfaceKind::Disk, &SurfaceOptions::default().h(h)).unwrap_err();
        assert!(matches!(err, SurfaceError::InvalidH { .. }), "{h}: {err:?}");
    }
}

/// The square as one fan from its centre over all 4n boundary segments: a
/// valid triangulation meeting the contract, but the centre is joined to
/// both (0,y) and (1,y), a double edge on the cylinder at every resolution.
struct CentreFan;

impl SquareMesher for CentreFan {
    fn name(&self) -> &'static str {
        "centre fan"
    }
    fn mesh_square(&self, n: u32) -> Result<SquareMesh, SurfaceError> {
        let nf = f64::from(n);
        let t = |k: u32| f64::from(k) / nf;
        let mut points = vec![DVec2::splat(0.5)];
        // The boundary anticlockwise from (0,0).
        points.extend((0..n).map(|k| DVec2::new(t(k), 0.0)));
        points.extend((0..n).map(|k| DVec2::new(1.0, t(k))));
        points.extend((0..n).map(|k| DVec2::new(t(n - k), 1.0)));
        points.extend((0..n).map(|k| DVec2::new(0.0, t(n - k))));
        let m = 4 * n;
        let triangles = (0..m).map(|i| [0, 1 + i, 1 + (i + 1) % m]).collect();
        Ok(SquareMesh {
            n,
            points,
            triangles,
        })
    }
}

#[test]
fn a_mesh_no_resolution_fixes_is_refused_without_a_suggestion() {
    let opts = |h| SurfaceOptions::default().h(h);
    let coarse = surface::build_with(SurfaceKind::Cylinder, &opts(0.1), &CentreFan).unwrap_err();
    assert!(
        matches!(
            coarse,
            SurfaceError::TooCoarse {
                suggestion: None,
                n: 10,
                ..
            }
        ),
        "{coarse:?}"
    );
    assert!(
        coarse
            .to_string()
            .contains("no h down to 1/74 works either"),
        "{coarse}"
    );
    // Fine enough that coarseness is not the explanation: no scan, a different error.
    let fine = surface::build_with(SurfaceKind::Cylinder, &opts(0.01), &CentreFan).unwrap_err();
    assert!(
        matches!(
            fine,
            SurfaceError::NotSimplicial {
                n: 100,
                defect: SimplicialDefect::DoubleEdge { .. },
                ..
            }
        ),
        "{fine:?}"
    );
    // The same mesh is a fine disk.
    let disk = surface::build_with(SurfaceKind::Disk, &opts(0.1), &CentreFan).unwrap();
    assert_eq!(disk.mesh.euler_characteristic(), 1);
}

/// A square mesh with a node no triangle uses (the fan from (0,0) skips the
/// bottom side's inner nodes): refused by the contract check.
struct HangingNodes;

impl SquareMesher for HangingNodes {
    fn name(&self) -> &'static str {
        "hanging nodes"
    }
    fn mesh_square(&self, n: u32) -> Result<SquareMesh, SurfaceError> {
        let mut sq = CentreFan.mesh_square(n)?;
        // Merge the bottom side's triangles into one from the centre to (0,0)–(1,0).
        sq.triangles.retain(|t| t[1] > n);
        sq.triangles.push([0, 1, n + 1]);
        Ok(sq)
    }
}

#[test]
fn a_mesh_with_hanging_side_nodes_breaks_the_contract() {
    let err = surface::build_with(
        SurfaceKind::Torus,
        &SurfaceOptions::default().h(0.25),
        &HangingNodes,
    )
    .unwrap_err();
    assert!(matches!(err, SurfaceError::NotConforming { .. }), "{err:?}");
    assert!(err.to_string().contains("(0, 0)"), "{err}");
}
