//! The meshed unit square the surfaces are glued from, the contract a
//! square mesher must meet, and the structured mesher used as a fallback.
//!
//! The contract: a triangulation of \[0,1\]², every triangle counter-clockwise,
//! whose boundary nodes on each side are exactly the `n + 1` points `k/n`.
//! [`BoundaryNodes::locate`] checks the last part and reads every boundary
//! node's lattice index, so gluing is exact index arithmetic, never a
//! floating-point comparison.

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec2;

use super::kind::{Lattice, Side};
use super::SurfaceError;

/// A triangulated unit square with `n` segments per side.
#[derive(Clone, Debug, PartialEq)]
pub struct SquareMesh {
    /// Segments per side.
    pub n: u32,
    /// Its points; the boundary nodes first.
    pub points: Vec<DVec2>,
    /// Counter-clockwise triangles over `points`.
    pub triangles: Vec<[u32; 3]>,
}

/// Something that triangulates the unit square with `n` uniform segments per
/// side (boundary nodes exactly at `k/n`).
pub trait SquareMesher {
    /// A short name for messages.
    fn name(&self) -> &'static str;
    /// # Errors
    /// Whatever the mesher cannot do, as a [`SurfaceError::Mesher`].
    fn mesh_square(&self, n: u32) -> Result<SquareMesh, SurfaceError>;
}

/// An `n × n` grid ([`grid_triangles`]), each cell cut by a diagonal that
/// alternates with the parity of `i + j`. Cell (0,0) gets the diagonal that leaves a single
/// triangle in the corner, so for even `n` all four corners are closed by one
/// triangle — the paper's first case and the hardest input for the gluing.
#[derive(Clone, Copy, Debug, Default)]
pub struct GridMesher;

impl SquareMesher for GridMesher {
    fn name(&self) -> &'static str {
        "structured grid"
    }

    fn mesh_square(&self, n: u32) -> Result<SquareMesh, SurfaceError> {
        if n == 0 {
            return Err(SurfaceError::Mesher {
                mesher: self.name(),
                message: "n must be at least 1".into(),
            });
        }
        let side = n + 1;
        let points = (0..side)
            .flat_map(|j| {
                (0..side).map(move |i| {
                    DVec2::new(f64::from(i) / f64::from(n), f64::from(j) / f64::from(n))
                })
            })
            .collect();
        Ok(SquareMesh {
            n,
            points,
            triangles: grid_triangles(n, |i, j| (i + j) % 2 == 0),
        })
    }
}

/// The triangles of the `n × n` grid whose lattice point `(i, j)` has id
/// `j·(n + 1) + i`, two per cell in row order, anticlockwise. Cell `(i, j)`
/// with corners a b c d (anticlockwise from its lower left) is cut along
/// b–d, leaving a's corner as one triangle, when `cut_bd(i, j)`; along a–c
/// otherwise.
pub fn grid_triangles(n: u32, cut_bd: impl Fn(u32, u32) -> bool) -> Vec<[u32; 3]> {
    let id = |i: u32, j: u32| j * (n + 1) + i;
    let mut triangles = Vec::with_capacity(2 * (n as usize).pow(2));
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if cut_bd(i, j) {
                triangles.extend([[a, b, d], [b, c, d]]);
            } else {
                triangles.extend([[a, b, c], [a, c, d]]);
            }
        }
    }
    triangles
}

/// The advancing-front mesher of [`crate::front`] on the unit square. Its
/// boundary discretization splits each side into `ceil(1/h)` equal parts
/// with exact `k/n` coordinates; `h` is passed a hair above `1/n` so the
/// ceiling cannot round up to `n + 1`.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrontMesher {
    /// Laplacian smoothing passes (interior vertices only).
    pub smooth: u32,
}

impl SquareMesher for FrontMesher {
    fn name(&self) -> &'static str {
        "advancing front"
    }

    fn mesh_square(&self, n: u32) -> Result<SquareMesh, SurfaceError> {
        use crate::front::{mesh_polygon, Domain, MeshOptions};
        let mut options = MeshOptions::new(front_h(n));
        options.smooth = self.smooth;
        // Gluing needs the lattice k/n on every side: no feature grading.
        options.sizing.grade = 1.0;
        let out =
            mesh_polygon(&Domain::square(1.0), &options).map_err(|e| SurfaceError::Mesher {
                mesher: self.name(),
                message: e.to_string(),
            })?;
        triangulation(&out.mesh, n, self.name())
    }
}

