//! STL wired into chimesh (issue #15): `io::read`/`io::write` and every
//! command on `.stl`, `.stl.gz` and standard input; `--no-weld`,
//! `--strict`; round trips STL ↔ PLY ↔ OBJ ↔ OFF; the peers' OFF files.

use std::path::Path;

use chimesh::io::attributes::{Attributes, Column, Semantic};
use chimesh::io::stl::{self, StlMesh};
use chimesh::io::{self, Document, Format, ReadOptions};
use proptest::prelude::*;

use crate::common;

use common::{io_fixture as fixture, read_io_fixture as read};

fn chimesh(args: &[&str]) -> std::process::Output {
    common::chimesh_in(&fixture(""), args)
}

fn ok(args: &[&str]) -> std::process::Output {
    common::chimesh_ok_in(&fixture(""), args)
}

/// `faces   N` and `vertices   N` as `info` prints them.
fn info_counts(out: &std::process::Output) -> (usize, usize) {
    let text = common::stdout(out);
    let count = |key: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("no {key} in {text}"))
    };
    (count("vertices "), count("faces "))
}

#[test]
fn stl_documents_hold_welded_positions_normals_and_colours() {
    let cube = read("stl-ascii-cube.stl");
    assert_eq!((cube.positions.len(), cube.faces.len()), (8, 12));
    let a = Attributes::of(&cube.attributes);
    let normals = &a.face(Semantic::Normal).expect("facet normals").channels;
    let bytes = std::fs::read(fixture("stl-ascii-cube.stl")).unwrap();
    let data = stl::read(&bytes, "c.stl", &ReadOptions::default()).unwrap();
    let axis = |k: usize| Column::F32(data.normals.iter().map(|n| n[k]).collect());
    assert_eq!(*normals, [axis(0), axis(1), axis(2)]);
    assert!(a.vertex.is_empty() && a.extras.is_empty(), "{a:?}");
    // One named solid: a face group.
    assert_eq!(cube.groups.names, ["cube"]);
    assert!(cube.comments.is_empty(), "{:?}", cube.comments);

    let viscam = read("stl-binary-colours-viscam.stl");
    let a = Attributes::of(&viscam.attributes);
    let colour = &a.face(Semantic::Color).expect("colours").channels;
    // Four facets have no colour (bit 15 clear): alpha 0 says so.
    assert_eq!(colour.len(), 4);
    let Column::U8(alpha) = &colour[3] else {
        panic!("alpha is {:?}", colour[3])
    };
    assert_eq!(alpha.iter().filter(|&&x| x == 0).count(), 4);
    assert_eq!(a.extras, ["face property `stl_attribute` (ushort)"]);

    let materialise = read("stl-binary-colours-materialise.stl");
    let a = Attributes::of(&materialise.attributes);
    assert_eq!(a.face(Semantic::Color).unwrap().channels.len(), 3);

    let multi = read("stl-multi-solid.stl");
    assert_eq!(multi.groups.names, ["unit cube", "tetra hedron"]);
    let mut expected = vec![0; 12];
    expected.extend([1; 4]);
    assert_eq!(multi.groups.of_face, expected);
}

/// The names and facet ranges of an ASCII STL's solids.
fn solids_of(bytes: &[u8]) -> Vec<(String, std::ops::Range<u32>)> {
    let data = stl::read(bytes, "s.stl", &ReadOptions::default()).unwrap();
    data.solids
        .iter()
        .map(|s| (s.name.clone(), s.facets.clone()))
        .collect()
}

/// `canon`'s group column (sorted: canon orders faces by their corners),
/// after checking that the text declares it.
fn canon_groups(doc: &Document) -> Vec<String> {
    let text = chimesh::canon::document_text(doc, chimesh::canon::DEFAULT_PRECISION);
    assert!(text.contains("group (name)"), "{text}");
    let table = chimesh::canon::MeshTable::from_document(doc);
    let column = table.face_columns.iter().find(|c| c.name == "group");
    let mut groups = column.expect("a group column").values.clone();
    groups.sort();
    groups
}

