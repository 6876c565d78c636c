//! The canonical vertex and face order.

use std::cmp::Ordering;

use super::{Column, MeshTable};
use crate::FaceList;

/// A mesh table in canonical order, with the permutations that produced it.
#[derive(Clone, Debug, PartialEq)]
pub struct Canonical {
    pub table: MeshTable,
    /// `vertex_rank[old] = new`.
    pub vertex_rank: Vec<u32>,
    /// `face_order[new] = old`.
    pub face_order: Vec<u32>,
}

/// `x` rounded to `digits` significant decimal digits (exact decimal
/// rounding, through the shortest-exponent formatter).
fn round_significant(x: f64, digits: u32) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return if x == 0.0 { 0.0 } else { x };
    }
    let text = format!("{:.*e}", digits.saturating_sub(1) as usize, x);
    text.parse().unwrap_or(x)
}

fn cmp_xyz(a: [f64; 3], b: [f64; 3]) -> Ordering {
    a[0].total_cmp(&b[0])
        .then(a[1].total_cmp(&b[1]))
        .then(a[2].total_cmp(&b[2]))
}

/// Puts `table` in canonical order (see the [module docs](super)).
pub fn canonicalize(table: &MeshTable, precision: u32) -> Canonical {
    let order = vertex_order(table, precision);
    let mut vertex_rank = vec![0u32; order.len()];
    for (new, &old) in order.iter().enumerate() {
        vertex_rank[old as usize] = new as u32;
    }
    let mut renumbered: Vec<Vec<u32>> = Vec::with_capacity(table.faces.len());
    let mut shifts: Vec<usize> = Vec::with_capacity(table.faces.len());
    for f in table.faces.iter() {
        let ranks: Vec<u32> = f.iter().map(|&i| rank_of(&vertex_rank, i)).collect();
        let shift = min_rotation(&ranks);
        renumbered.push(rotated(&ranks, shift));
        shifts.push(shift);
    }
    let mut face_order: Vec<u32> = (0..renumbered.len() as u32).collect();
    face_order.sort_by(|&a, &b| {
        renumbered[a as usize]
            .cmp(&renumbered[b as usize])
            .then_with(|| cmp_values(&table.face_columns, a as usize, b as usize))
            .then(a.cmp(&b))
    });
    let mut faces = FaceList::with_capacity(renumbered.len(), table.faces.n_corners());
    for &f in &face_order {
        faces.push(&renumbered[f as usize]);
    }
    let canonical = MeshTable {
        positions: order.iter().map(|&v| table.positions[v as usize]).collect(),
        faces,
        vertex_columns: permute_columns(&table.vertex_columns, &order),
        face_columns: permute_columns(&table.face_columns, &face_order),
        corner_columns: permute_corners(&table.corner_columns, &table.faces, &face_order, &shifts),
        notes: table.notes.clone(),
    };
    Canonical {
        table: canonical,
        vertex_rank,
        face_order,
    }
}

/// An index past the last vertex keeps its value above every rank, so a bad
/// file still has a canonical text that shows the bad index.
fn rank_of(rank: &[u32], i: u32) -> u32 {
    rank.get(i as usize).copied().unwrap_or(i)
}

fn vertex_order(table: &MeshTable, precision: u32) -> Vec<u32> {
    let p = &table.positions;
    let exact: Vec<[f64; 3]> = p.iter().map(|q| q.to_array()).collect();
    let keys: Vec<[f64; 3]> = exact
        .iter()
        .map(|q| q.map(|x| round_significant(x, precision)))
        .collect();
    let neighbours = neighbour_signatures(table, &exact);
    let mut order: Vec<u32> = (0..p.len() as u32).collect();
    order.sort_by(|&a, &b| {
        let (a, b) = (a as usize, b as usize);
        cmp_xyz(keys[a], keys[b])
            .then_with(|| cmp_xyz(exact[a], exact[b]))
            .then_with(|| cmp_signature(&neighbours[a], &neighbours[b]))
            .then_with(|| cmp_values(&table.vertex_columns, a, b))
    });
    order
}

