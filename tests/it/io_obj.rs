//! OBJ reading and writing against the hand-made fixtures in fixtures/io/,
//! with tobj (triangulate and single_index off) as the differential oracle.

use std::path::{Path, PathBuf};

use chimesh::io::attributes::{
    Column, CornerPool, PropertyData, PropertyKind, Scalar, Semantic, TypeName,
};
use chimesh::io::obj::{ObjState, NO_INDEX};
use chimesh::io::{self, Document, Format};
use glam::DVec3;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/io")
        .join(name)
}

fn read(name: &str) -> Document {
    io::read(&fixture(name)).unwrap_or_else(|e| panic!("{e}"))
}

fn faces(doc: &Document) -> Vec<Vec<u32>> {
    doc.faces.iter().map(<[u32]>::to_vec).collect()
}

const GOOD: &[&str] = &[
    "mixed-colored-and-plain-vertices.obj",
    "corner-forms.obj",
    "negative-indices-interleaved.obj",
    "polygons-lines-groups-materials.obj",
    "line-continuation.obj",
    "crlf-and-comments.obj",
    "uv-seam-cube.obj",
    "vertex-w-weights.obj",
    "free-form-statements-kept.obj",
    "openmesh-torus-normals.obj",
    "openmesh-cube-quads.obj",
    "meshlab-torus-normals.obj",
    "meshlab-cube-quads.obj",
];

#[test]
fn colours_mixed_with_plain_vertices() {
    let doc = read("mixed-colored-and-plain-vertices.obj");
    assert_eq!(doc.positions.len(), 4);
    // The colours are the table's vertex `red green blue` (float: 0.5 is
    // no whole 255th), black on plain lines, which are marked.
    assert_eq!(doc.extras.obj.colored, [true, false, true, false]);
    let vertex = doc.attributes.vertex().unwrap();
    assert_eq!(
        vertex.scalar("green"),
        Some(&Column::F32(vec![0., 0., 0.5, 0.]))
    );
    assert_eq!(
        vertex.scalar("blue"),
        Some(&Column::F32(vec![0., 0., 1., 0.]))
    );
    assert_eq!(faces(&doc), [vec![0, 1, 2, 3]]);
    assert_eq!(doc.comments, ["colours on some v lines only"]);
}

/// The per-corner index of meaning `s` (empty without one).
fn corner_index(doc: &Document, s: Semantic) -> Vec<u32> {
    doc.attributes
        .corner(s)
        .map_or_else(Vec::new, |p| p.index.clone())
}

/// The per-corner pool of meaning `s`, which the document must have.
fn pool(doc: &Document, s: Semantic) -> &CornerPool {
    doc.attributes.corner(s).expect("a per-corner pool")
}

#[test]
fn all_four_corner_forms() {
    let doc = read("corner-forms.obj");
    assert_eq!(
        faces(&doc),
        [vec![0, 1, 2], vec![0, 2, 3], vec![0, 1, 3], vec![1, 2, 3]]
    );
    let n = NO_INDEX;
    assert_eq!(
        corner_index(&doc, Semantic::Texcoord),
        [n, n, n, 0, 2, 1, n, n, n, 1, 2, 0]
    );
    assert_eq!(
        corner_index(&doc, Semantic::Normal),
        [n, n, n, n, n, n, 0, 0, 0, 0, 0, 0]
    );
    // `vt u v` lines: a pool of two double channels, no dimensions to keep.
    let uv = pool(&doc, Semantic::Texcoord);
    assert_eq!(uv.entry(2, 3), Some(vec![1., 1.]));
    assert!(doc.extras.obj.texcoord_dims.is_empty());
    // The table holds them on the face element, as per-corner properties.
    let face = doc.attributes.face().unwrap();
    assert!(face.corner(Semantic::Normal).is_some());
    assert_eq!(doc.check(), Ok(()));
}

#[test]
fn relative_indices_count_from_the_line_they_are_on() {
    let doc = read("negative-indices-interleaved.obj");
    assert_eq!(faces(&doc), [vec![0, 1, 2], vec![1, 3, 2], vec![4, 3, 1]]);
    assert_eq!(&corner_index(&doc, Semantic::Texcoord)[6..], [0, 0, 0]);
}

