//! The library as a user outside the crate sees it: only items re-exported
//! at the crate root (`chimesh::…`, no module paths), the way the front
//! page's quick start uses them.

use std::path::PathBuf;

use chimesh::{Domain, Error, Mesh, ReadOptions, SurfaceKind};

fn fixture(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(rel)
}

/// Every glued kind survives write → read in every format the extension
/// picks, with the report `chimesh info` would print for it.
#[test]
fn every_surface_round_trips_through_every_extension() {
    let dir = tempfile::tempdir().unwrap();
    let expected: [(SurfaceKind, i64, [&str; 3]); 7] = [
        (SurfaceKind::Disk, 1, ["Z", "0", "0"]),
        (SurfaceKind::Cylinder, 0, ["Z", "Z", "0"]),
        (SurfaceKind::Mobius, 0, ["Z", "Z", "0"]),
        (SurfaceKind::Torus, 0, ["Z", "Z^2", "Z"]),
        (SurfaceKind::Klein, 0, ["Z", "Z + Z/2", "0"]),
        (SurfaceKind::Rp2, 1, ["Z", "Z/2", "0"]),
        (SurfaceKind::Sphere, 2, ["Z", "0", "Z"]),
    ];
    for (kind, chi, homology) in expected {
        let mesh = chimesh::glue(kind, 0.2).unwrap();
        let report = chimesh::topology_report(&mesh);
        assert_eq!(report.euler_characteristic, chi, "{kind:?}");
        assert_eq!(chimesh::homology(&mesh).unwrap().to_strings(), homology);
        let text = chimesh::canonical_text(&mesh);
        for ext in ["ply", "obj", "off", "obj.gz"] {
            let path = dir.path().join(format!("{kind:?}.{ext}"));
            chimesh::write_mesh(&mesh, &path).unwrap();
            let back = chimesh::read_mesh(&path).unwrap();
            assert!(back.warnings.is_empty(), "{}", path.display());
            assert_eq!(
                chimesh::canonical_text(&back.mesh),
                text,
                "{}",
                path.display()
            );
        }
    }
}

#[test]
fn a_meshed_domain_and_a_poly_file_have_the_topology_of_their_domain() {
    let annulus = chimesh::mesh_domain(&Domain::annulus(24), 0.1).unwrap();
    let report = chimesh::topology_report(&annulus);
    assert_eq!((report.euler_characteristic, report.boundary_loops), (0, 2));
    let two_holes = chimesh::mesh_file(fixture("front/two_holes_cw.poly"), 0.2).unwrap();
    let report = chimesh::topology_report(&two_holes.mesh);
    assert_eq!(
        (report.euler_characteristic, report.boundary_loops),
        (-1, 3)
    );
}

#[test]
fn errors_name_what_failed_and_convert_with_the_question_mark() {
    fn pipeline(path: &std::path::Path) -> Result<Mesh, Error> {
        let read = chimesh::read_mesh_with(path, &ReadOptions::default().strict(true))?;
        let kind: SurfaceKind = "torus".parse()?;
        let _ = chimesh::glue(kind, 0.25)?;
        Ok(read.mesh)
    }
    let missing = fixture("topology/no-such-file.ply");
    let err = pipeline(&missing).unwrap_err();
    assert!(err.to_string().contains("no-such-file.ply"), "{err}");
    if let Err(e) = pipeline(&fixture("topology/torus.ply")) {
        panic!("a clean file and a fine enough torus: {e}");
    }
    // Too coarse to glue simplicially: the message says what would work.
    let err = chimesh::glue(SurfaceKind::Torus, 0.5).unwrap_err();
    assert!(matches!(err, Error::Surface(_)), "{err:?}");
    assert!(err.to_string().contains("largest h that works"), "{err}");
    let err = chimesh::glue_word("", 0.1).unwrap_err();
    assert!(matches!(err, Error::Word(_)), "{err:?}");
}
