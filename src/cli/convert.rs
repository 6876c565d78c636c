use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::io::{self, Format};

use super::{stderr_line, warn, CliError};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Input file (.ply or .obj).
    pub input: PathBuf,
    /// Output file; `.ply` is written as binary little-endian unless `--to` says otherwise.
    pub output: PathBuf,
    /// ply (ascii), ply-le, ply-be or obj; default from the extension.
    #[arg(long)]
    pub to: Option<String>,
    /// Split polygons into triangles (fans for convex ones, ear clipping otherwise).
    #[arg(long)]
    pub triangulate: bool,
    /// For PLY output: copy each vertex whose corners use several normals or
    /// texture coordinates (flat shading, UV seams), so none is dropped.
    #[arg(long)]
    pub split_vertices: bool,
}

fn refuse(message: String) -> CliError {
    CliError::Message { message, code: 2 }
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let format = match &args.to {
        Some(name) => Format::from_name(name).ok_or_else(|| {
            refuse(format!(
                "unknown --to `{name}`: expected ply, ply-le, ply-be or obj"
            ))
        })?,
        None => Format::from_path(&args.output).ok_or_else(|| {
            refuse(format!(
                "{}: cannot tell the output format: use a .ply or .obj name, or --to",
                args.output.display()
            ))
        })?,
    };
    let mut doc = io::read(&args.input)?;
    doc.warnings.iter().for_each(warn);
    let bad = doc.out_of_range_corners();
    if let Some(b) = bad.first() {
        let error = io::placed(&args.input, b.error(doc.positions.len()));
        return Err(refuse(format!(
            "{error} ({} such corners); nothing written",
            bad.len()
        )));
    }
    if args.triangulate {
        doc = io::triangulate(&doc).map_err(|e| io::placed(&args.input, e))?;
    }
    // OBJ holds normals and texture coordinates per corner: nothing to split.
    let split = if format.is_ply() {
        io::vertices_to_split(&doc)
    } else {
        0
    };
    if args.split_vertices && split > 0 {
        doc = io::split_vertices(&doc);
    }
    let report = io::write(&args.output, &doc, format)?;
    for file in &report.written {
        stderr_line(format_args!("wrote {file}"));
    }
    if !report.dropped.is_empty() {
        let hint = match split {
            n if n > 0 && !args.split_vertices => {
                format!(" (use --split-vertices to keep them by splitting {n} vertices)")
            }
            _ => String::new(),
        };
        stderr_line(format_args!("dropped: {}{hint}", report.dropped.join(", ")));
    }
    Ok(ExitCode::SUCCESS)
}
