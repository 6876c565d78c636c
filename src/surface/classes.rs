//! Vertex equivalence classes: a union-find over the square's boundary nodes
//! under the side maps. Interior vertices are classes of their own.

use petgraph::unionfind::UnionFind;

use super::kind::{Gluing, Lattice, SurfaceKind};
use super::square::{BoundaryNodes, SquareMesh};
use super::SurfaceError;

/// A vertex of the glued surface: one class of square vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ClassId(pub u32);

impl ClassId {
    /// The class's index (the quotient mesh's vertex id).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The partition of the square's vertices into surface vertices. Classes are
/// numbered in order of their smallest member, so the numbering depends only
/// on the square mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexClasses {
    class_of: Vec<ClassId>,
    /// Members of class `c`: `members[offsets[c]..offsets[c + 1]]`, ascending.
    offsets: Vec<u32>,
    members: Vec<u32>,
}

impl VertexClasses {
    /// Glues the boundary nodes of `square` under the side maps of `kind`.
    ///
    /// # Errors
    /// [`SurfaceError::MissingPartner`] when a side node's image under a side
    /// map is not a node of the mesh.
    pub fn new(
        kind: SurfaceKind,
        square: &SquareMesh,
        nodes: &BoundaryNodes,
    ) -> Result<Self, SurfaceError> {
        let mut pairs = Vec::new();
        for gluing in kind.gluings() {
            for (a, b) in gluing.node_pairs(square.n) {
                pairs.push((node(nodes, gluing, a, b)?, node(nodes, gluing, b, a)?));
            }
        }
        Ok(Self::from_pairs(square.points.len(), pairs))
    }

    /// The classes of `n_points` vertices under the identifications `pairs`
    /// (vertex ids, each `< n_points`): the shared core of every gluing.
    pub fn from_pairs(n_points: usize, pairs: impl IntoIterator<Item = (u32, u32)>) -> Self {
        let mut uf = UnionFind::<u32>::new(n_points);
        for (a, b) in pairs {
            uf.union(a, b);
        }
        Self::from_labels(&uf.into_labeling())
    }

    fn from_labels(root: &[u32]) -> Self {
        let mut class_of_root = vec![u32::MAX; root.len()];
        let mut class_of = Vec::with_capacity(root.len());
        let mut next = 0u32;
        for &r in root {
            let c = &mut class_of_root[r as usize];
            if *c == u32::MAX {
                *c = next;
                next += 1;
            }
            class_of.push(ClassId(*c));
        }
        let mut offsets = vec![0u32; next as usize + 1];
        for c in &class_of {
            offsets[c.index() + 1] += 1;
        }
        for i in 1..offsets.len() {
            offsets[i] += offsets[i - 1];
        }
        let mut fill = offsets.clone();
        let mut members = vec![0u32; class_of.len()];
        for (v, c) in class_of.iter().enumerate() {
            members[fill[c.index()] as usize] = v as u32;
            fill[c.index()] += 1;
        }
        Self {
            class_of,
            offsets,
            members,
        }
    }

    /// The class of the square's vertex `square_vertex`.
    pub fn class_of(&self, square_vertex: u32) -> ClassId {
        self.class_of[square_vertex as usize]
    }

