//! `chimesh convert` and `chimesh check` as a user runs them.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/io")
        .join(name)
}

/// Runs chimesh in the fixture directory so messages name files relatively.
fn chimesh(args: &[&str]) -> Output {
    common::chimesh_in(&fixture(""), args)
}

fn chimesh_ok(args: &[&str]) -> Output {
    common::chimesh_ok_in(&fixture(""), args)
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn outcome(out: &Output) -> String {
    format!(
        "exit {}\n--- stdout\n{}--- stderr\n{}",
        out.status.code().unwrap(),
        text(&out.stdout),
        text(&out.stderr)
    )
}

fn temp_out(dir: &tempfile::TempDir, name: &str) -> String {
    dir.path().join(name).display().to_string()
}

#[test]
fn convert_names_what_obj_cannot_hold() {
    let dir = tempfile::tempdir().unwrap();
    let out = chimesh(&[
        "convert",
        "cube-quads-colors.ply",
        &temp_out(&dir, "cube.obj"),
    ]);
    insta::assert_snapshot!(outcome(&out));
    let obj = std::fs::read_to_string(dir.path().join("cube.obj")).unwrap();
    assert_eq!(obj.lines().filter(|l| l.starts_with("f ")).count(), 6);
    assert!(
        obj.contains("\nv 0.0 1.0 0.0 0.0392156862745098 0.0784313725490196 0.11764705882352941\n"),
        "{obj}"
    );
}

#[test]
fn ply_output_defaults_to_binary_little_endian_and_to_ply_means_ascii() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[&str], &[u8]); 3] = [
        ("a.ply", &[], b"ply\nformat binary_little_endian 1.0\n"),
        ("b.ply", &["--to", "ply"], b"ply\nformat ascii 1.0\n"),
        (
            "c.dat",
            &["--to", "ply-be"],
            b"ply\nformat binary_big_endian 1.0\n",
        ),
    ];
    for (name, to, header) in cases {
        let out = temp_out(&dir, name);
        chimesh_ok(&[&["convert", "uv-seam-cube.obj", &out][..], to].concat());
        let bytes = std::fs::read(dir.path().join(name)).unwrap();
        assert!(bytes.starts_with(header), "{name}");
    }
}

#[test]
fn triangulate_splits_polygons_and_keeps_face_properties() {
    let dir = tempfile::tempdir().unwrap();
    let out = temp_out(&dir, "tri.ply");
    let run = chimesh(&[
        "convert",
        "mixed-polygons.ply",
        &out,
        "--to",
        "ply",
        "--triangulate",
    ]);
    assert!(run.status.success(), "{}", outcome(&run));
    insta::assert_snapshot!(std::fs::read_to_string(&out).unwrap());
}

#[test]
fn an_out_of_range_index_stops_convert_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = chimesh(&[
        "convert",
        "index-out-of-range.ply",
        &temp_out(&dir, "x.obj"),
    ]);
    insta::assert_snapshot!(outcome(&out));
    assert!(!dir.path().join("x.obj").exists());
}

#[test]
fn a_failed_conversion_keeps_the_previous_output() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("keep.obj");
    std::fs::write(&target, "previous").unwrap();
    let out = chimesh(&[
        "convert",
        "err-truncated-binary-body.ply",
        &target.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "previous");
}

#[test]
fn convert_refuses_unknown_target_formats() {
    let out = chimesh(&["convert", "cube-quads-colors.ply", "/tmp/x.stl"]);
    insta::assert_snapshot!(outcome(&out));
    let out = chimesh(&[
        "convert",
        "cube-quads-colors.ply",
        "/tmp/x.ply",
        "--to",
        "stl",
    ]);
    insta::assert_snapshot!(outcome(&out));
}

#[test]
fn check_a_clean_mesh_exits_0() {
    let out = chimesh(&["check", "binary-le-cube.ply"]);
    insta::assert_snapshot!(outcome(&out));
}

#[test]
fn check_lists_problems_and_exits_1() {
    insta::assert_snapshot!(
        "out_of_range",
        outcome(&chimesh(&["check", "index-out-of-range.ply"]))
    );
    insta::assert_snapshot!(
        "unreferenced",
        outcome(&chimesh(&["check", "point-cloud-no-faces.ply"]))
    );
    insta::assert_snapshot!(
        "inconsistent",
        outcome(&chimesh(&["check", "corner-forms.obj"]))
    );
}

