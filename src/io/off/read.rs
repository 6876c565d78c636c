//! The OFF reader (text; `binary.rs` reads `OFF BINARY`): a nom parse of the header keyword, then one record per
//! line with content (`#` starts a comment anywhere, also after values;
//! blank lines and leading whitespace are skipped). Numbers go through the
//! text readers' fast path (`number.rs`).
//!
//! Colours are decided per attribute for the whole file, as Geomview
//! does: when every value is written as an integer and one is above 1,
//! they are 0–255 (stored `uchar`, so they round-trip bit-exactly);
//! otherwise they are fractions 0–1 (stored `double`, like every other
//! OFF number, since the text says nothing of a narrower type).

use glam::DVec3;
use nom::branch::alt;
use nom::bytes::complete::tag;
use nom::multi::many0;
use nom::{IResult, Parser};

use super::Header;
use crate::io::attributes::{
    land, Attribute, Column, PropertyData, PropertyKind, Scalar, Semantic, TypeName,
};
use crate::io::error::{excerpt, IoError, Location};
use crate::io::ply::complete_table;
use crate::io::warning::Quirks;
use crate::io::{number, Document, ReadOptions, WarningKind};
use crate::FaceList;

/// What the reader expects where the header keyword should be.
const KEYWORD: &str =
    "an OFF header keyword (`OFF`, `COFF`, `NOFF`, `CNOFF`, `STOFF`, `4OFF`, `nOFF`, …)";

/// The header keyword's prefixes in any order, each at most once, then
/// `OFF`; whether they were in Geomview's order `[ST][C][N][4][n]`.
fn keyword(s: &[u8]) -> IResult<&[u8], (Header, bool)> {
    let prefix = alt((tag(&b"ST"[..]), tag("C"), tag("N"), tag("4"), tag("n")));
    let (rest, (prefixes, _)) = (many0(prefix), tag(&b"OFF"[..])).parse(s)?;
    let rank = |p: &[u8]| GEOMVIEW_ORDER.iter().position(|&q| q == p);
    let ranks: Vec<Option<usize>> = prefixes.iter().map(|p| rank(p)).collect();
    let mut seen = [false; 5];
    for r in ranks.iter().flatten() {
        if std::mem::replace(&mut seen[*r], true) {
            // A prefix twice (`CCOFF`) is no header at all.
            return Err(nom::Err::Error(nom::error::Error::new(
                s,
                nom::error::ErrorKind::Verify,
            )));
        }
    }
    let at = |p: &[u8]| prefixes.iter().position(|&q| q == p);
    let header = Header {
        texcoords: seen[0],
        colors: seen[1],
        normals: seen[2],
        homogeneous: seen[3],
        dimension: seen[4],
        color_first: matches!((at(b"N"), at(b"C")), (Some(n), Some(c)) if n < c),
    };
    Ok((rest, (header, ranks.is_sorted())))
}

/// Geomview's prefixes, in the order its documentation writes them.
const GEOMVIEW_ORDER: [&[u8]; 5] = [b"ST", b"C", b"N", b"4", b"n"];

/// The keyword at the start of `text` and the rest of its line; a keyword
/// must end at a blank, a digit (counts fused to it: `OFF8 6 12`) or the
/// line's end, so that `OFFSET` is not OFF.
fn header_keyword(text: &[u8]) -> Option<(&[u8], Header, bool)> {
    let (rest, (header, in_order)) = keyword(text).ok()?;
    match rest.first() {
        None => Some((rest, header, in_order)),
        Some(b) if b.is_ascii_whitespace() || b.is_ascii_digit() => Some((rest, header, in_order)),
        Some(_) => None,
    }
}

/// The length of the keyword at the start of `first`.
fn header_len(first: &[u8]) -> usize {
    memchr::memmem::find(first, b"OFF").map_or(first.len(), |n| n + 3)
}

/// Whether the first bytes of a stream begin an OFF file: the keyword is
/// the first thing after blanks and `#` comment lines.
pub(crate) fn looks_off(head: &[u8]) -> bool {
    let mut lines = Lines::new(head);
    lines.record().is_some_and(|t| header_keyword(t).is_some())
}

/// The lines of a file with content, without comments and blanks.
struct Lines<'a> {
    bytes: &'a [u8],
    /// Where the next line starts.
    next: usize,
    /// The number of the line last returned (1-based).
    line: usize,
    comments: Vec<String>,
    /// The first comment line that is not UTF-8, and how many there are.
    not_utf8: Option<(usize, usize)>,
}

