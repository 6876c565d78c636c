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
//! - solid names: [comments](SOLID_COMMENT) `stl solid A..B NAME`, one per
//!   named solid, with its facet range. The document's only group store is
//!   OBJ's state table, which drives the OBJ writer; comments survive PLY,
//!   OBJ and OFF, and the STL writer turns them back into solids when they
//!   still cover its facets;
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
use crate::io::{Document, ReadOptions};
use crate::FaceList;

/// The face property that keeps STL's 2-byte attribute field.
pub const ATTRIBUTE: &str = "stl_attribute";

/// How a comment names a solid: `stl solid 0..12 unit cube`.
pub const SOLID_COMMENT: &str = "stl solid ";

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
        comments: solid_comments(&data.solids),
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

/// A comment per named solid (an unnamed single solid needs none).
fn solid_comments(solids: &[Solid]) -> Vec<String> {
    if solids.iter().all(|s| s.name.is_empty()) {
        return Vec::new();
    }
    solids
        .iter()
        .map(|s| {
            format!(
                "{SOLID_COMMENT}{}..{} {}",
                s.facets.start, s.facets.end, s.name
            )
        })
        .collect()
}

/// The solids the comments of a document with `facets` triangles name,
/// when they cover all of them in order; `None` otherwise (and when none
/// is named). The second value counts the other comments.
pub(super) fn solids_from_comments(
    comments: &[String],
    facets: usize,
) -> (Option<Vec<Solid>>, usize) {
    let mut solids = Vec::new();
    let mut others = 0;
    let mut covered = true;
    for c in comments {
        let Some(rest) = c.strip_prefix(SOLID_COMMENT) else {
            others += usize::from(header_from_comment(c).is_none());
            continue;
        };
        match parse_solid(rest) {
            Some(s) if s.facets.start == solids.last().map_or(0, |p: &Solid| p.facets.end) => {
                solids.push(s)
            }
            _ => covered = false,
        }
    }
    let complete = covered
        && solids
            .last()
            .is_some_and(|s| s.facets.end as usize == facets);
    (complete.then_some(solids), others)
}

/// `A..B NAME`.
fn parse_solid(text: &str) -> Option<Solid> {
    let (range, name) = text.split_once(' ').unwrap_or((text, ""));
    let (a, b) = range.split_once("..")?;
    let (start, end) = (a.parse().ok()?, b.parse().ok()?);
    (start <= end).then(|| Solid {
        name: name.to_string(),
        facets: start..end,
    })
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
    fn solid_comments_read_back_only_when_they_cover_the_facets() {
        let solids = vec![
            Solid {
                name: "unit cube".into(),
                facets: 0..12,
            },
            Solid {
                name: String::new(),
                facets: 12..16,
            },
        ];
        let mut comments = solid_comments(&solids);
        assert_eq!(comments, ["stl solid 0..12 unit cube", "stl solid 12..16 "]);
        comments.push("made by hand".into());
        assert_eq!(
            solids_from_comments(&comments, 16),
            (Some(solids.clone()), 1)
        );
        assert_eq!(solids_from_comments(&comments, 17).0, None);
        comments.swap(0, 1);
        assert_eq!(solids_from_comments(&comments, 16).0, None);
        assert!(solid_comments(&[Solid::default()]).is_empty());
        assert_eq!(parse_solid("5..3 x"), None);
    }
}
