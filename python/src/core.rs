//! `Core`, the native mesh behind `chimesh.Mesh`: the file's document (every
//! attribute with its declared type, each format's extras) and its
//! half-edge mesh, built once. Reading, writing, the report, canonical
//! text and diff are calls on it; arrays are made on request.

use std::path::PathBuf;
use std::sync::OnceLock;

use chimesh::canon::{self, DiffOptions};
use chimesh::io::attributes::{
    Column, CornerPool, Element, Property, PropertyData, PropertyKind, Scalar, TypeName,
};
use chimesh::io::{self, Document, Format, Input, ReadOptions};
use chimesh::{FaceList, Mesh};
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::columns::{from_numpy, points, to_numpy};
use crate::corners::{corner_property, pool_arrays, INDEX_SUFFIX};
use crate::errors::{py_err, refuse, to_py};

/// A mesh: its document and its half-edge structure, immutable. A file's
/// mesh is built on first use: the report of a triangle surface needs none.
#[pyclass(frozen, module = "chimesh._chimesh")]
pub struct Core {
    pub doc: Document,
    mesh: OnceLock<Mesh>,
    /// The reader's quirks and the mesher's repairs, as messages.
    pub warnings: Vec<String>,
}

impl Core {
    /// A core over `mesh` and the document made from it.
    pub fn with_mesh(doc: Document, mesh: Mesh, warnings: Vec<String>) -> Core {
        Core {
            doc,
            mesh: OnceLock::from(mesh),
            warnings,
        }
    }

    /// `doc`, checked so that its mesh can be built later; a face that
    /// cannot be built is an error placed in `file` when there is one.
    fn build(doc: Document, file: Option<&std::path::Path>) -> Result<Core, chimesh::Error> {
        if let Err(e) = Mesh::check_faces(doc.positions.len(), &doc.faces) {
            return Err(match file {
                Some(path) => io::placed(&Input::from(path), e).into(),
                None => e.into(),
            });
        }
        let warnings = doc.warnings.iter().map(|w| w.to_string()).collect();
        Ok(Core {
            doc,
            mesh: OnceLock::new(),
            warnings,
        })
    }

    /// The half-edge mesh, built on first use (`build` checked the faces).
    pub fn mesh(&self) -> &Mesh {
        self.mesh.get_or_init(|| {
            Mesh::from_faces(self.doc.positions.clone(), &self.doc.faces)
                .expect("Core::build checked that the faces build")
        })
    }
}

/// Reads a PLY, OBJ, OFF or STL file (gzipped or not) as `chimesh info`
/// does: quirks become warnings, or errors with `strict`.
#[pyfunction]
#[pyo3(signature = (path, strict = false, weld = true, mmap = false))]
pub fn read(py: Python<'_>, path: PathBuf, strict: bool, weld: bool, mmap: bool) -> PyResult<Core> {
    py.detach(move || {
        let options = ReadOptions::default()
            .strict(strict)
            .no_weld(!weld)
            .mmap(mmap);
        let doc = io::read_with(&path, &options).map_err(chimesh::Error::from)?;
        Core::build(doc, Some(&path))
    })
    .map_err(to_py)
}

#[pymethods]
impl Core {
    #[getter]
    fn n_vertices(&self) -> usize {
        self.doc.positions.len()
    }

    #[getter]
    fn n_faces(&self) -> usize {
        self.doc.faces.len()
    }