impl<'a> Lines<'a> {
    fn new(bytes: &'a [u8]) -> Self {
        Lines {
            bytes,
            next: 0,
            line: 0,
            comments: Vec::new(),
            not_utf8: None,
        }
    }

    /// The next line with content, trimmed, its comment (kept) cut off.
    fn record(&mut self) -> Option<&'a [u8]> {
        self.record_span()
            .map(|(start, end)| &self.bytes[start..end])
    }

    /// Where the next line with content starts and ends in the file,
    /// trimmed, its comment (kept) cut off. One search finds the line's
    /// end or its comment, whichever comes first: most lines have none.
    #[inline]
    fn record_span(&mut self) -> Option<(usize, usize)> {
        while self.next < self.bytes.len() {
            let start = self.next;
            let rest = &self.bytes[start..];
            let stop = memchr::memchr2(b'\n', b'#', rest).unwrap_or(rest.len());
            let end = match rest.get(stop) {
                Some(b'#') => {
                    let eol = memchr::memchr(b'\n', &rest[stop..]).map_or(rest.len(), |n| stop + n);
                    self.comment(&rest[stop + 1..eol]);
                    self.next = start + eol + 1;
                    stop
                }
                _ => {
                    self.next = start + stop + 1;
                    stop
                }
            };
            self.line += 1;
            let (from, to) = trimmed(&rest[..end]);
            if from < to {
                return Some((start + from, start + to));
            }
        }
        None
    }

    fn comment(&mut self, text: &[u8]) {
        let text = text.trim_ascii();
        if std::str::from_utf8(text).is_err() {
            let (first, count) = self.not_utf8.unwrap_or((self.line, 0));
            self.not_utf8 = Some((first, count + 1));
        }
        self.comments
            .push(String::from_utf8_lossy(text).into_owned());
    }

    fn at(&self) -> Location {
        Location::Line(self.line)
    }

    /// Bytes after the line last returned.
    fn left(&self) -> usize {
        self.bytes.len().saturating_sub(self.next)
    }
}

/// The bounds of `text` without its leading and trailing blanks.
#[inline]
fn trimmed(text: &[u8]) -> (usize, usize) {
    let from = text
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .unwrap_or(text.len());
    let to = text
        .iter()
        .rposition(|b| !b.is_ascii_whitespace())
        .map_or(from, |n| n + 1);
    (from, to)
}

fn fields(text: &[u8]) -> impl Iterator<Item = &[u8]> {
    text.split(u8::is_ascii_whitespace)
        .filter(|t| !t.is_empty())
}

/// The header's counts and what each vertex line holds.
#[derive(Clone, Copy, Debug)]
pub(super) struct Layout {
    pub(super) header: Header,
    vertices: usize,
    faces: usize,
    /// `OFF BINARY`: the rest of the file is big-endian binary.
    binary: bool,
}

impl Layout {
    /// Values on a vertex line besides its colour.
    pub(super) fn plain_values(&self) -> usize {
        let h = self.header;
        3 + usize::from(h.homogeneous) + 3 * usize::from(h.normals) + 2 * usize::from(h.texcoords)
    }
}

/// One file being read: its lines, name and quirks.
struct Reader<'a, 'q> {
    lines: Lines<'a>,
    file: &'a str,
    quirks: Quirks<'q>,
    /// The line of each face kept, when an error's place is being looked for.
    face_lines: Option<Vec<usize>>,
}

