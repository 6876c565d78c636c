//! The faces of a cleaned planar graph, and from them the initial front.
//!
//! Every segment gives two darts (directed copies). At each point the darts
//! leaving it are sorted by angle; the dart after u→v is the one leaving v
//! next clockwise from v→u, so each cycle of darts has the face it bounds
//! on its left. A cycle of positive area is the outer boundary of a
//! bounded face; any other (negative area, or a tree such as a lone slit,
//! all of whose darts come with their twins) is an inner boundary of the
//! smallest positive cycle around it, or of the unbounded face.
//!
//! Hole points eat the face they lie in (up to segments: Triangle's
//! "eating outward"); region points give theirs an attribute and an area
//! limit. The front is every cycle whose face is meshed; a segment with
//! meshed faces on both sides appears in the front twice, once per side.

use glam::DVec2;

use super::boxes::{Aabb, BoxTree};
use super::domain::DomainError;
use super::pslg::{Cleaned, Pslg, Region};
use crate::geom;

pub(crate) const UNBOUNDED: usize = usize::MAX;

/// The faces of the graph and which of them are meshed.
#[derive(Clone, Debug)]
pub(crate) struct Arrangement {
    /// Dart 2k runs segment k forward (a→b), 2k+1 backward.
    pub next: Vec<usize>,
    /// Cycle index per dart.
    pub cycle: Vec<usize>,
    /// First dart of each cycle.
    pub cycles: Vec<usize>,
    /// The face per cycle: its own index for an outer (positive) cycle, the
    /// enclosing outer cycle (or [`UNBOUNDED`]) for an inner one.
    pub face: Vec<usize>,
    /// Per cycle (meaningful for outer cycles): eaten by a hole point.
    pub eaten: Vec<bool>,
    /// Per cycle: index into the regions list + 1, 0 for none.
    pub region: Vec<u32>,
    /// Points on no segment, each with the face it lies in.
    pub loose: Vec<(usize, usize)>,
}

impl Arrangement {
    /// Whether the face of cycle `c` is meshed.
    pub fn meshed(&self, c: usize) -> bool {
        self.face_meshed(self.face[c])
    }

    /// Whether face `f` (an outer cycle's index, or [`UNBOUNDED`]) is meshed.
    pub fn face_meshed(&self, f: usize) -> bool {
        f != UNBOUNDED && !self.eaten[f]
    }

    /// The region (index + 1, 0 for none) of the face of cycle `c`.
    pub fn region_of(&self, c: usize) -> u32 {
        match self.face[c] {
            UNBOUNDED => 0,
            f => self.region[f],
        }
    }

    pub fn dart_ends(c: &Cleaned, d: usize) -> (usize, usize) {
        let s = c.segments[d / 2];
        if d.is_multiple_of(2) {
            (s.a, s.b)
        } else {
            (s.b, s.a)
        }
    }
}

/// Builds the faces of `c` and places the hole and region points of `g`
/// (given in the same frame as `c`, as `holes` and `regions`).
pub(crate) fn arrange(
    g: &Pslg,
    c: &Cleaned,
    holes: &[DVec2],
    regions: &[Region],
) -> Result<Arrangement, DomainError> {
    let next = dart_next(c);
    let n = next.len();
    let mut cycle = vec![usize::MAX; n];
    let mut cycles = Vec::new();
    for d in 0..n {
        if cycle[d] != usize::MAX {
            continue;
        }
        let id = cycles.len();
        cycles.push(d);
        let mut x = d;
        while cycle[x] == usize::MAX {
            cycle[x] = id;
            x = next[x];
        }
    }
    let areas: Vec<f64> = cycles
        .iter()
        .map(|&d| {
            let l: Vec<DVec2> = walk(&next, d)
                .map(|x| c.points[Arrangement::dart_ends(c, x).0])
                .collect();
            geom::polygon_area(&l)
        })
        .collect();
    let outer: Vec<bool> = (0..cycles.len())
        .map(|k| {
            let tree = walk(&next, cycles[k]).all(|x| cycle[x ^ 1] == k);
            !tree && areas[k] > 0.0
        })
        .collect();
    let component = components(c);
    let comp_of = |k: usize| component[Arrangement::dart_ends(c, cycles[k]).0];
    let locator = Locator::new(c, &cycle);
    // The smallest outer cycle strictly around q (the first such, by
    // index, among equals), skipping those of component `skip`.
    let around = |q: DVec2, skip: usize| -> usize {
        let mut best = UNBOUNDED;
        for k in locator.holding(q) {
            if !outer[k] || comp_of(k) == skip {
                continue;
            }
            if best == UNBOUNDED || areas[k] < areas[best] {
                best = k;
            }
        }
        best
    };
    // An inner cycle's points lie on no other component's segments, so one
    // of them decides which face holds it.
    let face: Vec<usize> = (0..cycles.len())
        .map(|k| {
            if outer[k] {
                k
            } else {
                let q = c.points[Arrangement::dart_ends(c, cycles[k]).0];
                around(q, comp_of(k))
            }
        })
        .collect();
    let mut eaten = vec![false; cycles.len()];
    let mut region = vec![0u32; cycles.len()];
    let on_segment = |q: DVec2| locator.on_segment(q);
    for (i, &q) in holes.iter().enumerate() {
        let f = around(q, usize::MAX);
        let problem = if on_segment(q) {
            "lies on a segment: it must be inside the area it removes"
        } else if f == UNBOUNDED {
            "lies in no region bounded by segments"
        } else {
            eaten[f] = true;
            continue;
        };
        let (x, y) = (g.holes[i].x, g.holes[i].y);
        return Err(DomainError::Pslg(format!(
            "{}hole point {} at ({x}, {y}) {problem}",
            g.source.hole(i),
            i + g.base,
        )));
    }
    for (i, r) in regions.iter().enumerate() {
        let f = around(r.p, usize::MAX);
        let (x, y) = (g.regions[i].p.x, g.regions[i].p.y);
        if f == UNBOUNDED || on_segment(r.p) {
            return Err(DomainError::Pslg(format!(
                "{}region point {} at ({x}, {y}) lies outside the domain (in no area bounded by segments, or on one)",
                g.source.region(i), i + g.base
            )));
        }
        region[f] = i as u32 + 1;
    }
    let mut on_segment = vec![false; c.points.len()];
    for s in &c.segments {
        on_segment[s.a] = true;
        on_segment[s.b] = true;
    }
    let loose = (0..c.points.len())
        .filter(|&v| !on_segment[v])
        .map(|v| (v, around(c.points[v], usize::MAX)))
        .collect();
    Ok(Arrangement {
        loose,
        next,
        cycle,
        cycles,
        face,
        eaten,
        region,
    })
}

