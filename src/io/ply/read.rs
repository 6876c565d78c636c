//! PLY bodies: ascii, binary little- and big-endian, into typed columns.
//!
//! Binary reading has two tight loops for the layouts nearly every tool
//! writes (fixed-size scalar elements such as `float x y z …`, and faces
//! that are a single `list uchar int|uint` property, little-endian); every
//! other layout goes through a general per-property loop. Before anything
//! is allocated for an element, its declared count is checked against the
//! bytes left, so a tiny file declaring billions of elements is an error.

use glam::DVec3;

use super::column::{Column, Scalar, TypeName};
use super::header::{parse_header, ElementDecl, Header};
use super::{Encoding, PlyElement, PlyProperty, PlyTable, PropertyData, PropertyKind};
use crate::io::error::{excerpt, IoError, Location};
use crate::io::Document;
use crate::FaceList;

/// Parses a whole PLY file.
pub(crate) fn read_ply(bytes: &[u8], file: &str) -> Result<Document, IoError> {
    let header = parse_header(bytes, file)?;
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
        let roles = roles(&header, k)?;
        elements.push(match header.encoding {
            Encoding::Ascii => body.ascii_element(decl, &roles)?,
            _ => body.binary_element(decl, &roles)?,
        });
    }
    body.finish(header, elements)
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
fn roles(header: &Header, k: usize) -> Result<Vec<Role>, IoError> {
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
                file: String::new(),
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
                (Role::Position(a), _) => {
                    if *a == 0 {
                        self.positions = vec![DVec3::ZERO; count];
                    }
                    Sink::Position(*a)
                }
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

    fn finish_element(decl: &ElementDecl, count: usize, sinks: Vec<Sink>) -> PlyElement {
        let properties = decl
            .properties
            .iter()
            .zip(sinks)
            .map(|(p, sink)| PlyProperty {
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
        PlyElement {
            name: decl.name.clone(),
            count,
            properties,
        }
    }

    fn finish(self, header: Header, elements: Vec<PlyElement>) -> Result<Document, IoError> {
        let mut warnings = Vec::new();
        let trailing = &self.bytes[self.pos..];
        let ignorable =
            header.encoding == Encoding::Ascii && trailing.iter().all(u8::is_ascii_whitespace);
        if !trailing.is_empty() && !ignorable {
            warnings.push(format!(
                "{}: {} bytes after the last element were ignored (from byte {})",
                self.file,
                trailing.len(),
                self.pos
            ));
        }
        let faces =
            FaceList::from_parts(self.offsets, self.indices).map_err(|_| IoError::Invalid {
                file: self.file.to_string(),
                message: "more face corners than chimesh's u32 indices can address".into(),
            })?;
        Ok(Document {
            positions: self.positions,
            faces,
            comments: header.comments,
            ply: PlyTable {
                elements,
                obj_info: header.obj_info,
            },
            warnings,
            ..Document::default()
        })
    }
}

// ---------------------------------------------------------------- binary

fn list_offset_overflow(file: &str) -> IoError {
    IoError::Invalid {
        file: file.to_string(),
        message: "a list property holds more than 2^32 - 1 values".into(),
    }
}

impl<'a> Body<'a> {
    fn binary_element(
        &mut self,
        decl: &ElementDecl,
        roles: &[Role],
    ) -> Result<PlyElement, IoError> {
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
        } else if !(roles == [Role::FaceIndices] && self.fast_faces(decl, count)?) {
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
            fill_positions(&mut self.positions, body, stride, axes, self.big);
        }
        self.pos += count * stride;
    }

    /// `list uchar int|uint` faces, little-endian: the common layout, read
    /// in a tight loop. Returns false (consuming nothing) for other layouts.
    fn fast_faces(&mut self, decl: &ElementDecl, count: usize) -> Result<bool, IoError> {
        let PropertyKind::List { count: c, item } = decl.properties[0].kind else {
            return Ok(false);
        };
        if self.big || c.scalar != Scalar::U8 || !matches!(item.scalar, Scalar::I32 | Scalar::U32) {
            return Ok(false);
        }
        let bytes = self.bytes;
        let mut pos = self.pos;
        let word = |b: &[u8]| u32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        let (faces_before, corners_before) = (self.offsets.len(), self.indices.len());
        for _ in 0..count {
            let n = bytes.get(pos).copied().map(usize::from);
            let end = n.map(|n| pos + 1 + 4 * n).filter(|&e| e <= bytes.len());
            let (Some(n), Some(end)) = (n, end) else {
                // Truncated: undo, and let the general loop report where.
                self.offsets.truncate(faces_before);
                self.indices.truncate(corners_before);
                return Ok(false);
            };
            let corners = &bytes[pos + 1..end];
            if n == 3 {
                self.indices.extend_from_slice(&[
                    word(&corners[0..]),
                    word(&corners[4..]),
                    word(&corners[8..]),
                ]);
            } else {
                corners
                    .chunks_exact(4)
                    .for_each(|b| self.indices.push(word(b)));
            }
            self.offsets.push(self.indices.len() as u32);
            pos = end;
        }
        self.pos = pos;
        Ok(true)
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

fn fill_positions(
    positions: &mut [DVec3],
    body: &[u8],
    stride: usize,
    axes: [(usize, Scalar); 3],
    big: bool,
) {
    let f32_at =
        |r: &[u8], o: usize| f32::from_le_bytes([r[o], r[o + 1], r[o + 2], r[o + 3]]) as f64;
    let records = body.chunks_exact(stride);
    if !big && axes.iter().all(|a| a.1 == Scalar::F32) {
        let [(ox, _), (oy, _), (oz, _)] = axes;
        for (p, r) in positions.iter_mut().zip(records) {
            *p = DVec3::new(f32_at(r, ox), f32_at(r, oy), f32_at(r, oz));
        }
    } else {
        for (p, r) in positions.iter_mut().zip(records) {
            let get = |(o, s): (usize, Scalar)| raw_f64(s, &r[o..o + s.size()], big);
            *p = DVec3::new(get(axes[0]), get(axes[1]), get(axes[2]));
        }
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

fn raw_i64(s: Scalar, b: &[u8], big: bool) -> i64 {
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
    fn ascii_element(&mut self, decl: &ElementDecl, roles: &[Role]) -> Result<PlyElement, IoError> {
        // Each value takes at least one digit and one separator.
        let count = self.check_count(decl, 2 * decl.properties.len())?;
        let mut sinks = self.sinks(decl, roles, count);
        // Records without properties are empty; there is nothing to read.
        let records = if decl.properties.is_empty() { 0 } else { count };
        for i in 0..records {
            self.skip_blank_lines();
            for (p, sink) in decl.properties.iter().zip(sinks.iter_mut()) {
                let what = || format!("property `{}` of {} {i} (of {count})", p.name, decl.name);
                self.ascii_property(p.kind, sink, i, &what)?;
            }
            self.end_of_line(&|| {
                format!("{} {i} ({} properties)", decl.name, decl.properties.len())
            })?;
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
                let n = self.ascii_number(count, &|| format!("the list length of {}", what()))?;
                if n < 0.0 {
                    return Err(
                        self.syntax_here(format!("a non-negative list length for {}", what()))
                    );
                }
                self.ascii_list(n as usize, item, sink, what)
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
                    let v = self.ascii_number(item, what)?;
                    self.indices.push(v as i64 as u32);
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
    fn ascii_number(&mut self, t: TypeName, what: &dyn Fn() -> String) -> Result<f64, IoError> {
        self.skip_spaces();
        let rest = &self.bytes[self.pos..];
        let parsed = match t.scalar {
            Scalar::F32 => fast_float2::parse_partial::<f32, _>(rest)
                .ok()
                .map(|(x, n)| (f64::from(x), n)),
            Scalar::F64 => fast_float2::parse_partial::<f64, _>(rest).ok(),
            s => {
                let (lo, hi) = s.int_range();
                int_prefix(rest)
                    .filter(|(x, _)| (lo..=hi).contains(x))
                    .map(|(x, n)| (x as f64, n))
            }
        };
        match parsed {
            Some((x, n)) if n > 0 && rest.get(n).is_none_or(u8::is_ascii_whitespace) => {
                self.pos += n;
                Ok(x)
            }
            _ => Err(self.syntax_here(expected_value(t, what))),
        }
    }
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
fn int_prefix(s: &[u8]) -> Option<(i64, usize)> {
    let (neg, sign) = match s.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let digits = s[sign..].iter().take_while(|b| b.is_ascii_digit()).count();
    if digits == 0 || digits > 18 {
        return None;
    }
    let x = s[sign..sign + digits]
        .iter()
        .fold(0i64, |x, &d| x * 10 + i64::from(d - b'0'));
    Some((if neg { -x } else { x }, sign + digits))
}

#[cfg(test)]
mod tests {
    use super::*;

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
