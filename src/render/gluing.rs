//! Gluing diagrams: the meshed unit square with the textbook side arrows
//! (single and double arrowheads, pointing the way the sides are matched)
//! and the seam vertices coloured by the class they are glued into.

use std::collections::BTreeMap;

use glam::DVec2;

use super::color::{categorical, Rgb};
use super::layout::{self, Bounds, Strokes, Viewport, MARGIN};
use super::legend::{self, LegendColumn};
use super::svg::Svg;
use crate::surface::kind::{Gluing, Side, SurfaceKind};
use crate::Mesh;

/// The side's ends, in the square's anticlockwise direction.
fn ends(side: Side) -> [DVec2; 2] {
    let c = [
        DVec2::new(0., 0.),
        DVec2::new(1., 0.),
        DVec2::new(1., 1.),
        DVec2::new(0., 1.),
    ];
    let i = side as usize;
    [c[i], c[(i + 1) % 4]]
}

/// True when the side's nodes are numbered anticlockwise (bottom and right
/// run towards increasing x or y, which is anticlockwise there).
fn numbered_anticlockwise(side: Side) -> bool {
    matches!(side, Side::Bottom | Side::Right)
}

/// Which pair of glued sides an arrow belongs to: one arrowhead or two.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrowGroup {
    /// One arrowhead: the first glued pair.
    Single,
    /// Two arrowheads: the second glued pair.
    Double,
}

/// The way an arrow points relative to the side's anticlockwise direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SideDirection {
    /// Anticlockwise, as the square's boundary runs.
    Along,
    /// Clockwise.
    Against,
}

/// The arrow drawn on a glued side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SideArrow {
    /// Which glued pair the side belongs to.
    pub group: ArrowGroup,
    /// Which way the arrow points.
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

/// Why a gluing diagram cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum GluingError {
    #[error(
        "the diagram has {classes} vertex classes entries but the mesh has {vertices} vertices"
    )]
    /// Not one class per vertex.
    ClassCountMismatch {
        /// Class entries given.
        classes: usize,
        /// Vertices in the mesh.
        vertices: usize,
    },
}

/// The arrows of side maps: the first map's sides get one arrowhead, the
/// second's two. Matched points come first along both arrows of a map;
/// of the two, the arrow on the side earlier in anticlockwise order runs
/// anticlockwise (the textbook drawings, e.g. both Möbius arrows upwards).
fn arrows(gluings: &[Gluing]) -> [Option<SideArrow>; 4] {
    let mut sides = [None; 4];
    for (g, group) in gluings.iter().zip([ArrowGroup::Single, ArrowGroup::Double]) {
        let (first, second) = (g.from.min(g.to), g.from.max(g.to));
        // Whether each arrow runs the way the side's nodes are numbered:
        // the map sends node k to node k, or to n − k when reversed.
        let first_up = numbered_anticlockwise(first);
        let second_up = first_up != g.reversed;
        let direction = |side: Side, up: bool| {
            if up == numbered_anticlockwise(side) {
                SideDirection::Along
            } else {
                SideDirection::Against
            }
        };
        for (side, up) in [(first, first_up), (second, second_up)] {
            sides[side as usize] = Some(SideArrow {
                group,
                direction: direction(side, up),
            });
        }
    }
    sides
}

/// A side map as the legend prints it, with true minus signs.
fn typeset(formula: &str) -> String {
    formula.replace('-', "\u{2212}")
}

impl GluingDiagram {
    /// The diagram of `kind`: arrows and notes from its side maps
    /// ([`SurfaceKind::gluings`]), its title, no classes.
    pub fn for_kind(kind: SurfaceKind) -> Self {
        GluingDiagram {
            sides: arrows(kind.gluings()),
            vertex_classes: None,
            title: Some(kind.title().to_string()),
            notes: kind.gluings().iter().map(|g| typeset(g.formula)).collect(),
        }
    }

    /// The same diagram with per-vertex class ids.
    pub fn with_classes(mut self, classes: Vec<u32>) -> Self {
        self.vertex_classes = Some(classes);
        self
    }
}

const SQUARE_COLOR: Rgb = Rgb(0x20, 0x20, 0x20);
const FACE_COLOR: Rgb = Rgb(0xf1, 0xf3, 0xf6);
const EDGE_COLOR: Rgb = Rgb(0x9a, 0x9f, 0xa8);

