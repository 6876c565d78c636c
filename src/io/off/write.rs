//! The OFF writer: any document's attributes, read through the crosswalk
//! ([`Attributes::of`]), as the header variant that holds them
//! (`[ST][C][N][4]OFF`), per-face colours after each face's indices.
//! Deterministic; floats are shortest round-trip (an f32's digits for
//! `float` data), `uchar` colours whole numbers 0–255.

use super::Header;
use crate::io::attributes::{
    element_note, Attribute, AttributeTable, Attributes, Column, Element, PropertyData,
    PropertyKind, Scalar, Semantic,
};
use crate::io::error::IoError;
use crate::io::{bridge, number, Document, WriteReport};

/// What the document's table gives an OFF file.
struct Plan<'t> {
    header: Header,
    normal: Option<&'t Attribute>,
    color: Option<Channels<'t>>,
    texcoord: Option<&'t Attribute>,
    w: Option<&'t Column>,
    face_color: Option<Channels<'t>>,
    f32_positions: bool,
}

/// A colour attribute and how its values are written.
struct Channels<'t> {
    attribute: &'t Attribute,
    /// Whole numbers 0–255; otherwise fractions of full intensity.
    bytes: bool,
}

impl<'t> Channels<'t> {
    /// `uchar` colours are written as bytes, unless every value is 0 or 1:
    /// Geomview (and chimesh) read whole numbers no greater than 1 as
    /// fractions, so those are written as fractions too.
    fn of(attribute: &'t Attribute, what: &str, converted: &mut Vec<String>) -> Channels<'t> {
        let u8s = attribute.channels.iter().all(|c| c.scalar() == Scalar::U8);
        let above_one = attribute
            .channels
            .iter()
            .any(|c| (0..c.len()).any(|i| c.get_f64(i) > 1.0));
        if u8s && !above_one && !attribute.channels[0].is_empty() {
            converted.push(format!(
                "{what} (uchar, all 0 or 1) -> fractions 0–1 (OFF reads whole numbers up to 1 as fractions)"
            ));
        }
        Channels {
            attribute,
            bytes: u8s && above_one,
        }
    }

    fn write(&self, out: &mut Vec<u8>, i: usize) {
        for k in 0..self.attribute.channels.len() {
            out.push(b' ');
            if self.bytes {
                let x = self.attribute.channels[k].get_f64(i) as u8;
                out.extend_from_slice(itoa::Buffer::new().format(x).as_bytes());
            } else {
                let c = &self.attribute.channels[k];
                number::write_shortest(out, self.attribute.unit(k, i), c.scalar() == Scalar::F32);
            }
        }
    }
}

/// The OFF bytes of `doc` and what OFF could not carry.
///
/// # Errors
/// [`IoError::Unrepresentable`] for a position that is not finite (OFF
/// readers, chimesh's too, refuse them).
pub(crate) fn write_off(doc: &Document, name: &str) -> Result<(Vec<u8>, WriteReport), IoError> {
    if let Some(i) = doc.positions.iter().position(|p| !p.is_finite()) {
        return Err(IoError::Unrepresentable {
            file: name.to_string(),
            format: "OFF",
            message: format!("vertex {i} has a coordinate that is not finite"),
        });
    }
    // OBJ data reach the table through the bridge, with what it cannot map.
    let (tabled, mut converted) = bridge::ply_table_converted(doc, "OFF faces");
    let bridge::Tabled {
        table,
        mut dropped,
        comments,
        obj_info,
    } = tabled;
    let attributes = Attributes::of(&table);
    let plan = plan(&table, &attributes, &mut dropped, &mut converted);
    let short = doc.faces.iter().filter(|f| f.len() < 3).count();
    if short > 0 {
        dropped.push(format!(
            "{short} faces of fewer than three corners (OFF readers take them for points and lines)"
        ));
    }
    let mut out = Vec::with_capacity(32 * (doc.positions.len() + doc.faces.len()) + 64);
    out.extend_from_slice(plan.header.keyword().as_bytes());
    out.push(b'\n');
    let kept = doc.faces.len() - short;
    out.extend_from_slice(format!("{} {kept} 0\n", doc.positions.len()).as_bytes());
    vertices(&mut out, doc, &plan);
    faces(&mut out, doc, &plan);
    // OFF has comments only: PLY's `obj_info` lines are kept as comments too.
    // They go after the last face: OpenMesh's reader takes a comment line
    // before the counts for the counts (and reads no vertices), and readers
    // that stop after the last face never see them.
    let obj_info = obj_info.iter().map(|i| format!("obj_info {i}"));
    for c in comments.into_iter().chain(obj_info) {
        // A comment is one line: a line end inside it would start a record.
        let c = c.replace(['\n', '\r'], " ");
        out.extend_from_slice(format!("# {c}\n").trim_end_matches(' ').as_bytes());
        if !out.ends_with(b"\n") {
            out.push(b'\n');
        }
    }
    let report = WriteReport {
        dropped,
        converted,
        ..WriteReport::default()
    };
    Ok((out, report))
}

/// Which attributes OFF takes, and what it drops: every property without
/// a meaning OFF holds, every element besides vertices and faces.
fn plan<'t>(
    table: &'t AttributeTable,
    attributes: &'t Attributes,
    dropped: &mut Vec<String>,
    converted: &mut Vec<String>,
) -> Plan<'t> {
    let vertex = table.elements.iter().find(|e| e.holds_positions());
    let w = vertex.and_then(|e| e.scalar("w"));
    let normal = attributes.vertex(Semantic::Normal);
    let texcoord = attributes.vertex(Semantic::Texcoord);
    let color = attributes
        .vertex(Semantic::Color)
        .map(|a| Channels::of(a, "vertex colours", converted));
    let face_color = attributes
        .face(Semantic::Color)
        .map(|a| Channels::of(a, "face colours", converted));
    for a in &attributes.face {
        if a.semantic != Semantic::Color {
            dropped.push(format!(
                "face {}s (OFF holds colours per face only)",
                a.semantic.name()
            ));
        }
    }
    dropped.extend(
        attributes
            .extras
            .iter()
            // `w` is written as 4OFF's homogeneous coordinate.
            .filter(|e| w.is_none() || !e.starts_with("vertex property `w` ("))
            .cloned(),
    );
    for e in &table.elements {
        if !e.holds_positions() && !e.holds_faces() {
            dropped.push(element_note(e));
        }
    }
    Plan {
        header: Header {
            texcoords: texcoord.is_some(),
            colors: color.is_some(),
            normals: normal.is_some(),
            homogeneous: w.is_some(),
            dimension: false,
            color_first: false,
        },
        normal,
        color,
        texcoord,
        w,
        face_color,
        f32_positions: vertex.is_some_and(positions_f32),
    }
}