    /// How many classes.
    pub fn count(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The square vertices in class `c`, ascending.
    pub fn members(&self, c: ClassId) -> &[u32] {
        &self.members[self.offsets[c.index()] as usize..self.offsets[c.index() + 1] as usize]
    }

    /// The smallest member: the one whose square position stands for the class.
    pub fn representative(&self, c: ClassId) -> u32 {
        self.members(c)[0]
    }

    /// Every class, in index order.
    pub fn classes(&self) -> impl ExactSizeIterator<Item = ClassId> {
        (0..self.count() as u32).map(ClassId)
    }
}

/// The node at `at`, or the error naming its partner at `partner`.
fn node(
    nodes: &BoundaryNodes,
    gluing: &Gluing,
    at: Lattice,
    partner: Lattice,
) -> Result<u32, SurfaceError> {
    nodes.at(at).ok_or_else(|| {
        let n = f64::from(nodes.n);
        SurfaceError::MissingPartner {
            partner: nodes.at(partner),
            at: (f64::from(partner.0) / n, f64::from(partner.1) / n),
            missing: (f64::from(at.0) / n, f64::from(at.1) / n),
            map: gluing.formula,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::square::{GridMesher, SquareMesher};

    fn classes(kind: SurfaceKind, n: u32) -> (SquareMesh, VertexClasses) {
        let sq = GridMesher.mesh_square(n).unwrap();
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let c = VertexClasses::new(kind, &sq, &nodes).unwrap();
        (sq, c)
    }

    /// Grid vertex at lattice point (i, j).
    fn at(n: u32, i: u32, j: u32) -> u32 {
        j * (n + 1) + i
    }

    #[test]
    fn class_counts_match_the_gluing() {
        let n = 5;
        let interior = (n - 1) * (n - 1);
        let expect = [
            (SurfaceKind::Disk, (n + 1) * (n + 1)),
            (SurfaceKind::Cylinder, n * (n + 1)),
            (SurfaceKind::Mobius, n * (n + 1)),
            (SurfaceKind::Torus, n * n),
            (SurfaceKind::Klein, n * n),
            // Sides: n − 1 inner nodes on each of two glued pairs, plus 2 corner classes.
            (SurfaceKind::Rp2, interior + 2 * (n - 1) + 2),
            // Two folded sides of n − 1 inner nodes, plus corners {(0,0)}, {(1,1)}, {(1,0),(0,1)}.
            (SurfaceKind::Sphere, interior + 2 * (n - 1) + 3),
        ];
        for (kind, want) in expect {
            assert_eq!(classes(kind, n).1.count(), want as usize, "{kind}");
        }
    }

    #[test]
    fn corner_classes() {
        let n = 4;
        let corners = [at(n, 0, 0), at(n, n, 0), at(n, n, n), at(n, 0, n)];
        let partition = |kind| {
            let (_, c) = classes(kind, n);
            corners.map(|v| c.class_of(v).0)
        };
        let same = |p: [u32; 4], i: usize, j: usize| p[i] == p[j];
        let t = partition(SurfaceKind::Torus);
        assert!(same(t, 0, 1) && same(t, 1, 2) && same(t, 2, 3));
        let k = partition(SurfaceKind::Klein);
        assert!(same(k, 0, 1) && same(k, 1, 2) && same(k, 2, 3));
        let r = partition(SurfaceKind::Rp2);
        assert!(same(r, 0, 2) && same(r, 1, 3) && !same(r, 0, 1));
        let s = partition(SurfaceKind::Sphere);
        assert!(same(s, 1, 3) && !same(s, 0, 2) && !same(s, 0, 1) && !same(s, 2, 1));
        let m = partition(SurfaceKind::Mobius);
        assert!(same(m, 0, 2) && same(m, 1, 3) && !same(m, 0, 1));
    }

    #[test]
    fn members_are_ascending_and_the_numbering_follows_them() {
        let (_, c) = classes(SurfaceKind::Klein, 4);
        let mut last_rep = None;
        for class in c.classes() {
            let m = c.members(class);
            assert!(m.windows(2).all(|w| w[0] < w[1]));
            assert!(m.iter().all(|&v| c.class_of(v) == class));
            assert!(last_rep < Some(c.representative(class)));
            last_rep = Some(c.representative(class));
        }
    }

    #[test]
    fn a_node_without_partner_is_an_error() {
        let mut sq = GridMesher.mesh_square(4).unwrap();
        // Slide the right side's node (1, 1/4) to (1, 0.3): still on the side, but off the lattice
        // is caught earlier, so instead remove it from the boundary by moving it inside.
        let v = at(4, 4, 1);
        sq.points[v as usize].x = 0.9;
        let nodes = BoundaryNodes::locate(&sq).unwrap();
        let err = VertexClasses::new(SurfaceKind::Cylinder, &sq, &nodes).unwrap_err();
        match err {
            SurfaceError::MissingPartner { partner, map, .. } => {
                assert_eq!(partner, Some(at(4, 0, 1)));
                assert_eq!(map, "(0,y) ~ (1,y)");
            }
            other => panic!("unexpected {other}"),
        }
    }
}
