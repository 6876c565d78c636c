//! Drawing one frame: faces coloured by the case that made them, the
//! front in bold, the shortest edge marked, and the legend.

use super::{FrameError, FrameInfo};
use crate::front::StepKind;
use crate::render::color::Rgb;
use crate::render::layout::{self, Bounds, Strokes, Viewport, MARGIN};
use crate::render::legend::{self, LegendColumn};
use crate::render::planar::EDGE_COLOR;
use crate::render::svg::Svg;
use crate::{Mesh, VertexId};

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

fn case_color(case: StepKind) -> Rgb {
    match case {
        StepKind::Close => Rgb(0x59, 0xa1, 0x4f),
        StepKind::AdvanceTwo => Rgb(0xf2, 0x8e, 0x2b),
        StepKind::AdvanceOne => Rgb(0xed, 0xc9, 0x48),
        StepKind::Split => Rgb(0xe1, 0x57, 0x59),
        StepKind::Merge => Rgb(0xb0, 0x7a, 0xa1),
        StepKind::Finish => Rgb(0x76, 0xb7, 0xb2),
    }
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

const FRONT_COLOR: Rgb = Rgb(0x1f, 0x3f, 0xbf);
const SHORTEST_COLOR: Rgb = Rgb(0xe6, 0x00, 0x7e);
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
    layout::draw_faces(&mut svg, mesh, &vp, (EDGE_COLOR, strokes.edge), |f| {
        let c = case_color(info.face_cases[f.index()]);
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
        ("stroke", FRONT_COLOR.into()),
        ("stroke-width", strokes.bold.into()),
        ("stroke-linecap", "round".into()),
    ]);
    for &[a, b] in &info.front {
        svg.line(at(a), at(b), &[]);
    }
    svg.close_group();
    svg.open_group(&[("fill", FRONT_COLOR.into())]);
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
                ("stroke", SHORTEST_COLOR.into()),
                ("stroke-width", w.into()),
                ("stroke-linecap", "round".into()),
            ],
        );
        for v in [a, b] {
            svg.circle(at(v), w, &[("fill", SHORTEST_COLOR.into())]);
        }
    }
}

fn frame_legend(svg: &mut Svg, vp: &Viewport, mesh: &Mesh, info: &FrameInfo) {
    let mut col = LegendColumn::new(vp.right() + MARGIN, MARGIN - 10.0);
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
            case_color(case),
            &format!("{} · {n}", case_label(case)),
        );
    }
    col.gap(6.0);
    col.line(svg, 12.0, "faded: made before the previous frame");
    col.heading(svg, 15.0, "front");
    col.swatch(svg, FRONT_COLOR, "front edges");
    if info.shortest.is_some() {
        col.swatch(svg, SHORTEST_COLOR, "current shortest edge");
    }
}

/// χ of the faces and the vertices on them: the vertices the mesher has
/// placed but not yet used (isolated) are not part of the meshed region.
pub fn meshed_euler_characteristic(mesh: &Mesh) -> i64 {
    let used = mesh.vertices().filter(|&v| !mesh.is_isolated(v)).count() as i64;
    used - mesh.n_edges() as i64 + mesh.n_faces() as i64
}
