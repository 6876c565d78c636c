//! One snapshot per fixture file: the canonical text of every mesh under
//! fixtures/, or the error it gives. A change in any reader shows up here
//! as a reviewed diff (`cargo insta review`).

use std::path::Path;

use chimesh::{canon, io};

/// Errors and warnings name the file; keep that name relative so snapshots
/// do not depend on where the checkout lives.
fn canon_or_error(path: &Path) -> String {
    let text = match io::read(path) {
        Ok(doc) => {
            let warnings: String = doc
                .warnings
                .iter()
                .map(|w| format!("warning: {w}\n"))
                .collect();
            canon::document_text(&doc, canon::DEFAULT_PRECISION) + &warnings
        }
        Err(e) => format!("error: {e}\n"),
    };
    text.replace(concat!(env!("CARGO_MANIFEST_DIR"), "/"), "")
}

/// The fuzzer's finds (fixtures/fuzz/) are mutated garbage whose canonical
/// text says little, and the pending ones are slow or wrong by definition;
/// tests/fault_cli.rs runs every command on them instead.
fn is_fuzz_find(path: &Path) -> bool {
    path.starts_with(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/fuzz"))
}

#[test]
fn canon_of_every_ply_fixture() {
    insta::glob!("../../fixtures", "**/*.ply", |path| {
        if !is_fuzz_find(path) {
            insta::assert_snapshot!(canon_or_error(path));
        }
    });
}

#[test]
fn canon_of_every_obj_fixture() {
    insta::glob!("../../fixtures", "**/*.obj", |path| {
        if !is_fuzz_find(path) {
            insta::assert_snapshot!(canon_or_error(path));
        }
    });
}

#[test]
fn canon_of_every_off_fixture() {
    insta::glob!("../../fixtures", "**/*.off", |path| {
        if !is_fuzz_find(path) {
            insta::assert_snapshot!(canon_or_error(path));
        }
    });
}

#[test]
fn canon_of_every_stl_fixture() {
    insta::glob!("../../fixtures", "**/*.stl", |path| {
        if !is_fuzz_find(path) {
            insta::assert_snapshot!(canon_or_error(path));
        }
    });
}

/// gzip fixtures (`*.ply.gz`, `*.obj.gz`): the same canonical text as the
/// plain file they wrap, or the gzip error.
#[test]
fn canon_of_every_gzip_fixture() {
    insta::glob!("../../fixtures", "**/*.gz", |path| {
        if !is_fuzz_find(path) {
            insta::assert_snapshot!(canon_or_error(path));
        }
    });
}
