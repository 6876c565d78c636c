//! `chimesh convert` and `chimesh check` as a user runs them.

use std::path::{Path, PathBuf};
use std::process::Output;

use chimesh::io::attributes::Semantic;

use crate::common;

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
    // Both are refused before anything is read or written.
    let out = chimesh(&["convert", "cube-quads-colors.ply", "/tmp/x.stp"]);
    insta::assert_snapshot!(outcome(&out));
    let out = chimesh(&[
        "convert",
        "cube-quads-colors.ply",
        "/tmp/x.ply",
        "--to",
        "stp",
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
    // A vertex no face uses is a problem in a mesh with faces.
    let stray = b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n\
                  property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
                  end_header\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n3 0 1 2\n";
    let (_dir, out) = chimesh_on("stray-vertex.ply", stray, &["check", "stray-vertex.ply"]);
    insta::assert_snapshot!("unreferenced", outcome(&out));
    insta::assert_snapshot!(
        "inconsistent",
        outcome(&chimesh(&["check", "corner-forms.obj"]))
    );
}

/// No faces at all is a point cloud, not a mesh of unreferenced vertices.
#[test]
fn check_a_point_cloud_exits_0() {
    let out = chimesh(&["check", "point-cloud-no-faces.ply"]);
    insta::assert_snapshot!("point_cloud", outcome(&out));
    let info = chimesh_ok(&["info", "point-cloud-no-faces.ply"]);
    assert!(
        text(&info.stdout).contains("surface                 point cloud (2 vertices, no faces)"),
        "{}",
        outcome(&info)
    );
}

/// Strips are faces to every command: check and info see the triangles,
/// convert writes them as faces and says so (not under `dropped:`).
#[test]
fn tristrips_are_faces_to_every_command() {
    let out = chimesh(&["check", "tristrips-binary-le.ply"]);
    assert_eq!(out.status.code(), Some(0), "{}", outcome(&out));
    assert!(text(&out.stdout).contains("12 vertices, 12 faces, 36 corners"));
    let info = chimesh_ok(&["info", "tristrips-degenerate.ply"]);
    assert!(text(&info.stdout).contains("surface                 disk"));
    let dir = tempfile::tempdir().unwrap();
    let out = chimesh_ok(&[
        "convert",
        "tristrips-and-faces.ply",
        &temp_out(&dir, "faces.ply"),
    ]);
    insta::assert_snapshot!(outcome(&out));
    let check = chimesh(&["check", "tristrips-index-out-of-range.ply"]);
    assert_eq!(check.status.code(), Some(1));
    assert!(
        text(&check.stdout).contains("the first at tristrips-index-out-of-range.ply line 14"),
        "{}",
        outcome(&check)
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
        "chimesh: /dev/zero: not a PLY, OBJ or OFF file (no `ply` magic line, no OFF header keyword and no .ply/.obj/.off extension)\n"
    );
}

// ------------------------------------------------------- streams and gzip

/// Runs chimesh in the fixture directory with `input` written into a pipe
/// on its standard input, and its output read from pipes.
fn chimesh_piped(args: &[&str], input: &[u8]) -> Output {
    common::chimesh_piped_in(&fixture(""), args, input)
}

fn fixture_bytes(name: &str) -> Vec<u8> {
    std::fs::read(fixture(name)).unwrap()
}

#[test]
fn check_info_and_canon_read_standard_input_and_name_it() {
    for name in [
        "openmesh-cube-quads.ply",
        "binary-le-cube.ply",
        "uv-seam-cube.obj",
        "gzip-binary-le-cube.ply.gz",
        "gzip-uv-seam-cube.obj.gz",
    ] {
        let bytes = fixture_bytes(name);
        let out = chimesh_piped(&["check", "-"], &bytes);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", outcome(&out));
        assert!(
            text(&out.stdout).starts_with("<stdin>: 8 vertices"),
            "{name}"
        );
        let out = chimesh_piped(&["info", "-"], &bytes);
        assert!(text(&out.stdout).starts_with("file  "), "{}", outcome(&out));
        assert!(text(&out.stdout)
            .lines()
            .next()
            .unwrap()
            .ends_with(" <stdin>"));
        let piped = chimesh_piped(&["canon", "-"], &bytes);
        assert_eq!(piped.status.code(), Some(0), "{name}: {}", outcome(&piped));
        let named = chimesh_ok(&["canon", name]);
        assert_eq!(text(&piped.stdout), text(&named.stdout), "{name}");
    }
}

#[test]
fn from_names_the_format_of_standard_input() {
    let obj = fixture_bytes("uv-seam-cube.obj");
    let out = chimesh_piped(&["canon", "-", "--from", "obj"], &obj);
    assert_eq!(out.status.code(), Some(0), "{}", outcome(&out));
    let out = chimesh_piped(&["check", "-", "--from", "ply"], &obj);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).starts_with("chimesh: <stdin>: line 1: expected `ply`"),
        "{}",
        outcome(&out)
    );
    let out = chimesh_piped(&["check", "-", "--from", "stp"], &obj);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("expected ply, ply-le, ply-be, obj, off, stl or stl-ascii"),
        "{}",
        outcome(&out)
    );
    let out = chimesh_piped(&["check", "-"], b"\x00\x01\x02 binary");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).starts_with("chimesh: <stdin>: not a PLY, OBJ or OFF file"));
}

