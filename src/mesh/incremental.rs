//! Incremental face insertion, as the advancing-front mesher needs it: each
//! new face is twinned against the free half-edges already there and the
//! boundary loops are re-linked locally — no global rebuild.
//!
//! The logic follows OpenMesh's `PolyConnectivity::add_face` (the reference
//! for this operation), with one addition: where a new face touches a vertex
//! that already has several boundary gaps, the caller may say which gap the
//! new corner fills. The mesher knows this geometrically; the topology alone
//! cannot.

use smallvec::SmallVec;

use super::{FaceId, HalfEdgeId, HalfEdgeRecord, Mesh, VertexId};

/// Per-corner scratch: triangles and quads stay on the stack.
type Corners<T> = SmallVec<[T; 6]>;

/// Why a face cannot be added incrementally. The bulk builder
/// ([`Mesh::from_faces`]) accepts all of these configurations; `add_face`
/// keeps the mesh an oriented manifold with boundary.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum AddFaceError {
    #[error("a face needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    #[error("vertex {0} is not in the mesh")]
    NoSuchVertex(VertexId),
    #[error("vertex {0} appears twice in the face")]
    RepeatedVertex(VertexId),
    #[error("vertex {0} is interior: no boundary gap is left for a new face")]
    ComplexVertex(VertexId),
    #[error("edge {0}-{1} already has a face on the side the new face needs")]
    ComplexEdge(VertexId, VertexId),
    #[error("the faces around vertex {0} cannot be re-linked to fit the new face")]
    PatchRelinkFailed(VertexId),
    #[error("gap hint {hint} for vertex {vertex} is not a boundary half-edge leaving it")]
    BadGap { vertex: VertexId, hint: HalfEdgeId },
}

impl Mesh {
    /// Adds a face with the given winding. See [`Mesh::add_face_in_gaps`].
    ///
    /// # Errors
    /// See [`AddFaceError`]; on error the mesh is unchanged.
    pub fn add_face(&mut self, vertices: &[VertexId]) -> Result<FaceId, AddFaceError> {
        self.add_face_in_gaps(vertices, &[])
    }

    /// Adds a face; `gaps[i]`, when given, is the boundary half-edge leaving
    /// `vertices[i]` that ends the gap the new corner goes into (it matters
    /// only where that corner shares no edge with existing faces and the
    /// vertex has several gaps; otherwise the vertex's anchor gap is used).
    ///
    /// # Errors
    /// See [`AddFaceError`]; on error the mesh is unchanged.
    pub fn add_face_in_gaps(
        &mut self,
        vertices: &[VertexId],
        gaps: &[Option<HalfEdgeId>],
    ) -> Result<FaceId, AddFaceError> {
        let n = vertices.len();
        self.check_new_face(vertices, gaps)?;
        // The existing boundary half-edge for each side, if any.
        let mut sides: Corners<Option<HalfEdgeId>> = SmallVec::with_capacity(n);
        for i in 0..n {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            let found = self.find_halfedge(a, b);
            if found.is_some_and(|h| self.face(h).is_some()) {
                return Err(AddFaceError::ComplexEdge(a, b));
            }
            sides.push(found);
        }
        self.add_face_on_sides(vertices, gaps, &sides)
    }

    /// [`Mesh::add_face_in_gaps`] for a caller that already knows, for each
    /// side `vertices[i] → vertices[i+1]`, the free half-edge along it, or
    /// that the edge does not exist yet (`None`). The mesher's front knows
    /// both, which saves a circulation per corner. Given half-edges are
    /// checked; a `None` is trusted (checked in debug builds), which is why
    /// this is crate-private.
    pub(crate) fn add_face_with_sides(
        &mut self,
        vertices: &[VertexId],
        gaps: &[Option<HalfEdgeId>],
        sides: &[Option<HalfEdgeId>],
    ) -> Result<FaceId, AddFaceError> {
        let n = vertices.len();
        debug_assert_eq!(sides.len(), n, "one side per corner");
        self.check_new_face(vertices, gaps)?;
        for (i, side) in sides.iter().enumerate() {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            let fits = match *side {
                Some(h) => {
                    h.index() < self.n_halfedges()
                        && self.face(h).is_none()
                        && self.origin(h) == a
                        && self.dest(h) == b
                }
                None => {
                    debug_assert!(self.find_halfedge(a, b).is_none());
                    true
                }
            };
            if !fits {
                return Err(AddFaceError::ComplexEdge(a, b));
            }
        }
        self.add_face_on_sides(vertices, gaps, sides)
    }

