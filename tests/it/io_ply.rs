//! PLY reading and writing against the hand-made fixtures in fixtures/io/
//! (see fixtures/io/README.md), with ply-rs-bw as the differential oracle.

use std::io::Write;
use std::path::{Path, PathBuf};

use chimesh::io::attributes::{Column, PropertyData, PropertyKind, Scalar, TypeName};
use chimesh::io::{self, BadCorner, Document, Format, IoError};
use chimesh::mesh::BuildError;
use glam::DVec3;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/io")
        .join(name)
}

fn read(name: &str) -> Document {
    let bytes = std::fs::read(fixture(name)).unwrap();
    io::read_bytes(&bytes, name, Some(Format::PlyAscii)).unwrap_or_else(|e| panic!("{e}"))
}

fn faces(doc: &Document) -> Vec<Vec<u32>> {
    doc.faces.iter().map(<[u32]>::to_vec).collect()
}

fn column<'a>(doc: &'a Document, element: &str, property: &str) -> &'a Column {
    match &doc
        .attributes
        .element(element)
        .unwrap()
        .property(property)
        .unwrap()
        .data
    {
        PropertyData::Scalar(c) => c,
        other => panic!("{element}.{property} is {other:?}"),
    }
}

const CUBE: [[f64; 3]; 8] = [
    [0., 0., 0.],
    [1., 0., 0.],
    [1., 1., 0.],
    [0., 1., 0.],
    [0., 0., 1.],
    [1., 0., 1.],
    [1., 1., 1.],
    [0., 1., 1.],
];
const CUBE_FACES: [[u32; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

fn assert_cube(doc: &Document) {
    let p: Vec<[f64; 3]> = doc.positions.iter().map(|p| p.to_array()).collect();
    assert_eq!(p, CUBE);
    assert_eq!(faces(doc), CUBE_FACES.map(|f| f.to_vec()));
}

const GOOD: &[&str] = &[
    "cube-quads-colors.ply",
    "crlf-line-endings.ply",
    "binary-le-cube.ply",
    "binary-be-cube.ply",
    "type-aliases-int8-to-float64.ply",
    "list-counts-ushort-uint.ply",
    "vertex-index-name.ply",
    "mixed-polygons.ply",
    "custom-elements.ply",
    "point-cloud-no-faces.ply",
    "index-out-of-range.ply",
    "openmesh-torus-normals-colors-binary.ply",
    "openmesh-torus-normals-colors-ascii.ply",
    "openmesh-cube-quads.ply",
    "meshlab-torus-colors-normals-binary.ply",
    "meshlab-torus-colors-normals-ascii.ply",
    "meshlab-cube-quads.ply",
];

#[test]
fn cube_with_colours_keeps_every_property() {
    let doc = read("cube-quads-colors.ply");
    assert_cube(&doc);
    assert_eq!(doc.comments, ["a cube of quads"]);
    assert_eq!(
        column(&doc, "vertex", "red"),
        &Column::U8(vec![255, 0, 0, 10, 1, 4, 7, 10])
    );
    assert_eq!(
        column(&doc, "vertex", "quality"),
        &Column::F32(vec![0.5, 0.25, 1., 2., 3., 4., 5., 6.])
    );
    assert_eq!(
        column(&doc, "face", "flags"),
        &Column::I32(vec![1, 2, 3, 4, 5, 6])
    );
}

#[test]
fn crlf_and_both_binary_encodings_read_the_same_cube() {
    assert_cube(&read("crlf-line-endings.ply"));
    assert_eq!(
        read("crlf-line-endings.ply").comments,
        ["written with CRLF"]
    );
    let (le, be) = (read("binary-le-cube.ply"), read("binary-be-cube.ply"));
    assert_cube(&le);
    assert_eq!(le.positions, be.positions);
    assert_eq!(le.faces, be.faces);
    assert_eq!(
        column(&le, "vertex", "green"),
        &Column::U8(vec![255, 225, 195, 165, 135, 105, 75, 45])
    );
    assert_eq!(
        column(&be, "vertex", "green"),
        column(&le, "vertex", "green")
    );
}

#[test]
fn every_type_and_alias_keeps_its_range_and_spelling() {
    let doc = read("type-aliases-int8-to-float64.ply");
    assert_eq!(doc.positions[0], DVec3::new(0.1, 0.2f32 as f64, 0.3));
    assert_eq!(column(&doc, "vertex", "a"), &Column::I8(vec![-128, 127, 0]));
    assert_eq!(column(&doc, "vertex", "b"), &Column::U8(vec![255, 0, 1]));
    assert_eq!(
        column(&doc, "vertex", "c"),
        &Column::I16(vec![-32768, 32767, 0])
    );
    assert_eq!(column(&doc, "vertex", "d"), &Column::U16(vec![65535, 0, 1]));
    assert_eq!(
        column(&doc, "vertex", "e"),
        &Column::I32(vec![i32::MIN, i32::MAX, 0])
    );
    assert_eq!(
        column(&doc, "vertex", "f"),
        &Column::U32(vec![u32::MAX, 0, 1])
    );
    let y = doc
        .attributes
        .element("vertex")
        .unwrap()
        .property("y")
        .unwrap();
    assert_eq!(
        y.kind,
        PropertyKind::Scalar(TypeName {
            scalar: Scalar::F32,
            alias: true
        })
    );
    let (bytes, _) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    insta::assert_snapshot!(String::from_utf8(bytes).unwrap());
}

#[test]
fn ushort_and_uint_list_counts_are_accepted() {
    let doc = read("list-counts-ushort-uint.ply");
    assert_eq!(faces(&doc), [vec![0, 1, 2], vec![0, 2, 3]]);
    let weights = &doc
        .attributes
        .element("face")
        .unwrap()
        .property("weights")
        .unwrap()
        .data;
    assert_eq!(
        weights,
        &PropertyData::List {
            offsets: vec![0, 2, 2],
            values: Column::F32(vec![0.5, 0.25])
        }
    );
    let (bytes, _) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    insta::assert_snapshot!(String::from_utf8(bytes).unwrap());
}

#[test]
fn files_written_by_openmesh_and_meshlab() {
    // OpenMesh: a 12 x 8 torus grid with float normals and uchar colours.
    let (bin, ascii) = (
        read("openmesh-torus-normals-colors-binary.ply"),
        read("openmesh-torus-normals-colors-ascii.ply"),
    );
    assert_eq!((bin.positions.len(), bin.faces.len()), (96, 192));
    assert_eq!(bin.faces, ascii.faces);
    assert_eq!(bin.positions[0], DVec3::new(3.0, 0.0, 0.0));
    assert_eq!(
        column(&bin, "vertex", "green"),
        column(&ascii, "vertex", "green")
    );
    assert!(matches!(column(&bin, "vertex", "nx"), Column::F32(_)));
    let torus = bin.to_mesh().unwrap();
    assert_eq!(torus.euler_characteristic(), 0);
    assert!(torus.problems().is_clean());
    assert_cube(&read("openmesh-cube-quads.ply"));
    // MeshLab: a 10 x 6 torus with double positions and normals, and its cube triangulated.
    let (bin, ascii) = (
        read("meshlab-torus-colors-normals-binary.ply"),
        read("meshlab-torus-colors-normals-ascii.ply"),
    );
    assert_eq!((bin.positions.len(), bin.faces.len()), (60, 120));
    assert_eq!(bin.faces, ascii.faces);
    // MeshLab's ascii writer prints 16 significant digits, so only nearly equal.
    assert!(bin
        .positions
        .iter()
        .zip(&ascii.positions)
        .all(|(a, b)| (*a - *b).abs().max_element() < 1e-14));
    assert_eq!(bin.comments, ["VCGLIB generated"]);
    assert!(matches!(column(&bin, "vertex", "nx"), Column::F64(_)));
    assert_eq!(bin.to_mesh().unwrap().euler_characteristic(), 0);
    let cube = read("meshlab-cube-quads.ply");
    assert_eq!(
        (
            cube.positions.len(),
            cube.faces.len(),
            cube.faces.n_corners()
        ),
        (8, 12, 36)
    );
    assert_eq!(cube.to_mesh().unwrap().euler_characteristic(), 2);
}

#[test]
fn vertex_index_is_a_face_list_too() {
    assert_eq!(faces(&read("vertex-index-name.ply")), [vec![0, 1, 2]]);
}

#[test]
fn mixed_polygons_and_reordered_coordinates() {
    let doc = read("mixed-polygons.ply");
    assert_eq!(
        faces(&doc),
        [vec![0, 1, 2], vec![0, 2, 3, 4], vec![2, 1, 5, 6, 4]]
    );
    // Properties are declared z, y, x.
    assert_eq!(doc.positions[1], DVec3::new(1., 0., 0.));
    assert_eq!(doc.positions[6], DVec3::new(2., 1.5, 0.));
    let mesh = doc.to_mesh().unwrap();
    assert_eq!((mesh.n_vertices(), mesh.n_faces()), (7, 3));
}

#[test]
fn custom_elements_keep_their_order_and_data() {
    let doc = read("custom-elements.ply");
    let names: Vec<&str> = doc
        .attributes
        .elements
        .iter()
        .map(|e| e.name.as_str())
        .collect();
    assert_eq!(names, ["material", "vertex", "face", "edge"]);
    assert_eq!(
        column(&doc, "material", "shininess"),
        &Column::F32(vec![0.5, 0.75])
    );
    assert_eq!(
        column(&doc, "vertex", "material_index"),
        &Column::I16(vec![0, 1, 1])
    );
    assert_eq!(column(&doc, "edge", "crease"), &Column::U8(vec![1, 0]));
    let (bytes, report) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    assert!(report.dropped.is_empty());
    insta::assert_snapshot!(String::from_utf8(bytes).unwrap());
}

#[test]
fn point_cloud_has_no_faces() {
    let doc = read("point-cloud-no-faces.ply");
    assert_eq!(doc.positions, [DVec3::ZERO, DVec3::new(1., 2., 3.)]);
    assert!(doc.faces.is_empty());
    assert!(doc.attributes.element("face").is_none());
}

#[test]
fn out_of_range_index_is_kept_and_reported() {
    let doc = read("index-out-of-range.ply");
    assert_eq!(faces(&doc), [vec![0, 1, 2], vec![0, 7, 8]]);
    assert_eq!(
        doc.out_of_range_corners(),
        [BadCorner {
            face: 1,
            corner: 2,
            index: 8
        }]
    );
    assert_eq!(
        doc.to_mesh().unwrap_err(),
        BuildError::IndexOutOfRange {
            face: 1,
            corner: 2,
            index: 8,
            vertices: 8
        }
    );
}

#[test]
fn a_tiny_file_declaring_billions_is_refused_before_allocating() {
    let err = io::read(&fixture("err-huge-count-tiny-file.ply")).unwrap_err();
    assert!(
        matches!(
            err,
            IoError::TooManyElements {
                count: 4_000_000_000,
                min_bytes: 12,
                available: 600,
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn every_bad_file_has_a_clear_error() {
    insta::glob!("../../fixtures/io", "err-*.ply", |path| {
        let name = path.file_name().unwrap().to_str().unwrap();
        let bytes = std::fs::read(path).unwrap();
        // Strict: the quirks among them are refused as they were before quirks were read.
        let strict = io::ReadOptions::default().strict(true);
        let err = io::read_bytes_with(&bytes, name, Some(Format::PlyAscii), &strict).unwrap_err();
        insta::assert_snapshot!(err.to_string());
    });
}

#[test]
fn every_fixture_round_trips_bit_exactly_in_every_encoding() {
    for name in GOOD {
        let doc = read(name);
        if !doc.out_of_range_corners().is_empty() {
            // The readers keep such faces for `check` to report; writers refuse them.
            let err = io::to_bytes(&doc, Format::PlyBinaryLe).unwrap_err();
            assert!(matches!(err, IoError::Inconsistent { .. }), "{name}: {err}");
            continue;
        }
        for format in [Format::PlyAscii, Format::PlyBinaryLe, Format::PlyBinaryBe] {
            let (bytes, report) = io::to_bytes(&doc, format).unwrap();
            assert!(report.dropped.is_empty(), "{name}: {:?}", report.dropped);
            let back = io::read_bytes(&bytes, name, None).unwrap();
            assert_eq!(back, doc, "{name} as {format:?}");
            assert_eq!(
                io::to_bytes(&back, format).unwrap().0,
                bytes,
                "{name} as {format:?} is not deterministic"
            );
        }
    }
}

#[test]
fn ascii_output_of_a_binary_file() {
    let (bytes, _) = io::to_bytes(&read("binary-be-cube.ply"), Format::PlyAscii).unwrap();
    insta::assert_snapshot!(String::from_utf8(bytes).unwrap());
}

#[test]
fn fresh_documents_get_double_positions_and_uchar_counts() {
    let mesh =
        chimesh::Mesh::from_triangles(vec![DVec3::ZERO, DVec3::X, DVec3::Y], &[[0, 1, 2]]).unwrap();
    let doc = Document::from_mesh(&mesh);
    let (bytes, _) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    insta::assert_snapshot!(String::from_utf8(bytes).unwrap());
    let back = io::read_bytes(
        &io::to_bytes(&doc, Format::PlyBinaryLe).unwrap().0,
        "m.ply",
        None,
    )
    .unwrap();
    assert_eq!(back.to_mesh().unwrap().to_face_list(), mesh.to_face_list());
    assert_eq!(back.positions, mesh.positions());
}

#[test]
fn a_polygon_too_long_for_its_count_type_is_refused_and_the_old_file_kept() {
    let mut doc = read("vertex-index-name.ply");
    doc.faces.push(&[0; 300]);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.ply");
    std::fs::write(&out, b"previous").unwrap();
    let err = io::write(&out, &doc, Format::PlyBinaryLe).unwrap_err();
    insta::assert_snapshot!(err
        .to_string()
        .replace(&dir.path().display().to_string(), "DIR"));
    assert_eq!(std::fs::read(&out).unwrap(), b"previous");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file is left"
    );
}

#[test]
fn formats_from_paths_and_names() {
    assert_eq!(
        Format::from_path(Path::new("a/b.PLY")),
        Some(Format::PlyBinaryLe)
    );
    assert_eq!(Format::from_path(Path::new("b.obj")), Some(Format::Obj));
    assert_eq!(Format::from_path(Path::new("b.stl")), Some(Format::Stl));
    assert_eq!(Format::from_path(Path::new("b.stp")), None);
    assert_eq!(Format::from_name("ply"), Some(Format::PlyAscii));
    assert_eq!(Format::from_name("ply-le"), Some(Format::PlyBinaryLe));
    assert_eq!(Format::from_name("ply-be"), Some(Format::PlyBinaryBe));
    assert_eq!(Format::from_name("obj"), Some(Format::Obj));
    assert_eq!(Format::from_name("stl"), Some(Format::Stl));
    assert_eq!(Format::from_name("stp"), None);
}

#[test]
fn sniffing_without_an_extension() {
    let bytes = std::fs::read(fixture("binary-le-cube.ply")).unwrap();
    assert_cube(&io::read_bytes(&bytes, "noext", None).unwrap());
    // Text without a `ply` magic line is OBJ; binary data is neither.
    let doc = io::read_bytes(b"v 0 0 0\n", "noext", None).unwrap();
    assert_eq!(doc.positions.len(), 1);
    let err = io::read_bytes(b"\x00binary", "noext", None).unwrap_err();
    assert!(matches!(err, IoError::UnknownFormat { .. }));
}

// ------------------------------------------------------------ differential

fn oracle_number(p: &ply_rs_bw::ply::Property) -> f64 {
    use ply_rs_bw::ply::Property as P;
    match *p {
        P::Char(x) => x.into(),
        P::UChar(x) => x.into(),
        P::Short(x) => x.into(),
        P::UShort(x) => x.into(),
        P::Int(x) => x.into(),
        P::UInt(x) => x.into(),
        P::Float(x) => x.into(),
        P::Double(x) => x,
        _ => panic!("not a scalar: {p:?}"),
    }
}

fn oracle_list(p: &ply_rs_bw::ply::Property) -> Vec<u32> {
    use ply_rs_bw::ply::Property as P;
    match p {
        P::ListChar(v) => v.iter().map(|&x| x as u32).collect(),
        P::ListUChar(v) => v.iter().map(|&x| x as u32).collect(),
        P::ListShort(v) => v.iter().map(|&x| x as u32).collect(),
        P::ListUShort(v) => v.iter().map(|&x| x as u32).collect(),
        P::ListInt(v) => v.iter().map(|&x| x as u32).collect(),
        P::ListUInt(v) => v.clone(),
        _ => panic!("not an integer list: {p:?}"),
    }
}

#[test]
fn ply_rs_bw_reads_the_same_positions_and_faces_from_every_fixture() {
    let parser = ply_rs_bw::parser::Parser::<ply_rs_bw::ply::DefaultElement>::new();
    for name in GOOD {
        let ours = read(name);
        let mut file = std::io::BufReader::new(std::fs::File::open(fixture(name)).unwrap());
        let Ok(theirs) = parser.read_ply(&mut file) else {
            // ply-rs-bw cannot read CRLF headers or uint list counts; record which.
            assert!(
                ["crlf-line-endings.ply", "list-counts-ushort-uint.ply"].contains(name),
                "ply-rs-bw failed on {name}"
            );
            continue;
        };
        let vertices = &theirs.payload["vertex"];
        assert_eq!(vertices.len(), ours.positions.len(), "{name}");
        for (v, p) in vertices.iter().zip(&ours.positions) {
            let q = DVec3::new(
                oracle_number(&v["x"]),
                oracle_number(&v["y"]),
                oracle_number(&v["z"]),
            );
            assert_eq!(q, *p, "{name}");
        }
        let their_faces: Vec<Vec<u32>> = theirs.payload.get("face").map_or(Vec::new(), |fs| {
            fs.iter()
                .map(|f| oracle_list(f.get("vertex_indices").or(f.get("vertex_index")).unwrap()))
                .collect()
        });
        assert_eq!(their_faces, faces(&ours), "{name}");
    }
}

#[test]
fn ply_rs_bw_reads_our_binary_output_of_every_fixture() {
    let parser = ply_rs_bw::parser::Parser::<ply_rs_bw::ply::DefaultElement>::new();
    for name in GOOD {
        let ours = read(name);
        if !ours.out_of_range_corners().is_empty() {
            continue; // not writable (see the round-trip test above)
        }
        for format in [Format::PlyAscii, Format::PlyBinaryLe, Format::PlyBinaryBe] {
            let (bytes, _) = io::to_bytes(&ours, format).unwrap();
            let Ok(theirs) = parser.read_ply(&mut &bytes[..]) else {
                assert_eq!(
                    *name, "list-counts-ushort-uint.ply",
                    "ply-rs-bw failed on our {format:?} of {name}"
                );
                continue;
            };
            assert_eq!(
                theirs.payload["vertex"].len(),
                ours.positions.len(),
                "{name} {format:?}"
            );
            let n_faces = theirs.payload.get("face").map_or(0, Vec::len);
            assert_eq!(n_faces, ours.faces.len(), "{name} {format:?}");
        }
    }
}

#[test]
fn a_column_of_the_wrong_length_is_refused_by_every_writer() {
    let mut doc = read("cube-quads-colors.ply");
    let vertex = doc.attributes.element_mut("vertex").unwrap();
    let quality = vertex.properties.iter_mut().find(|p| p.name == "quality");
    let Some(PropertyData::Scalar(Column::F32(values))) = quality.map(|p| &mut p.data) else {
        panic!("cube-quads-colors.ply has a float quality");
    };
    values.pop();
    let dir = tempfile::tempdir().unwrap();
    for format in [Format::Obj, Format::PlyAscii, Format::PlyBinaryBe] {
        let path = dir.path().join(format!("out.{}", format.name()));
        let err = io::write(&path, &doc, format).unwrap_err().to_string();
        assert_eq!(
            err,
            format!(
                "cannot write {}: inconsistent document: vertex property `quality` has 7 values for 8 vertices",
                path.display()
            )
        );
        assert!(!path.exists());
    }
}

#[test]
fn an_endless_stream_is_judged_by_its_first_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let link = |name: &str| {
        let p = dir.path().join(name);
        std::os::unix::fs::symlink("/dev/zero", &p).unwrap();
        p
    };
    let err = io::read(Path::new("/dev/zero")).unwrap_err();
    assert!(matches!(err, IoError::UnknownFormat { .. }), "{err}");
    let (ply, obj) = (link("zero.ply"), link("zero.obj"));
    assert_eq!(
        io::read(&ply).unwrap_err().to_string(),
        format!(
            "{}: line 1: expected `ply` and a line end (the PLY magic line), found a NUL byte (binary data)",
            ply.display()
        )
    );
    assert_eq!(
        io::read(&obj).unwrap_err().to_string(),
        format!(
            "{}: byte 0: expected OBJ text (no NUL byte in the first 1024 bytes), found a NUL byte (binary data)",
            obj.display()
        )
    );
}

#[test]
fn a_stream_that_looks_like_ply_is_read_to_its_end() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("in.ply");
    let c = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: `c` is a valid NUL-terminated path for the call's duration.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let bytes = std::fs::read(fixture("binary-le-cube.ply")).unwrap();
    let writer = {
        let (fifo, bytes) = (fifo.clone(), bytes.clone());
        std::thread::spawn(move || {
            std::fs::OpenOptions::new()
                .write(true)
                .open(fifo)
                .unwrap()
                .write_all(&bytes)
                .unwrap()
        })
    };
    let doc = io::read(&fifo).unwrap();
    writer.join().unwrap();
    assert_eq!(doc, io::read_bytes(&bytes, "x", None).unwrap());
}

// ------------------------------------------------------------- quirks

/// A quirky fixture read leniently (its warnings, the fixture path cut off)
/// and strictly (the error).
fn lenient_and_strict(name: &str) -> (Document, Vec<String>, String) {
    let doc = read(name);
    let cut = |s: String| s.replace(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/io/"), "");
    let warnings = doc.warnings.iter().map(|w| cut(w.to_string())).collect();
    let strict = io::ReadOptions::default().strict(true);
    let err = io::read_with(&fixture(name), &strict).expect_err(name);
    (doc, warnings, cut(err.to_string()))
}

fn assert_triangle(doc: &Document) {
    assert_eq!(doc.positions.len(), 3);
    assert_eq!(faces(doc), [[0, 1, 2]]);
}

#[test]
fn header_lines_ending_in_a_lone_cr_are_read() {
    let (doc, w, err) = lenient_and_strict("quirk-cr-line-ends.ply");
    assert_triangle(&doc);
    assert_eq!(doc.comments, ["old Mac line ends"]);
    assert_eq!(
        w,
        ["quirk-cr-line-ends.ply: line 1: lines end in a lone carriage return (old Mac OS line ends)"]
    );
    assert!(err.starts_with("quirk-cr-line-ends.ply: line 1: expected `ply` (the PLY magic line), found `ply\\rformat"), "{err}");
}

#[test]
fn header_lines_with_leading_blanks_are_read() {
    let (doc, w, err) = lenient_and_strict("quirk-header-blanks.ply");
    assert_triangle(&doc);
    assert_eq!(
        w,
        ["quirk-header-blanks.ply: line 3: 3 header lines with extra blanks or tabs"]
    );
    assert!(
        err.starts_with("quirk-header-blanks.ply: line 3: expected a header line"),
        "{err}"
    );
}

#[test]
fn a_header_line_without_a_keyword_is_kept_as_a_comment() {
    let (doc, w, err) = lenient_and_strict("quirk-blender-header-line.ply");
    assert_triangle(&doc);
    assert_eq!(
        doc.comments,
        ["Created by Blender3D 249 - www.blender.org, source file: "]
    );
    assert_eq!(
        w,
        ["quirk-blender-header-line.ply: line 3: 1 header line without a keyword, kept as a comment"]
    );
    assert!(
        err.starts_with("quirk-blender-header-line.ply: line 3: expected a header line"),
        "{err}"
    );
}

#[test]
fn trailing_bytes_are_a_warning_or_strictly_an_error() {
    let mut bytes = std::fs::read(fixture("binary-le-cube.ply")).unwrap();
    bytes.extend_from_slice(b"xyz");
    let doc = io::read_bytes(&bytes, "t.ply", Some(Format::PlyAscii)).unwrap();
    let at = bytes.len() - 3;
    assert_eq!(
        doc.warnings[0].to_string(),
        format!("t.ply: byte {at}: 3 bytes after the last element ignored")
    );
    let strict = io::ReadOptions::default().strict(true);
    let err = io::read_bytes_with(&bytes, "t.ply", Some(Format::PlyAscii), &strict).unwrap_err();
    assert!(
        err.to_string().ends_with("(refused: strict reading)"),
        "{err}"
    );
}

#[test]
fn an_empty_ply_stays_an_error() {
    let err = io::read_bytes(b"", "e.ply", Some(Format::PlyAscii)).unwrap_err();
    assert_eq!(err.to_string(), "e.ply: the file is empty");
}

/// The 12 triangles of the two strips over the 4 × 3 grid, as the decode
/// gives them: winding alternating within each strip, all counter-clockwise.
const GRID_STRIP_TRIANGLES: [[u32; 3]; 12] = [
    [4, 0, 5],
    [5, 0, 1],
    [5, 1, 6],
    [6, 1, 2],
    [6, 2, 7],
    [7, 2, 3],
    [8, 4, 9],
    [9, 4, 5],
    [9, 5, 10],
    [10, 5, 6],
    [10, 6, 11],
    [11, 6, 7],
];

#[test]
fn tristrips_are_decoded_in_every_encoding_and_with_degenerate_stitches() {
    for name in [
        "tristrips-ascii.ply",
        "tristrips-binary-le.ply",
        "tristrips-binary-be.ply",
        "tristrips-degenerate.ply",
    ] {
        let doc = read(name);
        assert_eq!(
            faces(&doc),
            GRID_STRIP_TRIANGLES.map(|t| t.to_vec()),
            "{name}"
        );
        assert!(doc.attributes.element("tristrips").is_none(), "{name}");
        let strips = doc.extras.ply.strips.as_ref().unwrap();
        let degenerate = if name.contains("degenerate") { 4 } else { 0 };
        assert_eq!(
            (strips.strips, strips.triangles, strips.degenerate),
            (if degenerate > 0 { 1 } else { 2 }, 12, degenerate),
            "{name}"
        );
        let mesh = doc.to_mesh().unwrap();
        assert!(mesh.problems().is_clean(), "{name}");
        let t = chimesh::topology::report(&mesh);
        assert!(t.consistently_oriented, "{name}");
    }
}

#[test]
fn faces_come_before_strip_triangles_and_their_properties_are_padded() {
    let doc = read("tristrips-and-faces.ply");
    let f = faces(&doc);
    assert_eq!(f.len(), 15);
    assert_eq!(
        f[..3],
        [
            vec![8, 9, 13, 12],
            vec![9, 10, 14, 13],
            vec![10, 11, 15, 14]
        ]
    );
    assert_eq!(f[3..], GRID_STRIP_TRIANGLES.map(|t| t.to_vec()));
    let flags = column(&doc, "face", "flags");
    assert_eq!(
        flags,
        &Column::I32([1, 2, 3].into_iter().chain([0; 12]).collect())
    );
    let strips = doc.extras.ply.strips.as_ref().unwrap();
    assert_eq!(
        (strips.first_face, strips.padded.clone()),
        (3, vec!["flags".to_string()])
    );
    // The per-strip property is kept with the strips, not on a triangle.
    assert_eq!(strips.rest.properties.len(), 1);
    assert_eq!(strips.rest.properties[0].name, "material");
    doc.check().unwrap();
    assert!(doc.to_mesh().unwrap().problems().is_clean());
}

#[test]
fn converting_strips_writes_faces_and_says_so() {
    let doc = read("tristrips-and-faces.ply");
    let (bytes, report) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    assert_eq!(
        report.converted,
        [
            "element tristrips (2 strips, 12 triangles) -> element face \
          (face `flags` 0 or empty on its triangles)"
        ]
    );
    assert_eq!(report.dropped, ["tristrips property `material` (uchar)"]);
    let back = io::read_bytes(&bytes, "back.ply", Some(Format::PlyAscii)).unwrap();
    assert_eq!(faces(&back), faces(&doc));
    assert!(back.extras.ply.strips.is_none() && back.attributes.element("tristrips").is_none());
    let (_, report) = io::to_bytes(&read("tristrips-binary-le.ply"), Format::Obj).unwrap();
    assert_eq!(
        report.converted,
        ["element tristrips (2 strips, 12 triangles) -> `f` faces"]
    );
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
}

/// A strip index past the last vertex: kept like a face index, and placed
/// at the line of its record (ascii) or the byte where its triangle's
/// window starts (binary).
#[test]
fn an_out_of_range_strip_index_is_placed() {
    let doc = read("tristrips-index-out-of-range.ply");
    assert_eq!(
        doc.out_of_range_corners(),
        [BadCorner {
            face: 2,
            corner: 2,
            index: 4
        }]
    );
    let bytes = std::fs::read(fixture("tristrips-index-out-of-range.ply")).unwrap();
    assert_eq!(io::locate_face(&bytes, 2), Some(io::Location::Line(14)));
    for big in [false, true] {
        let order = if big { "big" } else { "little" };
        let mut b = format!(
            "ply\nformat binary_{order}_endian 1.0\nelement vertex 3\nproperty float x\n\
             property float y\nproperty float z\nelement tristrips 1\n\
             property uchar before\nproperty list int int vertex_indices\nend_header\n"
        )
        .into_bytes();
        let header = b.len();
        b.resize(header + 36, 0);
        b.push(9);
        for v in [8i32, 0, 1, 2, -1, 0, 2, 1, 7] {
            b.extend(if big {
                v.to_be_bytes()
            } else {
                v.to_le_bytes()
            });
        }
        let name = if big { "be.ply" } else { "le.ply" };
        let doc = io::read_bytes(&b, name, Some(Format::PlyAscii)).unwrap();
        assert_eq!(faces(&doc), [vec![0, 1, 2], vec![0, 2, 1], vec![1, 2, 7]]);
        // Triangle 2's window starts at list position 5 (the `2` before `1 7`).
        let at = header + 36 + 1 + 4 + 5 * 4;
        assert_eq!(
            io::locate_face(&b, 2),
            Some(io::Location::Byte(at)),
            "{name}"
        );
    }
}

#[test]
fn every_face_gets_a_full_texcoord_list_when_only_some_have_uvs() {
    // trimesh and MeshLab size a face's `texcoord` list from its degree:
    // an empty list for a face without `vt` made them misread the file.
    let obj = io::read(&fixture("partial-uvs-seam.obj")).unwrap();
    let (bytes, report) = io::to_bytes(&obj, Format::PlyAscii).unwrap();
    assert_eq!(
        report.dropped,
        ["the absence of `vt` on corners of 1 faces (written as texture coordinate 0 0)"]
    );
    let ply = io::read_bytes(&bytes, "p.ply", None).unwrap();
    let face = ply.attributes.element("face").unwrap();
    let Some(PropertyData::List { offsets, values }) = face.property("texcoord").map(|p| &p.data)
    else {
        panic!("no texcoord list");
    };
    let lens: Vec<u32> = offsets.windows(2).map(|w| w[1] - w[0]).collect();
    assert_eq!(lens, [6, 6, 6]);
    assert_eq!(
        (0..values.len())
            .map(|i| values.get_f64(i))
            .collect::<Vec<_>>(),
        [0., 0., 1., 0., 1., 1., 0.5, 0.5, 1., 1., 1., 0., 0., 0., 0., 0., 0., 0.]
    );
}

#[test]
fn obj_materials_with_images_become_texture_file_comments_and_texnumber() {
    // io::read finds materials-per-face.mtl beside the OBJ and its map_Kd lines.
    let obj = io::read(&fixture("materials-per-face.obj")).unwrap();
    assert!(obj.warnings.is_empty(), "{:?}", obj.warnings);
    let (bytes, _) = io::to_bytes(&obj, Format::PlyAscii).unwrap();
    let ply = io::read_bytes(&bytes, "m.ply", None).unwrap();
    assert_eq!(
        ply.comments,
        ["TextureFile wood.png", "TextureFile textures/stone.png"]
    );
    assert_eq!(column(&ply, "face", "texnumber"), &Column::I32(vec![0, 1]));
    // And back: one material per image, chosen per face by texnumber.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("back.obj");
    let report = io::write(&path, &ply, Format::Obj).unwrap();
    assert_eq!(
        report.written,
        [dir.path().join("back.mtl").display().to_string()]
    );
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    let back = io::read(&path).unwrap();
    assert_eq!(
        back.extras.obj.textures,
        [
            ("material_0".to_string(), "wood.png".to_string()),
            ("material_1".to_string(), "textures/stone.png".to_string())
        ]
    );
    let materials: Vec<_> = back
        .extras
        .obj
        .face_states
        .iter()
        .map(|&s| back.extras.obj.states[s as usize].material.clone().unwrap())
        .collect();
    assert_eq!(materials, ["material_0", "material_1"]);
}
