//! `--triangulate`: polygons that fan from their first corner become fans,
//! the rest are split into monotone pieces by a sweep (O(n log n),
//! `monotone.rs`) in the plane of their Newell normal; polygons the sweep
//! refuses (repeated points, spikes, crossings) are ear-clipped, with the
//! reflex corners in a grid so that each ear test looks only nearby. Per-face data (PLY face properties,
//! OBJ states) follows each face's triangles and per-corner data (OBJ `vt`
//! and `vn`, PLY `texcoord` lists) follows the corners.

use glam::{DVec2, DVec3};

use super::attributes::{Element, PropertyData};
use super::Document;
use crate::geom;
use crate::mesh::BuildError;
use crate::FaceList;

mod monotone;

/// A copy of `doc` with every face of more than three corners split into
/// triangles; faces of one to three corners are kept as they are.
///
/// # Errors
/// [`BuildError::IndexOutOfRange`] when a polygon names a missing vertex
/// (its shape is then unknown).
pub fn triangulate(doc: &Document) -> Result<Document, BuildError> {
    if let Some(bad) = doc.out_of_range_corners().first() {
        return Err(bad.error(doc.positions.len()));
    }
    let mut faces = FaceList::with_capacity(doc.faces.len(), doc.faces.n_corners());
    let mut source_face = Vec::new();
    let mut source_corner = Vec::new();
    for (f, face) in doc.faces.iter().enumerate() {
        let first = doc.faces.offsets()[f] as usize;
        let pieces = if face.len() <= 3 {
            vec![(0..face.len() as u32).collect()]
        } else {
            split_polygon(doc, face)
        };
        for piece in pieces {
            faces.push(&piece.iter().map(|&k| face[k as usize]).collect::<Vec<_>>());
            source_face.push(f);
            source_corner.extend(piece.iter().map(|&k| first + k as usize));
        }
    }
    let mut out = doc.clone();
    out.faces = faces;
    remap_obj(&mut out, &source_face);
    if let Some(e) = out.attributes.elements.iter_mut().find(|e| e.holds_faces()) {
        remap_face_element(e, [&doc.faces, &out.faces], &source_face, &source_corner);
    }
    Ok(out)
}

fn remap_obj(doc: &mut Document, source_face: &[usize]) {
    let obj = &mut doc.extras.obj;
    let gather = |v: &[u32], picks: &[usize]| picks.iter().map(|&i| v[i]).collect::<Vec<_>>();
    if !obj.face_states.is_empty() {
        obj.face_states = gather(&obj.face_states, source_face);
    }
    if !doc.groups.of_face.is_empty() {
        doc.groups.of_face = gather(&doc.groups.of_face, source_face);
    }
}

/// Scalar face properties are repeated per triangle; a list with two values
/// per corner (MeshLab's `texcoord`) follows the corners; other lists are
/// repeated per triangle.
fn remap_face_element(
    e: &mut Element,
    [old, new]: [&FaceList; 2],
    source_face: &[usize],
    source_corner: &[usize],
) {
    e.count = source_face.len();
    for p in &mut e.properties {
        match &mut p.data {
            PropertyData::Scalar(c) => *c = c.gather(source_face.iter().copied()),
            PropertyData::List { offsets, values } => {
                let per_corner = old
                    .offsets()
                    .windows(2)
                    .zip(offsets.windows(2))
                    .all(|(f, l)| l[1] - l[0] == 2 * (f[1] - f[0]));
                let (new_offsets, picks) = if per_corner {
                    corner_pairs([old, new], offsets, source_corner)
                } else {
                    repeated_lists(offsets, source_face)
                };
                *values = values.gather(picks.into_iter());
                *offsets = new_offsets;
            }
            // A triangle's corners are corners of the polygon: each keeps its value.
            PropertyData::Corner(pool) if !pool.index.is_empty() => {
                pool.index = source_corner.iter().map(|&c| pool.at(c)).collect();
            }
            PropertyData::Position(_) | PropertyData::FaceIndices | PropertyData::Corner(_) => {}
        }
    }
}

