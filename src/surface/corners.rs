//! Corner treatment: before gluing, give each corner class of a closed
//! surface enough triangles that its link becomes a cycle of at least three
//! vertices.
//!
//! A corner class's link in the surface is the concatenation of the square
//! links of its corners, one path per corner (each path has as many edges as
//! the corner has triangles). A link cycle needs at least three edges, so
//! - RP² glues (1,0) with (0,1): a single triangle at each (the paper's
//!   first case) is a 2-cycle — the two corner triangles become one face
//!   twice. Likewise for the sphere's (1,0) ~ (0,1).
//! - The sphere's fold corners (0,0) and (1,1) are classes of their own: a
//!   single corner triangle is pinched (its two side neighbours are glued),
//!   two triangles make a double edge.
//!
//! The step that adds a triangle at a corner `c` is local and keeps a valid
//! planar triangulation with the boundary nodes untouched: a corner with one
//! triangle `(c, a, b)` has its diagonal `a–b` flipped to `c–z` (`z` the
//! vertex across it), which also removes the edge `a–b` whose ends the fold
//! glues; a corner with more triangles has the edge opposite it in its widest
//! triangle split at the midpoint. At a sphere fold, the flip leaves `z`
//! adjacent to both `a` and `b` (glued, so a double edge), and the split that
//! follows removes one of those edges. The gluing is always checked
//! afterwards.
//!
//! Along a fold (the sphere's (x,0) ~ (0,x)), glued nodes near the fold
//! corner are close in the square, so an interior vertex `v` near the
//! diagonal may be joined to both `(k/n, 0)` and its mirror `(0, k/n)`: two
//! edges on one vertex pair after gluing, at every resolution.
//! [`repair_folds`] splits the second of those edges at its midpoint (the new
//! vertex is joined to `v`, the mirror node and the two vertices across, none
//! glued to another), and repeats while such pairs remain. Opposite-side
//! gluings never need this: there the two glued nodes are a whole side apart,
//! and an interior vertex joined to both means the mesh is genuinely too
//! coarse.

use std::collections::{BTreeMap, BTreeSet};

use super::kind::{Lattice, SurfaceKind};
use super::square::{BoundaryNodes, SquareMesh};

/// Triangles a corner class of a closed surface needs around it.
const MIN_LINK: usize = 3;

/// Steps allowed per corner class; one flip and one split suffice for every
/// kind on the meshes chimesh makes, the rest is slack for other meshers.
const MAX_STEPS: usize = 4;

/// Rounds of [`repair_folds`]; each round's splits are new vertices one
/// step closer to the boundary, and one round suffices on chimesh's meshes.
const MAX_FOLD_ROUNDS: usize = 3;

/// What the treatment changed, for the report.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CornerTreatment {
    /// Diagonals flipped.
    pub flips: usize,
    /// Triangles split.
    pub splits: usize,
    /// Edges split by [`repair_folds`].
    pub fold_splits: usize,
}

/// Splits edges that would join an interior vertex twice to one glued
/// pair of fold nodes (see the module docs).
pub fn repair_folds(
    kind: SurfaceKind,
    square: &mut SquareMesh,
    nodes: &BoundaryNodes,
    done: &mut CornerTreatment,
) {
    let mut mirror: BTreeMap<u32, u32> = BTreeMap::new();
    for gluing in kind.gluings().iter().filter(|g| g.is_fold()) {
        for (a, b) in gluing.node_pairs(square.n) {
            if let (Some(va), Some(vb)) = (nodes.at(a), nodes.at(b)) {
                if va != vb {
                    mirror.insert(va, vb);
                    mirror.insert(vb, va);
                }
            }
        }
    }
    if mirror.is_empty() {
        return;
    }
    let boundary: BTreeSet<u32> = nodes.iter().map(|(_, v)| v).collect();
    for _ in 0..MAX_FOLD_ROUNDS {
        let adjacent = square.neighbours();
        let mut doubled = BTreeSet::new();
        for (v, around) in adjacent.iter().enumerate() {
            let v = v as u32;
            if boundary.contains(&v) {
                continue;
            }
            for &p in around {
                if let Some(&q) = mirror.get(&p) {
                    if p < q && around.contains(&q) {
                        doubled.insert((v, q));
                    }
                }
            }
        }
        if doubled.is_empty() {
            return;
        }
        for (v, q) in doubled {
            if square.split_edge(v, q).is_some() {
                done.fold_splits += 1;
            }
        }
    }
}

