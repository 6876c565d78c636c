//! Surfaces by identification: the meshed unit square glued along its sides
//! into a disk, cylinder, Möbius band, torus, Klein bottle, real projective
//! plane or sphere.
//!
//! The pipeline, one module per step:
//! 1. [`square`]: mesh the square with `n = ceil(1/h)` uniform segments per
//!    side (nodes exactly at `k/n`, so both sides of a glued pair carry node
//!    sets the side map sends onto each other), behind the [`SquareMesher`]
//!    trait: the advancing front ([`FrontMesher`], the default) or a
//!    structured grid ([`GridMesher`]);
//! 2. [`corners`]: give the corner classes of closed surfaces enough
//!    triangles (a single corner triangle of RP² or the sphere glues into a
//!    repeated or pinched face);
//! 3. [`classes`]: vertex classes by union-find under the side maps of [`kind`];
//! 4. [`quotient`]: check the glued complex is simplicial, then build it with
//!    [`Mesh::from_faces`] on class indices — every face kept, seams twinned,
//!    orientation-reversing seams as flipped twins;
//! 5. [`embed`]: one position per class in R³ (or the square's own, flat).
//!
//! A mesh too coarse to glue simplicially is refused with
//! [`SurfaceError::TooCoarse`], which names the largest `h` that works.

pub mod classes;
pub mod corners;
pub mod embed;
pub mod kind;
pub mod polygon;
pub mod quotient;
pub mod square;
pub mod word;

use glam::{DVec2, DVec3};

pub use classes::{ClassId, VertexClasses};
pub use corners::CornerTreatment;
pub use kind::{Gluing, Side, SurfaceKind, UnknownKind};
pub use polygon::{build_word, estimate_word_job, WordSurface};
pub use quotient::SimplicialDefect;
pub use square::{FrontMesher, GridMesher, SquareMesh, SquareMesher};
pub use word::{Letter, Word, WordError};

use crate::mesh::{BuildError, Mesh};
use square::BoundaryNodes;

/// The default target edge length: smooth enough to look at.
pub const DEFAULT_H: f64 = 0.05;
/// The smallest accepted `h` (1000 segments per side, 2 million triangles).
pub const MIN_H: f64 = 1e-3;
/// How many finer resolutions to try when naming the largest `h` that works.
pub(crate) const SCAN: u32 = 64;
/// Above this many segments per side a defect is not coarseness (every
/// kind glues from n = 3 on) but a square mesh the treatment cannot fix,
/// and scanning finer meshes would only burn time.
pub(crate) const COARSE_LIMIT: u32 = 64;

