//! The PLY header: `ply`, `format`, `comment`, `obj_info`, `element`,
//! `property` and `end_header` lines (LF or CRLF), parsed with nom.

use nom::branch::alt;
use nom::bytes::complete::{tag, take_till1};
use nom::character::complete::{space0, space1, u64 as decimal};
use nom::combinator::{all_consuming, eof, rest, value};
use nom::sequence::preceded;
use nom::{IResult, Parser};

use super::Encoding;
use crate::io::attributes::{PropertyKind, TypeName};
use std::borrow::Cow;

use crate::io::error::{excerpt, IoError, Location};
use crate::io::warning::Quirks;
use crate::io::WarningKind;

#[derive(Debug)]
pub(crate) struct PropertyDecl {
    pub name: String,
    pub kind: PropertyKind,
}

#[derive(Debug)]
pub(crate) struct ElementDecl {
    pub name: String,
    /// The header line declaring it, for errors about the declaration.
    pub line: usize,
    pub count: u64,
    pub properties: Vec<PropertyDecl>,
}

#[derive(Debug)]
pub(crate) struct Header {
    pub encoding: Encoding,
    pub comments: Vec<String>,
    pub obj_info: Vec<String>,
    pub elements: Vec<ElementDecl>,
    /// Offset of the first body byte.
    pub body_start: usize,
    /// Line number of the first body line (for ascii errors).
    pub body_line: usize,
}

enum Statement<'a> {
    Format(Encoding),
    Comment(&'a str),
    ObjInfo(&'a str),
    Element(&'a str, u64),
    Property(PropertyDecl),
    EndHeader,
    /// A line without a keyword (Blender 2.4x writes `Created by Blender3D …`).
    Unknown(&'a str),
}

const UNKNOWN_FORM: &str =
    "a header line (`format`, `comment`, `obj_info`, `element`, `property` or `end_header`)";

const FORMAT_FORM: &str = "`format ascii|binary_little_endian|binary_big_endian 1.0`";
const TYPES: &str = "a PLY type (char uchar short ushort int uint float double, or int8 … float64)";

/// Parses the header of `bytes`, which must start with the `ply` line.
/// Quirks (leading blanks, lines without a keyword, text that is not
/// UTF-8) go to `quirks`.
pub(crate) fn parse_header(
    bytes: &[u8],
    file: &str,
    quirks: &mut Quirks,
) -> Result<Header, IoError> {
    let mut lines = Lines {
        bytes,
        pos: 0,
        number: 0,
    };
    let syntax = |line: usize, expected: &str, found: &[u8]| IoError::Syntax {
        file: file.to_string(),
        at: Location::Line(line),
        expected: expected.to_string(),
        found: excerpt(found),
    };
    match lines.next() {
        Some(b"ply") => {}
        Some(other) => return Err(syntax(1, "`ply` (the PLY magic line)", other)),
        None => {
            return Err(IoError::Empty {
                file: file.to_string(),
            })
        }
    }
    let mut encoding = None;
    let mut comments = Vec::new();
    let mut obj_info = Vec::new();
    let mut elements: Vec<ElementDecl> = Vec::new();
    loop {
        let Some(raw) = lines.next() else {
            return Err(syntax(lines.number + 1, "`end_header`", b""));
        };
        let n = lines.number;
        let text = header_text(raw, n, file, quirks)?;
        let parsed = statement(&text)
            .map_err(|(expected, token)| syntax(n, &expected, token.unwrap_or(&text).as_bytes()));
        match parsed? {
            Statement::Unknown(line) => {
                quirks.note(
                    WarningKind::HeaderUnknownLine,
                    Some(Location::Line(n)),
                    None,
                    || syntax(n, UNKNOWN_FORM, raw),
                )?;
                comments.push(line.to_string());
            }
            Statement::Format(e) if encoding.is_none() => encoding = Some(e),
            Statement::Format(_) => return Err(syntax(n, "a single `format` line", raw)),
            Statement::Comment(c) => comments.push(c.to_string()),
            Statement::ObjInfo(c) => obj_info.push(c.to_string()),
            Statement::Element(name, count) => elements.push(ElementDecl {
                name: name.to_string(),
                line: n,
                count,
                properties: Vec::new(),
            }),
            Statement::Property(p) => match elements.last_mut() {
                Some(e) => e.properties.push(p),
                None => {
                    return Err(syntax(
                        n,
                        "an `element` line before the first `property`",
                        raw,
                    ))
                }
            },
            Statement::EndHeader => break,
        }
    }
    let encoding = encoding.ok_or_else(|| {
        syntax(
            lines.number,
            &format!("{FORMAT_FORM} before `end_header`"),
            b"end_header",
        )
    })?;
    Ok(Header {
        encoding,
        comments,
        obj_info,
        elements,
        body_start: lines.pos,
        body_line: lines.number + 1,
    })
}

/// A header line as text without leading blanks; a line that is not UTF-8
/// is read lossily. Each of those is a quirk.
fn header_text<'a>(
    raw: &'a [u8],
    n: usize,
    file: &str,
    quirks: &mut Quirks,
) -> Result<Cow<'a, str>, IoError> {
    let at = Some(Location::Line(n));
    let syntax = |expected: &str| IoError::Syntax {
        file: file.to_string(),
        at: Location::Line(n),
        expected: expected.to_string(),
        found: excerpt(raw),
    };
    let start = raw.iter().take_while(|&&b| b == b' ' || b == b'\t').count();
    if start > 0 {
        quirks.note(WarningKind::HeaderBlanks, at, None, || syntax(UNKNOWN_FORM))?;
    }
    let raw = &raw[start..];
    if std::str::from_utf8(raw).is_err() {
        quirks.note(WarningKind::NotUtf8, at, None, || {
            syntax("an ASCII header line")
        })?;
    }
    Ok(String::from_utf8_lossy(raw))
}

/// Physical lines without their LF or CRLF.
struct Lines<'a> {
    bytes: &'a [u8],
    pos: usize,
    number: usize,
}

