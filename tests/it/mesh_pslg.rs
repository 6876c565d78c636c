//! Planar straight-line graphs: internal segments, slits, junctions, holes
//! eaten up to segments, islands, several parts, regions. Every mesh is
//! checked by `mesh_support::check_pslg_mesh`.

use crate::mesh_support;

use chimesh::front::{mesh_pslg, Pslg, PslgOptions, Region};
use glam::DVec2;

fn graph(points: &[(f64, f64)], segs: &[(usize, usize)]) -> Pslg {
    Pslg::from_parts(points, segs)
}

const SQUARE: [(f64, f64); 4] = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)];
const SQUARE_SEGS: [(usize, usize); 4] = [(0, 1), (1, 2), (2, 3), (3, 0)];

fn square_with(extra_pts: &[(f64, f64)], extra: &[(usize, usize)]) -> Pslg {
    let mut pts = SQUARE.to_vec();
    pts.extend_from_slice(extra_pts);
    let mut segs = SQUARE_SEGS.to_vec();
    segs.extend_from_slice(extra);
    graph(&pts, &segs)
}

fn opts(h: f64) -> PslgOptions {
    let mut o = PslgOptions::new(h);
    o.mesh = o.mesh.audit(true);
    o
}

#[test]
fn a_chord_splits_the_square_into_two_regions() {
    let g = square_with(&[(0.5, 0.), (0.5, 1.)], &[(4, 5)]);
    for h in [0.3, 0.1, 0.05] {
        let out = mesh_pslg(&g, &opts(h)).unwrap_or_else(|e| panic!("h {h}: {e}"));
        mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    }
}

#[test]
fn a_slit_from_the_boundary_and_a_free_crack() {
    // A slit from the bottom edge's midpoint up to the centre, and a free
    // crack near the top: both sides of each are meshed.
    let g = square_with(
        &[(0.5, 0.), (0.5, 0.5), (0.2, 0.8), (0.7, 0.75)],
        &[(4, 5), (6, 7)],
    );
    for h in [0.2, 0.1, 0.04] {
        let out = mesh_pslg(&g, &opts(h)).unwrap_or_else(|e| panic!("h {h}: {e}"));
        mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    }
}

#[test]
fn a_t_junction_and_a_star_of_eight() {
    let t = square_with(
        &[(0.5, 0.), (0.5, 0.6), (0., 0.6), (1., 0.6)],
        &[(4, 5), (6, 5), (5, 7)],
    );
    let out = mesh_pslg(&t, &opts(0.08)).unwrap();
    mesh_support::check_pslg_mesh(&t, &out, 1.0, 1);
    let mut pts = vec![(0.5, 0.5)];
    let mut segs = Vec::new();
    for k in 0..8 {
        let a = k as f64 * std::f64::consts::TAU / 8.0;
        pts.push((0.5 + 0.3 * a.cos(), 0.5 + 0.3 * a.sin()));
        segs.push((4, 5 + k));
    }
    let star = square_with(&pts, &segs);
    for h in [0.1, 0.04] {
        let out = mesh_pslg(&star, &opts(h)).unwrap_or_else(|e| panic!("h {h}: {e}"));
        mesh_support::check_pslg_mesh(&star, &out, 1.0, 1);
    }
}

#[test]
fn an_island_in_a_hole_and_two_parts() {
    // Square, hole [0.2, 0.8]², island [0.4, 0.6]² inside the hole, and a
    // second part [2, 3] × [0, 1].
    let ring = |lo: f64, hi: f64| vec![(lo, lo), (hi, lo), (hi, hi), (lo, hi)];
    let mut pts = SQUARE.to_vec();
    pts.extend(ring(0.2, 0.8));
    pts.extend(ring(0.4, 0.6));
    pts.extend([(2., 0.), (3., 0.), (3., 1.), (2., 1.)]);
    let mut segs = Vec::new();
    for r in 0..4 {
        for i in 0..4 {
            segs.push((4 * r + i, 4 * r + (i + 1) % 4));
        }
    }
    let mut g = graph(&pts, &segs);
    g.holes.push(DVec2::new(0.3, 0.3));
    let out = mesh_pslg(&g, &opts(0.05)).unwrap();
    let area = 1.0 - 0.36 + 0.04 + 1.0;
    // Components: the ring (χ 0), the island (1), the second square (1).
    mesh_support::check_pslg_mesh(&g, &out, area, 2);
}

