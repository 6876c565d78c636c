//! The planar domains the mesher accepts: one outer polygon and any number of
//! polygonal holes, validated and normalised (outer anticlockwise, holes
//! clockwise) so the region is always on the left of every boundary edge.

use std::fmt;
use std::path::Path;

use glam::DVec2;

use super::frame::Frame;
use crate::geom;

/// A validated polygonal domain.
///
/// ```
/// use chimesh::front::Domain;
/// use chimesh::glam::dvec2;
///
/// // A 2×2 square with a 1×1 hole; loop order and orientation do not matter.
/// let hole = vec![dvec2(0.5, 0.5), dvec2(0.5, 1.5), dvec2(1.5, 1.5), dvec2(1.5, 0.5)];
/// let outer = vec![dvec2(0.0, 0.0), dvec2(2.0, 0.0), dvec2(2.0, 2.0), dvec2(0.0, 2.0)];
/// let domain = Domain::from_loops(vec![hole, outer])?;
/// assert_eq!(domain.area(), 3.0);
/// assert_eq!(domain.euler_characteristic(), 0);
///
/// let mesh = chimesh::mesh_domain(&domain, 0.25)?;
/// assert_eq!(mesh.euler_characteristic(), 0);
/// # Ok::<(), chimesh::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive] // built only by the validating constructors
pub struct Domain {
    /// Outer boundary, anticlockwise, no vertex repeated.
    pub outer: Vec<DVec2>,
    /// Hole boundaries, each clockwise.
    pub holes: Vec<Vec<DVec2>>,
}

/// Where a boundary segment came from, for error messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentRef {
    /// Segment number as written in a `.poly` file.
    Poly(usize),
    /// Edge `edge` of loop `ring` (0 = the first loop given) of a polygon list.
    Ring {
        /// The loop, from 0.
        ring: usize,
        /// The edge in it, from 0.
        edge: usize,
    },
}

impl fmt::Display for SegmentRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Poly(n) => write!(f, "segment {n}"),
            Self::Ring { ring, edge } => write!(f, "loop {ring} edge {edge}"),
        }
    }
}

