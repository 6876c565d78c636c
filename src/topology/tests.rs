//! The report on small hand-made complexes; the ground-truth surfaces at
//! many resolutions are in tests/it/topology_surfaces.rs.

use glam::DVec3;

use super::*;
use crate::{FaceList, Mesh};

fn mesh(n_vertices: usize, faces: &[&[u32]]) -> Mesh {
    let mut list = FaceList::new();
    for f in faces {
        list.push(f);
    }
    Mesh::from_faces(vec![DVec3::ZERO; n_vertices], &list).unwrap()
}

fn seven_vertex_torus() -> Vec<Vec<u32>> {
    (0..7u32)
        .flat_map(|i| {
            [
                vec![i, (i + 1) % 7, (i + 3) % 7],
                vec![i, (i + 3) % 7, (i + 2) % 7],
            ]
        })
        .collect()
}

fn from_vecs(n: usize, faces: &[Vec<u32>]) -> Mesh {
    let refs: Vec<&[u32]> = faces.iter().map(|f| f.as_slice()).collect();
    mesh(n, &refs)
}

#[test]
fn tetrahedron_is_a_sphere() {
    let m = mesh(4, &[&[0, 2, 1], &[0, 1, 3], &[1, 2, 3], &[0, 3, 2]]);
    let r = report(&m);
    assert!(r.manifold);
    assert_eq!(r.orientable, Some(true));
    assert!(r.consistently_oriented);
    assert_eq!(r.genus, Some(0));
    assert_eq!(r.crosscaps, None);
    assert_eq!(r.surface, Some(vec!["sphere".to_string()]));
    assert_eq!(r.homology_z, ["Z", "0", "Z"]);
    assert_eq!(r.homology_method, HomologyMethod::ClosedForm);
}

#[test]
fn seven_vertex_torus_has_genus_one() {
    let m = from_vecs(7, &seven_vertex_torus());
    let r = report(&m);
    assert_eq!((r.vertices, r.edges, r.faces), (7, 21, 14));
    assert_eq!(r.surface, Some(vec!["torus".to_string()]));
    assert_eq!(r.genus, Some(1));
    assert_eq!(r.betti_z2, [1, 2, 1]);
    assert_eq!(r.homology_z, ["Z", "Z^2", "Z"]);
}

#[test]
fn badly_wound_torus_is_orientable_but_not_consistently_oriented() {
    let mut faces = seven_vertex_torus();
    faces[3].reverse();
    faces[8].reverse();
    let r = report(&from_vecs(7, &faces));
    assert_eq!(r.orientable, Some(true));
    assert!(!r.consistently_oriented);
    assert_eq!(r.surface, Some(vec!["torus".to_string()]));
}

#[test]
fn six_vertex_rp2() {
    let faces: Vec<Vec<u32>> = homology::tests::RP2_6.iter().map(|t| t.to_vec()).collect();
    let r = report(&from_vecs(6, &faces));
    assert_eq!(r.euler_characteristic, 1);
    assert_eq!(r.orientable, Some(false));
    assert!(!r.consistently_oriented);
    assert_eq!(r.genus, None);
    assert_eq!(r.crosscaps, Some(1));
    assert_eq!(r.surface, Some(vec!["projective plane".to_string()]));
    assert_eq!(r.homology_z, ["Z", "Z/2", "0"]);
    assert_eq!(r.betti_z2, [1, 1, 1]);
    assert_eq!(r.betti_q, [1, 0, 0]);
    assert_eq!(r.betti_z3, [1, 0, 0]);
}

#[test]
fn a_book_is_not_a_manifold_and_goes_exact() {
    let r = report(&mesh(5, &[&[0, 1, 2], &[1, 0, 3], &[0, 1, 4]]));
    assert!(!r.manifold);
    assert_eq!(r.non_manifold_edges, 1);
    assert_eq!(r.orientable, None);
    assert_eq!(r.surface, None);
    assert_eq!(r.homology_method, HomologyMethod::Exact);
    assert_eq!(r.homology_z, ["Z", "0", "0"]);
    assert_eq!(r.boundary_edges, 6);
}

#[test]
fn isolated_vertex_breaks_manifoldness_but_keeps_closed_forms() {
    let r = report(&mesh(5, &[&[0, 2, 1], &[0, 1, 3], &[1, 2, 3], &[0, 3, 2]]));
    assert!(!r.manifold);
    assert_eq!(r.isolated_vertices, 1);
    assert_eq!(r.components, 2);
    assert_eq!(r.euler_characteristic, 3);
    assert_eq!(r.homology_z, ["Z^2", "0", "Z"]);
    assert_eq!(r.homology_method, HomologyMethod::ClosedForm);
    assert_eq!(r.surface, None);
}

#[test]
fn closed_forms_and_exact_agree_on_these() {
    let meshes = [
        from_vecs(7, &seven_vertex_torus()),
        from_vecs(
            6,
            &homology::tests::RP2_6
                .iter()
                .map(|t| t.to_vec())
                .collect::<Vec<_>>(),
        ),
        mesh(5, &[&[0, 2, 1], &[0, 1, 3], &[1, 2, 3], &[0, 3, 2]]),
        mesh(4, &[&[0, 1, 2], &[0, 2, 3]]),
    ];
    for m in &meshes {
        let (a, b) = (report(m), report_exact(m));
        assert_eq!(a.homology_method, HomologyMethod::ClosedForm);
        assert_eq!(b.homology_method, HomologyMethod::Exact);
        assert_eq!(
            TopologyReport {
                homology_method: HomologyMethod::Exact,
                ..a
            },
            b
        );
    }
}
