use std::collections::BTreeSet;

use glam::DVec3;
use proptest::prelude::*;

use super::fixtures::{self, grid_triangles};
use super::*;

fn assert_valid(mesh: &Mesh) {
    let report = mesh.validate();
    assert!(report.is_ok(), "{report}");
}

#[test]
fn every_fixture_holds_its_counts_and_every_face() {
    for fx in fixtures::all() {
        let mesh = fx.build();
        assert_valid(&mesh);
        let e = &fx.expected;
        let got = (
            mesh.n_vertices(),
            mesh.n_edges(),
            mesh.n_faces(),
            mesh.boundary_loops().len(),
            mesh.euler_characteristic(),
        );
        assert_eq!(got, (e.v, e.e, e.f, e.boundary_loops, e.chi), "{}", fx.name);
        assert_eq!(
            mesh.to_face_list(),
            fx.faces,
            "{}: faces read back differ",
            fx.name
        );
    }
}

#[test]
fn cube_is_six_quads_with_three_neighbours_per_corner() {
    let mesh = fixtures::cube().build();
    assert!(mesh.faces().all(|f| mesh.face_degree(f) == 4));
    for v in mesh.vertices() {
        assert_eq!(mesh.outgoing(v).count(), 3, "{v}");
        assert!(!mesh.is_boundary_vertex(v));
    }
    assert!(mesh.problems().is_clean());
}

#[test]
fn grid_interior_vertex_has_six_neighbours_and_boundary_vertex_starts_at_the_gap() {
    let mesh = fixtures::square_grid().build();
    // Vertex (1,1) of the 4×3 grid is interior.
    let interior = VertexId::new(6);
    let ring: BTreeSet<u32> = mesh.neighbours(interior).map(|v| v.raw()).collect();
    assert_eq!(ring, BTreeSet::from([0, 1, 5, 7, 11, 12]));
    // Vertex (2,0) is on the bottom side: its anchor is the boundary half-edge
    // and the walk visits the gap plus three face corners.
    let b = VertexId::new(2);
    let out: Vec<HalfEdgeId> = mesh.outgoing(b).collect();
    assert!(mesh.face(out[0]).is_none());
    assert_eq!(out.len(), 4);
    assert!(out.iter().all(|&h| mesh.origin(h) == b));
}

#[test]
fn mobius_strip_keeps_every_face_with_flipped_seam() {
    let mesh = fixtures::mobius_strip().build();
    assert_valid(&mesh);
    let flipped = mesh
        .edges()
        .filter(|&e| mesh.is_twin_flipped(mesh.edge_halfedge(e)))
        .count();
    assert!(
        flipped > 0,
        "the twisted seam must be stored as a flipped twin"
    );
    // The seam is the one interior edge whose faces run the same way.
    assert_eq!(mesh.problems().inconsistently_oriented_edges.len(), 1);
    // One boundary loop through all six vertices (the band's single edge).
    let loops = mesh.boundary_loops();
    let on_loop: BTreeSet<VertexId> = loops[0].halfedges.iter().map(|&h| mesh.origin(h)).collect();
    assert_eq!(on_loop.len(), 6);
    // Circulating any vertex crosses the seam and visits all its corners.
    for v in mesh.vertices() {
        let corners = mesh
            .halfedges()
            .filter(|&h| mesh.face(h).is_some() && mesh.origin(h) == v)
            .count();
        let reached = mesh.outgoing(v).filter(|&h| mesh.face(h).is_some()).count();
        assert_eq!(reached, corners, "{v}");
    }
    assert!(mesh.problems().non_manifold_vertices.is_empty());
}

#[test]
fn book_keeps_three_pages_on_one_spine() {
    let mesh = fixtures::book().build();
    let problems = mesh.problems();
    assert_eq!(problems.non_manifold_edges.len(), 1);
    let spine = problems.non_manifold_edges[0];
    assert_eq!(
        mesh.edge_vertices(spine),
        (VertexId::new(0), VertexId::new(1))
    );
    assert_eq!(mesh.edge_face_count(spine), 3);
    assert_eq!(mesh.edge_sides(spine).len(), 3);
    assert_eq!(
        problems.non_manifold_vertices,
        vec![VertexId::new(0), VertexId::new(1)]
    );
    assert!(mesh.halfedges().filter(|&h| mesh.is_cut(h)).count() == 3);
}

