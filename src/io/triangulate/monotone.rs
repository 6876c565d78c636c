//! O(n log n) triangulation of a simple polygon: a sweep from top to bottom
//! adds diagonals at split and merge corners until every piece is
//! y-monotone (de Berg et al., *Computational Geometry*, ch. 3), and each
//! piece is triangulated with one stack pass. Every predicate is exact
//! (`orient2d`); ties in y are broken by x, as if the plane were turned a
//! little. Anything a simple polygon cannot produce — repeated points, a
//! spike, crossing edges — makes it give up (`None`), and so does a result
//! that is not n − 2 anticlockwise triangles: the caller then ear-clips.

use glam::DVec2;

use crate::geom::orient2d;

/// Triangles (anticlockwise local corner triples) of the anticlockwise
/// polygon `pts`, or `None` when it is not simple enough for the sweep.
pub(super) fn triangulate(pts: &[DVec2]) -> Option<Vec<[u32; 3]>> {
    let n = pts.len();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by(|&a, &b| above(pts, b, a).cmp(&above(pts, a, b)).then(a.cmp(&b)));
    if order
        .windows(2)
        .any(|w| pts[w[0] as usize] == pts[w[1] as usize])
    {
        return None;
    }
    let diagonals = Sweep::new(pts).run(&order)?;
    let pieces = pieces(pts, &diagonals)?;
    let mut out = Vec::with_capacity(n - 2);
    for piece in pieces {
        monotone_piece(pts, &piece, &mut out)?;
    }
    let valid = out.len() == n - 2
        && out
            .iter()
            .all(|t| orient2d(pts[t[0] as usize], pts[t[1] as usize], pts[t[2] as usize]) > 0.0);
    valid.then_some(out)
}

/// `a` comes before `b` in the sweep: higher, or as high and to the left.
fn above(pts: &[DVec2], a: u32, b: u32) -> bool {
    let (p, q) = (pts[a as usize], pts[b as usize]);
    p.y > q.y || (p.y == q.y && p.x < q.x)
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Start,
    Split,
    End,
    Merge,
    /// Interior to the right: the boundary runs downwards here.
    RegularLeft,
    RegularRight,
}

const NIL: u32 = u32::MAX;

#[derive(Clone, Copy, Default)]
struct Node {
    edge: u32,
    left: u32,
    right: u32,
    top: DVec2,
    bottom: DVec2,
}

/// The sweep line's edges (each `i` is the edge from corner `i` down to
/// `i + 1`, with the polygon's interior on its right), left to right, in
/// a treap; each with its helper corner.
struct Sweep<'p> {
    pts: &'p [DVec2],
    n: usize,
    kind: Vec<Kind>,
    helper: Vec<u32>,
    /// Treap nodes, each with its edge and the edge's ends: one cache line
    /// per node visited instead of four.
    nodes: Vec<Node>,
    /// The node holding each edge on the sweep line.
    node_of: Vec<u32>,
    root: u32,
    diagonals: Vec<[u32; 2]>,
    failed: bool,
}

impl<'p> Sweep<'p> {
    fn new(pts: &'p [DVec2]) -> Self {
        let n = pts.len();
        Sweep {
            pts,
            n,
            kind: Vec::new(),
            helper: vec![NIL; n],
            nodes: vec![Node::default(); n],
            node_of: vec![NIL; n],
            root: NIL,
            diagonals: Vec::new(),
            failed: false,
        }
    }

    fn prev(&self, i: u32) -> u32 {
        (i + self.n as u32 - 1) % self.n as u32
    }

    fn next(&self, i: u32) -> u32 {
        (i + 1) % self.n as u32
    }