impl<'a> Reader<'a, '_> {
    fn syntax(&self, expected: impl Into<String>, found: String) -> IoError {
        IoError::Syntax {
            file: self.file.to_string(),
            at: self.lines.at(),
            expected: expected.into(),
            found,
        }
    }

    fn invalid(&self, message: String) -> IoError {
        IoError::Invalid {
            file: self.file.to_string(),
            at: Some(self.lines.at()),
            message,
        }
    }

    /// The next record, or an error naming what was `expected` there.
    fn record(&mut self, expected: impl FnOnce() -> String) -> Result<&'a [u8], IoError> {
        let (start, end) = self.record_span(expected)?;
        Ok(&self.lines.bytes[start..end])
    }

    /// Where the next record starts and ends, or an error naming what was
    /// `expected` there.
    #[inline]
    fn record_span(
        &mut self,
        expected: impl FnOnce() -> String,
    ) -> Result<(usize, usize), IoError> {
        match self.lines.record_span() {
            Some(span) => Ok(span),
            None => {
                self.lines.line += 1;
                Err(self.syntax(expected(), "the end of the file".into()))
            }
        }
    }

    fn count(&self, token: &[u8], what: &str) -> Result<u64, IoError> {
        std::str::from_utf8(token)
            .ok()
            .and_then(|t| t.parse::<u64>().ok())
            .ok_or_else(|| self.syntax(format!("{what} (a whole number)"), excerpt(token)))
    }

    /// A face's degree or index: up to nine digits read at once (the
    /// text readers' quick path), anything longer checked against 2^32.
    fn index(&self, token: &[u8], what: &str) -> Result<u32, IoError> {
        match number::short_uint(token, 0) {
            Some((v, end)) if end == token.len() => Ok(v),
            _ => {
                let n = self.count(token, what)?;
                u32::try_from(n)
                    .map_err(|_| self.syntax(format!("{what} below 2^32"), excerpt(token)))
            }
        }
    }

    fn number(&self, token: &[u8]) -> Result<f64, IoError> {
        match number::parse_partial::<f64>(token) {
            Some((x, n)) if n == token.len() => Ok(x),
            _ => Err(self.syntax("a number", excerpt(token))),
        }
    }

    fn header(&mut self) -> Result<Layout, IoError> {
        let first = self.record(|| KEYWORD.to_string())?;
        let Some((rest, header, in_order)) = header_keyword(first) else {
            return Err(self.syntax(KEYWORD, excerpt(first)));
        };
        if !in_order {
            self.prefix_order(first)?;
        }
        let mut tokens: Vec<&[u8]> = fields(rest).collect();
        if tokens.first() == Some(&&b"BINARY"[..]) {
            // Counts and records follow the line end in big-endian binary.
            return Ok(Layout {
                header,
                vertices: 0,
                faces: 0,
                binary: true,
            });
        }
        if header.dimension {
            if tokens.is_empty() {
                tokens = fields(self.record(|| "the dimension line of nOFF".into())?).collect();
            }
            let dim = self.count(tokens.remove(0), "the dimension of nOFF")?;
            if dim != 3 {
                return Err(self.invalid(format!(
                    "nOFF of dimension {dim}: chimesh holds three-dimensional positions"
                )));
            }
        }
        if tokens.is_empty() {
            tokens = fields(self.record(|| "the vertex, face and edge counts".into())?).collect();
        }
        let &[v, f, ref rest @ ..] = tokens.as_slice() else {
            return Err(self.syntax(
                "the vertex, face and edge counts (`NVertices NFaces NEdges`)",
                excerpt(tokens.first().copied().unwrap_or_default()),
            ));
        };
        let vertices = self.count(v, "the vertex count")?;
        let faces = self.count(f, "the face count")?;
        match *rest {
            // The edge count says nothing a reader needs; it is read, not trusted.
            [] => {}
            [e] => {
                self.count(e, "the edge count")?;
            }
            [_, extra, ..] => {
                return Err(self.syntax("the end of the count line", excerpt(extra)));
            }
        }
        let layout = Layout {
            header,
            vertices: 0,
            faces: 0,
            binary: false,
        };
        self.fits(vertices, faces, &layout)?;
        Ok(Layout {
            vertices: vertices as usize,
            faces: faces as usize,
            ..layout
        })
    }

    /// A keyword whose prefixes are not in Geomview's order (MeshLab's
    /// `NCOFF`, `CSTOFF`): read, and said.
    fn prefix_order(&mut self, first: &[u8]) -> Result<(), IoError> {
        let at = Some(self.lines.at());
        let (file, line) = (self.file, self.lines.at());
        let keyword = &first[..header_len(first)];
        let found = excerpt(keyword);
        self.quirks
            .note(WarningKind::OffPrefixOrder, at, Some(keyword), || {
                IoError::Syntax {
                    file: file.to_string(),
                    at: line,
                    expected: "an OFF keyword with its prefixes in Geomview's order, \
                           [ST][C][N][4][n]OFF"
                        .into(),
                    found,
                }
            })
    }

    /// Refuses counts the bytes left cannot hold, before anything is
    /// allocated: each vertex value takes a digit and a separator, each
    /// face at least its degree and a line end.
    fn fits(&self, vertices: u64, faces: u64, layout: &Layout) -> Result<(), IoError> {
        let available = self.lines.left();
        let too_many = |element: &str, count: u64, min_bytes: usize, available: usize| {
            IoError::TooManyElements {
                file: self.file.to_string(),
                at: self.lines.next.min(self.lines.bytes.len()),
                element: element.to_string(),
                count,
                min_bytes,
                available,
            }
        };
        // The last line may lack its line end: one byte less per record is safe.
        let vertex_bytes = 2 * layout.plain_values() - 1;
        let needed = vertices.saturating_mul(vertex_bytes as u64);
        if needed > available as u64 {
            return Err(too_many("vertex", vertices, vertex_bytes, available));
        }
        let after = available - needed as usize;
        if faces > after as u64 {
            return Err(too_many("face", faces, 1, after));
        }
        Ok(())
    }
}

