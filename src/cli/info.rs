//! `chimesh info FILE [--json] [--generators [--shortest] [-o cycles.obj|.ply|.svg]]`:
//! the topology report of a PLY or OBJ file, and homology generators as cycles.

use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::io::{self, Document, Input};
use chimesh::topology::{self, HomologyMethod, TopologyReport};

use super::info_cycles as cycles;
use super::{json_with_warnings, CliError, ReadArgs, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY, OBJ, OFF or STL file (optionally .gz), or `-` for standard input.
    pub file: Input,
    #[command(flatten)]
    pub read: ReadArgs,
    /// One JSON object on one line instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Homology generators: a basis of H1 over Z/2 as edge cycles, generators
    /// over Z with their orders, a fundamental class per closed component.
    #[arg(long)]
    pub generators: bool,
    /// With --generators: a shortest basis over Z/2 (Erickson–Whittlesey,
    /// edge lengths from the positions; manifold meshes up to 5000 vertices).
    #[arg(long, requires = "generators")]
    pub shortest: bool,
    /// Write the Z/2 cycles as polylines: .obj (`l` lines), .ply (an
    /// `edge` element with a `cycle` property) or .svg (drawn over the
    /// mesh, one colour per cycle; flat when every z is 0, else in 3D).
    #[arg(short = 'o', long = "output", requires = "generators")]
    pub outputs: Vec<PathBuf>,
}

/// Exit 0 with the report, 2 when the file cannot be read or built.
pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let outputs = cycles::output_formats(&args.outputs)?;
    let doc = args.read.read(&args.file)?;
    if args.json && !args.generators {
        // Triangle surfaces need no half-edge mesh for the report.
        if let Some(info) = chimesh::info_triangles(&doc.positions, &doc.faces) {
            let mut out = Stdout::lock();
            print_json(&mut out, &info, &doc)?;
            out.finish()?;
            return Ok(ExitCode::SUCCESS);
        }
    }
    let mesh = doc.to_mesh().map_err(|e| io::placed(&args.file, e))?;
    let generators = if args.generators {
        Some(cycles::generators(&mesh, args.shortest)?)
    } else {
        None
    };
    let mut out = Stdout::lock();
    if let Some(g) = &generators {
        for (path, format) in outputs {
            cycles::write(path, format, &mesh, &g.z2)?;
            super::stderr_line(format_args!("wrote {}", path.display()));
        }
    }
    if args.json {
        print_json(&mut out, &chimesh::info(&mesh, generators.as_ref()), &doc)?;
    } else {
        let report = topology::report(&mesh);
        let diameter = chimesh::mesh_diameter(&mesh);
        out.write_str(&table(&args.file.to_string(), &report, diameter))?;
        if let Some(g) = &generators {
            out.write_str(&cycles::summary(&mesh, g))?;
        }
        if mesh.n_faces() > 0 {
            writeln!(out, "min angle per face, 5° bins:")?;
            out.write_str(&chimesh::render::min_angle_histogram(&mesh).to_text(40))?;
        }
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// `info --json`'s line: the report and the reader's warnings.
fn print_json(out: &mut Stdout, info: &chimesh::Info, doc: &Document) -> Result<(), CliError> {
    let warnings: Vec<_> = doc.warnings.iter().collect();
    let json = json_with_warnings(info, &warnings);
    let text = serde_json::to_string(&json).map_err(|e| CliError::Message {
        message: format!("cannot encode the report as JSON: {e}"),
        code: 2,
    })?;
    writeln!(out, "{text}")?;
    Ok(())
}

/// The report as aligned `label  value` lines; "-" where a value does not
/// apply (e.g. genus of a non-orientable or non-manifold mesh).
pub fn table(file: &str, r: &TopologyReport, mesh_diameter: f64) -> String {
    let yes_no = |b: bool| if b { "yes" } else { "no" }.to_string();
    let opt = |v: Option<String>| v.unwrap_or_else(|| "-".to_string());
    let triple = |b: [u64; 3]| format!("{} {} {}", b[0], b[1], b[2]);
    let rows: Vec<(&str, String)> = vec![
        ("file", file.to_string()),
        ("vertices", r.vertices.to_string()),
        ("edges", r.edges.to_string()),
        ("faces", r.faces.to_string()),
        ("isolated vertices", r.isolated_vertices.to_string()),
        ("Euler characteristic", r.euler_characteristic.to_string()),
        ("components", r.components.to_string()),
        ("boundary edges", r.boundary_edges.to_string()),
        ("boundary loops", r.boundary_loops.to_string()),
        ("non-manifold edges", r.non_manifold_edges.to_string()),
        ("non-manifold vertices", r.non_manifold_vertices.to_string()),
        ("degenerate faces", r.degenerate_faces.to_string()),
        ("duplicate faces", r.duplicate_faces.to_string()),
        ("manifold", yes_no(r.manifold)),
        ("orientable", opt(r.orientable.map(yes_no))),
        ("consistently oriented", yes_no(r.consistently_oriented)),
        ("genus", opt(r.genus.map(|g| g.to_string()))),
        ("crosscaps", opt(r.crosscaps.map(|k| k.to_string()))),
        ("surface", surface(r)),
        ("Betti numbers over Z/2", triple(r.betti_z2)),
        ("Betti numbers over Q", triple(r.betti_q)),
        ("Betti numbers over Z/3", triple(r.betti_z3)),
        ("H0, H1, H2 over Z", r.homology_z.join(", ")),
        (
            "homology computed by",
            method(r.homology_method).to_string(),
        ),
        ("mesh diameter", mesh_diameter.to_string()),
    ];
    let width = rows
        .iter()
        .map(|(k, _)| k.chars().count())
        .max()
        .unwrap_or(0);
    rows.iter()
        .map(|(k, v)| format!("{k:<width$}  {v}\n"))
        .collect()
}

/// The surface names, or what a file without faces is.
fn surface(r: &TopologyReport) -> String {
    match &r.surface {
        _ if r.faces == 0 && r.vertices > 0 => {
            format!("point cloud ({} vertices, no faces)", r.vertices)
        }
        Some(s) => s.join(", "),
        None => "-".to_string(),
    }
}

fn method(m: HomologyMethod) -> &'static str {
    match m {
        HomologyMethod::ClosedForm => "closed forms (manifold components)",
        HomologyMethod::Exact => "exact elimination of the boundary matrices",
    }
}
