//! `--triangulate`: convex polygons become fans, the rest are ear-clipped
//! in the plane of their Newell normal. Per-face data (PLY face properties,
//! OBJ states) follows each face's triangles and per-corner data (OBJ `vt`
//! and `vn`, PLY `texcoord` lists) follows the corners.

use glam::{DVec2, DVec3};

use super::ply::{PlyElement, PropertyData};
use super::Document;
use crate::mesh::BuildError;
use crate::FaceList;

/// A copy of `doc` with every face of more than three corners split into
/// triangles; faces of one to three corners are kept as they are.
///
/// # Errors
/// [`BuildError::IndexOutOfRange`] when a polygon names a missing vertex
/// (its shape is then unknown).
pub fn triangulate(doc: &Document) -> Result<Document, BuildError> {
    if let Some(bad) = doc.out_of_range_corners().first() {
        return Err(bad.error(doc.positions.len()));
    }
    let mut faces = FaceList::with_capacity(doc.faces.len(), doc.faces.n_corners());
    let mut source_face = Vec::new();
    let mut source_corner = Vec::new();
    for (f, face) in doc.faces.iter().enumerate() {
        let first = doc.faces.offsets()[f] as usize;
        let pieces = if face.len() <= 3 {
            vec![(0..face.len()).collect()]
        } else {
            split_polygon(doc, face)
        };
        for piece in pieces {
            faces.push(&piece.iter().map(|&k: &usize| face[k]).collect::<Vec<_>>());
            source_face.push(f);
            source_corner.extend(piece.iter().map(|&k| first + k));
        }
    }
    let mut out = doc.clone();
    out.faces = faces;
    remap_obj(&mut out, &source_face, &source_corner);
    if let Some(e) = out.ply.elements.iter_mut().find(|e| e.holds_faces()) {
        remap_face_element(e, &doc.faces, &source_face, &source_corner);
    }
    Ok(out)
}

fn remap_obj(doc: &mut Document, source_face: &[usize], source_corner: &[usize]) {
    let obj = &mut doc.obj;
    let gather = |v: &[u32], picks: &[usize]| picks.iter().map(|&i| v[i]).collect::<Vec<_>>();
    if !obj.corner_texcoords.is_empty() {
        obj.corner_texcoords = gather(&obj.corner_texcoords, source_corner);
    }
    if !obj.corner_normals.is_empty() {
        obj.corner_normals = gather(&obj.corner_normals, source_corner);
    }
    if !obj.face_states.is_empty() {
        obj.face_states = gather(&obj.face_states, source_face);
    }
}

/// Scalar face properties are repeated per triangle; a list with two values
/// per corner (MeshLab's `texcoord`) follows the corners; other lists are
/// repeated per triangle.
fn remap_face_element(
    e: &mut PlyElement,
    old: &FaceList,
    source_face: &[usize],
    source_corner: &[usize],
) {
    e.count = source_face.len();
    for p in &mut e.properties {
        match &mut p.data {
            PropertyData::Scalar(c) => *c = c.gather(source_face.iter().copied()),
            PropertyData::List { offsets, values } => {
                let per_corner = old
                    .offsets()
                    .windows(2)
                    .zip(offsets.windows(2))
                    .all(|(f, l)| l[1] - l[0] == 2 * (f[1] - f[0]));
                let (new_offsets, picks) = if per_corner {
                    corner_pairs(old, offsets, source_corner)
                } else {
                    repeated_lists(offsets, source_face)
                };
                *values = values.gather(picks.into_iter());
                *offsets = new_offsets;
            }
            PropertyData::Position(_) | PropertyData::FaceIndices => {}
        }
    }
}

/// Offsets and value picks of per-corner pairs for the new corners.
fn corner_pairs(
    old: &FaceList,
    offsets: &[u32],
    source_corner: &[usize],
) -> (Vec<u32>, Vec<usize>) {
    let mut picks = Vec::with_capacity(2 * source_corner.len());
    let mut new_offsets = vec![0u32];
    let face_of = |c: usize| old.offsets().partition_point(|&o| o as usize <= c) - 1;
    for tri in source_corner.chunks(3) {
        for &c in tri {
            let f = face_of(c);
            let k = c - old.offsets()[f] as usize;
            let at = offsets[f] as usize + 2 * k;
            picks.extend([at, at + 1]);
        }
        new_offsets.push(picks.len() as u32);
    }
    (new_offsets, picks)
}

fn repeated_lists(offsets: &[u32], source_face: &[usize]) -> (Vec<u32>, Vec<usize>) {
    let mut picks = Vec::new();
    let mut new_offsets = vec![0u32];
    for &f in source_face {
        picks.extend(offsets[f] as usize..offsets[f + 1] as usize);
        new_offsets.push(picks.len() as u32);
    }
    (new_offsets, picks)
}

