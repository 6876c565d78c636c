//! `chimesh mesh` on planar straight-line graphs: Triangle's output files,
//! warnings, --strict, --convex-hull, and errors naming the line.

use crate::common;
use common::{chimesh, chimesh_ok, stderr};

fn fx(name: &str) -> String {
    format!("{}/fixtures/front/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Non-comment lines of a Triangle file, split into fields.
fn rows(path: &std::path::Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| {
            l.split('#')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .map(String::from)
                .collect::<Vec<_>>()
        })
        .filter(|r| !r.is_empty())
        .collect()
}

#[test]
fn triangle_files_describe_the_mesh() {
    let dir = tempfile::tempdir().unwrap();
    let out = |ext: &str| dir.path().join(format!("m.{ext}"));
    let args: Vec<String> = ["mesh", &fx("regions.poly"), "--h", "0.2", "--json"]
        .iter()
        .map(|s| s.to_string())
        .chain(
            ["ele", "poly", "edge", "neigh"]
                .iter()
                .flat_map(|e| ["-o".to_string(), out(e).display().to_string()]),
        )
        .collect();
    let o = chimesh_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let (nt, nv) = (
        summary["quality"]["triangles"].as_u64().unwrap(),
        summary["quality"]["vertices"].as_u64().unwrap(),
    );
    let node = rows(&out("node"));
    assert_eq!(
        node[0],
        ["{nv}", "2", "0", "1"].map(|s| s.replace("{nv}", &nv.to_string()))
    );
    assert_eq!(node.len() as u64, nv + 1);
    // regions.poly numbers from 0; every triangle carries its region's attribute.
    assert_eq!(node[1][0], "0");
    let ele = rows(&out("ele"));
    assert_eq!(ele[0], [nt.to_string(), "3".into(), "1".into()]);
    assert_eq!(ele.len() as u64, nt + 1);
    for r in &ele[1..] {
        let x: f64 = r[1..4]
            .iter()
            .map(|i| {
                node[1 + i.parse::<usize>().unwrap()][1]
                    .parse::<f64>()
                    .unwrap()
            })
            .sum::<f64>()
            / 3.0;
        assert_eq!(r[4], if x < 1.0 { "1" } else { "2" }, "triangle {r:?}");
    }
    // Every neighbour is a triangle or −1, and neighbourhood is symmetric.
    let neigh = rows(&out("neigh"));
    assert_eq!(neigh.len() as u64, nt + 1);
    for r in &neigh[1..] {
        for n in &r[1..] {
            if n != "-1" {
                let back = &neigh[1 + n.parse::<usize>().unwrap()];
                assert!(back[1..].contains(&r[0]), "{r:?} / {back:?}");
            }
        }
    }
    // The .poly lists the subdivided segments: 7 of length 1, those round
    // the left region finer (its area limit is local, issue #16), the
    // right region's outer sides at h = 0.2 (5 parts each, 15 in all).
    let poly = rows(&out("poly"));
    assert_eq!(poly[0], ["0", "2", "0", "1"]);
    let n_seg: usize = poly[1][0].parse().unwrap();
    assert!((7 * 5..7 * 12).contains(&n_seg), "{n_seg} segments");
    // Then the hole list (none) and the regional attribute list, as read.
    assert_eq!(
        poly[2 + n_seg..],
        [
            vec!["0"],
            vec!["2"],
            vec!["0", "0.5", "0.5", "1", "0.005"],
            vec!["1", "1.5", "0.5", "2", "-1"]
        ]
    );
    let edges = rows(&out("edge"));
    let edge_set: std::collections::BTreeSet<(String, String)> = edges[1..]
        .iter()
        .map(|r| (r[1].clone(), r[2].clone()))
        .collect();
    for r in &poly[2..2 + n_seg] {
        assert!(
            edge_set.contains(&(r[1].clone(), r[2].clone())),
            "segment {r:?} is no edge"
        );
    }
    // Euler: E = V + F − 1 for a disk.
    assert_eq!(edges.len() as u64 - 1, nv + nt - 1);
}

#[test]
fn warnings_strict_and_hull() {
    let o = chimesh_ok(&["mesh", &fx("duplicates.poly"), "--h", "0.2"]);
    assert!(
        stderr(&o).contains("duplicates.poly:8: vertex 4 duplicates vertex 2 at (1, 1): merged"),
        "{}",
        stderr(&o)
    );
    let o = chimesh(&["mesh", &fx("duplicates.poly"), "--h", "0.2", "--strict"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("vertex 4 duplicates vertex 2"));
    let o = chimesh(&["mesh", &fx("crossing.poly"), "--h", "0.2", "--strict"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("segment 4 and segment 5 cross"),
        "{}",
        stderr(&o)
    );
    let o = chimesh(&["mesh", &fx("open.poly"), "--h", "0.2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("needs --convex-hull"), "{}", stderr(&o));
    let o = chimesh_ok(&[
        "mesh",
        &fx("open.poly"),
        "--h",
        "0.2",
        "--convex-hull",
        "--json",
    ]);
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((summary["quality"]["area"].as_f64().unwrap() - 4.0).abs() < 1e-9);
}

#[test]
fn bad_graphs_exit_2_naming_the_line() {
    let dir = tempfile::tempdir().unwrap();
    for (text, needle) in [
        (
            "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 7\n",
            "g.poly:6: segment 0 names vertex 7",
        ),
        (
            "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n1\n0 3 3\n",
            "g.poly:10: hole point 0 at (3, 3) lies in no region",
        ),
        (
            "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n1\n0 0.5 0\n",
            "g.poly:10: hole point 0 at (0.5, 0) lies on a segment",
        ),
        (
            "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n1\n0 3 3 1 0\n",
            "g.poly:11: region point 0 at (3, 3) lies outside",
        ),
        ("0 2 0 0\n0 0\n", "cannot read"),
    ] {
        let path = dir.path().join("g.poly");
        std::fs::write(&path, text).unwrap();
        let o = chimesh(&["mesh", path.to_str().unwrap(), "--h", "0.2"]);
        assert_eq!(o.status.code(), Some(2), "{text}");
        assert!(stderr(&o).contains(needle), "{text}: {}", stderr(&o));
    }
}

/// PLY output carries what Triangle's files do: each vertex's marker, each
/// face's regional attribute and the segments as an `edge` element, equal
/// to the `.node`, `.ele` and `.poly` of the same run; a format without
/// properties names them under `dropped:`.
#[test]
fn ply_output_carries_markers_regions_and_segments() {
    let dir = tempfile::tempdir().unwrap();
    let path = |ext: &str| dir.path().join(format!("m.{ext}"));
    let arg = |ext: &str| path(ext).display().to_string();
    let (ply, ele, poly, obj) = (arg("ply"), arg("ele"), arg("poly"), arg("obj"));
    let out = chimesh(&[
        "mesh",
        &fx("regions.poly"),
        "--h",
        "0.2",
        "-o",
        &ply,
        "-o",
        &ele,
        "-o",
        &poly,
        "-o",
        &obj,
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains(
            "m.obj: dropped: vertex property `marker` (int), face property `region` (double)"
        ),
        "{}",
        stderr(&out)
    );
    let doc = chimesh::io::read(&path("ply")).unwrap();
    let column = |element: &str, name: &str| -> Vec<f64> {
        let p = doc
            .attributes
            .element(element)
            .unwrap()
            .property(name)
            .unwrap();
        match &p.data {
            chimesh::io::attributes::PropertyData::Scalar(c) => {
                (0..c.len()).map(|i| c.get_f64(i)).collect()
            }
            other => panic!("{element} {name}: {other:?}"),
        }
    };
    let field = |rows: &[Vec<String>], k: usize| -> Vec<f64> {
        rows.iter().map(|r| r[k].parse().unwrap()).collect()
    };
    let node = rows(&path("node"));
    assert_eq!(column("vertex", "marker"), field(&node[1..], 3));
    let tris = rows(&path("ele"));
    assert_eq!(column("face", "region"), field(&tris[1..], 4));
    // The .poly: a vertex header, a segment header, the segments, then the
    // holes and regions.
    let segs = rows(&path("poly"));
    let n_seg: usize = segs[1][0].parse().unwrap();
    let segs = &segs[2..2 + n_seg];
    assert_eq!(column("edge", "marker"), field(segs, 3));
    assert_eq!(column("edge", "vertex1"), field(segs, 1));
    assert_eq!(column("edge", "vertex2"), field(segs, 2));
}

/// The `.poly` output keeps the input's hole points, numbered from its base,
/// and has no regional list when the input had none (as Triangle writes it).
#[test]
fn the_poly_output_lists_the_holes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.poly");
    let o = out.display().to_string();
    chimesh_ok(&["mesh", &fx("square_hole.poly"), "--h", "0.5", "-o", &o]);
    let poly = rows(&out);
    let n_seg: usize = poly[1][0].parse().unwrap();
    assert_eq!(poly[2 + n_seg..], [vec!["1"], vec!["1", "2", "2"]]);
}

/// `--min-angle` is reported in `--json` and refused above the maximum.
#[test]
fn min_angle_is_reported_and_bounded() {
    let out = chimesh_ok(&[
        "mesh",
        &fx("slit.poly"),
        "--h",
        "0.2",
        "--min-angle",
        "25",
        "--json",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["min_angle_target"], 25.0);
    assert!(
        v["quality"]["min_angle"].as_f64().unwrap() >= 25.0,
        "{text}"
    );
    let out = chimesh(&["mesh", "square", "--min-angle", "35"]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("at most 34") && err.contains("got 35"),
        "{err}"
    );
}

/// Boundary markers as Triangle assigns them (`markers.poly`; the values
/// are Triangle's own output for this file, `tools/crosscheck-triangle`
/// compares them on every run): a vertex keeps its nonzero input marker,
/// else takes the first (in input order) nonzero-marked segment ending
/// there, else 1 on the boundary; points inside a segment and edges along
/// it take its marker, or 1 on the boundary when it has none; everything
/// else is 0. The bottom's middle vertex ends segments marked 2, 3 and 8: 2.
#[test]
fn markers_follow_triangles_rules() {
    let dir = tempfile::tempdir().unwrap();
    let path = |ext: &str| dir.path().join(format!("m.{ext}"));
    let (ele, edge) = (path("ele"), path("edge"));
    let (ele, edge) = (ele.to_str().unwrap(), edge.to_str().unwrap());
    chimesh_ok(&[
        "mesh",
        &fx("markers.poly"),
        "--h",
        "0.1",
        "-o",
        ele,
        "-o",
        edge,
    ]);
    let input = rows(std::path::Path::new(&fx("markers.poly")));
    let pt = |r: &[String], k: usize| -> (f64, f64) {
        (r[k].parse().unwrap(), r[k + 1].parse().unwrap())
    };
    let verts: Vec<(f64, f64)> = input[1..16].iter().map(|r| pt(r, 1)).collect();
    let segs: Vec<(usize, usize)> = input[17..29]
        .iter()
        .map(|r| {
            (
                r[1].parse::<usize>().unwrap() - 1,
                r[2].parse::<usize>().unwrap() - 1,
            )
        })
        .collect();
    let at_vertex = [2, 3, 7, 1, 2, 1, 4, 4, 1, 6, 6, 0, 0, 9, 8];
    let along = [2, 3, 5, 1, 1, 1, 4, 1, 1, 6, 0, 8];
    // The segment a point lies on (ends included), by exact collinearity
    // and bounds: the mesh's points on a segment are computed on it.
    let on = |p: (f64, f64), s: (usize, usize)| {
        let (a, b) = (verts[s.0], verts[s.1]);
        let cross = (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0);
        let within = |x: f64, u: f64, w: f64| x >= u.min(w) - 1e-12 && x <= u.max(w) + 1e-12;
        cross.abs() < 1e-12 && within(p.0, a.0, b.0) && within(p.1, a.1, b.1)
    };
    let node = rows(&path("node"));
    let points: Vec<((f64, f64), i64)> = node[1..]
        .iter()
        .map(|r| (pt(r, 1), r[3].parse().unwrap()))
        .collect();
    for &(p, m) in &points {
        let expected = match verts.iter().position(|&v| v == p) {
            Some(i) => at_vertex[i],
            None => segs.iter().position(|&s| on(p, s)).map_or(0, |k| along[k]),
        };
        assert_eq!(m, expected, "vertex at {p:?}");
    }
    for r in &rows(&path("edge"))[1..] {
        let end = |k: usize| points[r[k].parse::<usize>().unwrap() - 1].0;
        let (p, q) = (end(1), end(2));
        let expected = segs
            .iter()
            .position(|&s| on(p, s) && on(q, s))
            .map_or(0, |k| along[k]);
        assert_eq!(r[3].parse::<i64>().unwrap(), expected, "edge {p:?}–{q:?}");
    }
}