/// Offsets and value picks of per-corner pairs for the new corners, face
/// by face of `new` (kept faces of one or two corners included).
fn corner_pairs(
    [old, new]: [&FaceList; 2],
    offsets: &[u32],
    source_corner: &[usize],
) -> (Vec<u32>, Vec<usize>) {
    let mut picks = Vec::with_capacity(2 * source_corner.len());
    let mut new_offsets = vec![0u32];
    let face_of = |c: usize| old.offsets().partition_point(|&o| o as usize <= c) - 1;
    for w in new.offsets().windows(2) {
        for &c in &source_corner[w[0] as usize..w[1] as usize] {
            let f = face_of(c);
            let k = c - old.offsets()[f] as usize;
            let at = offsets[f] as usize + 2 * k;
            picks.extend([at, at + 1]);
        }
        new_offsets.push(picks.len() as u32);
    }
    (new_offsets, picks)
}

fn repeated_lists(offsets: &[u32], source_face: &[usize]) -> (Vec<u32>, Vec<usize>) {
    let mut picks = Vec::new();
    let mut new_offsets = vec![0u32];
    for &f in source_face {
        picks.extend(offsets[f] as usize..offsets[f + 1] as usize);
        new_offsets.push(picks.len() as u32);
    }
    (new_offsets, picks)
}

/// Local corner triples covering the polygon.
fn split_polygon(doc: &Document, face: &[u32]) -> Vec<Vec<u32>> {
    let pts = project(face.iter().map(|&v| doc.positions[v as usize]).collect());
    let n = pts.len() as u32;
    let fan = || (1..n - 1).map(|k| vec![0, k, k + 1]).collect();
    let area2: f64 = (0..pts.len())
        .map(|i| pts[i].perp_dot(pts[(i + 1) % pts.len()]))
        .sum();
    // A polygon with no area or no finite shape has no better split.
    if !(area2 != 0.0 && pts.iter().all(|p| p.is_finite())) {
        return fan();
    }
    let sign = area2.signum();
    if fans_from_first(&pts, sign) {
        return fan();
    }
    // The sweep wants the polygon anticlockwise: mirror a clockwise one
    // (exactly), which leaves its triangles clockwise, as the polygon was.
    let ccw: Vec<DVec2> = if sign > 0.0 {
        pts.clone()
    } else {
        pts.iter().map(|p| DVec2::new(p.x, -p.y)).collect()
    };
    if let Some(triangles) = monotone::triangulate(&ccw) {
        return triangles.into_iter().map(|t| t.to_vec()).collect();
    }
    EarClip::new(&pts, sign)
        .run()
        .into_iter()
        .map(|t| t.to_vec())
        .collect()
}

/// The polygon in the plane across its Newell normal's largest axis.
fn project(p: Vec<DVec3>) -> Vec<DVec2> {
    let n = (0..p.len()).fold(DVec3::ZERO, |acc, i| acc + p[i].cross(p[(i + 1) % p.len()]));
    let a = n.abs();
    let drop = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    p.iter()
        .map(|q| match drop {
            0 => DVec2::new(q.y, q.z),
            1 => DVec2::new(q.z, q.x),
            _ => DVec2::new(q.x, q.y),
        })
        .collect()
}

/// Exact turn of a→b→c, positive when it goes the polygon's way.
fn turn(a: DVec2, b: DVec2, c: DVec2, sign: f64) -> f64 {
    geom::orient2d(a, b, c) * sign
}

/// Whether the fan from corner 0 is a triangulation: every fan triangle
/// turns the polygon's way (exactly). Then the triangles' winding numbers
/// add up to the polygon's, which is at most 1 for a simple polygon, so
/// no two overlap. Every convex polygon passes, in one linear pass.
fn fans_from_first(pts: &[DVec2], sign: f64) -> bool {
    pts[1..]
        .windows(2)
        .all(|w| turn(pts[0], w[0], w[1], sign) > 0.0)
}

/// How demanding an ear test is. A pass around the polygon that finds no
/// ear relaxes it one step, never back, so each relaxation costs one pass
/// at most: a simple polygon always has a strict ear, and the weaker
/// steps only give a self-intersecting one a cover that ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Demand {
    /// A strict left turn with no non-convex corner in or on the triangle.
    Strict,
    /// A straight corner too (a zero-area triangle).
    Flat,
    /// Any left turn, whatever lies inside.
    LeftTurn,
    /// Any corner.
    Any,
}