/// Why a surface cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SurfaceError {
    /// `h` is not finite or below [`MIN_H`].
    #[error("h must be a finite number with {MIN_H} <= h, got {h}")]
    InvalidH {
        /// The `h` asked for.
        h: f64,
    },
    #[error(
        "h = {h} ({n} segments per side) is too coarse for the {title}: {defect}; {advice}",
        title = kind.title(),
        advice = match suggestion {
            Some(m) => format!("the largest h that works is 1/{m} = {}", 1.0 / f64::from(*m)),
            None => format!("no h down to 1/{} works either", n + SCAN),
        }
    )]
    /// The square at `h` glues into a complex that is not simplicial.
    TooCoarse {
        /// The surface asked for.
        kind: SurfaceKind,
        /// The `h` asked for.
        h: f64,
        /// Segments per side at that `h`.
        n: u32,
        /// The first defect of the glued complex.
        defect: SimplicialDefect,
        /// The fewest segments per side (`h = 1/m`) that glue, if any
        /// within the scan.
        suggestion: Option<u32>,
    },
    #[error(
        "h = {h} ({segments} segments per polygon side) is too coarse for the word `{word}`: {defect}; {advice}",
        advice = match suggestion {
            Some(h) => format!("the largest h that works is {h}"),
            None => format!("no h down to {SCAN} more segments per side works either"),
        }
    )]
    /// A polygon word's mesh at `h` glues into a complex that is not
    /// simplicial.
    WordTooCoarse {
        /// The word, as written back by [`Word`]'s `Display`.
        word: String,
        /// The `h` asked for.
        h: f64,
        /// Segments per polygon side at that `h`.
        segments: u32,
        /// The first defect of the glued complex.
        defect: SimplicialDefect,
        /// The largest `h` that glues, if any within the scan.
        suggestion: Option<f64>,
    },
    #[error(
        "the {title} glued from the square mesh with {n} segments per side is not simplicial: {defect}",
        title = kind.title()
    )]
    /// A fine square mesh (beyond the coarseness scan) still glues into a
    /// complex that is not simplicial: the mesher's square, not `h`, is at
    /// fault.
    NotSimplicial {
        /// The surface asked for.
        kind: SurfaceKind,
        /// Segments per side.
        n: u32,
        /// The first defect of the glued complex.
        defect: SimplicialDefect,
    },
    #[error("the square mesh's edge from ({}, {}) to ({}, {}) {what}", from.0, from.1, to.0, to.1)]
    /// A square mesh's edge is not shared by two triangles (inside) or one
    /// (on the boundary).
    NotConforming {
        /// The edge's first end.
        from: (f64, f64),
        /// The edge's second end.
        to: (f64, f64),
        /// What is wrong with it.
        what: String,
    },
    #[error("square triangle {triangle} {reason}")]
    /// A square mesh's triangle is degenerate, inverted or out of range.
    BadTriangle {
        /// The triangle's index in the square mesh.
        triangle: usize,
        /// What is wrong with it.
        reason: String,
    },
    #[error("the mesh's triangles cover an area of {area}, not {expected} (overlap or gap)")]
    /// The square mesh's triangles do not tile the unit square.
    AreaMismatch {
        /// The triangles' total area.
        area: f64,
        /// The unit square's area.
        expected: f64,
    },
    #[error("square vertex {vertex} at ({x}, {y}) lies outside the unit square")]
    /// A square mesh's vertex is outside [0, 1]².
    OutsideSquare {
        /// The vertex's index.
        vertex: u32,
        /// Its x coordinate.
        x: f64,
        /// Its y coordinate.
        y: f64,
    },
    #[error("boundary vertex {vertex} at ({x}, {y}) is not at a multiple of 1/{n} along its side")]
    /// A boundary vertex is not at a multiple of 1/n, so its side map has
    /// no partner node.
    OffLattice {
        /// The vertex's index.
        vertex: u32,
        /// Its x coordinate.
        x: f64,
        /// Its y coordinate.
        y: f64,
        /// Segments per side.
        n: u32,
    },
    #[error("square vertices {first} and {second} are both at ({x}, {y})")]
    /// Two square mesh vertices at one point.
    DuplicateNode {
        /// The first vertex's index.
        first: u32,
        /// The second vertex's index.
        second: u32,
        /// Their x coordinate.
        x: f64,
        /// Their y coordinate.
        y: f64,
    },
    #[error(
        "the side map {map} sends the boundary point ({}, {}){} to ({}, {}), where the square mesh has no node",
        at.0, at.1, partner.map(|v| format!(" (vertex {v})")).unwrap_or_default(), missing.0, missing.1
    )]
    /// A side map sends a boundary node where the square mesh has none.
    MissingPartner {
        /// The node's vertex index, if it is one.
        partner: Option<u32>,
        /// The node's position.
        at: (f64, f64),
        /// Where the side map sends it.
        missing: (f64, f64),
        /// The side map's name.
        map: &'static str,
    },
    #[error("the square mesher ({mesher}) failed: {message}")]
    /// The square mesher itself failed.
    Mesher {
        /// The mesher's name.
        mesher: &'static str,
        /// Its error's message.
        message: String,
    },
    /// A broken invariant of this module (a bug).
    #[error("internal error (please report): {0}")]
    Internal(String),
    /// The glued faces did not build a half-edge mesh.
    #[error("building the glued mesh: {0}")]
    Build(#[from] BuildError),
}

/// What to build: the target edge length and whether to embed, set by
/// builder-style setters on the default (fields stay private so that new
/// options are not a breaking change).
///
/// ```
/// use chimesh::surface::{self, SurfaceKind, SurfaceOptions};
///
/// let options = SurfaceOptions::default().h(0.2).flat(true);
/// let torus = surface::build(SurfaceKind::Torus, &options)?;
/// assert_eq!(torus.n, 5); // ceil(1 / h) segments per side
/// assert!(torus.mesh.positions().iter().all(|p| p.z == 0.0));
/// # Ok::<(), chimesh::surface::SurfaceError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct SurfaceOptions {
    /// Target edge length on the unit square.
    pub(crate) h: f64,
    /// Keep the square's coordinates (z = 0) instead of embedding in R³.
    pub(crate) flat: bool,
}