/// Vertex data as read, before it is typed.
#[derive(Default)]
pub(super) struct Vertices {
    pub(super) positions: Vec<DVec3>,
    pub(super) w: Vec<f64>,
    pub(super) normals: [Vec<f64>; 3],
    pub(super) texcoords: [Vec<f64>; 2],
    pub(super) colors: Colors,
}

/// Colour values as read, and what decides their storage.
#[derive(Default)]
pub(super) struct Colors {
    pub(super) channels: usize,
    pub(super) values: Vec<f64>,
    /// Every value was written as a whole number.
    integers: bool,
    /// The first line with a value above 1, and with one outside 0–255.
    above_one: Option<usize>,
    out_of_bytes: Option<usize>,
}

impl Colors {
    pub(super) fn new() -> Colors {
        Colors {
            integers: true,
            ..Colors::default()
        }
    }

    pub(super) fn push(&mut self, token: &[u8], x: f64, line: usize) {
        self.values.push(x);
        self.integers &= is_integer_text(token);
        if x > 1.0 && self.above_one.is_none() {
            self.above_one = Some(line);
        }
        if !(0.0..=255.0).contains(&x) && self.out_of_bytes.is_none() {
            self.out_of_bytes = Some(line);
        }
    }

    /// The colour as an attribute: bytes when Geomview would read 0–255,
    /// else fractions (f32 from binary OFF).
    fn into_attribute(self, file: &str, single: bool) -> Result<Option<Attribute>, IoError> {
        if self.channels == 0 {
            return Ok(None);
        }
        let bytes = self.integers && self.above_one.is_some();
        if let (true, Some(line)) = (bytes, self.out_of_bytes) {
            return Err(IoError::Invalid {
                file: file.to_string(),
                at: Some(Location::Line(line)),
                message: "a 0–255 colour value (the file's colours are whole numbers above 1) \
                          outside 0–255"
                    .into(),
            });
        }
        let n = self.channels;
        let channel = |k: usize| self.values.iter().skip(k).step_by(n).copied();
        let channels = (0..n)
            .map(|k| match bytes {
                true => Column::U8(channel(k).map(|x| x as u8).collect()),
                false => floats(channel(k).collect(), single),
            })
            .collect();
        Ok(Some(Attribute {
            semantic: Semantic::Color,
            channels,
        }))
    }
}