fn group_color(g: ArrowGroup) -> Rgb {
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
    let corners = Side::ALL.map(|side| ends(side)[0]).to_vec();
    let sides = Side::ALL
        .iter()
        .map(|&side| {
            diagram.sides[side as usize].map(|a| DrawnSide {
                color: group_color(a.group),
                heads: match a.group {
                    ArrowGroup::Single => 1,
                    ArrowGroup::Double => 2,
                },
                direction: a.direction,
                letter: group_letter(a.group).to_string(),
            })
        })
        .collect();
    let outline = Outline {
        corners,
        sides,
        swatches: square_swatches(diagram),
        shape: "square",
    };
    outline_svg(mesh, &outline, &diagram.meta())
}

/// A polygon word's diagram: the meshed polygon with an arrow on each glued
/// side, every occurrence of a letter in that letter's colour and number of
/// arrowheads (by first appearance), inverse letters pointing clockwise.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PolygonDiagram {
    /// The polygon's corners, anticlockwise; side `i` runs from corner `i`.
    pub corners: Vec<DVec2>,
    /// The letter on each side (`None` for a free side), as the word reads.
    pub sides: Vec<Option<PolygonSide>>,
    /// As [`GluingDiagram::vertex_classes`].
    pub vertex_classes: Option<Vec<u32>>,
    /// A title for the legend, e.g. the word.
    pub title: Option<String>,
    /// Lines of explanation for the legend.
    pub notes: Vec<String>,
}

/// A glued side of a [`PolygonDiagram`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PolygonSide {
    /// The letter's name (`a`, `b2`).
    pub letter: String,
    /// The side is walked clockwise (the letter's inverse).
    pub inverse: bool,
}

/// Why a polygon diagram cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PolygonDiagramError {
    /// The vertex classes do not fit the mesh.
    #[error(transparent)]
    Gluing(#[from] GluingError),
    /// Not as many sides as corners, or fewer than three.
    #[error("the diagram has {sides} sides but {corners} corners (need equal counts, at least 3)")]
    SideCountMismatch {
        /// Sides given.
        sides: usize,
        /// Corners given.
        corners: usize,
    },
}

/// The polygon diagram over its mesh (the polygon meshed, z ignored). One
/// filled `<polygon>` per face, as [`gluing_svg`].
///
/// # Errors
/// A class list that does not cover the mesh, or sides that do not match
/// the corners.
pub fn polygon_gluing_svg(
    mesh: &Mesh,
    diagram: &PolygonDiagram,
) -> Result<String, PolygonDiagramError> {
    let (n, m) = (diagram.sides.len(), diagram.corners.len());
    if n != m || n < 3 {
        return Err(PolygonDiagramError::SideCountMismatch {
            sides: n,
            corners: m,
        });
    }
    // Letters ranked by first appearance pick the colour and arrowheads.
    let mut rank: BTreeMap<&str, usize> = BTreeMap::new();
    for side in diagram.sides.iter().flatten() {
        let next = rank.len();
        rank.entry(side.letter.as_str()).or_insert(next);
    }
    let style = |k: usize| (categorical(k as u32), k % 3 + 1);
    let sides = diagram
        .sides
        .iter()
        .map(|side| {
            side.as_ref().map(|s| {
                let (color, heads) = style(rank[s.letter.as_str()]);
                DrawnSide {
                    color,
                    heads,
                    direction: if s.inverse {
                        SideDirection::Against
                    } else {
                        SideDirection::Along
                    },
                    letter: s.letter.clone(),
                }
            })
        })
        .collect();
    let mut by_rank: Vec<(&str, usize)> = rank.iter().map(|(&l, &k)| (l, k)).collect();
    by_rank.sort_by_key(|&(_, k)| k);
    let swatches = by_rank
        .iter()
        .map(|&(letter, k)| {
            let count = diagram
                .sides
                .iter()
                .flatten()
                .filter(|s| s.letter == letter)
                .count();
            let (color, heads) = style(k);
            let plural = if heads == 1 { "" } else { "s" };
            (
                color,
                format!("{letter}: {count} sides, {heads} arrowhead{plural}, glued"),
            )
        })
        .collect();
    let outline = Outline {
        corners: diagram.corners.clone(),
        sides,
        swatches,
        shape: "polygon",
    };
    let meta = Meta {
        vertex_classes: diagram.vertex_classes.as_deref(),
        title: diagram.title.as_deref(),
        notes: &diagram.notes,
    };
    Ok(outline_svg(mesh, &outline, &meta)?)
}

/// What a diagram draws on its outline, whatever the number of sides.
struct Outline {
    corners: Vec<DVec2>,
    sides: Vec<Option<DrawnSide>>,
    /// Legend rows, one per arrow style.
    swatches: Vec<(Rgb, String)>,
    /// "square" or "polygon", for the legend's counts line.
    shape: &'static str,
}

/// An arrow as drawn: colour, arrowhead count, direction, letter.
struct DrawnSide {
    color: Rgb,
    heads: usize,
    direction: SideDirection,
    letter: String,
}

