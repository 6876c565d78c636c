//! Any document as STL: polygons triangulated, the document's attributes
//! read through the crosswalk ([`Attributes::of`]), everything STL cannot
//! hold named in the report.
//!
//! - facet normals: the face normals when the document has them, else
//!   computed from the corners ([`facet_normal`](super::facet_normal));
//! - the attribute field: the face property [`ATTRIBUTE`] as it was read;
//!   without it, face colours are packed as VisCAM 15-bit colours (bit 15
//!   set; an alpha of 0 means "no colour" and packs as 0);
//! - solids (ASCII only): one per run of consecutive facets in one face
//!   group ([`FaceGroups::of`]: STL's own solids, OBJ's `g`), named after
//!   it (a run in no group: a solid without a name). Binary STL has no
//!   names: its report names the groups as dropped.

use super::document::{header_from_comment, ATTRIBUTE};
use super::{write_ascii, write_binary, Solid, StlMesh};
use crate::io::attributes::{
    element_note, Attribute, AttributeTable, Attributes, Column, PropertyData, Semantic,
};
use crate::io::error::IoError;
use crate::io::{bridge, Document, FaceGroups, WriteReport};

/// VisCAM's "this facet has a colour" bit.
const VALID: u16 = 1 << 15;

/// The STL bytes of `doc` (`ascii` or binary) and what STL could not carry.
///
/// # Errors
/// [`IoError::Unrepresentable`] when the triangles are more than a binary
/// count holds, or a solid name cannot be written.
pub(crate) fn write_stl(
    doc: &Document,
    ascii: bool,
    name: &str,
) -> Result<(Vec<u8>, WriteReport), IoError> {
    let mut report = WriteReport::default();
    let triangulated;
    let doc = if doc.faces.iter().any(|f| f.len() > 3) {
        triangulated = crate::io::triangulate(doc).map_err(|source| IoError::Build {
            file: name.to_string(),
            at: None,
            source,
        })?;
        let polygons = doc.faces.iter().filter(|f| f.len() > 3).count();
        report.converted.push(format!(
            "{polygons} polygons -> triangles ({} facets in all)",
            triangulated.faces.iter().filter(|f| f.len() == 3).count()
        ));
        &triangulated
    } else {
        doc
    };
    let bridge::Tabled {
        table,
        mut dropped,
        comments,
        ..
    } = bridge::ply_table(doc, ascii);
    report
        .converted
        .extend(bridge::strips_report(doc, "STL facets", &mut dropped));
    let kept: Vec<usize> = doc
        .faces
        .iter()
        .enumerate()
        .filter(|(_, c)| c.len() == 3)
        .map(|(f, _)| f)
        .collect();
    let short = doc.faces.len() - kept.len();
    if short > 0 {
        dropped.push(format!(
            "{short} faces of fewer than three corners (STL holds triangles)"
        ));
    }
    let plan = Plan::new(&table, &kept, &mut dropped);
    let positions = positions(doc, &mut dropped);
    let triangles: Vec<[u32; 3]> = doc
        .faces
        .iter()
        .filter_map(|c| <[u32; 3]>::try_from(c).ok())
        .collect();
    let others = comments
        .iter()
        .filter(|c| header_from_comment(c).is_none())
        .count();
    if others > 0 {
        dropped.push(format!("comments ({others} lines; STL has none)"));
    }
    let solids = solids(doc, &kept, ascii, &mut dropped);
    let attributes = plan.attributes(&mut dropped);
    let header = comments.iter().find_map(|c| header_from_comment(c));
    if ascii
        && attributes
            .as_ref()
            .is_some_and(|a| a.iter().any(|&x| x != 0))
    {
        dropped.push("the facet attribute field and colours (ASCII STL has none)".into());
    }
    let mesh = StlMesh {
        positions: &positions,
        triangles: &triangles,
        normals: plan.normals.as_deref(),
        attributes: attributes.as_deref(),
        solids: &solids,
        // A Materialise header goes with the raw field it explains.
        header: header.as_ref().filter(|_| plan.raw.is_some() && !ascii),
    };
    let bytes = match ascii {
        true => write_ascii(&mesh),
        false => write_binary(&mesh),
    }
    .map_err(|e| IoError::Unrepresentable {
        file: name.to_string(),
        format: "STL",
        message: e.to_string(),
    })?;
    report.dropped = dropped;
    Ok((bytes, report))
}

/// The solids of the facets `kept` (face indices): one per run of one
/// face group, for ASCII; none for binary (naming the groups dropped) or
/// without groups.
fn solids(doc: &Document, kept: &[usize], ascii: bool, dropped: &mut Vec<String>) -> Vec<Solid> {
    let groups = FaceGroups::of(doc);
    if groups.is_empty() {
        return Vec::new();
    }
    // An OBJ's groups are named with its other states (`bridge::ply_table`).
    if !ascii && !doc.groups.is_empty() {
        dropped.push(format!(
            "{}: binary STL has no solid names; --to stl-ascii keeps them",
            groups.describe()
        ));
        return Vec::new();
    }
    if !ascii {
        return Vec::new();
    }
    let mut changed = 0;
    let solids = groups
        .runs(kept)
        .into_iter()
        .map(|(name, facets)| {
            let name = ascii_name(name.unwrap_or_default());
            changed += usize::from(matches!(name, std::borrow::Cow::Owned(_)));
            Solid {
                name: name.into_owned(),
                facets,
            }
        })
        .collect();
    if changed > 0 {
        dropped.push(format!(
            "the characters outside printable ASCII of {changed} solid name(s), written as `_` \
             (an ASCII STL is ASCII: readers such as MeshLab take other bytes for a binary file)"
        ));
    }
    solids
}

