//! Property tests on random planar straight-line graphs in the unit
//! square: random segments (crossing each other, split with warnings),
//! dangling cracks and junctions, and interior points, meshed with the χ
//! audit on after every step. A refusal or a stuck front is a failure.

use crate::mesh_support;

use chimesh::front::{mesh_pslg, Pslg, PslgOptions, PslgSegment, PslgVertex};
use glam::DVec2;
use proptest::prelude::*;

fn vertex(x: f64, y: f64) -> PslgVertex {
    PslgVertex {
        p: DVec2::new(x, y),
        attributes: vec![],
        marker: 0,
    }
}

/// The unit square plus `segs` (grid coordinates in 1..16, /16) and `points`.
/// A grid point, coordinates in sixteenths.
pub(crate) type Cell = (u8, u8);

pub(crate) fn graph(segs: &[(Cell, Cell)], points: &[Cell]) -> Pslg {
    let mut g = Pslg::default();
    for (x, y) in [(0., 0.), (1., 0.), (1., 1.), (0., 1.)] {
        g.vertices.push(vertex(x, y));
    }
    for i in 0..4 {
        g.segments.push(PslgSegment {
            a: i,
            b: (i + 1) % 4,
            marker: 1,
        });
    }
    let at = |c: u8| c as f64 / 16.0;
    for &((ax, ay), (bx, by)) in segs {
        if (ax, ay) == (bx, by) {
            continue;
        }
        let a = g.vertices.len();
        g.vertices.push(vertex(at(ax), at(ay)));
        g.vertices.push(vertex(at(bx), at(by)));
        g.segments.push(PslgSegment {
            a,
            b: a + 1,
            marker: 2,
        });
    }
    for &(x, y) in points {
        g.vertices.push(vertex(at(x), at(y)));
    }
    g
}

fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(default)
}

pub(crate) fn coord() -> impl Strategy<Value = (u8, u8)> {
    (1u8..16, 1u8..16)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(24), ..ProptestConfig::default() })]

    /// Random segments inside the square: crossings become junctions,
    /// free ends become slit tips; the mesh is the square, conforming.
    #[test]
    fn random_segments_and_points(
        segs in proptest::collection::vec((coord(), coord()), 1..6),
        points in proptest::collection::vec(coord(), 0..4),
    ) {
        let g = graph(&segs, &points);
        let mut o = PslgOptions::new(0.08);
        o.mesh = o.mesh.audit(true);
        let out = mesh_pslg(&g, &o).map_err(|e| TestCaseError::fail(format!("{e} for {segs:?} {points:?}")))?;
        mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    }

    /// Cracks hanging from the boundary and meeting at one junction inside.
    #[test]
    fn cracks_to_a_junction(
        junction in coord(),
        ends in proptest::collection::vec(0u8..4, 1..5),
    ) {
        let mids = [(8u8, 0u8), (16, 8), (8, 16), (0, 8)];
        let segs: Vec<_> = ends.iter().map(|&k| (mids[k as usize], junction)).collect();
        let g = graph(&segs, &[]);
        let mut o = PslgOptions::new(0.08);
        o.mesh = o.mesh.audit(true);
        let out = mesh_pslg(&g, &o).map_err(|e| TestCaseError::fail(format!("{e} for {segs:?}")))?;
        mesh_support::check_pslg_mesh(&g, &out, 1.0, 1);
    }
}