#[test]
fn polygons_lines_groups_and_materials_survive() {
    let doc = read("polygons-lines-groups-materials.obj");
    assert_eq!(faces(&doc), [vec![0, 1, 2, 3], vec![1, 4, 2]]);
    assert_eq!(
        doc.extras.obj.lines.iter().collect::<Vec<_>>(),
        [&[0, 1, 4][..], &[3, 2]]
    );
    assert_eq!(
        doc.extras.obj.line_texcoords,
        [NO_INDEX, NO_INDEX, NO_INDEX, 0, 0]
    );
    assert_eq!(doc.extras.obj.points.iter().collect::<Vec<_>>(), [&[4][..]]);
    assert_eq!(doc.extras.obj.mtllibs, ["missing.mtl"]);
    let state = |o: &str, g: &str, s: &str, m: &str| ObjState {
        object: Some(o.into()),
        group: Some(g.into()),
        smoothing: Some(s.into()),
        material: Some(m.into()),
    };
    let [left, right] = [
        state("thing", "left", "1", "red"),
        state("thing", "right", "off", "blue"),
    ];
    assert_eq!(doc.extras.obj.states, [ObjState::default(), left, right]);
    assert_eq!(doc.extras.obj.face_states, [1, 2]);
    assert_eq!(doc.extras.obj.line_states, [2, 2]);
    assert_eq!(doc.warnings.len(), 1);
    assert!(doc.warnings[0]
        .to_string()
        .ends_with("1 material library not found; material names are kept (`missing.mtl`)"));
    let (bytes, _) = io::to_bytes(&doc, Format::Obj).unwrap();
    insta::assert_snapshot!(String::from_utf8(bytes).unwrap());
}

#[test]
fn files_written_by_openmesh_and_meshlab() {
    for (name, v, f, chi) in [
        ("openmesh-torus-normals.obj", 96, 192, 0),
        ("meshlab-torus-normals.obj", 60, 120, 0),
        ("openmesh-cube-quads.obj", 8, 6, 2),
        ("meshlab-cube-quads.obj", 8, 6, 2),
    ] {
        let doc = read(name);
        assert_eq!((doc.positions.len(), doc.faces.len()), (v, f), "{name}");
        assert_eq!(doc.to_mesh().unwrap().euler_characteristic(), chi, "{name}");
    }
    let om = read("openmesh-torus-normals.obj");
    assert_eq!(
        (
            pool(&om, Semantic::Normal).len(),
            corner_index(&om, Semantic::Normal).len()
        ),
        (96, 576)
    );
    assert_eq!(read("meshlab-cube-quads.obj").faces.face(0), [3, 2, 1, 0]);
}

#[test]
fn backslash_continues_a_line() {
    let doc = read("line-continuation.obj");
    assert_eq!(doc.positions[0], DVec3::ZERO);
    assert_eq!(faces(&doc), [vec![0, 1, 2]]);
}

#[test]
fn crlf_blank_lines_and_trailing_comments() {
    let doc = read("crlf-and-comments.obj");
    assert_eq!(doc.positions, [DVec3::ZERO, DVec3::X, DVec3::Y]);
    assert_eq!(faces(&doc), [vec![0, 1, 2]]);
    assert_eq!(doc.comments, ["header comment", "between"]);
}

#[test]
fn a_uv_seam_does_not_cut_the_surface() {
    let doc = read("uv-seam-cube.obj");
    assert_eq!(doc.positions.len(), 8);
    assert_eq!(pool(&doc, Semantic::Texcoord).len(), 5);
    let mesh = doc.to_mesh().unwrap();
    assert_eq!(
        (mesh.n_vertices(), mesh.n_edges(), mesh.n_faces()),
        (8, 12, 6)
    );
    assert!(mesh.boundary_loops().is_empty());
    assert_eq!(mesh.euler_characteristic(), 2);
}

/// `v x y z w` is the vertex property `w` (double), as 4OFF's: PLY
/// carries it as a property, OFF as `4OFF`, and both compare equal to the
/// OBJ; all-default weights are no property at all.
#[test]
fn vertex_weights_default_to_one_and_cross_formats_as_the_property_w() {
    let doc = read("vertex-w-weights.obj");
    let w = doc.attributes.vertex().and_then(|e| e.scalar("w"));
    assert_eq!(w, Some(&Column::F64(vec![0.5, 1.0, 2.0])));
    let ones =
        io::read_bytes(b"v 0 0 0 1\nv 1 0 0\nv 0 1 0 1.0\nf 1 2 3\n", "t.obj", None).unwrap();
    assert!(ones.attributes.is_empty(), "{:?}", ones.attributes);
    for format in [Format::Obj, Format::PlyAscii, Format::Off] {
        let (bytes, report) = io::to_bytes(&doc, format).unwrap();
        assert!(
            report.dropped.is_empty(),
            "{format:?}: {:?}",
            report.dropped
        );
        let text = String::from_utf8(bytes.clone()).unwrap();
        let back = io::read_bytes(&bytes, "back", Some(format)).unwrap();
        let r = chimesh::canon::diff_documents(&doc, &back, &Default::default());
        assert!(r.same, "{format:?}: {r:?}\n{text}");
        match format {
            Format::Obj => assert_eq!(back, doc, "{text}"),
            Format::Off => assert!(text.starts_with("4OFF\n"), "{text}"),
            _ => assert!(text.contains("property double w\n"), "{text}"),
        }
    }
}

#[test]
fn free_form_statements_are_kept_verbatim() {
    let doc = read("free-form-statements-kept.obj");
    assert_eq!(doc.extras.obj.other, ["vp 0.5 0.5", "cstype bezier"]);
}

