//! Quirks: things real files do that lose and invent no data, so the
//! readers read past them and say so once per kind (or, with
//! [`ReadOptions::strict`], refuse the file as they used to).

use std::fmt;

use super::error::{IoError, Location};

/// How lenient a read is, and how the file's bytes are loaded. Built from
/// `ReadOptions::default()` and the setters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct ReadOptions {
    /// Refuse the first quirk (the error it was before quirks were read).
    pub strict: bool,
    /// STL: keep the triangle soup (every corner its own vertex) instead of
    /// welding corners at equal positions into shared vertices.
    pub no_weld: bool,
    /// Memory-map large regular files instead of reading them (off by
    /// default). Faster for big binary files, but the file must not be
    /// truncated or rewritten by anyone while it is read: the process would
    /// fault (SIGBUS) rather than get an error, and the library cannot
    /// prevent that, so the caller decides (the `chimesh` binary opts in).
    pub mmap: bool,
}

impl ReadOptions {
    /// Sets strict reading (quirks become errors).
    pub fn strict(mut self, strict: bool) -> Self {
        self.strict = strict;
        self
    }

    /// Keeps each STL facet's own three corners instead of welding equal positions.
    pub fn no_weld(mut self, no_weld: bool) -> Self {
        self.no_weld = no_weld;
        self
    }

    /// Sets [`ReadOptions::mmap`].
    pub fn mmap(mut self, mmap: bool) -> Self {
        self.mmap = mmap;
        self
    }
}

/// A kind of quirk. The declaration order is the order warnings are listed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum WarningKind {
    /// A UTF-16 file, decoded to UTF-8 before reading.
    Utf16,
    /// Names or comments that are not UTF-8, read lossily.
    NotUtf8,
    /// PLY header lines ending in a lone carriage return.
    HeaderCrLineEnds,
    /// PLY header lines with leading or repeated blanks or tabs.
    HeaderBlanks,
    /// PLY header lines without a keyword, kept as comments.
    HeaderUnknownLine,
    /// OBJ statements chimesh does not know, skipped.
    UnknownStatement,
    /// OBJ corners written `v/vt/` or `v//`.
    CornerTrailingSlash,
    /// OBJ faces with fewer than three corners, skipped.
    ShortFace,
    /// Face references to texture coordinates the file never defines, dropped.
    MissingTexcoord,
    /// Face references to normals the file never defines, dropped.
    MissingNormal,
    /// `mtllib` files that are not next to the OBJ file.
    MissingMaterialLibrary,
    /// Bytes after the last PLY element, OFF face or binary STL facet.
    TrailingBytes,
    /// OFF face colours given as a colormap index (the colour is not in the file).
    ColormapIndex,
    /// NaN or infinite coordinates (STL), kept as stored.
    NonFiniteCoordinate,
    /// Binary OFF in little-endian byte order (as OpenMesh writes it).
    LittleEndianOff,
    /// An OFF keyword with its prefixes out of Geomview's order (MeshLab's
    /// `NCOFF`, `CSTOFF`), read in the writer's value order.
    OffPrefixOrder,
}

