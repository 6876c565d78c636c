//! Meshing a domain and writing Triangle's files: a `.poly` file (segments,
//! holes, regions) meshed by the advancing front at edge length h, written
//! as `OUT.node` and `OUT.ele` (numbered as the input is) and as a PLY,
//! with the mesh's quality.
//!
//! ```sh
//! cargo run --example mesh_domain -- DOMAIN.poly H OUTDIR
//! cargo run --example mesh_domain        # a fixture at h = 0.25 into a temp dir
//! ```

use std::error::Error;
use std::path::PathBuf;

use chimesh::front::{self, Pslg, PslgKind, PslgOptions, TriangleFiles};

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args_os().skip(1);
    let input = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/fixtures/front/square_hole.poly"
        ))
    });
    let h: f64 = match args.next() {
        Some(h) => h.to_string_lossy().parse().map_err(|e| format!("h: {e}"))?,
        None => 0.25,
    };
    let scratch = tempfile::tempdir()?;
    let dir = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| scratch.path().to_path_buf());

    // The module API, for what the one-call `chimesh::mesh_file` leaves
    // out: Triangle's files need the input's numbering and regions.
    let (graph, kind) = Pslg::read(&input)?;
    let mut options = PslgOptions::new(h);
    options.convex_hull = kind == PslgKind::PointSet;
    let out = front::mesh_pslg(&graph, &options)?;
    for warning in &out.warnings {
        eprintln!("warning: {warning}");
    }
    let files = TriangleFiles::new(&out, graph.base);
    let stem = input.file_stem().unwrap_or_default();
    let base = dir.join(stem);
    std::fs::write(base.with_extension("node"), files.node())?;
    std::fs::write(base.with_extension("ele"), files.ele())?;
    chimesh::write_mesh(&out.out.mesh, base.with_extension("ply"))?;

    let q = &out.out.quality;
    let report = chimesh::topology_report(&out.out.mesh);
    println!(
        "{}: {} triangles, {} vertices, χ = {}, angles {:.1}°–{:.1}°, mean q {:.4}; wrote {}.node/.ele/.ply",
        input.display(),
        q.triangles,
        q.vertices,
        report.euler_characteristic,
        q.min_angle,
        q.max_angle,
        q.mean_q,
        base.display()
    );
    Ok(())
}
