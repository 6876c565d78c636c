//! Property tests: the gluing pipeline on square meshes other than the
//! default — grids whose cells get random diagonals (so corners come with
//! one or two triangles in every combination) and interior points jittered —
//! through the `SquareMesher` boundary, checked by the topology report.

use chimesh::surface::square::grid_triangles;
use chimesh::surface::{self, SquareMesh, SquareMesher, SurfaceError, SurfaceKind, SurfaceOptions};
use chimesh::topology::report;
use glam::DVec2;
use proptest::prelude::*;

/// An n×n grid; cell (i, j) takes the diagonal picked by bit `j·n + i`;
/// interior points moved by up to 0.15 of the spacing per axis (never enough to fold a triangle).
#[derive(Debug, Clone)]
struct RandomGrid {
    diagonals: Vec<bool>,
    jitter: Vec<(f64, f64)>,
}

impl SquareMesher for RandomGrid {
    fn name(&self) -> &'static str {
        "random grid"
    }
    fn mesh_square(&self, n: u32) -> Result<SquareMesh, SurfaceError> {
        let side = n + 1;
        let id = |i: u32, j: u32| j * side + i;
        let nf = f64::from(n);
        let mut points = Vec::new();
        for j in 0..side {
            for i in 0..side {
                let mut p = DVec2::new(f64::from(i) / nf, f64::from(j) / nf);
                if i > 0 && j > 0 && i < n && j < n {
                    let (dx, dy) = self.jitter[(id(i, j) as usize) % self.jitter.len()];
                    p += DVec2::new(dx, dy) * (0.15 / nf);
                }
                points.push(p);
            }
        }
        let diagonal =
            |i: u32, j: u32| self.diagonals[((j * n + i) as usize) % self.diagonals.len()];
        Ok(SquareMesh {
            n,
            points,
            triangles: grid_triangles(n, diagonal),
        })
    }
}

fn kind() -> impl Strategy<Value = SurfaceKind> {
    proptest::sample::select(SurfaceKind::ALL.to_vec())
}

fn grid() -> impl Strategy<Value = RandomGrid> {
    (
        proptest::collection::vec(any::<bool>(), 400),
        proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 400),
    )
        .prop_map(|(diagonals, jitter)| RandomGrid { diagonals, jitter })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// On every such mesh from n = 3 on, each kind glues into a simplicial
    /// surface with the right topology, keeping every face.
    #[test]
    fn random_grids_glue_correctly(kind in kind(), n in 3u32..=12, g in grid()) {
        let s = surface::build_with(kind, &SurfaceOptions::default().h(1.0 / f64::from(n)), &g)
            .map_err(|e| TestCaseError::fail(format!("{kind} n = {n}: {e}")))?;
        let r = report(&s.mesh);
        prop_assert!(s.mesh.validate().is_ok());
        prop_assert!(r.manifold, "{kind} n = {n}: not a manifold");
        prop_assert_eq!(r.faces, s.square.triangles.len());
        prop_assert_eq!(r.euler_characteristic, kind.euler_characteristic());
        prop_assert_eq!(r.boundary_loops, kind.boundary_loops());
        prop_assert_eq!(r.orientable, Some(kind.is_orientable()));
        prop_assert_eq!(r.components, 1);
        prop_assert!(s.class_spread() < 1e-12);
    }
}