/// A planar triangle mesh from the front as a [`SquareMesh`] with `n`
/// segments per side (any face that is not a triangle is the mesher's error).
pub(crate) fn triangulation(
    mesh: &crate::Mesh,
    n: u32,
    mesher: &'static str,
) -> Result<SquareMesh, SurfaceError> {
    let points = mesh.positions().iter().map(|p| p.truncate()).collect();
    let mut triangles = Vec::with_capacity(mesh.n_faces());
    for f in mesh.faces() {
        let corners: Vec<u32> = mesh.face_vertices(f).map(|v| v.index() as u32).collect();
        let &[a, b, c] = &corners[..] else {
            let message = format!("face {f} has {} corners, not 3", corners.len());
            return Err(SurfaceError::Mesher { mesher, message });
        };
        triangles.push([a, b, c]);
    }
    Ok(SquareMesh {
        n,
        points,
        triangles,
    })
}

/// The `h` that makes the front mesher split each side into `n` parts:
/// a hair above `1/n`, so the ceiling cannot round up to `n + 1`.
pub(crate) fn front_h(n: u32) -> f64 {
    (1.0 + 1e-9) / f64::from(n.max(1))
}

/// Segments per side for a target edge length `h`: `ceil(1/h)`, robust to
/// `1/h` landing a rounding error above an integer (h = 1/3).
pub fn segments_for(h: f64) -> u32 {
    let x = 1.0 / h;
    let r = x.round();
    if (x - r).abs() < 1e-9 * r.max(1.0) {
        r as u32
    } else {
        x.ceil() as u32
    }
}

/// How far off the side (in unit coordinates) a node may be and still count
/// as on it; and how far off a lattice point (in units of the spacing).
/// Both are far below the spacing 1/n for any n chimesh accepts.
const ON_SIDE: f64 = 1e-9;
const ON_NODE: f64 = 1e-6;

/// The boundary nodes of a square mesh by lattice point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoundaryNodes {
    /// Segments per side.
    pub n: u32,
    by_lattice: BTreeMap<Lattice, u32>,
}

impl BoundaryNodes {
    /// Reads every boundary node's lattice point.
    ///
    /// # Errors
    /// A point outside the square, a boundary node that is not at `k/n`,
    /// or two nodes at one lattice point.
    pub fn locate(square: &SquareMesh) -> Result<Self, SurfaceError> {
        let n = square.n;
        let mut by_lattice = BTreeMap::new();
        for (v, p) in square.points.iter().enumerate() {
            let v = v as u32;
            let outside = !(p.x >= -ON_SIDE
                && p.x <= 1.0 + ON_SIDE
                && p.y >= -ON_SIDE
                && p.y <= 1.0 + ON_SIDE);
            if outside || !p.is_finite() {
                return Err(SurfaceError::OutsideSquare {
                    vertex: v,
                    x: p.x,
                    y: p.y,
                });
            }
            let on = |c: f64| c.abs() <= ON_SIDE || (c - 1.0).abs() <= ON_SIDE;
            if !on(p.x) && !on(p.y) {
                continue;
            }
            let lattice = (lattice_index(p.x, n), lattice_index(p.y, n));
            let (Some(i), Some(j)) = lattice else {
                return Err(SurfaceError::OffLattice {
                    vertex: v,
                    x: p.x,
                    y: p.y,
                    n,
                });
            };
            if let Some(other) = by_lattice.insert((i, j), v) {
                return Err(SurfaceError::DuplicateNode {
                    first: other,
                    second: v,
                    x: p.x,
                    y: p.y,
                });
            }
        }
        Ok(Self { n, by_lattice })
    }

    /// The node at a lattice point, if the mesh has one.
    pub fn at(&self, p: Lattice) -> Option<u32> {
        self.by_lattice.get(&p).copied()
    }

    /// The lattice point of each boundary node, in lattice order.
    pub fn iter(&self) -> impl Iterator<Item = (Lattice, u32)> + '_ {
        self.by_lattice.iter().map(|(&p, &v)| (p, v))
    }
}

/// `round(c·n)` when `c·n` is within [`ON_NODE`] of an integer in `0..=n`.
fn lattice_index(c: f64, n: u32) -> Option<u32> {
    let t = c * f64::from(n);
    let k = t.round();
    ((t - k).abs() <= ON_NODE && k >= 0.0 && k <= f64::from(n)).then_some(k as u32)
}