/// Treats the corners of `square` for `kind` in place.
pub fn treat_corners(
    kind: SurfaceKind,
    square: &mut SquareMesh,
    nodes: &BoundaryNodes,
) -> CornerTreatment {
    let mut done = CornerTreatment::default();
    if !kind.is_closed() {
        return done;
    }
    for class in corner_classes(kind, square.n) {
        let members: Vec<u32> = class.iter().filter_map(|&p| nodes.at(p)).collect();
        for _ in 0..MAX_STEPS {
            let counts: Vec<usize> = members.iter().map(|&c| square.fan(c).len()).collect();
            if counts.iter().sum::<usize>() >= MIN_LINK {
                break;
            }
            // The member with the fewest triangles, the first in corner order on ties.
            let Some((i, _)) = counts.iter().enumerate().min_by_key(|&(i, &k)| (k, i)) else {
                break;
            };
            if !add_triangle_at(square, members[i], &mut done) {
                break;
            }
        }
    }
    done
}

/// The square's corners, (0,0), (1,0), (1,1), (0,1), grouped into the classes
/// the side maps make (each group in that order).
fn corner_classes(kind: SurfaceKind, n: u32) -> Vec<Vec<Lattice>> {
    let corners: [Lattice; 4] = [(0, 0), (n, 0), (n, n), (0, n)];
    let mut class_of = [0, 1, 2, 3];
    for gluing in kind.gluings() {
        for (a, b) in gluing.node_pairs(n) {
            let (Some(i), Some(j)) = (
                corners.iter().position(|&c| c == a),
                corners.iter().position(|&c| c == b),
            ) else {
                continue;
            };
            let (from, to) = (class_of[i].max(class_of[j]), class_of[i].min(class_of[j]));
            for c in &mut class_of {
                if *c == from {
                    *c = to;
                }
            }
        }
    }
    (0..4)
        .filter(|&root| class_of.contains(&root))
        .map(|root| {
            (0..4)
                .filter(|&i| class_of[i] == root)
                .map(|i| corners[i])
                .collect()
        })
        .collect()
}

