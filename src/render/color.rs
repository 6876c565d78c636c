//! Colours: an sRGB triple, a piecewise-linear quality scale, and a
//! categorical palette for ids.

use std::fmt::Write as _;

/// An sRGB colour, written as `#rrggbb`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// Black.
    pub const BLACK: Rgb = Rgb(0, 0, 0);
    /// White.
    pub const WHITE: Rgb = Rgb(255, 255, 255);

    /// `#rrggbb`.
    pub fn hex(self) -> String {
        let mut s = String::with_capacity(7);
        self.write_hex(&mut s);
        s
    }

    /// Appends `#rrggbb` to `out`.
    pub fn write_hex(self, out: &mut String) {
        let _ = write!(out, "#{:02x}{:02x}{:02x}", self.0, self.1, self.2);
    }

    /// The colour `t` of the way from `self` to `other` (`t` clamped to [0, 1]).
    pub fn lerp(self, other: Rgb, t: f64) -> Rgb {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        let mix = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round() as u8;
        Rgb(
            mix(self.0, other.0),
            mix(self.1, other.1),
            mix(self.2, other.2),
        )
    }

    /// Each channel multiplied by `k` (clamped to [0, 1]): flat shading.
    pub fn scale(self, k: f64) -> Rgb {
        Rgb::BLACK.lerp(self, k)
    }

    /// Lighter by mixing `t` of white in.
    pub fn fade(self, t: f64) -> Rgb {
        self.lerp(Rgb::WHITE, t)
    }
}

/// A colour scale: stops at increasing values, linear between them,
/// clamped outside.
#[derive(Clone, Debug)]
pub struct Scale {
    stops: Vec<(f64, Rgb)>,
}

impl Scale {
    /// # Panics
    /// When `stops` is empty or not increasing (the scales are constants).
    pub fn new(stops: Vec<(f64, Rgb)>) -> Self {
        assert!(!stops.is_empty(), "a colour scale needs a stop");
        assert!(
            stops.windows(2).all(|w| w[0].0 < w[1].0),
            "scale stops must increase"
        );
        Scale { stops }
    }

    /// The scale for a triangle's minimum angle in degrees: dark red for
    /// slivers, through orange and yellow, to green for equilateral.
    pub fn min_angle() -> Self {
        Scale::new(vec![
            (0.0, Rgb(0x67, 0x00, 0x1f)),
            (15.0, Rgb(0xd6, 0x60, 0x4d)),
            (30.0, Rgb(0xfd, 0xae, 0x61)),
            (40.0, Rgb(0xfe, 0xe0, 0x8b)),
            (50.0, Rgb(0xd9, 0xef, 0x8b)),
            (60.0, Rgb(0x66, 0xbd, 0x63)),
        ])
    }

    /// The (value, colour) stops, increasing.
    pub fn stops(&self) -> &[(f64, Rgb)] {
        &self.stops
    }

    /// The lowest stop's value.
    pub fn min(&self) -> f64 {
        self.stops[0].0
    }
    /// The highest stop's value.
    pub fn max(&self) -> f64 {
        self.stops[self.stops.len() - 1].0
    }

    /// The colour at `x`; NaN takes the lowest colour (a degenerate face is
    /// as bad as it gets).
    pub fn at(&self, x: f64) -> Rgb {
        let first = self.stops[0];
        if x.is_nan() || x <= first.0 {
            return first.1;
        }
        for w in self.stops.windows(2) {
            let ((a, ca), (b, cb)) = (w[0], w[1]);
            if x <= b {
                return ca.lerp(cb, (x - a) / (b - a));
            }
        }
        self.stops[self.stops.len() - 1].1
    }
}

/// A distinct colour for id `k`: hues spaced by the golden angle so that
/// neighbouring ids differ strongly, alternating two lightness levels.
pub fn categorical(k: u32) -> Rgb {
    let hue = (f64::from(k) * 0.618_033_988_749_895).fract();
    let light = if k.is_multiple_of(2) { 0.45 } else { 0.58 };
    hsl(hue, 0.75, light)
}

/// HSL (all in [0, 1]) to sRGB.
pub fn hsl(h: f64, s: f64, l: f64) -> Rgb {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let hp = h.rem_euclid(1.0) * 6.0;
    let x = c * (1.0 - (hp % 2.0 - 1.0).abs());
    let (r, g, b) = match hp as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let to_u8 = |v: f64| ((v + m).clamp(0.0, 1.0) * 255.0).round() as u8;
    Rgb(to_u8(r), to_u8(g), to_u8(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_and_lerp() {
        assert_eq!(Rgb(255, 0, 16).hex(), "#ff0010");
        assert_eq!(Rgb::BLACK.lerp(Rgb::WHITE, 0.5), Rgb(128, 128, 128));
        assert_eq!(Rgb::BLACK.lerp(Rgb::WHITE, 7.0), Rgb::WHITE);
    }

    #[test]
    fn scale_hits_its_stops_and_clamps() {
        let s = Scale::min_angle();
        assert_eq!(s.at(0.0), Rgb(0x67, 0x00, 0x1f));
        assert_eq!(s.at(-5.0), s.at(0.0));
        assert_eq!(s.at(f64::NAN), s.at(0.0));
        assert_eq!(s.at(60.0), Rgb(0x66, 0xbd, 0x63));
        assert_eq!(s.at(90.0), s.at(60.0));
        assert_eq!(s.at(30.0), Rgb(0xfd, 0xae, 0x61));
    }

    #[test]
    fn categorical_neighbours_differ() {
        for k in 0..50 {
            assert_ne!(categorical(k), categorical(k + 1));
        }
        assert_eq!(hsl(0.0, 1.0, 0.5), Rgb(255, 0, 0));
        assert_eq!(hsl(1.0 / 3.0, 1.0, 0.5), Rgb(0, 255, 0));
    }
}
