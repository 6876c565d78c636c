use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::canon::{self, DiffOptions, DiffReport, MeshTable};
use chimesh::io;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    pub a: PathBuf,
    pub b: PathBuf,
    /// Largest distance at which two vertices count as the same (0: bit-equal).
    #[arg(long, default_value_t = 0.0)]
    pub tol: f64,
    /// One JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Exit 0 when the files hold the same mesh, 1 when they differ, 2 when one is unreadable.
pub fn run(args: Args) -> Result<ExitCode, CliError> {
    if !(args.tol >= 0.0 && args.tol.is_finite()) {
        return Err(CliError::Message {
            message: format!("--tol must be a finite number ≥ 0, got {}", args.tol),
            code: 2,
        });
    }
    let a = MeshTable::from_document(&io::read(&args.a)?);
    let b = MeshTable::from_document(&io::read(&args.b)?);
    let report = canon::diff(
        &a,
        &b,
        &DiffOptions {
            tol: args.tol,
            ..DiffOptions::default()
        },
    );
    if args.json {
        let text = serde_json::to_string_pretty(&report).map_err(|e| CliError::Message {
            message: e.to_string(),
            code: 2,
        })?;
        println!("{text}");
    } else {
        print_report(&args, &report);
    }
    Ok(ExitCode::from(if report.same { 0 } else { 1 }))
}

fn print_report(args: &Args, r: &DiffReport) {
    let (a, b) = (args.a.display(), args.b.display());
    if r.same {
        println!(
            "same mesh: {} vertices, {} faces",
            r.vertices[0], r.faces[0]
        );
        return;
    }
    println!("A = {a}\nB = {b}");
    if r.vertices[0] != r.vertices[1] || r.faces[0] != r.faces[1] {
        println!(
            "counts differ: A has {} vertices and {} faces, B has {} and {}",
            r.vertices[0], r.faces[0], r.vertices[1], r.faces[1]
        );
    }
    for (side, n, list) in [
        ("A", r.unmatched_vertices[0], &r.unmatched_vertices_a),
        ("B", r.unmatched_vertices[1], &r.unmatched_vertices_b),
    ] {
        if n > 0 {
            println!("{n} vertices of {side} have no match within {}:", args.tol);
            for v in list {
                println!(
                    "  {side} vertex {} at ({}, {}, {})",
                    v.index, v.position[0], v.position[1], v.position[2]
                );
            }
        }
    }
    let faces = |label: &str, n: usize, list: &[Vec<u32>]| {
        if n > 0 {
            println!("{n} {label}:");
            for f in list {
                println!(
                    "  {}",
                    f.iter()
                        .map(|v| v.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                );
            }
        }
    };
    faces(
        "faces only in A (A's canonical vertex numbers)",
        r.faces_only_in_a_count,
        &r.faces_only_in_a,
    );
    faces(
        "faces only in B (B's canonical vertex numbers)",
        r.faces_only_in_b_count,
        &r.faces_only_in_b,
    );
    faces(
        "faces of A flipped in B",
        r.flipped_faces_count,
        &r.flipped_faces,
    );
    for p in &r.properties_only_in_a {
        println!("only in A: {p}");
    }
    for p in &r.properties_only_in_b {
        println!("only in B: {p}");
    }
    for p in &r.property_differences {
        println!("{p}");
    }
}
