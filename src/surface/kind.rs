//! The seven surfaces and the side maps that glue the unit square into them.
//!
//! Everything here is exact lattice arithmetic: a square meshed with `n`
//! segments per side has its boundary nodes at the lattice points `(i, j)`
//! (unit-square point `(i/n, j/n)`) with `i` or `j` equal to `0` or `n`, and a
//! side map sends node `k` of one side to node `k` or `n − k` of another.

use std::fmt;
use std::str::FromStr;

/// A side of the unit square, walked in the direction of increasing `x` or `y`.
/// Declared anticlockwise from the bottom: pictures index sides by `as usize`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Side {
    /// y = 0, from (0,0) to (1,0).
    Bottom,
    /// x = 1, from (1,0) to (1,1).
    Right,
    /// y = 1, from (0,1) to (1,1).
    Top,
    /// x = 0, from (0,0) to (0,1).
    Left,
}

/// A lattice point `(i, j)`: the unit-square point `(i/n, j/n)`.
pub type Lattice = (u32, u32);

impl Side {
    /// The four sides, anticlockwise from the bottom.
    pub const ALL: [Side; 4] = [Side::Bottom, Side::Right, Side::Top, Side::Left];

    /// Node `k` (0 ≤ k ≤ n) of this side.
    pub fn node(self, k: u32, n: u32) -> Lattice {
        match self {
            Side::Bottom => (k, 0),
            Side::Right => (n, k),
            Side::Top => (k, n),
            Side::Left => (0, k),
        }
    }

    /// The side and its line, for messages (`bottom (y = 0)`, …).
    pub fn name(self) -> &'static str {
        match self {
            Side::Bottom => "bottom (y = 0)",
            Side::Right => "right (x = 1)",
            Side::Top => "top (y = 1)",
            Side::Left => "left (x = 0)",
        }
    }
}

/// One side map: node `k` of `from` is glued to node `k` of `to`, or to node
/// `n − k` when `reversed`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Gluing {
    /// The side whose points are sent.
    pub from: Side,
    /// The side they land on.
    pub to: Side,
    /// Whether the map runs the side backwards.
    pub reversed: bool,
    /// The map in unit-square coordinates, as the docs write it.
    pub formula: &'static str,
}

impl Gluing {
    const fn new(from: Side, to: Side, reversed: bool, formula: &'static str) -> Self {
        Self {
            from,
            to,
            reversed,
            formula,
        }
    }

    /// True when the two sides meet at a corner: the map folds the square
    /// there (the sphere's), so glued nodes near that corner are close.
    pub fn is_fold(&self) -> bool {
        let corner = |s: Side| [s.node(0, 1), s.node(1, 1)];
        corner(self.from)
            .iter()
            .any(|p| corner(self.to).contains(p))
    }

    /// The index on `to` of node `k` of `from`.
    pub fn image_index(&self, k: u32, n: u32) -> u32 {
        if self.reversed {
            n - k
        } else {
            k
        }
    }

    /// The pairs of glued nodes, `k = 0..=n`.
    pub fn node_pairs(&self, n: u32) -> impl Iterator<Item = (Lattice, Lattice)> + '_ {
        (0..=n).map(move |k| {
            (
                self.from.node(k, n),
                self.to.node(self.image_index(k, n), n),
            )
        })
    }

    /// The pairs of glued side segments: segment `k` joins nodes `k` and `k + 1`.
    pub fn segment_pairs(&self, n: u32) -> impl Iterator<Item = ([Lattice; 2], [Lattice; 2])> + '_ {
        (0..n).map(move |k| {
            let a = [self.from.node(k, n), self.from.node(k + 1, n)];
            let b = [
                self.to.node(self.image_index(k, n), n),
                self.to.node(self.image_index(k + 1, n), n),
            ];
            (a, b)
        })
    }
}

/// The surfaces `chimesh surface` builds.
///
/// ```
/// use chimesh::SurfaceKind;
///
/// let kind: SurfaceKind = "klein".parse()?;
/// assert_eq!(kind.title(), "Klein bottle");
/// assert!(kind.is_closed());
/// assert_eq!(kind.gluings().len(), 2);
/// let names: Vec<&str> = SurfaceKind::ALL.iter().map(|k| k.name()).collect();
/// assert_eq!(names, ["disk", "cylinder", "mobius", "torus", "klein", "rp2", "sphere"]);
/// # Ok::<(), chimesh::surface::UnknownKind>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SurfaceKind {
    /// The square itself, no gluing.
    Disk,
    /// Left side glued to right.
    Cylinder,
    /// Left side glued to right, reversed.
    Mobius,
    /// Left to right and bottom to top.
    Torus,
    /// Left to right, and bottom to top reversed.
    Klein,
    /// Both pairs of opposite sides glued reversed.
    Rp2,
    /// The square folded on its diagonal: bottom to left, right to top.
    Sphere,
}

const LEFT_RIGHT: Gluing = Gluing::new(Side::Left, Side::Right, false, "(0,y) ~ (1,y)");
const LEFT_RIGHT_REV: Gluing = Gluing::new(Side::Left, Side::Right, true, "(0,y) ~ (1,1-y)");
const BOTTOM_TOP: Gluing = Gluing::new(Side::Bottom, Side::Top, false, "(x,0) ~ (x,1)");
const BOTTOM_TOP_REV: Gluing = Gluing::new(Side::Bottom, Side::Top, true, "(x,0) ~ (1-x,1)");
const BOTTOM_LEFT: Gluing = Gluing::new(Side::Bottom, Side::Left, false, "(x,0) ~ (0,x)");
const RIGHT_TOP: Gluing = Gluing::new(Side::Right, Side::Top, false, "(1,y) ~ (y,1)");

