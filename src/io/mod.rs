//! PLY, OBJ, OFF and STL interchange.
//!
//! [`read`] turns a file into a [`Document`]: positions and a
//! [`FaceList`](crate::FaceList) for the mesh layer, plus every other thing
//! the file held (all PLY elements and properties with their declared types;
//! OBJ texture coordinates, normals, per-corner indices, lines, groups,
//! materials and comments). [`write`](fn@write) puts it back, atomically. Converting
//! between the formats maps normals, colours and texture coordinates and
//! names whatever the target cannot carry in [`WriteReport::dropped`].
//!
//! Any of them may be gzipped ([`Compression`]): `scan.ply.gz` is read and
//! written through gzip, and gzip data is recognised by its magic bytes
//! whatever the name.
//!
//! Writing to a `.ply` path defaults to binary little-endian: it is exact,
//! compact and the fastest to read back; ask for [`Format::PlyAscii`] (the
//! CLI's `--to ply`) to get text.

mod atomic;
pub mod attributes;
mod bridge;
mod document;
mod error;
mod groups;
mod gzip;
mod locate;
mod number;
pub mod obj;
pub mod off;
pub mod ply;
mod quick;
mod source;
mod split;
pub mod stl;
mod triangulate;
mod validate;
mod warning;

use std::path::Path;

pub use atomic::write_atomic;
pub use document::{BadCorner, Document, Extras};
pub use error::{IoError, Location};
pub use groups::FaceGroups;
pub use gzip::Compression;
pub use locate::{face_location, locate_face, placed};
pub use source::Input;
pub use split::{split_vertices, vertices_to_split};
pub use triangulate::triangulate;
pub use validate::{DocumentError, Referent};
pub use warning::{ReadOptions, Warning, WarningKind, MAX_DETAIL};

/// A file encoding chimesh reads and writes. Everything that differs by
/// format is a `match` on this enum; what each format can carry is its
/// [`Family`](attributes::Family)'s column of the [crosswalk](attributes::CROSSWALK).
// Exhaustive inside the crate (every match names each format); other crates
// must allow for more.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// ASCII PLY.
    PlyAscii,
    /// Binary little-endian PLY (what `.ply` is written as).
    PlyBinaryLe,
    /// Binary big-endian PLY.
    PlyBinaryBe,
    /// Wavefront OBJ.
    Obj,
    /// OFF (written as text; binary OFF is read).
    Off,
    /// Binary STL (what `.stl` is written as).
    Stl,
    /// ASCII STL.
    StlAscii,
}

impl Format {
    /// The format for *writing* to `path`: `.ply` → binary little-endian,
    /// `.obj` → OBJ, `.off` → OFF, `.stl` → binary STL (case-insensitive,
    /// under a `.gz` too);
    /// `None` for anything else.
    pub fn from_path(path: &Path) -> Option<Format> {
        match inner_extension(path)?.as_str() {
            "ply" => Some(Format::PlyBinaryLe),
            "obj" => Some(Format::Obj),
            "off" => Some(Format::Off),
            "stl" => Some(Format::Stl),
            _ => None,
        }
    }

    /// The format for *reading* `path`: any PLY (the header says which
    /// encoding), OBJ or OFF, from the extension under a `.gz`.
    fn hint_from_path(path: &Path) -> Option<Format> {
        Format::from_path(path).map(Format::for_reading)
    }

    /// The format a reader is chosen by: PLY's header names its own
    /// encoding, and an STL file's size and first word name its own.
    fn for_reading(self) -> Format {
        match self {
            Format::PlyAscii | Format::PlyBinaryLe | Format::PlyBinaryBe => Format::PlyAscii,
            Format::Stl | Format::StlAscii => Format::Stl,
            Format::Obj | Format::Off => self,
        }
    }

    /// Every name [`Format::from_name`] takes, for help texts and errors.
    pub const NAMES: &'static str = "ply, ply-le, ply-be, obj, off, stl or stl-ascii";

    /// `ply` (ascii), `ply-le`, `ply-be`, `obj`, `off`, `stl` (binary) or
    /// `stl-ascii`.
    pub fn from_name(s: &str) -> Option<Format> {
        match s {
            "ply" => Some(Format::PlyAscii),
            "ply-le" => Some(Format::PlyBinaryLe),
            "ply-be" => Some(Format::PlyBinaryBe),
            "obj" => Some(Format::Obj),
            "off" => Some(Format::Off),
            "stl" => Some(Format::Stl),
            "stl-ascii" => Some(Format::StlAscii),
            _ => None,
        }
    }