/// One more triangle at corner `c`: flip a lone corner triangle's diagonal,
/// else split the edge opposite `c` in its widest triangle.
pub(super) fn add_triangle_at(square: &mut SquareMesh, c: u32, done: &mut CornerTreatment) -> bool {
    let fan = square.fan(c);
    if let [(_, [_, a, b])] = fan[..] {
        if square.flip_edge(c, a, b) {
            done.flips += 1;
            return true;
        }
    }
    let widest = fan
        .iter()
        .map(|&(_, tri)| (square.angle_at_first(tri), tri))
        .max_by(|x, y| x.0.total_cmp(&y.0));
    let Some((_, [_, p, q])) = widest else {
        return false;
    };
    if square.split_edge(p, q).is_none() {
        return false;
    }
    done.splits += 1;
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::classes::VertexClasses;
    use crate::surface::quotient::{simplicial_defects, SimplicialDefect};
    use crate::surface::square::{GridMesher, SquareMesher};

    #[test]
    fn corner_classes_per_kind() {
        let n = 3;
        let (a, b, c, d) = ((0, 0), (n, 0), (n, n), (0, n));
        assert_eq!(
            corner_classes(SurfaceKind::Torus, n),
            vec![vec![a, b, c, d]]
        );
        assert_eq!(
            corner_classes(SurfaceKind::Klein, n),
            vec![vec![a, b, c, d]]
        );
        assert_eq!(
            corner_classes(SurfaceKind::Rp2, n),
            vec![vec![a, c], vec![b, d]]
        );
        assert_eq!(
            corner_classes(SurfaceKind::Sphere, n),
            vec![vec![a], vec![b, d], vec![c]]
        );
        assert_eq!(corner_classes(SurfaceKind::Disk, n).len(), 4);
    }

    fn treated(kind: SurfaceKind, n: u32) -> (SquareMesh, CornerTreatment) {
        let mut sq = GridMesher.mesh_square(n).unwrap();
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let t = treat_corners(kind, &mut sq, &nodes);
        (sq, t)
    }

    #[test]
    fn rp2_gets_one_flip_per_corner_pair() {
        let (sq, t) = treated(SurfaceKind::Rp2, 6);
        assert_eq!(
            t,
            CornerTreatment {
                flips: 2,
                ..CornerTreatment::default()
            }
        );
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let classes = VertexClasses::new(SurfaceKind::Rp2, &sq, &nodes).unwrap();
        assert_eq!(
            simplicial_defects(SurfaceKind::Rp2, &sq, &nodes, &classes),
            vec![]
        );
    }

    #[test]
    fn sphere_fold_corners_get_a_flip_and_a_split() {
        let (sq, t) = treated(SurfaceKind::Sphere, 6);
        // Two fold corners (flip + split each) and the (1,0) ~ (0,1) pair (one flip).
        assert_eq!(
            t,
            CornerTreatment {
                flips: 3,
                splits: 2,
                fold_splits: 0
            }
        );
        assert_eq!(sq.fan(0).len(), 3);
        assert_eq!(sq.fan(48).len(), 3);
        assert!(sq.triangles.iter().all(|&tri| sq.orient(tri) > 0.0));
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let classes = VertexClasses::new(SurfaceKind::Sphere, &sq, &nodes).unwrap();
        assert_eq!(
            simplicial_defects(SurfaceKind::Sphere, &sq, &nodes, &classes),
            vec![]
        );
    }

    /// An n×n grid with every diagonal running from (i+1, j) to (i, j+1):
    /// (1,1)/n is joined to (2,0)/n and (0,2)/n, which the fold glues.
    fn anti_diagonal_grid(n: u32) -> SquareMesh {
        let mut sq = GridMesher.mesh_square(n).unwrap();
        let id = |i: u32, j: u32| j * (n + 1) + i;
        sq.triangles.clear();
        for j in 0..n {
            for i in 0..n {
                let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                sq.triangles.extend([[a, b, d], [b, c, d]]);
            }
        }
        sq
    }

    #[test]
    fn fold_repair_removes_mirror_double_edges() {
        let n = 6;
        let mut sq = anti_diagonal_grid(n);
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let mut done = treat_corners(SurfaceKind::Sphere, &mut sq, &nodes);
        let defects = |sq: &SquareMesh| {
            let classes = VertexClasses::new(SurfaceKind::Sphere, sq, &nodes).unwrap();
            simplicial_defects(SurfaceKind::Sphere, sq, &nodes, &classes)
        };
        assert!(
            defects(&sq)
                .iter()
                .any(|d| matches!(d, SimplicialDefect::DoubleEdge { .. })),
            "the corner treatment alone leaves the mirror double edges"
        );
        repair_folds(SurfaceKind::Sphere, &mut sq, &nodes, &mut done);
        // (1,1)/n and (5,5)/n each lose one of their two mirror edges.
        assert_eq!(done.fold_splits, 2);
        assert_eq!(defects(&sq), vec![]);
        assert!(sq.triangles.iter().all(|&tri| sq.orient(tri) > 0.0));
    }

    #[test]
    fn fold_repair_leaves_other_kinds_alone() {
        let mut sq = anti_diagonal_grid(4);
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let before = sq.clone();
        for kind in SurfaceKind::ALL
            .into_iter()
            .filter(|&k| k != SurfaceKind::Sphere)
        {
            let mut done = CornerTreatment::default();
            repair_folds(kind, &mut sq, &nodes, &mut done);
            assert_eq!(done.fold_splits, 0);
        }
        assert_eq!(sq, before);
    }

    #[test]
    fn bordered_surfaces_are_left_alone() {
        for kind in [
            SurfaceKind::Disk,
            SurfaceKind::Cylinder,
            SurfaceKind::Mobius,
        ] {
            let (sq, t) = treated(kind, 4);
            assert_eq!(t, CornerTreatment::default());
            assert_eq!(sq, GridMesher.mesh_square(4).unwrap());
        }
    }
}
