//! The size field (issue #17's sizing, #16's per-region h): graded by local
//! feature size, region max areas honoured locally, a background field;
//! library and CLI. Triangle's figures quoted here are from
//! `tools/bench-sizing` (pq30a with A = 1.5·(√3/4)·h²).

use crate::common;
use crate::mesh_support;

use chimesh::front::{mesh_pslg, Pslg, PslgOptions, PslgOutput, Sizing};
use chimesh::mesh::Mesh;
use common::{chimesh, chimesh_ok, stderr};
use glam::DVec2;

fn fx(name: &str) -> String {
    format!(
        "{}/fixtures/front/sizing/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn read(name: &str) -> Pslg {
    Pslg::read(std::path::Path::new(&fx(name))).unwrap().0
}

fn mesh(g: &Pslg, h: f64, grade: f64) -> PslgOutput {
    let mut o = PslgOptions::new(h);
    o.mesh = o.mesh.sizing(Sizing {
        grade,
        ..Sizing::default()
    });
    mesh_pslg(g, &o).unwrap_or_else(|e| panic!("{e}"))
}

/// Longest edge of each triangle, with its centroid.
fn longest_edges(m: &Mesh) -> Vec<(DVec2, f64)> {
    m.faces()
        .map(|f| {
            let p: Vec<DVec2> = m
                .face_vertices(f)
                .map(|v| m.position(v).truncate())
                .collect();
            let l = (0..3)
                .map(|i| p[i].distance(p[(i + 1) % 3]))
                .fold(0.0, f64::max);
            ((p[0] + p[1] + p[2]) / 3.0, l)
        })
        .collect()
}

#[test]
fn a_tiny_hole_by_a_long_edge_is_graded() {
    let g = read("tiny_hole.poly");
    let out = mesh(&g, 0.05, 1.3);
    mesh_support::check_pslg_mesh(&g, &out, 1.0 - 4e-6, 0);
    let q = &out.out.quality;
    assert!(q.min_angle >= 28.0, "{}", q.min_angle);
    // Triangle: 1018; the issue allows 2×.
    assert!(q.triangles <= 2036, "{}", q.triangles);
    let edges = longest_edges(&out.out.mesh);
    let hole = DVec2::new(0.501, 0.004);
    let near = edges.iter().filter(|(c, _)| c.distance(hole) < 0.005);
    assert!(near.clone().count() > 0 && near.clone().all(|&(_, l)| l < 0.01));
    // Far away the mesh is at h again.
    let far = edges.iter().filter(|(c, _)| c.distance(hole) > 0.5);
    assert!(far.clone().any(|&(_, l)| l > 0.04));
    // The field's report: from the hole's size up to h.
    let z = out.out.sizes;
    assert!(z.min < 0.003 && z.max == 0.05, "{z:?}");
    assert!(z.ratio_p95 < 1.3, "{z:?}");
}

#[test]
fn grade_one_is_the_uniform_field() {
    let g = read("tiny_hole.poly");
    let out = mesh(&g, 0.05, 1.0);
    mesh_support::check_pslg_mesh(&g, &out, 1.0 - 4e-6, 0);
    let z = out.out.sizes;
    assert_eq!((z.min, z.max), (0.05, 0.05));
    let graded = mesh(&g, 0.05, 1.3);
    assert!(graded.out.quality.min_angle >= out.out.quality.min_angle - 5.0);
}

#[test]
fn the_airfoil_gap_meshes_at_28_degrees() {
    let g = read("airfoil_gap.poly");
    let out = mesh(&g, 0.05, 1.3);
    let area = 1.0 - polygon_hole_area(&g);
    mesh_support::check_pslg_mesh(&g, &out, area, -1);
    let q = &out.out.quality;
    assert!(q.min_angle >= 28.0, "{}", q.min_angle);
    // Triangle `pq30a0.003247595` (A = 1.5·(√3/4)·0.05², as tools/bench-sizing
    // runs it): 2450. The issue asks at most 2× (before the front's
    // coarsening step: 5079).
    assert!(q.triangles <= 2 * 2450, "{}", q.triangles);
    // Across the gap the triangles are the gap's size, not h.
    let gap = DVec2::new(0.676, 0.5);
    let across = longest_edges(&out.out.mesh);
    let in_gap: Vec<f64> = across
        .iter()
        .filter(|(c, _)| c.distance(gap) < 0.001)
        .map(|&(_, l)| l)
        .collect();
    assert!(
        !in_gap.is_empty() && in_gap.iter().all(|&l| l < 0.004),
        "{in_gap:?}"
    );
}

/// Area of the airfoil fixture's two holes (its loops after the box).
fn polygon_hole_area(g: &Pslg) -> f64 {
    // Vertices 4.. are the two elements, each a closed chain; sum the
    // shoelace over each chain of consecutive segments.
    let mut total = 0.0;
    let mut start = None;
    for s in g.segments.iter().skip(4) {
        let (a, b) = (g.vertices[s.a].p, g.vertices[s.b].p);
        start.get_or_insert(s.a);
        total += a.perp_dot(b);
        if Some(s.b) == start {
            start = None;
        }
    }
    (0.5 * total).abs()
}

#[test]
fn region_max_areas_are_local() {
    let g = read("two_regions.poly");
    let out = mesh(&g, 0.2, 1.3);
    mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    mesh_support::check_area_limits(&out, None);
    mesh_support::check_regions(&out, &|c| if c.x < 0.5 { 1 } else { 2 });
    let m = &out.out.mesh;
    let (mut count, mut biggest) = ([0usize; 3], [0.0f64; 3]);
    for f in m.faces() {
        let p: Vec<DVec2> = m
            .face_vertices(f)
            .map(|v| m.position(v).truncate())
            .collect();
        let r = *m.data().region.get(f) as usize;
        let a = chimesh::geom::triangle_area(p[0], p[1], p[2]);
        count[r] += 1;
        biggest[r] = biggest[r].max(a);
    }
    // The coarse region keeps triangles far above the fine region's limit
    // (a global h from the fine limit would make them all ≤ 0.0005).
    assert!(biggest[2] > 4.0 * 0.0005, "{biggest:?}");
    // Triangle (pq30Aa): 1598 and 246 triangles.
    assert!(count[1] <= 2 * 1598 && count[2] <= 3 * 246, "{count:?}");
    assert!(count[1] > 3 * count[2], "{count:?}");
}

#[test]
fn a_circle_of_short_segments_meshes() {
    // Issue #17's circle at 10⁵ vertices runs in tools/bench-sizing (release);
    // here 4000 (segments 1.6e-3 long at h = 0.05).
    let out = mesh_circle(4000);
    let z = out.out.sizes;
    assert!(z.min < 2e-3 && z.max == 0.05, "{z:?}");
}

/// The unit circle as an n-gon meshed at h = 0.05, default grade, checked
/// valid, min angle ≥ 28°.
fn mesh_circle(n: usize) -> PslgOutput {
    let pts: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            (t.cos(), t.sin())
        })
        .collect();
    let segs: Vec<(usize, usize)> = (0..n).map(|i| (i, (i + 1) % n)).collect();
    let g = Pslg::from_parts(&pts, &segs);
    let out = mesh(&g, 0.05, 1.3);
    let area = 0.5 * n as f64 * (std::f64::consts::TAU / n as f64).sin();
    mesh_support::check_pslg_mesh(&g, &out, area, 1);
    assert!(
        out.out.quality.min_angle >= 28.0,
        "{}",
        out.out.quality.min_angle
    );
    out
}

