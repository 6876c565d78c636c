//! Any polygon word glued: a regular polygon meshed by the
//! advancing front, its sides identified letter by letter.
//!
//! The polygon has one side per letter (three sides per letter for a
//! one-letter word, two for a two-letter word, so it is a real polygon),
//! perimeter 4 (the unit square's, so `h` means the same as for the seven
//! kinds), and `s` equal segments per polygon side. The front numbers the
//! discretized boundary first, so boundary node `k` is vertex `k`, and node
//! `τ` along letter `i` (in the letter's own direction) is
//! `i·L + τ` or `i·L + L − τ` (`L` segments per letter): gluing is index
//! arithmetic, never a float comparison. The node positions are checked
//! against the polygon once, as a contract of the mesher.
//!
//! Simpliciality (`quotient` checks it) is made by three local repairs, each
//! adding interior vertices only:
//! 1. every chord (an interior edge joining two boundary nodes) is split, so
//!    no triangle has all three corners on the boundary (RP²'s corner
//!    triangles would become one face twice);
//! 2. every corner class gets at least three triangles around it (its link
//!    must be a cycle of three or more edges when the corner is interior);
//! 3. an interior vertex joined to two boundary nodes of one class (beside a
//!    fold such as `a A`) has its second such edge split.
//!
//! When defects remain the polygon is too coarse: finer ones are tried, and
//! the error names the largest `h` that works.

use glam::{DVec2, DVec3};

use super::classes::VertexClasses;
use super::corners::{add_triangle_at, CornerTreatment};
use super::quotient::{self, SimplicialDefect};
use super::square::{segments_for, triangulation, SquareMesh};
use super::word::Word;
use super::{SurfaceError, COARSE_LIMIT, MIN_H, SCAN};
use crate::front::{mesh_polygon, Domain, MeshOptions};
use crate::mesh::Mesh;

/// The polygon's perimeter: that of the unit square.
const PERIMETER: f64 = 4.0;
/// How far (relative to a side) a boundary node may sit from its place.
const ON_PLACE: f64 = 1e-9;
/// Rounds of repair 3; each round's splits are one step further from the
/// boundary, and one round suffices on the front's meshes.
const MAX_ROUNDS: usize = 3;

/// A glued word.
#[derive(Clone, Debug)]
pub struct WordSurface {
    /// The word glued.
    pub word: Word,
    /// Segments per polygon side.
    pub segments: u32,
    /// Polygon sides per letter.
    pub sides_per_letter: u32,
    /// The polygon mesh after the repairs; face `i` of `mesh` is its triangle `i`.
    pub polygon: SquareMesh,
    /// The vertex classes of the polygon's nodes.
    pub classes: VertexClasses,
    /// What was repaired before gluing.
    pub repairs: CornerTreatment,
    /// The quotient, flat: vertex `i` is class `i`, at its smallest member's place.
    pub mesh: Mesh,
}

/// The regular polygon a word is drawn on.
#[derive(Clone, Debug)]
struct Layout {
    letters: u32,
    sides_per_letter: u32,
    /// Anticlockwise, the first side along the bottom.
    corners: Vec<DVec2>,
}

impl Layout {
    fn of(word: &Word) -> Layout {
        let letters = word.letters.len() as u32;
        let sides_per_letter = match letters {
            1 => 3,
            2 => 2,
            _ => 1,
        };
        let p = letters * sides_per_letter;
        let side = PERIMETER / f64::from(p);
        let radius = side / (2.0 * (std::f64::consts::PI / f64::from(p)).sin());
        let start = -std::f64::consts::FRAC_PI_2 - std::f64::consts::PI / f64::from(p);
        let corners = (0..p)
            .map(|k| {
                let a = start + std::f64::consts::TAU * f64::from(k) / f64::from(p);
                DVec2::new(radius * a.cos(), radius * a.sin())
            })
            .collect();
        Layout {
            letters,
            sides_per_letter,
            corners,
        }
    }

    fn side(&self) -> f64 {
        PERIMETER / self.corners.len() as f64
    }

    fn area(&self) -> f64 {
        crate::geom::polygon_area(&self.corners)
    }