    /// The format's short name (`ply`, `ply-le`, `obj`, …), as [`Format::from_name`] takes it.
    pub fn name(self) -> &'static str {
        match self {
            Format::PlyAscii => "ply",
            Format::PlyBinaryLe => "ply-le",
            Format::PlyBinaryBe => "ply-be",
            Format::Obj => "obj",
            Format::Off => "off",
            Format::Stl => "stl",
            Format::StlAscii => "stl-ascii",
        }
    }

    /// The crosswalk column of this format.
    pub fn family(self) -> attributes::Family {
        match self {
            Format::PlyAscii | Format::PlyBinaryLe | Format::PlyBinaryBe => attributes::Family::Ply,
            Format::Obj => attributes::Family::Obj,
            Format::Off => attributes::Family::Off,
            Format::Stl | Format::StlAscii => attributes::Family::Stl,
        }
    }

    /// Where this format can hold `semantic` (per vertex, face, corner).
    pub fn carries(self, semantic: attributes::Semantic) -> attributes::Carries {
        semantic.row().carries(self.family())
    }
}

/// `path`'s extension in lower case, or the one before it when it is `.gz`.
fn inner_extension(path: &Path) -> Option<String> {
    let inner = match Compression::from_path(path) {
        Compression::Gzip => Path::new(path.file_stem()?),
        Compression::None => path,
    };
    Some(inner.extension()?.to_str()?.to_ascii_lowercase())
}

/// What a write could not carry into the target format, by name
/// (e.g. "vertex property `quality` (float)"); empty when nothing was lost.
/// `converted` names what was carried in another form without loss (PLY
/// `tristrips` written as faces).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct WriteReport {
    /// What the target format could not carry, by name.
    pub dropped: Vec<String>,
    /// What it carried in another form without loss.
    pub converted: Vec<String>,
    /// Files written beside the output (a generated `.mtl`), by path.
    pub written: Vec<String>,
}

/// Reads a PLY or OBJ file leniently: [`read_with`] with default options.
///
/// # Errors
/// [`IoError`] naming the file and the line or byte where reading failed.
pub fn read(path: &Path) -> Result<Document, IoError> {
    read_with(path, &ReadOptions::default())
}

/// Reads a PLY or OBJ file, gzipped or not: [`read_input`] on a path.
///
/// # Errors
/// [`IoError`] naming the file and the line or byte where reading failed.
pub fn read_with(path: &Path, options: &ReadOptions) -> Result<Document, IoError> {
    read_input(&Input::from(path), None, options)
}

/// Reads a file or standard input: the format from `from` (any PLY or OBJ),
/// else the extension (under a `.gz`), else the bytes (see [`read_bytes`]).
/// Quirks become [`Document::warnings`] (for OBJ, each `mtllib` file missing
/// beside the input too), or errors when `options` are strict.
///
/// # Errors
/// As [`read`]; a gzip stream that is corrupt, truncated or decompresses
/// past half the available memory is an error too.
pub fn read_input(
    input: &Input,
    from: Option<Format>,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    let name = input.to_string();
    let hint = from.or_else(|| input.path().and_then(Format::hint_from_path));
    let bytes = load(input, &name, hint, options.mmap)?;
    let mut doc = read_bytes_with(&bytes, &name, hint, options)?;
    // Standard input's libraries are looked for where a relative path starts.
    let dir = input.path().and_then(Path::parent).unwrap_or(Path::new(""));
    let mut quirks = warning::Quirks::new(&name, options);
    for lib in &doc.extras.obj.mtllibs {
        match std::fs::read(dir.join(lib)) {
            Ok(text) => doc
                .extras
                .obj
                .textures
                .extend(obj::diffuse_maps(&String::from_utf8_lossy(&text))),
            Err(_) => {
                let at = obj::locate_statement(&bytes, b"mtllib", 0);
                quirks.note(
                    WarningKind::MissingMaterialLibrary,
                    at,
                    Some(lib.as_bytes()),
                    || warning::refusal(&name, WarningKind::MissingMaterialLibrary, at, lib),
                )?;
            }
        }
    }
    doc.warnings.extend(quirks.finish());
    doc.warnings.sort_by_key(|w| w.kind);
    Ok(doc)
}

