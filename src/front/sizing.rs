//! The size field: the target edge length at a point of the domain (unit
//! frame), the least of
//! - h, and the cap of the region the point lies in (a region's max area A
//!   gives h = √(A / (1.5·√3/4)), Triangle's own comparison; `--max-area`
//!   caps every region),
//! - the local feature size (distance to the nearest input feature that is
//!   not adjacent) of every input vertex and segment, graded outwards,
//! - a background field (values linear inside its triangles), graded too.
//!
//! Grading is the Lipschitz rule size(q) ≤ size(p) + (G − 1)·|p − q|. It is
//! met exactly, not on a grid: every source (a segment piece, a region's
//! boundary segment, a background triangle) contributes its inf-convolution
//! with (G − 1)·|·| — the least of value(x) + (G − 1)·|p − x| over its
//! points x, in closed form — and a least of (G − 1)-Lipschitz functions is
//! one. A region's cap jumps at its boundary, so that boundary is itself a
//! source at the cap: the jump is graded away on the coarse side. Sources
//! sit in a bounding-volume tree ordered by their smallest value, so a
//! query visits O(log n) nodes; a field without sources (uniform h, no
//! small features) answers with one comparison.

use glam::DVec2;

use crate::geom;

/// Triangle's relation of a triangle's area to its edge length:
/// A = 1.5·(√3/4)·h² (area limits in the comparisons).
pub const AREA_PER_H2: f64 = 1.5 * 0.433_012_701_892_219_3;

/// The edge length whose Triangle-sized triangles have area `a`.
pub fn h_for_area(a: f64) -> f64 {
    (a / AREA_PER_H2).sqrt()
}

/// The default gradation factor.
pub const DEFAULT_GRADE: f64 = 1.3;

/// A background size field: triangles with a target edge length at each
/// vertex (Triangle's `.node`/`.ele` with the size as first attribute).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Background {
    /// The background mesh's points.
    pub points: Vec<DVec2>,
    /// Target edge length per point.
    pub sizes: Vec<f64>,
    /// Its triangles, as indices into `points`.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a background field was refused.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BackgroundError {
    /// A triangle naming a point the background lacks.
    #[error("background triangle {triangle} names point {point}, but there are only {points}")]
    MissingPoint {
        /// The triangle.
        triangle: usize,
        /// The point index it names.
        point: u32,
        /// Points there are.
        points: usize,
    },
    /// A size that is not a positive finite number (at `point`).
    #[error("background point {point} has size {size}: sizes must be positive and finite")]
    BadSize {
        /// The point.
        point: usize,
        /// Its size.
        size: f64,
    },
    /// Not one size per point.
    #[error("the background has {points} points but {sizes} sizes")]
    Counts {
        /// Points given.
        points: usize,
        /// Sizes given.
        sizes: usize,
    },
}

impl Background {
    /// Checks ids and sizes (a field built from it must never panic).
    pub fn check(&self) -> Result<(), BackgroundError> {
        if self.points.len() != self.sizes.len() {
            return Err(BackgroundError::Counts {
                points: self.points.len(),
                sizes: self.sizes.len(),
            });
        }
        if let Some((point, &size)) = self
            .sizes
            .iter()
            .enumerate()
            .find(|(_, s)| !(s.is_finite() && **s > 0.0))
        {
            return Err(BackgroundError::BadSize { point, size });
        }
        for (triangle, t) in self.triangles.iter().enumerate() {
            if let Some(&point) = t.iter().find(|&&v| v as usize >= self.points.len()) {
                return Err(BackgroundError::MissingPoint {
                    triangle,
                    point,
                    points: self.points.len(),
                });
            }
        }
        Ok(())
    }
}

/// What the size field is built from, beyond h and the geometry: the
/// options a caller sets (`MeshOptions::sizing`).
#[derive(Clone, Debug, PartialEq)]
pub struct Sizing {
    /// Gradation factor G ≥ 1: sizes grow by at most G − 1 per unit of
    /// distance. 1: no local-feature-size field (the uniform mesher, which
    /// grades away from short boundary edges on its own).
    pub grade: f64,
    /// A background field in the domain's own coordinates.
    pub background: Option<std::sync::Arc<Background>>,
}

impl Default for Sizing {
    fn default() -> Sizing {
        Sizing {
            grade: DEFAULT_GRADE,
            background: None,
        }
    }
}

/// One source of the field: a segment with values linear from `a` to `b`
/// (a point when a == b), or a triangle with linear values.
#[derive(Clone, Copy, Debug)]
enum Source {
    Segment { a: DVec2, b: DVec2, s: [f64; 2] },
    Triangle { p: [DVec2; 3], s: [f64; 3] },
}

impl Source {
    fn bbox(&self) -> (DVec2, DVec2) {
        match *self {
            Source::Segment { a, b, .. } => (a.min(b), a.max(b)),
            Source::Triangle { p, .. } => (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2])),
        }
    }

    fn min_value(&self) -> f64 {
        match *self {
            Source::Segment { s, .. } => s[0].min(s[1]),
            Source::Triangle { s, .. } => s[0].min(s[1]).min(s[2]),
        }
    }

    /// The least of value(x) + slope·|p − x| over the source's points x
    /// (slope 0: the value at p when a triangle holds p, else ∞).
    fn graded_at(&self, p: DVec2, slope: f64) -> f64 {
        match *self {
            Source::Segment { a, b, s } => segment_graded(p, a, b, s, slope),
            Source::Triangle { p: t, s } => triangle_graded(p, t, s, slope),
        }
    }
}

