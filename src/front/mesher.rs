//! The main loop: pick the shortest front edge, choose the paper's case from
//! the front angles, check the candidate triangle exactly against the
//! nearby front, and add it to the mesh with `add_face_with_sides` (the incremental
//! `add_face`, given the sides the front already knows).

use std::cell::Cell;

use glam::{DVec2, DVec3};

use super::audit::Auditor;
use super::grid::{any_in_box, Grid};
use super::input::{Floors, FrontInput};
use super::loops::{Front, NONE};
use super::queue::EdgeQueue;
use super::sizing::SizeField;
use super::step::{StepCounts, StepKind, StepRecord};
use super::{MeshError, MeshOptions};
use crate::geom;
use crate::mesh::{HalfEdgeId, Mesh, VertexId};

/// After this many failed attempts on one edge the front is stuck there.
const MAX_FAILS: u8 = 8;

/// Front corners (degrees) a coarsening step may fill: nearly straight,
/// and not reflex. Wider windows spike corners whose neighbours then close
/// badly (on the 10⁴-gon: 150–210° made a 27.3° triangle; 140–220° 135k
/// triangles and 27.2°, 120–240° 145k, against 101k and 30.1° here).
/// Reflex corners (a front expanding round a hole) coarsened with the
/// point on their own bisector took the airfoil to 4187 triangles but
/// made a 27.3° triangle there (to 200°) or 13 of 720 triangles over 1.5×
/// the field under bg_cone.ply (to 190°): left out. (The 10⁴-gon's 101k
/// figures here predate `PART_SLACK` in `sizing.rs`: its segments halved.)
const COARSEN_CORNER: (f64, f64) = (160.0, 180.0);
/// A coarsening step is taken when the front edge it makes (the two short
/// edges' lengths together) is at most this times the field a layer in:
/// up to ~1.5× the field where it is made, at or below it a layer or two
/// later as the field grows. Measured on issue #17's cases (`tools/bench-sizing`):
/// 1.3 left the 10⁴-gon at 111k triangles, 1.42–1.48 at 101k with
/// 1.48 keeping the airfoil at 30°, 1.6 coarsened so early the later
/// layers lost their rhythm (106k). On the boundary layer itself (both
/// edges input segments) even 2.0 here and for [`COARSEN_LONGEST`] took
/// the 10⁴-gon from 90 540 to 95 604 triangles.
const COARSEN_BELOW: f64 = 1.48;
/// The longest edge a coarsening step may leave, over the field at its
/// triangle's centroid: issue #17 asks each triangle's longest edge within
/// ~1.5× the field there (bg_cone.ply: 1.45 left 4 triangles over 1.5×,
/// 1.4 none; 1.35 cost the 10⁴-gon 16% more triangles).
const COARSEN_LONGEST: f64 = 1.4;
/// The coarsening point's height over the corner, as multiples of the
/// short edges' mean length: its right triangles have their smallest
/// angle atan(1/1.5) = 33.7° at the top.
const COARSEN_HEIGHT: (f64, f64) = (0.7, 1.5);

/// A corner of the front at a vertex: the edge arriving and the edge leaving.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Corner {
    inc: u32,
    out: u32,
}

/// What a proposal must meet beyond validity: the worst triangle shape, and
/// the smallest front angle it leaves behind (a front corner of φ can only
/// be filled by triangles with an angle below φ, so small corners are never
/// made while there is any other choice). Relaxed as an edge keeps failing,
/// but never below the floor (see [`Accept::ladder`]) until the very last try.
#[derive(Clone, Copy, Debug)]
struct Accept {
    min_front: f64,
    /// cos(min_front), for the atan2-free comparison.
    min_front_cos: f64,
    min_q: f64,
    /// cos of the floor: the smallest angle the triangle that will close a
    /// leftover corner below 90° may have (1: any).
    floor_cos: f64,
    /// cos of the smallest angle the triangle itself may have: the floor,
    /// or 1 when `min_q` already implies it (see [`q_of_fattest`]).
    shape_cos: f64,
}

/// Tries per edge at the relaxed levels of [`Accept::ladder`]: levels 0 and
/// 1 are the target, then four steps down, the floor, the lowest step
/// without the floor, and anything.
const LEVELS: usize = MAX_FAILS as usize + 1;

impl Accept {
    const ANY: Accept = Accept {
        min_front: 0.0,
        min_front_cos: 1.0,
        min_q: 0.0,
        floor_cos: 1.0,
        shape_cos: 1.0,
    };

    /// The acceptance for each failure count (the last for any count
    /// beyond): leftover front angles from `target` (degrees, the asked
    /// minimum angle) down to a third of it in steps, with shape limits
    /// from q 0.5 down to 0.1, each also holding the triangle's own angles
    /// and the close of the corners it leaves to `floor`, the smallest
    /// angle the input forces there (see [`Floors`]);
    /// then the floor alone, so a thin wedge is closed across rather than
    /// split by points that make thinner corners. Only then the lowest step
    /// without the floor (where nothing meets it, as in a gap far narrower
    /// than the boundary's pieces, that does better than anything), and
    /// anything, so the front always closes.
    fn ladder(target: f64, floor: f64) -> [Accept; LEVELS] {
        std::array::from_fn(|i| Accept::level(target, floor, i))
    }

    /// Level `i` of [`Accept::ladder`].
    fn level(target: f64, floor: f64, i: usize) -> Accept {
        let at = |deg: f64, q: f64, floor: f64| {
            let min_front = deg.max(floor).to_radians();
            let floor_cos = floor.to_radians().cos();
            Accept {
                min_front,
                min_front_cos: min_front.cos(),
                min_q: q,
                floor_cos,
                // Most proposals meet a q that already rules thinner ones
                // out: the common path then makes no extra test.
                shape_cos: if q >= q_of_fattest(floor) {
                    1.0
                } else {
                    floor_cos
                },
            }
        };
        let t = target;
        match i {
            0 | 1 => at(t, 0.5, floor),
            2 => at(t * 5.0 / 6.0, 0.4, floor),
            3 => at(t * 4.0 / 6.0, 0.3, floor),
            4 => at(t * 3.0 / 6.0, 0.2, floor),
            5 => at(t * 2.0 / 6.0, 0.1, floor),
            6 => at(floor, 0.0, floor),
            7 => at(t * 2.0 / 6.0, 0.1, 0.0),
            _ => Accept::ANY,
        }
    }
}

/// Why candidate triangles were refused, counted for the message that
/// names a stuck edge. Cells, so the exact test can stay `&self`.
#[derive(Default)]
struct Refusals {
    /// Clockwise or flat.
    inverted: Cell<u32>,
    /// Outside the front corner at one of its existing vertices.
    outside_corner: Cell<u32>,
    /// Below the shape or leftover-front-angle limits ([`Accept`]).
    shape: Cell<u32>,
    /// Crossing a front edge or enclosing a front vertex.
    blocked: Cell<u32>,
}

impl Refusals {
    fn count(c: &Cell<u32>) {
        c.set(c.get() + 1);
    }