impl SurfaceOptions {
    /// Sets the target edge length on the unit square (default
    /// [`DEFAULT_H`]); [`build`] refuses one below [`MIN_H`].
    #[must_use]
    pub fn h(mut self, h: f64) -> Self {
        self.h = h;
        self
    }

    /// Keeps the square's coordinates (z = 0) instead of embedding in R³
    /// (default `false`).
    #[must_use]
    pub fn flat(mut self, flat: bool) -> Self {
        self.flat = flat;
        self
    }

    /// The target edge length.
    pub fn edge_length(&self) -> f64 {
        self.h
    }

    /// Whether the square's coordinates are kept.
    pub fn is_flat(&self) -> bool {
        self.flat
    }
}

impl Default for SurfaceOptions {
    fn default() -> Self {
        Self {
            h: DEFAULT_H,
            flat: false,
        }
    }
}

/// A glued surface and how it was made.
#[derive(Clone, Debug)]
pub struct Surface {
    /// The kind that was glued.
    pub kind: SurfaceKind,
    /// Segments per side of the square.
    pub n: u32,
    /// The square mesh after corner treatment; face `i` of `mesh` is its triangle `i`.
    pub square: SquareMesh,
    /// The vertex classes the side maps make of the square's nodes.
    pub classes: VertexClasses,
    /// What the corner treatment changed in the square before gluing.
    pub corners: CornerTreatment,
    /// The quotient: vertex `i` is class `i`.
    pub mesh: Mesh,
}

/// The square mesher `build` uses: the advancing front, as in the paper.
/// ([`GridMesher`] stays as a structured fallback and test input.)
pub fn default_mesher() -> &'static dyn SquareMesher {
    &FrontMesher { smooth: 0 }
}

/// Peak bytes of a `chimesh surface` process per triangle of the square
/// mesh (meshing, gluing, the quotient and its output are not all alive at
/// once): measured 211 at 0.58M triangles (sphere, h = 0.002) and 178 at
/// 2.3M (torus, h = 0.001), with 8 MB fixed.
pub(crate) const BYTES_PER_TRIANGLE: f64 = 230.0;
pub(crate) const FIXED_BYTES: f64 = 8e6;

/// What building a surface at `h` will take, before anything is
/// allocated: the square mesh's triangles and the process's peak bytes
/// ([`build`] itself does not check memory). `None` for an `h` [`build`]
/// refuses anyway.
pub fn estimate_job(h: f64) -> Option<crate::front::JobEstimate> {
    if !(h.is_finite() && h >= MIN_H) {
        return None;
    }
    let n = square::segments_for(h).max(1);
    let square = crate::front::Domain::square(1.0);
    let mut e = crate::front::estimate_job(&square, square::front_h(n));
    e.bytes = FIXED_BYTES + BYTES_PER_TRIANGLE * e.triangles;
    Some(e)
}

/// Builds `kind` with the default mesher.
///
/// # Errors
/// See [`SurfaceError`].
pub fn build(kind: SurfaceKind, options: &SurfaceOptions) -> Result<Surface, SurfaceError> {
    build_with(kind, options, default_mesher())
}

/// Builds `kind` from the squares `mesher` makes.
///
/// # Errors
/// See [`SurfaceError`].
pub fn build_with(
    kind: SurfaceKind,
    options: &SurfaceOptions,
    mesher: &dyn SquareMesher,
) -> Result<Surface, SurfaceError> {
    let h = options.h;
    if !(h.is_finite() && h >= MIN_H) {
        return Err(SurfaceError::InvalidH { h });
    }
    let n = square::segments_for(h).max(1);
    let glued = match glue(kind, n, mesher)? {
        Ok(glued) => glued,
        Err(defect) if n > COARSE_LIMIT => {
            return Err(SurfaceError::NotSimplicial { kind, n, defect })
        }
        Err(defect) => {
            let suggestion = first_working(kind, n, mesher)?;
            return Err(SurfaceError::TooCoarse {
                kind,
                h,
                n,
                defect,
                suggestion,
            });
        }
    };
    let positions = class_positions(kind, &glued.square, &glued.classes, options.flat);
    let mesh = quotient::quotient_mesh(&glued.square, &glued.classes, positions)?;
    check_topology(kind, &mesh)?;
    Ok(Surface {
        kind,
        n,
        square: glued.square,
        classes: glued.classes,
        corners: glued.corners,
        mesh,
    })
}

