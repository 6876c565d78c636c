//! [`Error`]: the one error type of the crate-root API, wrapping each
//! module's own error.

use std::path::PathBuf;

use crate::{front, io, mesh, surface, topology};

/// Why a call of the crate-root API ([`read_mesh`](crate::read_mesh),
/// [`glue`](crate::glue), …) failed.
///
/// Each variant wraps the error of the module that failed, unchanged: its
/// message is the variant's message (naming the file and the line or byte
/// where that applies), and [`source()`](std::error::Error::source) goes on
/// to what caused it (the operating system's error for a file that cannot
/// be read, the build error for a face that cannot be built). Match on the
/// variant to reach the module error itself. Every module error converts
/// with `?`.
///
/// ```
/// use std::error::Error as _;
///
/// let err = chimesh::read_mesh("/nonexistent/mesh.ply").unwrap_err();
/// assert!(matches!(err, chimesh::Error::Io(_)));
/// assert!(err.to_string().starts_with("/nonexistent/mesh.ply: cannot read"));
/// let cause = err.source().and_then(|s| s.downcast_ref::<std::io::Error>());
/// assert_eq!(cause.map(|e| e.kind()), Some(std::io::ErrorKind::NotFound));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Reading or writing a mesh file failed (also: a face the mesh could
    /// not be built from, placed in its file).
    #[error(transparent)]
    Io(#[from] io::IoError),
    /// A mesh file's name has no extension a writer is chosen by.
    #[error("{}: cannot tell the format from the name: expected the extension .ply, .obj, .off or .stl (optionally followed by .gz)", path.display())]
    UnknownExtension {
        /// The path as given.
        path: PathBuf,
    },
    /// Faces that do not make a half-edge mesh.
    #[error(transparent)]
    Build(#[from] mesh::BuildError),
    /// A domain that cannot be meshed (a bad loop, a `.poly` file's error).
    #[error(transparent)]
    Domain(#[from] front::DomainError),
    /// The advancing front refused the job or could not finish it.
    #[error(transparent)]
    Mesh(#[from] front::MeshError),
    /// A planar straight-line graph could not be meshed.
    #[error(transparent)]
    Pslg(#[from] front::PslgError),
    /// A glued surface could not be built.
    #[error(transparent)]
    Surface(#[from] surface::SurfaceError),
    /// A surface name that is none of the seven kinds.
    #[error(transparent)]
    UnknownKind(#[from] surface::UnknownKind),
    /// A polygon word that does not parse.
    #[error(transparent)]
    Word(#[from] surface::WordError),
    /// Integer homology overflowed 128-bit arithmetic.
    #[error(transparent)]
    Homology(#[from] topology::HomologyOverflow),
}
