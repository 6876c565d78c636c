//! Where a face sits in the file it was read from. The readers keep no
//! place per record (that would cost the quick paths time and every read
//! memory), so an error found after parsing — by the mesh build, or a
//! writer's check — scans the file again for the face it names. Only error
//! paths do this.

use super::error::{IoError, Location};
use super::{obj, off, ply, stl, Format, Input};
use crate::mesh::BuildError;

/// The line (ascii PLY, OBJ, OFF) or byte offset (binary PLY) where face `face`
/// of the file `bytes` starts; `None` when there is no such face.
pub fn locate_face(bytes: &[u8], face: usize) -> Option<Location> {
    match super::detect(bytes)? {
        Format::PlyAscii | Format::PlyBinaryLe | Format::PlyBinaryBe => {
            ply::locate_face(bytes, face)
        }
        Format::Obj => obj::locate_statement(bytes, b"f", face),
        Format::Off => off::locate_face(bytes, face),
        Format::Stl | Format::StlAscii => stl::locate_facet(bytes, face),
    }
}

/// [`locate_face`] in the file `input`, read again (and decompressed again
/// if it is gzip: the place is in the decompressed text). `None` when it is
/// not a regular file: standard input, a pipe or a device cannot be read
/// twice (and opening a FIFO again would wait for a new writer).
pub fn face_location(input: &Input, face: usize) -> Option<Location> {
    if !std::fs::metadata(input.path()?).ok()?.is_file() {
        return None;
    }
    // Read, never mapped: the error path has no caller to promise the file
    // stays unchanged.
    locate_face(&super::load(input, "", None, false).ok()?, face)
}

/// `error`, from building the mesh of the file `input`, as an
/// [`IoError::Build`] that says where in the file its face is.
pub fn placed(input: &Input, error: BuildError) -> IoError {
    let at = match error {
        BuildError::IndexOutOfRange { face, .. } | BuildError::EmptyFace { face } => {
            face_location(input, face)
        }
        _ => None,
    };
    IoError::Build {
        file: input.to_string(),
        at,
        source: error,
    }
}
