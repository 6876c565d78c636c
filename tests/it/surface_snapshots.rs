//! A small surface per kind as canonical text — counts, χ, boundary,
//! orientability, homology (topology report), corner treatment and the full face list (class indices,
//! square order and winding) — snapshotted with insta and reviewed by hand.

use std::fmt::Write;

use chimesh::surface::{self, SurfaceKind, SurfaceOptions};

use crate::surface_support as support;

fn canonical(kind: SurfaceKind, h: f64) -> String {
    let s = surface::build(kind, &SurfaceOptions::default().h(h).flat(true)).unwrap();
    let m = &s.mesh;
    let seams = m
        .edges()
        .filter(|&e| m.edge_face_count(e) == 2 && m.is_twin_flipped(m.edge_halfedge(e)))
        .count();
    let mut t = String::new();
    writeln!(t, "surface {} ({}), n = {}", kind.name(), kind.title(), s.n).unwrap();
    writeln!(
        t,
        "V {} E {} F {} chi {}",
        m.n_vertices(),
        m.n_edges(),
        m.n_faces(),
        m.euler_characteristic()
    )
    .unwrap();
    let mut loops: Vec<usize> = m.boundary_loops().iter().map(|l| l.len()).collect();
    loops.sort();
    writeln!(t, "boundary loops {loops:?}").unwrap();
    writeln!(
        t,
        "orientable {} flipped seam edges {seams}",
        support::orientable(m)
    )
    .unwrap();
    let r = chimesh::topology::report(m);
    writeln!(
        t,
        "surface {:?} homology {:?} betti_z2 {:?} betti_q {:?}",
        r.surface, r.homology_z, r.betti_z2, r.betti_q
    )
    .unwrap();
    writeln!(
        t,
        "corner treatment: {} flips, {} splits, {} fold splits",
        s.corners.flips, s.corners.splits, s.corners.fold_splits
    )
    .unwrap();
    writeln!(t, "classes with several square vertices:").unwrap();
    for c in s
        .classes
        .classes()
        .filter(|&c| s.classes.members(c).len() > 1)
    {
        let at: Vec<String> = s
            .classes
            .members(c)
            .iter()
            .map(|&v| {
                let p = s.square.points[v as usize];
                format!("({}, {})", p.x, p.y)
            })
            .collect();
        writeln!(t, "  {} = {}", c.0, at.join(" ~ ")).unwrap();
    }
    writeln!(t, "faces:").unwrap();
    for f in m.faces() {
        let vs: Vec<String> = m.face_vertices(f).map(|v| v.index().to_string()).collect();
        writeln!(t, "  {}", vs.join(" ")).unwrap();
    }
    t
}

#[test]
fn small_surfaces() {
    // The coarsest accepted grid for each closed kind shows the corner
    // treatment; the bordered ones at n = 3 too.
    for (kind, h) in [
        (SurfaceKind::Disk, 0.5),
        (SurfaceKind::Cylinder, 1.0 / 3.0),
        (SurfaceKind::Mobius, 1.0 / 3.0),
        (SurfaceKind::Torus, 1.0 / 3.0),
        (SurfaceKind::Klein, 1.0 / 3.0),
        (SurfaceKind::Rp2, 1.0 / 3.0),
        (SurfaceKind::Sphere, 0.5),
    ] {
        insta::assert_snapshot!(kind.name(), canonical(kind, h));
    }
}
