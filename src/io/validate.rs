//! [`Document::check`]: whether a document's parts agree with each other —
//! every index within what it indexes, every per-vertex, per-corner and
//! per-element array as long as what it runs parallel to. Every writer
//! calls it first, so that chimesh never writes a file its own reader
//! refuses (or one that misreads silently elsewhere); `canon` can call it
//! before trusting a document built in memory.

use super::attributes::{CornerPool, Element, PropertyData, PropertyKind, Semantic};
use super::obj::{ObjData, NO_INDEX};
use super::Document;
use crate::FaceList;

/// What an index refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Referent {
    /// A position.
    Vertex,
    /// An entry of the per-corner texture-coordinate pool (OBJ `vt`).
    TexCoord,
    /// An entry of the per-corner normal pool (OBJ `vn`).
    Normal,
}

impl Referent {
    fn singular(self) -> &'static str {
        match self {
            Referent::Vertex => "vertex",
            Referent::TexCoord => "texture coordinate",
            Referent::Normal => "normal",
        }
    }

    fn plural(self) -> &'static str {
        match self {
            Referent::Vertex => "vertices",
            Referent::TexCoord => "texture coordinates",
            Referent::Normal => "normals",
        }
    }
}

/// The first inconsistency [`Document::check`] finds. Items and corners
/// count from 0, as everywhere in the library.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DocumentError {
    /// Corner `corner` of face, line or point statement `item` (`owner`)
    /// refers past the end of what it indexes.
    #[error(
        "{owner} {item} corner {corner} refers to {} {index}, but there are only {count} {}",
        .what.singular(),
        .what.plural()
    )]
    Reference {
        /// What the corner belongs to (`face`, `line`, `point`).
        owner: &'static str,
        /// Its index.
        item: usize,
        /// The corner in it.
        corner: usize,
        /// What the index refers to.
        what: Referent,
        /// The index.
        index: u32,
        /// How many there are.
        count: usize,
    },
    /// A face or line whose OBJ state index is past [`ObjData::states`](super::obj::ObjData::states).
    #[error("{owner} {item} has state {index}, but there are only {count} states")]
    State {
        /// What holds it (`face`, `line`).
        owner: &'static str,
        /// Its index.
        item: usize,
        /// The state index.
        index: u32,
        /// How many states there are.
        count: usize,
    },
    /// A face whose group index is past [`FaceGroups::names`](super::FaceGroups::names).
    #[error("face {face} is in group {index}, but there are only {count} groups")]
    Group {
        /// The face.
        face: usize,
        /// The group index.
        index: u32,
        /// How many groups there are.
        count: usize,
    },
    /// An array that runs parallel to others has the wrong length.
    #[error("{what} has {len} entries for {expected} {of}")]
    Length {
        /// What the array holds.
        what: String,
        /// Its length.
        len: usize,
        /// The length it should have.
        expected: usize,
        /// What it runs parallel to.
        of: &'static str,
    },
    /// An OBJ texture coordinate with no or more than three coordinates.
    #[error("texture coordinate {index} has {dims} coordinates (1 to 3 allowed)")]
    TexCoordDims {
        /// The texture coordinate.
        index: usize,
        /// Its coordinates.
        dims: u8,
    },
    /// A PLY property whose data disagrees with its element or its declaration.
    #[error("{element} property `{property}` {problem}")]
    Ply {
        /// The element.
        element: String,
        /// The property.
        property: String,
        /// What is wrong.
        problem: String,
    },
}

impl Document {
    /// Checks that the document's parts agree: face, line and point corners
    /// name existing vertices; OBJ texture-coordinate, normal and state
    /// indices exist; per-vertex and per-corner OBJ arrays and PLY columns
    /// have one entry per vertex, corner or element; PLY lists and
    /// declarations match their data. A document read from a file passes
    /// unless it has an out-of-range face index (which the readers keep,
    /// so that `check` can report it). Linear in the document's size.
    ///
    /// # Errors
    /// The first [`DocumentError`] found.
    pub fn check(&self) -> Result<(), DocumentError> {
        let n = self.positions.len();
        references(
            "face",
            &self.faces,
            self.faces.indices(),
            Referent::Vertex,
            n,
        )?;
        let groups = &self.groups;
        if !groups.of_face.is_empty() && groups.of_face.len() != self.faces.len() {
            return Err(DocumentError::Length {
                what: "face groups".into(),
                len: groups.of_face.len(),
                expected: self.faces.len(),
                of: "faces",
            });
        }
        let bad_group = |&g: &u32| g != NO_INDEX && g as usize >= groups.names.len();
        if let Some(face) = groups.of_face.iter().position(bad_group) {
            return Err(DocumentError::Group {
                face,
                index: groups.of_face[face],
                count: groups.names.len(),
            });
        }
        let texcoords = self.attributes.corner(Semantic::Texcoord);
        check_obj(&self.extras.obj, &self.faces, n, texcoords)?;
        self.attributes
            .elements
            .iter()
            .try_for_each(|e| check_element(self, e))
    }
}

