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
