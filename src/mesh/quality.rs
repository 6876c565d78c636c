//! Face quality: the minimum interior angle of each face, and its
//! histogram in 5° bins, as data and as plain text. It lives here, below
//! both, because the mesher's quality report and the SVG legend both use it.

use std::fmt::Write as _;

use glam::DVec3;

use crate::{FaceId, Mesh};

/// Width of a histogram bin in degrees.
pub const BIN_DEGREES: f64 = 5.0;
/// Bins cover 0–180°; a triangle only ever reaches the first twelve (≤ 60°).
pub const N_BINS: usize = 36;
/// Bins the text and the legend always show: those a triangle can reach.
pub const TRIANGLE_BINS: usize = 12;

/// The smallest interior angle of face `f` in degrees, measured in 3D, or
/// `None` when a side has zero length or a coordinate is not finite (the
/// angle is undefined).
pub fn face_min_angle(mesh: &Mesh, f: FaceId) -> Option<f64> {
    let pts: Vec<DVec3> = mesh.face_vertices(f).map(|v| mesh.position(v)).collect();
    min_corner_angle(&pts)
}

/// The smallest corner angle of a closed polygon, in degrees.
pub fn min_corner_angle(pts: &[DVec3]) -> Option<f64> {
    let n = pts.len();
    if n < 3 {
        return None;
    }
    let mut min = f64::INFINITY;
    for i in 0..n {
        let p = pts[i];
        let a = pts[(i + n - 1) % n] - p;
        let b = pts[(i + 1) % n] - p;
        if !(a.is_finite() && b.is_finite()) || a == DVec3::ZERO || b == DVec3::ZERO {
            return None;
        }
        // atan2 of |a×b| and a·b stays accurate for angles near 0 and 180°.
        let angle = a.cross(b).length().atan2(a.dot(b)).to_degrees();
        min = min.min(angle);
    }
    Some(min)
}

/// Counts of faces by minimum angle. Bin `i` holds angles in
/// (5i°, 5(i+1)°], except that bin 0 also holds exactly 0°: a right
/// isosceles triangle (45°) counts in 40–45° and an equilateral one in
/// 55–60°, however the last bit of rounding falls.
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Histogram {
    /// Faces per 5° bin of minimum angle, from 0–5°.
    pub counts: Vec<u64>,
    /// Faces whose angle is undefined (zero-length side, non-finite coordinate).
    pub degenerate: u64,
}

impl Histogram {
    /// A histogram with every bin at 0.
    pub fn empty() -> Self {
        Histogram {
            counts: vec![0; N_BINS],
            degenerate: 0,
        }
    }

    /// The bin of an angle in degrees.
    pub fn bin_of(angle: f64) -> usize {
        // The tolerance (10⁻⁸ of a bin) absorbs rounding of exact angles.
        let k = (angle / BIN_DEGREES - 1e-8).ceil() - 1.0;
        if k.is_nan() || k < 0.0 {
            0
        } else {
            (k as usize).min(N_BINS - 1)
        }
    }

    /// Counts one face in bin `bin` (clamped to the last), for a caller that
    /// already knows the bin without the angle.
    pub fn add_to_bin(&mut self, bin: usize) {
        self.counts[bin.min(N_BINS - 1)] += 1;
    }

    /// Counts one face by its smallest angle in degrees; `None` counts as degenerate.
    pub fn add(&mut self, angle: Option<f64>) {
        match angle {
            Some(a) => self.counts[Self::bin_of(a)] += 1,
            None => self.degenerate += 1,
        }
    }

    /// All faces counted, degenerate ones included.
    pub fn total(&self) -> u64 {
        self.counts.iter().sum::<u64>() + self.degenerate
    }

    /// The bins worth showing: the twelve triangle bins, or up to the last
    /// non-empty bin for polygons with wider angles.
    pub fn shown_bins(&self) -> usize {
        let last = self
            .counts
            .iter()
            .rposition(|&c| c > 0)
            .map_or(0, |i| i + 1);
        last.max(TRIANGLE_BINS)
    }

