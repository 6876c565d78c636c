//! The `chimesh mesh` command: outputs, determinism, exit codes.

use crate::common;
use common::{chimesh, chimesh_ok, stderr};

use std::process::{Command, Output};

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
    let o = chimesh(&["mesh", "square", "-o", "out.stp"]);
    assert_eq!(o.status.code(), Some(2));
    let bowtie = concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/front/bowtie.poly");
    // A crossing is split with a warning (Triangle's way); --strict refuses it.
    let o = chimesh(&["mesh", bowtie, "--strict"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("segment 1 and segment 3 cross"),
        "{}",
        stderr(&o)
    );
    let o = chimesh(&["mesh", bowtie]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("warning: ") && stderr(&o).contains("cross at"));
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

/// `chimesh args` with its address space limited to `bytes` (`ulimit -v`).
fn chimesh_under_rlimit_as(args: &[&str], bytes: u64) -> Output {
    use std::os::unix::process::CommandExt;
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_chimesh"));
    cmd.args(args).current_dir(env!("CARGO_MANIFEST_DIR"));
    // SAFETY: setrlimit is async-signal-safe; nothing else runs in the child.
    unsafe {
        cmd.pre_exec(move || {
            let lim = libc::rlimit {
                rlim_cur: bytes,
                rlim_max: bytes,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) == 0 {
                Ok(())
            } else {
                Err(std::io::Error::last_os_error())
            }
        });
    }
    cmd.output().expect("run chimesh")
}

/// `--h 0.0001` on the square used to reserve 9.7 GB up front and abort
/// under a 4 GB limit: the job is estimated first and refused, exit 2.
#[test]
fn a_job_larger_than_memory_is_refused_before_it_starts() {
    let o = chimesh_under_rlimit_as(&["mesh", "square", "--h", "0.0001"], 4 << 30);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("would need about") && err.contains("available memory"),
        "{err}"
    );
    // A budget given on the command line makes the refusal deterministic.
    let o = chimesh(&["mesh", "square", "--h", "0.0001", "--max-memory", "1G"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("h = 0.0001 (2.309e8 triangles) would need about 43.1 GiB of memory, more than the 1.0 GiB of the --max-memory budget"),
        "{err}"
    );
    // So small that no machine has the memory.
    let o = chimesh(&["mesh", "square", "--h", "1e-7"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("of memory"), "{}", stderr(&o));
    // The budget can be raised above what is detected, and a job that fits runs.
    chimesh_ok(&["mesh", "square", "--h", "0.1", "--max-memory", "64M"]);
    let o = chimesh(&["mesh", "square", "--max-memory", "lots"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sizes_that_make_no_mesh_are_refused() {
    for (h, needle) in [
        ("nan", "h must be a positive finite number, got NaN"),
        ("inf", "h must be a positive finite number, got inf"),
        ("0", "h must be a positive finite number, got 0"),
        ("-0.5", "h must be a positive finite number"),
        (
            "2",
            "h = 2 is larger than the domain itself (bounding-box diagonal 1.414",
        ),
    ] {
        let o = chimesh(&["mesh", "square", &format!("--h={h}")]);
        assert_eq!(o.status.code(), Some(2), "--h {h}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "--h {h}: {}", stderr(&o));
    }
}

/// Coordinates near 10³⁰⁰ (lengths overflow) and near 10⁻³⁰⁰ with
/// h = 10⁻³²⁰ used to loop in the discretization or ask for 10¹⁵ bytes.
#[test]
fn extreme_coordinates_are_meshed_or_refused_never_aborted() {
    let fx = |name: &str| format!("{}/fixtures/front/{name}", env!("CARGO_MANIFEST_DIR"));
    for (name, h, needle) in [
        (
            "huge.poly",
            "0.05",
            "h = 0.05 is too fine for coordinates as large as 4e300",
        ),
        (
            "tiny.poly",
            "1e-320",
            "h = 1e-320 is too fine for coordinates as large as 4e-300",
        ),
        ("tiny.poly", "1e-302", "triangles) would need about"),
    ] {
        let o = chimesh(&["mesh", &fx(name), "--h", h, "--max-memory", "16M"]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{name}: {}", stderr(&o));
    }
    let o = chimesh_ok(&["mesh", &fx("huge.poly"), "--h", "5e299", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["quality"]["euler_characteristic"], 0);
    let o = chimesh_ok(&["mesh", &fx("huge.poly"), "--h", "5e299"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("(h = 5e299)"));
}

/// A circle of many short segments (far below the default h) needs about
/// five triangles per segment to grade up to h. The step budget used to
/// come from the area alone (33216 steps here) and the run ended in exit 1
/// naming no edge; the budget now counts the graded layers. (The 10⁵-gon
/// of issue #13 finishes too, but takes minutes in a debug build; see
/// `tools/gen-circle-poly.py`.)
#[test]
fn a_finely_divided_circle_finishes() {
    let n = 30_000;
    let mut text = format!("{n} 2 0 0\n");
    for i in 0..n {
        let t = std::f64::consts::TAU * i as f64 / n as f64;
        text.push_str(&format!("{i} {} {}\n", t.cos(), t.sin()));
    }
    text.push_str(&format!("{n} 0\n"));
    for i in 0..n {
        text.push_str(&format!("{i} {i} {}\n", (i + 1) % n));
    }
    text.push_str("0\n");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("circle.poly");
    std::fs::write(&path, text).unwrap();
    let o = chimesh_ok(&["mesh", path.to_str().unwrap(), "--no-cleanup", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let triangles = v["quality"]["triangles"].as_u64().unwrap();
    assert!(triangles > 3 * n as u64, "{triangles}");
    assert_eq!(v["quality"]["euler_characteristic"], 1);
}