impl<'a> Lines<'a> {
    fn next(&mut self) -> Option<&'a [u8]> {
        if self.pos >= self.bytes.len() {
            return None;
        }
        let rest = &self.bytes[self.pos..];
        let end = rest.iter().position(|&b| b == b'\n');
        self.pos += end.map_or(rest.len(), |e| e + 1);
        self.number += 1;
        let line = &rest[..end.unwrap_or(rest.len())];
        Some(line.strip_suffix(b"\r").unwrap_or(line))
    }
}

/// What was expected, and the offending word when it is not the whole line.
type Expected<'a> = (String, Option<&'a str>);

/// One header line, or the form that was expected for its keyword.
fn statement(line: &str) -> Result<Statement<'_>, Expected<'_>> {
    let keyword = line.split([' ', '\t']).next().unwrap_or("");
    let (parsed, form): (IResult<&str, Statement<'_>>, String) = match keyword {
        "format" => (
            all_consuming(format_line).parse(line),
            FORMAT_FORM.to_string(),
        ),
        "comment" => (
            free_text("comment").map(Statement::Comment).parse(line),
            "`comment TEXT`".into(),
        ),
        "obj_info" => (
            free_text("obj_info").map(Statement::ObjInfo).parse(line),
            "`obj_info TEXT`".into(),
        ),
        "element" => (
            all_consuming(element_line).parse(line),
            "`element NAME COUNT`".into(),
        ),
        "property" => return property_line(line),
        "end_header" => (
            all_consuming((tag("end_header"), space0))
                .map(|_| Statement::EndHeader)
                .parse(line),
            "`end_header`".into(),
        ),
        _ => return Ok(Statement::Unknown(line)),
    };
    parsed.map(|(_, s)| s).map_err(|_| (form, None))
}

fn word(i: &str) -> IResult<&str, &str> {
    take_till1(|c: char| c == ' ' || c == '\t').parse(i)
}

fn format_line(i: &str) -> IResult<&str, Statement<'_>> {
    let encoding = alt((
        value(Encoding::Ascii, tag("ascii")),
        value(Encoding::BinaryLe, tag("binary_little_endian")),
        value(Encoding::BinaryBe, tag("binary_big_endian")),
    ));
    (tag("format"), space1, encoding, space1, tag("1.0"), space0)
        .map(|(_, _, e, ..)| Statement::Format(e))
        .parse(i)
}

