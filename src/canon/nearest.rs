//! Nearest remaining point within a tolerance, for `diff --tol`.
//!
//! A grid of cells one tolerance wide is linear only while a cell holds a
//! few points: with a tolerance much larger than the point spacing (`--tol
//! 10` on a unit-sized mesh) every query scanned one crowded cell and the
//! match went quadratic. A k-d tree with a count of the points still free
//! below each node answers each query in about O(log n) whatever the
//! tolerance, and skips subtrees whose points are all taken.
//!
//! Invariant: the tree is implicit in `order` — the node of the range
//! `lo..hi` is the point at `mid = (lo + hi) / 2`, split on `axis[mid]` (the
//! axis along which the range is widest, so a flat mesh never splits on its
//! constant z), with the range's smaller points (by that axis, then by index)
//! before `mid` and the larger after; `free[mid]` counts the points of
//! `lo..hi` not yet taken.

use glam::DVec3;

/// The points of one mesh side that a tolerance match may still use.
pub(crate) struct NearestFree<'p> {
    points: &'p [DVec3],
    /// Point indices in tree order.
    order: Vec<u32>,
    /// `slot[j]` = where point `j` sits in `order` (`u32::MAX`: not in the tree).
    slot: Vec<u32>,
    axis: Vec<u8>,
    free: Vec<u32>,
}

impl<'p> NearestFree<'p> {
    /// A tree over the points `j` of `points` with `usable(j)`.
    pub(crate) fn new(points: &'p [DVec3], usable: impl Fn(u32) -> bool) -> Self {
        let mut order: Vec<u32> = (0..points.len() as u32).filter(|&j| usable(j)).collect();
        let mut axis = vec![0; order.len()];
        build(points, &mut order, &mut axis);
        let mut slot = vec![u32::MAX; points.len()];
        for (s, &j) in order.iter().enumerate() {
            slot[j as usize] = s as u32;
        }
        let mut free = vec![0; order.len()];
        count_free(&mut free, 0, order.len());
        Self {
            points,
            order,
            slot,
            axis,
            free,
        }
    }

    /// The free point nearest to `p` within `tol` (ties: the smaller index),
    /// marked taken.
    pub(crate) fn take_nearest(&mut self, p: DVec3, tol: f64) -> Option<u32> {
        let mut best = None;
        self.search(p, tol, 0, self.order.len(), &mut best);
        let (_, j) = best?;
        self.take(j);
        Some(j)
    }

    fn search(&self, p: DVec3, tol: f64, lo: usize, hi: usize, best: &mut Option<(f64, u32)>) {
        if lo >= hi || self.free[(lo + hi) / 2] == 0 {
            return;
        }
        let mid = (lo + hi) / 2;
        let j = self.order[mid];
        let q = self.points[j as usize];
        let d = p.distance(q);
        let better = best.is_none_or(|(bd, bj)| d < bd || (d == bd && j < bj));
        if self.slot[j as usize] != u32::MAX && d <= tol && better {
            *best = Some((d, j));
        }
        let axis = usize::from(self.axis[mid]);
        let gap = p[axis] - q[axis];
        let (near, far) = if gap < 0.0 {
            ((lo, mid), (mid + 1, hi))
        } else {
            ((mid + 1, hi), (lo, mid))
        };
        self.search(p, tol, near.0, near.1, best);
        // Strictly farther than the best so far: nothing there can win, not
        // even a tie (ties need an equal distance).
        let reach = best.map_or(tol, |(bd, _)| bd);
        if gap.abs() <= reach {
            self.search(p, tol, far.0, far.1, best);
        }
    }

    /// Marks `j` taken: one walk from the root to its slot.
    fn take(&mut self, j: u32) {
        let s = self.slot[j as usize] as usize;
        self.slot[j as usize] = u32::MAX;
        let (mut lo, mut hi) = (0, self.order.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            self.free[mid] -= 1;
            match s.cmp(&mid) {
                std::cmp::Ordering::Less => hi = mid,
                std::cmp::Ordering::Greater => lo = mid + 1,
                std::cmp::Ordering::Equal => break,
            }
        }
    }
}

