//! The native half of the `chimesh` Python package (`chimesh._chimesh`):
//! meshes cross as numpy arrays built from the library's vectors (no Python
//! object per element), and every long call runs with the GIL released.
//! The pure-Python layer (`python/chimesh/__init__.py`) gives the public
//! names; this module is its engine.

mod columns;
mod core;
mod corners;
mod domains;
mod errors;

use pyo3::prelude::*;

#[pymodule]
fn _chimesh(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("Error", m.py().get_type::<errors::Error>())?;
    m.add_class::<core::Core>()?;
    m.add_function(wrap_pyfunction!(core::read, m)?)?;
    m.add_function(wrap_pyfunction!(core::from_arrays, m)?)?;
    m.add_function(wrap_pyfunction!(core::diff, m)?)?;
    m.add_function(wrap_pyfunction!(domains::surface_kind, m)?)?;
    m.add_function(wrap_pyfunction!(domains::surface_word, m)?)?;
    m.add_function(wrap_pyfunction!(domains::mesh, m)?)?;
    m.add("DEFAULT_H", chimesh::surface::DEFAULT_H)?;
    m.add("MIN_ANGLE", chimesh::front::THIN_DEGREES)?;
    m.add("GRADE", chimesh::front::sizing::DEFAULT_GRADE)?;
    Ok(())
}
