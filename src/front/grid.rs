//! A uniform grid over the domain's bounding box holding the front edges,
//! each filed under the cell of its origin. Cells are intrusive doubly
//! linked lists, so insert and remove are O(1) and a query costs the
//! number of cells it touches plus the edges found.

use glam::DVec2;

use super::loops::NONE;

pub(crate) struct Grid {
    lo: DVec2,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    head: Vec<u32>,
    /// Per item: its list links and its cell (NONE when not filed).
    nodes: Vec<Node>,
}

#[derive(Clone, Copy)]
struct Node {
    next: u32,
    prev: u32,
    cell: u32,
}

impl Node {
    const UNFILED: Node = Node {
        next: NONE,
        prev: NONE,
        cell: NONE,
    };
}

/// At most this many cells, whatever h is (the grid then just holds more per cell).
const MAX_CELLS: f64 = 1.6e7;

impl Grid {
    /// A grid over `[lo, hi]` with cells of about `cell` (enlarged if that
    /// would make too many).
    pub(crate) fn new(lo: DVec2, hi: DVec2, cell: f64) -> Grid {
        let ext = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
        let cell = cell
            .max((ext.x * ext.y / MAX_CELLS).sqrt())
            .max(f64::MIN_POSITIVE);
        let nx = ((ext.x / cell).ceil() as usize).clamp(1, 1 << 24);
        let ny = ((ext.y / cell).ceil() as usize).clamp(1, 1 << 24);
        Grid {
            lo,
            inv_cell: 1.0 / cell,
            nx,
            ny,
            head: vec![NONE; nx * ny],
            nodes: Vec::new(),
        }
    }

    #[inline]
    fn coords(&self, p: DVec2) -> (usize, usize) {
        let t = (p - self.lo) * self.inv_cell;
        // `as` saturates, and NaN cannot occur for validated input.
        (
            (t.x.max(0.0) as usize).min(self.nx - 1),
            (t.y.max(0.0) as usize).min(self.ny - 1),
        )
    }

    /// Room for items with ids below `n` without regrowing, if it can be had
    /// (a hint, as [`crate::mesh::Mesh::reserve`]).
    pub(crate) fn reserve(&mut self, n: usize) {
        let _ = self.nodes.try_reserve(n.saturating_sub(self.nodes.len()));
    }

    /// Bytes of the cell heads for a grid [`Grid::new`] would make.
    pub(crate) fn head_bytes(lo: DVec2, hi: DVec2, cell: f64) -> f64 {
        let ext = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
        let cells = (ext.x / cell).ceil() * (ext.y / cell).ceil();
        4.0 * cells.min(MAX_CELLS)
    }

    #[inline]
    pub(crate) fn insert(&mut self, item: u32, p: DVec2) {
        let i = item as usize;
        if self.nodes.len() <= i {
            self.nodes.resize(i + 1, Node::UNFILED);
        }
        let (cx, cy) = self.coords(p);
        let c = cy * self.nx + cx;
        let h = self.head[c];
        self.nodes[i] = Node {
            next: h,
            prev: NONE,
            cell: c as u32,
        };
        if h != NONE {
            self.nodes[h as usize].prev = item;
        }
        self.head[c] = item;
    }

    pub(crate) fn remove(&mut self, item: u32) {
        let Node { next, prev, cell } = self.nodes[item as usize];
        if prev == NONE {
            self.head[cell as usize] = next;
        } else {
            self.nodes[prev as usize].next = next;
        }
        if next != NONE {
            self.nodes[next as usize].prev = prev;
        }
        self.nodes[item as usize] = Node::UNFILED;
    }

    /// Whether `hit` holds for some item filed in a cell meeting the box
    /// `[lo, hi]`; stops at the first.
    #[inline]
    pub(crate) fn any_in_box(
        &self,
        lo: DVec2,
        hi: DVec2,
        mut hit: impl FnMut(u32) -> bool,
    ) -> bool {
        let (x0, y0) = self.coords(lo);
        let (x1, y1) = self.coords(hi);
        for cy in y0..=y1 {
            for cx in x0..=x1 {
                let mut it = self.head[cy * self.nx + cx];
                while it != NONE {
                    if hit(it) {
                        return true;
                    }
                    it = self.nodes[it as usize].next;
                }
            }
        }
        false
    }

    /// Calls `f` for every item filed in a cell meeting the box `[lo, hi]`.
    #[inline]
    pub(crate) fn for_each_in_box(&self, lo: DVec2, hi: DVec2, mut f: impl FnMut(u32)) {
        self.any_in_box(lo, hi, |i| {
            f(i);
            false
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn insert_query_remove() {
        let mut g = Grid::new(DVec2::ZERO, DVec2::ONE, 0.1);
        g.insert(0, DVec2::new(0.05, 0.05));
        g.insert(1, DVec2::new(0.95, 0.95));
        g.insert(2, DVec2::new(0.06, 0.04));
        let found = |g: &Grid, lo: DVec2, hi: DVec2| {
            let mut v = vec![];
            g.for_each_in_box(lo, hi, |i| v.push(i));
            v.sort();
            v
        };
        assert_eq!(found(&g, DVec2::ZERO, DVec2::splat(0.09)), vec![0, 2]);
        g.remove(2);
        assert_eq!(found(&g, DVec2::ZERO, DVec2::splat(0.09)), vec![0]);
        assert_eq!(found(&g, DVec2::splat(-5.0), DVec2::splat(5.0)), vec![0, 1]);
    }
}