    /// The shared second half of face insertion, once each side's existing
    /// free half-edge (or its absence) is known.
    fn add_face_on_sides(
        &mut self,
        vertices: &[VertexId],
        gaps: &[Option<HalfEdgeId>],
        sides: &[Option<HalfEdgeId>],
    ) -> Result<FaceId, AddFaceError> {
        let n = vertices.len();
        let mut next_cache: SmallVec<[(HalfEdgeId, HalfEdgeId); 18]> = SmallVec::new();
        self.relink_patches(vertices, sides, &mut next_cache)?;

        let mut inner: Corners<HalfEdgeId> = SmallVec::with_capacity(n);
        for (i, side) in sides.iter().enumerate() {
            let h = match *side {
                Some(h) => h,
                None => self.new_edge(vertices[i], vertices[(i + 1) % n]),
            };
            inner.push(h);
        }
        let face = FaceId::new(self.face_start.len());
        self.face_start.push(inner[0].raw());

        // Vertices whose anchor the new face covers (usually none).
        let mut needs_adjust: Corners<VertexId> = SmallVec::new();
        for i in 0..n {
            let ii = (i + 1) % n;
            let v = vertices[ii];
            let (inner_prev, inner_next) = (inner[i], inner[ii]);
            let (prev_new, next_new) = (sides[i].is_none(), sides[ii].is_none());
            if prev_new || next_new {
                let outer_prev = self.twin(inner_next);
                let outer_next = self.twin(inner_prev);
                match (prev_new, next_new) {
                    (true, false) => {
                        let boundary_prev = self.prev(inner_next);
                        next_cache.push((boundary_prev, outer_next));
                        self.vertex_out[v.index()] = outer_next.raw();
                    }
                    (false, true) => {
                        let boundary_next = self.next(inner_prev);
                        next_cache.push((outer_prev, boundary_next));
                        self.vertex_out[v.index()] = boundary_next.raw();
                    }
                    _ => match gaps.get(ii).copied().flatten().or(self.vertex_halfedge(v)) {
                        None => {
                            self.vertex_out[v.index()] = outer_next.raw();
                            next_cache.push((outer_prev, outer_next));
                        }
                        Some(boundary_next) => {
                            let boundary_prev = self.prev(boundary_next);
                            next_cache.push((boundary_prev, outer_next));
                            next_cache.push((outer_prev, boundary_next));
                        }
                    },
                }
                next_cache.push((inner_prev, inner_next));
            } else {
                if self.vertex_out[v.index()] == inner_next.raw() {
                    needs_adjust.push(v);
                }
            }
            self.halfedges[inner_prev.index()].face = face.raw();
        }
        for (a, b) in next_cache {
            self.halfedges[a.index()].next = b.raw();
            self.halfedges[b.index()].prev = a.raw();
        }
        for v in needs_adjust {
            self.adjust_anchor(v);
        }
        Ok(face)
    }

    fn check_new_face(
        &self,
        vertices: &[VertexId],
        gaps: &[Option<HalfEdgeId>],
    ) -> Result<(), AddFaceError> {
        if vertices.len() < 3 {
            return Err(AddFaceError::TooFewVertices(vertices.len()));
        }
        for (i, &v) in vertices.iter().enumerate() {
            if v.index() >= self.n_vertices() {
                return Err(AddFaceError::NoSuchVertex(v));
            }
            if vertices[..i].contains(&v) {
                return Err(AddFaceError::RepeatedVertex(v));
            }
            if !self.is_boundary_vertex(v) {
                return Err(AddFaceError::ComplexVertex(v));
            }
            if let Some(Some(hint)) = gaps.get(i) {
                let ok = hint.index() < self.n_halfedges()
                    && self.face(*hint).is_none()
                    && self.origin(*hint) == v;
                if !ok {
                    return Err(AddFaceError::BadGap {
                        vertex: v,
                        hint: *hint,
                    });
                }
            }
        }
        Ok(())
    }

    /// Where two consecutive sides already exist but are not consecutive on
    /// their boundary loop, moves the patch between them to another gap.
    fn relink_patches(
        &self,
        vertices: &[VertexId],
        sides: &[Option<HalfEdgeId>],
        next_cache: &mut SmallVec<[(HalfEdgeId, HalfEdgeId); 18]>,
    ) -> Result<(), AddFaceError> {
        let n = vertices.len();
        for i in 0..n {
            let ii = (i + 1) % n;
            let (Some(inner_prev), Some(inner_next)) = (sides[i], sides[ii]) else {
                continue;
            };
            if self.next(inner_prev) == inner_next {
                continue;
            }
            let outer_prev = self.twin(inner_next);
            let mut boundary_prev = outer_prev;
            let mut guard = self.n_halfedges();
            loop {
                boundary_prev = self.twin(self.next(boundary_prev));
                guard = guard
                    .checked_sub(1)
                    .ok_or(AddFaceError::PatchRelinkFailed(vertices[ii]))?;
                if self.face(boundary_prev).is_none() && boundary_prev != inner_prev {
                    break;
                }
            }
            let boundary_next = self.next(boundary_prev);
            if boundary_next == inner_next {
                return Err(AddFaceError::PatchRelinkFailed(vertices[ii]));
            }
            let patch_start = self.next(inner_prev);
            let patch_end = self.prev(inner_next);
            next_cache.push((boundary_prev, patch_start));
            next_cache.push((patch_end, boundary_next));
            next_cache.push((inner_prev, inner_next));
        }
        Ok(())
    }

    /// A new edge a–b: returns the half-edge a → b; its twin b → a is free.
    fn new_edge(&mut self, a: VertexId, b: VertexId) -> HalfEdgeId {
        let h = self.halfedges.len() as u32;
        let edge = self.edge_rep.len() as u32;
        self.edge_rep.push(h);
        self.halfedges.push(HalfEdgeRecord {
            origin: a.raw(),
            twin: h + 1,
            edge,
            ..HalfEdgeRecord::EMPTY
        });
        self.halfedges.push(HalfEdgeRecord {
            origin: b.raw(),
            twin: h,
            edge,
            ..HalfEdgeRecord::EMPTY
        });
        self.flags.extend([0, 0]);
        HalfEdgeId(h)
    }

    /// Points `v`'s anchor at a boundary half-edge leaving it, if there is one.
    fn adjust_anchor(&mut self, v: VertexId) {
        if let Some(h) = self.outgoing(v).find(|&h| self.face(h).is_none()) {
            self.vertex_out[v.index()] = h.raw();
        }
    }
}