#[test]
fn convert_pipes_in_and_out() {
    let obj = fixture_bytes("uv-seam-cube.obj");
    let out = chimesh_piped(&["convert", "-", "-", "--to", "ply"], &obj);
    assert_eq!(out.status.code(), Some(0), "{}", outcome(&out));
    assert!(out.stdout.starts_with(b"ply\nformat ascii 1.0\n"));
    // What came out goes back in and holds the same mesh.
    let dir = tempfile::tempdir().unwrap();
    let back = temp_out(&dir, "back.obj");
    let again = chimesh_piped(&["convert", "-", &back, "--from", "ply"], &out.stdout);
    assert_eq!(again.status.code(), Some(0), "{}", outcome(&again));
    chimesh_ok(&["diff", "uv-seam-cube.obj", &back]);
    let gz = chimesh_piped(&["convert", "-", "-", "--to", "ply-le.gz"], &obj);
    assert!(gz.stdout.starts_with(&[0x1f, 0x8b]), "{}", outcome(&gz));
    let check = chimesh_piped(&["check", "-"], &gz.stdout);
    assert_eq!(check.status.code(), Some(0), "{}", outcome(&check));
}

#[test]
fn convert_to_standard_output_needs_to() {
    let out = chimesh_piped(&["convert", "-", "-", "--to", "obj.gz"], b"");
    assert_eq!(out.status.code(), Some(2), "an empty stdin is an error");
    assert_eq!(text(&out.stderr), "chimesh: <stdin>: the file is empty\n");
    assert!(out.stdout.is_empty());
    let out = chimesh(&["convert", "uv-seam-cube.obj", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        text(&out.stderr),
        "chimesh: writing to standard output (`-`) needs --to FORMAT\n"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn gz_files_are_written_and_read_by_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let gz = temp_out(&dir, "b.ply.gz");
    chimesh_ok(&["convert", "cube-quads-colors.ply", &gz]);
    let bytes = std::fs::read(&gz).unwrap();
    assert!(bytes.starts_with(&[0x1f, 0x8b]));
    chimesh_ok(&["convert", "cube-quads-colors.ply", &gz]);
    assert_eq!(std::fs::read(&gz).unwrap(), bytes, "the same bytes twice");
    let out = chimesh(&["diff", "cube-quads-colors.ply", &gz]);
    assert_eq!(out.status.code(), Some(0), "{}", outcome(&out));
    chimesh_ok(&["check", &gz]);
    chimesh_ok(&["info", &gz]);
    chimesh_ok(&["canon", &gz]);
    let svg = temp_out(&dir, "b.svg");
    chimesh_ok(&["view", &gz, "-o", &svg]);
    let obj = temp_out(&dir, "c.obj.gz");
    chimesh_ok(&["convert", "uv-seam-cube.obj", &obj]);
    chimesh_ok(&["diff", "uv-seam-cube.obj", &obj]);
}

#[test]
fn view_draws_standard_input_onto_standard_output() {
    let out = chimesh_piped(
        &["view", "-", "-o", "-"],
        &fixture_bytes("gzip-uv-seam-cube.obj.gz"),
    );
    assert_eq!(out.status.code(), Some(0), "{}", outcome(&out));
    assert!(text(&out.stdout).starts_with("<svg") || text(&out.stdout).starts_with("<?xml"));
    assert!(
        text(&out.stdout).trim_end().ends_with("</svg>"),
        "{}",
        outcome(&out)
    );
}

#[test]
fn diff_takes_standard_input_on_one_side_only() {
    let ply = fixture_bytes("openmesh-cube-quads.ply");
    let out = chimesh_piped(&["diff", "-", "openmesh-cube-quads.ply"], &ply);
    assert_eq!(out.status.code(), Some(0), "{}", outcome(&out));
    let out = chimesh_piped(&["diff", "-", "-"], &ply);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("only one side"),
        "{}",
        outcome(&out)
    );
}

#[test]
fn a_truncated_gz_is_an_error_naming_the_file_and_the_byte() {
    let out = chimesh(&["check", "err-truncated-gzip.ply.gz"]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        text(&out.stderr),
        "chimesh: err-truncated-gzip.ply.gz: byte 136 of the gzip data: corrupt or truncated: \
         incomplete deflate stream\n"
    );
    let out = chimesh_piped(&["canon", "-"], &fixture_bytes("err-truncated-gzip.ply.gz"));
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).starts_with("chimesh: <stdin>: byte 136 of the gzip data"));
}

