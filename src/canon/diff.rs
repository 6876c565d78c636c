//! Do two meshes hold the same mesh up to vertex order, face order and
//! face rotation? And if not, what differs.

use std::cmp::Ordering;
use std::collections::HashMap;

use serde::Serialize;

use super::order::rotate_to_min;
use super::{canonicalize, Column, MeshTable};

/// How [`diff`] compares.
#[derive(Clone, Copy, Debug)]
pub struct DiffOptions {
    /// Largest distance at which two vertices are the same (0: bit-equal positions).
    pub tol: f64,
    /// Significant digits of the canonical sort key.
    pub precision: u32,
    /// How many examples of each kind of difference to list.
    pub max_listed: usize,
}

impl Default for DiffOptions {
    fn default() -> Self {
        Self {
            tol: 0.0,
            precision: super::DEFAULT_PRECISION,
            max_listed: 10,
        }
    }
}

/// A vertex of one side with no partner on the other (canonical index).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VertexMismatch {
    pub index: u32,
    pub position: [f64; 3],
}

/// Everything [`diff`] found; `same` is true when nothing differs.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct DiffReport {
    pub same: bool,
    pub vertices: [usize; 2],
    pub faces: [usize; 2],
    pub unmatched_vertices: [usize; 2],
    pub unmatched_vertices_a: Vec<VertexMismatch>,
    pub unmatched_vertices_b: Vec<VertexMismatch>,
    /// Faces of A (canonical indices of A) that B lacks, flipped ones excluded.
    pub faces_only_in_a: Vec<Vec<u32>>,
    pub faces_only_in_a_count: usize,
    pub faces_only_in_b: Vec<Vec<u32>>,
    pub faces_only_in_b_count: usize,
    /// Faces of A that B holds with the opposite winding.
    pub flipped_faces: Vec<Vec<u32>>,
    pub flipped_faces_count: usize,
    pub properties_only_in_a: Vec<String>,
    pub properties_only_in_b: Vec<String>,
    pub property_differences: Vec<String>,
}

/// Compares `a` and `b`; see [`DiffReport`].
pub fn diff(a: &MeshTable, b: &MeshTable, options: &DiffOptions) -> DiffReport {
    let ca = canonicalize(a, options.precision).table;
    let cb = canonicalize(b, options.precision).table;
    let matching = match_vertices(&ca, &cb, options);
    let mut report = DiffReport {
        vertices: [ca.positions.len(), cb.positions.len()],
        faces: [ca.faces.len(), cb.faces.len()],
        ..DiffReport::default()
    };
    report_unmatched_vertices(&mut report, &ca, &cb, &matching, options.max_listed);
    let face_match = compare_faces(&mut report, &ca, &cb, &matching, options.max_listed);
    compare_columns(
        &mut report,
        "vertex",
        &ca.vertex_columns,
        &cb.vertex_columns,
        &matching,
    );
    compare_columns(
        &mut report,
        "face",
        &ca.face_columns,
        &cb.face_columns,
        &face_match,
    );
    compare_corners(&mut report, &ca, &cb, &matching, &face_match);
    for note in ca.notes.iter().filter(|n| !cb.notes.contains(n)) {
        report
            .property_differences
            .push(format!("only in A: {note}"));
    }
    for note in cb.notes.iter().filter(|n| !ca.notes.contains(n)) {
        report
            .property_differences
            .push(format!("only in B: {note}"));
    }
    report.same = report.unmatched_vertices == [0, 0]
        && report.faces_only_in_a_count == 0
        && report.faces_only_in_b_count == 0
        && report.flipped_faces_count == 0
        && report.properties_only_in_a.is_empty()
        && report.properties_only_in_b.is_empty()
        && report.property_differences.is_empty();
    report
}

/// `partner[i]` = the vertex of B matched to vertex `i` of A.
fn match_vertices(a: &MeshTable, b: &MeshTable, options: &DiffOptions) -> Vec<Option<u32>> {
    if options.tol > 0.0 {
        return match_within(a, b, options.tol);
    }
    // Both lists are sorted by the same key, and equal positions have equal
    // keys: a merge pairs them.
    let key = |p: glam::DVec3| p.to_array();
    let cmp = |x: [f64; 3], y: [f64; 3]| {
        x[0].total_cmp(&y[0])
            .then(x[1].total_cmp(&y[1]))
            .then(x[2].total_cmp(&y[2]))
    };
    let mut order_b: Vec<u32> = (0..b.positions.len() as u32).collect();
    order_b.sort_by(|&i, &j| {
        cmp(key(b.positions[i as usize]), key(b.positions[j as usize])).then(i.cmp(&j))
    });
    let mut order_a: Vec<u32> = (0..a.positions.len() as u32).collect();
    order_a.sort_by(|&i, &j| {
        cmp(key(a.positions[i as usize]), key(a.positions[j as usize])).then(i.cmp(&j))
    });
    let mut partner = vec![None; a.positions.len()];
    let (mut i, mut j) = (0, 0);
    while i < order_a.len() && j < order_b.len() {
        let (pa, pb) = (
            key(a.positions[order_a[i] as usize]),
            key(b.positions[order_b[j] as usize]),
        );
        match cmp(pa, pb) {
            Ordering::Less => i += 1,
            Ordering::Greater => j += 1,
            Ordering::Equal => {
                partner[order_a[i] as usize] = Some(order_b[j]);
                i += 1;
                j += 1;
            }
        }
    }
    partner
}