impl<'a> Reader<'a, '_> {
    fn vertices(&mut self, layout: &Layout) -> Result<Vertices, IoError> {
        let n = layout.vertices;
        let h = layout.header;
        let mut v = Vertices {
            positions: Vec::with_capacity(n),
            colors: Colors::new(),
            ..Vertices::default()
        };
        let plain = layout.plain_values();
        let mut first_line = 0;
        let mut tokens: Vec<&'a [u8]> = Vec::with_capacity(16);
        let mut parsed: Vec<(&'a [u8], f64)> = Vec::with_capacity(16);
        let bytes = self.lines.bytes;
        for i in 0..n {
            let (start, end) =
                self.record_span(|| format!("vertex {i} of the {n} the header declares"))?;
            // The first line decides the colour channels; after it, a line
            // of plain numbers is read in one pass, anything else token by
            // token (which also says what is wrong with it).
            let expected = plain + v.colors.channels;
            let quick = i > 0 && crate::io::quick::enabled();
            if quick && plain_numbers(bytes, start, end, expected, &mut parsed) {
                let mut values = parsed.iter().copied();
                self.vertex(|_| Ok(values.next().unwrap_or_default()), h, &mut v)?;
                continue;
            }
            tokens.clear();
            tokens.extend(fields(&bytes[start..end]));
            if i == 0 {
                first_line = self.lines.line;
                v.colors.channels = match (h.colors, tokens.len().checked_sub(plain)) {
                    (false, _) => 0,
                    (true, Some(c @ (3 | 4))) => c,
                    (true, _) => {
                        return Err(self.syntax(
                            format!(
                            "{} or {} values (coordinates, normal, r g b [a], texture coordinates)",
                            plain + 3,
                            plain + 4
                        ),
                            format!("{} values", tokens.len()),
                        ))
                    }
                };
            }
            let expected = plain + v.colors.channels;
            if tokens.len() != expected {
                return Err(self.syntax(
                    format!("{expected} values on the line of vertex {i}, as on line {first_line}"),
                    format!("{} values", tokens.len()),
                ));
            }
            let mut tokens = tokens.iter();
            self.vertex(
                |r| {
                    let t = tokens.next().copied().unwrap_or_default();
                    r.number(t).map(|x| (t, x))
                },
                h,
                &mut v,
            )?;
        }
        Ok(v)
    }

    /// One vertex line, in Geomview's order: coordinates (and `w`), normal,
    /// colour, texture coordinates; `next` gives each value with its text,
    /// or the error of a token that is not a number.
    fn vertex(
        &self,
        mut next: impl FnMut(&Self) -> Result<(&'a [u8], f64), IoError>,
        h: Header,
        v: &mut Vertices,
    ) -> Result<(), IoError> {
        let mut p = [0.0; 3];
        for c in &mut p {
            let (t, x) = next(self)?;
            if !x.is_finite() {
                return Err(self.syntax("a finite coordinate", excerpt(t)));
            }
            *c = x;
        }
        v.positions.push(DVec3::from_array(p));
        if h.homogeneous {
            v.w.push(next(self)?.1);
        }
        let line = self.lines.line;
        for part in value_order(h) {
            match part {
                Part::Normal if h.normals => {
                    for axis in &mut v.normals {
                        axis.push(next(self)?.1);
                    }
                }
                Part::Normal => {}
                Part::Color => {
                    for _ in 0..v.colors.channels {
                        let (t, x) = next(self)?;
                        v.colors.push(t, x, line);
                    }
                }
            }
        }
        if h.texcoords {
            for axis in &mut v.texcoords {
                axis.push(next(self)?.1);
            }
        }
        Ok(())
    }
}

/// Reads the record `bytes[start..end]` into `out` when it is exactly
/// `count` numbers separated by spaces or tabs; false for anything else,
/// which the token-by-token path then reads or refuses. Numbers are parsed
/// from the whole rest of the file, so that the 8-byte digit reads of
/// `number` apply up to the line's end (a number never runs past a blank).
#[inline]
fn plain_numbers<'a>(
    bytes: &'a [u8],
    start: usize,
    end: usize,
    count: usize,
    out: &mut Vec<(&'a [u8], f64)>,
) -> bool {
    out.clear();
    let mut i = start;
    for k in 0..count {
        if k > 0 {
            if !matches!(bytes.get(i), Some(b' ' | b'\t')) {
                return false;
            }
            i = skip_blanks(bytes, i);
        }
        let Some((x, len)) = number::parse_partial::<f64>(&bytes[i..]) else {
            return false;
        };
        let stop = i + len;
        if len == 0 || stop > end {
            return false;
        }
        out.push((&bytes[i..stop], x));
        i = stop;
    }
    i == end
}

/// The vertex indices of the face record `bytes[start..end]` into
/// `corners`, when they are whole numbers separated by spaces or tabs;
/// where they end, or `None` for anything else (read token by token).
#[inline]
fn plain_face(bytes: &[u8], start: usize, end: usize, corners: &mut Vec<u32>) -> Option<usize> {
    let (degree, mut i) = number::short_uint(bytes, start)?;
    corners.clear();
    for _ in 0..degree {
        if !matches!(bytes.get(i), Some(b' ' | b'\t')) {
            return None;
        }
        let (index, stop) = number::short_uint(bytes, skip_blanks(bytes, i))?;
        corners.push(index);
        i = stop;
    }
    (i == end || (i < end && matches!(bytes[i], b' ' | b'\t'))).then_some(i)
}

#[inline]
fn skip_blanks(bytes: &[u8], mut i: usize) -> usize {
    while matches!(bytes.get(i), Some(b' ' | b'\t')) {
        i += 1;
    }
    i
}

/// The normal and the colour of a vertex record.
#[derive(Clone, Copy)]
pub(super) enum Part {
    Normal,
    Color,
}

/// Which of normal and colour a vertex record gives first.
pub(super) fn value_order(h: Header) -> [Part; 2] {
    match h.color_first {
        true => [Part::Color, Part::Normal],
        false => [Part::Normal, Part::Color],
    }
}

/// `12`, `-3`: a number written without a point or an exponent.
fn is_integer_text(token: &[u8]) -> bool {
    let digits = token.strip_prefix(b"-").unwrap_or(token);
    !digits.is_empty() && digits.iter().all(u8::is_ascii_digit)
}

/// Faces as read, and the colour channels every face has (0: none).
pub(super) struct Faces {
    pub(super) list: FaceList,
    pub(super) colors: Colors,
    /// The line of the first face, whose colour count every face repeats.
    pub(super) first_line: usize,
}

impl<'a> Reader<'a, '_> {
    fn faces(&mut self, layout: &Layout) -> Result<Faces, IoError> {
        let n = layout.faces;
        // Room for the faces the header declares, as far as the bytes left
        // can hold them (`3 a b c` and a line end is 8 bytes at least), so
        // that a lying count allocates no more than the file's size.
        let room = n.min(self.lines.left() / 8);
        let mut faces = Faces {
            list: FaceList::with_capacity(room, 3 * room),
            colors: Colors::new(),
            first_line: 0,
        };
        let mut corners: Vec<u32> = Vec::with_capacity(16);
        let mut tokens: Vec<&'a [u8]> = Vec::with_capacity(16);
        let bytes = self.lines.bytes;
        for i in 0..n {
            let (start, end) =
                self.record_span(|| format!("face {i} of the {n} the header declares"))?;
            tokens.clear();
            let plain = crate::io::quick::enabled()
                .then(|| plain_face(bytes, start, end, &mut corners))
                .flatten();
            match plain {
                // Whole-number indices, read in one pass; a colour after them
                // is read token by token.
                Some(after) if after == end => {}
                Some(after) => tokens.extend(fields(&bytes[after..end])),
                None => {
                    tokens.extend(fields(&bytes[start..end]));
                    let colour = self.face_tokens(&tokens, &mut corners)?;
                    tokens.drain(..tokens.len() - colour);
                }
            }
            self.face_color(&tokens, i, &mut faces)?;
            let degree = corners.len();
            if degree < 3 {
                let at = Some(self.lines.at());
                let file = self.file;
                let line = self.lines.at();
                self.quirks
                    .note(WarningKind::ShortFace, at, None, || IoError::Syntax {
                        file: file.to_string(),
                        at: line,
                        expected: "a face of at least three vertices".into(),
                        found: format!("{degree}"),
                    })?;
                // Its colour goes with it.
                let c = faces.colors.channels;
                faces.colors.values.truncate(faces.colors.values.len() - c);
                continue;
            }
            faces.list.push(&corners);
            if let Some(lines) = &mut self.face_lines {
                lines.push(self.lines.line);
            }
        }
        Ok(faces)
    }

    /// A face record's degree and indices, token by token, into `corners`;
    /// how many tokens follow them (its colour).
    fn face_tokens(&self, tokens: &[&[u8]], corners: &mut Vec<u32>) -> Result<usize, IoError> {
        let degree = self.index(tokens[0], "the number of the face's vertices")?;
        let given = tokens.len() - 1;
        if given < degree as usize {
            return Err(self.syntax(
                format!("{degree} vertex indices (the face's first number)"),
                format!("{given}"),
            ));
        }
        let degree = degree as usize;
        corners.clear();
        for t in &tokens[1..=degree] {
            corners.push(self.index(t, "a vertex index")?);
        }
        Ok(given - degree)
    }

    /// The colour after face `i`'s indices: none, a colormap index (which
    /// names a colour the file does not hold: read past, warned), or 3 or
    /// 4 values; every face has as many as the first.
    fn face_color(&mut self, tokens: &[&[u8]], i: usize, faces: &mut Faces) -> Result<(), IoError> {
        let given = match tokens.len() {
            1 => {
                let at = Some(self.lines.at());
                let (file, line) = (self.file, self.lines.at());
                self.quirks
                    .note(WarningKind::ColormapIndex, at, Some(tokens[0]), || {
                        IoError::Syntax {
                            file: file.to_string(),
                            at: line,
                            expected: "a face colour of 3 or 4 values".into(),
                            found: "one value (a colormap index)".into(),
                        }
                    })?;
                0
            }
            n @ (0 | 3 | 4) => n,
            n => {
                return Err(self.syntax(
                    "0, 3 or 4 colour values after the face's vertex indices",
                    format!("{n} values"),
                ))
            }
        };
        if i == 0 {
            faces.colors.channels = given;
            faces.first_line = self.lines.line;
        } else if given != faces.colors.channels {
            return Err(self.syntax(
                format!(
                    "{} colour values after the indices, as on line {} (every face has a colour or none does)",
                    faces.colors.channels, faces.first_line
                ),
                format!("{given}"),
            ));
        }
        for t in &tokens[..given] {
            let x = self.number(t)?;
            faces.colors.push(t, x, self.lines.line);
        }
        Ok(())
    }

    /// Anything after the last face is read past, and said.
    fn trailing(&mut self) -> Result<(), IoError> {
        let start = self.lines.next;
        let Some(text) = self.lines.record() else {
            return Ok(());
        };
        let count = self
            .lines
            .bytes
            .len()
            .saturating_sub(start.min(self.lines.bytes.len()));
        let at = Some(self.lines.at());
        let (file, line) = (self.file, self.lines.at());
        self.quirks
            .note_many(WarningKind::TrailingBytes, at, count, None, || {
                IoError::Syntax {
                    file: file.to_string(),
                    at: line,
                    expected: "the end of the file after the last face".into(),
                    found: excerpt(text),
                }
            })
    }
}

