//! The OBJ reader: one logical line at a time (`\` joins lines), numbers
//! by [`number`] (fast-float2 behind it), face corners by nom. Plain `v`
//! and `f` lines, nearly all of any file, are read straight from the bytes
//! first ([`Reader::plain_line`]); anything else takes the general path.

use std::borrow::Cow;
use std::collections::BTreeMap;

use glam::DVec3;
use nom::character::complete::char;
use nom::combinator::opt;
use nom::sequence::preceded;
use nom::{IResult, Parser};

use super::{ObjState, NO_INDEX};
use crate::io::attributes::{
    land, Attribute, Column, CornerPool, Element, Property, PropertyData, Scalar, Semantic,
};
use crate::io::bridge::color_columns;
use crate::io::error::{excerpt, IoError, Location};
use crate::io::ply::{complete_table, default_face_element};
use crate::io::warning::Quirks;
use crate::io::{number, quick, Document, ReadOptions, WarningKind};
use crate::FaceList;

/// Statements we keep verbatim without interpreting them.
const KEPT_VERBATIM: &[&[u8]] = &[
    b"vp",
    b"cstype",
    b"deg",
    b"bmat",
    b"step",
    b"curv",
    b"curv2",
    b"surf",
    b"parm",
    b"trim",
    b"hole",
    b"scrv",
    b"sp",
    b"end",
    b"con",
    b"mg",
    b"bevel",
    b"c_interp",
    b"d_interp",
    b"lod",
    b"usemap",
    b"maplib",
    b"shadow_obj",
    b"trace_obj",
    b"ctech",
    b"stech",
];

const STATEMENT_FORM: &str = "an OBJ statement (v, vt, vn, f, l, p, o, g, s, usemtl, mtllib, …)";

/// Parses a whole OBJ file leniently.
#[cfg(test)]
pub(crate) fn read_obj(bytes: &[u8], file: &str) -> Result<Document, IoError> {
    read_obj_with(bytes, file, &ReadOptions::default())
}

/// Parses a whole OBJ file; a UTF-8 byte order mark is skipped.
pub(crate) fn read_obj_with(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let mut r = Reader {
        file,
        line: 0,
        quirks: Quirks::new(file, options),
        doc: Document::default(),
        face_offsets: vec![0],
        face_indices: Vec::new(),
        ..Reader::default()
    };
    let mut lines = LogicalLines {
        bytes,
        pos: 0,
        number: 0,
    };
    loop {
        let plain = quick::enabled()
            .then(|| r.plain_line(bytes, lines.pos))
            .flatten();
        if let Some(end) = plain {
            lines.pos = end;
            lines.number += 1;
            continue;
        }
        let Some((number, line)) = lines.next() else {
            break;
        };
        r.line = number;
        r.statement(&line)?;
    }
    r.finish(bytes)
}

#[derive(Default)]
struct Reader<'a> {
    file: &'a str,
    line: usize,
    quirks: Quirks<'a>,
    doc: Document,
    face_offsets: Vec<u32>,
    face_indices: Vec<u32>,
    state: ObjState,
    state_ids: BTreeMap<ObjState, u32>,
    /// Reused by every face so that reading allocates nothing per face.
    corner_buf: Vec<Corner>,
    /// `w` of each `v` line so far (1.0 where a line had none); empty
    /// until a line has one. It becomes the vertex property `w`.
    weights: Vec<f64>,
    /// Colour of each `v` line so far (`None` on plain lines); empty until
    /// a line has one. They become the vertex `red green blue [alpha]`.
    colors: Vec<Option<[f64; 3]>>,
    /// Alpha of each `v` line so far (1.0 without one); empty until a line has one.
    alphas: Vec<f64>,
    /// The state statements since the last face or line, and the number of
    /// faces and lines before them; at the end of the file they become
    /// `ObjData::trailing`. Faces do not clear this (they cost nothing
    /// extra); the next state statement does, seeing that the counts moved.
    pending_states: ((usize, usize), Vec<String>),
    /// `vt` and `vn` lines and the corners' references to them.
    pools: Pools,
}

/// `vt` and `vn` lines, and per face corner the index of each (or
/// [`NO_INDEX`]; empty until a corner has one), until `finish` lands them
/// in the face element as per-corner attributes.
#[derive(Default)]
struct Pools {
    texcoords: Vec<[f64; 3]>,
    /// How many numbers each `vt` line gave (1 to 3).
    dims: Vec<u8>,
    normals: Vec<[f64; 3]>,
    corner_texcoords: Vec<u32>,
    corner_normals: Vec<u32>,
}

