//! Every file in fixtures/topology/ with its expected report as an insta
//! snapshot (read each .snap: they are the expected answers), plus the CLI's
//! table and JSON for one of them.

use std::path::Path;

use chimesh::topology::{report, report_exact, HomologyMethod};

use crate::common;
use crate::topology_support;
use common::{chimesh, chimesh_ok, stderr};

fn load(path: &Path) -> chimesh::Mesh {
    let doc = chimesh::io::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    doc.to_mesh()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn fixture_reports() {
    insta::glob!("../../fixtures/topology", "*.{obj,ply}", |path| {
        let mesh = load(path);
        let r = report(&mesh);
        // Whatever path the report took, the exact elimination agrees.
        let exact = report_exact(&mesh);
        let mut as_exact = r.clone();
        as_exact.homology_method = HomologyMethod::Exact;
        assert_eq!(as_exact, exact, "{}", path.display());

        insta::assert_json_snapshot!(r);
    });
}

#[test]
fn cli_table_and_json() {
    let file = "fixtures/topology/klein.ply";
    let table = chimesh_ok(&["info", file]);
    insta::assert_snapshot!(String::from_utf8(table.stdout).unwrap());

    let json = chimesh_ok(&["info", "--json", file]);
    let text = String::from_utf8(json.stdout).unwrap();
    assert_eq!(text.lines().count(), 1, "one JSON object on one line");
    let mut parsed: serde_json::Value = serde_json::from_str(&text).unwrap();
    // The report's keys, then the reader's quirks (none in this file).
    let warnings = parsed.as_object_mut().unwrap().remove("warnings");
    assert_eq!(warnings, Some(serde_json::json!([])));
    // The paper's mesh of K: the longest edge.
    let mesh = load(Path::new(file));
    let longest = mesh
        .edges()
        .map(|e| mesh.edge_length(e))
        .fold(0.0, f64::max);
    let diameter = parsed.as_object_mut().unwrap().remove("mesh_diameter");
    assert_eq!(diameter, Some(serde_json::json!(longest)));
    let expected = serde_json::to_value(report(&load(Path::new(file)))).unwrap();
    assert_eq!(parsed, expected);
    for key in [
        "vertices",
        "edges",
        "faces",
        "isolated_vertices",
        "euler_characteristic",
        "components",
        "boundary_edges",
        "boundary_loops",
        "non_manifold_edges",
        "non_manifold_vertices",
        "degenerate_faces",
        "duplicate_faces",
        "manifold",
        "orientable",
        "consistently_oriented",
        "genus",
        "crosscaps",
        "surface",
        "betti_z2",
        "betti_q",
        "homology_z",
    ] {
        assert!(parsed.get(key).is_some(), "missing key {key}");
    }
}

#[test]
fn cli_unreadable_input_exits_2() {
    let out = chimesh(&["info", "fixtures/topology/no-such-file.obj"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("no-such-file.obj"));
}

#[test]
fn fixture_generators_are_independent_cycles_of_the_right_orders() {
    insta::glob!("../../fixtures/topology", "*.{obj,ply}", |path| {
        let mesh = load(path);
        let g = chimesh::topology::generators(&mesh).unwrap();
        topology_support::cycles::check_generators(&mesh, &report(&mesh), &g)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    });
}
