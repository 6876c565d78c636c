//! A 3D view of a mesh as SVG: a fixed camera looking at the bounding box
//! from an oblique direction, the painter's algorithm (faces drawn back to
//! front), flat shading from one light with both sides lit (`|n·l|`, so a
//! non-orientable surface has no dark side), back faces optionally tinted.

use glam::DVec3;

use super::color::Rgb;
use super::layout::{self, MARGIN};
use super::planar::Overlay;
use super::svg::{Anchor, Svg};
use crate::{FaceId, Mesh};

/// How points are projected.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    /// Perspective from the camera's distance.
    #[default]
    Perspective,
    /// Parallel projection.
    Orthographic,
}

/// Camera and drawing options.
#[derive(Clone, Debug)]
pub struct ViewStyle {
    /// Perspective or parallel.
    pub projection: Projection,
    /// Draw every face's edges.
    pub wireframe: bool,
    /// Colour faces seen from their back (winding clockwise on screen)
    /// differently; on a Möbius band or Klein bottle this shows where the
    /// faces' windings disagree.
    pub tint_back_faces: bool,
    /// Where the camera sits, as a direction from the bounding box's
    /// centre (z is up). Need not be unit length.
    pub eye_direction: DVec3,
    /// Fill opacity in (0, 1]; below 1 the far side shows through.
    pub opacity: f64,
    /// A caption under the picture.
    pub title: Option<String>,
}

impl Default for ViewStyle {
    fn default() -> Self {
        ViewStyle {
            projection: Projection::Perspective,
            wireframe: false,
            tint_back_faces: true,
            eye_direction: DVec3::new(1.0, -1.7, 1.25),
            opacity: 1.0,
            title: None,
        }
    }
}

const FRONT: Rgb = Rgb(0xf0, 0xb0, 0x5a);
const BACK: Rgb = Rgb(0x6c, 0xa0, 0xdc);
const WIRE: Rgb = Rgb(0x2a, 0x2a, 0x2a);
const AMBIENT: f64 = 0.28;
/// Camera distance in bounding-sphere radii (perspective only).
const DISTANCE: f64 = 3.4;
const CAPTION_H: f64 = 40.0;

/// The camera frame: eye position and orthonormal right / up / forward.
struct Camera {
    eye: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    projection: Projection,
}

impl Camera {
    fn looking_at(mesh: &Mesh, style: &ViewStyle) -> Camera {
        let finite = || mesh.positions().iter().copied().filter(|p| p.is_finite());
        let (lo, hi) = finite().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        });
        let (centre, radius) = if lo.x <= hi.x {
            ((lo + hi) / 2.0, ((hi - lo).length() / 2.0).max(1e-300))
        } else {
            (DVec3::ZERO, 1.0)
        };
        let dir = style
            .eye_direction
            .try_normalize()
            .unwrap_or(DVec3::new(1.0, -1.7, 1.25).normalize());
        let forward = -dir;
        let world_up = if forward.cross(DVec3::Z).length() > 1e-9 {
            DVec3::Z
        } else {
            DVec3::Y
        };
        let right = forward.cross(world_up).normalize();
        Camera {
            eye: centre + dir * (DISTANCE * radius),
            right,
            up: right.cross(forward),
            forward,
            projection: style.projection,
        }
    }

    /// Screen coordinates (y up) and depth along the view direction.
    fn project(&self, p: DVec3) -> ([f64; 2], f64) {
        let d = p - self.eye;
        let (x, y, z) = (d.dot(self.right), d.dot(self.up), d.dot(self.forward));
        match self.projection {
            Projection::Perspective => ([x / z, y / z], z),
            Projection::Orthographic => ([x, y], z),
        }
    }

    /// The direction from `p` towards the viewer.
    fn towards_viewer(&self, p: DVec3) -> DVec3 {
        match self.projection {
            Projection::Perspective => self.eye - p,
            Projection::Orthographic => -self.forward,
        }
    }

    /// The light: from the viewer's side, above and to the left.
    fn light(&self) -> DVec3 {
        (-self.forward + 0.7 * self.up - 0.45 * self.right).normalize()
    }
}

/// Newell's normal of a polygon (unit length, or zero when degenerate).
fn face_normal(pts: &[DVec3]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for (i, &p) in pts.iter().enumerate() {
        n += p.cross(pts[(i + 1) % pts.len()]);
    }
    n.try_normalize().unwrap_or(DVec3::ZERO)
}

/// One face ready to draw.
struct Shaded {
    face: FaceId,
    depth: f64,
    color: Rgb,
}

fn shade(mesh: &Mesh, cam: &Camera, style: &ViewStyle, f: FaceId, buf: &mut Vec<DVec3>) -> Shaded {
    buf.clear();
    buf.extend(mesh.face_vertices(f).map(|v| mesh.position(v)));
    let centroid = buf.iter().sum::<DVec3>() / buf.len() as f64;
    let n = face_normal(buf);
    let base = if style.tint_back_faces && n.dot(cam.towards_viewer(centroid)) < 0.0 {
        BACK
    } else {
        FRONT
    };
    let depth = buf.iter().map(|&p| cam.project(p).1).sum::<f64>() / buf.len() as f64;
    Shaded {
        face: f,
        depth,
        color: base.scale(AMBIENT + (1.0 - AMBIENT) * n.dot(cam.light()).abs()),
    }
}

/// The mesh seen by the fixed camera (see the module docs). One filled
/// `<polygon>` per face, drawn farthest first, ties by face id.
pub fn view3d_svg(mesh: &Mesh, style: &ViewStyle) -> String {
    view3d_svg_over(mesh, style, &|_, _, _| {})
}

