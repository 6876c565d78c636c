//! The advancing-front mesher of the paper (`advancing-front-euler`), made
//! robust: the front is the boundary of the partial half-edge mesh, the
//! shortest front edge goes first, the front angle picks the paper's case,
//! and every candidate triangle is checked with exact predicates against
//! the nearby front (found through a uniform grid).
//!
//! ```
//! use chimesh::front::{mesh_polygon, Domain, MeshOptions};
//! let out = mesh_polygon(&Domain::square(1.0), &MeshOptions::new(0.25)).unwrap();
//! assert_eq!(out.mesh.euler_characteristic(), 1);
//! ```

mod arrange;
mod audit;
mod boxes;
mod cleanup;
mod discretize;
mod domain;
mod frame;
mod grid;
mod input;
mod loops;
mod mesher;
mod parallel;
mod poly;
mod pslg;
mod pslg_mesh;
mod pslg_read;
mod quality;
mod queue;
pub mod sizing;
mod sizing_read;
mod smooth;
mod step;
mod triangle_out;

pub use cleanup::{clean_below, clean_thin_triangles, CleanupCounts, THIN_DEGREES};
pub use discretize::{discretize, parts};
pub use domain::{Domain, DomainError, SegmentRef};
pub use pslg::{Pslg, PslgSegment, PslgSource, PslgVertex, PslgWarning, Region};
pub use pslg_mesh::{mesh_pslg, PslgError, PslgOptions, PslgOutput};
pub use pslg_read::PslgKind;
pub use quality::QualityReport;
pub use sizing::{Background, BackgroundError, SizeReport, Sizing};
pub use sizing_read::{read_background, BackgroundReadError};
pub use smooth::smooth;
pub use step::{StepCounts, StepKind, StepRecord};
pub use triangle_out::TriangleFiles;

use crate::geom;
use crate::mesh::{FaceId, Mesh, VertexId};

/// Front angles (degrees) that pick the paper's three cases. The paper
/// uses 90° and 180°; on a straight front its second case makes two right
/// triangles, so the default moves the second threshold to 150°, where a
/// new point on the bisector gives near-equilateral pairs.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CaseThresholds {
    /// At or below: close one triangle from the two adjacent front edges.
    pub close_max: f64,
    /// Above `close_max` and at or below this: two triangles, one new vertex.
    /// Above: one triangle, one new vertex.
    pub two_max: f64,
}

impl CaseThresholds {
    /// The paper's thresholds, 90° and 180°.
    pub const PAPER: CaseThresholds = CaseThresholds {
        close_max: 90.0,
        two_max: 180.0,
    };
    /// The default: 90° and 150°.
    pub const QUALITY: CaseThresholds = CaseThresholds {
        close_max: 90.0,
        two_max: 150.0,
    };
}

/// How to mesh: [`MeshOptions::new`] at a target edge length, then
/// builder-style setters for what differs from the defaults.
///
/// ```
/// use chimesh::front::{mesh_polygon, Domain, MeshOptions};
///
/// let options = MeshOptions::new(0.1).smooth(2).min_angle(25.0);
/// let out = mesh_polygon(&Domain::square(1.0), &options)?;
/// assert!(out.mesh.n_faces() > 0 && out.quality.min_angle >= 25.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct MeshOptions {
    /// Target edge length.
    pub(crate) h: f64,
    /// Laplacian smoothing passes after meshing.
    pub(crate) smooth: u32,
    /// Run the Euler audit after every step (O(front) each; for tests).
    pub(crate) audit: bool,
    /// Keep the step log in the output. It describes the front's own
    /// triangles: replay it with `cleanup` off (as `--frames` does).
    pub(crate) record_steps: bool,
    /// When each of the paper's three cases applies (angle thresholds at a front vertex).
    pub(crate) thresholds: CaseThresholds,
    /// After the front closes, repair triangles thinner than
    /// [`THIN_DEGREES`] by flips and point insertions (see
    /// [`clean_thin_triangles`]). On by default;
    /// off gives the front's own triangles.
    pub(crate) cleanup: bool,
    /// Refuse ([`MeshError::OverMemory`]) a job whose [`estimate_job`]
    /// bytes exceed this, before anything is allocated; `None`: no check
    /// (the binary passes [`crate::memory::available`] unless told otherwise).
    pub(crate) memory_budget: Option<u64>,
    /// The size field beyond h: gradation by local feature size and a
    /// background field ([`Sizing::default`]: graded by 1.3, no background).
    pub(crate) sizing: Sizing,
    /// The smallest angle (degrees) the mesher aims for, as Triangle's `-q`:
    /// the front's acceptance starts from it and the cleanup repairs
    /// triangles below it. In (0, [`MAX_MIN_ANGLE`]]; default 30.
    pub(crate) min_angle: f64,
    /// Parts meshed in parallel on the PSLG route (see the `parallel`
    /// module); 1 (the default) meshes the domain whole.
    pub(crate) threads: usize,
}