/// `name` with every character outside printable ASCII as `_`.
fn ascii_name(name: &str) -> std::borrow::Cow<'_, str> {
    if name.bytes().all(|b| (b' '..=b'~').contains(&b)) {
        return name.into();
    }
    name.chars()
        .map(|c| if (' '..='~').contains(&c) { c } else { '_' })
        .collect::<String>()
        .into()
}

/// Positions as STL's `float`, naming the precision a `double` loses.
fn positions(doc: &Document, dropped: &mut Vec<String>) -> Vec<[f32; 3]> {
    let mut rounded = 0;
    let out = doc
        .positions
        .iter()
        .map(|p| {
            let q = p.to_array().map(|x| x as f32);
            // NaN is carried as it is, not counted as rounded.
            if q.iter()
                .zip(p.to_array())
                .any(|(&a, b)| f64::from(a) != b && !b.is_nan())
            {
                rounded += 1;
            }
            q
        })
        .collect();
    if rounded > 0 {
        dropped.push(format!(
            "double precision of {rounded} vertex positions (STL holds float)"
        ));
    }
    out
}

/// What the table gives the facets kept (`kept` are their face indices).
struct Plan<'t> {
    normals: Option<Vec<[f32; 3]>>,
    raw: Option<Vec<u16>>,
    colours: Option<Attribute>,
    kept: &'t [usize],
}

impl<'t> Plan<'t> {
    fn new(table: &AttributeTable, kept: &'t [usize], dropped: &mut Vec<String>) -> Plan<'t> {
        let found = Attributes::of(table);
        for a in &found.vertex {
            dropped.push(format!(
                "vertex {}s (STL holds a normal and a colour per facet only)",
                a.semantic.name()
            ));
        }
        let attribute_note = format!("face property `{ATTRIBUTE}` (ushort)");
        dropped.extend(
            found
                .extras
                .iter()
                .filter(|e| **e != attribute_note)
                .cloned(),
        );
        for e in &table.elements {
            if !e.holds_positions() && !e.holds_faces() {
                dropped.push(element_note(e));
            }
        }
        let face = table.elements.iter().find(|e| e.holds_faces());
        let raw = face.and_then(|e| match e.property(ATTRIBUTE).map(|p| &p.data) {
            Some(PropertyData::Scalar(Column::U16(v))) => {
                Some(kept.iter().map(|&f| v[f]).collect())
            }
            _ => None,
        });
        if let Some(t) = found.face(Semantic::Texcoord) {
            dropped.push(format!("face {}s", t.semantic.name()));
        }
        let normals = found.face(Semantic::Normal).map(|n| {
            kept.iter()
                .map(|&f| [0, 1, 2].map(|k| n.channels[k].get_f64(f) as f32))
                .collect()
        });
        Plan {
            normals,
            raw,
            colours: found.face(Semantic::Color).cloned(),
            kept,
        }
    }

    /// The attribute field: as read, else packed colours, else none.
    fn attributes(&self, dropped: &mut Vec<String>) -> Option<Vec<u16>> {
        if self.raw.is_some() {
            return self.raw.clone();
        }
        let colours = self.colours.as_ref()?;
        let mut coarse = 0;
        let packed = self
            .kept
            .iter()
            .map(|&f| {
                let (a, exact) = viscam(colours, f);
                coarse += usize::from(!exact);
                a
            })
            .collect();
        if coarse > 0 {
            dropped.push(format!(
                "colour precision beyond 5 bits a channel ({coarse} facets; STL's colours are 15-bit)"
            ));
        }
        Some(packed)
    }
}

/// Face `f`'s colour as VisCAM bits (red high), and whether the 5-bit
/// channels give the colour back exactly.
fn viscam(colours: &Attribute, f: usize) -> (u16, bool) {
    let byte = |k: usize| (colours.unit(k, f).clamp(0.0, 1.0) * 255.0).round() as u8;
    if colours.channels.len() == 4 && byte(3) == 0 {
        return (0, true);
    }
    let [r, g, b] = [0, 1, 2].map(byte);
    let five = |c: u8| u16::from(c >> 3);
    let exact = [r, g, b]
        .iter()
        .all(|&c| (c >> 3) << 3 | (c >> 3) >> 2 == c);
    (VALID | five(r) << 10 | five(g) << 5 | five(b), exact)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viscam_packing_is_exact_for_widened_five_bit_channels() {
        let rgb = |r: u8, g: u8, b: u8| Attribute {
            semantic: Semantic::Color,
            channels: vec![
                Column::U8(vec![r]),
                Column::U8(vec![g]),
                Column::U8(vec![b]),
            ],
        };
        assert_eq!(viscam(&rgb(255, 0, 132), 0), (VALID | 31 << 10 | 16, true));
        assert!(!viscam(&rgb(200, 0, 0), 0).1);
        let mut none = rgb(255, 255, 255);
        none.channels.push(Column::U8(vec![0]));
        assert_eq!(viscam(&none, 0), (0, true));
    }

    #[test]
    fn solid_names_are_written_in_printable_ascii() {
        assert!(matches!(
            ascii_name("four sides"),
            std::borrow::Cow::Borrowed("four sides")
        ));
        assert_eq!(ascii_name("caf\u{e9}\tbar"), "caf__bar");
        assert_eq!(ascii_name("caf\u{fffd}"), "caf_");
    }
}