impl SquareMesh {
    /// Checks what [`BoundaryNodes::locate`] does not: every triangle refers
    /// to existing points, is strictly counter-clockwise, and together they
    /// cover exactly the unit area (no overlap, no gap).
    ///
    /// # Errors
    /// [`SurfaceError::BadTriangle`] or [`SurfaceError::AreaMismatch`].
    pub fn check_contract(&self) -> Result<(), SurfaceError> {
        self.check_cover(1.0)
    }

    /// [`SquareMesh::check_contract`] for a domain of any `area`.
    ///
    /// # Errors
    /// [`SurfaceError::BadTriangle`] or [`SurfaceError::AreaMismatch`].
    pub fn check_cover(&self, expected_area: f64) -> Result<(), SurfaceError> {
        let n_points = self.points.len();
        let mut area = 0.0;
        for (t, tri) in self.triangles.iter().enumerate() {
            if let Some(&v) = tri.iter().find(|&&v| v as usize >= n_points) {
                let reason = format!("refers to vertex {v}, but there are {n_points}");
                return Err(SurfaceError::BadTriangle {
                    triangle: t,
                    reason,
                });
            }
            let o = self.orient(*tri);
            if o <= 0.0 {
                let reason = if o == 0.0 {
                    "is degenerate"
                } else {
                    "is clockwise"
                };
                return Err(SurfaceError::BadTriangle {
                    triangle: t,
                    reason: reason.into(),
                });
            }
            area += o / 2.0;
        }
        if (area - expected_area).abs() > 1e-9 * expected_area.max(1.0) {
            return Err(SurfaceError::AreaMismatch {
                area,
                expected: expected_area,
            });
        }
        Ok(())
    }

    /// Checks that the triangles conform along the sides: the edges with one
    /// triangle are exactly the 4n side segments between consecutive nodes,
    /// and no edge has more than two — so every side node is a corner, and
    /// the gluing has an edge to glue for every segment.
    ///
    /// # Errors
    /// [`SurfaceError::NotConforming`] naming the first segment or edge at fault.
    pub fn check_sides(&self, nodes: &BoundaryNodes) -> Result<(), SurfaceError> {
        let n = self.n;
        let mut segments = Vec::with_capacity(4 * n as usize);
        for side in [Side::Bottom, Side::Right, Side::Top, Side::Left] {
            for k in 0..n {
                let (p, q) = (side.node(k, n), side.node(k + 1, n));
                let (Some(a), Some(b)) = (nodes.at(p), nodes.at(q)) else {
                    let at_lattice = |(i, j): Lattice| {
                        (f64::from(i) / f64::from(n), f64::from(j) / f64::from(n))
                    };
                    return Err(SurfaceError::NotConforming {
                        from: at_lattice(p),
                        to: at_lattice(q),
                        what: "has no node at one of its ends".into(),
                    });
                };
                segments.push((a, b));
            }
        }
        self.check_boundary(&segments)
    }

    /// Checks that the edges with one triangle are exactly `segments` (the
    /// domain's boundary, as vertex pairs) and that no edge has more than two.
    ///
    /// # Errors
    /// [`SurfaceError::NotConforming`] naming the first segment or edge at fault.
    pub fn check_boundary(&self, segments: &[(u32, u32)]) -> Result<(), SurfaceError> {
        let edges = self.edges();
        let count = |key: (u32, u32)| {
            edges
                .binary_search_by_key(&key, |e| e.0)
                .map_or(0, |i| edges[i].1)
        };
        let at = |v: u32| {
            let p = self.points.get(v as usize).copied().unwrap_or(DVec2::NAN);
            (p.x, p.y)
        };
        let not_conforming = |(a, b): (u32, u32), what: &str| SurfaceError::NotConforming {
            from: at(a),
            to: at(b),
            what: what.to_string(),
        };
        let mut keys = BTreeSet::new();
        for &(a, b) in segments {
            let key = (a.min(b), a.max(b));
            if count(key) != 1 {
                return Err(not_conforming(
                    key,
                    "is a side segment but not an edge of exactly one triangle",
                ));
            }
            keys.insert(key);
        }
        for &(key, c) in &edges {
            if c > 2 {
                return Err(not_conforming(key, "is an edge of three or more triangles"));
            }
            if c == 1 && !keys.contains(&key) {
                return Err(not_conforming(
                    key,
                    "has one triangle but is not a side segment",
                ));
            }
        }
        Ok(())
    }

