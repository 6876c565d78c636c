use std::path::{Path, PathBuf};
use std::process::ExitCode;

use chimesh::io::{self, Document, Format};
use chimesh::render::{gluing_svg, view3d_svg, GluingDiagram, ViewStyle};
use chimesh::surface::{self, Surface, SurfaceKind, SurfaceOptions, DEFAULT_H};

use super::{CliError, MemoryBudget, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// disk, cylinder, mobius, torus, klein, rp2 or sphere.
    pub kind: String,
    /// Target edge length on the unit square (the square gets ceil(1/h) segments per side).
    #[arg(long, default_value_t = DEFAULT_H)]
    pub h: f64,
    /// Keep the square's own coordinates (z = 0) instead of embedding in R³.
    #[arg(long)]
    pub flat: bool,
    /// Output files by extension: .ply (binary), .obj, or .svg (a 3D view;
    /// with --flat, the gluing diagram of the meshed square).
    #[arg(short = 'o', long = "output")]
    pub outputs: Vec<PathBuf>,
    /// Memory the job may use: `auto` (what this machine has available) or
    /// a byte count such as 4G; a larger estimate is refused before meshing.
    #[arg(long, value_name = "BYTES|auto", default_value = "auto", value_parser = super::parse_memory_budget)]
    pub max_memory: MemoryBudget,
}

/// What one `-o` path gets.
#[derive(Clone, Copy)]
enum Output {
    Mesh(Format),
    Svg,
}

fn refuse(message: String) -> CliError {
    CliError::Message { message, code: 2 }
}

fn output_kind(path: &Path) -> Result<Output, CliError> {
    let svg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    if svg {
        return Ok(Output::Svg);
    }
    Format::from_path(path).map(Output::Mesh).ok_or_else(|| {
        refuse(format!(
            "{}: cannot tell the output format: use a .ply, .obj or .svg name",
            path.display()
        ))
    })
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let kind: SurfaceKind = args
        .kind
        .parse()
        .map_err(|e: surface::UnknownKind| refuse(e.to_string()))?;
    // Refuse an unwritable format before doing any work.
    let outputs = args
        .outputs
        .iter()
        .map(|path| output_kind(path).map(|o| (path, o)))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(estimate) = surface::estimate_job(args.h) {
        let what = format!("h = {} ({:.3e} triangles)", args.h, estimate.triangles);
        args.max_memory.check(&what, estimate.bytes)?;
    }
    let built = surface::build(
        kind,
        &SurfaceOptions {
            h: args.h,
            flat: args.flat,
        },
    )
    .map_err(|e| refuse(e.to_string()))?;
    let mut out = Stdout::lock();
    print_summary(&mut out, &built, args.h)?;
    let mut doc = Document::from_mesh(&built.mesh);
    doc.comments.push(format!(
        "chimesh surface {kind} --h {}{}: {} segments per side",
        args.h,
        if args.flat { " --flat" } else { "" },
        built.n
    ));
    for (path, output) in outputs {
        match output {
            Output::Mesh(format) => {
                io::write(path, &doc, format)?;
            }
            Output::Svg => io::write_atomic(path, svg(&built, args.flat)?.as_bytes())?,
        }
        writeln!(out, "wrote {}", path.display())?;
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// The 3D view of the surface, or with `flat` the gluing diagram of the square.
fn svg(s: &Surface, flat: bool) -> Result<String, CliError> {
    let title = format!(
        "{} (χ = {}), h = 1/{}",
        s.kind.title(),
        s.mesh.euler_characteristic(),
        s.n
    );
    if !flat {
        let style = ViewStyle {
            wireframe: true,
            title: Some(title),
            ..ViewStyle::default()
        };
        return Ok(view3d_svg(&s.mesh, &style));
    }
    let square = s.square_mesh().map_err(|e| refuse(e.to_string()))?;
    let mut diagram = GluingDiagram::for_kind(s.kind).with_classes(s.class_labels());
    diagram.title = Some(title);
    gluing_svg(&square, &diagram).map_err(|e| refuse(e.to_string()))
}

fn print_summary(out: &mut Stdout, s: &Surface, h: f64) -> Result<(), CliError> {
    let m = &s.mesh;
    let seams = m
        .edges()
        .filter(|&e| m.edge_face_count(e) == 2 && m.is_twin_flipped(m.edge_halfedge(e)))
        .count();
    writeln!(
        out,
        "{} from the unit square: h = {h}, {} segments per side ({})",
        s.kind.title(),
        s.n,
        surface::default_mesher().name()
    )?;
    writeln!(
        out,
        "vertices {}  edges {}  faces {}  χ = {}  boundary loops {}",
        m.n_vertices(),
        m.n_edges(),
        m.n_faces(),
        m.euler_characteristic(),
        m.boundary_loops().len()
    )?;
    writeln!(
        out,
        "orientation-reversing seam edges (flipped twins): {seams}"
    )?;
    let c = &s.corners;
    if c.flips + c.splits + c.fold_splits > 0 {
        writeln!(
            out,
            "corner treatment: {} edge flips, {} corner splits, {} fold splits",
            c.flips, c.splits, c.fold_splits
        )?;
    }
    Ok(())
}
