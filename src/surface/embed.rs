//! Positions in R³: an embedding where the surface has one (disk, cylinder,
//! Möbius band, torus, sphere), an immersion where it has none (the Klein
//! bottle's figure-8, RP² as Boy's surface). Each map is continuous on the
//! closed square and agrees on glued boundary points, so every vertex class
//! lands on one point (to rounding: the tests require 1e-12).

use std::f64::consts::{PI, TAU};

use glam::{DVec2, DVec3};

use super::kind::SurfaceKind;

/// Tube radii of the torus: the cylinder's axis bent into a circle, as in the paper.
pub const TORUS_R: f64 = 2.0;
/// The torus's tube radius (its centre circle has radius 2).
pub const TORUS_TUBE: f64 = 0.7;
/// The Möbius band's half-width is 0.4 around a unit circle.
const MOBIUS_WIDTH: f64 = 0.8;
/// The Klein bottle figure-8's distance from the axis.
const KLEIN_R: f64 = 2.0;

/// The point of the surface above square point `p`.
pub fn embed(kind: SurfaceKind, p: DVec2) -> DVec3 {
    let (x, y) = (p.x, p.y);
    match kind {
        SurfaceKind::Disk => DVec3::new(x, y, 0.0),
        SurfaceKind::Cylinder => {
            let u = TAU * x;
            DVec3::new(u.cos(), u.sin(), y)
        }
        SurfaceKind::Torus => {
            let (u, v) = (TAU * x, TAU * y);
            let ring = TORUS_R + TORUS_TUBE * v.cos();
            DVec3::new(ring * u.cos(), ring * u.sin(), TORUS_TUBE * v.sin())
        }
        SurfaceKind::Mobius => {
            let (u, v) = (TAU * x, MOBIUS_WIDTH * (y - 0.5));
            let ring = 1.0 + v * (u / 2.0).cos();
            DVec3::new(ring * u.cos(), ring * u.sin(), v * (u / 2.0).sin())
        }
        SurfaceKind::Klein => klein_figure8(TAU * y, TAU * x),
        SurfaceKind::Rp2 => boy(square_to_disk(p)),
        SurfaceKind::Sphere => folded_sphere(p),
    }
}

/// The figure-8 Klein bottle: the point at `(u, v)` equals the point at
/// `(u + 2π, −v)`, so with `u` along y and `v` along x the square's gluing
/// (0,y) ~ (1,y), (x,0) ~ (1−x,1) is respected.
fn klein_figure8(u: f64, v: f64) -> DVec3 {
    let (cu, su) = ((u / 2.0).cos(), (u / 2.0).sin());
    let ring = KLEIN_R + cu * v.sin() - su * (2.0 * v).sin();
    DVec3::new(
        ring * u.cos(),
        ring * u.sin(),
        su * v.sin() + cu * (2.0 * v).sin(),
    )
}

/// The square onto the closed unit disk, centre to centre, along rays: a
/// point at sup-norm radius ρ from the centre goes to Euclidean radius ρ.
/// It commutes with the point reflection p ↦ (1,1) − p, which on the
/// boundary is exactly RP²'s gluing, so glued points go to antipodes.
fn square_to_disk(p: DVec2) -> DVec2 {
    let s = 2.0 * p - DVec2::ONE;
    let len = s.length();
    if len == 0.0 {
        return DVec2::ZERO;
    }
    s * (s.x.abs().max(s.y.abs()) / len)
}

/// Boy's surface by the Bryant–Kusner parametrization of the closed unit
/// disk, which sends antipodal boundary points to one point.
fn boy(w: DVec2) -> DVec3 {
    let w = Complex(w.x, w.y);
    let w3 = w.mul(w).mul(w);
    let w4 = w3.mul(w);
    let w6 = w3.mul(w3);
    let den = w6
        .add(Complex(5f64.sqrt(), 0.0).mul(w3))
        .add(Complex(-1.0, 0.0));
    let g1 = -1.5 * w.mul(Complex(1.0, 0.0).sub(w4)).div(den).1;
    let g2 = -1.5 * w.mul(Complex(1.0, 0.0).add(w4)).div(den).0;
    let g3 = Complex(1.0, 0.0).add(w6).div(den).1 - 0.5;
    let g = DVec3::new(g1, g2, g3);
    g / g.length_squared()
}