/// Point location over every segment at once: the cycles whose polygon
/// holds a point, by the parity of the crossings of a ray from it (a
/// crossing of segment k counts for the cycles of both its darts). Each
/// query costs the segments whose boxes meet the ray, and of the four axis
/// rays one meeting few is taken: a row of holes along x is crossed
/// by a ray up or down, not along the row.
///
/// Any ray gives [`geom::point_in_polygon`]'s answer for a polygon the
/// point is not on; the callers ask only about such polygons (a loose
/// point or a hole or region point lies on no segment, or is refused; an
/// inner cycle's vertex lies only on its own component, skipped).
struct Locator<'a> {
    c: &'a Cleaned,
    cycle: &'a [usize],
    tree: BoxTree,
    /// The box of every point: where the rays end.
    bounds: Aabb,
}

/// The four rays: along x (axis 0) or y (axis 1), towards + or −.
const RAYS: [(usize, f64); 4] = [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)];

impl<'a> Locator<'a> {
    fn new(c: &'a Cleaned, cycle: &'a [usize]) -> Locator<'a> {
        let boxes = c
            .segments
            .iter()
            .map(|s| Aabb::of(c.points[s.a], c.points[s.b]))
            .collect();
        let (lo, hi) = super::bounding_box(c.points.iter().copied());
        Locator {
            c,
            cycle,
            tree: BoxTree::new(boxes),
            bounds: Aabb { lo, hi },
        }
    }

    /// The cycles (ascending) whose polygon holds `q`. The rays are tried
    /// with a growing cap on their crossings, so the cheapest costs about
    /// four times its own crossings, not those of a long one tried first.
    fn holding(&self, q: DVec2) -> Vec<usize> {
        let mut limit = 16usize;
        let mut toggled = loop {
            if let Some(t) = RAYS.iter().find_map(|&ray| self.crossed(q, ray, limit)) {
                break t;
            }
            limit = limit.saturating_mul(4);
        };
        toggled.sort_unstable();
        // Cycles toggled an odd number of times.
        let mut odd = Vec::new();
        for run in toggled.chunk_by(|x, y| x == y) {
            if run.len() % 2 == 1 {
                odd.push(run[0]);
            }
        }
        odd
    }

    /// The cycles of the segments that `ray` from `q` crosses (each dart's
    /// once), or None when they are more than `limit`.
    fn crossed(&self, q: DVec2, (axis, sign): (usize, f64), limit: usize) -> Option<Vec<usize>> {
        let mut end = q;
        end[axis] = if sign > 0.0 {
            self.bounds.hi[axis].max(q[axis])
        } else {
            self.bounds.lo[axis].min(q[axis])
        };
        let across = 1 - axis;
        let mut toggled = Vec::new();
        let complete = self.tree.query_while(&Aabb::of(q, end), |k| {
            let s = self.c.segments[k];
            let (a, b) = (self.c.points[s.a], self.c.points[s.b]);
            if (a[across] > q[across]) != (b[across] > q[across]) {
                let (lo, hi) = if a[across] < b[across] {
                    (a, b)
                } else {
                    (b, a)
                };
                // Along x the segment is ahead when q is left of lo→hi;
                // along y when q is right of it.
                let o = geom::orient2d(lo, hi, q) * if axis == 0 { sign } else { -sign };
                if o > 0.0 {
                    toggled.extend([self.cycle[2 * k], self.cycle[2 * k + 1]]);
                }
            }
            toggled.len() <= limit
        });
        complete.then_some(toggled)
    }

    /// Whether `q` lies on a segment.
    fn on_segment(&self, q: DVec2) -> bool {
        let mut on = false;
        self.tree.query(&Aabb::of(q, q), |k| {
            let s = self.c.segments[k];
            on |= geom::point_on_segment(self.c.points[s.a], self.c.points[s.b], q);
        });
        on
    }
}

