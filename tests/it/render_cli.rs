//! `chimesh view` as a user runs it.

use std::path::Path;

use chimesh::glam::dvec3;
use chimesh::io::{self, Document, Format};
use chimesh::Mesh;
use quick_xml::events::Event;
use quick_xml::Reader;

use crate::common;
use common::{chimesh, stderr};

/// Filled polygons in a document that must parse as XML.
fn filled_polygons(svg: &str) -> usize {
    let mut reader = Reader::from_str(svg);
    let mut n = 0;
    loop {
        match reader.read_event().unwrap() {
            Event::Empty(e) if e.name().as_ref() == b"polygon" => {
                let filled = e
                    .attributes()
                    .map(|a| a.unwrap())
                    .any(|a| a.key.as_ref() == b"fill" && a.value.as_ref() != b"none");
                n += usize::from(filled);
            }
            Event::Eof => return n,
            _ => {}
        }
    }
}

/// A tetrahedron, written in `format` to `path`.
fn write_tetrahedron(path: &Path, format: Format) -> Mesh {
    let p = vec![
        dvec3(0., 0., 0.),
        dvec3(1., 0., 0.),
        dvec3(0., 1., 0.),
        dvec3(0., 0., 1.),
    ];
    let mesh = Mesh::from_triangles(p, &[[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]).unwrap();
    io::write(path, &Document::from_mesh(&mesh), format).unwrap();
    mesh
}

#[test]
fn view_renders_a_file_in_3d_and_flat() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("tet.obj");
    let mesh = write_tetrahedron(&input, Format::Obj);
    let out_svg = dir.path().join("tet.svg");
    let (inp, outp) = (input.to_str().unwrap(), out_svg.to_str().unwrap());
    for extra in [
        &[][..],
        &["--wireframe"],
        &["--orthographic", "--no-back-tint"],
        &["--flat", "--label"],
    ] {
        let mut args = vec!["view", inp, "-o", outp];
        args.extend_from_slice(extra);
        let out = chimesh(&args);
        assert_eq!(out.status.code(), Some(0), "{extra:?}: {}", stderr(&out));
        let svg = std::fs::read_to_string(&out_svg).unwrap();
        assert_eq!(filled_polygons(&svg), mesh.n_faces(), "{extra:?}");
        assert!(svg.contains("tet.obj"), "the file name is the title");
        if extra.contains(&"--flat") {
            assert!(svg.contains(">v3</text>") && svg.contains("minimum angle per face"));
        }
    }
    // Same input, same bytes.
    chimesh(&["view", inp, "-o", outp]);
    let a = std::fs::read(&out_svg).unwrap();
    chimesh(&["view", inp, "-o", outp]);
    assert_eq!(a, std::fs::read(&out_svg).unwrap());
}

#[test]
fn view_refuses_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("tet.ply");
    write_tetrahedron(&input, Format::PlyAscii);
    let inp = input.to_str().unwrap();

    let png = dir.path().join("x.png");
    let out = chimesh(&["view", inp, "-o", png.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("give an output name ending in .svg"),
        "{}",
        stderr(&out)
    );
    assert!(!png.exists());

    let svg = dir.path().join("x.svg");
    let out = chimesh(&["view", inp, "-o", svg.to_str().unwrap(), "--label"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--label needs --flat"));

    let missing = dir.path().join("missing.ply");
    let out = chimesh(&[
        "view",
        missing.to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("missing.ply"), "{}", stderr(&out));

    let garbage = dir.path().join("bad.ply");
    std::fs::write(
        &garbage,
        "ply\nformat ascii 1.0\nelement vertex 1\nend_header\n",
    )
    .unwrap();
    let out = chimesh(&[
        "view",
        garbage.to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("bad.ply"), "{}", stderr(&out));
    assert!(!svg.exists(), "nothing written on failure");
}