    fn reset(&self) {
        for c in [
            &self.inverted,
            &self.outside_corner,
            &self.shape,
            &self.blocked,
        ] {
            c.set(0);
        }
    }

    /// Why every candidate failed, in words.
    fn reason(&self) -> String {
        let (i, o, s, b) = (
            self.inverted.get(),
            self.outside_corner.get(),
            self.shape.get(),
            self.blocked.get(),
        );
        if i + o + s + b == 0 {
            return "no candidate triangle could be formed (no clean new point and no front vertex in reach)".into();
        }
        format!(
            "with the shape limits relaxed, every one of its {} candidate triangles was refused: \
             {b} crossed the front or enclosed a front vertex, {o} did not fit a front corner, \
             {i} were inverted or flat, {s} were too badly shaped",
            i + o + s + b
        )
    }
}

/// A triangle proposal: vertex ids (NONE for the new point), positions, and
/// for existing vertices the front corner the triangle must fit in.
struct Tri {
    v: [u32; 3],
    p: [DVec2; 3],
    corner: [Option<Corner>; 3],
}

pub(crate) struct Mesher<'o> {
    pub mesh: Mesh,
    pub front: Front,
    queue: EdgeQueue,
    h: f64,
    opts: &'o MeshOptions,
    /// The target size; `h` where it is uniform (then never asked).
    field: &'o SizeField,
    uniform: bool,
    /// Region (0: none) of each front loop, for the field's region caps:
    /// a loop never leaves the face of the input it started in.
    loop_region: Vec<u32>,
    pub steps: Vec<StepRecord>,
    pub counts: StepCounts,
    auditor: Option<Auditor>,
    /// Scratch buffer for candidate apexes, reused across steps.
    cands: Vec<(f64, u32, u32)>,
    /// Expected triangle count, for reservations and the step bound.
    estimate: usize,
    /// Front edges made by the current step, queued when it ends.
    pending: Vec<u32>,
    /// Puts h mid-bin in the queue key (see `push`).
    key_scale: f64,
    /// The case thresholds as [`geom::sweep_pseudo`] values.
    case_pseudo: (f64, f64),
    refusals: Refusals,
    /// The acceptance at each failure count ([`Accept::ladder`]) at the far floor.
    accepts: [Accept; LEVELS],
    /// The floor by place: `accepts` holds except near small corners.
    floors: Floors,
}

