//! ASCII STL: `solid … facet normal … outer loop … vertex … endloop
//! endfacet … endsolid`, read with nom token parsers and the crate's fast
//! decimal path. No line is counted while reading: an error's line is
//! found from its byte offset, on the error path only.

use nom::bytes::complete::tag_no_case;
use nom::character::complete::multispace0;
use nom::{IResult, Parser};

use super::binary::{first_non_finite, note_non_finite};
use super::{Solid, StlData, StlEncoding, MAX_FACETS};
use crate::io::error::{excerpt, IoError, Location};
use crate::io::number;
use crate::io::warning::{Quirks, WarningKind};

/// Whether the first word of `bytes` is `solid` (any case).
pub(super) fn starts_with_solid(bytes: &[u8]) -> bool {
    keyword(bytes, "solid").is_ok()
}

/// Whether `b` separates tokens (what `multispace0` skips).
#[inline(always)]
fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n')
}

/// Blanks, then `word` in any case, ending at a blank or the end.
#[inline(always)]
fn keyword<'a>(i: &'a [u8], word: &'static str) -> IResult<&'a [u8], ()> {
    let (i, _) = multispace0(i)?;
    let (i, _) = tag_no_case(word).parse(i)?;
    end_of_token(i)
}

/// Succeeds, consuming nothing, at a blank or the end of the input.
#[inline(always)]
fn end_of_token(i: &[u8]) -> IResult<&[u8], ()> {
    match i.first() {
        None => Ok((i, ())),
        Some(&b) if is_space(b) => Ok((i, ())),
        Some(_) => Err(nom::Err::Error(nom::error::Error::new(
            i,
            nom::error::ErrorKind::Space,
        ))),
    }
}

/// Blanks, then one decimal number ending at a blank or the end.
#[inline(always)]
fn float(i: &[u8]) -> IResult<&[u8], f32> {
    let (i, _) = multispace0(i)?;
    match number::parse_partial::<f32>(i) {
        Some((x, n)) => end_of_token(&i[n..]).map(|(i, ())| (i, x)),
        None => Err(nom::Err::Error(nom::error::Error::new(
            i,
            nom::error::ErrorKind::Float,
        ))),
    }
}

#[inline(always)]
fn triple(i: &[u8]) -> IResult<&[u8], [f32; 3]> {
    let (i, x) = float(i)?;
    let (i, y) = float(i)?;
    let (i, z) = float(i)?;
    Ok((i, [x, y, z]))
}

/// What follows and the rest of the line (without its line end, which
/// stays in what follows).
fn rest_of_line(i: &[u8]) -> (&[u8], &[u8]) {
    let end = memchr::memchr(b'\n', i).unwrap_or(i.len());
    (&i[end..], &i[..end])
}

/// The reader: the whole file, and where an error was found.
struct Reader<'a, 'q> {
    bytes: &'a [u8],
    file: &'a str,
    quirks: &'q mut Quirks<'a>,
    data: StlData,
}

/// Reads an ASCII file: one or more solids, then only blanks.
pub(super) fn read<'a>(
    bytes: &'a [u8],
    file: &'a str,
    quirks: &mut Quirks<'a>,
) -> Result<StlData, IoError> {
    let mut r = Reader {
        bytes,
        file,
        quirks,
        data: StlData {
            header: None,
            encoding: StlEncoding::Ascii,
            corners: Vec::new(),
            normals: Vec::new(),
            attributes: Vec::new(),
            solids: Vec::new(),
            warnings: Vec::new(),
        },
    };
    let mut i = bytes;
    loop {
        i = r.solid(i)?;
        let (after, _) = space(i);
        if after.is_empty() {
            break;
        }
        i = after;
    }
    if let Some(at) = first_non_finite(&r.data.corners) {
        let line = r.line_of_vertex(at);
        note_non_finite(r.quirks, file, line, &r.data.corners, at)?;
    }
    Ok(r.data)
}

/// Blanks skipped (never fails).
fn space(i: &[u8]) -> (&[u8], ()) {
    let n = i.iter().take_while(|&&b| is_space(b)).count();
    (&i[n..], ())
}

