//! Placing a planar mesh on the canvas: bounds, the world-to-canvas map,
//! and the drawing helpers the planar pictures share (faces, loops, labels).

use glam::{DVec2, DVec3};

use super::color::Rgb;
use super::svg::{Anchor, Svg, Val};
use crate::mesh::BoundaryLoop;
use crate::{FaceId, Mesh};

/// Longer side of the drawing area, in canvas units (pixels).
pub const DRAW_SIZE: f64 = 1000.0;
/// Blank border round the drawing area.
pub const MARGIN: f64 = 30.0;

/// An axis-aligned box in the plane (the x, y of the positions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The lower-left corner.
    pub min: DVec2,
    /// The upper-right corner.
    pub max: DVec2,
}

impl Bounds {
    /// The box of the finite points, or `None` when there are none.
    pub fn of_points(points: impl IntoIterator<Item = DVec2>) -> Option<Bounds> {
        let mut it = points.into_iter().filter(|p| p.is_finite());
        let first = it.next()?;
        Some(it.fold(
            Bounds {
                min: first,
                max: first,
            },
            |b, p| Bounds {
                min: b.min.min(p),
                max: b.max.max(p),
            },
        ))
    }

    /// The box of the mesh's vertex positions (x, y); the unit square for a
    /// mesh without finite positions, so an empty picture still has a size.
    pub fn of_mesh(mesh: &Mesh) -> Bounds {
        Self::of_points(mesh.positions().iter().map(|p| p.truncate())).unwrap_or(Bounds {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        })
    }

    /// Width and height.
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }
}

/// The map from the plane to the canvas: uniform scale, y pointing up.
#[derive(Clone, Copy, Debug)]
pub struct Viewport {
    bounds: Bounds,
    scale: f64,
    /// Canvas position of the drawing area's top-left corner.
    corner: [f64; 2],
    /// Size of the drawing area on the canvas.
    pub size: [f64; 2],
}

impl Viewport {
    /// Fits `bounds` into a [`DRAW_SIZE`] box whose top-left corner is at
    /// `corner`, keeping the aspect ratio.
    pub fn fit(bounds: Bounds, corner: [f64; 2]) -> Viewport {
        let s = bounds.size();
        let span = s.x.max(s.y);
        let scale = if span > 0.0 && span.is_finite() {
            DRAW_SIZE / span
        } else {
            1.0
        };
        Viewport {
            bounds,
            scale,
            corner,
            size: [s.x * scale, s.y * scale],
        }
    }

    pub fn map(&self, p: DVec3) -> [f64; 2] {
        [
            self.corner[0] + (p.x - self.bounds.min.x) * self.scale,
            self.corner[1] + (self.bounds.max.y - p.y) * self.scale,
        ]
    }

    /// A length in the plane as canvas units.
    pub fn len(&self, l: f64) -> f64 {
        l * self.scale
    }

    /// The canvas x just right of the drawing area.
    pub fn right(&self) -> f64 {
        self.corner[0] + self.size[0]
    }
    pub fn bottom(&self) -> f64 {
        self.corner[1] + self.size[1]
    }
}

/// "V …  E …  F …  χ …", the counts line of the planar and 3D pictures.
pub fn counts(mesh: &Mesh) -> String {
    format!(
        "V {}  E {}  F {}  χ {}",
        mesh.n_vertices(),
        mesh.n_edges(),
        mesh.n_faces(),
        mesh.euler_characteristic()
    )
}

/// Mean length of the mesh's edges in the plane (x, y), the picture's
/// natural unit: strokes and labels scale with it. `None` without edges.
pub fn mean_edge_length(mesh: &Mesh) -> Option<f64> {
    let mut sum = 0.0;
    let mut n = 0usize;
    for e in mesh.edges() {
        let (a, b) = mesh.edge_vertices(e);
        let l = (mesh.position(a) - mesh.position(b)).truncate().length();
        if l.is_finite() {
            sum += l;
            n += 1;
        }
    }
    (n > 0 && sum > 0.0).then(|| sum / n as f64)
}

/// Stroke widths for a planar picture, in canvas units.
#[derive(Clone, Copy, Debug)]
pub struct Strokes {
    /// Mean edge length on the canvas.
    pub unit: f64,
    pub edge: f64,
    pub bold: f64,
}