    fn classify(&self, v: u32) -> Option<Kind> {
        let (u, w) = (self.prev(v), self.next(v));
        let turn = orient2d(
            self.pts[u as usize],
            self.pts[v as usize],
            self.pts[w as usize],
        );
        let (u_below, w_below) = (above(self.pts, v, u), above(self.pts, v, w));
        Some(match (u_below, w_below) {
            _ if u_below == w_below && turn == 0.0 => return None,
            (true, true) if turn > 0.0 => Kind::Start,
            (true, true) => Kind::Split,
            (false, false) if turn > 0.0 => Kind::End,
            (false, false) => Kind::Merge,
            (false, true) => Kind::RegularLeft,
            (true, false) => Kind::RegularRight,
        })
    }

    fn run(mut self, order: &[u32]) -> Option<Vec<[u32; 2]>> {
        self.kind = (0..self.n as u32)
            .map(|v| self.classify(v))
            .collect::<Option<_>>()?;
        for &v in order {
            self.event(v);
            if self.failed {
                return None;
            }
        }
        Some(self.diagonals)
    }

    fn event(&mut self, v: u32) {
        let e_prev = self.prev(v);
        match self.kind[v as usize] {
            Kind::Start => self.insert(v),
            Kind::End => {
                self.fix_up(v, e_prev);
                self.remove(e_prev, v);
            }
            Kind::Split => {
                if let Some(e) = self.left_of(v) {
                    self.diagonals.push([v, self.helper[e as usize]]);
                    self.helper[e as usize] = v;
                } else {
                    self.failed = true;
                }
                self.insert(v);
            }
            Kind::Merge => {
                self.fix_up(v, e_prev);
                self.remove(e_prev, v);
                self.fix_left(v);
            }
            Kind::RegularLeft => {
                self.fix_up(v, e_prev);
                self.replace(e_prev, v);
            }
            Kind::RegularRight => self.fix_left(v),
        }
    }

    /// A diagonal from `v` to edge `e`'s helper when that is a merge corner.
    fn fix_up(&mut self, v: u32, e: u32) {
        let h = self.helper[e as usize];
        if h != NIL && self.kind[h as usize] == Kind::Merge {
            self.diagonals.push([v, h]);
        }
    }

    fn fix_left(&mut self, v: u32) {
        match self.left_of(v) {
            Some(e) => {
                self.fix_up(v, e);
                self.helper[e as usize] = v;
            }
            None => self.failed = true,
        }
    }

    /// Whether `v` lies strictly to the right of edge `e`.
    fn right_of(&self, e: u32, v: u32) -> bool {
        let node = &self.nodes[e as usize];
        orient2d(node.top, node.bottom, self.pts[v as usize]) > 0.0
    }

    /// The edge directly left of `v` on the sweep line.
    fn left_of(&self, v: u32) -> Option<u32> {
        let (mut t, mut found) = (self.root, None);
        while t != NIL {
            if self.right_of(t, v) {
                found = Some(self.nodes[t as usize].edge);
                t = self.nodes[t as usize].right;
            } else {
                t = self.nodes[t as usize].left;
            }
        }
        found
    }

    /// Inserts the edge starting at `v` (its upper corner is `v` itself),
    /// in node `v`.
    fn insert(&mut self, v: u32) {
        self.place(v, v);
        let (l, r) = self.split(self.root, v);
        let l = self.merge(l, v);
        self.root = self.merge(l, r);
    }

    /// Node `t` holds the edge starting at `v`, with `v` as its helper.
    fn place(&mut self, t: u32, v: u32) {
        self.helper[v as usize] = v;
        let (top, bottom) = (self.pts[v as usize], self.pts[self.next(v) as usize]);
        let node = &mut self.nodes[t as usize];
        (node.edge, node.top, node.bottom) = (v, top, bottom);
        if t == v {
            (node.left, node.right) = (NIL, NIL);
        }
        self.node_of[v as usize] = t;
    }

    /// At a regular corner `v` with the interior on its right the edge
    /// ending at `v` hands its place on the sweep line to the one starting
    /// there: no search.
    fn replace(&mut self, e: u32, v: u32) {
        match std::mem::replace(&mut self.node_of[e as usize], NIL) {
            NIL => self.failed = true,
            t => self.place(t, v),
        }
    }

