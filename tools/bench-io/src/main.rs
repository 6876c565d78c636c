//! Reads and writes a 2-million-triangle torus in every encoding with
//! chimesh, tobj (OBJ), ply-rs-bw (PLY) and trimesh/meshio (OFF), printing medians in MB per
//! CPU-second, chimesh's in both [`Memory`] conditions, and the ratios.
//! Files go to the directory given as the first argument. For profilers:
//! `--probe FILE N [warm]` reads FILE N times, `--probe-mesh FILE N [warm]`
//! also builds the half-edge mesh, each printing its times. STL (read, read
//! and weld, write, through `chimesh::io::stl` directly) is timed last, beside
//! numpy-stl, trimesh and meshio (`python_peers.py`, which also times OFF with
//! trimesh and meshio); `--stl [DIR]` times only it. Then `chimesh convert
//! torus-binary.stl torus.ply` end to end (the release binary that
//! `BENCH_IO_CHIMESH` names, as a process: start, read, weld, write) against
//! trimesh's load + export and meshio's read + write of the same file;
//! `--convert [DIR]` times only that.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use chimesh::io::attributes::{
    AttributeTable, Element, Property, PropertyData, PropertyKind, Scalar, TypeName,
};
use chimesh::io::stl::{self, StlMesh};
use chimesh::io::{self, Document, Format, ReadOptions};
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
    cpu: Duration,
}

/// Where a timed call's memory comes from. A `chimesh convert` process
/// gets every large buffer fresh from the kernel, which zeroes it page by
/// page; a long-running pipeline reading file after file reuses memory its
/// heap already holds. For these readers the two differ by up to 2x (the
/// zeroing is a third of a binary read), so both are measured, each on
/// purpose. Left to itself glibc drifts between them as its thresholds
/// adapt: after ply-rs-bw's millions of small allocations, the encodings
/// timed later silently ran warm and read ~1.6x faster than the first.
#[derive(Clone, Copy, PartialEq)]
enum Memory {
    Fresh,
    Warm,
}

impl Memory {
    fn set(self) {
        #[cfg(all(target_os = "linux", target_env = "gnu"))]
        // SAFETY: mallopt and malloc_trim only tune the allocator; the
        // benchmark is single-threaded.
        unsafe {
            match self {
                // Every allocation of 1 MiB or more is its own mmap.
                Memory::Fresh => {
                    libc::mallopt(libc::M_MMAP_MAX, 1 << 16);
                    libc::mallopt(libc::M_MMAP_THRESHOLD, 1 << 20);
                    libc::mallopt(libc::M_TRIM_THRESHOLD, 128 << 10);
                }
                // Everything from the heap, which is never given back.
                Memory::Warm => {
                    libc::mallopt(libc::M_MMAP_MAX, 0);
                    libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX);
                }
            }
            libc::malloc_trim(0);
        }
    }

    /// Before each timed call: hand free heap memory back to the kernel.
    fn prepare(self) {
        #[cfg(all(target_os = "linux", target_env = "gnu"))]
        if self == Memory::Fresh {
            // SAFETY: as in `set`.
            unsafe { libc::malloc_trim(0) };
        }
    }
}

/// Median timing of RUNS calls after one untimed warm-up call (the first
/// call of each kind pays one-off costs: the page cache, and in `Warm`
/// memory the heap's growth).
fn median(memory: Memory, mut f: impl FnMut()) -> Timing {
    memory.set();
    f();
    let mut cpu = Vec::with_capacity(RUNS);
    for _ in 0..RUNS {
        memory.prepare();
        let c = cpu_time();
        f();
        cpu.push(cpu_time() - c);
    }
    cpu.sort();
    Timing { cpu: cpu[RUNS / 2] }
}