impl WarningKind {
    /// What `count` of this kind were, for the message.
    fn describe(self, count: usize) -> String {
        let s = |one: &str, many: &str| if count == 1 { one } else { many }.to_string();
        let what = match self {
            WarningKind::Utf16 => "the file is UTF-16; decoded to UTF-8".to_string(),
            WarningKind::NotUtf8 => s(
                "text that is not UTF-8, read lossily",
                "lines of text that is not UTF-8, read lossily",
            ),
            WarningKind::HeaderCrLineEnds => {
                "lines end in a lone carriage return (old Mac OS line ends)".to_string()
            }
            WarningKind::HeaderBlanks => s(
                "header line with extra blanks or tabs",
                "header lines with extra blanks or tabs",
            ),
            WarningKind::HeaderUnknownLine => s(
                "header line without a keyword, kept as a comment",
                "header lines without a keyword, kept as comments",
            ),
            WarningKind::UnknownStatement => {
                s("unknown statement", "unknown statements").to_string()
            }
            WarningKind::CornerTrailingSlash => s(
                "face corner ending in `/`, read without it",
                "face corners ending in `/`, read without it",
            ),
            WarningKind::ShortFace => s(
                "face with fewer than three corners",
                "faces with fewer than three corners",
            ),
            WarningKind::MissingTexcoord => s(
                "reference to a texture coordinate the file does not define",
                "references to texture coordinates the file does not define",
            ),
            WarningKind::MissingNormal => s(
                "reference to a normal the file does not define",
                "references to normals the file does not define",
            ),
            WarningKind::MissingMaterialLibrary => s(
                "material library not found; material names are kept",
                "material libraries not found; material names are kept",
            ),
            WarningKind::TrailingBytes => s(
                "byte after the last element ignored",
                "bytes after the last element ignored",
            ),
            WarningKind::ColormapIndex => s(
                "face colour given as a colormap index, ignored (the colormap is not in the file)",
                "face colours given as colormap indices, ignored (the colormap is not in the file)",
            ),
            WarningKind::NonFiniteCoordinate => s(
                "corner with a NaN or infinite coordinate, kept",
                "corners with NaN or infinite coordinates, kept",
            ),
            WarningKind::LittleEndianOff => {
                "binary OFF in little-endian byte order (as OpenMesh writes it), read so"
                    .to_string()
            }
            WarningKind::OffPrefixOrder => "the OFF keyword's prefixes are not in Geomview's \
                 order [ST][C][N][4][n] (MeshLab writes N, C, ST); each vertex's values were \
                 read in the keyword's order (colour before normal when C follows N)"
                .to_string(),
        };
        match self {
            WarningKind::UnknownStatement | WarningKind::ShortFace => {
                format!("skipped {count} {what}")
            }
            WarningKind::MissingTexcoord | WarningKind::MissingNormal => {
                format!("dropped {count} {what}")
            }
            WarningKind::Utf16
            | WarningKind::HeaderCrLineEnds
            | WarningKind::LittleEndianOff
            | WarningKind::OffPrefixOrder => what,
            _ => format!("{count} {what}"),
        }
    }
}

/// How many distinct details (keywords, names) a warning lists.
pub const MAX_DETAIL: usize = 3;

/// One kind of quirk in one file: where it first occurred, how often, and
/// the first few distinct details (unknown keywords, library names).
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Warning {
    /// The quirk.
    pub kind: WarningKind,
    /// The file it was found in.
    pub file: String,
    /// The line it first occurred on (text).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub line: Option<usize>,
    /// The byte it first occurred at (binary).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub byte: Option<usize>,
    /// How many times.
    pub count: usize,
    /// The first few distinct details, up to [`MAX_DETAIL`].
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Vec::is_empty"))]
    pub detail: Vec<String>,
}

impl Warning {
    fn new(kind: WarningKind, file: &str, at: Option<Location>) -> Warning {
        let (line, byte) = match at {
            Some(Location::Line(n)) => (Some(n), None),
            Some(Location::Byte(n)) => (None, Some(n)),
            None => (None, None),
        };
        Warning {
            kind,
            file: file.to_string(),
            line,
            byte,
            count: 0,
            detail: Vec::new(),
        }
    }

    /// Where the first quirk of this kind is.
    pub fn at(&self) -> Option<Location> {
        self.line
            .map(Location::Line)
            .or(self.byte.map(Location::Byte))
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: ", self.file)?;
        if let Some(at) = self.at() {
            write!(f, "{at}: ")?;
        }
        write!(f, "{}", self.kind.describe(self.count))?;
        if !self.detail.is_empty() {
            let listed: Vec<String> = self.detail.iter().map(|d| format!("`{d}`")).collect();
            write!(f, " ({})", listed.join(", "))?;
        }
        Ok(())
    }
}