/// The bytes of `input`, decompressed if they are gzip, each stream judged
/// by its first bytes (see [`sniff`]) before it is read on; a large regular
/// file is memory-mapped when `mmap` says so (see [`ReadOptions::mmap`]).
fn load(
    input: &Input,
    name: &str,
    hint: Option<Format>,
    mmap: bool,
) -> Result<source::Source, IoError> {
    // gzip's own bytes say nothing of the format: the decompressed head is
    // judged instead.
    let sniff_raw = |head: &[u8]| {
        if gzip::is_gzip(head) {
            Ok(())
        } else {
            sniff(head, name, hint)
        }
    };
    let (raw, named) = match input {
        Input::Stdin => (source::stdin(name, sniff_raw)?, Compression::None),
        Input::File(p) => (
            source::load(p, name, mmap, sniff_raw)?,
            Compression::from_path(p),
        ),
    };
    gzip::decoded(raw, name, named, |head| sniff(head, name, hint))
}

/// Reads `bytes` leniently: [`read_bytes_with`] with default options.
///
/// # Errors
/// [`IoError`] naming `name` and the line or byte where reading failed.
pub fn read_bytes(
    bytes: &[u8],
    name: &str,
    format_hint: Option<Format>,
) -> Result<Document, IoError> {
    read_bytes_with(bytes, name, format_hint, &ReadOptions::default())
}

/// Reads `bytes` as the file called `name` (used in messages). Any PLY hint
/// means "PLY" (the header says which encoding); without a hint the bytes
/// decide: the `ply` magic line means PLY, text (no NUL byte early on) OBJ.
/// An empty OBJ is an empty mesh; an empty PLY, or empty bytes with no
/// name, has no magic line and is refused.
///
/// # Errors
/// [`IoError`] naming `name` and the line or byte where reading failed.
pub fn read_bytes_with(
    bytes: &[u8],
    name: &str,
    format_hint: Option<Format>,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    // A binary STL header is free bytes: FF FE there is no byte order mark.
    let stl = matches!(format_hint, Some(Format::Stl | Format::StlAscii));
    let Some(bom) = utf16_bom(bytes).filter(|_| !stl) else {
        return read_utf8(bytes, name, format_hint, options);
    };
    let mut quirks = warning::Quirks::new(name, options);
    let at = Some(Location::Byte(0));
    quirks.note(WarningKind::Utf16, at, None, || IoError::Syntax {
        file: name.to_string(),
        at: Location::Byte(0),
        expected: "UTF-8 or ASCII text".to_string(),
        found: format!("a UTF-16 {bom} byte order mark (the file is UTF-16)"),
    })?;
    let text = decode_utf16(&bytes[2..], bom == "big-endian").ok_or_else(|| IoError::Invalid {
        file: name.to_string(),
        at: None,
        message: format!("the file starts with a UTF-16 {bom} byte order mark but is not UTF-16"),
    })?;
    let mut doc = read_utf8(text.as_bytes(), name, format_hint, options)?;
    doc.warnings.extend(quirks.finish());
    doc.warnings.sort_by_key(|w| w.kind);
    Ok(doc)
}

/// `little-endian` or `big-endian` when `bytes` start with a UTF-16 byte order mark.
fn utf16_bom(bytes: &[u8]) -> Option<&'static str> {
    match bytes {
        [0xFF, 0xFE, ..] => Some("little-endian"),
        [0xFE, 0xFF, ..] => Some("big-endian"),
        _ => None,
    }
}

/// UTF-16 code units to UTF-8; `None` for an odd length or a lone surrogate.
fn decode_utf16(bytes: &[u8], big: bool) -> Option<String> {
    if !bytes.len().is_multiple_of(2) {
        return None;
    }
    let units = bytes.chunks_exact(2).map(|p| {
        let pair = [p[0], p[1]];
        if big {
            u16::from_be_bytes(pair)
        } else {
            u16::from_le_bytes(pair)
        }
    });
    char::decode_utf16(units)
        .collect::<Result<String, _>>()
        .ok()
}