/// [`Source::graded_at`] of a segment: the function of the parameter is
/// convex, so its stationary point clamped to [0, 1] is the minimum.
fn segment_graded(p: DVec2, a: DVec2, b: DVec2, s: [f64; 2], slope: f64) -> f64 {
    let d = b - a;
    let len = d.length();
    if len == 0.0 || slope == 0.0 {
        return s[0].min(s[1]) + slope * p.distance(a);
    }
    let dir = d / len;
    let u = (p - a).dot(dir);
    let w = (p - a).perp_dot(dir).abs();
    let k = (s[1] - s[0]) / (len * slope);
    let t = if k >= 1.0 {
        0.0
    } else if k <= -1.0 {
        1.0
    } else {
        ((u - k * w / (1.0 - k * k).sqrt()) / len).clamp(0.0, 1.0)
    };
    s[0] + t * (s[1] - s[0]) + slope * p.distance(a + d * t)
}

/// [`Source::graded_at`] of a triangle: the linear value at p when p is
/// inside and the values rise no faster than the slope, else the least
/// over its sides (the minimum of a convex function over a triangle lies
/// inside only at a stationary point).
fn triangle_graded(p: DVec2, t: [DVec2; 3], s: [f64; 3], slope: f64) -> f64 {
    let area2 = geom::orient2d(t[0], t[1], t[2]);
    if area2 == 0.0 {
        return f64::INFINITY;
    }
    let w = [
        geom::orient2d(t[1], t[2], p) / area2,
        geom::orient2d(t[2], t[0], p) / area2,
        geom::orient2d(t[0], t[1], p) / area2,
    ];
    let inside = w.iter().all(|&x| x >= 0.0);
    if inside {
        let grad = ((t[1] - t[2]).perp() * s[0]
            + (t[2] - t[0]).perp() * s[1]
            + (t[0] - t[1]).perp() * s[2])
            .length()
            / area2.abs();
        if slope == 0.0 || grad <= slope {
            return w[0] * s[0] + w[1] * s[1] + w[2] * s[2];
        }
    } else if slope == 0.0 {
        return f64::INFINITY;
    }
    (0..3)
        .map(|i| {
            let j = (i + 1) % 3;
            segment_graded(p, t[i], t[j], [s[i], s[j]], slope)
        })
        .fold(f64::INFINITY, f64::min)
}

/// A bounding-volume tree over boxes with a value each: every node keeps
/// its box and the least value below it, for branch-and-bound queries.
#[derive(Clone, Debug, Default)]
struct Bvh {
    nodes: Vec<BvhNode>,
    /// Item ids in leaf order.
    items: Vec<u32>,
}

#[derive(Clone, Copy, Debug)]
struct BvhNode {
    lo: DVec2,
    hi: DVec2,
    min: f64,
    /// Leaf: items[start..end]; inner: children `left` and `left + 1`... as ids.
    start: u32,
    end: u32,
    left: u32,
    right: u32,
}

const LEAF: u32 = u32::MAX;
const LEAF_SIZE: usize = 4;

impl Bvh {
    fn build(boxes: &[(DVec2, DVec2, f64)]) -> Bvh {
        let mut t = Bvh {
            nodes: Vec::with_capacity(2 * boxes.len() / LEAF_SIZE + 1),
            items: (0..boxes.len() as u32).collect(),
        };
        if !boxes.is_empty() {
            t.node(boxes, 0, boxes.len());
        }
        t
    }

    /// Builds the node over items[start..end] (median split on the axis
    /// the centres spread most along); returns its id.
    fn node(&mut self, boxes: &[(DVec2, DVec2, f64)], start: usize, end: usize) -> u32 {
        let (mut lo, mut hi, mut min) = (DVec2::INFINITY, DVec2::NEG_INFINITY, f64::INFINITY);
        let (mut clo, mut chi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for &i in &self.items[start..end] {
            let (l, h, m) = boxes[i as usize];
            (lo, hi, min) = (lo.min(l), hi.max(h), min.min(m));
            (clo, chi) = (clo.min(l + h), chi.max(l + h));
        }
        let id = self.nodes.len() as u32;
        self.nodes.push(BvhNode {
            lo,
            hi,
            min,
            start: start as u32,
            end: end as u32,
            left: LEAF,
            right: LEAF,
        });
        if end - start <= LEAF_SIZE {
            return id;
        }
        // Split across the centres' spread, not the boxes': long boxes
        // sharing one x-range (a comb of slits) have equal centres in x,
        // and a median split on ties separates nothing.
        let axis = usize::from((chi - clo).y > (chi - clo).x);
        let centre = |i: &u32| {
            let (l, h, _) = boxes[*i as usize];
            (l + h)[axis]
        };
        let mid = (start + end) / 2;
        self.items[start..end]
            .select_nth_unstable_by(mid - start, |x, y| centre(x).total_cmp(&centre(y)));
        let left = self.node(boxes, start, mid);
        let right = self.node(boxes, mid, end);
        let n = &mut self.nodes[id as usize];
        (n.left, n.right) = (left, right);
        id
    }

    /// The least `eval(item)` below `init`, visiting only nodes whose
    /// `bound` (a lower bound of every eval below them) is smaller than the
    /// best so far.
    fn least(
        &self,
        init: f64,
        bound: impl Fn(&BvhNode) -> f64,
        mut eval: impl FnMut(u32) -> f64,
    ) -> f64 {
        let mut best = init;
        if self.nodes.is_empty() {
            return best;
        }
        // Median splits keep the depth, and so this depth-first stack,
        // within log2(items) + 1: inline, no allocation per query.
        let mut stack: smallvec::SmallVec<[u32; 64]> = smallvec::smallvec![0u32];
        while let Some(n) = stack.pop() {
            let node = &self.nodes[n as usize];
            if bound(node) >= best {
                continue;
            }
            if node.left == LEAF {
                for &i in &self.items[node.start as usize..node.end as usize] {
                    best = best.min(eval(i));
                }
                continue;
            }
            let (l, r) = (node.left, node.right);
            let (bl, br) = (
                bound(&self.nodes[l as usize]),
                bound(&self.nodes[r as usize]),
            );
            // The nearer child last, so it is searched first.
            if bl <= br {
                stack.extend([r, l]);
            } else {
                stack.extend([l, r]);
            }
        }
        best
    }
}

fn box_distance(p: DVec2, lo: DVec2, hi: DVec2) -> f64 {
    (lo - p).max(p - hi).max(DVec2::ZERO).length()
}

/// An input feature for the local feature size: a segment between point
/// ids, or a lone point (a == b).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Feature {
    pub a: u32,
    pub b: u32,
}

