//! What chimesh builds rather than reads: the glued surfaces of `chimesh
//! surface` and the advancing-front meshes of `chimesh mesh`, as `Core`s.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use chimesh::front::{
    self, Domain, DomainError, MeshOptions, Pslg, PslgKind, PslgOptions, PslgSegment, PslgVertex,
    Region, Sizing, TriangleFiles,
};
use chimesh::glam::DVec2;
use chimesh::io::Document;
use chimesh::surface::{self, SurfaceKind, SurfaceOptions, Word};
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::core::Core;
use crate::errors::{py_err, refuse, to_py};

fn built(mesh: chimesh::Mesh, comment: String, warnings: Vec<String>) -> Core {
    let mut doc = Document::from_mesh(&mesh);
    doc.comments.push(comment);
    Core::with_mesh(doc, mesh, warnings)
}

/// One of the seven kinds glued from the meshed unit square, embedded in
/// R³ (or flat: the square's own coordinates).
#[pyfunction]
pub fn surface_kind(py: Python<'_>, kind: &str, h: f64, flat: bool) -> PyResult<Core> {
    let kind: SurfaceKind = kind.parse().map_err(py_err)?;
    let options = SurfaceOptions::default().h(h).flat(flat);
    let s = py
        .detach(|| surface::build(kind, &options))
        .map_err(py_err)?;
    let comment = format!("chimesh surface {kind} --h {h}: {} segments per side", s.n);
    Ok(built(s.mesh, comment, Vec::new()))
}

/// A polygon word's surface, as `chimesh surface` reads its arguments: an
/// explicit `word`, `connected-sum X Y` (`operands`), or a preset or kind
/// name (`genus-2`, `crosscaps-3`, `torus` with boundary circles), with
/// `boundary` circles cut out.
#[pyfunction]
#[pyo3(signature = (spec, operands, word, boundary, h))]
pub fn surface_word(
    py: Python<'_>,
    spec: Option<&str>,
    operands: Vec<String>,
    word: Option<&str>,
    boundary: usize,
    h: f64,
) -> PyResult<Core> {
    let word = match (word, spec) {
        (Some(w), _) => Word::parse(w).map_err(py_err)?,
        (None, Some("connected-sum")) => Word::connected_sum(&operands).map_err(py_err)?,
        (None, Some(spec)) if operands.is_empty() => Word::preset(spec).map_err(py_err)?,
        (None, Some(_)) => {
            return Err(refuse(
                "only connected-sum takes further surfaces".to_string(),
            ))
        }
        (None, None) => {
            return Err(refuse(
                "name a surface (torus, genus-2, connected-sum, …) or give word=",
            ))
        }
    };
    let word = word.with_boundary(boundary).map_err(py_err)?;
    let s = py
        .detach(|| surface::build_word(&word, h))
        .map_err(py_err)?;
    let comment = format!(
        "chimesh surface --word \"{word}\" --h {h}: {} segments per polygon side",
        s.segments
    );
    Ok(built(s.mesh, comment, Vec::new()))
}

/// `chimesh mesh`'s options (the PSLG route, which every domain here takes).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct Options {
    smooth: u32,
    min_angle: f64,
    grade: f64,
    max_area: Option<f64>,
    convex_hull: bool,
    strict: bool,
    cleanup: bool,
    size: Option<PathBuf>,
    /// Bytes the job may use; `None`: what the machine has available.
    max_memory: Option<u64>,
}

impl Options {
    fn pslg_options(&self, h: f64, point_set: bool) -> PyResult<PslgOptions> {
        if !(self.grade.is_finite() && self.grade >= 1.0) {
            return Err(refuse(format!(
                "grade must be a number ≥ 1, got {}",
                self.grade
            )));
        }
        let background = match &self.size {
            Some(path) => Some(Arc::new(
                front::read_background(path).map_err(|e| refuse(e.to_string()))?,
            )),
            None => None,
        };
        let budget = self
            .max_memory
            .or_else(|| chimesh::memory::available().map(|a| a.bytes));
        let mut options = PslgOptions::new(h);
        options.mesh = MeshOptions::new(h)
            .smooth(self.smooth)
            .cleanup(self.cleanup)
            .min_angle(self.min_angle)
            .memory_budget(budget)
            .sizing(Sizing {
                grade: self.grade,
                background,
            });
        options.strict = self.strict;
        options.convex_hull = self.convex_hull || point_set;
        options.max_area = self.max_area;
        Ok(options)
    }
}

