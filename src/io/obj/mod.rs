//! Wavefront OBJ: what only OBJ holds (groups, materials, lines, …), and
//! its reader and writer. Texture coordinates and normals are per corner,
//! so a UV seam never changes the topology: positions alone define
//! connectivity. They are the face element's per-corner `texcoord` and
//! `normal` ([`CornerPool`](super::attributes::CornerPool)), as every
//! format's per-corner data is.

mod mtl;
mod read;
mod write;

use super::attributes::{as_written, full_scale, scalar_group, Column, Semantic};
use super::Document;
use crate::FaceList;

pub(crate) use mtl::diffuse_maps;
#[cfg(test)]
pub(crate) use read::read_obj;
pub(crate) use read::{locate_statement, read_obj_with};
pub(crate) use write::write_obj;

pub use super::attributes::NO_INDEX;

/// The `o`, `g`, `s` and `usemtl` settings in force for a face or line,
/// each the statement's text as written (`None` before the first one).
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct ObjState {
    /// The last `o` statement's text.
    pub object: Option<String>,
    /// The last `g` statement's text.
    pub group: Option<String>,
    /// The last `s` statement's text.
    pub smoothing: Option<String>,
    /// The last `usemtl` statement's text.
    pub material: Option<String>,
}

/// OBJ data besides positions, face corners and what the attribute table
/// holds (a `v` line's `w` is the vertex property `w`, as 4OFF's; its
/// colour the vertex colour; `vt` and `vn` the face element's per-corner
/// `texcoord` and `normal`). Every per-vertex or per-point array is empty
/// when the file gave no such value at all, and otherwise runs parallel to
/// positions (or to the lines' points).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjData {
    /// Per vertex, whether its `v` line had a colour (`v x y z r g b
    /// [a]`); empty when no line had one. The colours themselves are the
    /// vertex element's `red green blue [alpha]` in the attribute table
    /// (black, alpha 1, on plain lines); this says which lines were plain,
    /// for `canon` and the OBJ writer.
    pub colored: Vec<bool>,
    /// Per `vt` line, how many numbers it gave (1 to 3), when the lines
    /// differ; empty when each gave as many as the per-corner `texcoord`
    /// pool has channels (the longest line's count).
    pub texcoord_dims: Vec<u8>,
    /// `l` polylines, as position indices.
    pub lines: FaceList,
    /// Per polyline point: index into the per-corner `texcoord` pool, or [`NO_INDEX`].
    pub line_texcoords: Vec<u32>,
    /// `p` statements, as position indices.
    pub points: FaceList,
    /// Distinct states; `face_states` and `line_states` index it.
    pub states: Vec<ObjState>,
    /// Per face: index into `states`.
    pub face_states: Vec<u32>,
    /// Per polyline: index into `states`.
    pub line_states: Vec<u32>,
    /// Comments a writer adds after the document's own (`# …` at the top):
    /// a PLY's `obj_info` lines. The OBJ reader leaves this empty.
    pub comments: Vec<String>,
    /// `mtllib` arguments, in order.
    pub mtllibs: Vec<String>,
    /// `(material, texture image)` from the `map_Kd` lines of the `mtllib`
    /// files found beside the OBJ (filled by `io::read`, not by the parser).
    pub textures: Vec<(String, String)>,
    /// Other recognised OBJ statements (free-form geometry and the like), verbatim.
    pub other: Vec<String>,
    /// `o`, `g`, `s` and `usemtl` statements replaced by another of their
    /// kind before any face used them (an object with no faces), verbatim,
    /// each with the number of faces before it: the writer puts them back
    /// there.
    pub unused_states: Vec<(u32, String)>,
    /// `o`, `g`, `s` and `usemtl` statements after the last `f` or `l`,
    /// verbatim: they set a state no face or line has, and the writer puts
    /// them after its last face or line.
    pub trailing: Vec<String>,
}

impl ObjData {
    /// True when nothing beyond positions and faces is stored.
    pub fn is_empty(&self) -> bool {
        self.colored.is_empty()
            && self.texcoord_dims.is_empty()
            && self.lines.is_empty()
            && self.points.is_empty()
            && self.face_states.is_empty()
            && self.line_states.is_empty()
            && self.comments.is_empty()
            && self.mtllibs.is_empty()
            && self.textures.is_empty()
            && self.other.is_empty()
            && self.unused_states.is_empty()
            && self.trailing.is_empty()
    }
}

/// A document's vertex colours as OBJ's `v x y z r g b [a]` holds them:
/// the vertex element's colour group (RGBA before RGB), each value read
/// as the fraction it stands for, and which vertices have one.
pub(crate) struct VertexColors<'a> {
    /// The group's PLY names (`red green blue [alpha]`).
    pub names: &'static [&'static str],
    pub channels: Vec<&'a Column>,
    /// [`ObjData::colored`]: empty when every vertex has its colour.
    colored: &'a [bool],
}

impl<'a> VertexColors<'a> {
    pub(crate) fn of(doc: &'a Document) -> Option<Self> {
        let vertex = doc.attributes.vertex()?;
        let (names, channels) = Semantic::Color
            .row()
            .ply
            .iter()
            .find_map(|g| scalar_group(vertex, g).map(|c| (*g, c)))?;
        Some(Self {
            names,
            channels,
            colored: &doc.extras.obj.colored,
        })
    }

    /// Whether vertex `i` has a colour (a plain `v` line has none).
    pub(crate) fn has(&self, i: usize) -> bool {
        let marked = self.colored.get(i).copied();
        marked.unwrap_or(self.colored.is_empty()) && self.channels.iter().all(|c| i < c.len())
    }

    /// Channel `k` of vertex `i` as the fraction an OBJ line holds: k/255
    /// for `uchar`, the value of a `float`'s shortest digits, a `double`.
    pub(crate) fn fraction(&self, k: usize, i: usize) -> f64 {
        let c = self.channels[k];
        let s = c.scalar();
        as_written(c.get_f64(i), s) / full_scale(s)
    }
}
