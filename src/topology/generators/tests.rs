//! Generators on small complexes: counts, closedness, orders.

use super::*;
use crate::topology::homology::chain::side_sign;
use crate::topology::homology::tests::RP2_6;
use glam::DVec3;

fn triangles(n: usize, t: &[[u32; 3]]) -> Mesh {
    Mesh::from_triangles(vec![DVec3::ZERO; n], t).unwrap()
}

/// The boundary of an integer 1-chain, per vertex.
fn boundary(mesh: &Mesh, chain: &[(EdgeId, i64)]) -> Vec<i64> {
    let mut b = vec![0; mesh.n_vertices()];
    for &(e, c) in chain {
        let (u, v) = mesh.edge_vertices(e);
        b[u.min(v).index()] -= c;
        b[u.max(v).index()] += c;
    }
    b
}

#[test]
fn rp2_has_one_cycle_of_order_two() {
    let m = triangles(6, &RP2_6);
    let g = generators(&m).unwrap();
    assert_eq!(g.method, GeneratorMethod::TreeCotreeAndExact);
    assert_eq!(g.z2.len(), 1);
    assert_eq!(g.z.len(), 1);
    assert_eq!(g.z[0].order, 2);
    assert!(boundary(&m, &g.z[0].chain).iter().all(|&x| x == 0));
    assert_eq!(g.h2.z2.len(), 1, "RP² is closed: a class over Z/2");
    assert_eq!(g.h2.z2[0].faces.len(), 10);
    assert!(g.h2.z.is_empty(), "and none over Z");
}

#[test]
fn a_disk_has_nothing_and_an_open_annulus_one_cycle() {
    let disk = triangles(3, &[[0, 1, 2]]);
    let g = generators(&disk).unwrap();
    assert!(g.z2.is_empty() && g.z.is_empty() && g.h2 == H2Basis::default());
    // A triangulated annulus: outer 0,1,2, inner 3,4,5.
    let annulus = triangles(
        6,
        &[
            [0, 1, 4],
            [0, 4, 3],
            [1, 2, 5],
            [1, 5, 4],
            [2, 0, 3],
            [2, 3, 5],
        ],
    );
    let g = generators(&annulus).unwrap();
    assert_eq!(g.method, GeneratorMethod::TreeCotree);
    assert_eq!((g.z2.len(), g.z.len()), (1, 1));
    assert_eq!(g.z[0].order, 0);
    assert!(boundary(&annulus, &g.z[0].chain).iter().all(|&x| x == 0));
}

fn polygons(n: usize, faces: &[&[u32]]) -> Mesh {
    let mut list = crate::FaceList::new();
    faces.iter().for_each(|f| list.push(f));
    Mesh::from_faces(vec![DVec3::ZERO; n], &list).unwrap()
}

/// ∂₂ of a face chain, per edge.
fn face_boundary(mesh: &Mesh, chain: &[(FaceId, i64)]) -> Vec<i64> {
    let mut b = vec![0; mesh.n_edges()];
    for &(f, c) in chain {
        for h in mesh.face_halfedges(f) {
            b[mesh.edge(h).index()] += c * side_sign(mesh, h);
        }
    }
    b
}

/// Rank over GF(2) of face sets (fewer than 128 faces), by elimination on bit masks.
fn rank_mod_2(cycles: &[FaceCycle]) -> usize {
    let mut rows: Vec<u128> = cycles
        .iter()
        .map(|c| {
            c.faces
                .iter()
                .filter(|t| t.1 % 2 != 0)
                .fold(0, |m, t| m ^ (1u128 << t.0.index()))
        })
        .collect();
    let mut rank = 0;
    for bit in 0..128 {
        let Some(p) = (rank..rows.len()).find(|&i| rows[i] >> bit & 1 == 1) else {
            continue;
        };
        rows.swap(rank, p);
        let pivot = rows[rank];
        rows.iter_mut()
            .skip(rank + 1)
            .filter(|r| **r >> bit & 1 == 1)
            .for_each(|r| *r ^= pivot);
        rank += 1;
    }
    rank
}

