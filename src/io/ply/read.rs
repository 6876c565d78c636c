//! PLY bodies: ascii, binary little- and big-endian, into typed columns.
//!
//! Binary reading has two tight loops for the layouts nearly every tool
//! writes (fixed-size scalar elements such as `float x y z …`, and faces
//! that are a single `list uchar int|uint` property, little-endian); every
//! other layout goes through a general per-property loop. Before anything
//! is allocated for an element, its declared count is checked against the
//! bytes left, so a tiny file declaring billions of elements is an error.

mod plain;

use glam::DVec3;

use super::header::{parse_header, ElementDecl, Header};
use super::strips;
use super::{Encoding, PlyExtras};
use crate::huge;
use crate::io::attributes::{
    AttributeTable, Column, Element, Property, PropertyData, PropertyKind, Scalar, TypeName,
};
use crate::io::error::{excerpt, IoError, Location};
use crate::io::warning::{refusal, Quirks};
use crate::io::{number, quick};
use crate::io::{Document, Extras, ReadOptions, WarningKind};
use crate::FaceList;

/// Parses a whole PLY file leniently.
#[cfg(test)]
pub(crate) fn read_ply(bytes: &[u8], file: &str) -> Result<Document, IoError> {
    read_ply_with(bytes, file, &ReadOptions::default())
}

/// Parses a whole PLY file.
pub(crate) fn read_ply_with(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    let mut quirks = Quirks::new(file, options);
    let converted = lone_cr_lines(bytes, file, &mut quirks)?;
    let bytes = converted.as_deref().unwrap_or(bytes);
    let (body, header, elements) = read_body(bytes, file, &mut quirks)?;
    body.finish(header, elements, quirks)
}

/// The elements of a PLY file as stored, before strips are decoded (for
/// finding an error's place again).
pub(crate) fn read_elements(bytes: &[u8]) -> Option<(Vec<Element>, usize)> {
    let mut quirks = Quirks::new("", &ReadOptions::default());
    let (body, _, elements) = read_body(bytes, "", &mut quirks).ok()?;
    Some((elements, body.offsets.len() - 1))
}

fn read_body<'a>(
    bytes: &'a [u8],
    file: &'a str,
    quirks: &mut Quirks,
) -> Result<(Body<'a>, Header, Vec<Element>), IoError> {
    let header = parse_header(bytes, file, quirks)?;
    let mut body = Body {
        bytes,
        pos: header.body_start,
        line: header.body_line,
        file,
        big: header.encoding == Encoding::BinaryBe,
        positions: Vec::new(),
        offsets: vec![0],
        indices: Vec::new(),
    };
    let mut elements = Vec::with_capacity(header.elements.len());
    for (k, decl) in header.elements.iter().enumerate() {
        let roles = roles(&header, k, file)?;
        elements.push(match header.encoding {
            Encoding::Ascii => body.ascii_element(decl, &roles)?,
            _ => body.binary_element(decl, &roles)?,
        });
    }
    Ok((body, header, elements))
}

/// A file whose lines end in a lone CR (`ply\rformat …`), with those CRs
/// made LFs: in the header, and in an ascii body (a binary body is kept as
/// it is). `None` for any other file, which is read as it is.
fn lone_cr_lines(
    bytes: &[u8],
    file: &str,
    quirks: &mut Quirks,
) -> Result<Option<Vec<u8>>, IoError> {
    if !bytes.starts_with(b"ply\r") || bytes.get(4) == Some(&b'\n') {
        return Ok(None);
    }
    quirks.note(
        WarningKind::HeaderCrLineEnds,
        Some(Location::Line(1)),
        None,
        || IoError::Syntax {
            file: file.to_string(),
            at: Location::Line(1),
            expected: "`ply` (the PLY magic line)".to_string(),
            found: excerpt(bytes),
        },
    )?;
    let whole = lone_cr_to_lf(bytes, None);
    // The header's own parse says whether the body is text.
    let mut lenient = Quirks::new(file, &ReadOptions::default());
    let header = parse_header(&whole, file, &mut lenient)?;
    if header.encoding == Encoding::Ascii {
        return Ok(Some(whole));
    }
    let mut out = lone_cr_to_lf(&bytes[..header.body_start], bytes.get(header.body_start));
    out.extend_from_slice(&bytes[header.body_start..]);
    Ok(Some(out))
}

