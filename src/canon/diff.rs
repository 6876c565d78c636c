//! Do two meshes hold the same mesh up to vertex order, face order and
//! face rotation? And if not, what differs.

use std::cmp::Ordering;
use std::collections::BTreeMap;

use glam::DVec3;

use super::nearest::NearestFree;
use super::order::{min_rotation, rotated};
use super::semantic::{align, SemanticView};
use super::{canonicalize, Column, MeshTable};
use crate::io::Document;

/// How [`diff`] compares.
#[derive(Clone, Copy, Debug)]
pub struct DiffOptions {
    /// Largest distance at which two vertices are the same (0: bit-equal
    /// positions), and largest difference, channel by channel, at which two
    /// real-valued attribute values are the same (see [`diff`]).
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
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct VertexMismatch {
    /// Its index in its side's canonical order.
    pub index: u32,
    /// Its position.
    pub position: [f64; 3],
}

/// Everything [`diff`] found; `same` is true when nothing differs.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DiffReport {
    /// Nothing differs.
    pub same: bool,
    /// Vertex counts of A and B.
    pub vertices: [usize; 2],
    /// Face counts of A and B.
    pub faces: [usize; 2],
    /// Vertices of A and of B without a partner on the other side.
    pub unmatched_vertices: [usize; 2],
    /// A's unmatched vertices (the first few).
    pub unmatched_vertices_a: Vec<VertexMismatch>,
    /// B's unmatched vertices (the first few).
    pub unmatched_vertices_b: Vec<VertexMismatch>,
    /// Faces of A (canonical indices of A) that B lacks, flipped ones excluded.
    pub faces_only_in_a: Vec<Vec<u32>>,
    /// How many faces of A B lacks (the list may be cut short).
    pub faces_only_in_a_count: usize,
    /// Faces of B (canonical indices of B) that A lacks, flipped ones excluded.
    pub faces_only_in_b: Vec<Vec<u32>>,
    /// How many faces of B A lacks.
    pub faces_only_in_b_count: usize,
    /// Faces of A that B holds with the opposite winding.
    pub flipped_faces: Vec<Vec<u32>>,
    /// How many faces B holds with the opposite winding.
    pub flipped_faces_count: usize,
    /// Properties only A has, by name.
    pub properties_only_in_a: Vec<String>,
    /// Properties only B has, by name.
    pub properties_only_in_b: Vec<String>,
    /// Properties both have whose values differ, one line each.
    pub property_differences: Vec<String>,
}

/// Compares two read files by what they mean: normals, colours and texture
/// coordinates through their [`SemanticView`]s, aligned (per corner where
/// one side is per corner, colours at the coarser resolution), everything
/// else as `canon` prints it.
pub fn diff_documents(a: &Document, b: &Document, options: &DiffOptions) -> DiffReport {
    let (mut va, mut vb) = (SemanticView::of(a), SemanticView::of(b));
    align(&mut va, &mut vb);
    // Aligned colours are whole steps of the coarser side: exact.
    let values = Values {
        tol: options.tol,
        exact_colors: va.color_steps.is_some() || vb.color_steps.is_some(),
    };
    diff_with(&va.table, &vb.table, options, values)
}

/// Compares `a` and `b`; see [`DiffReport`].
///
/// With a tolerance, vertices match the nearest free vertex within
/// `tol` (Euclidean distance), and a real-valued attribute value (a
/// `float` or `double` property or list, a normal, texture coordinate,
/// float colour as a fraction of full intensity, or OBJ `w`) equals
/// another when every channel differs by at most `tol`. Integer
/// properties, integer colours and text (OBJ states) compare exactly.
///
/// ```
/// use chimesh::canon::{diff, DiffOptions, MeshTable};
/// use chimesh::{glam::DVec3, FaceList};
///
/// let positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ONE];
/// let table = |t: &[[u32; 3]]| MeshTable {
///     positions: positions.clone(),
///     faces: FaceList::from_triangles(t),
///     ..MeshTable::default()
/// };
/// // Same faces in another order and rotation: the same mesh.
/// let a = table(&[[0, 1, 2], [1, 3, 2]]);
/// assert!(diff(&a, &table(&[[2, 1, 3], [0, 1, 2]]), &DiffOptions::default()).same);
/// // One face wound the other way.
/// let report = diff(&a, &table(&[[0, 2, 1], [1, 3, 2]]), &DiffOptions::default());
/// assert!(!report.same);
/// assert_eq!(report.flipped_faces_count, 1);
/// ```
pub fn diff(a: &MeshTable, b: &MeshTable, options: &DiffOptions) -> DiffReport {
    let values = Values {
        tol: options.tol,
        exact_colors: false,
    };
    diff_with(a, b, options, values)
}

