//! PLY output: the header from the table, then each element's records in
//! the declared types. Ascii floats are written shortest-round-trip (ryu),
//! so read → write → read is bit-exact in every encoding.

use std::borrow::Cow;

use super::Encoding;
use crate::huge;
use crate::io::attributes::{
    each_column, AttributeTable, Column, Element, Property, PropertyData, PropertyKind, Scalar,
    TypeName,
};
use crate::io::error::IoError;
use crate::io::{validate, Document};

/// Serialises `doc` with the (complete) element table `table`.
/// `comments` are the header's comments (the bridge's: the document's own,
/// and texture links from OBJ).
pub(crate) fn write_ply(
    doc: &Document,
    table: &AttributeTable,
    comments: &[String],
    obj_info: &[String],
    encoding: Encoding,
    file: &str,
) -> Result<Vec<u8>, IoError> {
    let counts = table
        .elements
        .iter()
        .map(|e| record_count(doc, e))
        .collect::<Vec<_>>();
    for e in &table.elements {
        // The completed table may hold elements `doc.check()` did not see
        // (a position-less `vertex` element merged into the default one).
        validate::check_element(doc, e).map_err(|source| IoError::Inconsistent {
            file: file.to_string(),
            source,
        })?;
        check_element(doc, e).map_err(|message| IoError::Unrepresentable {
            file: file.to_string(),
            format: "PLY",
            message,
        })?;
    }
    let header = header(table, comments, obj_info, &counts, encoding);
    let mut out = huge::vec_with_capacity(header.len() + estimate_body(doc));
    out.extend_from_slice(header.as_bytes());
    for (e, &n) in table.elements.iter().zip(&counts) {
        match encoding {
            Encoding::Ascii => Ascii { out: &mut out }.element(doc, e, n),
            Encoding::BinaryLe => Binary::<false> { out: &mut out }.element(doc, e, n),
            Encoding::BinaryBe => Binary::<true> { out: &mut out }.element(doc, e, n),
        }
    }
    Ok(out)
}

/// The table a writer uses: `doc.ply`, plus a `double x y z` vertex element
/// and a `list uchar|uint int vertex_indices` face element where the table
/// has none for the document's positions or faces.
pub(crate) fn complete_table(doc: &Document) -> Cow<'_, AttributeTable> {
    let has_positions = doc.attributes.elements.iter().any(Element::holds_positions);
    let has_faces = doc.attributes.elements.iter().any(Element::holds_faces);
    let need_vertex = !has_positions && (!doc.positions.is_empty() || !has_faces);
    let need_face = !has_faces && !doc.faces.is_empty();
    if !need_vertex && !need_face {
        return Cow::Borrowed(&doc.attributes);
    }
    let mut table = doc.attributes.clone();
    if need_vertex {
        table
            .elements
            .insert(0, default_vertex_element(&doc.attributes));
    }
    if need_face {
        let at = table
            .elements
            .iter()
            .position(Element::holds_positions)
            .map_or(0, |i| i + 1);
        table.elements.insert(at, default_face_element(doc));
    }
    Cow::Owned(table)
}

fn default_vertex_element(table: &AttributeTable) -> Element {
    let axis = |name: &str, a| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(TypeName::new(Scalar::F64)),
        data: PropertyData::Position(a),
    };
    let mut e = Element {
        name: "vertex".into(),
        count: 0,
        properties: vec![axis("x", 0), axis("y", 1), axis("z", 2)],
    };
    // A table that already has a `vertex` element without positions keeps it.
    if let Some(old) = table.element("vertex") {
        e.properties.extend(old.properties.iter().cloned());
    }
    e
}

pub(crate) fn default_face_element(doc: &Document) -> Element {
    let max_degree = doc.faces.iter().map(<[u32]>::len).max().unwrap_or(0);
    let count = if max_degree > 255 {
        Scalar::U32
    } else {
        Scalar::U8
    };
    Element {
        name: "face".into(),
        count: 0,
        properties: vec![Property {
            name: "vertex_indices".into(),
            kind: PropertyKind::List {
                count: TypeName::new(count),
                item: TypeName::new(Scalar::I32),
            },
            data: PropertyData::FaceIndices,
        }],
    }
}

fn record_count(doc: &Document, e: &Element) -> usize {
    if e.holds_positions() {
        doc.positions.len()
    } else if e.holds_faces() {
        doc.faces.len()
    } else {
        e.count
    }
}

