//! The canonical vertex and face order.

use std::cmp::Ordering;

use super::{Column, MeshTable};
use crate::FaceList;

/// A mesh table in canonical order, with the permutations that produced it.
#[derive(Clone, Debug, PartialEq)]
pub struct Canonical {
    /// The table, vertices and faces reordered and faces rotated.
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
    let fitted = fitted_columns(table);
    let table = fitted.as_ref().unwrap_or(table);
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
    // Equal here means the two vertices print the same line: only the
    // faces can still tell them apart (`break_ties`).
    let same = |a: usize, b: usize| {
        cmp_xyz(exact[a], exact[b])
            .then_with(|| cmp_signature(&neighbours[a], &neighbours[b]))
            .then_with(|| cmp_values(&table.vertex_columns, a, b))
    };
    let mut order: Vec<u32> = (0..p.len() as u32).collect();
    order.sort_by(|&a, &b| {
        let (a, b) = (a as usize, b as usize);
        cmp_xyz(keys[a], keys[b]).then_with(|| same(a, b))
    });
    let class = class_starts(&order, |a, b| same(a as usize, b as usize).is_eq());
    if class
        .iter()
        .enumerate()
        .all(|(v, &c)| order[c as usize] == v as u32)
    {
        return order;
    }
    break_ties(table, &order, &class)
}

/// `class[v]` = where in `order` the run of vertices equal to `v` starts.
fn class_starts(order: &[u32], equal: impl Fn(u32, u32) -> bool) -> Vec<u32> {
    let mut class = vec![0u32; order.len()];
    let mut start = 0usize;
    for (k, &v) in order.iter().enumerate() {
        if k > 0 && !equal(order[k - 1], v) {
            start = k;
        }
        class[v as usize] = start as u32;
    }
    class
}

/// Numbers vertices that print alike (same position, neighbour signature
/// and values) by where a walk of the faces meets them first, so that the
/// numbering follows the mesh and not the file's order. The walk takes the
/// faces sorted by their corners' classes, each from its smallest rotation:
/// a polygon whose corners all coincide is numbered around its loop from
/// wherever it started. Faces that look alike at the level of classes are
/// walked in file order — the one place left where file order can reach
/// the text (a symmetric arrangement of coincident vertices).
fn break_ties(table: &MeshTable, order: &[u32], class: &[u32]) -> Vec<u32> {
    let n = order.len();
    let classed = |i: u32| class.get(i as usize).copied().unwrap_or(i);
    let walks: Vec<(Vec<u32>, usize, u32)> = table
        .faces
        .iter()
        .enumerate()
        .map(|(f, face)| {
            let classes: Vec<u32> = face.iter().map(|&i| classed(i)).collect();
            let shift = min_rotation(&classes);
            (rotated(&classes, shift), shift, f as u32)
        })
        .collect();
    let mut by_class: Vec<u32> = (0..walks.len() as u32).collect();
    by_class.sort_by(|&a, &b| {
        walks[a as usize]
            .0
            .cmp(&walks[b as usize].0)
            .then(a.cmp(&b))
    });
    let mut next_slot: Vec<u32> = (0..n as u32).collect();
    let mut rank = vec![u32::MAX; n];
    let mut place = |v: u32, rank: &mut Vec<u32>| {
        let (v, c) = (v as usize, class[v as usize] as usize);
        if rank[v] == u32::MAX {
            rank[v] = next_slot[c];
            next_slot[c] += 1;
        }
    };
    for &w in &by_class {
        let (_, shift, f) = &walks[w as usize];
        let face = table.faces.face(*f as usize);
        for k in 0..face.len() {
            let v = face[(shift + k) % face.len()];
            if (v as usize) < n {
                place(v, &mut rank);
            }
        }
    }
    // Vertices no face reaches keep their sorted order within their class.
    for &v in order {
        place(v, &mut rank);
    }
    let mut out = vec![0u32; n];
    for (v, &r) in rank.iter().enumerate() {
        out[r as usize] = v as u32;
    }
    out
}