    /// The bin's label, e.g. `25–30°`.
    pub fn bin_label(i: usize) -> String {
        let lo = i * BIN_DEGREES as usize;
        format!("{lo}–{}°", lo + BIN_DEGREES as usize)
    }

    /// A plain-text table with one bar per bin, `width` characters for the
    /// largest count.
    pub fn to_text(&self, width: usize) -> String {
        let max = self.counts.iter().copied().max().unwrap_or(0).max(1);
        let mut out = String::from("min angle   faces\n");
        for i in 0..self.shown_bins() {
            let c = self.counts[i];
            // Round up so every non-empty bin shows at least one mark.
            let bar = (c as u128 * width as u128).div_ceil(max as u128) as usize;
            let line = format!("{:<9} {c:>9} {}", Self::bin_label(i), "#".repeat(bar));
            out.push_str(line.trim_end());
            out.push('\n');
        }
        if self.degenerate > 0 {
            let _ = writeln!(out, "{:<9} {:>9}", "undefined", self.degenerate);
        }
        out
    }
}

/// The histogram of every face's minimum angle.
pub fn min_angle_histogram(mesh: &Mesh) -> Histogram {
    let mut h = Histogram::empty();
    for f in mesh.faces() {
        h.add(face_min_angle(mesh, f));
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::dvec3;

    #[test]
    fn corner_angles() {
        let right = [dvec3(0., 0., 0.), dvec3(1., 0., 0.), dvec3(0., 1., 0.)];
        assert!((min_corner_angle(&right).unwrap() - 45.0).abs() < 1e-12);
        let s3 = 3f64.sqrt();
        let eq = [dvec3(0., 0., 0.), dvec3(2., 0., 0.), dvec3(1., s3, 0.)];
        assert!((min_corner_angle(&eq).unwrap() - 60.0).abs() < 1e-12);
        let flat = [dvec3(0., 0., 0.), dvec3(1., 0., 0.), dvec3(2., 0., 0.)];
        assert_eq!(min_corner_angle(&flat), Some(0.0));
        let dup = [dvec3(0., 0., 0.), dvec3(0., 0., 0.), dvec3(2., 0., 0.)];
        assert_eq!(min_corner_angle(&dup), None);
    }

    #[test]
    fn bins_are_closed_above() {
        assert_eq!(Histogram::bin_of(0.0), 0);
        assert_eq!(Histogram::bin_of(5.0), 0);
        assert_eq!(Histogram::bin_of(5.001), 1);
        assert_eq!(Histogram::bin_of(45.0 + 1e-12), 8);
        assert_eq!(Histogram::bin_of(60.0 - 1e-12), 11);
        assert_eq!(Histogram::bin_of(60.0 + 1e-12), 11);
        assert_eq!(Histogram::bin_of(179.9), 35);
        assert_eq!(Histogram::bin_of(500.0), 35);
        assert_eq!(Histogram::bin_of(f64::NAN), 0);
    }

    #[test]
    fn text_lists_triangle_bins_and_degenerates() {
        let mut h = Histogram::empty();
        h.add(Some(45.0));
        h.add(Some(45.0));
        h.add(Some(12.0));
        h.add(None);
        let t = h.to_text(10);
        assert_eq!(t.lines().count(), 1 + 12 + 1, "{t}");
        let row = |label: &str| -> Vec<String> {
            let line = t
                .lines()
                .find(|l| l.starts_with(label))
                .unwrap_or_else(|| panic!("{label} in {t}"));
            line.split_whitespace().map(String::from).collect()
        };
        assert_eq!(row("40–45°"), ["40–45°", "2", "##########"]);
        assert_eq!(row("10–15°"), ["10–15°", "1", "#####"]);
        assert_eq!(row("0–5°"), ["0–5°", "0"]);
        assert_eq!(row("undefined"), ["undefined", "1"]);
        assert!(t.lines().all(|l| l == l.trim_end()));
        assert_eq!(h.total(), 4);
    }
}
