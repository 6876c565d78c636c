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
    next: Vec<u32>,
    prev: Vec<u32>,
    cell: Vec<u32>,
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
            next: vec![],
            prev: vec![],
            cell: vec![],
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

    pub(crate) fn insert(&mut self, item: u32, p: DVec2) {
        let i = item as usize;
        if self.next.len() <= i {
            self.next.resize(i + 1, NONE);
            self.prev.resize(i + 1, NONE);
            self.cell.resize(i + 1, NONE);
        }
        let (cx, cy) = self.coords(p);
        let c = cy * self.nx + cx;
        let h = self.head[c];
        self.next[i] = h;
        self.prev[i] = NONE;
        if h != NONE {
            self.prev[h as usize] = item;
        }
        self.head[c] = item;
        self.cell[i] = c as u32;
    }

    pub(crate) fn remove(&mut self, item: u32) {
        let i = item as usize;
        let (n, p) = (self.next[i], self.prev[i]);
        if p == NONE {
            self.head[self.cell[i] as usize] = n;
        } else {
            self.next[p as usize] = n;
        }
        if n != NONE {
            self.prev[n as usize] = p;
        }
        self.cell[i] = NONE;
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
                    it = self.next[it as usize];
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
