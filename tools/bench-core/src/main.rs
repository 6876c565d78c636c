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

/// CPU time of this thread: on a loaded machine it stays close to what an
/// idle machine's wall clock would show.
fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes into the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// Runs `work` and returns (wall seconds, CPU seconds).
fn timed(work: impl FnOnce()) -> (f64, f64) {
    let (t, c) = (Instant::now(), cpu_seconds());
    work();
    (t.elapsed().as_secs_f64(), cpu_seconds() - c)
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn report(op: &str, faces: f64, runs: Vec<(f64, f64)>) {
    let wall = median(runs.iter().map(|r| r.0).collect());
    let cpu = median(runs.iter().map(|r| r.1).collect());
    println!(
        "{{\"tool\":\"chimesh\",\"op\":\"{op}\",\"faces\":{faces},\"seconds\":{wall},\"cpu_seconds\":{cpu},\"faces_per_s\":{},\"faces_per_cpu_s\":{}}}",
        faces / wall,
        faces / cpu
    );
}

fn main() {
    let n: u32 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let runs: usize = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(5);
    let (positions, faces) = torus_grid(n);
    let f = faces.len() as f64;

    let bulk = (0..runs)
        .map(|_| {
            let p = positions.clone();
            let mut mesh = None;
            let t = timed(|| mesh = Some(Mesh::from_faces(p, &faces).expect("torus builds")));
            assert_eq!(mesh.map(|m| m.euler_characteristic()), Some(0));
            t
        })
        .collect();
    report("bulk_build", f, bulk);

    let incremental = (0..runs)
        .map(|_| {
            let mut mesh = Mesh::new();
            let t = timed(|| {
                for &p in &positions {
                    mesh.add_vertex(p);
                }
                for face in faces.iter() {
                    let vs = [0, 1, 2].map(|k| VertexId::new(face[k] as usize));
                    mesh.add_face(&vs).expect("torus face adds");
                }
            });
            assert_eq!(mesh.euler_characteristic(), 0);
            t
        })
        .collect();
    report("add_face_loop", f, incremental);
}
