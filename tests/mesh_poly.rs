//! `.poly` domains from fixtures/front: good ones mesh validly, bad ones get
//! an error naming the place.

mod mesh_support;

use std::path::Path;

use chimesh::front::{mesh_polygon, Domain, MeshOptions};

fn fixture(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/front")
        .join(name)
}

#[test]
fn good_poly_files_mesh() {
    for (name, holes, area) in [
        ("square_hole.poly", 1, 12.0),
        ("two_holes_cw.poly", 2, 6.0 - 0.35 - 0.35),
    ] {
        let d = Domain::read_poly(&fixture(name)).unwrap();
        assert_eq!(d.holes.len(), holes);
        assert!((d.area() - area).abs() < 1e-12, "{name}: area {}", d.area());
        for h in [0.5, 0.2, 0.1] {
            let out = mesh_polygon(
                &d,
                &MeshOptions {
                    audit: true,
                    ..MeshOptions::new(h)
                },
            )
            .unwrap();
            mesh_support::check_triangulation(&d, &out);
        }
    }
}

#[test]
fn bad_poly_files_are_named_errors() {
    for (name, needle) in [
        ("empty.poly", "the file is empty"),
        ("bowtie.poly", "segment 1 and segment 3 intersect"),
        ("unclosed.poly", "not closed at vertex 1"),
        ("nan.poly", "nan.poly:3: coordinate is not a finite number"),
        ("overlap.poly", "segment 1 and segment 2 overlap"),
        ("zero_length.poly", "segment 2 has zero length"),
        (
            "hole_outside.poly",
            "hole point 2 at (5, 5) lies in no hole",
        ),
    ] {
        let err = Domain::read_poly(&fixture(name)).unwrap_err().to_string();
        assert!(
            err.contains(needle),
            "{name}: got `{err}`, expected it to contain `{needle}`"
        );
        assert!(
            err.contains(name),
            "{name}: the error must name the file: `{err}`"
        );
    }
    let missing = Domain::read_poly(&fixture("no-such.poly"))
        .unwrap_err()
        .to_string();
    assert!(
        missing.contains("cannot read") && missing.contains("no-such.poly"),
        "{missing}"
    );
}