/// [`read_bytes_with`] for anything but UTF-16.
fn read_utf8(
    bytes: &[u8],
    name: &str,
    format_hint: Option<Format>,
    options: &ReadOptions,
) -> Result<Document, IoError> {
    match format_hint {
        Some(Format::Obj) => obj::read_obj_with(bytes, name, options),
        Some(Format::Stl | Format::StlAscii) => stl::read_stl_with(bytes, name, options),
        _ if bytes.is_empty() => Err(IoError::Empty {
            file: name.to_string(),
        }),
        Some(Format::PlyAscii | Format::PlyBinaryLe | Format::PlyBinaryBe) => {
            ply::read_ply_with(bytes, name, options)
        }
        Some(Format::Off) => off::read_off_with(bytes, name, options),
        None => match detect(bytes) {
            Some(f) => read_utf8(bytes, name, Some(f), options),
            None => Err(IoError::UnknownFormat {
                file: name.to_string(),
            }),
        },
    }
}

/// The format `bytes` look like: PLY by its magic line, STL by its size
/// equation or its first word `solid` ([`stl::looks_like_stl`]), OFF by
/// its header keyword, OBJ when the first [`source::HEAD`] bytes are text;
/// `None` for other binary data.
fn detect(bytes: &[u8]) -> Option<Format> {
    let head = &bytes[..bytes.len().min(source::HEAD)];
    if looks_ply(head) {
        Some(Format::PlyAscii)
    } else if stl::looks_like_stl(head, bytes.len() as u64) {
        Some(Format::Stl)
    } else if off::looks_off(head) {
        Some(Format::Off)
    } else if memchr::memchr(0, head).is_none() {
        Some(Format::Obj)
    } else {
        None
    }
}

/// Refuses a stream whose first bytes cannot begin a file of the format
/// `hint` (or, without one, of either format), so that a device like
/// `/dev/zero` is not read until memory runs out. OBJ is text: a NUL byte
/// early on means binary data.
fn sniff(head: &[u8], name: &str, hint: Option<Format>) -> Result<(), IoError> {
    let syntax = |at, expected: &str, found: String| IoError::Syntax {
        file: name.to_string(),
        at,
        expected: expected.to_string(),
        found,
    };
    let nul = memchr::memchr(0, head);
    let found = |at: usize| match nul {
        Some(_) => "a NUL byte (binary data)".to_string(),
        None => error::excerpt(&head[at..]),
    };
    match hint {
        // Decoded (or refused, strict) once the whole file is read.
        _ if head.is_empty() || utf16_bom(head).is_some() => Ok(()),
        Some(Format::Obj) => match nul {
            Some(at) => Err(syntax(
                Location::Byte(at),
                &format!("OBJ text (no NUL byte in the first {} bytes)", source::HEAD),
                found(at),
            )),
            None => Ok(()),
        },
        Some(Format::Stl | Format::StlAscii)
            if stl::stream_may_be_stl(head, head.len() < source::HEAD) =>
        {
            Ok(())
        }
        Some(Format::Stl | Format::StlAscii) => Err(syntax(
            Location::Byte(80),
            "ASCII STL (`solid`) or a binary facet count reaching past the bytes read",
            format!(
                "a count of {} facets, which ends the file before byte {}",
                u32::from_le_bytes([head[80], head[81], head[82], head[83]]),
                head.len()
            ),
        )),
        Some(Format::Off) if off::looks_off(head) => Ok(()),
        Some(Format::Off) => Err(syntax(
            Location::Line(1),
            "an OFF header keyword (`OFF`, `COFF`, `NOFF`, `STOFF`, `4OFF`, `nOFF`, …)",
            found(0),
        )),
        _ if looks_ply(head) => Ok(()),
        Some(Format::PlyAscii | Format::PlyBinaryLe | Format::PlyBinaryBe) => Err(syntax(
            Location::Line(1),
            "`ply` and a line end (the PLY magic line)",
            found(0),
        )),
        None if detect(head).is_some() => Ok(()),
        None => Err(IoError::UnknownFormat {
            file: name.to_string(),
        }),
    }
}

/// Whether `bytes` start with PLY's magic line.
fn looks_ply(bytes: &[u8]) -> bool {
    // A lone CR too: old Mac OS line ends, a quirk the header parse notes.
    bytes.starts_with(b"ply\n") || bytes.starts_with(b"ply\r")
}

/// Serialises `doc` in `format`, deterministically.
///
/// # Errors
/// [`IoError::Inconsistent`] when [`Document::check`] fails (every writer
/// checks first, so nothing is written); [`IoError::Unrepresentable`] when a
/// value does not fit its declared PLY type (a 300-gon under a `uchar` list
/// count).
pub fn to_bytes(doc: &Document, format: Format) -> Result<(Vec<u8>, WriteReport), IoError> {
    to_bytes_named(doc, format, "<memory>", None).map(|(bytes, report, _)| (bytes, report))
}

