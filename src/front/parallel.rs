//! Meshing a PSLG in parallel parts (`MeshOptions::threads`), merged into
//! one mesh that does not show where it was cut.
//!
//! **Cuts.** N parts are N − 1 parallel straight cuts across the longer
//! extent of the graph's bounding box (stripes: for the two and three
//! parts asked for in practice they balance as well as recursive
//! bisection, and every face of the arrangement then lies in exactly one
//! stripe). Cut i sits where the meshed area to its left is i/N of the
//! whole (bisection on the clipped shoelace area of the meshed cycles, holes
//! counting negative), then moves within a window of ±4% of the extent to
//! the candidate position that keeps clear of the graph: no vertex closer
//! than [`VERTEX_CLEARANCE`] × the size field there (a crossing near a
//! segment's end goes through that end instead, [`SNAP`]), crossings at
//! least [`CLEARANCE`] × their local size apart along the cut,
//! and, among those, the steepest smallest crossing angle (a shallow
//! crossing makes a thin corner on one side). A line that cannot be placed
//! so falls back to one part ([`PslgOutput::parts`](super::PslgOutput)).
//!
//! **Parts as PSLG problems.** Along a cut, only the intervals that lie in
//! meshed faces become segments (found from the darts on either side of
//! each crossing), so a cut is clipped at holes and at the outside. Each
//! crossed segment is split at its crossing, and the cut pieces carry the
//! private marker [`CUT`]. The arrangement of the cut graph is rebuilt and
//! every new face takes its region from the original face it came from
//! (a region point fills only its own side of a cut otherwise). The front
//! input of the whole cut graph is built once, so every cut is discretized
//! once, by the size field of the uncut graph (the cuts are not features:
//! sizes do not change). Part p's input is the loops of the faces in
//! stripe p, renumbered, with the interior points in the stripe; a cut is
//! a boundary of both parts beside it, with the same points.
//!
//! **Meshing and merging.** The parts are meshed by the ordinary front
//! (`front_mesh`, with its audit and cleanup; the reports are measured
//! once, on the merged mesh), in a `rayon` pool
//! of N threads. Results are collected in part order, so nothing depends
//! on scheduling. The merged mesh has the whole input's points first (the
//! same ids in every part), then each part's own vertices in part order;
//! faces come part by part and the mesh is built in bulk. Cut pieces are
//! then *not* constraints and their inner points not fixed: the global
//! cleanup may flip across the cut, and smoothing moves cut points as any
//! other, so the cuts leave no mark beyond their crossings with segments
//! (which are ordinary Steiner points of those segments).

use glam::{DVec2, DVec3};
use rayon::prelude::*;

use super::arrange::{arrange, walk, Arrangement, UNBOUNDED};
use super::input::{FrontInput, Piece};
use super::pslg::{CleanSegment, Cleaned, Pslg, Region, HULL, NO_VERTEX};
use super::sizing::SizeField;
use super::{MeshError, MeshOptions, MeshOutput, StepCounts};
use crate::mesh::{FaceList, Mesh, VertexId};

/// The marker of cut pieces while the parts are meshed; none is left on
/// the merged mesh.
pub(crate) const CUT: i64 = i64::MIN;

/// How far (in local sizes) a cut keeps between its crossings.
const CLEARANCE: f64 = 0.3;

/// How far (in sizes of the field) a cut keeps from every vertex but the
/// ends of the segments it crosses: the cut is divided at the field's
/// size, and a vertex nearer than half of it leaves a strip of thin
/// triangles between them.
const VERTEX_CLEARANCE: f64 = 0.5;

/// A crossing closer than this (in local sizes) to an end of its segment
/// moves to that end: splitting there would leave a short piece, which the
/// front grades down to, with thin triangles.
const SNAP: f64 = 0.3;

/// Candidate cut positions tried on each side of the balanced one.
const CANDIDATES: usize = 64;

/// The window the candidates span on each side, as a fraction of the extent.
const WINDOW: f64 = 0.04;

/// Fewer estimated triangles per part than this: one part (the merge
/// costs more than it saves, and tiny domains rarely have room for a cut).
const MIN_PART_TRIANGLES: f64 = 200.0;

