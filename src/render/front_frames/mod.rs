//! Frames of the advancing front: the meshed part with each triangle
//! coloured by the paper's case that made it, the current front in bold,
//! the shortest front edge marked; plus which steps get a frame and an
//! `index.html` that steps through the frame files.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use super::colour::Rgb;
use super::layout::{self, Bounds, Strokes, Viewport, MARGIN};
use super::legend::{self, Column};
use super::planar::EDGE_COLOUR;
use super::svg::Svg;
use crate::front::StepKind;
use crate::{FaceList, Mesh, VertexId};

/// A case's legend text: the paper's angle ranges, and the mesher's extra
/// kinds where fronts touch.
fn case_label(case: StepKind) -> &'static str {
    match case {
        StepKind::Close => "close (angle ≤ 90°)",
        StepKind::AdvanceTwo => "advance two (90°–180°)",
        StepKind::AdvanceOne => "advance one (> 180°)",
        StepKind::Split => "split front",
        StepKind::Merge => "merge fronts",
        StepKind::Finish => "finish small front",
    }
}

fn case_colour(case: StepKind) -> Rgb {
    match case {
        StepKind::Close => Rgb(0x59, 0xa1, 0x4f),
        StepKind::AdvanceTwo => Rgb(0xf2, 0x8e, 0x2b),
        StepKind::AdvanceOne => Rgb(0xed, 0xc9, 0x48),
        StepKind::Split => Rgb(0xe1, 0x57, 0x59),
        StepKind::Merge => Rgb(0xb0, 0x7a, 0xa1),
        StepKind::Finish => Rgb(0x76, 0xb7, 0xb2),
    }
}

/// Everything a frame shows besides the mesh, as plain data.
#[derive(Clone, Debug, Default)]
pub struct FrameInfo {
    /// Steps done when the frame was taken.
    pub step: usize,
    /// Steps of the whole run, when known.
    pub total_steps: Option<usize>,
    /// The front as directed edges (the unmeshed region on their left).
    pub front: Vec<[VertexId; 2]>,
    /// The front edge the next step starts from.
    pub shortest: Option<[VertexId; 2]>,
    /// The case that created each face, indexed by face id.
    pub face_cases: Vec<StepKind>,
    /// Faces with this id or above are new since the previous frame and
    /// drawn in full colour; older ones are faded.
    pub first_new_face: usize,
    /// The region to show; fix it (e.g. to the domain's box) so frames do
    /// not jump. Defaults to the box of the mesh's vertices.
    pub bounds: Option<Bounds>,
}

/// Why frame data does not fit its mesh, or a schedule cannot be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    /// Not one step kind per face.
    #[error("the frame has {cases} face cases but the mesh has {faces} faces")]
    CaseCountMismatch {
        /// Step kinds given.
        cases: usize,
        /// Faces in the mesh.
        faces: usize,
    },
    /// A vertex id past the mesh's vertices.
    #[error("the frame's {what} refers to vertex {vertex}, but the mesh has {vertices} vertices")]
    VertexOutOfRange {
        /// Which frame data held it.
        what: &'static str,
        /// The vertex id.
        vertex: usize,
        /// How many vertices the mesh has.
        vertices: usize,
    },
    /// The frame's first new face is past the mesh's faces.
    #[error("first new face {first} is past the mesh's {faces} faces")]
    FirstNewFaceOutOfRange {
        /// The first new face.
        first: usize,
        /// Faces in the mesh.
        faces: usize,
    },
    /// The step log's face counts do not add up to the mesh's.
    #[error("step {step} leaves {faces} faces, but there were {before} before it and the mesh has {mesh_faces}")]
    BadStepLog {
        /// The step, from 0.
        step: usize,
        /// Faces the log says the step leaves.
        faces: usize,
        /// Faces before it.
        before: usize,
        /// Faces the mesh has.
        mesh_faces: usize,
    },
    /// A schedule with 0 steps between frames.
    #[error("a frame every 0 steps: frames must be at least 1 step apart")]
    ZeroInterval,
}

/// The front of a mesh whose front is its free half-edges, as directed
/// edges in [`Mesh::free_loops`] order, each running against its face side
/// (so the face is on its right). Read from the face side because a free
/// half-edge linked with the flip bit (a lone fan at a pinched vertex)
/// does not run against its twin.
pub fn front_from_free_loops(mesh: &Mesh) -> Vec<[VertexId; 2]> {
    mesh.free_loops()
        .iter()
        .flat_map(|l| {
            l.halfedges.iter().map(|&h| {
                let side = mesh.twin(h);
                [mesh.dest(side), mesh.origin(side)]
            })
        })
        .collect()
}