/// The legend's title, notes and vertex classes.
struct Meta<'a> {
    vertex_classes: Option<&'a [u32]>,
    title: Option<&'a str>,
    notes: &'a [String],
}

impl GluingDiagram {
    fn meta(&self) -> Meta<'_> {
        Meta {
            vertex_classes: self.vertex_classes.as_deref(),
            title: self.title.as_deref(),
            notes: &self.notes,
        }
    }
}

/// The square's legend rows: one per arrow group in use.
fn square_swatches(diagram: &GluingDiagram) -> Vec<(Rgb, String)> {
    [ArrowGroup::Single, ArrowGroup::Double]
        .into_iter()
        .filter(|&g| diagram.sides.iter().flatten().any(|a| a.group == g))
        .map(|g| {
            let heads = if g == ArrowGroup::Single {
                "one arrowhead"
            } else {
                "two arrowheads"
            };
            (
                group_color(g),
                format!("{}: sides with {heads}, glued", group_letter(g)),
            )
        })
        .collect()
}

fn outline_svg(mesh: &Mesh, outline: &Outline, meta: &Meta<'_>) -> Result<String, GluingError> {
    if let Some(c) = meta.vertex_classes {
        if c.len() != mesh.n_vertices() {
            return Err(GluingError::ClassCountMismatch {
                classes: c.len(),
                vertices: mesh.n_vertices(),
            });
        }
    }
    let bounds = Bounds::of_points(
        mesh.positions()
            .iter()
            .map(|p| p.truncate())
            .chain(outline.corners.iter().copied()),
    )
    .unwrap_or(Bounds {
        min: DVec2::ZERO,
        max: DVec2::ONE,
    });
    // Room outside the outline for the side letters.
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
    layout::draw_faces(&mut svg, mesh, &vp, (EDGE_COLOR, strokes.edge), |_| {
        FACE_COLOR
    });
    let n_seam = draw_classes(&mut svg, mesh, &vp, meta.vertex_classes, strokes.unit);
    draw_sides(&mut svg, &vp, outline);
    gluing_legend(&mut svg, &vp, mesh, outline, meta, n_seam);
    Ok(svg.finish())
}

/// Dots on the vertices whose class has two or more members, one colour
/// per class (numbered by first appearance). Returns the number of such classes.
fn draw_classes(
    svg: &mut Svg,
    mesh: &Mesh,
    vp: &Viewport,
    classes: Option<&[u32]>,
    unit: f64,
) -> usize {
    let Some(classes) = classes else {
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

/// The outline, glued sides in their letter's colour, with arrows at
/// mid-side and the letter outside.
fn draw_sides(svg: &mut Svg, vp: &Viewport, outline: &Outline) {
    let size = 0.045 * layout::DRAW_SIZE;
    let n = outline.corners.len();
    for (i, side) in outline.sides.iter().enumerate() {
        let (a, b) = (outline.corners[i], outline.corners[(i + 1) % n]);
        let (pa, pb) = (vp.map(a.extend(0.0)), vp.map(b.extend(0.0)));
        let color = side.as_ref().map_or(SQUARE_COLOR, |x| x.color);
        svg.line(
            pa,
            pb,
            &[
                ("stroke", color.into()),
                ("stroke-width", 4.0.into()),
                ("stroke-linecap", "round".into()),
            ],
        );
        let Some(arrow) = side else { continue };
        let along = DVec2::new(pb[0] - pa[0], pb[1] - pa[1]).normalize_or_zero();
        let dir = match arrow.direction {
            SideDirection::Along => along,
            SideDirection::Against => -along,
        };
        let mid = DVec2::new(pa[0] + pb[0], pa[1] + pb[1]) / 2.0;
        // Heads 0.8 arrow sizes apart, centred on the side's midpoint.
        for k in 0..arrow.heads {
            let t = (k as f64 - (arrow.heads - 1) as f64 / 2.0) * 0.8;
            arrowhead(svg, mid + dir * (t * size), dir, size, color);
        }
        // Outward normal on the canvas: the outline runs anticlockwise in
        // the plane, which is clockwise on the y-down canvas.
        let out = DVec2::new(-along.y, along.x);
        let at = mid + out * (size * 1.1) + DVec2::new(0.0, size * 0.3);
        svg.text(
            [at.x, at.y],
            size * 0.9,
            super::svg::Anchor::Middle,
            &arrow.letter,
            &[
                ("fill", color.into()),
                ("font-style", "italic".into()),
                ("font-weight", "bold".into()),
            ],
        );
    }
}

/// A notched arrowhead centred on `c` pointing along `dir`.
fn arrowhead(svg: &mut Svg, c: DVec2, dir: DVec2, size: f64, color: Rgb) {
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
            ("fill", color.into()),
            ("stroke", color.into()),
            ("stroke-width", 1.0.into()),
            ("stroke-linejoin", "round".into()),
        ],
    );
}

