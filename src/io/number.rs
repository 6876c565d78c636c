//! Decimal numbers in text bodies (ascii PLY, OBJ).
//!
//! Nearly every number a mesh tool writes is a plain decimal (`-0.8763067`,
//! `12.5`) with at most 19 digits. For those, [`parse_partial`] computes the
//! value directly: the digits as an integer `w` below 2^53 and `d` digits
//! after the point give `w / 10^d`, one correctly rounded division of exact
//! operands (Clinger's fast path). Exponents, `inf`, `nan` and more than
//! 19 digits go to fast-float2, so results are always correctly rounded;
//! the fast paths only skip fast-float2's general machinery, which
//! dominated reading ascii files.
//!
//! For `f32` the division is done in f64 and rounded again to f32. That
//! double rounding is exact whenever `d <= 11`: an f32 rounding boundary
//! (25 significant bits) then differs from any such decimal by more than
//! 2^-50 relative unless they are equal, so the f64 quotient never lands on
//! the wrong side of (or on) a boundary.
//!
//! Mantissas of 2^53 up to 19 digits (the f64 shortest-round-trip forms of
//! f32 values that OBJ writers print, `2.9999802112579346`) and fractions
//! too long for the division go to [`long_quotient`]: one 64×64-bit
//! product with a truncated reciprocal of 5^d, whose error bound decides
//! the rounding for all but about one value in a thousand or fewer (none
//! of the 3 million in the benchmark's torus); those few go to fast-float2
//! too.

/// Powers of ten exactly representable in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// A float type the text readers parse.
pub(crate) trait Float: fast_float2::FastFloat + Copy {
    /// Most digits after the point for which the fast path is exact.
    const MAX_FRACTION_DIGITS: usize;
    /// Significant bits, the implicit one included.
    const MANTISSA_BITS: u32;
    fn from_quotient(q: f64) -> Self;
}

impl Float for f64 {
    const MAX_FRACTION_DIGITS: usize = 22;
    const MANTISSA_BITS: u32 = 53;
    fn from_quotient(q: f64) -> f64 {
        q
    }
}

impl Float for f32 {
    const MAX_FRACTION_DIGITS: usize = 11;
    const MANTISSA_BITS: u32 = 24;
    fn from_quotient(q: f64) -> f32 {
        q as f32
    }
}

/// Appends `x`'s shortest round-trip digits: as an f32's when `f32s`
/// says the value is one (checked, so that a value changed in memory
/// keeps its digits), else as an f64's.
pub(crate) fn write_shortest(out: &mut Vec<u8>, x: f64, f32s: bool) {
    let mut buf = ryu::Buffer::new();
    let digits = if f32s && f64::from(x as f32) == x {
        buf.format(x as f32)
    } else {
        buf.format(x)
    };
    out.extend_from_slice(digits.as_bytes());
}

/// The number at the start of `s` and its length in bytes, exactly as
/// `fast_float2::parse_partial` gives them; `None` where it gives an error.
#[inline(always)]
pub(crate) fn parse_partial<T: Float>(s: &[u8]) -> Option<(T, usize)> {
    // Inlined into the readers' loops, the fast path returns its value in
    // registers; as a call (or through `Option::or_else`) it cost a third
    // of an ascii read.
    match plain_decimal::<T>(s).filter(|_| super::quick::enabled()) {
        Some(parsed) => Some(parsed),
        None => general::<T>(s),
    }
}

#[inline(never)]
fn general<T: Float>(s: &[u8]) -> Option<(T, usize)> {
    fast_float2::parse_partial::<T, _>(s).ok()
}

/// `[-]digits[.digits]` not followed by an exponent, with at most 19
/// digits, an integer part and a fraction part of at least one digit each
/// or no point at all; `None` for anything else (left to fast-float2),
/// and for the rare long mantissa [`long_quotient`] cannot round.
#[inline(always)]
fn plain_decimal<T: Float>(s: &[u8]) -> Option<(T, usize)> {
    let neg = s.first() == Some(&b'-');
    let mut i = usize::from(neg);
    let mut w = 0u64;
    let int_start = i;
    // Most coordinates have a one-digit integer part: no 8-byte read for it.
    match (digit(s, i), s.get(i + 1)) {
        (Some(d), Some(b'.')) => {
            w = d;
            i += 1;
        }
        _ => i = digits(s, i, &mut w),
    }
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
    let plain =
        int_digits > 0 && int_digits + fraction <= 19 && !matches!(s.get(i), Some(b'e' | b'E'));
    if !plain {
        return None;
    }
    let q = if fraction <= T::MAX_FRACTION_DIGITS && w < 1 << 53 {
        w as f64 / POW10[fraction]
    } else {
        long_quotient::<T>(w, fraction)?
    };
    Some((T::from_quotient(if neg { -q } else { q }), i))
}