#[test]
fn regions_carry_attributes_and_area_limits() {
    let mut g = square_with(&[(0.5, 0.), (0.5, 1.)], &[(4, 5)]);
    g.regions.push(Region {
        p: DVec2::new(0.25, 0.5),
        attribute: 7.0,
        max_area: 0.001,
    });
    g.regions.push(Region {
        p: DVec2::new(0.75, 0.5),
        attribute: -2.5,
        max_area: 0.0,
    });
    let out = mesh_pslg(&g, &opts(0.2)).unwrap();
    mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    mesh_support::check_regions(&out, &|p: DVec2| if p.x < 0.5 { 1 } else { 2 });
    mesh_support::check_area_limits(&out, None);
}

fn fixture(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/front")
        .join(name)
}

/// Each fixture of a PSLG feature meshes, conforms, and keeps its area,
/// χ and (where it has regions) attributes and area limits.
#[test]
fn pslg_fixtures_mesh_and_conform() {
    for (name, hull, area, chi, warnings) in [
        ("slit.poly", false, 1.0, 1, 0),
        ("tjunction.poly", false, 1.0, 1, 0),
        ("star8.poly", false, 1.0, 1, 0),
        ("island.poly", false, 9.0 - 4.0 + 1.0, 1, 0),
        ("two_parts.poly", false, 1.0 + 0.5, 2, 0),
        ("regions.poly", false, 2.0, 1, 0),
        ("companion.poly", false, 12.0, 0, 0),
        ("duplicates.poly", false, 1.0, 1, 1),
        ("crossing.poly", false, 1.0, 1, 1),
        ("points.node", true, 5.125, 1, 0),
        ("open.poly", true, 4.0, 1, 0),
    ] {
        let (g, kind) = Pslg::read(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut o = opts(0.05);
        o.convex_hull = hull;
        assert_eq!(
            kind == chimesh::front::PslgKind::PointSet,
            name.ends_with(".node")
        );
        let out = mesh_pslg(&g, &o).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(out.warnings.len(), warnings, "{name}: {:?}", out.warnings);
        mesh_support::check_pslg_mesh(&g, &out, area, chi);
        mesh_support::check_area_limits(&out, None);
        // Every input vertex is a mesh vertex (interior points included).
        for v in &g.vertices {
            assert!(
                out.out.mesh.positions().iter().any(|p| p.truncate() == v.p),
                "{name}: vertex {} missing",
                v.p
            );
        }
        // No fixture has an input angle below 45°: the 30° guarantee holds;
        // the seams along internal segments cost some mean quality.
        let q = &out.out.quality;
        assert!(q.min_angle >= 30.0, "{name}: min angle {}", q.min_angle);
        assert!(q.mean_q >= 0.96, "{name}: mean q {}", q.mean_q);
    }
    let (g, _) = Pslg::read(&fixture("regions.poly")).unwrap();
    let out = mesh_pslg(&g, &opts(0.1)).unwrap();
    mesh_support::check_regions(&out, &|p: DVec2| if p.x < 1.0 { 1 } else { 2 });
}

#[test]
fn max_area_bounds_every_triangle() {
    let g = square_with(&[], &[]);
    let mut o = opts(0.3);
    o.max_area = Some(0.002);
    let out = mesh_pslg(&g, &o).unwrap();
    mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    mesh_support::check_area_limits(&out, Some(0.002));
}

#[test]
fn bad_graphs_are_errors_naming_the_line() {
    let parse = |t: &str| {
        Pslg::parse_poly_with(t, "t.poly", &|| {
            Err(chimesh::front::DomainError::Pslg("no .node".into()))
        })
    };
    let run = |t: &str| {
        mesh_pslg(&parse(t).unwrap(), &opts(0.1))
            .unwrap_err()
            .to_string()
    };
    let sq = "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n";
    let hole_outside = format!("{sq}1\n0 5 5\n");
    assert!(run(&hole_outside).contains("t.poly:12: hole point 0 at (5, 5) lies in no region"));
    let region_outside = format!("{sq}0\n1\n0 -1 0.5 3 0\n");
    assert!(run(&region_outside).contains("t.poly:13: region point 0 at (-1, 0.5) lies outside"));
    let missing = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 3\n";
    assert!(parse(missing)
        .unwrap_err()
        .to_string()
        .contains("t.poly:6: segment 0 names vertex 3"));
}
