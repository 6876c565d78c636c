//! The glued surface as a half-edge mesh, and the check that it is a
//! simplicial complex.
//!
//! The mesh is built by [`Mesh::from_faces`] on class indices: sides that the
//! gluing identifies land on the same vertex pair and are twinned, with the
//! twin flipped where the two faces run the same way along the seam
//! (Möbius band, Klein bottle, RP²). That identification by vertex pair is
//! exactly right only when the quotient is simplicial, so the check here
//! compares against the gluing itself: square edges are identified only
//! through the side maps, and two square edges that land on one class pair
//! without being glued are a defect.

use std::collections::BTreeMap;
use std::fmt;

use glam::DVec3;
use petgraph::unionfind::UnionFind;

use super::classes::{ClassId, VertexClasses};
use super::kind::SurfaceKind;
use super::square::{BoundaryNodes, SquareMesh};
use crate::mesh::{BuildError, Mesh};

/// Why a glued square is not a simplicial surface.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SimplicialDefect {
    /// A triangle with two corners in one class.
    PinchedFace { face: usize, class: ClassId },
    /// Two square edges, not glued to each other, on the same class pair.
    DoubleEdge {
        classes: (ClassId, ClassId),
        edges: [(u32, u32); 2],
    },
    /// Two triangles on the same three classes.
    DuplicateFace { face: usize, same_as: usize },
}

impl fmt::Display for SimplicialDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimplicialDefect::PinchedFace { face, class } => {
                write!(f, "square triangle {face} has two corners glued into surface vertex {}", class.0)
            }
            SimplicialDefect::DoubleEdge { classes: (a, b), edges: [e, g] } => write!(
                f,
                "square edges {}-{} and {}-{} both join surface vertices {} and {} without being glued",
                e.0, e.1, g.0, g.1, a.0, b.0
            ),
            SimplicialDefect::DuplicateFace { face, same_as } => {
                write!(f, "square triangles {same_as} and {face} land on the same three surface vertices")
            }
        }
    }
}

/// Every defect of the quotient of `square` by `classes`, in a fixed order:
/// pinched faces, double edges, duplicate faces.
pub fn simplicial_defects(
    kind: SurfaceKind,
    square: &SquareMesh,
    nodes: &BoundaryNodes,
    classes: &VertexClasses,
) -> Vec<SimplicialDefect> {
    let mut defects = pinched_faces(square, classes);
    defects.extend(double_edges(kind, square, nodes, classes));
    defects.extend(duplicate_faces(square, classes));
    defects
}

fn pinched_faces(square: &SquareMesh, classes: &VertexClasses) -> Vec<SimplicialDefect> {
    let mut out = Vec::new();
    for (face, tri) in square.triangles.iter().enumerate() {
        let c = tri.map(|v| classes.class_of(v));
        let repeated = if c[0] == c[1] || c[0] == c[2] {
            Some(c[0])
        } else {
            (c[1] == c[2]).then_some(c[1])
        };
        if let Some(class) = repeated {
            out.push(SimplicialDefect::PinchedFace { face, class });
        }
    }
    out
}

/// The square's edges as sorted vertex pairs, in order, with an index each.
fn square_edges(square: &SquareMesh) -> BTreeMap<(u32, u32), usize> {
    let mut edges = BTreeMap::new();
    for tri in &square.triangles {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let next = edges.len();
            edges.entry((a.min(b), a.max(b))).or_insert(next);
        }
    }
    edges
}

fn double_edges(
    kind: SurfaceKind,
    square: &SquareMesh,
    nodes: &BoundaryNodes,
    classes: &VertexClasses,
) -> Vec<SimplicialDefect> {
    let edges = square_edges(square);
    // Square edges glued by the side maps share a union-find root.
    let mut glued = UnionFind::<usize>::new(edges.len());
    let lookup = |[p, q]: [(u32, u32); 2]| {
        let (a, b) = (nodes.at(p)?, nodes.at(q)?);
        edges.get(&(a.min(b), a.max(b))).copied()
    };
    for gluing in kind.gluings() {
        for (s, t) in gluing.segment_pairs(square.n) {
            // A side segment the mesh lacks is not glued; the missing edge
            // itself is the mesher's fault and shows as a boundary mismatch.
            if let (Some(x), Some(y)) = (lookup(s), lookup(t)) {
                glued.union(x, y);
            }
        }
    }
    let mut first_on_pair: BTreeMap<(ClassId, ClassId), ((u32, u32), usize)> = BTreeMap::new();
    let mut out = Vec::new();
    for (&(a, b), &e) in &edges {
        let (ca, cb) = (classes.class_of(a), classes.class_of(b));
        let key = (ca.min(cb), ca.max(cb));
        match first_on_pair.get(&key) {
            None => {
                first_on_pair.insert(key, ((a, b), e));
            }
            Some(&(first, fe)) if !glued.equiv(fe, e) => {
                out.push(SimplicialDefect::DoubleEdge {
                    classes: key,
                    edges: [first, (a, b)],
                });
            }
            Some(_) => {}
        }
    }
    out
}

