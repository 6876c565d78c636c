//! Reads and writes a 2-million-triangle torus in every encoding with
//! chimesh, tobj (OBJ) and ply-rs-bw (PLY), printing medians in MB/s and the
//! ratios. Files go to the directory given as the first argument.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use chimesh::io::ply::{
    PlyElement, PlyProperty, PlyTable, PropertyData, PropertyKind, Scalar, TypeName,
};
use chimesh::io::{self, Document, Format};
use chimesh::{FaceList, Mesh};
use glam::DVec3;

const RUNS: usize = 5;

/// CPU time of this process: on a machine shared with other jobs it is a
/// steadier measure than wall time, which also counts time spent waiting.
fn cpu_time() -> Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

#[derive(Clone, Copy)]
struct Timing {
    wall: Duration,
    cpu: Duration,
}

/// Median timing of RUNS calls after one untimed warm-up call (the first
/// call of each kind pays one-off costs: the page cache, the allocator).
fn median(mut f: impl FnMut()) -> Timing {
    f();
    let mut wall = Vec::with_capacity(RUNS);
    let mut cpu = Vec::with_capacity(RUNS);
    for _ in 0..RUNS {
        let (t, c) = (Instant::now(), cpu_time());
        f();
        wall.push(t.elapsed());
        cpu.push(cpu_time() - c);
    }
    wall.sort();
    cpu.sort();
    Timing {
        wall: wall[RUNS / 2],
        cpu: cpu[RUNS / 2],
    }
}

fn mbps(bytes: usize, t: Duration) -> f64 {
    bytes as f64 / 1e6 / t.as_secs_f64()
}

