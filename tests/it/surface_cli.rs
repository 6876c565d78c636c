//! `chimesh surface` end to end: files written, read back by chimesh's own
//! readers with every face and the right topology; errors and exit codes.

use std::path::Path;

use chimesh::io;
use chimesh::surface::SurfaceKind;

use crate::common;
use common::{chimesh, chimesh_ok, stderr};

fn read_back(path: &Path) -> chimesh::Mesh {
    io::read(path)
        .unwrap_or_else(|e| panic!("{e}"))
        .to_mesh()
        .unwrap()
}

#[test]
fn every_kind_is_written_and_read_back_with_every_face() {
    let dir = tempfile::tempdir().unwrap();
    for kind in SurfaceKind::ALL {
        let ply = dir.path().join(format!("{kind}.ply"));
        let obj = dir.path().join(format!("{kind}.obj"));
        let out = chimesh_ok(&[
            "surface",
            kind.name(),
            "--h",
            "0.1",
            "-o",
            ply.to_str().unwrap(),
            "-o",
            obj.to_str().unwrap(),
        ]);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            stdout.contains(&format!("χ = {}", kind.euler_characteristic())),
            "{stdout}"
        );
        let built =
            chimesh::surface::build(kind, &chimesh::surface::SurfaceOptions::default().h(0.1))
                .unwrap();
        for path in [&ply, &obj] {
            let m = read_back(path);
            assert_eq!(m.n_faces(), built.mesh.n_faces(), "{}", path.display());
            assert_eq!(m.n_vertices(), built.mesh.n_vertices());
            assert_eq!(m.euler_characteristic(), kind.euler_characteristic());
            assert_eq!(m.boundary_loops().len(), kind.boundary_loops());
            assert_eq!(
                m.to_face_list(),
                built.mesh.to_face_list(),
                "{}",
                path.display()
            );
            assert!(
                m.problems().duplicate_faces.is_empty()
                    && m.problems().non_manifold_edges.is_empty()
            );
        }
    }
}

#[test]
fn output_is_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.ply"), dir.path().join("b.ply"));
    for p in [&a, &b] {
        chimesh_ok(&["surface", "klein", "--h", "0.2", "-o", p.to_str().unwrap()]);
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn too_coarse_h_exits_2_with_the_largest_h_that_works() {
    let out = chimesh(&["surface", "rp2", "--h", "0.5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("too coarse for the real projective plane"),
        "{err}"
    );
    assert!(err.contains("the largest h that works is 1/3"), "{err}");
}

#[test]
fn bad_arguments_are_refused_before_any_work() {
    let out = chimesh(&["surface", "donut"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("unknown surface `donut`"));
    let dir = tempfile::tempdir().unwrap();
    let stl = dir.path().join("t.stp");
    let out = chimesh(&["surface", "torus", "-o", stl.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("cannot tell the output format"));
    assert!(!stl.exists());
    let out = chimesh(&["surface", "torus", "--h", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--h must be"));
}

#[test]
fn flat_output_lies_in_the_plane() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("flat.obj");
    chimesh_ok(&[
        "surface",
        "sphere",
        "--h",
        "0.25",
        "--flat",
        "-o",
        p.to_str().unwrap(),
    ]);
    let m = read_back(&p);
    assert!(m
        .positions()
        .iter()
        .all(|q| q.z == 0.0 && (0.0..=1.0).contains(&q.x) && (0.0..=1.0).contains(&q.y)));
    assert_eq!(m.euler_characteristic(), 2);
}

#[test]
fn svg_outputs_are_a_3d_view_or_with_flat_the_gluing_diagram() {
    let dir = tempfile::tempdir().unwrap();
    let view = dir.path().join("klein.svg");
    chimesh_ok(&[
        "surface",
        "klein",
        "--h",
        "0.2",
        "-o",
        view.to_str().unwrap(),
    ]);
    let diagram = dir.path().join("rp2.svg");
    chimesh_ok(&[
        "surface",
        "rp2",
        "--h",
        "0.2",
        "--flat",
        "-o",
        diagram.to_str().unwrap(),
    ]);
    let built = |k| {
        chimesh::surface::build(
            k,
            &chimesh::surface::SurfaceOptions::default()
                .h(0.2)
                .flat(true),
        )
        .unwrap()
    };
    for (path, faces) in [
        (&view, built(SurfaceKind::Klein).mesh.n_faces()),
        (&diagram, built(SurfaceKind::Rp2).square.triangles.len()),
    ] {
        let text = std::fs::read_to_string(path).unwrap();
        assert!(
            text.starts_with("<svg") || text.starts_with("<?xml"),
            "{}",
            path.display()
        );
        assert!(text.trim_end().ends_with("</svg>"));
        // One filled polygon per face in both pictures.
        assert_eq!(
            text.matches("<polygon").count(),
            faces,
            "{}",
            path.display()
        );
    }
    let text = std::fs::read_to_string(&diagram).unwrap();
    assert!(
        text.contains("real projective plane"),
        "the title names the surface"
    );
}

#[test]
fn chimesh_info_classifies_every_written_surface() {
    let dir = tempfile::tempdir().unwrap();
    let names = [
        (SurfaceKind::Disk, "disk"),
        (SurfaceKind::Cylinder, "cylinder"),
        (SurfaceKind::Mobius, "Möbius band"),
        (SurfaceKind::Torus, "torus"),
        (SurfaceKind::Klein, "Klein bottle"),
        (SurfaceKind::Rp2, "projective plane"),
        (SurfaceKind::Sphere, "sphere"),
    ];
    for (kind, name) in names {
        let path = dir.path().join(format!("{kind}.ply"));
        chimesh_ok(&[
            "surface",
            kind.name(),
            "--h",
            "0.1",
            "-o",
            path.to_str().unwrap(),
        ]);
        let out = chimesh_ok(&["info", path.to_str().unwrap(), "--json"]);
        let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(r["surface"], serde_json::json!([name]), "{kind}");
        assert_eq!(
            r["euler_characteristic"],
            kind.euler_characteristic(),
            "{kind}"
        );
        assert_eq!(r["orientable"], kind.is_orientable(), "{kind}");
    }
}

/// `chimesh surface` meshes the square too: a job whose estimate exceeds
/// the memory budget is refused before meshing, exit 2.
#[test]
fn a_surface_larger_than_memory_is_refused_before_it_starts() {
    let o = chimesh(&["surface", "torus", "--h", "0.001", "--max-memory", "64M"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("h = 0.001 (2.309e6 triangles) would need about")
            && err.contains("more than the 64.0 MiB of the --max-memory budget"),
        "{err}"
    );
    assert!(o.stdout.is_empty(), "nothing is meshed or printed first");
    let o = chimesh(&["surface", "torus", "--h", "0.1", "--max-memory", "64M"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}