impl<'o> Mesher<'o> {
    #[cfg(test)]
    pub(crate) fn new(
        boundary: &[Vec<DVec2>],
        opts: &'o MeshOptions,
        field: &'o SizeField,
        chi_domain: i64,
        estimate: usize,
    ) -> Mesher<'o> {
        Mesher::from_input(
            &FrontInput::from_loops(boundary, chi_domain),
            opts,
            field,
            estimate,
        )
    }

    /// A mesher whose front is `input`'s loops; `input.chi` is what the
    /// Euler audit holds the run to.
    pub(crate) fn from_input(
        input: &FrontInput,
        opts: &'o MeshOptions,
        field: &'o SizeField,
        estimate: usize,
    ) -> Mesher<'o> {
        let chi_domain = input.chi;
        let (lo, hi) = input.points.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        // Without interior points one cell will do (no grid of cells to clear).
        let free_cell = if input.interior.is_empty() {
            (hi - lo).max_element().max(grid_cell(opts.h))
        } else {
            grid_cell(opts.h)
        };
        let free = Grid::new(lo, hi, free_cell);
        let grid = Grid::adaptive(lo, hi, grid_cell(opts.h), estimate, &|lo, hi| {
            grid_cell(field.lower_bound(lo, hi))
        });
        let mut front = Front::new(grid, free, opts.h);
        // About 1.5 front edges are made per triangle (advance-two makes three for two).
        // Hints, as `Mesh::reserve`: skipped when they cannot be had.
        let _ = front.pts.try_reserve(estimate / 2 + 16);
        let _ = front.edges.try_reserve(3 * estimate / 2 + 16);
        front.grid.reserve(3 * estimate / 2 + 16);
        let mut mesh = Mesh::new();
        // Near-equilateral triangles: V ≈ F/2, E ≈ 3F/2; 5% slack.
        let n_boundary = input.points.len();
        let faces = estimate + estimate / 20;
        mesh.reserve(faces / 2 + n_boundary, 3 * faces / 2 + n_boundary, faces);
        for &p in &input.points {
            mesh.add_vertex(p.extend(0.0));
            front.pts.push(p);
        }
        for l in &input.loops {
            front.add_loop(l);
        }
        front.pair_twins();
        for &v in &input.interior {
            front.free.insert(v, input.points[v as usize]);
        }
        front.n_free = input.interior.len();
        let auditor = opts.audit.then(|| Auditor::new(chi_domain));
        let floors = input.floors(opts.min_angle);
        let mut m = Mesher {
            mesh,
            front,
            queue: EdgeQueue::default(),
            h: opts.h,
            opts,
            field,
            uniform: field.is_uniform(),
            loop_region: input.loop_region.clone(),
            steps: Vec::new(),
            counts: StepCounts::default(),
            auditor,
            cands: Vec::new(),
            estimate,
            pending: Vec::new(),
            key_scale: 1.118 / opts.h,
            case_pseudo: (
                geom::pseudo_angle(opts.thresholds.close_max.to_radians()),
                geom::pseudo_angle(opts.thresholds.two_max.to_radians()),
            ),
            refusals: Refusals::default(),
            accepts: Accept::ladder(opts.min_angle, floors.far),
            floors,
        };
        for e in 0..m.front.edges.len() as u32 {
            m.push(e);
        }
        m
    }

    /// The acceptance for front edge `e` after `fails` failures: the
    /// ladder at the far floor, or near a small corner at that corner's.
    #[inline]
    fn accept(&self, e: u32, fails: u8) -> Accept {
        let level = (fails as usize).min(LEVELS - 1);
        if self.floors.corners.is_empty() {
            self.accepts[level]
        } else {
            self.accept_near_corners(e, level)
        }
    }

    /// [`Mesher::accept`] where the input has corners below the far floor.
    #[cold]
    fn accept_near_corners(&self, e: u32, level: usize) -> Accept {
        let [a, b] = self.edge_ends(e);
        let floor = self.floors.at(0.5 * (a + b), 0.5 * a.distance(b));
        if floor < self.floors.far {
            Accept::level(self.opts.min_angle, floor, level)
        } else {
            self.accepts[level]
        }
    }

    /// Queue key: length in bins 14–25% wide (an f32's exponent and two
    /// mantissa bits, scaled so that h sits mid-bin), stretched by (1 + failures)
    /// so an edge that failed waits until the front nearby has moved (but
    /// not until the end, where a deferred gap could only be closed badly);
    /// then the failure count (to spot stale entries), then age (FIFO within
    /// a bucket, see [`EdgeQueue`]). Coarse bins
    /// matter: with fine ones the ±10% spread of a layer's edge lengths
    /// decides the order, the front roughens, and colliding ripples split it
    /// into thousands of small loops (37k splits at 10⁶ triangles, mean q
    /// 0.987); with coarse bins a layer goes in age order, as a wave (433
    /// splits, mean q 0.9997). Short features still go first: they are bins
    /// apart.
    fn push(&mut self, e: u32) {
        let fails = self.front.e(e).fails;
        let len = self.front.len(e) * (1.0 + fails as f64);
        let len_key = ((len * self.key_scale) as f32).to_bits() >> 21;
        self.queue.push(len_key << 8 | fails as u32, e);
    }

    /// Steps until the front is empty. An edge that keeps failing is parked
    /// (out of the queue) while the rest of the front moves; when only parked
    /// edges are left they get another round, and a round in which nothing at
    /// all succeeds ends in [`MeshError::Stuck`] naming the first of them. Each
    /// round needs a successful step, so this always terminates.
    pub(crate) fn run(&mut self, progress: &mut dyn FnMut(usize)) -> Result<(), MeshError> {
        // The estimate counts the graded layers along short boundary parts
        // too, so the budget follows the real job, not the area alone.
        let step_limit = 8 * self.estimate + 10_000;
        let (mut n_steps, mut parked, mut progressed) = (0usize, Vec::new(), false);
        loop {
            let Some((key, e)) = self.queue.pop() else {
                parked.retain(|&e| self.front.e(e).alive);
                if parked.is_empty() {
                    break;
                }
                if !progressed {
                    return Err(self.stuck(parked[0])?);
                }
                progressed = false;
                for e in parked.drain(..) {
                    // Back to the relaxed criteria, not to the strict ones.
                    self.front.edges[e as usize].fails = MAX_FAILS - 2;
                    self.push(e);
                }
                continue;
            };
            let fails = (key & 0xff) as u8;
            let ed = self.front.e(e);
            if !ed.alive || ed.fails != fails {
                continue;
            }
            n_steps += 1;
            if n_steps > step_limit {
                return Err(self.step_limit(step_limit, e));
            }
            let before = self.counts_now();
            let outcome = self.step(e)?;
            // Queued only now: an edge made and consumed within the step
            // (advance-two's middle edge) never reaches the queue.
            let mut pending = std::mem::take(&mut self.pending);
            for &new in &pending {
                if self.front.e(new).alive {
                    self.push(new);
                }
            }
            pending.clear();
            self.pending = pending;
            match outcome {
                Some(kind) => {
                    progressed = true;
                    self.record(kind, before)?;
                }
                None if fails >= MAX_FAILS => parked.push(e),
                None => {
                    self.front.edges[e as usize].fails = fails + 1;
                    self.push(e);
                }
            }
            if n_steps & 0xffff == 0 {
                progress(self.mesh.n_faces());
            }
        }
        if self.front.alive != 0 {
            return Err(MeshError::Internal(format!(
                "{} front edges left with an empty queue",
                self.front.alive
            )));
        }
        Ok(())
    }

    /// The error for edge `e`, on which a whole round failed: its last
    /// attempt is run again (the mesh has not changed since, so it fails
    /// the same way) counting why each candidate was refused.
    fn stuck(&mut self, e: u32) -> Result<MeshError, MeshError> {
        self.refusals.reset();
        if self.step(e)?.is_some() {
            return Err(MeshError::Internal(format!(
                "front edge {e} failed a whole round, then succeeded unchanged"
            )));
        }
        let [a, b] = self.edge_ends(e);
        Ok(MeshError::Stuck {
            x0: a.x,
            y0: a.y,
            x1: b.x,
            y1: b.y,
            attempts: self.front.e(e).fails as u32 + 1,
            front_edges: self.front.alive,
            reason: self.refusals.reason(),
        })
    }

    /// The error when the step budget `steps` ran out while `current` was
    /// next: names the live front edge that failed most (ties: the oldest).
    fn step_limit(&self, steps: usize, current: u32) -> MeshError {
        let worst = (0..self.front.edges.len() as u32)
            .filter(|&e| self.front.e(e).alive)
            .fold(current, |w, e| {
                if self.front.e(e).fails > self.front.e(w).fails {
                    e
                } else {
                    w
                }
            });
        let [a, b] = self.edge_ends(worst);
        MeshError::StepLimit {
            steps,
            triangles: self.estimate as f64,
            front_edges: self.front.alive,
            x0: a.x,
            y0: a.y,
            x1: b.x,
            y1: b.y,
            fails: self.front.e(worst).fails as u32,
        }
    }

    fn edge_ends(&self, e: u32) -> [DVec2; 2] {
        let f = &self.front;
        [f.pos(f.origin(e)), f.pos(f.dest(e))]
    }

    fn counts_now(&self) -> (usize, usize, usize) {
        (
            self.mesh.n_vertices(),
            self.mesh.n_edges() + self.front.untouched,
            self.mesh.n_faces(),
        )
    }

    fn record(&mut self, kind: StepKind, before: (usize, usize, usize)) -> Result<(), MeshError> {
        self.counts.add(kind);
        let (v, e, f) = self.counts_now();
        if self.opts.record_steps {
            self.steps.push(StepRecord::new(kind, v, e, f));
        }
        if let Some(aud) = &mut self.auditor {
            aud.check(kind, before, (v, e, f), &self.front, self.counts.total())?;
        }
        Ok(())
    }

    /// One step on front edge `e`; `None` when every proposal failed.
    fn step(&mut self, e: u32) -> Result<Option<StepKind>, MeshError> {
        let lp = self.front.e(e).lp;
        let len = self.front.loop_len[lp as usize];
        if len == 3 {
            let c = self.front.next(self.front.next(e));
            if let Some(k) = self.try_apex(e, c, Accept::ANY)? {
                return Ok(Some(k));
            }
        } else if len <= 5 {
            // A bad fan is refused until the edge has failed a few times: the
            // general step may still place a better point inside.
            let acc = self.accept(e, self.front.e(e).fails);
            if let Some(k) = self.try_small_loop(e, acc)? {
                return Ok(Some(k));
            }
        }
        self.general_step(e)
    }

    fn general_step(&mut self, e: u32) -> Result<Option<StepKind>, MeshError> {
        let f = &self.front;
        let (pe, ne) = (f.prev(e), f.next(e));
        let (z, a, b, c) = (f.origin(pe), f.origin(e), f.dest(e), f.dest(ne));
        let (pz, pa, pb, pc) = (f.pos(z), f.pos(a), f.pos(b), f.pos(c));
        // Pseudo-angles (monotone in the angle, no atan2) pick the case.
        let (ang_a, ang_b) = (corner_pseudo(pa, pb, pz), corner_pseudo(pb, pc, pa));
        let (close_max, two_max) = self.case_pseudo;
        let fails = f.e(e).fails;
        let acc = self.accept(e, fails);
        // Ends in order of smaller front angle (ties: the end at b).
        let ends = if ang_b <= ang_a {
            [(true, ang_b), (false, ang_a)]
        } else {
            [(false, ang_a), (true, ang_b)]
        };
        for &(at_b, ang) in &ends {
            if ang <= close_max {
                // Close at b: apex c, whose corner is left by next(ne); at a: apex z, left by pe.
                let v_out = if at_b { self.front.next(ne) } else { pe };
                if let Some(k) = self.try_apex(e, v_out, acc)? {
                    return Ok(Some(k));
                }
            }
        }
        if !self.uniform {
            if let Some(k) = self.try_coarsen(e, ends, acc)? {
                return Ok(Some(k));
            }
        }
        let (at_b, ang) = ends[0];
        if ang > close_max && ang <= two_max {
            if let Some(k) = self.try_advance_two(e, at_b, acc)? {
                return Ok(Some(k));
            }
        }
        let l = pa.distance(pb);
        let mid = 0.5 * (pa + pb);
        let normal = (pb - pa).perp() / l;
        let s = self.size_for(l, mid, self.front.e(e).lp);
        let ideal = mid + normal * (0.75f64.sqrt() * s);
        let clean = self.is_clean(ideal, s, [a, b]);
        if clean {
            if let Some(k) = self.try_point(e, ideal, acc)? {
                return Ok(Some(k));
            }
        }
        let radius = s * (1.0 + 0.5 * fails as f64);
        if let Some(k) = self.try_candidates(e, ideal, radius, acc)? {
            return Ok(Some(k));
        }
        // The last resort: a point too near the front, unless it would
        // leave some front edge only thin triangles (see `encroaches`).
        if !clean && !self.encroaches(ideal, e, acc) {
            return self.try_point(e, ideal, acc);
        }
        Ok(None)
    }

    /// Whether `p` lies on the left of a front edge x→y other than `e`
    /// where both base angles (at x and at y) are below `acc`'s leftover
    /// angle. A triangle on x→y that does not contain `p` then has an angle
    /// at x or at y no larger than p's there, so x→y could only ever get a
    /// triangle thinner than the level allows; on a boundary or constraint
    /// edge no flip of the cleanup can repair it (a point 0.002 off a shore
    /// edge of 0.03 gave the archipelago a 7.8° triangle). Only the last
    /// resort of [`Mesher::general_step`] asks: clean points are farther
    /// from every front edge than such a lens reaches.
    #[cold]
    fn encroaches(&self, p: DVec2, e: u32, acc: Accept) -> bool {
        if acc.min_front <= 0.0 {
            return false;
        }
        let f = &self.front;
        let tan = acc.min_front.tan();
        // A point in the lens is within half the edge of its midpoint.
        any_in_box!(f.grid, p, p, f.reach(), |g: u32| {
            let (x, y) = (f.pos(f.origin(g)), f.pos(f.dest(g)));
            let base = |from: DVec2, to: DVec2| {
                let (u, w) = (to - from, p - from);
                let (cross, dot) = (u.perp_dot(w).abs(), u.dot(w));
                dot > 0.0 && cross < tan * dot
            };
            g != e && geom::orient2d(x, y, p) > 0.0 && base(x, y) && base(y, x)
        })
    }

    /// Target size of a triangle built on an edge of length `l` at `p` of
    /// loop `lp`: the size field there (h when uniform), but grading
    /// smoothly (×1.5 per layer at most) away from edges of other lengths.
    /// (The field a layer further in, where the new sides' midpoints lie,
    /// saved 1% of the triangles on the airfoil and made a 6° triangle
    /// under a background field. The larger of the field here and at the
    /// equilateral apex: airfoil gap 4649 → 4459, the 10⁴-gon unchanged,
    /// but 9 of bg_cone.ply's 674 triangles over 1.5× the field, the worst
    /// 1.67×, and a 27.2° triangle on the archipelago variants.)
    fn size_for(&self, l: f64, p: DVec2, lp: u32) -> f64 {
        let target = if self.uniform {
            self.h
        } else {
            let region = self.loop_region.get(lp as usize).copied().unwrap_or(0);
            self.field.at(p, region)
        };
        target.min(1.5 * l).max(0.7 * l)
    }

    /// The paper's second case at `a` or `b`: a point on the bisector, one
    /// triangle on `e`, then one closing the corner left at that end.
    fn try_advance_two(
        &mut self,
        e: u32,
        at_b: bool,
        acc: Accept,
    ) -> Result<Option<StepKind>, MeshError> {
        let f = &self.front;
        let (pe, ne) = (f.prev(e), f.next(e));
        let (leaving, arriving) = if at_b { (ne, e) } else { (e, pe) };
        let (pv, dir) = self.corner_bisector(e, at_b);
        let s = self.size_for(0.5 * (f.len(leaving) + f.len(arriving)), pv, f.e(e).lp);
        self.advance_two_to(e, at_b, pv + dir * s, s, acc)
    }

    /// The front vertex at `b` (or `a`) of edge `e` and the unit bisector
    /// of its corner, or (straight: the paper's 180° threshold) the left
    /// normal of the edge leaving it.
    fn corner_bisector(&self, e: u32, at_b: bool) -> (DVec2, DVec2) {
        let f = &self.front;
        // The corner at v lies between the edges `leaving` and `arriving`.
        let (v, leaving, arriving) = if at_b {
            (f.dest(e), f.next(e), e)
        } else {
            (f.origin(e), e, f.prev(e))
        };
        let pv = f.pos(v);
        let out_dir = (f.pos(f.dest(leaving)) - pv).normalize();
        let in_dir = (f.pos(f.origin(arriving)) - pv).normalize();
        let sum = out_dir + in_dir;
        let dir = if sum.length_squared() > 1e-18 {
            sum.normalize()
        } else {
            out_dir.perp()
        };
        (pv, dir)
    }

    /// Coarsening where the front is much finer than the field: at a
    /// nearly straight corner between two short edges, one new point over
    /// the corner's vertex replaces both edges (advance-two's topology:
    /// two triangles, one vertex). A point per edge keeps a straight
    /// front's edge count from layer to layer whatever the point's height
    /// (the next layer's edges join neighbouring apexes), so the front can
    /// only coarsen by such shared points: done over every other vertex,
    /// the corners left between them (about 180° less twice the triangles'
    /// angle) close, and the next layer's edges are twice as long.
    fn try_coarsen(
        &mut self,
        e: u32,
        ends: [(bool, f64); 2],
        acc: Accept,
    ) -> Result<Option<StepKind>, MeshError> {
        let (lo, hi) = (
            geom::pseudo_angle(COARSEN_CORNER.0.to_radians()),
            geom::pseudo_angle(COARSEN_CORNER.1.to_radians()),
        );
        let mut order = ends;
        // The straightest corner first: its spike leaves the other end's
        // corner to close later.
        order.sort_by(|x, y| (x.1 - 2.0).abs().total_cmp(&(y.1 - 2.0).abs()));
        let region = self.loop_region_of(e);
        for (at_b, ang) in order {
            if ang < lo || ang > hi {
                continue;
            }
            let f = &self.front;
            let other = if at_b { f.next(e) } else { f.prev(e) };
            let (l, l2) = (f.len(e), f.len(other));
            let (pv, dir) = self.corner_bisector(e, at_b);
            let mean = 0.5 * (l + l2);
            // The field where the next layer's edges will lie, about one
            // edge in: the new front edge between two such points is l + l2.
            let target = self.field.at(pv + dir * mean, region);
            // Only where the field grows ahead: a front running into a
            // finer part (a background's fine tip from its coarse side)
            // must not carry a doubled edge there.
            if (l + l2) > COARSEN_BELOW * target || target < self.field.at(pv, region) {
                continue;
            }
            let height = (target * target - mean * mean)
                .max(0.0)
                .sqrt()
                .clamp(COARSEN_HEIGHT.0 * mean, COARSEN_HEIGHT.1 * mean);
            // The long edge's triangle (the close between two such points)
            // has its centroid about 2/3 of the height in: keep the edge
            // within COARSEN_LONGEST of the field there.
            if (l + l2) > COARSEN_LONGEST * self.field.at(pv + dir * (2.0 / 3.0 * height), region) {
                continue;
            }
            if let Some(k) = self.advance_two_to(e, at_b, pv + dir * height, height, acc)? {
                return Ok(Some(k));
            }
        }
        Ok(None)
    }

    /// The region of the loop of front edge `e` (0: none).
    fn loop_region_of(&self, e: u32) -> u32 {
        let lp = self.front.e(e).lp;
        self.loop_region.get(lp as usize).copied().unwrap_or(0)
    }

    /// Advance-two at `b` (or `a`) of edge `e` to the new point `p`, kept
    /// 0.6·s clear of the front: the triangle on the edge whose far end is
    /// not the corner's vertex, then the one closing that corner.
    fn advance_two_to(
        &mut self,
        e: u32,
        at_b: bool,
        p: DVec2,
        s: f64,
        acc: Accept,
    ) -> Result<Option<StepKind>, MeshError> {
        let f = &self.front;
        let (pe, ne) = (f.prev(e), f.next(e));
        if !self.is_clean(p, s, [f.origin(e), f.dest(e)]) {
            return Ok(None);
        }
        // Build on the edge whose far end is not `v`, then close at `v`.
        let base = if at_b { e } else { pe };
        if self.try_point(base, p, acc)?.is_none() {
            return Ok(None);
        }
        // The new point's corner: its two front edges; close the corner at `v`.
        let closed = if at_b {
            // Front: … aP → Pb → ne …; triangle (P, b, c) is the apex step on ne with apex P.
            let pb_edge = self.front.prev(ne);
            self.try_apex(ne, pb_edge, acc)?
        } else {
            // Front: … zP → Pa → e …; triangle (P, a, b) is the apex step on e with apex P.
            let pa_edge = self.front.prev(e);
            self.try_apex(e, pa_edge, acc)?
        };
        match closed {
            Some(_) => {
                // Two triangles and one vertex in all.
                Ok(Some(StepKind::AdvanceTwo))
            }
            None => Ok(Some(StepKind::AdvanceOne)),
        }
    }

    /// No front vertex within 0.6·s of `p` and no front edge within 0.35·s
    /// (the ends of the current edge excepted): `p` would make no short edge.
    fn is_clean(&self, p: DVec2, s: f64, skip: [u32; 2]) -> bool {
        let (rv, re) = (0.6 * s, 0.35 * s);
        let f = &self.front;
        let (r0, reach) = (DVec2::splat(rv.max(re)), f.reach());
        let near_free = f.n_free > 0
            && f.free.any_in_box(p - r0, p + r0, reach, |v| {
                f.pos(v).distance_squared(p) < rv * rv
            });
        !near_free
            && !any_in_box!(f.grid, p - r0, p + r0, reach, |i: u32| {
                let o = f.origin(i);
                let q = f.pos(o);
                (!skip.contains(&o) && q.distance_squared(p) < rv * rv)
                    || segment_distance_sq(p, q, f.pos(f.dest(i))) < re * re
            })
    }

    /// Existing front vertices near `ideal`, best triangle quality first.
    fn try_candidates(
        &mut self,
        e: u32,
        ideal: DVec2,
        radius: f64,
        acc: Accept,
    ) -> Result<Option<StepKind>, MeshError> {
        let f = &self.front;
        let (a, b) = (f.origin(e), f.dest(e));
        let (pa, pb) = (f.pos(a), f.pos(b));
        let (r0, reach) = (DVec2::splat(radius), f.reach());
        self.cands.clear();
        let cands = &mut self.cands;
        f.grid.for_each_in_box(ideal - r0, ideal + r0, reach, |i| {
            let v = f.origin(i);
            let q = f.pos(v);
            if v != a && v != b && q.distance_squared(ideal) <= radius * radius {
                let quality = geom::triangle_quality(pa, pb, q);
                if quality > 0.0 && geom::orient2d(pa, pb, q) > 0.0 {
                    cands.push((quality, v, i));
                }
            }
        });
        // Interior points in reach, marked by an `out` of NONE.
        if f.n_free > 0 {
            f.free.for_each_in_box(ideal - r0, ideal + r0, reach, |v| {
                let q = f.pos(v);
                if q.distance_squared(ideal) <= radius * radius && geom::orient2d(pa, pb, q) > 0.0 {
                    cands.push((geom::triangle_quality(pa, pb, q), v, NONE));
                }
            });
        }
        self.cands
            .sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let cands = std::mem::take(&mut self.cands);
        let mut found = None;
        for &(_, v, out) in &cands {
            let step = if out == NONE {
                self.try_free(e, v, acc)?
            } else {
                self.try_apex(e, out, acc)?
            };
            if let Some(k) = step {
                found = Some(k);
                break;
            }
        }
        self.cands = cands;
        Ok(found)
    }

    /// Four- and five-edge loops: the triangulation (a fan) with the best
    /// worst triangle, taken one ear at a time.
    fn try_small_loop(&mut self, e: u32, acc: Accept) -> Result<Option<StepKind>, MeshError> {
        let f = &self.front;
        let mut ring = vec![e];
        let mut x = f.next(e);
        while x != e {
            ring.push(x);
            x = f.next(x);
        }
        let m = ring.len();
        let pts: Vec<DVec2> = ring.iter().map(|&r| f.pos(f.origin(r))).collect();
        let mut fans: Vec<(f64, usize)> = (0..m)
            .filter_map(|k| {
                let mut worst = f64::INFINITY;
                for i in 1..m - 1 {
                    let (p, q, r) = (pts[k], pts[(k + i) % m], pts[(k + i + 1) % m]);
                    if geom::orient2d(p, q, r) <= 0.0 {
                        return None;
                    }
                    worst = worst.min(geom::triangle_quality(p, q, r));
                }
                Some((worst, k))
            })
            .collect();
        fans.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)));
        for (_, k) in fans {
            // The ear (k, k+1, k+2): apex step on ring[k+1] with apex at vertex k, leaving by ring[k].
            if let Some(kind) = self.try_apex(ring[(k + 1) % m], ring[k], acc)? {
                return Ok(Some(kind));
            }
        }
        Ok(None)
    }

    fn corner_of(&self, out: u32) -> Corner {
        Corner {
            inc: self.front.prev(out),
            out,
        }
    }

    /// Triangle (a, b, v) on edge `e` = a→b, where v is the origin of front
    /// edge `v_out` (so the triangle must fit v's corner before `v_out`).
    fn try_apex(&mut self, e: u32, v_out: u32, acc: Accept) -> Result<Option<StepKind>, MeshError> {
        let f = &self.front;
        let (a, b, v) = (f.origin(e), f.dest(e), f.origin(v_out));
        if v == a || v == b {
            return Ok(None);
        }
        let tri = Tri {
            v: [a, b, v],
            p: [f.pos(a), f.pos(b), f.pos(v)],
            corner: [
                Some(self.corner_of(e)),
                Some(Corner {
                    inc: e,
                    out: f.next(e),
                }),
                Some(self.corner_of(v_out)),
            ],
        };
        if !self.valid(&tri, acc) {
            return Ok(None);
        }
        self.apply_apex(e, v_out).map(Some)
    }

    /// Triangle (a, b, P) on edge `e` with a new vertex at `p`.
    fn try_point(&mut self, e: u32, p: DVec2, acc: Accept) -> Result<Option<StepKind>, MeshError> {
        if !self.valid(&self.cornerless(e, NONE, p), acc) {
            return Ok(None);
        }
        self.apply_point(e, p).map(Some)
    }

    /// The triangle on front edge `e` = a→b whose apex `v` at `p` has no
    /// front corner (a new point, v = NONE, or an interior point).
    fn cornerless(&self, e: u32, v: u32, p: DVec2) -> Tri {
        let f = &self.front;
        let (a, b) = (f.origin(e), f.dest(e));
        Tri {
            v: [a, b, v],
            p: [f.pos(a), f.pos(b), p],
            corner: [
                Some(self.corner_of(e)),
                Some(Corner {
                    inc: e,
                    out: f.next(e),
                }),
                None,
            ],
        }
    }

    /// Triangle (a, b, v) on edge `e` to the interior point `v`, which then
    /// joins the front: a merge of the loop with the point's own boundary.
    fn try_free(&mut self, e: u32, v: u32, acc: Accept) -> Result<Option<StepKind>, MeshError> {
        if !self.valid(&self.cornerless(e, v, self.front.pos(v)), acc) {
            return Ok(None);
        }
        self.front.free.remove(v);
        self.front.n_free -= 1;
        self.attach(e, v)?;
        Ok(Some(StepKind::Merge))
    }

    /// The exact admissibility test: anticlockwise with positive area, each
    /// existing corner inside its front corner, no new side meeting a front
    /// edge other than at a shared vertex, no front vertex inside.
    fn valid(&self, t: &Tri, acc: Accept) -> bool {
        let [p0, p1, p2] = t.p;
        let refused = |c: &Cell<u32>| {
            Refusals::count(c);
            false
        };
        let r = &self.refusals;
        if geom::orient2d(p0, p1, p2) <= 0.0 {
            return refused(&r.inverted);
        }
        let f = &self.front;
        for i in 0..3 {
            let Some(c) = t.corner[i] else { continue };
            let (from_v, to_v) = (f.dest(c.out), f.origin(c.inc));
            let sector = geom::Sector::new(t.p[i], f.pos(from_v), f.pos(to_v));
            if sector.is_empty() {
                // Both front edges the same way: a slit's tip (rare; kept
                // out of the common path, which stays as it was).
                if !fits_full_turn(t, i, f.pos(from_v), [from_v, to_v]) {
                    return refused(&r.outside_corner);
                }
                continue;
            }
            for j in [(i + 1) % 3, (i + 2) % 3] {
                // A side along the corner's own front edge is on its boundary ray.
                let on_ray = t.v[j] == from_v || t.v[j] == to_v;
                if !on_ray && !sector.contains(t.p[j]) {
                    return refused(&r.outside_corner);
                }
            }
        }
        if !self.admits(t, acc) {
            return refused(&r.shape);
        }
        // Side i runs v[i]→v[i+1]; it already is a front edge when the corner
        // at v[i] leaves along it.
        let existing = |i: usize| t.corner[i].is_some_and(|c| f.dest(c.out) == t.v[(i + 1) % 3]);
        let new_sides: [bool; 3] = [!existing(0), !existing(1), !existing(2)];
        let (tlo, thi) = (p0.min(p1).min(p2), p0.max(p1).max(p2));
        let blocked = any_in_box!(f.grid, tlo, thi, f.reach(), |g: u32| {
            let (x, y) = (f.origin(g), f.dest(g));
            let (px, py) = (f.pos(x), f.pos(y));
            // Neither a crossing nor a vertex inside is possible off the triangle's box.
            let (elo, ehi) = (px.min(py), px.max(py));
            if ehi.x < tlo.x || ehi.y < tlo.y || elo.x > thi.x || elo.y > thi.y {
                return false;
            }
            let crosses = (0..3).any(|i| {
                new_sides[i]
                    && conflicts(
                        (t.v[i], t.p[i]),
                        (t.v[(i + 1) % 3], t.p[(i + 1) % 3]),
                        (x, px),
                        (y, py),
                    )
            });
            let in_box = px.cmpge(tlo).all() && px.cmple(thi).all();
            crosses
                || (in_box
                    && !t.v.contains(&x)
                    && geom::orient2d(p0, p1, px) > 0.0
                    && geom::orient2d(p1, p2, px) > 0.0
                    && geom::orient2d(p2, p0, px) > 0.0)
        });
        if blocked || (f.n_free > 0 && self.covers_free_point(t, tlo, thi)) {
            return refused(&r.blocked);
        }
        true
    }

    /// Whether an interior point not yet reached (other than the
    /// triangle's own corners) lies in the closed triangle: the front would
    /// pass over it.
    fn covers_free_point(&self, t: &Tri, lo: DVec2, hi: DVec2) -> bool {
        let f = &self.front;
        if f.n_free == 0 {
            return false;
        }
        let [p0, p1, p2] = t.p;
        f.free.any_in_box(lo, hi, 0.0, |v| {
            let q = f.pos(v);
            !t.v.contains(&v)
                && geom::orient2d(p0, p1, q) >= 0.0
                && geom::orient2d(p1, p2, q) >= 0.0
                && geom::orient2d(p2, p0, q) >= 0.0
        })
    }

    /// Shape and leftover-front-angle criteria (see [`Accept`]).
    fn admits(&self, t: &Tri, acc: Accept) -> bool {
        let [p0, p1, p2] = t.p;
        if acc.min_q > 0.0 && geom::triangle_quality(p0, p1, p2) < acc.min_q {
            return false;
        }
        if acc.shape_cos < 1.0 && !geom::min_angle_at_least(p0, p1, p2, acc.shape_cos) {
            return false;
        }
        if acc.min_front <= 0.0 {
            return true;
        }
        let f = &self.front;
        (0..3).all(|i| {
            let Some(c) = t.corner[i] else { return true };
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let x = t.p[i];
            let (out_end, in_end) = (f.dest(c.out), f.origin(c.inc));
            let before = out_end == t.v[j] || leftover_closes(x, f.pos(out_end), t.p[j], acc);
            let after = in_end == t.v[k] || leftover_closes(x, t.p[k], f.pos(in_end), acc);
            before && after
        })
    }

    /// The mesh's gap hint for a new corner at the vertex of corner `c`: the
    /// free half-edge that ends the gap this corner of the front lies in.
    fn gap_hint(&self, c: Corner) -> Option<HalfEdgeId> {
        let out_he = self.front.e(c.out).he;
        if out_he != NONE {
            return Some(HalfEdgeId::new(out_he as usize));
        }
        let in_he = self.front.e(c.inc).he;
        (in_he != NONE).then(|| self.mesh.next(HalfEdgeId::new(in_he as usize)))
    }

    /// The mesh's free half-edge along front edge `e`, if `e` has one yet.
    fn side_of(&self, e: u32) -> Option<HalfEdgeId> {
        let he = self.front.e(e).he;
        (he != NONE).then(|| HalfEdgeId::new(he as usize))
    }

    /// Adds triangle [a, b, c] to the mesh, given the front edge along each
    /// side that is one (`None`: a new edge); returns the free half-edges
    /// now along sides 1 and 2 (c→b, a→c). A front edge the mesh had no
    /// half-edge for gets one now, and so does its twin across a segment.
    fn add_triangle(
        &mut self,
        v: [u32; 3],
        hints: [Option<HalfEdgeId>; 3],
        fronts: [Option<u32>; 3],
    ) -> Result<(u32, u32), MeshError> {
        let ids = v.map(|x| VertexId::new(x as usize));
        let sides = fronts.map(|e| e.and_then(|e| self.side_of(e)));
        let face = self
            .mesh
            .add_face_with_sides(&ids, &hints, &sides)
            .map_err(|err| MeshError::Internal(format!("add_face {v:?} refused: {err}")))?;
        let s0 = self.mesh.face_halfedge(face);
        let s1 = self.mesh.next(s0);
        let s2 = self.mesh.next(s1);
        for (i, s) in [s0, s1, s2].into_iter().enumerate() {
            if let (Some(e), None) = (fronts[i], sides[i]) {
                self.front.touched(e, self.mesh.twin(s).index() as u32);
            }
        }
        Ok((
            self.mesh.twin(s1).index() as u32,
            self.mesh.twin(s2).index() as u32,
        ))
    }

    /// The close case on either side: two consecutive front edges of loop
    /// `lp` give way to one new edge `from → to` (free half-edge `he`)
    /// between `before` and `after`.
    fn close_two(
        &mut self,
        gone: [u32; 2],
        (from, to): (u32, u32),
        lp: u32,
        he: u32,
        (before, after): (u32, u32),
    ) -> StepKind {
        let fr = &mut self.front;
        for g in gone {
            fr.kill(g);
        }
        let new = fr.add_edge(from, to, lp, he);
        fr.link(before, new);
        fr.link(new, after);
        fr.loop_len[lp as usize] -= 1;
        self.pending.push(new);
        StepKind::Close
    }

    fn apply_apex(&mut self, e: u32, v_out: u32) -> Result<StepKind, MeshError> {
        let f = &self.front;
        let (pe, ne) = (f.prev(e), f.next(e));
        let (a, b, v) = (f.origin(e), f.dest(e), f.origin(v_out));
        let v_in = f.prev(v_out);
        let hints = [
            self.gap_hint(self.corner_of(e)),
            self.gap_hint(Corner { inc: e, out: ne }),
            self.gap_hint(Corner {
                inc: v_in,
                out: v_out,
            }),
        ];
        // Sides b→v and v→a exist exactly when they are the front edges ne and pe.
        let fronts = [
            Some(e),
            (v_in == ne).then_some(ne),
            (v_out == pe).then_some(pe),
        ];
        let (he_vb, he_av) = self.add_triangle([a, b, v], hints, fronts)?;
        let lp = self.front.e(e).lp;
        let fr = &mut self.front;
        let kind = if v_in == ne && v_out == pe {
            fr.kill(e);
            fr.kill(ne);
            fr.kill(pe);
            fr.loop_len[lp as usize] = 0;
            StepKind::Finish
        } else if v_in == ne {
            self.close_two([e, ne], (a, v), lp, he_av, (pe, v_out))
        } else if v_out == pe {
            self.close_two([e, pe], (v, b), lp, he_vb, (v_in, ne))
        } else {
            let lv = fr.e(v_out).lp;
            fr.kill(e);
            let av = fr.add_edge(a, v, lp, he_av);
            let vb = fr.add_edge(v, b, lp, he_vb);
            fr.link(pe, av);
            fr.link(av, v_out);
            fr.link(v_in, vb);
            fr.link(vb, ne);
            let kind = if lv == lp {
                let total = fr.loop_len[lp as usize] + 1;
                fr.split_loops(av, vb, lp, total);
                // The new loop is the last; it lies in its parent's face.
                let region = self.loop_region.get(lp as usize).copied().unwrap_or(0);
                self.loop_region.resize(fr.loop_len.len(), region);
                StepKind::Split
            } else {
                let (le, llv) = (fr.loop_len[lp as usize], fr.loop_len[lv as usize]);
                let (keep, gone) = if le >= llv { (lp, lv) } else { (lv, lp) };
                fr.relabel(av, keep);
                fr.loop_len[keep as usize] = le + llv + 1;
                fr.loop_len[gone as usize] = 0;
                StepKind::Merge
            };
            self.pending.push(av);
            self.pending.push(vb);
            kind
        };
        Ok(kind)
    }

    fn apply_point(&mut self, e: u32, p: DVec2) -> Result<StepKind, MeshError> {
        let v = self.mesh.add_vertex(DVec3::new(p.x, p.y, 0.0)).index() as u32;
        self.front.pts.push(p);
        self.attach(e, v)?;
        Ok(StepKind::AdvanceOne)
    }

    /// Triangle (a, b, v) on front edge `e` = a→b, `v` a vertex on no front
    /// edge (new, or an interior point): the front goes a→v→b instead.
    fn attach(&mut self, e: u32, v: u32) -> Result<(), MeshError> {
        let f = &self.front;
        let (pe, ne) = (f.prev(e), f.next(e));
        let (a, b) = (f.origin(e), f.dest(e));
        let hints = [
            self.gap_hint(self.corner_of(e)),
            self.gap_hint(Corner { inc: e, out: ne }),
            None,
        ];
        let (he_vb, he_av) = self.add_triangle([a, b, v], hints, [Some(e), None, None])?;
        let lp = self.front.e(e).lp;
        let fr = &mut self.front;
        fr.kill(e);
        let av = fr.add_edge(a, v, lp, he_av);
        let vb = fr.add_edge(v, b, lp, he_vb);
        fr.link(pe, av);
        fr.link(av, vb);
        fr.link(vb, ne);
        fr.loop_len[lp as usize] += 1;
        self.pending.push(av);
        self.pending.push(vb);
        Ok(())
    }

    pub(crate) fn finish_audit(&self) -> Result<(), MeshError> {
        if let Some(aud) = &self.auditor {
            aud.final_check(&self.mesh)?;
        }
        Ok(())
    }
}