/// The target edge length everywhere, in the unit frame.
#[derive(Clone, Debug)]
pub(crate) struct SizeField {
    /// The least of h and `--max-area`'s h: the cap where no region has one.
    cap: f64,
    /// Per region id (0: none), its cap (∞: none).
    region_cap: Vec<f64>,
    /// Per region id, a box holding the region (for lower bounds).
    region_box: Vec<(DVec2, DVec2)>,
    slope: f64,
    sources: Vec<Source>,
    tree: Bvh,
}

impl SizeField {
    /// h everywhere.
    pub(crate) fn uniform(h: f64) -> SizeField {
        SizeField {
            cap: h,
            region_cap: vec![f64::INFINITY],
            region_box: vec![(DVec2::NEG_INFINITY, DVec2::INFINITY)],
            slope: 0.0,
            sources: Vec::new(),
            tree: Bvh::default(),
        }
    }

    /// Whether the field is h everywhere (the uniform mesher's path, bit
    /// for bit).
    pub(crate) fn is_uniform(&self) -> bool {
        self.sources.is_empty() && self.region_cap.iter().all(|&c| c >= self.cap)
    }

    /// The cap where no region has its own (h, or `--max-area`'s).
    pub(crate) fn cap(&self) -> f64 {
        self.cap
    }

    /// The target size at `p` in region `region` (0: none).
    #[inline]
    pub(crate) fn at(&self, p: DVec2, region: u32) -> f64 {
        let cap = self.region_cap_of(region);
        if self.sources.is_empty() {
            return cap;
        }
        self.graded(p, cap)
    }

    /// The target size on a segment between regions `r1` and `r2`.
    pub(crate) fn on_segment(&self, p: DVec2, r1: u32, r2: u32) -> f64 {
        self.at(p, r1).min(self.at(p, r2))
    }

    /// The cap in region `region` (h where it has none).
    pub(crate) fn region_cap(&self, region: u32) -> f64 {
        self.region_cap_of(region)
    }

    fn region_cap_of(&self, region: u32) -> f64 {
        self.cap.min(
            self.region_cap
                .get(region as usize)
                .copied()
                .unwrap_or(f64::INFINITY),
        )
    }

    /// The least of `init` and every source's graded value at `p`.
    fn graded(&self, p: DVec2, init: f64) -> f64 {
        let slope = self.slope;
        let sources = &self.sources;
        self.tree.least(
            init,
            |n| {
                if slope == 0.0 {
                    // Ungraded: only a triangle holding p speaks there.
                    let inside = p.cmpge(n.lo).all() && p.cmple(n.hi).all();
                    if inside {
                        n.min
                    } else {
                        f64::INFINITY
                    }
                } else {
                    n.min + slope * box_distance(p, n.lo, n.hi)
                }
            },
            |i| sources[i as usize].graded_at(p, slope),
        )
    }

    /// A lower bound of the field over the box [lo, hi] (for sizing the
    /// front grid's cells; never above the true least).
    pub(crate) fn lower_bound(&self, lo: DVec2, hi: DVec2) -> f64 {
        self.lower_bound_with(lo, hi, &|| self.at(0.5 * (lo + hi), 0))
    }

    /// [`SizeField::lower_bound`] given the field's value at the box's
    /// centre in region 0, `at_centre()` (asked only when graded; the region caps meeting the box
    /// are at most region 0's, so the least of them and `at_centre` is the
    /// graded query from that least, bit for bit).
    fn lower_bound_with(&self, lo: DVec2, hi: DVec2, at_centre: &dyn Fn() -> f64) -> f64 {
        let mut best = self.cap;
        for (r, &(rlo, rhi)) in self.region_box.iter().enumerate() {
            if rlo.cmple(hi).all() && rhi.cmpge(lo).all() {
                best = best.min(self.region_cap[r]);
            }
        }
        if self.sources.is_empty() {
            return best;
        }
        if self.slope > 0.0 {
            // Lipschitz: nothing in the box is below the centre's value minus slope·radius.
            let r = 0.5 * lo.distance(hi);
            return best.min((best.min(at_centre()) - self.slope * r).max(0.0));
        }
        let sources = &self.sources;
        let meets = |l: DVec2, h: DVec2| l.cmple(hi).all() && h.cmpge(lo).all();
        self.tree.least(
            best,
            |n| {
                if meets(n.lo, n.hi) {
                    n.min
                } else {
                    f64::INFINITY
                }
            },
            |i| {
                let s = &sources[i as usize];
                let (l, h) = s.bbox();
                if meets(l, h) {
                    s.min_value()
                } else {
                    f64::INFINITY
                }
            },
        )
    }

