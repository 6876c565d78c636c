//! A planar straight-line graph as Triangle reads it: vertices (with
//! attributes and boundary markers), segments (with markers), hole points
//! and regional attributes. [`Pslg::clean`] turns what a user wrote into a
//! graph the mesher can take: coincident vertices merged, segments split
//! where they cross, touch a vertex or overlap, repeated segments dropped —
//! each with a [`PslgWarning`], or refused under `strict`.

use glam::DVec2;

use super::boxes::{Aabb, BoxTree};
use super::domain::{Domain, DomainError};
use crate::geom;

/// A vertex of the graph.
#[derive(Clone, Debug, PartialEq)]
pub struct PslgVertex {
    /// Its position.
    pub p: DVec2,
    /// Triangle's per-vertex attributes (carried, not interpreted).
    pub attributes: Vec<f64>,
    /// Boundary marker (0: none).
    pub marker: i64,
}

/// A segment between two vertices (0-based indices).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PslgSegment {
    /// The first end's index.
    pub a: usize,
    /// The second end's index.
    pub b: usize,
    /// Boundary marker (0: none).
    pub marker: i64,
}

/// A regional attribute: the region of the plane containing `p` (up to
/// segments) gets `attribute`, and its triangles an area of at most
/// `max_area` (≤ 0: no limit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// A point inside the region.
    pub p: DVec2,
    /// The attribute its triangles get.
    pub attribute: f64,
    /// The largest triangle area in it (≤ 0: no limit).
    pub max_area: f64,
}

/// Where each item came from, for messages: a file name and line numbers
/// (empty for graphs built in code, which are then named by index).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PslgSource {
    /// The file's name (empty for a graph built in code).
    pub name: String,
    /// The line of each vertex.
    pub vertex_lines: Vec<usize>,
    /// The line of each segment.
    pub segment_lines: Vec<usize>,
    /// The line of each hole point.
    pub hole_lines: Vec<usize>,
    /// The line of each region.
    pub region_lines: Vec<usize>,
}

impl PslgSource {
    /// "t.poly:12" for item `i` of `lines`, or "" without a file.
    fn at(&self, lines: &[usize], i: usize) -> String {
        match lines.get(i) {
            Some(l) => format!("{}:{l}: ", self.name),
            None if !self.name.is_empty() => format!("{}: ", self.name),
            None => String::new(),
        }
    }
    /// The message prefix placing vertex `i` ("t.poly:12: ", or "" without a file).
    pub fn vertex(&self, i: usize) -> String {
        self.at(&self.vertex_lines, i)
    }
    /// The message prefix placing segment `i`.
    pub fn segment(&self, i: usize) -> String {
        self.at(&self.segment_lines, i)
    }
    /// The message prefix placing hole point `i`.
    pub fn hole(&self, i: usize) -> String {
        self.at(&self.hole_lines, i)
    }
    /// The message prefix placing region `i`.
    pub fn region(&self, i: usize) -> String {
        self.at(&self.region_lines, i)
    }
}

/// A planar straight-line graph.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pslg {
    /// The points, with their attributes and markers.
    pub vertices: Vec<PslgVertex>,
    /// The constrained segments between them.
    pub segments: Vec<PslgSegment>,
    /// A point in each hole (the hole is the region around it, bounded by segments).
    pub holes: Vec<DVec2>,
    /// Regional attributes and area limits.
    pub regions: Vec<Region>,
    /// The first vertex number as written (0 or 1): output files follow it.
    pub base: usize,
    /// Vertex attributes per vertex, as declared.
    pub n_attributes: usize,
    /// Where each item came from.
    pub source: PslgSource,
}

