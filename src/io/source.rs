//! The bytes of an input file: read into memory, or memory-mapped when the
//! caller opted in ([`ReadOptions::mmap`](super::ReadOptions::mmap)) and it
//! is a large regular file. A stream (pipe, device) has no length to
//! check, and may never end (`/dev/zero`): its first bytes are read and
//! judged first, and only a stream that looks like a mesh file is read on
//! to its end.
//!
//! Mapping skips the kernel's copy into a fresh buffer and the page faults
//! on that buffer, which were a third of the time of a binary PLY read.
//! The price: the mapped bytes are only valid while no one truncates or
//! rewrites the file; if another process does so *while* it is parsed, the
//! process faults (SIGBUS) or sees the bytes change under it, instead of
//! getting an error. Nothing in this library can guarantee that for an
//! arbitrary path, so mapping is the caller's choice, as in ripgrep's
//! searcher: the `chimesh` binary opts in, the library's default reads.

use std::ffi::OsString;
use std::fmt;
use std::fs::File;
use std::io::Read;
use std::ops::Deref;
use std::path::{Path, PathBuf};

use super::IoError;

/// Files smaller than this are read: mapping them costs more than copying.
const MAP_THRESHOLD: u64 = 1 << 20;

/// How much of a stream is judged before reading on.
pub(crate) const HEAD: usize = 1024;

pub(crate) enum Source {
    Mapped(memmap2::Mmap),
    Read(Vec<u8>),
}

impl Deref for Source {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        match self {
            Source::Mapped(m) => m,
            Source::Read(v) => v,
        }
    }
}

/// Where a mesh is read from: a file, or standard input (`-` on the
/// command line, `<stdin>` in messages).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input {
    /// Standard input (named `-`).
    Stdin,
    /// A file at this path.
    File(PathBuf),
}

impl Input {
    /// The file's path; `None` for standard input.
    pub fn path(&self) -> Option<&Path> {
        match self {
            Input::Stdin => None,
            Input::File(p) => Some(p),
        }
    }
}

/// `-` is standard input, as for most Unix tools; `./-` names a file.
impl From<OsString> for Input {
    fn from(arg: OsString) -> Input {
        if arg == "-" {
            Input::Stdin
        } else {
            Input::File(arg.into())
        }
    }
}

impl From<&Path> for Input {
    fn from(path: &Path) -> Input {
        Input::File(path.to_path_buf())
    }
}

impl fmt::Display for Input {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Input::Stdin => f.write_str("<stdin>"),
            Input::File(p) => write!(f, "{}", p.display()),
        }
    }
}

/// All of standard input (called `name` in errors), read, never mapped:
/// even a redirected regular file is consumed as a stream, from where the
/// shell left its offset. `sniff` judges the first [`HEAD`] bytes first.
pub(crate) fn stdin(
    name: &str,
    sniff: impl Fn(&[u8]) -> Result<(), IoError>,
) -> Result<Source, IoError> {
    read_stream(std::io::stdin().lock(), name, sniff)
}

/// [`IoError::Read`] of the input called `name`.
fn read_error(name: &str) -> impl Fn(std::io::Error) -> IoError + Copy + '_ {
    move |source| IoError::Read {
        file: name.to_string(),
        source,
    }
}

/// A stream's first [`HEAD`] bytes, judged by `sniff`, then the rest.
fn read_stream(
    mut stream: impl Read,
    name: &str,
    sniff: impl Fn(&[u8]) -> Result<(), IoError>,
) -> Result<Source, IoError> {
    let err = read_error(name);
    let mut bytes = Vec::with_capacity(HEAD);
    (&mut stream)
        .take(HEAD as u64)
        .read_to_end(&mut bytes)
        .map_err(err)?;
    sniff(&bytes)?;
    stream.read_to_end(&mut bytes).map_err(err)?;
    Ok(Source::Read(bytes))
}

/// The contents of `path` (called `name` in errors), mapped when `mmap`
/// allows it (see the module docs). When it is not a regular file, `sniff`
/// judges its first [`HEAD`] bytes (fewer if it ends sooner) before the
/// rest is read, and its error is returned as it is.
pub(crate) fn load(
    path: &Path,
    name: &str,
    mmap: bool,
    sniff: impl Fn(&[u8]) -> Result<(), IoError>,
) -> Result<Source, IoError> {
    let err = read_error(name);
    let file = File::open(path).map_err(err)?;
    let meta = file.metadata().map_err(err)?;
    if !meta.is_file() && !meta.is_dir() {
        return read_stream(file, name, sniff);
    }
    read_file(file, &meta, mmap).map_err(err)
}

/// A regular file (or a directory, whose read fails), mapped if `mmap`.
fn read_file(mut file: File, meta: &std::fs::Metadata, mmap: bool) -> std::io::Result<Source> {
    if mmap && meta.is_file() && meta.len() >= MAP_THRESHOLD {
        // SAFETY: memmap2's contract is that the file is not modified or
        // truncated while the map lives (until the Source is dropped, after
        // parsing). This function cannot ensure that; the caller accepted
        // it by setting `ReadOptions::mmap` (see the module docs).
        let map = unsafe { memmap2::MmapOptions::new().populate().map(&file) };
        if let Ok(map) = map {
            return Ok(Source::Mapped(map));
        }
        // Some file systems cannot be mapped: read them instead.
    }
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    file.read_to_end(&mut bytes)?;
    Ok(Source::Read(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_files_are_mapped_only_when_asked_small_ones_read_both_whole() {
        let dir = tempfile::tempdir().unwrap();
        let small = dir.path().join("small");
        let large = dir.path().join("large");
        std::fs::write(&small, b"ply\n").unwrap();
        let big: Vec<u8> = (0..MAP_THRESHOLD as usize + 7).map(|i| i as u8).collect();
        std::fs::write(&large, &big).unwrap();
        let load = |p: &Path| load(p, "f", true, |_| Ok(()));
        let s = load(&small).unwrap();
        assert!(matches!(s, Source::Read(_)));
        assert_eq!(&*s, b"ply\n");
        let l = load(&large).unwrap();
        assert!(matches!(l, Source::Mapped(_)));
        assert_eq!(&*l, &big[..]);
        assert!(load(dir.path()).is_err(), "a directory is not a mesh file");
        // Without the opt-in even a large file is read.
        let read = super::load(&large, "f", false, |_| Ok(())).unwrap();
        assert!(matches!(read, Source::Read(_)));
        assert_eq!(&*read, &big[..]);
    }

    #[test]
    fn a_dash_is_stdin_and_is_named_so() {
        assert_eq!(Input::from(OsString::from("-")), Input::Stdin);
        assert_eq!(Input::Stdin.to_string(), "<stdin>");
        let file = Input::from(OsString::from("./-"));
        assert_eq!(file.path(), Some(Path::new("./-")));
    }
}