#[derive(Clone, Copy)]
struct Complex(f64, f64);

impl Complex {
    fn add(self, o: Self) -> Self {
        Complex(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: Self) -> Self {
        Complex(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: Self) -> Self {
        Complex(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: Self) -> Self {
        let d = o.0 * o.0 + o.1 * o.1;
        Complex(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
}

/// The sphere from the square folded along its diagonal: the polar angle
/// follows u = (x + y)/2 from (0,0) (north pole) to (1,1) (south pole), and
/// the longitude runs across each anti-diagonal x + y = 2u from its end on
/// the bottom/right sides (longitude 0) to its mirror end on the left/top
/// sides (longitude 2π) — so (x,0) ~ (0,x) and (1,y) ~ (y,1) meet on one
/// meridian.
fn folded_sphere(p: DVec2) -> DVec3 {
    let u = (p.x + p.y) / 2.0;
    let half_width = (2.0 * u).min(2.0 - 2.0 * u);
    let t = if half_width > 0.0 {
        ((p.x - p.y) / half_width).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let (theta, phi) = (PI * u, PI * (1.0 - t));
    DVec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Boundary points glued by each kind's side maps, sampled densely.
    fn glued_pairs(kind: SurfaceKind) -> Vec<(DVec2, DVec2)> {
        let n = 97;
        kind.gluings()
            .iter()
            .flat_map(|g| g.node_pairs(n).collect::<Vec<_>>())
            .map(|(a, b)| {
                let unit =
                    |(i, j): (u32, u32)| DVec2::new(f64::from(i), f64::from(j)) / f64::from(n);
                (unit(a), unit(b))
            })
            .collect()
    }

    #[test]
    fn glued_points_land_on_one_point() {
        for kind in SurfaceKind::ALL {
            for (a, b) in glued_pairs(kind) {
                let d = embed(kind, a).distance(embed(kind, b));
                assert!(d < 1e-12, "{kind}: {a} and {b} are {d} apart");
            }
        }
    }

    #[test]
    fn the_maps_are_finite_and_land_on_their_surfaces() {
        for i in 0..=40 {
            for j in 0..=40 {
                let p = DVec2::new(f64::from(i), f64::from(j)) / 40.0;
                for kind in SurfaceKind::ALL {
                    assert!(embed(kind, p).is_finite(), "{kind} at {p}");
                }
                assert!((embed(SurfaceKind::Sphere, p).length() - 1.0).abs() < 1e-12);
                let c = embed(SurfaceKind::Cylinder, p);
                assert!((c.truncate().length() - 1.0).abs() < 1e-12);
                let t = embed(SurfaceKind::Torus, p);
                let ring = t.truncate().length() - TORUS_R;
                assert!((ring.hypot(t.z) - TORUS_TUBE).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn boy_is_not_degenerate() {
        // Distinct interior points go to distinct points (an immersion is
        // locally injective; a constant or collapsing map would fail).
        let a = embed(SurfaceKind::Rp2, DVec2::new(0.3, 0.4));
        let b = embed(SurfaceKind::Rp2, DVec2::new(0.31, 0.4));
        assert!(a.distance(b) > 1e-4);
    }

    #[test]
    fn the_sphere_fold_points_are_the_poles() {
        assert!(embed(SurfaceKind::Sphere, DVec2::ZERO).distance(DVec3::Z) < 1e-15);
        assert!(embed(SurfaceKind::Sphere, DVec2::ONE).distance(-DVec3::Z) < 1e-15);
    }
}