/// Arranges `order` into the implicit tree (see the module invariant);
/// `axis` is the slice of the axis array that lines up with `order`.
fn build(points: &[DVec3], order: &mut [u32], axis: &mut [u8]) {
    if order.len() <= 1 {
        return;
    }
    let split = widest_axis(points, order);
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&a, &b| {
        points[a as usize][split]
            .total_cmp(&points[b as usize][split])
            .then(a.cmp(&b))
    });
    axis[mid] = split as u8;
    let (left, right) = order.split_at_mut(mid);
    let (axis_left, axis_right) = axis.split_at_mut(mid);
    build(points, left, axis_left);
    build(points, &mut right[1..], &mut axis_right[1..]);
}

fn widest_axis(points: &[DVec3], order: &[u32]) -> usize {
    let first = points[order[0] as usize];
    let (lo, hi) = order.iter().fold((first, first), |(lo, hi), &j| {
        let p = points[j as usize];
        (lo.min(p), hi.max(p))
    });
    let extent = hi - lo;
    if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    }
}

fn count_free(free: &mut [u32], lo: usize, hi: usize) -> u32 {
    if lo >= hi {
        return 0;
    }
    let mid = (lo + hi) / 2;
    let n = 1 + count_free(free, lo, mid) + count_free(free, mid + 1, hi);
    free[mid] = n;
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The definition: the nearest free point within `tol`, ties by index.
    fn brute(points: &[DVec3], taken: &[bool], p: DVec3, tol: f64) -> Option<u32> {
        (0..points.len() as u32)
            .filter(|&j| !taken[j as usize])
            .map(|j| (p.distance(points[j as usize]), j))
            .filter(|&(d, _)| d <= tol)
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
            .map(|(_, j)| j)
    }

    fn coord() -> impl Strategy<Value = f64> {
        // Few distinct values, so ties and coincident points are common.
        (0i32..6).prop_map(|k| k as f64 * 0.5)
    }

    fn point() -> impl Strategy<Value = DVec3> {
        (coord(), coord(), coord()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        #[test]
        fn takes_what_the_definition_takes(
            points in prop::collection::vec(point(), 0..40),
            queries in prop::collection::vec(point(), 0..40),
            tol in 0.0f64..3.0,
        ) {
            let mut tree = NearestFree::new(&points, |_| true);
            let mut taken = vec![false; points.len()];
            for q in queries {
                let want = brute(&points, &taken, q, tol);
                prop_assert_eq!(tree.take_nearest(q, tol), want);
                if let Some(j) = want {
                    taken[j as usize] = true;
                }
            }
        }
    }

    #[test]
    fn a_tolerance_larger_than_the_data_stays_fast() {
        // 40k points in a unit cube, all within one tolerance of each other:
        // the grid scanned every point for every query (1.6e9 distances).
        let n = 40_000u32;
        let points: Vec<DVec3> = (0..n)
            .map(|i| {
                let f = |k: u32| ((i.wrapping_mul(k) % 1000) as f64) / 1000.0;
                DVec3::new(f(7919), f(104_729), f(1_299_709))
            })
            .collect();
        let mut tree = NearestFree::new(&points, |_| true);
        let matched = points
            .iter()
            .filter(|&&p| tree.take_nearest(p + DVec3::splat(1e-4), 10.0).is_some())
            .count();
        assert_eq!(matched, n as usize);
    }

    #[test]
    fn unusable_points_are_never_taken() {
        let points = [DVec3::ZERO, DVec3::X];
        let mut tree = NearestFree::new(&points, |j| j == 1);
        assert_eq!(tree.take_nearest(DVec3::ZERO, 5.0), Some(1));
        assert_eq!(tree.take_nearest(DVec3::ZERO, 5.0), None);
    }
}
