//! Property test: random side pairings of a polygon give every compact
//! surface; χ and orientability read off the word must match the report, and
//! the exact homology must match the classification's closed form.

use crate::topology_support;

use chimesh::topology::{report, report_exact, HomologyMethod};
use proptest::prelude::*;
use topology_support::PolygonWord;

/// 1–5 glued pairs plus usually no free side (closed surfaces of every
/// genus and crosscap count up to 5), sometimes 1–3 free sides; half the
/// words orientable (every pair glued a … a⁻¹), the rest random.
fn word() -> impl Strategy<Value = PolygonWord> {
    let free = prop_oneof![3 => Just(0usize), 1 => 1usize..=3];
    (1usize..=5, free)
        .prop_flat_map(|(pairs, free)| {
            let k = 2 * pairs + free;
            let order = Just((0..k).collect::<Vec<_>>()).prop_shuffle();
            (
                Just(pairs),
                Just(k),
                order,
                any::<bool>(),
                proptest::collection::vec(any::<bool>(), pairs),
            )
        })
        .prop_map(|(pairs, k, order, orientable, reversed)| {
            let mut sides = vec![None; k];
            for p in 0..pairs {
                let (a, b) = (order[2 * p], order[2 * p + 1]);
                let rev = orientable || reversed[p];
                sides[a] = Some((b, rev));
                sides[b] = Some((a, rev));
            }
            PolygonWord { sides }
        })
}

/// H₀, H₁, H₂ of a connected surface from χ, orientability and whether it
/// is closed, written independently of the library's formatter.
fn expected_homology(euler: i64, orientable: bool, closed: bool) -> [String; 3] {
    let free = |r: i64| match r {
        0 => "0".to_string(),
        1 => "Z".to_string(),
        r => format!("Z^{r}"),
    };
    match (closed, orientable) {
        (false, _) => ["Z".into(), free(1 - euler), "0".into()],
        (true, true) => ["Z".into(), free(2 - euler), "Z".into()],
        (true, false) if euler == 1 => ["Z".into(), "Z/2".into(), "0".into()],
        (true, false) => ["Z".into(), format!("{} + Z/2", free(1 - euler)), "0".into()],
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, max_global_rejects: 2000, ..ProptestConfig::default() })]

    #[test]
    fn polygon_gluings_match_their_words(w in word()) {
        let m = w.mesh(3, 2);
        let fast = report(&m);
        // A fold or pinch can make the quotient non-simplicial at this
        // subdivision; those draws test nothing about surfaces.
        prop_assume!(fast.manifold);
        let t = w.topology();
        let closed = w.sides.iter().all(Option::is_some);
        prop_assert_eq!(fast.euler_characteristic, t.euler);
        prop_assert_eq!(fast.orientable, Some(t.orientable));
        prop_assert_eq!(fast.components, 1);
        prop_assert_eq!(fast.boundary_loops == 0, closed);
        prop_assert_eq!(fast.homology_method, HomologyMethod::ClosedForm);
        let expected = expected_homology(t.euler, t.orientable, closed);
        prop_assert_eq!(&fast.homology_z, &expected);
        let exact = report_exact(&m);
        prop_assert_eq!(&exact.homology_z, &expected);
        prop_assert_eq!(exact.betti_z2, fast.betti_z2);
        prop_assert_eq!(exact.betti_z3, fast.betti_z3);
        prop_assert_eq!(exact.betti_q, fast.betti_q);
        let deficit = 2 - t.euler - fast.boundary_loops as i64;
        if t.orientable {
            prop_assert_eq!(fast.genus, Some(deficit as u64 / 2));
        } else {
            prop_assert_eq!(fast.crosscaps, Some(deficit as u64));
        }
    }
}