#[test]
fn stl_solids_and_obj_groups_are_one_face_group() {
    // STL -> OBJ: a `g` per solid, read back as the same groups.
    let multi = read("stl-multi-solid.stl");
    let (obj, report) = io::to_bytes(&multi, Format::Obj).unwrap();
    let text = String::from_utf8(obj.clone()).unwrap();
    assert!(
        text.contains("\ng unit cube\n") && text.contains("\ng tetra hedron\n"),
        "{text}"
    );
    assert!(
        report.dropped.iter().all(|d| !d.contains("group")),
        "{report:?}"
    );
    let back = io::read_bytes(&obj, "multi.obj", Some(Format::Obj)).unwrap();
    assert_eq!(*io::FaceGroups::of(&back), multi.groups);
    // canon shows the groups alike, whichever format named them.
    assert_eq!(canon_groups(&back), canon_groups(&multi));
    // OBJ -> ASCII STL: the same solids again.
    let (ascii, _) = io::to_bytes(&back, Format::StlAscii).unwrap();
    let original = std::fs::read(fixture("stl-multi-solid.stl")).unwrap();
    assert_eq!(solids_of(&ascii), solids_of(&original));
    // Binary STL has no names: the report says so.
    let (_, report) = io::to_bytes(&multi, Format::Stl).unwrap();
    assert!(
        report.dropped.contains(
            &"2 face groups (`unit cube`, `tetra hedron`): binary STL has no solid names; --to stl-ascii keeps them"
                .to_string()
        ),
        "{report:?}"
    );
    // PLY has no groups either.
    let (_, report) = io::to_bytes(&multi, Format::PlyBinaryLe).unwrap();
    assert!(
        report
            .dropped
            .iter()
            .any(|d| d.starts_with("2 face groups")),
        "{report:?}"
    );
}

#[test]
fn obj_groups_become_one_solid_each() {
    // The quad base triangulates to two facets, both in `base`.
    let doc = read("obj-groups-pyramid.obj");
    let (ascii, report) = io::to_bytes(&doc, Format::StlAscii).unwrap();
    assert_eq!(
        solids_of(&ascii),
        [("base".to_string(), 0..2), ("four sides".to_string(), 2..6)]
    );
    assert!(report.dropped.is_empty(), "{report:?}");
    let text = String::from_utf8(ascii).unwrap();
    assert!(text.contains("endsolid four sides\n"), "{text}");
    // Read back, the STL's groups are the OBJ's.
    let stl = io::read_bytes(text.as_bytes(), "p.stl", Some(Format::StlAscii)).unwrap();
    assert_eq!(stl.groups.names, ["base", "four sides"]);
    assert_eq!(canon_groups(&stl), {
        let mut g = vec!["base".to_string(); 2];
        g.extend(vec!["four sides".to_string(); 4]);
        g
    });
}

#[test]
fn no_weld_keeps_three_vertices_per_facet() {
    for name in ["stl-ascii-cube.stl", "stl-binary-header-solid.stl"] {
        assert_eq!(info_counts(&ok(&["info", name])), (8, 12), "{name}");
        assert_eq!(
            info_counts(&ok(&["info", "--no-weld", name])),
            (36, 12),
            "{name}"
        );
    }
    let soup = io::read_with(
        &fixture("peers/openmesh-torus-binary.stl"),
        &ReadOptions::default().no_weld(true),
    )
    .unwrap();
    assert_eq!(soup.positions.len(), 3 * soup.faces.len());
    assert_eq!(soup.faces.len(), 192);
}

