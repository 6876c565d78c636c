//! Where a face sits in the file it was read from. The readers keep no
//! place per record (that would cost the quick paths time and every read
//! memory), so an error found after parsing — by the mesh build, or a
//! writer's check — scans the file again for the face it names. Only error
//! paths do this.

use std::path::Path;

use super::error::{IoError, Location};
use super::{obj, ply, source};
use crate::mesh::BuildError;

/// The line (ascii PLY, OBJ) or byte offset (binary PLY) where face `face`
/// of the file `bytes` starts; `None` when there is no such face.
pub fn locate_face(bytes: &[u8], face: usize) -> Option<Location> {
    if super::looks_ply(bytes) {
        ply::locate_face(bytes, face)
    } else {
        obj::locate_statement(bytes, b"f", face)
    }
}

/// [`locate_face`] in the file at `path`, read again. `None` when it is not
/// a regular file: a pipe or device cannot be read twice (and opening a
/// FIFO again would wait for a new writer).
pub fn face_location(path: &Path, face: usize) -> Option<Location> {
    if !std::fs::metadata(path).ok()?.is_file() {
        return None;
    }
    locate_face(&source::load(path, "", |_| Ok(())).ok()?, face)
}

/// `error`, from building the mesh of the file at `path`, as an
/// [`IoError::Build`] that says where in the file its face is.
pub fn placed(path: &Path, error: BuildError) -> IoError {
    let at = match error {
        BuildError::IndexOutOfRange { face, .. } | BuildError::EmptyFace { face } => {
            face_location(path, face)
        }
        _ => None,
    };
    IoError::Build {
        file: path.display().to_string(),
        at,
        source: error,
    }
}