/// Something in the input the mesher changed or left out, said once.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PslgWarning {
    /// Two vertices at one point, merged.
    #[error("{at}vertex {second} duplicates vertex {first} at ({x}, {y}): merged")]
    Duplicate {
        /// Where (the message prefix of [`PslgSource`]).
        at: String,
        /// The vertex kept.
        first: usize,
        /// The vertex merged into it.
        second: usize,
        /// Their x.
        x: f64,
        /// Their y.
        y: f64,
    },
    /// Two segments that cross, both split at the crossing.
    #[error("{at}segment {first} and segment {second} cross at ({x}, {y}): both split there")]
    Crossing {
        /// Where (the message prefix of [`PslgSource`]).
        at: String,
        /// The first segment.
        first: usize,
        /// The second segment.
        second: usize,
        /// The crossing's x.
        x: f64,
        /// The crossing's y.
        y: f64,
    },
    /// A segment through a vertex, split there.
    #[error("{at}segment {segment} passes through vertex {vertex}: split there")]
    Through {
        /// Where (the message prefix of [`PslgSource`]).
        at: String,
        /// The segment.
        segment: usize,
        /// The vertex.
        vertex: usize,
    },
    /// A segment repeating (part of) another, kept once.
    #[error("{at}segment {second} repeats segment {first} (or a part of it): kept once")]
    Repeated {
        /// Where (the message prefix of [`PslgSource`]).
        at: String,
        /// The segment kept.
        first: usize,
        /// The repeat.
        second: usize,
    },
    /// Segments outside the meshed domain, ignored.
    #[error("{count} segment(s) lie outside the meshed domain (in a hole or outside every boundary), the first {at}segment {first}: ignored")]
    OutsideSegments {
        /// Where the first is (the message prefix of [`PslgSource`]).
        at: String,
        /// The first such segment.
        first: usize,
        /// How many.
        count: usize,
    },
    /// Vertices outside the meshed domain, ignored.
    #[error(
        "{count} vertex(es) lie outside the meshed domain, the first {at}vertex {first}: ignored"
    )]
    OutsideVertices {
        /// Where the first is (the message prefix of [`PslgSource`]).
        at: String,
        /// The first such vertex.
        first: usize,
        /// How many.
        count: usize,
    },
}

impl Pslg {
    /// The graph of a domain: its loops as segments, one hole point per hole.
    pub fn from_domain(domain: &Domain) -> Pslg {
        let mut g = Pslg::default();
        for l in domain.loops() {
            let first = g.vertices.len();
            for &p in l {
                g.vertices.push(PslgVertex {
                    p,
                    attributes: Vec::new(),
                    marker: 0,
                });
            }
            for i in 0..l.len() {
                g.segments.push(PslgSegment {
                    a: first + i,
                    b: first + (i + 1) % l.len(),
                    marker: 0,
                });
            }
        }
        for h in &domain.holes {
            if let Some(q) = point_inside(h) {
                g.holes.push(q);
            }
        }
        g
    }

    /// A graph of unmarked vertices at `points` and unmarked segments
    /// between them (0-based), for graphs built in code.
    pub fn from_parts(points: &[(f64, f64)], segments: &[(usize, usize)]) -> Pslg {
        Pslg {
            vertices: points
                .iter()
                .map(|&(x, y)| PslgVertex {
                    p: DVec2::new(x, y),
                    attributes: vec![],
                    marker: 0,
                })
                .collect(),
            segments: segments
                .iter()
                .map(|&(a, b)| PslgSegment { a, b, marker: 0 })
                .collect(),
            ..Pslg::default()
        }
    }

    /// Vertex number `i` as written in the file.
    pub fn number(&self, i: usize) -> usize {
        i + self.base
    }
}

/// A point strictly inside the simple polygon `l`: the midpoint of the
/// shortest chord from a vertex's neighbours' midpoint inward (searched over
/// the triangles of consecutive vertices, any of which is convex and empty
/// enough for a hole test).
fn point_inside(l: &[DVec2]) -> Option<DVec2> {
    let n = l.len();
    let area = geom::polygon_area(l);
    (0..n).find_map(|i| {
        let (a, b, c) = (l[(i + n - 1) % n], l[i], l[(i + 1) % n]);
        // A convex corner (turning the loop's way) whose ear holds no vertex.
        if geom::orient2d(a, b, c) * area <= 0.0 {
            return None;
        }
        let q = (a + b + c) / 3.0;
        let ear_empty = l.iter().all(|&p| {
            p == a
                || p == b
                || p == c
                || !(geom::point_in_polygon(p, &[a, b, c]) || geom::point_on_segment(a, c, p))
        });
        (ear_empty && geom::point_in_polygon(q, l)).then_some(q)
    })
}