/// The front grid's cell size at target size `h`. Cells of 2h: a step's
/// queries (reach about 1.1h round a point) then touch about four cells;
/// smaller cells cost more cell visits than they save in edges looked at
/// (measured at 0.7h–4h).
pub(crate) fn grid_cell(h: f64) -> f64 {
    2.0 * h
}

/// Whether the other corners of `t` fit the full-turn corner at corner `i`
/// (a slit's tip, both front edges towards `ray`): anywhere but on the
/// slit's own ray, the slit's vertices `ends` excepted.
#[cold]
fn fits_full_turn(t: &Tri, i: usize, ray: DVec2, ends: [u32; 2]) -> bool {
    [(i + 1) % 3, (i + 2) % 3]
        .into_iter()
        .all(|j| ends.contains(&t.v[j]) || !geom::same_direction(t.p[i], ray, t.p[j]))
}

/// The front angle at `v` from `from` to `to` as [`geom::sweep_pseudo`],
/// except that two front edges leaving the same way make a full turn (4):
/// a front never folds onto itself, so that corner is a slit's tip.
fn corner_pseudo(v: DVec2, from: DVec2, to: DVec2) -> f64 {
    let a = geom::sweep_pseudo(v, from, to);
    if a == 0.0 && geom::same_direction(v, from, to) {
        4.0
    } else {
        a
    }
}