/// H₂'s basis: `b2` classes over Z and `b2_mod_2` over Z/2, each a cycle
/// (over Z, resp. mod 2), each independent mod 2.
fn assert_h2(mesh: &Mesh, b2: usize, b2_mod_2: usize) -> Generators {
    let g = generators(mesh).unwrap();
    assert_eq!((g.h2.z.len(), g.h2.z2.len()), (b2, b2_mod_2), "{:?}", g.h2);
    for c in &g.h2.z {
        assert!(
            face_boundary(mesh, &c.faces).iter().all(|&x| x == 0),
            "{c:?}"
        );
    }
    for c in &g.h2.z2 {
        assert!(c.faces.iter().all(|t| t.1 == 1), "{c:?}");
        assert!(
            face_boundary(mesh, &c.faces).iter().all(|x| x % 2 == 0),
            "{c:?}"
        );
    }
    assert_eq!(rank_mod_2(&g.h2.z), b2, "Z classes independent mod 2");
    assert_eq!(rank_mod_2(&g.h2.z2), b2_mod_2);
    g
}

/// The boundary of the tetrahedron on `v`, as four triangles.
fn tetrahedron(v: [u32; 4]) -> [[u32; 3]; 4] {
    let [a, b, c, d] = v;
    [[a, c, b], [a, b, d], [b, c, d], [c, a, d]]
}

#[test]
fn two_spheres_on_a_vertex_or_an_edge_have_two_classes() {
    for second in [[0, 4, 5, 6], [0, 1, 5, 6]] {
        let t: Vec<[u32; 3]> = [tetrahedron([0, 1, 2, 3]), tetrahedron(second)].concat();
        let g = assert_h2(&triangles(7, &t), 2, 2);
        assert_eq!(g.method, GeneratorMethod::Exact);
        assert!(g.h2.z.iter().all(|c| c.component == 0));
    }
}

#[test]
fn three_disks_on_one_circle_have_rank_two() {
    // The circle 0-1-2 coned off to 3, 4 and 5: H₂ = Z².
    let t: Vec<[u32; 3]> = (3..6)
        .flat_map(|a| [[0, 1, a], [1, 2, a], [2, 0, a]])
        .collect();
    assert_h2(&triangles(6, &t), 2, 2);
}

#[test]
fn a_double_wrap_has_a_class_mod_2_only_and_coefficients_follow_degrees() {
    // ∂ = 2·(circle): H₂ = 0 over Z, Z/2 over Z/2.
    assert_h2(&polygons(3, &[&[0, 1, 2, 0, 1, 2]]), 0, 1);
    // With a disk on the same circle: the integer class is wrap − 2·disk.
    let g = assert_h2(&polygons(3, &[&[0, 1, 2, 0, 1, 2], &[0, 1, 2]]), 1, 1);
    let mut coefficients: Vec<i64> = g.h2.z[0].faces.iter().map(|t| t.1.abs()).collect();
    coefficients.sort_unstable();
    assert_eq!(coefficients, [1, 2]);
    // Three wraps: nothing over Z or Z/2.
    assert_h2(&polygons(3, &[&[0, 1, 2, 0, 1, 2, 0, 1, 2]]), 0, 0);
}

#[test]
fn separate_components_keep_their_own_classes() {
    // A sphere, a pinched pair of spheres, and a disk: three classes, in
    // component order.
    let mut t: Vec<[u32; 3]> = tetrahedron([0, 1, 2, 3]).to_vec();
    t.extend(tetrahedron([4, 5, 6, 7]));
    t.extend(tetrahedron([4, 8, 9, 10]));
    t.push([11, 12, 13]);
    let g = assert_h2(&triangles(14, &t), 3, 3);
    let components: Vec<usize> = g.h2.z.iter().map(|c| c.component).collect();
    assert_eq!(components[0], 0);
    assert!(components[1..]
        .iter()
        .all(|&c| c == components[1] && c != 0));
}