    /// Segments per polygon side for a target `h`.
    fn segments(&self, h: f64) -> u32 {
        segments_for(h / self.side()).max(1)
    }

    /// Segments per letter at `s` per side.
    fn per_letter(&self, s: u32) -> u32 {
        self.sides_per_letter * s
    }

    /// Boundary nodes at `s` per side.
    fn nodes(&self, s: u32) -> u32 {
        self.letters * self.per_letter(s)
    }

    /// Where boundary node `k` must be at `s` segments per side.
    fn place(&self, k: u32, s: u32) -> DVec2 {
        let (side, j) = ((k / s) as usize, f64::from(k % s));
        let (a, b) = (
            self.corners[side],
            self.corners[(side + 1) % self.corners.len()],
        );
        (a * (f64::from(s) - j) + b * j) / f64::from(s)
    }
}

/// Two glued segments, each by its end nodes.
type SegmentPair = ([u32; 2], [u32; 2]);

/// Node `tau` of letter `i` (0 ≤ tau ≤ L) in the letter's own direction.
fn node(word: &Word, i: usize, tau: u32, per_letter: u32, nodes: u32) -> u32 {
    let along = if word.letters[i].inverse {
        per_letter - tau
    } else {
        tau
    };
    (i as u32 * per_letter + along) % nodes
}

/// The identifications of a word at `L` segments per letter: glued node
/// pairs, and glued segment pairs (each segment by its two end nodes). Every
/// occurrence of a name is glued to its first occurrence.
fn gluing(word: &Word, per_letter: u32, nodes: u32) -> (Vec<(u32, u32)>, Vec<SegmentPair>) {
    let at = |i, tau| node(word, i, tau, per_letter, nodes);
    let (mut pairs, mut segments) = (Vec::new(), Vec::new());
    for occ in word.occurrences() {
        for &j in &occ[1..] {
            let i = occ[0];
            pairs.extend((0..=per_letter).map(|t| (at(i, t), at(j, t))));
            segments.extend(
                (0..per_letter).map(|t| ([at(i, t), at(i, t + 1)], [at(j, t), at(j, t + 1)])),
            );
        }
    }
    (pairs, segments)
}

/// Meshes the polygon at `s` segments per side and checks the mesher's
/// contract: triangles cover the polygon, boundary node `k` is vertex `k`
/// at its place, and the boundary edges are exactly the segments.
fn mesh_layout(layout: &Layout, s: u32) -> Result<SquareMesh, SurfaceError> {
    const MESHER: &str = "advancing front";
    let domain = Domain::from_loops(vec![layout.corners.clone()])
        .map_err(|e| SurfaceError::Internal(format!("the word's polygon is not a domain: {e}")))?;
    let mut options = MeshOptions::new(layout.side() * (1.0 + 1e-9) / f64::from(s));
    // Boundary node k must be vertex k: equal parts, no feature grading.
    options.sizing.grade = 1.0;
    let out = mesh_polygon(&domain, &options).map_err(|e| SurfaceError::Mesher {
        mesher: MESHER,
        message: e.to_string(),
    })?;
    let polygon = triangulation(&out.mesh, s, MESHER)?;
    polygon.check_cover(layout.area())?;
    let n = layout.nodes(s);
    let tolerance = ON_PLACE * layout.side();
    for k in 0..n {
        let (got, want) = (polygon.points.get(k as usize), layout.place(k, s));
        if got.is_none_or(|p| p.distance(want) > tolerance) {
            return Err(SurfaceError::Mesher {
                mesher: MESHER,
                message: format!(
                    "boundary vertex {k} is not at ({}, {}), node {k} of the polygon",
                    want.x, want.y
                ),
            });
        }
    }
    let segments: Vec<(u32, u32)> = (0..n).map(|k| (k, (k + 1) % n)).collect();
    polygon.check_boundary(&segments)?;
    Ok(polygon)
}

/// Repair 1: splits every interior edge joining two boundary nodes.
fn split_chords(polygon: &mut SquareMesh, nodes: u32, done: &mut CornerTreatment) {
    let chords: Vec<(u32, u32)> = polygon
        .edges()
        .into_iter()
        .filter(|&((a, b), count)| count == 2 && a < nodes && b < nodes)
        .map(|(key, _)| key)
        .collect();
    for (a, b) in chords {
        if polygon.split_edge(a, b).is_some() {
            done.splits += 1;
        }
    }
}

