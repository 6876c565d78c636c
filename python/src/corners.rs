//! Per-corner attributes across the boundary, in one shape whatever the
//! file held: a pool `name` of shape (P, k) (one row per pool entry, one
//! column per channel, the channels' own dtype) and `name_index`, int64 of
//! shape (C,): the pool row of each face corner in face order, -1 for a
//! corner without a value. That is OBJ's `vt`/`vn` as they are (a UV seam
//! is two corners of one vertex with different rows), so OBJ → numpy → OBJ
//! writes the same `vt`/`vn` lines and the same `f` references; MeshLab's
//! per-corner PLY list is the pool of its corners in order.

use chimesh::io::attributes::{
    Column, CornerPool, Property, PropertyData, PropertyKind, Scalar, Semantic, TypeName, NO_INDEX,
};
use chimesh::FaceList;
use numpy::PyArray1;
use pyo3::prelude::*;

use crate::columns::rows_to_numpy;
use crate::errors::refuse;

/// The suffix naming a pool's index array: `texcoord` → `texcoord_index`.
pub const INDEX_SUFFIX: &str = "_index";

/// The meanings formats keep as a pool with gaps (OBJ's `vt`, `vn`); any
/// other per-corner attribute is a face list, one run per face.
const POOLED: [Semantic; 2] = [Semantic::Texcoord, Semantic::Normal];

/// `pool` as its (P, k) array and its (C,) int64 index (-1 for none; an
/// OBJ whose `vt` lines no corner uses has no index, so every corner is -1).
pub fn pool_arrays<'py>(
    py: Python<'py>,
    pool: &CornerPool,
    n_corners: usize,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyArray1<i64>>)> {
    let width = pool.pool.len();
    let values = interleave(&pool.pool);
    let index = (0..n_corners)
        .map(|c| match pool.at(c) {
            NO_INDEX => -1,
            r => i64::from(r),
        })
        .collect();
    Ok((
        rows_to_numpy(py, &values, width)?,
        PyArray1::from_vec(py, index),
    ))
}

/// The channels row by row (`u0 v0 u1 v1 …`), in their common type, or
/// widened to f64 (exactly) if they differ.
fn interleave(channels: &[Column]) -> Column {
    let Some(first) = channels.first() else {
        return Column::F64(Vec::new());
    };
    let (rows, width) = (first.len(), channels.len());
    let row_major = (0..rows * width).map(|i| (i % width, i / width));
    if channels.iter().all(|c| c.scalar() == first.scalar()) {
        // Gathering from the concatenation copies bits (no float
        // conversion, so NaN payloads survive).
        let mut all = first.clone();
        channels[1..].iter().for_each(|c| append(&mut all, c));
        return all.gather(row_major.map(|(k, r)| k * rows + r));
    }
    let mut out = Column::with_capacity(Scalar::F64, rows * width);
    row_major.for_each(|(k, r)| out.push_f64(channels[k].get_f64(r)));
    out
}

/// Appends `b` to `a` (both of one type; the caller checked).
fn append(a: &mut Column, b: &Column) {
    match (a, b) {
        (Column::I8(a), Column::I8(b)) => a.extend_from_slice(b),
        (Column::U8(a), Column::U8(b)) => a.extend_from_slice(b),
        (Column::I16(a), Column::I16(b)) => a.extend_from_slice(b),
        (Column::U16(a), Column::U16(b)) => a.extend_from_slice(b),
        (Column::I32(a), Column::I32(b)) => a.extend_from_slice(b),
        (Column::U32(a), Column::U32(b)) => a.extend_from_slice(b),
        (Column::F32(a), Column::F32(b)) => a.extend_from_slice(b),
        (Column::F64(a), Column::F64(b)) => a.extend_from_slice(b),
        _ => {}
    }
}

/// The face property of the corner attribute `name`: `values` in rows of
/// `width`, and `index` (its `name_index` array) when given. With an
/// index, `texcoord` and `normal` become a pool (as OBJ reads them) unless
/// the pool is a MeshLab `texcoord` list, and any other name a face list
/// of its rows; without one, `values` has a row per corner and is a face
/// list.
pub fn corner_property(
    name: String,
    (values, width): (Column, usize),
    index: Option<(Column, usize)>,
    faces: &FaceList,
    count: TypeName,
) -> PyResult<Property> {
    let rows = values.len() / width.max(1);
    let Some(index) = index else {
        if rows != faces.n_corners() {
            return Err(refuse(format!(
                "corner attribute `{name}`: expected {} rows, one per face corner, got {rows} \
                 (or give `{name}{INDEX_SUFFIX}`, a pool row per corner)",
                faces.n_corners()
            )));
        }
        let offsets = faces.offsets().iter().map(|&o| o * width as u32).collect();
        return Ok(face_list(name, values, offsets, count));
    };
    let index = pool_index(&name, &index, rows, faces.n_corners())?;
    let pooled = POOLED.iter().any(|s| s.name() == name);
    match whole_faces(&name, &index, faces, width) {
        Ok((picks, offsets)) if !pooled || is_meshlab_list(&name, width, rows, &picks) => {
            let values = values.gather(
                picks
                    .iter()
                    .flat_map(|&r| (0..width).map(move |k| r * width + k)),
            );
            Ok(face_list(name, values, offsets, count))
        }
        Err(e) if !pooled => Err(e),
        _ => Ok(pool_property(name, values, width, index)),
    }
}