    /// The positions, an (n, 3) float64 array.
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let xyz = self
            .doc
            .positions
            .iter()
            .flat_map(|p| p.to_array())
            .collect();
        Ok(points(py, xyz)?.into_any())
    }

    /// The faces as `(offsets, indices)`, int64: face `i` is
    /// `indices[offsets[i]:offsets[i + 1]]`.
    fn faces<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<i64>>) {
        let widen = |v: &[u32]| v.iter().map(|&i| i64::from(i)).collect::<Vec<_>>();
        let faces = &self.doc.faces;
        (
            PyArray1::from_vec(py, widen(faces.offsets())),
            PyArray1::from_vec(py, widen(faces.indices())),
        )
    }

    /// The attribute table as `(vertex, face, corner, elements)` dicts of
    /// numpy arrays, in file order; `elements` maps each other element
    /// (PLY's `edge`, …) to its properties. Each corner attribute is a pool
    /// and its index (`corners.rs`): OBJ's `vt`/`vn` as read, a PLY face
    /// list of a value group per corner as the pool of its corners. A list
    /// property of any other form is left out (and still written back).
    fn attributes<'py>(&self, py: Python<'py>) -> PyResult<[Bound<'py, PyDict>; 4]> {
        let [vertex, face, corner, elements] = std::array::from_fn(|_| PyDict::new(py));
        for element in &self.doc.attributes.elements {
            let target = if holds(element, |d| matches!(d, PropertyData::Position(_))) {
                vertex.clone()
            } else if holds(element, |d| matches!(d, PropertyData::FaceIndices)) {
                face.clone()
            } else {
                let own = PyDict::new(py);
                elements.set_item(&element.name, &own)?;
                own
            };
            for p in &element.properties {
                match &p.data {
                    PropertyData::Scalar(column) => {
                        target.set_item(&p.name, to_numpy(py, column, 1)?)?
                    }
                    PropertyData::List { offsets, values } if target.is(&face) => {
                        let faces = &self.doc.faces;
                        let pool = corner_width(faces, offsets).and_then(|width| {
                            CornerPool::from_corner_list(offsets, values, faces, width)
                        });
                        if let Some(pool) = pool {
                            self.set_pool(&corner, &p.name, &pool)?;
                        }
                    }
                    PropertyData::Corner(pool) if target.is(&face) => {
                        self.set_pool(&corner, &p.name, pool)?
                    }
                    _ => {}
                }
            }
        }
        Ok([vertex, face, corner, elements])
    }

    /// What the reader read past, and what the mesher repaired, as messages.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// `chimesh info --json`'s object as JSON text, with the homology
    /// generators when asked (a shortest basis with `shortest`).
    #[pyo3(signature = (generators = false, shortest = false))]
    fn info(&self, py: Python<'_>, generators: bool, shortest: bool) -> PyResult<String> {
        if shortest && !generators {
            return Err(refuse("shortest=True needs generators=True".to_string()));
        }
        py.detach(|| {
            let fast = match generators {
                false => chimesh::info_triangles(&self.doc.positions, &self.doc.faces),
                true => None,
            };
            let info = match fast {
                Some(info) => info,
                None => {
                    let g = match generators {
                        true => Some(
                            chimesh::info_generators(self.mesh(), shortest)
                                .map_err(|e| refuse(e.to_string()))?,
                        ),
                        false => None,
                    };
                    chimesh::info(self.mesh(), g.as_ref())
                }
            };
            let warnings: Vec<_> = self.doc.warnings.iter().collect();
            let json = serde_json::to_string(&chimesh::with_warnings(&info, &warnings));
            json.map_err(|e| refuse(format!("cannot encode the report as JSON: {e}")))
        })
    }

    /// `chimesh canon`'s text: order-independent, at `precision` digits.
    #[pyo3(signature = (precision = canon::DEFAULT_PRECISION))]
    fn canon(&self, py: Python<'_>, precision: u32) -> PyResult<String> {
        if !(1..=17).contains(&precision) {
            return Err(refuse(format!(
                "precision must be 1 to 17 significant digits, got {precision}"
            )));
        }
        Ok(py.detach(|| canon::document_text(&self.doc, precision)))
    }

    /// Writes the document to `path` in the format its extension names;
    /// returns `(dropped, converted)`: what the format could not carry, and
    /// what it carried in another form.
    fn write(&self, py: Python<'_>, path: PathBuf) -> PyResult<(Vec<String>, Vec<String>)> {
        let format = Format::from_path(&path)
            .ok_or_else(|| to_py(chimesh::Error::UnknownExtension { path: path.clone() }))?;
        let report = py
            .detach(|| io::write(&path, &self.doc, format))
            .map_err(py_err)?;
        Ok((report.dropped, report.converted))
    }
}