/// `b` with every CR that no LF follows made an LF; `after` is the byte
/// after `b` in the file.
fn lone_cr_to_lf(b: &[u8], after: Option<&u8>) -> Vec<u8> {
    let mut out = b.to_vec();
    for i in 0..out.len() {
        if out[i] == b'\r' && out.get(i + 1).or(after) != Some(&b'\n') {
            out[i] = b'\n';
        }
    }
    out
}

/// What each declared property of an element becomes.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Plain,
    Position(usize),
    FaceIndices,
}

/// The first `vertex` element's x, y, z become positions and the first
/// `face` element's first integer `vertex_indices` (or `vertex_index`) list
/// becomes the face list.
fn roles(header: &Header, k: usize, file: &str) -> Result<Vec<Role>, IoError> {
    let decl = &header.elements[k];
    let mut roles = vec![Role::Plain; decl.properties.len()];
    let first = |name: &str| header.elements.iter().position(|e| e.name == name) == Some(k);
    if first("vertex") {
        for (axis, name) in ["x", "y", "z"].into_iter().enumerate() {
            let p = decl
                .properties
                .iter()
                .position(|p| p.name == name && matches!(p.kind, PropertyKind::Scalar(_)));
            let p = p.ok_or_else(|| IoError::Invalid {
                file: file.to_string(),
                at: Some(Location::Line(decl.line)),
                message: format!("element `vertex` has no scalar property `{name}`"),
            })?;
            roles[p] = Role::Position(axis);
        }
    }
    if first("face") {
        let is_indices = |kind: &PropertyKind, name: &str| {
            matches!(kind, PropertyKind::List { item, .. } if !item.scalar.is_float())
                && (name == "vertex_indices" || name == "vertex_index")
        };
        if let Some(p) = decl
            .properties
            .iter()
            .position(|p| is_indices(&p.kind, &p.name))
        {
            roles[p] = Role::FaceIndices;
        }
    }
    Ok(roles)
}

struct Body<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
    file: &'a str,
    big: bool,
    positions: Vec<DVec3>,
    offsets: Vec<u32>,
    indices: Vec<u32>,
}

/// Storage for one property while its element is read.
enum Sink {
    Scalar(Column),
    List { offsets: Vec<u32>, values: Column },
    Position(usize),
    Faces,
}

impl<'a> Body<'a> {
    fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// Refuses counts the remaining bytes cannot hold, before allocating.
    fn check_count(&self, decl: &ElementDecl, min_bytes: usize) -> Result<usize, IoError> {
        let available = self.remaining();
        let fits = min_bytes == 0 || decl.count <= (available as u64 + 1) / min_bytes as u64;
        if !fits || decl.count > u32::MAX as u64 {
            return Err(IoError::TooManyElements {
                file: self.file.to_string(),
                at: self.pos,
                element: decl.name.clone(),
                count: decl.count,
                min_bytes,
                available,
            });
        }
        Ok(decl.count as usize)
    }

    fn sinks(&mut self, decl: &ElementDecl, roles: &[Role], count: usize) -> Vec<Sink> {
        // Reservations are bounded by the byte check, never by the raw count.
        let list_guess = count.saturating_mul(3).min(self.remaining());
        decl.properties
            .iter()
            .zip(roles)
            .map(|(p, role)| match (role, p.kind) {
                (Role::Position(a), _) => Sink::Position(*a),
                (Role::FaceIndices, _) => {
                    self.offsets.reserve(count);
                    self.indices.reserve(list_guess);
                    Sink::Faces
                }
                (Role::Plain, PropertyKind::Scalar(t)) => {
                    Sink::Scalar(Column::with_capacity(t.scalar, count))
                }
                (Role::Plain, PropertyKind::List { item, .. }) => {
                    let mut offsets = Vec::with_capacity(count + 1);
                    offsets.push(0);
                    Sink::List {
                        offsets,
                        values: Column::with_capacity(item.scalar, list_guess),
                    }
                }
            })
            .collect()
    }

    fn finish_element(decl: &ElementDecl, count: usize, sinks: Vec<Sink>) -> Element {
        let properties = decl
            .properties
            .iter()
            .zip(sinks)
            .map(|(p, sink)| Property {
                name: p.name.clone(),
                kind: p.kind,
                data: match sink {
                    Sink::Scalar(c) => PropertyData::Scalar(c),
                    Sink::List { offsets, values } => PropertyData::List { offsets, values },
                    Sink::Position(a) => PropertyData::Position(a),
                    Sink::Faces => PropertyData::FaceIndices,
                },
            })
            .collect();
        Element {
            name: decl.name.clone(),
            count,
            properties,
        }
    }