/// The darts of the cycle through `d`, in order.
pub(crate) fn walk(next: &[usize], d: usize) -> impl Iterator<Item = usize> + '_ {
    let mut x = Some(d);
    std::iter::from_fn(move || {
        let cur = x?;
        let nx = next[cur];
        x = (nx != d).then_some(nx);
        Some(cur)
    })
}

/// `next` per dart: at the head v of u→v, the dart leaving v next clockwise
/// from v→u (face on the left).
fn dart_next(c: &Cleaned) -> Vec<usize> {
    let n = 2 * c.segments.len();
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); c.points.len()];
    for d in 0..n {
        out[Arrangement::dart_ends(c, d).0].push(d);
    }
    // Position of each dart in its origin's anticlockwise order.
    let mut rank = vec![0; n];
    for (v, darts) in out.iter_mut().enumerate() {
        let o = c.points[v];
        let head = |d: usize| c.points[Arrangement::dart_ends(c, d).1];
        darts.sort_by(|&x, &y| angle_order(o, head(x), head(y)).then(x.cmp(&y)));
        for (i, &d) in darts.iter().enumerate() {
            rank[d] = i;
        }
    }
    (0..n)
        .map(|d| {
            let (_, v) = Arrangement::dart_ends(c, d);
            let around = &out[v];
            // Next clockwise from v→u (dart d ^ 1): one step back anticlockwise.
            around[(rank[d ^ 1] + around.len() - 1) % around.len()]
        })
        .collect()
}

/// Anticlockwise order round `o` of the directions to `a` and `b`, from
/// the positive x axis (exact: the half-plane by coordinate comparison,
/// then the orientation predicate).
fn angle_order(o: DVec2, a: DVec2, b: DVec2) -> std::cmp::Ordering {
    let upper = |p: DVec2| p.y > o.y || (p.y == o.y && p.x > o.x);
    match (upper(a), upper(b)) {
        (true, false) => std::cmp::Ordering::Less,
        (false, true) => std::cmp::Ordering::Greater,
        // b anticlockwise of a (positive turn) puts a first.
        _ => 0.0f64.total_cmp(&geom::orient2d(o, a, b)),
    }
}

/// Connected component per point (union–find over segments).
fn components(c: &Cleaned) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..c.points.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for s in &c.segments {
        let (a, b) = (find(&mut parent, s.a), find(&mut parent, s.b));
        parent[a.max(b)] = a.min(b);
    }
    (0..c.points.len()).map(|v| find(&mut parent, v)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rays' parity answers point_in_polygon for every cycle, on a
    /// plate with a row of holes, a nested square and a slit, at points
    /// on no segment (some on the rays through vertices).
    #[test]
    fn located_cycles_match_point_in_polygon() {
        let mut pts = vec![(0.0, 0.0), (12.0, 0.0), (12.0, 4.0), (0.0, 4.0)];
        let mut segs = vec![(0, 1), (1, 2), (2, 3), (3, 0)];
        let mut square = |x0: f64, y0: f64, s: f64, pts: &mut Vec<(f64, f64)>| {
            let f = pts.len();
            pts.extend([(x0, y0), (x0 + s, y0), (x0 + s, y0 + s), (x0, y0 + s)]);
            segs.extend([(f, f + 1), (f + 1, f + 2), (f + 2, f + 3), (f + 3, f)]);
        };
        for k in 0..10 {
            square(1.0 + k as f64, 1.0, 0.5, &mut pts);
        }
        square(1.1, 1.1, 0.2, &mut pts);
        let f = pts.len();
        pts.extend([(0.5, 3.0), (11.0, 3.0)]);
        segs.push((f, f + 1));
        let g = Pslg::from_parts(&pts, &segs);
        let points: Vec<DVec2> = g.vertices.iter().map(|v| v.p).collect();
        let c = g.clean(&points, true, &mut Vec::new()).unwrap();
        let arr = arrange(&g, &c, &[], &[]).unwrap();
        let polygons: Vec<Vec<DVec2>> = arr
            .cycles
            .iter()
            .map(|&d| {
                walk(&arr.next, d)
                    .map(|x| c.points[Arrangement::dart_ends(&c, x).0])
                    .collect()
            })
            .collect();
        let locator = Locator::new(&c, &arr.cycle);
        for i in 0..97 {
            for j in 0..33 {
                let q = DVec2::new(-0.25 + i as f64 * 0.13, -0.25 + j as f64 * 0.15);
                if locator.on_segment(q) {
                    continue;
                }
                let want: Vec<usize> = (0..polygons.len())
                    .filter(|&k| geom::point_in_polygon(q, &polygons[k]))
                    .collect();
                assert_eq!(locator.holding(q), want, "{q}");
            }
        }
    }
}