impl Core {
    /// `pool` in `corner` as `name` (its rows) and `name_index`.
    fn set_pool(&self, corner: &Bound<'_, PyDict>, name: &str, pool: &CornerPool) -> PyResult<()> {
        let (rows, index) = pool_arrays(corner.py(), pool, self.doc.faces.n_corners())?;
        corner.set_item(name, rows)?;
        corner.set_item(format!("{name}{INDEX_SUFFIX}"), index)
    }
}

fn holds(element: &Element, what: impl Fn(&PropertyData) -> bool) -> bool {
    element.properties.iter().any(|p| what(&p.data))
}

/// `k` when every face's list holds `k` values per corner (k ≥ 1), so the
/// values are a (corners, k) array; `None` for any other list.
fn corner_width(faces: &FaceList, offsets: &[u32]) -> Option<usize> {
    let lens = offsets.windows(2).map(|w| w[1].checked_sub(w[0]));
    let mut width = None;
    for (face, len) in faces.iter().zip(lens) {
        let (corners, len) = (face.len(), len? as usize);
        if corners == 0 || len % corners != 0 {
            return None;
        }
        match width {
            None if len > 0 => width = Some(len / corners),
            Some(k) if k * corners != len => return None,
            _ => {}
        }
    }
    (offsets.len() == faces.len() + 1).then_some(width?)
}

/// `chimesh diff`'s report of `a` against `b` as JSON text.
#[pyfunction]
#[pyo3(signature = (a, b, tol = 0.0))]
pub fn diff(py: Python<'_>, a: &Core, b: &Core, tol: f64) -> PyResult<String> {
    if !(tol >= 0.0 && tol.is_finite()) {
        return Err(refuse(format!(
            "tol must be a finite number ≥ 0, got {tol}"
        )));
    }
    py.detach(|| {
        let options = DiffOptions {
            tol,
            ..DiffOptions::default()
        };
        let report = canon::diff_documents(&a.doc, &b.doc, &options);
        serde_json::to_string(&report).map_err(|e| refuse(format!("cannot encode the diff: {e}")))
    })
}

/// A mesh from arrays: (n, 3) float64 positions, faces as `offsets` and
/// `indices` (int64), and attribute dicts (1-D arrays of PLY's scalar
/// dtypes; corner attributes 1-D or (corners, k)).
#[pyfunction]
pub fn from_arrays(
    py: Python<'_>,
    vertices: PyReadonlyArray2<'_, f64>,
    offsets: PyReadonlyArray1<'_, i64>,
    indices: PyReadonlyArray1<'_, i64>,
    vertex: &Bound<'_, PyDict>,
    face: &Bound<'_, PyDict>,
    corner: &Bound<'_, PyDict>,
) -> PyResult<Core> {
    let xyz = vertices.as_array();
    if xyz.ncols() != 3 {
        return Err(refuse(format!(
            "vertices: expected an (n, 3) array, got shape {:?}",
            xyz.shape()
        )));
    }
    let positions = xyz
        .rows()
        .into_iter()
        .map(|r| chimesh::glam::DVec3::new(r[0], r[1], r[2]))
        .collect();
    let faces = face_list(offsets.as_array().iter(), indices.as_array().iter())?;
    let mut doc = Document {
        positions,
        faces,
        ..Document::default()
    };
    if !(vertex.is_empty() && face.is_empty() && corner.is_empty()) {
        doc.attributes.elements = vec![
            vertex_element(&doc, vertex)?,
            face_element(&doc, face, corner)?,
        ];
    }
    py.detach(move || Core::build(doc, None)).map_err(to_py)
}

