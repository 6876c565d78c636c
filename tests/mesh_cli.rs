//! The `chimesh mesh` command: outputs, determinism, exit codes.

mod common;
use common::{chimesh, chimesh_ok, stderr};

#[test]
fn same_input_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.ply"), dir.path().join("b.ply"));
    let (sa, sb) = (dir.path().join("a.jsonl"), dir.path().join("b.jsonl"));
    for (out, steps) in [(&a, &sa), (&b, &sb)] {
        chimesh_ok(&[
            "mesh",
            "key",
            "--h",
            "0.05",
            "-o",
            out.to_str().unwrap(),
            "--steps",
            steps.to_str().unwrap(),
            "--smooth",
            "2",
        ]);
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(std::fs::read(&sa).unwrap(), std::fs::read(&sb).unwrap());
    // The step log is JSON lines; the last has the final counts: χ = 0 for the key (one hole).
    let log = std::fs::read_to_string(&sa).unwrap();
    let last: serde_json::Value = serde_json::from_str(log.lines().last().unwrap()).unwrap();
    assert_eq!(last["chi"], 0);
    assert_eq!(last["kind"], "finish");
}

#[test]
fn json_summary_and_obj_output() {
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("m.obj");
    let o = chimesh_ok(&[
        "mesh",
        "lshape",
        "--h",
        "0.1",
        "--json",
        "-o",
        obj.to_str().unwrap(),
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let tris = v["quality"]["triangles"].as_u64().unwrap();
    assert!(tris > 50);
    assert_eq!(v["quality"]["euler_characteristic"], 1);
    let text = std::fs::read_to_string(&obj).unwrap();
    assert_eq!(
        text.lines().filter(|l| l.starts_with("f ")).count() as u64,
        tris
    );
}

#[test]
fn bad_input_exit_codes() {
    let o = chimesh(&["mesh", "no-such-domain"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown built-in domain"));
    let o = chimesh(&["mesh", "square", "--h=-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("h must be a positive"));
    let o = chimesh(&["mesh", "square", "-o", "out.stl"]);
    assert_eq!(o.status.code(), Some(2));
    let bowtie = concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/front/bowtie.poly");
    let o = chimesh(&["mesh", bowtie]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("intersect"));
}

#[test]
fn svg_and_frames_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let (svg, frames, steps) = (
        dir.path().join("m.svg"),
        dir.path().join("frames"),
        dir.path().join("s.jsonl"),
    );
    let o = chimesh_ok(&[
        "mesh",
        "annulus",
        "--h",
        "0.1",
        "-o",
        svg.to_str().unwrap(),
        "--steps",
        steps.to_str().unwrap(),
        "--frames",
        frames.to_str().unwrap(),
        "--every",
        "7",
    ]);
    let picture = std::fs::read_to_string(&svg).unwrap();
    let n_steps = std::fs::read_to_string(&steps).unwrap().lines().count();
    let n_frames = std::fs::read_dir(&frames)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "svg")
        })
        .count();
    assert_eq!(n_frames, n_steps.div_ceil(7) + 1);
    assert!(frames.join("index.html").exists());
    // The planar picture: one filled polygon per triangle.
    let summary = String::from_utf8_lossy(&o.stdout);
    let triangles: usize = summary
        .split("triangles  ")
        .nth(1)
        .and_then(|s| s.split(',').next())
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    assert_eq!(picture.matches("<polygon").count(), triangles);
    assert!(summary.contains("min angle per triangle, 5° bins"));
    // Frames show the front as it advanced: smoothing afterwards is refused.
    let o = chimesh(&[
        "mesh",
        "square",
        "--smooth",
        "1",
        "--frames",
        frames.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
}
