//! The bytes of an input file: memory-mapped when it is a large regular
//! file, read into memory otherwise (pipes, devices, small files).
//!
//! Mapping skips the kernel's copy into a fresh buffer and the page faults
//! on that buffer, which were a third of the time of a binary PLY read.
//! The price: a file truncated by another process *while* it is being
//! parsed makes the process fault (SIGBUS) instead of reporting an error;
//! every mesh reader that maps its input (ripgrep, most PLY loaders) accepts
//! this, and reading a file that is being rewritten was never meaningful.

use std::fs::File;
use std::ops::Deref;
use std::path::Path;

/// Files smaller than this are read: mapping them costs more than copying.
const MAP_THRESHOLD: u64 = 1 << 20;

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

/// The contents of `path`.
pub(crate) fn load(path: &Path) -> std::io::Result<Source> {
    let mut file = File::open(path)?;
    let meta = file.metadata()?;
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
    std::io::Read::read_to_end(&mut file, &mut bytes)?;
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
        let s = load(&small).unwrap();
        assert!(matches!(s, Source::Read(_)));
        assert_eq!(&*s, b"ply\n");
        let l = load(&large).unwrap();
        assert!(matches!(l, Source::Mapped(_)));
        assert_eq!(&*l, &big[..]);
        assert!(load(dir.path()).is_err(), "a directory is not a mesh file");
    }
}
