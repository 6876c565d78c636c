//! Every command under faults: standard output on a full disk, standard
//! error on a full disk, and the files the stable fuzzer found
//! (`fixtures/fuzz/`, see its README).

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use crate::common;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `/dev/full` accepts the open and fails every write with ENOSPC.
fn full() -> Stdio {
    File::create("/dev/full").expect("open /dev/full").into()
}

/// Runs chimesh at the crate root with the given stdout and stderr.
fn run_with(args: &[&str], stdout: Stdio, stderr: Stdio) -> Output {
    Command::new(env!("CARGO_BIN_EXE_chimesh"))
        .args(args)
        .current_dir(root())
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .output()
        .expect("run chimesh")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn assert_no_panic(args: &[&str], out: &Output) {
    let err = stderr(out);
    assert!(
        !err.contains("panicked") && out.status.code() != Some(101),
        "chimesh {} panicked: {err}",
        args.join(" ")
    );
}

/// Every command that prints a result, with arguments that succeed, and
/// the help and version texts.
fn printing_commands(svg: &str) -> Vec<Vec<String>> {
    let cmds: [&[&str]; 13] = [
        &["--version"],
        &["mesh", "--help"],
        &["mesh", "square", "--h", "0.25"],
        &["mesh", "square", "--h", "0.25", "--json"],
        &["surface", "torus", "--h", "0.25"],
        &["info", "fixtures/topology/torus.ply"],
        &["info", "--json", "fixtures/topology/torus.ply"],
        &["check", "fixtures/topology/torus.ply"],
        &["check", "fixtures/topology/defect-book.obj"],
        &["canon", "fixtures/topology/torus.ply"],
        &[
            "diff",
            "fixtures/topology/torus.ply",
            "fixtures/topology/torus.ply",
        ],
        &[
            "diff",
            "fixtures/topology/torus.ply",
            "fixtures/topology/klein.ply",
        ],
        &["view", "fixtures/topology/torus.ply", "-o", svg],
    ];
    cmds.iter()
        .map(|c| c.iter().map(|s| s.to_string()).collect())
        .collect()
}

#[test]
fn a_failed_write_to_stdout_is_reported_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("torus.svg").display().to_string();
    for cmd in printing_commands(&svg) {
        let args: Vec<&str> = cmd.iter().map(String::as_str).collect();
        let out = run_with(&args, full(), Stdio::piped());
        assert_no_panic(&args, &out);
        let err = stderr(&out);
        assert_eq!(
            out.status.code(),
            Some(2),
            "chimesh {}: {err}",
            args.join(" ")
        );
        assert!(
            err.contains("chimesh: cannot write to standard output: No space left on device"),
            "chimesh {}: {err}",
            args.join(" ")
        );
    }
}

/// Runs chimesh through `sh` with the given redirections (`>&-` closes a
/// descriptor, which `Command` cannot do).
fn run_redirected(args: &[String], redirections: &str) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!(r#"exec "$0" "$@" {redirections}"#))
        .arg(env!("CARGO_BIN_EXE_chimesh"))
        .args(args)
        .current_dir(root())
        .stdin(Stdio::null())
        .output()
        .expect("run sh")
}

/// With descriptors 1 and 2 closed, the first file chimesh opens would take
/// descriptor 1 and anything printed would land in it. Rust's runtime opens
/// `/dev/null` on closed standard descriptors before `main` (so `>&-` is
/// `>/dev/null` for chimesh, as for every Rust program); this holds it to that.
#[test]
fn closed_standard_descriptors_never_leak_into_output_files() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = |name: &str| dir.path().join(name).display().to_string();
    let (plain, closed) = (out_path("plain.ply"), out_path("closed.ply"));
    // An OBJ with groups: converting it to PLY has a `dropped:` report to print.
    let source = "fixtures/io/polygons-lines-groups-materials.obj";
    let run = |to: &str, redirections| {
        let args: Vec<String> = ["convert", source, to, "--to", "ply"]
            .map(String::from)
            .to_vec();
        run_redirected(&args, redirections)
    };
    assert_eq!(run(&plain, "").status.code(), Some(0));
    let out = run(&closed, ">&- 2>&-");
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        std::fs::read(&plain).unwrap(),
        std::fs::read(&closed).unwrap()
    );
}

/// `convert` prints nothing on success, so a full stdout changes nothing.
#[test]
fn convert_needs_no_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("torus.obj").display().to_string();
    let args = ["convert", "fixtures/topology/torus.ply", &obj];
    let out = run_with(&args, full(), Stdio::piped());
    assert_no_panic(&args, &out);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(Path::new(&obj).is_file());
}

/// Warnings and error messages are best effort: a full stderr neither panics
/// nor changes the exit code.
#[test]
fn a_full_stderr_changes_no_exit_code() {
    let cases: [(&[&str], i32); 4] = [
        (
            &["check", "fixtures/io/polygons-lines-groups-materials.obj"],
            0,
        ),
        (&["check", "fixtures/io/err-garbage.ply"], 2),
        (&["canon", "no-such-file.ply"], 2),
        (
            &["diff", "fixtures/topology/torus.ply", "--tol", "-1", "x"],
            2,
        ),
    ];
    for (args, code) in cases {
        let out = run_with(args, Stdio::null(), full());
        assert_eq!(out.status.code(), Some(code), "chimesh {}", args.join(" "));
    }
}

/// Every command the fuzzer runs on a file, as argument lists.
fn file_commands(file: &str, out_dir: &Path) -> Vec<Vec<String>> {
    let o = |name: &str| out_dir.join(name).display().to_string();
    let mut cmds = vec![
        vec!["check".into(), file.into()],
        vec!["info".into(), file.into()],
        vec!["info".into(), "--json".into(), file.into()],
        vec!["canon".into(), file.into()],
        vec!["diff".into(), file.into(), file.into()],
        vec!["view".into(), file.into(), "-o".into(), o("v.svg")],
    ];
    for to in ["ply", "ply-le", "ply-be", "obj"] {
        let ext = if to == "obj" { "obj" } else { "ply" };
        cmds.push(vec![
            "convert".into(),
            file.into(),
            o(&format!("c-{to}.{ext}")),
            "--to".into(),
            to.into(),
        ]);
    }
    if file.ends_with(".poly") {
        cmds.push(vec!["mesh".into(), file.into(), "--h".into(), "0.1".into()]);
    }
    cmds
}

/// The fuzzer's finds that are fixed (`fixtures/fuzz/`, not `pending/`).
fn fuzz_fixtures() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("fixtures/fuzz"))
        .expect("fixtures/fuzz")
        .map(|e| e.expect("dir entry").path())
        .filter(|p| p.is_file() && p.file_name().is_some_and(|n| n != "README.md"))
        .collect();
    files.sort();
    files
}

#[test]
fn fuzz_finds_neither_panic_nor_leave_odd_exit_codes() {
    let dir = tempfile::tempdir().unwrap();
    for file in fuzz_fixtures() {
        let rel = file.strip_prefix(root()).unwrap().display().to_string();
        for cmd in file_commands(&rel, dir.path()) {
            let args: Vec<&str> = cmd.iter().map(String::as_str).collect();
            let out = common::chimesh(&args);
            assert_no_panic(&args, &out);
            assert!(
                matches!(out.status.code(), Some(0..=2)),
                "chimesh {} exited with {}: {}",
                args.join(" "),
                out.status,
                stderr(&out)
            );
        }
    }
}
