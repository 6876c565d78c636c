//! The coefficient rings the sparse eliminator works over: the integers
//! (checked `i64`, and `i128` when `i64` overflows) and the prime fields
//! Z/p.
//!
//! One trait covers both because the elimination is the same algorithm:
//! over a field every nonzero entry is a unit and the Euclidean step never
//! leaves a remainder, so diagonalizing over Z/p is Gaussian elimination and
//! over Z it is the Smith-normal-form reduction.

use std::fmt::Debug;

/// Arithmetic overflowed the ring's machine representation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Overflow;

/// A Euclidean ring with machine-sized elements.
pub(crate) trait Ring: Copy + PartialEq + Debug {
    fn zero() -> Self;
    fn from_i64(v: i64) -> Self;
    fn is_zero(self) -> bool;
    /// The Euclidean size: pivots of smaller size are preferred, and a
    /// remainder is always smaller than its divisor. Units have size 1.
    fn size(self) -> u128;
    fn is_unit(self) -> bool {
        self.size() == 1
    }
    /// `b = q·a + r` with `size(r) < size(a)` (over a field, `r = 0`).
    fn div_rem(b: Self, a: Self) -> Result<(Self, Self), Overflow>;
    /// `self − q·x`.
    fn sub_mul(self, q: Self, x: Self) -> Result<Self, Overflow>;
}

macro_rules! integer_ring {
    ($t:ty) => {
        impl Ring for $t {
            fn zero() -> Self {
                0
            }
            fn from_i64(v: i64) -> Self {
                v as $t
            }
            fn is_zero(self) -> bool {
                self == 0
            }
            fn size(self) -> u128 {
                self.unsigned_abs() as u128
            }
            fn div_rem(b: Self, a: Self) -> Result<(Self, Self), Overflow> {
                let q = b.checked_div(a).ok_or(Overflow)?;
                Ok((q, b - q * a))
            }
            fn sub_mul(self, q: Self, x: Self) -> Result<Self, Overflow> {
                q.checked_mul(x)
                    .and_then(|p| self.checked_sub(p))
                    .ok_or(Overflow)
            }
        }
    };
}

integer_ring!(i64);
integer_ring!(i128);

/// An element of the prime field Z/P (P below 2⁶³, so products fit in u128).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Fp<const P: u64>(u64);

impl<const P: u64> Fp<P> {
    fn mul(self, other: Self) -> Self {
        Self(((self.0 as u128 * other.0 as u128) % P as u128) as u64)
    }

    fn inverse(self) -> Self {
        // Fermat: a^(P−2) = a⁻¹ for a ≠ 0.
        let (mut base, mut exp, mut acc) = (self, P - 2, Self(1));
        while exp > 0 {
            if exp & 1 == 1 {
                acc = acc.mul(base);
            }
            base = base.mul(base);
            exp >>= 1;
        }
        acc
    }
}

impl<const P: u64> Ring for Fp<P> {
    fn zero() -> Self {
        Self(0)
    }
    fn from_i64(v: i64) -> Self {
        Self(v.rem_euclid(P as i64) as u64)
    }
    fn is_zero(self) -> bool {
        self.0 == 0
    }
    fn size(self) -> u128 {
        u128::from(self.0 != 0)
    }
    fn div_rem(b: Self, a: Self) -> Result<(Self, Self), Overflow> {
        Ok((b.mul(a.inverse()), Self(0)))
    }
    fn sub_mul(self, q: Self, x: Self) -> Result<Self, Overflow> {
        let p = q.mul(x).0;
        Ok(Self((self.0 + P - p) % P))
    }
}

/// Z/2.
pub(crate) type F2 = Fp<2>;
/// Z/3, the second field the Gudhi cross-check uses.
pub(crate) type F3 = Fp<3>;
/// The Mersenne prime 2⁶¹ − 1: ranks over it equal ranks over Q unless the
/// prime divides one of the matrix's invariant factors. Tests use it as an
/// independent check of the exact integer path; reports never rely on it.
pub(crate) type FBig = Fp<{ (1u64 << 61) - 1 }>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_division_leaves_a_smaller_remainder() {
        for (b, a) in [(7i64, 2i64), (-7, 2), (7, -3), (-9, -4), (4, 4), (0, 5)] {
            let (q, r) = i64::div_rem(b, a).unwrap();
            assert_eq!(q * a + r, b);
            assert!(r.size() < a.size());
        }
    }

    #[test]
    fn integer_overflow_is_reported() {
        assert_eq!(i64::div_rem(i64::MIN, -1), Err(Overflow));
        assert_eq!(i64::MAX.sub_mul(-1, 1), Err(Overflow));
        assert_eq!(5i64.sub_mul(2, 3), Ok(-1));
    }

    #[test]
    fn field_inverses_and_reduction() {
        type F7 = Fp<7>;
        for v in 1..7 {
            let a = F7::from_i64(v);
            assert_eq!(a.mul(a.inverse()), F7::from_i64(1));
        }
        assert_eq!(F7::from_i64(-1), F7::from_i64(6));
        let (q, r) = F7::div_rem(F7::from_i64(3), F7::from_i64(5)).unwrap();
        assert!(r.is_zero());
        assert_eq!(q.mul(F7::from_i64(5)), F7::from_i64(3));
        let big = FBig::from_i64(-2);
        assert_eq!(FBig::div_rem(big, big).unwrap().0, FBig::from_i64(1));
        assert_eq!(F2::from_i64(-3), F2::from_i64(1));
        assert_eq!(F3::from_i64(-3), F3::zero());
    }
}