/// The error a quirk with no older error of its own becomes when strict.
pub(crate) fn refusal(
    file: &str,
    kind: WarningKind,
    at: Option<Location>,
    detail: &str,
) -> IoError {
    let mut w = Warning::new(kind, file, at);
    w.count = 1;
    if !detail.is_empty() {
        w.detail.push(detail.to_string());
    }
    IoError::Strict(Box::new(w))
}

/// A reader's warnings so far, one per kind; or, strict, the first quirk's error.
#[derive(Default)]
pub(crate) struct Quirks<'a> {
    file: &'a str,
    strict: bool,
    found: Vec<Warning>,
}

impl<'a> Quirks<'a> {
    pub(crate) fn new(file: &'a str, options: &ReadOptions) -> Self {
        Quirks {
            file,
            strict: options.strict,
            found: Vec::new(),
        }
    }

    /// Notes a quirk of `kind` at `at` with an optional detail; strict,
    /// returns `refusal()` (the error the quirk is without leniency).
    pub(crate) fn note(
        &mut self,
        kind: WarningKind,
        at: Option<Location>,
        detail: Option<&[u8]>,
        refusal: impl FnOnce() -> IoError,
    ) -> Result<(), IoError> {
        self.note_many(kind, at, 1, detail, refusal)
    }

    /// [`Quirks::note`] for `count` quirks at once (bytes, lines).
    pub(crate) fn note_many(
        &mut self,
        kind: WarningKind,
        at: Option<Location>,
        count: usize,
        detail: Option<&[u8]>,
        refusal: impl FnOnce() -> IoError,
    ) -> Result<(), IoError> {
        if self.strict {
            return Err(refusal());
        }
        self.record(kind, at, count, detail);
        Ok(())
    }

    pub(crate) fn is_strict(&self) -> bool {
        self.strict
    }

    /// Counts `count` quirks of `kind`, whatever the strictness.
    pub(crate) fn record(
        &mut self,
        kind: WarningKind,
        at: Option<Location>,
        count: usize,
        detail: Option<&[u8]>,
    ) {
        let w = match self.found.iter().position(|w| w.kind == kind) {
            Some(i) => &mut self.found[i],
            None => {
                self.found.push(Warning::new(kind, self.file, at));
                let last = self.found.len() - 1;
                &mut self.found[last]
            }
        };
        w.count += count;
        if let Some(d) = detail {
            let d = String::from_utf8_lossy(d);
            if w.detail.len() < MAX_DETAIL && !w.detail.iter().any(|x| *x == d) {
                w.detail.push(d.into_owned());
            }
        }
    }

    /// The warnings, kinds in their fixed order.
    pub(crate) fn finish(mut self) -> Vec<Warning> {
        self.found.sort_by_key(|w| w.kind);
        self.found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aggregates_per_kind_and_lists_a_few_details() {
        let mut q = Quirks::new("a.obj", &ReadOptions::default());
        for (line, k) in [(94, "t"), (95, "vw"), (96, "t"), (97, "x"), (98, "y")] {
            q.note(
                WarningKind::UnknownStatement,
                Some(Location::Line(line)),
                Some(k.as_bytes()),
                || unreachable!(),
            )
            .unwrap();
        }
        q.note(
            WarningKind::NotUtf8,
            Some(Location::Line(99)),
            None,
            || unreachable!(),
        )
        .unwrap();
        let w = q.finish();
        assert_eq!(w.len(), 2);
        assert_eq!(w[0].kind, WarningKind::NotUtf8);
        assert_eq!(
            w[1].to_string(),
            "a.obj: line 94: skipped 5 unknown statements (`t`, `vw`, `x`)"
        );
    }

    #[test]
    fn strict_refuses_the_first() {
        let mut q = Quirks::new("a.obj", &ReadOptions::default().strict(true));
        let e = q.note(WarningKind::ShortFace, None, None, || IoError::Empty {
            file: "a.obj".into(),
        });
        assert!(matches!(e, Err(IoError::Empty { .. })));
    }
}
