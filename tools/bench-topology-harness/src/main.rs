//! Timings for `tools/bench-topology`: the closed-form path on a 2M-face
//! torus and the exact path on a 100k-face non-manifold mesh (a torus grid
//! with book pages and duplicate faces added). Prints one line per case.
//!
//! Run through the script (release build): `tools/bench-topology`.

use std::time::Instant;

use chimesh::topology::{report, report_exact, TopologyReport};
use chimesh::Mesh;
use chimesh::glam::DVec3;

/// The n×n torus grid (vertex (i, j) = (j mod n)·n + (i mod n)), 2n² triangles.
fn torus_triangles(n: u32) -> Vec<[u32; 3]> {
    let id = |i: u32, j: u32| (j % n) * n + (i % n);
    let mut t = Vec::with_capacity(2 * (n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
    }
    t
}

/// The torus grid plus `pages` book pages (a third triangle on an existing
/// edge, to a new apex) and `dups` duplicated faces.
fn non_manifold(n: u32, pages: u32, dups: u32) -> (usize, Vec<[u32; 3]>) {
    let mut t = torus_triangles(n);
    let mut v = (n * n) as usize;
    let stride = (t.len() as u32 / pages.max(1)).max(1);
    for k in 0..pages {
        let [a, b, _] = t[(k * stride) as usize];
        t.push([a, b, v as u32]);
        v += 1;
    }
    for k in 0..dups {
        let f = t[(k * stride + stride / 2) as usize % t.len()];
        t.push(f);
    }
    (v, t)
}

/// Wall-clock seconds, and this thread's CPU seconds where Linux tells
/// (/proc/thread-self/stat, 10 ms ticks): on a shared machine the CPU time is
/// what the work costs, the wall time includes waiting for a core.
fn time<T>(f: impl FnOnce() -> T) -> (T, Seconds) {
    let (start, cpu0) = (Instant::now(), thread_cpu());
    let out = f();
    let cpu = thread_cpu().zip(cpu0).map(|(b, a)| b - a);
    (
        out,
        Seconds {
            wall: start.elapsed().as_secs_f64(),
            cpu,
        },
    )
}

#[derive(Clone, Copy)]
struct Seconds {
    wall: f64,
    cpu: Option<f64>,
}

impl std::fmt::Display for Seconds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.cpu {
            Some(c) => write!(f, "{:>7.3} s (cpu {:.2} s)", self.wall, c),
            None => write!(f, "{:>7.3} s", self.wall),
        }
    }
}

fn thread_cpu() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").ok()?;
    // Fields after the parenthesized command name; utime and stime are 14 and 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn line(case: &str, faces: usize, build: Seconds, rep: Seconds, r: &TopologyReport) {
    println!(
        "{case:<44} faces {faces:>8}  build {build}  report {rep}  ({:?}; chi {}, H = {})",
        r.homology_method,
        r.euler_characteristic,
        r.homology_z.join(", ")
    );
}

fn main() {
    let n_big: u32 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let n_small: u32 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(224);

    let tris = torus_triangles(n_big);
    let (mesh, build) =
        time(|| Mesh::from_triangles(vec![DVec3::ZERO; (n_big * n_big) as usize], &tris).unwrap());
    let (r, t_closed) = time(|| report(&mesh));
    line("torus, closed forms", tris.len(), build, t_closed, &r);
    let (r, t_exact_big) = time(|| report_exact(&mesh));
    line(
        "same torus, exact path forced",
        tris.len(),
        build,
        t_exact_big,
        &r,
    );
    drop(mesh);

    let (v, tris) = non_manifold(n_small, 200, 50);
    let (mesh, build) = time(|| Mesh::from_triangles(vec![DVec3::ZERO; v], &tris).unwrap());
    let (r, t_nm) = time(|| report(&mesh));
    line(
        "torus + 200 book pages + 50 duplicates, exact",
        tris.len(),
        build,
        t_nm,
        &r,
    );

    let tris = torus_triangles(n_small);
    let (mesh, build) = time(|| {
        Mesh::from_triangles(vec![DVec3::ZERO; (n_small * n_small) as usize], &tris).unwrap()
    });
    let (r, t_c) = time(|| report(&mesh));
    line("torus, closed forms", tris.len(), build, t_c, &r);
    let (r, t_e) = time(|| report_exact(&mesh));
    line("same torus, exact path forced", tris.len(), build, t_e, &r);
    println!(
        "ratios: exact/closed on the {}-face torus {:.1}x; on the {}-face torus {:.1}x",
        2 * n_big * n_big,
        t_exact_big.wall / t_closed.wall,
        2 * n_small * n_small,
        t_e.wall / t_c.wall
    );
}
