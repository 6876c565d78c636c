//! Pictures as SVG: planar triangulations coloured by quality, frames of
//! the advancing front, gluing diagrams of the square, and 3D views.
//!
//! Every function returns the document as a `String` and never prints or
//! writes files (the CLI writes them atomically). Output is deterministic:
//! elements in id order, numbers with a fixed number of decimals.

pub mod color;
pub mod cycles;
pub mod front_frames;
pub mod gluing;
mod layout;
mod legend;
pub mod planar;
pub mod svg;
pub mod view3d;

pub use crate::mesh::quality::{min_angle_histogram, Histogram};
pub use cycles::{cycle_color, cycles_svg};
pub use front_frames::{
    frame_file_name, frame_steps, frames_index_html, front_frame, front_from_free_loops,
    replay_frames, Frame, FrameError, FrameInfo, FrameSchedule,
};
pub use gluing::{
    gluing_svg, polygon_gluing_svg, ArrowGroup, GluingDiagram, GluingError, PolygonDiagram,
    PolygonDiagramError, PolygonSide, SideArrow, SideDirection,
};
pub use layout::Bounds;
pub use planar::{planar_svg, PlanarStyle};
pub use view3d::{view3d_svg, Projection, ViewStyle};