#[test]
fn pinched_cones_report_their_apex() {
    let mesh = fixtures::pinched_cones().build();
    let problems = mesh.problems();
    assert_eq!(problems.non_manifold_vertices, vec![VertexId::new(0)]);
    assert!(problems.non_manifold_edges.is_empty());
}

#[test]
fn degenerate_duplicate_and_isolated_are_reported_not_dropped() {
    let positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ONE];
    let mut faces = FaceList::new();
    faces.push(&[0, 1, 2]);
    faces.push(&[1, 2, 0]);
    faces.push(&[0, 0, 1]);
    let mesh = Mesh::from_faces(positions, &faces).unwrap();
    assert_valid(&mesh);
    assert_eq!(mesh.n_faces(), 3);
    let p = mesh.problems();
    assert_eq!(p.degenerate_faces, vec![FaceId::new(2)]);
    assert_eq!(
        p.duplicate_faces,
        vec![DuplicateFace {
            face: FaceId::new(1),
            same_as: FaceId::new(0)
        }]
    );
    assert_eq!(p.isolated_vertices, vec![VertexId::new(3)]);
    assert_eq!(mesh.to_face_list(), faces);
}

#[test]
fn inconsistent_winding_is_a_flipped_twin() {
    // Two triangles on edge 1–2, the second wound the same way along it.
    let positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ONE];
    let mesh = Mesh::from_triangles(positions, &[[0, 1, 2], [1, 2, 3]]).unwrap();
    assert_valid(&mesh);
    assert_eq!(mesh.problems().inconsistently_oriented_edges.len(), 1);
    assert_eq!(mesh.boundary_loops().len(), 1);
}

#[test]
fn bad_indices_are_errors() {
    let err = Mesh::from_triangles(vec![DVec3::ZERO; 3], &[[0, 1, 3]]).unwrap_err();
    assert_eq!(
        err,
        BuildError::IndexOutOfRange {
            face: 0,
            corner: 2,
            index: 3,
            vertices: 3
        }
    );
    let empty = FaceList::from_parts(vec![0, 0], vec![]).unwrap();
    assert_eq!(
        Mesh::from_faces(vec![], &empty).unwrap_err(),
        BuildError::EmptyFace { face: 0 }
    );
    // The first bad face in order is the one reported, whatever its degree.
    let faces = FaceList::from_parts(vec![0, 3, 8, 8], vec![0, 1, 2, 0, 1, 2, 9, 3]).unwrap();
    assert_eq!(
        Mesh::from_faces(vec![DVec3::ZERO; 4], &faces).unwrap_err(),
        BuildError::IndexOutOfRange {
            face: 1,
            corner: 3,
            index: 9,
            vertices: 4
        }
    );
    let faces = FaceList::from_parts(vec![0, 0, 2], vec![0, 7]).unwrap();
    assert_eq!(
        Mesh::from_faces(vec![DVec3::ZERO; 4], &faces).unwrap_err(),
        BuildError::EmptyFace { face: 0 }
    );
}

fn grid_positions(n: u32, m: u32) -> Vec<DVec3> {
    (0..=m)
        .flat_map(|j| (0..=n).map(move |i| DVec3::new(i as f64, j as f64, 0.)))
        .collect()
}

#[test]
fn incremental_grid_matches_bulk_build() {
    let (n, m) = (5, 4);
    let tris = grid_triangles(n, m);
    let mut mesh = Mesh::new();
    for p in grid_positions(n, m) {
        mesh.add_vertex(p);
    }
    // Add in an order that creates and then closes separate patches.
    let mut order: Vec<usize> = (0..tris.len()).step_by(3).collect();
    order.extend((1..tris.len()).step_by(3));
    order.extend((2..tris.len()).step_by(3));
    for &t in &order {
        let vs = tris[t].map(|i| VertexId::new(i as usize));
        mesh.add_face(&vs)
            .unwrap_or_else(|e| panic!("triangle {t}: {e}"));
        assert_valid(&mesh);
    }
    let bulk = Mesh::from_triangles(grid_positions(n, m), &tris).unwrap();
    assert_eq!(
        (mesh.n_vertices(), mesh.n_edges(), mesh.n_faces()),
        (bulk.n_vertices(), bulk.n_edges(), bulk.n_faces())
    );
    assert_eq!(mesh.boundary_loops().len(), 1);
    assert!(mesh.problems().is_clean());
}

