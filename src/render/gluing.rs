//! Gluing diagrams: the meshed unit square with the textbook side arrows
//! (single and double arrowheads, pointing the way the sides are matched)
//! and the seam vertices coloured by the class they are glued into.

use std::collections::BTreeMap;
use std::str::FromStr;

use glam::DVec2;

use super::colour::{categorical, Rgb};
use super::layout::{self, Bounds, Strokes, Viewport, MARGIN};
use super::legend::{self, Column};
use super::svg::Svg;
use crate::Mesh;

/// A side of the unit square, in anticlockwise order from the bottom.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Side {
    Bottom,
    Right,
    Top,
    Left,
}

impl Side {
    pub const ALL: [Side; 4] = [Side::Bottom, Side::Right, Side::Top, Side::Left];

    /// The side's ends, in the square's anticlockwise direction.
    pub fn ends(self) -> [DVec2; 2] {
        let c = [
            DVec2::new(0., 0.),
            DVec2::new(1., 0.),
            DVec2::new(1., 1.),
            DVec2::new(0., 1.),
        ];
        let i = self as usize;
        [c[i], c[(i + 1) % 4]]
    }
}

/// Which pair of glued sides an arrow belongs to: one arrowhead or two.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrowGroup {
    Single,
    Double,
}

/// The way an arrow points relative to the side's anticlockwise direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SideDirection {
    Along,
    Against,
}

/// The arrow drawn on a glued side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SideArrow {
    pub group: ArrowGroup,
    pub direction: SideDirection,
}

/// A gluing diagram as plain data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GluingDiagram {
    /// The arrow on each side, indexed by `Side as usize`; `None` for a free side.
    pub sides: [Option<SideArrow>; 4],
    /// The class each vertex is glued into, indexed by vertex id; vertices
    /// sharing a class with another vertex (the seams) are coloured by class.
    pub vertex_classes: Option<Vec<u32>>,
    /// A title for the legend, e.g. the surface's name.
    pub title: Option<String>,
    /// Lines of explanation for the legend, e.g. the side maps.
    pub notes: Vec<String>,
}

/// The seven surfaces made from the square.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum GluingKind {
    Disk,
    Cylinder,
    Mobius,
    Torus,
    Klein,
    Rp2,
    Sphere,
}

/// Why a gluing diagram cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GluingError {
    #[error(
        "unknown surface kind `{0}`: expected disk, cylinder, mobius, torus, klein, rp2 or sphere"
    )]
    UnknownKind(String),
    #[error(
        "the diagram has {classes} vertex classes entries but the mesh has {vertices} vertices"
    )]
    ClassCountMismatch { classes: usize, vertices: usize },
}

impl GluingKind {
    pub const ALL: [GluingKind; 7] = [
        GluingKind::Disk,
        GluingKind::Cylinder,
        GluingKind::Mobius,
        GluingKind::Torus,
        GluingKind::Klein,
        GluingKind::Rp2,
        GluingKind::Sphere,
    ];

    /// The command-line name (`rp2`, `mobius`, …).
    pub fn name(self) -> &'static str {
        match self {
            GluingKind::Disk => "disk",
            GluingKind::Cylinder => "cylinder",
            GluingKind::Mobius => "mobius",
            GluingKind::Torus => "torus",
            GluingKind::Klein => "klein",
            GluingKind::Rp2 => "rp2",
            GluingKind::Sphere => "sphere",
        }
    }

    pub fn title(self) -> &'static str {
        match self {
            GluingKind::Disk => "disk",
            GluingKind::Cylinder => "cylinder",
            GluingKind::Mobius => "Möbius band",
            GluingKind::Torus => "torus",
            GluingKind::Klein => "Klein bottle",
            GluingKind::Rp2 => "real projective plane",
            GluingKind::Sphere => "sphere",
        }
    }

    /// The side maps in unit-square coordinates.
    pub fn side_maps(self) -> &'static [&'static str] {
        match self {
            GluingKind::Disk => &[],
            GluingKind::Cylinder => &["(0,y) ~ (1,y)"],
            GluingKind::Mobius => &["(0,y) ~ (1,1−y)"],
            GluingKind::Torus => &["(0,y) ~ (1,y)", "(x,0) ~ (x,1)"],
            GluingKind::Klein => &["(0,y) ~ (1,y)", "(x,0) ~ (1−x,1)"],
            GluingKind::Rp2 => &["(0,y) ~ (1,1−y)", "(x,0) ~ (1−x,1)"],
            GluingKind::Sphere => &["(x,0) ~ (0,x)", "(1,y) ~ (y,1)"],
        }
    }

    /// The arrows of the side maps: matched points come first along both
    /// arrows of a group.
    pub fn arrows(self) -> [Option<SideArrow>; 4] {
        use ArrowGroup::{Double, Single};
        use SideDirection::{Against, Along};
        let a = |group, direction| Some(SideArrow { group, direction });
        // [bottom, right, top, left]; "along" runs anticlockwise, so an
        // upward arrow is along on the right side and against on the left.
        match self {
            GluingKind::Disk => [None; 4],
            GluingKind::Cylinder => [None, a(Single, Along), None, a(Single, Against)],
            GluingKind::Mobius => [None, a(Single, Along), None, a(Single, Along)],
            GluingKind::Torus => [
                a(Double, Along),
                a(Single, Along),
                a(Double, Against),
                a(Single, Against),
            ],
            GluingKind::Klein => [
                a(Double, Along),
                a(Single, Along),
                a(Double, Along),
                a(Single, Against),
            ],
            GluingKind::Rp2 => [
                a(Double, Along),
                a(Single, Along),
                a(Double, Along),
                a(Single, Along),
            ],
            GluingKind::Sphere => [
                a(Single, Along),
                a(Double, Along),
                a(Double, Against),
                a(Single, Against),
            ],
        }
    }
}