/// The largest `min_angle` accepted. Above about 34° refinement by
/// insertion no longer terminates in theory (Triangle's practical limit,
/// Shewchuk), and here the cleanup's repairs stop clearing the target.
pub const MAX_MIN_ANGLE: f64 = 34.0;

impl MeshOptions {
    /// The defaults at target edge length `h`: no smoothing, no audit, no step log, cleanup on, no memory budget, the default [`Sizing`], a 30° target angle.
    pub fn new(h: f64) -> MeshOptions {
        MeshOptions {
            h,
            smooth: 0,
            audit: false,
            record_steps: false,
            thresholds: CaseThresholds::QUALITY,
            cleanup: true,
            memory_budget: None,
            sizing: Sizing::default(),
            min_angle: THIN_DEGREES,
            threads: 1,
        }
    }

    /// Laplacian smoothing passes after meshing (default 0).
    pub fn smooth(mut self, passes: u32) -> Self {
        self.smooth = passes;
        self
    }
    /// Run the Euler audit after every step (default off; O(front) each).
    pub fn audit(mut self, on: bool) -> Self {
        self.audit = on;
        self
    }
    /// Keep the step log in the output (default off).
    pub fn record_steps(mut self, on: bool) -> Self {
        self.record_steps = on;
        self
    }
    /// The angle thresholds of the three cases (default
    /// [`CaseThresholds::QUALITY`]).
    pub fn thresholds(mut self, thresholds: CaseThresholds) -> Self {
        self.thresholds = thresholds;
        self
    }
    /// Repair thin triangles after the front closes (default on).
    pub fn cleanup(mut self, on: bool) -> Self {
        self.cleanup = on;
        self
    }
    /// Refuse a job whose estimated bytes exceed `bytes` (default `None`: no
    /// check).
    pub fn memory_budget(mut self, bytes: Option<u64>) -> Self {
        self.memory_budget = bytes;
        self
    }
    /// The size field beyond h (default [`Sizing::default`]).
    pub fn sizing(mut self, sizing: Sizing) -> Self {
        self.sizing = sizing;
        self
    }
    /// The smallest angle aimed for, in degrees (default 30; in (0,
    /// [`MAX_MIN_ANGLE`]]).
    pub fn min_angle(mut self, degrees: f64) -> Self {
        self.min_angle = degrees;
        self
    }
    /// Mesh a PSLG ([`mesh_pslg`]) in `n` parts on `n` threads (default
    /// 1: whole). The domain is cut by straight lines balanced by area, the
    /// cuts discretized once and shared, the parts meshed in parallel and
    /// merged, the cuts then unconstrained; the output is the same for a
    /// given `n` on every run. A domain too small or without room for a cut
    /// is meshed whole ([`PslgOutput::parts`] says which). 0 counts as 1.
    pub fn threads(mut self, n: usize) -> Self {
        self.threads = n.max(1);
        self
    }
    /// The target edge length.
    pub fn edge_length(&self) -> f64 {
        self.h
    }
}

