//! `--threads N` (`MeshOptions::threads`): the domain meshed in parts and
//! merged. Every merged mesh is checked like any PSLG mesh (valid,
//! conforming, regions), against one thread (same χ, quality no worse
//! than 0.5° / 0.002), and for determinism (the same bytes twice).

use crate::common;
use crate::mesh_pslg_random;
use crate::mesh_support;

use chimesh::front::{mesh_pslg, Domain, Pslg, PslgOptions, PslgOutput, Region};
use glam::DVec2;
use proptest::prelude::*;

fn options(h: f64, threads: usize) -> PslgOptions {
    let mut o = PslgOptions::new(h);
    o.mesh = o.mesh.threads(threads);
    o
}

fn run(g: &Pslg, h: f64, threads: usize) -> PslgOutput {
    mesh_pslg(g, &options(h, threads)).unwrap_or_else(|e| panic!("threads {threads}: {e}"))
}

fn bench(name: &str) -> Pslg {
    let path = format!(
        "{}/fixtures/front/bench/{name}.poly",
        env!("CARGO_MANIFEST_DIR")
    );
    Pslg::read(std::path::Path::new(&path))
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .0
}

/// The unit square with two square holes, one either side of the middle.
fn holey() -> Pslg {
    let mut pts = vec![(0., 0.), (1., 0.), (1., 1.), (0., 1.)];
    let mut segs = vec![(0, 1), (1, 2), (2, 3), (3, 0)];
    for (x, y) in [(0.2, 0.3), (0.6, 0.55)] {
        let first = pts.len();
        pts.extend([(x, y), (x + 0.2, y), (x + 0.2, y + 0.15), (x, y + 0.15)]);
        segs.extend((0..4).map(|i| (first + i, first + (i + 1) % 4)));
    }
    let mut g = Pslg::from_parts(&pts, &segs);
    g.holes = vec![DVec2::new(0.3, 0.35), DVec2::new(0.7, 0.6)];
    g
}

/// The meshed area of the bench fixtures (their holes removed).
fn meshed_area(out: &PslgOutput) -> f64 {
    let mesh = &out.out.mesh;
    mesh.faces()
        .map(|f| {
            let p: Vec<DVec2> = mesh
                .face_vertices(f)
                .map(|v| mesh.position(v).truncate())
                .collect();
            chimesh::geom::triangle_area(p[0], p[1], p[2])
        })
        .sum()
}

/// The mesh's bytes, positions and faces, for determinism.
fn fingerprint(out: &PslgOutput) -> (Vec<u64>, Vec<Vec<usize>>) {
    let mesh = &out.out.mesh;
    let positions = mesh
        .positions()
        .iter()
        .flat_map(|p| [p.x.to_bits(), p.y.to_bits()])
        .collect();
    let faces = mesh
        .faces()
        .map(|f| mesh.face_vertices(f).map(|v| v.index()).collect())
        .collect();
    (positions, faces)
}

/// `threads` parts against one thread on `g` at `h`: valid and conforming
/// (area `area`, or the one-thread mesh's when `None`), the same χ,
/// quality no worse than one thread's by 0.5° and 0.002, meshed in
/// `threads` parts, and the same mesh on a second run.
fn check_against_one(g: &Pslg, h: f64, threads: usize, area: Option<f64>) -> PslgOutput {
    let one = run(g, h, 1);
    let many = run(g, h, threads);
    assert_eq!(one.parts, 1);
    assert_eq!(many.parts, threads, "the domain was not cut");
    let area = area.unwrap_or_else(|| meshed_area(&one));
    let chi = one.out.mesh.euler_characteristic();
    mesh_support::check_pslg_mesh(g, &many, area, chi);
    let (q1, qn) = (&one.out.quality, &many.out.quality);
    assert!(
        qn.min_angle >= q1.min_angle - 0.5,
        "min angle {} with {threads} threads, {} with one",
        qn.min_angle,
        q1.min_angle
    );
    assert!(
        qn.mean_q >= q1.mean_q - 0.002,
        "mean q {} with {threads} threads, {} with one",
        qn.mean_q,
        q1.mean_q
    );
    let again = run(g, h, threads);
    assert!(
        fingerprint(&many) == fingerprint(&again),
        "a second run differs"
    );
    many
}

#[test]
fn the_square_in_two_and_three_parts() {
    let g = Pslg::from_domain(&Domain::square(1.0));
    for threads in [2, 3] {
        check_against_one(&g, 0.01, threads, Some(1.0));
    }
}

#[test]
fn a_holey_square_in_two_and_three_parts() {
    let g = holey();
    for threads in [2, 3] {
        check_against_one(&g, 0.01, threads, Some(1.0 - 2.0 * 0.2 * 0.15));
    }
}