/// [`diff`] with the rule for attribute values spelled out.
fn diff_with(a: &MeshTable, b: &MeshTable, options: &DiffOptions, values: Values) -> DiffReport {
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
        ("vertex", values),
        &ca.vertex_columns,
        &cb.vertex_columns,
        &matching,
    );
    let face_partner: Vec<Option<u32>> = face_match.iter().map(|m| m.map(|m| m.face)).collect();
    compare_columns(
        &mut report,
        ("face", values),
        &ca.face_columns,
        &cb.face_columns,
        &face_partner,
    );
    compare_corners(&mut report, &ca, &cb, &face_match, values);
    compare_notes(&mut report, &ca.notes, &cb.notes);
    report.same = report.unmatched_vertices == [0, 0]
        && report.faces_only_in_a_count == 0
        && report.faces_only_in_b_count == 0
        && report.flipped_faces_count == 0
        && report.properties_only_in_a.is_empty()
        && report.properties_only_in_b.is_empty()
        && report.property_differences.is_empty();
    report
}

/// `partner[i]` = the vertex of B matched to vertex `i` of A: bit-equal
/// positions first (a file always matches itself, NaN and all), then, with
/// a tolerance, the nearest unmatched finite one within it.
fn match_vertices(a: &MeshTable, b: &MeshTable, options: &DiffOptions) -> Vec<Option<u32>> {
    let mut partner = match_exact(&a.positions, &b.positions);
    if options.tol > 0.0 {
        match_within(&mut partner, &a.positions, &b.positions, options.tol);
    }
    partner
}

fn cmp_bits(x: DVec3, y: DVec3) -> Ordering {
    x.x.total_cmp(&y.x)
        .then(x.y.total_cmp(&y.y))
        .then(x.z.total_cmp(&y.z))
}

/// Indices of `p` sorted by position, ties by index.
fn sorted_by_position(p: &[DVec3]) -> Vec<u32> {
    let mut order: Vec<u32> = (0..p.len() as u32).collect();
    order.sort_by(|&i, &j| cmp_bits(p[i as usize], p[j as usize]).then(i.cmp(&j)));
    order
}

/// A merge of the two position orders pairs bit-equal positions.
fn match_exact(a: &[DVec3], b: &[DVec3]) -> Vec<Option<u32>> {
    let (order_a, order_b) = (sorted_by_position(a), sorted_by_position(b));
    let mut partner = vec![None; a.len()];
    let (mut i, mut j) = (0, 0);
    while i < order_a.len() && j < order_b.len() {
        let (va, vb) = (order_a[i], order_b[j]);
        match cmp_bits(a[va as usize], b[vb as usize]) {
            Ordering::Less => i += 1,
            Ordering::Greater => j += 1,
            Ordering::Equal => {
                partner[va as usize] = Some(vb);
                i += 1;
                j += 1;
            }
        }
    }
    partner
}