/// The largest q = 4√3·area/Σℓ² of a triangle whose smallest angle is
/// `deg`: the isosceles one with that apex, √3 sin θ / (1 + 2 sin²(θ/2)).
/// A triangle of q at least this has no angle below `deg`.
fn q_of_fattest(deg: f64) -> f64 {
    let t = deg.to_radians();
    3f64.sqrt() * t.sin() / (1.0 + 2.0 * (t / 2.0).sin().powi(2))
}

/// Whether the front corner a triangle leaves at `x`, swept from `x→from`
/// to `x→to`, is at least `acc`'s leftover angle and, when it is below
/// 90° (the close case will fill it with the triangle x, from, to),
/// whether that triangle's angles are all at least the floor. A corner of
/// 26° whose sides are h and h/4 long passes the plain angle test, and its
/// close then makes a 7.8° angle at the far end: in a thin wedge, where
/// the shortest edge is the one across it, that is how angles below the
/// wedge's own were made. Holding the close to the floor rather than to
/// the level's angle leaves ordinary fronts as they were (at the level's
/// angle, collisions ran out of choices and took far worse ones).
#[inline]
fn leftover_closes(x: DVec2, from: DVec2, to: DVec2, acc: Accept) -> bool {
    let (a, b) = (from - x, to - x);
    let (cross, dot) = (a.perp_dot(b), a.dot(b));
    if cross < 0.0 || dot <= 0.0 {
        // 90° or more: at least θ, and not closed as it is.
        return true;
    }
    let (la, lb) = (a.length_squared(), b.length_squared());
    // The close's sides are from–to, to–x (b) and x–from (a): two known.
    dot <= acc.min_front_cos * (la * lb).sqrt()
        && (acc.floor_cos >= 1.0
            || geom::min_angle_at_least_sq(from.distance_squared(to), lb, la, acc.floor_cos))
}

