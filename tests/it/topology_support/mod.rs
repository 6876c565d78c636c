//! Procedural complexes for the topology tests: the unit square meshed as an
//! n×n grid and glued by identifying boundary vertices (issue 4's ground
//! truth), and random gluings of a polygon's sides.
//!
//! Positions are all zero: the topology report never reads them.

use chimesh::surface::square::grid_triangles;
use chimesh::surface::SurfaceKind;
use chimesh::Mesh;
use glam::DVec3;

/// Union-find over vertex indices, classes numbered by smallest member.
pub struct Classes {
    parent: Vec<usize>,
}

impl Classes {
    pub fn new(n: usize) -> Self {
        Self {
            parent: (0..n).collect(),
        }
    }
    pub fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            self.parent[x] = self.parent[self.parent[x]];
            x = self.parent[x];
        }
        x
    }
    pub fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        self.parent[ra.max(rb)] = ra.min(rb);
    }
    /// A dense label per element, in order of first appearance.
    pub fn labels(&mut self) -> (Vec<u32>, usize) {
        let n = self.parent.len();
        let mut label = vec![u32::MAX; n];
        let mut out = Vec::with_capacity(n);
        let mut count = 0;
        for x in 0..n {
            let r = self.find(x);
            if label[r] == u32::MAX {
                label[r] = count as u32;
                count += 1;
            }
            out.push(label[r]);
        }
        (out, count)
    }
}

/// The n×n grid on the square, "union jack" triangulated: each cell's
/// diagonal runs towards the square's centre, so every square corner has two
/// triangles and no triangle has three vertices on the boundary (for n ≥ 2).
/// Vertex (i, j) is `j * (n + 1) + i`.
fn union_jack(n: usize) -> Vec<[u32; 3]> {
    let half = |k: u32| 2 * k < n as u32;
    grid_triangles(n as u32, |i, j| half(i) != half(j))
}

fn quotient(classes: &mut Classes, triangles: &[[u32; 3]]) -> Mesh {
    let (label, count) = classes.labels();
    let faces: Vec<[u32; 3]> = triangles
        .iter()
        .map(|t| t.map(|v| label[v as usize]))
        .collect();
    Mesh::from_triangles(vec![DVec3::ZERO; count], &faces).expect("quotient faces are in range")
}

/// The square glued as `kind`, from an n×n grid (the sphere is two grids
/// glued along their boundary: folding one square's corners is never
/// simplicial with this triangulation). The side maps are written out here,
/// independently of `chimesh::surface`, which these tests check against.
pub fn glued_square(kind: SurfaceKind, n: usize) -> Mesh {
    let side = n + 1;
    let id = |i: usize, j: usize| j * side + i;
    let tris = union_jack(n);
    if kind == SurfaceKind::Sphere {
        return double_disk(n, &tris);
    }
    let mut classes = Classes::new(side * side);
    for t in 0..=n {
        let r = n - t;
        match kind {
            SurfaceKind::Disk | SurfaceKind::Sphere => {}
            SurfaceKind::Cylinder => classes.union(id(0, t), id(n, t)),
            SurfaceKind::Mobius => classes.union(id(0, t), id(n, r)),
            SurfaceKind::Torus => {
                classes.union(id(0, t), id(n, t));
                classes.union(id(t, 0), id(t, n));
            }
            SurfaceKind::Klein => {
                classes.union(id(0, t), id(n, t));
                classes.union(id(t, 0), id(r, n));
            }
            SurfaceKind::Rp2 => {
                classes.union(id(0, t), id(n, r));
                classes.union(id(t, 0), id(r, n));
            }
        }
    }
    quotient(&mut classes, &tris)
}

fn double_disk(n: usize, tris: &[[u32; 3]]) -> Mesh {
    let side = n + 1;
    let copy = side * side;
    let mut classes = Classes::new(2 * copy);
    for j in 0..side {
        for i in 0..side {
            if i == 0 || j == 0 || i == n || j == n {
                classes.union(j * side + i, copy + j * side + i);
            }
        }
    }
    // The second copy reversed, so the sphere is consistently wound.
    let mut all: Vec<[u32; 3]> = tris.to_vec();
    all.extend(
        tris.iter()
            .map(|t| [t[0] + copy as u32, t[2] + copy as u32, t[1] + copy as u32]),
    );
    quotient(&mut classes, &all)
}

/// One side pairing of a polygon with 2·pairs + free sides.
#[derive(Clone, Debug)]
pub struct PolygonWord {
    /// For each side: `None` (left free, boundary) or `Some((partner, reversed))`:
    /// glued to `partner` head-to-tail (`reversed` = the orientable way,
    /// a … a⁻¹) or head-to-head.
    pub sides: Vec<Option<(usize, bool)>>,
}

/// What the word alone says about its surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WordTopology {
    pub euler: i64,
    pub orientable: bool,
}

impl PolygonWord {
    /// χ and orientability of the quotient from the word alone: one face,
    /// one edge per pair or free side, one vertex per corner class.
    pub fn topology(&self) -> WordTopology {
        let k = self.sides.len();
        let mut corners = Classes::new(k);
        for (s, pair) in self.sides.iter().enumerate() {
            if let Some((p, reversed)) = *pair {
                // Side s runs corner s → s+1.
                let (a0, a1) = (s, (s + 1) % k);
                let (b0, b1) = (p, (p + 1) % k);
                if reversed {
                    corners.union(a0, b1);
                    corners.union(a1, b0);
                } else {
                    corners.union(a0, b0);
                    corners.union(a1, b1);
                }
            }
        }
        let (_, v) = corners.labels();
        let pairs = self.sides.iter().filter(|s| s.is_some()).count() / 2;
        let free = self.sides.iter().filter(|s| s.is_none()).count();
        let edges = pairs + free;
        let orientable = self.sides.iter().all(|s| !matches!(s, Some((_, false))));
        WordTopology {
            euler: v as i64 - edges as i64 + 1,
            orientable,
        }
    }

    /// The polygon as a triangulated disk (each side cut into `s` segments,
    /// `rings` rings of interior vertices, a centre) glued by the word.
    pub fn mesh(&self, s: usize, rings: usize) -> Mesh {
        let k = self.sides.len();
        let l = k * s;
        // Ring 0 is the boundary; vertex (ring r, position i) = r * l + i; centre last.
        let centre = (rings + 1) * l;
        let mut tris: Vec<[u32; 3]> = Vec::new();
        for r in 0..rings {
            for i in 0..l {
                let (a, b) = ((r * l + i) as u32, (r * l + (i + 1) % l) as u32);
                let (c, d) = (((r + 1) * l + (i + 1) % l) as u32, ((r + 1) * l + i) as u32);
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            }
        }
        for i in 0..l {
            tris.push([
                (rings * l + i) as u32,
                (rings * l + (i + 1) % l) as u32,
                centre as u32,
            ]);
        }
        let mut classes = Classes::new(centre + 1);
        for (side, pair) in self.sides.iter().enumerate() {
            if let Some((p, reversed)) = *pair {
                for t in 0..=s {
                    let here = (side * s + t) % l;
                    let there = if reversed {
                        (p * s + s - t) % l
                    } else {
                        (p * s + t) % l
                    };
                    classes.union(here, there);
                }
            }
        }
        quotient(&mut classes, &tris)
    }
}

pub mod cycles;