/// Nearest unmatched vertex of B within `tol`, A's vertices in canonical order.
fn match_within(a: &MeshTable, b: &MeshTable, tol: f64) -> Vec<Option<u32>> {
    let cell = |p: glam::DVec3| {
        (
            (p.x / tol).floor() as i64,
            (p.y / tol).floor() as i64,
            (p.z / tol).floor() as i64,
        )
    };
    // Lookups only: nothing iterates this map into output.
    let mut grid: HashMap<(i64, i64, i64), Vec<u32>> = HashMap::new();
    for (j, &p) in b.positions.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(j as u32);
    }
    let mut taken = vec![false; b.positions.len()];
    a.positions
        .iter()
        .map(|&p| {
            let (cx, cy, cz) = cell(p);
            let mut best: Option<(f64, u32)> = None;
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        for &j in grid.get(&(cx + dx, cy + dy, cz + dz)).into_iter().flatten() {
                            let d = p.distance(b.positions[j as usize]);
                            let better = best.is_none_or(|(bd, bj)| d < bd || (d == bd && j < bj));
                            if !taken[j as usize] && d <= tol && better {
                                best = Some((d, j));
                            }
                        }
                    }
                }
            }
            let (_, j) = best?;
            taken[j as usize] = true;
            Some(j)
        })
        .collect()
}

fn report_unmatched_vertices(
    report: &mut DiffReport,
    a: &MeshTable,
    b: &MeshTable,
    partner: &[Option<u32>],
    max: usize,
) {
    let mut matched_b = vec![false; b.positions.len()];
    for j in partner.iter().flatten() {
        matched_b[*j as usize] = true;
    }
    let lonely_a: Vec<usize> = (0..a.positions.len())
        .filter(|&i| partner[i].is_none())
        .collect();
    let lonely_b: Vec<usize> = (0..b.positions.len()).filter(|&j| !matched_b[j]).collect();
    report.unmatched_vertices = [lonely_a.len(), lonely_b.len()];
    let listed = |t: &MeshTable, ids: &[usize]| {
        ids.iter()
            .take(max)
            .map(|&i| VertexMismatch {
                index: i as u32,
                position: t.positions[i].to_array(),
            })
            .collect()
    };
    report.unmatched_vertices_a = listed(a, &lonely_a);
    report.unmatched_vertices_b = listed(b, &lonely_b);
}

/// Matches faces through the vertex matching; returns, per face of A, the
/// matched face of B.
fn compare_faces(
    report: &mut DiffReport,
    a: &MeshTable,
    b: &MeshTable,
    partner: &[Option<u32>],
    max: usize,
) -> Vec<Option<u32>> {
    // B's faces, rotated to their minimum, sorted, with their index.
    let mut b_faces: Vec<(Vec<u32>, u32)> = b
        .faces
        .iter()
        .enumerate()
        .map(|(j, f)| (rotate_to_min(f), j as u32))
        .collect();
    b_faces.sort();
    let mut used = vec![false; b_faces.len()];
    let take = |face: &[u32], used: &mut Vec<bool>| -> Option<u32> {
        let start = b_faces.partition_point(|(f, _)| f.as_slice() < face);
        (start..b_faces.len())
            .take_while(|&k| b_faces[k].0 == face)
            .find(|&k| !used[k])
            .map(|k| {
                used[k] = true;
                b_faces[k].1
            })
    };
    let mapped: Vec<Option<Vec<u32>>> = a
        .faces
        .iter()
        .map(|f| {
            f.iter()
                .map(|&v| partner.get(v as usize).copied().flatten())
                .collect::<Option<Vec<u32>>>()
        })
        .collect();
    let mut face_match = vec![None; a.faces.len()];
    let mut leftover = Vec::new();
    for (i, m) in mapped.iter().enumerate() {
        match m
            .as_deref()
            .and_then(|f| take(&rotate_to_min(f), &mut used))
        {
            Some(j) => face_match[i] = Some(j),
            None => leftover.push(i),
        }
    }
    for i in leftover {
        let reversed = mapped[i]
            .as_ref()
            .map(|f| rotate_to_min(&f.iter().rev().copied().collect::<Vec<u32>>()));
        if reversed.and_then(|r| take(&r, &mut used)).is_some() {
            report.flipped_faces_count += 1;
            if report.flipped_faces.len() < max {
                report.flipped_faces.push(a.faces.face(i).to_vec());
            }
        } else {
            report.faces_only_in_a_count += 1;
            if report.faces_only_in_a.len() < max {
                report.faces_only_in_a.push(a.faces.face(i).to_vec());
            }
        }
    }
    for (face, _) in b_faces
        .iter()
        .zip(&used)
        .filter(|(_, &u)| !u)
        .map(|(f, _)| f)
    {
        report.faces_only_in_b_count += 1;
        if report.faces_only_in_b.len() < max {
            report.faces_only_in_b.push(face.clone());
        }
    }
    face_match
}