/// The fixture written as `name` (a `.gz` one) into `dir` by the library.
fn gzip_copy(dir: &tempfile::TempDir, name: &str, fixture_name: &str) -> String {
    let out = temp_out(dir, name);
    let doc = chimesh::io::read(&fixture(fixture_name)).unwrap();
    let format = chimesh::io::Format::from_path(Path::new(name)).unwrap();
    chimesh::io::write(Path::new(&out), &doc, format).unwrap();
    out
}

#[test]
fn a_bad_index_in_a_gz_file_is_placed_in_the_decompressed_text() {
    let dir = tempfile::tempdir().unwrap();
    let gz = temp_out(&dir, "bad.ply.gz");
    // The writers refuse a bad index, so the fixture's own text is gzipped.
    let mut gzipped = Vec::new();
    {
        use std::io::Write;
        let mut e = flate2::write::GzEncoder::new(&mut gzipped, flate2::Compression::default());
        e.write_all(&fixture_bytes("index-out-of-range.ply"))
            .unwrap();
        e.finish().unwrap();
    }
    std::fs::write(&gz, &gzipped).unwrap();
    let out = chimesh(&["check", &gz]);
    assert_eq!(out.status.code(), Some(1), "{}", outcome(&out));
    assert!(
        text(&out.stdout).contains(&format!("the first at {gz} line 19")),
        "{}",
        outcome(&out)
    );
    // Standard input cannot be read again: the count, without a place.
    let out = chimesh_piped(&["check", "-"], &gzipped);
    assert!(
        text(&out.stdout).contains("(f1 corner 2 -> v8)\n"),
        "{}",
        outcome(&out)
    );
}