#[test]
fn check_warns_about_a_missing_material_library() {
    insta::assert_snapshot!(outcome(&chimesh(&[
        "check",
        "polygons-lines-groups-materials.obj"
    ])));
}

#[test]
fn check_an_unreadable_file_exits_2() {
    insta::assert_snapshot!(
        "truncated",
        outcome(&chimesh(&["check", "err-truncated-binary-body.ply"]))
    );
    insta::assert_snapshot!("missing", outcome(&chimesh(&["check", "no-such-file.ply"])));
}

/// Writes `bytes` as `name` in a fresh directory and runs chimesh there.
fn chimesh_on(name: &str, bytes: &[u8], args: &[&str]) -> (tempfile::TempDir, Output) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join(name), bytes).unwrap();
    let out = common::chimesh_in(dir.path(), args);
    (dir, out)
}

/// Vertices 0..3 and faces (0 1 2) and (0 1 9), in ascii or little-endian binary.
fn ply_with_bad_face(binary: bool) -> Vec<u8> {
    let format = if binary {
        "binary_little_endian"
    } else {
        "ascii"
    };
    let mut b = format!(
        "ply\nformat {format} 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
         property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
    )
    .into_bytes();
    let faces: [[i32; 3]; 2] = [[0, 1, 2], [0, 1, 9]];
    if binary {
        (0..9).for_each(|i| b.extend((i as f32).to_le_bytes()));
        for f in faces {
            b.push(3);
            f.iter().for_each(|v| b.extend(v.to_le_bytes()));
        }
    } else {
        b.extend(b"0 0 0\n\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 9\n");
    }
    b
}

#[test]
fn an_out_of_range_index_is_placed_at_its_line_or_byte() {
    let cases: [(&str, Vec<u8>, &str); 3] = [
        (
            "a.ply",
            ply_with_bad_face(false),
            "a.ply: line 15: face 1 corner 2",
        ),
        // Header 169 bytes, 36 of positions, one 13-byte face.
        (
            "b.ply",
            ply_with_bad_face(true),
            "b.ply: byte 218: face 1 corner 2",
        ),
        (
            "c.obj",
            b"v 0 0 0\nv 1 0 0\n# c\nv 0 1 0\nf 1 2 3\n\nf 1 2 \\\n 10\n".to_vec(),
            "c.obj: line 7: face 1 corner 2",
        ),
    ];
    for (name, bytes, expected) in cases {
        let (dir, out) = chimesh_on(name, &bytes, &["convert", name, "out.obj"]);
        assert_eq!(out.status.code(), Some(2), "{}", outcome(&out));
        assert!(text(&out.stderr).contains(expected), "{}", outcome(&out));
        assert!(!dir.path().join("out.obj").exists());
        let check = common::chimesh_in(dir.path(), &["check", name]);
        let place = expected.split(": face").next().unwrap().replace(": ", " ");
        assert!(text(&check.stdout).contains(&place), "{}", outcome(&check));
    }
}

#[test]
fn a_face_without_vertices_is_placed_at_its_line() {
    let ply = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                property float z\nelement face 2\nproperty list uchar int vertex_indices\n\
                end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n";
    let (_dir, out) = chimesh_on("e.ply", ply, &["info", "e.ply"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("e.ply: line 14: face 1 has no vertices"),
        "{}",
        outcome(&out)
    );
}

#[test]
fn convert_writes_into_a_pipe_behind_dev_stdout() {
    // `output()` gives the child a pipe for stdout: it must be written
    // into, not replaced by a renamed temporary file.
    let out = chimesh_ok(&["convert", "uv-seam-cube.obj", "/dev/stdout", "--to", "obj"]);
    let obj = text(&out.stdout);
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("f ")).count(),
        6,
        "{obj}"
    );
    let back =
        chimesh::io::read_bytes(obj.as_bytes(), "stdout.obj", Some(chimesh::io::Format::Obj));
    assert!(back.is_ok(), "{back:?}");
}