#[test]
fn every_bad_file_has_a_clear_error() {
    insta::glob!("../../fixtures/io", "err-*.obj", |path| {
        let name = path.file_name().unwrap().to_str().unwrap();
        let bytes = std::fs::read(path).unwrap();
        // Strict: the quirks among them are refused as they were before quirks were read.
        let strict = io::ReadOptions::default().strict(true);
        let err = io::read_bytes_with(&bytes, name, Some(Format::Obj), &strict).unwrap_err();
        insta::assert_snapshot!(err.to_string());
    });
}

#[test]
fn every_fixture_round_trips_through_obj() {
    for name in GOOD {
        let doc = read(name);
        let (bytes, report) = io::to_bytes(&doc, Format::Obj).unwrap();
        assert!(report.dropped.is_empty(), "{name}: {:?}", report.dropped);
        let mut back = io::read_bytes(&bytes, name, Some(Format::Obj)).unwrap();
        back.warnings = doc.warnings.clone();
        assert_eq!(back, doc, "{name}");
        assert_eq!(io::to_bytes(&back, Format::Obj).unwrap().0, bytes, "{name}");
    }
}

#[test]
fn obj_extras_cross_to_ply_and_back() {
    // Per-vertex colours and a texture seam: colours become float vertex
    // properties, the seam a per-corner `texcoord` face list.
    let text = std::fs::read_to_string(fixture("uv-seam-cube.obj")).unwrap();
    let mut k = 0;
    let coloured: Vec<String> = text
        .lines()
        .map(|l| match l.starts_with("v ") {
            true => {
                k += 1;
                format!("{l} {} 0.5 1", (k - 1) as f64 / 7.0)
            }
            false => l.to_string(),
        })
        .collect();
    let doc = io::read_bytes(coloured.join("\n").as_bytes(), "c.obj", None).unwrap();
    let colors = |d: &Document| {
        let v = d.attributes.vertex().unwrap();
        ["red", "green", "blue"].map(|n| v.scalar(n).cloned())
    };
    // i/7 has no f32 digits that read back as it: double.
    assert!(matches!(colors(&doc)[0], Some(Column::F64(_))));
    let (ply, report) = io::to_bytes(&doc, Format::PlyBinaryLe).unwrap();
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    let via_ply = io::read_bytes(&ply, "seam.ply", None).unwrap();
    let (obj, report) = io::to_bytes(&via_ply, Format::Obj).unwrap();
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    let back = io::read_bytes(&obj, "seam.obj", Some(Format::Obj)).unwrap();
    assert_eq!(back.positions, doc.positions);
    assert_eq!(back.faces, doc.faces);
    assert_eq!(colors(&back), colors(&doc));
    let uv = |d: &Document| {
        let p = pool(d, Semantic::Texcoord);
        p.index.iter().map(|&t| p.entry(t, 2)).collect::<Vec<_>>()
    };
    assert_eq!(uv(&back), uv(&doc));
}

#[test]
fn what_ply_cannot_hold_is_named() {
    let (_, report) = io::to_bytes(
        &read("polygons-lines-groups-materials.obj"),
        Format::PlyAscii,
    )
    .unwrap();
    insta::assert_snapshot!(report.dropped.join("\n"));
}

// ------------------------------------------------------------ differential

/// Each face as its corners' coordinates, so models and re-indexing do not
/// matter. tobj stores `l` polylines as faces too, so those of more than two
/// points are appended (in the fixtures they follow the faces).
fn corner_coordinates(doc: &Document) -> Vec<Vec<[f32; 3]>> {
    let coords = |f: &[u32]| {
        f.iter()
            .map(|&v| doc.positions[v as usize].as_vec3().to_array())
            .collect()
    };
    doc.faces
        .iter()
        .chain(doc.extras.obj.lines.iter().filter(|l| l.len() > 2))
        .map(coords)
        .collect()
}

fn tobj_corner_coordinates(models: &[tobj::Model]) -> Vec<Vec<[f32; 3]>> {
    let mut out = Vec::new();
    for m in models {
        let mesh = &m.mesh;
        let arities: Vec<usize> = if mesh.face_arities.is_empty() {
            vec![3; mesh.indices.len() / 3]
        } else {
            mesh.face_arities.iter().map(|&a| a as usize).collect()
        };
        let mut at = 0;
        for a in arities {
            let p = |i: u32| {
                let i = 3 * i as usize;
                [
                    mesh.positions[i],
                    mesh.positions[i + 1],
                    mesh.positions[i + 2],
                ]
            };
            out.push(mesh.indices[at..at + a].iter().map(|&i| p(i)).collect());
            at += a;
        }
    }
    out
}

