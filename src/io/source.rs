//! The bytes of an input file: memory-mapped when it is a large regular
//! file, read into memory otherwise (pipes, devices, small files). A
//! stream has no length to check, and may never end (`/dev/zero`): its
//! first bytes are read and judged first, and only a stream that looks
//! like a mesh file is read on to its end.
//!
//! Mapping skips the kernel's copy into a fresh buffer and the page faults
//! on that buffer, which were a third of the time of a binary PLY read.
//! The price: a file truncated by another process *while* it is being
//! parsed makes the process fault (SIGBUS) instead of reporting an error;
//! every mesh reader that maps its input (ripgrep, most PLY loaders) accepts
//! this, and reading a file that is being rewritten was never meaningful.

use std::fs::File;
use std::io::Read;
use std::ops::Deref;
use std::path::Path;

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

/// The contents of `path` (called `name` in errors). When it is not a
/// regular file, `sniff` judges its first [`HEAD`] bytes (fewer if it ends
/// sooner) before the rest is read, and its error is returned as it is.
pub(crate) fn load(
    path: &Path,
    name: &str,
    sniff: impl Fn(&[u8]) -> Result<(), IoError>,
) -> Result<Source, IoError> {
    let err = |source| IoError::Read {
        file: name.to_string(),
        source,
    };
    let mut file = File::open(path).map_err(err)?;
    let meta = file.metadata().map_err(err)?;
    if !meta.is_file() && !meta.is_dir() {
        let mut bytes = Vec::with_capacity(HEAD);
        (&mut file)
            .take(HEAD as u64)
            .read_to_end(&mut bytes)
            .map_err(err)?;
        sniff(&bytes)?;
        file.read_to_end(&mut bytes).map_err(err)?;
        return Ok(Source::Read(bytes));
    }
    read_file(file, &meta).map_err(err)
}

/// A regular file (or a directory, whose read fails).
fn read_file(mut file: File, meta: &std::fs::Metadata) -> std::io::Result<Source> {
    if meta.is_file() && meta.len() >= MAP_THRESHOLD {
        // SAFETY: the map is read-only and private to this call; see the
        // module comment for the one way another process can break it.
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
    fn large_files_are_mapped_small_ones_read_both_whole() {
        let dir = tempfile::tempdir().unwrap();
        let small = dir.path().join("small");
        let large = dir.path().join("large");
        std::fs::write(&small, b"ply\n").unwrap();
        let big: Vec<u8> = (0..MAP_THRESHOLD as usize + 7).map(|i| i as u8).collect();
        std::fs::write(&large, &big).unwrap();
        let load = |p: &Path| load(p, "f", |_| Ok(()));
        let s = load(&small).unwrap();
        assert!(matches!(s, Source::Read(_)));
        assert_eq!(&*s, b"ply\n");
        let l = load(&large).unwrap();
        assert!(matches!(l, Source::Mapped(_)));
        assert_eq!(&*l, &big[..]);
        assert!(load(dir.path()).is_err(), "a directory is not a mesh file");
    }
}
