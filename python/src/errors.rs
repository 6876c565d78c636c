//! chimesh's errors as Python exceptions: a file the operating system
//! refused is the `OSError` subclass of its kind, everything else
//! `chimesh.Error` (a `ValueError`); the message is the CLI's (without its
//! `chimesh: ` prefix), naming the file and the line or byte.

use std::io::ErrorKind;

use chimesh::io::IoError;
use pyo3::exceptions::{
    PyFileExistsError, PyFileNotFoundError, PyIsADirectoryError, PyNotADirectoryError, PyOSError,
    PyPermissionError, PyValueError,
};
use pyo3::PyErr;

pyo3::create_exception!(
    chimesh,
    Error,
    PyValueError,
    "A mesh, file or request chimesh refuses; the message names the file and the line or byte."
);

/// `e` as the Python exception of its kind, with the CLI's message.
pub fn to_py(e: chimesh::Error) -> PyErr {
    let message = e.to_string();
    match &e {
        chimesh::Error::Io(IoError::Read { source, .. } | IoError::Write { source, .. }) => {
            os_error(source.kind(), message)
        }
        _ => Error::new_err(message),
    }
}

/// Any error of a module, through the crate-root [`chimesh::Error`].
pub fn py_err(e: impl Into<chimesh::Error>) -> PyErr {
    to_py(e.into())
}

/// A refusal worded here (an argument Python passed that chimesh cannot take).
pub fn refuse(message: impl Into<String>) -> PyErr {
    Error::new_err(message.into())
}

fn os_error(kind: ErrorKind, message: String) -> PyErr {
    match kind {
        ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
        ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
        ErrorKind::AlreadyExists => PyFileExistsError::new_err(message),
        ErrorKind::IsADirectory => PyIsADirectoryError::new_err(message),
        ErrorKind::NotADirectory => PyNotADirectoryError::new_err(message),
        _ => PyOSError::new_err(message),
    }
}