/// Unmatched vertices of A, in canonical order, take the nearest unmatched
/// finite vertex of B within `tol` (ties by index), found in a k-d tree of
/// B's free vertices: near-linear whatever the tolerance, no overflow.
fn match_within(partner: &mut [Option<u32>], a: &[DVec3], b: &[DVec3], tol: f64) {
    let mut taken = vec![false; b.len()];
    for j in partner.iter().flatten() {
        taken[*j as usize] = true;
    }
    let mut free = NearestFree::new(b, |j| !taken[j as usize] && b[j as usize].is_finite());
    for (i, &p) in a.iter().enumerate() {
        if partner[i].is_none() && p.is_finite() {
            partner[i] = free.take_nearest(p, tol);
        }
    }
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

/// A face of B matched to a face of A, and where A's corner 0 lands in it.
#[derive(Clone, Copy, Debug)]
struct FaceMatch {
    face: u32,
    offset: u32,
}

/// B's faces, rotated to their minimum and sorted, each group of equal
/// faces handed out front to back, so that matching n identical faces is
/// n log n and not n².
struct FaceIndex {
    /// (rotated face, face of B, its rotation)
    faces: Vec<(Vec<u32>, u32, u32)>,
    /// At the start of each group: the first face not handed out.
    next_free: Vec<u32>,
}

impl FaceIndex {
    fn new(b: &MeshTable) -> Self {
        let mut faces: Vec<(Vec<u32>, u32, u32)> = b
            .faces
            .iter()
            .enumerate()
            .map(|(j, f)| {
                let shift = min_rotation(f);
                (rotated(f, shift), j as u32, shift as u32)
            })
            .collect();
        faces.sort_unstable();
        let next_free = (0..faces.len() as u32).collect();
        Self { faces, next_free }
    }

    /// The next unmatched face of B equal to `face` up to rotation, with
    /// the alignment of `face`'s corner 0.
    fn take(&mut self, face: &[u32]) -> Option<FaceMatch> {
        let shift = min_rotation(face);
        let key = rotated(face, shift);
        let start = self.faces.partition_point(|(f, ..)| *f < key);
        let k = *self.next_free.get(start)? as usize;
        let (_, j, b_shift) = self.faces.get(k).filter(|(f, ..)| *f == key)?;
        self.next_free[start] += 1;
        let n = face.len().max(1);
        Some(FaceMatch {
            face: *j,
            offset: ((*b_shift as usize + n - shift % n) % n) as u32,
        })
    }

    /// Faces never handed out, in sorted order.
    fn unmatched(&self) -> Vec<&[u32]> {
        let mut out = Vec::new();
        let mut start = 0;
        while start < self.faces.len() {
            let group = &self.faces[start].0;
            let end = start
                + self.faces[start..]
                    .iter()
                    .take_while(|(f, ..)| f == group)
                    .count();
            let rest = &self.faces[self.next_free[start] as usize..end];
            out.extend(rest.iter().map(|(f, ..)| f.as_slice()));
            start = end;
        }
        out
    }
}

/// A's vertex `v` as a vertex of B. An index past A's last vertex is
/// printed as itself by `canon`, so it stands for the same index past B's
/// last vertex: a file with a bad index still equals itself.
fn vertex_in_b(partner: &[Option<u32>], n_b: usize, v: u32) -> Option<u32> {
    match partner.get(v as usize) {
        Some(p) => *p,
        None => (v as usize >= n_b).then_some(v),
    }
}

/// Counts a face of one side only (or flipped) and lists the first few.
fn tally(count: &mut usize, list: &mut Vec<Vec<u32>>, face: &[u32], max: usize) {
    *count += 1;
    if list.len() < max {
        list.push(face.to_vec());
    }
}

/// Matches faces through the vertex matching; returns, per face of A, the
/// matched face of B.
fn compare_faces(
    report: &mut DiffReport,
    a: &MeshTable,
    b: &MeshTable,
    partner: &[Option<u32>],
    max: usize,
) -> Vec<Option<FaceMatch>> {
    let mut index = FaceIndex::new(b);
    let n_b = b.positions.len();
    let mapped: Vec<Option<Vec<u32>>> = a
        .faces
        .iter()
        .map(|f| f.iter().map(|&v| vertex_in_b(partner, n_b, v)).collect())
        .collect();
    let mut face_match = vec![None; a.faces.len()];
    let mut leftover = Vec::new();
    for (i, m) in mapped.iter().enumerate() {
        match m.as_deref().and_then(|f| index.take(f)) {
            Some(j) => face_match[i] = Some(j),
            None => leftover.push(i),
        }
    }
    for i in leftover {
        let reversed = mapped[i]
            .as_ref()
            .map(|f| f.iter().rev().copied().collect::<Vec<u32>>());
        let face = a.faces.face(i);
        if reversed.and_then(|r| index.take(&r)).is_some() {
            tally(
                &mut report.flipped_faces_count,
                &mut report.flipped_faces,
                face,
                max,
            );
        } else {
            tally(
                &mut report.faces_only_in_a_count,
                &mut report.faces_only_in_a,
                face,
                max,
            );
        }
    }
    for face in index.unmatched() {
        tally(
            &mut report.faces_only_in_b_count,
            &mut report.faces_only_in_b,
            face,
            max,
        );
    }
    face_match
}
/// Pairs each column of `a` with the column of `b` of the same name and
/// the same rank among columns of that name (a file may repeat a name).
fn pair_columns<'c>(a: &'c [Column], b: &'c [Column]) -> Vec<(&'c Column, Option<&'c Column>)> {
    let mut by_name: BTreeMap<&str, std::collections::VecDeque<&Column>> = BTreeMap::new();
    for c in b {
        by_name.entry(c.name.as_str()).or_default().push_back(c);
    }
    a.iter()
        .map(|c| {
            (
                c,
                by_name.get_mut(c.name.as_str()).and_then(|q| q.pop_front()),
            )
        })
        .collect()
}

/// The items of `items` left over once each is paired with an equal-keyed
/// item of `other` (as multisets), in `items`' order.
fn left_over<'x, T>(items: &'x [T], other: &[T], key: impl Fn(&T) -> &str) -> Vec<&'x T> {
    let mut count: BTreeMap<&str, usize> = BTreeMap::new();
    for x in other {
        *count.entry(key(x)).or_default() += 1;
    }
    items
        .iter()
        .filter(|x| match count.get_mut(key(x)) {
            Some(k) if *k > 0 => {
                *k -= 1;
                false
            }
            _ => true,
        })
        .collect()
}

