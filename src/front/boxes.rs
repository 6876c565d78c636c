//! A static tree of axis-aligned boxes (a bounding-volume hierarchy), for
//! the PSLG stages that ask "which segments come near this one / this
//! point / this ray": built once in O(n log n), each query visits the
//! boxes that overlap it plus O(log n) nodes per overlap. It replaces sweeps
//! over one axis, which are quadratic when many segments share an x-range
//! (a comb of horizontal slits, chords across a fine circle).
//!
//! Queries visit in an order fixed by the input (no hashing), but callers
//! that put results into output sort them by their own key.

use glam::DVec2;

/// An axis-aligned box, closed on every side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    pub lo: DVec2,
    pub hi: DVec2,
}

impl Aabb {
    /// The box of the segment (or point, when `a == b`) from `a` to `b`.
    pub fn of(a: DVec2, b: DVec2) -> Aabb {
        Aabb {
            lo: a.min(b),
            hi: a.max(b),
        }
    }

    fn union(self, o: Aabb) -> Aabb {
        Aabb {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// Whether the closed boxes share a point.
    pub fn overlaps(&self, o: &Aabb) -> bool {
        self.lo.x <= o.hi.x && o.lo.x <= self.hi.x && self.lo.y <= o.hi.y && o.lo.y <= self.hi.y
    }

    fn centre(&self) -> DVec2 {
        (self.lo + self.hi) * 0.5
    }
}

/// Items per leaf: small enough that a leaf's scan is cheap, large enough
/// that the tree stays shallow.
const LEAF: usize = 8;

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// A leaf: `items[start..start + len]`; an inner node: children at
    /// `start` and `start + 1` in `nodes` (`len == 0`).
    start: u32,
    len: u32,
}

/// The tree over a list of boxes; queries report box indices.
#[derive(Clone, Debug)]
pub(crate) struct BoxTree {
    boxes: Vec<Aabb>,
    nodes: Vec<Node>,
    items: Vec<u32>,
}

impl BoxTree {
    pub fn new(boxes: Vec<Aabb>) -> BoxTree {
        let mut tree = BoxTree {
            items: (0..boxes.len() as u32).collect(),
            boxes,
            nodes: Vec::new(),
        };
        if !tree.boxes.is_empty() {
            tree.nodes.push(tree.leaf(0, tree.items.len()));
            tree.split(0);
        }
        tree
    }

    fn leaf(&self, start: usize, end: usize) -> Node {
        let bounds = self.items[start..end]
            .iter()
            .map(|&i| self.boxes[i as usize])
            .reduce(Aabb::union)
            .unwrap_or(Aabb::of(DVec2::ZERO, DVec2::ZERO));
        Node {
            bounds,
            start: start as u32,
            len: (end - start) as u32,
        }
    }

    /// Splits node `k` (a leaf) at the median of its box centres along
    /// the axis where they spread most, then its halves, depth first (an
    /// explicit stack: degenerate inputs must not recurse deeply).
    fn split(&mut self, root: usize) {
        let mut stack = vec![root];
        while let Some(k) = stack.pop() {
            let Node { start, len, .. } = self.nodes[k];
            let (start, len) = (start as usize, len as usize);
            if len <= LEAF {
                continue;
            }
            let span = self.items[start..start + len]
                .iter()
                .map(|&i| {
                    let c = self.boxes[i as usize].centre();
                    Aabb::of(c, c)
                })
                .reduce(Aabb::union)
                .map_or(DVec2::ZERO, |b| b.hi - b.lo);
            let axis = usize::from(span.y > span.x);
            let boxes = &self.boxes;
            let key = |i: &u32| (boxes[*i as usize].centre()[axis], *i);
            self.items[start..start + len].select_nth_unstable_by(len / 2, |a, b| {
                let (ka, kb) = (key(a), key(b));
                ka.0.total_cmp(&kb.0).then(ka.1.cmp(&kb.1))
            });
            let mid = start + len / 2;
            let first = self.nodes.len();
            let (left, right) = (self.leaf(start, mid), self.leaf(mid, start + len));
            self.nodes.extend([left, right]);
            self.nodes[k].start = first as u32;
            self.nodes[k].len = 0;
            stack.extend([first + 1, first]);
        }
    }

    /// Calls `visit` with the index of every box overlapping `q`.
    pub fn query(&self, q: &Aabb, mut visit: impl FnMut(usize)) {
        self.query_while(q, |i| {
            visit(i);
            true
        });
    }

    /// [`BoxTree::query`] until `visit` returns false; returns whether it
    /// ran to the end.
    pub fn query_while(&self, q: &Aabb, mut visit: impl FnMut(usize) -> bool) -> bool {
        let mut stack = if self.nodes.is_empty() {
            vec![]
        } else {
            vec![0usize]
        };
        while let Some(k) = stack.pop() {
            let node = self.nodes[k];
            if !node.bounds.overlaps(q) {
                continue;
            }
            let start = node.start as usize;
            if node.len == 0 {
                stack.extend([start + 1, start]);
                continue;
            }
            for &i in &self.items[start..start + node.len as usize] {
                if self.boxes[i as usize].overlaps(q) && !visit(i as usize) {
                    return false;
                }
            }
        }
        true
    }

    /// The indices of the boxes overlapping `q`, ascending.
    #[cfg(test)]
    pub fn overlapping(&self, q: &Aabb) -> Vec<usize> {
        let mut out = Vec::new();
        self.query(q, |i| out.push(i));
        out.sort_unstable();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn b(x0: f64, y0: f64, x1: f64, y1: f64) -> Aabb {
        Aabb::of(DVec2::new(x0, y0), DVec2::new(x1, y1))
    }

    /// Against brute force on a mix of long thin and small boxes: every
    /// overlap is reported, once, and nothing else.
    #[test]
    fn queries_match_brute_force() {
        let mut boxes = Vec::new();
        for k in 0..200 {
            let t = k as f64 / 200.0;
            boxes.push(b(0.0, t, 1.0, t)); // a comb of horizontal segments
            boxes.push(b(t, 0.3, t + 0.01, 0.31 + t * t)); // small and tall ones
        }
        boxes.push(b(0.5, 0.5, 0.5, 0.5)); // a point
        let tree = BoxTree::new(boxes.clone());
        for q in boxes
            .iter()
            .chain([&b(-1.0, -1.0, 2.0, 2.0), &b(3.0, 3.0, 4.0, 4.0)])
        {
            let want: Vec<usize> = (0..boxes.len()).filter(|&i| boxes[i].overlaps(q)).collect();
            assert_eq!(tree.overlapping(q), want, "{q:?}");
        }
        assert!(BoxTree::new(Vec::new()).overlapping(&boxes[0]).is_empty());
    }
}
