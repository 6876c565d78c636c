//! Homology cycles drawn over the mesh (`info --generators -o x.svg`): the
//! planar picture when the mesh lies in z = 0, the 3D view otherwise, with
//! each generator's edges as one stroked `<path>` in a `<g
//! class="generator">` of its own colour, in generator order.

use super::color::{categorical, Rgb};
use super::planar::{planar_svg_over, PlanarStyle};
use super::svg::Svg;
use super::view3d::{view3d_svg_over, ViewStyle};
use crate::{EdgeId, Mesh};

/// The cycles (each a list of mesh edges) over the picture of `mesh`;
/// `title` captions it. Same input, same bytes.
pub fn cycles_svg(mesh: &Mesh, cycles: &[Vec<EdgeId>], title: Option<String>) -> String {
    let overlay = |svg: &mut Svg, at: &dyn Fn(glam::DVec3) -> [f64; 2], bold: f64| {
        draw_cycles(svg, mesh, cycles, at, bold);
    };
    if lies_in_plane(mesh) {
        let style = PlanarStyle {
            title,
            ..PlanarStyle::default()
        };
        planar_svg_over(mesh, &style, &overlay)
    } else {
        let style = ViewStyle {
            title,
            // Half-transparent faces so cycles on the far side still read
            // as behind the surface rather than vanishing.
            opacity: 0.85,
            ..ViewStyle::default()
        };
        view3d_svg_over(mesh, &style, &overlay)
    }
}

/// The colour of generator `k` in [`cycles_svg`].
pub fn cycle_color(k: usize) -> Rgb {
    categorical(k as u32)
}

/// Every vertex at z = 0 (a flat surface from `surface --flat` or the
/// mesher): drawn as the planar picture, which keeps x and y undistorted.
fn lies_in_plane(mesh: &Mesh) -> bool {
    mesh.positions().iter().all(|p| p.z == 0.0)
}

fn draw_cycles(
    svg: &mut Svg,
    mesh: &Mesh,
    cycles: &[Vec<EdgeId>],
    at: &dyn Fn(glam::DVec3) -> [f64; 2],
    bold: f64,
) {
    let mut segments = Vec::new();
    for (k, cycle) in cycles.iter().enumerate() {
        svg.open_group(&[
            ("class", "generator".into()),
            ("stroke", cycle_color(k).into()),
            ("stroke-width", bold.into()),
            ("stroke-linecap", "round".into()),
            ("fill", "none".into()),
        ]);
        svg.comment(&format!("generator {k}: {} edges", cycle.len()));
        segments.clear();
        segments.extend(cycle.iter().map(|&e| {
            let (a, b) = mesh.edge_vertices(e);
            [at(mesh.position(a)), at(mesh.position(b))]
        }));
        svg.segments(&segments, &[]);
        svg.close_group();
    }
}