/// The cleaned graph: distinct vertices, segments that meet only at their
/// ends, each with the input segment (index) it came from.
#[derive(Clone, Debug)]
pub(crate) struct Cleaned {
    pub points: Vec<DVec2>,
    /// Input vertex index per point (NONE-like `usize::MAX` for crossing points).
    pub origin: Vec<usize>,
    pub marker: Vec<i64>,
    pub segments: Vec<CleanSegment>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct CleanSegment {
    pub a: usize,
    pub b: usize,
    pub marker: i64,
    /// Index of the input segment it is (a piece of).
    pub input: usize,
}

pub(crate) const NO_VERTEX: usize = usize::MAX;
/// The `input` of a convex-hull segment (`--convex-hull`), which no
/// message names.
pub(crate) const HULL: usize = usize::MAX;

/// Adds the convex hull's edges as segments (Andrew's monotone chain,
/// exact turns; collinear points are left to the splitting that follows).
fn add_hull(c: &mut Cleaned) {
    let p = &c.points;
    let mut order: Vec<usize> = (0..p.len()).collect();
    order.sort_by(|&i, &j| p[i].x.total_cmp(&p[j].x).then(p[i].y.total_cmp(&p[j].y)));
    if order.len() < 3 {
        return;
    }
    let mut hull: Vec<usize> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        for &i in &order {
            while hull.len() >= start + 2
                && geom::orient2d(p[hull[hull.len() - 2]], p[hull[hull.len() - 1]], p[i]) <= 0.0
            {
                hull.pop();
            }
            hull.push(i);
        }
        hull.pop();
        if pass == 0 {
            order.reverse();
        }
    }
    if hull.len() < 3 {
        return;
    }
    for k in 0..hull.len() {
        c.segments.push(CleanSegment {
            a: hull[k],
            b: hull[(k + 1) % hull.len()],
            marker: 0,
            input: HULL,
        });
    }
}

/// Rounds of crossing splits before giving up: each split point is rounded,
/// and may cross a third segment by a hair; a few rounds always settle it.
const CROSSING_ROUNDS: usize = 8;

impl Pslg {
    /// Merges duplicates, splits crossings and touching segments, drops
    /// repeats; `strict` refuses each instead. `points` are the vertices as
    /// the caller wants them computed in (the mesher's unit frame).
    #[cfg(test)]
    pub(crate) fn clean(
        &self,
        points: &[DVec2],
        strict: bool,
        warnings: &mut Vec<PslgWarning>,
    ) -> Result<Cleaned, DomainError> {
        self.clean_with_hull(points, strict, false, warnings)
    }

    /// [`Pslg::clean`], with the convex hull's edges added as segments
    /// when `hull` (Triangle's `-c`).
    pub(crate) fn clean_with_hull(
        &self,
        points: &[DVec2],
        strict: bool,
        hull: bool,
        warnings: &mut Vec<PslgWarning>,
    ) -> Result<Cleaned, DomainError> {
        let (remap, mut c) = self.merge_duplicates(points, strict, warnings)?;
        for (k, s) in self.segments.iter().enumerate() {
            let (a, b) = (remap[s.a], remap[s.b]);
            if a == b {
                return Err(self.located(
                    self.source.segment(k),
                    format!("segment {} has zero length", self.seg_number(k)),
                ));
            }
            c.segments.push(CleanSegment {
                a,
                b,
                marker: s.marker,
                input: k,
            });
        }
        if hull {
            add_hull(&mut c);
        }
        for _ in 0..CROSSING_ROUNDS {
            let split = self.split_round(&mut c, strict, warnings)?;
            self.drop_repeats(&mut c, strict, warnings)?;
            if !split {
                return Ok(c);
            }
        }
        Err(self.located(
            self.source.name.clone() + ": ",
            "segment crossings did not settle after repeated splitting".into(),
        ))
    }