fn check(mesh: &Mesh, info: &FrameInfo) -> Result<(), FrameError> {
    if info.face_cases.len() != mesh.n_faces() {
        return Err(FrameError::CaseCountMismatch {
            cases: info.face_cases.len(),
            faces: mesh.n_faces(),
        });
    }
    if info.first_new_face > mesh.n_faces() {
        return Err(FrameError::FirstNewFaceOutOfRange {
            first: info.first_new_face,
            faces: mesh.n_faces(),
        });
    }
    let edges = info
        .front
        .iter()
        .map(|e| ("front", e))
        .chain(info.shortest.iter().map(|e| ("shortest edge", e)));
    for (what, e) in edges {
        if let Some(v) = e.iter().find(|v| v.index() >= mesh.n_vertices()) {
            return Err(FrameError::VertexOutOfRange {
                what,
                vertex: v.index(),
                vertices: mesh.n_vertices(),
            });
        }
    }
    Ok(())
}

const FRONT_COLOUR: Rgb = Rgb(0x1f, 0x3f, 0xbf);
const SHORTEST_COLOUR: Rgb = Rgb(0xe6, 0x00, 0x7e);
/// How much white older faces get.
const FADE: f64 = 0.6;

/// One frame of the front's evolution as SVG. One filled `<polygon>` per
/// face, in face id order.
///
/// # Errors
/// When `info` does not fit `mesh` (see [`FrameError`]).
pub fn front_frame(mesh: &Mesh, info: &FrameInfo) -> Result<String, FrameError> {
    check(mesh, info)?;
    let vp = Viewport::fit(
        info.bounds.unwrap_or_else(|| Bounds::of_mesh(mesh)),
        [MARGIN, MARGIN],
    );
    let strokes = Strokes::for_mesh(mesh, &vp);
    let width = vp.right() + 2.0 * MARGIN + legend::WIDTH;
    let height = (vp.bottom() + MARGIN).max(360.0);
    let mut svg = Svg::new(width, height);
    svg.rect([0.0, 0.0], [width, height], &[("fill", Rgb::WHITE.into())]);
    layout::draw_faces(&mut svg, mesh, &vp, (EDGE_COLOUR, strokes.edge), |f| {
        let c = case_colour(info.face_cases[f.index()]);
        if f.index() >= info.first_new_face {
            c
        } else {
            c.fade(FADE)
        }
    });
    draw_front(&mut svg, mesh, &vp, info, &strokes);
    frame_legend(&mut svg, &vp, mesh, info);
    Ok(svg.finish())
}

fn draw_front(svg: &mut Svg, mesh: &Mesh, vp: &Viewport, info: &FrameInfo, strokes: &Strokes) {
    let at = |v: VertexId| vp.map(mesh.position(v));
    svg.open_group(&[
        ("stroke", FRONT_COLOUR.into()),
        ("stroke-width", strokes.bold.into()),
        ("stroke-linecap", "round".into()),
    ]);
    for &[a, b] in &info.front {
        svg.line(at(a), at(b), &[]);
    }
    svg.close_group();
    svg.open_group(&[("fill", FRONT_COLOUR.into())]);
    for &[a, _] in &info.front {
        svg.circle(at(a), strokes.bold * 0.9, &[]);
    }
    svg.close_group();
    if let Some([a, b]) = info.shortest {
        let w = strokes.bold * 2.2;
        svg.line(
            at(a),
            at(b),
            &[
                ("stroke", SHORTEST_COLOUR.into()),
                ("stroke-width", w.into()),
                ("stroke-linecap", "round".into()),
            ],
        );
        for v in [a, b] {
            svg.circle(at(v), w, &[("fill", SHORTEST_COLOUR.into())]);
        }
    }
}

