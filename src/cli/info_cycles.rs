//! `info --generators`: the generators computed, summarized, and written
//! as polylines (io's public API; glue only).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use chimesh::io::attributes::{
    Column, Element, Family, Property, PropertyData, PropertyKind, Scalar, TypeName,
};
use chimesh::io::{self, Document, Format};
use chimesh::topology::Generators;
use chimesh::{EdgeId, FaceList, Mesh};

use super::CliError;

fn refuse(message: String) -> CliError {
    CliError::Message { message, code: 2 }
}

/// Where the cycles of one `-o` path go.
#[derive(Clone, Copy, Debug)]
pub enum Target {
    /// Polylines in a mesh file (a format whose family holds edges).
    Mesh(Format),
    /// Drawn over the mesh in an SVG picture.
    Svg,
}

/// The target of each `-o` path, refused before any work when it is not
/// .obj, .ply or .svg.
pub fn output_formats(paths: &[PathBuf]) -> Result<Vec<(&PathBuf, Target)>, CliError> {
    paths
        .iter()
        .map(|p| {
            let svg = p
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
            match Format::from_path(p) {
                _ if svg => Ok((p, Target::Svg)),
                Some(f) if matches!(f.family(), Family::Ply | Family::Obj) => {
                    Ok((p, Target::Mesh(f)))
                }
                _ => Err(refuse(format!(
                    "{}: cannot tell the output format: use a .obj, .ply or .svg name for the cycles",
                    p.display()
                ))),
            }
        })
        .collect()
}

/// The generators, with the Z/2 basis replaced by a shortest one when asked.
pub fn generators(mesh: &Mesh, shortest: bool) -> Result<Generators, CliError> {
    chimesh::info_generators(mesh, shortest).map_err(|e| refuse(e.to_string()))
}

/// The table lines: counts, lengths and orders.
pub fn summary(mesh: &Mesh, g: &Generators) -> String {
    let lengths: Vec<String> =
        g.z2.iter()
            .map(|c| {
                let total: f64 = c.iter().map(|&e| mesh.edge_length(e)).sum();
                format!("{} edges, length {total:.6}", c.len())
            })
            .collect();
    let orders: Vec<String> = g.z.iter().map(|z| z.order.to_string()).collect();
    let mut text = format!("generators ({:?})\n", g.method);
    text.push_str(&format!("  H1 over Z/2: {} cycles\n", g.z2.len()));
    for (i, l) in lengths.iter().enumerate() {
        text.push_str(&format!("    cycle {i}: {l}\n"));
    }
    text.push_str(&format!(
        "  H1 over Z: {} generators, orders [{}] (0 = free)\n",
        g.z.len(),
        orders.join(", ")
    ));
    text.push_str(&format!(
        "  H2: {} classes over Z/2, {} over Z\n",
        g.h2.z2.len(),
        g.h2.z.len()
    ));
    text
}

/// Writes the cycles: OBJ polylines (each closed walk an `l` line, first
/// vertex repeated), a PLY `edge` element (vertex1, vertex2, cycle), or an
/// SVG picture with one colour per cycle.
pub fn write(
    path: &Path,
    target: Target,
    mesh: &Mesh,
    cycles: &[Vec<EdgeId>],
) -> Result<(), CliError> {
    let format = match target {
        Target::Mesh(format) => format,
        Target::Svg => {
            let title = format!("{} cycles over Z/2", cycles.len());
            let svg = chimesh::render::cycles_svg(mesh, cycles, Some(title));
            io::write_atomic(path, svg.as_bytes())?;
            return Ok(());
        }
    };
    let mut doc = Document {
        positions: mesh.positions().to_vec(),
        ..Document::default()
    };
    doc.comments.push(format!(
        "chimesh info --generators: {} cycles over Z/2",
        cycles.len()
    ));
    // `output_formats` let through only the two families that hold edges.
    if format.family() == Family::Ply {
        doc.attributes.elements.push(edge_element(mesh, cycles));
    } else {
        let mut lines = FaceList::new();
        for cycle in cycles {
            for walk in closed_walks(mesh, cycle) {
                lines.push(&walk);
            }
        }
        doc.extras.obj.lines = lines;
    }
    io::write(path, &doc, format)?;
    Ok(())
}

fn edge_element(mesh: &Mesh, cycles: &[Vec<EdgeId>]) -> Element {
    let (mut v1, mut v2, mut which) = (Vec::new(), Vec::new(), Vec::new());
    for (k, cycle) in cycles.iter().enumerate() {
        for &e in cycle {
            let (a, b) = mesh.edge_vertices(e);
            v1.push(a.min(b).index() as i32);
            v2.push(a.max(b).index() as i32);
            which.push(k as i32);
        }
    }
    let int = |name: &str, values: Vec<i32>| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(TypeName::new(Scalar::I32)),
        data: PropertyData::Scalar(Column::I32(values)),
    };
    Element {
        name: "edge".into(),
        count: which.len(),
        properties: vec![int("vertex1", v1), int("vertex2", v2), int("cycle", which)],
    }
}

/// The cycle's edges as closed walks (every vertex of a Z/2 cycle has even
/// degree, so a walk that cannot go on is back at its start).
fn closed_walks(mesh: &Mesh, cycle: &[EdgeId]) -> Vec<Vec<u32>> {
    let ends: Vec<(u32, u32)> = cycle
        .iter()
        .map(|&e| {
            let (a, b) = mesh.edge_vertices(e);
            (a.index() as u32, b.index() as u32)
        })
        .collect();
    let mut incident: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
    for (i, &(a, b)) in ends.iter().enumerate() {
        incident.entry(a).or_default().push(i);
        incident.entry(b).or_default().push(i);
    }
    let mut used = vec![false; ends.len()];
    let mut walks = Vec::new();
    for first in 0..ends.len() {
        if used[first] {
            continue;
        }
        let start = ends[first].0.min(ends[first].1);
        let (mut at, mut edge) = (start, Some(first));
        let mut walk = vec![start];
        while let Some(i) = edge {
            used[i] = true;
            at = if ends[i].0 == at {
                ends[i].1
            } else {
                ends[i].0
            };
            walk.push(at);
            edge = incident
                .get(&at)
                .and_then(|list| list.iter().copied().find(|&j| !used[j]));
        }
        walks.push(walk);
    }
    walks
}
