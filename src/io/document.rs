//! The in-memory form of a mesh file: positions and faces for the mesh
//! layer, and everything else the file held, format by format.

use glam::DVec3;

use super::attributes::AttributeTable;
use super::obj::ObjData;
use super::ply::PlyExtras;
use crate::mesh::BuildError;
use crate::{FaceList, Mesh};

/// A face corner whose vertex index is out of range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BadCorner {
    pub face: usize,
    pub corner: usize,
    pub index: u32,
}

impl BadCorner {
    /// The error building a mesh of `vertices` vertices would give for this corner.
    pub fn error(self, vertices: usize) -> BuildError {
        BuildError::IndexOutOfRange {
            face: self.face,
            corner: self.corner,
            index: self.index,
            vertices,
        }
    }
}

/// What one format alone holds, kept for that format's writer (and
/// reported as dropped or converted by the others).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Extras {
    pub ply: PlyExtras,
    /// OBJ texture coordinates, normals, per-corner indices, lines, groups, materials.
    pub obj: ObjData,
}

/// A mesh file's contents. Positions alone define connectivity; the
/// attribute table keeps every other element and property with its
/// meaning, and the extras what only one format holds, so that writing
/// back loses nothing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Document {
    pub positions: Vec<DVec3>,
    pub faces: FaceList,
    /// PLY `comment` lines or OBJ `#` lines, without the marker.
    pub comments: Vec<String>,
    /// Every element and property with its declared type, meanings under
    /// their crosswalk names.
    pub attributes: AttributeTable,
    /// Each format's own extras.
    pub extras: Extras,
    /// Quirks read past (a missing `.mtl` file, trailing bytes, unknown
    /// OBJ statements, …), one per kind, in [`WarningKind`](super::WarningKind) order.
    pub warnings: Vec<super::Warning>,
}

impl Document {
    /// Positions and faces of a half-edge mesh, faces in id order.
    pub fn from_mesh(mesh: &Mesh) -> Document {
        Document {
            positions: mesh.positions().to_vec(),
            faces: mesh.to_face_list(),
            ..Document::default()
        }
    }

    /// `Mesh::from_faces(positions, faces)`.
    ///
    /// # Errors
    /// The [`BuildError`] of an empty face, an index out of range, or a mesh too large.
    pub fn to_mesh(&self) -> Result<Mesh, BuildError> {
        Mesh::from_faces(self.positions.clone(), &self.faces)
    }

    /// Every face corner referring past the last vertex, in face order.
    pub fn out_of_range_corners(&self) -> Vec<BadCorner> {
        let n = self.positions.len();
        // The common case, every corner in range, by one maximum (which
        // vectorizes) instead of a walk of every face: `convert` asks first.
        let largest = self.faces.indices().iter().copied().max();
        if largest.is_none_or(|m| (m as usize) < n) {
            return Vec::new();
        }
        self.faces
            .iter()
            .enumerate()
            .flat_map(|(face, f)| {
                f.iter().enumerate().filter(|(_, &i)| i as usize >= n).map(
                    move |(corner, &index)| BadCorner {
                        face,
                        corner,
                        index,
                    },
                )
            })
            .collect()
    }
}