/// The bytes of `doc` as the file `name`, its report, and the text of the
/// material library called `mtl_name` when the OBJ needs one.
fn to_bytes_named(
    doc: &Document,
    format: Format,
    name: &str,
    mtl_name: Option<&str>,
) -> Result<(Vec<u8>, WriteReport, Option<String>), IoError> {
    doc.check().map_err(|source| IoError::Inconsistent {
        file: name.to_string(),
        source,
    })?;
    let encoding = match format {
        Format::PlyAscii => ply::Encoding::Ascii,
        Format::PlyBinaryLe => ply::Encoding::BinaryLe,
        Format::PlyBinaryBe => ply::Encoding::BinaryBe,
        Format::Obj => return Ok(obj_bytes(doc, mtl_name)),
        Format::Off => {
            let (bytes, report) = off::write_off(doc, name)?;
            return Ok((bytes, report, None));
        }
        Format::Stl | Format::StlAscii => {
            let (bytes, report) = stl::write_stl(doc, format == Format::StlAscii, name)?;
            return Ok((bytes, report, None));
        }
    };
    let (tabled, converted) = bridge::ply_table_converted(doc, "element face");
    let bridge::Tabled {
        table,
        dropped,
        comments,
        obj_info,
    } = tabled;
    let report = WriteReport {
        dropped,
        converted,
        ..WriteReport::default()
    };
    let bytes = ply::write_ply(doc, &table, &comments, &obj_info, encoding, name)?;
    Ok((bytes, report, None))
}

/// The OBJ text of `doc`, its report and its material library's text.
fn obj_bytes(doc: &Document, mtl_name: Option<&str>) -> (Vec<u8>, WriteReport, Option<String>) {
    let mut data = bridge::obj_data(doc, mtl_name);
    let dropped = &mut data.dropped;
    let empty = doc.faces.iter().filter(|f| f.is_empty()).count();
    if empty > 0 {
        dropped.push(format!(
            "{empty} faces without corners (an OBJ face needs at least one vertex)"
        ));
    }
    let converted = bridge::strips_report(doc, "`f` faces", dropped);
    let bytes = obj::write_obj(doc, &data);
    let report = WriteReport {
        dropped: data.dropped,
        converted,
        ..WriteReport::default()
    };
    (bytes, report, data.mtl)
}

/// [`to_bytes`], then compressed as `compression` says; `name` is the
/// destination's name in errors.
///
/// # Errors
/// As [`to_bytes`].
pub fn encode(
    doc: &Document,
    format: Format,
    compression: Compression,
    name: &str,
) -> Result<(Vec<u8>, WriteReport), IoError> {
    // No file to write a material library beside: textures are named under
    // `dropped` by the bridge.
    let (bytes, report, _) = to_bytes_named(doc, format, name, None)?;
    Ok((compressed(bytes, compression, name)?, report))
}

fn compressed(bytes: Vec<u8>, compression: Compression, name: &str) -> Result<Vec<u8>, IoError> {
    match compression {
        Compression::None => Ok(bytes),
        Compression::Gzip => gzip::compress(&bytes, name),
    }
}

/// Writes `doc` to `path` in `format` via [`write_atomic`], gzipped when
/// the name ends in `.gz`.
///
/// # Errors
/// As [`to_bytes`], and [`IoError::Write`] when the file cannot be written.
/// An OBJ whose PLY named texture files gets `OUT.mtl` beside it (written
/// first, so that the OBJ never names a library that is not there); a
/// stream (a pipe, a device) has no "beside", and the textures are named
/// under `dropped` instead.
pub fn write(path: &Path, doc: &Document, format: Format) -> Result<WriteReport, IoError> {
    write_with(path, doc, format, Compression::from_path(path))
}

