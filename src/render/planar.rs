//! The planar triangulation as SVG: faces filled by minimum angle, the
//! boundary loops (outer boundary and holes) bold, optional id labels, and a
//! legend with the colour scale and the min-angle histogram.

use super::color::{Rgb, Scale};
use super::layout::{self, Bounds, Strokes, Viewport, MARGIN};
use super::legend::{self, LegendColumn};
use super::svg::Svg;
use crate::mesh::quality::{face_min_angle, Histogram};
use crate::Mesh;

/// Extra drawing over a picture: the SVG, the map from a mesh position to
/// the canvas, and a bold stroke width suited to the picture's scale.
pub(crate) type Overlay<'a> = dyn Fn(&mut Svg, &dyn Fn(glam::DVec3) -> [f64; 2], f64) + 'a;

/// Labels are drawn only up to this many faces; beyond it they would hide
/// the mesh, and the legend says they were left out.
pub const LABEL_FACE_LIMIT: usize = 2000;

/// Space between the mesh and the legend, room for labels on the right side.
const LEGEND_GAP: f64 = 2.0 * MARGIN;

/// The colour of interior edges.
pub const EDGE_COLOR: Rgb = Rgb(0x30, 0x30, 0x30);
/// The colour of boundary edges.
pub const BOUNDARY_COLOR: Rgb = Rgb(0x10, 0x10, 0x10);

/// What to draw besides the faces.
#[derive(Clone, Debug, Default)]
pub struct PlanarStyle {
    /// Vertex and face ids (only up to [`LABEL_FACE_LIMIT`] faces).
    pub labels: bool,
    /// A title at the top of the legend.
    pub title: Option<String>,
    /// Leave out the legend column (just the mesh).
    pub no_legend: bool,
}

/// The mesh's x, y as an SVG picture (see the module docs). Exactly one
/// filled `<polygon>` per face, in face id order; nothing else is a polygon.
pub fn planar_svg(mesh: &Mesh, style: &PlanarStyle) -> String {
    planar_svg_over(mesh, style, &|_, _, _| {})
}

/// [`planar_svg`] with `overlay` drawn over the faces and boundary (before
/// labels and legend), given the plane-to-canvas map and a bold stroke width.
pub(crate) fn planar_svg_over(mesh: &Mesh, style: &PlanarStyle, overlay: &Overlay<'_>) -> String {
    let vp = Viewport::fit(Bounds::of_mesh(mesh), [MARGIN, MARGIN]);
    let strokes = Strokes::for_mesh(mesh, &vp);
    let scale = Scale::min_angle();
    let angles: Vec<Option<f64>> = mesh.faces().map(|f| face_min_angle(mesh, f)).collect();
    let mut hist = Histogram::empty();
    angles.iter().for_each(|&a| hist.add(a));

    let legend_w = if style.no_legend {
        0.0
    } else {
        legend::WIDTH + LEGEND_GAP
    };
    let width = vp.right() + MARGIN + legend_w;
    let height = (vp.bottom() + MARGIN).max(if style.no_legend { 0.0 } else { 520.0 });
    let mut svg = Svg::new(width, height);
    svg.rect([0.0, 0.0], [width, height], &[("fill", Rgb::WHITE.into())]);
    layout::draw_faces(&mut svg, mesh, &vp, (EDGE_COLOR, strokes.edge), |f| {
        scale.at(angles[f.index()].unwrap_or(f64::NAN))
    });
    let loops = mesh.boundary_loops();
    layout::draw_loops(
        &mut svg,
        mesh,
        &vp,
        &loops,
        &[
            ("fill", "none".into()),
            ("stroke", BOUNDARY_COLOR.into()),
            ("stroke-width", strokes.bold.into()),
            ("stroke-linecap", "round".into()),
        ],
    );
    overlay(&mut svg, &|p| vp.map(p), strokes.bold);
    let labelled = style.labels && mesh.n_faces() <= LABEL_FACE_LIMIT;
    if labelled {
        layout::draw_labels(&mut svg, mesh, &vp, strokes.unit);
    }
    if !style.no_legend {
        let mut col = LegendColumn::new(vp.right() + LEGEND_GAP, MARGIN - 10.0);
        if let Some(t) = &style.title {
            col.heading(&mut svg, 20.0, t);
        }
        summary_lines(&mut col, &mut svg, mesh, &angles, loops.len());
        col.heading(&mut svg, 15.0, "minimum angle per face");
        col.color_bar(&mut svg, &scale, "°", "min-angle-scale");
        col.gap(6.0);
        col.histogram(&mut svg, &hist, &scale);
        if style.labels && !labelled {
            col.gap(6.0);
            col.line(
                &mut svg,
                12.0,
                &format!(
                    "labels left out: {} faces > {LABEL_FACE_LIMIT}",
                    mesh.n_faces()
                ),
            );
        }
        warn_non_finite(&mut col, &mut svg, mesh);
    }
    svg.finish()
}

/// Counts, χ and the angle extremes.
fn summary_lines(
    col: &mut LegendColumn,
    svg: &mut Svg,
    mesh: &Mesh,
    angles: &[Option<f64>],
    n_loops: usize,
) {
    col.line(svg, 14.0, &layout::counts(mesh));
    col.line(svg, 14.0, &format!("boundary loops {n_loops}"));
    let defined: Vec<f64> = angles.iter().flatten().copied().collect();
    if let (Some(min), Some(max)) = (
        defined.iter().copied().reduce(f64::min),
        defined.iter().copied().reduce(f64::max),
    ) {
        let mean = defined.iter().sum::<f64>() / defined.len() as f64;
        col.line(
            svg,
            14.0,
            &format!("min angle {min:.2}° … {max:.2}°, mean {mean:.2}°"),
        );
    }
}

/// A visible note when some coordinates could not be drawn.
pub(crate) fn warn_non_finite(col: &mut LegendColumn, svg: &mut Svg, mesh: &Mesh) {
    let n = layout::non_finite_vertices(mesh);
    if n > 0 {
        col.gap(6.0);
        col.line(
            svg,
            12.0,
            &format!("warning: {n} vertices with non-finite coordinates, drawn at 0"),
        );
    }
}
