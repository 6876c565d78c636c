//! Homology of a compact surface from its class alone — the fast path for
//! manifold meshes (O(1) per component once χ, b and orientability are
//! known).
//!
//! A surface with boundary retracts onto a wedge of 1 − χ circles, so
//! H = (Z, Z^(1−χ), 0) whatever its orientability. Closed, genus g:
//! (Z, Z^2g, Z). Closed with k crosscaps: (Z, Z^(k−1) ⊕ Z/2, 0).

use super::classify::SurfaceClass;
use super::homology::{AbelianGroup, Homology};

pub fn homology(class: SurfaceClass) -> Homology {
    let z = AbelianGroup::free;
    let groups = match class {
        SurfaceClass::Point => [z(1), z(0), z(0)],
        SurfaceClass::Orientable {
            genus,
            boundary_loops: 0,
        } => [z(1), z(2 * genus), z(1)],
        SurfaceClass::NonOrientable {
            crosscaps,
            boundary_loops: 0,
        } => [
            z(1),
            AbelianGroup {
                rank: crosscaps - 1,
                torsion: vec![2],
            },
            z(0),
        ],
        // χ = 2 − 2g − b or 2 − k − b, so 1 − χ = 2g + b − 1 or k + b − 1.
        SurfaceClass::Orientable {
            genus,
            boundary_loops: b,
        } => [z(1), z(2 * genus + b - 1), z(0)],
        SurfaceClass::NonOrientable {
            crosscaps,
            boundary_loops: b,
        } => [z(1), z(crosscaps + b - 1), z(0)],
    };
    Homology { groups }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(chi: i64, b: u64, orientable: bool) -> [String; 3] {
        homology(SurfaceClass::of_surface(chi, b, orientable).unwrap()).to_strings()
    }

    #[test]
    fn the_ground_truth_table() {
        assert_eq!(strings(1, 1, true), ["Z", "0", "0"]);
        assert_eq!(strings(0, 2, true), ["Z", "Z", "0"]);
        assert_eq!(strings(0, 1, false), ["Z", "Z", "0"]);
        assert_eq!(strings(0, 0, true), ["Z", "Z^2", "Z"]);
        assert_eq!(strings(0, 0, false), ["Z", "Z + Z/2", "0"]);
        assert_eq!(strings(1, 0, false), ["Z", "Z/2", "0"]);
        assert_eq!(strings(2, 0, true), ["Z", "0", "Z"]);
    }

    #[test]
    fn betti_numbers_follow_by_universal_coefficients() {
        let klein = homology(SurfaceClass::of_surface(0, 0, false).unwrap());
        assert_eq!(klein.betti_mod(2), [1, 2, 1]);
        assert_eq!(klein.betti_q(), [1, 1, 0]);
        let rp2 = homology(SurfaceClass::of_surface(1, 0, false).unwrap());
        assert_eq!(rp2.betti_mod(2), [1, 1, 1]);
        assert_eq!(rp2.betti_mod(3), [1, 0, 0]);
    }
}