/// Physical lines joined where one ends in `\`, with the first line's number.
struct LogicalLines<'a> {
    bytes: &'a [u8],
    pos: usize,
    number: usize,
}

impl<'a> LogicalLines<'a> {
    fn physical(&mut self) -> Option<&'a [u8]> {
        if self.pos >= self.bytes.len() {
            return None;
        }
        let rest = &self.bytes[self.pos..];
        let end = memchr::memchr(b'\n', rest);
        self.pos += end.map_or(rest.len(), |e| e + 1);
        self.number += 1;
        let line = &rest[..end.unwrap_or(rest.len())];
        Some(line.strip_suffix(b"\r").unwrap_or(line))
    }

    fn next(&mut self) -> Option<(usize, Cow<'a, [u8]>)> {
        let first = self.physical()?;
        let number = self.number;
        // A comment ends at its line, whatever its last character.
        let is_comment = first.iter().find(|&&b| !is_blank(b)) == Some(&b'#');
        let Some(head) = first.strip_suffix(b"\\").filter(|_| !is_comment) else {
            return Some((number, Cow::Borrowed(first)));
        };
        let mut joined = head.to_vec();
        while let Some(next) = self.physical() {
            joined.push(b' ');
            match next.strip_suffix(b"\\") {
                Some(h) => joined.extend_from_slice(h),
                None => {
                    joined.extend_from_slice(next);
                    break;
                }
            }
        }
        Some((number, Cow::Owned(joined)))
    }
}

/// A logical line taken apart: a comment, or a statement.
enum Parts<'a> {
    /// The text after `#`.
    Comment(&'a [u8]),
    /// The keyword, its trimmed arguments, and the whole trimmed statement,
    /// a trailing `# comment` cut off.
    Statement {
        keyword: &'a [u8],
        rest: &'a [u8],
        line: &'a [u8],
    },
}

fn parts(line: &[u8]) -> Parts<'_> {
    let start = line
        .iter()
        .position(|&b| !is_blank(b))
        .unwrap_or(line.len());
    if let Some(text) = line[start..].strip_prefix(b"#") {
        return Parts::Comment(text);
    }
    let line = trim(memchr::memchr(b'#', line).map_or(line, |i| &line[..i]));
    let split = line.iter().position(|&b| is_blank(b)).unwrap_or(line.len());
    Parts::Statement {
        keyword: &line[..split],
        rest: trim(&line[split..]),
        line,
    }
}

/// The line of the `n`-th (from 0) statement with `keyword` (`f`: face `n`,
/// `l`: polyline `n`), found by reading the file again: only error paths
/// ask, so the reader keeps no line per face.
pub(crate) fn locate_statement(bytes: &[u8], keyword: &[u8], n: usize) -> Option<Location> {
    let mut lines = LogicalLines {
        bytes,
        pos: 0,
        number: 0,
    };
    std::iter::from_fn(|| lines.next())
        .filter(
            |(_, line)| matches!(parts(line), Parts::Statement { keyword: k, .. } if k == keyword),
        )
        .nth(n)
        .map(|(number, _)| Location::Line(number))
}

fn is_blank(b: u8) -> bool {
    b == b' ' || b == b'\t' || b == b'\r' || b == 0x0c
}

fn trim(mut s: &[u8]) -> &[u8] {
    while let [b, rest @ ..] = s {
        if !is_blank(*b) {
            break;
        }
        s = rest;
    }
    while let [rest @ .., b] = s {
        if !is_blank(*b) {
            break;
        }
        s = rest;
    }
    s
}