/// A torus grid of `n × m` quads split into 2nm triangles, stored as the
/// usual `float x y z` / `list uchar int vertex_indices` layout.
fn torus(n: u32, m: u32) -> Document {
    let mut positions = Vec::with_capacity((n * m) as usize);
    for i in 0..n {
        for j in 0..m {
            let (u, v) = (
                i as f64 / n as f64 * std::f64::consts::TAU,
                j as f64 / m as f64 * std::f64::consts::TAU,
            );
            let p = DVec3::new(
                (2.0 + v.cos()) * u.cos(),
                (2.0 + v.cos()) * u.sin(),
                v.sin(),
            );
            positions.push(p.as_vec3().as_dvec3()); // exactly representable as float
        }
    }
    let id = |i: u32, j: u32| (i % n) * m + (j % m);
    let mut faces = FaceList::with_capacity(2 * (n * m) as usize, 6 * (n * m) as usize);
    for i in 0..n {
        for j in 0..m {
            faces.push(&[id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            faces.push(&[id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let float = PropertyKind::Scalar(TypeName::new(Scalar::F32));
    let axis = |name: &str, a| PlyProperty {
        name: name.into(),
        kind: float,
        data: PropertyData::Position(a),
    };
    let list = PropertyKind::List {
        count: TypeName::new(Scalar::U8),
        item: TypeName::new(Scalar::I32),
    };
    let ply = PlyTable {
        elements: vec![
            PlyElement {
                name: "vertex".into(),
                count: 0,
                properties: vec![axis("x", 0), axis("y", 1), axis("z", 2)],
            },
            PlyElement {
                name: "face".into(),
                count: 0,
                properties: vec![PlyProperty {
                    name: "vertex_indices".into(),
                    kind: list,
                    data: PropertyData::FaceIndices,
                }],
            },
        ],
        obj_info: Vec::new(),
    };
    Document {
        positions,
        faces,
        ply,
        ..Document::default()
    }
}

struct Row {
    what: String,
    bytes: usize,
    ours: Timing,
    peer: Option<(&'static str, Timing)>,
}

fn print(rows: &[Row]) {
    println!("MB/s as wall / CPU time; the ratio is peer CPU time over chimesh CPU time\n");
    println!(
        "{:<34} {:>7} {:>14} {:>24} {:>7}",
        "operation", "MB", "chimesh MB/s", "peer MB/s", "ratio"
    );
    let rate = |bytes, t: Timing| format!("{:.0} / {:.0}", mbps(bytes, t.wall), mbps(bytes, t.cpu));
    for r in rows {
        let (peer, ratio) = match r.peer {
            Some((name, t)) => (
                format!("{} {name}", rate(r.bytes, t)),
                format!("{:.1}x", t.cpu.as_secs_f64() / r.ours.cpu.as_secs_f64()),
            ),
            None => ("-".into(), "-".into()),
        };
        let mb = r.bytes as f64 / 1e6;
        println!(
            "{:<34} {:>7.1} {:>14} {:>24} {:>7}",
            r.what,
            mb,
            rate(r.bytes, r.ours),
            peer,
            ratio
        );
    }
}

fn ply_rs_read(path: &Path) {
    let parser = ply_rs_bw::parser::Parser::<ply_rs_bw::ply::DefaultElement>::new();
    let mut f = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let ply = parser.read_ply(&mut f).unwrap();
    assert!(!ply.payload["face"].is_empty());
}

fn ply_rs_write(path: &Path, encoding: ply_rs_bw::ply::Encoding) -> Timing {
    let parser = ply_rs_bw::parser::Parser::<ply_rs_bw::ply::DefaultElement>::new();
    let mut f = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut ply = parser.read_ply(&mut f).unwrap();
    ply.header.encoding = encoding;
    let writer = ply_rs_bw::writer::Writer::new();
    median(|| {
        let mut out = Vec::new();
        writer.write_ply(&mut out, &mut ply).unwrap();
        std::hint::black_box(out);
    })
}

/// A reader in another process (`PROGRAM.. FILE RUNS` printing
/// "FACES CPU_S WALL_S"): OpenMesh or pymeshlab building their own mesh.
struct External {
    name: &'static str,
    command: Vec<String>,
}

const EXTERNAL_RUNS: usize = 3;

/// The external readers named by the environment (tools/bench-io/run sets
/// them when OpenMesh and tools/.venv are installed).
fn external_readers() -> Vec<External> {
    let mut peers = Vec::new();
    if let Ok(bin) = std::env::var("BENCH_IO_OPENMESH") {
        peers.push(External {
            name: "OpenMesh",
            command: vec![bin],
        });
    }
    if let (Ok(python), Ok(script)) = (
        std::env::var("BENCH_IO_PYTHON"),
        std::env::var("BENCH_IO_PYMESHLAB"),
    ) {
        peers.push(External {
            name: "pymeshlab",
            command: vec![python, script],
        });
    }
    peers
}

/// Faces read and the median timing, or why the peer could not read `path`.
fn external_read(peer: &External, path: &Path) -> Result<(usize, Timing), String> {
    let out = std::process::Command::new(&peer.command[0])
        .args(&peer.command[1..])
        .arg(path)
        .arg(EXTERNAL_RUNS.to_string())
        .output()
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout);
    let fields: Vec<f64> = text
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    match (out.status.success(), fields.as_slice()) {
        (true, [faces, cpu, wall]) => Ok((
            *faces as usize,
            Timing {
                wall: Duration::from_secs_f64(*wall),
                cpu: Duration::from_secs_f64(*cpu),
            },
        )),
        _ => Err(String::from_utf8_lossy(&out.stderr).trim().to_string()),
    }
}

/// One line per reader that builds a mesh from `label`'s file of `bytes`.
fn print_mesh_reads(
    label: &str,
    bytes: usize,
    faces: usize,
    ours: Timing,
    peers: &[External],
    path: &Path,
) {
    let per_s = |t: Duration| faces as f64 / 1e6 / t.as_secs_f64();
    let line = |who: &str, t: Timing, ratio: String| {
        println!(
            "  {who:<24} {:>6.0} MB/s {:>7.2} M faces/s (CPU; wall {:.2}) {ratio}",
            mbps(bytes, t.cpu),
            per_s(t.cpu),
            per_s(t.wall)
        )
    };
    println!("{label}:");
    line("chimesh -> half-edge", ours, String::new());
    for peer in peers {
        match external_read(peer, path) {
            Ok((n, t)) if n == faces => {
                let ratio = t.cpu.as_secs_f64() / ours.cpu.as_secs_f64();
                line(peer.name, t, format!("chimesh is {ratio:.1}x faster"));
            }
            Ok((n, _)) => println!("  {:<24} read {n} faces, not {faces}", peer.name),
            Err(e) => println!("  {:<24} failed: {e}", peer.name),
        }
    }
}

/// `bench-io --probe FILE N`: reads FILE N times (for a profiler);
/// `--probe-mesh FILE N` also builds the half-edge mesh each time.
fn probe(path: &Path, n: usize, mesh: bool) {
    for _ in 0..n {
        let t = Instant::now();
        let d = io::read(path).unwrap();
        let read = t.elapsed();
        let faces = d.faces.len();
        if mesh {
            std::hint::black_box(Mesh::from_faces(d.positions, &d.faces).unwrap());
        }
        let bytes = std::fs::metadata(path).unwrap().len() as usize;
        println!(
            "{faces} faces, read {:.0} MB/s, total {:.1} ms",
            mbps(bytes, read),
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}

/// Every large allocation fresh from the kernel, as in a `chimesh convert`
/// run. Otherwise glibc raises its mmap threshold after the first frees and
/// later runs reuse warm heap memory: encodings measured later would read
/// ~2x faster than the first one for that reason alone.
fn cold_allocations() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets an allocator parameter, before any threads exist.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 1 << 20);
    }
}

fn main() {
    cold_allocations();
    let args: Vec<String> = std::env::args().collect();
    if args.len() == 4 && (args[1] == "--probe" || args[1] == "--probe-mesh") {
        return probe(
            Path::new(&args[2]),
            args[3].parse().unwrap(),
            args[1] == "--probe-mesh",
        );
    }
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "bench-out".into()),
    );
    std::fs::create_dir_all(&dir).unwrap();
    let doc = torus(1000, 1000);
    println!(
        "torus: {} vertices, {} triangles; medians of {RUNS} runs from the page cache, \
         every output in fresh memory\n",
        doc.positions.len(),
        doc.faces.len()
    );
    let encodings = [
        (
            Format::PlyBinaryLe,
            "torus-le.ply",
            Some(ply_rs_bw::ply::Encoding::BinaryLittleEndian),
        ),
        (
            Format::PlyBinaryBe,
            "torus-be.ply",
            Some(ply_rs_bw::ply::Encoding::BinaryBigEndian),
        ),
        (
            Format::PlyAscii,
            "torus-ascii.ply",
            Some(ply_rs_bw::ply::Encoding::Ascii),
        ),
        (Format::Obj, "torus.obj", None),
    ];
    let mut rows = Vec::new();
    let peers = external_readers();
    let mut mesh_reads = Vec::new();
    // All files written and flushed before anything is timed, so that no
    // measurement shares the machine with the write-back of a fresh file.
    let mut sizes = Vec::new();
    for &(format, name, _) in &encodings {
        let (bytes, _) = io::to_bytes(&doc, format).unwrap();
        let mut f = std::fs::File::create(dir.join(name)).unwrap();
        std::io::Write::write_all(&mut f, &bytes).unwrap();
        f.sync_all().unwrap();
        sizes.push(bytes.len());
    }
    for ((format, name, ply_rs_encoding), n) in encodings.into_iter().zip(sizes) {
        let path = dir.join(name);
        let write = median(|| {
            std::hint::black_box(io::to_bytes(&doc, format).unwrap());
        });
        let raw = median(|| {
            std::hint::black_box(std::fs::read(&path).unwrap());
        });
        let read = median(|| {
            let d = io::read(&path).unwrap();
            assert_eq!(d.faces.len(), doc.faces.len());
        });
        let mut mesh_faces = 0;
        let to_mesh = median(|| {
            let d = io::read(&path).unwrap();
            let mesh = Mesh::from_faces(d.positions, &d.faces).unwrap();
            mesh_faces = mesh.n_faces();
        });
        let (read_peer, write_peer) = match ply_rs_encoding {
            Some(e) => (
                ("ply-rs-bw", median(|| ply_rs_read(&path))),
                Some(("ply-rs-bw", ply_rs_write(&path, e))),
            ),
            None => {
                let options = tobj::LoadOptions {
                    triangulate: false,
                    single_index: false,
                    ..Default::default()
                };
                let tobj_read = median(|| {
                    let _ = std::hint::black_box(tobj::load_obj(&path, &options).unwrap());
                });
                (("tobj", tobj_read), None)
            }
        };
        let label = format.name();
        rows.push(Row {
            what: format!("read file bytes only ({label})"),
            bytes: n,
            ours: raw,
            peer: None,
        });
        rows.push(Row {
            what: format!("read {label} -> face arrays"),
            bytes: n,
            ours: read,
            peer: Some(read_peer),
        });
        rows.push(Row {
            what: format!("read {label} -> half-edge mesh"),
            bytes: n,
            ours: to_mesh,
            peer: None,
        });
        rows.push(Row {
            what: format!("write {label} (to memory)"),
            bytes: n,
            ours: write,
            peer: write_peer,
        });
        mesh_reads.push((label, n, mesh_faces, to_mesh, path));
    }
    print(&rows);
    println!(
        "\nReading into a mesh: chimesh's and OpenMesh's half-edge structures, MeshLab's \
         face-vertex mesh (peers: medians of {EXTERNAL_RUNS} runs in their own process)"
    );
    if peers.is_empty() {
        println!("  (OpenMesh and pymeshlab not found: see tools/bench-io/run)");
    }
    for (label, bytes, faces, t, path) in mesh_reads {
        print_mesh_reads(label, bytes, faces, t, &peers, &path);
    }
}
