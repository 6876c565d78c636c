//! Frames of the advancing front: the meshed part with each triangle
//! coloured by the paper's case that made it, the current front in bold,
//! the shortest front edge marked; plus which steps get a frame and an
//! `index.html` that steps through the frame files.
//!
//! One module per concern: [`front_frame`] draws a frame (`draw.rs`),
//! [`FrameSchedule`] decides which steps get one (`schedule.rs`),
//! [`replay_frames`] rebuilds them from a finished run (`replay.rs`), and
//! [`frames_index_html`] writes the page that plays them (`index.rs`, with
//! its HTML and JavaScript as files beside it).

mod draw;
mod index;
mod replay;
mod schedule;

pub use draw::{front_frame, meshed_euler_characteristic};
pub use index::{frame_file_name, frames_index_html};
pub use replay::{replay_frames, FrameReplay};
pub use schedule::{frame_steps, FrameSchedule};

use crate::front::StepKind;
use crate::render::layout::Bounds;
use crate::{Mesh, VertexId};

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
#[non_exhaustive]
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

/// A rendered frame: its file name (see [`frame_file_name`]) and SVG.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    /// Its file name.
    pub file_name: String,
    /// Its SVG text.
    pub svg: String,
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