impl SurfaceKind {
    /// Every kind, in the order the tables list them.
    pub const ALL: [SurfaceKind; 7] = [
        SurfaceKind::Disk,
        SurfaceKind::Cylinder,
        SurfaceKind::Mobius,
        SurfaceKind::Torus,
        SurfaceKind::Klein,
        SurfaceKind::Rp2,
        SurfaceKind::Sphere,
    ];

    /// The side maps that glue the square into this kind (the README's
    /// table of surfaces lists them).
    pub fn gluings(self) -> &'static [Gluing] {
        match self {
            SurfaceKind::Disk => &[],
            SurfaceKind::Cylinder => &[LEFT_RIGHT],
            SurfaceKind::Mobius => &[LEFT_RIGHT_REV],
            SurfaceKind::Torus => &[LEFT_RIGHT, BOTTOM_TOP],
            SurfaceKind::Klein => &[LEFT_RIGHT, BOTTOM_TOP_REV],
            SurfaceKind::Rp2 => &[LEFT_RIGHT_REV, BOTTOM_TOP_REV],
            SurfaceKind::Sphere => &[BOTTOM_LEFT, RIGHT_TOP],
        }
    }

    /// True when every side is glued, so the square's corners become
    /// interior points of a closed surface (their links must be cycles).
    pub fn is_closed(self) -> bool {
        self.gluings().len() == 2
    }

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            SurfaceKind::Disk => "disk",
            SurfaceKind::Cylinder => "cylinder",
            SurfaceKind::Mobius => "mobius",
            SurfaceKind::Torus => "torus",
            SurfaceKind::Klein => "klein",
            SurfaceKind::Rp2 => "rp2",
            SurfaceKind::Sphere => "sphere",
        }
    }

    /// The surface's name in prose.
    pub fn title(self) -> &'static str {
        match self {
            SurfaceKind::Disk => "disk",
            SurfaceKind::Cylinder => "cylinder",
            SurfaceKind::Mobius => "Möbius band",
            SurfaceKind::Torus => "torus",
            SurfaceKind::Klein => "Klein bottle",
            SurfaceKind::Rp2 => "real projective plane",
            SurfaceKind::Sphere => "sphere",
        }
    }

    /// The Euler characteristic every simplicial quotient must have.
    pub fn euler_characteristic(self) -> i64 {
        match self {
            SurfaceKind::Disk | SurfaceKind::Rp2 => 1,
            SurfaceKind::Sphere => 2,
            _ => 0,
        }
    }

    /// The number of boundary loops of the surface.
    pub fn boundary_loops(self) -> usize {
        match self {
            SurfaceKind::Disk | SurfaceKind::Mobius => 1,
            SurfaceKind::Cylinder => 2,
            _ => 0,
        }
    }

    /// Whether the surface is orientable.
    pub fn is_orientable(self) -> bool {
        !matches!(
            self,
            SurfaceKind::Mobius | SurfaceKind::Klein | SurfaceKind::Rp2
        )
    }
}

impl fmt::Display for SurfaceKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the seven kinds.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown surface `{0}`: expected one of disk, cylinder, mobius, torus, klein, rp2, sphere")]
pub struct UnknownKind(pub String);

impl FromStr for SurfaceKind {
    type Err = UnknownKind;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        SurfaceKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| UnknownKind(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for kind in SurfaceKind::ALL {
            assert_eq!(kind.name().parse::<SurfaceKind>(), Ok(kind));
        }
        assert_eq!(
            "moebius".parse::<SurfaceKind>(),
            Err(UnknownKind("moebius".into()))
        );
    }

    #[test]
    fn side_maps_send_side_nodes_to_side_nodes_in_unit_coordinates() {
        // Check the lattice tables against the formulas of the issue, at n = 7.
        let n = 7;
        let unit = |(i, j): Lattice| (f64::from(i) / 7.0, f64::from(j) / 7.0);
        let formula = |g: &Gluing, (x, y): (f64, f64)| match g.formula {
            "(0,y) ~ (1,y)" => (1.0, y),
            "(0,y) ~ (1,1-y)" => (1.0, 1.0 - y),
            "(x,0) ~ (x,1)" => (x, 1.0),
            "(x,0) ~ (1-x,1)" => (1.0 - x, 1.0),
            "(x,0) ~ (0,x)" => (0.0, x),
            "(1,y) ~ (y,1)" => (y, 1.0),
            other => panic!("untested formula {other}"),
        };
        for kind in SurfaceKind::ALL {
            for g in kind.gluings() {
                for (a, b) in g.node_pairs(n) {
                    let (want, got) = (formula(g, unit(a)), unit(b));
                    assert!(
                        (want.0 - got.0).abs() < 1e-15 && (want.1 - got.1).abs() < 1e-15,
                        "{kind}: {a:?} -> {b:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn only_the_sphere_folds() {
        for kind in SurfaceKind::ALL {
            let folds = kind.gluings().iter().filter(|g| g.is_fold()).count();
            assert_eq!(
                folds,
                if kind == SurfaceKind::Sphere { 2 } else { 0 },
                "{kind}"
            );
        }
    }

    #[test]
    fn segments_map_to_segments() {
        for kind in SurfaceKind::ALL {
            for g in kind.gluings() {
                let nodes: Vec<_> = g.node_pairs(5).collect();
                for (k, (a, b)) in g.segment_pairs(5).enumerate() {
                    assert_eq!(a, [nodes[k].0, nodes[k + 1].0]);
                    assert_eq!(b, [nodes[k].1, nodes[k + 1].1]);
                }
            }
        }
    }
}