/// Squared distance from `p` to the segment `ab`.
fn segment_distance_sq(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    (a + ab * t).distance_squared(p)
}

/// Whether a new side s0–s1 may not coexist with front edge x→y: they meet
/// anywhere but at one shared vertex (exact). Always inlined: it runs per
/// side per front edge near a proposal, and the two copies of the caller's
/// closure (see [`any_in_box!`]) would otherwise call it (+3.6%
/// instructions on the uniform square).
#[inline(always)]
fn conflicts(s0: (u32, DVec2), s1: (u32, DVec2), x: (u32, DVec2), y: (u32, DVec2)) -> bool {
    let shared_x = x.0 == s0.0 || x.0 == s1.0;
    let shared_y = y.0 == s0.0 || y.0 == s1.0;
    match (shared_x, shared_y) {
        (true, true) => true,
        (true, false) => {
            let other = if x.0 == s0.0 { s1.1 } else { s0.1 };
            geom::same_direction(x.1, other, y.1)
        }
        (false, true) => {
            let other = if y.0 == s0.0 { s1.1 } else { s0.1 };
            geom::same_direction(y.1, other, x.1)
        }
        (false, false) => geom::segments_intersect(s0.1, s1.1, x.1, y.1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::front::{discretize, Domain};

    /// q_of_fattest is the q of the isosceles triangle with that apex, and
    /// every other triangle with that smallest angle has a lower q.
    #[test]
    fn the_fattest_triangle_with_a_smallest_angle_bounds_q() {
        for deg in [4.0f64, 10.0, 20.0, 33.0] {
            let t = deg.to_radians();
            let apex = |t: f64| DVec2::new((t / 2.0).cos(), (t / 2.0).sin());
            let (o, a, b) = (DVec2::ZERO, apex(-t), apex(t));
            let q = geom::triangle_quality(o, a, b);
            assert!((q - q_of_fattest(deg)).abs() < 1e-12, "{deg}: {q}");
            // The same angle at o with the far side tilted: q only falls.
            for k in [1.1, 1.5, 3.0] {
                let q2 = geom::triangle_quality(o, a, b * k);
                assert!(q2 < q, "{deg}, ×{k}: {q2} ≥ {q}");
            }
        }
    }

    /// A stuck edge's message says how its candidates were refused.
    #[test]
    fn refusals_read_as_a_reason() {
        let r = Refusals::default();
        assert!(r
            .reason()
            .starts_with("no candidate triangle could be formed"));
        Refusals::count(&r.blocked);
        Refusals::count(&r.blocked);
        Refusals::count(&r.inverted);
        let text = r.reason();
        assert!(
            text.contains("every one of its 3 candidate triangles was refused"),
            "{text}"
        );
        assert!(
            text.contains("2 crossed the front or enclosed a front vertex"),
            "{text}"
        );
        assert!(text.contains("1 were inverted or flat"), "{text}");
        r.reset();
        assert!(r.reason().starts_with("no candidate"));
    }

    /// With a budget far too small for the job, the error names the budget,
    /// the front left and an edge by its coordinates.
    #[test]
    fn an_exhausted_step_budget_names_an_edge() {
        let (d, opts) = (Domain::square(1.0), MeshOptions::new(0.005));
        let boundary = discretize(&d, opts.h);
        // Estimate 0: a budget of 10 000 steps for a job of ~46 000 triangles.
        let field = SizeField::uniform(opts.h);
        let mut m = Mesher::new(&boundary, &opts, &field, 1, 0);
        let err = m.run(&mut |_| {}).unwrap_err();
        let MeshError::StepLimit {
            steps,
            front_edges,
            x0,
            y0,
            x1,
            y1,
            ..
        } = err
        else {
            panic!("{err}");
        };
        assert_eq!(steps, 10_000);
        assert!(front_edges > 0);
        let inside = |x: f64| (0.0..=1.0).contains(&x);
        assert!([x0, y0, x1, y1].into_iter().all(inside), "{err}");
        let text = err.to_string();
        assert!(
            text.contains("step budget of 10000") && text.contains(&format!("({x0}, {y0})")),
            "{text}"
        );
    }
}