fn frame_legend(svg: &mut Svg, vp: &Viewport, mesh: &Mesh, info: &FrameInfo) {
    let mut col = Column::new(vp.right() + MARGIN, MARGIN - 10.0);
    let step = match info.total_steps {
        Some(t) => format!("step {} of {t}", info.step),
        None => format!("step {}", info.step),
    };
    col.heading(svg, 20.0, &step);
    col.line(
        svg,
        14.0,
        &format!(
            "{} triangles, {} new · χ(meshed) {}",
            mesh.n_faces(),
            mesh.n_faces() - info.first_new_face,
            meshed_euler_characteristic(mesh)
        ),
    );
    col.line(svg, 14.0, &format!("front: {} edges", info.front.len()));
    col.heading(svg, 15.0, "triangles by case");
    for case in StepKind::ALL {
        let n = info.face_cases.iter().filter(|&&c| c == case).count();
        col.swatch(
            svg,
            case_colour(case),
            &format!("{} · {n}", case_label(case)),
        );
    }
    col.gap(6.0);
    col.line(svg, 12.0, "faded: made before the previous frame");
    col.heading(svg, 15.0, "front");
    col.swatch(svg, FRONT_COLOUR, "front edges");
    if info.shortest.is_some() {
        col.swatch(svg, SHORTEST_COLOUR, "current shortest edge");
    }
}

/// χ of the faces and the vertices on them: the vertices the mesher has
/// placed but not yet used (isolated) are not part of the meshed region.
pub fn meshed_euler_characteristic(mesh: &Mesh) -> i64 {
    let used = mesh.vertices().filter(|&v| !mesh.is_isolated(v)).count() as i64;
    used - mesh.n_edges() as i64 + mesh.n_faces() as i64
}

/// When frames are taken: after 0, K, 2K, … steps, and after the last step
/// when it is not a multiple of K — ⌈steps / K⌉ + 1 frames, the last one
/// showing the final mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameSchedule {
    every: usize,
}

impl FrameSchedule {
    /// # Errors
    /// [`FrameError::ZeroInterval`] for `every == 0`.
    pub fn new(every: usize) -> Result<Self, FrameError> {
        if every == 0 {
            return Err(FrameError::ZeroInterval);
        }
        Ok(FrameSchedule { every })
    }

    /// Steps between frames.
    pub fn every(&self) -> usize {
        self.every
    }

    /// Whether the state after `steps_done` steps is a regular frame (the
    /// initial state, `steps_done == 0`, always is).
    pub fn captures_after(&self, steps_done: usize) -> bool {
        steps_done.is_multiple_of(self.every)
    }

    /// Whether a run of `total` steps needs one more frame at its end.
    pub fn needs_final(&self, total: usize) -> bool {
        !self.captures_after(total)
    }

    /// Frames a run of `total` steps gets: the first, one every [`FrameSchedule::every`] steps, and the final one.
    pub fn frame_count(&self, total: usize) -> usize {
        total.div_ceil(self.every) + 1
    }

    /// The steps-done count of every frame of a `total`-step run, in order.
    pub fn steps(&self, total: usize) -> Vec<usize> {
        let mut s: Vec<usize> = (0..=total).step_by(self.every).collect();
        if self.needs_final(total) {
            s.push(total);
        }
        s
    }
}

/// [`FrameSchedule::steps`] for `every`.
///
/// # Errors
/// [`FrameError::ZeroInterval`] for `every == 0`.
pub fn frame_steps(total: usize, every: usize) -> Result<Vec<usize>, FrameError> {
    Ok(FrameSchedule::new(every)?.steps(total))
}

/// Follows a meshing run step by step and renders its frames on a
/// [`FrameSchedule`]: the mesher reports each step's case and how many
/// faces it added; the recorder keeps the per-face cases, knows when a
/// frame is due, and which faces are new since the last frame.
#[derive(Clone, Debug)]
pub struct FrameRecorder {
    schedule: FrameSchedule,
    steps: usize,
    face_cases: Vec<StepKind>,
    last_frame: Option<usize>,
    first_new_face: usize,
    frames: usize,
    bounds: Option<Bounds>,
}

/// A rendered frame: its file name (see [`frame_file_name`]) and SVG.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    /// Its file name.
    pub file_name: String,
    /// Its SVG text.
    pub svg: String,
}

impl FrameRecorder {
    /// A recorder taking a frame every `every` steps, all frames showing
    /// `bounds` (pass the domain's box so frames do not jump).
    ///
    /// # Errors
    /// [`FrameError::ZeroInterval`] for `every == 0`.
    pub fn new(every: usize, bounds: Option<Bounds>) -> Result<Self, FrameError> {
        Ok(FrameRecorder {
            schedule: FrameSchedule::new(every)?,
            steps: 0,
            face_cases: Vec::new(),
            last_frame: None,
            first_new_face: 0,
            frames: 0,
            bounds,
        })
    }

    /// Records one step that added `faces_added` faces (with the next face ids).
    pub fn step(&mut self, case: StepKind, faces_added: usize) {
        self.steps += 1;
        self.face_cases
            .extend(std::iter::repeat_n(case, faces_added));
    }