/// Why a domain was refused.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DomainError {
    /// A name that is no built-in domain and no file.
    #[error("unknown built-in domain `{0}` (expected square, lshape, annulus or key, or a path to a .poly file)")]
    UnknownBuiltin(String),
    /// A domain file that cannot be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file as named.
        path: String,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A malformed line in a domain file.
    #[error("{source_name}:{line}: {message}")]
    Parse {
        /// The file's name.
        source_name: String,
        /// The line, from 1.
        line: usize,
        /// What is wrong and what was expected.
        message: String,
    },
    /// A domain file with nothing in it (the payload is its name).
    #[error("{0}: the file is empty (expected a .poly vertex header `<#vertices> 2 <#attributes> <#markers>`)")]
    Empty(String),
    /// A coordinate in a file that is not a finite number.
    #[error("{source_name}:{line}: coordinate is not a finite number")]
    NonFinite {
        /// The file's name.
        source_name: String,
        /// The line, from 1.
        line: usize,
    },
    /// A loop's vertex that is not finite (`ring`: the loop, `index`: the vertex in it).
    #[error("vertex {index} of loop {ring} is not finite")]
    NonFiniteVertex {
        /// The loop.
        ring: usize,
        /// The vertex in it.
        index: usize,
    },
    /// A loop with fewer than three vertices (`ring`: the loop, `count`: its vertices).
    #[error("a boundary loop needs at least 3 vertices, loop {ring} has {count}")]
    TooFewVertices {
        /// The loop.
        ring: usize,
        /// Its vertices.
        count: usize,
    },
    /// A boundary segment whose ends coincide.
    #[error("{0} has zero length")]
    ZeroLength(SegmentRef),
    /// Two boundary segments that cross.
    #[error("{first} and {second} intersect")]
    Intersect {
        /// The first segment.
        first: SegmentRef,
        /// The second segment.
        second: SegmentRef,
    },
    /// Two boundary segments that overlap along a stretch.
    #[error("{first} and {second} overlap (the boundary folds back on itself)")]
    Overlap {
        /// The first segment.
        first: SegmentRef,
        /// The second segment.
        second: SegmentRef,
    },
    /// A vertex where other than two segments end (`count` of them), so the boundary is no set of loops.
    #[error("the boundary is not closed at vertex {vertex}: it ends {count} segment(s) there, a loop needs exactly 2")]
    NotClosed {
        /// The vertex.
        vertex: usize,
        /// Segments ending there.
        count: usize,
    },
    /// A vertex on no segment (the payload is its index).
    #[error("vertex {0} is on no segment (interior points are not supported)")]
    LooseVertex(usize),
    /// Loops that are not one outer boundary around disjoint holes (the payload says which).
    #[error("the loops do not nest as one outer boundary with holes: {0}")]
    BadNesting(String),
    /// A hole point inside no hole loop (`index`: the point, at (`x`, `y`)).
    #[error("hole point {index} at ({x}, {y}) lies in no hole")]
    HolePointOutside {
        /// The hole point.
        index: usize,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// An inner loop with no hole point in it (through (`x`, `y`)).
    #[error("the inner loop through ({x}, {y}) contains no hole point (internal boundaries are not supported)")]
    HoleWithoutPoint {
        /// A point of the loop, x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// Coordinates too far apart in magnitude (largest `max`) to scale to unit size exactly.
    #[error("the coordinates span too many orders of magnitude to be tested exactly (largest {max:e}): scaled to unit size, the smallest would lose bits")]
    CoordinateRange {
        /// The largest coordinate magnitude.
        max: f64,
    },
    /// A size or area parameter that is not a positive finite number (`what` it is, and its `value`).
    #[error("a {what} must be a positive finite number, got {value}")]
    BadParameter {
        /// What the parameter is.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A planar straight-line graph refused (message names the file and line).
    #[error("{0}")]
    Pslg(String),
    /// A geometric error in a file's boundary, with the file named.
    #[error("{path}: {source}")]
    InFile {
        /// The file.
        path: String,
        /// The error in it.
        source: Box<DomainError>,
    },
}

impl Domain {
    /// The unit-side-`side` square with corners (0,0) and (side, side): the
    /// paper's rectangle.
    pub fn square(side: f64) -> Domain {
        let s = side;
        Domain {
            outer: vec![p(0.0, 0.0), p(s, 0.0), p(s, s), p(0.0, s)],
            holes: vec![],
        }
    }

    /// The unit square minus its upper-right quarter: one reflex corner.
    pub fn lshape() -> Domain {
        Domain {
            outer: vec![
                p(0.0, 0.0),
                p(1.0, 0.0),
                p(1.0, 0.5),
                p(0.5, 0.5),
                p(0.5, 1.0),
                p(0.0, 1.0),
            ],
            holes: vec![],
        }
    }

    /// The unit square with a circular hole of radius 0.25 at its centre,
    /// the circle as a regular polygon with `segments` sides.
    pub fn annulus(segments: usize) -> Domain {
        let n = segments.max(8);
        let hole = (0..n)
            .map(|i| {
                // Clockwise, as holes are stored.
                let t = -(i as f64) * std::f64::consts::TAU / n as f64;
                p(0.5 + 0.25 * t.cos(), 0.5 + 0.25 * t.sin())
            })
            .collect();
        Domain {
            outer: Domain::square(1.0).outer,
            holes: vec![hole],
        }
    }

    /// A key: a bow with a ring hole, a blade with three slots cut into its
    /// lower edge, and a 20° tip.
    pub fn key() -> Domain {
        let tip_half = 0.1;
        let tip_len = tip_half / (10f64.to_radians()).tan();
        let outer = vec![
            p(0.0, 0.0),
            p(0.6, 0.0),
            p(0.6, 0.2),
            // Lower blade edge with three slots.
            p(0.8, 0.2),
            p(0.8, 0.1),
            p(0.85, 0.1),
            p(0.85, 0.2),
            p(1.0, 0.2),
            p(1.0, 0.05),
            p(1.1, 0.05),
            p(1.1, 0.2),
            p(1.3, 0.2),
            p(1.3, 0.12),
            p(1.34, 0.12),
            p(1.34, 0.2),
            p(1.5, 0.2),
            p(1.5 + tip_len, 0.3),
            p(1.5, 0.4),
            p(0.6, 0.4),
            p(0.6, 0.6),
            p(0.0, 0.6),
        ];
        let hole = vec![p(0.15, 0.2), p(0.15, 0.4), p(0.35, 0.4), p(0.35, 0.2)];
        Domain {
            outer,
            holes: vec![hole],
        }
    }

    /// A built-in domain by name; `h` picks the annulus's circle resolution.
    pub fn builtin(name: &str, h: f64) -> Result<Domain, DomainError> {
        match name {
            "square" => Ok(Domain::square(1.0)),
            "lshape" => Ok(Domain::lshape()),
            "annulus" => {
                let circumference = std::f64::consts::TAU * 0.25;
                let n = (circumference / h).ceil().clamp(16.0, 1e6) as usize;
                Ok(Domain::annulus(n))
            }
            "key" => Ok(Domain::key()),
            other => Err(DomainError::UnknownBuiltin(other.to_string())),
        }
    }

    /// A built-in name, or else a path to a `.poly` file.
    pub fn from_spec(spec: &str, h: f64) -> Result<Domain, DomainError> {
        match Domain::builtin(spec, h) {
            Err(DomainError::UnknownBuiltin(_))
                if spec.ends_with(".poly") || Path::new(spec).exists() =>
            {
                Domain::read_poly(Path::new(spec))
            }
            other => other,
        }
    }

    /// Builds a domain from closed loops (first vertex not repeated): the
    /// loop containing all others is the outer boundary, the rest are holes.
    /// Orientation is normalised; every error names the loop and edge.
    pub fn from_loops(loops: Vec<Vec<DVec2>>) -> Result<Domain, DomainError> {
        let refs: Vec<Vec<SegmentRef>> = loops
            .iter()
            .enumerate()
            .map(|(r, l)| {
                (0..l.len())
                    .map(|e| SegmentRef::Ring { ring: r, edge: e })
                    .collect()
            })
            .collect();
        let (outer, holes) = check_and_classify(loops, &refs)?;
        Ok(normalize(outer, holes))
    }

    /// Reads a Triangle `.poly` file (its vertices from the `.node` file of
    /// the same name when it lists none) whose segments form closed loops.
    pub fn read_poly(path: &Path) -> Result<Domain, DomainError> {
        let name = path.display().to_string();
        match super::pslg::Pslg::read(path)? {
            (g, super::pslg_read::PslgKind::Poly) => super::poly::from_pslg(&g, &name),
            (_, super::pslg_read::PslgKind::PointSet) => Err(DomainError::Pslg(format!(
                "{name}: a .node file is a point set, not a domain of loops (mesh it with `chimesh mesh FILE`, which meshes its convex hull)"
            ))),
        }
    }

    /// Parses the text of a Triangle `.poly` file; `source_name` labels errors.
    pub fn parse_poly(text: &str, source_name: &str) -> Result<Domain, DomainError> {
        super::poly::parse(text, source_name)
    }

    /// Area of the domain (outer minus holes).
    pub fn area(&self) -> f64 {
        geom::polygon_area(&self.outer)
            + self
                .holes
                .iter()
                .map(|h| geom::polygon_area(h))
                .sum::<f64>()
    }

    /// Every boundary loop, outer first.
    pub fn loops(&self) -> impl Iterator<Item = &[DVec2]> {
        std::iter::once(self.outer.as_slice()).chain(self.holes.iter().map(Vec::as_slice))
    }

    /// χ of the domain: 1 − number of holes.
    pub fn euler_characteristic(&self) -> i64 {
        1 - self.holes.len() as i64
    }
}

fn p(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

/// Outer anticlockwise, holes clockwise. The signs are read in the unit
/// frame, where areas cannot overflow (loops that passed
/// [`check_and_classify`] scale exactly).
pub(super) fn normalize(mut outer: Vec<DVec2>, mut holes: Vec<Vec<DVec2>>) -> Domain {
    let frame = Frame::for_points(outer.iter().chain(holes.iter().flatten()).copied());
    let signed_area = |l: &[DVec2]| frame.unit_loop(l).map_or(0.0, |u| geom::polygon_area(&u));
    if signed_area(&outer) < 0.0 {
        outer.reverse();
    }
    for h in &mut holes {
        if signed_area(h) > 0.0 {
            h.reverse();
        }
    }
    Domain { outer, holes }
}

/// `loops` in the unit frame ([`Frame`]), where the exact predicates hold
/// for coordinates of any magnitude (at 10³⁰⁰ their products overflow).
pub(super) fn unit_loops(
    loops: &[Vec<DVec2>],
    extra: &[DVec2],
) -> Result<(Frame, Vec<Vec<DVec2>>), DomainError> {
    let frame = Frame::for_points(loops.iter().flatten().chain(extra).copied());
    let max = || frame.unscale(1.0);
    let unit = loops
        .iter()
        .map(|l| frame.unit_loop(l))
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| DomainError::CoordinateRange { max: max() })?;
    Ok((frame, unit))
}

/// Validates loops (long enough, no zero-length, crossing or overlapping
/// segments, one outer loop around all others, no nested holes) and splits
/// them into the outer loop and holes.
pub(super) fn check_and_classify(
    loops: Vec<Vec<DVec2>>,
    refs: &[Vec<SegmentRef>],
) -> Result<(Vec<DVec2>, Vec<Vec<DVec2>>), DomainError> {
    // Non-finite coordinates are named by `classify`; only finite ones scale.
    let outer_index = if loops.iter().flatten().all(|p| p.is_finite()) {
        classify(&unit_loops(&loops, &[])?.1, refs)?
    } else {
        classify(&loops, refs)?
    };
    let mut outer = Vec::new();
    let mut holes = Vec::new();
    for (i, l) in loops.into_iter().enumerate() {
        if i == outer_index {
            outer = l;
        } else {
            holes.push(l);
        }
    }
    Ok((outer, holes))
}

/// Index of the outer loop after all checks.
fn classify(loops: &[Vec<DVec2>], refs: &[Vec<SegmentRef>]) -> Result<usize, DomainError> {
    if loops.is_empty() {
        return Err(DomainError::BadNesting("no boundary loop given".into()));
    }
    for (r, l) in loops.iter().enumerate() {
        if let Some(index) = l.iter().position(|p| !p.is_finite()) {
            return Err(DomainError::NonFiniteVertex { ring: r, index });
        }
        if l.len() < 3 {
            return Err(DomainError::TooFewVertices {
                ring: r,
                count: l.len(),
            });
        }
        for (e, w) in ring_edges(l).enumerate() {
            if w.0 == w.1 {
                return Err(DomainError::ZeroLength(refs[r][e]));
            }
        }
    }
    check_crossings(loops, refs)?;
    // Loops do not cross, so one vertex decides containment of a whole loop.
    let inside = |a: usize, b: usize| geom::point_in_polygon(loops[a][0], &loops[b]);
    let outer = (0..loops.len())
        .find(|&b| (0..loops.len()).all(|a| a == b || inside(a, b)))
        .ok_or_else(|| DomainError::BadNesting("no loop contains all the others".into()))?;
    for a in 0..loops.len() {
        for b in 0..loops.len() {
            if a != b && a != outer && b != outer && inside(a, b) {
                let q = loops[a][0];
                return Err(DomainError::BadNesting(format!(
                    "the loop through ({}, {}) lies inside another hole",
                    q.x, q.y
                )));
            }
        }
    }
    Ok(outer)
}

fn ring_edges(l: &[DVec2]) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
    (0..l.len()).map(move |i| (l[i], l[(i + 1) % l.len()]))
}

struct Seg {
    a: DVec2,
    b: DVec2,
    ring: usize,
    index: usize,
}

/// Every pair of segments that meet other than at their shared vertex is an
/// error. Segments are bucketed in a uniform grid so this stays near-linear.
fn check_crossings(loops: &[Vec<DVec2>], refs: &[Vec<SegmentRef>]) -> Result<(), DomainError> {
    let segs: Vec<Seg> = loops
        .iter()
        .enumerate()
        .flat_map(|(r, l)| {
            ring_edges(l).enumerate().map(move |(i, (a, b))| Seg {
                a,
                b,
                ring: r,
                index: i,
            })
        })
        .collect();
    let (lo, hi) = segs.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), s| (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b)),
    );
    let side = (segs.len() as f64).sqrt().ceil().max(1.0) as usize;
    let extent = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
    let cell_of = |q: DVec2| {
        let t = ((q - lo) / extent * side as f64).floor();
        (
            t.x.clamp(0.0, side as f64 - 1.0) as usize,
            t.y.clamp(0.0, side as f64 - 1.0) as usize,
        )
    };
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); side * side];
    for (k, s) in segs.iter().enumerate() {
        let (c0, c1) = (cell_of(s.a.min(s.b)), cell_of(s.a.max(s.b)));
        for cy in c0.1..=c1.1 {
            for cx in c0.0..=c1.0 {
                cells[cy * side + cx].push(k);
            }
        }
    }
    let mut found: Option<(usize, usize, bool)> = None;
    for cell in &cells {
        for (i, &x) in cell.iter().enumerate() {
            for &y in &cell[i + 1..] {
                if let Some(overlap) = conflict(&segs[x.min(y)], &segs[x.max(y)], loops) {
                    let pair = (x.min(y), x.max(y), overlap);
                    // Report the first pair in segment order, whatever the bucketing.
                    if found.is_none_or(|f| (pair.0, pair.1) < (f.0, f.1)) {
                        found = Some(pair);
                    }
                }
            }
        }
    }
    match found {
        None => Ok(()),
        Some((x, y, overlap)) => {
            let (first, second) = (
                refs[segs[x].ring][segs[x].index],
                refs[segs[y].ring][segs[y].index],
            );
            Err(if overlap {
                DomainError::Overlap { first, second }
            } else {
                DomainError::Intersect { first, second }
            })
        }
    }
}

