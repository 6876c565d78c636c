//! The front: closed loops of directed edges with the unmeshed region on
//! their left. Each front edge mirrors one free half-edge of the mesh under
//! construction (`he`), except input boundary edges no triangle has touched
//! yet, which have no half-edge until their triangle is added.
//!
//! Edges live in an arena (ids never reused, so ids order edges by age and
//! break ties deterministically); loops carry an id and a length so a step
//! knows whether it splits one loop or merges two, and when a loop is down
//! to three edges.

use glam::DVec2;

use super::grid::Grid;

pub(crate) const NONE: u32 = u32::MAX;

#[derive(Clone, Copy, Debug)]
pub(crate) struct Edge {
    pub origin: u32,
    pub next: u32,
    pub prev: u32,
    /// The mesh's free half-edge along this edge, or NONE.
    pub he: u32,
    pub lp: u32,
    /// Length, rounded up to f32: stored once (edges never change their
    /// ends), never below the true length, so query reaches stay safe.
    pub len: f32,
    pub fails: u8,
    pub alive: bool,
}

pub(crate) struct Front {
    pub edges: Vec<Edge>,
    /// Edge count per loop id; 0 once the loop is closed.
    pub loop_len: Vec<u32>,
    pub grid: Grid,
    /// Vertex positions (the mesh's, in 2D).
    pub pts: Vec<DVec2>,
    /// Alive edge lengths, bucketed: how far a query box must reach.
    lengths: LengthHistogram,
    pub alive: usize,
    /// Edges without a mesh half-edge yet, a pair of twins counted once:
    /// the undirected front edges the mesh does not have yet.
    pub untouched: usize,
    /// Per initial edge: the front edge running the other way along the
    /// same segment (a constraint with the domain on both sides), or NONE.
    pub twin: Vec<u32>,
    /// Interior points (input vertices on no segment) no triangle has
    /// reached yet, by vertex id: each is a component of the front of its
    /// own, a degenerate inner boundary (χ −1 in the audit).
    pub free: Grid,
    pub n_free: usize,
}

impl Front {
    /// An empty front; `unit` (about h) scales the length histogram.
    pub(crate) fn new(grid: Grid, free: Grid, unit: f64) -> Front {
        Front {
            edges: Vec::new(),
            loop_len: Vec::new(),
            grid,
            pts: Vec::new(),
            lengths: LengthHistogram::new(unit),
            alive: 0,
            untouched: 0,
            twin: Vec::new(),
            free,
            n_free: 0,
        }
    }

    /// Adds a whole loop of untouched edges through the given vertices.
    pub(crate) fn add_loop(&mut self, vertices: &[u32]) -> u32 {
        let lp = self.loop_len.len() as u32;
        self.loop_len.push(vertices.len() as u32);
        let first = self.edges.len() as u32;
        let n = vertices.len() as u32;
        for (i, &v) in vertices.iter().enumerate() {
            let w = vertices[(i + 1) % vertices.len()];
            let e = self.add_edge(v, w, lp, NONE);
            self.edges[e as usize].next = first + (i as u32 + 1) % n;
            self.edges[e as usize].prev = first + (i as u32 + n - 1) % n;
        }
        lp
    }

    /// A new unlinked edge origin→dest.
    pub(crate) fn add_edge(&mut self, origin: u32, dest: u32, lp: u32, he: u32) -> u32 {
        let id = self.edges.len() as u32;
        let (p, q) = (self.pts[origin as usize], self.pts[dest as usize]);
        let len = round_up_f32(p.distance(q));
        self.edges.push(Edge {
            origin,
            next: NONE,
            prev: NONE,
            he,
            lp,
            len,
            fails: 0,
            alive: true,
        });
        self.lengths.insert(len as f64);
        // Filed under its midpoint: every point of it is within max_len/2.
        self.grid.insert_sized(id, 0.5 * (p + q), len as f64);
        self.alive += 1;
        self.untouched += usize::from(he == NONE);
        id
    }

    /// Pairs every initial edge u→v with an initial edge v→u, if any (a
    /// segment meshed on both sides). Call once, after the last `add_loop`.
    pub(crate) fn pair_twins(&mut self) {
        let n = self.edges.len() as u32;
        self.twin = vec![NONE; n as usize];
        let mut keys: Vec<(u32, u32, u32)> =
            (0..n).map(|e| (self.origin(e), self.dest(e), e)).collect();
        keys.sort_unstable();
        for e in 0..n {
            let (u, v) = (self.origin(e), self.dest(e));
            let i = keys.partition_point(|k| (k.0, k.1) < (v, u));
            if let Some(&(a, b, t)) = keys.get(i) {
                if (a, b) == (v, u) {
                    self.twin[e as usize] = t;
                    self.untouched -= usize::from(e < t);
                }
            }
        }
    }

    /// Front edge `e`, still without a half-edge, became a side of a
    /// triangle whose free half-edge along it is `he_back` (running the
    /// other way): the mesh now has the edge, and a twin front edge on
    /// the other side of the segment takes `he_back` as its own.
    pub(crate) fn touched(&mut self, e: u32, he_back: u32) {
        self.untouched -= 1;
        if let Some(&t) = self.twin.get(e as usize) {
            if t != NONE && self.edges[t as usize].alive {
                self.edges[t as usize].he = he_back;
            }
        }
    }