#[test]
fn strict_refuses_a_non_finite_coordinate_at_its_line() {
    let out = chimesh(&["check", "quirk-stl-nan.stl"]);
    assert!(
        common::stderr(&out)
            .contains("quirk-stl-nan.stl: line 6: 1 corner with a NaN or infinite coordinate"),
        "{}",
        common::stderr(&out)
    );
    let out = chimesh(&["check", "--strict", "quirk-stl-nan.stl"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        common::stderr(&out).contains("line 6"),
        "{}",
        common::stderr(&out)
    );
    let out = chimesh(&["info", "--strict", "err-stl-wrong-count.stl"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(common::stderr(&out).contains("err-stl-wrong-count.stl"));
}

#[test]
fn every_command_reads_stl_plain_gzipped_and_piped() {
    let dir = tempfile::tempdir().unwrap();
    let gz = dir.path().join("cube.stl.gz");
    let gz = gz.to_str().unwrap();
    ok(&["convert", "stl-binary-header-solid.stl", gz]);
    for command in ["info", "check", "canon"] {
        for name in ["stl-ascii-cube.stl", "stl-binary-header-solid.stl", gz] {
            ok(&[command, name]);
        }
    }
    // The ASCII and binary cubes hold the same mesh; only the ASCII one
    // names its solid (a face group).
    let out = chimesh(&["diff", "stl-ascii-cube.stl", "stl-binary-header-solid.stl"]);
    assert_eq!(out.status.code(), Some(1), "{}", common::stdout(&out));
    let report = common::stdout(&out);
    assert!(
        report.contains("only in A: face property `group` (name)"),
        "{report}"
    );
    assert_eq!(report.lines().count(), 3, "{report}");
    ok(&["diff", "stl-binary-header-solid.stl", gz]);
    let svg = dir.path().join("v.svg").display().to_string();
    ok(&["view", "stl-ascii-cube.stl", "-o", &svg]);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    // Standard input: ASCII by its first word; binary needs --from stl.
    let ascii = std::fs::read(fixture("stl-ascii-cube.stl")).unwrap();
    let binary = std::fs::read(fixture("stl-binary-header-solid.stl")).unwrap();
    for (args, bytes) in [
        (&["info", "-"][..], &ascii),
        (&["info", "-", "--from", "stl"][..], &ascii),
        (&["info", "-", "--from", "stl"][..], &binary),
        (&["info", "-", "--from", "stl-ascii"][..], &binary),
    ] {
        let out = common::chimesh_piped_in(&fixture(""), args, bytes);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {}",
            common::stderr(&out)
        );
        assert_eq!(info_counts(&out), (8, 12));
    }
}

#[test]
fn a_stream_of_zeros_is_refused_by_its_count_before_it_is_read_on() {
    let out = common::chimesh_piped_in(&fixture(""), &["info", "-", "--from", "stl"], &[0; 4096]);
    assert_eq!(out.status.code(), Some(2));
    let err = common::stderr(&out);
    assert!(
        err.contains("<stdin>: byte 80: expected ASCII STL (`solid`) or a binary facet count"),
        "{err}"
    );
    assert!(err.contains("a count of 0 facets"), "{err}");
}

#[test]
fn format_names_list_stl() {
    let out = chimesh(&["convert", "stl-ascii-cube.stl", "-", "--to", "stp"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        common::stderr(&out).contains("ply, ply-le, ply-be, obj, off, stl or stl-ascii"),
        "{}",
        common::stderr(&out)
    );
    let out = chimesh(&["info", "-", "--from", "stp"]);
    assert!(
        common::stderr(&out).contains("stl or stl-ascii"),
        "{}",
        common::stderr(&out)
    );
    assert_eq!(
        Format::from_path(Path::new("Part.STL.gz")),
        Some(Format::Stl)
    );
    assert_eq!(
        Format::from_name("stl-ascii").map(Format::name),
        Some("stl-ascii")
    );
}

#[test]
fn convert_writes_stl_triangulated_and_names_what_it_drops() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.stl");
    let out = ok(&["convert", "cube-quads-colors.ply", a.to_str().unwrap()]);
    let err = common::stderr(&out);
    assert!(
        err.contains("converted: 6 polygons -> triangles (12 facets in all)"),
        "{err}"
    );
    assert!(err.contains("dropped: vertex colors"), "{err}");
    assert!(err.contains("vertex property `quality` (float)"), "{err}");
    let bytes = std::fs::read(&a).unwrap();
    assert_eq!(bytes.len(), 84 + 50 * 12, "binary by the name");
    assert_eq!(&bytes[..80], &stl::BINARY_HEADER);
    // Deterministic, and the same bytes on standard output.
    ok(&["convert", "cube-quads-colors.ply", a.to_str().unwrap()]);
    assert_eq!(std::fs::read(&a).unwrap(), bytes);
    let out = ok(&["convert", "cube-quads-colors.ply", "-", "--to", "stl"]);
    assert_eq!(out.stdout, bytes);
    let out = ok(&["convert", "cube-quads-colors.ply", "-", "--to", "stl-ascii"]);
    assert!(out.stdout.starts_with(b"solid\n  facet normal"));
    // Computed normals are unit and point out of the cube.
    let data = stl::read(&bytes, "a.stl", &ReadOptions::default()).unwrap();
    for (n, c) in data.normals.iter().zip(data.corners.chunks(3)) {
        let centre: Vec<f32> = (0..3)
            .map(|k| c.iter().map(|p| p[k]).sum::<f32>() / 3.0)
            .collect();
        let len: f32 = n.iter().map(|x| x * x).sum();
        assert!((len - 1.0).abs() < 1e-6, "{n:?}");
        assert!(
            n.iter()
                .zip(&centre)
                .map(|(a, b)| a * (b - 0.5))
                .sum::<f32>()
                > 0.0
        );
    }
    // mesh and surface write STL through the same writer.
    let m = dir.path().join("m.stl");
    ok(&["mesh", "square", "--h", "0.5", "-o", m.to_str().unwrap()]);
    let mesh = io::read(&m).unwrap();
    assert!(!mesh.faces.is_empty() && mesh.faces.iter().all(|f| f.len() == 3));
}

/// STL → PLY → STL gives the records back byte for byte: the facet
/// normals and attribute field are carried as face properties.
#[test]
fn stl_through_ply_comes_back_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "stl-binary-colours-viscam.stl",
        "stl-binary-colours-materialise.stl",
        "peers/openmesh-torus-binary.stl",
        "peers/meshlab-torus-colours-viscam-binary.stl",
    ] {
        let ply = dir.path().join("x.ply");
        let back = dir.path().join("x.stl");
        ok(&["convert", name, ply.to_str().unwrap()]);
        let out = ok(&["convert", ply.to_str().unwrap(), back.to_str().unwrap()]);
        assert!(
            !common::stderr(&out).contains("dropped"),
            "{name}: {}",
            common::stderr(&out)
        );
        let original = std::fs::read(fixture(name)).unwrap();
        let written = std::fs::read(&back).unwrap();
        assert_eq!(written[80..], original[80..], "{name}");
        // A Materialise header goes with the field it explains.
        if name.contains("materialise") {
            assert_eq!(written[..80], original[..80], "{name}");
        }
    }
    // Solid names are face groups: OBJ keeps them (`g`), PLY has no place
    // for them and says so.
    let obj = dir.path().join("m.obj");
    ok(&["convert", "stl-multi-solid.stl", obj.to_str().unwrap()]);
    let out = ok(&["convert", obj.to_str().unwrap(), "-", "--to", "stl-ascii"]);
    let text = common::stdout(&out);
    assert!(
        text.contains("endsolid unit cube\nsolid tetra hedron\n"),
        "{text}"
    );
    let out = ok(&["convert", obj.to_str().unwrap(), "-", "--to", "stl"]);
    // Binary: the OBJ's groups are named with its states.
    assert!(
        common::stderr(&out)
            .contains("OBJ objects, groups, smoothing groups and materials (2 states)"),
        "{}",
        common::stderr(&out)
    );
    let out = ok(&["convert", "stl-multi-solid.stl", "-", "--to", "ply"]);
    assert!(
        common::stderr(&out)
            .contains("2 face groups (`unit cube`, `tetra hedron`): no PLY or OFF form"),
        "{}",
        common::stderr(&out)
    );
}

