use std::fmt::Display;
use std::process::ExitCode;

use chimesh::io::{self, Input};
use chimesh::mesh::MeshProblems;
use chimesh::Mesh;

use super::{CliError, ReadArgs, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY, OBJ, OFF or STL file (optionally .gz), or `-` for standard input.
    pub file: Input,
    #[command(flatten)]
    pub read: ReadArgs,
}

/// How many ids of each problem are listed.
const FIRST: usize = 5;

/// Exit 0 when clean, 1 when problems were found, 2 when the file is unreadable.
pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let doc = args.read.read(&args.file)?;
    let mut out = Stdout::lock();
    let code = report(&mut out, &args, &doc)?;
    out.finish()?;
    Ok(code)
}

/// Prints the counts and the first problem found at the lowest level that has one:
/// corners out of range, then the mesh build, then invariants, then defects.
/// A point cloud (vertices, no faces) is clean.
fn report(out: &mut Stdout, args: &Args, doc: &io::Document) -> Result<ExitCode, CliError> {
    let name = &args.file;
    writeln!(
        out,
        "{name}: {} vertices, {} faces, {} corners",
        doc.positions.len(),
        doc.faces.len(),
        doc.faces.n_corners()
    )?;
    if doc.faces.is_empty() && !doc.positions.is_empty() {
        // Scans without connectivity are data, not a mesh whose every
        // vertex is unreferenced.
        writeln!(
            out,
            "point cloud: {} vertices, no faces",
            doc.positions.len()
        )?;
        return Ok(ExitCode::SUCCESS);
    }
    let bad = doc.out_of_range_corners();
    if !bad.is_empty() {
        let ids = bad
            .iter()
            .map(|b| format!("f{} corner {} -> v{}", b.face, b.corner, b.index));
        let place = io::face_location(&args.file, bad[0].face)
            .map(|at| format!(", the first at {name} {at}"))
            .unwrap_or_default();
        writeln!(
            out,
            "out-of-range indices: {} (vertices are v0..v{}) {}{place}",
            bad.len(),
            doc.positions.len() as i64 - 1,
            first(ids)
        )?;
        return Ok(ExitCode::from(1));
    }
    let mesh = match doc.to_mesh() {
        Ok(m) => m,
        Err(e) => {
            writeln!(out, "cannot build the mesh: {}", io::placed(&args.file, e))?;
            return Ok(ExitCode::from(1));
        }
    };
    let report = mesh.validate();
    if !report.is_ok() {
        writeln!(
            out,
            "half-edge invariants broken (a chimesh bug, please report):\n{report}"
        )?;
        return Ok(ExitCode::from(1));
    }
    let problems = mesh.problems();
    print_problems(out, &mesh, &problems)?;
    Ok(ExitCode::from(if problems.is_clean() { 0 } else { 1 }))
}

fn first<T: Display>(items: impl ExactSizeIterator<Item = T>) -> String {
    let n = items.len();
    let shown: Vec<String> = items.take(FIRST).map(|x| x.to_string()).collect();
    match n {
        0 => String::new(),
        n if n > FIRST => format!("({}, …)", shown.join(", ")),
        _ => format!("({})", shown.join(", ")),
    }
}

fn print_problems(out: &mut Stdout, mesh: &Mesh, p: &MeshProblems) -> Result<(), CliError> {
    let dups = p
        .duplicate_faces
        .iter()
        .map(|d| format!("{} = {}", d.face, d.same_as));
    let edges = |es: &[chimesh::EdgeId]| {
        first(es.iter().map(|&e| {
            let (a, b) = mesh.edge_vertices(e);
            format!("{e} {a}-{b}")
        }))
    };
    let rows = [
        (
            "degenerate faces",
            p.degenerate_faces.len(),
            first(p.degenerate_faces.iter()),
        ),
        ("duplicate faces", p.duplicate_faces.len(), first(dups)),
        (
            "non-manifold edges",
            p.non_manifold_edges.len(),
            edges(&p.non_manifold_edges),
        ),
        (
            "non-manifold vertices",
            p.non_manifold_vertices.len(),
            first(p.non_manifold_vertices.iter()),
        ),
        (
            "unreferenced vertices",
            p.isolated_vertices.len(),
            first(p.isolated_vertices.iter()),
        ),
        (
            "inconsistently oriented edges",
            p.inconsistently_oriented_edges.len(),
            edges(&p.inconsistently_oriented_edges),
        ),
    ];
    for (what, n, ids) in rows {
        writeln!(out, "{}", format!("{what}: {n} {ids}").trim_end())?;
    }
    if p.is_clean() {
        writeln!(out, "no problems found")?;
    }
    Ok(())
}