/// The polygons tobj reads from `path`, as corner coordinates. Loaded with
/// `single_index` off (it can change topology) and no triangulation; tobj
/// also turns two-point `l` segments and `p` points into faces, left out here.
fn tobj_polygons(path: &Path) -> Result<Vec<Vec<[f32; 3]>>, tobj::LoadError> {
    let options = tobj::LoadOptions {
        triangulate: false,
        single_index: false,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj(path, &options)?;
    Ok(tobj_corner_coordinates(&models)
        .into_iter()
        .filter(|f| f.len() > 2)
        .collect())
}

#[test]
fn tobj_reads_the_same_faces_from_every_fixture_it_can_read() {
    // tobj divides by `w`, which OBJ defines as a rational-curve weight only.
    for name in GOOD.iter().filter(|n| **n != "vertex-w-weights.obj") {
        let ours = read(name);
        match tobj_polygons(&fixture(name)) {
            Ok(faces) => assert_eq!(faces, corner_coordinates(&ours), "{name}"),
            // tobj rejects these; chimesh reads them (asserted above).
            Err(e) => assert!(
                [
                    "mixed-colored-and-plain-vertices.obj",
                    "line-continuation.obj"
                ]
                .contains(name),
                "tobj failed on {name}: {e}"
            ),
        }
    }
}

#[test]
fn tobj_reads_our_output_of_every_fixture() {
    let dir = tempfile::tempdir().unwrap();
    for name in GOOD.iter().filter(|n| **n != "vertex-w-weights.obj") {
        let ours = read(name);
        let path = dir.path().join(name);
        io::write(&path, &ours, Format::Obj).unwrap();
        match tobj_polygons(&path) {
            Ok(faces) => assert_eq!(faces, corner_coordinates(&ours), "{name}"),
            Err(e) => assert_eq!(
                *name, "mixed-colored-and-plain-vertices.obj",
                "tobj failed on our {name}: {e}"
            ),
        }
    }
}

#[test]
fn faces_without_corners_are_named_as_dropped_and_an_empty_mesh_reads_back() {
    let mut faces = chimesh::FaceList::with_capacity(3, 6);
    faces.push(&[0, 1, 2]);
    faces.push(&[]);
    faces.push(&[2, 1, 0]);
    let doc = Document {
        positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
        faces,
        ..Document::default()
    };
    let (bytes, report) = io::to_bytes(&doc, Format::Obj).unwrap();
    assert_eq!(
        report.dropped,
        ["1 faces without corners (an OBJ face needs at least one vertex)"]
    );
    let back = io::read_bytes(&bytes, "t.obj", Some(Format::Obj)).unwrap();
    let read: Vec<&[u32]> = back.faces.iter().collect();
    assert_eq!(read, [&[0, 1, 2][..], &[2, 1, 0][..]]);

    let (bytes, report) = io::to_bytes(&Document::default(), Format::Obj).unwrap();
    assert_eq!((bytes.as_slice(), report.dropped.len()), (&b"\n"[..], 0));
    let back = io::read_bytes(&bytes, "empty.obj", Some(Format::Obj)).unwrap();
    assert_eq!(back, Document::default());
}

#[test]
fn statements_after_the_last_face_are_kept_or_named() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\ng a\nf 1 2 3\nusemtl red\ng\no thing\n";
    let doc = io::read_bytes(text.as_bytes(), "t.obj", Some(Format::Obj)).unwrap();
    let (bytes, report) = io::to_bytes(&doc, Format::Obj).unwrap();
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    let out = String::from_utf8(bytes).unwrap();
    assert!(out.ends_with("f 1 2 3\nusemtl red\ng\no thing\n"), "{out}");
    let back = io::read_bytes(out.as_bytes(), "back.obj", Some(Format::Obj)).unwrap();
    assert_eq!(back, doc);
    let (_, report) = io::to_bytes(&doc, Format::PlyBinaryLe).unwrap();
    let dropped = report.dropped.join("; ");
    assert!(
        dropped.contains("3 OBJ statements after the last face or line (`usemtl red`, …)"),
        "{dropped}"
    );
}

/// A triangle over three vertices, with one texture coordinate and one
/// normal for every corner.
fn triangle_with_extras() -> Document {
    let mut faces = chimesh::FaceList::new();
    faces.push(&[0, 1, 2]);
    let mut doc = Document {
        positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
        faces,
        ..Document::default()
    };
    let texcoord = CornerPool {
        pool: vec![Column::F64(vec![0.5]); 2],
        index: vec![0; 3],
    };
    let normal = CornerPool {
        pool: [0.0, 0.0, 1.0].map(|x| Column::F64(vec![x])).to_vec(),
        index: vec![0; 3],
    };
    let mut face = chimesh::io::attributes::Element {
        name: "face".into(),
        count: 1,
        properties: Vec::new(),
    };
    face.properties.push(chimesh::io::attributes::Property {
        name: "vertex_indices".into(),
        kind: list_kind(Scalar::I32),
        data: PropertyData::FaceIndices,
    });
    for (name, pool) in [("texcoord", texcoord), ("normal", normal)] {
        face.properties.push(chimesh::io::attributes::Property {
            name: name.into(),
            kind: list_kind(Scalar::F64),
            data: PropertyData::Corner(pool),
        });
    }
    doc.attributes.elements.push(face);
    doc
}

fn list_kind(item: Scalar) -> PropertyKind {
    PropertyKind::List {
        count: TypeName::new(Scalar::U8),
        item: TypeName::new(item),
    }
}