    /// Triangles the field needs over the box beyond the uniform cap's
    /// count there: ∫ 1/(√3/4·s²) − 1/(√3/4·cap²) dA, summed over boxes
    /// split until each is at most twice the field's lower bound in it. It
    /// counts the box, not the domain, so it errs high (the job estimate
    /// and step budget build on it). Stops once the sum is over `limit`
    /// (the caller refuses the job then; `f64::INFINITY`: no limit).
    pub(crate) fn extra_triangles(&self, (lo, hi): (DVec2, DVec2), limit: f64) -> f64 {
        if self.sources.is_empty() || !(lo.cmple(hi).all()) {
            return 0.0;
        }
        const EQUILATERAL: f64 = 0.433_012_701_892_219_3;
        let base = 1.0 / (EQUILATERAL * self.cap * self.cap);
        let mut total = 0.0;
        let mut stack = vec![(lo, hi, 0u32)];
        while let Some((lo, hi, depth)) = stack.pop() {
            let ext = hi - lo;
            // The centre's value serves both the box's lower bound and,
            // at a leaf, its size (one graded query, not two).
            let s = self.at(0.5 * (lo + hi), 0);
            if depth < 30 && self.lower_bound_with(lo, hi, &|| s) < 0.5 * ext.max_element() {
                let mid = 0.5 * (lo + hi);
                stack.push((lo, mid, depth + 1));
                stack.push((DVec2::new(mid.x, lo.y), DVec2::new(hi.x, mid.y), depth + 1));
                stack.push((DVec2::new(lo.x, mid.y), DVec2::new(mid.x, hi.y), depth + 1));
                stack.push((mid, hi, depth + 1));
                continue;
            }
            total += ext.x * ext.y * (1.0 / (EQUILATERAL * s * s) - base).max(0.0);
            if total > limit {
                break;
            }
        }
        total
    }

    /// How the edges of `mesh` (unit frame, regions set) met the field;
    /// `quality` is its quality report against `h`. A uniform field is
    /// the cap everywhere, so the quality report's edge/h already is the
    /// ratio (scaled by h/cap): no second pass over the edges (it was 4%
    /// of the uniform square's instructions).
    pub(crate) fn report(
        &self,
        mesh: &crate::mesh::Mesh,
        quality: &super::quality::QualityReport,
        h: f64,
    ) -> SizeReport {
        if self.is_uniform() {
            let k = h / self.cap;
            let cap = if mesh.n_edges() == 0 { 0.0 } else { self.cap };
            return SizeReport {
                min: cap,
                max: cap,
                ratio_mean: quality.edge_mean * k,
                ratio_p5: quality.edge_p5 * k,
                ratio_p95: quality.edge_p95 * k,
            };
        }
        let mut ratios = Vec::with_capacity(mesh.n_edges());
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        // Without region caps every region's target is the same.
        let capped = self.region_cap.iter().any(|c| c.is_finite());
        for e in mesh.edges() {
            let h = mesh.edge_halfedge(e);
            let region = match capped {
                false => 0,
                true => [h, mesh.twin(h)]
                    .iter()
                    .filter_map(|&x| mesh.face(x))
                    .map(|f| *mesh.data().region.get(f))
                    .max()
                    .unwrap_or(0),
            };
            let (u, v) = mesh.edge_vertices(e);
            let (pu, pv) = (mesh.position(u).truncate(), mesh.position(v).truncate());
            let target = self.at(0.5 * (pu + pv), region);
            (lo, hi) = (lo.min(target), hi.max(target));
            ratios.push(pu.distance(pv) / target);
        }
        let mean = ratios.iter().sum::<f64>() / ratios.len().max(1) as f64;
        // The quality report's percentiles (two selections, not a sort).
        let (p5, p95) = (
            super::quality::percentile(&mut ratios, 0.05),
            super::quality::percentile(&mut ratios, 0.95),
        );
        SizeReport {
            min: if ratios.is_empty() { 0.0 } else { lo },
            max: hi,
            ratio_mean: mean,
            ratio_p5: p5,
            ratio_p95: p95,
        }
    }
}

/// The size field over a mesh's edges: the field's range at their
/// midpoints, and edge length / field there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SizeReport {
    /// The smallest target size over the mesh's edges.
    pub min: f64,
    /// The largest target size over the mesh's edges.
    pub max: f64,
    /// The mean of edge length over its target size.
    pub ratio_mean: f64,
    /// The 5th percentile of that ratio.
    pub ratio_p5: f64,
    /// The 95th percentile of that ratio.
    pub ratio_p95: f64,
}

/// Everything a size field is built from, in the unit frame.
pub(crate) struct FieldInput<'a> {
    pub h: f64,
    pub sizing: &'a Sizing,
    /// The background, already in the unit frame.
    pub background: Option<&'a Background>,
    pub points: &'a [DVec2],
    /// Segments and lone points: the local feature size's features.
    pub features: &'a [Feature],
    /// Per region id (0: none): its cap (∞: none) and the segments (as
    /// point-id pairs) bounding it.
    pub regions: Vec<(f64, Vec<(u32, u32)>)>,
}