/// For each `d` in `0..=27`: `(r, j)` with `r = floor(2^j / 5^d)` in
/// `[2^63, 2^64)` (5^27 is the largest power of five below 2^63).
const RECIPROCALS: [(u64, u32); 28] = reciprocals();

const fn reciprocals() -> [(u64, u32); 28] {
    let mut out = [(0, 0); 28];
    let mut d = 0;
    let mut five_d: u128 = 1;
    while d < 28 {
        let mut j = 0;
        while (1u128 << j) / five_d < 1 << 63 {
            j += 1;
        }
        // The first such j: the quotient is at most twice the previous one
        // plus one, so below 2^64.
        out[d] = (((1u128 << j) / five_d) as u64, j);
        five_d *= 5;
        d += 1;
    }
    out
}

/// `w / 10^d` correctly rounded to `T` (returned as the f64 holding that
/// value exactly) for `1 <= w < 2^64` and `d <= 27`; `None` where the
/// truncated reciprocal leaves the rounding undecided.
///
/// With `m = w·2^l` normalised to `[2^63, 2^64)`, the exact value is
/// `t·2^-(j+d+l)` where `t = m·2^j/5^d`. The product `p = m·r` (a 128-bit
/// integer of 127 or 128 bits) satisfies `p <= t < p + m <= p + 2^64`,
/// because `r` is `2^j/5^d` truncated by less than one. Write
/// `p = M·2^s + low` with `M` the top `MANTISSA_BITS` bits and
/// `h = 2^(s-1) >= 2^73` the halfway point. If `low + 2^64 <= h`, then `t`
/// lies strictly below `M·2^s + h` and rounds down to `M·2^s`. If
/// `low > h`, then either `t < (M+1)·2^s` and `t` lies strictly beyond the
/// halfway point, or `t` lies within 2^64 above `(M+1)·2^s`, far less
/// than half the spacing there; both round to `(M+1)·2^s`. Only
/// `low <= h < low + 2^64` is undecided (every exact tie among them):
/// `None`, for a window of at most 2^-10 of the range of `low` (2^-39 for
/// f32).
#[inline(always)]
fn long_quotient<T: Float>(w: u64, d: usize) -> Option<f64> {
    let (r, j) = *RECIPROCALS.get(d)?;
    if w == 0 {
        return None;
    }
    let l = w.leading_zeros();
    let p = u128::from(w << l) * u128::from(r);
    let below = 128 - p.leading_zeros() - T::MANTISSA_BITS;
    let low = p & ((1u128 << below) - 1);
    let half = 1u128 << (below - 1);
    let error = 1u128 << 64;
    let up = if low + error <= half {
        false
    } else if low > half {
        true
    } else {
        return None;
    };
    // At most 2^MANTISSA_BITS: exact in f64, as is the scaling below (the
    // value lies between 10^-27 and 2^64, far inside the normal range).
    let mantissa = (p >> below) as u64 + u64::from(up);
    let exponent = below as i32 - (j + d as u32 + l) as i32;
    Some(mantissa as f64 * f64::from_bits(((1023 + exponent) as u64) << 52))
}

/// Appends the decimal digits from `s[i..]` to `w` (wrapping: callers
/// reject more than 19 digits); returns where they end. Up to eight digits
/// are read at once where eight bytes remain.
#[inline(always)]
pub(crate) fn digits(s: &[u8], mut i: usize, w: &mut u64) -> usize {
    while let Some(chunk) = s.get(i..i + 8) {
        let (value, n) = swar_digits(chunk);
        *w = w.wrapping_mul(POW10_INT[n]).wrapping_add(value);
        i += n;
        // A byte test settles where 16 digits end, without another read.
        if n < 8 || digit(s, i).is_none() {
            return i;
        }
    }
    while let Some(d) = digit(s, i) {
        *w = w.wrapping_mul(10).wrapping_add(d);
        i += 1;
    }
    i
}

