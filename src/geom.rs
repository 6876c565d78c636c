//! Geometry kernels shared by the mesher and the renderer: exact
//! orientation and incircle predicates (the `robust` crate, Shewchuk's
//! adaptive arithmetic), segment tests built only on them, and angles.
//!
//! Every yes/no decision the mesher takes about positions goes through
//! [`orient2d`]; floating-point arithmetic only *proposes* points.

use glam::DVec2;
use robust::Coord;

#[inline]
fn coord(p: DVec2) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

/// Exact sign of the area of `a, b, c`: positive when anticlockwise (c left
/// of a→b), negative when clockwise, zero exactly when collinear. The
/// magnitude is twice the area (approximately).
///
/// ```
/// use chimesh::{geom::orient2d, glam::DVec2};
///
/// let (a, b) = (DVec2::ZERO, DVec2::new(1.0, 1.0));
/// assert!(orient2d(a, b, DVec2::new(0.0, 1.0)) > 0.0);
/// assert!(orient2d(a, b, DVec2::new(1.0, 0.0)) < 0.0);
/// // Exactly zero on the line; a point off it by one ulp is seen as off it.
/// assert_eq!(orient2d(a, b, DVec2::new(0.5, 0.5)), 0.0);
/// let next = f64::from_bits(0.5_f64.to_bits() + 1);
/// assert!(orient2d(a, b, DVec2::new(0.5, next)) > 0.0);
/// ```
#[inline]
pub fn orient2d(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// Exact incircle test: positive when `d` lies inside the circle through the
/// anticlockwise triangle `a, b, c`.
#[inline]
pub fn incircle(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    robust::incircle(coord(a), coord(b), coord(c), coord(d))
}

/// Sign of orient2d as -1, 0, 1.
#[inline]
fn sign(a: DVec2, b: DVec2, c: DVec2) -> i8 {
    let o = orient2d(a, b, c);
    if o > 0.0 {
        1
    } else if o < 0.0 {
        -1
    } else {
        0
    }
}

/// For `c` collinear with `a, b`: true when `c` lies on the closed segment.
#[inline]
fn on_collinear_segment(a: DVec2, b: DVec2, c: DVec2) -> bool {
    c.x >= a.x.min(b.x) && c.x <= a.x.max(b.x) && c.y >= a.y.min(b.y) && c.y <= a.y.max(b.y)
}

/// True when the closed segments `p0p1` and `q0q1` share at least one point
/// (exact).
///
/// ```
/// use chimesh::{geom::segments_intersect, glam::DVec2};
///
/// let p = |x, y| DVec2::new(x, y);
/// assert!(segments_intersect(p(0.0, 0.0), p(2.0, 2.0), p(0.0, 2.0), p(2.0, 0.0)));
/// // Touching at an end point counts; parallel and apart does not.
/// assert!(segments_intersect(p(0.0, 0.0), p(1.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)));
/// assert!(!segments_intersect(p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0), p(1.0, 1.0)));
/// ```
pub fn segments_intersect(p0: DVec2, p1: DVec2, q0: DVec2, q1: DVec2) -> bool {
    // Disjoint boxes, or both ends of one segment strictly on one side of
    // the other's line, settle it early (both tests are exact).
    if p0.x.max(p1.x) < q0.x.min(q1.x)
        || q0.x.max(q1.x) < p0.x.min(p1.x)
        || p0.y.max(p1.y) < q0.y.min(q1.y)
        || q0.y.max(q1.y) < p0.y.min(p1.y)
    {
        return false;
    }
    let d1 = sign(q0, q1, p0);
    let d2 = sign(q0, q1, p1);
    if d1 * d2 > 0 {
        return false;
    }
    let d3 = sign(p0, p1, q0);
    let d4 = sign(p0, p1, q1);
    if d3 * d4 > 0 {
        return false;
    }
    if d1 * d2 < 0 && d3 * d4 < 0 {
        return true;
    }
    (d1 == 0 && on_collinear_segment(q0, q1, p0))
        || (d2 == 0 && on_collinear_segment(q0, q1, p1))
        || (d3 == 0 && on_collinear_segment(p0, p1, q0))
        || (d4 == 0 && on_collinear_segment(p0, p1, q1))
}

/// True when `c` lies on the closed segment `ab` (exact).
pub fn point_on_segment(a: DVec2, b: DVec2, c: DVec2) -> bool {
    sign(a, b, c) == 0 && on_collinear_segment(a, b, c)
}

/// Two segments sharing the endpoint `s` (`p = s→p1`, `q = s→q1`) overlap
/// beyond it exactly when they leave `s` in the same direction.
/// Inlined: the mesher's crossing test calls it per front edge near a
/// proposal (out of line it cost 2% of the uniform square's instructions).
#[inline]
pub fn same_direction(s: DVec2, p1: DVec2, q1: DVec2) -> bool {
    sign(s, p1, q1) == 0 && (p1 - s).dot(q1 - s) > 0.0
}

/// True when the direction `d` (from the apex `v`) lies in the closed sector
/// swept anticlockwise from direction `from` to direction `to`, all given as
/// points seen from `v`. A sector of zero or full turn (`from` and `to` in
/// the same direction) contains nothing, which makes callers reject it.
pub fn in_sector(v: DVec2, from: DVec2, to: DVec2, d: DVec2) -> bool {
    Sector::new(v, from, to).contains(d)
}

/// The closed sector of [`in_sector`], with its turn computed once for
/// several directions.
#[derive(Clone, Copy, Debug)]
pub struct Sector {
    v: DVec2,
    from: DVec2,
    to: DVec2,
    turn: i8,
}

impl Sector {
    /// The sector at `v` turning anticlockwise from direction `from` to `to`.
    pub fn new(v: DVec2, from: DVec2, to: DVec2) -> Sector {
        Sector {
            v,
            from,
            to,
            turn: sign(v, from, to),
        }
    }

    /// A zero-turn sector (`from` and `to` in the same direction): it
    /// contains nothing. Any other sector contains its two bounding rays.
    pub fn is_empty(&self) -> bool {
        self.turn == 0 && (self.from - self.v).dot(self.to - self.v) > 0.0
    }

    /// Whether the point `d` lies in the closed sector (see [`in_sector`]).
    pub fn contains(&self, d: DVec2) -> bool {
        let Sector { v, from, to, turn } = *self;
        match turn {
            1 => {
                let (a, b) = (sign(v, from, d), sign(v, d, to));
                a >= 0 && b >= 0 && !(a == 0 && b == 0)
            }
            // Reflex: inside unless strictly inside the convex complement.
            -1 => d != v && !(sign(v, to, d) > 0 && sign(v, d, from) > 0),
            _ => {
                if self.is_empty() {
                    false
                } else {
                    // A straight sector: the closed left half-plane of `from`.
                    let a = sign(v, from, d);
                    a > 0 || (a == 0 && (d - v).dot(from - v) != 0.0)
                }
            }
        }
    }
}

/// The angle at `v` swept anticlockwise from direction `v→from` to `v→to`,
/// in [0, 2π).
pub fn sweep_angle(v: DVec2, from: DVec2, to: DVec2) -> f64 {
    let (a, b) = (from - v, to - v);
    let ang = a.perp_dot(b).atan2(a.dot(b));
    if ang < 0.0 {
        ang + std::f64::consts::TAU
    } else {
        ang
    }
}

/// A monotone stand-in for [`sweep_angle`], in [0, 4) for [0, 2π): the
/// "diamond angle" of `v→to` measured from `v→from`. It orders and
/// compares angles (against [`pseudo_angle`] of a threshold) with one
/// division and no atan2.
#[inline]
pub fn sweep_pseudo(v: DVec2, from: DVec2, to: DVec2) -> f64 {
    let (a, b) = (from - v, to - v);
    diamond(a.dot(b), a.perp_dot(b))
}

/// The [`sweep_pseudo`] value of the angle `radians` (in [0, 2π)).
pub fn pseudo_angle(radians: f64) -> f64 {
    diamond(radians.cos(), radians.sin())
}

/// Diamond angle of the direction (x, y): 0, 1, 2, 3 on the axes,
/// monotone in between.
#[inline]
fn diamond(x: f64, y: f64) -> f64 {
    let l1 = x.abs() + y.abs();
    if l1 == 0.0 {
        return 0.0;
    }
    match (y >= 0.0, x >= 0.0) {
        (true, true) => y / l1,
        (true, false) => 1.0 - x / l1,
        (false, false) => 2.0 - y / l1,
        (false, true) => 3.0 + x / l1,
    }
}

/// `sweep_angle(v, from, to) >= θ` for θ in [0, π], given cos θ, without atan2.
#[inline]
pub fn sweep_at_least(v: DVec2, from: DVec2, to: DVec2, cos_theta: f64) -> bool {
    let (a, b) = (from - v, to - v);
    let cross = a.perp_dot(b);
    if cross < 0.0 {
        // Beyond a half turn.
        return true;
    }
    a.dot(b) <= cos_theta * (a.length_squared() * b.length_squared()).sqrt()
}

/// Whether every interior angle of the anticlockwise triangle `a, b, c` is
/// at least θ (θ ≤ 60°), given cos θ: the smallest angle is the one facing
/// the shortest side, so one law-of-cosines test decides, with no atan2.
#[inline]
pub fn min_angle_at_least(a: DVec2, b: DVec2, c: DVec2, cos_theta: f64) -> bool {
    min_angle_at_least_sq(
        b.distance_squared(c),
        c.distance_squared(a),
        a.distance_squared(b),
        cos_theta,
    )
}

/// [`min_angle_at_least`] given the squared sides opposite a, b and c (for
/// callers that already have two of them).
#[inline]
pub fn min_angle_at_least_sq(la: f64, lb: f64, lc: f64, cos_theta: f64) -> bool {
    let (short, x, y) = if la <= lb && la <= lc {
        (la, lb, lc)
    } else if lb <= lc {
        (lb, lc, la)
    } else {
        (lc, la, lb)
    };
    x + y - short <= 2.0 * cos_theta * (x * y).sqrt()
}

/// The smallest interior angle (radians) of the triangle `a, b, c`.
#[inline]
pub fn triangle_min_angle(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    AngleTerms::of(a, b, c).min_angle()
}

/// The largest interior angle (radians) of the triangle `a, b, c`.
#[inline]
pub fn triangle_max_angle(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    AngleTerms::of(a, b, c).max_angle()
}

/// The smallest and largest angle of a triangle as atan2 arguments: the
/// smallest faces the shortest side a, and tan A = 2|cross| / (b² + c² − a²)
/// (likewise the largest and the longest side). One atan2 per angle, exact
/// for slivers; `cot_*` order angles with no atan2 at all.
#[derive(Clone, Copy, Debug)]
pub struct AngleTerms {
    /// 2·|cross| = 4·area.
    pub y: f64,
    /// b² + c² − a² for the shortest side a.
    pub x_min: f64,
    /// The same for the longest side.
    pub x_max: f64,
}

impl AngleTerms {
    /// The terms of triangle `abc` (any orientation).
    #[inline]
    pub fn of(a: DVec2, b: DVec2, c: DVec2) -> AngleTerms {
        let (la, lb, lc) = (
            b.distance_squared(c),
            c.distance_squared(a),
            a.distance_squared(b),
        );
        let sum = la + lb + lc;
        AngleTerms {
            y: 2.0 * (b - a).perp_dot(c - a).abs(),
            x_min: sum - 2.0 * la.min(lb).min(lc),
            x_max: sum - 2.0 * la.max(lb).max(lc),
        }
    }
    /// The smallest angle, in radians.
    #[inline]
    pub fn min_angle(&self) -> f64 {
        self.y.atan2(self.x_min)
    }
    /// The largest angle, in radians.
    #[inline]
    pub fn max_angle(&self) -> f64 {
        self.y.atan2(self.x_max)
    }
    /// cot of the smallest angle: decreasing in the angle, ±∞ for a flat
    /// triangle (at 0 and π), so comparisons never meet a NaN.
    #[inline]
    pub fn cot_min(&self) -> f64 {
        cot(self.x_min, self.y)
    }
    /// cot of the largest angle (as [`AngleTerms::cot_min`]).
    #[inline]
    pub fn cot_max(&self) -> f64 {
        cot(self.x_max, self.y)
    }
}

/// cot of the angle atan2(y, x) for y ≥ 0, ±∞ at 0 and π.
#[inline]
fn cot(x: f64, y: f64) -> f64 {
    if y > 0.0 {
        x / y
    } else if x < 0.0 {
        f64::NEG_INFINITY
    } else {
        f64::INFINITY
    }
}

/// Interior angles (radians) of the triangle `a, b, c`.
pub fn triangle_angles(a: DVec2, b: DVec2, c: DVec2) -> [f64; 3] {
    let angle = |p: DVec2, q: DVec2, r: DVec2| {
        let (u, w) = (q - p, r - p);
        u.perp_dot(w).abs().atan2(u.dot(w))
    };
    [angle(a, b, c), angle(b, c, a), angle(c, a, b)]
}

/// Signed area of the triangle (positive when anticlockwise), floating point.
#[inline]
pub fn triangle_area(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    0.5 * (b - a).perp_dot(c - a)
}

/// The shape quality q = 4√3·area / Σℓ²: 1 for an equilateral triangle,
/// 0 for a degenerate one, negative when clockwise.
#[inline]
pub fn triangle_quality(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let s = (b - a).length_squared() + (c - b).length_squared() + (a - c).length_squared();
    if s == 0.0 {
        return 0.0;
    }
    4.0 * 3f64.sqrt() * triangle_area(a, b, c) / s
}

/// Signed area of a closed polygon (shoelace), positive when anticlockwise.
pub fn polygon_area(points: &[DVec2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| points[i].perp_dot(points[(i + 1) % n]))
        .sum::<f64>()
        * 0.5
}

/// Even–odd point-in-polygon test (exact orientation decides each crossing).
pub fn point_in_polygon(p: DVec2, polygon: &[DVec2]) -> bool {
    let n = polygon.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            // The edge crosses the horizontal line through p; p is left of it
            // when orient(lower, upper, p) > 0.
            let (lo, hi) = if a.y < b.y { (a, b) } else { (b, a) };
            if orient2d(lo, hi, p) > 0.0 {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    #[test]
    fn orientation_signs() {
        assert!(orient2d(v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)) > 0.0);
        assert!(orient2d(v(0.0, 0.0), v(0.0, 1.0), v(1.0, 0.0)) < 0.0);
        assert_eq!(orient2d(v(0.0, 0.0), v(1.0, 1.0), v(3.0, 3.0)), 0.0);
        // Nearly collinear: exact arithmetic still decides.
        let a = v(0.5, 0.5);
        let b = v(12.0, 12.0);
        let c = v(24.0, 24.0 + f64::EPSILON * 32.0);
        assert!(orient2d(a, b, c) > 0.0);
    }

    #[test]
    fn segment_intersections() {
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(1.0, 1.0),
            v(0.0, 1.0),
            v(1.0, 0.0)
        ));
        assert!(!segments_intersect(
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(0.0, 1.0),
            v(1.0, 1.0)
        ));
        // Touching at an endpoint counts.
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(1.0, 0.0),
            v(2.0, 5.0)
        ));
        // Collinear overlap and collinear disjoint.
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(2.0, 0.0),
            v(1.0, 0.0),
            v(3.0, 0.0)
        ));
        assert!(!segments_intersect(
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(2.0, 0.0),
            v(3.0, 0.0)
        ));
        assert!(point_on_segment(v(0.0, 0.0), v(2.0, 2.0), v(1.0, 1.0)));
        assert!(!point_on_segment(v(0.0, 0.0), v(2.0, 2.0), v(3.0, 3.0)));
    }

    #[test]
    fn sectors() {
        let o = v(0.0, 0.0);
        // Convex quarter sector from +x to +y.
        assert!(in_sector(o, v(1.0, 0.0), v(0.0, 1.0), v(1.0, 1.0)));
        assert!(in_sector(o, v(1.0, 0.0), v(0.0, 1.0), v(1.0, 0.0)));
        assert!(!in_sector(o, v(1.0, 0.0), v(0.0, 1.0), v(-1.0, 1.0)));
        // Reflex sector from +y round to +x (270°).
        assert!(in_sector(o, v(0.0, 1.0), v(1.0, 0.0), v(-1.0, -1.0)));
        assert!(!in_sector(o, v(0.0, 1.0), v(1.0, 0.0), v(1.0, 1.0)));
        // Straight sector: upper half-plane from +x to -x.
        assert!(in_sector(o, v(1.0, 0.0), v(-1.0, 0.0), v(0.0, 1.0)));
        assert!(!in_sector(o, v(1.0, 0.0), v(-1.0, 0.0), v(0.0, -1.0)));
        // Degenerate sector contains nothing.
        assert!(!in_sector(o, v(1.0, 0.0), v(2.0, 0.0), v(0.0, 1.0)));
    }

    #[test]
    fn pseudo_angles_order_like_angles() {
        let o = v(0.0, 0.0);
        let mut last = -1.0;
        for k in 0..720 {
            let t = k as f64 * std::f64::consts::PI / 360.0;
            let to = v(t.cos(), t.sin());
            let p = sweep_pseudo(o, v(1.0, 0.0), to);
            assert!(p > last, "not increasing at {k}");
            assert!((p - pseudo_angle(sweep_angle(o, v(1.0, 0.0), to))).abs() < 1e-12);
            last = p;
        }
        assert_eq!(pseudo_angle(std::f64::consts::FRAC_PI_2), 1.0);
    }

    #[test]
    fn smallest_and_largest_angles_match_the_three_angles() {
        for (a, b, c) in [
            (v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)),
            (v(0.0, 0.0), v(1.0, 0.0), v(0.5, 1e-9)),
            (v(0.3, -2.0), v(1.0, 5.0), v(-4.0, 0.25)),
        ] {
            let all = triangle_angles(a, b, c);
            let (lo, hi) = (
                all[0].min(all[1]).min(all[2]),
                all[0].max(all[1]).max(all[2]),
            );
            assert!((triangle_min_angle(a, b, c) - lo).abs() < 1e-12);
            assert!((triangle_max_angle(a, b, c) - hi).abs() < 1e-12);
            // The law-of-cosines test is for thresholds like 30°: it cannot
            // resolve a sliver's 10⁻⁷° angle, only tell it is below 1°.
            let cos = |deg: f64| deg.to_radians().cos();
            let margin = if lo.to_degrees() > 1.0 { 1e-6 } else { 1.0 };
            if lo.to_degrees() > margin {
                assert!(min_angle_at_least(a, b, c, cos(lo.to_degrees() - margin)));
            }
            assert!(!min_angle_at_least(a, b, c, cos(lo.to_degrees() + margin)));
        }
    }

    #[test]
    fn a_sector_holds_its_own_rays_unless_it_is_empty() {
        let o = v(0.0, 0.0);
        for (from, to) in [
            (v(1.0, 0.0), v(0.0, 1.0)),
            (v(1.0, 0.0), v(-1.0, 0.0)),
            (v(0.0, 1.0), v(1.0, 0.0)),
        ] {
            let s = Sector::new(o, from, to);
            assert!(!s.is_empty() && s.contains(from) && s.contains(to));
        }
        let empty = Sector::new(o, v(1.0, 0.0), v(2.0, 0.0));
        assert!(empty.is_empty() && !empty.contains(v(1.0, 0.0)));
    }

    #[test]
    fn angles_and_quality() {
        let s3 = 3f64.sqrt();
        let q = triangle_quality(v(0.0, 0.0), v(1.0, 0.0), v(0.5, s3 / 2.0));
        assert!((q - 1.0).abs() < 1e-12);
        let ang = triangle_angles(v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0));
        assert!((ang[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let sweep = sweep_angle(v(0.0, 0.0), v(1.0, 0.0), v(0.0, -1.0));
        for (deg, to, want) in [
            (30.0f64, v(1.0, 0.6), true),
            (30.0, v(1.0, 0.5), false),
            (90.0, v(-1.0, -0.1), true),
        ] {
            assert_eq!(
                sweep_at_least(v(0.0, 0.0), v(1.0, 0.0), to, deg.to_radians().cos()),
                want,
                "{deg} {to}"
            );
        }
        assert!((sweep - 1.5 * std::f64::consts::PI).abs() < 1e-12);
        assert!(point_in_polygon(
            v(0.5, 0.5),
            &[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)]
        ));
        assert!(!point_in_polygon(
            v(1.5, 0.5),
            &[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)]
        ));
    }
}
