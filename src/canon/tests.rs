use glam::DVec3;
use proptest::prelude::*;

use super::*;

fn cube() -> MeshTable {
    let positions = (0..8)
        .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
        .collect();
    let mut faces = FaceList::new();
    for f in [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ] {
        faces.push(&f);
    }
    let colours = Column {
        name: "red".into(),
        type_name: "uchar".into(),
        values: (0..8).map(|i| (i * 30).to_string()).collect(),
    };
    // A per-corner value that depends on the face and the corner's vertex,
    // like texture coordinates across a seam.
    let corner_values = faces
        .iter()
        .enumerate()
        .flat_map(|(f, face)| {
            face.iter()
                .map(move |&v| format!("{f}:{v}"))
                .collect::<Vec<_>>()
        })
        .collect();
    let uv = Column {
        name: "vt".into(),
        type_name: "obj texcoord".into(),
        values: corner_values,
    };
    MeshTable {
        positions,
        faces,
        vertex_columns: vec![colours],
        corner_columns: vec![uv],
        ..MeshTable::default()
    }
}

/// Renumbers vertices by `perm`, reorders faces by `face_perm`, rotates face i by `rot[i]`.
fn shuffled(t: &MeshTable, perm: &[u32], face_perm: &[usize], rot: &[usize]) -> MeshTable {
    let mut positions = vec![DVec3::ZERO; t.positions.len()];
    let mut columns = t.vertex_columns.clone();
    for (old, &new) in perm.iter().enumerate() {
        positions[new as usize] = t.positions[old];
        for (c, orig) in columns.iter_mut().zip(&t.vertex_columns) {
            c.values[new as usize] = orig.values[old].clone();
        }
    }
    let mut faces = FaceList::new();
    let mut corners = t.corner_columns.clone();
    for c in &mut corners {
        c.values.clear();
    }
    for (k, &f) in face_perm.iter().enumerate() {
        let face: Vec<u32> = t.faces.face(f).iter().map(|&v| perm[v as usize]).collect();
        let r = rot[k] % face.len();
        faces.push(&super::order::rotated(&face, r));
        let range = t.faces.offsets()[f] as usize..t.faces.offsets()[f + 1] as usize;
        for (c, orig) in corners.iter_mut().zip(&t.corner_columns) {
            c.values
                .extend(super::order::rotated(&orig.values[range.clone()], r));
        }
    }
    MeshTable {
        positions,
        faces,
        vertex_columns: columns,
        corner_columns: corners,
        ..t.clone()
    }
}

fn text(t: &MeshTable) -> String {
    canonical_text(&canonicalize(t, DEFAULT_PRECISION), &[])
}

#[test]
fn cube_text_is_sorted_and_rotated() {
    insta::assert_snapshot!(text(&cube()));
}

#[test]
fn perturbed_vertex_is_reported_with_its_position() {
    let a = cube();
    let mut b = cube();
    b.positions[7].x += 1e-3;
    let r = diff(&a, &b, &DiffOptions::default());
    assert!(!r.same);
    assert_eq!(r.unmatched_vertices, [1, 1]);
    assert_eq!(r.unmatched_vertices_b[0].position, [1.001, 1.0, 1.0]);
    // Within tolerance it is the same mesh.
    assert!(
        diff(
            &a,
            &b,
            &DiffOptions {
                tol: 1e-2,
                ..DiffOptions::default()
            }
        )
        .same
    );
}

#[test]
fn flipped_and_dropped_faces_are_told_apart() {
    let a = cube();
    let mut b = cube();
    let mut faces = FaceList::new();
    for (i, f) in a.faces.iter().enumerate() {
        match i {
            0 => faces.push(&f.iter().rev().copied().collect::<Vec<_>>()),
            5 => {}
            _ => faces.push(f),
        }
    }
    b.faces = faces;
    let r = diff(&a, &b, &DiffOptions::default());
    assert_eq!(
        (
            r.flipped_faces_count,
            r.faces_only_in_a_count,
            r.faces_only_in_b_count
        ),
        (1, 1, 0)
    );
}

