//! `chimesh mesh`: mesh a domain, print the quality summary, write the step
//! log and output files.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::front::{self, Domain, MeshOptions, MeshOutput, QualityReport, StepKind};
use chimesh::io::{self, Format};
use chimesh::render::{self, PlanarStyle};

use super::{CliError, MemoryBudget, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A built-in domain (square, lshape, annulus, key), a Triangle .poly
    /// file (any planar straight-line graph: segments, holes, regions; 0
    /// vertices: they are read from the .node file of the same name) or a
    /// .node file (a point set: its convex hull is meshed).
    #[arg(default_value = "square")]
    pub domain: String,
    /// Target edge length.
    #[arg(long, default_value_t = 0.05)]
    pub h: f64,
    /// Laplacian smoothing passes (never inverting, never lowering a star's worst angle).
    #[arg(long, default_value_t = 0)]
    pub smooth: u32,
    /// Output files; the format follows the extension (.ply, .obj, .svg, or
    /// Triangle's .ele (with its .node), .node, .poly, .edge, .neigh).
    #[arg(short = 'o', long = "output")]
    pub outputs: Vec<PathBuf>,
    /// Vertex and face ids in SVG output (small meshes only).
    #[arg(long)]
    pub label: bool,
    /// Write numbered SVG frames of the advancing front and an index.html into DIR.
    #[arg(long, value_name = "DIR")]
    pub frames: Option<PathBuf>,
    /// With --frames: one frame every K steps (plus the first and the last).
    #[arg(long, value_name = "K", default_value_t = 1, requires = "frames")]
    pub every: usize,
    /// Write the step log (kind, ΔV, ΔE, ΔF, counts) as JSON lines.
    #[arg(long)]
    pub steps: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
    /// Check the Euler identity after every step (slow: O(front) per step).
    #[arg(long)]
    pub audit: bool,
    /// Keep the front's own triangles: no cleanup flips or point insertions
    /// around thin triangles after the front closes (implied by --frames, which replays
    /// the front's steps).
    #[arg(long)]
    pub no_cleanup: bool,
    /// Memory the job may use: `auto` (what this machine has available:
    /// MemAvailable, the cgroup limit, ulimit -v) or a byte count such as
    /// 4G. A job whose estimate exceeds it is refused before it starts.
    #[arg(long, value_name = "BYTES|auto", default_value = "auto", value_parser = super::parse_memory_budget)]
    pub max_memory: MemoryBudget,
    /// Refuse duplicate vertices, crossing or overlapping segments instead
    /// of merging or splitting them with a warning.
    #[arg(long)]
    pub strict: bool,
    /// Mesh the convex hull of the input, its segments kept inside (Triangle's -c).
    #[arg(long)]
    pub convex_hull: bool,
    /// Largest triangle area anywhere (regions of a .poly may ask for less).
    #[arg(long, value_name = "A")]
    pub max_area: Option<f64>,
    /// Gradation: sizes grow away from small features (and from finer
    /// regions and background sizes) by at most G − 1 per unit of
    /// distance. 1: no local-feature-size grading.
    #[arg(long, value_name = "G", default_value_t = chimesh::front::sizing::DEFAULT_GRADE)]
    pub grade: f64,
    /// A background size field: a Triangle .node/.ele pair (name either)
    /// whose first vertex attribute is the target edge length, or a
    /// triangle mesh in the plane z = 0 (PLY, OBJ, …) with the vertex
    /// property `size` (OBJ: `v x y z size`); linear inside its triangles,
    /// h outside; the smallest of it, h, the area limits and the graded
    /// feature size wins.
    #[arg(long, value_name = "BG")]
    pub size: Option<PathBuf>,
    /// Smallest angle to aim for, in degrees (Triangle's -q): the front's
    /// acceptance and the cleanup target it; at most 34. Where the input
    /// has a smaller corner, no angle is made below that corner's.
    #[arg(long, value_name = "DEG", default_value_t = front::THIN_DEGREES)]
    pub min_angle: f64,
    /// Mesh in N parts on N threads (the domain cut by straight lines
    /// balanced by area, the parts merged; the cuts do not show). The
    /// output is the same on every run for a given N; a domain too small
    /// to cut is meshed whole (`"parts": 1` in --json). Implies the PSLG
    /// route for built-in domains.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: u32,
}