/// What a run produced.
#[derive(Clone, Debug)]
pub struct MeshOutput {
    /// The triangulation, positions in the z = 0 plane. Vertex ids start with
    /// the discretized boundary, loop by loop (outer first), in loop order.
    pub mesh: Mesh,
    /// The step log (empty unless `record_steps`).
    pub steps: Vec<StepRecord>,
    /// How many steps of each kind the run took.
    pub counts: StepCounts,
    /// Quality before smoothing.
    pub quality_raw: QualityReport,
    /// Quality of the returned mesh (after smoothing, if any).
    pub quality: QualityReport,
    /// The discretized boundary loops (as given to the front).
    pub boundary: Vec<Vec<glam::DVec2>>,
    /// Smoothing moves accepted.
    pub smoothing_moves: usize,
    /// Cleanup flips made (see [`MeshOptions::cleanup`]).
    pub cleanup_flips: usize,
    /// Cleanup point insertions made (see [`MeshOptions::cleanup`]).
    pub cleanup_insertions: usize,
    /// The mesh's vertex ids of each loop of [`MeshOutput::boundary`]
    /// (a point shared by several loops, as at a junction, has one id).
    pub boundary_ids: Vec<Vec<crate::mesh::VertexId>>,
    /// The size field over the returned mesh's edges.
    pub sizes: sizing::SizeReport,
}

impl MeshOutput {
    /// The vertex ids of each boundary loop: the mesher numbers the
    /// discretized boundary first, loop by loop, in [`MeshOutput::boundary`] order.
    pub fn boundary_vertex_ids(&self) -> Vec<Vec<crate::mesh::VertexId>> {
        self.boundary_ids.clone()
    }
}

/// Why meshing failed. Coordinates are in the domain's own frame.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// `h` is not a positive finite number (the payload).
    #[error("h must be a positive finite number, got {0}")]
    BadSize(f64),
    /// The target angle is outside (0, [`MAX_MIN_ANGLE`]] (the payload, in degrees).
    #[error("the minimum angle must be a number of degrees above 0 and at most {MAX_MIN_ANGLE} (above about 34° quality refinement no longer terminates), got {0}")]
    BadMinAngle(f64),
    /// `h` exceeds the domain's bounding-box diagonal `size`.
    #[error("h = {} is larger than the domain itself (bounding-box diagonal {s}): use h ≤ {s}", num(*h), s = num(*size))]
    SizeAboveDomain {
        /// The target edge length.
        h: f64,
        /// The domain's bounding-box diagonal.
        size: f64,
    },
    /// `h` is too small for coordinates of `magnitude` to place points reliably.
    #[error("h = {} is too fine for coordinates as large as {}: points h apart would be closer than 2^-40 of their magnitude, where doubles cannot place them reliably", num(*h), num(*magnitude))]
    SizeBelowPrecision {
        /// The target edge length.
        h: f64,
        /// The largest coordinate magnitude.
        magnitude: f64,
    },
    /// Coordinates too far apart in magnitude (largest `max`) to scale to unit size exactly.
    #[error("the domain's coordinates span too many orders of magnitude to scale exactly (largest {max:e}); a domain is meshed scaled to unit size")]
    CoordinateRange {
        /// The largest coordinate magnitude.
        max: f64,
    },
    /// The job at `h` would need about `estimate` triangles, above `limit`.
    #[error("h = {} would need about {estimate:.3e} triangles (limit {limit})", num(*h))]
    TooLarge {
        /// The target edge length.
        h: f64,
        /// The estimated triangles.
        estimate: f64,
        /// The most triangles allowed.
        limit: u64,
    },
    /// The job at `h` would need more memory than the budget.
    #[error("h = {} would need about {triangles:.3e} triangles and {} of memory; the budget is {}",
        num(*h), crate::memory::human(*needed), crate::memory::human(*budget as f64))]
    OverMemory {
        /// The target edge length.
        h: f64,
        /// The estimated triangles.
        triangles: f64,
        /// The estimated bytes.
        needed: f64,
        /// The budget in bytes ([`MeshOptions::memory_budget`]).
        budget: u64,
    },
    /// The front could not advance from an edge.
    #[error("the front got stuck at the edge ({}, {})–({}, {}) after {attempts} attempts ({front_edges} front edges left): {reason}", num(*x0), num(*y0), num(*x1), num(*y1))]
    Stuck {
        /// The edge's first end, x.
        x0: f64,
        /// The edge's first end, y.
        y0: f64,
        /// The edge's second end, x.
        x1: f64,
        /// The edge's second end, y.
        y1: f64,
        /// Attempts made on that edge.
        attempts: u32,
        /// Front edges left.
        front_edges: usize,
        /// Why the last attempt failed.
        reason: String,
    },
    /// The mesher ran out of its step budget (a run that does not converge).
    #[error("the mesher used up its step budget of {steps} (sized for about {triangles:.0} triangles) with {front_edges} front edges left; the edge that failed most, ({}, {})–({}, {}), failed {fails} times", num(*x0), num(*y0), num(*x1), num(*y1))]
    StepLimit {
        /// The step budget.
        steps: usize,
        /// The triangles the budget was sized for.
        triangles: f64,
        /// Front edges left.
        front_edges: usize,
        /// The edge that failed most: its first end, x.
        x0: f64,
        /// Its first end, y.
        y0: f64,
        /// Its second end, x.
        x1: f64,
        /// Its second end, y.
        y1: f64,
        /// How often it failed.
        fails: u32,
    },
    /// The Euler audit ([`MeshOptions::audit`]) found the front inconsistent after `step` (`message` says how).
    #[error("Euler audit failed at step {step}: {message}")]
    AuditFailed {
        /// The step after which it failed.
        step: u64,
        /// What did not add up.
        message: String,
    },
    /// A broken invariant of the mesher (a bug).
    #[error("internal mesher error (a bug): {0}")]
    Internal(String),
}