/// `keyword`, then everything after one separating blank, kept verbatim.
fn free_text<'a>(
    keyword: &'static str,
) -> impl Parser<&'a str, Output = &'a str, Error = nom::error::Error<&'a str>> {
    preceded(
        tag(keyword),
        alt((eof, preceded(alt((tag(" "), tag("\t"))), rest))),
    )
}

fn element_line(i: &str) -> IResult<&str, Statement<'_>> {
    (tag("element"), space1, word, space1, decimal, space0)
        .map(|(_, _, name, _, n, _)| Statement::Element(name, n))
        .parse(i)
}

fn property_line(line: &str) -> Result<Statement<'_>, Expected<'_>> {
    let words: Vec<&str> = line.split([' ', '\t']).filter(|w| !w.is_empty()).collect();
    let ty = |w| TypeName::parse(w).ok_or((TYPES.to_string(), Some(w)));
    match words.as_slice() {
        ["property", "list", count, item, name] => {
            let count = ty(count)?;
            if count.scalar.is_float() {
                return Err(("an integer list count type".into(), Some(words[2])));
            }
            Ok(Statement::Property(PropertyDecl {
                name: name.to_string(),
                kind: PropertyKind::List {
                    count,
                    item: ty(item)?,
                },
            }))
        }
        ["property", "list", ..] => Err(("`property list COUNT_TYPE ITEM_TYPE NAME`".into(), None)),
        ["property", t, name] => Ok(Statement::Property(PropertyDecl {
            name: name.to_string(),
            kind: PropertyKind::Scalar(ty(t)?),
        })),
        _ => Err((
            "`property TYPE NAME` or `property list COUNT_TYPE ITEM_TYPE NAME`".into(),
            None,
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::attributes::Scalar;
    use crate::io::ReadOptions;

    fn parse(text: &str) -> Result<Header, String> {
        let mut quirks = Quirks::new("t.ply", &ReadOptions::default());
        parse_header(text.as_bytes(), "t.ply", &mut quirks).map_err(|e| e.to_string())
    }

    #[test]
    fn reads_every_statement_with_crlf() {
        let h = parse("ply\r\nformat binary_big_endian 1.0\r\ncomment  two  spaces\r\nobj_info x\r\nelement vertex 3\r\nproperty float32 x\r\nproperty list uint16 int8 v\r\nend_header\r\nBODY").unwrap();
        assert_eq!(h.encoding, Encoding::BinaryBe);
        assert_eq!(h.comments, [" two  spaces"]);
        assert_eq!(h.obj_info, ["x"]);
        assert_eq!(h.elements[0].count, 3);
        assert_eq!(
            h.elements[0].properties[0].kind,
            PropertyKind::Scalar(TypeName {
                scalar: Scalar::F32,
                alias: true
            })
        );
        assert!(
            matches!(h.elements[0].properties[1].kind, PropertyKind::List { count, .. } if count.scalar == Scalar::U16)
        );
        assert_eq!(&"ply\r\nformat binary_big_endian 1.0\r\ncomment  two  spaces\r\nobj_info x\r\nelement vertex 3\r\nproperty float32 x\r\nproperty list uint16 int8 v\r\nend_header\r\nBODY"[h.body_start..], "BODY");
        assert_eq!(h.body_line, 9);
    }

    #[test]
    fn rejects_bad_lines_with_line_numbers() {
        let e = parse("ply\nformat ascii 2.0\nend_header\n").unwrap_err();
        assert!(e.contains("line 2: expected `format"), "{e}");
        let e = parse("ply\nformat ascii 1.0\nproperty float x\nend_header\n").unwrap_err();
        assert!(e.contains("line 3: expected an `element` line"), "{e}");
        let e =
            parse("ply\nformat ascii 1.0\nelement v 1\nproperty list float int x\nend_header\n")
                .unwrap_err();
        assert!(e.contains("integer list count type"), "{e}");
        let e = parse("ply\nformat ascii 1.0\nelement v -1\n").unwrap_err();
        assert!(e.contains("line 3: expected `element NAME COUNT`"), "{e}");
        let e = parse("ply\nformat ascii 1.0\n").unwrap_err();
        assert!(
            e.contains("line 3: expected `end_header`, found the end of the file"),
            "{e}"
        );
    }
}
