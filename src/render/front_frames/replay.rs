//! Frames rebuilt after the run, from its final mesh and step log.

use std::collections::BTreeSet;

use super::{frame_file_name, front_frame, Frame, FrameError, FrameInfo, FrameSchedule};
use crate::front::StepKind;
use crate::render::layout::Bounds;
use crate::{FaceList, Mesh, VertexId};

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
