//! `chimesh info --json`'s object, built by the library so that the binary
//! and the Python package (`python/`) give exactly the same keys.

#[cfg(feature = "serde")]
use crate::io::Warning;
use crate::topology::generators::{Generators, GeneratorsJson};
use crate::topology::{self, TopologyReport};
use crate::Mesh;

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