    fn finish(
        mut self,
        header: Header,
        mut elements: Vec<Element>,
        mut quirks: Quirks,
    ) -> Result<Document, IoError> {
        let face = elements.iter().position(Element::holds_faces);
        let strips = strips::decode(&mut elements, face, &mut self.offsets, &mut self.indices);
        let trailing = &self.bytes[self.pos..];
        let ignorable =
            header.encoding == Encoding::Ascii && trailing.iter().all(u8::is_ascii_whitespace);
        if !trailing.is_empty() && !ignorable {
            let at = Some(Location::Byte(self.pos));
            quirks.note_many(WarningKind::TrailingBytes, at, trailing.len(), None, || {
                refusal(self.file, WarningKind::TrailingBytes, at, "")
            })?;
        }
        let faces =
            FaceList::from_parts(self.offsets, self.indices).map_err(|_| IoError::Invalid {
                file: self.file.to_string(),
                at: None,
                message: "more face corners than chimesh's u32 indices can address".into(),
            })?;
        Ok(Document {
            positions: self.positions,
            faces,
            comments: header.comments,
            attributes: AttributeTable { elements },
            extras: Extras {
                ply: PlyExtras {
                    obj_info: header.obj_info,
                    strips,
                },
                ..Extras::default()
            },
            warnings: quirks.finish(),
            ..Document::default()
        })
    }
}

// ---------------------------------------------------------------- binary

fn list_offset_overflow(file: &str) -> IoError {
    IoError::Invalid {
        file: file.to_string(),
        at: None,
        message: "a list property holds more than 2^32 - 1 values".into(),
    }
}

impl<'a> Body<'a> {
    fn binary_element(&mut self, decl: &ElementDecl, roles: &[Role]) -> Result<Element, IoError> {
        let min_bytes: usize = decl
            .properties
            .iter()
            .map(|p| match p.kind {
                PropertyKind::Scalar(t) => t.scalar.size(),
                PropertyKind::List { count, .. } => count.scalar.size(),
            })
            .sum();
        let count = self.check_count(decl, min_bytes)?;
        let mut sinks = self.sinks(decl, roles, count);
        let fixed = decl
            .properties
            .iter()
            .all(|p| matches!(p.kind, PropertyKind::Scalar(_)));
        if fixed && count * min_bytes <= self.remaining() {
            self.fixed_elements(decl, &mut sinks, count, min_bytes);
        } else if !(roles == [Role::FaceIndices] && self.fast_faces(decl, count)) {
            self.zero_positions(roles, count);
            for i in 0..count {
                self.binary_record(decl, &mut sinks, i, count)?;
            }
        }
        Ok(Self::finish_element(decl, count, sinks))
    }

    /// Fixed-size records: one pass per column over `count` strided records.
    fn fixed_elements(
        &mut self,
        decl: &ElementDecl,
        sinks: &mut [Sink],
        count: usize,
        stride: usize,
    ) {
        let body = &self.bytes[self.pos..self.pos + count * stride];
        let mut offset = 0;
        let mut axes = [(0usize, Scalar::F32); 3];
        let mut has_positions = false;
        for (p, sink) in decl.properties.iter().zip(sinks.iter_mut()) {
            let PropertyKind::Scalar(t) = p.kind else {
                unreachable!("fixed records hold scalars only")
            };
            match sink {
                Sink::Scalar(col) => extend_strided(col, body, stride, offset, self.big),
                Sink::Position(a) => {
                    axes[*a] = (offset, t.scalar);
                    has_positions = true;
                }
                _ => unreachable!("fixed records hold scalars only"),
            }
            offset += t.scalar.size();
        }
        if has_positions {
            self.positions = positions(body, stride, axes, self.big);
        }
        self.pos += count * stride;
    }

    /// Faces that are a single `list <integer> int|uint` property (the
    /// layout every tool writes), in a tight loop per byte order; all
    /// triangles (or all quads) under a `uchar` count go in one bulk pass.
    /// Returns false, consuming nothing, for any other layout and for
    /// anything irregular (a truncated or negative count), so that the
    /// general loop reports it.
    fn fast_faces(&mut self, decl: &ElementDecl, count: usize) -> bool {
        let PropertyKind::List { count: c, item } = decl.properties[0].kind else {
            return false;
        };
        if !matches!(item.scalar, Scalar::I32 | Scalar::U32) {
            return false;
        }
        let uniform = c.scalar == Scalar::U8
            && match self.bytes.get(self.pos) {
                Some(3) => self.uniform_faces::<3>(count),
                Some(4) => self.uniform_faces::<4>(count),
                _ => false,
            };
        uniform
            || if self.big {
                self.face_loop::<true>(c.scalar, count)
            } else {
                self.face_loop::<false>(c.scalar, count)
            }
    }