/// Offsets and corners as u32, each index checked.
fn face_list<'a>(
    offsets: impl Iterator<Item = &'a i64>,
    indices: impl Iterator<Item = &'a i64>,
) -> PyResult<FaceList> {
    let narrow = |what: &str, i: usize, v: i64| {
        u32::try_from(v).map_err(|_| {
            refuse(format!(
                "faces: {what} {i} is {v}; expected 0 to {}",
                u32::MAX
            ))
        })
    };
    let offsets = offsets
        .enumerate()
        .map(|(i, &v)| narrow("offset", i, v))
        .collect::<PyResult<Vec<_>>>()?;
    let indices = indices
        .enumerate()
        .map(|(i, &v)| narrow("corner", i, v))
        .collect::<PyResult<Vec<_>>>()?;
    FaceList::from_parts(offsets, indices).map_err(|e| refuse(format!("faces: {e}")))
}

fn scalar_property(name: String, column: Column) -> Property {
    Property {
        name,
        kind: PropertyKind::Scalar(TypeName::new(column.scalar())),
        data: PropertyData::Scalar(column),
    }
}

/// Each attribute of `dict`, checked to have `rows` rows of width 1.
fn scalar_properties(dict: &Bound<'_, PyDict>, rows: usize, of: &str) -> PyResult<Vec<Property>> {
    dict.iter()
        .map(|(name, array)| {
            let name: String = name.extract()?;
            let (column, width) = from_numpy(&array, &name)?;
            if width != 1 || column.len() != rows {
                return Err(refuse(format!(
                    "{of} attribute `{name}`: expected {rows} values, one per {of}, got {} in rows of {width}",
                    column.len()
                )));
            }
            Ok(scalar_property(name, column))
        })
        .collect()
}

/// The vertex element: positions as double `x, y, z`, then the attributes.
fn vertex_element(doc: &Document, attributes: &Bound<'_, PyDict>) -> PyResult<Element> {
    let axis = |name: &str, a| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(TypeName::new(Scalar::F64)),
        data: PropertyData::Position(a),
    };
    let mut properties = vec![axis("x", 0), axis("y", 1), axis("z", 2)];
    properties.extend(scalar_properties(
        attributes,
        doc.positions.len(),
        "vertex",
    )?);
    Ok(Element {
        name: "vertex".into(),
        count: doc.positions.len(),
        properties,
    })
}

/// The smallest PLY list count type for lists of up to `longest` items.
fn count_type(longest: usize) -> TypeName {
    TypeName::new(if longest <= 255 {
        Scalar::U8
    } else {
        Scalar::U32
    })
}

/// The face element: `vertex_indices`, the face attributes, then each
/// corner attribute (a pool with its `_index`, or a row per corner; see
/// `corners.rs`).
fn face_element(
    doc: &Document,
    attributes: &Bound<'_, PyDict>,
    corners: &Bound<'_, PyDict>,
) -> PyResult<Element> {
    let faces = &doc.faces;
    let longest = faces.iter().map(<[u32]>::len).max().unwrap_or(0);
    let item = match doc.positions.len() <= i32::MAX as usize {
        true => Scalar::I32,
        false => Scalar::U32,
    };
    let mut properties = vec![Property {
        name: "vertex_indices".into(),
        kind: PropertyKind::List {
            count: count_type(longest),
            item: TypeName::new(item),
        },
        data: PropertyData::FaceIndices,
    }];
    properties.extend(scalar_properties(attributes, faces.len(), "face")?);
    for (name, array) in corners.iter() {
        let name: String = name.extract()?;
        // `x_index` is the index of the pool `x`, when there is one.
        if let Some(base) = name.strip_suffix(INDEX_SUFFIX) {
            if corners.contains(base)? {
                continue;
            }
        }
        let values = from_numpy(&array, &name)?;
        let index_name = format!("{name}{INDEX_SUFFIX}");
        let index = match corners.get_item(&index_name)? {
            Some(a) => Some(from_numpy(&a, &index_name)?),
            None => None,
        };
        let count = count_type(longest * values.1);
        properties.push(corner_property(name, values, index, faces, count)?);
    }
    Ok(Element {
        name: "face".into(),
        count: faces.len(),
        properties,
    })
}
