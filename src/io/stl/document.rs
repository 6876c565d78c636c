//! STL as a [`Document`]: what the reader found, landed in the attribute
//! layer under the crosswalk's names, so that every writer (STL's own too)
//! reads it back through [`Attributes::of`](crate::io::attributes::Attributes).
//!
//! - positions: the welded vertices (or the soup, `--no-weld`), declared
//!   `float` in the vertex element, as STL stores them;
//! - the facet normals: a face attribute (`nx ny nz`, `float`);
//! - face colours, when [`facet_colors`] finds a convention: `uchar`
//!   `red green blue`, or `red green blue alpha` when some facets have no
//!   colour (VisCAM's bit 15 clear): those get alpha 0, the others 255;
//! - the raw attribute field: the face property [`ATTRIBUTE`] (`ushort`),
//!   only when some facet's is not zero, so that STL → PLY → STL gives the
//!   same bytes back whatever convention they follow;
//! - solid names: the document's face groups ([`Document::groups`]), one
//!   per distinct name, when some solid has a name: OBJ writes them as
//!   `g NAME`, the ASCII STL writer as one solid per run of faces, `canon`
//!   as the `group` column (as it does OBJ's `g`);
//! - a Materialise header (whose `COLOR=` and `MATERIAL=` say how the
//!   attribute field is read): the comment [`HEADER_COMMENT`] and its 80
//!   bytes in hex, which the binary writer writes back, so that the field
//!   means the same colours when read again.

use glam::DVec3;

use super::{facet_colors, soup, weld, ColorConvention, FacetColors, Solid, StlData};
use crate::io::attributes::{
    land, Attribute, Column, Element, Property, PropertyData, PropertyKind, Scalar, Semantic,
    TypeName,
};
use crate::io::error::IoError;
use crate::io::ply::complete_table;
use crate::io::{Document, FaceGroups, ReadOptions};
use crate::FaceList;

/// The face property that keeps STL's 2-byte attribute field.
pub const ATTRIBUTE: &str = "stl_attribute";

/// How a comment keeps a Materialise header: `stl header ` and 160 hex digits.
pub const HEADER_COMMENT: &str = "stl header ";

/// Reads STL `bytes` into a document, welded unless `options.no_weld`.
///
/// # Errors
/// As [`read`](super::read); [`IoError::Invalid`] when the facets are
/// more than 32-bit vertex ids can number.
pub(crate) fn read_stl_with(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    let data = super::read(bytes, file, options)?;
    let mesh = match options.no_weld {
        true => soup(&data.corners),
        false => weld(&data.corners),
    }
    .map_err(|e| IoError::Invalid {
        file: file.to_string(),
        at: None,
        message: e.to_string(),
    })?;
    let mut faces = FaceList::with_capacity(mesh.triangles.len(), 3 * mesh.triangles.len());
    mesh.triangles.iter().for_each(|t| faces.push(t));
    let mut doc = Document {
        positions: mesh
            .positions
            .iter()
            .map(|p| DVec3::from_array(p.map(f64::from)))
            .collect(),
        faces,
        groups: solid_groups(&data.solids),
        ..Document::default()
    };
    doc.attributes = table(&doc, &data);
    if let Some(h) = data.header.filter(|_| materialise(&data)) {
        let hex: String = h.iter().map(|b| format!("{b:02x}")).collect();
        doc.comments.push(format!("{HEADER_COMMENT}{hex}"));
    }
    doc.warnings = data.warnings;
    Ok(doc)
}

fn materialise(data: &StlData) -> bool {
    facet_colors(data).is_some_and(|c| matches!(c.convention, ColorConvention::Materialise { .. }))
}

/// The header a [`HEADER_COMMENT`] keeps, if `comment` is one.
pub(super) fn header_from_comment(comment: &str) -> Option<[u8; 80]> {
    let hex = comment.strip_prefix(HEADER_COMMENT)?.as_bytes();
    if hex.len() != 160 {
        return None;
    }
    let mut h = [0; 80];
    for (i, pair) in hex.chunks(2).enumerate() {
        h[i] = u8::from_str_radix(std::str::from_utf8(pair).ok()?, 16).ok()?;
    }
    Some(h)
}

/// The solids as face groups (none when no solid has a name: a binary
/// file, or an ASCII one of `solid` alone).
fn solid_groups(solids: &[Solid]) -> FaceGroups {
    let per_face = solids.iter().flat_map(|s| {
        let name = Some(s.name.as_str()).filter(|n| !n.is_empty());
        s.facets.clone().map(move |_| name)
    });
    FaceGroups::from_names(per_face)
}

/// The table: `float` positions, the face normals, colours and attribute field.
fn table(doc: &Document, data: &StlData) -> crate::io::attributes::AttributeTable {
    let mut table = complete_table(doc).into_owned();
    if let Some(vertex) = table.elements.iter_mut().find(|e| e.holds_positions()) {
        vertex
            .properties
            .iter_mut()
            .for_each(|p| p.kind = PropertyKind::Scalar(TypeName::new(Scalar::F32)));
    }
    let Some(face) = table.elements.iter_mut().find(|e| e.holds_faces()) else {
        return table;
    };
    let axis = |k: usize| Column::F32(data.normals.iter().map(|n| n[k]).collect());
    land(
        face,
        Attribute {
            semantic: Semantic::Normal,
            channels: (0..3).map(axis).collect(),
        },
    );
    if let Some(colours) = facet_colors(data) {
        land(face, color_attribute(&colours));
    }
    if data.attributes.iter().any(|&a| a != 0) {
        push_attribute(face, data.attributes.clone());
    }
    table
}

/// RGB bytes, with an alpha channel (0: no colour) when some facet has none.
fn color_attribute(c: &FacetColors) -> Attribute {
    let channel = |k: usize| Column::U8(c.colours.iter().map(|x| x.map_or(0, |x| x[k])).collect());
    let mut channels: Vec<Column> = (0..3).map(channel).collect();
    if c.colours.iter().any(Option::is_none) {
        channels.push(Column::U8(
            c.colours
                .iter()
                .map(|x| if x.is_some() { 255 } else { 0 })
                .collect(),
        ));
    }
    Attribute {
        semantic: Semantic::Color,
        channels,
    }
}

fn push_attribute(face: &mut Element, values: Vec<u16>) {
    face.properties.push(Property {
        name: ATTRIBUTE.into(),
        kind: PropertyKind::Scalar(TypeName::new(Scalar::U16)),
        data: PropertyData::Scalar(Column::U16(values)),
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_solids_become_face_groups() {
        let solids = [
            Solid {
                name: "unit cube".into(),
                facets: 0..2,
            },
            Solid {
                name: String::new(),
                facets: 2..3,
            },
            Solid {
                name: "unit cube".into(),
                facets: 3..4,
            },
        ];
        let g = solid_groups(&solids);
        assert_eq!(g.names, ["unit cube"]);
        assert_eq!(g.of_face, [0, 0, crate::io::obj::NO_INDEX, 0]);
        assert!(solid_groups(&[Solid::default()]).is_empty());
    }
}