    /// The twin of `e` counts for both in [`Front::untouched`].
    pub(crate) fn counted(&self, e: u32) -> bool {
        let t = self.twin.get(e as usize).copied().unwrap_or(NONE);
        t == NONE || !self.edges[t as usize].alive || e < t
    }

    pub(crate) fn kill(&mut self, e: u32) {
        let len = self.len(e);
        self.lengths.remove(len);
        let ed = &mut self.edges[e as usize];
        ed.alive = false;
        self.alive -= 1;
        self.grid.remove(e);
    }

    /// How far beyond a query region the grid must be searched: every
    /// alive edge lies within this distance of the point it is filed under.
    #[inline]
    pub(crate) fn reach(&self) -> f64 {
        0.5 * self.lengths.max()
    }

    #[inline]
    pub(crate) fn link(&mut self, a: u32, b: u32) {
        self.edges[a as usize].next = b;
        self.edges[b as usize].prev = a;
    }

    #[inline]
    pub(crate) fn e(&self, e: u32) -> &Edge {
        &self.edges[e as usize]
    }
    #[inline]
    pub(crate) fn next(&self, e: u32) -> u32 {
        self.edges[e as usize].next
    }
    #[inline]
    pub(crate) fn prev(&self, e: u32) -> u32 {
        self.edges[e as usize].prev
    }
    #[inline]
    pub(crate) fn origin(&self, e: u32) -> u32 {
        self.edges[e as usize].origin
    }
    #[inline]
    pub(crate) fn dest(&self, e: u32) -> u32 {
        self.origin(self.next(e))
    }
    #[inline]
    pub(crate) fn pos(&self, v: u32) -> DVec2 {
        self.pts[v as usize]
    }
    /// The edge's length (rounded up to f32; see [`Edge::len`]).
    #[inline]
    pub(crate) fn len(&self, e: u32) -> f64 {
        self.edges[e as usize].len as f64
    }

    /// Gives every edge of the loop through `start` the loop id `lp`;
    /// returns how many there are.
    pub(crate) fn relabel(&mut self, start: u32, lp: u32) -> u32 {
        let mut e = start;
        let mut n = 0;
        loop {
            self.edges[e as usize].lp = lp;
            n += 1;
            e = self.next(e);
            if e == start {
                return n;
            }
        }
    }

    /// After a split made two loops through `x` and `y` out of loop `lp`
    /// (total `total` edges), gives the shorter one a new id. Walking both in
    /// lockstep costs only the shorter length, so all splits together stay
    /// O(N log N).
    pub(crate) fn split_loops(&mut self, x: u32, y: u32, lp: u32, total: u32) {
        let (mut i, mut j, mut n) = (self.next(x), self.next(y), 1u32);
        let smaller = loop {
            if i == x {
                break x;
            }
            if j == y {
                break y;
            }
            i = self.next(i);
            j = self.next(j);
            n += 1;
        };
        let new_lp = self.loop_len.len() as u32;
        self.loop_len.push(0);
        let count = self.relabel(smaller, new_lp);
        debug_assert_eq!(count, n);
        self.loop_len[new_lp as usize] = count;
        self.loop_len[lp as usize] = total - count;
    }
}

/// The nearest f32 at or above `x`.
fn round_up_f32(x: f64) -> f32 {
    let y = x as f32;
    if (y as f64) < x {
        y.next_up()
    } else {
        y
    }
}

/// Counts of alive edge lengths in buckets of `unit`/8 up to 16·unit, and
/// exact lengths beyond: the longest alive edge is known in O(1) amortized,
/// so one long edge does not widen every later query forever.
struct LengthHistogram {
    inv_step: f64,
    step: f64,
    counts: Vec<u32>,
    top: usize,
    long: std::collections::BTreeMap<u64, u32>,
}

const BUCKETS: usize = 128;

impl LengthHistogram {
    fn new(unit: f64) -> Self {
        let step = unit / 8.0;
        LengthHistogram {
            inv_step: 1.0 / step,
            step,
            counts: vec![0; BUCKETS],
            top: 0,
            long: Default::default(),
        }
    }

    /// ⌈len / step⌉, without a libm call (`f64::ceil` is one unless the
    /// target has SSE4.1, and this runs twice per front edge).
    #[inline]
    fn bucket(&self, len: f64) -> usize {
        let x = len * self.inv_step;
        let b = x as usize;
        b + usize::from((b as f64) < x)
    }

    fn insert(&mut self, len: f64) {
        let b = self.bucket(len);
        if b < BUCKETS {
            self.counts[b] += 1;
            self.top = self.top.max(b);
        } else {
            *self.long.entry(len.to_bits()).or_insert(0) += 1;
        }
    }

    fn remove(&mut self, len: f64) {
        let b = self.bucket(len);
        if b < BUCKETS {
            self.counts[b] -= 1;
            while self.top > 0 && self.counts[self.top] == 0 {
                self.top -= 1;
            }
        } else if let Some(c) = self.long.get_mut(&len.to_bits()) {
            *c -= 1;
            if *c == 0 {
                self.long.remove(&len.to_bits());
            }
        }
    }

    fn max(&self) -> f64 {
        match self.long.last_key_value() {
            Some((&bits, _)) => f64::from_bits(bits),
            None => self.top as f64 * self.step,
        }
    }
}