/// For each vertex that shares its exact position with another, the sorted
/// positions of the vertices it shares a face with; empty otherwise.
fn neighbour_signatures(table: &MeshTable, exact: &[[f64; 3]]) -> Vec<Vec<[f64; 3]>> {
    let mut sorted: Vec<u32> = (0..exact.len() as u32).collect();
    sorted.sort_by(|&a, &b| cmp_xyz(exact[a as usize], exact[b as usize]));
    let mut duplicated = vec![false; exact.len()];
    for w in sorted.windows(2) {
        if cmp_xyz(exact[w[0] as usize], exact[w[1] as usize]).is_eq() {
            duplicated[w[0] as usize] = true;
            duplicated[w[1] as usize] = true;
        }
    }
    let mut sig: Vec<Vec<[f64; 3]>> = vec![Vec::new(); exact.len()];
    for face in table.faces.iter() {
        for &v in face
            .iter()
            .filter(|&&v| duplicated.get(v as usize) == Some(&true))
        {
            sig[v as usize].extend(
                face.iter()
                    .filter(|&&w| w != v)
                    .filter_map(|&w| exact.get(w as usize)),
            );
        }
    }
    for s in &mut sig {
        s.sort_by(|a, b| cmp_xyz(*a, *b));
    }
    sig
}

fn cmp_signature(a: &[[f64; 3]], b: &[[f64; 3]]) -> Ordering {
    a.iter()
        .zip(b)
        .map(|(x, y)| cmp_xyz(*x, *y))
        .find(|o| o.is_ne())
        .unwrap_or(a.len().cmp(&b.len()))
}

fn cmp_values(columns: &[Column], a: usize, b: usize) -> Ordering {
    columns
        .iter()
        .map(|c| c.values[a].cmp(&c.values[b]))
        .find(|o| o.is_ne())
        .unwrap_or(Ordering::Equal)
}

/// Where the lexicographically smallest rotation of `face` starts: at the
/// smallest index, and among repeated smallest indices at the best one.
pub(crate) fn min_rotation<T: Ord>(face: &[T]) -> usize {
    let n = face.len();
    (0..n)
        .min_by(|&a, &b| {
            (0..n)
                .map(|k| face[(a + k) % n].cmp(&face[(b + k) % n]))
                .find(|o| o.is_ne())
                .unwrap_or(Ordering::Equal)
        })
        .unwrap_or(0)
}

pub(crate) fn rotated<T: Clone>(face: &[T], shift: usize) -> Vec<T> {
    face[shift..]
        .iter()
        .chain(&face[..shift])
        .cloned()
        .collect()
}

pub(crate) fn rotate_to_min(face: &[u32]) -> Vec<u32> {
    rotated(face, min_rotation(face))
}

fn permute_corners(
    columns: &[Column],
    faces: &FaceList,
    face_order: &[u32],
    shifts: &[usize],
) -> Vec<Column> {
    columns
        .iter()
        .map(|c| {
            let mut values = Vec::with_capacity(c.values.len());
            for &f in face_order {
                let range =
                    faces.offsets()[f as usize] as usize..faces.offsets()[f as usize + 1] as usize;
                values.extend(rotated(&c.values[range], shifts[f as usize]));
            }
            Column {
                name: c.name.clone(),
                type_name: c.type_name.clone(),
                values,
            }
        })
        .collect()
}

fn permute_columns(columns: &[Column], order: &[u32]) -> Vec<Column> {
    columns
        .iter()
        .map(|c| Column {
            name: c.name.clone(),
            type_name: c.type_name.clone(),
            values: order
                .iter()
                .map(|&i| c.values[i as usize].clone())
                .collect(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_starts_at_the_smallest_index_and_keeps_winding() {
        assert_eq!(rotate_to_min(&[5, 2, 9]), vec![2, 9, 5]);
        assert_eq!(rotate_to_min(&[3, 1, 4, 1, 2]), vec![1, 2, 3, 1, 4]);
    }

    #[test]
    fn rounding_is_decimal() {
        assert_eq!(round_significant(0.123456789012, 3), 0.123);
        assert_eq!(round_significant(-1234.5, 2), -1200.0);
        assert_eq!(round_significant(0.0, 5), 0.0);
    }
}
