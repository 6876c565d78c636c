//! Issue #16's quality items: `min_angle` targets (Triangle's `-q`) and
//! small input angles. Every mesh is checked by `mesh_support::check_pslg_mesh`
//! and `mesh_support::check_min_angles`: no angle below the smallest input
//! corner, and the target reached away from corners smaller than it.

use crate::mesh_support;

use chimesh::front::sizing::DEFAULT_GRADE;
use chimesh::front::{
    mesh_pslg, Domain, MeshError, Pslg, PslgError, PslgOptions, Sizing, MAX_MIN_ANGLE,
};
use glam::DVec2;
use proptest::prelude::*;

fn fixture(name: &str) -> Pslg {
    let path = format!("{}/fixtures/front/{name}", env!("CARGO_MANIFEST_DIR"));
    Pslg::read(std::path::Path::new(&path)).unwrap().0
}

fn opts(h: f64, min_angle: f64) -> PslgOptions {
    let mut o = PslgOptions::new(h);
    o.mesh = o.mesh.audit(true);
    o.mesh = o.mesh.min_angle(min_angle);
    o
}

/// The area inside the PSLG's first ring of `outer` segments minus the
/// rings after it (every ring anticlockwise, as the generated fixtures are).
fn ring_area(g: &Pslg, outer: usize) -> f64 {
    let cross = |k: usize| {
        let s = &g.segments[k];
        g.vertices[s.a].p.perp_dot(g.vertices[s.b].p) / 2.0
    };
    let sign = |k: usize| if k < outer { 1.0 } else { -1.0 };
    (0..g.segments.len()).map(|k| sign(k) * cross(k)).sum()
}

/// Meshes `g` and runs both checks; returns what the angle check measured.
fn check(
    g: &Pslg,
    area: f64,
    h: f64,
    target: f64,
    reach: &dyn Fn(f64) -> f64,
) -> mesh_support::AngleFigures {
    let out = mesh_pslg(g, &opts(h, target)).unwrap_or_else(|e| panic!("h {h}: {e}"));
    mesh_support::check_pslg_mesh(g, &out, area, 1);
    mesh_support::check_min_angles(g, &out, target, reach)
}

/// Where a corner of α forces angles below the target: the stretch of
/// the wedge narrower than `k` h (width r·sin α at distance r).
fn narrow(h: f64, k: f64) -> impl Fn(f64) -> f64 {
    move |alpha: f64| k * h / alpha.to_radians().sin()
}

/// Meshes `g` at `target` and checks that every angle reaches it.
fn reaches(g: &Pslg, area: f64, chi: i64, h: f64, target: f64) {
    let out = mesh_pslg(g, &opts(h, target)).unwrap_or_else(|e| panic!("h {h}: {e}"));
    mesh_support::check_pslg_mesh(g, &out, area, chi);
    let a = mesh_support::check_min_angles(g, &out, target, &|_| 0.0);
    assert!(a.mesh_min >= target, "{target}°, h {h}: {a:?}");
}

#[test]
fn the_target_is_reached_on_the_square_and_domains_with_holes() {
    let square = Pslg::from_domain(&Domain::square(1.0));
    let two_holes = fixture("two_holes_cw.poly");
    let island = fixture("island.poly");
    for h in [0.1, 0.05] {
        for target in [20.0, 25.0, 30.0] {
            reaches(&square, 1.0, 1, h, target);
            reaches(&two_holes, 6.0 - 0.35 - 0.35, -1, h, target);
        }
        // Above 30° the cleanup does not always clear the target: two_holes_cw
        // stops at 32.89° for 33° at h = 0.05 (README: "Minimum angle").
        reaches(&square, 1.0, 1, h, 33.0);
        reaches(&island, 6.0, 1, h, 33.0);
    }
}

#[test]
fn a_target_outside_0_to_the_maximum_is_refused() {
    let square = Pslg::from_domain(&Domain::square(1.0));
    for bad in [
        0.0,
        -5.0,
        MAX_MIN_ANGLE + 0.5,
        60.0,
        f64::NAN,
        f64::INFINITY,
    ] {
        let err = mesh_pslg(&square, &opts(0.1, bad)).unwrap_err();
        assert!(
            matches!(err, PslgError::Mesh(MeshError::BadMinAngle(_))),
            "{bad}: {err}"
        );
        assert!(err.is_bad_input());
        assert!(err.to_string().contains("at most 34"), "{err}");
    }
    assert!(mesh_pslg(&square, &opts(0.1, MAX_MIN_ANGLE)).is_ok());
}

/// The wedges, the star and the slit at small angles: the checker finds
/// the fixture's smallest corner, and no angle is below it.
#[test]
fn small_input_angles_are_never_undercut() {
    let wedge_area = |deg: f64| 0.5 * deg.to_radians().sin();
    for (name, smallest, area) in [
        ("wedge4.poly", 4.0, wedge_area(4.0)),
        ("wedge10.poly", 10.0, wedge_area(10.0)),
        ("wedge20.poly", 20.0, wedge_area(20.0)),
        ("star_small.poly", 8.0, 1.0),
        ("slit_angle.poly", 10.0, 1.0),
    ] {
        let g = fixture(name);
        for h in [0.1, 0.05, 0.03] {
            let a = check(&g, area, h, 30.0, &narrow(h, 3.0));
            assert!(
                (a.input_min - smallest).abs() < 1e-9,
                "{name}: corners from {}",
                a.input_min
            );
        }
    }
}