/// The advancing-front mesh of `domain` — a built-in name, a `.poly` or
/// `.node` path, or a dict of arrays shaped like the `triangle` package's
/// (flattened by the Python layer) — carrying Triangle's markers, regions
/// and segments as attributes.
#[pyfunction]
pub fn mesh(py: Python<'_>, domain: &Bound<'_, PyAny>, h: f64, options: Options) -> PyResult<Core> {
    let (pslg, kind) = match domain.cast::<PyDict>() {
        Ok(dict) => (pslg_of_dict(dict)?, PslgKind::Poly),
        Err(_) => pslg_of_name(&domain.extract::<String>()?, h)?,
    };
    let opts = options.pslg_options(h, kind == PslgKind::PointSet)?;
    let res = py
        .detach(|| front::mesh_pslg(&pslg, &opts))
        .map_err(py_err)?;
    let doc = chimesh::pslg_document(&res.out.mesh, &TriangleFiles::new(&res, pslg.base));
    let warnings = res.warnings.iter().map(|w| w.to_string()).collect();
    Ok(Core::with_mesh(doc, res.out.mesh, warnings))
}

/// A built-in domain, else a Triangle file, as `chimesh mesh DOMAIN` decides.
fn pslg_of_name(name: &str, h: f64) -> PyResult<(Pslg, PslgKind)> {
    match Domain::builtin(name, h) {
        Ok(d) => Ok((Pslg::from_domain(&d), PslgKind::Poly)),
        Err(DomainError::UnknownBuiltin(_))
            if name.ends_with(".poly") || name.ends_with(".node") || Path::new(name).exists() =>
        {
            Pslg::read(Path::new(name)).map_err(py_err)
        }
        Err(e) => Err(to_py(e.into())),
    }
}

/// A flat float64 or int64 array of the dict, empty when absent.
fn flat<'py, T: numpy::Element + Copy>(dict: &Bound<'py, PyDict>, key: &str) -> PyResult<Vec<T>> {
    match dict.get_item(key)? {
        Some(a) => Ok(a.extract::<PyReadonlyArray1<'py, T>>()?.as_array().to_vec()),
        None => Ok(Vec::new()),
    }
}

/// The graph of `vertices` (n×2), `segments` (s×2), `holes` (k×2),
/// `regions` (r×4: x, y, attribute, max area), `vertex_markers`,
/// `segment_markers`, `vertex_attributes` (n×a), each flattened.
fn pslg_of_dict(dict: &Bound<'_, PyDict>) -> PyResult<Pslg> {
    let xy: Vec<f64> = flat(dict, "vertices")?;
    let n = xy.len() / 2;
    let markers: Vec<i64> = flat(dict, "vertex_markers")?;
    let attributes: Vec<f64> = flat(dict, "vertex_attributes")?;
    let n_attributes = attributes.len().checked_div(n).unwrap_or(0);
    if attributes.len() != n * n_attributes {
        return Err(refuse(format!(
            "domain: {} vertex attributes are not the same number for each of the {n} vertices",
            attributes.len()
        )));
    }
    let vertices = (0..n)
        .map(|i| PslgVertex {
            p: DVec2::new(xy[2 * i], xy[2 * i + 1]),
            attributes: attributes[i * n_attributes..(i + 1) * n_attributes].to_vec(),
            marker: markers.get(i).copied().unwrap_or(0),
        })
        .collect();
    let ends: Vec<i64> = flat(dict, "segments")?;
    let segment_markers: Vec<i64> = flat(dict, "segment_markers")?;
    let segments = ends
        .chunks_exact(2)
        .enumerate()
        .map(|(i, ab)| {
            let end = |v: i64| {
                usize::try_from(v).ok().filter(|&v| v < n).ok_or_else(|| {
                    refuse(format!(
                        "segment {i}: vertex {v} is not one of the {n} vertices (0 to {})",
                        n.saturating_sub(1)
                    ))
                })
            };
            Ok(PslgSegment {
                a: end(ab[0])?,
                b: end(ab[1])?,
                marker: segment_markers.get(i).copied().unwrap_or(0),
            })
        })
        .collect::<PyResult<_>>()?;
    let points = |v: Vec<f64>| v.chunks_exact(2).map(|p| DVec2::new(p[0], p[1])).collect();
    let regions = flat::<f64>(dict, "regions")?
        .chunks_exact(4)
        .map(|r| Region {
            p: DVec2::new(r[0], r[1]),
            attribute: r[2],
            max_area: r[3],
        })
        .collect();
    Ok(Pslg {
        vertices,
        segments,
        holes: points(flat(dict, "holes")?),
        regions,
        n_attributes,
        ..Pslg::default()
    })
}