/// Parses a whole OFF file.
pub(crate) fn read_off_with(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    parse(bytes, file, options, None).map(|(doc, _)| doc)
}

/// The line where face `face` of an OFF file starts (for errors found after reading).
pub(crate) fn locate_face(bytes: &[u8], face: usize) -> Option<Location> {
    let (_, lines) = parse(bytes, "", &ReadOptions::default(), Some(Vec::new())).ok()?;
    lines?.get(face).map(|&l| Location::Line(l))
}

fn parse(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
    face_lines: Option<Vec<usize>>,
) -> Result<(Document, Option<Vec<usize>>), IoError> {
    let mut r = Reader {
        lines: Lines::new(bytes),
        file,
        quirks: Quirks::new(file, options),
        face_lines,
    };
    let layout = r.header()?;
    if layout.binary {
        let start = r.lines.next.min(bytes.len());
        let (v, f) = super::binary::read(&bytes[start..], start, layout, &mut r.quirks, file)?;
        let doc = document(v, f, r.lines.comments, file, true)?;
        let warnings = r.quirks.finish();
        return Ok((Document { warnings, ..doc }, None));
    }
    let vertices = r.vertices(&layout)?;
    let faces = r.faces(&layout)?;
    r.trailing()?;
    if let Some((first, count)) = r.lines.not_utf8 {
        let at = Some(Location::Line(first));
        r.quirks
            .note_many(WarningKind::NotUtf8, at, count, None, || IoError::Syntax {
                file: file.to_string(),
                at: Location::Line(first),
                expected: "a UTF-8 comment".into(),
                found: "bytes that are not UTF-8".into(),
            })?;
    }
    let doc = document(vertices, faces, r.lines.comments, file, false)?;
    let warnings = r.quirks.finish();
    Ok((Document { warnings, ..doc }, r.face_lines))
}

