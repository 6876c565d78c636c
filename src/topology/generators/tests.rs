//! Generators on small complexes: counts, closedness, orders.

use super::*;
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
    assert_eq!(g.h2.len(), 1, "RP² is closed: a class over Z/2");
    assert_eq!(g.h2[0].oriented, None, "and none over Z");
}

#[test]
fn a_disk_has_nothing_and_an_open_annulus_one_cycle() {
    let disk = triangles(3, &[[0, 1, 2]]);
    let g = generators(&disk).unwrap();
    assert!(g.z2.is_empty() && g.z.is_empty() && g.h2.is_empty());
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