    fn seg_number(&self, k: usize) -> usize {
        k.saturating_add(self.base)
    }

    fn located(&self, at: String, message: String) -> DomainError {
        DomainError::Pslg(format!("{at}{message}"))
    }

    fn merge_duplicates(
        &self,
        points: &[DVec2],
        strict: bool,
        warnings: &mut Vec<PslgWarning>,
    ) -> Result<(Vec<usize>, Cleaned), DomainError> {
        let mut order: Vec<usize> = (0..points.len()).collect();
        order.sort_by(|&i, &j| {
            let (p, q) = (points[i], points[j]);
            p.x.total_cmp(&q.x)
                .then(p.y.total_cmp(&q.y))
                .then(i.cmp(&j))
        });
        let mut remap = vec![0; points.len()];
        let mut keeper = vec![usize::MAX; points.len()];
        for w in 0..order.len() {
            let i = order[w];
            keeper[i] = if w > 0 && points[order[w - 1]] == points[i] {
                keeper[order[w - 1]]
            } else {
                i
            };
        }
        let mut c = Cleaned {
            points: Vec::new(),
            origin: Vec::new(),
            marker: Vec::new(),
            segments: Vec::new(),
        };
        let mut duplicates = 0;
        for i in 0..points.len() {
            let k = keeper[i];
            if k != i {
                remap[i] = remap[k];
                let (first, second) = (self.number(k), self.number(i));
                let q = self.vertices[i].p;
                if strict {
                    return Err(self.located(
                        self.source.vertex(i),
                        format!("vertex {second} duplicates vertex {first} at ({}, {}) (--strict refuses duplicates)", q.x, q.y),
                    ));
                }
                if duplicates == 0 {
                    warnings.push(PslgWarning::Duplicate {
                        at: self.source.vertex(i),
                        first,
                        second,
                        x: q.x,
                        y: q.y,
                    });
                }
                duplicates += 1;
                continue;
            }
            remap[i] = c.points.len();
            c.points.push(points[i]);
            c.origin.push(i);
            c.marker.push(self.vertices[i].marker);
        }
        Ok((remap, c))
    }

    /// One round: every pair of segments that meet other than at a shared
    /// end gets split (at the crossing point, or at the vertex one passes
    /// through). Returns whether anything was split.
    fn split_round(
        &self,
        c: &mut Cleaned,
        strict: bool,
        warnings: &mut Vec<PslgWarning>,
    ) -> Result<bool, DomainError> {
        let mut cuts = find_cuts(c);
        if cuts.is_empty() {
            return Ok(false);
        }
        // Splits at existing points first: overlapping segments become
        // repeats and are dropped before any crossing point is computed,
        // which would otherwise be rounded differently on each copy.
        if cuts.iter().any(|c| matches!(c.2, Cut::Through(_))) {
            cuts.retain(|c| matches!(c.2, Cut::Through(_)));
        }
        let mut at: Vec<Vec<usize>> = vec![Vec::new(); c.segments.len()];
        let mut crossings = Crossings::default();
        for cut in &cuts {
            let (si, sj) = (c.segments[cut.0].input, c.segments[cut.1].input);
            match cut.2 {
                Cut::Through(v) => {
                    let vertex = c.origin[v];
                    if strict && si != HULL {
                        return Err(self.located(
                            self.source.segment(si),
                            format!(
                                "segment {} passes through {} (--strict refuses it)",
                                self.seg_number(si),
                                self.point_name(c, v)
                            ),
                        ));
                    }
                    if vertex != NO_VERTEX && si != HULL && warnings.len() < 64 {
                        warnings.push(PslgWarning::Through {
                            at: self.source.segment(si),
                            segment: self.seg_number(si),
                            vertex: self.number(vertex),
                        });
                    }
                    at[cut.0].push(v);
                }
                Cut::Cross(p) => {
                    if strict {
                        return Err(self.located(
                            self.source.segment(si.max(sj)),
                            format!(
                                "segment {} and segment {} cross (--strict refuses crossings)",
                                self.seg_number(si.min(sj)),
                                self.seg_number(si.max(sj))
                            ),
                        ));
                    }
                    let v = crossings.point(c, p);
                    if warnings.len() < 64 {
                        warnings.push(PslgWarning::Crossing {
                            at: self.source.segment(si.max(sj)),
                            first: self.seg_number(si.min(sj)),
                            second: self.seg_number(si.max(sj)),
                            x: p.x,
                            y: p.y,
                        });
                    }
                    at[cut.0].push(v);
                    at[cut.1].push(v);
                }
            }
        }
        let old = std::mem::take(&mut c.segments);
        for (k, s) in old.into_iter().enumerate() {
            let mut cuts = std::mem::take(&mut at[k]);
            let pa = c.points[s.a];
            cuts.sort_by(|&x, &y| {
                let (dx, dy) = (c.points[x].distance(pa), c.points[y].distance(pa));
                dx.total_cmp(&dy).then(x.cmp(&y))
            });
            cuts.dedup();
            let mut from = s.a;
            for v in cuts.into_iter().filter(|&v| v != s.b).chain([s.b]) {
                if v != from {
                    c.segments.push(CleanSegment { a: from, b: v, ..s });
                    from = v;
                }
            }
        }
        Ok(true)
    }