    /// Steps recorded so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Frames rendered so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Whether the state now is a scheduled frame not yet taken (after
    /// 0, K, 2K, … steps).
    pub fn due(&self) -> bool {
        self.schedule.captures_after(self.steps) && self.last_frame != Some(self.steps)
    }

    /// Whether the run, ending now, still needs its final frame.
    pub fn final_due(&self) -> bool {
        self.last_frame != Some(self.steps)
    }

    /// Renders the current state as the next frame. `front` and `shortest`
    /// as in [`FrameInfo`]; `total_steps` when known (e.g. on the final frame).
    ///
    /// # Errors
    /// [`FrameError`] when the mesh's face count differs from the faces
    /// recorded, or the front names a vertex the mesh lacks.
    pub fn capture(
        &mut self,
        mesh: &Mesh,
        front: Vec<[VertexId; 2]>,
        shortest: Option<[VertexId; 2]>,
        total_steps: Option<usize>,
    ) -> Result<Frame, FrameError> {
        let info = FrameInfo {
            step: self.steps,
            total_steps,
            front,
            shortest,
            face_cases: std::mem::take(&mut self.face_cases),
            first_new_face: self.first_new_face,
            bounds: self.bounds,
        };
        let svg = front_frame(mesh, &info);
        self.face_cases = info.face_cases;
        let svg = svg?;
        self.last_frame = Some(self.steps);
        self.first_new_face = mesh.n_faces();
        let file_name = frame_file_name(self.frames);
        self.frames += 1;
        Ok(Frame { file_name, svg })
    }
}

/// Rebuilds the frames of a finished run from its final mesh and step log:
/// the faces are numbered in the order the steps made them, so the state
/// after any step is a prefix of the face list. The front of that state is
/// the domain boundary not yet covered plus the partial mesh's free
/// half-edges that are not domain boundary; the marked edge is the
/// shortest front edge. An iterator, so a large run never holds more than
/// one frame in memory.
pub struct FrameReplay<'a> {
    mesh: &'a Mesh,
    /// Directed domain boundary edges (interior on the left), in loop order.
    domain_edges: Vec<(u32, u32)>,
    domain: BTreeSet<(u32, u32)>,
    /// The case of every face of the final mesh.
    cases: Vec<StepKind>,
    /// Faces after each step.
    faces_after: Vec<usize>,
    frame_steps: Vec<usize>,
    next: usize,
    prev_faces: usize,
    bounds: Bounds,
}

/// Starts a replay of a run of `steps.len()` steps, step `i` having made
/// `steps[i].0` and left `steps[i].1` faces in the mesh, with a frame every
/// `every` steps. `boundary` holds the domain's loops as vertex ids, each
/// with the domain on its left (outer anticlockwise, holes clockwise).
///
/// # Errors
/// A zero interval, face counts that decrease or do not end at the mesh's
/// face count, or a boundary vertex the mesh lacks.
pub fn replay_frames<'a>(
    mesh: &'a Mesh,
    boundary: &[Vec<VertexId>],
    steps: &[(StepKind, usize)],
    every: usize,
) -> Result<FrameReplay<'a>, FrameError> {
    let schedule = FrameSchedule::new(every)?;
    let mut cases = Vec::with_capacity(mesh.n_faces());
    for (i, &(case, after)) in steps.iter().enumerate() {
        if after < cases.len() || after > mesh.n_faces() {
            return Err(FrameError::BadStepLog {
                step: i,
                faces: after,
                before: cases.len(),
                mesh_faces: mesh.n_faces(),
            });
        }
        cases.resize(after, case);
    }
    if cases.len() != mesh.n_faces() {
        return Err(FrameError::CaseCountMismatch {
            cases: cases.len(),
            faces: mesh.n_faces(),
        });
    }
    let mut domain_edges = Vec::new();
    for lp in boundary {
        if let Some(v) = lp.iter().find(|v| v.index() >= mesh.n_vertices()) {
            return Err(FrameError::VertexOutOfRange {
                what: "domain boundary",
                vertex: v.index(),
                vertices: mesh.n_vertices(),
            });
        }
        for (k, &a) in lp.iter().enumerate() {
            domain_edges.push((a.raw(), lp[(k + 1) % lp.len()].raw()));
        }
    }
    Ok(FrameReplay {
        mesh,
        domain: domain_edges.iter().copied().collect(),
        domain_edges,
        cases,
        faces_after: steps.iter().map(|s| s.1).collect(),
        frame_steps: schedule.steps(steps.len()),
        next: 0,
        prev_faces: 0,
        bounds: Bounds::of_mesh(mesh),
    })
}

