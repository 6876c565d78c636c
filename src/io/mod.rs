//! PLY and OBJ interchange.
//!
//! [`read`] turns a file into a [`Document`]: positions and a
//! [`FaceList`](crate::FaceList) for the mesh layer, plus every other thing
//! the file held (all PLY elements and properties with their declared types;
//! OBJ texture coordinates, normals, per-corner indices, lines, groups,
//! materials and comments). [`write`] puts it back, atomically. Converting
//! between the formats maps normals, colours and texture coordinates and
//! names whatever the target cannot carry in [`WriteReport::dropped`].
//!
//! Writing to a `.ply` path defaults to binary little-endian: it is exact,
//! compact and the fastest to read back; ask for [`Format::PlyAscii`] (the
//! CLI's `--to ply`) to get text.

mod atomic;
mod bridge;
mod document;
mod error;
mod locate;
mod number;
pub mod obj;
pub mod ply;
mod quick;
mod source;
mod split;
mod triangulate;
mod validate;

use std::path::Path;

pub use atomic::write_atomic;
pub use document::{BadCorner, Document};
pub use error::{IoError, Location};
pub use locate::{face_location, locate_face, placed};
pub use split::{split_vertices, vertices_to_split};
pub use triangulate::triangulate;
pub use validate::{DocumentError, Referent};

/// A file encoding chimesh reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    PlyAscii,
    PlyBinaryLe,
    PlyBinaryBe,
    Obj,
}

impl Format {
    /// The format for *writing* to `path`: `.ply` → binary little-endian,
    /// `.obj` → OBJ (case-insensitive); `None` for anything else.
    pub fn from_path(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "ply" => Some(Format::PlyBinaryLe),
            "obj" => Some(Format::Obj),
            _ => None,
        }
    }

    /// `ply` (ascii), `ply-le`, `ply-be` or `obj`.
    pub fn from_name(s: &str) -> Option<Format> {
        match s {
            "ply" => Some(Format::PlyAscii),
            "ply-le" => Some(Format::PlyBinaryLe),
            "ply-be" => Some(Format::PlyBinaryBe),
            "obj" => Some(Format::Obj),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Format::PlyAscii => "ply",
            Format::PlyBinaryLe => "ply-le",
            Format::PlyBinaryBe => "ply-be",
            Format::Obj => "obj",
        }
    }

    /// PLY (any encoding): one normal and one texture coordinate per vertex.
    pub fn is_ply(self) -> bool {
        self != Format::Obj
    }
}

/// What a write could not carry into the target format, by name
/// (e.g. "vertex property `quality` (float)"); empty when nothing was lost.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct WriteReport {
    pub dropped: Vec<String>,
    /// Files written beside the output (a generated `.mtl`), by path.
    pub written: Vec<String>,
}

/// Reads a PLY or OBJ file: the format from the extension, else from the
/// `ply` magic line. For OBJ, a `mtllib` file missing next to `path` becomes
/// a warning in [`Document::warnings`].
///
/// # Errors
/// [`IoError`] naming the file and the line or byte where reading failed.
pub fn read(path: &Path) -> Result<Document, IoError> {
    let name = path.display().to_string();
    let hint = path.extension().and_then(|e| e.to_str()).and_then(|e| {
        match e.to_ascii_lowercase().as_str() {
            "ply" => Some(Format::PlyAscii),
            "obj" => Some(Format::Obj),
            _ => None,
        }
    });
    let bytes = source::load(path, &name, |head| sniff(head, &name, hint))?;
    let mut doc = read_bytes(&bytes, &name, hint)?;
    let dir = path.parent().unwrap_or(Path::new(""));
    for lib in &doc.obj.mtllibs {
        match std::fs::read(dir.join(lib)) {
            Ok(text) => doc
                .obj
                .textures
                .extend(obj::diffuse_maps(&String::from_utf8_lossy(&text))),
            Err(_) => doc.warnings.push(format!(
                "{name}: material library `{lib}` not found; material names are kept"
            )),
        }
    }
    Ok(doc)
}