    fn point_name(&self, c: &Cleaned, v: usize) -> String {
        match c.origin[v] {
            NO_VERTEX => format!("the crossing point ({}, {})", c.points[v].x, c.points[v].y),
            i => format!("vertex {}", self.number(i)),
        }
    }

    /// Segments on the same pair of points (an overlap, once split) are kept once.
    fn drop_repeats(
        &self,
        c: &mut Cleaned,
        strict: bool,
        warnings: &mut Vec<PslgWarning>,
    ) -> Result<(), DomainError> {
        let key = |s: &CleanSegment| (s.a.min(s.b), s.a.max(s.b));
        let mut order: Vec<usize> = (0..c.segments.len()).collect();
        order.sort_by_key(|&k| (key(&c.segments[k]), c.segments[k].input, k));
        let mut keep = vec![true; c.segments.len()];
        for w in 1..order.len() {
            let (prev, k) = (&c.segments[order[w - 1]], &c.segments[order[w]]);
            if key(prev) == key(k) {
                keep[order[w]] = false;
                let (first, second) = (prev.input, k.input);
                if strict && first != HULL && second != HULL {
                    return Err(self.located(
                        self.source.segment(second),
                        format!(
                            "segment {} repeats segment {} (--strict refuses it)",
                            self.seg_number(second),
                            self.seg_number(first)
                        ),
                    ));
                }
                if first != second && first != HULL && second != HULL && warnings.len() < 64 {
                    warnings.push(PslgWarning::Repeated {
                        at: self.source.segment(second),
                        first: self.seg_number(first),
                        second: self.seg_number(second),
                    });
                }
            }
        }
        let mut i = 0;
        c.segments.retain(|_| {
            i += 1;
            keep[i - 1]
        });
        Ok(())
    }
}

/// Crossing points this close (in the unit frame, where coordinates are
/// below 2) are one point: three segments through one point give three
/// pairwise crossings that differ only by rounding.
const SNAP: f64 = 1e-12;

/// The crossing points of one round, by cells of side [`SNAP`], so that a
/// new crossing finds an earlier one within [`SNAP`] without a scan of all
/// (a grid of n × n crossing segments makes n² of them). Looked up only:
/// nothing is ever read out of the map in its order.
#[derive(Default)]
struct Crossings {
    cells: std::collections::HashMap<(i64, i64), Vec<usize>>,
}

impl Crossings {
    fn cell(p: DVec2) -> (i64, i64) {
        ((p.x / SNAP).floor() as i64, (p.y / SNAP).floor() as i64)
    }

