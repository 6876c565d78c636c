//! Bulk-build and incremental-build speed of chimesh's half-edge core on an
//! n×n torus grid (2n² triangles). Prints one JSON line per measurement so
//! tools/bench-core.sh can tabulate it beside OpenMesh.

use std::time::Instant;

use chimesh::glam::DVec3;
use chimesh::{FaceList, Mesh, VertexId};

fn torus_grid(n: u32) -> (Vec<DVec3>, FaceList) {
    let id = |i: u32, j: u32| (j % n) * n + (i % n);
    let mut positions = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let (u, v) = (i as f64 / n as f64 * std::f64::consts::TAU, j as f64 / n as f64 * std::f64::consts::TAU);
            let r = 2.0 + 0.7 * v.cos();
            positions.push(DVec3::new(r * u.cos(), r * u.sin(), 0.7 * v.sin()));
        }
    }
    let mut faces = FaceList::with_capacity(2 * (n * n) as usize, 6 * (n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.push(&[a, b, c]);
            faces.push(&[a, c, d]);
        }
    }
    (positions, faces)
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn main() {
    let n: u32 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let runs: usize = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(5);
    let (positions, faces) = torus_grid(n);
    let f = faces.len() as f64;

    let bulk = median(
        (0..runs)
            .map(|_| {
                let p = positions.clone();
                let t = Instant::now();
                let mesh = Mesh::from_faces(p, &faces).expect("torus builds");
                let s = t.elapsed().as_secs_f64();
                assert_eq!(mesh.euler_characteristic(), 0);
                s
            })
            .collect(),
    );
    println!("{{\"tool\":\"chimesh\",\"op\":\"bulk_build\",\"faces\":{f},\"seconds\":{bulk},\"faces_per_s\":{}}}", f / bulk);

    let incremental = median(
        (0..runs)
            .map(|_| {
                let t = Instant::now();
                let mut mesh = Mesh::new();
                for &p in &positions {
                    mesh.add_vertex(p);
                }
                for face in faces.iter() {
                    let vs = [0, 1, 2].map(|k| VertexId::new(face[k] as usize));
                    mesh.add_face(&vs).expect("torus face adds");
                }
                let s = t.elapsed().as_secs_f64();
                assert_eq!(mesh.euler_characteristic(), 0);
                s
            })
            .collect(),
    );
    println!(
        "{{\"tool\":\"chimesh\",\"op\":\"add_face_loop\",\"faces\":{f},\"seconds\":{incremental},\"faces_per_s\":{}}}",
        f / incremental
    );
}
