use std::error::Error as _;
use std::path::{Path, PathBuf};

use glam::DVec2;

use super::*;
use crate::io::{IoError, WarningKind};
use crate::FaceList;

fn fixture(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(rel)
}

#[test]
fn read_mesh_builds_the_fixture_and_its_report_names_the_torus() {
    let read = read_mesh(fixture("topology/torus.ply")).unwrap();
    assert!(read.warnings.is_empty());
    assert!(read.mesh.validate().is_ok());
    let report = topology_report(&read.mesh);
    assert_eq!(report.euler_characteristic, 0);
    assert_eq!(report.orientable, Some(true));
    assert_eq!(report.surface, Some(vec!["torus".to_string()]));
}

#[test]
fn read_mesh_returns_quirks_and_strict_refuses_them() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("quirk.obj");
    std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nfrobnicate 1\nf 1 2 3\n").unwrap();
    let read = read_mesh(&path).unwrap();
    let kinds: Vec<_> = read.warnings.iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [WarningKind::UnknownStatement]);
    assert_eq!(read.mesh.n_faces(), 1);
    let strict = read_mesh_with(&path, &ReadOptions::default().strict(true)).unwrap_err();
    assert!(matches!(strict, Error::Io(_)), "{strict:?}");
    assert!(strict.to_string().contains("quirk.obj"), "{strict}");
}

#[test]
fn a_face_that_cannot_be_built_is_placed_in_its_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("far.obj");
    std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n").unwrap();
    let err = read_mesh(&path).unwrap_err();
    let Error::Io(IoError::Build { at, .. }) = &err else {
        panic!("expected a placed build error, got {err:?}");
    };
    assert!(at.is_some(), "the face's line is found again: {err}");
    assert!(err.to_string().contains("far.obj"), "{err}");
    // The chain goes on to the build error itself.
    let source = err.source().expect("a build error has a source");
    assert!(source.downcast_ref::<crate::mesh::BuildError>().is_some());
}

#[test]
fn write_mesh_round_trips_through_every_extension() {
    let torus = glue(SurfaceKind::Torus, 0.25).unwrap();
    let text = canonical_text(&torus);
    let dir = tempfile::tempdir().unwrap();
    for name in ["t.ply", "t.obj", "t.off", "t.ply.gz", "t.OBJ"] {
        let path = dir.path().join(name);
        let report = write_mesh(&torus, &path).unwrap();
        assert!(report.dropped.is_empty(), "{name}: {:?}", report.dropped);
        let back = read_mesh(&path).unwrap();
        assert_eq!(canonical_text(&back.mesh), text, "{name}");
    }
    // STL stores f32 corners: the topology survives, the last bits do not.
    let stl = dir.path().join("t.stl");
    write_mesh(&torus, &stl).unwrap();
    let back = read_mesh(&stl).unwrap().mesh;
    let (a, b) = (topology_report(&back), topology_report(&torus));
    assert_eq!((a.faces, a.homology_z), (b.faces, b.homology_z));
}

#[test]
fn write_mesh_refuses_a_name_without_a_format_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mesh.xyz");
    let square = mesh_domain(&Domain::square(1.0), 0.5).unwrap();
    let err = write_mesh(&square, &path).unwrap_err();
    assert!(matches!(err, Error::UnknownExtension { .. }), "{err:?}");
    assert!(err.to_string().contains("mesh.xyz"), "{err}");
    assert!(!path.exists());
}

#[test]
fn write_mesh_names_the_mesh_data_it_leaves_out() {
    let meshed = mesh_file(fixture("front/square_hole.poly"), 0.5).unwrap();
    assert!(
        !meshed.mesh.data().is_empty(),
        "a .poly's segments are constraints"
    );
    let dir = tempfile::tempdir().unwrap();
    let report = write_mesh(&meshed.mesh, dir.path().join("m.ply")).unwrap();
    assert_eq!(report.dropped.len(), 1, "{:?}", report.dropped);
    assert!(report.dropped[0].contains("markers"));
}

#[test]
fn canonical_text_does_not_depend_on_face_order_or_rotation() {
    let p = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (2.0, 0.5)];
    let positions: Vec<_> = p
        .iter()
        .map(|&(x, y)| DVec2::new(x, y).extend(0.0))
        .collect();
    let faces = |t: &[[u32; 3]]| FaceList::from_triangles(t);
    let a = Mesh::from_faces(
        positions.clone(),
        &faces(&[[0, 1, 2], [0, 2, 3], [1, 4, 2]]),
    )
    .unwrap();
    let b = Mesh::from_faces(
        positions.clone(),
        &faces(&[[4, 2, 1], [2, 3, 0], [1, 2, 0]]),
    )
    .unwrap();
    assert_eq!(canonical_text(&a), canonical_text(&b));
    // A different mesh on the same points has a different text.
    let c = Mesh::from_faces(positions, &faces(&[[0, 1, 3], [1, 2, 3], [1, 4, 2]])).unwrap();
    assert_ne!(canonical_text(&a), canonical_text(&c));
}

#[test]
fn homology_of_the_glued_surfaces_and_words() {
    let cases: [(Mesh, [&str; 3]); 4] = [
        (glue(SurfaceKind::Torus, 0.2).unwrap(), ["Z", "Z^2", "Z"]),
        (glue(SurfaceKind::Rp2, 0.2).unwrap(), ["Z", "Z/2", "0"]),
        (glue_word("abABcdCD", 0.2).unwrap(), ["Z", "Z^4", "Z"]),
        (glue_word("aaa", 0.2).unwrap(), ["Z", "Z/3", "0"]),
    ];
    for (mesh, expected) in cases {
        let h = homology(&mesh).unwrap();
        assert_eq!(h.to_strings(), expected);
        // The report's closed forms or elimination agree with the exact path.
        assert_eq!(topology_report(&mesh).homology_z, h.to_strings());
    }
}

#[test]
fn glue_refuses_bad_sizes_names_and_words() {
    assert!(matches!(
        glue(SurfaceKind::Torus, 0.0),
        Err(Error::Surface(_))
    ));
    assert!(matches!(glue_word("a1!", 0.1), Err(Error::Word(_))));
    let parsed: Result<Mesh, Error> = "doughnut"
        .parse::<SurfaceKind>()
        .map_err(Error::from)
        .and_then(|k| glue(k, 0.1));
    let err = parsed.unwrap_err();
    assert!(matches!(err, Error::UnknownKind(_)));
    assert!(err.to_string().contains("doughnut"), "{err}");
}

#[test]
fn mesh_domain_triangulates_and_refuses_a_bad_h() {
    let mesh = mesh_domain(&Domain::lshape(), 0.1).unwrap();
    assert!(mesh.validate().is_ok());
    let report = topology_report(&mesh);
    assert_eq!((report.euler_characteristic, report.boundary_loops), (1, 1));
    assert!(matches!(
        mesh_domain(&Domain::lshape(), -1.0),
        Err(Error::Mesh(crate::front::MeshError::BadSize(_)))
    ));
}

#[test]
fn mesh_file_meshes_a_point_sets_hull_and_places_a_bad_line() {
    let hull = mesh_file(fixture("front/points.node"), 0.3).unwrap();
    assert_eq!(topology_report(&hull.mesh).euler_characteristic, 1);
    let err = mesh_file(fixture("front/nan.poly"), 0.3).unwrap_err();
    assert!(matches!(err, Error::Domain(_)), "{err:?}");
    assert!(err.to_string().contains("nan.poly:3"), "{err}");
}