impl FrameReplay<'_> {
    /// Frames this replay yields in all: ⌈steps / K⌉ + 1.
    pub fn len(&self) -> usize {
        self.frame_steps.len()
    }

    /// Whether the replay yields no frame.
    pub fn is_empty(&self) -> bool {
        self.frame_steps.is_empty()
    }

    /// The state after `step` steps: its mesh and front.
    fn state(&self, step: usize) -> (Mesh, Vec<[VertexId; 2]>) {
        let n_faces = if step == 0 {
            0
        } else {
            self.faces_after[step - 1]
        };
        let mut faces = FaceList::with_capacity(n_faces, 3 * n_faces);
        let mut buf = Vec::new();
        let mut sides = BTreeSet::new();
        for f in self.mesh.faces().take(n_faces) {
            buf.clear();
            buf.extend(self.mesh.face_vertices(f).map(|v| v.raw()));
            for k in 0..buf.len() {
                sides.insert((buf[k], buf[(k + 1) % buf.len()]));
            }
            faces.push(&buf);
        }
        // Faces come from a valid mesh over the same positions, so the
        // build cannot fail; an empty mesh stands in if it ever did.
        let partial = Mesh::from_faces(self.mesh.positions().to_vec(), &faces).unwrap_or_default();
        // The front: domain edges no face covers yet, and face sides with
        // no face behind them that are not on the domain boundary, reversed
        // so the unmeshed region is on their left.
        let uncovered = self
            .domain_edges
            .iter()
            .filter(|e| !sides.contains(e))
            .map(|&(a, b)| [a, b]);
        let mut open = Vec::new();
        for f in partial.faces() {
            for h in partial.face_halfedges(f) {
                let (a, b) = (partial.origin(h).raw(), partial.dest(h).raw());
                if !sides.contains(&(b, a)) && !self.domain.contains(&(a, b)) {
                    open.push([b, a]);
                }
            }
        }
        let front = uncovered
            .chain(open)
            .map(|[a, b]| [VertexId::new(a as usize), VertexId::new(b as usize)])
            .collect();
        (partial, front)
    }

    /// The shortest front edge, ties by vertex ids.
    fn shortest(&self, front: &[[VertexId; 2]]) -> Option<[VertexId; 2]> {
        let len = |e: &[VertexId; 2]| self.mesh.position(e[0]).distance(self.mesh.position(e[1]));
        front
            .iter()
            .copied()
            .min_by(|x, y| len(x).total_cmp(&len(y)).then(x.cmp(y)))
    }
}

impl Iterator for FrameReplay<'_> {
    type Item = Result<Frame, FrameError>;

    fn next(&mut self) -> Option<Self::Item> {
        let &step = self.frame_steps.get(self.next)?;
        let (partial, front) = self.state(step);
        let info = FrameInfo {
            step,
            total_steps: Some(self.faces_after.len()),
            shortest: self.shortest(&front),
            front,
            face_cases: self.cases[..partial.n_faces()].to_vec(),
            first_new_face: self.prev_faces.min(partial.n_faces()),
            bounds: Some(self.bounds),
        };
        self.prev_faces = partial.n_faces();
        let file_name = frame_file_name(self.next);
        self.next += 1;
        Some(front_frame(&partial, &info).map(|svg| Frame { file_name, svg }))
    }
}

/// Digits in frame file numbers; `index.html` builds the same names.
const FRAME_DIGITS: usize = 6;

/// The file name of frame `i` (from 0): `frame-000000.svg`, …
pub fn frame_file_name(i: usize) -> String {
    format!("frame-{i:0FRAME_DIGITS$}.svg")
}

/// A self-contained `index.html` (no external resources) that steps
/// through frames `0..n_frames` named by [`frame_file_name`], in the same
/// directory: buttons, a slider, ← / → / Home / End keys, space to play.
pub fn frames_index_html(n_frames: usize) -> String {
    let mut html = String::with_capacity(4096);
    html.push_str(INDEX_HEAD);
    let first = if n_frames == 0 {
        String::new()
    } else {
        frame_file_name(0)
    };
    let last = n_frames.saturating_sub(1);
    let _ = write!(
        html,
        "<div class=\"bar\">\n<button id=\"first\">⏮</button> <button id=\"prev\">◀</button> \
         <button id=\"play\">▶ play</button> <button id=\"next\">▶</button> <button id=\"last\">⏭</button>\n\
         <input id=\"slider\" type=\"range\" min=\"0\" max=\"{last}\" value=\"0\">\n\
         <span id=\"label\"></span>\n</div>\n<img id=\"frame\" src=\"{first}\" alt=\"frame\">\n\
         <script>\nconst N = {n_frames};\nconst DIGITS = {FRAME_DIGITS};\n"
    );
    html.push_str(INDEX_SCRIPT);
    html
}