    /// The distinct edges as sorted vertex pairs, ascending, each with the
    /// number of triangles on it. An edge's id is its index here.
    pub fn edges(&self) -> Vec<((u32, u32), u32)> {
        let mut keys: Vec<(u32, u32)> = self
            .triangles
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .map(|(a, b)| (a.min(b), a.max(b)))
            .collect();
        keys.sort_unstable();
        keys.chunk_by(|a, b| a == b)
            .map(|run| (run[0], run.len() as u32))
            .collect()
    }

    /// The triangles having both `u` and `v` as corners.
    fn triangles_on_edge(&self, u: u32, v: u32) -> Vec<usize> {
        (0..self.triangles.len())
            .filter(|&t| self.triangles[t].contains(&u) && self.triangles[t].contains(&v))
            .collect()
    }

    /// Each vertex's neighbours, sorted.
    pub fn neighbours(&self) -> Vec<BTreeSet<u32>> {
        let mut around = vec![BTreeSet::new(); self.points.len()];
        for tri in &self.triangles {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                around[a as usize].insert(b);
                around[b as usize].insert(a);
            }
        }
        around
    }

    /// The triangles having `c` as a corner, each rotated to start at `c`.
    pub fn fan(&self, c: u32) -> Vec<(usize, [u32; 3])> {
        self.triangles
            .iter()
            .enumerate()
            .filter_map(|(t, tri)| {
                tri.iter()
                    .position(|&x| x == c)
                    .map(|k| (t, rotate(*tri, k)))
            })
            .collect()
    }

    /// Splits the interior edge `u–v` at its midpoint; both triangles on it
    /// become two. Returns the new vertex, or `None` (and changes nothing)
    /// when the edge does not have two triangles: a side segment must never
    /// be split, or its side would leave the lattice `k/n`. The first half
    /// keeps the old triangle's slot and the second is appended, so face
    /// order stays deterministic.
    pub fn split_edge(&mut self, u: u32, v: u32) -> Option<u32> {
        if self.triangles_on_edge(u, v).len() != 2 {
            return None;
        }
        let m = self.points.len() as u32;
        self.points
            .push((self.points[u as usize] + self.points[v as usize]) / 2.0);
        for t in self.triangles_on_edge(u, v) {
            let tri = self.triangles[t];
            // Rotate so the edge is the first side, in the triangle's winding.
            let k = (0..3).find(|&k| {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                (a, b) == (u, v) || (a, b) == (v, u)
            });
            let Some(k) = k else { continue };
            let [a, b, w] = rotate(tri, k);
            self.triangles[t] = [a, m, w];
            self.triangles.push([m, b, w]);
        }
        Some(m)
    }

    /// Flips the diagonal `a–b` of the two triangles on it, when the quad they
    /// form is strictly convex. `c` is the corner of the first triangle off
    /// the edge. Returns whether the flip was made.
    pub fn flip_edge(&mut self, c: u32, a: u32, b: u32) -> bool {
        let on = self.triangles_on_edge(a, b);
        let [t0, t1] = on[..] else { return false };
        let (tc, tz) = if self.triangles[t0].contains(&c) {
            (t0, t1)
        } else {
            (t1, t0)
        };
        let Some(&z) = self.triangles[tz].iter().find(|&&x| x != a && x != b) else {
            return false;
        };
        // The triangle at c, rotated to (c, p, q) in its winding.
        let k = self.triangles[tc].iter().position(|&x| x == c).unwrap_or(0);
        let [_, p, q] = rotate(self.triangles[tc], k);
        let new = [[c, p, z], [c, z, q]];
        if new.iter().any(|t| self.orient(*t) <= 0.0) {
            return false;
        }
        self.triangles[tc] = new[0];
        self.triangles[tz] = new[1];
        true
    }

    /// Twice the signed area of a triangle, exactly signed (`robust`).
    pub fn orient(&self, [a, b, c]: [u32; 3]) -> f64 {
        let coord = |v: u32| {
            let p = self.points[v as usize];
            robust::Coord { x: p.x, y: p.y }
        };
        robust::orient2d(coord(a), coord(b), coord(c))
    }

    /// The angle of triangle `[c, p, q]` at `c`.
    pub fn angle_at_first(&self, [c, p, q]: [u32; 3]) -> f64 {
        let pc = self.points[c as usize];
        (self.points[p as usize] - pc)
            .angle_to(self.points[q as usize] - pc)
            .abs()
    }
}