    /// `count` faces of `N` corners under a `uchar` count: one pass that
    /// decodes every record and checks that each count byte is `N`.
    fn uniform_faces<const N: usize>(&mut self, count: usize) -> bool {
        let record = 1 + 4 * N;
        let corners_before = self.indices.len() as u64;
        let fits = count.checked_mul(record).filter(|&n| n <= self.remaining());
        let corners_fit = corners_before + (N * count) as u64 <= u64::from(u32::MAX);
        let (Some(len), true) = (fits, corners_fit) else {
            return false;
        };
        let body = &self.bytes[self.pos..self.pos + len];
        let decoded = match (N, self.big) {
            (3, false) => uniform_records::<3, 13, false>(body).map(Vec::into_flattened),
            (3, true) => uniform_records::<3, 13, true>(body).map(Vec::into_flattened),
            (4, false) => uniform_records::<4, 17, false>(body).map(Vec::into_flattened),
            (4, true) => uniform_records::<4, 17, true>(body).map(Vec::into_flattened),
            _ => None,
        };
        let Some(corners) = decoded else {
            return false;
        };
        let base = corners_before as u32;
        if self.offsets.len() == 1 {
            self.offsets = huge::vec_with_capacity(count + 1);
            self.offsets.push(0);
        }
        self.offsets
            .extend((1..=count as u32).map(|k| base + N as u32 * k));
        if self.indices.is_empty() {
            self.indices = corners;
        } else {
            self.indices.extend_from_slice(&corners);
        }
        self.pos += len;
        true
    }

    /// Faces of any sizes, counts of any integer type, one byte order.
    fn face_loop<const BIG: bool>(&mut self, c: Scalar, count: usize) -> bool {
        let bytes = self.bytes;
        let size = c.size();
        let mut pos = self.pos;
        let (faces_before, corners_before) = (self.offsets.len(), self.indices.len());
        for _ in 0..count {
            let n = bytes
                .get(pos..pos + size)
                .map(|b| raw_i64(c, b, BIG))
                .and_then(|n| usize::try_from(n).ok());
            let end = n.map(|n| pos + size + 4 * n).filter(|&e| e <= bytes.len());
            let (Some(n), Some(end)) = (n, end) else {
                // Irregular: undo, and let the general loop report where.
                self.offsets.truncate(faces_before);
                self.indices.truncate(corners_before);
                return false;
            };
            let corners = &bytes[pos + size..end];
            if n == 3 {
                self.indices.extend_from_slice(&[
                    word(&corners[0..4], BIG),
                    word(&corners[4..8], BIG),
                    word(&corners[8..12], BIG),
                ]);
            } else {
                corners
                    .chunks_exact(4)
                    .for_each(|b| self.indices.push(word(b, BIG)));
            }
            self.offsets.push(self.indices.len() as u32);
            pos = end;
        }
        self.pos = pos;
        true
    }

    /// Positions for the per-record loops, which assign them by index.
    fn zero_positions(&mut self, roles: &[Role], count: usize) {
        if roles.contains(&Role::Position(0)) {
            self.positions = vec![DVec3::ZERO; count];
        }
    }