impl MeshError {
    /// Whether the input was refused (exit 2 in the binary) rather than the
    /// mesher failing on it (exit 1).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            MeshError::BadSize(_)
                | MeshError::BadMinAngle(_)
                | MeshError::SizeAboveDomain { .. }
                | MeshError::SizeBelowPrecision { .. }
                | MeshError::CoordinateRange { .. }
                | MeshError::TooLarge { .. }
                | MeshError::OverMemory { .. }
        )
    }

    /// The error with its coordinates taken back from the unit frame.
    fn unscaled(self, frame: frame::Frame) -> MeshError {
        let u = |x: f64| frame.unscale(x);
        match self {
            MeshError::Stuck {
                x0,
                y0,
                x1,
                y1,
                attempts,
                front_edges,
                reason,
            } => MeshError::Stuck {
                x0: u(x0),
                y0: u(y0),
                x1: u(x1),
                y1: u(y1),
                attempts,
                front_edges,
                reason,
            },
            MeshError::StepLimit {
                steps,
                triangles,
                front_edges,
                x0,
                y0,
                x1,
                y1,
                fails,
            } => MeshError::StepLimit {
                steps,
                triangles,
                front_edges,
                x0: u(x0),
                y0: u(y0),
                x1: u(x1),
                y1: u(y1),
                fails,
            },
            other => other,
        }
    }
}

/// A number for a message: plain decimals in the everyday range, the
/// exponent form outside it (10³⁰⁰ would otherwise print 301 digits).
pub fn num(x: f64) -> String {
    if x == 0.0 || (1e-5..1e16).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Triangle budget: handles are u32 and each triangle needs ~3 half-edges.
const MAX_TRIANGLES: u64 = 1 << 30;

/// Peak bytes of a `chimesh mesh` process per triangle, measured at 10⁶
/// triangles with an output file (README: 184 B without one).
const BYTES_PER_TRIANGLE: f64 = 200.0;
/// Peak bytes per discretized boundary vertex beyond its triangles: the
/// input loop, the discretized loop, its front edges and grid entries.
const BYTES_PER_BOUNDARY_VERTEX: f64 = 120.0;
/// The process before any job: binary, allocator, argument parsing.
const FIXED_BYTES: f64 = 8e6;
/// Triangles per boundary part far shorter than h: the layers that grade
/// from the part's length up to h (×1.5 per layer, see the mesher's
/// `size_for`), measured on a circle of 10⁵ parts at h = 0.05.
const GRADED_TRIANGLES_PER_PART: f64 = 5.0;

/// What a job at size h will take, from the domain alone (nothing is
/// allocated): the memory check and the mesher's step budget derive from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JobEstimate {
    /// The area in equilateral triangles of side h, plus the graded layers
    /// along boundary parts shorter than h.
    pub triangles: f64,
    /// Vertices of the discretized boundary.
    pub boundary_vertices: f64,
    /// Peak bytes of the `chimesh mesh` process.
    pub bytes: f64,
}

