//! Walks that read like prose: the half-edges of a face, the half-edges
//! leaving a vertex, the boundary loops.

use super::{FaceId, FaceList, HalfEdgeId, Mesh, VertexId};

/// The half-edges of a face (or of a boundary loop), following `next`.
#[derive(Clone)]
pub struct FaceHalfEdges<'m> {
    mesh: &'m Mesh,
    start: HalfEdgeId,
    cur: Option<HalfEdgeId>,
}

impl Iterator for FaceHalfEdges<'_> {
    type Item = HalfEdgeId;
    fn next(&mut self) -> Option<HalfEdgeId> {
        let h = self.cur?;
        let n = self.mesh.next(h);
        self.cur = (n != self.start).then_some(n);
        Some(h)
    }
}

/// The half-edges leaving a vertex, one per corner at the vertex (boundary
/// gaps included), in rotational order.
///
/// A corner is a pair (`prev(c)`, `c`) with `c` leaving the vertex. The
/// walk crosses from corner to corner through twins; across a flipped twin
/// the next corner is entered through its other side, so the walk keeps
/// turning the same way round the vertex even where the faces' windings
/// disagree (a Möbius band's seam). On a consistently oriented mesh it is
/// the usual `c → twin(prev(c))`.
#[derive(Clone)]
pub struct Outgoing<'m> {
    mesh: &'m Mesh,
    start: Option<(HalfEdgeId, bool)>,
    /// The current corner and whether it was entered through `c` (true) or
    /// through `prev(c)`.
    cur: Option<(HalfEdgeId, bool)>,
    remaining: usize,
}

impl Iterator for Outgoing<'_> {
    type Item = HalfEdgeId;
    fn next(&mut self) -> Option<HalfEdgeId> {
        let (c, entered_by_out) = self.cur?;
        self.remaining = self.remaining.checked_sub(1)?;
        let m = self.mesh;
        let (leave, leave_at_dest) = if entered_by_out {
            (m.prev(c), true)
        } else {
            (c, false)
        };
        let t = m.twin(leave);
        let t_at_dest = leave_at_dest ^ !m.is_twin_flipped(leave);
        let next = if t_at_dest {
            (m.next(t), false)
        } else {
            (t, true)
        };
        self.cur = (Some(next) != self.start).then_some(next);
        Some(c)
    }
}

/// One closed loop of free half-edges.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoundaryLoop {
    /// The loop's free half-edges, each followed by its `next`.
    pub halfedges: Vec<HalfEdgeId>,
}

impl BoundaryLoop {
    /// How many half-edges (and vertex visits) the loop has.
    pub fn len(&self) -> usize {
        self.halfedges.len()
    }
    /// Whether the loop has no half-edges (never, for a loop the mesh returns).
    pub fn is_empty(&self) -> bool {
        self.halfedges.is_empty()
    }
}