impl FromStr for GluingKind {
    type Err = GluingError;
    fn from_str(s: &str) -> Result<Self, GluingError> {
        GluingKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| GluingError::UnknownKind(s.to_string()))
    }
}

impl GluingDiagram {
    /// The diagram of `kind`, with its title and side maps, no classes.
    pub fn for_kind(kind: GluingKind) -> Self {
        GluingDiagram {
            sides: kind.arrows(),
            vertex_classes: None,
            title: Some(kind.title().to_string()),
            notes: kind.side_maps().iter().map(|s| s.to_string()).collect(),
        }
    }

    /// The same diagram with per-vertex class ids.
    pub fn with_classes(mut self, classes: Vec<u32>) -> Self {
        self.vertex_classes = Some(classes);
        self
    }
}

const SQUARE_COLOUR: Rgb = Rgb(0x20, 0x20, 0x20);
const FACE_COLOUR: Rgb = Rgb(0xf1, 0xf3, 0xf6);
const EDGE_COLOUR: Rgb = Rgb(0x9a, 0x9f, 0xa8);

fn group_colour(g: ArrowGroup) -> Rgb {
    match g {
        ArrowGroup::Single => Rgb(0xc0, 0x28, 0x2d),
        ArrowGroup::Double => Rgb(0x1f, 0x5f, 0xb4),
    }
}

fn group_letter(g: ArrowGroup) -> &'static str {
    match g {
        ArrowGroup::Single => "a",
        ArrowGroup::Double => "b",
    }
}

/// The flat square mesh with the diagram drawn over it. One filled
/// `<polygon>` per face; arrows, dots and legend use other elements.
///
/// # Errors
/// [`GluingError::ClassCountMismatch`] when the classes do not cover the
/// mesh's vertices one to one.
pub fn gluing_svg(mesh: &Mesh, diagram: &GluingDiagram) -> Result<String, GluingError> {
    if let Some(c) = &diagram.vertex_classes {
        if c.len() != mesh.n_vertices() {
            return Err(GluingError::ClassCountMismatch {
                classes: c.len(),
                vertices: mesh.n_vertices(),
            });
        }
    }
    let square = [DVec2::ZERO, DVec2::ONE];
    let bounds = Bounds::of_points(mesh.positions().iter().map(|p| p.truncate()).chain(square))
        .unwrap_or(Bounds {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        });
    // Room outside the square for the side letters.
    let pad = 0.09 * bounds.size().max_element();
    let bounds = Bounds {
        min: bounds.min - DVec2::splat(pad),
        max: bounds.max + DVec2::splat(pad),
    };
    let vp = Viewport::fit(bounds, [MARGIN, MARGIN]);
    let strokes = Strokes::for_mesh(mesh, &vp);
    let width = vp.right() + 2.0 * MARGIN + legend::WIDTH;
    let height = vp.bottom() + MARGIN;
    let mut svg = Svg::new(width, height);
    svg.rect([0.0, 0.0], [width, height], &[("fill", Rgb::WHITE.into())]);
    layout::draw_faces(&mut svg, mesh, &vp, (EDGE_COLOUR, strokes.edge), |_| {
        FACE_COLOUR
    });
    let n_seam = draw_classes(&mut svg, mesh, &vp, diagram, strokes.unit);
    draw_sides(&mut svg, &vp, diagram);
    gluing_legend(&mut svg, &vp, mesh, diagram, n_seam);
    Ok(svg.finish())
}