/// [`JobEstimate`] of meshing `domain` at size `h` (f64 throughout, so an
/// absurd h gives an absurd but finite-or-infinite figure, never an overflow).
pub fn estimate_job(domain: &Domain, h: f64) -> JobEstimate {
    let frame = frame::Frame::for_domain(domain);
    let scaled = |p: glam::DVec2| glam::DVec2::new(frame.scale(p.x), frame.scale(p.y));
    let area = domain
        .loops()
        .map(|l| geom::polygon_area(&l.iter().map(|&p| scaled(p)).collect::<Vec<_>>()))
        .sum::<f64>();
    let lengths = domain.loops().flat_map(|l| {
        (0..l.len()).map(move |i| scaled(l[i]).distance(scaled(l[(i + 1) % l.len()])))
    });
    let bbox = bounding_box(domain.loops().flatten().map(|&p| scaled(p)));
    estimate_from(area, lengths, bbox, frame.scale(h))
}

/// [`JobEstimate`] of a front in the unit frame at unit size `hu`: its
/// area, the lengths of its input segments, its bounding box.
fn estimate_from(
    area: f64,
    lengths: impl Iterator<Item = f64>,
    (lo, hi): (glam::DVec2, glam::DVec2),
    hu: f64,
) -> JobEstimate {
    let (mut boundary, mut graded) = (0.0, 0.0);
    for len in lengths {
        let parts = (len / hu).ceil().max(1.0);
        boundary += parts;
        // Parts near h need no grading; far shorter ones a full set of layers.
        graded += parts * (1.0 - len / parts / hu).max(0.0) * GRADED_TRIANGLES_PER_PART;
    }
    let triangles = area / (3f64.sqrt() / 4.0 * hu * hu) + graded;
    // The grid's cells cover the bounding box, not the domain: a thin
    // diagonal domain has far more cells than triangles.
    let grid = grid::Grid::head_bytes(lo, hi, mesher::grid_cell(hu));
    JobEstimate {
        triangles,
        boundary_vertices: boundary,
        bytes: FIXED_BYTES
            + BYTES_PER_TRIANGLE * triangles
            + BYTES_PER_BOUNDARY_VERTEX * boundary
            + grid,
    }
}

fn bounding_box(points: impl Iterator<Item = glam::DVec2>) -> (glam::DVec2, glam::DVec2) {
    points.fold(
        (glam::DVec2::INFINITY, glam::DVec2::NEG_INFINITY),
        |(lo, hi), p| (lo.min(p), hi.max(p)),
    )
}

/// Meshes `domain` at target size `opts.h`.
pub fn mesh_polygon(domain: &Domain, opts: &MeshOptions) -> Result<MeshOutput, MeshError> {
    mesh_polygon_with_progress(domain, opts, &mut |_| {})
}

/// Expected triangle count at size `h` ([`JobEstimate::triangles`]).
pub fn estimate_triangles(domain: &Domain, h: f64) -> f64 {
    estimate_job(domain, h).triangles
}