/// A square mesh glued into a simplicial complex.
struct Glued {
    square: SquareMesh,
    classes: VertexClasses,
    corners: CornerTreatment,
}

/// Meshes, treats corners, glues and checks at `n` segments per side; the
/// inner error is the first simplicial defect.
fn glue(
    kind: SurfaceKind,
    n: u32,
    mesher: &dyn SquareMesher,
) -> Result<Result<Glued, SimplicialDefect>, SurfaceError> {
    let mut square = mesher.mesh_square(n)?;
    square.check_contract()?;
    let nodes = BoundaryNodes::locate(&square)?;
    square.check_sides(&nodes)?;
    let mut corners = corners::treat_corners(kind, &mut square, &nodes);
    corners::repair_folds(kind, &mut square, &nodes, &mut corners);
    // The treatment adds interior vertices only; re-reading the boundary proves it.
    if BoundaryNodes::locate(&square)? != nodes {
        return Err(SurfaceError::Internal(
            "corner treatment moved a boundary node".into(),
        ));
    }
    let classes = VertexClasses::new(kind, &square, &nodes)?;
    let defects = quotient::simplicial_defects(kind, &square, &nodes, &classes);
    Ok(match defects.into_iter().next() {
        Some(defect) => Err(defect),
        None => Ok(Glued {
            square,
            classes,
            corners,
        }),
    })
}

/// A simplicial quotient of a triangulated square has the kind's χ and
/// boundary; anything else means the square mesh broke its contract (e.g.
/// overlapping triangles), which the checks above cannot see.
fn check_topology(kind: SurfaceKind, mesh: &Mesh) -> Result<(), SurfaceError> {
    let (chi, loops) = (mesh.euler_characteristic(), mesh.boundary_loops().len());
    if chi != kind.euler_characteristic() || loops != kind.boundary_loops() {
        return Err(SurfaceError::Internal(format!(
            "the glued {} has χ = {chi} and {loops} boundary loops, expected χ = {} and {}",
            kind.title(),
            kind.euler_characteristic(),
            kind.boundary_loops()
        )));
    }
    Ok(())
}

/// The smallest `m > n` (at most `n + SCAN`) at which `kind` glues.
fn first_working(
    kind: SurfaceKind,
    n: u32,
    mesher: &dyn SquareMesher,
) -> Result<Option<u32>, SurfaceError> {
    for m in n + 1..=n + SCAN {
        if glue(kind, m, mesher)?.is_ok() {
            return Ok(Some(m));
        }
    }
    Ok(None)
}

/// One position per class: the image of its smallest member.
fn class_positions(
    kind: SurfaceKind,
    square: &SquareMesh,
    classes: &VertexClasses,
    flat: bool,
) -> Vec<DVec3> {
    let place = |p: DVec2| {
        if flat {
            p.extend(0.0)
        } else {
            embed::embed(kind, p)
        }
    };
    classes
        .classes()
        .map(|c| place(square.points[classes.representative(c) as usize]))
        .collect()
}

impl Surface {
    /// The square mesh itself (z = 0), before gluing: for gluing diagrams.
    ///
    /// # Errors
    /// Only the builder's size limits.
    pub fn square_mesh(&self) -> Result<Mesh, BuildError> {
        let points = self.square.points.iter().map(|p| p.extend(0.0)).collect();
        Mesh::from_triangles(points, &self.square.triangles)
    }

    /// The class of each square vertex, in square vertex order.
    pub fn class_labels(&self) -> Vec<u32> {
        (0..self.square.points.len() as u32)
            .map(|v| self.classes.class_of(v).0)
            .collect()
    }

    /// The largest distance between the images in R³ of two members of one
    /// class (0 up to rounding when the embedding respects the gluing).
    pub fn class_spread(&self) -> f64 {
        let mut worst = 0.0f64;
        for c in self.classes.classes() {
            let members = self.classes.members(c);
            let rep = embed::embed(self.kind, self.square.points[members[0] as usize]);
            for &v in &members[1..] {
                worst = worst
                    .max(rep.distance(embed::embed(self.kind, self.square.points[v as usize])));
            }
        }
        worst
    }
}