/// A 4° corner opening into a square far from it: the corner's floor
/// holds only near it (within its short side, length 1); the square
/// reaches the 30° target.
#[test]
fn a_small_corner_lowers_no_angle_far_from_it() {
    let g = fixture("wedge4_far.poly");
    let area = ring_area(&g, 5);
    for h in [0.1, 0.05] {
        let a = check(&g, area, h, 30.0, &|_| 1.0);
        assert!(
            (a.input_min - 4.0).abs() < 1e-9,
            "corners from {}",
            a.input_min
        );
        assert!(a.far_min >= 30.0, "h {h}: {a:?}");
    }
}

/// Twelve notched islands: lake corners of 15°–20° in narrow wedges whose
/// sides are in pieces growing away from the tip (graded field) or of h
/// (grade 1). Closing such a wedge across leaves a strip triangle thinner
/// than the corner (13.98° by a 15.1° corner at the default grade before
/// the cleanup tried points just across a side); no angle may be below the
/// smallest corner, at either field.
#[test]
fn notched_islands_never_undercut_their_corners() {
    let g = fixture("sharp_islands.poly");
    // The islands are clockwise: every ring's signed area, summed, is the lake's.
    let area = ring_area(&g, g.segments.len());
    for (h, grade) in [(0.05, 1.0), (0.03, 1.0), (0.03, DEFAULT_GRADE)] {
        let mut o = opts(h, 30.0);
        o.mesh = o.mesh.sizing(Sizing {
            grade,
            ..Sizing::default()
        });
        let out = mesh_pslg(&g, &o).unwrap_or_else(|e| panic!("h {h}, grade {grade}: {e}"));
        mesh_support::check_pslg_mesh(&g, &out, area, -11);
        let a = mesh_support::check_min_angles(&g, &out, 30.0, &narrow(h, 3.0));
        assert!(
            a.input_min > 14.9 && a.input_min < 15.0,
            "h {h}, grade {grade}: corners from {}",
            a.input_min
        );
    }
}

/// Archipelago variants (tools/gen-bench-domains.py's lake of 30 islands
/// from LCG seeds 2 and 8): no lake corner below 120°, islands 0.01 from
/// each other and from the shore. Seed 8 at the default grade keeps the
/// 30° promise (a guard: 28.43° in a build from before session 7's
/// merges). Seed 2 at grade 1, where the 0.01 gaps are far narrower
/// than the shore's 0.03 pieces (a sizing case, as the airfoil gap), got
/// 7.81° while the front's last-resort point could land 0.002 off a shore
/// edge (no flip repairs a triangle on a boundary edge whose apex is that
/// close); 19.01° now.
#[test]
fn archipelago_variants_keep_clear_of_shore_edges() {
    for (name, grade, bound) in [
        ("archipelago_s8.poly", DEFAULT_GRADE, 30.0),
        ("archipelago_s2.poly", 1.0, 15.0),
    ] {
        let g = fixture(name);
        let area = ring_area(&g, 96);
        let mut o = opts(0.03, 30.0);
        o.mesh = o.mesh.sizing(Sizing {
            grade,
            ..Sizing::default()
        });
        let out = mesh_pslg(&g, &o).unwrap_or_else(|e| panic!("{name}: {e}"));
        mesh_support::check_pslg_mesh(&g, &out, area, -29);
        let a = mesh_support::check_min_angles(&g, &out, bound, &|_| 0.0);
        assert!(a.input_min > 120.0, "{name}: corners from {}", a.input_min);
        assert!(a.mesh_min >= bound, "{name}: {a:?}");
    }
}

/// Two airfoil elements 0.002 apart, their outlines in pieces of about
/// 0.005–0.02: far finer than h, so the gap is a sizing problem (issue
/// #17's graded sizes); the mesh must still be valid and conform. Its
/// corners are the box's 90° (the trailing edges' 16.5° lie inside the
/// holes: from the domain they are reflex).
#[test]
fn the_airfoil_gap_meshes_and_conforms() {
    let g = fixture("airfoil_gap.poly");
    let area = ring_area(&g, 4);
    let out = mesh_pslg(&g, &opts(0.05, 30.0)).unwrap();
    mesh_support::check_pslg_mesh(&g, &out, area, -1);
    let corners = mesh_support::input_corners(&g, &out.out.mesh);
    let smallest = corners.iter().map(|c| c.1).fold(360.0, f64::min);
    assert!((smallest - 90.0).abs() < 1e-9, "{smallest}");
    assert!(
        corners.iter().any(|c| c.1 > 343.0 && c.1 < 344.0),
        "no trailing edge"
    );
    // Today's figure (7.23°, as before this work): a guard against the
    // front's last-resort levels taking worse choices in the gap.
    assert!(
        out.out.quality.min_angle > 7.0,
        "{}",
        out.out.quality.min_angle
    );
}

/// A wedge of `deg` with sides `len` long, rotated by `turn` radians.
fn wedge(deg: f64, len: f64, turn: f64) -> Pslg {
    let at = |a: f64| DVec2::new(a.cos(), a.sin()) * len;
    let (p, q) = (at(turn), at(turn + deg.to_radians()));
    Pslg::from_parts(
        &[(0.0, 0.0), (p.x, p.y), (q.x, q.y)],
        &[(0, 1), (1, 2), (2, 0)],
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Random wedges from 2° to 50°, any size and turn, at any h: never an
    /// angle below the wedge's.
    #[test]
    fn random_wedges(deg in 2.0f64..50.0, len in 0.3f64..3.0, turn in 0.0f64..std::f64::consts::TAU, parts in 4.0f64..40.0) {
        let g = wedge(deg, len, turn);
        let area = 0.5 * len * len * deg.to_radians().sin();
        let h = len / parts;
        let out = mesh_pslg(&g, &opts(h, 30.0)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        mesh_support::check_pslg_mesh(&g, &out, area, 1);
        mesh_support::check_min_angles(&g, &out, 30.0, &|_| f64::INFINITY);
    }
}
