use std::path::{Path, PathBuf};
use std::process::ExitCode;

use chimesh::io::attributes::Semantic;
use chimesh::io::{self, Compression, Document, Format, Input};

use super::{stderr_line, CliError, ReadArgs, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Input file (.ply, .obj, .off or .stl, optionally .gz), or `-` for standard input.
    pub input: Input,
    /// Output file, or `-` for standard output; `.ply` is written as binary
    /// little-endian and `.stl` as binary STL unless `--to` says otherwise,
    /// `.gz` is gzipped.
    pub output: PathBuf,
    /// ply (ascii), ply-le, ply-be, obj, off, stl (binary) or stl-ascii,
    /// each optionally with `.gz` (`ply.gz`); default from the extension.
    #[arg(long)]
    pub to: Option<String>,
    #[command(flatten)]
    pub read: ReadArgs,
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

/// Whether an output argument means standard output.
fn is_stdout(output: &Path) -> bool {
    output == Path::new("-")
}

/// The output's format and compression: `--to` first (a `.gz` suffix on it
/// or on the name compresses), else the name; standard output has no name.
fn target(args: &Args) -> Result<(Format, Compression), CliError> {
    let named = if is_stdout(&args.output) {
        Compression::None
    } else {
        Compression::from_path(&args.output)
    };
    match &args.to {
        Some(name) => {
            let (base, compression) = match name.strip_suffix(".gz") {
                Some(base) => (base, Compression::Gzip),
                None => (name.as_str(), named),
            };
            let format = Format::from_name(base).ok_or_else(|| {
                refuse(format!(
                    "unknown --to `{name}`: expected {}, optionally followed by .gz",
                    Format::NAMES
                ))
            })?;
            Ok((format, compression))
        }
        None if is_stdout(&args.output) => Err(refuse(
            "writing to standard output (`-`) needs --to FORMAT".to_string(),
        )),
        None => Format::from_path(&args.output)
            .map(|f| (f, named))
            .ok_or_else(|| {
                refuse(format!(
                    "{}: cannot tell the output format: use a .ply, .obj, .off or .stl name \
                     (optionally .gz), or --to",
                    args.output.display()
                ))
            }),
    }
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let (format, compression) = target(&args)?;
    let mut doc = args.read.read(&args.input)?;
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
    // A target that holds normals and texture coordinates per corner (OBJ)
    // has nothing to split.
    let split = if format.carries(Semantic::Normal).corner {
        0
    } else {
        io::vertices_to_split(&doc)
    };
    if args.split_vertices && split > 0 {
        doc = io::split_vertices(&doc);
    }
    let report = write(&args.output, &doc, format, compression)?;
    if !report.converted.is_empty() {
        stderr_line(format_args!("converted: {}", report.converted.join(", ")));
    }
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

/// To a file atomically, or to standard output through [`Stdout`], so that
/// a failed write there exits 2 too.
fn write(
    output: &Path,
    doc: &Document,
    format: Format,
    compression: Compression,
) -> Result<io::WriteReport, CliError> {
    if !is_stdout(output) {
        return Ok(io::write_with(output, doc, format, compression)?);
    }
    let (bytes, report) = io::encode(doc, format, compression, "<stdout>")?;
    let mut out = Stdout::lock();
    out.write_bytes(&bytes)?;
    out.finish()?;
    Ok(report)
}
