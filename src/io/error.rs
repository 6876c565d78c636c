//! Every way reading or writing a mesh file can fail, each naming the file,
//! where in it, and what was expected there.

use std::fmt;

/// A place in a file: a line for text, a byte offset for binary data.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    Line(usize),
    Byte(usize),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(n) => write!(f, "line {n}"),
            Location::Byte(n) => write!(f, "byte {n}"),
        }
    }
}

/// `"line 3: "`, `"byte 40: "`, or nothing when the place is unknown (a
/// stream that cannot be read again, a document built in memory).
fn place(at: &Option<Location>) -> String {
    at.map(|a| format!("{a}: ")).unwrap_or_default()
}

/// Why a mesh file could not be read or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IoError {
    #[error("{file}: cannot read: {source}")]
    Read {
        file: String,
        source: std::io::Error,
    },
    #[error("{file}: cannot write: {source}")]
    Write {
        file: String,
        source: std::io::Error,
    },
    #[error("{file}: the file is empty")]
    Empty { file: String },
    #[error(
        "{file}: not a PLY, OBJ or OFF file (no `ply` magic line, no OFF header keyword and no \
         .ply/.obj/.off extension)"
    )]
    UnknownFormat { file: String },
    /// The gzip data is corrupt or ends early; `at` is how far into the
    /// compressed bytes the decoder had read.
    #[error("{file}: byte {at} of the gzip data: corrupt or truncated: {source}")]
    Gzip {
        file: String,
        at: usize,
        source: std::io::Error,
    },
    #[error(
        "{file}: the gzip data decompress to more than {limit} bytes, half of the memory \
         available"
    )]
    TooLarge { file: String, limit: u64 },
    #[error("{file}: {at}: expected {expected}, found {found}")]
    Syntax {
        file: String,
        at: Location,
        expected: String,
        found: String,
    },
    #[error(
        "{file}: byte {at}: the header declares {count} `{element}` elements of at least \
         {min_bytes} bytes each, but only {available} bytes follow"
    )]
    TooManyElements {
        file: String,
        /// Where the element's data would start.
        at: usize,
        element: String,
        count: u64,
        min_bytes: usize,
        available: usize,
    },
    #[error("{file}: {}{message}", place(.at))]
    Invalid {
        file: String,
        at: Option<Location>,
        message: String,
    },
    /// The file parsed, but its faces do not make a mesh; `at` is where the
    /// face the error names sits in the file.
    #[error("{file}: {}{source}", place(.at))]
    Build {
        file: String,
        at: Option<Location>,
        source: crate::mesh::BuildError,
    },
    /// The document's parts disagree (see `Document::check`).
    #[error("cannot write {file}: inconsistent document: {source}")]
    Inconsistent {
        file: String,
        source: super::DocumentError,
    },
    /// A quirk the lenient reader would have read past, refused because
    /// the read was strict and no stricter error existed for it.
    #[error("{0} (refused: strict reading)")]
    Strict(Box<super::Warning>),
    #[error("cannot write {file} as {format}: {message}")]
    Unrepresentable {
        file: String,
        format: &'static str,
        message: String,
    },
}

/// Shortens what was found at an error site to something printable.
pub(crate) fn excerpt(bytes: &[u8]) -> String {
    if bytes.is_empty() {
        return "the end of the file".to_string();
    }
    let line_end = bytes
        .iter()
        .position(|&b| b == b'\n')
        .unwrap_or(bytes.len());
    let line = &bytes[..line_end.min(40)];
    let text = String::from_utf8_lossy(line);
    let text = text.trim_end_matches('\r');
    if text.is_empty() {
        "the end of the line".to_string()
    } else {
        format!("`{}`", text.escape_debug())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excerpt_cuts_at_line_end_and_escapes() {
        assert_eq!(excerpt(b"abc\ndef"), "`abc`");
        assert_eq!(excerpt(b""), "the end of the file");
        assert_eq!(excerpt(b"\r\nx"), "the end of the line");
        assert_eq!(excerpt(b"\x01z"), "`\\u{1}z`");
    }
}