/// A PLY written by hand (float positions, facet normals as face
/// properties) from the standalone reader and welder holds what `canon`
/// sees in the STL.
#[test]
fn canon_of_a_welded_stl_equals_canon_of_the_same_mesh_as_ply() {
    let name = "peers/openmesh-torus-binary.stl";
    let bytes = std::fs::read(fixture(name)).unwrap();
    let data = stl::read(&bytes, name, &ReadOptions::default()).unwrap();
    let welded = stl::weld(&data.corners).unwrap();
    let mut ply = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         element face {}\nproperty list uchar int vertex_indices\nproperty float nx\nproperty float ny\nproperty float nz\nend_header\n",
        welded.positions.len(),
        welded.triangles.len()
    );
    for p in &welded.positions {
        ply += &format!("{:?} {:?} {:?}\n", p[0], p[1], p[2]);
    }
    for (t, n) in welded.triangles.iter().zip(&data.normals) {
        ply += &format!(
            "3 {} {} {} {:?} {:?} {:?}\n",
            t[0], t[1], t[2], n[0], n[1], n[2]
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("torus.ply");
    std::fs::write(&path, ply).unwrap();
    let a = ok(&["canon", name]).stdout;
    let b = ok(&["canon", path.to_str().unwrap()]).stdout;
    assert!(!a.is_empty());
    assert_eq!(String::from_utf8_lossy(&a), String::from_utf8_lossy(&b));
}

/// The torus's positions, as OpenMesh wrote them (float).
fn torus() -> Document {
    read("openmesh-torus-normals-colors-binary.ply")
}

/// The peers' OFF files hold the torus (96 vertices, 192 triangles) or the
/// cube of six quads, to the digits each writer prints.
#[test]
fn peer_off_files_read_as_the_meshes_they_were_written_from() {
    let expected = torus();
    for name in [
        "openmesh-torus.off",
        "openmesh-torus-colors.off",
        "meshlab-torus-face-colours.off",
        "trimesh-torus.off",
        "meshio-torus.off",
    ] {
        let doc = read(&format!("peers/{name}"));
        assert_eq!((doc.positions.len(), doc.faces.len()), (96, 192), "{name}");
        assert_eq!(doc.faces, expected.faces, "{name}");
        for (p, q) in doc.positions.iter().zip(&expected.positions) {
            // OpenMesh prints six significant digits.
            assert!((*p - *q).abs().max_element() < 1e-5, "{name}: {p} vs {q}");
        }
    }
    // OpenMesh's `OFF BINARY` is little-endian, its faces without a colour
    // count: read so, with a warning; strict reading refuses it.
    let binary = read("peers/openmesh-torus-binary.off");
    assert_eq!(binary.faces, expected.faces);
    assert_eq!(
        binary.positions, expected.positions,
        "float data, bit for bit"
    );
    let kinds: Vec<_> = binary.warnings.iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [chimesh::io::WarningKind::LittleEndianOff]);
    let strict = ReadOptions::default().strict(true);
    assert!(io::read_with(&fixture("peers/openmesh-torus-binary.off"), &strict).is_err());
    for name in ["openmesh-cube-quads.off", "meshlab-cube-quads.off"] {
        let doc = read(&format!("peers/{name}"));
        assert_eq!((doc.positions.len(), doc.faces.len()), (8, 6), "{name}");
        assert!(doc.faces.iter().all(|f| f.len() == 4), "{name}");
    }
}