impl Demand {
    fn relaxed(self) -> Self {
        match self {
            Demand::Strict => Demand::Flat,
            Demand::Flat => Demand::LeftTurn,
            Demand::LeftTurn | Demand::Any => Demand::Any,
        }
    }
}

/// Ear clipping over a doubly linked ring of corners.
struct EarClip<'p> {
    pts: &'p [DVec2],
    sign: f64,
    prev: Vec<u32>,
    next: Vec<u32>,
    reflex: ReflexGrid,
}

impl<'p> EarClip<'p> {
    fn new(pts: &'p [DVec2], sign: f64) -> Self {
        let n = pts.len() as u32;
        let prev = (0..n).map(|i| (i + n - 1) % n).collect();
        let next = (0..n).map(|i| (i + 1) % n).collect();
        let mut clip = EarClip {
            pts,
            sign,
            prev,
            next,
            reflex: ReflexGrid::default(),
        };
        let reflex: Vec<u32> = (0..n).filter(|&i| clip.is_reflex(i)).collect();
        clip.reflex = ReflexGrid::new(pts, n as usize, reflex);
        clip
    }

    fn corner_turn(&self, b: u32) -> f64 {
        let (a, c) = (self.prev[b as usize], self.next[b as usize]);
        turn(
            self.pts[a as usize],
            self.pts[b as usize],
            self.pts[c as usize],
            self.sign,
        )
    }

    /// Not strictly convex: the corners that can block an ear.
    fn is_reflex(&self, b: u32) -> bool {
        self.corner_turn(b) <= 0.0
    }

    fn is_ear(&self, b: u32, demand: Demand) -> bool {
        let t = self.corner_turn(b);
        match demand {
            Demand::Strict => t > 0.0 && !self.blocked(b),
            Demand::Flat => t >= 0.0 && !self.blocked(b),
            Demand::LeftTurn => t > 0.0,
            Demand::Any => true,
        }
    }

    /// Whether a non-convex corner lies in or on the triangle at `b`
    /// (corners at one of its vertices' positions excepted: a polygon may
    /// touch itself there).
    fn blocked(&self, b: u32) -> bool {
        let (a, c) = (self.prev[b as usize], self.next[b as usize]);
        let tri = [a, b, c].map(|i| self.pts[i as usize]);
        self.reflex.any_in(tri, |q| {
            let p = self.pts[q as usize];
            !tri.contains(&p)
                && turn(tri[0], tri[1], p, self.sign) >= 0.0
                && turn(tri[1], tri[2], p, self.sign) >= 0.0
                && turn(tri[2], tri[0], p, self.sign) >= 0.0
        })
    }

    /// Cuts off the ear at `b`; its neighbours may stop being reflex.
    fn cut(&mut self, b: u32) -> [u32; 3] {
        let (a, c) = (self.prev[b as usize], self.next[b as usize]);
        self.next[a as usize] = c;
        self.prev[c as usize] = a;
        self.reflex.remove(b);
        for v in [a, c] {
            if self.is_reflex(v) {
                self.reflex.insert(self.pts, v);
            } else {
                self.reflex.remove(v);
            }
        }
        self.reflex.tidy(self.pts);
        [a, b, c]
    }

    /// Earcut's walk: after a cut, go on two corners further (fewer
    /// slivers); a whole pass without an ear relaxes the demand.
    fn run(mut self) -> Vec<[u32; 3]> {
        let n = self.pts.len();
        let mut out = Vec::with_capacity(n - 2);
        let (mut ear, mut stop) = (0u32, 0u32);
        let mut demand = Demand::Strict;
        while out.len() + 3 < n {
            if self.is_ear(ear, demand) {
                let next = self.next[ear as usize];
                out.push(self.cut(ear));
                ear = self.next[next as usize];
                stop = ear;
                continue;
            }
            ear = self.next[ear as usize];
            if ear == stop {
                demand = demand.relaxed();
            }
        }
        // The last three from their smallest corner, as before the grid.
        let mut last = [self.prev[ear as usize], ear, self.next[ear as usize]];
        let first = (0..3).min_by_key(|&k| last[k]).unwrap_or(0);
        last.rotate_left(first);
        out.push(last);
        out
    }
}