impl Mesh {
    /// The sides of `f`, starting at its first side.
    ///
    /// ```
    /// use chimesh::{glam::DVec3, FaceId, Mesh};
    ///
    /// let mesh = Mesh::from_triangles(vec![DVec3::ZERO, DVec3::X, DVec3::Y], &[[0, 1, 2]])?;
    /// let f = FaceId::new(0);
    /// let origins: Vec<usize> = mesh.face_halfedges(f).map(|h| mesh.origin(h).index()).collect();
    /// assert_eq!(origins, [0, 1, 2]);
    /// assert!(mesh.face_halfedges(f).all(|h| mesh.face(h) == Some(f)));
    /// # Ok::<(), chimesh::mesh::BuildError>(())
    /// ```
    pub fn face_halfedges(&self, f: FaceId) -> FaceHalfEdges<'_> {
        self.loop_from(self.face_halfedge(f))
    }

    /// The `next`-cycle through `h`: a face's sides or a boundary loop.
    pub fn loop_from(&self, h: HalfEdgeId) -> FaceHalfEdges<'_> {
        FaceHalfEdges {
            mesh: self,
            start: h,
            cur: Some(h),
        }
    }

    /// The corners of `f`, in winding order from its first vertex.
    pub fn face_vertices(&self, f: FaceId) -> impl Iterator<Item = VertexId> + '_ {
        self.face_halfedges(f).map(|h| self.origin(h))
    }

    /// How many sides (and corners) face `f` has.
    pub fn face_degree(&self, f: FaceId) -> usize {
        self.face_halfedges(f).count()
    }

    /// Half-edges leaving `v`, starting at its anchor (a boundary one when
    /// `v` is on the boundary). Empty for an isolated vertex.
    ///
    /// ```
    /// use chimesh::{glam::DVec3, FaceList, Mesh, VertexId};
    ///
    /// // A fan of three triangles round vertex 0, open between 1 and 4.
    /// let positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y, -DVec3::X, -DVec3::Y];
    /// let faces = FaceList::from_triangles(&[[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
    /// let mesh = Mesh::from_faces(positions, &faces)?;
    /// let centre = VertexId::new(0);
    /// // One half-edge per corner: three faces and the boundary gap.
    /// let out: Vec<_> = mesh.outgoing(centre).collect();
    /// assert_eq!(out.len(), 4);
    /// assert!(out.iter().all(|&h| mesh.origin(h) == centre));
    /// assert_eq!(out.iter().filter(|&&h| mesh.is_boundary(h)).count(), 1);
    /// # Ok::<(), chimesh::mesh::BuildError>(())
    /// ```
    pub fn outgoing(&self, v: VertexId) -> Outgoing<'_> {
        let start = self.vertex_halfedge(v).map(|h| (h, true));
        Outgoing {
            mesh: self,
            start,
            cur: start,
            remaining: 2 * self.n_halfedges(),
        }
    }

    /// Vertices joined to `v` by an edge, in rotational order (a vertex may
    /// repeat where faces meet it more than once).
    pub fn neighbours(&self, v: VertexId) -> impl Iterator<Item = VertexId> + '_ {
        self.outgoing(v).map(|h| self.dest(h))
    }

    /// A half-edge from `from` to `to` among the corners reachable round
    /// `from`, if any.
    pub fn find_halfedge(&self, from: VertexId, to: VertexId) -> Option<HalfEdgeId> {
        self.outgoing(from).find(|&h| self.dest(h) == to)
    }

    /// Every loop of free half-edges (true boundary and cut sides), each
    /// starting at its smallest half-edge id, in order of that id.
    pub fn free_loops(&self) -> Vec<BoundaryLoop> {
        let mut seen = vec![false; self.n_halfedges()];
        let mut loops = Vec::new();
        for h in self.halfedges() {
            if seen[h.index()] || self.face(h).is_some() {
                continue;
            }
            let halfedges: Vec<HalfEdgeId> = self.loop_from(h).collect();
            for &x in &halfedges {
                seen[x.index()] = true;
            }
            loops.push(BoundaryLoop { halfedges });
        }
        loops
    }

    /// The boundary loops of the surface: loops of free half-edges that
    /// contain at least one true boundary half-edge (loops made only of cut
    /// sides of non-manifold edges are not boundary).
    ///
    /// ```
    /// use chimesh::SurfaceKind;
    ///
    /// // A cylinder has two boundary circles, a torus none.
    /// let cylinder = chimesh::glue(SurfaceKind::Cylinder, 0.25)?;
    /// assert_eq!(cylinder.boundary_loops().len(), 2);
    /// let torus = chimesh::glue(SurfaceKind::Torus, 0.25)?;
    /// assert!(torus.boundary_loops().is_empty());
    /// # Ok::<(), chimesh::Error>(())
    /// ```
    pub fn boundary_loops(&self) -> Vec<BoundaryLoop> {
        let mut loops = self.free_loops();
        loops.retain(|l| l.halfedges.iter().any(|&h| self.is_boundary(h)));
        loops
    }

    /// The faces back as a face list, in id order, each from its first vertex.
    pub fn to_face_list(&self) -> FaceList {
        let mut list = FaceList::with_capacity(self.n_faces(), self.n_halfedges());
        let mut buf = Vec::new();
        for f in self.faces() {
            buf.clear();
            buf.extend(self.face_vertices(f).map(|v| v.raw()));
            list.push(&buf);
        }
        list
    }
}