/// `double` values, or `float` ones from binary OFF (whose values are f32).
fn floats(values: Vec<f64>, single: bool) -> Column {
    match single {
        true => Column::F32(values.into_iter().map(|x| x as f32).collect()),
        false => Column::F64(values),
    }
}

/// The document: positions and faces, the attributes landed in the
/// attribute layer under their crosswalk names, `w` as a vertex property;
/// `single` for binary OFF, whose numbers are f32.
fn document(
    v: Vertices,
    f: Faces,
    comments: Vec<String>,
    file: &str,
    single: bool,
) -> Result<Document, IoError> {
    let mut doc = Document {
        positions: v.positions,
        faces: f.list,
        comments,
        ..Document::default()
    };
    let mut table = complete_table(&doc).into_owned();
    let float = |values: Vec<f64>| floats(values, single);
    let mut vertex_attributes = Vec::new();
    if !v.normals[0].is_empty() {
        vertex_attributes.push(Attribute {
            semantic: Semantic::Normal,
            channels: v.normals.into_iter().map(float).collect(),
        });
    }
    vertex_attributes.extend(v.colors.into_attribute(file, single)?);
    if !v.texcoords[0].is_empty() {
        vertex_attributes.push(Attribute {
            semantic: Semantic::Texcoord,
            channels: v.texcoords.into_iter().map(float).collect(),
        });
    }
    if let Some(vertex) = table.elements.iter_mut().find(|e| e.holds_positions()) {
        vertex_attributes.into_iter().for_each(|a| {
            land(vertex, a);
        });
        if single {
            vertex
                .properties
                .iter_mut()
                .filter(|p| matches!(p.data, PropertyData::Position(_)))
                .for_each(|p| p.kind = PropertyKind::Scalar(TypeName::new(Scalar::F32)));
        }
        if !v.w.is_empty() {
            // 4OFF's homogeneous coordinate, as the vertex property `w` (as OBJ's).
            vertex.push_scalar("w", float(v.w));
        }
    }
    let face_color = f.colors.into_attribute(file, single)?;
    if let (Some(face), Some(c)) = (
        table.elements.iter_mut().find(|e| e.holds_faces()),
        face_color,
    ) {
        land(face, c);
    }
    doc.attributes = table;
    Ok(doc)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str, strict: bool) -> Result<Document, IoError> {
        read_off_with(
            text.as_bytes(),
            "t.off",
            &ReadOptions::default().strict(strict),
        )
    }

    #[test]
    fn keyword_prefixes_in_geomview_order() {
        let (rest, h, in_order) = header_keyword(b"STCN4nOFF 3 1 2 0").unwrap();
        assert!(in_order && !h.color_first);
        assert_eq!(rest, b" 3 1 2 0");
        assert!(h.texcoords && h.colors && h.normals && h.homogeneous && h.dimension);
        assert_eq!(h.keyword(), "STCN4nOFF");
        let (rest, h, in_order) = header_keyword(b"OFF8 6 12").unwrap();
        assert_eq!(
            (rest, h, in_order),
            (&b"8 6 12"[..], Header::default(), true)
        );
        // MeshLab's orders: prefixes N, C, ST; a colour before the normal.
        let (_, h, in_order) = header_keyword(b"NCSTOFF").unwrap();
        assert!(!in_order && h.color_first && h.normals && h.colors && h.texcoords);
        let (_, h, in_order) = header_keyword(b"CSTOFF").unwrap();
        assert!(!in_order && !h.color_first);
        // Not OFF: a word that starts like it, the prefixes out of order.
        assert!(header_keyword(b"OFFSET").is_none());
        assert!(header_keyword(b"CCOFF").is_none() && header_keyword(b"NCOF").is_none());
    }

    #[test]
    fn the_keyword_is_sniffed_after_comments_and_blanks() {
        assert!(looks_off(b"# made by hand\n\n   COFF\n3 1 0\n"));
        assert!(!looks_off(b"v 0 0 0\n"));
        assert!(!looks_off(b"# only a comment\n"));
    }

    #[test]
    fn integer_text_decides_byte_colours() {
        assert!(is_integer_text(b"255") && is_integer_text(b"-3"));
        assert!(!is_integer_text(b"1.0") && !is_integer_text(b"1e2") && !is_integer_text(b"-"));
        // Whole numbers no greater than 1 are fractions, as Geomview reads them.
        let doc = read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 0 1\n", false).unwrap();
        let a = crate::io::attributes::Attributes::of(&doc.attributes);
        assert_eq!(
            a.face(Semantic::Color).unwrap().channels[0],
            Column::F64(vec![1.0])
        );
        let err = read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 300 0 1\n", false).unwrap_err();
        assert!(
            err.to_string().contains("line 6: a 0–255 colour value"),
            "{err}"
        );
    }

    #[test]
    fn short_faces_and_trailing_text_are_quirks() {
        let text = "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n3 0 1 2\nextra\n";
        let doc = read(text, false).unwrap();
        assert_eq!(doc.faces.len(), 1);
        let kinds: Vec<WarningKind> = doc.warnings.iter().map(|w| w.kind).collect();
        assert_eq!(kinds, [WarningKind::ShortFace, WarningKind::TrailingBytes]);
        let err = read(text, true).unwrap_err().to_string();
        assert!(
            err.contains("line 6: expected a face of at least three vertices"),
            "{err}"
        );
    }

    #[test]
    fn faces_must_agree_on_colours() {
        let err = read(
            "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 0 0\n3 0 2 1\n",
            false,
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("line 7: expected 3 colour values after the indices, as on line 6"),
            "{err}"
        );
    }

    #[test]
    fn a_face_is_located_at_its_line() {
        let text = b"OFF\n# c\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n\n3 0 1 2\n3 0 1 5\n";
        assert_eq!(locate_face(text, 1), Some(Location::Line(9)));
        assert_eq!(locate_face(text, 2), None);
    }
}