    fn take(&mut self, n: usize, what: impl FnOnce() -> String) -> Result<&'a [u8], IoError> {
        if self.remaining() < n {
            return Err(IoError::Syntax {
                file: self.file.to_string(),
                at: Location::Byte(self.pos),
                expected: what(),
                found: "the end of the file".into(),
            });
        }
        self.pos += n;
        Ok(&self.bytes[self.pos - n..self.pos])
    }

    fn binary_record(
        &mut self,
        decl: &ElementDecl,
        sinks: &mut [Sink],
        i: usize,
        count: usize,
    ) -> Result<(), IoError> {
        let big = self.big;
        for (p, sink) in decl.properties.iter().zip(sinks.iter_mut()) {
            let what = || format!("property `{}` of {} {i} (of {count})", p.name, decl.name);
            match (p.kind, sink) {
                (PropertyKind::Scalar(t), Sink::Scalar(col)) => {
                    push_raw(col, self.take(t.scalar.size(), what)?, big)
                }
                (PropertyKind::Scalar(t), Sink::Position(a)) => {
                    self.positions[i][*a] =
                        raw_f64(t.scalar, self.take(t.scalar.size(), what)?, big)
                }
                (PropertyKind::List { count: c, item }, sink) => {
                    self.binary_list(c, item, sink, &what)?
                }
                _ => unreachable!("sinks are made from the declared kinds"),
            }
        }
        Ok(())
    }

    fn binary_list(
        &mut self,
        c: TypeName,
        item: TypeName,
        sink: &mut Sink,
        what: &dyn Fn() -> String,
    ) -> Result<(), IoError> {
        let at = self.pos;
        let big = self.big;
        let n = raw_i64(
            c.scalar,
            self.take(c.scalar.size(), || format!("the list length of {}", what()))?,
            big,
        );
        if n < 0 {
            return Err(IoError::Syntax {
                file: self.file.to_string(),
                at: Location::Byte(at),
                expected: format!("a non-negative list length for {}", what()),
                found: n.to_string(),
            });
        }
        let size = item.scalar.size();
        let data = self.take(n as usize * size, || {
            format!("{n} list values of {}", what())
        })?;
        match sink {
            Sink::Faces => {
                self.indices.extend(
                    data.chunks_exact(size)
                        .map(|b| raw_i64(item.scalar, b, big) as u32),
                );
                self.offsets.push(self.indices.len() as u32);
            }
            Sink::List { offsets, values } => {
                data.chunks_exact(size)
                    .for_each(|b| push_raw(values, b, big));
                offsets.push(
                    u32::try_from(values.len()).map_err(|_| list_offset_overflow(self.file))?,
                );
            }
            _ => unreachable!("list properties have list sinks"),
        }
        Ok(())
    }
}

/// `R`-byte records of a `uchar` count and `N` 4-byte indices, decoded if
/// every count is `N`.
fn uniform_records<const N: usize, const R: usize, const BIG: bool>(
    body: &[u8],
) -> Option<Vec<[u32; N]>> {
    let (records, _) = body.as_chunks::<R>();
    let mut faces = huge::vec_with_capacity(records.len());
    // Blocks small enough to stay in cache between the check and the decode.
    for block in records.chunks(4096) {
        if !block.iter().all(|r| usize::from(r[0]) == N) {
            return None;
        }
        faces.extend(
            block
                .iter()
                .map(|r| std::array::from_fn(|k| word(&r[1 + 4 * k..5 + 4 * k], BIG))),
        );
    }
    Some(faces)
}

/// The positions of `stride`-byte records whose x, y, z sit at `axes`.
fn positions(body: &[u8], stride: usize, axes: [(usize, Scalar); 3], big: bool) -> Vec<DVec3> {
    let records = body.chunks_exact(stride);
    let mut out = huge::vec_with_capacity(records.len());
    let f32_xyz = [(0, Scalar::F32), (4, Scalar::F32), (8, Scalar::F32)];
    if stride == 12 && axes == f32_xyz {
        // `float x y z` and nothing else: the most common layout of all.
        let (xyz, _) = body.as_chunks::<12>();
        out.extend(
            xyz.iter()
                .map(|b| DVec3::new(f32_at(b, 0, big), f32_at(b, 4, big), f32_at(b, 8, big))),
        );
    } else if axes.iter().all(|a| a.1 == Scalar::F32) {
        let [(ox, _), (oy, _), (oz, _)] = axes;
        out.extend(
            records.map(|r| DVec3::new(f32_at(r, ox, big), f32_at(r, oy, big), f32_at(r, oz, big))),
        );
    } else {
        out.extend(records.map(|r| {
            let get = |(o, s): (usize, Scalar)| raw_f64(s, &r[o..o + s.size()], big);
            DVec3::new(get(axes[0]), get(axes[1]), get(axes[2]))
        }));
    }
    out
}

/// The `float` at byte `o` of a record, as f64.
#[inline(always)]
fn f32_at(r: &[u8], o: usize, big: bool) -> f64 {
    f64::from(f32::from_bits(word(&r[o..o + 4], big)))
}

/// A 4-byte word in the file's byte order.
#[inline(always)]
fn word(b: &[u8], big: bool) -> u32 {
    let a = [b[0], b[1], b[2], b[3]];
    if big {
        u32::from_be_bytes(a)
    } else {
        u32::from_le_bytes(a)
    }
}

macro_rules! decode {
    ($t:ty, $b:expr, $big:expr) => {{
        let a: [u8; std::mem::size_of::<$t>()] = $b
            .try_into()
            .expect("caller passes exactly the type's size");
        if $big {
            <$t>::from_be_bytes(a)
        } else {
            <$t>::from_le_bytes(a)
        }
    }};
}