/// Repair 2: three triangles or more around every corner class.
fn widen_corners(
    polygon: &mut SquareMesh,
    layout: &Layout,
    node_classes: &VertexClasses,
    done: &mut CornerTreatment,
) {
    let per_letter = layout.per_letter(polygon.n);
    let corner_nodes: Vec<u32> = (0..layout.letters).map(|i| i * per_letter).collect();
    let mut seen = Vec::new();
    for &c in &corner_nodes {
        let class = node_classes.class_of(c);
        if seen.contains(&class) {
            continue;
        }
        seen.push(class);
        let members = node_classes.members(class).to_vec();
        for _ in 0..4 {
            let counts: Vec<usize> = members.iter().map(|&m| polygon.fan(m).len()).collect();
            if counts.iter().sum::<usize>() >= 3 {
                break;
            }
            let Some((i, _)) = counts.iter().enumerate().min_by_key(|&(i, &k)| (k, i)) else {
                break;
            };
            if !add_triangle_at(polygon, members[i], done) {
                break;
            }
        }
    }
}

/// Repair 3: an interior vertex joined to two nodes of one class keeps the
/// first of those edges and has every other one split.
fn split_doubled(
    polygon: &mut SquareMesh,
    nodes: u32,
    node_classes: &VertexClasses,
    done: &mut CornerTreatment,
) {
    for _ in 0..MAX_ROUNDS {
        let mut doubled = Vec::new();
        for (v, around) in polygon.neighbours().iter().enumerate().skip(nodes as usize) {
            let mut classes_seen = Vec::new();
            for &p in around.iter().filter(|&&p| p < nodes) {
                let c = node_classes.class_of(p);
                if classes_seen.contains(&c) {
                    doubled.push((v as u32, p));
                } else {
                    classes_seen.push(c);
                }
            }
        }
        if doubled.is_empty() {
            return;
        }
        for (v, q) in doubled {
            if polygon.split_edge(v, q).is_some() {
                done.fold_splits += 1;
            }
        }
    }
}

/// A polygon glued simplicially.
struct Glued {
    polygon: SquareMesh,
    classes: VertexClasses,
    repairs: CornerTreatment,
}

/// Meshes, repairs, glues and checks at `s` segments per side; the inner
/// error is the first simplicial defect.
fn glue(
    word: &Word,
    layout: &Layout,
    s: u32,
) -> Result<Result<Glued, SimplicialDefect>, SurfaceError> {
    let mut polygon = mesh_layout(layout, s)?;
    let (nodes, per_letter) = (layout.nodes(s), layout.per_letter(s));
    let (pairs, segments) = gluing(word, per_letter, nodes);
    let node_classes = VertexClasses::from_pairs(nodes as usize, pairs.iter().copied());
    let mut repairs = CornerTreatment::default();
    split_chords(&mut polygon, nodes, &mut repairs);
    widen_corners(&mut polygon, layout, &node_classes, &mut repairs);
    split_doubled(&mut polygon, nodes, &node_classes, &mut repairs);
    let classes = VertexClasses::from_pairs(polygon.points.len(), pairs);
    let mut defects = quotient::pinched_faces(&polygon, &classes);
    defects.extend(quotient::double_edges_glued(&polygon, &classes, segments));
    defects.extend(quotient::duplicate_faces(&polygon, &classes));
    Ok(match defects.into_iter().next() {
        Some(defect) => Err(defect),
        None => Ok(Glued {
            polygon,
            classes,
            repairs,
        }),
    })
}

