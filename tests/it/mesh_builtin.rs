//! The built-in domains, audited step by step, at several sizes.

use crate::mesh_support;

use chimesh::front::{mesh_polygon, Domain, MeshOptions, StepKind};

fn audited(h: f64) -> MeshOptions {
    MeshOptions::new(h).audit(true).record_steps(true)
}

#[test]
fn builtins_are_valid_triangulations() {
    for name in ["square", "lshape", "annulus", "key"] {
        for h in [0.5, 0.2, 0.1, 0.05, 0.031] {
            let d = Domain::builtin(name, h).unwrap();
            let out =
                mesh_polygon(&d, &audited(h)).unwrap_or_else(|e| panic!("{name} at h={h}: {e}"));
            mesh_support::check_triangulation(&d, &out);
            assert_eq!(out.steps.len() as u64, out.counts.total());
        }
    }
}

#[test]
fn step_log_adds_up() {
    let d = Domain::builtin("annulus", 0.1).unwrap();
    // The log is the front's own steps: cleanup's insertions (the graded
    // field makes some on the annulus) are not in it.
    let opts = audited(0.1).cleanup(false);
    let out = mesh_polygon(&d, &opts).unwrap();
    let (mut v, mut e, mut f) = (0i64, 0i64, 0i64);
    for s in &out.steps {
        v += s.dv as i64;
        e += s.de as i64;
        f += s.df as i64;
    }
    let n_boundary: usize = out.boundary.iter().map(Vec::len).sum();
    assert_eq!(v + n_boundary as i64, out.mesh.n_vertices() as i64);
    assert_eq!(e + n_boundary as i64, out.mesh.n_edges() as i64);
    assert_eq!(f, out.mesh.n_faces() as i64);
    // A hole must be merged into the outer front once.
    assert!(
        out.steps
            .iter()
            .filter(|s| s.kind == StepKind::Merge)
            .count()
            >= 1
    );
}
