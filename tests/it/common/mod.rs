//! Running the `chimesh` binary from the integration tests.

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

/// Runs `chimesh args` in `dir` with `input` on its standard input.
pub fn chimesh_piped_in(dir: &Path, args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_chimesh"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run chimesh");
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    // A command that refuses early closes the pipe: that write may fail.
    let writer = std::thread::spawn(move || drop(stdin.write_all(&input)));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// A file of `fixtures/io`.
pub fn io_fixture(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/io")
        .join(name)
}

/// The document of a file of `fixtures/io` (the test fails naming it when
/// it does not read).
pub fn read_io_fixture(name: &str) -> chimesh::io::Document {
    chimesh::io::read(&io_fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}