fn push_raw(col: &mut Column, b: &[u8], big: bool) {
    match col {
        Column::I8(v) => v.push(decode!(i8, b, big)),
        Column::U8(v) => v.push(decode!(u8, b, big)),
        Column::I16(v) => v.push(decode!(i16, b, big)),
        Column::U16(v) => v.push(decode!(u16, b, big)),
        Column::I32(v) => v.push(decode!(i32, b, big)),
        Column::U32(v) => v.push(decode!(u32, b, big)),
        Column::F32(v) => v.push(decode!(f32, b, big)),
        Column::F64(v) => v.push(decode!(f64, b, big)),
    }
}

/// Appends field `offset` of each `stride`-byte record in `body`.
fn extend_strided(col: &mut Column, body: &[u8], stride: usize, offset: usize, big: bool) {
    macro_rules! strided {
        ($v:expr, $t:ty) => {{
            let n = std::mem::size_of::<$t>();
            $v.extend(
                body.chunks_exact(stride)
                    .map(|r| decode!($t, &r[offset..offset + n], big)),
            )
        }};
    }
    match col {
        Column::I8(v) => strided!(v, i8),
        Column::U8(v) => strided!(v, u8),
        Column::I16(v) => strided!(v, i16),
        Column::U16(v) => strided!(v, u16),
        Column::I32(v) => strided!(v, i32),
        Column::U32(v) => strided!(v, u32),
        Column::F32(v) => strided!(v, f32),
        Column::F64(v) => strided!(v, f64),
    }
}

fn raw_f64(s: Scalar, b: &[u8], big: bool) -> f64 {
    match s {
        Scalar::F32 => decode!(f32, b, big) as f64,
        Scalar::F64 => decode!(f64, b, big),
        _ => raw_i64(s, b, big) as f64,
    }
}

pub(super) fn raw_i64(s: Scalar, b: &[u8], big: bool) -> i64 {
    match s {
        Scalar::I8 => decode!(i8, b, big) as i64,
        Scalar::U8 => decode!(u8, b, big) as i64,
        Scalar::I16 => decode!(i16, b, big) as i64,
        Scalar::U16 => decode!(u16, b, big) as i64,
        Scalar::I32 => decode!(i32, b, big) as i64,
        Scalar::U32 => decode!(u32, b, big) as i64,
        Scalar::F32 => decode!(f32, b, big) as i64,
        Scalar::F64 => decode!(f64, b, big) as i64,
    }
}

// ----------------------------------------------------------------- ascii