/// Columns of `b` that [`pair_columns`] left unpaired, in `b`'s order.
fn unpaired<'c>(a: &[Column], b: &'c [Column]) -> Vec<&'c Column> {
    left_over(b, a, |c| c.name.as_str())
}

/// When two attribute values are the same: equal texts, or, with a
/// tolerance, real values whose channels each differ by at most `tol`.
#[derive(Clone, Copy, Debug)]
struct Values {
    tol: f64,
    /// Colours are whole steps (aligned to an integer side): exact.
    exact_colors: bool,
}

impl Values {
    /// Whether values of a column of type `type_name` hold real numbers
    /// a tolerance applies to.
    fn real(self, type_name: &str) -> bool {
        // `list uchar float`: the item type is the last word.
        let item = type_name.rsplit(' ').next().unwrap_or(type_name);
        match type_name {
            "xyz" | "uv" | "obj normal" | "obj texcoord" => true,
            "rgb" | "rgba" | "obj rgb" | "obj rgba" => !self.exact_colors,
            _ => matches!(item, "float" | "double" | "float32" | "float64"),
        }
    }

    /// Whether `a` and `b`, values of a column of type `type_name`, are the same.
    fn same(self, type_name: &str, a: &str, b: &str) -> bool {
        if a == b {
            return true;
        }
        if self.tol == 0.0 || !self.real(type_name) {
            return false;
        }
        // Channels are separated by spaces (`0 0 1`) or commas (OBJ `vn`).
        let (mut ca, mut cb) = (a.split([' ', ',']), b.split([' ', ',']));
        loop {
            match (ca.next(), cb.next()) {
                (None, None) => return true,
                (Some(x), Some(y)) if self.near(x, y) => {}
                _ => return false,
            }
        }
    }

    /// One channel: the same text (`-`, `nan`), or numbers within `tol`.
    fn near(self, x: &str, y: &str) -> bool {
        x == y
            || matches!(
                (x.parse::<f64>(), y.parse::<f64>()),
                (Ok(x), Ok(y)) if (x - y).abs() <= self.tol
            )
    }
}

fn compare_columns(
    report: &mut DiffReport,
    (element, rule): (&str, Values),
    a: &[Column],
    b: &[Column],
    partner: &[Option<u32>],
) {
    let describe = |c: &Column| format!("{element} property `{}` ({})", c.name, c.type_name);
    for (ca, cb) in pair_columns(a, b) {
        match cb {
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
                    .filter(|&(i, j)| {
                        !rule.same(&ca.type_name, &ca.values[i], &cb.values[j as usize])
                    })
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
    for cb in unpaired(a, b) {
        report.properties_only_in_b.push(describe(cb));
    }
}

/// Per-corner values of matched faces, corner by corner once the two faces'
/// rotations are aligned through the vertex matching.
fn compare_corners(
    report: &mut DiffReport,
    a: &MeshTable,
    b: &MeshTable,
    face_match: &[Option<FaceMatch>],
    rule: Values,
) {
    let start = |t: &MeshTable, f: usize| t.faces.offsets()[f] as usize;
    let describe = |c: &Column| format!("corner property `{}` ({})", c.name, c.type_name);
    for (ca, cb) in pair_columns(&a.corner_columns, &b.corner_columns) {
        let Some(cb) = cb else {
            report.properties_only_in_a.push(describe(ca));
            continue;
        };
        let mut differing = 0usize;
        let mut first = None;
        for (i, m) in face_match
            .iter()
            .enumerate()
            .filter_map(|(i, m)| m.map(|m| (i, m)))
        {
            let n = a.faces.face(i).len();
            let (ra, rb) = (start(a, i), start(b, m.face as usize));
            for k in 0..n {
                let (va, vb) = (
                    &ca.values[ra + k],
                    &cb.values[rb + (k + m.offset as usize) % n],
                );
                if !rule.same(&ca.type_name, va, vb) {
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
    for cb in unpaired(&a.corner_columns, &b.corner_columns) {
        report.properties_only_in_b.push(describe(cb));
    }
}

/// Notes on one side only, as multisets.
fn compare_notes(report: &mut DiffReport, a: &[String], b: &[String]) {
    for (side, items, other) in [("A", a, b), ("B", b, a)] {
        for note in left_over(items, other, String::as_str) {
            report
                .property_differences
                .push(format!("only in {side}: {note}"));
        }
    }
}