const INDEX_HEAD: &str = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
<title>chimesh: advancing front</title>\n<style>\n\
body { font-family: sans-serif; margin: 1em; background: #fafafa; }\n\
.bar { margin-bottom: 0.6em; }\n#slider { width: 40em; vertical-align: middle; }\n\
#frame { max-width: 100%; max-height: 85vh; border: 1px solid #ccc; background: #fff; }\n\
button { font-size: 1.1em; }\n</style>\n</head>\n<body>\n";

const INDEX_SCRIPT: &str = r#"let i = 0;
let timer = null;
const img = document.getElementById("frame");
const slider = document.getElementById("slider");
const label = document.getElementById("label");
function name(k) { return "frame-" + String(k).padStart(DIGITS, "0") + ".svg"; }
function show(k) {
  if (N === 0) { label.textContent = "no frames"; return; }
  i = Math.max(0, Math.min(N - 1, k));
  img.src = name(i);
  slider.value = i;
  label.textContent = "frame " + (i + 1) + " / " + N;
}
function play() {
  if (timer !== null) { clearInterval(timer); timer = null; return; }
  if (i >= N - 1) { show(0); }
  timer = setInterval(function () {
    if (i >= N - 1) { clearInterval(timer); timer = null; } else { show(i + 1); }
  }, 400);
}
document.getElementById("first").onclick = function () { show(0); };
document.getElementById("prev").onclick = function () { show(i - 1); };
document.getElementById("next").onclick = function () { show(i + 1); };
document.getElementById("last").onclick = function () { show(N - 1); };
document.getElementById("play").onclick = play;
slider.oninput = function () { show(Number(slider.value)); };
document.addEventListener("keydown", function (e) {
  if (e.key === "ArrowLeft") { show(i - 1); }
  else if (e.key === "ArrowRight") { show(i + 1); }
  else if (e.key === "Home") { show(0); }
  else if (e.key === "End") { show(N - 1); }
  else if (e.key === " ") { e.preventDefault(); play(); }
});
show(0);
</script>
</body>
</html>
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_counts_frames_and_ends_on_the_last_step() {
        for every in 1..=7 {
            let sched = FrameSchedule::new(every).unwrap();
            for total in 0..40 {
                let steps = sched.steps(total);
                assert_eq!(
                    steps.len(),
                    total.div_ceil(every) + 1,
                    "total {total} every {every}"
                );
                assert_eq!(steps.len(), sched.frame_count(total));
                assert_eq!(steps.first(), Some(&0));
                assert_eq!(steps.last(), Some(&total));
                assert!(steps.windows(2).all(|w| w[0] < w[1]), "{steps:?}");
                // The online rule (capture when divisible, plus a final one)
                // picks exactly the same steps.
                let mut online: Vec<usize> =
                    (0..=total).filter(|&s| sched.captures_after(s)).collect();
                if sched.needs_final(total) {
                    online.push(total);
                }
                assert_eq!(online, steps);
            }
        }
        assert_eq!(frame_steps(10, 3).unwrap(), vec![0, 3, 6, 9, 10]);
        assert_eq!(frame_steps(9, 3).unwrap(), vec![0, 3, 6, 9]);
        assert_eq!(frame_steps(0, 5).unwrap(), vec![0]);
        assert_eq!(frame_steps(4, 0), Err(FrameError::ZeroInterval));
    }

    #[test]
    fn index_names_frames_like_the_writer() {
        assert_eq!(frame_file_name(0), "frame-000000.svg");
        assert_eq!(frame_file_name(1234), "frame-001234.svg");
        let html = frames_index_html(5);
        assert!(html.contains("src=\"frame-000000.svg\""));
        assert!(html.contains("const N = 5;"));
        assert!(html.contains("const DIGITS = 6;"));
        assert!(html.contains("max=\"4\""));
        assert!(!html.contains("http"), "no external resources");
        assert!(frames_index_html(0).contains("const N = 0;"));
    }
}