impl Reader<'_> {
    fn error(&self, expected: impl Into<String>, found: &[u8]) -> IoError {
        self.error_found(expected, &excerpt(found))
    }

    fn error_found(&self, expected: impl Into<String>, found: &str) -> IoError {
        IoError::Syntax {
            file: self.file.to_string(),
            at: Location::Line(self.line),
            expected: expected.into(),
            found: found.to_string(),
        }
    }

    fn statement(&mut self, line: &[u8]) -> Result<(), IoError> {
        let (keyword, rest, line) = match parts(line) {
            Parts::Comment(text) => {
                let text = text.strip_prefix(b" ").unwrap_or(text);
                let text = self.text(text)?;
                self.doc.comments.push(text);
                return Ok(());
            }
            Parts::Statement {
                keyword,
                rest,
                line,
            } => (keyword, rest, line),
        };
        match keyword {
            b"" => Ok(()),
            b"v" => self.vertex(rest),
            b"vt" => self.texcoord(rest),
            b"vn" => self.normal(rest),
            b"f" => self.face(rest),
            b"l" => self.polyline(rest),
            b"p" => self.point(rest),
            b"o" | b"g" | b"s" | b"usemtl" => self.set_state(keyword, rest),
            b"mtllib" => self.mtllib(rest),
            k if KEPT_VERBATIM.contains(&k) => {
                let text = self.text(line)?;
                self.doc.extras.obj.other.push(text);
                Ok(())
            }
            // Control bytes in a keyword mean binary data, not a statement.
            k if k.iter().any(|&b| b < 0x20 || b == 0x7f) => Err(self.error(STATEMENT_FORM, line)),
            // The OBJ spec: readers ignore what they do not support.
            _ => self.quirk(WarningKind::UnknownStatement, Some(keyword), |r| {
                r.error(STATEMENT_FORM, line)
            }),
        }
    }

    /// Notes a quirk at the current line; strict, `refusal` is the error.
    fn quirk(
        &mut self,
        kind: WarningKind,
        detail: Option<&[u8]>,
        refusal: impl FnOnce(&Self) -> IoError,
    ) -> Result<(), IoError> {
        if self.quirks.is_strict() {
            return Err(refusal(self));
        }
        let at = Some(Location::Line(self.line));
        self.quirks.record(kind, at, 1, detail);
        Ok(())
    }

    /// `mtllib a.mtl b.mtl`: one library per blank-separated name.
    fn mtllib(&mut self, rest: &[u8]) -> Result<(), IoError> {
        for name in rest.split(|&b| is_blank(b)).filter(|t| !t.is_empty()) {
            let name = self.text(name)?;
            self.doc.extras.obj.mtllibs.push(name);
        }
        Ok(())
    }

    /// `s` as text; bytes that are not UTF-8 are read lossily (a quirk).
    fn text(&mut self, s: &[u8]) -> Result<String, IoError> {
        if let Ok(text) = std::str::from_utf8(s) {
            return Ok(text.to_string());
        }
        self.quirk(WarningKind::NotUtf8, None, |r| r.error("UTF-8 text", s))?;
        Ok(String::from_utf8_lossy(s).into_owned())
    }

    /// Up to `N` numbers; returns how many there were.
    fn numbers<const N: usize>(
        &self,
        mut s: &[u8],
        form: &str,
    ) -> Result<([f64; N], usize), IoError> {
        let mut out = [0.0; N];
        let mut n = 0;
        loop {
            s = trim(s);
            if s.is_empty() {
                return Ok((out, n));
            }
            let parsed = number::parse_partial::<f64>(s);
            let (x, len) = parsed
                .filter(|&(_, len)| s.get(len).is_none_or(|&b| is_blank(b)))
                .ok_or_else(|| self.error(form, s))?;
            if n == N {
                return Err(self.error(form, s));
            }
            out[n] = x;
            n += 1;
            s = &s[len..];
        }
    }

    /// The two statements that make up nearly every file, `v x y z` and
    /// `f a b c …` with plain positive indices, single-space separated,
    /// without comments, read straight from the file bytes at `pos` (the
    /// start of a line). Returns where the next line starts, or `None`,
    /// having changed nothing, for any other line: [`Reader::statement`]
    /// reads it (and reports what is wrong with it).
    #[inline]
    fn plain_line(&mut self, b: &[u8], pos: usize) -> Option<usize> {
        match b.get(pos..pos + 2)? {
            b"v " => self.plain_vertex(b, pos + 2),
            b"f " => self.plain_face(b, pos + 2),
            _ => None,
        }
    }

    #[inline]
    fn plain_vertex(&mut self, b: &[u8], mut i: usize) -> Option<usize> {
        let mut v = [0.0; 3];
        for (k, x) in v.iter_mut().enumerate() {
            if k > 0 {
                i = (b.get(i) == Some(&b' ')).then_some(i + 1)?;
            }
            let (value, n) = number::parse_partial::<f64>(&b[i..])?;
            *x = value;
            i += n;
        }
        let next = line_end(b, i)?;
        self.add_vertex(v, 3);
        Some(next)
    }

    #[inline]
    fn plain_face(&mut self, b: &[u8], mut i: usize) -> Option<usize> {
        let before = self.face_indices.len();
        let next = loop {
            // Nine digits at most, so that the index fits in u32 below
            // NO_INDEX; index 0 is an error, which the general path reports.
            let Some((v, end)) = number::short_uint(b, i).filter(|&(v, _)| v > 0) else {
                break None;
            };
            self.face_indices.push(v - 1);
            i = end;
            match b.get(i) {
                Some(b' ') => i += 1,
                _ => break line_end(b, i),
            }
        };
        // Fewer than three corners is a quirk the general path reports.
        if next.is_none() || self.face_indices.len() - before < 3 {
            self.face_indices.truncate(before);
            return None;
        }
        // As add_face does for corners without texture coordinates or normals.
        let added = self.face_indices.len() - before;
        let pools = &mut self.pools;
        for refs in [&mut pools.corner_texcoords, &mut pools.corner_normals] {
            if !refs.is_empty() {
                refs.resize(refs.len() + added, NO_INDEX);
            }
        }
        self.end_face();
        next
    }

    fn vertex(&mut self, rest: &[u8]) -> Result<(), IoError> {
        let form = "`v x y z`, `v x y z w`, `v x y z r g b` or `v x y z r g b a`";
        let (v, n) = self.numbers::<7>(rest, form)?;
        if !matches!(n, 3 | 4 | 6 | 7) {
            return Err(self.error(form, rest));
        }
        self.add_vertex(v, n);
        Ok(())
    }

    /// A `v` line's position, and its `w` or colour when it has 4, 6 or 7 values.
    fn add_vertex<const N: usize>(&mut self, v: [f64; N], n: usize) {
        let k = self.doc.positions.len();
        match n {
            4 => backfill(&mut self.weights, k, 1.0).push(v[3]),
            6 | 7 => backfill(&mut self.colors, k, None).push(Some([v[3], v[4], v[5]])),
            _ => {}
        }
        if n == 7 {
            backfill(&mut self.alphas, k, 1.0).push(v[6]);
        } else if !self.alphas.is_empty() {
            self.alphas.push(1.0);
        }
        if n != 4 && !self.weights.is_empty() {
            self.weights.push(1.0);
        }
        if !matches!(n, 6 | 7) && !self.colors.is_empty() {
            self.colors.push(None);
        }
        self.doc.positions.push(DVec3::new(v[0], v[1], v[2]));
    }

    fn texcoord(&mut self, rest: &[u8]) -> Result<(), IoError> {
        let (uvw, n) = self.numbers::<3>(rest, "`vt u [v [w]]`")?;
        if n == 0 {
            return Err(self.error("`vt u [v [w]]`", rest));
        }
        self.pools.texcoords.push(uvw);
        self.pools.dims.push(n as u8);
        Ok(())
    }

    fn normal(&mut self, rest: &[u8]) -> Result<(), IoError> {
        let (v, n) = self.numbers::<3>(rest, "`vn x y z`")?;
        if n != 3 {
            return Err(self.error("`vn x y z`", rest));
        }
        self.pools.normals.push(v);
        Ok(())
    }

    /// Turns a 1-based or negative (relative) OBJ index into a 0-based one.
    fn resolve(&self, index: i64, count: usize, what: &str, token: &[u8]) -> Result<u32, IoError> {
        let resolved = match index {
            0 => {
                return Err(self.error(
                    format!("a non-zero {what} index (OBJ counts from 1)"),
                    token,
                ))
            }
            i if i > 0 => i - 1,
            i => count as i64 + i,
        };
        if resolved < 0 {
            return Err(self.error(
                format!("a relative {what} index within the {count} defined so far"),
                token,
            ));
        }
        u32::try_from(resolved)
            .ok()
            .filter(|&r| r != NO_INDEX)
            .ok_or_else(|| self.error(format!("a {what} index below 2^32 - 1"), token))
    }

    /// The corners of a face, line or point statement, into the reused buffer.
    fn corners(&mut self, rest: &[u8], form: &str) -> Result<Vec<Corner>, IoError> {
        let mut out = std::mem::take(&mut self.corner_buf);
        out.clear();
        for token in rest.split(|&b| is_blank(b)).filter(|t| !t.is_empty()) {
            let (v, t, n) = match corner(token) {
                Ok((b"", c)) => c,
                // `v/vt/` and `v//`, as some exporters write them.
                Ok((b"/", c)) => {
                    self.quirk(WarningKind::CornerTrailingSlash, None, |r| {
                        r.error(form, token)
                    })?;
                    c
                }
                _ => return Err(self.error(form, token)),
            };
            let counts = (
                self.doc.positions.len(),
                self.pools.texcoords.len(),
                self.pools.normals.len(),
            );
            let opt = |x: Option<i64>, count, what| {
                x.map(|x| self.resolve(x, count, what, token)).transpose()
            };
            out.push(Corner {
                v: self.resolve(v, counts.0, "vertex", token)?,
                t: opt(t, counts.1, "texture coordinate")?.unwrap_or(NO_INDEX),
                n: opt(n, counts.2, "normal")?.unwrap_or(NO_INDEX),
            });
        }
        if out.is_empty() {
            return Err(self.error_found(form, "the end of the line"));
        }
        Ok(out)
    }

    fn face(&mut self, rest: &[u8]) -> Result<(), IoError> {
        const FORM: &str = "face corners `v`, `v/vt`, `v//vn` or `v/vt/vn`";
        if trim(rest).is_empty() {
            return self.quirk(WarningKind::ShortFace, None, |r| {
                r.error_found(FORM, "the end of the line")
            });
        }
        let corners = self.corners(rest, FORM)?;
        if corners.len() < 3 {
            self.corner_buf = corners;
            return self.quirk(WarningKind::ShortFace, None, |r| {
                r.error("a face of at least three corners", rest)
            });
        }
        self.add_face(&corners);
        self.corner_buf = corners;
        Ok(())
    }

    fn add_face(&mut self, corners: &[Corner]) {
        let before = self.face_indices.len();
        let obj = &mut self.pools;
        let with_t = keep(
            &mut obj.corner_texcoords,
            before,
            corners.iter().any(|c| c.t != NO_INDEX),
        );
        let with_n = keep(
            &mut obj.corner_normals,
            before,
            corners.iter().any(|c| c.n != NO_INDEX),
        );
        for c in corners {
            self.face_indices.push(c.v);
            if with_t {
                obj.corner_texcoords.push(c.t);
            }
            if with_n {
                obj.corner_normals.push(c.n);
            }
        }
        self.end_face();
    }

    /// Closes the face whose corners were just pushed.
    fn end_face(&mut self) {
        self.face_offsets.push(self.face_indices.len() as u32);
        if !self.state_ids.is_empty() {
            let id = self.state_id();
            self.doc.extras.obj.face_states.push(id);
        }
    }

    fn polyline(&mut self, rest: &[u8]) -> Result<(), IoError> {
        let form = "line points `v` or `v/vt`";
        let corners = self.corners(rest, form)?;
        if corners.iter().any(|c| c.n != NO_INDEX) {
            return Err(self.error(form, rest));
        }
        let before = self.doc.extras.obj.lines.n_corners();
        let obj = &mut self.doc.extras.obj;
        if keep(
            &mut obj.line_texcoords,
            before,
            corners.iter().any(|c| c.t != NO_INDEX),
        ) {
            obj.line_texcoords.extend(corners.iter().map(|c| c.t));
        }
        obj.lines
            .push(&corners.iter().map(|c| c.v).collect::<Vec<_>>());
        if !self.state_ids.is_empty() {
            let id = self.state_id();
            self.doc.extras.obj.line_states.push(id);
        }
        Ok(())
    }

    fn point(&mut self, rest: &[u8]) -> Result<(), IoError> {
        let form = "point vertices `v`";
        let corners = self.corners(rest, form)?;
        if corners.iter().any(|c| c.n != NO_INDEX || c.t != NO_INDEX) {
            return Err(self.error(form, rest));
        }
        self.doc
            .extras
            .obj
            .points
            .push(&corners.iter().map(|c| c.v).collect::<Vec<_>>());
        Ok(())
    }

    fn set_state(&mut self, keyword: &[u8], rest: &[u8]) -> Result<(), IoError> {
        if self.state_ids.is_empty() {
            // The first state statement: everything so far had the default state.
            self.state_ids.insert(ObjState::default(), 0);
            self.doc.extras.obj.states.push(ObjState::default());
            self.doc.extras.obj.face_states = vec![0; self.face_offsets.len() - 1];
            self.doc.extras.obj.line_states = vec![0; self.doc.extras.obj.lines.len()];
        }
        let text = self.text(rest)?;
        let counts = self.element_counts();
        let (since, pending) = &mut self.pending_states;
        if *since != counts {
            *since = counts;
            pending.clear();
        }
        let keyword_text = String::from_utf8_lossy(keyword);
        // A second statement of a kind before any face: the first named
        // something without faces, which only its text can keep.
        let same_kind = |p: &String| p.split(' ').next() == Some(&*keyword_text);
        if let Some(at) = pending.iter().position(same_kind) {
            let faces = counts.0 as u32;
            self.doc
                .extras
                .obj
                .unused_states
                .push((faces, pending.remove(at)));
        }
        pending.push(if text.is_empty() {
            keyword_text.into_owned()
        } else {
            format!("{keyword_text} {text}")
        });
        let value = Some(text);
        match keyword {
            b"o" => self.state.object = value,
            b"g" => self.state.group = value,
            b"s" => self.state.smoothing = value,
            _ => self.state.material = value,
        }
        Ok(())
    }

    /// How many faces and lines were read so far.
    fn element_counts(&self) -> (usize, usize) {
        (self.face_offsets.len() - 1, self.doc.extras.obj.lines.len())
    }

    fn state_id(&mut self) -> u32 {
        if let Some(&id) = self.state_ids.get(&self.state) {
            return id;
        }
        let id = self.doc.extras.obj.states.len() as u32;
        self.doc.extras.obj.states.push(self.state.clone());
        self.state_ids.insert(self.state.clone(), id);
        id
    }

    fn finish(mut self, bytes: &[u8]) -> Result<Document, IoError> {
        if self.pending_states.0 == self.element_counts() {
            self.doc.extras.obj.trailing = std::mem::take(&mut self.pending_states.1);
        }
        self.doc.faces = FaceList::from_parts(
            std::mem::take(&mut self.face_offsets),
            std::mem::take(&mut self.face_indices),
        )
        .map_err(|_| IoError::Invalid {
            file: self.file.to_string(),
            at: None,
            message: "more face corners than chimesh's u32 indices can address".into(),
        })?;
        self.drop_missing_references(bytes)?;
        self.land_vertex_properties();
        self.land_corner_properties();
        self.doc.warnings = self.quirks.finish();
        Ok(self.doc)
    }
}