/// [`mesh_polygon`], calling `progress(triangles so far)` now and then.
pub fn mesh_polygon_with_progress(
    domain: &Domain,
    opts: &MeshOptions,
    progress: &mut dyn FnMut(usize),
) -> Result<MeshOutput, MeshError> {
    let h = opts.h;
    if !(h.is_finite() && h > 0.0) {
        return Err(MeshError::BadSize(h));
    }
    check_min_angle(opts.min_angle)?;
    let frame = frame::Frame::for_domain(domain);
    let unit = frame
        .unit_domain(domain)
        .ok_or_else(|| MeshError::CoordinateRange {
            max: frame.unscale(1.0),
        })?;
    let unit_opts = MeshOptions {
        h: frame.scale(h),
        ..opts.clone()
    };
    let background = unit_background(frame, &opts.sizing);
    let field = domain_field(&unit, &unit_opts, background.as_ref());
    let bbox = bounding_box(unit.loops().flatten().copied());
    let estimate = check_graded(
        frame,
        bbox,
        h,
        &unit_opts,
        estimate_job(&unit, unit_opts.h),
        &field,
    )?;
    let out =
        mesh_unit(&unit, &unit_opts, &field, estimate, progress).map_err(|e| e.unscaled(frame))?;
    Ok(unscale_output(out, frame))
}

/// The background of `sizing` taken into `frame` (positions and sizes).
fn unit_background(frame: frame::Frame, sizing: &Sizing) -> Option<Background> {
    sizing.background.as_deref().map(|bg| Background {
        points: bg
            .points
            .iter()
            .map(|p| glam::DVec2::new(frame.scale(p.x), frame.scale(p.y)))
            .collect(),
        sizes: bg.sizes.iter().map(|&s| frame.scale(s)).collect(),
        triangles: bg.triangles.clone(),
    })
}

/// The size field of a domain (unit frame): its loops' edges are the features.
fn domain_field(
    unit: &Domain,
    opts: &MeshOptions,
    background: Option<&Background>,
) -> sizing::SizeField {
    let points: Vec<glam::DVec2> = unit.loops().flatten().copied().collect();
    let mut features = Vec::with_capacity(points.len());
    let mut first = 0u32;
    for l in unit.loops() {
        let n = l.len() as u32;
        features.extend((0..n).map(|i| sizing::Feature {
            a: first + i,
            b: first + (i + 1) % n,
        }));
        first += n;
    }
    sizing::SizeField::build(&sizing::FieldInput {
        h: opts.h,
        sizing: &opts.sizing,
        background,
        points: &points,
        features: &features,
        regions: vec![(f64::INFINITY, Vec::new())],
    })
}

/// Refuses a minimum angle outside (0, [`MAX_MIN_ANGLE`]] (NaN included).
fn check_min_angle(deg: f64) -> Result<(), MeshError> {
    if deg > 0.0 && deg <= MAX_MIN_ANGLE {
        Ok(())
    } else {
        Err(MeshError::BadMinAngle(deg))
    }
}

/// The output of a run in `frame`'s unit frame, taken back to the domain's own.
fn unscale_output(mut out: MeshOutput, frame: frame::Frame) -> MeshOutput {
    for p in out.mesh.positions_mut() {
        *p = glam::DVec3::new(frame.unscale(p.x), frame.unscale(p.y), 0.0);
    }
    for p in out.boundary.iter_mut().flatten() {
        *p = frame.unscale_point(*p);
    }
    // Areas scale by the square of the factor; angles and edge/h not at all.
    for q in [&mut out.quality, &mut out.quality_raw] {
        q.area = frame.unscale(frame.unscale(q.area));
    }
    out.sizes.min = frame.unscale(out.sizes.min);
    out.sizes.max = frame.unscale(out.sizes.max);
    out
}

/// Refuses what cannot or should not be meshed, before anything is
/// allocated: [`check_size`] of `estimate` (unit frame), then of it with
/// the size field's triangles beyond h added (their bytes too). The
/// field's integral stops once the bytes are over the budget: past it the
/// job is refused whatever the rest would add, so a refusal stays cheap
/// however fine the field (on a comb of n slits the graded mesh, and so
/// the integral, is Θ(n²)).
pub(crate) fn check_graded(
    frame: frame::Frame,
    bbox: (glam::DVec2, glam::DVec2),
    h: f64,
    opts: &MeshOptions,
    estimate: JobEstimate,
    field: &sizing::SizeField,
) -> Result<JobEstimate, MeshError> {
    let mut estimate = check_size(frame, bbox, h, opts, estimate)?;
    let room = opts.memory_budget.map_or(f64::INFINITY, |b| {
        (b as f64 - estimate.bytes) / BYTES_PER_TRIANGLE
    });
    let extra = field.extra_triangles(bbox, room);
    estimate.triangles += extra;
    estimate.bytes += BYTES_PER_TRIANGLE * extra;
    check_size(frame, bbox, h, opts, estimate)
}

