use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::io::{self, Document, Format};
use chimesh::surface::{self, Surface, SurfaceKind, SurfaceOptions, DEFAULT_H};

use super::CliError;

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
    /// Output files; the format follows the extension (.ply binary, .obj).
    #[arg(short = 'o', long = "output")]
    pub outputs: Vec<PathBuf>,
}

fn refuse(message: String) -> CliError {
    CliError::Message { message, code: 2 }
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let kind: SurfaceKind = args
        .kind
        .parse()
        .map_err(|e: surface::UnknownKind| refuse(e.to_string()))?;
    // Refuse an unwritable format before doing any work.
    let formats = args
        .outputs
        .iter()
        .map(|path| {
            Format::from_path(path).map(|f| (path, f)).ok_or_else(|| {
                refuse(format!(
                    "{}: cannot tell the output format: use a .ply or .obj name",
                    path.display()
                ))
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let built = surface::build(
        kind,
        &SurfaceOptions {
            h: args.h,
            flat: args.flat,
        },
    )
    .map_err(|e| refuse(e.to_string()))?;
    print_summary(&built, args.h);
    let mut doc = Document::from_mesh(&built.mesh);
    doc.comments.push(format!(
        "chimesh surface {kind} --h {}{}: {} segments per side",
        args.h,
        if args.flat { " --flat" } else { "" },
        built.n
    ));
    for (path, format) in formats {
        io::write(path, &doc, format)?;
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

fn print_summary(s: &Surface, h: f64) {
    let m = &s.mesh;
    let seams = m
        .edges()
        .filter(|&e| m.edge_face_count(e) == 2 && m.is_twin_flipped(m.edge_halfedge(e)))
        .count();
    println!(
        "{} from the unit square: h = {h}, {} segments per side ({})",
        s.kind.title(),
        s.n,
        surface::default_mesher().name()
    );
    println!(
        "vertices {}  edges {}  faces {}  χ = {}  boundary loops {}",
        m.n_vertices(),
        m.n_edges(),
        m.n_faces(),
        m.euler_characteristic(),
        m.boundary_loops().len()
    );
    println!("orientation-reversing seam edges (flipped twins): {seams}");
    if s.corners.flips + s.corners.splits > 0 {
        println!(
            "corner treatment: {} edge flips, {} edge splits",
            s.corners.flips, s.corners.splits
        );
    }
}
