//! Running the `chimesh` binary from the integration tests.
#![allow(dead_code)] // each test file uses its own subset

use std::path::Path;
use std::process::{Command, Output};

/// Runs `chimesh args` in `dir`.
pub fn chimesh_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_chimesh"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run chimesh")
}

/// Runs `chimesh args` at the crate root, where relative fixture paths start.
pub fn chimesh(args: &[&str]) -> Output {
    chimesh_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// Runs `chimesh args` at the crate root; panics with the command and its
/// stderr unless it exits 0.
pub fn chimesh_ok(args: &[&str]) -> Output {
    chimesh_ok_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// Runs `chimesh args` in `dir`; panics with the command and its stderr
/// unless it exits 0.
pub fn chimesh_ok_in(dir: &Path, args: &[&str]) -> Output {
    let out = chimesh_in(dir, args);
    assert!(
        out.status.success(),
        "chimesh {} exited with {}: {}",
        args.join(" "),
        out.status,
        stderr(&out)
    );
    out
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}
