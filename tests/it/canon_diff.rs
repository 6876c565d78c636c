//! `canon` and `diff` on files written by different tools.

use std::path::Path;

use chimesh::canon::{self, DiffOptions, MeshTable};
use chimesh::io;

use crate::common;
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
            let options = DiffOptions { tol, ..DiffOptions::default() };
            let r = canon::diff(&t, &t, &options);
            proptest::prop_assert!(r.same, "{text}\n{r:?}");
            let r = canon::diff_documents(&doc, &doc, &options);
            proptest::prop_assert!(r.same, "semantic: {text}\n{r:?}");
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

/// Every readable fixture converted PLY → OBJ or OBJ → PLY by chimesh
/// equals the original under `diff` wherever the conversion named nothing
/// under `dropped:`: normals, colours and texture coordinates are compared
/// by meaning, not by how each format stores them.
#[test]
fn a_conversion_that_drops_nothing_diffs_equal() {
    let dir = tempfile::tempdir().unwrap();
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/io");
    let mut names: Vec<_> = std::fs::read_dir(&fixtures)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".ply") || n.ends_with(".obj"))
        .collect();
    names.sort();
    let mut compared = Vec::new();
    for name in &names {
        let target = if name.ends_with(".ply") { "obj" } else { "ply" };
        let input = fixtures.join(name);
        let output = dir.path().join(format!("{name}.{target}"));
        let (input, output) = (input.to_str().unwrap(), output.to_str().unwrap());
        let convert = chimesh(&["convert", input, output]);
        if convert.status.code() != Some(0) {
            continue;
        }
        if stderr(&convert).lines().any(|l| l.starts_with("dropped:")) {
            continue;
        }
        // A texture link crosses as another structure (PLY `TextureFile`
        // comments, OBJ `mtllib`/`usemtl` with a generated `.mtl`), which
        // the semantic view does not map yet: diff names it on one side.
        let linked = |l: &str| l.starts_with("wrote ") || l.contains("`TextureFile`");
        if stderr(&convert).lines().any(linked) {
            continue;
        }
        let d = chimesh(&["diff", input, output]);
        assert_eq!(
            d.status.code(),
            Some(0),
            "{name} -> {target}:\n{}",
            common::stdout(&d)
        );
        compared.push(name.as_str());
    }
    for expected in [
        "meshlab-torus-normals.obj",
        "openmesh-torus-normals-colors-binary.ply",
        "binary-le-cube.ply",
        "uv-seam-cube.obj",
        "tristrips-ascii.ply",
    ] {
        assert!(
            compared.contains(&expected),
            "{expected} not compared: {compared:?}"
        );
    }
}

fn doc(name: &str, text: &str) -> io::Document {
    io::read_bytes(text.as_bytes(), name, None)
        .or_else(|_| io::read_bytes(text.as_bytes(), name, Some(io::Format::Obj)))
        .unwrap()
}

const PLY_TRIANGLE: &str = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n\
    property float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n\
    property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float u\nproperty float v\n\
    element face 1\nproperty list uchar int vertex_indices\nend_header\n\
    0 0 0 0 0 1 10 20 30 0 0\n1 0 0 0 0 1 255 0 0 1 0\n0 1 0 0 0 1 0 0 255 0 1\n3 0 1 2\n";

/// Another tool's OBJ of the same triangle: colours to six digits, `vn`
/// and `vt` per corner, vertices in another order.
const OBJ_TRIANGLE: &str = "v 1 0 0 1 0 0\nv 0 0 0 0.039216 0.078431 0.117647\n\
    v 0 1 0 0 0 1\nvt 1 0\nvt 0 0\nvt 0 1\nvn 0 0 1\nf 2/2/1 1/1/1 3/3/1\n";

#[test]
fn normals_colours_and_texcoords_compare_across_formats() {
    let (a, b) = (doc("a.ply", PLY_TRIANGLE), doc("b.obj", OBJ_TRIANGLE));
    let r = canon::diff_documents(&a, &b, &DiffOptions::default());
    assert!(r.same, "{r:?}");
    // Off by more than a uchar step: a difference, named by meaning.
    let off = OBJ_TRIANGLE.replace("0.039216", "0.05");
    let r = canon::diff_documents(&a, &doc("c.obj", &off), &DiffOptions::default());
    assert_eq!(r.property_differences.len(), 1, "{r:?}");
    assert!(
        r.property_differences[0].starts_with("vertex property `color`"),
        "{r:?}"
    );
    // What only one side has is still reported.
    let plain = "v 1 0 0\nv 0 0 0\nv 0 1 0\nf 2 1 3\n";
    let r = canon::diff_documents(&a, &doc("d.obj", plain), &DiffOptions::default());
    assert_eq!(
        r.properties_only_in_a,
        [
            "vertex property `normal` (xyz)",
            "vertex property `color` (rgb)",
            "vertex property `texcoord` (uv)"
        ]
    );
}

/// A seam: OBJ texture coordinates that differ between the corners of a
/// vertex are compared per corner with the other side's per-vertex ones
/// spread to its corners.
#[test]
fn per_corner_values_are_compared_with_per_vertex_ones_corner_by_corner() {
    let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    let seam =
        format!("{quad}vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 9 9\nf 1/1 2/2 3/3\nf 1/5 3/3 4/4\n");
    let same = format!("{quad}vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    let (a, b) = (doc("seam.obj", &seam), doc("same.obj", &same));
    let r = canon::diff_documents(&a, &b, &DiffOptions::default());
    assert_eq!(r.property_differences.len(), 1, "{r:?}");
    assert!(
        r.property_differences[0].starts_with("corner property `texcoord`: 1 values differ"),
        "{r:?}"
    );
}

/// Normals another tool printed with six digits: `diff --tol` compares
/// them within the tolerance (exit 0), and names them beyond it (exit 1),
/// as it does positions.
#[test]
fn tol_compares_normals_within_it_and_names_them_beyond_it() {
    let dir = tempfile::tempdir().unwrap();
    let triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    let exact = format!(
        "{triangle}vn 0.5773502691896258 0.5773502691896258 0.5773502691896258\nf 1//1 2//1 3//1\n"
    );
    let six = format!("{triangle}vn 0.577350 0.577350 0.577350\nf 1//1 2//1 3//1\n");
    let (a, b) = (dir.path().join("a.obj"), dir.path().join("b.obj"));
    std::fs::write(&a, exact).unwrap();
    std::fs::write(&b, six).unwrap();
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());
    let o = chimesh(&["diff", a, b, "--tol", "1e-6"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stdout(&o));
    for tol in ["0", "1e-7"] {
        let o = chimesh(&["diff", a, b, "--tol", tol]);
        assert_eq!(o.status.code(), Some(1), "{}", common::stdout(&o));
        let out = common::stdout(&o);
        assert!(
            out.contains("vertex property `normal`: 3 values differ"),
            "{out}"
        );
    }
}