/// Segment pieces whose local feature size is known to within a factor
/// of 3/4: a piece is split while it is longer than half its midpoint's
/// feature distance.
const PIECE_RATIO: f64 = 0.5;
/// A piece longer than this many times its midpoint's feature distance
/// would cost that many pieces of the rule above (quadratic on a comb of
/// long slits): it is tried whole first, see [`flat_piece`].
const LONG_PIECE: f64 = 8.0;
/// A whole long piece's value is at least this share of the feature
/// distance anywhere on it (the short pieces' rule gives 3/5).
const FLAT_RATIO: f64 = 0.75;
/// Splits of one input segment stop this deep (2^-40 of its length).
const MAX_PIECE_DEPTH: u32 = 40;

impl SizeField {
    pub(crate) fn build(input: &FieldInput) -> SizeField {
        let slope = (input.sizing.grade - 1.0).max(0.0);
        let mut field = SizeField::uniform(input.h);
        field.slope = slope;
        let mut sources = Vec::new();
        if slope > 0.0 {
            lfs_sources(input, &mut sources);
        }
        for (r, (cap, segs)) in input.regions.iter().enumerate() {
            if r >= field.region_cap.len() {
                field.region_cap.push(f64::INFINITY);
                field
                    .region_box
                    .push((DVec2::INFINITY, DVec2::NEG_INFINITY));
            }
            field.region_cap[r] = *cap;
            if r == 0 {
                continue;
            }
            let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
            for &(a, b) in segs {
                let (pa, pb) = (input.points[a as usize], input.points[b as usize]);
                (lo, hi) = (lo.min(pa).min(pb), hi.max(pa).max(pb));
                if slope > 0.0 && *cap < input.h {
                    sources.push(Source::Segment {
                        a: pa,
                        b: pb,
                        s: [*cap; 2],
                    });
                }
            }
            field.region_box[r] = (lo, hi);
        }
        if let Some(bg) = input.background {
            for t in &bg.triangles {
                let [i, j, k] = t.map(|v| v as usize);
                sources.push(Source::Triangle {
                    p: [bg.points[i], bg.points[j], bg.points[k]],
                    s: [bg.sizes[i], bg.sizes[j], bg.sizes[k]],
                });
            }
        }
        // Sources at or above h everywhere can never be the least.
        sources.retain(|s| s.min_value() < input.h);
        let boxes: Vec<(DVec2, DVec2, f64)> = sources
            .iter()
            .map(|s| {
                let (lo, hi) = s.bbox();
                (lo, hi, s.min_value())
            })
            .collect();
        field.tree = Bvh::build(&boxes);
        field.sources = sources;
        field
    }
}

/// The local feature size as sources: every point at its distance to the
/// nearest feature not through it, every segment in pieces at (a lower
/// bound of) theirs: short pieces at their midpoint's distance less half
/// their length, long pieces whose distance is nearly constant (a slit
/// beside a parallel slit) whole, at their least distance, so the source
/// count follows the input, not its length over its feature size.
fn lfs_sources(input: &FieldInput, out: &mut Vec<Source>) {
    let pts = input.points;
    let feats = input.features;
    let ends = |f: &Feature| (pts[f.a as usize], pts[f.b as usize]);
    let boxes: Vec<(DVec2, DVec2, f64)> = feats
        .iter()
        .map(|f| {
            let (a, b) = ends(f);
            (a.min(b), a.max(b), 0.0)
        })
        .collect();
    let tree = Bvh::build(&boxes);
    // The least distance from segment p0–p1 (a point when equal) to a
    // feature `keep` admits, and that feature.
    let nearest = |p0: DVec2, p1: DVec2, keep: &dyn Fn(&Feature) -> bool| {
        let (lo, hi) = (p0.min(p1), p0.max(p1));
        let mut which = None;
        let mut best = f64::INFINITY;
        tree.least(
            f64::INFINITY,
            |n| box_box_distance(lo, hi, n.lo, n.hi),
            |i| {
                let f = &feats[i as usize];
                if !keep(f) {
                    return f64::INFINITY;
                }
                let (a, b) = ends(f);
                let d = segment_segment_distance(p0, p1, a, b);
                if d < best {
                    (best, which) = (d, Some(i));
                }
                d
            },
        );
        (best, which)
    };
    let mut used = vec![false; pts.len()];
    for f in feats {
        used[f.a as usize] = true;
        used[f.b as usize] = true;
    }
    for (v, &p) in pts.iter().enumerate() {
        let v = v as u32;
        if !used[v as usize] {
            continue;
        }
        let (d, _) = nearest(p, p, &|f| f.a != v && f.b != v);
        if d < input.h {
            out.push(Source::Segment {
                a: p,
                b: p,
                s: [d; 2],
            });
        }
    }
    for f in feats.iter().filter(|f| f.a != f.b) {
        let adjacent = |g: &Feature| [g.a, g.b].iter().any(|x| *x == f.a || *x == f.b);
        let keep = |g: &Feature| !adjacent(g);
        let (a, b) = ends(f);
        let mut stack = vec![(0.0f64, 1.0f64, 0u32)];
        while let Some((t0, t1, depth)) = stack.pop() {
            let (p0, p1) = (a.lerp(b, t0), a.lerp(b, t1));
            let len = p0.distance(p1);
            let mid = 0.5 * (p0 + p1);
            let (d, witness) = nearest(mid, mid, &keep);
            // The feature distance is 1-Lipschitz: nothing on the piece is
            // nearer than this.
            let lower = d - 0.5 * len;
            if lower >= input.h {
                continue;
            }
            let s = if len <= PIECE_RATIO * d || depth >= MAX_PIECE_DEPTH {
                Some(lower)
            } else if len > LONG_PIECE * d {
                flat_piece(p0, p1, witness.map(|g| ends(&feats[g as usize])), &|| {
                    nearest(p0, p1, &keep).0
                })
            } else {
                None
            };
            match s {
                Some(s) if s < input.h => out.push(Source::Segment {
                    a: p0,
                    b: p1,
                    s: [s.max(f64::MIN_POSITIVE); 2],
                }),
                Some(_) => {}
                None => {
                    let tm = 0.5 * (t0 + t1);
                    stack.push((tm, t1, depth + 1));
                    stack.push((t0, tm, depth + 1));
                }
            }
        }
    }
}