#[test]
fn corner_values_are_compared_after_aligning_rotations() {
    let a = cube();
    let mut b = cube();
    b.corner_columns[0].values[5] = "changed".into();
    let r = diff(&a, &b, &DiffOptions::default());
    assert_eq!(r.property_differences.len(), 1, "{r:?}");
    assert!(
        r.property_differences[0].starts_with("corner property `vt`: 1 values differ"),
        "{r:?}"
    );
}

#[test]
fn property_values_and_presence_are_compared() {
    let a = cube();
    let mut b = cube();
    b.vertex_columns[0].values[3] = "7".into();
    let r = diff(&a, &b, &DiffOptions::default());
    assert_eq!(r.property_differences.len(), 1, "{r:?}");
    b.vertex_columns.clear();
    let r = diff(&a, &b, &DiffOptions::default());
    assert_eq!(
        r.properties_only_in_a,
        vec!["vertex property `red` (uchar)".to_string()]
    );
}

fn arb_shuffle() -> impl Strategy<Value = (Vec<u32>, Vec<usize>, Vec<usize>)> {
    (
        Just((0..8u32).collect::<Vec<_>>()).prop_shuffle(),
        Just((0..6usize).collect::<Vec<_>>()).prop_shuffle(),
        prop::collection::vec(0usize..4, 6),
    )
}

proptest! {
    #[test]
    fn order_and_rotation_never_change_the_text((perm, face_perm, rot) in arb_shuffle()) {
        let t = cube();
        let s = shuffled(&t, &perm, &face_perm, &rot);
        prop_assert_eq!(text(&s), text(&t));
        prop_assert!(diff(&t, &s, &DiffOptions::default()).same);
    }
}