#[test]
fn check_dev_zero_stops_at_once_naming_what_was_expected() {
    let start = std::time::Instant::now();
    let out = chimesh(&["check", "/dev/zero"]);
    assert!(start.elapsed() < std::time::Duration::from_secs(20));
    assert_eq!(out.status.code(), Some(2), "{}", outcome(&out));
    assert_eq!(
        text(&out.stderr),
        "chimesh: /dev/zero: not a PLY or OBJ file (no `ply` magic line and no .ply/.obj extension)\n"
    );
}

#[test]
fn split_vertices_keeps_flat_normals_and_seams_in_ply() {
    let dir = tempfile::tempdir().unwrap();
    let plain = temp_out(&dir, "plain.ply");
    let out = chimesh_ok(&["convert", "flat-shaded-uv-seam.obj", &plain]);
    assert_eq!(
        text(&out.stderr),
        "dropped: per-corner normals (`vn`): 2 corners disagree with another corner of their vertex, \
         and PLY holds one normal per vertex (use --split-vertices to keep them by splitting 2 vertices)\n"
    );
    let split = temp_out(&dir, "split.ply");
    let out = chimesh_ok(&[
        "convert",
        "flat-shaded-uv-seam.obj",
        &split,
        "--split-vertices",
    ]);
    assert_eq!(text(&out.stderr), "");
    let obj = chimesh::io::read(&fixture("flat-shaded-uv-seam.obj")).unwrap();
    let ply = chimesh::io::read(Path::new(&split)).unwrap();
    // Vertices in order, each followed by its copies in first-use order.
    let faces: Vec<Vec<u32>> = ply.faces.iter().map(<[u32]>::to_vec).collect();
    assert_eq!(faces, [[0, 2, 3], [1, 4, 5]]);
    assert_eq!(ply.positions.len(), 6);
    // Every corner keeps the normal and texture coordinate it had.
    let vertex = ply.ply.element("vertex").unwrap();
    let col = |name: &str| match &vertex.property(name).unwrap().data {
        chimesh::io::ply::PropertyData::Scalar(c) => c.clone(),
        other => panic!("{other:?}"),
    };
    let (nx, u) = (col("nx"), col("texture_u"));
    for (c, &v) in ply.faces.indices().iter().enumerate() {
        let n = obj.obj.normals[obj.obj.corner_normals[c] as usize];
        let t = obj.obj.texcoords[obj.obj.corner_texcoords[c] as usize];
        assert_eq!(nx.get_f64(v as usize), n.x, "corner {c}");
        assert_eq!(u.get_f64(v as usize) as f32, t.uvw[0] as f32, "corner {c}");
        assert_eq!(
            ply.positions[v as usize],
            obj.positions[obj.faces.indices()[c] as usize]
        );
    }
    // OBJ holds both per corner: the flag changes nothing there.
    let a = temp_out(&dir, "a.obj");
    let b = temp_out(&dir, "b.obj");
    chimesh_ok(&["convert", "flat-shaded-uv-seam.obj", &a]);
    chimesh_ok(&["convert", "flat-shaded-uv-seam.obj", &b, "--split-vertices"]);
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn a_ply_texture_file_becomes_an_obj_material_library_beside_the_obj() {
    let dir = tempfile::tempdir().unwrap();
    let obj = temp_out(&dir, "t.obj");
    let out = chimesh_ok(&["convert", "texture-file.ply", &obj]);
    let mtl = temp_out(&dir, "t.mtl");
    assert_eq!(text(&out.stderr), format!("wrote {mtl}\n"));
    assert_eq!(
        std::fs::read_to_string(&mtl).unwrap(),
        "newmtl material_0\nmap_Kd checker.png\n"
    );
    let written = std::fs::read_to_string(&obj).unwrap();
    assert!(
        written
            .starts_with("# TextureFile checker.png\n# obj_info scanned by hand\nmtllib t.mtl\n"),
        "{written}"
    );
    assert_eq!(
        written.matches("usemtl material_0\n").count(),
        1,
        "{written}"
    );
    // Nothing else is beside it (the .mtl went through a renamed temp file).
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}