/// The value of a long piece p0–p1 as one source, when its feature
/// distance is nearly constant: the least distance from the piece to a
/// feature (`least`), if that is at least [`FLAT_RATIO`] of an upper bound
/// of the distance anywhere on it. The bound is the distance to the
/// midpoint's nearest feature `witness`: convex along the piece, so its
/// larger end value.
fn flat_piece(
    p0: DVec2,
    p1: DVec2,
    witness: Option<(DVec2, DVec2)>,
    least: &dyn Fn() -> f64,
) -> Option<f64> {
    let (ga, gb) = witness?;
    let most = segment_distance(p0, ga, gb).max(segment_distance(p1, ga, gb));
    let least = least();
    (least >= FLAT_RATIO * most).then_some(least)
}

/// The distance between boxes [alo, ahi] and [blo, bhi] (0 when they meet).
fn box_box_distance(alo: DVec2, ahi: DVec2, blo: DVec2, bhi: DVec2) -> f64 {
    (blo - ahi).max(alo - bhi).max(DVec2::ZERO).length()
}

fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let l2 = ab.length_squared();
    if l2 == 0.0 {
        return p.distance(a);
    }
    let t = ((p - a).dot(ab) / l2).clamp(0.0, 1.0);
    p.distance(a + ab * t)
}

/// The distance between segments a–b and c–d (either may be a point): 0
/// when they cross (exact orientation signs), else the least of the four
/// end-to-segment distances (touching and overlapping cases give 0 there).
fn segment_segment_distance(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    let sides = |p: DVec2, q: DVec2, r: DVec2, s: DVec2| {
        let (x, y) = (geom::orient2d(p, q, r), geom::orient2d(p, q, s));
        (x > 0.0 && y < 0.0) || (x < 0.0 && y > 0.0)
    };
    if sides(a, b, c, d) && sides(c, d, a, b) {
        return 0.0;
    }
    segment_distance(a, c, d)
        .min(segment_distance(b, c, d))
        .min(segment_distance(c, a, b))
        .min(segment_distance(d, a, b))
}

/// How far (relative) a segment may run over a whole number of field sizes
/// and still be cut into that many parts. On a regular n-gon the feature
/// size at a vertex (the distance to the nearest feature not adjacent) is
/// a hair below the segment's own length: 4e-8 relative on the 10⁴-gon,
/// 1e-6 on the 2000-gon. With a slack of 1e-9 every segment was halved
/// (the 10⁴-gon: 20k boundary edges, 101 200 triangles; 90 540 at 1e-4,
/// Triangle 50 272). 1e-3 already changed the airfoil gap's mesh and 1e-2
/// gave it a 14° triangle; 1e-4 leaves issue #17's other cases as they were.
const PART_SLACK: f64 = 1e-4;