#[test]
fn incremental_rejects_what_would_break_the_manifold() {
    let mut mesh = Mesh::new();
    let v: Vec<VertexId> = (0..4)
        .map(|i| mesh.add_vertex(DVec3::new(i as f64, (i % 2) as f64, 0.)))
        .collect();
    mesh.add_face(&[v[0], v[1], v[2]]).unwrap();
    assert_eq!(
        mesh.add_face(&[v[0], v[1], v[3]]),
        Err(AddFaceError::ComplexEdge(v[0], v[1]))
    );
    assert_eq!(
        mesh.add_face(&[v[0], v[1]]),
        Err(AddFaceError::TooFewVertices(2))
    );
    assert_eq!(
        mesh.add_face(&[v[0], v[3], v[0]]),
        Err(AddFaceError::RepeatedVertex(v[0]))
    );
    assert_valid(&mesh);
    assert_eq!(mesh.n_faces(), 1);
}

/// Faces meeting at one vertex first pinch it (two gaps on one loop), then
/// a face filling between them re-links the patches into one fan.
#[test]
fn incremental_pinch_then_fill_relinks_patches() {
    let mut mesh = Mesh::new();
    let angles = [0.0f64, 1.0, 2.0, 3.0, 4.0, 5.0];
    let centre = mesh.add_vertex(DVec3::ZERO);
    let ring: Vec<VertexId> = angles
        .iter()
        .map(|a| mesh.add_vertex(DVec3::new(a.cos(), a.sin(), 0.)))
        .collect();
    mesh.add_face(&[centre, ring[0], ring[1]]).unwrap();
    mesh.add_face(&[centre, ring[2], ring[3]]).unwrap();
    assert_valid(&mesh);
    assert_eq!(mesh.problems().non_manifold_vertices, vec![centre]);
    assert_eq!(
        mesh.boundary_loops().len(),
        1,
        "the pinch is one loop through the centre twice"
    );
    // A third triangle into a chosen gap at the centre.
    let gap = mesh
        .outgoing(centre)
        .find(|&h| mesh.face(h).is_none() && mesh.dest(h) == ring[3]);
    assert!(gap.is_some());
    mesh.add_face_in_gaps(&[centre, ring[4], ring[5]], &[gap])
        .unwrap();
    assert_valid(&mesh);
    // Fill the wedges between them: each shares two existing sides.
    mesh.add_face(&[centre, ring[1], ring[2]]).unwrap();
    assert_valid(&mesh);
    mesh.add_face(&[centre, ring[3], ring[4]]).unwrap();
    assert_valid(&mesh);
    assert!(mesh.problems().is_clean(), "{:?}", mesh.problems());
    assert_eq!(mesh.boundary_loops().len(), 1);
    // Five face corners and the one remaining gap.
    assert_eq!(mesh.neighbours(centre).count(), 6);
}

/// A lone triangle touching a strip at one vertex: the fans there are
/// chained so that on an oriented mesh no free half-edge needs the flip bit.
#[test]
fn pinched_fans_on_an_oriented_mesh_keep_free_halfedges_opposite() {
    let tris = [
        [0, 1, 19],
        [19, 1, 20],
        [1, 2, 20],
        [20, 2, 21],
        [2, 3, 21],
        [21, 3, 22],
        [3, 4, 22],
        [4, 5, 6],
    ];
    let mesh = Mesh::from_triangles(vec![DVec3::ZERO; 23], &tris).unwrap();
    assert_valid(&mesh);
    let flipped: Vec<HalfEdgeId> = mesh
        .halfedges()
        .filter(|&h| mesh.is_twin_flipped(h))
        .collect();
    assert!(flipped.is_empty(), "flipped free half-edges: {flipped:?}");
    assert_eq!(
        mesh.problems().non_manifold_vertices,
        vec![VertexId::new(4)]
    );
}