/// The reflex corners in a uniform grid over their bounding box, about
/// one corner per cell. Corners that stop being reflex are only flagged;
/// the grid is rebuilt when stale entries outnumber the live ones, so its
/// cost stays linear in the corners it ever held.
#[derive(Default)]
struct ReflexGrid {
    lo: DVec2,
    /// Cells per unit length along each axis.
    scale: DVec2,
    side: usize,
    cells: Vec<Vec<u32>>,
    live: Vec<bool>,
    n_live: usize,
    n_entries: usize,
}

impl ReflexGrid {
    fn new(pts: &[DVec2], n: usize, reflex: Vec<u32>) -> Self {
        let mut grid = ReflexGrid {
            live: vec![false; n],
            ..ReflexGrid::default()
        };
        for &v in &reflex {
            grid.live[v as usize] = true;
        }
        grid.build(pts, reflex);
        grid
    }

    fn build(&mut self, pts: &[DVec2], reflex: Vec<u32>) {
        let (lo, hi) = reflex.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &v| (lo.min(pts[v as usize]), hi.max(pts[v as usize])),
        );
        self.side = (reflex.len() as f64).sqrt().ceil().max(1.0) as usize;
        self.lo = lo;
        let extent = hi - lo;
        // A flat extent puts everything in one row or column.
        self.scale = DVec2::new(
            if extent.x > 0.0 {
                self.side as f64 / extent.x
            } else {
                0.0
            },
            if extent.y > 0.0 {
                self.side as f64 / extent.y
            } else {
                0.0
            },
        );
        self.cells = vec![Vec::new(); self.side * self.side];
        self.n_live = reflex.len();
        self.n_entries = 0;
        for v in reflex {
            let (x, y) = self.cell(pts[v as usize]);
            self.cells[y * self.side + x].push(v);
            self.n_entries += 1;
        }
    }

    fn cell(&self, p: DVec2) -> (usize, usize) {
        let c = ((p - self.lo) * self.scale).floor();
        let clamp = |x: f64| x.clamp(0.0, (self.side - 1) as f64) as usize;
        (clamp(c.x), clamp(c.y))
    }

    fn remove(&mut self, v: u32) {
        if std::mem::replace(&mut self.live[v as usize], false) {
            self.n_live -= 1;
        }
    }

    fn insert(&mut self, pts: &[DVec2], v: u32) {
        if std::mem::replace(&mut self.live[v as usize], true) {
            return;
        }
        self.n_live += 1;
        let (x, y) = self.cell(pts[v as usize]);
        self.cells[y * self.side + x].push(v);
        self.n_entries += 1;
    }

    /// Rebuilds over the live corners once stale entries outnumber them:
    /// each rebuild costs the entries it drops, and shrinks the grid to fit.
    fn tidy(&mut self, pts: &[DVec2]) {
        if self.n_entries <= 2 * self.n_live + 64 {
            return;
        }
        let mut live: Vec<u32> = self
            .cells
            .iter()
            .flatten()
            .copied()
            .filter(|&q| self.live[q as usize])
            .collect();
        // A corner flagged off and on again has two entries.
        live.sort_unstable();
        live.dedup();
        self.build(pts, live);
    }

    /// Whether a live corner in the cells under triangle `tri` passes
    /// `test`. Row by row, only the cells the triangle spans in that row (a
    /// cell of margin for rounding): a long thin diagonal triangle touches
    /// far fewer cells than its bounding box.
    fn any_in(&self, tri: [DVec2; 3], test: impl Fn(u32) -> bool) -> bool {
        if self.n_live == 0 {
            return false;
        }
        let (lo, hi) = (
            tri[0].min(tri[1]).min(tri[2]),
            tri[0].max(tri[1]).max(tri[2]),
        );
        let (_, y0) = self.cell(lo);
        let (_, y1) = self.cell(hi);
        (y0..=y1).any(|y| {
            let Some((x_lo, x_hi)) = self.row_span(tri, y) else {
                return false;
            };
            let (x0, x1) = (
                self.cell(DVec2::new(x_lo, lo.y)).0.saturating_sub(1),
                (self.cell(DVec2::new(x_hi, lo.y)).0 + 1).min(self.side - 1),
            );
            self.cells[y * self.side + x0..=y * self.side + x1]
                .iter()
                .flatten()
                .any(|&q| self.live[q as usize] && test(q))
        })
    }

    /// The x-range of `tri` within cell row `y` (unbounded above the first
    /// and below the last row, where positions are clamped).
    fn row_span(&self, tri: [DVec2; 3], y: usize) -> Option<(f64, f64)> {
        // A quarter row more on each side: a corner's row comes from a
        // rounded product, the band's edges from a rounded quotient.
        let (mut b0, mut b1) = (f64::NEG_INFINITY, f64::INFINITY);
        if self.scale.y > 0.0 {
            if y > 0 {
                b0 = self.lo.y + (y as f64 - 0.25) / self.scale.y;
            }
            if y + 1 < self.side {
                b1 = self.lo.y + (y as f64 + 1.25) / self.scale.y;
            }
        }
        let mut span: Option<(f64, f64)> = None;
        let mut take = |x: f64| {
            span = Some(span.map_or((x, x), |(l, h)| (l.min(x), h.max(x))));
        };
        for (p, q) in [(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])] {
            let (ylo, yhi) = (p.y.min(q.y).max(b0), p.y.max(q.y).min(b1));
            if ylo > yhi {
                continue;
            }
            if p.y == q.y {
                take(p.x);
                take(q.x);
                continue;
            }
            for t in [ylo, yhi] {
                take(p.x + (t - p.y) * (q.x - p.x) / (q.y - p.y));
            }
        }
        span
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(points: &[[f64; 2]]) -> Document {
        let mut d = Document {
            positions: points.iter().map(|p| DVec3::new(p[0], p[1], 0.0)).collect(),
            ..Document::default()
        };
        d.faces.push(&(0..points.len() as u32).collect::<Vec<_>>());
        d
    }

    fn area(d: &Document) -> f64 {
        d.faces
            .iter()
            .map(|f| {
                let p: Vec<DVec3> = f.iter().map(|&v| d.positions[v as usize]).collect();
                (p[1] - p[0]).cross(p[2] - p[0]).z / 2.0
            })
            .sum()
    }

    #[test]
    fn convex_quad_is_a_fan() {
        let t = triangulate(&doc(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])).unwrap();
        assert_eq!(
            t.faces.iter().collect::<Vec<_>>(),
            [&[0, 1, 2][..], &[0, 2, 3]]
        );
    }

    #[test]
    fn concave_l_shape_is_ear_clipped_with_positive_triangles() {
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let t = triangulate(&doc(&l)).unwrap();
        assert_eq!(t.faces.len(), 4);
        assert!((area(&t) - 3.0).abs() < 1e-12);
        for f in t.faces.iter() {
            let p: Vec<DVec3> = f.iter().map(|&v| t.positions[v as usize]).collect();
            assert!(
                (p[1] - p[0]).cross(p[2] - p[0]).z > 0.0,
                "{f:?} is inverted"
            );
        }
    }

    fn shoelace(points: &[[f64; 2]]) -> f64 {
        let n = points.len();
        (0..n)
            .map(|i| {
                let (p, q) = (points[i], points[(i + 1) % n]);
                p[0] * q[1] - p[1] * q[0]
            })
            .sum::<f64>()
            / 2.0
    }

    /// n − 2 triangles, each turning anticlockwise (exactly), their areas
    /// summing to the polygon's: for a triangulation built by cutting the
    /// polygon that means no two overlap (their winding numbers add up to
    /// the polygon's, which is 1 inside).
    /// Each triangle turns the polygon's way (anticlockwise for a positive
    /// area, clockwise for a negative one).
    fn assert_triangulates(points: &[[f64; 2]]) -> Document {
        let t = triangulate(&doc(points)).unwrap();
        assert_eq!(t.faces.len(), points.len() - 2);
        let want = shoelace(points);
        for f in t.faces.iter() {
            let p: Vec<DVec2> = f
                .iter()
                .map(|&v| t.positions[v as usize].truncate())
                .collect();
            assert!(
                geom::orient2d(p[0], p[1], p[2]) * want > 0.0,
                "{f:?} does not turn the polygon's way"
            );
        }
        assert!(
            (area(&t) - want).abs() <= 1e-9 * want.abs(),
            "{} vs {want}",
            area(&t)
        );
        t
    }

    /// A star-shaped polygon around the origin: one corner per angle step,
    /// each at its own radius (a tiny LCG keeps the test deterministic).
    fn star(n: usize, seed: u64, lo: f64) -> Vec<[f64; 2]> {
        let mut state = seed;
        (0..n)
            .map(|k| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let r = lo + (1.0 - lo) * (state >> 11) as f64 / (1u64 << 53) as f64;
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                [r * a.cos(), r * a.sin()]
            })
            .collect()
    }

    #[test]
    fn convex_100k_gon_is_one_fan() {
        let n = 100_000;
        let circle: Vec<[f64; 2]> = star(n, 1, 1.0);
        let t = triangulate(&doc(&circle)).unwrap();
        assert_eq!(t.faces.len(), n - 2);
        assert!(t.faces.iter().all(|f| f[0] == 0));
    }

    /// The same 10⁵-gon through float32, as most files carry it: the
    /// rounding dents about half its corners, so it no longer fans and was
    /// ear-clipped in O(n²) tests of O(n) each.
    #[test]
    fn float32_rounded_100k_gon_is_cut_in_near_linear_time() {
        let rounded: Vec<[f64; 2]> = star(100_000, 1, 1.0)
            .iter()
            .map(|p| p.map(|x| x as f32 as f64))
            .collect();
        let t = triangulate(&doc(&rounded)).unwrap();
        assert_eq!(t.faces.len(), rounded.len() - 2);
        let want = shoelace(&rounded);
        assert!((area(&t) - want).abs() <= 1e-9 * want);
    }

    fn points(p: &[[f64; 2]]) -> Vec<DVec2> {
        p.iter().map(|&[x, y]| DVec2::new(x, y)).collect()
    }

    /// Random radii make long thin spikes, which cost an ear test ~√n grid
    /// cells: the sweep takes it instead, in O(n log n).
    #[test]
    fn star_of_100k_corners_is_cut_in_n_log_n() {
        let s = star(100_000, 7, 0.3);
        assert!(monotone::triangulate(&points(&s)).is_some());
        assert_triangulates(&s);
    }

    /// Teeth along the top: equal heights everywhere (ties broken by x)
    /// and a merge corner in every valley.
    #[test]
    fn the_sweep_takes_a_comb_of_equal_heights() {
        let k = 500;
        let mut comb = vec![[0.0, 0.0], [2.0 * k as f64, 0.0], [2.0 * k as f64, 2.0]];
        for i in (0..k).rev() {
            comb.extend([[2.0 * i as f64 + 1.0, 1.0], [2.0 * i as f64, 2.0]]);
        }
        assert!(monotone::triangulate(&points(&comb)).is_some());
        assert_triangulates(&comb);
    }

    #[test]
    fn clockwise_polygons_keep_their_winding() {
        let mut l = vec![
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        l.reverse();
        let t = assert_triangulates(&l);
        assert_eq!(t.faces.len(), 4);
        assert!((area(&t) + 3.0).abs() < 1e-12);
    }

    #[test]
    fn self_intersecting_and_degenerate_polygons_still_give_n_minus_2() {
        let bowtie = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0], [0.5, 2.0]];
        let pentagram: Vec<[f64; 2]> = (0..5)
            .map(|k| {
                let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let repeated = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.0, 1.0],
        ];
        let nan = [[0.0, 0.0], [1.0, 0.0], [f64::NAN, 1.0], [0.0, 1.0]];
        let spike = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [3.0, 0.0], [1.0, 1.0]];
        for p in [&bowtie[..], &pentagram, &repeated, &nan, &spike] {
            let t = triangulate(&doc(p)).unwrap();
            assert_eq!(t.faces.len(), p.len() - 2, "{p:?}");
        }
    }

    proptest::proptest! {
        #[test]
        fn the_sweep_takes_every_star_polygon(n in 4usize..80, seed in 0u64..1_000_000, lo in 0.05f64..0.95) {
            proptest::prop_assert!(monotone::triangulate(&points(&star(n, seed, lo))).is_some());
        }

        #[test]
        fn star_polygons_triangulate(n in 4usize..80, seed in 0u64..1_000_000, lo in 0.05f64..0.95) {
            assert_triangulates(&star(n, seed, lo));
        }
    }

    #[test]
    fn out_of_range_is_an_error() {
        let mut d = doc(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        d.faces.indices_mut()[2] = 9;
        assert!(matches!(
            triangulate(&d),
            Err(BuildError::IndexOutOfRange {
                face: 0,
                corner: 2,
                index: 9,
                ..
            })
        ));
    }
}