/// The per-corner pool of meaning `s`, to spoil.
fn pool_mut(doc: &mut Document, s: Semantic) -> &mut CornerPool {
    let face = doc.attributes.element_mut("face").unwrap();
    let p = face.properties.iter_mut().find(|p| p.name == s.name());
    match p.map(|p| &mut p.data) {
        Some(PropertyData::Corner(pool)) => pool,
        _ => panic!("no per-corner {}", s.name()),
    }
}

#[test]
fn inconsistent_documents_are_refused_by_every_writer_and_nothing_is_written() {
    type Spoil = fn(&mut Document);
    let cases: [(Spoil, &str); 5] = [
        (
            |d| pool_mut(d, Semantic::Normal).index[2] = 1,
            "face 0 corner 2 refers to normal 1, but there are only 1 normals",
        ),
        (
            |d| pool_mut(d, Semantic::Texcoord).index[1] = 4,
            "face 0 corner 1 refers to texture coordinate 4, but there are only 1 texture coordinates",
        ),
        (
            |d| d.positions.truncate(2),
            "face 0 corner 2 refers to vertex 2, but there are only 2 vertices",
        ),
        (
            |d| pool_mut(d, Semantic::Normal).index.truncate(2),
            "per-corner `normal` has 2 entries for 3 face corners",
        ),
        (
            |d| d.extras.obj.texcoord_dims = vec![7],
            "texture coordinate 0 has 7 coordinates (1 to 3 allowed)",
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    assert!(triangle_with_extras().check().is_ok());
    for (spoil, expected) in cases {
        let mut doc = triangle_with_extras();
        spoil(&mut doc);
        for format in [Format::Obj, Format::PlyAscii, Format::PlyBinaryLe] {
            let path = dir.path().join(format!("out.{}", format.name()));
            let err = io::write(&path, &doc, format).unwrap_err().to_string();
            let name = path.display();
            assert_eq!(
                err,
                format!("cannot write {name}: inconsistent document: {expected}")
            );
            assert!(!path.exists(), "{name}");
        }
    }
}

// ------------------------------------------------------------- quirks

/// A quirky fixture read leniently (its warnings as text) and strictly (the error).
fn lenient_and_strict(name: &str) -> (Document, Vec<String>, String) {
    let doc = read(name);
    let warnings = doc.warnings.iter().map(|w| w.to_string()).collect();
    let strict = io::ReadOptions::default().strict(true);
    let err = io::read_with(&fixture(name), &strict).expect_err(name);
    let err = err
        .to_string()
        .replace(concat!(env!("CARGO_MANIFEST_DIR"), "/"), "");
    (doc, warnings, err)
}

fn suffix(warnings: &[String]) -> Vec<&str> {
    warnings
        .iter()
        .map(|w| w.rsplit("fixtures/io/").next().unwrap_or(w))
        .collect()
}

#[test]
fn unknown_statements_are_skipped_with_one_warning() {
    let (doc, w, err) = lenient_and_strict("quirk-unknown-statements.obj");
    assert_eq!(faces(&doc), [[0, 1, 2]]);
    assert_eq!(
        suffix(&w),
        ["quirk-unknown-statements.obj: line 4: skipped 5 unknown statements (`t`, `vw`, `$`)"]
    );
    assert!(err.ends_with("line 4: expected an OBJ statement (v, vt, vn, f, l, p, o, g, s, usemtl, mtllib, …), found `t 1 2`"), "{err}");
}

#[test]
fn corners_ending_in_a_slash_read_without_it() {
    let (doc, w, err) = lenient_and_strict("quirk-corner-trailing-slash.obj");
    assert_eq!(faces(&doc), [[0, 1, 2], [2, 1, 0]]);
    assert_eq!(
        corner_index(&doc, Semantic::Texcoord),
        [0, 1, 2, NO_INDEX, NO_INDEX, NO_INDEX]
    );
    assert!(corner_index(&doc, Semantic::Normal).is_empty());
    assert_eq!(
        suffix(&w),
        ["quirk-corner-trailing-slash.obj: line 7: 6 face corners ending in `/`, read without it"]
    );
    assert!(
        err.ends_with(
            "line 7: expected face corners `v`, `v/vt`, `v//vn` or `v/vt/vn`, found `1/1/`"
        ),
        "{err}"
    );
}

#[test]
fn references_to_undefined_texcoords_and_normals_are_dropped() {
    let (doc, w, err) = lenient_and_strict("quirk-undefined-texcoord-normal.obj");
    assert_eq!(faces(&doc), [[0, 1, 2], [0, 2, 1]]);
    assert_eq!(
        corner_index(&doc, Semantic::Texcoord),
        [0, NO_INDEX, NO_INDEX, NO_INDEX, NO_INDEX, NO_INDEX]
    );
    assert!(corner_index(&doc, Semantic::Normal).is_empty());
    assert_eq!(
        suffix(&w),
        [
            "quirk-undefined-texcoord-normal.obj: line 5: dropped 2 references to texture coordinates the file does not define",
            "quirk-undefined-texcoord-normal.obj: line 6: dropped 3 references to normals the file does not define",
        ]
    );
    assert!(
        err.ends_with("line 5: face 0 refers to texture coordinate 2 but the file defines only 1"),
        "{err}"
    );
}

#[test]
fn faces_of_fewer_than_three_corners_are_skipped() {
    let (doc, w, err) = lenient_and_strict("quirk-short-faces.obj");
    assert_eq!(faces(&doc), [[0, 1, 2]]);
    assert_eq!(
        suffix(&w),
        ["quirk-short-faces.obj: line 4: skipped 2 faces with fewer than three corners"]
    );
    // Not "the end of the file": two lines follow.
    assert!(err.ends_with("line 4: expected face corners `v`, `v/vt`, `v//vn` or `v/vt/vn`, found the end of the line"), "{err}");
}

#[test]
fn text_that_is_not_utf8_is_read_lossily() {
    let (doc, w, err) = lenient_and_strict("quirk-windows-1252-name.obj");
    assert_eq!(doc.comments, ["caf\u{fffd}"]);
    assert_eq!(
        doc.extras.obj.states[1].group.as_deref(),
        Some("caf\u{fffd}")
    );
    assert_eq!(
        suffix(&w),
        ["quirk-windows-1252-name.obj: line 4: 2 lines of text that is not UTF-8, read lossily"]
    );
    assert!(
        err.ends_with("line 4: expected UTF-8 text, found `caf\u{fffd}`"),
        "{err}"
    );
}

#[test]
fn a_utf8_bom_is_accepted_silently_and_utf16_is_decoded() {
    let bom = read("bom-utf8.obj");
    assert!(bom.warnings.is_empty());
    assert_eq!(faces(&bom), [[0, 1, 2]]);
    for name in ["quirk-utf16-le.obj", "quirk-utf16-be.obj"] {
        let (doc, w, err) = lenient_and_strict(name);
        assert_eq!(doc.positions, bom.positions, "{name}");
        assert_eq!(faces(&doc), [[0, 1, 2]]);
        assert_eq!(
            suffix(&w),
            [format!(
                "{name}: byte 0: the file is UTF-16; decoded to UTF-8"
            )]
        );
        assert!(
            err.contains("byte order mark (the file is UTF-16)"),
            "{err}"
        );
    }
}

#[test]
fn mtllib_names_several_files_each_missing_one_warned() {
    let (doc, w, err) = lenient_and_strict("quirk-mtllib-three-files.obj");
    assert_eq!(doc.extras.obj.mtllibs, ["a.mtl", "b.mtl", "c.mtl"]);
    assert_eq!(
        suffix(&w),
        ["quirk-mtllib-three-files.obj: line 1: 2 material libraries not found; material names are kept (`a.mtl`, `c.mtl`)"]
    );
    assert!(
        err.ends_with("(`a.mtl`) (refused: strict reading)"),
        "{err}"
    );
}

#[test]
fn an_empty_obj_is_an_empty_mesh() {
    for bytes in [&b""[..], b"# only a comment\n\n  \n"] {
        let strict = io::ReadOptions::default().strict(true);
        let doc = io::read_bytes_with(bytes, "e.obj", Some(Format::Obj), &strict).unwrap();
        assert!(doc.positions.is_empty() && doc.faces.is_empty() && doc.warnings.is_empty());
    }
    assert!(read("empty.obj").positions.is_empty());
}

// ------------------------------------------------------- f32 digits in OBJ

/// A binary PLY of `n = values.len() / 6` vertices: `x y z nx ny nz` of type `ty`.
fn vertices_ply(ty: &str, values: &[f64]) -> Document {
    let mut bytes = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\n",
        values.len() / 6
    );
    for p in ["x", "y", "z", "nx", "ny", "nz"] {
        bytes += &format!("property {ty} {p}\n");
    }
    let mut bytes = (bytes + "end_header\n").into_bytes();
    for &x in values {
        match ty {
            "float" => bytes.extend_from_slice(&(x as f32).to_le_bytes()),
            _ => bytes.extend_from_slice(&x.to_le_bytes()),
        }
    }
    io::read_bytes(&bytes, "v.ply", None).unwrap()
}

#[test]
fn float_data_is_written_with_f32_digits_and_double_with_f64_digits() {
    let x = 0.382683_f32;
    let single = vertices_ply("float", &[f64::from(x), 1.0, -0.5, 0.0, 0.0, f64::from(x)]);
    let (obj, _) = io::to_bytes(&single, Format::Obj).unwrap();
    assert_eq!(
        String::from_utf8(obj).unwrap(),
        "v 0.382683 1.0 -0.5\nvn 0.0 0.0 0.382683\n"
    );
    let double = vertices_ply("double", &[f64::from(x), 1.0, -0.5, 0.0, 0.0, f64::from(x)]);
    let (obj, _) = io::to_bytes(&double, Format::Obj).unwrap();
    assert_eq!(
        String::from_utf8(obj).unwrap(),
        "v 0.38268300890922546 1.0 -0.5\nvn 0.0 0.0 0.38268300890922546\n"
    );
}

fn finite_f32() -> impl proptest::strategy::Strategy<Value = f32> {
    use proptest::num::f32::*;
    NORMAL | SUBNORMAL | ZERO | NEGATIVE
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 300, ..Default::default() })]

    /// PLY `float` → OBJ → read: every value, rounded to f32, has the bits it started with.
    #[test]
    fn f32_values_survive_obj_bit_exactly(values in proptest::collection::vec(finite_f32(), 6..60)) {
        let n = values.len() / 6 * 6;
        let wide: Vec<f64> = values[..n].iter().map(|&x| f64::from(x)).collect();
        let doc = vertices_ply("float", &wide);
        let (obj, _) = io::to_bytes(&doc, Format::Obj).unwrap();
        let back = io::read_bytes(&obj, "v.obj", Some(Format::Obj)).unwrap();
        let normals = pool(&back, Semantic::Normal);
        let read: Vec<f64> = back
            .positions
            .iter()
            .enumerate()
            .flat_map(|(i, p)| p.to_array().into_iter().chain(normals.entry(i as u32, 3).unwrap()))
            .collect();
        let bits = |v: &[f64]| v.iter().map(|&x| (x as f32).to_bits()).collect::<Vec<_>>();
        proptest::prop_assert_eq!(bits(&read), bits(&wide), "{}", String::from_utf8_lossy(&obj));
    }
}

