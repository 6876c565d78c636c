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
    /// The face.
    pub face: usize,
    /// The corner in it.
    pub corner: usize,
    /// The out-of-range vertex index.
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
    /// What PLY alone holds: `obj_info`, decoded strips' bookkeeping.
    pub ply: PlyExtras,
    /// What OBJ alone holds: lines, groups, materials, `vt` dimensions.
    pub obj: ObjData,
}

/// A mesh file's contents. Positions alone define connectivity; the
/// attribute table keeps every other element and property with its
/// meaning, and the extras what only one format holds, so that writing
/// back loses nothing.
///
/// ```
/// use chimesh::io::{self, Format};
///
/// // An OBJ quad with a texture coordinate per corner.
/// let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n\
///             vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";
/// let doc = io::read_bytes(text.as_bytes(), "quad.obj", None)?;
/// assert_eq!((doc.positions.len(), doc.faces.len()), (4, 1));
/// let uv = doc.attributes.corner(io::attributes::Semantic::Texcoord).unwrap();
/// assert_eq!(uv.len(), 4);
///
/// // The mesh sees positions and faces only; the document keeps the rest.
/// let mesh = doc.to_mesh()?;
/// assert_eq!(mesh.n_faces(), 1);
/// let dir = tempfile::tempdir()?;
/// let report = io::write(&dir.path().join("quad.ply"), &doc, Format::PlyAscii)?;
/// assert!(report.dropped.is_empty(), "{:?}", report.dropped);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Document {
    /// Vertex positions (f64 whatever the file stored).
    pub positions: Vec<DVec3>,
    /// Faces as corner lists into `positions`.
    pub faces: FaceList,
    /// PLY `comment` lines or OBJ `#` lines, without the marker.
    pub comments: Vec<String>,
    /// Every element and property with its declared type, meanings under
    /// their crosswalk names.
    pub attributes: AttributeTable,
    /// Named face groups of a format without OBJ's state table (STL's
    /// solids); an OBJ file's `g` stays in its states.
    /// [`FaceGroups::of`](super::FaceGroups::of) reads either.
    pub groups: super::FaceGroups,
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