/// Points splitting segment a→b so that each part is about the field's
/// size there (the integral of 1/size over the segment, rounded up to a
/// whole number of parts, shared out equally); the ends are not included.
pub(crate) fn split_by_field(a: DVec2, b: DVec2, size: &dyn Fn(DVec2) -> f64) -> Vec<DVec2> {
    let len = a.distance(b);
    if len == 0.0 {
        return Vec::new();
    }
    // (t, ∫₀ᵗ len/size) at steps of a quarter of the local size.
    let mut samples = vec![(0.0f64, 0.0f64)];
    let (mut t, mut acc) = (0.0f64, 0.0f64);
    let mut s = size(a).max(len * 1e-9);
    while t < 1.0 {
        let dt = (0.25 * s / len).min(1.0 - t);
        let s_next = size(a.lerp(b, t + dt)).max(len * 1e-9);
        // Trapezoid on 1/size: exact for a constant field.
        acc += dt * len * 0.5 * (1.0 / s + 1.0 / s_next);
        t += dt;
        s = s_next;
        samples.push((t.min(1.0), acc));
    }
    let n = (acc * (1.0 - PART_SLACK)).ceil().max(1.0) as usize;
    let mut out = Vec::with_capacity(n.saturating_sub(1));
    let mut k = 0;
    for j in 1..n {
        let target = acc * j as f64 / n as f64;
        while k + 1 < samples.len() && samples[k + 1].1 < target {
            k += 1;
        }
        let (t0, c0) = samples[k];
        let (t1, c1) = samples[(k + 1).min(samples.len() - 1)];
        let f = if c1 > c0 {
            (target - c0) / (c1 - c0)
        } else {
            0.0
        };
        out.push(a.lerp(b, t0 + f * (t1 - t0)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn square_features() -> (Vec<DVec2>, Vec<Feature>) {
        let pts = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
            // A tiny hole near the bottom side.
            DVec2::new(0.5, 0.01),
            DVec2::new(0.51, 0.01),
            DVec2::new(0.505, 0.02),
        ];
        let f = |a, b| Feature { a, b };
        let feats = vec![
            f(0, 1),
            f(1, 2),
            f(2, 3),
            f(3, 0),
            f(4, 5),
            f(5, 6),
            f(6, 4),
        ];
        (pts, feats)
    }

    fn field(grade: f64, bg: Option<&Background>) -> SizeField {
        let (pts, feats) = square_features();
        let sizing = Sizing {
            grade,
            background: None,
        };
        SizeField::build(&FieldInput {
            h: 0.1,
            sizing: &sizing,
            background: bg,
            points: &pts,
            features: &feats,
            regions: vec![(f64::INFINITY, vec![])],
        })
    }

    #[test]
    fn small_features_shrink_the_field_nearby_only() {
        let f = field(1.3, None);
        let near = f.at(DVec2::new(0.505, 0.005), 0);
        assert!(near <= 0.011, "{near}");
        // Graded: 0.3 per unit of distance from the hole.
        let far = f.at(DVec2::new(0.505, 0.3), 0);
        assert!(far > 0.05 && far <= 0.1, "{far}");
        assert_eq!(f.at(DVec2::new(0.1, 0.9), 0), 0.1);
        assert!(!f.is_uniform());
    }

    #[test]
    fn grade_one_drops_the_feature_size() {
        let f = field(1.0, None);
        assert!(f.is_uniform());
        assert_eq!(f.at(DVec2::new(0.505, 0.005), 0), 0.1);
    }

    #[test]
    fn a_segment_source_is_its_closed_form() {
        // Brute force over the segment's points against the closed form.
        let (a, b, s) = (DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), [0.01, 0.2]);
        for p in [
            DVec2::new(0.3, 0.2),
            DVec2::new(-0.5, 0.1),
            DVec2::new(2.0, -1.0),
        ] {
            let exact = segment_graded(p, a, b, s, 0.3);
            let brute = (0..=10_000)
                .map(|i| {
                    let t = i as f64 / 10_000.0;
                    s[0] + t * (s[1] - s[0]) + 0.3 * p.distance(a.lerp(b, t))
                })
                .fold(f64::INFINITY, f64::min);
            assert!((exact - brute).abs() < 1e-6, "{p}: {exact} vs {brute}");
        }
    }

    #[test]
    fn a_background_triangle_is_linear_inside_and_graded_outside() {
        let bg = Background {
            points: vec![
                DVec2::new(0.0, 0.0),
                DVec2::new(1.0, 0.0),
                DVec2::new(0.0, 1.0),
            ],
            sizes: vec![0.02, 0.05, 0.05],
            triangles: vec![[0, 1, 2]],
        };
        let f = field(1.0, Some(&bg));
        // Linear inside (gradient 0.03 ≤ any slope), h outside when ungraded.
        assert!((f.at(DVec2::new(0.2, 0.2), 0) - 0.032).abs() < 1e-3);
        assert_eq!(f.at(DVec2::new(0.9, 0.9), 0), 0.1);
        let g = field(1.3, Some(&bg));
        let out = g.at(DVec2::new(0.6, 0.6), 0);
        assert!(out < 0.1 && out > 0.05, "{out}");
    }

    #[test]
    fn splitting_follows_the_field_and_is_equal_when_uniform() {
        let (a, b) = (DVec2::ZERO, DVec2::new(1.0, 0.0));
        let pts = split_by_field(a, b, &|_| 0.1);
        assert_eq!(pts.len(), 9);
        for (j, p) in pts.iter().enumerate() {
            assert!((p.x - (j + 1) as f64 / 10.0).abs() < 1e-9);
        }
        let graded = split_by_field(a, b, &|p| 0.01 + 0.3 * p.x);
        let first = graded[0].x;
        assert!(first < 0.015, "{first}");
        let last = 1.0 - graded[graded.len() - 1].x;
        assert!(last > 0.2 && last < 0.4, "{last}");
    }

    #[test]
    fn a_bad_background_is_refused() {
        let mut bg = Background {
            points: vec![DVec2::ZERO],
            sizes: vec![0.1],
            triangles: vec![[0, 0, 1]],
        };
        assert!(matches!(
            bg.check(),
            Err(BackgroundError::MissingPoint { point: 1, .. })
        ));
        bg.triangles.clear();
        bg.sizes[0] = -1.0;
        assert!(matches!(
            bg.check(),
            Err(BackgroundError::BadSize { point: 0, .. })
        ));
    }

    /// Near-horizontal slits (ends and tilts from `rows`) in the unit
    /// square: long pieces beside parallel ones, and short ones.
    fn slits(rows: &[(f64, f64, f64, f64)]) -> (Vec<DVec2>, Vec<Feature>) {
        let (mut pts, mut feats) = (Vec::new(), Vec::new());
        for &(x0, len, y, tilt) in rows {
            let n = pts.len() as u32;
            pts.push(DVec2::new(x0, y));
            pts.push(DVec2::new(x0 + len, y + tilt));
            feats.push(Feature { a: n, b: n + 1 });
        }
        (pts, feats)
    }

    fn field_of(pts: &[DVec2], feats: &[Feature], grade: f64, h: f64) -> SizeField {
        let sizing = Sizing {
            grade,
            background: None,
        };
        SizeField::build(&FieldInput {
            h,
            sizing: &sizing,
            background: None,
            points: pts,
            features: feats,
            regions: vec![(f64::INFINITY, vec![])],
        })
    }

    #[test]
    fn a_comb_of_slits_has_a_source_count_linear_in_its_slits() {
        for n in [64u32, 256] {
            let rows: Vec<_> = (0..n)
                .map(|k| (0.05, 0.9, (f64::from(k) + 0.5) / f64::from(n), 0.0))
                .collect();
            let (pts, feats) = slits(&rows);
            let f = field_of(&pts, &feats, 1.3, 0.05);
            // One source per slit and per slit end (the outer two slits
            // have one neighbour: a few pieces each).
            let count = f.sources.len();
            assert!(count <= 3 * n as usize + 64, "{n} slits: {count} sources");
            // Between two slits: the spacing, graded by the half gap.
            let at = f.at(DVec2::new(0.5, 0.5), 0);
            let gap = 1.0 / f64::from(n);
            assert!((at - 1.15 * gap).abs() < 1e-9 * gap, "{at} vs {gap}");
        }
    }

    #[test]
    fn the_triangle_integral_stops_past_its_limit() {
        let rows: Vec<_> = (0..256)
            .map(|k| (0.05, 0.9, (f64::from(k) + 0.5) / 256.0, 0.0))
            .collect();
        let (pts, feats) = slits(&rows);
        let f = field_of(&pts, &feats, 1.3, 0.05);
        let bbox = (DVec2::ZERO, DVec2::ONE);
        let full = f.extra_triangles(bbox, f64::INFINITY);
        // Slits 1/256 apart: the graded mesh is ~n² triangles.
        assert!(full > 1e5, "{full}");
        let cut = f.extra_triangles(bbox, 1000.0);
        assert!(cut > 1000.0 && cut < full / 10.0, "{cut} of {full}");
    }

    proptest! {
        /// The tree's branch-and-bound search is the least over every
        /// source, bit for bit (the least of floats is exact, whatever the
        /// order the search visits them in).
        #[test]
        fn the_search_is_the_least_over_all_sources(
            rows in prop::collection::vec(
                (0.0f64..0.5, 0.001f64..0.5, 0.0f64..1.0, -0.01f64..0.01), 1..24),
            grade in 1.05f64..2.0,
            queries in prop::collection::vec((-0.2f64..1.2, -0.2f64..1.2), 1..16),
        ) {
            let (pts, feats) = slits(&rows);
            let f = field_of(&pts, &feats, grade, 0.1);
            for (x, y) in queries {
                let p = DVec2::new(x, y);
                let brute = f
                    .sources
                    .iter()
                    .map(|s| s.graded_at(p, f.slope))
                    .fold(f.cap, f64::min);
                prop_assert_eq!(f.at(p, 0).to_bits(), brute.to_bits(), "at {}", p);
            }
        }

        /// On a feature, the field is at most the distance to the nearest
        /// feature not adjacent to it (every piece, whole or split, is a
        /// lower bound of that distance).
        #[test]
        fn pieces_are_below_the_feature_distance(
            rows in prop::collection::vec(
                (0.0f64..0.5, 0.001f64..0.5, 0.0f64..1.0, -0.01f64..0.01), 2..24),
            on in 0usize..24, t in 0.0f64..1.0,
        ) {
            let (pts, feats) = slits(&rows);
            let f = field_of(&pts, &feats, 1.3, 0.1);
            let which = feats[on % feats.len()];
            let p = pts[which.a as usize].lerp(pts[which.b as usize], t);
            let lfs = feats
                .iter()
                .filter(|g| [g.a, g.b].iter().all(|x| *x != which.a && *x != which.b))
                .map(|g| segment_distance(p, pts[g.a as usize], pts[g.b as usize]))
                .fold(f.cap, f64::min);
            prop_assert!(f.at(p, 0) <= lfs * (1.0 + 1e-12), "{} > {} at {}", f.at(p, 0), lfs, p);
        }

        /// The gradation rule holds between any two points, for any grade.
        #[test]
        fn the_field_is_graded(
            grade in 1.05f64..2.0,
            px in -0.2f64..1.2, py in -0.2f64..1.2,
            qx in -0.2f64..1.2, qy in -0.2f64..1.2,
        ) {
            let bg = Background {
                points: vec![DVec2::new(0.2, 0.2), DVec2::new(0.8, 0.3), DVec2::new(0.4, 0.9)],
                sizes: vec![0.001, 0.09, 0.03],
                triangles: vec![[0, 1, 2]],
            };
            let f = field(grade, Some(&bg));
            let (p, q) = (DVec2::new(px, py), DVec2::new(qx, qy));
            let (sp, sq) = (f.at(p, 0), f.at(q, 0));
            prop_assert!((sp - sq).abs() <= (grade - 1.0) * p.distance(q) + 1e-12,
                "{sp} at {p}, {sq} at {q}");
        }

        /// The box bound is a lower bound.
        #[test]
        fn the_lower_bound_holds(
            x in 0.0f64..0.9, y in 0.0f64..0.9, w in 0.001f64..0.1,
            u in 0.0f64..1.0, v in 0.0f64..1.0,
        ) {
            let f = field(1.3, None);
            let (lo, hi) = (DVec2::new(x, y), DVec2::new(x + w, y + w));
            let p = lo + (hi - lo) * DVec2::new(u, v);
            prop_assert!(f.lower_bound(lo, hi) <= f.at(p, 0));
        }
    }
}