impl Reader<'_> {
    /// `v … r g b [a]` as the vertex `red green blue [alpha]` (typed by
    /// [`color_columns`]), which lines had one in `ObjData::colored`; and
    /// `v x y z w` as the vertex property `w` (double), as 4OFF keeps it,
    /// so that every format and `canon` see one colour and one `w`.
    /// Weights that are all 1 (the default) are no property: the writer
    /// would omit them.
    fn land_vertex_properties(&mut self) {
        let weights = self.weights.iter().any(|&w| w != 1.0);
        if self.colors.is_empty() && !weights {
            return;
        }
        let mut table = complete_table(&self.doc).into_owned();
        let Some(vertex) = table.elements.iter_mut().find(|e| e.holds_positions()) else {
            return;
        };
        if !self.colors.is_empty() {
            self.doc.extras.obj.colored = self.colors.iter().map(Option::is_some).collect();
            let channels = color_columns(&self.colors, &self.alphas);
            land(
                vertex,
                Attribute {
                    semantic: Semantic::Color,
                    channels,
                },
            );
        }
        if weights {
            vertex.push_scalar("w", Column::F64(std::mem::take(&mut self.weights)));
        }
        self.doc.attributes = table;
    }

    /// `vt` and `vn` as the face element's per-corner `texcoord` and
    /// `normal` (double, one channel per number: u v [w] as many as the
    /// longest `vt` line gave, 0 past a shorter line's own, which
    /// `ObjData::texcoord_dims` then records). A file without `vt` (or
    /// `vn`) lines has no such property; one whose lines no corner uses
    /// keeps them with an empty index.
    fn land_corner_properties(&mut self) {
        let pools = std::mem::take(&mut self.pools);
        if pools.texcoords.is_empty() && pools.normals.is_empty() {
            return;
        }
        let mut table = complete_table(&self.doc).into_owned();
        // A file of lines alone still has a face element to hold the pool
        // its lines' `vt` refer to.
        if table.face().is_none() {
            table.elements.push(default_face_element(&self.doc));
        }
        let Some(face) = table.elements.iter_mut().find(|e| e.holds_faces()) else {
            return;
        };
        let width = pools.dims.iter().copied().max().unwrap_or(0);
        if pools.dims.iter().any(|&d| d != width) {
            self.doc.extras.obj.texcoord_dims = pools.dims;
        }
        let columns = |values: &[[f64; 3]], n: usize| -> Vec<Column> {
            (0..n)
                .map(|k| Column::F64(values.iter().map(|v| v[k]).collect()))
                .collect()
        };
        let texcoord = (Semantic::Texcoord, &pools.texcoords, width as usize);
        let normal = (Semantic::Normal, &pools.normals, 3);
        let indices = [pools.corner_texcoords, pools.corner_normals];
        for ((semantic, values, n), index) in [texcoord, normal].into_iter().zip(indices) {
            if !values.is_empty() {
                let pool = CornerPool {
                    pool: columns(values, n),
                    index,
                };
                push_corner(face, semantic, pool);
            }
        }
        self.doc.attributes = table;
    }

    /// Face and line references to texture coordinates or normals past the
    /// last one the file defines become [`NO_INDEX`] (positions stand), one
    /// quirk per reference; strict, the first is the error naming its line.
    fn drop_missing_references(&mut self, bytes: &[u8]) -> Result<(), IoError> {
        let (n_texcoords, n_normals) = (self.pools.texcoords.len(), self.pools.normals.len());
        let (obj, pools) = (&mut self.doc.extras.obj, &mut self.pools);
        let checks = [
            (
                &mut pools.corner_texcoords,
                n_texcoords,
                WarningKind::MissingTexcoord,
                &self.doc.faces,
                "face",
                &b"f"[..],
            ),
            (
                &mut pools.corner_normals,
                n_normals,
                WarningKind::MissingNormal,
                &self.doc.faces,
                "face",
                b"f",
            ),
            (
                &mut obj.line_texcoords,
                n_texcoords,
                WarningKind::MissingTexcoord,
                &obj.lines,
                "line",
                b"l",
            ),
        ];
        for (refs, count, kind, list, owner, keyword) in checks {
            let missing = |i: &u32| *i != NO_INDEX && *i as usize >= count;
            let Some(corner) = refs.iter().position(missing) else {
                continue;
            };
            let item = list.offsets().partition_point(|&o| o as usize <= corner) - 1;
            let at = locate_statement(bytes, keyword, item);
            let dropped = refs[corner..].iter().filter(|i| missing(i)).count();
            let what = match kind {
                WarningKind::MissingNormal => "normal",
                _ => "texture coordinate",
            };
            let refused = u64::from(refs[corner]) + 1;
            self.quirks
                .note_many(kind, at, dropped, None, || IoError::Invalid {
                    file: self.file.to_string(),
                    at,
                    message: format!(
                    "{owner} {item} refers to {what} {refused} but the file defines only {count}"
                ),
                })?;
            refs[corner..]
                .iter_mut()
                .filter(|i| missing(i))
                .for_each(|i| *i = NO_INDEX);
            // No reference left: as if the file had given none.
            if refs.iter().all(|&i| i == NO_INDEX) {
                refs.clear();
            }
        }
        Ok(())
    }
}

