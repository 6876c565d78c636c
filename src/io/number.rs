//! Decimal numbers in text bodies (ascii PLY, OBJ).
//!
//! Nearly every number a mesh tool writes is a plain decimal (`-0.8763067`,
//! `12.5`) with at most 19 digits. For those, [`parse_partial`] computes the
//! value directly: the digits as an integer `w` below 2^53 and `d` digits
//! after the point give `w / 10^d`, one correctly rounded division of exact
//! operands (Clinger's fast path). Everything else (exponents, `inf`, `nan`,
//! long mantissas) goes to fast-float2, so results are always correctly
//! rounded; the fast path only skips fast-float2's general machinery, which
//! dominated reading ascii files.
//!
//! For `f32` the division is done in f64 and rounded again to f32. That
//! double rounding is exact whenever `d <= 11`: an f32 rounding boundary
//! (25 significant bits) then differs from any such decimal by more than
//! 2^-50 relative unless they are equal, so the f64 quotient never lands on
//! the wrong side of (or on) a boundary.

/// Powers of ten exactly representable in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// A float type the text readers parse.
pub(crate) trait Float: fast_float2::FastFloat + Copy {
    /// Most digits after the point for which the fast path is exact.
    const MAX_FRACTION_DIGITS: usize;
    fn from_quotient(q: f64) -> Self;
}

impl Float for f64 {
    const MAX_FRACTION_DIGITS: usize = 22;
    fn from_quotient(q: f64) -> f64 {
        q
    }
}

impl Float for f32 {
    const MAX_FRACTION_DIGITS: usize = 11;
    fn from_quotient(q: f64) -> f32 {
        q as f32
    }
}

/// The number at the start of `s` and its length in bytes, exactly as
/// `fast_float2::parse_partial` gives them; `None` where it gives an error.
#[inline]
pub(crate) fn parse_partial<T: Float>(s: &[u8]) -> Option<(T, usize)> {
    plain_decimal::<T>(s).or_else(|| fast_float2::parse_partial::<T, _>(s).ok())
}

/// `[-]digits[.digits]` not followed by an exponent, with at most 19
/// digits, an integer part and a fraction part of at least one digit each
/// or no point at all; `None` for anything else (left to fast-float2).
#[inline]
fn plain_decimal<T: Float>(s: &[u8]) -> Option<(T, usize)> {
    let neg = s.first() == Some(&b'-');
    let mut i = usize::from(neg);
    let mut w = 0u64;
    let int_start = i;
    i = digits(s, i, &mut w);
    let int_digits = i - int_start;
    let mut fraction = 0;
    if s.get(i) == Some(&b'.') {
        let start = i + 1;
        i = digits(s, start, &mut w);
        fraction = i - start;
        if fraction == 0 {
            return None;
        }
    }
    let exact = int_digits > 0
        && int_digits + fraction <= 19
        && fraction <= T::MAX_FRACTION_DIGITS
        && w < 1 << 53
        && !matches!(s.get(i), Some(b'e' | b'E'));
    if !exact {
        return None;
    }
    let q = w as f64 / POW10[fraction];
    Some((T::from_quotient(if neg { -q } else { q }), i))
}

/// Appends the decimal digits from `s[i..]` to `w` (wrapping: callers
/// reject more than 19 digits); returns where they end.
#[inline]
fn digits(s: &[u8], mut i: usize, w: &mut u64) -> usize {
    while let Some(d) = s.get(i..i + 8).and_then(eight_digits) {
        *w = w.wrapping_mul(100_000_000).wrapping_add(d);
        i += 8;
    }
    while let Some(d) = digit(s, i) {
        *w = w.wrapping_mul(10).wrapping_add(d);
        i += 1;
    }
    i
}

/// The value of eight ASCII digits, or `None` if any byte is not a digit
/// (SWAR: all eight at once, as in fast-float).
#[inline]
fn eight_digits(b: &[u8]) -> Option<u64> {
    let v = u64::from_le_bytes(b.try_into().ok()?);
    let all_digits = (v & 0xF0F0_F0F0_F0F0_F0F0) == 0x3030_3030_3030_3030
        && (v.wrapping_add(0x0606_0606_0606_0606) & 0xF0F0_F0F0_F0F0_F0F0) == 0x3030_3030_3030_3030;
    if !all_digits {
        return None;
    }
    let v = v - 0x3030_3030_3030_3030;
    let v = (v * 10) + (v >> 8);
    let lo = (v & 0x0000_00FF_0000_00FF).wrapping_mul(100 + (1_000_000 << 32));
    let hi = ((v >> 16) & 0x0000_00FF_0000_00FF).wrapping_mul(1 + (10_000 << 32));
    Some(lo.wrapping_add(hi) >> 32)
}

#[inline]
fn digit(s: &[u8], i: usize) -> Option<u64> {
    let d = s.get(i)?.wrapping_sub(b'0');
    (d <= 9).then_some(u64::from(d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn same<T: Float + PartialEq + std::fmt::Debug>(s: &str) {
        let ours = parse_partial::<T>(s.as_bytes());
        let theirs = fast_float2::parse_partial::<T, _>(s.as_bytes()).ok();
        // Compare bits through Debug, which prints -0.0 and NaN distinctly enough here.
        assert_eq!(format!("{ours:?}"), format!("{theirs:?}"), "{s:?}");
    }

    #[test]
    fn eight_digits_at_once() {
        assert_eq!(eight_digits(b"12345678"), Some(12_345_678));
        assert_eq!(eight_digits(b"00000009"), Some(9));
        assert_eq!(eight_digits(b"99999999"), Some(99_999_999));
        assert_eq!(eight_digits(b"1234567."), None);
        assert_eq!(eight_digits(b"1234:678"), None);
        assert_eq!(eight_digits(b"/2345678"), None);
        assert_eq!(eight_digits(b"1234"), None);
    }

    #[test]
    fn agrees_with_fast_float_on_edge_forms() {
        for s in [
            "0",
            "-0",
            "-0.0",
            "1.",
            ".5",
            "-.5",
            "+1.5",
            "1e5",
            "1.5E-3",
            "inf",
            "-nan",
            "",
            "-",
            "12.5 x",
            "3/4",
            "9007199254740993",
            "9007199254740992.0",
            "0.10000000000000000555",
            "1234567890123456789",
            "12345678901234567890",
            "0.000000000001",
            "0.00000000001",
            "16777217",
            "3.4028235e38",
            "1.0x",
        ] {
            same::<f32>(s);
            same::<f64>(s);
        }
    }

    proptest! {
        #[test]
        fn f32_shortest_strings_read_back_exactly(bits in any::<u32>()) {
            let x = f32::from_bits(bits);
            let text = ryu::Buffer::new().format(x).to_string();
            same::<f32>(&text);
            same::<f64>(&text);
        }

        #[test]
        fn f64_shortest_strings_read_back_exactly(bits in any::<u64>()) {
            let text = ryu::Buffer::new().format(f64::from_bits(bits)).to_string();
            same::<f64>(&text);
            same::<f32>(&text);
        }

        #[test]
        fn plain_decimals_agree(
            neg in any::<bool>(),
            int in "[0-9]{0,12}",
            frac in proptest::option::of("[0-9]{0,14}"),
            tail in "[ \n/e.x]?",
        ) {
            let s = format!(
                "{}{int}{}{tail}",
                if neg { "-" } else { "" },
                frac.map(|f| format!(".{f}")).unwrap_or_default()
            );
            same::<f32>(&s);
            same::<f64>(&s);
        }
    }
}