fn positions_f32(e: &Element) -> bool {
    e.properties
        .iter()
        .filter(|p| matches!(p.data, PropertyData::Position(_)))
        .all(|p| matches!(p.kind, PropertyKind::Scalar(t) if t.scalar == Scalar::F32))
}

/// ` x` for value `i` of a column: integers as integers, floats shortest.
fn value(out: &mut Vec<u8>, c: &Column, i: usize) {
    out.push(b' ');
    match c.scalar() {
        Scalar::F32 | Scalar::F64 => {
            number::write_shortest(out, c.get_f64(i), c.scalar() == Scalar::F32)
        }
        _ => out.extend_from_slice(itoa::Buffer::new().format(c.get_f64(i) as i64).as_bytes()),
    }
}

fn vertices(out: &mut Vec<u8>, doc: &Document, plan: &Plan) {
    for (i, p) in doc.positions.iter().enumerate() {
        for (k, x) in p.to_array().into_iter().enumerate() {
            if k > 0 {
                out.push(b' ');
            }
            number::write_shortest(out, x, plan.f32_positions);
        }
        if let Some(w) = plan.w {
            value(out, w, i);
        }
        if let Some(n) = plan.normal {
            n.channels.iter().for_each(|c| value(out, c, i));
        }
        if let Some(c) = &plan.color {
            c.write(out, i);
        }
        if let Some(t) = plan.texcoord {
            t.channels.iter().for_each(|c| value(out, c, i));
        }
        out.push(b'\n');
    }
}

fn faces(out: &mut Vec<u8>, doc: &Document, plan: &Plan) {
    let mut buf = itoa::Buffer::new();
    for (f, corners) in doc.faces.iter().enumerate() {
        if corners.len() < 3 {
            continue;
        }
        out.extend_from_slice(buf.format(corners.len()).as_bytes());
        for &v in corners {
            out.push(b' ');
            out.extend_from_slice(buf.format(v).as_bytes());
        }
        if let Some(c) = &plan.face_color {
            c.write(out, f);
        }
        out.push(b'\n');
    }
}