    /// The first crossing point (lowest index) within [`SNAP`] of `p`: any
    /// lies in `p`'s cell or a neighbour.
    fn find(&self, c: &Cleaned, p: DVec2) -> Option<usize> {
        let (x, y) = Crossings::cell(p);
        (x.saturating_sub(1)..=x.saturating_add(1))
            .flat_map(|i| (y.saturating_sub(1)..=y.saturating_add(1)).map(move |j| (i, j)))
            .filter_map(|k| self.cells.get(&k))
            .flatten()
            .copied()
            .filter(|&v| c.points[v].distance(p) <= SNAP)
            .min()
    }

    /// The crossing point at `p`: an earlier one within [`SNAP`], or a new point.
    fn point(&mut self, c: &mut Cleaned, p: DVec2) -> usize {
        if let Some(v) = self.find(c, p) {
            return v;
        }
        c.points.push(p);
        c.origin.push(NO_VERTEX);
        c.marker.push(0);
        let v = c.points.len() - 1;
        self.cells.entry(Crossings::cell(p)).or_default().push(v);
        v
    }
}

/// How two segments meet badly.
#[derive(Clone, Copy, Debug)]
enum Cut {
    /// The first passes through this point (an end of the other, or a vertex).
    Through(usize),
    /// They cross properly here.
    Cross(DVec2),
}

/// Every bad meeting of two segments (pairs whose boxes overlap, from a
/// [`BoxTree`]), plus every vertex lying inside a segment. Exact. The
/// cuts come in the order of a sweep over x (segments by their least x,
/// then index; each with its later partners in that order), which fixes
/// the numbering of crossing points.
fn find_cuts(c: &Cleaned) -> Vec<(usize, usize, Cut)> {
    let p = &c.points;
    let segs = &c.segments;
    let boxes: Vec<Aabb> = segs.iter().map(|s| Aabb::of(p[s.a], p[s.b])).collect();
    let mut order: Vec<usize> = (0..segs.len()).collect();
    order.sort_by(|&i, &j| boxes[i].lo.x.total_cmp(&boxes[j].lo.x).then(i.cmp(&j)));
    let mut rank = vec![0; segs.len()];
    for (w, &i) in order.iter().enumerate() {
        rank[i] = w;
    }
    let tree = BoxTree::new(boxes.clone());
    let mut cuts = Vec::new();
    let mut later = Vec::new();
    for (w, &i) in order.iter().enumerate() {
        later.clear();
        tree.query(&boxes[i], |j| {
            if rank[j] > w {
                later.push(rank[j]);
            }
        });
        later.sort_unstable();
        for &r in &later {
            meet(c, i, order[r], &mut cuts);
        }
    }
    through_loose(c, &boxes, &mut cuts);
    cuts
}

/// Isolated vertices on a segment: the segment splits there (in segment
/// order, then by x).
fn through_loose(c: &Cleaned, boxes: &[Aabb], cuts: &mut Vec<(usize, usize, Cut)>) {
    let p = &c.points;
    let mut on_segment = vec![false; p.len()];
    for s in &c.segments {
        on_segment[s.a] = true;
        on_segment[s.b] = true;
    }
    let loose: Vec<usize> = (0..p.len()).filter(|&v| !on_segment[v]).collect();
    if loose.is_empty() {
        return;
    }
    let tree = BoxTree::new(loose.iter().map(|&v| Aabb::of(p[v], p[v])).collect());
    let mut near = Vec::new();
    for (k, s) in c.segments.iter().enumerate() {
        near.clear();
        tree.query(&boxes[k], |w| near.push(loose[w]));
        near.sort_by(|&u, &v| p[u].x.total_cmp(&p[v].x).then(u.cmp(&v)));
        for &v in &near {
            if geom::point_on_segment(p[s.a], p[s.b], p[v]) {
                cuts.push((k, k, Cut::Through(v)));
            }
        }
    }
}