fn rotate(tri: [u32; 3], k: usize) -> [u32; 3] {
    [tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(sq: &SquareMesh) -> f64 {
        sq.triangles.iter().map(|&t| sq.orient(t) / 2.0).sum()
    }

    #[test]
    fn grid_meets_the_contract() {
        for n in [1, 2, 3, 8] {
            let sq = GridMesher.mesh_square(n).unwrap();
            assert_eq!(sq.triangles.len(), 2 * (n * n) as usize);
            assert!(
                sq.triangles.iter().all(|&t| sq.orient(t) > 0.0),
                "all counter-clockwise"
            );
            assert!((area(&sq) - 1.0).abs() < 1e-12);
            let nodes = BoundaryNodes::locate(&sq).unwrap();
            assert_eq!(nodes.iter().count(), 4 * n as usize);
        }
    }

    #[test]
    fn even_grids_close_every_corner_with_one_triangle() {
        let sq = GridMesher.mesh_square(4).unwrap();
        for c in [0, 4, 24, 20] {
            assert_eq!(sq.fan(c).len(), 1, "corner {c}");
        }
    }

    #[test]
    fn segments_for_h() {
        assert_eq!(segments_for(1.0 / 3.0), 3);
        assert_eq!(segments_for(0.05), 20);
        assert_eq!(segments_for(0.3), 4);
        assert_eq!(segments_for(2.0), 1);
    }

    #[test]
    fn a_boundary_node_off_the_lattice_is_refused() {
        let mut sq = GridMesher.mesh_square(4).unwrap();
        sq.points[2].x = 0.51;
        let err = BoundaryNodes::locate(&sq).unwrap_err();
        assert!(
            matches!(
                err,
                SurfaceError::OffLattice {
                    vertex: 2,
                    n: 4,
                    ..
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn split_and_flip_keep_a_triangulation() {
        let mut sq = GridMesher.mesh_square(2).unwrap();
        // Corner (0,0) is the triangle [0, 1, 3]; its diagonal 1–3 is shared with [1, 4, 3].
        assert!(sq.flip_edge(0, 1, 3));
        assert_eq!(sq.fan(0).len(), 2);
        let m = sq.split_edge(4, 3).unwrap();
        assert_eq!(sq.fan(0).len(), 3);
        assert_eq!(sq.points[m as usize], DVec2::new(0.25, 0.5));
        assert_eq!(sq.triangles.len(), 10);
        assert!(sq.triangles.iter().all(|&t| sq.orient(t) > 0.0));
        assert!((area(&sq) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_contract_catches_flipped_overlapping_and_dangling_triangles() {
        let good = GridMesher.mesh_square(3).unwrap();
        assert_eq!(good.check_contract(), Ok(()));
        let mut flipped = good.clone();
        flipped.triangles[4].swap(0, 1);
        assert!(matches!(
            flipped.check_contract(),
            Err(SurfaceError::BadTriangle { triangle: 4, .. })
        ));
        let mut overlap = good.clone();
        overlap.triangles.push(good.triangles[0]);
        assert!(matches!(
            overlap.check_contract(),
            Err(SurfaceError::AreaMismatch { .. })
        ));
        let mut dangling = good;
        dangling.triangles[0][2] = 99;
        assert!(matches!(
            dangling.check_contract(),
            Err(SurfaceError::BadTriangle { triangle: 0, .. })
        ));
    }

    #[test]
    fn side_segments_are_never_split() {
        let mut sq = GridMesher.mesh_square(2).unwrap();
        let before = sq.clone();
        assert_eq!(sq.split_edge(0, 1), None);
        assert_eq!(sq, before);
    }

    #[test]
    fn a_flip_into_a_non_convex_quad_is_refused() {
        let mut sq = GridMesher.mesh_square(2).unwrap();
        // Pull the centre below the bottom side: vertex 1 becomes a reflex corner of quad 0-1-4-3.
        sq.points[4] = DVec2::new(0.9, -0.1);
        assert!(!sq.flip_edge(0, 1, 3));
    }
}
