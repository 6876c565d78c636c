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

mod audit;
mod cleanup;
mod discretize;
mod domain;
mod grid;
mod loops;
mod mesher;
mod poly;
mod quality;
mod queue;
mod smooth;
mod step;

pub use cleanup::{clean_thin_triangles, CleanupCounts, THIN_DEGREES};
pub use discretize::{discretize, parts};
pub use domain::{Domain, DomainError, SegmentRef};
pub use quality::QualityReport;
pub use smooth::smooth;
pub use step::{StepCounts, StepKind, StepRecord};

use crate::mesh::Mesh;

/// Front angles (degrees) that pick the paper's three cases. The paper
/// uses 90° and 180°; on a straight front its second case makes two right
/// triangles, so the default moves the second threshold to 150°, where a
/// new point on the bisector gives near-equilateral pairs.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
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

/// How to mesh.
#[derive(Clone, Debug)]
pub struct MeshOptions {
    /// Target edge length.
    pub h: f64,
    /// Laplacian smoothing passes after meshing.
    pub smooth: u32,
    /// Run the Euler audit after every step (O(front) each; for tests).
    pub audit: bool,
    /// Keep the step log in the output. It describes the front's own
    /// triangles: replay it with `cleanup` off (as `--frames` does).
    pub record_steps: bool,
    pub thresholds: CaseThresholds,
    /// After the front closes, repair triangles thinner than
    /// [`THIN_DEGREES`] by flips and point insertions (see
    /// [`clean_thin_triangles`]). On by default;
    /// off gives the front's own triangles.
    pub cleanup: bool,
}

impl MeshOptions {
    pub fn new(h: f64) -> MeshOptions {
        MeshOptions {
            h,
            smooth: 0,
            audit: false,
            record_steps: false,
            thresholds: CaseThresholds::QUALITY,
            cleanup: true,
        }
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
}

impl MeshOutput {
    /// The vertex ids of each boundary loop: the mesher numbers the
    /// discretized boundary first, loop by loop, in [`MeshOutput::boundary`] order.
    pub fn boundary_vertex_ids(&self) -> Vec<Vec<crate::mesh::VertexId>> {
        let mut first = 0;
        self.boundary
            .iter()
            .map(|l| {
                let ids = (first..first + l.len())
                    .map(crate::mesh::VertexId::new)
                    .collect();
                first += l.len();
                ids
            })
            .collect()
    }
}

/// Why meshing failed.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("h must be a positive finite number, got {0}")]
    BadSize(f64),
    #[error("h = {h} would need about {estimate} triangles (limit {limit})")]
    TooLarge { h: f64, estimate: f64, limit: u64 },
    #[error("the front got stuck at the edge ({x0}, {y0})–({x1}, {y1}) after {attempts} attempts ({front_edges} front edges left)")]
    Stuck {
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
        attempts: u32,
        front_edges: usize,
    },
    #[error("the mesher did not finish within {steps} steps")]
    StepLimit { steps: usize },
    #[error("Euler audit failed at step {step}: {message}")]
    AuditFailed { step: u64, message: String },
    #[error("internal mesher error (a bug): {0}")]
    Internal(String),
}

/// Triangle budget: handles are u32 and each triangle needs ~3 half-edges.
const MAX_TRIANGLES: u64 = 1 << 30;

/// Meshes `domain` at target size `opts.h`.
pub fn mesh_polygon(domain: &Domain, opts: &MeshOptions) -> Result<MeshOutput, MeshError> {
    mesh_polygon_with_progress(domain, opts, &mut |_| {})
}

/// Expected triangle count at size `h` (equilateral triangles of side h).
pub fn estimate_triangles(domain: &Domain, h: f64) -> f64 {
    domain.area() / (3f64.sqrt() / 4.0 * h * h)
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
    let estimate = estimate_triangles(domain, h);
    if estimate > MAX_TRIANGLES as f64 {
        return Err(MeshError::TooLarge {
            h,
            estimate,
            limit: MAX_TRIANGLES,
        });
    }
    let boundary = discretize(domain, h);
    let mut m = mesher::Mesher::new(
        &boundary,
        opts,
        domain.euler_characteristic(),
        estimate as usize,
    );
    m.run(progress)?;
    m.finish_audit()?;
    let mut mesh = m.mesh;
    if mesh.euler_characteristic() != domain.euler_characteristic() {
        return Err(MeshError::AuditFailed {
            step: m.counts.total(),
            message: format!(
                "final χ = {}, expected 1 − holes = {}",
                mesh.euler_characteristic(),
                domain.euler_characteristic()
            ),
        });
    }
    let cleanup = if opts.cleanup {
        clean_thin_triangles(&mut mesh)
    } else {
        CleanupCounts::default()
    };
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
    Ok(MeshOutput {
        mesh,
        steps: m.steps,
        counts: m.counts,
        quality_raw,
        quality,
        boundary,
        smoothing_moves,
        cleanup_flips: cleanup.flips,
        cleanup_insertions: cleanup.insertions,
    })
}