/// Dots on the vertices whose class has two or more members, one colour
/// per class (numbered by first appearance). Returns the number of such classes.
fn draw_classes(
    svg: &mut Svg,
    mesh: &Mesh,
    vp: &Viewport,
    diagram: &GluingDiagram,
    unit: f64,
) -> usize {
    let Some(classes) = &diagram.vertex_classes else {
        return 0;
    };
    let mut members: BTreeMap<u32, usize> = BTreeMap::new();
    for &c in classes {
        *members.entry(c).or_default() += 1;
    }
    let mut rank: BTreeMap<u32, u32> = BTreeMap::new();
    let r = (0.22 * unit).clamp(2.5, 9.0);
    svg.open_group(&[
        ("stroke", Rgb::BLACK.into()),
        ("stroke-width", (r * 0.18).into()),
    ]);
    for v in mesh.vertices() {
        let c = classes[v.index()];
        if members[&c] < 2 {
            continue;
        }
        let next = rank.len() as u32;
        let k = *rank.entry(c).or_insert(next);
        svg.circle(
            vp.map(mesh.position(v)),
            r,
            &[("fill", categorical(k).into())],
        );
    }
    svg.close_group();
    rank.len()
}

/// The square's outline, glued sides in their group's colour, with arrows
/// at mid-side and the group letter outside.
fn draw_sides(svg: &mut Svg, vp: &Viewport, diagram: &GluingDiagram) {
    let size = 0.045 * layout::DRAW_SIZE;
    for side in Side::ALL {
        let [a, b] = side.ends();
        let (pa, pb) = (vp.map(a.extend(0.0)), vp.map(b.extend(0.0)));
        let arrow = diagram.sides[side as usize];
        let colour = arrow.map_or(SQUARE_COLOUR, |x| group_colour(x.group));
        svg.line(
            pa,
            pb,
            &[
                ("stroke", colour.into()),
                ("stroke-width", 4.0.into()),
                ("stroke-linecap", "round".into()),
            ],
        );
        let Some(arrow) = arrow else { continue };
        let along = DVec2::new(pb[0] - pa[0], pb[1] - pa[1]).normalize_or_zero();
        let dir = match arrow.direction {
            SideDirection::Along => along,
            SideDirection::Against => -along,
        };
        let mid = DVec2::new(pa[0] + pb[0], pa[1] + pb[1]) / 2.0;
        let heads: &[f64] = match arrow.group {
            ArrowGroup::Single => &[0.0],
            ArrowGroup::Double => &[-0.4, 0.4],
        };
        for &t in heads {
            arrowhead(svg, mid + dir * (t * size), dir, size, colour);
        }
        // Outward normal on the canvas: the square runs anticlockwise in the
        // plane, which is clockwise on the y-down canvas.
        let out = DVec2::new(-along.y, along.x);
        let at = mid + out * (size * 1.1) + DVec2::new(0.0, size * 0.3);
        svg.text(
            [at.x, at.y],
            size * 0.9,
            super::svg::Anchor::Middle,
            group_letter(arrow.group),
            &[
                ("fill", colour.into()),
                ("font-style", "italic".into()),
                ("font-weight", "bold".into()),
            ],
        );
    }
}

/// A notched arrowhead centred on `c` pointing along `dir`.
fn arrowhead(svg: &mut Svg, c: DVec2, dir: DVec2, size: f64, colour: Rgb) {
    let n = DVec2::new(-dir.y, dir.x);
    let tip = c + dir * (size * 0.5);
    let back = c - dir * (size * 0.5);
    let pts = [
        tip,
        back + n * (size * 0.45),
        c - dir * (size * 0.2),
        back - n * (size * 0.45),
    ];
    let pts: Vec<[f64; 2]> = pts.iter().map(|p| [p.x, p.y]).collect();
    svg.path(
        &pts,
        true,
        &[
            ("fill", colour.into()),
            ("stroke", colour.into()),
            ("stroke-width", 1.0.into()),
            ("stroke-linejoin", "round".into()),
        ],
    );
}

