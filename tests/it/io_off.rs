//! OFF: every header variant read from the hand-made fixtures, errors that
//! name their line, round trips OFF → OFF (what OFF carries survives
//! bit-exactly) and across PLY, OBJ and OFF, and the CLI on `.off`,
//! `.off.gz` and standard input.

use std::process::Output;

use chimesh::io::attributes::{Attributes, Column, Semantic};
use chimesh::io::{self, Document, Format};
use proptest::prelude::*;

use crate::common;

use common::{io_fixture as fixture, read_io_fixture as read};

fn chimesh(args: &[&str]) -> Output {
    common::chimesh_in(&fixture(""), args)
}

fn attributes(doc: &Document) -> Attributes {
    Attributes::of(&doc.attributes)
}

fn channels(doc: &Document, s: Semantic, per_face: bool) -> Vec<Column> {
    let a = attributes(doc);
    let found = if per_face { a.face(s) } else { a.vertex(s) };
    found
        .unwrap_or_else(|| panic!("no {}", s.name()))
        .channels
        .clone()
}

fn same(a: &Document, b: &Document) -> bool {
    let bits = |d: &Document| -> Vec<u64> {
        d.positions
            .iter()
            .flat_map(|p| p.to_array().map(f64::to_bits))
            .collect()
    };
    bits(a) == bits(b) && a.faces == b.faces && attributes(a) == attributes(b)
}

#[test]
fn every_header_variant_reads_its_attributes() {
    let cube = read("off-cube-comments-blanks.off");
    assert_eq!((cube.positions.len(), cube.faces.len()), (8, 6));
    assert_eq!(cube.faces.face(5), [3, 0, 4, 7]);
    assert!(
        cube.comments.iter().any(|c| c == "first corner"),
        "{:?}",
        cube.comments
    );
    assert_eq!(read("off-fused-header.off").faces, cube.faces);
    assert_eq!(read("off-fused-header.off").positions, cube.positions);

    let rgba = channels(&read("coff-vertex-rgba-bytes.off"), Semantic::Color, false);
    assert_eq!(rgba.len(), 4);
    assert_eq!(rgba[2], Column::U8(vec![0, 0, 255, 30, 3, 6, 9, 50]));
    let rgb = channels(&read("coff-vertex-rgb-floats.off"), Semantic::Color, false);
    assert_eq!(rgb[2], Column::F64(vec![0.0, 0.0, 1.0, 0.125]));

    let n = channels(&read("noff-normals.off"), Semantic::Normal, false);
    assert_eq!(n[0], Column::F64(vec![0.0, 0.0, 0.6, 0.0]));
    let cn = read("cnoff-normals-colors.off");
    assert_eq!(channels(&cn, Semantic::Normal, false).len(), 3);
    assert_eq!(
        channels(&cn, Semantic::Color, false)[0],
        Column::U8(vec![255, 0, 0])
    );
    let st = channels(&read("stoff-texcoords.off"), Semantic::Texcoord, false);
    assert_eq!(st[1], Column::F64(vec![0.0, 0.0, 1.0, 1.0]));

    let four = read("4off-homogeneous.off");
    assert_eq!(four.positions[1].x, 2.0);
    assert!(four
        .attributes
        .element("vertex")
        .unwrap()
        .property("w")
        .is_some());
    assert_eq!(read("noff-dimension-line.off").faces.len(), 1);
}

/// `OFF BINARY`: big-endian counts and f32 values, kept as `float`.
#[test]
fn binary_off_reads_as_float_data() {
    let plain = read("off-binary.off");
    assert_eq!(plain.positions.len(), 3);
    assert_eq!(plain.faces.face(0), [0, 1, 2]);
    let doc = read("coff-binary-face-colors.off");
    assert_eq!(doc.faces.len(), 2);
    let vertex = channels(&doc, Semantic::Color, false);
    assert_eq!(vertex.len(), 4);
    assert_eq!(vertex[3], Column::F32(vec![1.0, 1.0, 0.5, 1.0]));
    let face = channels(&doc, Semantic::Color, true);
    assert_eq!(face[1], Column::F32(vec![0.5, 0.5]));
    // Written back as text OFF, the f32 values keep their shortest digits.
    let (text, report) = io::to_bytes(&doc, Format::Off).unwrap();
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    let text = String::from_utf8(text).unwrap();
    assert!(
        text.starts_with("COFF\n4 2 0\n0.0 0.0 0.0 1.0 0.0 0.0 1.0\n"),
        "{text}"
    );
}

