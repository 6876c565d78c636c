//! Canonical mesh text and mesh comparison for snapshot-verified pipelines.
//!
//! A mesh's canonical form does not depend on the order a tool wrote its
//! vertices and faces in, nor on which corner each face starts at:
//!
//! 1. vertices are sorted by position, compared on a key rounded to a
//!    number of significant digits (so two writers' last-bit differences do
//!    not reorder them), then on the exact position; exact duplicates are
//!    ordered by their neighbours' positions;
//! 2. faces are renumbered, each rotated to start at its smallest index
//!    (winding kept), and sorted;
//! 3. per-element properties travel with their elements.
//!
//! [`canonical_text`] prints that form; [`diff`] matches two meshes
//! element by element and says what differs. [`diff_documents`] compares two
//! read files through their [`SemanticView`]s, so that a normal, colour or
//! texture coordinate is the same whichever format carried it.

mod diff;
mod document;
mod nearest;
mod order;
mod semantic;
mod text;

pub use diff::{diff, diff_documents, DiffOptions, DiffReport, VertexMismatch};
pub use document::{document_text, mesh_text};
pub use order::{canonicalize, Canonical};
pub use semantic::{align, SemanticView};
pub use text::canonical_text;

use glam::DVec3;

use crate::FaceList;

/// Default significant digits of the vertex sort key: float32 data written
/// by different tools agrees to this many.
pub const DEFAULT_PRECISION: u32 = 9;

/// One per-element property: its name, declared type, and each element's
/// value as text (lists as space-separated values).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// The property's name as the file declares it.
    pub name: String,
    /// Its declared type (`float`, `list uchar int`, `obj rgb`, …).
    pub type_name: String,
    /// One value per element, in element order.
    pub values: Vec<String>,
}

/// What the canonical form is computed from: positions, faces, and the
/// per-vertex and per-face properties besides positions and indices.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshTable {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Faces as vertex indices.
    pub faces: FaceList,
    /// Per-vertex properties.
    pub vertex_columns: Vec<Column>,
    /// Per-face properties.
    pub face_columns: Vec<Column>,
    /// One value per face corner, aligned with `faces.indices()`; rotates
    /// with its face.
    pub corner_columns: Vec<Column>,
    /// Whole-file items that have no element order (other PLY elements,
    /// OBJ groups and materials), already in a fixed order.
    pub notes: Vec<String>,
}

#[cfg(test)]
mod tests;