/// `None` when the two segments are fine together, `Some(true)` when they
/// overlap along a line, `Some(false)` when they otherwise meet.
fn conflict(s: &Seg, t: &Seg, loops: &[Vec<DVec2>]) -> Option<bool> {
    let n = loops[s.ring].len();
    let adjacent_after = s.ring == t.ring && (s.index + 1) % n == t.index;
    let adjacent_before = s.ring == t.ring && (t.index + 1) % n == s.index;
    if adjacent_after || adjacent_before {
        // Two segments from one vertex meet elsewhere only when they fold
        // back along the same line.
        let (shared, a, b) = if adjacent_after {
            (s.b, s.a, t.b)
        } else {
            (s.a, s.b, t.a)
        };
        return geom::same_direction(shared, a, b).then_some(true);
    }
    if !geom::segments_intersect(s.a, s.b, t.a, t.b) {
        return None;
    }
    let collinear = geom::orient2d(s.a, s.b, t.a) == 0.0 && geom::orient2d(s.a, s.b, t.b) == 0.0;
    Some(collinear)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_are_valid_and_oriented() {
        for name in ["square", "lshape", "annulus", "key"] {
            let d = Domain::builtin(name, 0.05).unwrap();
            let loops: Vec<Vec<DVec2>> = d.loops().map(<[DVec2]>::to_vec).collect();
            let again = Domain::from_loops(loops).unwrap();
            assert_eq!(again, d, "{name} is not already normalised");
            assert!(geom::polygon_area(&d.outer) > 0.0);
            assert!(d.holes.iter().all(|h| geom::polygon_area(h) < 0.0));
        }
        assert!((Domain::lshape().area() - 0.75).abs() < 1e-15);
    }

    #[test]
    fn orientation_is_normalized() {
        let cw = vec![p(0.0, 0.0), p(0.0, 1.0), p(1.0, 1.0), p(1.0, 0.0)];
        let ccw_hole = vec![p(0.4, 0.4), p(0.6, 0.4), p(0.6, 0.6), p(0.4, 0.6)];
        let d = Domain::from_loops(vec![ccw_hole, cw]).unwrap();
        assert!(geom::polygon_area(&d.outer) > 0.0);
        assert!(geom::polygon_area(&d.holes[0]) < 0.0);
        assert!((d.area() - 0.96).abs() < 1e-12);
    }

    #[test]
    fn bad_loops_are_refused() {
        let bow = vec![p(0.0, 0.0), p(1.0, 1.0), p(1.0, 0.0), p(0.0, 1.0)];
        assert!(matches!(
            Domain::from_loops(vec![bow]),
            Err(DomainError::Intersect { .. })
        ));
        let fold = vec![p(0.0, 0.0), p(2.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)];
        assert!(matches!(
            Domain::from_loops(vec![fold]),
            Err(DomainError::Overlap { .. } | DomainError::Intersect { .. })
        ));
        let zero = vec![p(0.0, 0.0), p(1.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)];
        assert!(matches!(
            Domain::from_loops(vec![zero]),
            Err(DomainError::ZeroLength(_))
        ));
        let nan = vec![p(0.0, 0.0), p(f64::NAN, 0.0), p(0.0, 1.0)];
        assert!(matches!(
            Domain::from_loops(vec![nan]),
            Err(DomainError::NonFiniteVertex { ring: 0, index: 1 })
        ));
        let two = vec![p(0.0, 0.0), p(1.0, 0.0)];
        assert!(matches!(
            Domain::from_loops(vec![two]),
            Err(DomainError::TooFewVertices { .. })
        ));
        let sq = Domain::square(1.0).outer;
        let outside = vec![p(2.0, 2.0), p(3.0, 2.0), p(3.0, 3.0)];
        assert!(matches!(
            Domain::from_loops(vec![sq.clone(), outside]),
            Err(DomainError::BadNesting(_))
        ));
        let crossing_hole = vec![p(0.5, 0.5), p(1.5, 0.5), p(1.5, 0.7)];
        assert!(matches!(
            Domain::from_loops(vec![sq, crossing_hole]),
            Err(DomainError::Intersect { .. })
        ));
    }
}