fn gluing_legend(
    svg: &mut Svg,
    vp: &Viewport,
    mesh: &Mesh,
    outline: &Outline,
    meta: &Meta<'_>,
    n_seam: usize,
) {
    let mut col = LegendColumn::new(vp.right() + MARGIN, MARGIN - 10.0);
    if let Some(t) = meta.title {
        col.heading(svg, 20.0, t);
    }
    for n in meta.notes {
        col.line(svg, 15.0, n);
    }
    col.gap(6.0);
    for (color, text) in &outline.swatches {
        col.swatch(svg, *color, text);
    }
    if outline.sides.iter().all(Option::is_none) {
        col.line(svg, 13.0, "no sides glued");
    } else {
        col.line(svg, 12.0, "arrows of one letter are matched");
        col.line(svg, 12.0, "tail to tail, head to head");
    }
    col.gap(8.0);
    col.line(
        svg,
        13.0,
        &format!(
            "{}: V {}  F {}",
            outline.shape,
            mesh.n_vertices(),
            mesh.n_faces()
        ),
    );
    if let Some(classes) = meta.vertex_classes {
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

    /// The point at unit-square lattice position `(i, j) / n`.
    fn unit((i, j): (u32, u32), n: u32) -> DVec2 {
        DVec2::new(f64::from(i), f64::from(j)) / f64::from(n)
    }

    /// The arrows agree with the side maps: walking the two arrows of a
    /// group from tail to head visits, step by step, nodes the map glues.
    #[test]
    fn arrows_follow_the_side_maps() {
        let n = 4;
        for kind in SurfaceKind::ALL {
            let arrows = arrows(kind.gluings());
            for (g, group) in kind
                .gluings()
                .iter()
                .zip([ArrowGroup::Single, ArrowGroup::Double])
            {
                let sides: Vec<Side> = Side::ALL
                    .into_iter()
                    .filter(|&s| arrows[s as usize].is_some_and(|a| a.group == group))
                    .collect();
                assert_eq!(sides, [g.from.min(g.to), g.from.max(g.to)], "{kind}");
                // The point at arrow parameter t on a side.
                let at = |s: Side, t: f64| {
                    let [a, b] = ends(s);
                    match arrows[s as usize].expect("a glued side").direction {
                        SideDirection::Along => a + (b - a) * t,
                        SideDirection::Against => b + (a - b) * t,
                    }
                };
                let pairs: Vec<(DVec2, DVec2)> = g
                    .node_pairs(n)
                    .map(|(a, b)| (unit(a, n), unit(b, n)))
                    .collect();
                for k in 0..=n {
                    let t = f64::from(k) / f64::from(n);
                    let (p, q) = (at(sides[0], t), at(sides[1], t));
                    let glued = pairs.iter().any(|&(u, v)| {
                        (u.distance(p) < 1e-12 && v.distance(q) < 1e-12)
                            || (u.distance(q) < 1e-12 && v.distance(p) < 1e-12)
                    });
                    assert!(glued, "{kind} {group:?} t={t}: {p} vs {q}");
                }
            }
            let glued = arrows.iter().flatten().count();
            assert_eq!(glued, 2 * kind.gluings().len(), "{kind}");
        }
    }

    /// Either orientation of a pair of arrows draws the same gluing; the
    /// textbook Möbius band has both upwards.
    #[test]
    fn the_earlier_side_of_a_pair_runs_anticlockwise() {
        use SideDirection::Along;
        let up = |group| {
            Some(SideArrow {
                group,
                direction: Along,
            })
        };
        let mobius = arrows(SurfaceKind::Mobius.gluings());
        assert_eq!(
            mobius,
            [None, up(ArrowGroup::Single), None, up(ArrowGroup::Single)]
        );
        let rp2 = arrows(SurfaceKind::Rp2.gluings());
        assert_eq!(
            rp2,
            [
                up(ArrowGroup::Double),
                up(ArrowGroup::Single),
                up(ArrowGroup::Double),
                up(ArrowGroup::Single)
            ]
        );
    }

    #[test]
    fn legend_notes_use_true_minus_signs() {
        let d = GluingDiagram::for_kind(SurfaceKind::Klein);
        assert_eq!(d.notes, ["(0,y) ~ (1,y)", "(x,0) ~ (1\u{2212}x,1)"]);
        assert_eq!(d.title.as_deref(), Some("Klein bottle"));
    }
}