impl<'a> Reader<'a, '_> {
    /// The line holding byte offset `at` (1-based).
    fn line_at(&self, rest: &[u8]) -> Location {
        let at = self.bytes.len() - rest.len();
        Location::Line(1 + memchr::memchr_iter(b'\n', &self.bytes[..at]).count())
    }

    /// The error "expected `expected`" at the next token of `rest`.
    fn expected(&self, rest: &'a [u8], expected: &str) -> IoError {
        let (rest, _) = space(rest);
        IoError::Syntax {
            file: self.file.to_string(),
            at: self.line_at(rest),
            expected: expected.to_string(),
            found: excerpt(rest),
        }
    }

    /// `solid NAME`, its facets and `endsolid [NAME]`.
    fn solid(&mut self, i: &'a [u8]) -> Result<&'a [u8], IoError> {
        let (i, ()) = keyword(i, "solid").map_err(|_| self.expected(i, "`solid`"))?;
        let (mut i, name) = rest_of_line(i);
        let name = self.name(name, i)?;
        let first = self.data.normals.len() as u32;
        loop {
            if let Ok((rest, ())) = keyword(i, "endsolid") {
                let (rest, _) = rest_of_line(rest);
                let facets = first..self.data.normals.len() as u32;
                self.data.solids.push(Solid { name, facets });
                return Ok(rest);
            }
            match keyword(i, "facet") {
                Ok((rest, ())) => i = self.facet(rest)?,
                Err(_) => return Err(self.expected(i, "`facet` or `endsolid`")),
            }
        }
    }

    /// A solid's name, trimmed; lossy (with a warning) when not UTF-8.
    fn name(&mut self, raw: &[u8], after: &'a [u8]) -> Result<String, IoError> {
        let raw = raw.trim_ascii();
        let name = match std::str::from_utf8(raw) {
            Ok(s) => s.to_string(),
            Err(_) => {
                let at = self.line_at(after);
                self.quirks
                    .note(WarningKind::NotUtf8, Some(at), None, || IoError::Syntax {
                        file: self.file.to_string(),
                        at,
                        expected: "a UTF-8 solid name".to_string(),
                        found: excerpt(raw),
                    })?;
                String::from_utf8_lossy(raw).into_owned()
            }
        };
        Ok(name)
    }

    /// The rest of a facet after `facet`: `normal x y z`, `outer loop`,
    /// three vertices, `endloop`, `endfacet`.
    #[inline(always)]
    fn facet(&mut self, i: &'a [u8]) -> Result<&'a [u8], IoError> {
        if self.data.normals.len() as u64 >= MAX_FACETS {
            return Err(self.too_many(i));
        }
        let (i, ()) = keyword(i, "normal").map_err(|_| self.expected(i, "`normal`"))?;
        let (i, n) = triple(i).map_err(|_| self.expected_number(i))?;
        let (i, ()) = keyword(i, "outer").map_err(|_| self.expected(i, "`outer loop`"))?;
        let (mut i, ()) = keyword(i, "loop").map_err(|_| self.expected(i, "`loop`"))?;
        for k in 0..3 {
            i = match keyword(i, "vertex") {
                Ok((rest, ())) => {
                    let (rest, c) = triple(rest).map_err(|_| self.expected_number(rest))?;
                    self.data.corners.push(c);
                    rest
                }
                Err(_) => return Err(self.short_facet(i, k)),
            };
        }
        let (i, ()) = keyword(i, "endloop").map_err(|_| self.long_facet(i))?;
        let (i, ()) = keyword(i, "endfacet").map_err(|_| self.expected(i, "`endfacet`"))?;
        self.data.normals.push(n);
        Ok(i)
    }

    /// The error for a bad coordinate where `rest` starts the triple.
    #[cold]
    fn expected_number(&self, rest: &'a [u8]) -> IoError {
        // Point at the number that failed, not the first of the three.
        let mut i = rest;
        while let Ok((after, _)) = float(i) {
            i = after;
        }
        self.expected(i, "a number")
    }

    /// A facet that reached `endloop` (or something else) after `k < 3` vertices.
    #[cold]
    fn short_facet(&self, i: &'a [u8], k: usize) -> IoError {
        if keyword(i, "endloop").is_ok() {
            let (i, _) = space(i);
            return IoError::Invalid {
                file: self.file.to_string(),
                at: Some(self.line_at(i)),
                message: format!("a facet with {k} vertices; an STL facet has exactly three"),
            };
        }
        self.expected(i, "`vertex`")
    }

    /// A facet whose third vertex is followed by a fourth, or by no `endloop`.
    #[cold]
    fn long_facet(&self, i: &'a [u8]) -> IoError {
        if keyword(i, "vertex").is_ok() {
            let (i, _) = space(i);
            return IoError::Invalid {
                file: self.file.to_string(),
                at: Some(self.line_at(i)),
                message: "a facet with a fourth vertex; an STL facet has exactly three \
                          (triangulate polygons before writing STL)"
                    .to_string(),
            };
        }
        self.expected(i, "`endloop` after the third vertex")
    }

    #[cold]
    fn too_many(&self, i: &'a [u8]) -> IoError {
        IoError::Invalid {
            file: self.file.to_string(),
            at: Some(self.line_at(i)),
            message: format!(
                "more than {MAX_FACETS} facets, whose corners 32-bit vertex ids cannot number"
            ),
        }
    }

    /// The line of the `at`-th `vertex` statement (error path only).
    #[cold]
    fn line_of_vertex(&self, at: usize) -> Location {
        let mut seen = 0;
        let mut i = self.bytes;
        while !i.is_empty() {
            if let Ok((rest, ())) = keyword(i, "vertex") {
                if seen == at {
                    let (i, _) = space(i);
                    return self.line_at(i);
                }
                seen += 1;
                i = rest;
            } else {
                let (rest, _) = space(i);
                let n = rest.iter().take_while(|&&b| !is_space(b)).count();
                i = &rest[n..];
            }
        }
        self.line_at(i)
    }
}

#[cfg(test)]
mod tests {
    use super::super::read;
    use crate::io::error::IoError;
    use crate::io::warning::{ReadOptions, WarningKind};

    const TRIANGLE: &str = "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  \
                            vertex 0 1 0\n endloop\nendfacet\n";

    fn lenient(text: &str) -> Result<super::StlData, IoError> {
        read(text.as_bytes(), "a.stl", &ReadOptions::default())
    }

    fn message(text: &str) -> String {
        lenient(text).unwrap_err().to_string()
    }

    #[test]
    fn reads_a_triangle_with_its_name() {
        let d = lenient(&format!("solid my part 1\n{TRIANGLE}endsolid my part 1\n")).unwrap();
        assert_eq!(
            d.corners,
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
        );
        assert_eq!(d.normals, [[0.0, 0.0, 1.0]]);
        assert_eq!(d.solids[0].name, "my part 1");
        assert!(d.attributes.is_empty() && d.header.is_none() && d.warnings.is_empty());
    }

    #[test]
    fn several_solids_mixed_case_tabs_and_crlf() {
        let second = TRIANGLE.replace('\n', "\r\n\t").replace("vertex", "VeRtEx");
        let text = format!(
            "SOLID a\r\n{TRIANGLE}{TRIANGLE}EndSolid\r\n\r\n\tsolid\r\n{second}endsolid other\r\n"
        );
        let d = lenient(&text).unwrap();
        let ranges: Vec<_> = d
            .solids
            .iter()
            .map(|s| (s.name.as_str(), s.facets.clone()))
            .collect();
        assert_eq!(ranges, [("a", 0..2), ("", 2..3)]);
    }

    #[test]
    fn errors_name_the_line_and_what_was_expected() {
        let four = TRIANGLE.replace(" endloop", " vertex 1 1 0\n endloop");
        assert_eq!(
            message(&format!("solid\n{four}endsolid\n")),
            "a.stl: line 7: a facet with a fourth vertex; an STL facet has exactly three \
             (triangulate polygons before writing STL)"
        );
        let two = TRIANGLE.replace("  vertex 0 1 0\n", "");
        assert_eq!(
            message(&format!("solid\n{two}endsolid\n")),
            "a.stl: line 6: a facet with 2 vertices; an STL facet has exactly three"
        );
        let no_endloop = TRIANGLE.replace(" endloop\n", "");
        assert_eq!(
            message(&format!("solid\n{no_endloop}endsolid\n")),
            "a.stl: line 7: expected `endloop` after the third vertex, found `endfacet`"
        );
        assert_eq!(
            message(&format!(
                "solid\n{}endsolid\n",
                TRIANGLE.replace("1 0 0", "1 0x 0")
            )),
            "a.stl: line 5: expected a number, found `0x 0`"
        );
        assert_eq!(
            message(&format!("solid\n{TRIANGLE}")),
            "a.stl: line 9: expected `facet` or `endsolid`, found the end of the file"
        );
        assert_eq!(
            message(&format!("solid\n{TRIANGLE}endsolid\nfacet")),
            "a.stl: line 10: expected `solid`, found `facet`"
        );
    }

    #[test]
    fn non_finite_coordinates_warn_with_their_line_or_refuse() {
        let text = format!(
            "solid\n{TRIANGLE}{}endsolid\n",
            TRIANGLE.replace("1 0 0", "nan 0 inf")
        );
        let d = lenient(&text).unwrap();
        let w = &d.warnings[0];
        assert_eq!(
            (w.kind, w.line, w.count),
            (WarningKind::NonFiniteCoordinate, Some(12), 1)
        );
        assert!(d.corners[4][0].is_nan() && d.corners[4][2].is_infinite());
        let strict = read(
            text.as_bytes(),
            "a.stl",
            &ReadOptions::default().strict(true),
        );
        assert!(matches!(strict, Err(IoError::Strict(_))));
    }

    #[test]
    fn keywords_must_end_at_a_blank() {
        assert_eq!(
            message(&format!("solid\nfacets normal{}", &TRIANGLE[12..])),
            "a.stl: line 2: expected `facet` or `endsolid`, found `facets normal 0 0 1`"
        );
    }

    #[test]
    fn quick_and_general_number_paths_agree() {
        let text = format!(
            "solid\n{}endsolid\n",
            TRIANGLE.replace("1 0 0", "1.25e-3 -0.5 7")
        );
        let quick = lenient(&text).unwrap();
        let general = crate::io::quick::without(|| lenient(&text).unwrap());
        assert_eq!(quick, general);
    }
}
