//! `--shortest`: Erickson–Whittlesey's greedy basis on embedded surfaces,
//! against the geometry (the torus's meridian and inner equator) and the
//! independent generator check.

use crate::topology_support;

use chimesh::surface::{self, SurfaceKind, SurfaceOptions};
use chimesh::topology::generators::shortest::{shortest_basis, ShortestError};
use chimesh::topology::{generators, report};
use chimesh::Mesh;
use std::f64::consts::TAU;

fn lengths(mesh: &Mesh) -> Vec<f64> {
    mesh.edges()
        .map(|e| {
            let (a, b) = mesh.edge_vertices(e);
            mesh.position(a).distance(mesh.position(b))
        })
        .collect()
}

fn cycle_length(mesh: &Mesh, cycle: &[chimesh::EdgeId]) -> f64 {
    let l = lengths(mesh);
    cycle.iter().map(|e| l[e.index()]).sum()
}

fn embedded(kind: SurfaceKind) -> surface::Surface {
    surface::build(kind, &SurfaceOptions::default().h(0.1)).unwrap()
}

#[test]
fn the_torus_basis_is_a_meridian_and_the_inner_equator() {
    let built = embedded(SurfaceKind::Torus);
    let mesh = &built.mesh;
    let basis = shortest_basis(mesh, &lengths(mesh)).unwrap();
    assert_eq!(basis.len(), 2);
    // R = 2, r = 0.7: no loop around the tube is shorter than the polygon
    // inscribed in the meridian circle, and the inner equator (radius 1.3)
    // is the shortest loop the other way; mesh edges zigzag a little.
    let (meridian, equator) = (TAU * 0.7, TAU * 1.3);
    assert!(
        (0.95 * meridian..1.05 * meridian).contains(&basis[0].0),
        "{basis:?}"
    );
    assert!(
        (0.95 * equator..1.1 * equator).contains(&basis[1].0),
        "{basis:?}"
    );
    for (len, cycle) in &basis {
        assert!(
            (cycle_length(mesh, cycle) - len).abs() < 1e-9,
            "the reported length is the cycle's"
        );
    }
    // A basis at all, and no longer than tree–cotree's.
    let mut g = generators(mesh).unwrap();
    let tree_cotree: f64 = g.z2.iter().map(|c| cycle_length(mesh, c)).sum();
    g.z2 = basis.iter().map(|(_, c)| c.clone()).collect();
    topology_support::cycles::check_generators(mesh, &report(mesh), &g).unwrap();
    assert!(basis.iter().map(|b| b.0).sum::<f64>() <= tree_cotree + 1e-9);
}

#[test]
fn non_orientable_and_bordered_surfaces_get_bases_too() {
    for kind in [
        SurfaceKind::Klein,
        SurfaceKind::Rp2,
        SurfaceKind::Mobius,
        SurfaceKind::Cylinder,
    ] {
        let built = embedded(kind);
        let mesh = &built.mesh;
        let basis = shortest_basis(mesh, &lengths(mesh)).unwrap();
        let mut g = generators(mesh).unwrap();
        g.z2 = basis.into_iter().map(|(_, c)| c).collect();
        topology_support::cycles::check_generators(mesh, &report(mesh), &g)
            .unwrap_or_else(|e| panic!("{kind}: {e}"));
    }
}

#[test]
fn refusals() {
    let built = embedded(SurfaceKind::Torus);
    let mut l = lengths(&built.mesh);
    l[3] = f64::NAN;
    assert!(matches!(
        shortest_basis(&built.mesh, &l),
        Err(ShortestError::BadLength { edge: 3, .. })
    ));
    assert!(matches!(
        shortest_basis(&built.mesh, &l[1..]),
        Err(ShortestError::WrongCount(..))
    ));
    let aaa = surface::build_word(&surface::Word::parse("aaa").unwrap(), 0.2).unwrap();
    assert_eq!(
        shortest_basis(&aaa.mesh, &lengths(&aaa.mesh)),
        Err(ShortestError::NotManifold)
    );
}
