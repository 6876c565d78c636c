//! A conversion pipeline: read any mesh file, write it in the format the
//! output's extension names, and check that the copy has the same canonical
//! text (the same mesh, whatever order the writer chose).
//!
//! ```sh
//! cargo run --example convert -- IN OUT     # e.g. scan.ply scan.obj.gz
//! cargo run --example convert               # a fixture into a temp dir
//! ```

use std::error::Error;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args_os().skip(1).map(PathBuf::from);
    let input = args.next().unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/fixtures/topology/klein.ply"
        ))
    });
    // Without an output, a fresh directory of our own (removed at the end).
    let scratch = tempfile::tempdir()?;
    let output = args
        .next()
        .unwrap_or_else(|| scratch.path().join("klein.obj"));

    let read = chimesh::read_mesh(&input)?;
    for warning in &read.warnings {
        eprintln!("warning: {warning}");
    }
    let report = chimesh::write_mesh(&read.mesh, &output)?;
    for what in &report.dropped {
        eprintln!("dropped: {what}");
    }
    for what in &report.converted {
        eprintln!("converted: {what}");
    }
    let copy = chimesh::read_mesh(&output)?;
    let same = chimesh::canonical_text(&copy.mesh) == chimesh::canonical_text(&read.mesh);
    println!(
        "{} -> {}: {} vertices, {} faces, {}",
        input.display(),
        output.display(),
        read.mesh.n_vertices(),
        read.mesh.n_faces(),
        if same {
            "same canonical text"
        } else {
            "canonical text differs (a format of lower precision?)"
        }
    );
    Ok(())
}