/// The mesher's options from `args` (both routes, plain and PSLG), with
/// the memory budget the caller settled.
fn mesh_options(args: &Args, memory_budget: Option<u64>) -> Result<MeshOptions, CliError> {
    let framed = args.frames.is_some();
    Ok(MeshOptions::new(args.h)
        .memory_budget(memory_budget)
        .smooth(args.smooth)
        .audit(args.audit)
        .record_steps(args.steps.is_some() || framed)
        .cleanup(!(args.no_cleanup || framed))
        .sizing(sizing(args)?)
        .min_angle(args.min_angle)
        .threads(args.threads as usize))
}

/// The size field options of `args`, the background read.
fn sizing(args: &Args) -> Result<front::Sizing, CliError> {
    if !(args.grade.is_finite() && args.grade >= 1.0) {
        return Err(CliError::Message {
            message: format!("--grade must be a number ≥ 1, got {}", args.grade),
            code: 2,
        });
    }
    let background = match &args.size {
        Some(path) => Some(std::sync::Arc::new(front::read_background(path).map_err(
            |e| CliError::Message {
                message: e.to_string(),
                code: 2,
            },
        )?)),
        None => None,
    };
    Ok(front::Sizing {
        grade: args.grade,
        background,
    })
}

/// Whether the domain argument names a file rather than a built-in domain.
fn is_file(spec: &str) -> bool {
    Domain::builtin(spec, 1.0).is_err()
        && (spec.ends_with(".poly")
            || spec.ends_with(".node")
            || std::path::Path::new(spec).exists())
}

/// Progress bars only for runs this large, and only on a terminal.
const PROGRESS_MIN_TRIANGLES: f64 = 1e6;

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let formats = output_formats(&args.outputs)?;
    if args.frames.is_some() && args.smooth > 0 {
        return Err(CliError::Message {
            message: "--frames shows the front as it advanced; it cannot be combined with --smooth, which moves vertices afterwards".into(),
            code: 2,
        });
    }
    let budget = args.max_memory.resolve();
    let wants_pslg = is_file(&args.domain)
        || args.strict
        || args.convex_hull
        || args.max_area.is_some()
        || args.threads > 1
        || formats.iter().any(|f| matches!(f, Output::Triangle(_)));
    if wants_pslg {
        return run_pslg(&args, &formats, budget.as_ref());
    }
    let domain = Domain::from_spec(&args.domain, args.h).map_err(|e| CliError::Message {
        message: e.to_string(),
        code: 2,
    })?;
    let opts = mesh_options(&args, budget.as_ref().map(|b| b.0))?;
    let out = mesh_with_progress(&domain, &opts).map_err(|e| match (e, &budget) {
        (MeshMessage::OverMemory { triangles, needed }, Some((bytes, source))) => {
            CliError::Message {
                message: super::over_memory(
                    &format!("h = {} ({triangles:.3e} triangles)", front::num(args.h)),
                    needed,
                    *bytes,
                    source,
                ),
                code: 2,
            }
        }
        (MeshMessage::OverMemory { .. }, None) => CliError::Message {
            message: "internal error: a memory refusal without a budget".into(),
            code: 1,
        },
        (MeshMessage::Other(e), _) => e,
    })?;
    if let Some(path) = &args.steps {
        io::write_atomic(path, &steps_jsonl(&out))?;
    }
    write_outputs(&args, &out, &formats, || io::Document::from_mesh(&out.mesh))?;
    if let Some(dir) = &args.frames {
        write_frames(dir, &out, args.every)?;
    }
    let text = if args.json {
        pretty(&summary_json(&args, &out))
    } else {
        summary_text(&args, &out)
    };
    let mut stdout = Stdout::lock();
    stdout.write_str(&text)?;
    stdout.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// A mesher failure as the binary reports it; a memory refusal is