#[test]
fn splitting_vertices_makes_every_corner_agree_and_is_idempotent() {
    let doc = read("uv-seam-cube.obj");
    let n = io::vertices_to_split(&doc);
    assert_eq!(n, 7, "all cube corners but one sit on the seam");
    let split = io::split_vertices(&doc);
    assert!(split.check().is_ok());
    assert_eq!(io::vertices_to_split(&split), 0);
    assert_eq!(io::split_vertices(&split), split);
    let (_, report) = io::to_bytes(&split, Format::PlyBinaryLe).unwrap();
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    // Corners keep their texture coordinates; positions follow their vertex.
    for (c, (&v, &w)) in doc
        .faces
        .indices()
        .iter()
        .zip(split.faces.indices())
        .enumerate()
    {
        assert_eq!(
            doc.positions[v as usize], split.positions[w as usize],
            "corner {c}"
        );
    }
    assert_eq!(
        corner_index(&split, Semantic::Texcoord),
        corner_index(&doc, Semantic::Texcoord)
    );
}

#[test]
fn objects_and_groups_without_faces_survive_obj_to_obj() {
    let doc = read("empty-objects.obj");
    assert_eq!(
        doc.extras.obj.unused_states,
        [
            (0, "o before".to_string()),
            (0, "g empty-group".to_string())
        ]
    );
    assert_eq!(doc.extras.obj.trailing, ["o lamp"]);
    let (bytes, report) = io::to_bytes(&doc, Format::Obj).unwrap();
    assert!(report.dropped.is_empty(), "{:?}", report.dropped);
    let text = String::from_utf8(bytes.clone()).unwrap();
    for line in ["o before", "g empty-group", "o cube", "g tri", "o lamp"] {
        assert!(text.lines().any(|l| l == line), "{line}: {text}");
    }
    let mut back = io::read_bytes(&bytes, "e.obj", Some(Format::Obj)).unwrap();
    back.warnings = doc.warnings.clone();
    assert_eq!(back, doc);
    let (_, report) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    assert!(
        report
            .dropped
            .iter()
            .any(|d| d.contains("without faces (`o before`")),
        "{:?}",
        report.dropped
    );
}