/// Glues `word` with target edge length `h` (on a polygon of perimeter 4).
///
/// # Errors
/// [`SurfaceError::InvalidH`], [`SurfaceError::WordTooCoarse`] naming the
/// largest `h` that works, or a mesher failure.
pub fn build_word(word: &Word, h: f64) -> Result<WordSurface, SurfaceError> {
    if !(h.is_finite() && h >= MIN_H) {
        return Err(SurfaceError::InvalidH { h });
    }
    let layout = Layout::of(word);
    let s = layout.segments(h);
    let glued = match glue(word, &layout, s)? {
        Ok(glued) => glued,
        Err(defect) => return Err(too_coarse(word, &layout, h, s, defect)?),
    };
    let positions: Vec<DVec3> = glued
        .classes
        .classes()
        .map(|c| glued.polygon.points[glued.classes.representative(c) as usize].extend(0.0))
        .collect();
    let mesh = quotient::quotient_mesh(&glued.polygon, &glued.classes, positions)?;
    if mesh.euler_characteristic() != word.euler_characteristic() {
        return Err(SurfaceError::Internal(format!(
            "the glued word `{word}` has χ = {}, its presentation says {}",
            mesh.euler_characteristic(),
            word.euler_characteristic()
        )));
    }
    Ok(WordSurface {
        word: word.clone(),
        segments: s,
        sides_per_letter: layout.sides_per_letter,
        polygon: glued.polygon,
        classes: glued.classes,
        repairs: glued.repairs,
        mesh,
    })
}

/// The refusal of a too coarse `h`, with the largest `h` that works if one
/// of the next [`SCAN`] resolutions does.
fn too_coarse(
    word: &Word,
    layout: &Layout,
    h: f64,
    s: u32,
    defect: SimplicialDefect,
) -> Result<SurfaceError, SurfaceError> {
    let mut suggestion = None;
    if s <= COARSE_LIMIT {
        for m in s + 1..=s + SCAN {
            if glue(word, layout, m)?.is_ok() {
                suggestion = Some(layout.side() / f64::from(m));
                break;
            }
        }
    }
    Ok(SurfaceError::WordTooCoarse {
        word: word.to_string(),
        h,
        segments: s,
        defect,
        suggestion,
    })
}

/// What gluing `word` at `h` will take, before anything is allocated (the
/// polygon's triangles and the process's peak bytes, as for the square).
pub fn estimate_word_job(word: &Word, h: f64) -> Option<crate::front::JobEstimate> {
    if !(h.is_finite() && h >= MIN_H) {
        return None;
    }
    let layout = Layout::of(word);
    let s = layout.segments(h);
    let domain = Domain::from_loops(vec![layout.corners.clone()]).ok()?;
    let mut e = crate::front::estimate_job(&domain, layout.side() / f64::from(s));
    e.bytes = super::FIXED_BYTES + super::BYTES_PER_TRIANGLE * e.triangles;
    Some(e)
}

impl WordSurface {
    /// The polygon's corners, anticlockwise, the first side along the
    /// bottom; letter `i` runs along sides `i·k .. (i+1)·k`, k = `sides_per_letter`.
    pub fn corners(&self) -> Vec<DVec2> {
        Layout::of(&self.word).corners
    }

    /// The polygon mesh itself (z = 0), before gluing.
    ///
    /// # Errors
    /// Only the builder's size limits.
    pub fn polygon_mesh(&self) -> Result<Mesh, crate::mesh::BuildError> {
        let points = self.polygon.points.iter().map(|p| p.extend(0.0)).collect();
        Mesh::from_triangles(points, &self.polygon.triangles)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_places_run_around_the_polygon() {
        let layout = Layout::of(&Word::parse("abc").unwrap());
        let side = 4.0 / 3.0;
        assert!((layout.area() - 3f64.sqrt() / 4.0 * side * side).abs() < 1e-12);
        assert_eq!(layout.place(0, 4), layout.corners[0]);
        assert_eq!(layout.place(4, 4), layout.corners[1]);
        assert!(
            (layout.corners[0].y - layout.corners[1].y).abs() < 1e-15,
            "first side horizontal"
        );
    }

    #[test]
    fn an_inverse_letter_runs_backwards() {
        let w = Word::parse("a b A B").unwrap();
        // L = 3, 12 nodes: A is letter 2, nodes 6..9 walked from 9 down to 6.
        assert_eq!(node(&w, 2, 0, 3, 12), 9);
        assert_eq!(node(&w, 2, 3, 3, 12), 6);
        assert_eq!(node(&w, 3, 0, 3, 12), 0);
    }
}