/// Reads `bytes` as the file called `name` (used in messages). Any PLY hint
/// means "PLY" (the header says which encoding); without a hint the `ply`
/// magic line decides.
///
/// # Errors
/// [`IoError`] naming `name` and the line or byte where reading failed.
pub fn read_bytes(
    bytes: &[u8],
    name: &str,
    format_hint: Option<Format>,
) -> Result<Document, IoError> {
    if bytes.is_empty() {
        return Err(IoError::Empty {
            file: name.to_string(),
        });
    }
    match format_hint {
        Some(f) if f.is_ply() => ply::read_ply(bytes, name),
        Some(_) => obj::read_obj(bytes, name),
        None if looks_ply(bytes) => ply::read_ply(bytes, name),
        None => Err(IoError::UnknownFormat {
            file: name.to_string(),
        }),
    }
}

/// Refuses a stream whose first bytes cannot begin a file of the format
/// `hint` (or, without one, PLY, the only format with a magic line), so
/// that a device like `/dev/zero` is not read until memory runs out. OBJ is
/// text: a NUL byte early on means binary data.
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
        _ if head.is_empty() => Ok(()),
        Some(Format::Obj) => match nul {
            Some(at) => Err(syntax(
                Location::Byte(at),
                &format!("OBJ text (no NUL byte in the first {} bytes)", source::HEAD),
                found(at),
            )),
            None => Ok(()),
        },
        _ if looks_ply(head) => Ok(()),
        Some(_) => Err(syntax(
            Location::Line(1),
            "`ply` and a line end (the PLY magic line)",
            found(0),
        )),
        None => Err(IoError::UnknownFormat {
            file: name.to_string(),
        }),
    }
}

/// Whether `bytes` start with PLY's magic line.
fn looks_ply(bytes: &[u8]) -> bool {
    bytes.starts_with(b"ply\n") || bytes.starts_with(b"ply\r\n")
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
        Format::Obj => {
            let (obj, single, mut dropped, mtl) = bridge::obj_data(doc, mtl_name);
            let empty = doc.faces.iter().filter(|f| f.is_empty()).count();
            if empty > 0 {
                dropped.push(format!(
                    "{empty} faces without corners (an OBJ face needs at least one vertex)"
                ));
            }
            let report = WriteReport {
                dropped,
                ..WriteReport::default()
            };
            return Ok((obj::write_obj(doc, &obj, single), report, mtl));
        }
    };
    let (table, dropped, comments) = bridge::ply_table(doc);
    let report = WriteReport {
        dropped,
        ..WriteReport::default()
    };
    let bytes = ply::write_ply(doc, &table, &comments, encoding, name)?;
    Ok((bytes, report, None))
}

/// Writes `doc` to `path` in `format` via [`write_atomic`].
///
/// # Errors
/// As [`to_bytes`], and [`IoError::Write`] when the file cannot be written.
/// An OBJ whose PLY named texture files gets `OUT.mtl` beside it (written
/// first, so that the OBJ never names a library that is not there); a
/// stream (a pipe, a device) has no "beside", and the textures are named
/// under `dropped` instead.
pub fn write(path: &Path, doc: &Document, format: Format) -> Result<WriteReport, IoError> {
    let mtl_path =
        Some(path.with_extension("mtl")).filter(|m| m != path && !atomic::is_stream(path));
    let mtl_name = mtl_path
        .as_ref()
        .and_then(|p| p.file_name())
        .and_then(|n| n.to_str());
    let (bytes, mut report, mtl) =
        to_bytes_named(doc, format, &path.display().to_string(), mtl_name)?;
    if let (Some(text), Some(mtl_path)) = (mtl, &mtl_path) {
        write_atomic(mtl_path, text.as_bytes())?;
        report.written.push(mtl_path.display().to_string());
    }
    write_atomic(path, &bytes)?;
    Ok(report)
}