/// `v x y z r g b a`: the alpha is kept (1 on lines without one), crosses
/// to PLY `alpha` and comes back as the seventh value.
#[test]
fn vertex_colours_with_alpha_cross_to_ply_and_back() {
    let doc = read("vertex-colors-alpha.obj");
    let alpha = |d: &Document| d.attributes.vertex().unwrap().scalar("alpha").cloned();
    assert_eq!(alpha(&doc), Some(Column::F32(vec![0.5, 1.0, 1.0, 1.0])));
    assert_eq!(doc.extras.obj.colored, [true, true, true, false]);
    let (ply, report) = io::to_bytes(&doc, Format::PlyAscii).unwrap();
    let text = String::from_utf8(ply.clone()).unwrap();
    assert!(text.contains("property float alpha\n"), "{text}");
    assert!(text.contains("\n0.0 0.0 0.0 1.0 0.0 0.0 0.5\n"), "{text}");
    assert_eq!(report.dropped.len(), 1, "{:?}", report.dropped); // the plain `v` line's black
    let back = io::read_bytes(&ply, "a.ply", None).unwrap();
    let (obj, _) = io::to_bytes(&back, Format::Obj).unwrap();
    let obj = String::from_utf8(obj).unwrap();
    assert!(obj.contains("v 0.0 0.0 0.0 1.0 0.0 0.0 0.5\n"), "{obj}");
    let again = io::read_bytes(obj.as_bytes(), "a.obj", None).unwrap();
    assert_eq!(alpha(&again), alpha(&doc));
}

