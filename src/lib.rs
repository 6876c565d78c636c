//! chimesh: a half-edge topology engine with file interchange.
//!
//! Read a mesh file (PLY, OBJ, OFF, STL, gzipped or not), ask for its
//! topology (χ, components, boundary, orientability, genus, homology over
//! Z with torsion), mesh planar domains with an advancing front, glue
//! surfaces by identification, write any of them back, and compare results
//! through a canonical text that does not depend on element order.
//!
//! # Quick start
//!
//! The crate root has one call per job; each returns [`Result`]`<_, `[`Error`]`>`.
//!
//! ```
//! use chimesh::SurfaceKind;
//!
//! // Read a file: the mesh, and the quirks the reader tolerated.
//! let torus = chimesh::read_mesh(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/topology/torus.ply"))?;
//! assert!(torus.warnings.is_empty());
//!
//! // Its topology: counts, orientability, the surface's name, homology.
//! let report = chimesh::topology_report(&torus.mesh);
//! assert_eq!(report.euler_characteristic, 0);
//! assert_eq!(report.genus, Some(1));
//! assert_eq!(report.homology_z, ["Z", "Z^2", "Z"]);
//!
//! // Glue the meshed unit square into a Klein bottle; H₁ has torsion.
//! let klein = chimesh::glue(SurfaceKind::Klein, 0.1)?;
//! let h = chimesh::homology(&klein)?;
//! assert_eq!(h.to_strings(), ["Z", "Z + Z/2", "0"]);
//!
//! // Write it (the format from the extension) and read it back.
//! let dir = tempfile::tempdir()?;
//! let path = dir.path().join("klein.obj");
//! let written = chimesh::write_mesh(&klein, &path)?;
//! assert!(written.dropped.is_empty());
//! let back = chimesh::read_mesh(&path)?;
//!
//! // The canonical text ignores the order elements were written in: a
//! // snapshot of it (with insta, say) tests the result, not the order.
//! assert_eq!(chimesh::canonical_text(&back.mesh), chimesh::canonical_text(&klein));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The modules take more options than the one-call API: [`io::read_with`]
//! keeps every attribute of a file in an [`io::Document`],
//! [`front::mesh_polygon`] gives quality figures and the step log,
//! [`surface::build`] the square, classes and corner repairs.
//!
//! # Layers
//!
//! Each uses only those below it (`ARCHITECTURE.md` has the details):
//!
//! - [`surface`]: the meshed square glued into cylinder, Möbius band, torus,
//!   Klein bottle, RP² and sphere, and polygon words; embeddings in R³.
//!   [`canon`]: canonical mesh text and diff;
//! - [`front`] (the advancing-front mesher), [`io`] (PLY, OBJ, OFF, STL),
//!   [`topology`] (χ, orientability, homology), [`render`] (SVG);
//! - [`mesh`] (the half-edge structure), [`geom`] (exact predicates),
//!   [`memory`] (what the process may still allocate).
//!
//! # Features
//!
//! - `cli` (default): the `chimesh` binary and its dependencies (clap,
//!   indicatif, serde_json); turns on `serde`. A library user can depend on
//!   chimesh with `default-features = false`.
//! - `serde`: `serde::Serialize` for the reports (topology, quality, diff,
//!   warnings, step records).
//!
//! The library never prints; the `chimesh` binary does.

#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

mod api;
pub mod canon;
mod error;
pub mod front;
pub mod geom;
mod huge;
pub mod io;
pub mod memory;
pub mod mesh;
pub mod render;
pub mod surface;
pub mod topology;

pub use api::{
    canonical_text, glue, glue_word, homology, mesh_domain, mesh_file, read_mesh, read_mesh_with,
    topology_report, write_mesh, MeshedFile, ReadMesh,
};
// `chimesh info --json`'s object, shared by the binary and the Python package.
#[cfg(feature = "serde")]
pub use api::with_warnings;
pub use api::{
    info, info_generators, info_triangles, mesh_diameter, pslg_document, GeneratorsError, Info,
};
pub use error::Error;
pub use front::Domain;
pub use glam;
pub use io::{ReadOptions, Warning, WriteReport};
pub use mesh::{EdgeId, FaceId, FaceList, HalfEdgeId, Mesh, VertexId};
pub use surface::SurfaceKind;
pub use topology::{Homology, TopologyReport};

/// The README's Rust examples, run as doc tests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