/// A cylinder of `k` columns and `rows` rows cut open along a seam: the
/// last column repeats the first one's positions bit for bit, so each seam
/// vertex has an exact duplicate that only its neighbours tell apart. Then
/// two polygons of `m1` and `m2` corners all at one point.
fn seam_and_coincident(k: usize, rows: usize, m1: usize, m2: usize) -> MeshTable {
    let mut positions = Vec::new();
    for i in 0..=k {
        let angle = std::f64::consts::TAU * (i % k) as f64 / k as f64;
        for j in 0..rows {
            positions.push(DVec3::new(angle.cos(), angle.sin(), j as f64));
        }
    }
    let id = |i: usize, j: usize| (i * rows + j) as u32;
    let mut faces = FaceList::new();
    for i in 0..k {
        for j in 0..rows - 1 {
            faces.push(&[id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    for m in [m1, m2] {
        let first = positions.len() as u32;
        positions.extend(std::iter::repeat_n(DVec3::splat(5.0), m));
        faces.push(&(first..first + m as u32).collect::<Vec<_>>());
    }
    MeshTable {
        positions,
        faces,
        ..MeshTable::default()
    }
}

fn arb_duplicates() -> impl Strategy<Value = (MeshTable, Vec<u32>, Vec<usize>, Vec<usize>)> {
    (3usize..6, 2usize..4, 3usize..7, 3usize..7).prop_flat_map(|(k, rows, m1, m2)| {
        let t = seam_and_coincident(k, rows, m1, m2);
        let (nv, nf) = (t.positions.len(), t.faces.len());
        (
            Just(t),
            Just((0..nv as u32).collect::<Vec<_>>()).prop_shuffle(),
            Just((0..nf).collect::<Vec<_>>()).prop_shuffle(),
            prop::collection::vec(0usize..8, nf),
        )
    })
}

proptest! {
    #[test]
    fn exact_duplicates_never_change_the_text((t, perm, face_perm, rot) in arb_duplicates()) {
        let s = shuffled(&t, &perm, &face_perm, &rot);
        prop_assert_eq!(text(&s), text(&t));
        prop_assert!(diff(&t, &s, &DiffOptions::default()).same);
    }
}

#[test]
fn coincident_polygon_is_numbered_around_its_loop() {
    let t = seam_and_coincident(3, 2, 5, 4);
    let c = canonicalize(&t, DEFAULT_PRECISION);
    let faces: Vec<&[u32]> = c.table.faces.iter().collect();
    assert!(faces.contains(&&[12, 13, 14, 15, 16][..]), "{faces:?}");
    assert!(faces.contains(&&[8, 9, 10, 11][..]), "{faces:?}");
}

/// A periodic face of 90k corners: canon and diff in linear time.
#[test]
fn periodic_face_is_canonical_in_linear_time() {
    let mut faces = FaceList::new();
    faces.push(&(0..90_000u32).map(|k| k % 3).collect::<Vec<_>>());
    let t = MeshTable {
        positions: vec![DVec3::ZERO, DVec3::Y, DVec3::X],
        faces,
        ..MeshTable::default()
    };
    assert!(text(&t).ends_with(&format!("{}\n", "0 1 2 ".repeat(30_000).trim_end())));
    assert!(diff(&t, &t, &DiffOptions::default()).same);
}

/// 200k copies of one triangle: matching them is n log n (it was a scan of
/// the used copies for each face, 2·10¹⁰ steps).
#[test]
fn identical_faces_diff_in_n_log_n() {
    let mut faces = FaceList::new();
    for _ in 0..200_000 {
        faces.push(&[0, 1, 2]);
    }
    let t = MeshTable {
        positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
        faces,
        ..MeshTable::default()
    };
    let mut fewer = t.clone();
    fewer.faces = FaceList::new();
    for _ in 0..199_999 {
        fewer.faces.push(&[1, 2, 0]);
    }
    assert!(diff(&t, &t, &DiffOptions::default()).same);
    let r = diff(&t, &fewer, &DiffOptions::default());
    assert_eq!((r.faces_only_in_a_count, r.faces_only_in_b_count), (1, 0));
}

/// A grid of points near 10⁶, and the same one ulp further in x.
fn far_grid(n: usize) -> (MeshTable, MeshTable) {
    let positions: Vec<DVec3> = (0..n * n)
        .map(|k| {
            DVec3::new(
                1e6 + (k % n) as f64 * 1e-3,
                1e6 + (k / n) as f64 * 1e-3,
                1e6,
            )
        })
        .collect();
    let nudged = positions
        .iter()
        .map(|p| DVec3::new(f64::from_bits(p.x.to_bits() + 1), p.y, p.z))
        .collect();
    let a = MeshTable {
        positions,
        ..MeshTable::default()
    };
    let b = MeshTable {
        positions: nudged,
        ..a.clone()
    };
    (a, b)
}

/// `--tol 1e-13` near 10⁶: the cell index was 10¹⁹, saturated, and
/// overflowed at the neighbour cell (every point in one cell in release).
#[test]
fn tiny_tolerance_far_from_the_origin_neither_overflows_nor_crowds() {
    let (a, b) = far_grid(150);
    let tight = DiffOptions {
        tol: 1e-13,
        ..DiffOptions::default()
    };
    // One ulp of 10⁶ is 1.2e-10: farther than the tolerance.
    let r = diff(&a, &b, &tight);
    assert_eq!(r.unmatched_vertices, [150 * 150; 2]);
    assert!(diff(&a, &a, &tight).same);
    let loose = DiffOptions {
        tol: 1e-9,
        ..DiffOptions::default()
    };
    assert!(diff(&a, &b, &loose).same);
}

/// A tolerance far larger than the point spacing put every vertex in one
/// crowded cell, and each match scanned it: 6·10⁴ vertices took minutes.
#[test]
fn a_tolerance_wider_than_the_mesh_matches_in_near_linear_time() {
    let (a, b) = far_grid(250);
    let wide = DiffOptions {
        tol: 1e9,
        ..DiffOptions::default()
    };
    let r = diff(&a, &b, &wide);
    assert_eq!(r.unmatched_vertices, [0, 0]);
    assert!(r.same);
}

/// An out-of-range index, NaN positions, a repeated property name: a
/// table still equals itself.
#[test]
fn a_table_with_bad_data_equals_itself() {
    let mut t = cube();
    t.faces.push(&[0, 7, 8]);
    t.positions.push(DVec3::NAN);
    t.faces.push(&[0, 9, 12]);
    let mut repeated = t.vertex_columns[0].clone();
    repeated.values.iter_mut().for_each(|v| v.push('!'));
    t.vertex_columns.push(repeated);
    t.vertex_columns[0].values.push("9".into());
    t.vertex_columns[1].values.push("9!".into());
    t.corner_columns[0]
        .values
        .extend(["a", "b", "c", "d", "e", "f"].map(String::from));
    for tol in [0.0, 1e-9] {
        let r = diff(
            &t,
            &t,
            &DiffOptions {
                tol,
                ..DiffOptions::default()
            },
        );
        assert!(r.same, "{r:?}");
    }
}

/// A colour column shorter than the positions (a document built through
/// the library) is filled, not a panic.
#[test]
fn short_obj_colours_are_filled() {
    let mut doc = crate::io::Document {
        positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
        ..crate::io::Document::default()
    };
    doc.faces.push(&[0, 1, 2]);
    // Colours and their marks for the first two vertices only.
    doc.extras.obj.colored = vec![false, true];
    let mut vertex = crate::io::ply::complete_table(&doc).into_owned().elements[0].clone();
    use crate::io::attributes::Column as Values;
    let channels = vec![
        Values::U8(vec![0, 255]),
        Values::U8(vec![0, 0]),
        Values::U8(vec![0, 0]),
    ];
    let color = crate::io::attributes::Attribute {
        semantic: crate::io::attributes::Semantic::Color,
        channels,
    };
    assert!(crate::io::attributes::land(&mut vertex, color));
    doc.attributes.elements.push(vertex);
    let text = document_text(&doc, DEFAULT_PRECISION);
    assert!(text.contains("\n0 0 0 | -\n"), "{text}");
    assert!(text.contains("\n0 1 0 | -\n"), "{text}");
    assert!(text.contains("\n1 0 0 | 1 0 0\n"), "{text}");
}

/// A table whose columns hold too few or too many values: padded and
/// trimmed, with a note.
#[test]
fn mismatched_columns_are_fitted_with_a_note() {
    let mut t = cube();
    t.vertex_columns[0].values.truncate(3);
    t.corner_columns[0].values.push("extra".into());
    let out = text(&t);
    assert!(
        out.contains("note: vertex property red had 3 values for 8 elements"),
        "{out}"
    );
    assert!(
        out.contains("note: corner property vt had 25 values for 24 elements"),
        "{out}"
    );
    assert!(!out.contains("extra"), "{out}");
}

/// `--tol` on attribute values: a `float` column (and a float list)
/// within the tolerance is the same, beyond it a difference; an integer
/// column and a missing value (`-`) stay exact whatever the tolerance.
#[test]
fn tolerance_applies_to_real_valued_columns_only() {
    let column = |name: &str, type_name: &str, values: &[&str]| Column {
        name: name.into(),
        type_name: type_name.into(),
        values: values.iter().map(|v| v.to_string()).collect(),
    };
    let with = |vertex: Vec<Column>| MeshTable {
        vertex_columns: vertex,
        ..cube()
    };
    let eight = |v: &'static str| [v; 8];
    let a = with(vec![
        column("quality", "float", &eight("0.1")),
        column("weights", "list uchar double", &eight("1 2")),
    ]);
    let b = with(vec![
        column("quality", "float", &eight("0.1000004")),
        column("weights", "list uchar double", &eight("1 2.0000004")),
    ]);
    let options = |tol| DiffOptions {
        tol,
        ..DiffOptions::default()
    };
    assert!(diff(&a, &b, &options(1e-6)).same);
    let r = diff(&a, &b, &options(1e-7));
    assert_eq!(r.property_differences.len(), 2, "{r:?}");
    assert!(
        r.property_differences[0].starts_with("vertex property `quality`: 8 values differ"),
        "{r:?}"
    );
    // cube()'s `red` is uchar: one off is a difference at any tolerance.
    let mut c = cube();
    c.vertex_columns[0].values[1] = "31".into();
    assert!(!diff(&cube(), &c, &options(10.0)).same);
    // A channel count or a missing value never matches a number.
    let d = with(vec![
        column("quality", "float", &eight("-")),
        column("weights", "list uchar double", &eight("1")),
    ]);
    let r = diff(&a, &d, &options(10.0));
    assert_eq!(r.property_differences.len(), 2, "{r:?}");
}
