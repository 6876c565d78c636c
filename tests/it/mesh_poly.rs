//! `.poly` domains from fixtures/front: good ones mesh validly, bad ones get
//! an error naming the place.

use crate::mesh_support;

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
            let out = mesh_polygon(&d, &MeshOptions::new(h).audit(true)).unwrap();
            mesh_support::check_triangulation(&d, &out);
            // Meshed in a unit frame (factor 1/4 here), reported in its own.
            assert!(
                (out.quality.area - area).abs() < 1e-9 * area,
                "{name}: {}",
                out.quality.area
            );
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

/// `huge.poly` and `tiny.poly` are `square_hole.poly` at 10³⁰⁰ and 10⁻³⁰⁰:
/// their segment lengths overflow (or their products underflow) in their
/// own frame. They mesh exactly as their unit-size copy does, scaled.
#[test]
fn extreme_coordinates_mesh_as_their_unit_size_copy() {
    for (name, h) in [("huge.poly", 5e299), ("tiny.poly", 5e-301)] {
        let d = Domain::read_poly(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        // 2^k brings the largest coordinate (4·10^±300) into [1, 2).
        let k = -(d.outer[2].x.log2().floor() as i32);
        let scale = |x: f64| x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
        let unit = Domain::from_loops(
            d.loops()
                .map(|l| l.iter().map(|p| p.map(scale)).collect())
                .collect(),
        )
        .unwrap_or_else(|e| panic!("{name} scaled: {e}"));
        let opts = |h: f64| MeshOptions::new(h).audit(true);
        let out = mesh_polygon(&d, &opts(h)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let reference = mesh_polygon(&unit, &opts(scale(h))).unwrap();
        mesh_support::check_triangulation(&unit, &reference);
        assert_eq!(
            out.mesh.to_face_list(),
            reference.mesh.to_face_list(),
            "{name}"
        );
        for (p, q) in out.mesh.positions().iter().zip(reference.mesh.positions()) {
            assert_eq!(p.truncate().map(scale), q.truncate(), "{name}");
        }
        // The input vertices are kept bit for bit.
        for v in &d.outer {
            assert!(
                out.mesh.positions().iter().any(|p| p.truncate() == *v),
                "{name}: {v} moved"
            );
        }
    }
}

/// At a size the extreme domains cannot be meshed at, they are refused
/// with a reason, never looped on or aborted.
#[test]
fn extreme_coordinates_at_an_impossible_size_are_refused() {
    for (name, h, needle) in [
        ("huge.poly", 0.05, "too fine"),
        ("huge.poly", 1e290, "would need about"),
        ("tiny.poly", 1e-320, "too fine"),
        ("tiny.poly", 4e-309, "would need about"),
    ] {
        let d = Domain::read_poly(&fixture(name)).unwrap();
        let err = mesh_polygon(&d, &MeshOptions::new(h)).unwrap_err();
        assert!(err.is_bad_input(), "{name}: {err}");
        assert!(err.to_string().contains(needle), "{name} at {h}: {err}");
    }
}
