//! Procedural test meshes, pmp-library style: each built in code, with the
//! counts it must have.

use glam::DVec3;

use super::{FaceList, Mesh};

/// What a fixture must hold.
pub struct Expected {
    pub v: usize,
    pub e: usize,
    pub f: usize,
    pub boundary_loops: usize,
    pub chi: i64,
}

pub struct Fixture {
    pub name: &'static str,
    pub positions: Vec<DVec3>,
    pub faces: FaceList,
    pub expected: Expected,
}

impl Fixture {
    pub fn build(&self) -> Mesh {
        Mesh::from_faces(self.positions.clone(), &self.faces).expect("fixture builds")
    }
}

fn p(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

fn faces(list: &[&[u32]]) -> FaceList {
    let mut fl = FaceList::new();
    for f in list {
        fl.push(f);
    }
    fl
}

pub fn triangle() -> Fixture {
    Fixture {
        name: "triangle",
        positions: vec![p(0., 0., 0.), p(1., 0., 0.), p(0., 1., 0.)],
        faces: faces(&[&[0, 1, 2]]),
        expected: Expected {
            v: 3,
            e: 3,
            f: 1,
            boundary_loops: 1,
            chi: 1,
        },
    }
}

pub fn quad() -> Fixture {
    Fixture {
        name: "quad",
        positions: vec![p(0., 0., 0.), p(1., 0., 0.), p(1., 1., 0.), p(0., 1., 0.)],
        faces: faces(&[&[0, 1, 2, 3]]),
        expected: Expected {
            v: 4,
            e: 4,
            f: 1,
            boundary_loops: 1,
            chi: 1,
        },
    }
}

/// The paper's cube: 8 vertices, 12 edges, 6 quads.
pub fn cube() -> Fixture {
    let positions = (0..8)
        .map(|i| p((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
        .collect();
    Fixture {
        name: "cube",
        positions,
        faces: faces(&[
            &[0, 2, 3, 1],
            &[4, 5, 7, 6],
            &[0, 1, 5, 4],
            &[2, 6, 7, 3],
            &[0, 4, 6, 2],
            &[1, 3, 7, 5],
        ]),
        expected: Expected {
            v: 8,
            e: 12,
            f: 6,
            boundary_loops: 0,
            chi: 2,
        },
    }
}

pub fn tetrahedron() -> Fixture {
    Fixture {
        name: "tetrahedron",
        positions: vec![p(0., 0., 0.), p(1., 0., 0.), p(0., 1., 0.), p(0., 0., 1.)],
        faces: faces(&[&[0, 2, 1], &[0, 1, 3], &[1, 2, 3], &[0, 3, 2]]),
        expected: Expected {
            v: 4,
            e: 6,
            f: 4,
            boundary_loops: 0,
            chi: 2,
        },
    }
}

/// Six triangles around a centre vertex, open at one side.
pub fn fan() -> Fixture {
    let mut positions = vec![p(0., 0., 0.)];
    for k in 0..7 {
        let a = k as f64 * std::f64::consts::PI / 6.0;
        positions.push(p(a.cos(), a.sin(), 0.));
    }
    let tris: Vec<[u32; 3]> = (1..7).map(|k| [0, k, k + 1]).collect();
    Fixture {
        name: "fan",
        positions,
        faces: FaceList::from_triangles(&tris),
        expected: Expected {
            v: 8,
            e: 13,
            f: 6,
            boundary_loops: 1,
            chi: 1,
        },
    }
}

/// An n×m grid of quads split into triangles: vertex (i, j) = j*(n+1)+i.
pub fn grid_triangles(n: u32, m: u32) -> Vec<[u32; 3]> {
    let id = |i: u32, j: u32| j * (n + 1) + i;
    let mut tris = Vec::new();
    for j in 0..m {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            tris.push([a, b, c]);
            tris.push([a, c, d]);
        }
    }
    tris
}

fn grid_positions(n: u32, m: u32) -> Vec<DVec3> {
    (0..=m)
        .flat_map(|j| (0..=n).map(move |i| p(i as f64, j as f64, 0.)))
        .collect()
}

pub fn square_grid() -> Fixture {
    let (n, m) = (4, 3);
    Fixture {
        name: "square_grid",
        positions: grid_positions(n, m),
        faces: FaceList::from_triangles(&grid_triangles(n, m)),
        // V = 20, F = 24, E = horizontal 4*4 + vertical 5*3 + diagonals 12 = 43.
        expected: Expected {
            v: 20,
            e: 43,
            f: 24,
            boundary_loops: 1,
            chi: 1,
        },
    }
}

/// Glues column i = n onto column 0 of an n×m grid, optionally reversing rows.
fn glued_strip(n: u32, m: u32, twist: bool) -> (Vec<DVec3>, FaceList) {
    let class = |v: u32| {
        let (i, j) = (v % (n + 1), v / (n + 1));
        if i == n {
            let j = if twist { m - j } else { j };
            j * n
        } else {
            j * n + i
        }
    };
    let tris: Vec<[u32; 3]> = grid_triangles(n, m)
        .into_iter()
        .map(|t| t.map(class))
        .collect();
    let positions = (0..(m + 1) * n)
        .map(|v| p((v % n) as f64, (v / n) as f64, 0.))
        .collect();
    (positions, FaceList::from_triangles(&tris))
}

pub fn open_cylinder() -> Fixture {
    let (positions, faces) = glued_strip(4, 2, false);
    // V = 12, F = 16, E = 28, χ = 0.
    Fixture {
        name: "open_cylinder",
        positions,
        faces,
        expected: Expected {
            v: 12,
            e: 28,
            f: 16,
            boundary_loops: 2,
            chi: 0,
        },
    }
}

/// The 3×1 strip of quads split into triangles and glued with a half twist.
pub fn mobius_strip() -> Fixture {
    let (positions, faces) = glued_strip(3, 1, true);
    // V = 6, F = 6, E = 12, χ = 0, one boundary loop of 6 edges.
    Fixture {
        name: "mobius_strip",
        positions,
        faces,
        expected: Expected {
            v: 6,
            e: 12,
            f: 6,
            boundary_loops: 1,
            chi: 0,
        },
    }
}

/// Three triangles on the edge 0–1.
pub fn book() -> Fixture {
    Fixture {
        name: "book",
        positions: vec![
            p(0., 0., 0.),
            p(0., 0., 1.),
            p(1., 0., 0.),
            p(-1., 0., 0.),
            p(0., 1., 0.),
        ],
        faces: faces(&[&[0, 1, 2], &[1, 0, 3], &[0, 1, 4]]),
        // Each page is its own loop once the spine is cut.
        expected: Expected {
            v: 5,
            e: 7,
            f: 3,
            boundary_loops: 3,
            chi: 1,
        },
    }
}

/// Two cones (open fans of 4 triangles) sharing their apex 0.
pub fn pinched_cones() -> Fixture {
    let mut positions = vec![p(0., 0., 0.)];
    let mut tris = Vec::new();
    for (cone, z) in [(0u32, 1.0), (1, -1.0)] {
        let base = 1 + cone * 4;
        for k in 0..4 {
            let a = k as f64 * std::f64::consts::FRAC_PI_2;
            positions.push(p(a.cos(), a.sin(), z));
        }
        for k in 0..4 {
            tris.push([0, base + k, base + (k + 1) % 4]);
        }
    }
    Fixture {
        name: "pinched_cones",
        positions,
        faces: FaceList::from_triangles(&tris),
        expected: Expected {
            v: 9,
            e: 16,
            f: 8,
            boundary_loops: 2,
            chi: 1,
        },
    }
}

pub fn all() -> Vec<Fixture> {
    vec![
        triangle(),
        quad(),
        cube(),
        tetrahedron(),
        fan(),
        square_grid(),
        open_cylinder(),
        mobius_strip(),
        book(),
        pinched_cones(),
    ]
}