impl Strokes {
    /// Edges at 6% of the mean edge length (so a 10⁵-triangle mesh keeps
    /// most of each triangle's colour), bold lines three times that, both
    /// kept between a hair and a few pixels.
    pub fn for_mesh(mesh: &Mesh, vp: &Viewport) -> Strokes {
        let unit = mean_edge_length(mesh)
            .map(|l| vp.len(l))
            .unwrap_or(DRAW_SIZE / 10.0);
        let edge = (0.06 * unit).clamp(0.05, 2.0);
        Strokes {
            unit,
            edge,
            bold: (3.0 * edge).clamp(1.0, 5.0),
        }
    }
}

/// The canvas points of face `f`.
pub fn face_points(mesh: &Mesh, vp: &Viewport, f: FaceId, buf: &mut Vec<[f64; 2]>) {
    buf.clear();
    buf.extend(mesh.face_vertices(f).map(|v| vp.map(mesh.position(v))));
}

/// One filled `<polygon>` per face, in face id order, inside a group that
/// sets the edge stroke.
pub fn draw_faces(
    svg: &mut Svg,
    mesh: &Mesh,
    vp: &Viewport,
    stroke: (Rgb, f64),
    mut fill: impl FnMut(FaceId) -> Rgb,
) {
    svg.reserve(mesh.n_faces() * 64);
    svg.open_group(&[
        ("stroke", stroke.0.into()),
        ("stroke-width", stroke.1.into()),
        ("stroke-linejoin", "round".into()),
    ]);
    let mut pts = Vec::with_capacity(4);
    for f in mesh.faces() {
        face_points(mesh, vp, f, &mut pts);
        svg.polygon(&pts, &[("fill", fill(f).into())]);
    }
    svg.close_group();
}

/// Each loop as one path. Every free half-edge is drawn between the ends
/// of its twin face side: at a pinched vertex the bulk builder may link a
/// lone fan's free half-edges with the flip bit set, so the free
/// half-edges' own origins need not trace the loop, but a face side's ends
/// always are the edge's.
pub fn draw_loops(
    svg: &mut Svg,
    mesh: &Mesh,
    vp: &Viewport,
    loops: &[BoundaryLoop],
    attrs: &[(&str, Val<'_>)],
) {
    let mut segments = Vec::new();
    for l in loops {
        segments.clear();
        segments.extend(l.halfedges.iter().map(|&h| {
            let side = mesh.twin(h);
            [
                vp.map(mesh.position(mesh.origin(side))),
                vp.map(mesh.position(mesh.dest(side))),
            ]
        }));
        svg.segments(&segments, attrs);
    }
}

/// Vertex ids beside the vertices and face ids at the face centroids.
pub fn draw_labels(svg: &mut Svg, mesh: &Mesh, vp: &Viewport, unit: f64) {
    let size = (0.28 * unit).clamp(4.0, 18.0);
    svg.open_group(&[("fill", Rgb(0x1a, 0x1a, 0x80).into())]);
    for v in mesh.vertices() {
        let [x, y] = vp.map(mesh.position(v));
        svg.circle([x, y], size * 0.18, &[]);
        svg.text(
            [x + size * 0.25, y - size * 0.25],
            size,
            Anchor::Start,
            &v.to_string(),
            &[],
        );
    }
    svg.close_group();
    svg.open_group(&[
        ("fill", Rgb(0x55, 0x55, 0x55).into()),
        ("font-style", "italic".into()),
    ]);
    for f in mesh.faces() {
        let n = mesh.face_degree(f) as f64;
        let c = mesh
            .face_vertices(f)
            .map(|v| mesh.position(v))
            .sum::<DVec3>()
            / n;
        let [x, y] = vp.map(c);
        svg.text(
            [x, y + size * 0.35],
            size,
            Anchor::Middle,
            &f.to_string(),
            &[],
        );
    }
    svg.close_group();
}

/// How many vertices have a non-finite coordinate (drawn at the origin).
pub fn non_finite_vertices(mesh: &Mesh) -> usize {
    mesh.positions().iter().filter(|p| !p.is_finite()).count()
}