/// [`write`](fn@write) with the compression given rather than taken from the name.
///
/// # Errors
/// As [`write`](fn@write).
pub fn write_with(
    path: &Path,
    doc: &Document,
    format: Format,
    compression: Compression,
) -> Result<WriteReport, IoError> {
    // `scan.obj.gz` gets `scan.mtl`: the library is plain text beside it.
    let plain = match compression {
        Compression::Gzip => path.with_extension(""),
        Compression::None => path.to_path_buf(),
    };
    let mtl_path =
        Some(plain.with_extension("mtl")).filter(|m| m != path && !atomic::is_stream(path));
    let mtl_name = mtl_path
        .as_ref()
        .and_then(|p| p.file_name())
        .and_then(|n| n.to_str());
    let name = path.display().to_string();
    let (bytes, mut report, mtl) = to_bytes_named(doc, format, &name, mtl_name)?;
    let bytes = compressed(bytes, compression, &name)?;
    if let (Some(text), Some(mtl_path)) = (mtl, &mtl_path) {
        write_atomic(mtl_path, text.as_bytes())?;
        report.written.push(mtl_path.display().to_string());
    }
    write_atomic(path, &bytes)?;
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn fixture(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fixtures/io")
            .join(name)
    }

    /// Every format through `.gz` and back gives the document read from
    /// the plain file, and writing twice gives equal bytes.
    #[test]
    fn gzip_round_trips_each_format_deterministically() {
        let dir = tempfile::tempdir().unwrap();
        let doc = read(&fixture("cube-quads-colors.ply")).unwrap();
        let obj = read(&fixture("uv-seam-cube.obj")).unwrap();
        let cases = [
            (&doc, "a.ply.gz", Format::PlyAscii),
            (&doc, "b.ply.gz", Format::PlyBinaryLe),
            (&doc, "c.ply.gz", Format::PlyBinaryBe),
            (&obj, "d.obj.gz", Format::Obj),
        ];
        for (doc, name, format) in cases {
            let path = dir.path().join(name);
            write(&path, doc, format).unwrap();
            let bytes = std::fs::read(&path).unwrap();
            assert!(gzip::is_gzip(&bytes), "{name} is gzip");
            write(&path, doc, format).unwrap();
            assert_eq!(std::fs::read(&path).unwrap(), bytes, "{name} deterministic");
            let (plain, _) = to_bytes(doc, format).unwrap();
            let back = read(&path).unwrap();
            assert_eq!(back.faces, read_bytes(&plain, name, None).unwrap().faces);
            assert_eq!(back.positions, doc.positions, "{name}");
        }
    }

    #[test]
    fn gzip_is_found_by_its_magic_and_the_format_by_the_inner_bytes() {
        let dir = tempfile::tempdir().unwrap();
        let doc = read(&fixture("uv-seam-cube.obj")).unwrap();
        for (name, format) in [
            ("noext-ply", Format::PlyBinaryLe),
            ("noext-obj", Format::Obj),
        ] {
            let path = dir.path().join(name);
            write_with(&path, &doc, format, Compression::Gzip).unwrap();
            let back = read(&path).unwrap();
            assert_eq!(back.positions, doc.positions, "{name}");
            assert_eq!(back.faces, doc.faces, "{name}");
        }
        // A gzip file under a plain `.ply` name is still decompressed.
        let path = dir.path().join("really-gzip.ply");
        write_with(&path, &doc, Format::PlyAscii, Compression::Gzip).unwrap();
        assert_eq!(read(&path).unwrap().faces, doc.faces);
    }

    #[test]
    fn a_truncated_gzip_file_is_an_error_naming_it_and_the_byte() {
        let dir = tempfile::tempdir().unwrap();
        let doc = read(&fixture("cube-quads-colors.ply")).unwrap();
        let path = dir.path().join("cut.ply.gz");
        write(&path, &doc, Format::PlyAscii).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
        let err = read(&path).unwrap_err().to_string();
        let expected = format!(
            "{}: byte {} of the gzip data",
            path.display(),
            bytes.len() / 2
        );
        assert!(err.starts_with(&expected), "{err}");
    }

    #[test]
    fn inner_extensions_decide_the_format_under_gz() {
        assert_eq!(
            Format::from_path(Path::new("s.PLY.gz")),
            Some(Format::PlyBinaryLe)
        );
        assert_eq!(Format::from_path(Path::new("s.obj.GZ")), Some(Format::Obj));
        assert_eq!(Format::from_path(Path::new("s.gz")), None);
        assert_eq!(
            Compression::from_path(Path::new("s.ply.gz")),
            Compression::Gzip
        );
        assert_eq!(
            Compression::from_path(Path::new("s.ply")),
            Compression::None
        );
    }

    #[test]
    fn text_without_a_name_is_obj_and_binary_data_unknown() {
        let doc = read_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "-", None).unwrap();
        assert_eq!(doc.faces.len(), 1);
        let err = read_bytes(b"\x00\x01garbage", "-", None).unwrap_err();
        assert!(matches!(err, IoError::UnknownFormat { .. }), "{err}");
    }
}