fn meet(c: &Cleaned, i: usize, j: usize, cuts: &mut Vec<(usize, usize, Cut)>) {
    let p = &c.points;
    let (s, t) = (c.segments[i], c.segments[j]);
    let (a, b, q0, q1) = (p[s.a], p[s.b], p[t.a], p[t.b]);
    if !geom::segments_intersect(a, b, q0, q1) {
        return;
    }
    let shared = [s.a, s.b].iter().filter(|v| [t.a, t.b].contains(v)).count();
    if shared == 2 {
        return; // the same pair: a repeat, dropped later
    }
    // An end of one inside the other: split the other there.
    let mut through = false;
    for (seg, (x, y), ends) in [(i, (a, b), [t.a, t.b]), (j, (q0, q1), [s.a, s.b])] {
        let own = if seg == i { [s.a, s.b] } else { [t.a, t.b] };
        for v in ends {
            if !own.contains(&v) && geom::point_on_segment(x, y, p[v]) {
                cuts.push((seg, seg, Cut::Through(v)));
                through = true;
            }
        }
    }
    if through || shared == 1 {
        return;
    }
    let (d0, d1) = (geom::orient2d(q0, q1, a), geom::orient2d(q0, q1, b));
    let t_ = d0 / (d0 - d1);
    let x = a + (b - a) * t_;
    cuts.push((i, j, Cut::Cross(x)));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn graph(points: &[(f64, f64)], segs: &[(usize, usize)]) -> Pslg {
        Pslg::from_parts(points, segs)
    }

    fn clean(g: &Pslg, strict: bool) -> Result<(Cleaned, Vec<PslgWarning>), DomainError> {
        let pts: Vec<DVec2> = g.vertices.iter().map(|v| v.p).collect();
        let mut w = Vec::new();
        g.clean(&pts, strict, &mut w).map(|c| (c, w))
    }

    #[test]
    fn a_cross_is_split_into_four() {
        let g = graph(&[(0., 0.), (2., 2.), (0., 2.), (2., 0.)], &[(0, 1), (2, 3)]);
        let (c, w) = clean(&g, false).unwrap();
        assert_eq!(c.points.len(), 5);
        assert_eq!(c.points[4], DVec2::new(1.0, 1.0));
        assert_eq!(c.segments.len(), 4);
        assert!(matches!(
            w[0],
            PslgWarning::Crossing {
                first: 0,
                second: 1,
                ..
            }
        ));
        let err = clean(&g, true).unwrap_err().to_string();
        assert!(err.contains("segment 0 and segment 1 cross"), "{err}");
    }

    #[test]
    fn duplicates_merge_and_overlaps_split() {
        // 0–2 overlaps 1–3 along the x axis; vertex 4 repeats vertex 0.
        let g = graph(
            &[(0., 0.), (1., 0.), (2., 0.), (3., 0.), (0., 0.)],
            &[(0, 2), (1, 3), (4, 1)],
        );
        let (c, w) = clean(&g, false).unwrap();
        assert_eq!(c.points.len(), 4);
        let mut pairs: Vec<_> = c
            .segments
            .iter()
            .map(|s| (s.a.min(s.b), s.a.max(s.b)))
            .collect();
        pairs.sort();
        assert_eq!(pairs, vec![(0, 1), (1, 2), (2, 3)]);
        assert!(matches!(
            w[0],
            PslgWarning::Duplicate {
                first: 0,
                second: 4,
                ..
            }
        ));
        assert!(w.iter().any(|x| matches!(x, PslgWarning::Repeated { .. })));
        let err = clean(&g, true).unwrap_err().to_string();
        assert!(err.contains("vertex 4 duplicates vertex 0"), "{err}");
    }

    #[test]
    fn a_domain_becomes_a_graph_with_hole_points_in_its_holes() {
        let d = Domain::annulus(16);
        let g = Pslg::from_domain(&d);
        assert_eq!(g.segments.len(), 4 + 16);
        assert_eq!(g.holes.len(), 1);
        assert!(geom::point_in_polygon(g.holes[0], &d.holes[0]));
    }
}
