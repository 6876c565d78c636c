//! The mesher works in a frame where the domain's largest coordinate lies
//! in [1, 2): the domain is scaled by a power of two, meshed, and the mesh
//! scaled back. Multiplying by a power of two is exact in binary floating
//! point (short of overflow or underflow), and every computation the mesher
//! makes — sums, products, quotients, square roots of squared lengths —
//! commutes with it, so a domain already near unit size (factor 2⁰) meshes
//! bit for bit as before, and one at 10³⁰⁰ or 10⁻³⁰⁰ meshes as its unit-size
//! copy would, instead of overflowing lengths to infinity or underflowing
//! the exact predicates' error terms. The orientation predicates keep their
//! signs (each determinant scales by a positive power of two), so the
//! domain validated in its own frame is valid in this one.
//!
//! The one inexact case is a domain spanning more magnitudes than a double
//! holds at once (coordinates both near 10³⁰⁰ and near 10⁻³⁰⁰): scaled down,
//! the small ones would lose bits, and [`Frame::unit_domain`] refuses.

use glam::DVec2;

use super::domain::Domain;

/// A scale factor 2^`exp`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Frame {
    exp: i32,
}

impl Frame {
    /// The frame that brings the domain's largest |coordinate| into [1, 2).
    pub(crate) fn for_domain(domain: &Domain) -> Frame {
        Frame::for_points(domain.loops().flatten().copied())
    }

    /// The frame that brings the largest |coordinate| of `points` into [1, 2).
    pub(crate) fn for_points(points: impl Iterator<Item = DVec2>) -> Frame {
        let max = points
            .map(|p| p.x.abs().max(p.y.abs()))
            .fold(0.0f64, f64::max);
        Frame {
            exp: -binary_exponent(max),
        }
    }

    /// `points` in the unit frame; `None` when some coordinate would not
    /// scale back to itself.
    pub(crate) fn unit_loop(self, points: &[DVec2]) -> Option<Vec<DVec2>> {
        points
            .iter()
            .map(|&p| {
                let q = DVec2::new(self.scale(p.x), self.scale(p.y));
                (self.unscale_point(q) == p).then_some(q)
            })
            .collect()
    }

    /// `x` scaled into the unit frame.
    pub(crate) fn scale(self, x: f64) -> f64 {
        ldexp(x, self.exp)
    }

    /// `x` scaled back from the unit frame.
    pub(crate) fn unscale(self, x: f64) -> f64 {
        ldexp(x, -self.exp)
    }

    pub(crate) fn unscale_point(self, p: DVec2) -> DVec2 {
        DVec2::new(self.unscale(p.x), self.unscale(p.y))
    }

    /// The domain in the unit frame; `None` when some coordinate would not
    /// scale back to itself (it would lose bits below the normal range).
    pub(crate) fn unit_domain(self, domain: &Domain) -> Option<Domain> {
        Some(Domain {
            outer: self.unit_loop(&domain.outer)?,
            holes: domain
                .holes
                .iter()
                .map(|h| self.unit_loop(h))
                .collect::<Option<_>>()?,
        })
    }
}

/// The exponent e with 2^e ≤ |x| < 2^(e+1), for finite nonzero `x`
/// (subnormals included); 0 for zero.
fn binary_exponent(x: f64) -> i32 {
    if x == 0.0 || !x.is_finite() {
        return 0;
    }
    let bits = x.abs().to_bits();
    let biased = (bits >> 52) as i32;
    if biased == 0 {
        // Subnormal: the value is mantissa · 2^-1074.
        let mantissa = bits & ((1 << 52) - 1);
        return 63 - mantissa.leading_zeros() as i32 - 1074;
    }
    biased - 1023
}

/// x · 2^k, in steps whose factors are normal doubles (2^k alone is not
/// representable for |k| > 1023); exact whenever the result is a normal
/// double, since each step's result lies between x and the final one.
fn ldexp(x: f64, k: i32) -> f64 {
    let mut x = x;
    let mut k = k;
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        x *= f64::from_bits(((1023 + step) as u64) << 52);
        k -= step;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_and_exact_scaling() {
        assert_eq!(binary_exponent(1.0), 0);
        assert_eq!(binary_exponent(1.999), 0);
        assert_eq!(binary_exponent(4.0), 2);
        assert_eq!(binary_exponent(0.3), -2);
        assert_eq!(binary_exponent(f64::MAX), 1023);
        assert_eq!(binary_exponent(f64::MIN_POSITIVE), -1022);
        assert_eq!(binary_exponent(5e-324), -1074);
        assert_eq!(ldexp(3.0, 4), 48.0);
        assert_eq!(ldexp(5e-324, 1074), 1.0);
        assert_eq!(ldexp(1.0, 1023), 2f64.powi(1023));
        assert_eq!(ldexp(ldexp(1e300, -997), 997), 1e300);
    }

    #[test]
    fn a_huge_domain_lands_in_the_unit_frame_and_back() {
        for s in [1e300, 1e-300, 4.0, 1.0, 5e-320] {
            let d = Domain::square(s);
            let f = Frame::for_domain(&d);
            let u = f.unit_domain(&d).expect("a square scales exactly");
            let side = u.outer[2].x;
            assert!((1.0..2.0).contains(&side), "{s}: {side}");
            assert_eq!(f.unscale_point(u.outer[2]), d.outer[2]);
        }
        assert_eq!(Frame::for_domain(&Domain::square(1.0)).exp, 0);
    }

    #[test]
    fn a_domain_spanning_too_many_magnitudes_is_refused() {
        let mut d = Domain::square(1e300);
        d.outer[0] = DVec2::new(3e-320, 1e-310);
        let f = Frame::for_domain(&d);
        assert!(f.unit_domain(&d).is_none());
    }
}