fn compare_columns(
    report: &mut DiffReport,
    element: &str,
    a: &[Column],
    b: &[Column],
    partner: &[Option<u32>],
) {
    let describe = |c: &Column| format!("{element} property `{}` ({})", c.name, c.type_name);
    for ca in a {
        match b.iter().find(|cb| cb.name == ca.name) {
            None => report.properties_only_in_a.push(describe(ca)),
            Some(cb) if cb.type_name != ca.type_name => report.property_differences.push(format!(
                "{element} property `{}`: type {} vs {}",
                ca.name, ca.type_name, cb.type_name
            )),
            Some(cb) => {
                let differing: Vec<(usize, u32)> = partner
                    .iter()
                    .enumerate()
                    .filter_map(|(i, j)| j.map(|j| (i, j)))
                    .filter(|&(i, j)| ca.values[i] != cb.values[j as usize])
                    .collect();
                if let Some(&(i, j)) = differing.first() {
                    report.property_differences.push(format!(
                        "{element} property `{}`: {} values differ, first at {element} {i}: {} vs {}",
                        ca.name,
                        differing.len(),
                        ca.values[i],
                        cb.values[j as usize]
                    ));
                }
            }
        }
    }
    for cb in b.iter().filter(|cb| !a.iter().any(|ca| ca.name == cb.name)) {
        report.properties_only_in_b.push(describe(cb));
    }
}

/// Per-corner values of matched faces, corner by corner once the two faces'
/// rotations are aligned through the vertex matching.
fn compare_corners(
    report: &mut DiffReport,
    a: &MeshTable,
    b: &MeshTable,
    partner: &[Option<u32>],
    face_match: &[Option<u32>],
) {
    let range =
        |t: &MeshTable, f: usize| t.faces.offsets()[f] as usize..t.faces.offsets()[f + 1] as usize;
    for ca in &a.corner_columns {
        let Some(cb) = b.corner_columns.iter().find(|c| c.name == ca.name) else {
            report
                .properties_only_in_a
                .push(format!("corner property `{}` ({})", ca.name, ca.type_name));
            continue;
        };
        let mut differing = 0usize;
        let mut first = None;
        for (i, j) in face_match
            .iter()
            .enumerate()
            .filter_map(|(i, j)| j.map(|j| (i, j as usize)))
        {
            let (fa, fb) = (a.faces.face(i), b.faces.face(j));
            let Some(start) = partner.get(fa[0] as usize).copied().flatten() else {
                continue;
            };
            let Some(shift) = fb.iter().position(|&v| v == start) else {
                continue;
            };
            let (ra, rb) = (range(a, i), range(b, j));
            for k in 0..fa.len() {
                let (va, vb) = (
                    &ca.values[ra.start + k],
                    &cb.values[rb.start + (shift + k) % fb.len()],
                );
                if va != vb {
                    differing += 1;
                    first.get_or_insert((i, k, va.clone(), vb.clone()));
                }
            }
        }
        if let Some((i, k, va, vb)) = first {
            report
                .property_differences
                .push(format!("corner property `{}`: {differing} values differ, first at face {i} corner {k}: {va} vs {vb}", ca.name));
        }
    }
    for cb in b
        .corner_columns
        .iter()
        .filter(|cb| !a.corner_columns.iter().any(|ca| ca.name == cb.name))
    {
        report
            .properties_only_in_b
            .push(format!("corner property `{}` ({})", cb.name, cb.type_name));
    }
}
