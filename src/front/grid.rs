//! A grid over the domain's bounding box holding the front edges, each
//! filed under the cell of its midpoint. Cells are intrusive doubly linked
//! lists, so insert and remove are O(1) and a query costs the number of
//! cells it touches plus the edges found.
//!
//! Where the size field is far below the top cells' size (near small
//! features of a graded mesh), a top cell is a quadtree: its children are
//! cells of half the size, down to about the local size. An edge is filed
//! in the deepest cell at least as large as the edge itself, so every
//! point of it lies within half a cell of that cell (its *loose* box), and
//! a query descends only into cells whose loose box meets the query box.
//! A uniform field makes no children: the flat grid, unchanged.

use glam::DVec2;

use super::loops::NONE;

pub(crate) struct Grid {
    lo: DVec2,
    cell: f64,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// Per cell (the nx·ny top cells first, then children in fours): the
    /// first item filed there.
    head: Vec<u32>,
    /// Per cell: its first child cell, or NONE (a leaf). Empty when flat.
    kids: Vec<u32>,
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
/// Quadtree levels below a top cell (2^-24 of its size).
const MAX_DEPTH: u32 = 24;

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
            cell,
            inv_cell: 1.0 / cell,
            nx,
            ny,
            head: vec![NONE; nx * ny],
            kids: Vec::new(),
            nodes: Vec::new(),
        }
    }

    /// [`Grid::new`], each top cell split (as a quadtree) while `want` of
    /// its box is below half its size; `estimate` (triangles) bounds the
    /// number of cells made.
    pub(crate) fn adaptive(
        lo: DVec2,
        hi: DVec2,
        cell: f64,
        estimate: usize,
        want: &dyn Fn(DVec2, DVec2) -> f64,
    ) -> Grid {
        let mut g = Grid::new(lo, hi, cell);
        let budget = g.head.len() + estimate / 2 + (1 << 16);
        let mut stack: Vec<(u32, DVec2, f64, u32)> = Vec::new();
        for cy in 0..g.ny {
            for cx in 0..g.nx {
                let corner = g.lo + DVec2::new(cx as f64, cy as f64) * g.cell;
                stack.push(((cy * g.nx + cx) as u32, corner, g.cell, 0));
            }
        }
        while let Some((c, corner, size, depth)) = stack.pop() {
            if depth >= MAX_DEPTH || g.head.len() + 4 > budget {
                continue;
            }
            if want(corner, corner + DVec2::splat(size)) >= 0.5 * size {
                continue;
            }
            if g.kids.is_empty() {
                g.kids = vec![NONE; g.head.len()];
            }
            let first = g.head.len() as u32;
            g.head.extend([NONE; 4]);
            g.kids.extend([NONE; 4]);
            g.kids[c as usize] = first;
            let half = 0.5 * size;
            for q in 0..4u32 {
                let off = DVec2::new((q & 1) as f64, (q >> 1) as f64) * half;
                stack.push((first + q, corner + off, half, depth + 1));
            }
        }
        g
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

    /// Files a point.
    #[inline]
    pub(crate) fn insert(&mut self, item: u32, p: DVec2) {
        self.insert_sized(item, p, 0.0);
    }

    /// Files an item reaching `len / 2` round `p` in the deepest cell at
    /// least `len` wide.
    #[inline]
    pub(crate) fn insert_sized(&mut self, item: u32, p: DVec2, len: f64) {
        let i = item as usize;
        if self.nodes.len() <= i {
            self.nodes.resize(i + 1, Node::UNFILED);
        }
        let (cx, cy) = self.coords(p);
        let mut c = cy * self.nx + cx;
        if !self.kids.is_empty() {
            c = self.descend(c, cx, cy, p, len);
        }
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

    /// The deepest cell below top cell `c` (at `cx`, `cy`) holding `p`
    /// whose size is at least `len`. Out of line: a flat grid's insert
    /// stays as small as it was before the quadtree.
    #[inline(never)]
    fn descend(&self, mut c: usize, cx: usize, cy: usize, p: DVec2, len: f64) -> usize {
        let mut size = self.cell;
        let mut corner = self.lo + DVec2::new(cx as f64, cy as f64) * size;
        while self.kids[c] != NONE && len <= 0.5 * size {
            size *= 0.5;
            let qx = usize::from(p.x >= corner.x + size);
            let qy = usize::from(p.y >= corner.y + size);
            corner += DVec2::new(qx as f64, qy as f64) * size;
            c = self.kids[c] as usize + qx + 2 * qy;
        }
        c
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

    /// Whether `hit` holds for some item that may come within the box
    /// `[lo, hi]`, given that items filed in a top cell reach at most
    /// `reach` beyond it; stops at the first. (Hot callers use the
    /// [`any_in_box!`] macro instead, which inlines `hit` on both paths.)
    #[inline]
    pub(crate) fn any_in_box(
        &self,
        lo: DVec2,
        hi: DVec2,
        reach: f64,
        mut hit: impl FnMut(u32) -> bool,
    ) -> bool {
        if self.is_flat() {
            self.any_in_flat(lo, hi, reach, hit)
        } else {
            self.any_in_tree(lo, hi, reach, &mut hit)
        }
    }

    /// Whether no top cell has children (a uniform field's grid).
    #[inline]
    pub(crate) fn is_flat(&self) -> bool {
        self.kids.is_empty()
    }

    /// [`Grid::any_in_box`] of a flat grid: its loop written out, so that
    /// `hit` is inlined into it (called through a shared helper it was not
    /// inlined into the mesher's checks: +16% instructions on the square).
    #[inline]
    pub(crate) fn any_in_flat(
        &self,
        lo: DVec2,
        hi: DVec2,
        reach: f64,
        mut hit: impl FnMut(u32) -> bool,
    ) -> bool {
        let r = DVec2::splat(reach);
        let (x0, y0) = self.coords(lo - r);
        let (x1, y1) = self.coords(hi + r);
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

    /// [`Grid::any_in_box`] when some top cells have children (out of
    /// line: the flat path stays small).
    #[inline(never)]
    pub(crate) fn any_in_tree<F: FnMut(u32) -> bool>(
        &self,
        lo: DVec2,
        hi: DVec2,
        reach: f64,
        hit: &mut F,
    ) -> bool {
        // A child's loose box reaches a quarter of a top cell beyond it.
        let r = DVec2::splat(reach.max(0.25 * self.cell));
        let (x0, y0) = self.coords(lo - r);
        let (x1, y1) = self.coords(hi + r);
        for cy in y0..=y1 {
            for cx in x0..=x1 {
                let c = cy * self.nx + cx;
                if self.scan(c, hit) {
                    return true;
                }
                if self.kids[c] != NONE {
                    let corner = self.lo + DVec2::new(cx as f64, cy as f64) * self.cell;
                    if self.any_below(c, corner, self.cell, (lo, hi), hit) {
                        return true;
                    }
                }
            }
        }
        false
    }

    #[inline]
    fn scan<F: FnMut(u32) -> bool>(&self, c: usize, hit: &mut F) -> bool {
        let mut it = self.head[c];
        while it != NONE {
            if hit(it) {
                return true;
            }
            it = self.nodes[it as usize].next;
        }
        false
    }

    /// [`Grid::any_in_box`] over the children of cell `c` (at `corner`,
    /// `size` wide) whose loose boxes meet the query box.
    fn any_below<F: FnMut(u32) -> bool>(
        &self,
        c: usize,
        corner: DVec2,
        size: f64,
        (lo, hi): (DVec2, DVec2),
        hit: &mut F,
    ) -> bool {
        let first = self.kids[c] as usize;
        let half = 0.5 * size;
        for q in 0..4 {
            let k = first + q;
            let at = corner + DVec2::new((q & 1) as f64, (q >> 1) as f64) * half;
            let slack = DVec2::splat(0.5 * half);
            let (klo, khi) = (at - slack, at + DVec2::splat(half) + slack);
            if klo.cmpgt(hi).any() || khi.cmplt(lo).any() {
                continue;
            }
            if self.scan(k, hit) {
                return true;
            }
            if self.kids[k] != NONE && self.any_below(k, at, half, (lo, hi), hit) {
                return true;
            }
        }
        false
    }

    /// Calls `f` for every item [`Grid::any_in_box`] would look at.
    #[inline]
    pub(crate) fn for_each_in_box(&self, lo: DVec2, hi: DVec2, reach: f64, mut f: impl FnMut(u32)) {
        self.any_in_box(lo, hi, reach, |i| {
            f(i);
            false
        });
    }
}

/// [`Grid::any_in_box`] with the closure `hit` written out once per path
/// (flat grid, quadtree). A closure called from two places is compiled on
/// its own and called per item; each copy here has one caller and is
/// inlined into its loop. On the uniform square the shared closure cost
/// 8% more instructions than the grid before the quadtree.
macro_rules! any_in_box {
    ($grid:expr, $lo:expr, $hi:expr, $reach:expr, $hit:expr) => {{
        let (grid, lo, hi, reach) = (&$grid, $lo, $hi, $reach);
        if grid.is_flat() {
            grid.any_in_flat(lo, hi, reach, $hit)
        } else {
            grid.any_in_tree(lo, hi, reach, &mut $hit)
        }
    }};
}
pub(crate) use any_in_box;

#[cfg(test)]
mod tests {
    use super::*;

    fn found(g: &Grid, lo: DVec2, hi: DVec2, reach: f64) -> Vec<u32> {
        let mut v = vec![];
        g.for_each_in_box(lo, hi, reach, |i| v.push(i));
        v.sort();
        v
    }

    #[test]
    fn insert_query_remove() {
        let mut g = Grid::new(DVec2::ZERO, DVec2::ONE, 0.1);
        g.insert(0, DVec2::new(0.05, 0.05));
        g.insert(1, DVec2::new(0.95, 0.95));
        g.insert(2, DVec2::new(0.06, 0.04));
        assert_eq!(found(&g, DVec2::ZERO, DVec2::splat(0.09), 0.0), vec![0, 2]);
        g.remove(2);
        assert_eq!(found(&g, DVec2::ZERO, DVec2::splat(0.09), 0.0), vec![0]);
        assert_eq!(
            found(&g, DVec2::splat(-5.0), DVec2::splat(5.0), 0.0),
            vec![0, 1]
        );
    }

    /// Fine cells near the origin: short items go deep, long ones stay up,
    /// and every item meeting a query box is found.
    #[test]
    fn an_adaptive_grid_finds_what_a_flat_one_does() {
        let want = |lo: DVec2, _: DVec2| 0.001 + 0.3 * lo.length();
        let mut g = Grid::adaptive(DVec2::ZERO, DVec2::ONE, 0.5, 10_000, &want);
        assert!(g.head.len() > 4, "{}", g.head.len());
        let items: Vec<(DVec2, f64)> = (0..400)
            .map(|i| {
                let t = i as f64 / 400.0;
                (DVec2::new(t * t, (7.0 * t).fract() * t), 0.002 + 0.2 * t)
            })
            .collect();
        for (i, &(p, len)) in items.iter().enumerate() {
            g.insert_sized(i as u32, p, len);
        }
        for k in 0..50 {
            let c = DVec2::new((k as f64 * 0.37).fract(), (k as f64 * 0.61).fract()) * 0.6;
            let (lo, hi) = (c, c + DVec2::splat(0.01 + 0.002 * k as f64));
            let got = found(&g, lo, hi, 0.5 * 0.202);
            for (i, &(p, len)) in items.iter().enumerate() {
                let r = DVec2::splat(0.5 * len);
                let meets = (p - r).cmple(hi).all() && (p + r).cmpge(lo).all();
                assert!(
                    !meets || got.contains(&(i as u32)),
                    "item {i} missed in box {k}"
                );
            }
        }
    }
}