fn coordinate() -> impl Strategy<Value = f32> {
    // Finite, and not -0.0 (welding keeps the first corner's bits, and
    // -0.0 welds with 0.0).
    prop_oneof![
        any::<f32>().prop_filter("finite, not -0", |x| x.is_finite()
            && x.to_bits() != 1 << 31),
        (-3i8..3).prop_map(f32::from),
    ]
}

prop_compose! {
    /// STL bytes of a random soup with given normals and attributes.
    fn stl_bytes()(facets in 1usize..30)(
        corners in proptest::collection::vec([coordinate(), coordinate(), coordinate()], 3 * facets),
        normals in proptest::collection::vec([coordinate(), coordinate(), coordinate()], facets),
        attributes in proptest::collection::vec(any::<u16>(), facets),
    ) -> Vec<u8> {
        let soup = stl::soup(&corners).unwrap();
        stl::write_binary(&StlMesh {
            normals: Some(&normals),
            attributes: Some(&attributes),
            ..StlMesh::new(&soup.positions, &soup.triangles)
        })
        .unwrap()
    }
}

/// Each facet's corners, as the bits of STL's f32 (text formats write an
/// f32 column as its shortest digits, which read back as another f64).
fn corner_bits(doc: &Document) -> Vec<[u32; 3]> {
    doc.faces
        .iter()
        .flatten()
        .map(|&v| {
            doc.positions[v as usize]
                .to_array()
                .map(|x| (x as f32).to_bits())
        })
        .collect()
}

fn through(doc: &Document, format: Format) -> Document {
    let (bytes, _) = io::to_bytes(doc, format).unwrap();
    io::read_bytes(&bytes, "x", Some(format)).unwrap_or_else(|e| panic!("{format:?}: {e}"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// STL → X → STL: PLY carries everything (the records come back byte
    /// for byte); OBJ and OFF carry the positions and triangles bit for bit.
    #[test]
    fn stl_crosses_every_format_and_comes_back(bytes in stl_bytes()) {
        let doc = io::read_bytes(&bytes, "s.stl", None).unwrap();
        for format in [Format::PlyAscii, Format::PlyBinaryLe, Format::PlyBinaryBe, Format::Obj, Format::Off, Format::StlAscii] {
            let back = through(&doc, format);
            prop_assert_eq!(corner_bits(&back), corner_bits(&doc), "{:?}", format);
            let (again, _) = io::to_bytes(&back, Format::Stl).unwrap();
            let same_records = match format {
                Format::Obj | Format::Off | Format::StlAscii => again[84..].chunks(50).zip(bytes[84..].chunks(50)).all(|(a, b)| a[12..48] == b[12..48]),
                _ => again[80..] == bytes[80..],
            };
            prop_assert!(same_records, "{:?}", format);
        }
    }

    /// X → STL → X for a triangle mesh of float positions in PLY, OBJ and
    /// OFF: the positions and triangles survive bit for bit (welding gives
    /// back vertices numbered in first use, as these are).
    #[test]
    fn triangles_cross_stl_and_come_back(bytes in stl_bytes()) {
        let doc = io::read_bytes(&bytes, "s.stl", None).unwrap();
        for format in [Format::PlyBinaryLe, Format::Obj, Format::Off] {
            let start = through(&doc, format);
            let back = through(&through(&start, Format::Stl), format);
            prop_assert_eq!(&back.faces, &start.faces, "{:?}", format);
            let f64_bits = |d: &Document| d.positions.iter().map(|p| p.to_array().map(f64::to_bits)).collect::<Vec<_>>();
            prop_assert_eq!(f64_bits(&back), f64_bits(&start), "{:?}", format);
        }
    }
}
