//! `canon` and `diff` on files written by different tools.

use std::path::Path;

use chimesh::canon::{self, DiffOptions, MeshTable};
use chimesh::io;

mod common;
use common::{chimesh, chimesh_ok, stderr};

fn table(name: &str) -> MeshTable {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/io")
        .join(name);
    MeshTable::from_document(&io::read(&path).unwrap())
}

/// MeshLab re-saved OpenMesh's cube with its faces rotated: same mesh.
#[test]
fn openmesh_and_meshlab_files_of_one_mesh_are_equal() {
    let (a, b) = (
        "fixtures/io/openmesh-cube-quads.obj",
        "fixtures/io/meshlab-resave-of-openmesh-cube-quads.obj",
    );
    assert_ne!(
        std::fs::read(a).unwrap(),
        std::fs::read(b).unwrap(),
        "the files differ as bytes"
    );
    assert_eq!(chimesh(&["diff", a, b]).status.code(), Some(0));
    let (ca, cb) = (chimesh_ok(&["canon", a]), chimesh_ok(&["canon", b]));
    assert_eq!(
        String::from_utf8_lossy(&ca.stdout),
        String::from_utf8_lossy(&cb.stdout)
    );
}

#[test]
fn perturbed_flipped_and_dropped_are_each_reported() {
    let a = table("openmesh-cube-quads.obj");
    let mut moved = a.clone();
    moved.positions[3].y += 0.5;
    let r = canon::diff(&a, &moved, &DiffOptions::default());
    assert_eq!(r.unmatched_vertices, [1, 1]);
    assert_eq!(r.unmatched_vertices_b[0].position, [0.0, 1.5, 0.0]);

    let mut edited = chimesh::FaceList::new();
    for (i, f) in a.faces.iter().enumerate() {
        match i {
            1 => edited.push(&f.iter().rev().copied().collect::<Vec<_>>()),
            4 => {}
            _ => edited.push(f),
        }
    }
    let b = MeshTable {
        faces: edited,
        ..a.clone()
    };
    let r = canon::diff(&a, &b, &DiffOptions::default());
    assert_eq!(
        (
            r.flipped_faces_count,
            r.faces_only_in_a_count,
            r.faces_only_in_b_count
        ),
        (1, 1, 0)
    );
    assert!(!r.same);
    // Through the CLI: exit 1 and the JSON says the same.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("flipped.obj");
    let mut doc = io::read(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/fixtures/io/openmesh-cube-quads.obj"
    )))
    .unwrap();
    doc.faces = b.faces.clone();
    io::write(&out, &doc, io::Format::Obj).unwrap();
    let o = chimesh(&[
        "diff",
        "--json",
        "fixtures/io/openmesh-cube-quads.obj",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["flipped_faces_count"], 1);
    assert_eq!(json["faces_only_in_a_count"], 1);
}

#[test]
fn unreadable_input_is_exit_2() {
    let o = chimesh(&[
        "diff",
        "fixtures/io/err-empty.ply",
        "fixtures/io/openmesh-cube-quads.obj",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("err-empty.ply"));
}

/// A face naming a vertex past the last one: `canon` prints the bad index,
/// so `diff` of the file with itself is exit 0 (it was 1, "only in A" and
/// "only in B" for the same face).
#[test]
fn a_file_with_an_out_of_range_index_equals_itself() {
    let f = "fixtures/io/index-out-of-range.ply";
    let o = chimesh(&["diff", f, f]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stdout(&o));
    chimesh_ok(&["canon", f]);
}

/// OBJ lines of every kind with random numbers and indices (out of range,
/// negative, zero) and colours on some `v` lines only: whatever reads,
/// canon prints without panicking and equals itself under diff, with and
/// without a tolerance.
fn arb_obj() -> impl proptest::strategy::Strategy<Value = String> {
    use proptest::prelude::*;
    let number = prop_oneof![
        (-3i32..4).prop_map(|x| x.to_string()),
        Just("nan".to_string()),
        Just("1e6".to_string()),
        Just("-0".to_string()),
    ];
    let index = (-6i32..9).prop_map(|i| i.to_string());
    let line = prop_oneof![
        proptest::collection::vec(number.clone(), 3).prop_map(|v| format!("v {}", v.join(" "))),
        proptest::collection::vec(number.clone(), 6).prop_map(|v| format!("v {}", v.join(" "))),
        proptest::collection::vec(number.clone(), 4).prop_map(|v| format!("v {}", v.join(" "))),
        proptest::collection::vec(number.clone(), 2).prop_map(|v| format!("vt {}", v.join(" "))),
        proptest::collection::vec(number, 3).prop_map(|v| format!("vn {}", v.join(" "))),
        proptest::collection::vec(index.clone(), 1..7).prop_map(|v| format!("f {}", v.join(" "))),
        proptest::collection::vec((index.clone(), index), 3..5).prop_map(|v| {
            let corners: Vec<String> = v.iter().map(|(a, b)| format!("{a}/{b}")).collect();
            format!("f {}", corners.join(" "))
        }),
        Just("g side".to_string()),
        Just("usemtl red".to_string()),
        Just("mtllib a.mtl".to_string()),
    ];
    proptest::collection::vec(line, 0..24).prop_map(|lines| lines.join("\n") + "\n")
}

proptest::proptest! {
    #[test]
    fn every_readable_file_equals_itself(text in arb_obj()) {
        let Ok(doc) = io::read_bytes(text.as_bytes(), "fuzz.obj", Some(io::Format::Obj)) else {
            return Ok(());
        };
        let _ = canon::document_text(&doc, canon::DEFAULT_PRECISION);
        let t = MeshTable::from_document(&doc);
        for tol in [0.0, 1e-9] {
            let r = canon::diff(&t, &t, &DiffOptions { tol, ..DiffOptions::default() });
            proptest::prop_assert!(r.same, "{text}\n{r:?}");
        }
    }
}

/// `convert --triangulate` of a star polygon with 4·10⁴ corners, through the CLI.
#[test]
fn triangulating_a_large_star_polygon_through_the_cli() {
    let dir = tempfile::tempdir().unwrap();
    let (input, output) = (dir.path().join("star.obj"), dir.path().join("star-tri.obj"));
    let n = 40_000;
    let mut text = String::new();
    for k in 0..n {
        let r = if k % 2 == 0 {
            1.0
        } else {
            0.4 + 0.1 * ((k * 7919) % 5) as f64
        };
        let a = std::f64::consts::TAU * k as f64 / n as f64;
        text += &format!("v {} {} 0\n", r * a.cos(), r * a.sin());
    }
    text += "f";
    for k in 1..=n {
        text += &format!(" {k}");
    }
    text += "\n";
    std::fs::write(&input, text).unwrap();
    chimesh_ok(&[
        "convert",
        "--triangulate",
        input.to_str().unwrap(),
        output.to_str().unwrap(),
    ]);
    let doc = io::read(&output).unwrap();
    assert_eq!(doc.faces.len(), n - 2);
}