fn check_obj(
    obj: &ObjData,
    faces: &FaceList,
    n: usize,
    texcoords: Option<&CornerPool>,
) -> Result<(), DocumentError> {
    let n_texcoords = texcoords.map_or(0, CornerPool::len);
    let parallel: [(&str, usize, usize, &'static str); 5] = [
        ("obj vertex colour marks", obj.colored.len(), n, "vertices"),
        (
            "obj texture coordinate dimensions",
            obj.texcoord_dims.len(),
            n_texcoords,
            "texture coordinates",
        ),
        (
            "obj line texture coordinates",
            obj.line_texcoords.len(),
            obj.lines.n_corners(),
            "line points",
        ),
        (
            "obj face states",
            obj.face_states.len(),
            faces.len(),
            "faces",
        ),
        (
            "obj line states",
            obj.line_states.len(),
            obj.lines.len(),
            "lines",
        ),
    ];
    for (what, len, expected, of) in parallel {
        if len != 0 && len != expected {
            return Err(DocumentError::Length {
                what: what.into(),
                len,
                expected,
                of,
            });
        }
    }
    if let Some((index, &dims)) = obj
        .texcoord_dims
        .iter()
        .enumerate()
        .find(|(_, &d)| !(1..=3).contains(&d))
    {
        return Err(DocumentError::TexCoordDims { index, dims });
    }
    let (t, v) = (Referent::TexCoord, Referent::Vertex);
    references("line", &obj.lines, obj.lines.indices(), v, n)?;
    references("line", &obj.lines, &obj.line_texcoords, t, n_texcoords)?;
    references("point", &obj.points, obj.points.indices(), v, n)?;
    states("face", &obj.face_states, obj.states.len())?;
    states("line", &obj.line_states, obj.states.len())
}

/// The first of `refs` (one per corner of `list`) that is `count` or more.
/// Texture-coordinate and normal references may be [`NO_INDEX`] (none);
/// vertex references may not (a PLY index -1 reads as `NO_INDEX`).
fn references(
    owner: &'static str,
    list: &FaceList,
    refs: &[u32],
    what: Referent,
    count: usize,
) -> Result<(), DocumentError> {
    let optional = what != Referent::Vertex;
    let bad = |r: u32| r as usize >= count && !(optional && r == NO_INDEX);
    // Writers call this on every write: a branch-free pass over millions of
    // corners first (it vectorises), the search only when something is wrong.
    if !refs.iter().fold(false, |any, &r| any | bad(r)) {
        return Ok(());
    }
    let Some(at) = refs.iter().position(|&r| bad(r)) else {
        return Ok(());
    };
    let item = list.offsets().partition_point(|&o| o as usize <= at) - 1;
    Err(DocumentError::Reference {
        owner,
        item,
        corner: at - list.offsets()[item] as usize,
        what,
        index: refs[at],
        count,
    })
}

fn states(owner: &'static str, ids: &[u32], count: usize) -> Result<(), DocumentError> {
    match ids.iter().position(|&s| s as usize >= count) {
        Some(item) => Err(DocumentError::State {
            owner,
            item,
            index: ids[item],
            count,
        }),
        None => Ok(()),
    }
}

/// Every column has one entry per record, every list's offsets run from 0
/// to its values' end without going back, and data matches its declared kind.
pub(crate) fn check_element(doc: &Document, e: &Element) -> Result<(), DocumentError> {
    let (n, of) = if e.holds_positions() {
        (doc.positions.len(), "vertices")
    } else if e.holds_faces() {
        (doc.faces.len(), "faces")
    } else {
        (e.count, "elements")
    };
    for p in &e.properties {
        let problem = match (&p.data, p.kind) {
            (PropertyData::Scalar(c), PropertyKind::Scalar(_)) if c.len() != n => {
                Some(format!("has {} values for {n} {of}", c.len()))
            }
            (PropertyData::Position(a), PropertyKind::Scalar(_)) if *a > 2 => {
                Some(format!("is position axis {a} (0, 1 or 2 allowed)"))
            }
            (PropertyData::List { offsets, values }, PropertyKind::List { .. }) => {
                list_problem(offsets, values.len(), n, of)
            }
            (PropertyData::Corner(pool), PropertyKind::List { .. }) => {
                check_pool(doc, &p.name, pool)?;
                None
            }
            (PropertyData::Scalar(_) | PropertyData::Position(_), PropertyKind::Scalar(_))
            | (PropertyData::FaceIndices, PropertyKind::List { .. }) => None,
            _ => Some("holds data that does not match its declared kind".into()),
        };
        if let Some(problem) = problem {
            return Err(DocumentError::Ply {
                element: e.name.clone(),
                property: p.name.clone(),
                problem,
            });
        }
    }
    Ok(())
}

/// A per-corner pool's channels are as long as each other, its index has
/// one entry per face corner (or none), and each entry is in the pool.
fn check_pool(doc: &Document, name: &str, pool: &CornerPool) -> Result<(), DocumentError> {
    let corners = doc.faces.n_corners();
    let lens = pool.pool.iter().map(|c| c.len());
    let parallel = [(pool.index.len(), corners, "face corners")]
        .into_iter()
        .chain(lens.map(|len| (len, pool.len(), "pool entries")));
    for (len, expected, of) in parallel {
        if len != 0 && len != expected {
            return Err(DocumentError::Length {
                what: format!("per-corner `{name}`"),
                len,
                expected,
                of,
            });
        }
    }
    let what = match name {
        n if n == Semantic::Normal.name() => Referent::Normal,
        _ => Referent::TexCoord,
    };
    references("face", &doc.faces, &pool.index, what, pool.len())
}

fn list_problem(offsets: &[u32], values: usize, n: usize, of: &str) -> Option<String> {
    if offsets.len() != n + 1 {
        return Some(format!(
            "has {} lists for {n} {of}",
            offsets.len().saturating_sub(1)
        ));
    }
    let ordered = offsets.first() == Some(&0) && offsets.windows(2).all(|w| w[0] <= w[1]);
    if !ordered || offsets.last().map(|&o| o as usize) != Some(values) {
        return Some(format!(
            "has list offsets that do not run from 0 to its {values} values in order"
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::attributes::{Column, Property, Scalar, TypeName};
    use glam::DVec3;

    fn triangle() -> Document {
        let mut faces = FaceList::new();
        faces.push(&[0, 1, 2]);
        Document {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            faces,
            ..Document::default()
        }
    }

    #[test]
    fn lines_points_and_states_are_checked() {
        let mut d = triangle();
        d.extras.obj.lines.push(&[0, 3]);
        assert_eq!(
            d.check().unwrap_err().to_string(),
            "line 0 corner 1 refers to vertex 3, but there are only 3 vertices"
        );
        let mut d = triangle();
        d.extras.obj.face_states = vec![1];
        d.extras.obj.states = vec![Default::default()];
        assert_eq!(
            d.check().unwrap_err().to_string(),
            "face 0 has state 1, but there are only 1 states"
        );
    }

    #[test]
    fn ply_lists_must_cover_their_values() {
        let mut d = triangle();
        d.attributes.elements.push(Element {
            name: "thing".into(),
            count: 1,
            properties: vec![Property {
                name: "l".into(),
                kind: PropertyKind::List {
                    count: TypeName::new(Scalar::U8),
                    item: TypeName::new(Scalar::U8),
                },
                data: PropertyData::List {
                    offsets: vec![0, 3],
                    values: Column::U8(vec![1, 2]),
                },
            }],
        });
        assert_eq!(
            d.check().unwrap_err(),
            DocumentError::Ply {
                element: "thing".into(),
                property: "l".into(),
                problem: "has list offsets that do not run from 0 to its 2 values in order".into()
            }
        );
    }
}