/// Crossing angles above this count the same when choosing a cut.
const GOOD_DEGREES: f64 = 60.0;

/// The cut graph of a PSLG, ready to mesh in parts.
struct CutGraph {
    c: Cleaned,
    arr: Arrangement,
    /// The axis the cuts are perpendicular to (0: x, 1: y).
    axis: usize,
    /// The cut positions along `axis`, increasing.
    cuts: Vec<f64>,
}

/// One part: its front input and the global id of each of its points.
struct Part {
    input: FrontInput,
    global: Vec<u32>,
    /// The share of the job's estimated triangles.
    estimate: usize,
}

/// What the caller needs to know of the PSLG to mesh it in parts.
pub(crate) struct Job<'a> {
    pub g: &'a Pslg,
    pub c: &'a Cleaned,
    pub arr: &'a Arrangement,
    pub holes: &'a [DVec2],
    pub regions: &'a [Region],
    pub field: &'a SizeField,
    pub opts: &'a MeshOptions,
    pub estimate: usize,
    /// The inner points of segment k of a (cut) graph, as the uncut route
    /// discretizes its segments.
    pub split: &'a (dyn Fn(&Cleaned, &Arrangement, usize) -> Vec<DVec2> + Sync),
}

/// Meshes the job in `opts.threads` parts; `None` when it cannot be cut
/// (too small, no clear position, or steps to record), and the caller
/// meshes it whole.
pub(crate) fn mesh_in_parts(job: &Job) -> Result<Option<(MeshOutput, usize)>, MeshError> {
    let n = job.opts.threads;
    if n < 2 || job.opts.record_steps || (job.estimate as f64) < MIN_PART_TRIANGLES * n as f64 {
        return Ok(None);
    }
    let Some(cut) = cut_graph(job, n) else {
        return Ok(None);
    };
    let mut input =
        FrontInput::from_arrangement(&cut.c, &cut.arr, &|k| (job.split)(&cut.c, &cut.arr, k));
    let interior: Vec<(DVec2, i64)> = cut
        .arr
        .loose
        .iter()
        .filter(|&&(_, f)| cut.arr.face_meshed(f))
        .map(|&(v, _)| (cut.c.points[v], cut.c.marker[v]))
        .collect();
    input.add_interior(&interior);
    let parts = split_input(&input, &cut, job.estimate);
    if parts.iter().any(|p| p.input.loops.is_empty()) {
        return Ok(None);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .map_err(|e| MeshError::Internal(format!("cannot start {n} threads: {e}")))?;
    let outs: Vec<Result<super::FrontMesh, MeshError>> = pool.install(|| {
        parts
            .par_iter()
            .map(|p| super::front_mesh(&p.input, job.opts, job.field, p.estimate, &mut |_| {}))
            .collect()
    });
    let outs = outs.into_iter().collect::<Result<Vec<_>, _>>()?;
    let n_parts = outs.len();
    Ok(Some((
        merge(&input, &parts, outs, job.opts, job.field)?,
        n_parts,
    )))
}

/// The cut graph for `n` parts, or `None` if some cut finds no clear place.
fn cut_graph(job: &Job, n: usize) -> Option<CutGraph> {
    let (c, arr) = (job.c, job.arr);
    let (lo, hi) = super::bounding_box(c.points.iter().copied());
    let axis = if hi.x - lo.x >= hi.y - lo.y { 0 } else { 1 };
    let polygons: Vec<Vec<DVec2>> = (0..arr.cycles.len())
        .filter(|&k| arr.meshed(k))
        .map(|k| cycle_points(c, arr, k))
        .collect();
    let total = area_below(&polygons, axis, f64::INFINITY);
    if total.is_nan() || total <= 0.0 {
        return None;
    }
    let local = local_sizes(c, arr, job.field);
    let (u0, u1) = (lo[axis], hi[axis]);
    let mut cuts = Vec::with_capacity(n - 1);
    for i in 1..n {
        let target = total * i as f64 / n as f64;
        let balanced = bisect(u0, u1, |t| area_below(&polygons, axis, t) < target);
        cuts.push(place_cut(c, arr, &local, axis, balanced, u1 - u0)?);
    }
    if cuts.windows(2).any(|w| w[0] >= w[1]) {
        return None;
    }
    split_graph(job, axis, cuts)
}

/// The polygon of cycle `k`.
fn cycle_points(c: &Cleaned, arr: &Arrangement, k: usize) -> Vec<DVec2> {
    walk(&arr.next, arr.cycles[k])
        .map(|d| c.points[Arrangement::dart_ends(c, d).0])
        .collect()
}

/// The smallest t in [lo, hi] with `below(t)` false, to float precision.
fn bisect(mut lo: f64, mut hi: f64, below: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if below(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The signed area of the polygons' parts with coordinate `axis` below
/// `t` (each clipped to the half-plane, Sutherland–Hodgman: one
/// half-plane keeps a non-convex polygon's signed area exact).
fn area_below(polygons: &[Vec<DVec2>], axis: usize, t: f64) -> f64 {
    let mut total = 0.0;
    let mut clipped = Vec::new();
    for poly in polygons {
        clipped.clear();
        let n = poly.len();
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            let (pin, qin) = (p[axis] < t, q[axis] < t);
            if pin {
                clipped.push(p);
            }
            if pin != qin {
                let s = (t - p[axis]) / (q[axis] - p[axis]);
                clipped.push(p + (q - p) * s);
            }
        }
        total += crate::geom::polygon_area(&clipped);
    }
    total
}

/// Sizes at each point of the graph.
struct Local {
    /// The shortest kept segment at it, at most h.
    seg: Vec<f64>,
    /// The size field there (what the cut is divided at nearby).
    field: Vec<f64>,
}

fn local_sizes(c: &Cleaned, arr: &Arrangement, field: &SizeField) -> Local {
    let mut seg = vec![field.cap(); c.points.len()];
    for k in (0..c.segments.len()).filter(|&k| kept(arr, k)) {
        let s = c.segments[k];
        let len = c.points[s.a].distance(c.points[s.b]);
        for v in [s.a, s.b] {
            seg[v] = seg[v].min(len);
        }
    }
    let field = c.points.iter().map(|&p| field.at(p, 0)).collect();
    Local { seg, field }
}

/// Whether segment `k` has a meshed face on either side.
fn kept(arr: &Arrangement, k: usize) -> bool {
    arr.meshed(arr.cycle[2 * k]) || arr.meshed(arr.cycle[2 * k + 1])
}

/// A crossing of the line `axis = t` with kept segment `seg`: where along
/// the line (the other coordinate), where along the segment, and whether
/// the face above it (larger other coordinate) is meshed.
#[derive(Clone, Copy, Debug)]
struct Crossing {
    w: f64,
    s: f64,
    seg: usize,
    meshed_above: bool,
    meshed_below: bool,
    /// The segment end the cut passes through instead, when the crossing
    /// is closer to it than [`SNAP`] × its local size.
    snap: Option<usize>,
}

/// The crossings of the line `axis = t`, sorted along it, with the
/// smallest crossing angle in degrees; `None` if a vertex or two
/// crossings are too close to it.
fn crossings(
    c: &Cleaned,
    arr: &Arrangement,
    local: &Local,
    axis: usize,
    t: f64,
) -> Option<(Vec<Crossing>, f64)> {
    let other = 1 - axis;
    let mut used = vec![false; c.points.len()];
    for k in (0..c.segments.len()).filter(|&k| kept(arr, k)) {
        used[c.segments[k].a] = true;
        used[c.segments[k].b] = true;
    }
    for &(v, f) in &arr.loose {
        used[v] |= arr.face_meshed(f);
    }
    let mut found = Vec::new();
    let mut smallest = 90.0f64;
    for k in (0..c.segments.len()).filter(|&k| kept(arr, k)) {
        let seg = c.segments[k];
        let (a, b) = (c.points[seg.a], c.points[seg.b]);
        if (a[axis] < t) == (b[axis] < t) {
            continue;
        }
        let s = (t - a[axis]) / (b[axis] - a[axis]);
        let d = b - a;
        let sine = d[axis].abs() / d.length();
        smallest = smallest.min(sine.clamp(0.0, 1.0).asin().to_degrees());
        // The left of a→b points to larger `other` when the segment runs
        // towards larger `axis` on x-cuts, and the reverse on y-cuts.
        let up = (d[axis] > 0.0) == (axis == 0);
        let (left, right) = (
            arr.meshed(arr.cycle[2 * k]),
            arr.meshed(arr.cycle[2 * k + 1]),
        );
        let (above, below) = if up { (left, right) } else { (right, left) };
        let len = d.length();
        let snap = if s * len < SNAP * local.seg[seg.a] && s <= 0.5 {
            Some(seg.a)
        } else if (1.0 - s) * len < SNAP * local.seg[seg.b] {
            Some(seg.b)
        } else {
            None
        };
        found.push(Crossing {
            w: a[other] + d[other] * s,
            s,
            seg: k,
            meshed_above: above,
            meshed_below: below,
            snap,
        });
    }
    found.sort_by(|x, y| x.w.total_cmp(&y.w).then(x.seg.cmp(&y.seg)));
    if !clear_of_vertices(c, local, axis, t, &found, &used) {
        return None;
    }
    for pair in found.windows(2) {
        let (x, y) = (pair[0], pair[1]);
        let size = local.seg[c.segments[x.seg].a].min(local.seg[c.segments[y.seg].a]);
        // The faces on either side of a gap must agree, or the graph is
        // not what this walk assumes (overlaps are cleaned away before).
        if y.w - x.w < CLEARANCE * size || x.meshed_above != y.meshed_below {
            return None;
        }
    }
    Some((found, smallest))
}

/// Whether the line `axis = t` keeps clear of the vertices in use: every
/// vertex but the crossed segments' ends at least [`VERTEX_CLEARANCE`] ×
/// the field's size there from the line. A crossed segment's end near its crossing is where the cut
/// passes instead ([`Crossing::snap`]): the cut then bends by less than
/// that distance, inside the wedge between the segment and the line, which
/// no other segment enters (it would cross the line between two crossings
/// or end near the line), unless that end is a junction of two crossed
/// segments: then the line is refused.
fn clear_of_vertices(
    c: &Cleaned,
    local: &Local,
    axis: usize,
    t: f64,
    found: &[Crossing],
    used: &[bool],
) -> bool {
    let mut on_crossed = vec![0u32; c.points.len()];
    for x in found {
        let s = c.segments[x.seg];
        on_crossed[s.a] += 1;
        on_crossed[s.b] += 1;
    }
    // A cut through a vertex that ends another crossed segment too (a
    // junction astride the line) could meet itself there.
    if found
        .iter()
        .any(|x| x.snap.is_some_and(|v| on_crossed[v] > 1))
    {
        return false;
    }
    (0..c.points.len())
        .filter(|&v| used[v] && on_crossed[v] == 0)
        .all(|v| (c.points[v][axis] - t).abs() >= VERTEX_CLEARANCE * local.field[v])
}

/// The clear position nearest `balanced` with the steepest smallest
/// crossing (within [`WINDOW`] × `extent`), or `None`.
fn place_cut(
    c: &Cleaned,
    arr: &Arrangement,
    local: &Local,
    axis: usize,
    balanced: f64,
    extent: f64,
) -> Option<f64> {
    let step = WINDOW * extent / CANDIDATES as f64;
    let mut best: Option<(f64, f64)> = None;
    for i in 0..=2 * CANDIDATES {
        // 0, −1, +1, −2, +2, …: the nearest wins a tie.
        let k = i.div_ceil(2) as f64 * if i % 2 == 1 { -1.0 } else { 1.0 };
        let t = balanced + k * step;
        let Some((found, angle)) = crossings(c, arr, local, axis, t) else {
            continue;
        };
        if !found.iter().any(|x| x.meshed_above) {
            continue;
        }
        let score = angle.min(GOOD_DEGREES);
        if best.is_none_or(|(s, _)| score > s) {
            best = Some((score, t));
        }
        if score >= GOOD_DEGREES {
            break;
        }
    }
    best.map(|(_, t)| t)
}

/// The graph with every cut added: crossed segments split at their
/// crossings, cut pieces in the meshed intervals, the arrangement rebuilt
/// with each face's region and hole status taken from the uncut one.
fn split_graph(job: &Job, axis: usize, cuts: Vec<f64>) -> Option<CutGraph> {
    let (c, arr) = (job.c, job.arr);
    let mut points = c.points.clone();
    let mut origin = c.origin.clone();
    let mut marker = c.marker.clone();
    // Per original segment: (parameter, new point) of each crossing.
    let mut splits: Vec<Vec<(f64, usize)>> = vec![Vec::new(); c.segments.len()];
    let mut cut_segments = Vec::new();
    let local = local_sizes(c, arr, job.field);
    for &t in &cuts {
        let (found, _) = crossings(c, arr, &local, axis, t)?;
        let mut ids = Vec::with_capacity(found.len());
        for x in &found {
            if let Some(v) = x.snap {
                ids.push(v);
                continue;
            }
            let s = c.segments[x.seg];
            let p = c.points[s.a] + (c.points[s.b] - c.points[s.a]) * x.s;
            ids.push(points.len());
            points.push(p);
            origin.push(NO_VERTEX);
            marker.push(s.marker);
            splits[x.seg].push((x.s, points.len() - 1));
        }
        for (i, pair) in found.windows(2).enumerate() {
            if pair[0].meshed_above {
                cut_segments.push(CleanSegment {
                    a: ids[i],
                    b: ids[i + 1],
                    marker: CUT,
                    input: HULL,
                });
            }
        }
    }
    let mut segments = Vec::with_capacity(c.segments.len() + cut_segments.len());
    let mut from = Vec::with_capacity(segments.capacity());
    for (k, s) in c.segments.iter().enumerate() {
        let mut at = std::mem::take(&mut splits[k]);
        at.sort_by(|x, y| x.0.total_cmp(&y.0));
        let chain: Vec<usize> = std::iter::once(s.a)
            .chain(at.iter().map(|&(_, p)| p))
            .chain([s.b])
            .collect();
        for w in chain.windows(2) {
            segments.push(CleanSegment {
                a: w[0],
                b: w[1],
                ..*s
            });
            from.push(k);
        }
    }
    from.extend(std::iter::repeat_n(usize::MAX, cut_segments.len()));
    segments.extend(cut_segments);
    let cut = Cleaned {
        points,
        origin,
        marker,
        segments,
    };
    let new_arr = match arrange(job.g, &cut, job.holes, job.regions) {
        Ok(a) => inherit_faces(arr, a, &from),
        // The uncut graph arranged; a failure here is the cut's doing,
        // and the caller then meshes whole.
        Err(_) => return None,
    };
    Some(CutGraph {
        c: cut,
        arr: new_arr,
        axis,
        cuts,
    })
}

/// Gives each outer cycle of `new` the region and hole status of the
/// uncut face it lies in, found through one of its darts on a piece of an
/// original segment (`from[segment]`; cut pieces are `usize::MAX`).
fn inherit_faces(old: &Arrangement, mut new: Arrangement, from: &[usize]) -> Arrangement {
    for k in 0..new.cycles.len() {
        if new.face[k] != k {
            continue;
        }
        let dart = walk(&new.next, new.cycles[k]).find(|&d| from[d / 2] != usize::MAX);
        let Some(d) = dart else { continue };
        let old_face = old.face[old.cycle[2 * from[d / 2] + (d & 1)]];
        if old_face != UNBOUNDED {
            new.region[k] = old.region[old_face];
            new.eaten[k] = old.eaten[old_face];
        }
    }
    new
}

/// The part of each meshed face of the cut graph: how many cuts lie
/// below its outer cycle's centroid.
fn face_parts(cut: &CutGraph) -> Vec<usize> {
    (0..cut.arr.cycles.len())
        .map(|k| {
            if cut.arr.face[k] != k {
                return 0;
            }
            let u = centroid(&cycle_points(&cut.c, &cut.arr, k))[cut.axis];
            cut.cuts.iter().filter(|&&t| t < u).count()
        })
        .collect()
}

/// The area centroid of a positive polygon.
fn centroid(pts: &[DVec2]) -> DVec2 {
    let n = pts.len();
    let (mut sum, mut twice_area) = (DVec2::ZERO, 0.0);
    for i in 0..n {
        let (p, q) = (pts[i], pts[(i + 1) % n]);
        let cross = p.perp_dot(q);
        sum += (p + q) * cross;
        twice_area += cross;
    }
    sum / (3.0 * twice_area)
}

/// The front input of each part of `input` (the whole cut graph's),
/// in part order.
fn split_input(input: &FrontInput, cut: &CutGraph, estimate: usize) -> Vec<Part> {
    let n = cut.cuts.len() + 1;
    let face_part = face_parts(cut);
    // Loop l of `input` is the l-th meshed cycle (`from_arrangement`'s order).
    let meshed: Vec<usize> = (0..cut.arr.cycles.len())
        .filter(|&k| cut.arr.meshed(k))
        .collect();
    let part_of_point = |p: DVec2| cut.cuts.iter().filter(|&&t| t < p[cut.axis]).count();
    let total_area: f64 = meshed
        .iter()
        .map(|&k| crate::geom::polygon_area(&cycle_points(&cut.c, &cut.arr, k)))
        .sum();
    (0..n)
        .map(|p| {
            let loops: Vec<usize> = (0..meshed.len())
                .filter(|&l| face_part[cut.arr.face[meshed[l]]] == p)
                .collect();
            let mut part = sub_input(input, &loops, |l| cut.arr.face[meshed[l]] == meshed[l]);
            for &v in &input.interior {
                if part_of_point(input.points[v as usize]) == p {
                    part.push_interior(input, v);
                }
            }
            let area: f64 = loops
                .iter()
                .map(|&l| crate::geom::polygon_area(&cycle_points(&cut.c, &cut.arr, meshed[l])))
                .sum();
            let share = if total_area > 0.0 {
                area / total_area
            } else {
                1.0
            };
            part.estimate = (estimate as f64 * share * 1.1) as usize + 1000;
            part
        })
        .collect()
}

/// The front input of loops `loops` of `input`, renumbered in the order
/// the loops reach their points; `outer(l)` says whether loop l is a
/// face's outer boundary (for χ).
fn sub_input(input: &FrontInput, loops: &[usize], outer: impl Fn(usize) -> bool) -> Part {
    let mut local = vec![u32::MAX; input.points.len()];
    let mut part = Part {
        input: FrontInput::default(),
        global: Vec::new(),
        estimate: 0,
    };
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for &l in loops {
        let ids: Vec<u32> = input.loops[l]
            .iter()
            .map(|&v| part.local_id(input, &mut local, v))
            .collect();
        let n = ids.len();
        edges.extend((0..n).map(|i| undirected(ids[i], ids[(i + 1) % n])));
        part.input.chi += if outer(l) { 1 } else { -1 };
        part.input.loops.push(ids);
        part.input.loop_region.push(input.loop_region[l]);
    }
    edges.sort_unstable();
    for piece in &input.pieces {
        let (a, b) = (local[piece.a as usize], local[piece.b as usize]);
        if a != u32::MAX && b != u32::MAX && edges.binary_search(&undirected(a, b)).is_ok() {
            part.input.pieces.push(Piece { a, b, ..*piece });
        }
    }
    part.input.chi += part.input.points.len() as i64 - part.input.pieces.len() as i64;
    part
}

fn undirected(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

impl Part {
    /// The part's id of global point `v`, numbering it on first sight.
    fn local_id(&mut self, input: &FrontInput, local: &mut [u32], v: u32) -> u32 {
        if local[v as usize] == u32::MAX {
            local[v as usize] = self.input.points.len() as u32;
            self.input.points.push(input.points[v as usize]);
            self.input.marker.push(input.marker[v as usize]);
            self.global.push(v);
        }
        local[v as usize]
    }

    /// Adds global interior point `v` as an interior point of the part.
    fn push_interior(&mut self, input: &FrontInput, v: u32) {
        self.input.interior.push(self.input.points.len() as u32);
        self.input.points.push(input.points[v as usize]);
        self.input.marker.push(input.marker[v as usize]);
        self.global.push(v);
    }
}

/// The parts' meshes as one: global points first, each part's own
/// vertices after, in part order; then the constraints of the uncut
/// segments, the global cleanup and the finishing of [`super::mesh_front`].
fn merge(
    input: &FrontInput,
    parts: &[Part],
    outs: Vec<super::FrontMesh>,
    opts: &MeshOptions,
    field: &SizeField,
) -> Result<MeshOutput, MeshError> {
    let mut positions: Vec<DVec3> = input.points.iter().map(|p| p.extend(0.0)).collect();
    let n_faces: usize = outs.iter().map(|o| o.mesh.n_faces()).sum();
    let mut faces = FaceList::with_capacity(n_faces, 3 * n_faces);
    let mut regions: Vec<u32> = Vec::with_capacity(n_faces);
    let mut counts = StepCounts::default();
    let (mut flips, mut insertions) = (0, 0);
    for (part, out) in parts.iter().zip(outs) {
        let mesh = out.mesh;
        let own = part.global.len();
        let first = positions.len() as u32;
        let id = |v: VertexId| {
            let v = v.index();
            if v < own {
                part.global[v]
            } else {
                first + (v - own) as u32
            }
        };
        positions.extend_from_slice(&mesh.positions()[own..]);
        let mut corners = Vec::with_capacity(3);
        for f in mesh.faces() {
            corners.clear();
            corners.extend(mesh.face_vertices(f).map(id));
            faces.push(&corners);
            regions.push(*mesh.data().region.get(f));
        }
        counts += &out.counts;
        flips += out.cleanup.flips;
        insertions += out.cleanup.insertions;
    }
    let mut mesh = Mesh::from_faces(positions, &faces)
        .map_err(|e| MeshError::Internal(format!("the parts do not merge: {e}")))?;
    drop(faces);
    mark_merged(&mut mesh, input, &regions)?;
    if mesh.euler_characteristic() != input.chi {
        return Err(MeshError::AuditFailed {
            step: counts.total(),
            message: format!(
                "merged χ = {}, expected χ(domain) = {}",
                mesh.euler_characteristic(),
                input.chi
            ),
        });
    }
    let cleanup = if opts.cleanup {
        super::cleanup::clean_below(&mut mesh, opts.min_angle)
    } else {
        super::CleanupCounts::default()
    };
    let mut out = super::finish(mesh, input, opts, field, counts, Vec::new());
    out.cleanup_flips = flips + cleanup.flips;
    out.cleanup_insertions = insertions + cleanup.insertions;
    Ok(out)
}

/// The merged mesh's data: uncut segment pieces are constraints with their
/// markers, points on them and interior points fixed with theirs, cut
/// points free (marker 0), each face's region as its part gave it.
fn mark_merged(mesh: &mut Mesh, input: &FrontInput, regions: &[u32]) -> Result<(), MeshError> {
    let mut fixed = vec![false; input.points.len()];
    for &v in &input.interior {
        fixed[v as usize] = true;
    }
    for piece in input.pieces.iter().filter(|p| p.marker != CUT) {
        let (a, b) = (
            VertexId::new(piece.a as usize),
            VertexId::new(piece.b as usize),
        );
        let h = mesh.find_halfedge(a, b).ok_or_else(|| {
            MeshError::Internal(format!(
                "segment piece {a}–{b} is not an edge of the merged mesh"
            ))
        })?;
        let e = mesh.edge(h);
        let data = mesh.data_mut();
        data.constraint.set(e, true);
        data.edge_marker.set(e, piece.marker);
        fixed[piece.a as usize] = true;
        fixed[piece.b as usize] = true;
    }
    for (v, (&marker, &fixed)) in input.marker.iter().zip(&fixed).enumerate() {
        let data = mesh.data_mut();
        data.fixed.set(VertexId::new(v), fixed);
        data.vertex_marker
            .set(VertexId::new(v), if marker == CUT { 0 } else { marker });
    }
    if regions.iter().any(|&r| r != 0) {
        let faces: Vec<_> = mesh.faces().collect();
        for (f, &r) in faces.into_iter().zip(regions) {
            mesh.data_mut().region.set(f, r);
        }
    }
    Ok(())
}
