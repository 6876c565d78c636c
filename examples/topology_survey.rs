//! A topology survey over a folder: every mesh file in it (by name order),
//! its Euler characteristic, orientability, surface and integer homology.
//! A file that cannot be read is reported and the survey goes on.
//!
//! ```sh
//! cargo run --example topology_survey -- DIR   # default: fixtures/topology
//! ```

use std::error::Error;
use std::path::{Path, PathBuf};

/// The extensions the readers take (under an optional `.gz`).
const MESH_EXTENSIONS: [&str; 4] = ["ply", "obj", "off", "stl"];

fn is_mesh_file(path: &Path) -> bool {
    let name = path.to_string_lossy().to_ascii_lowercase();
    let name = name.strip_suffix(".gz").unwrap_or(&name);
    MESH_EXTENSIONS
        .iter()
        .any(|ext| name.ends_with(&format!(".{ext}")))
}

fn main() -> Result<(), Box<dyn Error>> {
    let dir = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/topology"))
        });
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)?
        .map(|entry| entry.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    // Directory order is the file system's: sort for a stable survey.
    files.retain(|p| is_mesh_file(p));
    files.sort();
    println!(
        "{:<36} {:>4} {:>10}  {:<28} H0, H1, H2 over Z",
        "file", "χ", "orientable", "surface"
    );
    let mut failed = 0;
    for path in &files {
        let name = path.file_name().unwrap_or_default().to_string_lossy();
        let read = match chimesh::read_mesh(path) {
            Ok(read) => read,
            Err(e) => {
                println!("{name:<36} cannot read: {e}");
                failed += 1;
                continue;
            }
        };
        let r = chimesh::topology_report(&read.mesh);
        let orientable = r.orientable.map_or("n/a".to_string(), |o| o.to_string());
        let surface = r
            .surface
            .map_or("(not a manifold)".to_string(), |s| s.join("; "));
        println!(
            "{name:<36} {:>4} {orientable:>10}  {surface:<28} {}",
            r.euler_characteristic,
            r.homology_z.join(", ")
        );
    }
    println!("{} files, {failed} unreadable", files.len());
    Ok(())
}
