//! The exact path against hand-computed complexes and independent field
//! eliminations of the unreduced complex.

use super::*;
use crate::Mesh;
use glam::DVec3;

fn mesh(n_vertices: usize, faces: &[&[u32]]) -> Mesh {
    let mut list = crate::FaceList::new();
    for f in faces {
        list.push(f);
    }
    Mesh::from_faces(vec![DVec3::ZERO; n_vertices], &list).unwrap()
}

fn exact_strings(m: &Mesh) -> [String; 3] {
    exact(m, &Components::of(m)).unwrap().to_strings()
}

/// The 6-vertex RP² (half an icosahedron with antipodes identified).
pub(crate) const RP2_6: [[u32; 3]; 10] = [
    [0, 1, 2],
    [0, 2, 3],
    [0, 3, 4],
    [0, 4, 5],
    [0, 5, 1],
    [1, 2, 4],
    [2, 3, 5],
    [3, 4, 1],
    [4, 5, 2],
    [5, 1, 3],
];

fn triangles(n: usize, t: &[[u32; 3]]) -> Mesh {
    Mesh::from_triangles(vec![DVec3::ZERO; n], t).unwrap()
}

#[test]
fn rp2_has_two_torsion() {
    let m = triangles(6, &RP2_6);
    assert_eq!(m.euler_characteristic(), 1);
    assert_eq!(exact_strings(&m), ["Z", "Z/2", "0"]);
    assert_eq!(betti_over_field::<2>(&m), [1, 1, 1]);
    assert_eq!(betti_over_field::<3>(&m), [1, 0, 0]);
}

#[test]
fn a_book_of_three_pages_is_contractible() {
    let m = mesh(5, &[&[0, 1, 2], &[1, 0, 3], &[0, 1, 4]]);
    assert_eq!(exact_strings(&m), ["Z", "0", "0"]);
}

#[test]
fn three_disks_on_one_circle_give_rank_two_h2() {
    // Three triangles on the same 3 vertices: one circle, three 2-cells.
    let m = mesh(3, &[&[0, 1, 2], &[0, 1, 2], &[2, 1, 0]]);
    assert_eq!(exact_strings(&m), ["Z", "0", "Z^2"]);
}

#[test]
fn a_dunce_hat_style_triple_wrap_gives_z3() {
    // A degenerate "triangle" wrapping the loop a→b→a→b→a→b… is not
    // storable; instead take one hexagon whose boundary runs round the
    // triangle 0-1-2 twice: ∂ = 2·(circle), so H1 = Z/2, like RP².
    let m = mesh(3, &[&[0, 1, 2, 0, 1, 2]]);
    assert_eq!(exact_strings(&m), ["Z", "Z/2", "0"]);
    let m3 = mesh(3, &[&[0, 1, 2, 0, 1, 2, 0, 1, 2]]);
    assert_eq!(exact_strings(&m3), ["Z", "Z/3", "0"]);
    assert_eq!(betti_over_field::<3>(&m3), [1, 1, 1]);
    assert_eq!(betti_over_field::<2>(&m3), [1, 0, 0]);
}

#[test]
fn isolated_vertices_and_loops() {
    // A degenerate face [0, 0, 1]: a loop at 0 plus a doubled edge 0-1,
    // boundary = the loop. Plus isolated vertex 2.
    let m = mesh(3, &[&[0, 0, 1]]);
    assert_eq!(exact_strings(&m), ["Z^2", "0", "0"]);
}

#[test]
fn reduction_by_the_spanning_forest_matches_the_full_complex() {
    let cases: Vec<Mesh> = vec![
        triangles(6, &RP2_6),
        mesh(5, &[&[0, 1, 2], &[1, 0, 3], &[0, 1, 4]]),
        mesh(4, &[&[0, 1, 2], &[0, 2, 1], &[0, 1, 2], &[1, 2, 3]]),
        mesh(3, &[&[0, 1, 2, 0, 1, 2]]),
        mesh(7, &[&[0, 1, 2], &[2, 3, 4], &[4, 5, 6], &[6, 0, 3]]),
    ];
    for m in &cases {
        let h = exact(m, &Components::of(m)).unwrap();
        assert_eq!(h.betti_mod(2), betti_over_field::<2>(m));
        assert_eq!(h.betti_mod(3), betti_over_field::<3>(m));
        assert_eq!(h.betti_q(), betti_over_field::<{ (1u64 << 61) - 1 }>(m));
    }
}

/// Random face soups: any degree from 1 to 6, repeated vertices, duplicates,
/// non-manifold everything. The integer path's Betti numbers must match
/// independent eliminations of the unreduced complex over Z/2, Z/3 and
/// Z/(2⁶¹ − 1).
#[test]
fn random_soups_agree_with_field_eliminations() {
    let mut seed = 0x9e3779b97f4a7c15u64;
    let mut next = |m: u64| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed % m
    };
    for _ in 0..300 {
        let n = 2 + next(7) as usize;
        let mut list = crate::FaceList::new();
        for _ in 0..1 + next(12) {
            let d = 1 + next(6) as usize;
            let face: Vec<u32> = (0..d).map(|_| next(n as u64) as u32).collect();
            list.push(&face);
        }
        let m = Mesh::from_faces(vec![DVec3::ZERO; n], &list).unwrap();
        let h = exact(&m, &Components::of(&m)).unwrap();
        let ctx = format!("{:?}", m.to_face_list());
        assert_eq!(h.betti_mod(2), betti_over_field::<2>(&m), "{ctx}");
        assert_eq!(h.betti_mod(3), betti_over_field::<3>(&m), "{ctx}");
        assert_eq!(
            h.betti_q(),
            betti_over_field::<{ (1u64 << 61) - 1 }>(&m),
            "{ctx}"
        );
        // The mesh core's linear-time defect lists against a plain reference.
        let p = m.problems();
        let mut seen = std::collections::BTreeSet::new();
        let (mut degenerate, mut duplicates) = (0, 0);
        for f in m.to_face_list().iter() {
            let mut key = f.to_vec();
            key.sort_unstable();
            let mut distinct = key.clone();
            distinct.dedup();
            degenerate += usize::from(key.len() < 3 || distinct.len() < key.len());
            duplicates += usize::from(!seen.insert(key));
        }
        assert_eq!(
            (p.degenerate_faces.len(), p.duplicate_faces.len()),
            (degenerate, duplicates),
            "{ctx}"
        );
    }
}

#[test]
fn the_overflow_fallback_reports_field_betti_numbers() {
    // The fallback works on any complex; exercise it where the answer is known.
    let m = triangles(6, &RP2_6);
    let (z2, z3, q, strings) = field_fallback(&m, &Components::of(&m), HomologyOverflow);
    assert_eq!((z2, z3, q), ([1, 1, 1], [1, 0, 0], [1, 0, 0]));
    assert_eq!(strings, ["Z", "unknown torsion (overflow)", "0"]);
}
