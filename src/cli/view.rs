//! `chimesh view FILE -o out.svg`: a picture of any mesh file — a 3D view
//! by default, the x, y plane coloured by triangle quality with `--flat`.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use chimesh::io::{self, Input};
use chimesh::render::{self, PlanarStyle, Projection, ViewStyle};

use super::{warn, CliError, ReadArgs, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY, OBJ, OFF or STL file (optionally .gz), or `-` for standard input.
    pub file: Input,
    #[command(flatten)]
    pub read: ReadArgs,
    /// The SVG to write, or `-` for standard output.
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
    /// Draw every face's edges (3D view).
    #[arg(long)]
    pub wireframe: bool,
    /// Parallel projection instead of perspective (3D view).
    #[arg(long)]
    pub orthographic: bool,
    /// Shade faces seen from behind like front faces (3D view).
    #[arg(long)]
    pub no_back_tint: bool,
    /// Draw x, y as a planar mesh coloured by minimum angle, with the
    /// boundary in bold and the min-angle histogram in the legend.
    #[arg(long)]
    pub flat: bool,
    /// Vertex and face ids (with --flat, up to 2000 faces).
    #[arg(long)]
    pub label: bool,
}

fn refuse(message: String) -> CliError {
    CliError::Message { message, code: 2 }
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let to_stdout = args.output == Path::new("-");
    let is_svg = to_stdout
        || args
            .output
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    if !is_svg {
        return Err(refuse(format!(
            "{}: `chimesh view` writes SVG: give an output name ending in .svg",
            args.output.display()
        )));
    }
    if args.label && !args.flat {
        return Err(refuse(
            "--label needs --flat (labels are drawn on the planar picture)".into(),
        ));
    }
    let doc = args.read.read(&args.file)?;
    let mesh = doc.to_mesh().map_err(|e| io::placed(&args.file, e))?;
    let title = args
        .file
        .path()
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned());
    let svg = if args.flat {
        if args.label && mesh.n_faces() > render::planar::LABEL_FACE_LIMIT {
            warn(format_args!(
                "{} faces: labels are drawn only up to {}",
                mesh.n_faces(),
                render::planar::LABEL_FACE_LIMIT
            ));
        }
        render::planar_svg(
            &mesh,
            &PlanarStyle {
                labels: args.label,
                title,
                no_legend: false,
            },
        )
    } else {
        let style = ViewStyle {
            projection: if args.orthographic {
                Projection::Orthographic
            } else {
                Projection::Perspective
            },
            wireframe: args.wireframe,
            tint_back_faces: !args.no_back_tint,
            title,
            ..ViewStyle::default()
        };
        render::view3d_svg(&mesh, &style)
    };
    let mut out = Stdout::lock();
    if to_stdout {
        // The picture is the output: no "wrote" line inside the SVG stream.
        out.write_str(&svg)?;
        out.finish()?;
        return Ok(ExitCode::SUCCESS);
    }
    io::write_atomic(&args.output, svg.as_bytes())?;
    writeln!(
        out,
        "wrote {} ({} faces)",
        args.output.display(),
        mesh.n_faces()
    )?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
