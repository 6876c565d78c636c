//! chimesh: a half-edge topology engine with file interchange.
//!
//! Layers, each using only those below it (see `ARCHITECTURE.md`):
//!
//! - [`surface`]: the meshed square glued into cylinder, Möbius band, torus,
//!   Klein bottle, RP² and sphere, and their embeddings in R³;
//! - [`front`] (the advancing-front mesher), [`io`] (PLY/OBJ), [`topology`]
//!   (χ, orientability, homology), [`render`] (SVG);
//! - [`mesh`] (the half-edge structure) and [`geom`] (exact predicates).
//!
//! The library never prints; the `chimesh` binary does.

pub mod canon;
pub mod front;
pub mod geom;
mod huge;
pub mod io;
pub mod memory;
pub mod mesh;
pub mod render;
pub mod surface;
pub mod topology;

pub use glam;
pub use mesh::{EdgeId, FaceId, FaceList, HalfEdgeId, Mesh, VertexId};