/// A PLY's `obj_info` lines, kept by OBJ as `# obj_info …` comments, are
/// `obj_info` lines again in the PLY written from that OBJ.
#[test]
fn obj_info_survives_ply_to_obj_to_ply() {
    let ply = io::read(&fixture("texture-file.ply")).unwrap();
    assert_eq!(ply.extras.ply.obj_info, ["scanned by hand"]);
    let (obj, _) = io::to_bytes(&ply, Format::Obj).unwrap();
    let obj = io::read_bytes(&obj, "t.obj", None).unwrap();
    let (back, _) = io::to_bytes(&obj, Format::PlyAscii).unwrap();
    let back = String::from_utf8(back).unwrap();
    assert!(back.contains("\nobj_info scanned by hand\n"), "{back}");
    assert!(!back.contains("comment obj_info"), "{back}");
    // Also from an OBJ whose colours are table columns.
    let coloured = "# obj_info scanned\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0\nf 1 2 3\n";
    let obj = io::read_bytes(coloured.as_bytes(), "c.obj", None).unwrap();
    let (back, _) = io::to_bytes(&obj, Format::PlyAscii).unwrap();
    let back = String::from_utf8(back).unwrap();
    assert!(back.contains("\nobj_info scanned\n"), "{back}");
}

/// Materials whose images become `TextureFile` comments are carried: the
/// report says so under `converted`, and `dropped` does not name them.
#[test]
fn materials_carried_as_texture_files_are_not_reported_dropped() {
    let doc = read("materials-per-face.obj");
    let (_, report) = io::to_bytes(&doc, Format::PlyBinaryLe).unwrap();
    assert!(
        report.dropped.iter().all(|d| !d.contains("material")),
        "{:?}",
        report.dropped
    );
    assert!(
        report.converted.iter().any(|c| c.contains("`TextureFile`")),
        "{:?}",
        report.converted
    );
    // Groups are still named when the file has them besides materials.
    let mut grouped = doc.clone();
    grouped.extras.obj.states[1].group = Some("g1".into());
    let (_, report) = io::to_bytes(&grouped, Format::PlyBinaryLe).unwrap();
    assert!(
        report
            .dropped
            .iter()
            .any(|d| d.starts_with("OBJ objects, groups and smoothing groups")),
        "{:?}",
        report.dropped
    );
}

/// `float` normals written to OBJ with the f32's shortest digits are
/// `float` again in the PLY written from that OBJ, bit for bit.
#[test]
fn float_normals_come_back_float_through_obj() {
    use chimesh::io::attributes::{Column, PropertyData};
    let ply = io::read(&fixture("openmesh-torus-normals-colors-binary.ply")).unwrap();
    let nx = |d: &Document| match &d
        .attributes
        .element("vertex")
        .unwrap()
        .property("nx")
        .unwrap()
        .data
    {
        PropertyData::Scalar(c) => c.clone(),
        other => panic!("{other:?}"),
    };
    assert!(matches!(nx(&ply), Column::F32(_)));
    let (obj, _) = io::to_bytes(&ply, Format::Obj).unwrap();
    let obj = io::read_bytes(&obj, "t.obj", None).unwrap();
    let (back, _) = io::to_bytes(&obj, Format::PlyBinaryLe).unwrap();
    let back = io::read_bytes(&back, "t.ply", None).unwrap();
    assert!(nx(&back).same_bits(&nx(&ply)));
}

/// The storage rule of OBJ colours: `uchar` only when every value is
/// exactly k/255, `float` only when the f32's shortest digits read back
/// as every value, else `double`; each comes back as the text it was.
#[test]
fn obj_colours_are_stored_in_the_narrowest_type_that_gives_them_back() {
    type StoredAs = fn(&Column) -> bool;
    let cases: [(&str, StoredAs); 3] = [
        ("0.2 0.4 1", |c| matches!(c, Column::U8(v) if v[0] == 51)),
        ("0.3 0.4 1", |c| matches!(c, Column::F32(_))),
        ("0.30000001 0.4 1", |c| matches!(c, Column::F64(_))),
    ];
    for (rgb, stored_as) in cases {
        let text = format!("v 0 0 0 {rgb}\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        let doc = io::read_bytes(text.as_bytes(), "c.obj", None).unwrap();
        let red = doc.attributes.vertex().and_then(|e| e.scalar("red"));
        assert!(red.is_some_and(stored_as), "{rgb}: {red:?}");
        let canon = chimesh::canon::document_text(&doc, chimesh::canon::DEFAULT_PRECISION);
        assert!(canon.contains(&format!("0 0 0 | {rgb}\n")), "{canon}");
        assert!(canon.contains("1 0 0 | -\n"), "{canon}");
        let (bytes, _) = io::to_bytes(&doc, Format::Obj).unwrap();
        let back = io::read_bytes(&bytes, "back.obj", None).unwrap();
        assert_eq!(back, doc, "{}", String::from_utf8_lossy(&bytes));
    }
}
