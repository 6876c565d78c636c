//! The format-neutral attribute layer: the one typed store every reader
//! fills and every writer reads (`table.rs`), and the one crosswalk table
//! of what each column *means* and where each format keeps that meaning
//! (`crosswalk.rs`).
//!
//! A document's attributes live in one [`AttributeTable`]: elements
//! (`vertex`, `face`, and any other a file declares, such as PLY's `edge`)
//! of named properties whose columns keep their declared scalar type, so a
//! `uchar` colour stays a byte and a `float` stays an f32. Every meaning is
//! stored under the first PLY names of its [`CROSSWALK`] row, whichever
//! format the file was: PLY fills the table natively, OFF and STL land
//! their colours, normals and texture coordinates there (`land`), and
//! [`Attributes::of`] reads any table back as semantic attributes for a
//! writer of a format without properties of its own. `canon`'s diff
//! compares through the same rows. What belongs to one format only (PLY's
//! `obj_info` and strips, OBJ's groups and statements) is that format's
//! extras, beside the table in [`Document::extras`](super::Document).
//!
//! OBJ's `v x y z w` is the vertex property `w`, as 4OFF's, and its
//! `v … r g b [a]` colours the vertex `red green blue [alpha]` (the OBJ
//! extras mark the plain lines). Per-corner data is a face property whose
//! data is a [`CornerPool`] (a pool of typed values and one index per
//! face corner), under its meaning's name (`texcoord`, `normal`): OBJ's
//! `vt` and `vn` fill it; MeshLab's per-corner `texcoord` list and
//! per-vertex values are read as one ([`CornerPool::from_corner_list`],
//! [`CornerPool::per_vertex`]) wherever a writer or `canon` needs corners.
//! The bridge (`io/bridge.rs`) is then policy only: where each target
//! keeps a pool (OBJ as is; PLY per vertex where every corner of a vertex
//! agrees, else as MeshLab's list; OFF and STL not at all), and what it
//! drops.

mod column;
mod crosswalk;
mod table;

pub(crate) use column::{as_written, each_column};
pub use column::{Column, Scalar, TypeName};
pub(crate) use crosswalk::{describe, element_note, land, scalar_group};
pub use crosswalk::{full_scale, Attribute, Attributes, Carries, Family, Row, Semantic, CROSSWALK};
pub use table::{
    AttributeTable, CornerPool, Element, Property, PropertyData, PropertyKind, NO_INDEX,
};
