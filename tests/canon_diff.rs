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