/// The domain and budget checks of a job on the bounding box `bbox` with
/// `estimate` (unit frame).
fn check_size(
    frame: frame::Frame,
    (lo, hi): (glam::DVec2, glam::DVec2),
    h: f64,
    opts: &MeshOptions,
    estimate: JobEstimate,
) -> Result<JobEstimate, MeshError> {
    let diagonal = lo.distance(hi);
    if opts.h > diagonal {
        let size = frame.unscale(diagonal);
        return Err(MeshError::SizeAboveDomain { h, size });
    }
    // In the unit frame the largest coordinate is in [1, 2).
    let magnitude = lo.abs().max(hi.abs()).max_element();
    if opts.h < magnitude * 2f64.powi(-40) {
        let magnitude = frame.unscale(magnitude);
        return Err(MeshError::SizeBelowPrecision { h, magnitude });
    }
    if let Some(budget) = opts.memory_budget {
        if estimate.bytes > budget as f64 {
            return Err(MeshError::OverMemory {
                h,
                triangles: estimate.triangles,
                needed: estimate.bytes,
                budget,
            });
        }
    }
    if estimate.triangles.is_nan() || estimate.triangles > MAX_TRIANGLES as f64 {
        return Err(MeshError::TooLarge {
            h,
            estimate: estimate.triangles,
            limit: MAX_TRIANGLES,
        });
    }
    Ok(estimate)
}

/// The whole job on a domain in the unit frame.
fn mesh_unit(
    domain: &Domain,
    opts: &MeshOptions,
    field: &sizing::SizeField,
    estimate: JobEstimate,
    progress: &mut dyn FnMut(usize),
) -> Result<MeshOutput, MeshError> {
    let boundary = discretize::discretize_field(domain, field);
    let input = input::FrontInput::from_loops(&boundary, domain.euler_characteristic());
    mesh_front(&input, opts, field, estimate.triangles as usize, progress)
}

/// Meshes the front `input` (unit frame): the advancing front, the χ check,
/// the constraint and marker data on the mesh, cleanup and smoothing.
fn mesh_front(
    input: &input::FrontInput,
    opts: &MeshOptions,
    field: &sizing::SizeField,
    estimate: usize,
    progress: &mut dyn FnMut(usize),
) -> Result<MeshOutput, MeshError> {
    let front = front_mesh(input, opts, field, estimate, progress)?;
    let mut out = finish(front.mesh, input, opts, field, front.counts, front.steps);
    out.cleanup_flips = front.cleanup.flips;
    out.cleanup_insertions = front.cleanup.insertions;
    Ok(out)
}

/// A front's mesh, cleaned, before any report is measured.
struct FrontMesh {
    mesh: Mesh,
    counts: StepCounts,
    steps: Vec<StepRecord>,
    cleanup: CleanupCounts,
}

/// The advancing front on `input`, the χ check, the constraint and marker
/// data, the cleanup.
fn front_mesh(
    input: &input::FrontInput,
    opts: &MeshOptions,
    field: &sizing::SizeField,
    estimate: usize,
    progress: &mut dyn FnMut(usize),
) -> Result<FrontMesh, MeshError> {
    let mut m = mesher::Mesher::from_input(input, opts, field, estimate);
    m.run(progress)?;
    m.finish_audit()?;
    let mut mesh = m.mesh;
    if mesh.euler_characteristic() != input.chi {
        return Err(MeshError::AuditFailed {
            step: m.counts.total(),
            message: format!(
                "final χ = {}, expected χ(domain) = {}",
                mesh.euler_characteristic(),
                input.chi
            ),
        });
    }
    mark_constraints(&mut mesh, input)?;
    let cleanup = if opts.cleanup {
        cleanup::clean_below(&mut mesh, opts.min_angle)
    } else {
        CleanupCounts::default()
    };
    Ok(FrontMesh {
        mesh,
        counts: m.counts,
        steps: m.steps,
        cleanup,
    })
}