impl Body<'_> {
    fn ascii_element(&mut self, decl: &ElementDecl, roles: &[Role]) -> Result<Element, IoError> {
        // Each value takes at least one digit and one separator.
        let count = self.check_count(decl, 2 * decl.properties.len())?;
        let mut sinks = self.sinks(decl, roles, count);
        self.zero_positions(roles, count);
        // Records without properties are empty; there is nothing to read.
        let records = if decl.properties.is_empty() { 0 } else { count };
        let shape = quick::enabled()
            .then(|| plain::Shape::of(decl, roles))
            .flatten();
        let mut i = 0;
        while i < records {
            self.skip_blank_lines();
            if let Some(s) = &shape {
                let read = self.plain_records(s, &mut sinks, i, records);
                if read > 0 {
                    i += read;
                    continue;
                }
            }
            for (p, sink) in decl.properties.iter().zip(sinks.iter_mut()) {
                let what = || format!("property `{}` of {} {i} (of {count})", p.name, decl.name);
                self.ascii_property(p.kind, sink, i, &what)?;
            }
            self.end_of_line(&|| {
                format!("{} {i} ({} properties)", decl.name, decl.properties.len())
            })?;
            i += 1;
        }
        Ok(Self::finish_element(decl, count, sinks))
    }

    fn ascii_property(
        &mut self,
        kind: PropertyKind,
        sink: &mut Sink,
        i: usize,
        what: &dyn Fn() -> String,
    ) -> Result<(), IoError> {
        match (kind, sink) {
            (PropertyKind::Scalar(t), Sink::Scalar(col)) => self.ascii_value(t, col, what),
            (PropertyKind::Scalar(t), Sink::Position(a)) => {
                self.positions[i][*a] = self.ascii_number(t, what)?;
                Ok(())
            }
            (PropertyKind::List { count, item }, sink) => {
                let n = self.ascii_int(count, &|| format!("the list length of {}", what()))?;
                let Ok(n) = usize::try_from(n) else {
                    return Err(
                        self.syntax_here(format!("a non-negative list length for {}", what()))
                    );
                };
                self.ascii_list(n, item, sink, what)
            }
            _ => unreachable!("sinks are made from the declared kinds"),
        }
    }

    fn ascii_list(
        &mut self,
        n: usize,
        item: TypeName,
        sink: &mut Sink,
        what: &dyn Fn() -> String,
    ) -> Result<(), IoError> {
        match sink {
            Sink::Faces => {
                for _ in 0..n {
                    let v = self.ascii_int(item, what)?;
                    self.indices.push(v as u32);
                }
                self.offsets.push(self.indices.len() as u32);
            }
            Sink::List { offsets, values } => {
                for _ in 0..n {
                    self.ascii_value(item, values, what)?;
                }
                offsets.push(
                    u32::try_from(values.len()).map_err(|_| list_offset_overflow(self.file))?,
                );
            }
            _ => unreachable!("list properties have list sinks"),
        }
        Ok(())
    }

    fn syntax_here(&self, expected: String) -> IoError {
        IoError::Syntax {
            file: self.file.to_string(),
            at: Location::Line(self.line),
            expected,
            found: excerpt(&self.bytes[self.pos..]),
        }
    }

    fn skip_blank_lines(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            match b {
                b'\n' => self.line += 1,
                b' ' | b'\t' | b'\r' => {}
                _ => break,
            }
            self.pos += 1;
        }
    }

    fn skip_spaces(&mut self) {
        while matches!(self.bytes.get(self.pos), Some(b' ' | b'\t' | b'\r')) {
            self.pos += 1;
        }
    }

    fn end_of_line(&mut self, what: &dyn Fn() -> String) -> Result<(), IoError> {
        self.skip_spaces();
        match self.bytes.get(self.pos) {
            None | Some(b'\n') => Ok(()),
            Some(_) => Err(self.syntax_here(format!("the end of the line after {}", what()))),
        }
    }

    fn ascii_value(
        &mut self,
        t: TypeName,
        col: &mut Column,
        what: &dyn Fn() -> String,
    ) -> Result<(), IoError> {
        // Every PLY type is exact in f64, so the cast back in push_f64 is too.
        let x = self.ascii_number(t, what)?;
        col.push_f64(x);
        Ok(())
    }

    /// A value of type `t` as f64 (exact for every PLY type), parsed in place.
    #[inline]
    fn ascii_number(&mut self, t: TypeName, what: &dyn Fn() -> String) -> Result<f64, IoError> {
        self.ascii_token(t, what, number_token)
    }

    /// An integer of type `t` (a count or a face index), parsed in place.
    #[inline]
    fn ascii_int(&mut self, t: TypeName, what: &dyn Fn() -> String) -> Result<i64, IoError> {
        self.ascii_token(t, what, int_token)
    }

    /// The token `parse` reads after any spaces, the cursor moved past it.
    #[inline(always)]
    fn ascii_token<T>(
        &mut self,
        t: TypeName,
        what: &dyn Fn() -> String,
        parse: impl Fn(&[u8], Scalar) -> Option<(T, usize)>,
    ) -> Result<T, IoError> {
        self.skip_spaces();
        match parse(&self.bytes[self.pos..], t.scalar) {
            Some((x, n)) => {
                self.pos += n;
                Ok(x)
            }
            None => Err(self.value_error(t, what)),
        }
    }

    // Out of line, so that the per-value paths stay small enough to inline.
    #[cold]
    #[inline(never)]
    fn value_error(&self, t: TypeName, what: &dyn Fn() -> String) -> IoError {
        self.syntax_here(expected_value(t, what))
    }
}

/// A number of type `s` at the start of `b` that ends at a blank or at the
/// end of the file: its value as f64 and its length.
#[inline(always)]
fn number_token(b: &[u8], s: Scalar) -> Option<(f64, usize)> {
    let (x, n) = match s {
        Scalar::F32 => number::parse_partial::<f32>(b).map(|(x, n)| (f64::from(x), n))?,
        Scalar::F64 => number::parse_partial::<f64>(b)?,
        s => return int_token(b, s).map(|(x, n)| (x as f64, n)),
    };
    (n > 0 && ends_token(b, n)).then_some((x, n))
}

