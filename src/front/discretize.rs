//! Boundary discretization at target size h: every input segment is split
//! into the fewest equal parts of length ≤ h; every input vertex is kept.

use glam::DVec2;

use super::domain::Domain;
use super::sizing::{split_by_field, SizeField};

/// The discretized boundary loops, outer first, with the domain's
/// orientation. Each loop lists its vertices once (the closing edge is
/// implied); the input vertices are among them, in order.
pub fn discretize(domain: &Domain, h: f64) -> Vec<Vec<DVec2>> {
    domain.loops().map(|l| discretize_loop(l, h)).collect()
}

/// The discretized boundary loops at the size field's sizes: equal parts
/// of at most h when it is uniform ([`discretize`] bit for bit), else parts
/// following the field along each segment.
pub(crate) fn discretize_field(domain: &Domain, field: &SizeField) -> Vec<Vec<DVec2>> {
    if field.is_uniform() {
        return discretize(domain, field.cap());
    }
    domain
        .loops()
        .map(|l| {
            let mut out = Vec::new();
            for i in 0..l.len() {
                let (a, b) = (l[i], l[(i + 1) % l.len()]);
                out.push(a);
                out.extend(split_by_field(a, b, &|p| field.at(p, 0)));
            }
            out
        })
        .collect()
}

/// Number of parts for a segment of length `len`.
pub fn parts(len: f64, h: f64) -> usize {
    ((len / h).ceil() as usize).max(1)
}

fn discretize_loop(l: &[DVec2], h: f64) -> Vec<DVec2> {
    let mut out = Vec::new();
    for i in 0..l.len() {
        let (a, b) = (l[i], l[(i + 1) % l.len()]);
        let k = parts(a.distance(b), h);
        out.push(a);
        for j in 1..k {
            out.push(split_point(a, b, j, k));
        }
    }
    out
}

/// The point j/k of the way from `a` to `b`, as (a·(k−j) + b·j)/k: for
/// integer or dyadic coordinates the numerator is exact, so opposite sides
/// of a square get bit-identical coordinates (k/n computed, not accumulated).
pub(crate) fn split_point(a: DVec2, b: DVec2, j: usize, k: usize) -> DVec2 {
    let (wa, wb, kf) = ((k - j) as f64, j as f64, k as f64);
    DVec2::new((a.x * wa + b.x * wb) / kf, (a.y * wa + b.y * wb) / kf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_sides_are_uniform_and_identical() {
        for h in [0.3, 0.1, 0.07, 0.013] {
            let n = (1.0f64 / h).ceil() as usize;
            let loops = discretize(&Domain::square(1.0), h);
            let b = &loops[0];
            assert_eq!(b.len(), 4 * n);
            for k in 0..n {
                let t = k as f64 / n as f64;
                assert_eq!(b[k], DVec2::new(t, 0.0));
                assert_eq!(b[n + k], DVec2::new(1.0, t));
                assert_eq!(b[3 * n - k], DVec2::new(t, 1.0));
                assert_eq!(b[(4 * n - k) % (4 * n)], DVec2::new(0.0, t));
            }
        }
    }

    #[test]
    fn every_part_is_at_most_h_and_input_vertices_stay() {
        let d = Domain::key();
        let h = 0.037;
        let loops = discretize(&d, h);
        for (orig, disc) in d.loops().zip(&loops) {
            for v in orig {
                assert!(disc.contains(v));
            }
            for i in 0..disc.len() {
                assert!(disc[i].distance(disc[(i + 1) % disc.len()]) <= h * (1.0 + 1e-12));
            }
        }
    }
}