/// Appends the per-corner attribute `pool` of meaning `semantic` to the
/// face element, declared as a list of its pool's type.
fn push_corner(face: &mut Element, semantic: Semantic, pool: CornerPool) {
    let item = pool.pool.first().map_or(Scalar::F64, Column::scalar);
    face.properties.push(Property {
        name: semantic.name().into(),
        kind: pool.list_kind(item),
        data: PropertyData::Corner(pool),
    });
}

/// Whether a per-corner array is kept: once any corner has a value, every
/// earlier corner gets [`NO_INDEX`] and every later one an entry.
fn keep(v: &mut Vec<u32>, corners_before: usize, any_here: bool) -> bool {
    if any_here && v.is_empty() {
        v.resize(corners_before, NO_INDEX);
    }
    any_here || !v.is_empty()
}

/// Pads `v` with `fill` up to length `k` (values before the first explicit one).
fn backfill<T: Clone>(v: &mut Vec<T>, k: usize, fill: T) -> &mut Vec<T> {
    if v.len() < k {
        v.resize(k, fill);
    }
    v
}

/// Where the line ending at `i` (at LF, CRLF, a last CR or the end of the
/// file, as [`LogicalLines`] ends lines) is followed by the next one.
#[inline]
fn line_end(b: &[u8], i: usize) -> Option<usize> {
    match b.get(i..) {
        Some([b'\n', ..]) | Some([b'\r']) => Some(i + 1),
        Some([b'\r', b'\n', ..]) => Some(i + 2),
        Some([]) => Some(i),
        _ => None,
    }
}