    /// Removes edge `e`, which ends at `v`: the first edge not left of `v`.
    fn remove(&mut self, e: u32, v: u32) {
        let (l, r) = self.split(self.root, v);
        let (first, rest) = self.split_first(r);
        if first == NIL || self.nodes[first as usize].edge != e {
            self.failed = true;
            return;
        }
        self.node_of[e as usize] = NIL;
        self.root = self.merge(l, rest);
    }

    /// Splits `t` into the edges left of corner `v` and the others.
    fn split(&mut self, t: u32, v: u32) -> (u32, u32) {
        if t == NIL {
            return (NIL, NIL);
        }
        if self.right_of(t, v) {
            let (l, r) = self.split(self.nodes[t as usize].right, v);
            self.nodes[t as usize].right = l;
            (t, r)
        } else {
            let (l, r) = self.split(self.nodes[t as usize].left, v);
            self.nodes[t as usize].left = r;
            (l, t)
        }
    }

    fn split_first(&mut self, t: u32) -> (u32, u32) {
        if t == NIL {
            return (NIL, NIL);
        }
        if self.nodes[t as usize].left == NIL {
            let rest = self.nodes[t as usize].right;
            self.nodes[t as usize].right = NIL;
            return (t, rest);
        }
        let (first, rest) = self.split_first(self.nodes[t as usize].left);
        self.nodes[t as usize].left = rest;
        (first, t)
    }

    fn merge(&mut self, a: u32, b: u32) -> u32 {
        if a == NIL || b == NIL {
            return a.min(b);
        }
        if priority(a) > priority(b) {
            let r = self.merge(self.nodes[a as usize].right, b);
            self.nodes[a as usize].right = r;
            a
        } else {
            let l = self.merge(a, self.nodes[b as usize].left);
            self.nodes[b as usize].left = l;
            b
        }
    }
}

/// A fixed pseudo-random treap priority (deterministic output).
fn priority(e: u32) -> u32 {
    (e.wrapping_add(1))
        .wrapping_mul(0x9E37_79B9)
        .rotate_left(13)
        ^ e
}

