//! `chimesh info --json`'s object, built by the library so that the binary
//! and the Python package (`python/`) give exactly the same keys.

#[cfg(feature = "serde")]
use crate::io::Warning;
use glam::DVec3;

use crate::topology::generators::shortest::{shortest_basis, ShortestError};
use crate::topology::generators::{GeneratorMethod, Generators, GeneratorsJson};
use crate::topology::{self, HomologyOverflow, TopologyReport};
use crate::{FaceList, Mesh};

/// What `chimesh info --json` prints before its `warnings` key: the
/// [`TopologyReport`]'s keys, `mesh_diameter`, and `generators` when they
/// were computed. [`with_warnings`] adds the `warnings` key.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[non_exhaustive]
pub struct Info {
    /// Counts, defects, orientability, the surface's name, homology.
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub report: TopologyReport,
    /// The longest edge ([`mesh_diameter`]).
    pub mesh_diameter: f64,
    /// The homology generators by vertex numbers, when asked for.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub generators: Option<GeneratorsJson>,
}

/// `chimesh info`'s report of `mesh`, with `generators` (computed by
/// [`topology::generators()`], or a shortest basis) in vertex numbers.
///
/// ```
/// let torus = chimesh::glue(chimesh::SurfaceKind::Torus, 0.25)?;
/// let info = chimesh::info(&torus, None);
/// assert_eq!(info.report.betti_q, [1, 2, 1]);
/// assert!(info.mesh_diameter > 0.0);
/// # Ok::<(), chimesh::Error>(())
/// ```
pub fn info(mesh: &Mesh, generators: Option<&Generators>) -> Info {
    Info {
        report: topology::report(mesh),
        mesh_diameter: mesh_diameter(mesh),
        generators: generators.map(|g| g.to_json(mesh)),
    }
}

/// [`info`] without generators, straight from a file's arrays when its
/// faces are triangles and its components surfaces or points
/// ([`topology::report_triangles`]: no half-edge mesh is built); `None`
/// otherwise, and then [`info`] of the built mesh gives the report. Where
/// both apply they agree exactly, `mesh_diameter` included.
///
/// ```
/// use chimesh::{glam::DVec3, FaceList};
///
/// let square = FaceList::from_triangles(&[[0, 1, 2], [0, 2, 3]]);
/// let corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
/// let positions: Vec<DVec3> = corners.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
/// let info = chimesh::info_triangles(&positions, &square).expect("a disk");
/// assert_eq!((info.report.euler_characteristic, info.report.boundary_loops), (1, 1));
/// assert_eq!(info.mesh_diameter, 2f64.sqrt());
/// ```
pub fn info_triangles(positions: &[DVec3], faces: &FaceList) -> Option<Info> {
    // Squared lengths, one root at the end: the root is monotone and
    // correctly rounded, so this is the longest `distance` bit for bit.
    let mut longest = 0.0f64;
    let report = topology::report_triangles(positions.len(), faces, |a, b| {
        let d = positions[a as usize].distance_squared(positions[b as usize]);
        longest = longest.max(d);
    })?;
    Some(Info {
        report,
        mesh_diameter: longest.sqrt(),
        generators: None,
    })
}

/// Why `chimesh info --generators [--shortest]` found no generators (the
/// messages are the CLI's).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeneratorsError {
    /// The integer elimination overflowed.
    #[error("generators: {0}")]
    Homology(#[from] HomologyOverflow),
    /// No shortest basis for this mesh.
    #[error("--shortest: {0}")]
    Shortest(#[from] ShortestError),
}

/// The generators `chimesh info --generators` reports, with the Z/2 basis
/// replaced by a shortest one (Erickson–Whittlesey, edge lengths from the
/// positions) when `shortest`.
///
/// # Errors
/// An elimination overflow, or a mesh the shortest basis does not cover.
pub fn info_generators(mesh: &Mesh, shortest: bool) -> Result<Generators, GeneratorsError> {
    let mut g = topology::generators(mesh)?;
    if shortest {
        let lengths: Vec<f64> = mesh.edges().map(|e| mesh.edge_length(e)).collect();
        let basis = shortest_basis(mesh, &lengths)?;
        g.z2 = basis.into_iter().map(|(_, cycle)| cycle).collect();
        g.method = GeneratorMethod::Shortest;
    }
    Ok(g)
}

/// The "mesh of K", the largest diameter of a simplex: the longest edge
/// (exactly that for a triangle mesh; for a polygon face its longest side,
/// a lower bound of its diameter). 0 without edges.
///
/// ```
/// let square = chimesh::mesh_domain(&chimesh::Domain::builtin("square", 0.1)?, 0.1)?;
/// assert!(chimesh::mesh_diameter(&square) < 0.2);
/// # Ok::<(), chimesh::Error>(())
/// ```
pub fn mesh_diameter(mesh: &Mesh) -> f64 {
    mesh.edges()
        .map(|e| mesh.edge_length(e))
        .fold(0.0, f64::max)
}

/// A JSON report with a `warnings` key after its own keys (in their order).
#[cfg(feature = "serde")]
#[derive(serde::Serialize)]
struct WithWarnings<'a, T> {
    #[serde(flatten)]
    report: &'a T,
    warnings: Vec<WarningJson<'a>>,
}

/// A warning as JSON: `kind`, `file`, `line` or `byte`, `count`, `detail`, `message`.
#[cfg(feature = "serde")]
#[derive(serde::Serialize)]
struct WarningJson<'a> {
    #[serde(flatten)]
    warning: &'a Warning,
    message: String,
}

/// `report` (a struct serializing as a JSON object) with a `warnings` key
/// listing `warnings`, each with its `message`: the form of every
/// `chimesh … --json` object.
#[cfg(feature = "serde")]
pub fn with_warnings<'a, T: serde::Serialize>(
    report: &'a T,
    warnings: &[&'a Warning],
) -> impl serde::Serialize + 'a {
    WithWarnings {
        report,
        warnings: warnings
            .iter()
            .map(|&warning| WarningJson {
                warning,
                message: warning.to_string(),
            })
            .collect(),
    }
}