struct Corner {
    v: u32,
    t: u32,
    n: u32,
}

/// A signed decimal index (nom's generic `i64` parser is several times slower).
fn integer(i: &[u8]) -> IResult<&[u8], i64> {
    let sign = usize::from(matches!(i.first(), Some(b'-' | b'+')));
    let digits = i[sign..].iter().take_while(|b| b.is_ascii_digit()).count();
    if digits == 0 || digits > 18 {
        return Err(nom::Err::Error(nom::error::Error::new(
            i,
            nom::error::ErrorKind::Digit,
        )));
    }
    let x = i[sign..sign + digits]
        .iter()
        .fold(0i64, |x, &d| x * 10 + i64::from(d - b'0'));
    Ok((&i[sign + digits..], if i[0] == b'-' { -x } else { x }))
}

/// `v`, `v/vt`, `v//vn` or `v/vt/vn`.
type RawCorner = (i64, Option<i64>, Option<i64>);

fn corner(i: &[u8]) -> IResult<&[u8], RawCorner> {
    let (i, v) = integer(i)?;
    let (i, rest) = opt(preceded(
        char('/'),
        (opt(integer), opt(preceded(char('/'), integer))),
    ))
    .parse(i)?;
    let (t, n) = rest.unwrap_or((None, None));
    Ok((i, (v, t, n)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_lines_read_as_the_general_path_reads_them() {
        // Each pair: a line the fast path takes, and one it leaves to the
        // general path (extra blanks, a comment, a tab) with the same meaning.
        let fast = b"v 1 2.5 -3\nv 0.1 0 1e3\nv 1 1 1\nf 1 2 3\nf 3 2 1\n";
        let general = b"v  1 2.5 -3\nv 0.1 0 1e3 # c\nv\t1 1 1\nf 1 2 3 \nf  3 2 1\n";
        let a = read_obj(fast, "a.obj").unwrap();
        let b = read_obj(general, "b.obj").unwrap();
        assert_eq!(a.positions, b.positions);
        assert_eq!(a.faces, b.faces);
        assert_eq!(a.positions[1], DVec3::new(0.1, 0.0, 1000.0));
        // Index 0 and out-of-u32 indices fall through to the general errors.
        let e = read_obj(b"v 0 0 0\nf 0 1 1\n", "c.obj").unwrap_err();
        assert!(e.to_string().contains("non-zero vertex index"), "{e}");
        let big = read_obj(b"v 0 0 0\nf 1 1 9999999999\n", "d.obj").unwrap_err();
        assert!(big.to_string().contains("below 2^32 - 1"), "{big}");
    }

    #[test]
    fn statements_are_located_by_their_first_line() {
        let b = b"v 0 0 0\n# f 1 1 1\nf 1 \\\n 1 1\n  f 1 1 1 # x\nl 1 1\nvt 0\nl 1/2 1\n";
        assert_eq!(locate_statement(b, b"f", 0), Some(Location::Line(3)));
        assert_eq!(locate_statement(b, b"f", 1), Some(Location::Line(5)));
        assert_eq!(locate_statement(b, b"f", 2), None);
        let strict = ReadOptions::default().strict(true);
        let e = read_obj_with(b, "l.obj", &strict).unwrap_err().to_string();
        assert_eq!(
            e,
            "l.obj: line 8: line 1 refers to texture coordinate 2 but the file defines only 1"
        );
        // Lenient: the reference is dropped, the line stands.
        let doc = read_obj(b, "l.obj").unwrap();
        assert_eq!(doc.extras.obj.lines.len(), 2);
        assert!(doc.extras.obj.line_texcoords.is_empty());
        assert_eq!(
            doc.warnings[0].to_string(),
            "l.obj: line 8: dropped 1 reference to a texture coordinate the file does not define"
        );
    }

    #[test]
    fn corner_forms() {
        assert_eq!(corner(b"3"), Ok((&b""[..], (3, None, None))));
        assert_eq!(corner(b"3/-1"), Ok((&b""[..], (3, Some(-1), None))));
        assert_eq!(corner(b"3//2"), Ok((&b""[..], (3, None, Some(2)))));
        assert_eq!(corner(b"3/4/5"), Ok((&b""[..], (3, Some(4), Some(5)))));
        assert_eq!(corner(b"3/4/").map(|r| r.0), Ok(&b"/"[..]));
    }

    #[test]
    fn continuation_joins_lines_and_keeps_first_number() {
        let mut l = LogicalLines {
            bytes: b"a \\\r\nb\\\nc\nd",
            pos: 0,
            number: 0,
        };
        assert_eq!(
            l.next().map(|(n, s)| (n, s.into_owned())),
            Some((1, b"a  b c".to_vec()))
        );
        assert_eq!(
            l.next().map(|(n, s)| (n, s.into_owned())),
            Some((4, b"d".to_vec()))
        );
        assert!(l.next().is_none());
    }
}
