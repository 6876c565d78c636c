use std::fmt::Display;
use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::io;
use chimesh::mesh::MeshProblems;
use chimesh::Mesh;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY or OBJ file.
    pub file: PathBuf,
}

/// How many ids of each problem are listed.
const FIRST: usize = 5;

/// Exit 0 when clean, 1 when problems were found, 2 when the file is unreadable.
pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let doc = io::read(&args.file)?;
    for w in &doc.warnings {
        eprintln!("chimesh: warning: {w}");
    }
    let name = args.file.display();
    println!(
        "{name}: {} vertices, {} faces, {} corners",
        doc.positions.len(),
        doc.faces.len(),
        doc.faces.n_corners()
    );
    let bad = doc.out_of_range_corners();
    if !bad.is_empty() {
        let ids = bad
            .iter()
            .map(|b| format!("f{} corner {} -> v{}", b.face, b.corner, b.index));
        let place = io::face_location(&args.file, bad[0].face)
            .map(|at| format!(", the first at {name} {at}"))
            .unwrap_or_default();
        println!(
            "out-of-range indices: {} (vertices are v0..v{}) {}{place}",
            bad.len(),
            doc.positions.len() as i64 - 1,
            first(ids)
        );
        return Ok(ExitCode::from(1));
    }
    let mesh = match doc.to_mesh() {
        Ok(m) => m,
        Err(e) => {
            println!("cannot build the mesh: {}", io::placed(&args.file, e));
            return Ok(ExitCode::from(1));
        }
    };
    let report = mesh.validate();
    if !report.is_ok() {
        println!("half-edge invariants broken (a chimesh bug, please report):\n{report}");
        return Ok(ExitCode::from(1));
    }
    let problems = mesh.problems();
    print_problems(&mesh, &problems);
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

fn print_problems(mesh: &Mesh, p: &MeshProblems) {
    let line =
        |what: &str, n: usize, ids: String| println!("{}", format!("{what}: {n} {ids}").trim_end());
    line(
        "degenerate faces",
        p.degenerate_faces.len(),
        first(p.degenerate_faces.iter()),
    );
    let dups = p
        .duplicate_faces
        .iter()
        .map(|d| format!("{} = {}", d.face, d.same_as));
    line("duplicate faces", p.duplicate_faces.len(), first(dups));
    let edges = |es: &[chimesh::EdgeId]| {
        first(es.iter().map(|&e| {
            let (a, b) = mesh.edge_vertices(e);
            format!("{e} {a}-{b}")
        }))
    };
    line(
        "non-manifold edges",
        p.non_manifold_edges.len(),
        edges(&p.non_manifold_edges),
    );
    line(
        "non-manifold vertices",
        p.non_manifold_vertices.len(),
        first(p.non_manifold_vertices.iter()),
    );
    line(
        "unreferenced vertices",
        p.unreferenced_vertices.len(),
        first(p.unreferenced_vertices.iter()),
    );
    line(
        "inconsistently oriented edges",
        p.inconsistently_oriented_edges.len(),
        edges(&p.inconsistently_oriented_edges),
    );
    if p.is_clean() {
        println!("no problems found");
    }
}
