//! Attribute columns across the boundary: a [`Column`] becomes a numpy
//! array of its own dtype (one copy of the vector, no Python object per
//! value), and a numpy array of one of PLY's eight scalar dtypes becomes a
//! column of that type.

use chimesh::io::attributes::Column;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::errors::refuse;

/// `values` as a 1-D array, or `(len / width, width)` when `width > 1`.
pub fn to_numpy<'py>(
    py: Python<'py>,
    values: &Column,
    width: usize,
) -> PyResult<Bound<'py, PyAny>> {
    array(py, values, (width > 1).then_some(width))
}

/// `values` as a 2-D array of rows of `width` (a (P, k) pool; (0, 0)
/// for a pool of no channel).
pub fn rows_to_numpy<'py>(
    py: Python<'py>,
    values: &Column,
    width: usize,
) -> PyResult<Bound<'py, PyAny>> {
    array(py, values, Some(width))
}

/// `values` flat, or in rows of `width` when given.
fn array<'py>(
    py: Python<'py>,
    values: &Column,
    width: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    macro_rules! array {
        ($v:expr) => {{
            let flat = PyArray1::from_slice(py, $v);
            match width {
                Some(k) => Ok(flat.reshape([$v.len() / k.max(1), k])?.into_any()),
                None => Ok(flat.into_any()),
            }
        }};
    }
    match values {
        Column::I8(v) => array!(v),
        Column::U8(v) => array!(v),
        Column::I16(v) => array!(v),
        Column::U16(v) => array!(v),
        Column::I32(v) => array!(v),
        Column::U32(v) => array!(v),
        Column::F32(v) => array!(v),
        Column::F64(v) => array!(v),
    }
}

/// A numpy array of PLY's scalar dtypes (int8 … float64, 1-D, or 2-D for a
/// per-corner attribute with several values per corner) as a column and
/// its width (values per row). `what` names the attribute in the error.
pub fn from_numpy(array: &Bound<'_, PyAny>, what: &str) -> PyResult<(Column, usize)> {
    macro_rules! try_dtype {
        ($t:ty, $variant:ident) => {
            if let Ok(a) = array.extract::<PyReadonlyArray1<$t>>() {
                return Ok((Column::$variant(a.as_array().to_vec()), 1));
            }
            if let Ok(a) = array.extract::<PyReadonlyArray2<$t>>() {
                let width = a.as_array().ncols();
                let values = a.as_array().iter().copied().collect();
                return Ok((Column::$variant(values), width));
            }
        };
    }
    try_dtype!(i8, I8);
    try_dtype!(u8, U8);
    try_dtype!(i16, I16);
    try_dtype!(u16, U16);
    try_dtype!(i32, I32);
    try_dtype!(u32, U32);
    try_dtype!(f32, F32);
    try_dtype!(f64, F64);
    let dtype = array
        .getattr("dtype")
        .and_then(|d| d.str().map(|s| s.to_string()))
        .unwrap_or_else(|_| "not an array".to_string());
    Err(refuse(format!(
        "attribute `{what}`: expected a 1-D or 2-D numpy array of int8, uint8, int16, uint16, \
         int32, uint32, float32 or float64 (the types PLY holds), got {dtype}"
    )))
}

/// An (n, 3) float64 array from a flat vector of xyz triples.
pub fn points<'py>(py: Python<'py>, xyz: Vec<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = xyz.len() / 3;
    PyArray1::from_vec(py, xyz).reshape([n, 3])
}