/// The 1 to 9 decimal digits at `s[i..]` (a face index) as a number and
/// where they end; `None` for no digits or more than nine.
#[inline(always)]
pub(crate) fn short_uint(s: &[u8], i: usize) -> Option<(u32, usize)> {
    if let Some(chunk) = s.get(i..i + 8) {
        // One 8-byte read settles all but the nine-digit case.
        match swar_digits(chunk) {
            (_, 0) => return None,
            (v, n) if n < 8 => return Some((v as u32, i + n)),
            _ => {}
        }
    }
    let mut w = 0;
    let end = digits(s, i, &mut w);
    (1..=9).contains(&(end - i)).then_some((w as u32, end))
}

const POW10_INT: [u64; 9] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
];

/// The leading decimal digits of an 8-byte chunk: their value and count
/// (SWAR, all bytes at once, as fast-float and simdjson do).
#[inline(always)]
fn swar_digits(chunk: &[u8]) -> (u64, usize) {
    let mut bytes = [0; 8];
    bytes.copy_from_slice(chunk);
    let v = u64::from_le_bytes(bytes);
    // A byte's high bit is set here iff it is not '0'..='9' (carries and
    // borrows only run from a non-digit to later bytes, never earlier).
    let non_digit =
        (v | v.wrapping_add(0x4646_4646_4646_4646) | v.wrapping_sub(0x3030_3030_3030_3030))
            & 0x8080_8080_8080_8080;
    let n = (non_digit.trailing_zeros() / 8) as usize;
    if n == 0 {
        return (0, 0);
    }
    // The digits moved to the top bytes; the zero bytes below are leading zeros.
    let d = v.wrapping_sub(0x3030_3030_3030_3030) << (8 * (8 - n));
    let d = d.wrapping_mul(10).wrapping_add(d >> 8);
    let lo = (d & 0x0000_00FF_0000_00FF).wrapping_mul(100 + (1_000_000 << 32));
    let hi = ((d >> 16) & 0x0000_00FF_0000_00FF).wrapping_mul(1 + (10_000 << 32));
    (lo.wrapping_add(hi) >> 32, n)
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
    fn digits_eight_at_a_time_and_one_by_one() {
        assert_eq!(swar_digits(b"12345678"), (12_345_678, 8));
        assert_eq!(swar_digits(b"00000009"), (9, 8));
        assert_eq!(swar_digits(b"1234567."), (1_234_567, 7));
        assert_eq!(swar_digits(b"12 45678"), (12, 2));
        assert_eq!(swar_digits(b"/2345678"), (0, 0));
        assert_eq!(swar_digits(b"9:\xff\x00abcd"), (9, 1));
        assert_eq!(swar_digits(b"\xb9\x30\x30\x30\x30\x30\x30\x30"), (0, 0));
        for text in [
            "0",
            "7",
            "123",
            "98765432",
            "123456789",
            "12345678901234567",
            "42 1",
        ] {
            let mut w = 0;
            let end = digits(text.as_bytes(), 0, &mut w);
            let expect: String = text.chars().take_while(char::is_ascii_digit).collect();
            assert_eq!((w, end), (expect.parse().unwrap(), expect.len()), "{text}");
        }
    }

    proptest! {
        #[test]
        fn short_uint_reads_one_to_nine_digits(text in "[0-9]{0,12}[ \n/x]?[0-9]{0,8}") {
            let b = text.as_bytes();
            let n = b.iter().take_while(|b| b.is_ascii_digit()).count();
            let expect = (1..=9).contains(&n).then(|| (text[..n].parse().unwrap(), n));
            prop_assert_eq!(short_uint(b, 0), expect);
            // And from an offset, as the readers call it.
            let shifted = format!("f {text}");
            prop_assert_eq!(short_uint(shifted.as_bytes(), 2), expect.map(|(v, e)| (v, e + 2)));
        }

        #[test]
        fn digits_agree_with_a_byte_loop(text in "[0-9]{0,19}[ \n.x]?[0-9]{0,9}", at in 0usize..3) {
            let b = text.as_bytes();
            let at = at.min(b.len());
            let n = b[at..].iter().take_while(|b| b.is_ascii_digit()).count();
            // Wrapping, as digits() does past 19 digits.
            let v = b[at..at + n]
                .iter()
                .fold(0u64, |v, &d| v.wrapping_mul(10).wrapping_add(u64::from(d - b'0')));
            let mut w = 0;
            prop_assert_eq!((digits(b, at, &mut w), w), (at + n, v));
        }

        #[test]
        fn swar_agrees_with_a_byte_loop(bytes in proptest::collection::vec(any::<u8>(), 8)) {
            let n = bytes.iter().take_while(|b| b.is_ascii_digit()).count();
            let v = bytes[..n].iter().fold(0u64, |v, &b| v * 10 + u64::from(b - b'0'));
            prop_assert_eq!(swar_digits(&bytes), (v, n));
        }
    }

    #[test]
    fn reciprocals_are_truncated_powers_of_five() {
        for (d, &(r, j)) in RECIPROCALS.iter().enumerate() {
            let five = 5u128.pow(d as u32);
            assert!(r >= 1 << 63, "{d}");
            assert_eq!(u128::from(r), (1u128 << j) / five, "{d}");
        }
    }

    #[test]
    fn long_quotient_declines_exact_ties() {
        // 2^53 + 1 and 2^53 + 3 lie halfway between two f64s; 2^24 + 1 and
        // its multiples by powers of ten between two f32s.
        assert_eq!(long_quotient::<f64>(9_007_199_254_740_993, 0), None);
        assert_eq!(long_quotient::<f64>(90_071_992_547_409_950, 1), None);
        assert_eq!(long_quotient::<f32>(16_777_217_000_000_000, 9), None);
        assert_eq!(
            long_quotient::<f64>(9_007_199_254_740_994, 0),
            Some(9007199254740994.0)
        );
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
            // Long mantissas: ties (2^53 + 1, 2^24 + 1 for f32) and near-ties.
            "9007199254740993.0",
            "9007199254740995",
            "90071992547409930",
            "16777217.000000000",
            "16777217.000000001",
            "16777216.999999999",
            "2.9999802112579346",
            "-0.006283144000917673",
            "1844674407370955161",
            "9999999999999999999",
            "0.000000000000000001",
            "0.9999999999999999999",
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
        fn f32_values_printed_as_f64_read_back_exactly(bits in any::<u32>()) {
            // What OBJ writers print for f32 data: 16–17 significant digits.
            let text = ryu::Buffer::new().format(f64::from(f32::from_bits(bits))).to_string();
            same::<f64>(&text);
            same::<f32>(&text);
        }

        #[test]
        fn long_mantissas_agree(
            neg in any::<bool>(),
            digits in "[1-9][0-9]{15,18}",
            point in 0usize..=19,
            tail in "[ \n/e.x]?",
        ) {
            let point = point.min(digits.len() - 1);
            let (int, frac) = digits.split_at(digits.len() - point);
            let sep = if frac.is_empty() { "" } else { "." };
            let s = format!("{}{int}{sep}{frac}{tail}", if neg { "-" } else { "" });
            same::<f32>(&s);
            same::<f64>(&s);
        }

        #[test]
        fn decimals_hugging_floats_and_midpoints_agree(
            bits in 1e-3f64.to_bits()..1e4f64.to_bits(),
            precision in 10usize..=18,
        ) {
            // Within a hair of an f64 (either side: the carry case) ...
            let x = f64::from_bits(bits);
            same::<f64>(&format!("{x:.precision$}"));
            // ... and of an f32 midpoint (exact in f64): near-ties for f32.
            let y = x as f32;
            let mid = (f64::from(y) + f64::from(f32::from_bits(y.to_bits() + 1))) / 2.0;
            same::<f32>(&format!("{mid:.precision$}"));
            same::<f64>(&format!("{mid:.precision$}"));
        }

        #[test]
        fn long_quotient_rounds_as_fast_float_or_declines(
            w in (1u64 << 53)..=u64::MAX,
            d in 0usize..=27,
        ) {
            let text = format!("{w}e-{d}");
            let f64_exact = fast_float2::parse::<f64, _>(&text).unwrap();
            let f32_exact = fast_float2::parse::<f32, _>(&text).unwrap();
            if let Some(q) = long_quotient::<f64>(w, d) {
                prop_assert_eq!(q.to_bits(), f64_exact.to_bits(), "{}", text);
            }
            if let Some(q) = long_quotient::<f32>(w, d) {
                prop_assert_eq!((q as f32).to_bits(), f32_exact.to_bits(), "{}", text);
            }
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