/// Every list length and face index fits its declared type. (That columns
/// and lists match their element and declaration, `Document::check` has
/// made sure before any writer runs.)
fn check_element(doc: &Document, e: &Element) -> Result<(), String> {
    for p in &e.properties {
        let what = || format!("{} property `{}`", e.name, p.name);
        match (&p.data, p.kind) {
            (PropertyData::List { offsets, .. }, PropertyKind::List { count, .. }) => {
                check_lengths(
                    offsets.windows(2).map(|w| (w[1] - w[0]) as usize),
                    count,
                    &what,
                )?;
            }
            (PropertyData::FaceIndices, PropertyKind::List { count, item }) => {
                check_lengths(doc.faces.iter().map(<[u32]>::len), count, &what)?;
                if let Some(&v) = doc
                    .faces
                    .indices()
                    .iter()
                    .find(|&&v| index_value(item.scalar, v) as u32 != v)
                {
                    return Err(format!(
                        "{}: vertex index {v} does not fit its type {}",
                        what(),
                        item.as_str()
                    ));
                }
            }
            // The bridge lays pools out as vertex properties or lists first.
            (PropertyData::Corner(_), _) => {
                return Err(format!("{}: a per-corner pool has no PLY form", what()))
            }
            _ => {}
        }
    }
    Ok(())
}

fn check_lengths(
    lens: impl Iterator<Item = usize>,
    count: TypeName,
    what: &dyn Fn() -> String,
) -> Result<(), String> {
    let max = count.scalar.int_range().1 as usize;
    match lens.max() {
        Some(m) if m > max => Err(format!(
            "{}: a list of {m} values does not fit its length type {}",
            what(),
            count.as_str()
        )),
        _ => Ok(()),
    }
}

/// A face index as the declared item type holds it (the reader's inverse).
fn index_value(s: Scalar, v: u32) -> i64 {
    match s {
        Scalar::I8 => v as i8 as i64,
        Scalar::U8 => v as u8 as i64,
        Scalar::I16 => v as i16 as i64,
        Scalar::U16 => v as u16 as i64,
        Scalar::I32 => v as i32 as i64,
        Scalar::U32 | Scalar::F32 | Scalar::F64 => v as i64,
    }
}

fn header(
    table: &AttributeTable,
    comments: &[String],
    obj_info: &[String],
    counts: &[usize],
    encoding: Encoding,
) -> String {
    let mut h = format!("ply\nformat {} 1.0\n", encoding.keyword());
    for c in comments {
        // A line break would end the comment and corrupt the header.
        h += &format!("comment {}\n", c.replace(['\n', '\r'], " "));
    }
    for c in obj_info {
        h += &format!("obj_info {c}\n");
    }
    for (e, n) in table.elements.iter().zip(counts) {
        h += &format!("element {} {n}\n", e.name);
        for p in &e.properties {
            h += &match p.kind {
                PropertyKind::Scalar(t) => format!("property {} {}\n", t.as_str(), p.name),
                PropertyKind::List { count, item } => {
                    format!(
                        "property list {} {} {}\n",
                        count.as_str(),
                        item.as_str(),
                        p.name
                    )
                }
            };
        }
    }
    h + "end_header\n"
}

fn estimate_body(doc: &Document) -> usize {
    doc.positions.len() * 24 + doc.faces.n_corners() * 4 + doc.faces.len()
}

/// One encoding's way of writing values; records are written by [`Encoder::element`].
trait Encoder {
    fn column(&mut self, c: &Column, i: usize);
    fn number(&mut self, s: Scalar, x: f64);
    fn integer(&mut self, s: Scalar, x: i64);
    fn end_record(&mut self);
    /// A fast loop for this element's whole body, if its layout has one.
    fn fast(&mut self, _doc: &Document, _e: &Element) -> bool {
        false
    }

    fn element(&mut self, doc: &Document, e: &Element, n: usize) {
        if self.fast(doc, e) {
            return;
        }
        for i in 0..n {
            for p in &e.properties {
                self.property(doc, p, i);
            }
            self.end_record();
        }
    }

    fn property(&mut self, doc: &Document, p: &Property, i: usize) {
        match (&p.data, p.kind) {
            (PropertyData::Scalar(c), _) => self.column(c, i),
            (PropertyData::Position(a), PropertyKind::Scalar(t)) => {
                self.number(t.scalar, doc.positions[i][*a])
            }
            (PropertyData::List { offsets, values }, PropertyKind::List { count, .. }) => {
                let (a, b) = (offsets[i] as usize, offsets[i + 1] as usize);
                self.integer(count.scalar, (b - a) as i64);
                (a..b).for_each(|k| self.column(values, k));
            }
            (PropertyData::FaceIndices, PropertyKind::List { count, item }) => {
                let face = doc.faces.face(i);
                self.integer(count.scalar, face.len() as i64);
                face.iter()
                    .for_each(|&v| self.integer(item.scalar, index_value(item.scalar, v)));
            }
            _ => unreachable!("check_element matched data to kinds"),
        }
    }
}

struct Ascii<'a> {
    out: &'a mut Vec<u8>,
}

impl Ascii<'_> {
    fn token(&mut self, s: &[u8]) {
        self.out.extend_from_slice(s);
        self.out.push(b' ');
    }
}