fn arb_faces() -> impl Strategy<Value = (usize, Vec<Vec<u32>>)> {
    (1usize..12).prop_flat_map(|nv| {
        let face = prop::collection::vec(0..nv as u32, 1..6);
        (Just(nv), prop::collection::vec(face, 0..20))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Any face list at all — degenerate, duplicated, non-manifold — builds a
    /// valid structure that gives the same faces back.
    #[test]
    fn bulk_build_is_valid_and_faithful((nv, list) in arb_faces()) {
        let mut faces = FaceList::new();
        for f in &list {
            faces.push(f);
        }
        let mesh = Mesh::from_faces(vec![DVec3::ZERO; nv], &faces).unwrap();
        let report = mesh.validate();
        prop_assert!(report.is_ok(), "{}", report);
        prop_assert_eq!(mesh.to_face_list(), faces);
        // Every distinct vertex pair used by a side is exactly one edge.
        let pairs: BTreeSet<(u32, u32)> = list.iter().flat_map(|f| (0..f.len()).map(move |i| {
            let (a, b) = (f[i], f[(i + 1) % f.len()]);
            (a.min(b), a.max(b))
        })).collect();
        prop_assert_eq!(mesh.n_edges(), pairs.len());
        let _ = mesh.problems();
        for v in mesh.vertices() {
            prop_assert!(mesh.outgoing(v).all(|h| mesh.origin(h) == v));
        }
    }
}

/// The book's spine 0–1 is cut open: each page's side has its own free cut
/// half-edge. A face along one of them would give a cut half-edge a face
/// while the spine still lists it as free.
#[test]
fn add_face_refuses_a_side_along_a_cut_halfedge() {
    let mut mesh = fixtures::book().build();
    let v5 = mesh.add_vertex(DVec3::new(0., -1., 0.));
    let before = mesh.clone();
    let (v0, v1) = (VertexId::new(0), VertexId::new(1));
    assert_eq!(
        mesh.add_face(&[v1, v0, v5]),
        Err(AddFaceError::NonManifoldEdge(v1, v0))
    );
    assert_eq!(mesh, before, "a refused face must leave the mesh unchanged");
    assert_valid(&mesh);
}

/// Two closed fans round vertex 0 share the edge 0–1 (four faces on it, so
/// it is cut): vertex 0's only free half-edges are cuts, and it lies on no
/// boundary of the complex; vertex 1 does (edge 1–2 has one face).
#[test]
fn a_vertex_whose_only_free_halfedges_are_cuts_is_not_boundary() {
    let tris = [
        [0, 1, 2],
        [0, 2, 3],
        [0, 3, 1],
        [0, 1, 4],
        [0, 4, 5],
        [0, 5, 1],
    ];
    let mesh = Mesh::from_triangles(vec![DVec3::ZERO; 6], &tris).unwrap();
    assert_valid(&mesh);
    let e01 = mesh
        .find_halfedge(VertexId::new(0), VertexId::new(1))
        .unwrap();
    assert!(mesh.is_non_manifold_edge(mesh.edge(e01)));
    assert!(!mesh.is_boundary_vertex(VertexId::new(0)));
    for v in 1..6 {
        assert!(mesh.is_boundary_vertex(VertexId::new(v)), "v{v}");
    }
}

/// A bulk-built mesh (any small face list, non-manifold ones included)
/// grown by random `add_face` calls.
fn arb_grown() -> impl Strategy<Value = (usize, Vec<Vec<u32>>, Vec<Vec<u32>>)> {
    (3usize..10).prop_flat_map(|nv| {
        let face = prop::collection::vec(0..nv as u32, 3..5);
        (
            Just(nv),
            prop::collection::vec(face.clone(), 0..12),
            prop::collection::vec(face, 1..12),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Every `add_face` on a bulk-built mesh either keeps it valid or is
    /// refused and leaves it exactly as it was.
    #[test]
    fn add_face_after_bulk_build_keeps_the_mesh_valid((nv, bulk, added) in arb_grown()) {
        let mut faces = FaceList::new();
        for f in &bulk {
            faces.push(f);
        }
        let mut mesh = Mesh::from_faces(vec![DVec3::ZERO; nv], &faces).unwrap();
        for f in &added {
            let ids: Vec<VertexId> = f.iter().map(|&v| VertexId::new(v as usize)).collect();
            let before = mesh.clone();
            match mesh.add_face(&ids) {
                Ok(_) => {
                    let report = mesh.validate();
                    prop_assert!(report.is_ok(), "after adding {:?}: {}", f, report);
                    prop_assert_eq!(mesh.n_faces(), before.n_faces() + 1);
                }
                Err(_) => prop_assert!(mesh == before, "refusing {:?} changed the mesh", f),
            }
        }
    }
}
