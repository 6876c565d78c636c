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
    PinchedFace {
        /// The square's triangle.
        face: usize,
        /// The class.
        class: ClassId,
    },
    /// Two square edges, not glued to each other, on the same class pair.
    DoubleEdge {
        /// The two classes both edges join.
        classes: (ClassId, ClassId),
        /// The two square edges, as vertex pairs.
        edges: [(u32, u32); 2],
    },
    /// Two triangles on the same three classes.
    DuplicateFace {
        /// The square's triangle.
        face: usize,
        /// The earlier triangle it repeats.
        same_as: usize,
    },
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

/// The faces of `square` that have two corners in one class under `classes`.
pub fn pinched_faces(square: &SquareMesh, classes: &VertexClasses) -> Vec<SimplicialDefect> {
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

fn double_edges(
    kind: SurfaceKind,
    square: &SquareMesh,
    nodes: &BoundaryNodes,
    classes: &VertexClasses,
) -> Vec<SimplicialDefect> {
    let vertex_pair = |[p, q]: [(u32, u32); 2]| Some([nodes.at(p)?, nodes.at(q)?]);
    // Side conformity is checked before gluing; a missing segment simply
    // has nothing to glue.
    let glued = kind.gluings().iter().flat_map(|gluing| {
        gluing
            .segment_pairs(square.n)
            .filter_map(move |(s, t)| Some((vertex_pair(s)?, vertex_pair(t)?)))
    });
    double_edges_glued(square, classes, glued)
}

/// Two square edges on one class pair that `glued` (pairs of segments,
/// each given by its two end vertices) does not identify, one defect per
/// class pair.
pub fn double_edges_glued(
    square: &SquareMesh,
    classes: &VertexClasses,
    glued_segments: impl IntoIterator<Item = ([u32; 2], [u32; 2])>,
) -> Vec<SimplicialDefect> {
    let edges: Vec<(u32, u32)> = square.edges().into_iter().map(|(key, _)| key).collect();
    // Square edges glued by the side maps share a union-find root.
    let mut glued = UnionFind::<usize>::new(edges.len());
    let lookup = |[a, b]: [u32; 2]| edges.binary_search(&(a.min(b), a.max(b))).ok();
    for (s, t) in glued_segments {
        if let (Some(x), Some(y)) = (lookup(s), lookup(t)) {
            glued.union(x, y);
        }
    }
    let class_pair = |e: usize| {
        let (ca, cb) = (classes.class_of(edges[e].0), classes.class_of(edges[e].1));
        (ca.min(cb), ca.max(cb))
    };
    // Edges by class pair, then by id: each run is one vertex pair of the surface.
    let mut order: Vec<usize> = (0..edges.len()).collect();
    order.sort_unstable_by_key(|&e| (class_pair(e), e));
    let mut out = Vec::new();
    for run in order.chunk_by(|&a, &b| class_pair(a) == class_pair(b)) {
        let first = run[0];
        if let Some(&other) = run[1..].iter().find(|&&e| !glued.equiv(first, e)) {
            out.push(SimplicialDefect::DoubleEdge {
                classes: class_pair(first),
                edges: [edges[first], edges[other]],
            });
        }
    }
    out.sort_unstable_by_key(|d| match d {
        SimplicialDefect::DoubleEdge { edges, .. } => edges[1],
        _ => (0, 0),
    });
    out
}

/// The faces of `square` that repeat an earlier one's classes under `classes`.
pub fn duplicate_faces(square: &SquareMesh, classes: &VertexClasses) -> Vec<SimplicialDefect> {
    let key = |f: usize| {
        let mut k = square.triangles[f].map(|v| classes.class_of(v));
        k.sort_unstable();
        k
    };
    let mut order: Vec<usize> = (0..square.triangles.len()).collect();
    order.sort_unstable_by_key(|&f| (key(f), f));
    let mut out: Vec<SimplicialDefect> = order
        .chunk_by(|&a, &b| key(a) == key(b))
        .flat_map(|run| {
            run[1..]
                .iter()
                .map(move |&face| SimplicialDefect::DuplicateFace {
                    face,
                    same_as: run[0],
                })
        })
        .collect();
    out.sort_unstable_by_key(|d| match d {
        SimplicialDefect::DuplicateFace { face, .. } => *face,
        _ => 0,
    });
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
        // The RP² pitfall: one triangle in each corner of the square makes two
        // faces on the same three classes.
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