/// Where the front is much finer than the field (the graded layers off a
/// circle of short segments) it coarsens: the count stays within the
/// issue's 2× of Triangle and edges are near their target on average.
#[test]
fn a_graded_circle_coarsens_to_within_twice_triangles_count() {
    let out = mesh_circle(2000);
    // Triangle `pq30a0.003247595` on the same 2000-gon (A = 1.5·(√3/4)·0.05²,
    // tools/bench_sizing.py's comparison): 11400 (`pq30` alone: 9334).
    // Before the coarsening step: 30844 (2.7×); with it 21314, each segment
    // halved (the feature size there a hair below its length); 19282 whole.
    let n = out.out.quality.triangles;
    assert!(n * 100 <= 175 * 11400, "{n}");
    // The 2000 segments stay whole: a split point would lie 1.2e-6 inside
    // the circle, the first interior layer ~2.7e-3 (a segment's 0.87×).
    let m = &out.out.mesh;
    let on_circle = m
        .vertices()
        .filter(|&v| m.position(v).truncate().length() > 1.0 - 1e-4)
        .count();
    assert_eq!(on_circle, 2000);
    let z = out.out.sizes;
    assert!(z.ratio_mean >= 0.8, "{z:?}");
}

#[test]
fn the_cli_reads_a_background_field_and_reports_the_field() {
    let out = chimesh_ok(&[
        "mesh",
        "square",
        "--h",
        "0.1",
        "--size",
        &fx("bg.ele"),
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let z = &v["size_field"];
    let min = z["min"].as_f64().unwrap();
    assert!((0.01..0.012).contains(&min), "{z}");
    assert!(z["max"].as_f64().unwrap() <= 0.08 + 1e-12, "{z}");
    let ratio = &z["edge_over_target"];
    assert!(ratio["p95"].as_f64().unwrap() < 1.3, "{z}");
    assert!(v["quality"]["min_angle"].as_f64().unwrap() >= 28.0);
    // Far more triangles than the uniform h = 0.1 (about 130).
    assert!(v["quality"]["triangles"].as_u64().unwrap() > 1000, "{v}");
    let text = String::from_utf8(
        chimesh_ok(&["mesh", "square", "--h", "0.1", "--size", &fx("bg.node")]).stdout,
    )
    .unwrap();
    assert!(text.contains("size       field 0.01"), "{text}");
}

#[test]
fn bad_sizing_arguments_are_refused_naming_what() {
    let out = chimesh(&["mesh", "square", "--grade", "0.5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--grade must be a number ≥ 1, got 0.5"),
        "{}",
        stderr(&out)
    );
    let dir = tempfile::tempdir().unwrap();
    let node = dir.path().join("bg.node");
    std::fs::write(&node, "3 2 1 0\n1 0 0 0.1\n2 1 0 0.1\n3 0 1 0.1\n").unwrap();
    std::fs::write(dir.path().join("bg.ele"), "1 3 0\n1 1 2 x\n").unwrap();
    let out = chimesh(&["mesh", "square", "--size", node.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("bg.ele:2: expected a vertex number, found `x`"),
        "{err}"
    );
    let out = chimesh(&["mesh", "square", "--size", "no/such.ele"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("no/such.node"), "{}", stderr(&out));
}

/// The background's own value at `p`: linear inside the triangle holding
/// it (barycentric, computed here, not by the library), `None` outside.
fn background_at(bg: &chimesh::front::Background, p: DVec2) -> Option<f64> {
    bg.triangles.iter().find_map(|t| {
        let [a, b, c] = t.map(|v| bg.points[v as usize]);
        let area = (b - a).perp_dot(c - a);
        let w = [
            (c - b).perp_dot(p - b) / area,
            (a - c).perp_dot(p - c) / area,
            (b - a).perp_dot(p - a) / area,
        ];
        w.iter().all(|&x| x >= -1e-12).then(|| {
            let s = t.map(|v| bg.sizes[v as usize]);
            w[0] * s[0] + w[1] * s[1] + w[2] * s[2]
        })
    })
}

/// The two background checks on the unit square under
/// bg_cone.ply (a cone rising 0.2 per unit, less than the default
/// grading's 0.3, so the field is the background itself, capped at h):
/// each triangle's longest edge is at most about 1.5× the field at its
/// centroid (all but 1% within 1.5×, none beyond 1.8×), and the count is within 2.5× of ∫ dA / (0.433 s²) (midpoint rule).
#[test]
fn a_ply_background_field_is_followed() {
    use chimesh::front::{mesh_polygon, read_background, Domain, MeshOptions};
    let bg = read_background(std::path::Path::new(&fx("bg_cone.ply"))).unwrap();
    let h = 0.1;
    let field = |p: DVec2| background_at(&bg, p).map_or(h, |s| s.min(h));
    let opts = MeshOptions::new(h).sizing(Sizing {
        background: Some(std::sync::Arc::new(bg.clone())),
        ..Sizing::default()
    });
    let out = mesh_polygon(&Domain::square(1.0), &opts).unwrap();
    mesh_support::check_triangulation(&Domain::square(1.0), &out);
    assert!(out.quality.min_angle >= 28.0, "{}", out.quality.min_angle);
    let m = &out.mesh;
    let mut worst = (0.0f64, DVec2::ZERO);
    let mut over = 0usize;
    for (c, longest) in longest_edges(m) {
        over += usize::from(longest > 1.5 * field(c));
        if longest / field(c) > worst.0 {
            worst = (longest / field(c), c);
        }
    }
    // "About 1.5×": where the front runs into the cone's fine tip from
    // its coarse side a few triangles keep the coarser layer's base edge
    // (6 of 792, the worst 1.73× at the last measurement).
    let n_faces = m.n_faces();
    assert!(
        worst.0 <= 1.8 && over * 100 <= n_faces,
        "longest edge / field at the centroid: worst {} at {}; {over} of {n_faces} over 1.5",
        worst.0,
        worst.1
    );
    let n = 400;
    let cell = 1.0 / n as f64;
    let ideal: f64 = (0..n * n)
        .map(|k| {
            let c = DVec2::new((k % n) as f64 + 0.5, (k / n) as f64 + 0.5) * cell;
            cell * cell / (0.433 * field(c).powi(2))
        })
        .sum();
    let ratio = m.n_faces() as f64 / ideal;
    assert!(
        (1.0 / 2.5..=2.5).contains(&ratio),
        "{} triangles, ideal {ideal:.0}: {ratio:.2}×",
        m.n_faces()
    );
}

/// The CLI reads the same field from PLY and from OBJ (`v x y z size`)
/// and meshes the same; a mesh without sizes is refused, naming the file.
#[test]
fn the_cli_reads_ply_and_obj_backgrounds() {
    let run = |bg: &str| {
        let out = chimesh_ok(&["mesh", "square", "--h", "0.1", "--size", &fx(bg), "--json"]);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["quality"]["triangles"].as_u64().unwrap()
    };
    let (ply, obj) = (run("bg_cone.ply"), run("bg_cone.obj"));
    assert_eq!(ply, obj);
    // Far more than the uniform h = 0.1's (about 130).
    assert!(ply > 500, "{ply}");
    let dir = tempfile::tempdir().unwrap();
    let plain = dir.path().join("plain.obj");
    std::fs::write(&plain, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let out = chimesh(&["mesh", "square", "--size", plain.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(err.contains("plain.obj: no size per vertex"), "{err}");
}