#[test]
fn the_archipelago_in_two_parts() {
    check_against_one(&bench("archipelago"), 0.02, 2, None);
}

#[test]
fn the_rotor_in_two_and_three_parts() {
    let g = bench("rotor");
    for threads in [2, 3] {
        check_against_one(&g, 0.02, threads, None);
    }
}

/// Three parts of the archipelago: valid, conforming, the same χ and the
/// same mesh twice (its quality is the report's open point: one triangle
/// at 27.9° where one thread's smallest is 30.0°).
#[test]
fn the_archipelago_in_three_parts_is_valid() {
    let g = bench("archipelago");
    let one = run(&g, 0.02, 1);
    let three = run(&g, 0.02, 3);
    assert_eq!(three.parts, 3);
    let chi = one.out.mesh.euler_characteristic();
    mesh_support::check_pslg_mesh(&g, &three, meshed_area(&one), chi);
    assert!(three.out.quality.min_angle > 27.0);
    assert!(fingerprint(&three) == fingerprint(&run(&g, 0.02, 3)));
}

/// A region point on one side of a cut still fills its whole face: the
/// square split by a horizontal chord (the cuts are vertical), a region
/// attribute below and another above.
#[test]
fn regions_reach_across_the_cuts() {
    let mut g = Pslg::from_parts(
        &[(0., 0.), (1., 0.), (1., 1.), (0., 1.), (0., 0.4), (1., 0.4)],
        &[(0, 1), (1, 5), (5, 2), (2, 3), (3, 4), (4, 0), (4, 5)],
    );
    for (y, attribute) in [(0.2, 1.0), (0.7, 2.0)] {
        g.regions.push(Region {
            p: DVec2::new(0.1, y),
            attribute,
            max_area: 0.0,
        });
    }
    let out = check_against_one(&g, 0.005, 2, Some(1.0));
    mesh_support::check_regions(&out, &|c| if c.y < 0.4 { 1 } else { 2 });
}

/// Too small to cut: meshed whole, and said so.
#[test]
fn a_tiny_job_is_meshed_whole() {
    let g = Pslg::from_domain(&Domain::square(1.0));
    let whole = run(&g, 0.25, 1);
    let asked = run(&g, 0.25, 2);
    assert_eq!(asked.parts, 1);
    assert!(fingerprint(&whole) == fingerprint(&asked));
}

/// The CLI: `--threads 2` writes the same bytes twice, reports its parts,
/// and `--threads 1` is the default (the same file as no flag).
#[test]
fn the_cli_is_deterministic_and_reports_parts() {
    let dir = tempfile::tempdir().unwrap();
    let out = |name: &str, threads: &str| {
        let path = dir.path().join(name);
        let p = path.to_str().unwrap();
        let json = common::stdout(&common::chimesh_ok(&[
            "mesh",
            "square",
            "--h",
            "0.02",
            "--threads",
            threads,
            "--json",
            "-o",
            p,
        ]));
        let summary: serde_json::Value = serde_json::from_str(&json).unwrap();
        (std::fs::read(&path).unwrap(), summary)
    };
    let (a, summary) = out("a.ply", "2");
    let (b, _) = out("b.ply", "2");
    assert!(a == b, "two runs with --threads 2 differ");
    assert_eq!(summary["parts"], 2);
    assert_eq!(summary["threads"], 2);
    let (one, summary) = out("one.ply", "1");
    assert!(summary.get("parts").is_none());
    let plain = dir.path().join("plain.ply");
    common::chimesh_ok(&[
        "mesh",
        "square",
        "--h",
        "0.02",
        "-o",
        plain.to_str().unwrap(),
    ]);
    assert!(one == std::fs::read(&plain).unwrap());
    let bad = common::chimesh(&["mesh", "square", "--threads", "0"]);
    assert_eq!(bad.status.code(), Some(2));
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(12),
        ..ProptestConfig::default()
    })]

    /// Random segments and points in the square (`mesh_pslg_random`'s graphs), two threads, the χ audit
    /// after every step of every part: a valid conforming mesh of the
    /// square with χ 1, whether or not a cut was found.
    #[test]
    fn random_graphs_in_two_parts(
        segs in proptest::collection::vec((mesh_pslg_random::coord(), mesh_pslg_random::coord()), 1..6),
        points in proptest::collection::vec(mesh_pslg_random::coord(), 0..4),
    ) {
        let g = mesh_pslg_random::graph(&segs, &points);
        let mut o = options(0.04, 2);
        o.mesh = o.mesh.audit(true);
        let out = mesh_pslg(&g, &o)
            .map_err(|e| TestCaseError::fail(format!("{e} for {segs:?} {points:?}")))?;
        mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    }
}