#[test]
fn face_colours_are_bytes_or_fractions_per_file() {
    let ints = channels(&read("off-face-colors-int.off"), Semantic::Color, true);
    assert_eq!(ints[0], Column::U8(vec![0, 40, 80, 120, 160, 200]));
    let floats = channels(
        &read("off-face-colors-float-rgba.off"),
        Semantic::Color,
        true,
    );
    assert_eq!(floats.len(), 4);
    assert_eq!(floats[1], Column::F64(vec![0.5, 0.0]));
    let polygons = read("off-polygons.off");
    let degrees: Vec<usize> = polygons.faces.iter().map(<[u32]>::len).collect();
    assert_eq!(degrees, [3, 4, 6]);
}

#[test]
fn bad_files_are_refused_naming_the_line_or_byte() {
    let cases = [
        (
            "err-off-huge-count.off",
            "byte 21: the header declares 300000000000 `vertex`",
        ),
        (
            "err-off-short-face-line.off",
            "line 7: expected 4 vertex indices",
        ),
        (
            "err-off-nan-coordinate.off",
            "line 4: expected a finite coordinate, found `nan`",
        ),
        (
            "err-off-vertex-values.off",
            "line 4: expected 3 values on the line of vertex 1",
        ),
        (
            "err-off-binary-truncated.off",
            "byte 63: the header declares 3 `face corner` elements",
        ),
    ];
    for (name, message) in cases {
        let out = chimesh(&["check", name]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = common::stderr(&out);
        assert!(
            err.starts_with(&format!("chimesh: {name}: {message}")),
            "{err}"
        );
    }
    // A face naming a vertex past the last is kept and reported at its line.
    let out = chimesh(&["check", "off-index-out-of-range.off"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        common::stdout(&out).contains("off-index-out-of-range.off line 7"),
        "{}",
        common::stdout(&out)
    );
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("x.ply").display().to_string();
    let out = chimesh(&["convert", "off-index-out-of-range.off", &target]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        common::stderr(&out).contains("line 7"),
        "{}",
        common::stderr(&out)
    );
}

#[test]
fn a_colormap_index_is_a_quirk_and_strict_refuses_it() {
    let out = chimesh(&["check", "quirk-off-colormap-index.off"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(common::stderr(&out).contains("line 6: 1 face colour given as a colormap index"));
    let out = chimesh(&["check", "--strict", "quirk-off-colormap-index.off"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(common::stderr(&out).contains("line 6: expected a face colour of 3 or 4 values"));
}

/// Each fixture written as OFF and read back is the same document: what
/// OFF carries survives bit-exactly, twice-written bytes are equal.
/// MeshLab writes `NCOFF` (its prefixes N, C, ST) with each vertex's colour
/// before its normal; Geomview's `CNOFF` has them the other way round. Read
/// as MeshLab meant it, with a warning; strict reading refuses it.
#[test]
fn meshlab_ncoff_gives_each_vertex_its_colour_then_its_normal() {
    let doc = read("peers/meshlab-torus.off");
    let source = read("openmesh-torus-normals-colors-binary.ply");
    assert_eq!(doc.faces, source.faces);
    let colours = channels(&doc, Semantic::Color, false);
    assert_eq!(colours.len(), 4, "RGBA");
    assert_eq!(colours[..3], channels(&source, Semantic::Color, false)[..3]);
    assert_eq!(colours[3], Column::U8(vec![255; 96]));
    let normals = |d: &Document| -> Vec<Vec<f64>> {
        channels(d, Semantic::Normal, false)
            .iter()
            .map(|c| (0..c.len()).map(|i| c.get_f64(i)).collect())
            .collect()
    };
    for (a, b) in normals(&doc).iter().zip(normals(&source)) {
        for (x, y) in a.iter().zip(b) {
            // MeshLab prints six significant digits.
            assert!((x - y).abs() < 1e-5, "{x} vs {y}");
        }
    }
    let kinds: Vec<_> = doc.warnings.iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [io::WarningKind::OffPrefixOrder]);
    let strict = io::ReadOptions::default().strict(true);
    let err = io::read_with(&fixture("peers/meshlab-torus.off"), &strict).unwrap_err();
    assert!(
        err.to_string()
            .contains("line 1: expected an OFF keyword with its prefixes in Geomview's order"),
        "{err}"
    );
}

#[test]
fn off_fixtures_round_trip_exactly() {
    for name in [
        "off-cube-comments-blanks.off",
        "coff-vertex-rgba-bytes.off",
        "coff-vertex-rgb-floats.off",
        "noff-normals.off",
        "cnoff-normals-colors.off",
        "stoff-texcoords.off",
        "4off-homogeneous.off",
        "off-face-colors-int.off",
        "off-face-colors-float-rgba.off",
        "off-polygons.off",
    ] {
        let doc = read(name);
        let (bytes, report) = io::to_bytes(&doc, Format::Off).unwrap();
        assert!(report.dropped.is_empty(), "{name}: {:?}", report.dropped);
        let back = io::read_bytes(&bytes, name, Some(Format::Off)).unwrap();
        assert!(
            same(&doc, &back),
            "{name}:\n{}",
            String::from_utf8_lossy(&bytes)
        );
        assert_eq!(io::to_bytes(&back, Format::Off).unwrap().0, bytes, "{name}");
    }
}

#[test]
fn ply_to_off_keeps_colours_and_names_what_it_drops() {
    let ply = read("cube-quads-colors.ply");
    let (bytes, report) = io::to_bytes(&ply, Format::Off).unwrap();
    let text = String::from_utf8(bytes.clone()).unwrap();
    assert!(
        text.starts_with("COFF\n8 6 0\n0.0 0.0 0.0 255 0 0\n"),
        "{text}"
    );
    // Comments after the last face (OpenMesh reads none before the counts).
    assert!(text.ends_with("\n# a cube of quads\n"), "{text}");
    assert_eq!(
        report.dropped,
        [
            "vertex property `quality` (float)",
            "face property `flags` (int)"
        ]
    );
    let off = io::read_bytes(&bytes, "cube.off", None).unwrap();
    assert_eq!(
        channels(&off, Semantic::Color, false),
        channels(&ply, Semantic::Color, false)
    );
    // Back to PLY: the colours are uchar again, the positions the floats they were.
    let (again, _) = io::to_bytes(&off, Format::PlyAscii).unwrap();
    let again = io::read_bytes(&again, "again.ply", None).unwrap();
    assert_eq!(
        channels(&again, Semantic::Color, false),
        channels(&ply, Semantic::Color, false)
    );
    assert_eq!(again.positions, ply.positions);
}

#[test]
fn obj_to_off_names_per_corner_texture_coordinates_and_groups() {
    let obj = read("uv-seam-cube.obj");
    let (_, report) = io::to_bytes(&obj, Format::Off).unwrap();
    assert!(
        report.dropped.iter().any(|d| d.contains("`texcoord`")),
        "{:?}",
        report.dropped
    );
    let groups = read("polygons-lines-groups-materials.obj");
    let (_, report) = io::to_bytes(&groups, Format::Off).unwrap();
    let all = report.dropped.join("; ");
    assert!(all.contains("groups"), "{all}");
    assert!(all.contains("element `edge`"), "{all}");
}

/// OFF → OBJ → OFF and OFF → PLY → OFF keep vertex colours, normals and
/// positions (OBJ has no face colours: named, not lost silently).
#[test]
fn off_crosses_ply_and_obj_and_comes_back() {
    let doc = read("cnoff-normals-colors.off");
    for format in [Format::PlyBinaryLe, Format::PlyAscii, Format::Obj] {
        let (bytes, report) = io::to_bytes(&doc, format).unwrap();
        assert!(
            report.dropped.is_empty(),
            "{format:?}: {:?}",
            report.dropped
        );
        let mid = io::read_bytes(&bytes, "mid", Some(format)).unwrap();
        let (off, report) = io::to_bytes(&mid, Format::Off).unwrap();
        assert!(
            report.dropped.is_empty(),
            "{format:?}: {:?}",
            report.dropped
        );
        let back = io::read_bytes(&off, "back.off", None).unwrap();
        assert_eq!(back.positions, doc.positions, "{format:?}");
        assert_eq!(back.faces, doc.faces, "{format:?}");
        let normal = |d: &Document| channels(d, Semantic::Normal, false);
        assert_eq!(normal(&back), normal(&doc), "{format:?}");
        let unit = |d: &Document| {
            let a = attributes(d);
            let c = a.vertex(Semantic::Color).unwrap().clone();
            (0..3).map(|i| c.unit(0, i)).collect::<Vec<_>>()
        };
        assert_eq!(unit(&back), unit(&doc), "{format:?}");
    }
    let faces = read("off-face-colors-int.off");
    let (_, report) = io::to_bytes(&faces, Format::Obj).unwrap();
    assert!(report
        .dropped
        .iter()
        .any(|d| d.starts_with("face property `red`")));
}

#[test]
fn every_command_reads_off_plain_gzipped_and_piped() {
    for command in ["info", "check", "canon"] {
        for name in ["off-polygons.off", "gzip-off-polygons.off.gz"] {
            let out = chimesh(&[command, name]);
            assert_eq!(
                out.status.code(),
                Some(0),
                "{command} {name}: {}",
                common::stderr(&out)
            );
        }
    }
    let out = chimesh(&["diff", "off-polygons.off", "gzip-off-polygons.off.gz"]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stdout(&out));
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("v.svg").display().to_string();
    let out = chimesh(&["view", "off-polygons.off", "-o", &svg]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stderr(&out));
    // Standard input, named by --from and by its header keyword alone.
    let bytes = std::fs::read(fixture("off-polygons.off")).unwrap();
    for args in [&["info", "-", "--from", "off"][..], &["info", "-"][..]] {
        let out = common::chimesh_piped_in(&fixture(""), args, &bytes);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {}",
            common::stderr(&out)
        );
        assert!(common::stdout(&out).contains("faces                   3"));
    }
    let out = common::chimesh_piped_in(&fixture(""), &["info", "-", "--from", "off"], b"v 0 0 0\n");
    assert_eq!(out.status.code(), Some(2));
    assert!(common::stderr(&out).contains("expected an OFF header keyword"));
}

#[test]
fn convert_writes_off_by_name_and_by_to() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.off");
    let out = chimesh(&["convert", "cube-quads-colors.ply", a.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stderr(&out));
    assert!(common::stderr(&out).contains("dropped: vertex property `quality` (float)"));
    let b = dir.path().join("b.off.gz");
    let out = chimesh(&["convert", "cube-quads-colors.ply", b.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let out = chimesh(&["convert", "cube-quads-colors.ply", "-", "--to", "off"]);
    assert_eq!(out.stdout, std::fs::read(&a).unwrap());
    assert_eq!(io::read(&b).unwrap().faces, io::read(&a).unwrap().faces);
    let out = chimesh(&["diff", "cube-quads-colors.ply", a.to_str().unwrap()]);
    // Only the dropped properties differ.
    let report = common::stdout(&out);
    assert!(report.contains("quality"), "{report}");
    assert!(!report.contains("`color`"), "{report}");
}

/// Random documents of what OFF carries: f64 positions, polygons, and any
/// of uchar or double vertex colours (RGB or RGBA), normals, texture
/// coordinates and face colours.
fn arb_doc() -> impl Strategy<Value = Document> {
    let n = 3usize..12;
    n.prop_flat_map(|n| {
        let coordinate = prop_oneof![
            any::<f64>().prop_filter("finite", |x| x.is_finite()),
            -4.0..4.0f64
        ];
        let positions =
            proptest::collection::vec([coordinate.clone(), coordinate.clone(), coordinate], n);
        let face = proptest::collection::vec(0..n as u32, 3..7);
        let faces = proptest::collection::vec(face, 0..6);
        (positions, faces, any::<[bool; 4]>(), any::<u64>())
    })
    .prop_map(|(positions, faces, flags, seed)| random_document(positions, faces, flags, seed))
}

fn random_document(
    positions: Vec<[f64; 3]>,
    faces: Vec<Vec<u32>>,
    flags: [bool; 4],
    seed: u64,
) -> Document {
    let mut doc = Document {
        positions: positions.into_iter().map(glam::DVec3::from_array).collect(),
        ..Document::default()
    };
    for f in &faces {
        doc.faces.push(f);
    }
    let mut text = format!("{}\n", off_keyword(flags));
    text += &format!("{} {} 0\n", doc.positions.len(), doc.faces.len());
    let mut r = seed;
    let mut next = move || {
        r = r
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        r >> 33
    };
    let channels = 3 + (seed % 2) as usize;
    let bytes = seed.is_multiple_of(3);
    for p in &doc.positions {
        let mut line: Vec<String> = p.to_array().iter().map(|x| format!("{x:?}")).collect();
        if flags[1] {
            (0..3).for_each(|_| line.push(format!("{:?}", next() as f64 / 7.0)));
        }
        if flags[0] {
            (0..channels).for_each(|_| line.push(colour(next(), bytes)));
        }
        if flags[2] {
            (0..2).for_each(|_| line.push(format!("{:?}", next() as f64 / 3.0)));
        }
        text += &(line.join(" ") + "\n");
    }
    for f in doc.faces.iter() {
        let mut line = vec![f.len().to_string()];
        line.extend(f.iter().map(u32::to_string));
        if flags[3] {
            (0..channels).for_each(|_| line.push(colour(next(), !bytes)));
        }
        text += &(line.join(" ") + "\n");
    }
    io::read_bytes(text.as_bytes(), "random.off", None).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn off_keyword(flags: [bool; 4]) -> String {
    let c = if flags[0] { "C" } else { "" };
    let n = if flags[1] { "N" } else { "" };
    let st = if flags[2] { "ST" } else { "" };
    format!("{st}{c}{n}OFF")
}

/// A colour value: 2–255 (so the file's colours are bytes) or a fraction.
fn colour(r: u64, bytes: bool) -> String {
    if bytes {
        (2 + r % 254).to_string()
    } else {
        format!("{:?}", (r % 1000) as f64 / 999.0)
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn what_off_carries_survives_off_to_off_bit_exactly(doc in arb_doc()) {
        let (bytes, report) = io::to_bytes(&doc, Format::Off).unwrap();
        prop_assert!(report.dropped.is_empty(), "{:?}", report.dropped);
        let back = io::read_bytes(&bytes, "back.off", Some(Format::Off)).unwrap();
        prop_assert!(same(&doc, &back), "{}", String::from_utf8_lossy(&bytes));
    }

    /// Through PLY (binary, exact) and back to OFF: the same OFF bytes.
    #[test]
    fn off_through_binary_ply_gives_the_same_off(doc in arb_doc()) {
        let (off, _) = io::to_bytes(&doc, Format::Off).unwrap();
        let (ply, report) = io::to_bytes(&doc, Format::PlyBinaryLe).unwrap();
        prop_assert!(report.dropped.is_empty(), "{:?}", report.dropped);
        let mid = io::read_bytes(&ply, "mid.ply", None).unwrap();
        let (again, _) = io::to_bytes(&mid, Format::Off).unwrap();
        prop_assert_eq!(String::from_utf8_lossy(&again), String::from_utf8_lossy(&off));
    }
}

/// Each vertex attribute as fractions of full scale, whatever its type, at
/// the vertices some face uses (OBJ has `vn`/`vt` for those only), to f32
/// resolution: OBJ text has no types, an f32 holding a value exactly makes
/// it a `float` column, and text written from an f32 (its shortest digits)
/// reads back as another f64 with the same f32.
fn units(d: &Document) -> Vec<(Semantic, Vec<u32>)> {
    let used: std::collections::BTreeSet<usize> =
        d.faces.indices().iter().map(|&v| v as usize).collect();
    attributes(d)
        .vertex
        .iter()
        .map(|a| {
            let bits = used
                .iter()
                .flat_map(|&i| (0..a.channels.len()).map(move |k| (k, i)))
                .map(|(k, i)| (a.unit(k, i) as f32).to_bits())
                .collect();
            (a.semantic, bits)
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 100, ..ProptestConfig::default() })]

    /// OFF → OBJ → OFF: positions and faces bit-exactly, vertex colours,
    /// normals and texture coordinates to f32 resolution (see `units`); OBJ
    /// has no face colours: named under `dropped`, never silently lost.
    #[test]
    fn off_through_obj_keeps_vertex_attributes(doc in arb_doc()) {
        // Vertices no face uses have no OBJ `vn`/`vt` (named under `dropped`).
        let used = !doc.faces.is_empty()
            && (0..doc.positions.len() as u32).all(|v| doc.faces.indices().contains(&v));
        let (obj, report) = io::to_bytes(&doc, Format::Obj).unwrap();
        if attributes(&doc).face(Semantic::Color).is_some() {
            prop_assert!(report.dropped.iter().any(|d| d.starts_with("face property `red`")));
        } else if used {
            prop_assert!(report.dropped.is_empty(), "{:?}", report.dropped);
        }
        let mid = io::read_bytes(&obj, "mid.obj", Some(Format::Obj)).unwrap();
        let (off, _) = io::to_bytes(&mid, Format::Off).unwrap();
        let back = io::read_bytes(&off, "back.off", None).unwrap();
        prop_assert_eq!(&back.positions, &doc.positions);
        prop_assert_eq!(&back.faces, &doc.faces);
        if !doc.faces.is_empty() {
            prop_assert_eq!(units(&back), units(&doc), "{}", String::from_utf8_lossy(&obj));
        }
    }
}
