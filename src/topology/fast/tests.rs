//! The fast path against the general one on hand-made complexes; the
//! random differential test is tests/it/topology_fast.rs.

use super::*;
use crate::topology::report;
use crate::Mesh;
use glam::DVec3;

fn both(n: usize, faces: &[[u32; 3]]) -> (Option<TopologyReport>, TopologyReport) {
    let list = FaceList::from_triangles(faces);
    let mesh = Mesh::from_faces(vec![DVec3::ZERO; n], &list).unwrap();
    (report_triangles(n, &list, |_, _| {}), report(&mesh))
}

#[test]
fn a_tetrahedron_with_one_face_flipped_and_a_point() {
    let (fast, general) = both(5, &[[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 2, 3]]);
    assert_eq!(fast, Some(general.clone()));
    assert!(!general.consistently_oriented);
    assert_eq!(general.isolated_vertices, 1);
}

#[test]
fn pinched_vertices_and_duplicates_fall_back() {
    // Two triangles sharing vertex 0 only; the same triangle twice.
    for (n, faces) in [
        (5, vec![[0, 1, 2], [0, 3, 4]]),
        (3, vec![[0, 1, 2], [0, 2, 1]]),
        (4, vec![[0, 1, 2], [0, 1, 3], [1, 0, 3]]),
    ] {
        let (fast, general) = both(n, &faces);
        assert_eq!(fast, None, "{faces:?}");
        assert!(!general.manifold);
    }
}

#[test]
fn edges_are_visited_once_in_order() {
    let mut seen = Vec::new();
    let list = FaceList::from_triangles(&[[2, 1, 0], [1, 2, 3]]);
    let r = report_triangles(4, &list, |a, b| seen.push((a, b))).unwrap();
    assert_eq!(seen, [(0, 1), (0, 2), (1, 2), (1, 3), (2, 3)]);
    assert_eq!(
        (r.boundary_edges, r.boundary_loops, r.euler_characteristic),
        (4, 1, 1)
    );
}
