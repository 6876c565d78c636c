use std::path::{Path, PathBuf};
use std::process::ExitCode;

use chimesh::io::{self, Document, Format};
use chimesh::render::{
    gluing_svg, polygon_gluing_svg, view3d_svg, GluingDiagram, PlanarStyle, PolygonDiagram,
    PolygonSide, ViewStyle,
};
use chimesh::surface::{self, Surface, SurfaceKind, SurfaceOptions, Word, WordSurface, DEFAULT_H};
use std::collections::BTreeMap;

use super::{CliError, MemoryBudget, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// disk, cylinder, mobius, torus, klein, rp2, sphere, genus-G,
    /// crosscaps-K, or `connected-sum X Y` (X, Y kinds, presets or words).
    /// Omit it with --word.
    pub kind: Option<String>,
    /// The two summands of `connected-sum`.
    pub operands: Vec<String>,
    /// A polygon word: `abAB`, `a b a^-1 b^-1`, `aaa` (lowercase forward,
    /// uppercase, `'` or `^-1` inverse; a letter once is a free side).
    #[arg(long, conflicts_with = "kind")]
    pub word: Option<String>,
    /// Cut this many boundary circles out (words and presets; a kind with
    /// --boundary is glued from its word).
    #[arg(long, default_value_t = 0)]
    pub boundary: usize,
    /// Target edge length on the unit square (the square gets ceil(1/h) segments per side).
    #[arg(long, default_value_t = DEFAULT_H)]
    pub h: f64,
    /// Keep the square's own coordinates (z = 0) instead of embedding in R³.
    #[arg(long)]
    pub flat: bool,
    /// Output files by extension: .ply (binary), .obj, or .svg (a 3D view;
    /// with --flat, the gluing diagram of the meshed square or polygon).
    #[arg(short = 'o', long = "output")]
    pub outputs: Vec<PathBuf>,
    /// Memory the job may use: `auto` (what this machine has available) or
    /// a byte count such as 4G; a larger estimate is refused before meshing.
    #[arg(long, value_name = "BYTES|auto", default_value = "auto", value_parser = super::parse_memory_budget)]
    pub max_memory: MemoryBudget,
}

/// What one `-o` path gets.
#[derive(Clone, Copy)]
enum Output {
    Mesh(Format),
    Svg,
}

fn refuse(message: String) -> CliError {
    CliError::Message { message, code: 2 }
}

fn output_kind(path: &Path) -> Result<Output, CliError> {
    let svg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    if svg {
        return Ok(Output::Svg);
    }
    Format::from_path(path).map(Output::Mesh).ok_or_else(|| {
        refuse(format!(
            "{}: cannot tell the output format: use a .ply, .obj, .off, .stl or .svg name",
            path.display()
        ))
    })
}

/// What the arguments ask for: one of the seven kinds, or a word.
enum Request {
    Kind(SurfaceKind),
    Word(Word),
}

fn request(args: &Args) -> Result<Request, CliError> {
    let word_error = |e: surface::WordError| match e {
        surface::WordError::BadPreset(_) => refuse(format!("{e} (--word W)")),
        _ => refuse(e.to_string()),
    };
    let word = match (&args.word, args.kind.as_deref()) {
        (Some(w), _) => Word::parse(w).map_err(word_error)?,
        (None, Some("connected-sum")) => Word::connected_sum(&args.operands).map_err(word_error)?,
        (None, Some(spec)) => {
            if let (Ok(kind), 0) = (spec.parse::<SurfaceKind>(), args.boundary) {
                return no_operands(args).map(|()| Request::Kind(kind));
            }
            no_operands(args)?;
            Word::preset(spec).map_err(word_error)?
        }
        (None, None) => {
            return Err(refuse(
                "name a surface (torus, genus-2, connected-sum X Y, …) or give --word".into(),
            ))
        }
    };
    word.with_boundary(args.boundary)
        .map(Request::Word)
        .map_err(word_error)
}