impl Encoder for Ascii<'_> {
    fn column(&mut self, c: &Column, i: usize) {
        match c {
            Column::F32(v) => self.token(ryu::Buffer::new().format(v[i]).as_bytes()),
            Column::F64(v) => self.token(ryu::Buffer::new().format(v[i]).as_bytes()),
            c => {
                each_column!(c, v => self.token(itoa::Buffer::new().format(v[i] as i64).as_bytes()))
            }
        }
    }
    fn number(&mut self, s: Scalar, x: f64) {
        match s {
            Scalar::F32 => self.token(ryu::Buffer::new().format(x as f32).as_bytes()),
            Scalar::F64 => self.token(ryu::Buffer::new().format(x).as_bytes()),
            s => {
                let (lo, hi) = s.int_range();
                self.integer(s, (x as i64).clamp(lo, hi));
            }
        }
    }
    fn integer(&mut self, s: Scalar, x: i64) {
        if s.is_float() {
            self.number(s, x as f64);
        } else {
            self.token(itoa::Buffer::new().format(x).as_bytes());
        }
    }
    fn end_record(&mut self) {
        match self.out.last_mut() {
            Some(b @ b' ') => *b = b'\n',
            _ => self.out.push(b'\n'),
        }
    }
}

struct Binary<'a, const BIG: bool> {
    out: &'a mut Vec<u8>,
}

macro_rules! encode {
    ($out:expr, $x:expr, $big:expr) => {
        if $big {
            $out.extend_from_slice(&$x.to_be_bytes())
        } else {
            $out.extend_from_slice(&$x.to_le_bytes())
        }
    };
}

/// A 4-byte word in the byte order `BIG`.
fn word<const BIG: bool>(x: u32) -> [u8; 4] {
    if BIG {
        x.to_be_bytes()
    } else {
        x.to_le_bytes()
    }
}

impl<const BIG: bool> Encoder for Binary<'_, BIG> {
    fn column(&mut self, c: &Column, i: usize) {
        each_column!(c, v => encode!(self.out, v[i], BIG))
    }
    fn number(&mut self, s: Scalar, x: f64) {
        match s {
            Scalar::F32 => encode!(self.out, x as f32, BIG),
            Scalar::F64 => encode!(self.out, x, BIG),
            s => self.integer(s, x as i64),
        }
    }
    fn integer(&mut self, s: Scalar, x: i64) {
        match s {
            Scalar::I8 => encode!(self.out, x as i8, BIG),
            Scalar::U8 => encode!(self.out, x as u8, BIG),
            Scalar::I16 => encode!(self.out, x as i16, BIG),
            Scalar::U16 => encode!(self.out, x as u16, BIG),
            Scalar::I32 => encode!(self.out, x as i32, BIG),
            Scalar::U32 => encode!(self.out, x as u32, BIG),
            Scalar::F32 => encode!(self.out, x as f32, BIG),
            Scalar::F64 => encode!(self.out, x as f64, BIG),
        }
    }
    fn end_record(&mut self) {}

    /// `float|double x y z` vertices and `list uchar int|uint` faces.
    fn fast(&mut self, doc: &Document, e: &Element) -> bool {
        let kinds: Vec<_> = e.properties.iter().map(|p| (&p.data, p.kind)).collect();
        let scalar = |t: TypeName| t.scalar;
        match kinds.as_slice() {
            [(PropertyData::Position(0), PropertyKind::Scalar(a)), (PropertyData::Position(1), PropertyKind::Scalar(b)), (PropertyData::Position(2), PropertyKind::Scalar(c))]
                if scalar(*a) == scalar(*b) && scalar(*b) == scalar(*c) && a.scalar.is_float() =>
            {
                if a.scalar == Scalar::F32 {
                    // One 12-byte write per vertex rather than three.
                    for p in &doc.positions {
                        let mut record = [0; 12];
                        for (k, c) in p.to_array().into_iter().enumerate() {
                            record[4 * k..4 * k + 4]
                                .copy_from_slice(&word::<BIG>((c as f32).to_bits()));
                        }
                        self.out.extend_from_slice(&record);
                    }
                } else {
                    for p in &doc.positions {
                        for x in p.to_array() {
                            self.number(a.scalar, x);
                        }
                    }
                }
                true
            }
            [(PropertyData::FaceIndices, PropertyKind::List { count, item })]
                if count.scalar == Scalar::U8
                    && matches!(item.scalar, Scalar::I32 | Scalar::U32) =>
            {
                for face in doc.faces.iter() {
                    if let [a, b, c] = *face {
                        // One 13-byte write per triangle.
                        let mut record = [3; 13];
                        for (k, v) in [a, b, c].into_iter().enumerate() {
                            record[1 + 4 * k..5 + 4 * k].copy_from_slice(&word::<BIG>(v));
                        }
                        self.out.extend_from_slice(&record);
                    } else {
                        self.out.push(face.len() as u8);
                        face.iter().for_each(|&v| encode!(self.out, v, BIG));
                    }
                }
                true
            }
            _ => false,
        }
    }
}