/// For each vertex that shares its exact position with another, the sorted
/// positions of its neighbours along its faces' edges (the corners before
/// and after each of its corners); empty otherwise. Two entries per corner,
/// so the signatures stay linear in the file even when one polygon's
/// corners all sit at one point.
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
        let m = face.len();
        for (k, &v) in face.iter().enumerate() {
            if duplicated.get(v as usize) != Some(&true) {
                continue;
            }
            let around = [face[(k + m - 1) % m], face[(k + 1) % m]];
            sig[v as usize].extend(around.iter().filter_map(|&w| exact.get(w as usize)));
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

/// Where the lexicographically smallest rotation of `face` starts; among
/// equal smallest rotations (a periodic face) the first. Linear (at most
/// 4n comparisons): of two candidate starts `i` and `j`, the one that loses
/// after `k` equal steps cannot be the start, nor can the `k` starts after
/// it, since each of those loses to the matching start after the winner.
pub(crate) fn min_rotation<T: Ord>(face: &[T]) -> usize {
    let n = face.len();
    let (mut i, mut j, mut k) = (0, 1, 0);
    while i < n && j < n && k < n {
        match face[(i + k) % n].cmp(&face[(j + k) % n]) {
            Ordering::Equal => {
                k += 1;
                continue;
            }
            Ordering::Greater => i += k + 1,
            Ordering::Less => j += k + 1,
        }
        if i == j {
            j += 1;
        }
        k = 0;
    }
    i.min(j)
}

pub(crate) fn rotated<T: Clone>(face: &[T], shift: usize) -> Vec<T> {
    face[shift..]
        .iter()
        .chain(&face[..shift])
        .cloned()
        .collect()
}

/// A copy of `table` whose every column has one value per element, or
/// `None` when all do already. A table built through the library (or a
/// reader's bug) may hold fewer or more values than elements; the missing
/// read `-` as OBJ's missing values do, extra ones are dropped, and a note
/// says so, so that the text stays total and honest.
fn fitted_columns(table: &MeshTable) -> Option<MeshTable> {
    let fits = |n: usize, cols: &[Column]| cols.iter().all(|c| c.values.len() == n);
    if fits(table.positions.len(), &table.vertex_columns)
        && fits(table.faces.len(), &table.face_columns)
        && fits(table.faces.n_corners(), &table.corner_columns)
    {
        return None;
    }
    let mut fitted = table.clone();
    let mut notes = Vec::new();
    for (element, n, cols) in [
        ("vertex", fitted.positions.len(), &mut fitted.vertex_columns),
        ("face", fitted.faces.len(), &mut fitted.face_columns),
        (
            "corner",
            fitted.faces.n_corners(),
            &mut fitted.corner_columns,
        ),
    ] {
        for c in cols.iter_mut().filter(|c| c.values.len() != n) {
            notes.push(format!(
                "{element} property {} had {} values for {n} elements",
                c.name,
                c.values.len()
            ));
            c.values.resize(n, "-".into());
        }
    }
    fitted.notes.extend(notes);
    Some(fitted)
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
    use std::cell::Cell;

    use glam::DVec3;
    use proptest::prelude::*;

    use super::*;

    /// The definition: every rotation compared in full, the first minimum.
    fn naive_min_rotation(face: &[u32]) -> usize {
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

    /// A value that counts how often it is compared.
    struct Counted<'c>(u32, &'c Cell<usize>);

    impl PartialEq for Counted<'_> {
        fn eq(&self, other: &Self) -> bool {
            self.cmp(other).is_eq()
        }
    }
    impl Eq for Counted<'_> {}
    impl PartialOrd for Counted<'_> {
        fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
            Some(self.cmp(other))
        }
    }
    impl Ord for Counted<'_> {
        fn cmp(&self, other: &Self) -> Ordering {
            self.1.set(self.1.get() + 1);
            self.0.cmp(&other.0)
        }
    }

    #[test]
    fn min_rotation_of_a_periodic_face_is_linear() {
        let count = Cell::new(0);
        let n = 90_000;
        let face: Vec<Counted> = (0..n).map(|k| Counted(1 + (k % 3), &count)).collect();
        assert_eq!(min_rotation(&face), 0);
        assert!(count.get() <= 4 * n as usize, "{} comparisons", count.get());
        // Shifted so that the minimum is not at the start.
        let face: Vec<Counted> = (0..n).map(|k| Counted((k + 1) % 3, &count)).collect();
        count.set(0);
        assert_eq!(min_rotation(&face), 2);
        assert!(count.get() <= 4 * n as usize, "{} comparisons", count.get());
    }

    proptest! {
        #[test]
        fn min_rotation_agrees_with_the_definition(
            face in prop::collection::vec(0u32..3, 0..40),
            period in 1usize..5,
            repeats in 1usize..4,
        ) {
            prop_assert_eq!(min_rotation(&face), naive_min_rotation(&face));
            // Periodic faces: the first of the equal minimal rotations.
            let unit: Vec<u32> = face.iter().take(period).copied().collect();
            let periodic: Vec<u32> = unit.iter().copied().cycle().take(unit.len() * repeats).collect();
            prop_assert_eq!(min_rotation(&periodic), naive_min_rotation(&periodic));
        }
    }

    #[test]
    fn signatures_of_a_coincident_polygon_are_two_entries_per_corner() {
        let n = 2_000;
        let mut faces = FaceList::new();
        faces.push(&(0..n as u32).collect::<Vec<_>>());
        let table = MeshTable {
            positions: vec![DVec3::ONE; n],
            faces,
            ..MeshTable::default()
        };
        let exact: Vec<[f64; 3]> = table.positions.iter().map(|p| p.to_array()).collect();
        let total: usize = neighbour_signatures(&table, &exact)
            .iter()
            .map(Vec::len)
            .sum();
        assert_eq!(total, 2 * n);
    }

    #[test]
    fn rotation_starts_at_the_smallest_index_and_keeps_winding() {
        let rotate_to_min = |f: &[u32]| rotated(f, min_rotation(f));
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
