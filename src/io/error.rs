//! Every way reading or writing a mesh file can fail, each naming the file,
//! where in it, and what was expected there.

use std::fmt;

/// A place in a file: a line for text, a byte offset for binary data.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// A line, from 1 (text).
    Line(usize),
    /// A byte offset, from 0 (binary data).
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
    /// The file cannot be read.
    #[error("{file}: cannot read: {source}")]
    Read {
        /// The file as named.
        file: String,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The file cannot be written.
    #[error("{file}: cannot write: {source}")]
    Write {
        /// The file as named.
        file: String,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The file holds no bytes.
    #[error("{file}: the file is empty")]
    Empty {
        /// The file as named.
        file: String,
    },
    /// Neither the bytes nor the extension name a format.
    #[error(
        "{file}: not a PLY, OBJ or OFF file (no `ply` magic line, no OFF header keyword and no \
         .ply/.obj/.off extension)"
    )]
    UnknownFormat {
        /// The file as named.
        file: String,
    },
    /// The gzip data is corrupt or ends early; `at` is how far into the
    /// compressed bytes the decoder had read.
    #[error("{file}: byte {at} of the gzip data: corrupt or truncated: {source}")]
    Gzip {
        /// The file as named.
        file: String,
        /// How far into the compressed bytes the decoder had read.
        at: usize,
        /// The decoder's error.
        source: std::io::Error,
    },
    /// Decompressed data larger than half the available memory.
    #[error(
        "{file}: the gzip data decompress to more than {limit} bytes, half of the memory \
         available"
    )]
    TooLarge {
        /// The file as named.
        file: String,
        /// The limit in bytes.
        limit: u64,
    },
    /// Something other than what the format allows at a place in the file.
    #[error("{file}: {at}: expected {expected}, found {found}")]
    Syntax {
        /// The file as named.
        file: String,
        /// Where.
        at: Location,
        /// What the format allows there.
        expected: String,
        /// What the file holds there.
        found: String,
    },
    /// A header declares more elements than the bytes left could hold.
    #[error(
        "{file}: byte {at}: the header declares {count} `{element}` elements of at least \
         {min_bytes} bytes each, but only {available} bytes follow"
    )]
    TooManyElements {
        /// The file as named.
        file: String,
        /// Where the element's data would start.
        at: usize,
        /// The element's name.
        element: String,
        /// The elements declared.
        count: u64,
        /// The fewest bytes one element takes.
        min_bytes: usize,
        /// The bytes left.
        available: usize,
    },
    /// A value that parsed but is not allowed (an index out of range, a bad count, …).
    #[error("{file}: {}{message}", place(.at))]
    Invalid {
        /// The file as named.
        file: String,
        /// Where, when known.
        at: Option<Location>,
        /// What is wrong.
        message: String,
    },
    /// The file parsed, but its faces do not make a mesh; `at` is where the
    /// face the error names sits in the file.
    #[error("{file}: {}{source}", place(.at))]
    Build {
        /// The file as named.
        file: String,
        /// Where the face sits, when known.
        at: Option<Location>,
        /// The build error.
        source: crate::mesh::BuildError,
    },
    /// The document's parts disagree (see `Document::check`).
    #[error("cannot write {file}: inconsistent document: {source}")]
    Inconsistent {
        /// The file as named.
        file: String,
        /// The first inconsistency found.
        source: super::DocumentError,
    },
    /// A quirk the lenient reader would have read past, refused because
    /// the read was strict and no stricter error existed for it.
    #[error("{0} (refused: strict reading)")]
    Strict(Box<super::Warning>),
    /// The target format cannot hold something the document needs (it is not merely dropped).
    #[error("cannot write {file} as {format}: {message}")]
    Unrepresentable {
        /// The file as named.
        file: String,
        /// The format's name.
        format: &'static str,
        /// What it cannot hold.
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
