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

fn median(mut f: impl FnMut()) -> Duration {
    let mut times: Vec<Duration> = (0..RUNS)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    times[RUNS / 2]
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
    ours: Duration,
    peer: Option<(&'static str, Duration)>,
}

fn print(rows: &[Row]) {
    println!(
        "{:<34} {:>9} {:>12} {:>18} {:>8}",
        "operation", "MB", "chimesh MB/s", "peer MB/s", "ratio"
    );
    for r in rows {
        let ours = mbps(r.bytes, r.ours);
        let (peer, ratio) = match r.peer {
            Some((name, t)) => (
                format!("{:.0} ({name})", mbps(r.bytes, t)),
                format!("{:.1}x", t.as_secs_f64() / r.ours.as_secs_f64()),
            ),
            None => ("-".into(), "-".into()),
        };
        println!(
            "{:<34} {:>9.1} {:>12.0} {:>18} {:>8}",
            r.what,
            r.bytes as f64 / 1e6,
            ours,
            peer,
            ratio
        );
    }
}

fn ply_rs_read(path: &Path) {
    let parser = ply_rs_bw::parser::Parser::<ply_rs_bw::ply::DefaultElement>::new();
    let mut f = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let ply = parser.read_ply(&mut f).unwrap();
    assert!(ply.payload["face"].len() > 0);
}

fn ply_rs_write(path: &Path, encoding: ply_rs_bw::ply::Encoding) -> Duration {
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

/// `bench-io --probe FILE N`: reads FILE N times (for a profiler).
fn probe(path: &Path, n: usize) {
    for _ in 0..n {
        let t = Instant::now();
        let d = io::read(path).unwrap();
        let bytes = std::fs::metadata(path).unwrap().len() as usize;
        println!(
            "{} faces, {:.0} MB/s",
            d.faces.len(),
            mbps(bytes, t.elapsed())
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() == 4 && args[1] == "--probe" {
        return probe(Path::new(&args[2]), args[3].parse().unwrap());
    }
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "bench-out".into()),
    );
    std::fs::create_dir_all(&dir).unwrap();
    let doc = torus(1000, 1000);
    println!(
        "torus: {} vertices, {} triangles; medians of {RUNS} runs from the page cache\n",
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
    for (format, name, ply_rs_encoding) in encodings {
        let path = dir.join(name);
        let (bytes, _) = io::to_bytes(&doc, format).unwrap();
        std::fs::write(&path, &bytes).unwrap();
        let n = bytes.len();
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
        println!(
            "{label}: {:.1} M faces/s into the half-edge mesh",
            mesh_faces as f64 / 1e6 / to_mesh.as_secs_f64()
        );
    }
    println!();
    print(&rows);
}