fn gluing_legend(
    svg: &mut Svg,
    vp: &Viewport,
    mesh: &Mesh,
    diagram: &GluingDiagram,
    n_seam: usize,
) {
    let mut col = Column::new(vp.right() + MARGIN, MARGIN - 10.0);
    if let Some(t) = &diagram.title {
        col.heading(svg, 20.0, t);
    }
    for n in &diagram.notes {
        col.line(svg, 15.0, n);
    }
    col.gap(6.0);
    for g in [ArrowGroup::Single, ArrowGroup::Double] {
        if diagram.sides.iter().flatten().any(|a| a.group == g) {
            let heads = if g == ArrowGroup::Single {
                "one arrowhead"
            } else {
                "two arrowheads"
            };
            col.swatch(
                svg,
                group_colour(g),
                &format!("{}: sides with {heads}, glued", group_letter(g)),
            );
        }
    }
    if diagram.sides.iter().all(Option::is_none) {
        col.line(svg, 13.0, "no sides glued");
    } else {
        col.line(svg, 12.0, "arrows of one letter are matched");
        col.line(svg, 12.0, "tail to tail, head to head");
    }
    col.gap(8.0);
    col.line(
        svg,
        13.0,
        &format!("square: V {}  F {}", mesh.n_vertices(), mesh.n_faces()),
    );
    if let Some(classes) = &diagram.vertex_classes {
        let distinct: std::collections::BTreeSet<u32> = classes.iter().copied().collect();
        col.line(
            svg,
            13.0,
            &format!("glued: {} vertex classes", distinct.len()),
        );
        col.line(
            svg,
            13.0,
            &format!("{n_seam} seam classes, one colour each"),
        );
    }
    super::planar::warn_non_finite(&mut col, svg, mesh);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_parse_by_name() {
        for k in GluingKind::ALL {
            assert_eq!(k.name().parse::<GluingKind>(), Ok(k));
        }
        assert_eq!(
            "klien".parse::<GluingKind>(),
            Err(GluingError::UnknownKind("klien".into()))
        );
    }

    /// The arrows agree with the side maps: walking each arrow of a group
    /// from tail to head visits points the map matches.
    #[test]
    fn arrows_follow_the_side_maps() {
        // The map of each kind from one side's parameter t ∈ [0,1] (as the
        // arrow runs) to the point on the other side.
        type Map = fn(f64) -> (DVec2, DVec2);
        let cases: [(GluingKind, &[(ArrowGroup, Map)]); 6] = [
            (
                GluingKind::Cylinder,
                &[(ArrowGroup::Single, |y| {
                    (DVec2::new(0., y), DVec2::new(1., y))
                })],
            ),
            (
                GluingKind::Mobius,
                &[(ArrowGroup::Single, |y| {
                    (DVec2::new(0., y), DVec2::new(1., 1. - y))
                })],
            ),
            (
                GluingKind::Torus,
                &[
                    (ArrowGroup::Single, |y| {
                        (DVec2::new(0., y), DVec2::new(1., y))
                    }),
                    (ArrowGroup::Double, |x| {
                        (DVec2::new(x, 0.), DVec2::new(x, 1.))
                    }),
                ],
            ),
            (
                GluingKind::Klein,
                &[
                    (ArrowGroup::Single, |y| {
                        (DVec2::new(0., y), DVec2::new(1., y))
                    }),
                    (ArrowGroup::Double, |x| {
                        (DVec2::new(x, 0.), DVec2::new(1. - x, 1.))
                    }),
                ],
            ),
            (
                GluingKind::Rp2,
                &[
                    (ArrowGroup::Single, |y| {
                        (DVec2::new(0., y), DVec2::new(1., 1. - y))
                    }),
                    (ArrowGroup::Double, |x| {
                        (DVec2::new(x, 0.), DVec2::new(1. - x, 1.))
                    }),
                ],
            ),
            (
                GluingKind::Sphere,
                &[
                    (ArrowGroup::Single, |x| {
                        (DVec2::new(x, 0.), DVec2::new(0., x))
                    }),
                    (ArrowGroup::Double, |y| {
                        (DVec2::new(1., y), DVec2::new(y, 1.))
                    }),
                ],
            ),
        ];
        for (kind, maps) in cases {
            let arrows = kind.arrows();
            for &(group, map) in maps {
                let sides: Vec<Side> = Side::ALL
                    .into_iter()
                    .filter(|&s| arrows[s as usize].is_some_and(|a| a.group == group))
                    .collect();
                assert_eq!(sides.len(), 2, "{kind:?} {group:?}");
                // The point at arrow parameter t on a side.
                let at = |s: Side, t: f64| {
                    let [a, b] = s.ends();
                    match arrows[s as usize].unwrap().direction {
                        SideDirection::Along => a + (b - a) * t,
                        SideDirection::Against => b + (a - b) * t,
                    }
                };
                for t in [0.0, 0.25, 0.5, 1.0] {
                    let (p, q) = (at(sides[0], t), at(sides[1], t));
                    // The map sends the tail-to-head walk of one arrow onto the other's.
                    let matched = (0..=100).map(|k| map(k as f64 / 100.0)).any(|(u, v)| {
                        (u.distance(p) < 1e-12 && v.distance(q) < 1e-12)
                            || (u.distance(q) < 1e-12 && v.distance(p) < 1e-12)
                    });
                    assert!(matched, "{kind:?} {group:?} t={t}: {p} vs {q}");
                }
            }
            let glued = arrows.iter().flatten().count();
            assert_eq!(glued, 2 * maps.len(), "{kind:?}");
        }
        assert_eq!(GluingKind::Disk.arrows(), [None; 4]);
    }
}