/// worded by the caller, which knows where the budget came from.
enum MeshMessage {
    OverMemory { triangles: f64, needed: f64 },
    Other(CliError),
}

fn mesh_with_progress(domain: &Domain, opts: &MeshOptions) -> Result<MeshOutput, MeshMessage> {
    let estimate = front::estimate_triangles(domain, opts.edge_length());
    let bar = (estimate > PROGRESS_MIN_TRIANGLES && std::io::stderr().is_terminal()).then(|| {
        let bar = indicatif::ProgressBar::new(estimate as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} meshing {pos}/{len} triangles ({per_sec}, eta {eta})",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let mut tick = |n: usize| {
        if let Some(b) = &bar {
            b.set_position(n as u64);
        }
    };
    let result = front::mesh_polygon_with_progress(domain, opts, &mut tick);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    result.map_err(|e| match e {
        front::MeshError::OverMemory {
            triangles, needed, ..
        } => MeshMessage::OverMemory { triangles, needed },
        // Bad input is exit 2; a mesher that could not finish is a problem found.
        e => MeshMessage::Other(CliError::Message {
            message: e.to_string(),
            code: if e.is_bad_input() { 2 } else { 1 },
        }),
    })
}

/// A mesh file, or a picture.
enum Output {
    Mesh(Format),
    Svg,
    /// One of Triangle's files, by extension.
    Triangle(&'static str),
}

const TRIANGLE_EXTENSIONS: [&str; 5] = ["node", "ele", "poly", "edge", "neigh"];

/// A planar straight-line graph (a file, or a built-in domain as one)
/// through `front::mesh_pslg`: warnings on stderr, Triangle outputs.
fn run_pslg(
    args: &Args,
    formats: &[Output],
    budget: Option<&(u64, String)>,
) -> Result<ExitCode, CliError> {
    let bad = |message: String| CliError::Message { message, code: 2 };
    let (pslg, kind) = if is_file(&args.domain) {
        front::Pslg::read(std::path::Path::new(&args.domain)).map_err(|e| bad(e.to_string()))?
    } else {
        let d = Domain::from_spec(&args.domain, args.h).map_err(|e| bad(e.to_string()))?;
        (front::Pslg::from_domain(&d), front::PslgKind::Poly)
    };
    let mut opts = front::PslgOptions::new(args.h);
    opts.mesh = mesh_options(args, budget.map(|b| b.0))?;
    opts.strict = args.strict;
    opts.convex_hull = args.convex_hull || kind == front::PslgKind::PointSet;
    opts.max_area = args.max_area;
    let res = front::mesh_pslg(&pslg, &opts).map_err(|e| match (&e, budget) {
        (
            front::PslgError::Mesh(front::MeshError::OverMemory {
                triangles, needed, ..
            }),
            Some((bytes, source)),
        ) => bad(super::over_memory(
            &format!("h = {} ({triangles:.3e} triangles)", front::num(args.h)),
            *needed,
            *bytes,
            source,
        )),
        _ => CliError::Message {
            message: e.to_string(),
            code: if e.is_bad_input() { 2 } else { 1 },
        },
    })?;
    for w in &res.warnings {
        super::output::warn(w);
    }
    if let Some(path) = &args.steps {
        io::write_atomic(path, &steps_jsonl(&res.out))?;
    }
    let files = front::TriangleFiles::new(&res, pslg.base);
    write_outputs(args, &res.out, formats, || {
        chimesh::pslg_document(&res.out.mesh, &files)
    })?;
    for (path, format) in args.outputs.iter().zip(formats) {
        if let Output::Triangle(ext) = format {
            write_triangle(path, ext, &files)?;
        }
    }
    if let Some(dir) = &args.frames {
        write_frames(dir, &res.out, args.every)?;
    }
    let text = if args.json {
        let mut json = summary_json(args, &res.out);
        if args.threads > 1 {
            json["threads"] = args.threads.into();
            json["parts"] = res.parts.into();
        }
        pretty(&json)
    } else {
        summary_text(args, &res.out)
    };
    let mut stdout = Stdout::lock();
    stdout.write_str(&text)?;
    stdout.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// `out.ele` brings its `out.node` (Triangle writes both); the others are one file.
fn write_triangle(
    path: &std::path::Path,
    ext: &str,
    files: &front::TriangleFiles,
) -> Result<(), CliError> {
    let text = match ext {
        "ele" => {
            io::write_atomic(&path.with_extension("node"), files.node().as_bytes())?;
            files.ele()
        }
        "node" => files.node(),
        "poly" => files.poly(),
        "edge" => files.edge(),
        _ => files.neigh(),
    };
    io::write_atomic(path, text.as_bytes())?;
    Ok(())
}

/// Every output's format, checked before any work is done.
fn output_formats(outputs: &[PathBuf]) -> Result<Vec<Output>, CliError> {
    outputs
        .iter()
        .map(|p| {
            let is_svg = p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"));
            if is_svg {
                return Ok(Output::Svg);
            }
            let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            if let Some(t) = TRIANGLE_EXTENSIONS.iter().find(|t| ext.eq_ignore_ascii_case(t)) {
                return Ok(Output::Triangle(t));
            }
            Format::from_path(p)
                .map(Output::Mesh)
                .ok_or_else(|| CliError::Message {
                    message: format!(
                        "{}: cannot tell the output format: use a .ply, .obj, .off, .stl, .svg, .ele, .node, .poly, .edge or .neigh name",
                        p.display()
                    ),
                    code: 2,
                })
        })
        .collect()
}

fn write_outputs(
    args: &Args,
    out: &MeshOutput,
    formats: &[Output],
    document: impl Fn() -> io::Document,
) -> Result<(), CliError> {
    // Built on first use: a run with only pictures (or none) never needs it.
    let mut doc = None;
    for (path, format) in args.outputs.iter().zip(formats) {
        match format {
            Output::Mesh(f) => {
                let doc = doc.get_or_insert_with(&document);
                super::write_report(path, &io::write(path, doc, *f)?);
            }
            Output::Svg => {
                let style = PlanarStyle {
                    labels: args.label,
                    title: Some(format!("{} (h = {})", args.domain, front::num(args.h))),
                    ..PlanarStyle::default()
                };
                io::write_atomic(path, render::planar_svg(&out.mesh, &style).as_bytes())?;
            }
            // Written by the caller, which has the PSLG's regions and numbering.
            Output::Triangle(_) => {}
        }
    }
    Ok(())
}

/// The frames are replayed from the final mesh and the step log: the
/// mesher numbers the discretized boundary first, loop by loop.
fn write_frames(dir: &std::path::Path, out: &MeshOutput, every: usize) -> Result<(), CliError> {
    let frame_error = |e: render::FrameError| CliError::Message {
        message: format!("{}: {e}", dir.display()),
        code: 2,
    };
    let boundary = out.boundary_vertex_ids();
    let steps: Vec<(StepKind, usize)> = out.steps.iter().map(|s| (s.kind, s.f as usize)).collect();
    let replay = render::replay_frames(&out.mesh, &boundary, &steps, every).map_err(frame_error)?;
    std::fs::create_dir_all(dir).map_err(|e| CliError::Message {
        message: format!("{}: cannot create the frames directory: {e}", dir.display()),
        code: 2,
    })?;
    let n = replay.len();
    for frame in replay {
        let frame = frame.map_err(frame_error)?;
        io::write_atomic(&dir.join(&frame.file_name), frame.svg.as_bytes())?;
    }
    io::write_atomic(
        &dir.join("index.html"),
        render::frames_index_html(n).as_bytes(),
    )?;
    Ok(())
}

fn steps_jsonl(out: &MeshOutput) -> Vec<u8> {
    let mut buf = Vec::with_capacity(out.steps.len() * 64);
    for (i, s) in out.steps.iter().enumerate() {
        let line = serde_json::json!({
            "step": i + 1, "kind": s.kind.name(), "dv": s.dv, "de": s.de, "df": s.df,
            "v": s.v, "e": s.e, "f": s.f, "chi": s.v as i64 - s.e as i64 + s.f as i64,
        });
        buf.extend_from_slice(line.to_string().as_bytes());
        buf.push(b'\n');
    }
    buf
}

fn summary_json(args: &Args, out: &MeshOutput) -> serde_json::Value {
    serde_json::json!({
        "domain": args.domain,
        "h": args.h,
        "min_angle_target": args.min_angle,
        "smooth": args.smooth,
        "steps": out.counts,
        "quality": out.quality,
        "quality_before_smoothing": out.quality_raw,
        "smoothing_moves": out.smoothing_moves,
        "cleanup_flips": out.cleanup_flips,
        "cleanup_insertions": out.cleanup_insertions,
        "min_angle_histogram": out.quality.min_angle_histogram,
        "grade": args.grade,
        "size_field": {
            "min": out.sizes.min,
            "max": out.sizes.max,
            "edge_over_target": {
                "mean": out.sizes.ratio_mean,
                "p5": out.sizes.ratio_p5,
                "p95": out.sizes.ratio_p95,
            },
        },
        "mesh_diameter": chimesh::mesh_diameter(&out.mesh),
    })
}

fn pretty(v: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(v).unwrap_or_default();
    s.push('\n');
    s
}

fn quality_lines(q: &QualityReport) -> String {
    format!(
        "angles     min {:.2}°, max {:.2}°, triangles with an angle < 30°: {:.3}%\n\
         q          mean {:.4}, min {:.4}\n\
         edge/h     mean {:.3}, p5 {:.3}, p95 {:.3}\n",
        q.min_angle,
        q.max_angle,
        100.0 * q.below_30,
        q.mean_q,
        q.min_q,
        q.edge_mean,
        q.edge_p5,
        q.edge_p95
    )
}

fn summary_text(args: &Args, out: &MeshOutput) -> String {
    let q = &out.quality;
    let c = &out.counts;
    let mut s = format!(
        "domain     {} (h = {})\n\
         triangles  {}, vertices {}, χ = {}\n\
         steps      close {}, advance-two {}, advance-one {}, split {}, merge {}, finish {}\n",
        args.domain,
        front::num(args.h),
        q.triangles,
        q.vertices,
        q.euler_characteristic,
        c.close,
        c.advance_two,
        c.advance_one,
        c.split,
        c.merge,
        c.finish
    );
    s.push_str(&format!(
        "cleanup    {} flips, {} point insertions around triangles below {}°\n",
        out.cleanup_flips,
        out.cleanup_insertions,
        front::num(args.min_angle)
    ));
    if args.smooth > 0 {
        s.push_str("before smoothing:\n");
        s.push_str(&quality_lines(&out.quality_raw));
        s.push_str(&format!(
            "after {} smoothing passes ({} moves):\n",
            args.smooth, out.smoothing_moves
        ));
    }
    s.push_str(&quality_lines(q));
    let z = &out.sizes;
    // A graded field only: a uniform one is h, and edge/h says it all.
    if z.min < z.max {
        s.push_str(&format!(
            "size       field {}–{}, edge/target mean {:.3}, p5 {:.3}, p95 {:.3}\n",
            front::num(z.min),
            front::num(z.max),
            z.ratio_mean,
            z.ratio_p5,
            z.ratio_p95
        ));
    }
    s.push_str("min angle per triangle, 5° bins:\n");
    s.push_str(&out.quality.min_angle_histogram.to_text(40));
    s
}