#[test]
fn the_material_library_of_an_obj_gz_is_looked_for_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    let gz = gzip_copy(&dir, "scene.obj.gz", "polygons-lines-groups-materials.obj");
    let out = chimesh(&["check", &gz]);
    assert!(
        text(&out.stderr)
            .contains("material library not found; material names are kept (`missing.mtl`)"),
        "{}",
        outcome(&out)
    );
    std::fs::write(dir.path().join("missing.mtl"), b"newmtl red\n").unwrap();
    let out = chimesh(&["check", &gz]);
    assert!(
        !text(&out.stderr).contains("material library"),
        "{}",
        outcome(&out)
    );
}

#[test]
fn quirks_warn_once_per_kind_and_strict_refuses_them_on_every_reading_command() {
    let name = "quirk-unknown-statements.obj";
    let warning =
        "chimesh: warning: quirk-unknown-statements.obj: line 4: skipped 5 unknown statements (`t`, `vw`, `$`)\n";
    let dir = tempfile::tempdir().unwrap();
    let out = temp_out(&dir, "out.ply");
    let commands: [&[&str]; 5] = [
        &["check", name],
        &["info", name],
        &["convert", name, &out],
        &["canon", name],
        &["diff", name, name],
    ];
    for args in commands {
        let lenient = chimesh(args);
        assert_eq!(
            lenient.status.code(),
            Some(0),
            "{args:?}: {}",
            outcome(&lenient)
        );
        assert!(
            text(&lenient.stderr).starts_with(warning),
            "{args:?}: {}",
            outcome(&lenient)
        );
        let strict = chimesh(&[args, &["--strict"]].concat());
        assert_eq!(
            strict.status.code(),
            Some(2),
            "{args:?}: {}",
            outcome(&strict)
        );
        assert!(
            text(&strict.stderr).contains("line 4: expected an OBJ statement"),
            "{args:?}: {}",
            outcome(&strict)
        );
    }
}

#[test]
fn json_reports_list_the_warnings_after_their_own_keys() {
    let out = chimesh_ok(&["info", "--json", "quirk-short-faces.obj"]);
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let keys: Vec<&String> = json.as_object().unwrap().keys().collect();
    assert_eq!(keys.last().map(|k| k.as_str()), Some("warnings"));
    assert_eq!(
        json["warnings"],
        serde_json::json!([{
            "kind": "short-face",
            "file": "quirk-short-faces.obj",
            "line": 4,
            "count": 2,
            "message": "quirk-short-faces.obj: line 4: skipped 2 faces with fewer than three corners"
        }])
    );
    let clean = chimesh_ok(&["info", "--json", "corner-forms.obj"]);
    let json: serde_json::Value = serde_json::from_slice(&clean.stdout).unwrap();
    assert_eq!(json["warnings"], serde_json::json!([]));
    let diff = chimesh(&[
        "diff",
        "--json",
        "quirk-short-faces.obj",
        "quirk-unknown-statements.obj",
    ]);
    let json: serde_json::Value = serde_json::from_slice(&diff.stdout).unwrap();
    let kinds: Vec<&str> = json["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["short-face", "unknown-statement"]);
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
    let vertex = ply.attributes.element("vertex").unwrap();
    let col = |name: &str| match &vertex.property(name).unwrap().data {
        chimesh::io::attributes::PropertyData::Scalar(c) => c.clone(),
        other => panic!("{other:?}"),
    };
    let (nx, u) = (col("nx"), col("texture_u"));
    for (c, &v) in ply.faces.indices().iter().enumerate() {
        let value = |s: Semantic| {
            let p = obj.attributes.corner(s).unwrap();
            p.value(p.index[c], 0).unwrap()
        };
        let (n, t) = (value(Semantic::Normal), value(Semantic::Texcoord));
        // `-0.4472136` is an f32's shortest digits: the normal is a PLY float.
        assert_eq!(nx.get_f64(v as usize), f64::from(n as f32), "corner {c}");
        assert_eq!(u.get_f64(v as usize) as f32, t as f32, "corner {c}");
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