/// The library's errors name no flag; the one about h is about `--h` here.
fn surface_error(e: surface::SurfaceError) -> CliError {
    match e {
        surface::SurfaceError::InvalidH { .. } => refuse(format!("--{e}")),
        _ => refuse(e.to_string()),
    }
}

fn no_operands(args: &Args) -> Result<(), CliError> {
    match args.operands.first() {
        Some(extra) => Err(refuse(format!(
            "unexpected argument `{extra}`: only connected-sum takes two surfaces"
        ))),
        None => Ok(()),
    }
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let request = request(&args)?;
    // Refuse an unwritable format before doing any work.
    let outputs = args
        .outputs
        .iter()
        .map(|path| output_kind(path).map(|o| (path, o)))
        .collect::<Result<Vec<_>, _>>()?;
    let kind = match request {
        Request::Kind(kind) => kind,
        Request::Word(word) => return run_word(&args, &word, &outputs),
    };
    if let Some(estimate) = surface::estimate_job(args.h) {
        let what = format!("h = {} ({:.3e} triangles)", args.h, estimate.triangles);
        args.max_memory.check(&what, estimate.bytes)?;
    }
    let built = surface::build(kind, &SurfaceOptions::default().h(args.h).flat(args.flat))
        .map_err(surface_error)?;
    let mut out = Stdout::lock();
    print_summary(&mut out, &built, args.h)?;
    let mut doc = Document::from_mesh(&built.mesh);
    doc.comments.push(format!(
        "chimesh surface {kind} --h {}{}: {} segments per side",
        args.h,
        if args.flat { " --flat" } else { "" },
        built.n
    ));
    let svg = |_: ()| svg(&built, args.flat);
    write_outputs(&mut out, &outputs, &doc, svg)?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// Writes each `-o` path: the document, or the SVG `svg` draws.
fn write_outputs(
    out: &mut Stdout,
    outputs: &[(&PathBuf, Output)],
    doc: &Document,
    svg: impl Fn(()) -> Result<String, CliError>,
) -> Result<(), CliError> {
    for &(path, output) in outputs {
        match output {
            Output::Mesh(format) => super::write_report(path, &io::write(path, doc, format)?),
            Output::Svg => io::write_atomic(path, svg(())?.as_bytes())?,
        }
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}

/// `surface --word W` (and the presets): the polygon glued, flat.
fn run_word(
    args: &Args,
    word: &Word,
    outputs: &[(&PathBuf, Output)],
) -> Result<ExitCode, CliError> {
    if let Some(estimate) = surface::estimate_word_job(word, args.h) {
        let what = format!("h = {} ({:.3e} triangles)", args.h, estimate.triangles);
        args.max_memory.check(&what, estimate.bytes)?;
    }
    let built = surface::build_word(word, args.h).map_err(surface_error)?;
    let mut out = Stdout::lock();
    print_word_summary(&mut out, &built, args.h)?;
    let mut doc = Document::from_mesh(&built.mesh);
    doc.comments.push(format!(
        "chimesh surface --word \"{word}\" --h {}: {} segments per polygon side",
        args.h, built.segments
    ));
    let svg = |_: ()| word_svg(&built, args.flat);
    write_outputs(&mut out, outputs, &doc, svg)?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// The meshed polygon (with --flat) or the glued complex seen in the plane.
fn word_svg(s: &WordSurface, flat: bool) -> Result<String, CliError> {
    let style = PlanarStyle {
        title: Some(format!(
            "word {} (χ = {}), {} segments per side",
            s.word,
            s.mesh.euler_characteristic(),
            s.segments
        )),
        ..PlanarStyle::default()
    };
    if flat {
        let polygon = s.polygon_mesh().map_err(|e| refuse(e.to_string()))?;
        let diagram = word_diagram(s, style.title);
        return polygon_gluing_svg(&polygon, &diagram).map_err(|e| refuse(e.to_string()));
    }
    let view = ViewStyle {
        wireframe: true,
        title: style.title,
        ..ViewStyle::default()
    };
    Ok(view3d_svg(&s.mesh, &view))
}

/// The word's gluing diagram: each polygon side labelled by its letter
/// (glued when the letter occurs twice or more), the seam classes dotted.
fn word_diagram(s: &WordSurface, title: Option<String>) -> PolygonDiagram {
    let mut count: BTreeMap<&str, usize> = BTreeMap::new();
    for l in &s.word.letters {
        *count.entry(l.name.as_str()).or_default() += 1;
    }
    let corners = s.corners();
    let per = s.sides_per_letter.max(1) as usize;
    let sides = (0..corners.len())
        .map(|j| {
            let l = s.word.letters.get(j / per)?;
            (count[l.name.as_str()] >= 2).then(|| PolygonSide {
                letter: l.name.clone(),
                inverse: l.inverse,
            })
        })
        .collect();
    PolygonDiagram {
        corners,
        sides,
        vertex_classes: Some(
            (0..s.polygon.points.len() as u32)
                .map(|v| s.classes.class_of(v).0)
                .collect(),
        ),
        title,
        notes: vec![format!("word {}", s.word)],
    }
}

fn print_word_summary(out: &mut Stdout, s: &WordSurface, h: f64) -> Result<(), CliError> {
    let m = &s.mesh;
    writeln!(
        out,
        "word {} on a regular {}-gon: h = {h}, {} segments per polygon side ({})",
        s.word,
        s.word.letters.len() as u32 * s.sides_per_letter,
        s.segments,
        surface::default_mesher().name()
    )?;
    writeln!(
        out,
        "vertices {}  edges {}  faces {}  χ = {}  boundary loops {}  non-manifold edges {}",
        m.n_vertices(),
        m.n_edges(),
        m.n_faces(),
        m.euler_characteristic(),
        m.boundary_loops().len(),
        m.edges().filter(|&e| m.edge_face_count(e) > 2).count()
    )?;
    let c = &s.repairs;
    writeln!(
        out,
        "repairs: {} corner flips, {} chord and corner splits, {} doubled-edge splits; positions are the flat polygon's",
        c.flips, c.splits, c.fold_splits
    )?;
    Ok(())
}

/// The 3D view of the surface, or with `flat` the gluing diagram of the square.
fn svg(s: &Surface, flat: bool) -> Result<String, CliError> {
    let title = format!(
        "{} (χ = {}), h = 1/{}",
        s.kind.title(),
        s.mesh.euler_characteristic(),
        s.n
    );
    if !flat {
        let style = ViewStyle {
            wireframe: true,
            title: Some(title),
            ..ViewStyle::default()
        };
        return Ok(view3d_svg(&s.mesh, &style));
    }
    let square = s.square_mesh().map_err(|e| refuse(e.to_string()))?;
    let mut diagram = GluingDiagram::for_kind(s.kind).with_classes(s.class_labels());
    diagram.title = Some(title);
    gluing_svg(&square, &diagram).map_err(|e| refuse(e.to_string()))
}

fn print_summary(out: &mut Stdout, s: &Surface, h: f64) -> Result<(), CliError> {
    let m = &s.mesh;
    let seams = m
        .edges()
        .filter(|&e| m.edge_face_count(e) == 2 && m.is_twin_flipped(m.edge_halfedge(e)))
        .count();
    writeln!(
        out,
        "{} from the unit square: h = {h}, {} segments per side ({})",
        s.kind.title(),
        s.n,
        surface::default_mesher().name()
    )?;
    writeln!(
        out,
        "vertices {}  edges {}  faces {}  χ = {}  boundary loops {}",
        m.n_vertices(),
        m.n_edges(),
        m.n_faces(),
        m.euler_characteristic(),
        m.boundary_loops().len()
    )?;
    writeln!(
        out,
        "orientation-reversing seam edges (flipped twins): {seams}"
    )?;
    let c = &s.corners;
    if c.flips + c.splits + c.fold_splits > 0 {
        writeln!(
            out,
            "corner treatment: {} edge flips, {} corner splits, {} fold splits",
            c.flips, c.splits, c.fold_splits
        )?;
    }
    Ok(())
}