/// `median` in both memory conditions.
fn both(mut f: impl FnMut()) -> [Timing; 2] {
    [median(Memory::Fresh, &mut f), median(Memory::Warm, &mut f)]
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
    let axis = |name: &str, a| Property {
        name: name.into(),
        kind: float,
        data: PropertyData::Position(a),
    };
    let list = PropertyKind::List {
        count: TypeName::new(Scalar::U8),
        item: TypeName::new(Scalar::I32),
    };
    let attributes = AttributeTable {
        elements: vec![
            Element {
                name: "vertex".into(),
                count: 0,
                properties: vec![axis("x", 0), axis("y", 1), axis("z", 2)],
            },
            Element {
                name: "face".into(),
                count: 0,
                properties: vec![Property {
                    name: "vertex_indices".into(),
                    kind: list,
                    data: PropertyData::FaceIndices,
                }],
            },
        ],
    };
    Document {
        positions,
        faces,
        attributes,
        ..Document::default()
    }
}

struct Row {
    what: String,
    bytes: usize,
    /// Fresh, warm.
    ours: [Timing; 2],
    peer: Option<(&'static str, Timing)>,
}

fn print(rows: &[Row]) {
    println!(
        "MB per CPU-second, chimesh in fresh and in warm memory, peers in warm memory (their \
         best case);\nthe ratio is peer CPU time over chimesh's fresh-memory CPU time (the \
         conservative pair)\n"
    );
    println!(
        "{:<34} {:>7} {:>7} {:>7} {:>20} {:>7}",
        "operation", "MB", "fresh", "warm", "peer", "ratio"
    );
    for r in rows {
        let (peer, ratio) = match r.peer {
            Some((name, t)) => (
                format!("{:.0} {name}", mbps(r.bytes, t.cpu)),
                format!("{:.1}x", t.cpu.as_secs_f64() / r.ours[0].cpu.as_secs_f64()),
            ),
            None => ("-".into(), "-".into()),
        };
        println!(
            "{:<34} {:>7.1} {:>7.0} {:>7.0} {:>20} {:>7}",
            r.what,
            r.bytes as f64 / 1e6,
            mbps(r.bytes, r.ours[0].cpu),
            mbps(r.bytes, r.ours[1].cpu),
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
    median(Memory::Warm, || {
        let mut out = Vec::new();
        writer.write_ply(&mut out, &mut ply).unwrap();
        std::hint::black_box(out);
    })
}

/// A reader in another process (`PROGRAM.. FILE RUNS fresh|warm` printing
/// "FACES CPU_S WALL_S", with its allocator set up as [`Memory`] says):
/// OpenMesh or pymeshlab building their own mesh.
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
fn external_read(peer: &External, path: &Path, memory: Memory) -> Result<(usize, Timing), String> {
    let mode = match memory {
        Memory::Fresh => "fresh",
        Memory::Warm => "warm",
    };
    let out = std::process::Command::new(&peer.command[0])
        .args(&peer.command[1..])
        .arg(path)
        .arg(EXTERNAL_RUNS.to_string())
        .arg(mode)
        .output()
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout);
    let fields: Vec<f64> = text
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    match (out.status.success(), fields.as_slice()) {
        (true, [faces, cpu, _wall]) => Ok((
            *faces as usize,
            Timing {
                cpu: Duration::from_secs_f64(*cpu),
            },
        )),
        _ => Err(String::from_utf8_lossy(&out.stderr).trim().to_string()),
    }
}

/// One line per reader that builds a mesh from `label`'s file of `bytes`:
/// faces per CPU-second in fresh and in warm memory.
fn print_mesh_reads(label: &str, faces: usize, ours: [Timing; 2], peers: &[External], path: &Path) {
    let per_s = |t: Timing| faces as f64 / 1e6 / t.cpu.as_secs_f64();
    println!("{label}:");
    println!(
        "  {:<22} {:>6.2} / {:>6.2} M faces/s",
        "chimesh -> half-edge",
        per_s(ours[0]),
        per_s(ours[1])
    );
    for peer in peers {
        let runs = [Memory::Fresh, Memory::Warm].map(|m| external_read(peer, path, m));
        match runs {
            [Ok((n, fresh)), Ok((_, warm))] if n == faces => println!(
                "  {:<22} {:>6.2} / {:>6.2} M faces/s   chimesh is {:.1}x / {:.1}x faster",
                peer.name,
                per_s(fresh),
                per_s(warm),
                per_s(ours[0]) / per_s(fresh),
                per_s(ours[1]) / per_s(warm)
            ),
            [Ok((n, _)), Ok(_)] => println!("  {:<22} read {n} faces, not {faces}", peer.name),
            [Err(e), _] | [Ok(_), Err(e)] => println!("  {:<22} failed: {e}", peer.name),
        }
    }
}

/// `path` read as the binary reads it: a large file memory-mapped (the
/// library's default reads it into memory).
fn read_mapped(path: &Path) -> Document {
    io::read_with(path, &ReadOptions::default().mmap(true)).unwrap()
}

/// `bench-io --probe FILE N`: reads FILE N times (for a profiler);
/// `--probe-mesh FILE N` also builds the half-edge mesh each time; a last
/// argument `warm` runs them in warm memory.
fn probe(path: &Path, n: usize, mesh: bool) {
    for _ in 0..n {
        let t = Instant::now();
        let d = read_mapped(path);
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

fn main() {
    Memory::Fresh.set();
    let args: Vec<String> = std::env::args().collect();
    if args.len() >= 4 && (args[1] == "--probe" || args[1] == "--probe-mesh") {
        if args.get(4).map(String::as_str) == Some("warm") {
            Memory::Warm.set();
        }
        return probe(
            Path::new(&args[2]),
            args[3].parse().unwrap(),
            args[1] == "--probe-mesh",
        );
    }
    // `--stl [DIR]` times the STL part alone; `--convert [DIR]` the
    // end-to-end conversion.
    let part = args.get(1).map(String::as_str);
    let alone = matches!(part, Some("--stl" | "--convert"));
    let dir = PathBuf::from(
        args.get(1 + usize::from(alone))
            .cloned()
            .unwrap_or_else(|| "bench-out".into()),
    );
    std::fs::create_dir_all(&dir).unwrap();
    let doc = torus(1000, 1000);
    match part {
        Some("--stl") => return stl_bench(&doc, &dir),
        Some("--convert") => return convert_bench(&doc, &dir),
        _ => {}
    }
    println!(
        "torus: {} vertices, {} triangles; medians of {RUNS} runs from the page cache, \
         warm-up call untimed\n",
        doc.positions.len(),
        doc.faces.len()
    );
    let encodings = [
        (
            Format::PlyBinaryLe,
            "torus-le.ply",
            Reference::PlyRs(ply_rs_bw::ply::Encoding::BinaryLittleEndian),
        ),
        (
            Format::PlyBinaryBe,
            "torus-be.ply",
            Reference::PlyRs(ply_rs_bw::ply::Encoding::BinaryBigEndian),
        ),
        (
            Format::PlyAscii,
            "torus-ascii.ply",
            Reference::PlyRs(ply_rs_bw::ply::Encoding::Ascii),
        ),
        (Format::Obj, "torus.obj", Reference::Tobj),
        (Format::Off, "torus.off", Reference::Python("off")),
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
    for ((format, name, reference), n) in encodings.into_iter().zip(sizes) {
        let path = dir.join(name);
        let write = both(|| {
            std::hint::black_box(io::to_bytes(&doc, format).unwrap());
        });
        let raw = both(|| {
            std::hint::black_box(std::fs::read(&path).unwrap());
        });
        let read = both(|| {
            let d = read_mapped(&path);
            assert_eq!(d.faces.len(), doc.faces.len());
        });
        let mut mesh_faces = 0;
        let to_mesh = both(|| {
            let d = read_mapped(&path);
            let mesh = Mesh::from_faces(d.positions, &d.faces).unwrap();
            mesh_faces = mesh.n_faces();
        });
        let (read_peer, write_peer) = match reference {
            Reference::PlyRs(e) => (
                Some(("ply-rs-bw", median(Memory::Warm, || ply_rs_read(&path)))),
                Some(("ply-rs-bw", ply_rs_write(&path, e))),
            ),
            Reference::Tobj => {
                let options = tobj::LoadOptions {
                    triangulate: false,
                    single_index: false,
                    ..Default::default()
                };
                let tobj_read = median(Memory::Warm, || {
                    let _ = std::hint::black_box(tobj::load_obj(&path, &options).unwrap());
                });
                (Some(("tobj", tobj_read)), None)
            }
            Reference::Python(encoding) => {
                let peers = python_peers(&path, encoding);
                let fastest = |op: &str| peers.iter().find(|p| p.1 == op).map(|p| (p.0, p.2));
                (fastest("read"), fastest("write"))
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
            peer: read_peer,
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
        mesh_reads.push((label, mesh_faces, to_mesh, path));
    }
    print(&rows);
    println!(
        "\nReading into a mesh, per CPU-second, fresh / warm memory: chimesh's and OpenMesh's \
         half-edge structures, MeshLab's face-vertex mesh (peers: medians of {EXTERNAL_RUNS} \
         runs in their own process)"
    );
    if peers.is_empty() {
        println!("  (OpenMesh and pymeshlab not found: see tools/bench-io/run)");
    }
    for (label, faces, t, path) in mesh_reads {
        print_mesh_reads(label, faces, t, &peers, &path);
    }
    stl_bench(&doc, &dir);
    convert_bench(&doc, &dir);
}

/// CPU time (user + system) of the children waited for so far.
fn children_cpu_time() -> Duration {
    // SAFETY: getrusage writes one rusage through a valid pointer.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut u) };
    let tv = |t: libc::timeval| Duration::new(t.tv_sec as u64, t.tv_usec as u32 * 1000);
    tv(u.ru_utime) + tv(u.ru_stime)
}

/// `chimesh convert torus-binary.stl torus.ply` as a user runs it, median
/// CPU time of RUNS processes after an untimed one, against the Python
/// peers' load + export of the same file (timed inside their process: the
/// interpreter's start and imports are not counted, which favours them).
fn convert_bench(doc: &Document, dir: &Path) {
    let Ok(chimesh) = std::env::var("BENCH_IO_CHIMESH") else {
        println!("\n(convert: BENCH_IO_CHIMESH not set: see tools/bench-io/run)");
        return;
    };
    let stl_path = dir.join("torus-binary.stl");
    if !stl_path.exists() {
        let (positions, triangles) = stl_input(doc);
        let bytes = stl::write_binary(&StlMesh::new(&positions, &triangles)).unwrap();
        std::fs::write(&stl_path, bytes).unwrap();
    }
    let ply_path = dir.join("torus-converted.ply");
    let run = || {
        let c = children_cpu_time();
        let status = std::process::Command::new(&chimesh)
            .arg("convert")
            .arg(&stl_path)
            .arg(&ply_path)
            .stderr(std::process::Stdio::null())
            .status()
            .unwrap();
        assert!(status.success(), "chimesh convert failed");
        children_cpu_time() - c
    };
    run();
    let mut times: Vec<Duration> = (0..RUNS).map(|_| run()).collect();
    times.sort();
    let ours = Timing {
        cpu: times[RUNS / 2],
    };
    let peers = python_peers(&stl_path, "convert");
    let n = std::fs::metadata(&stl_path).unwrap().len() as usize;
    println!(
        "\nconvert torus-binary.stl torus.ply end to end ({:.0} MB, {} triangles): chimesh as a \
         process (start, read, weld, write), CPU-seconds, median of {RUNS}; peers load + export \
         in their own process\n",
        n as f64 / 1e6,
        doc.faces.len()
    );
    println!("  chimesh convert  {:>8.3} s", ours.cpu.as_secs_f64());
    for (lib, _, t) in peers.iter().filter(|p| p.1 == "convert") {
        println!(
            "  {lib:<16} {:>8.3} s   {:.1}x chimesh's time",
            t.cpu.as_secs_f64(),
            t.cpu.as_secs_f64() / ours.cpu.as_secs_f64()
        );
    }
    if let Some((lib, _, t)) = peers.iter().find(|p| p.1 == "convert") {
        let ratio = t.cpu.as_secs_f64() / ours.cpu.as_secs_f64();
        println!("  ratio to the fastest peer ({lib}): {ratio:.1}x (goal: 10x)");
    }
}

/// The torus as STL's shared-vertex input: f32 positions, triangles.
fn stl_input(doc: &Document) -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
    let positions = doc
        .positions
        .iter()
        .map(|p| p.as_vec3().to_array())
        .collect();
    let triangles = doc.faces.iter().map(|f| [f[0], f[1], f[2]]).collect();
    (positions, triangles)
}

/// STL binary and ASCII through `chimesh::io::stl` directly (read, read and
/// weld, write), beside the Python peers of `python_peers.py` when tools/.venv
/// exists. Peers are timed in their own process, warm, as CPU time.
fn stl_bench(doc: &Document, dir: &Path) {
    let (positions, triangles) = stl_input(doc);
    let mesh = StlMesh::new(&positions, &triangles);
    let files = [
        (
            "binary",
            "torus-binary.stl",
            stl::write_binary(&mesh).unwrap(),
        ),
        ("ascii", "torus-ascii.stl", stl::write_ascii(&mesh).unwrap()),
    ];
    for (_, name, bytes) in &files {
        let mut f = std::fs::File::create(dir.join(name)).unwrap();
        std::io::Write::write_all(&mut f, bytes).unwrap();
        f.sync_all().unwrap();
    }
    // What the binary does: large files mapped.
    let options = ReadOptions::default().mmap(true);
    let mut rows = Vec::new();
    for (label, name, bytes) in &files {
        let path = dir.join(name);
        let peers = python_peers(&path, label);
        let peer = |op: &str| peers.iter().find(|p| p.1 == op).map(|p| (p.0, p.2));
        let read = both(|| {
            let d = stl::read(bytes, name, &options).unwrap();
            assert_eq!(d.facet_count(), triangles.len());
        });
        let weld = both(|| {
            let d = stl::read(bytes, name, &options).unwrap();
            let w = stl::weld(&d.corners).unwrap();
            assert_eq!(w.positions.len(), positions.len());
        });
        let write = both(|| {
            let out = match *label {
                "binary" => stl::write_binary(&mesh),
                _ => stl::write_ascii(&mesh),
            };
            std::hint::black_box(out.unwrap());
        });
        let n = bytes.len();
        let row = |what: String, ours, peer| Row {
            what,
            bytes: n,
            ours,
            peer,
        };
        rows.push(row(
            format!("stl {label}: read -> soup"),
            read,
            peer("read-soup"),
        ));
        rows.push(row(
            format!("stl {label}: read + weld"),
            weld,
            peer("read-weld"),
        ));
        rows.push(row(
            format!("stl {label}: write (to memory)"),
            write,
            peer("write"),
        ));
    }
    println!("\nSTL (chimesh::io::stl; peers' best of their libraries for each operation):\n");
    print(&rows);
}

/// What a format's read and write are compared with.
#[derive(Clone, Copy)]
enum Reference {
    PlyRs(ply_rs_bw::ply::Encoding),
    Tobj,
    /// The Python peers of `python_peers.py` for this encoding.
    Python(&'static str),
}

/// (library, operation, CPU time) per operation the Python peers time on
/// `path` (STL: `read-soup`, `read-weld`, `write`; OFF: `read`, `write`),
/// fastest peer first; empty without tools/.venv.
fn python_peers(path: &Path, encoding: &str) -> Vec<(&'static str, String, Timing)> {
    let Ok(python) = std::env::var("BENCH_IO_PYTHON") else {
        return Vec::new();
    };
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("python_peers.py");
    let out = std::process::Command::new(python)
        .arg(script)
        .arg(path)
        .arg(encoding)
        .output();
    let Ok(out) = out else {
        return Vec::new();
    };
    if !out.status.success() {
        eprintln!(
            "python_peers.py failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let mut found: Vec<(&'static str, String, Timing)> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| {
            let mut w = line.split_whitespace();
            let (lib, op, secs) = (w.next()?, w.next()?, w.next()?.parse::<f64>().ok()?);
            let lib: &'static str = match lib {
                "numpy-stl" => "numpy-stl",
                "trimesh" => "trimesh",
                "meshio" => "meshio",
                _ => return None,
            };
            let cpu = Duration::from_secs_f64(secs);
            Some((lib, op.to_string(), Timing { cpu }))
        })
        .collect();
    found.sort_by_key(|p| p.2.cpu);
    for (lib, op, t) in &found {
        println!(
            "  peer {lib:<10} {encoding:<6} {op:<10} {:>8.1} ms",
            t.cpu.as_secs_f64() * 1e3
        );
    }
    found
}
