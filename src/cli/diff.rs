use std::process::ExitCode;

use chimesh::canon::{self, DiffOptions, DiffReport};
use chimesh::io::Input;

use super::{json_with_warnings, CliError, ReadArgs, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY, OBJ, OFF or STL file (optionally .gz), or `-` for standard input.
    pub a: Input,
    /// Another; at most one of the two can be `-`.
    pub b: Input,
    // `--from` applies to the `-` side only: files are read as their names say.
    #[command(flatten)]
    pub read: ReadArgs,
    /// Largest distance at which two vertices count as the same (0: bit-equal).
    ///
    /// It applies to real-valued attributes too, channel by channel: two
    /// normals, texture coordinates, float colours (as fractions of full
    /// intensity), OBJ `w` or `float`/`double` properties are the same when
    /// every channel differs by at most T. Integer properties, colours of a
    /// side stored as integers, and OBJ groups/materials compare exactly.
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
    if args.a == Input::Stdin && args.b == Input::Stdin {
        return Err(CliError::Message {
            message: "standard input (`-`) can be only one side of a diff".to_string(),
            code: 2,
        });
    }
    // Files are read as their names say; `--from` is for the nameless side.
    let read = |input: &Input| {
        let side = ReadArgs {
            from: args.read.from.filter(|_| *input == Input::Stdin),
            strict: args.read.strict,
            no_weld: args.read.no_weld,
        };
        side.read(input)
    };
    let (doc_a, doc_b) = (read(&args.a)?, read(&args.b)?);
    let report = canon::diff_documents(
        &doc_a,
        &doc_b,
        &DiffOptions {
            tol: args.tol,
            ..DiffOptions::default()
        },
    );
    let mut out = Stdout::lock();
    if args.json {
        let warnings: Vec<_> = doc_a.warnings.iter().chain(&doc_b.warnings).collect();
        let value = json_with_warnings(&report, &warnings);
        let text = serde_json::to_string_pretty(&value).map_err(|e| CliError::Message {
            message: e.to_string(),
            code: 2,
        })?;
        writeln!(out, "{text}")?;
    } else {
        print_report(&mut out, &args, &report)?;
    }
    out.finish()?;
    Ok(ExitCode::from(if report.same { 0 } else { 1 }))
}

fn print_report(out: &mut Stdout, args: &Args, r: &DiffReport) -> Result<(), CliError> {
    let (a, b) = (&args.a, &args.b);
    if r.same {
        writeln!(
            out,
            "same mesh: {} vertices, {} faces",
            r.vertices[0], r.faces[0]
        )?;
        return Ok(());
    }
    writeln!(out, "A = {a}\nB = {b}")?;
    if r.vertices[0] != r.vertices[1] || r.faces[0] != r.faces[1] {
        writeln!(
            out,
            "counts differ: A has {} vertices and {} faces, B has {} and {}",
            r.vertices[0], r.faces[0], r.vertices[1], r.faces[1]
        )?;
    }
    for (side, n, list) in [
        ("A", r.unmatched_vertices[0], &r.unmatched_vertices_a),
        ("B", r.unmatched_vertices[1], &r.unmatched_vertices_b),
    ] {
        if n > 0 {
            writeln!(
                out,
                "{n} vertices of {side} have no match within {}:",
                args.tol
            )?;
            for v in list {
                writeln!(
                    out,
                    "  {side} vertex {} at ({}, {}, {})",
                    v.index, v.position[0], v.position[1], v.position[2]
                )?;
            }
        }
    }
    let face_lists: [(&str, usize, &[Vec<u32>]); 3] = [
        (
            "faces only in A (A's canonical vertex numbers)",
            r.faces_only_in_a_count,
            &r.faces_only_in_a,
        ),
        (
            "faces only in B (B's canonical vertex numbers)",
            r.faces_only_in_b_count,
            &r.faces_only_in_b,
        ),
        (
            "faces of A flipped in B",
            r.flipped_faces_count,
            &r.flipped_faces,
        ),
    ];
    for (label, n, list) in face_lists.into_iter().filter(|&(_, n, _)| n > 0) {
        writeln!(out, "{n} {label}:")?;
        for f in list {
            let ids: Vec<String> = f.iter().map(|v| v.to_string()).collect();
            writeln!(out, "  {}", ids.join(" "))?;
        }
    }
    for p in &r.properties_only_in_a {
        writeln!(out, "only in A: {p}")?;
    }
    for p in &r.properties_only_in_b {
        writeln!(out, "only in B: {p}")?;
    }
    for p in &r.property_differences {
        writeln!(out, "{p}")?;
    }
    Ok(())
}