/// The faces the diagonals cut the polygon into, each anticlockwise.
fn pieces(pts: &[DVec2], diagonals: &[[u32; 2]]) -> Option<Vec<Vec<u32>>> {
    let n = pts.len();
    // Half-edges: 0..n the polygon's sides (i -> i+1), then each diagonal both ways.
    let mut ends: Vec<[u32; 2]> = (0..n as u32).map(|i| [i, (i + 1) % n as u32]).collect();
    for &[a, b] in diagonals {
        ends.extend([[a, b], [b, a]]);
    }
    // Each corner's outgoing half-edges (and its incoming side's reverse,
    // which bounds the outside), anticlockwise by direction, in one array.
    let mut start = vec![0u32; n + 1];
    for &[a, _] in &ends {
        start[a as usize + 1] += 2;
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill: Vec<u32> = start.clone();
    let mut flat = vec![(0u32, NIL); 2 * ends.len()];
    let mut put = |v: u32, item: (u32, u32)| {
        flat[fill[v as usize] as usize] = item;
        fill[v as usize] += 1;
    };
    for (h, &[a, b]) in ends.iter().enumerate() {
        put(a, (b, h as u32));
        // Every half-edge's reverse: diagonals list both ways already, so
        // only sides add theirs (outside, NIL).
        if h < n {
            put(b, (a, NIL));
        }
    }
    // A corner meets a handful of diagonals at most (each corner is the
    // helper of at most two edges), so lists are short and searched.
    for v in 0..n {
        let o = pts[v];
        let list = &mut flat[start[v] as usize..fill[v] as usize];
        list.sort_by(|x, y| by_angle(o, pts[x.0 as usize], pts[y.0 as usize]));
    }
    let out = |v: u32| &flat[start[v as usize] as usize..fill[v as usize] as usize];
    let mut seen = vec![false; ends.len()];
    let mut faces = Vec::new();
    for start in 0..ends.len() {
        if seen[start] {
            continue;
        }
        let mut face = Vec::new();
        let mut h = start as u32;
        loop {
            if seen[h as usize] {
                return None;
            }
            seen[h as usize] = true;
            let [a, b] = ends[h as usize];
            face.push(a);
            // Next along the face on the left: the outgoing half-edge at b
            // just clockwise of the way back to a.
            let list = out(b);
            let back = list.iter().position(|&(w, _)| w == a)?;
            let (_, next) = list[(back + list.len() - 1) % list.len()];
            if next == NIL {
                return None;
            }
            h = next;
            if h as usize == start {
                break;
            }
        }
        faces.push(face);
    }
    Some(faces)
}

/// Anticlockwise order of directions from `o`, starting along +x.
fn by_angle(o: DVec2, p: DVec2, q: DVec2) -> std::cmp::Ordering {
    let half = |d: DVec2| u8::from(!(d.y > 0.0 || (d.y == 0.0 && d.x > 0.0)));
    let (dp, dq) = (p - o, q - o);
    half(dp).cmp(&half(dq)).then_with(|| {
        0.0.partial_cmp(&orient2d(o, p, q))
            .unwrap_or(std::cmp::Ordering::Equal)
    })
}

/// One stack pass over a y-monotone piece (anticlockwise corner list).
fn monotone_piece(pts: &[DVec2], piece: &[u32], out: &mut Vec<[u32; 3]>) -> Option<()> {
    let m = piece.len();
    if m < 3 {
        return None;
    }
    let top = (0..m).min_by(|&a, &b| cmp_sweep(pts, piece[a], piece[b]))?;
    // Anticlockwise from the top the boundary runs down the left chain.
    let mut k = top;
    let mut sorted = Vec::with_capacity(m);
    loop {
        sorted.push((piece[k], true));
        let next = (k + 1) % m;
        if next == top || cmp_sweep(pts, piece[next], piece[k]).is_lt() {
            break;
        }
        k = next;
    }
    // The rest, from the bottom back up to the top, is the right chain.
    let mut j = (k + 1) % m;
    while j != top {
        let prev = (j + m - 1) % m;
        if prev != k && cmp_sweep(pts, piece[j], piece[prev]).is_gt() {
            return None;
        }
        sorted.push((piece[j], false));
        j = (j + 1) % m;
    }
    sorted.sort_by(|a, b| cmp_sweep(pts, a.0, b.0));
    let ccw = |a: u32, b: u32, c: u32| {
        if orient2d(pts[a as usize], pts[b as usize], pts[c as usize]) < 0.0 {
            [a, c, b]
        } else {
            [a, b, c]
        }
    };
    let mut stack = vec![sorted[0], sorted[1]];
    for &(u, left) in &sorted[2..m - 1] {
        let &(_, top_left) = stack.last()?;
        if left != top_left {
            for w in stack.windows(2) {
                out.push(ccw(u, w[0].0, w[1].0));
            }
            let last = *stack.last()?;
            stack = vec![last, (u, left)];
        } else {
            let mut last = stack.pop()?;
            while let Some(&t) = stack.last() {
                let (p, q, r) = (pts[t.0 as usize], pts[last.0 as usize], pts[u as usize]);
                let inside = if left {
                    orient2d(p, q, r) > 0.0
                } else {
                    orient2d(r, q, p) > 0.0
                };
                if !inside {
                    break;
                }
                out.push(ccw(u, last.0, t.0));
                last = stack.pop()?;
            }
            stack.push(last);
            stack.push((u, left));
        }
    }
    let (bottom, _) = sorted[m - 1];
    for w in stack.windows(2) {
        out.push(ccw(bottom, w[0].0, w[1].0));
    }
    Some(())
}

fn cmp_sweep(pts: &[DVec2], a: u32, b: u32) -> std::cmp::Ordering {
    above(pts, b, a).cmp(&above(pts, a, b))
}