/// Local corner triples covering the polygon.
fn split_polygon(doc: &Document, face: &[u32]) -> Vec<Vec<usize>> {
    let pts = project(face.iter().map(|&v| doc.positions[v as usize]).collect());
    let fan = |n: usize| (1..n - 1).map(|k| vec![0, k, k + 1]).collect();
    let area2: f64 = (0..pts.len())
        .map(|i| pts[i].perp_dot(pts[(i + 1) % pts.len()]))
        .sum();
    if area2 == 0.0 || is_convex(&pts, area2.signum()) {
        return fan(pts.len());
    }
    ear_clip(&pts, area2.signum())
}

/// The polygon in the plane across its Newell normal's largest axis.
fn project(p: Vec<DVec3>) -> Vec<DVec2> {
    let n = (0..p.len()).fold(DVec3::ZERO, |acc, i| acc + p[i].cross(p[(i + 1) % p.len()]));
    let a = n.abs();
    let drop = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    p.iter()
        .map(|q| match drop {
            0 => DVec2::new(q.y, q.z),
            1 => DVec2::new(q.z, q.x),
            _ => DVec2::new(q.x, q.y),
        })
        .collect()
}

fn turn(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - b)
}

fn is_convex(pts: &[DVec2], sign: f64) -> bool {
    let n = pts.len();
    (0..n).all(|i| turn(pts[i], pts[(i + 1) % n], pts[(i + 2) % n]) * sign >= 0.0)
}

fn inside(p: DVec2, a: DVec2, b: DVec2, c: DVec2, sign: f64) -> bool {
    [turn(a, b, p), turn(b, c, p), turn(c, a, p)]
        .iter()
        .all(|&t| t * sign >= 0.0)
}

/// O(n²) ear clipping; where no ear is found (a self-intersecting polygon)
/// the remaining corner with the smallest index is clipped so the loop ends.
fn ear_clip(pts: &[DVec2], sign: f64) -> Vec<Vec<usize>> {
    let mut left: Vec<usize> = (0..pts.len()).collect();
    let mut out = Vec::with_capacity(pts.len() - 2);
    while left.len() > 3 {
        let m = left.len();
        let is_ear = |i: usize| {
            let (a, b, c) = (left[(i + m - 1) % m], left[i], left[(i + 1) % m]);
            turn(pts[a], pts[b], pts[c]) * sign > 0.0
                && left.iter().all(|&q| {
                    q == a || q == b || q == c || !inside(pts[q], pts[a], pts[b], pts[c], sign)
                })
        };
        let i = (0..m).find(|&i| is_ear(i)).unwrap_or(0);
        out.push(vec![left[(i + m - 1) % m], left[i], left[(i + 1) % m]]);
        left.remove(i);
    }
    out.push(left);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(points: &[[f64; 2]]) -> Document {
        let mut d = Document {
            positions: points.iter().map(|p| DVec3::new(p[0], p[1], 0.0)).collect(),
            ..Document::default()
        };
        d.faces.push(&(0..points.len() as u32).collect::<Vec<_>>());
        d
    }

    fn area(d: &Document) -> f64 {
        d.faces
            .iter()
            .map(|f| {
                let p: Vec<DVec3> = f.iter().map(|&v| d.positions[v as usize]).collect();
                (p[1] - p[0]).cross(p[2] - p[0]).z / 2.0
            })
            .sum()
    }

    #[test]
    fn convex_quad_is_a_fan() {
        let t = triangulate(&doc(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])).unwrap();
        assert_eq!(
            t.faces.iter().collect::<Vec<_>>(),
            [&[0, 1, 2][..], &[0, 2, 3]]
        );
    }

    #[test]
    fn concave_l_shape_is_ear_clipped_with_positive_triangles() {
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let t = triangulate(&doc(&l)).unwrap();
        assert_eq!(t.faces.len(), 4);
        assert!((area(&t) - 3.0).abs() < 1e-12);
        for f in t.faces.iter() {
            let p: Vec<DVec3> = f.iter().map(|&v| t.positions[v as usize]).collect();
            assert!(
                (p[1] - p[0]).cross(p[2] - p[0]).z > 0.0,
                "{f:?} is inverted"
            );
        }
    }

    #[test]
    fn out_of_range_is_an_error() {
        let mut d = doc(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        d.faces.indices_mut()[2] = 9;
        assert!(matches!(
            triangulate(&d),
            Err(BuildError::IndexOutOfRange {
                face: 0,
                corner: 2,
                index: 9,
                ..
            })
        ));
    }
}