fn duplicate_faces(square: &SquareMesh, classes: &VertexClasses) -> Vec<SimplicialDefect> {
    let mut first: BTreeMap<[ClassId; 3], usize> = BTreeMap::new();
    let mut out = Vec::new();
    for (face, tri) in square.triangles.iter().enumerate() {
        let mut key = tri.map(|v| classes.class_of(v));
        key.sort_unstable();
        if let Some(&same_as) = first.get(&key) {
            out.push(SimplicialDefect::DuplicateFace { face, same_as });
        } else {
            first.insert(key, face);
        }
    }
    out
}

/// The quotient mesh: one vertex per class at `positions[class]`, one face
/// per square triangle (same order, same winding, corners replaced by their
/// classes).
///
/// # Errors
/// Only the builder's size limits.
pub fn quotient_mesh(
    square: &SquareMesh,
    classes: &VertexClasses,
    positions: Vec<DVec3>,
) -> Result<Mesh, BuildError> {
    let faces: Vec<[u32; 3]> = square
        .triangles
        .iter()
        .map(|t| t.map(|v| classes.class_of(v).0))
        .collect();
    Mesh::from_triangles(positions, &faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::square::{GridMesher, SquareMesher};

    fn defects(kind: SurfaceKind, sq: &SquareMesh) -> Vec<SimplicialDefect> {
        let nodes = BoundaryNodes::locate(sq).unwrap();
        let classes = VertexClasses::new(kind, sq, &nodes).unwrap();
        simplicial_defects(kind, sq, &nodes, &classes)
    }

    #[test]
    fn rp2_corner_triangles_are_a_duplicate_face_without_treatment() {
        // The pitfall of DESIGN.md: one triangle in each corner of the square.
        let sq = GridMesher.mesh_square(6).unwrap();
        let d = defects(SurfaceKind::Rp2, &sq);
        let corner_right = sq.fan(6)[0].0; // corner (1,0)
        let corner_top = sq.fan(6 * 7)[0].0; // corner (0,1)
        let (a, b) = (corner_right.min(corner_top), corner_right.max(corner_top));
        assert!(
            d.contains(&SimplicialDefect::DuplicateFace {
                face: b,
                same_as: a
            }),
            "{d:?}"
        );
    }

    #[test]
    fn the_sphere_fold_corner_is_pinched_without_treatment() {
        let sq = GridMesher.mesh_square(6).unwrap();
        let d = defects(SurfaceKind::Sphere, &sq);
        let fold = sq.fan(0)[0].0;
        assert!(
            d.iter()
                .any(|x| matches!(x, SimplicialDefect::PinchedFace { face, .. } if *face == fold)),
            "{d:?}"
        );
    }

    #[test]
    fn a_fine_torus_grid_is_simplicial_and_a_coarse_one_is_not() {
        assert_eq!(
            defects(SurfaceKind::Torus, &GridMesher.mesh_square(6).unwrap()),
            vec![]
        );
        let coarse = defects(SurfaceKind::Torus, &GridMesher.mesh_square(2).unwrap());
        assert!(
            coarse
                .iter()
                .any(|d| matches!(d, SimplicialDefect::DoubleEdge { .. })),
            "{coarse:?}"
        );
    }

    #[test]
    fn glued_seam_edges_are_not_double_edges() {
        // Every seam edge of the cylinder lies on a class pair twice (once per
        // side); none of those may be reported.
        assert_eq!(
            defects(SurfaceKind::Cylinder, &GridMesher.mesh_square(5).unwrap()),
            vec![]
        );
        assert_eq!(
            defects(SurfaceKind::Klein, &GridMesher.mesh_square(5).unwrap()),
            vec![]
        );
    }
}