/// Whether the pool is what a PLY `texcoord` face list reads as (u v per
/// corner, the rows the corners of the faces with values in order, every
/// row used), so it is written back as that list: PLY → numpy → PLY keeps
/// its file's form, and OBJ writes the same `vt` lines from it.
fn is_meshlab_list(name: &str, width: usize, rows: usize, picks: &[usize]) -> bool {
    name == Semantic::Texcoord.name()
        && width == 2
        && picks.len() == rows
        && picks.iter().copied().eq(0..rows)
}

/// A per-corner pool property (as OBJ's reader makes one; the writers lay
/// it out per vertex or as a list where their format needs).
fn pool_property(name: String, values: Column, width: usize, index: Vec<u32>) -> Property {
    let rows = values.len() / width.max(1);
    let item = TypeName::new(values.scalar());
    let pool = CornerPool {
        pool: (0..width)
            .map(|k| values.gather((0..rows).map(|r| r * width + k)))
            .collect(),
        index,
    };
    Property {
        name,
        kind: PropertyKind::List {
            count: TypeName::new(Scalar::U8),
            item,
        },
        data: PropertyData::Corner(pool),
    }
}

/// The index array (values, width) as pool rows, each -1 ([`NO_INDEX`])
/// or below `rows`.
fn pool_index(
    name: &str,
    (index, width): &(Column, usize),
    rows: usize,
    corners: usize,
) -> PyResult<Vec<u32>> {
    let what = format!("corner attribute `{name}{INDEX_SUFFIX}`");
    if index.scalar().is_float() || *width != 1 {
        return Err(refuse(format!(
            "{what}: expected a 1-D integer array (pool rows, -1 for none), got {} in rows of {width}",
            index.scalar().names().1
        )));
    }
    if index.len() != corners {
        return Err(refuse(format!(
            "{what}: expected {corners} values, one per face corner, got {}",
            index.len()
        )));
    }
    (0..index.len())
        .map(|c| match index.get_f64(c) {
            -1.0 => Ok(NO_INDEX),
            r if r >= 0.0 && r < rows as f64 => Ok(r as u32),
            r => Err(refuse(format!(
                "{what}: corner {c} refers to row {r} of a pool of {rows} rows (expected -1 to {})",
                rows as i64 - 1
            ))),
        })
        .collect()
}

/// The pool rows of every corner of the faces that have values, and the
/// list offsets (`width` values per corner, an empty run for a face
/// without): a face list has a run for a whole face or none, so a face
/// with some corners -1 and others not is refused, naming it.
fn whole_faces(
    name: &str,
    index: &[u32],
    faces: &FaceList,
    width: usize,
) -> PyResult<(Vec<usize>, Vec<u32>)> {
    let mut picks = Vec::with_capacity(index.len());
    let mut offsets = Vec::with_capacity(faces.len() + 1);
    offsets.push(0u32);
    for (f, w) in faces.offsets().windows(2).enumerate() {
        let corners = &index[w[0] as usize..w[1] as usize];
        match corners.iter().filter(|&&r| r == NO_INDEX).count() {
            0 => picks.extend(corners.iter().map(|&r| r as usize)),
            n if n == corners.len() => {}
            _ => {
                return Err(refuse(format!(
                    "corner attribute `{name}`: face {f} has corners with and without a value; \
                     only `texcoord` and `normal` are kept per corner with gaps"
                )))
            }
        }
        offsets.push((picks.len() * width) as u32);
    }
    Ok((picks, offsets))
}

/// A PLY face list of `width` values per corner: face `f` has the run
/// `values[offsets[f]..offsets[f + 1]]`.
fn face_list(name: String, values: Column, offsets: Vec<u32>, count: TypeName) -> Property {
    let item = TypeName::new(values.scalar());
    Property {
        name,
        kind: PropertyKind::List { count, item },
        data: PropertyData::List { offsets, values },
    }
}