/// [`view3d_svg`] with `overlay` drawn over all faces (before the caption),
/// given the camera's map from a position to the canvas and a bold stroke.
pub(crate) fn view3d_svg_over(mesh: &Mesh, style: &ViewStyle, overlay: &Overlay<'_>) -> String {
    let cam = Camera::looking_at(mesh, style);
    let screen: Vec<[f64; 2]> = mesh.positions().iter().map(|&p| cam.project(p).0).collect();
    let mut buf = Vec::new();
    let mut faces: Vec<Shaded> = mesh
        .faces()
        .map(|f| shade(mesh, &cam, style, f, &mut buf))
        .collect();
    faces.sort_by(|a, b| b.depth.total_cmp(&a.depth).then(a.face.cmp(&b.face)));

    let fit = ScreenFit::new(&screen);
    let width = fit.size[0] + 2.0 * MARGIN;
    let height = fit.size[1] + 2.0 * MARGIN + CAPTION_H;
    let mut svg = Svg::new(width, height);
    svg.rect([0.0, 0.0], [width, height], &[("fill", Rgb::WHITE.into())]);
    let wire = fit
        .mean_edge(mesh, &screen)
        .map_or(0.5, |l| (0.05 * l).clamp(0.15, 1.5));
    let opacity = if style.opacity.is_finite() {
        style.opacity.clamp(0.05, 1.0)
    } else {
        1.0
    };
    svg.reserve(mesh.n_faces() * 90);
    svg.open_group(&[
        ("stroke-linejoin", "round".into()),
        ("fill-opacity", opacity.into()),
    ]);
    let mut pts = Vec::with_capacity(4);
    for s in &faces {
        pts.clear();
        pts.extend(
            mesh.face_vertices(s.face)
                .map(|v| fit.map(screen[v.index()])),
        );
        // Without a wireframe each face is outlined in its own colour, so
        // anti-aliasing leaves no light cracks between neighbours.
        let (stroke, w) = if style.wireframe {
            (WIRE, wire)
        } else {
            (s.color, 0.6)
        };
        svg.polygon(
            &pts,
            &[
                ("fill", s.color.into()),
                ("stroke", stroke.into()),
                ("stroke-width", w.into()),
            ],
        );
    }
    svg.close_group();
    let bold = (3.0 * wire).clamp(1.0, 5.0);
    overlay(&mut svg, &|p| fit.map(cam.project(p).0), bold);
    caption(&mut svg, mesh, style, [MARGIN, height - 14.0]);
    svg.finish()
}

fn caption(svg: &mut Svg, mesh: &Mesh, style: &ViewStyle, at: [f64; 2]) {
    let mut text = layout::counts(mesh);
    if let Some(t) = &style.title {
        text = format!("{t} · {text}");
    }
    let bad = layout::non_finite_vertices(mesh);
    if bad > 0 {
        text.push_str(&format!(
            " · warning: {bad} vertices with non-finite coordinates"
        ));
    }
    svg.text(
        at,
        15.0,
        Anchor::Start,
        &text,
        &[("fill", Rgb(0x22, 0x22, 0x22).into())],
    );
}

/// Scales projected points into a [`layout::DRAW_SIZE`] box, y down.
struct ScreenFit {
    lo: [f64; 2],
    hi_y: f64,
    scale: f64,
    size: [f64; 2],
}

impl ScreenFit {
    fn new(screen: &[[f64; 2]]) -> ScreenFit {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in screen
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
        {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if lo[0] > hi[0] {
            (lo, hi) = ([0.0; 2], [1.0; 2]);
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let scale = if span > 0.0 {
            layout::DRAW_SIZE / span
        } else {
            1.0
        };
        ScreenFit {
            lo,
            hi_y: hi[1],
            scale,
            size: [(hi[0] - lo[0]) * scale, (hi[1] - lo[1]) * scale],
        }
    }

    fn map(&self, p: [f64; 2]) -> [f64; 2] {
        [
            MARGIN + (p[0] - self.lo[0]) * self.scale,
            MARGIN + (self.hi_y - p[1]) * self.scale,
        ]
    }

    /// Mean projected edge length on the canvas.
    fn mean_edge(&self, mesh: &Mesh, screen: &[[f64; 2]]) -> Option<f64> {
        let mut sum = 0.0;
        let mut n = 0usize;
        for e in mesh.edges() {
            let (a, b) = mesh.edge_vertices(e);
            let (p, q) = (self.map(screen[a.index()]), self.map(screen[b.index()]));
            let l = (p[0] - q[0]).hypot(p[1] - q[1]);
            if l.is_finite() {
                sum += l;
                n += 1;
            }
        }
        (n > 0).then(|| sum / n as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newell_normal_of_a_square() {
        let sq = [DVec3::ZERO, DVec3::X, DVec3::new(1., 1., 0.), DVec3::Y];
        assert!((face_normal(&sq) - DVec3::Z).length() < 1e-12);
        assert_eq!(
            face_normal(&[DVec3::ZERO, DVec3::X, DVec3::X * 2.0]),
            DVec3::ZERO
        );
    }

    #[test]
    fn camera_frame_is_orthonormal_and_sees_the_centre_ahead() {
        let m = Mesh::from_triangles(vec![DVec3::ZERO, DVec3::X, DVec3::Y], &[[0, 1, 2]]).unwrap();
        for projection in [Projection::Perspective, Projection::Orthographic] {
            let style = ViewStyle {
                projection,
                ..ViewStyle::default()
            };
            let cam = Camera::looking_at(&m, &style);
            assert!((cam.right.dot(cam.up)).abs() < 1e-12);
            assert!((cam.up.dot(cam.forward)).abs() < 1e-12);
            assert!(cam.up.z > 0.0, "z stays up on screen");
            let (_, depth) = cam.project(DVec3::new(0.5, 0.5, 0.0));
            assert!(depth > 0.0);
        }
    }
}