/// An integer within the range of `s` at the start of `b`, ending at a
/// blank or at the end of the file: its value and length.
#[inline(always)]
fn int_token(b: &[u8], s: Scalar) -> Option<(i64, usize)> {
    let (lo, hi) = s.int_range();
    int_prefix(b).filter(|&(x, n)| (lo..=hi).contains(&x) && ends_token(b, n))
}

fn ends_token(b: &[u8], n: usize) -> bool {
    b.get(n).is_none_or(u8::is_ascii_whitespace)
}

fn expected_value(t: TypeName, what: &dyn Fn() -> String) -> String {
    let kind = if t.scalar.is_float() {
        "a number"
    } else {
        "an integer"
    };
    format!("{kind} ({}) for {}", t.as_str(), what())
}

/// A decimal integer with optional sign at the start of `s`, and its
/// length; None when there are no digits or more than 18.
#[inline(always)]
fn int_prefix(s: &[u8]) -> Option<(i64, usize)> {
    let (neg, sign) = match s.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let mut x = 0u64;
    let end = number::digits(s, sign, &mut x);
    if end == sign || end - sign > 18 {
        return None;
    }
    let x = x as i64;
    Some((if neg { -x } else { x }, end))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `float x y z` vertices and `list uchar int` faces in binary.
    fn binary_ply(big: bool, positions: &[[f32; 3]], faces: &[Vec<u32>]) -> Vec<u8> {
        let order = if big { "big" } else { "little" };
        let mut b = format!(
            "ply\nformat binary_{order}_endian 1.0\nelement vertex {}\nproperty float x\n\
             property float y\nproperty float z\nelement face {}\n\
             property list uchar int vertex_indices\nend_header\n",
            positions.len(),
            faces.len()
        )
        .into_bytes();
        let word = |x: u32| {
            if big {
                x.to_be_bytes()
            } else {
                x.to_le_bytes()
            }
        };
        for p in positions {
            p.iter().for_each(|c| b.extend(word(c.to_bits())));
        }
        for f in faces {
            b.push(f.len() as u8);
            f.iter().for_each(|&v| b.extend(word(v)));
        }
        b
    }

    #[test]
    fn bulk_and_per_face_paths_read_the_same_faces() {
        let positions = [[1.5, -2.0, 0.25], [0.0, 1e-7, -0.0], [3.0, 4.0, 5.0]];
        // More than one bulk block of triangles, then quads, then a
        // quad-only body: each takes a different path.
        let tri = |i: u32| vec![i % 3, (i + 1) % 3, (i + 2) % 3];
        let mixed: Vec<Vec<u32>> = (0..5000).map(tri).chain([vec![0, 1, 2, 0]]).collect();
        let cases = [
            (0..5000).map(tri).collect::<Vec<_>>(),
            mixed,
            vec![vec![0, 1, 2, 1]; 3],
            vec![vec![2, 1, 0], vec![0, 1], vec![]],
        ];
        for big in [false, true] {
            for faces in &cases {
                let doc = read_ply(&binary_ply(big, &positions, faces), "t.ply").unwrap();
                let read: Vec<Vec<u32>> = doc.faces.iter().map(<[u32]>::to_vec).collect();
                assert_eq!(&read, faces, "big-endian: {big}");
                let expect: Vec<DVec3> = positions
                    .iter()
                    .map(|p| DVec3::from_array(p.map(f64::from)))
                    .collect();
                assert_eq!(doc.positions, expect);
            }
        }
    }

    #[test]
    fn truncated_triangles_are_reported_where_they_end() {
        let faces = vec![vec![0, 1, 2]; 3];
        for big in [false, true] {
            let mut b = binary_ply(big, &[[0.0; 3]; 3], &faces);
            b.truncate(b.len() - 2);
            let e = read_ply(&b, "t.ply").unwrap_err().to_string();
            // The error is at the list values, after the count byte.
            let at = b.len() - 10;
            assert_eq!(
                e,
                format!(
                    "t.ply: byte {at}: expected 3 list values of property `vertex_indices` \
                     of face 2 (of 3), found the end of the file"
                )
            );
        }
    }

    #[test]
    fn int_prefix_reads_signs_and_stops_at_the_first_non_digit() {
        assert_eq!(int_prefix(b"-12 "), Some((-12, 3)));
        assert_eq!(int_prefix(b"+7"), Some((7, 2)));
        assert_eq!(int_prefix(b"1.0"), Some((1, 1)));
        assert_eq!(int_prefix(b"-"), None);
        assert_eq!(int_prefix(b"x"), None);
        assert_eq!(int_prefix(b"9999999999999999999"), None);
    }
}