/// The output around a meshed and cleaned `mesh` of `input`: quality,
/// smoothing, the size report, the boundary; no cleanup counts.
fn finish(
    mut mesh: Mesh,
    input: &input::FrontInput,
    opts: &MeshOptions,
    field: &sizing::SizeField,
    counts: StepCounts,
    steps: Vec<StepRecord>,
) -> MeshOutput {
    let h = opts.h;
    let quality_raw = QualityReport::measure(&mesh, h);
    let smoothing_moves = if opts.smooth > 0 {
        smooth(&mut mesh, opts.smooth)
    } else {
        0
    };
    let quality = if opts.smooth > 0 {
        QualityReport::measure(&mesh, h)
    } else {
        quality_raw.clone()
    };
    let sizes = field.report(&mesh, &quality, h);
    let boundary_ids = input
        .loops
        .iter()
        .map(|l| l.iter().map(|&v| VertexId::new(v as usize)).collect())
        .collect();
    let boundary = input
        .loops
        .iter()
        .map(|l| l.iter().map(|&v| input.points[v as usize]).collect())
        .collect();
    MeshOutput {
        mesh,
        steps,
        counts,
        quality_raw,
        quality,
        boundary,
        smoothing_moves,
        cleanup_flips: 0,
        cleanup_insertions: 0,
        boundary_ids,
        sizes,
    }
}

/// Every segment piece is a mesh edge (the mesh conforms): flags it as a
/// constraint with its marker, its ends as fixed with theirs, and each
/// loop's region onto the faces it reaches without crossing a constraint.
fn mark_constraints(mesh: &mut Mesh, input: &input::FrontInput) -> Result<(), MeshError> {
    for piece in &input.pieces {
        let (a, b) = (
            VertexId::new(piece.a as usize),
            VertexId::new(piece.b as usize),
        );
        let h = mesh.find_halfedge(a, b).ok_or_else(|| {
            MeshError::Internal(format!("segment piece {a}–{b} is not a mesh edge"))
        })?;
        let e = mesh.edge(h);
        let data = mesh.data_mut();
        data.constraint.set(e, true);
        data.edge_marker.set(e, piece.marker);
    }
    for (v, &marker) in input.marker.iter().enumerate() {
        let data = mesh.data_mut();
        data.fixed.set(VertexId::new(v), true);
        data.vertex_marker.set(VertexId::new(v), marker);
    }
    if input.loop_region.iter().all(|&r| r == 0) {
        return Ok(());
    }
    let mut stack = Vec::new();
    for (l, &region) in input.loops.iter().zip(&input.loop_region) {
        // The face on the left of the loop's first edge lies in its region.
        let (a, b) = (l[0], l[1 % l.len()]);
        let h = mesh.find_halfedge(VertexId::new(a as usize), VertexId::new(b as usize));
        if let Some(f) = h.and_then(|h| mesh.face(h)) {
            if *mesh.data().region.get(f) == 0 && region != 0 {
                mesh.data_mut().region.set(f, region);
                stack.push(f);
            }
        }
    }
    while let Some(f) = stack.pop() {
        let region = *mesh.data().region.get(f);
        let across: Vec<FaceId> = mesh
            .face_halfedges(f)
            .filter(|&h| !*mesh.data().constraint.get(mesh.edge(h)))
            .filter_map(|h| mesh.face(mesh.twin(h)))
            .collect();
        for g in across {
            if *mesh.data().region.get(g) == 0 {
                mesh.data_mut().region.set(g, region);
                stack.push(g);
            }
        }
    }
    Ok(())
}
