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
#[non_exhaustive]
pub enum AddFaceError {
    /// Fewer than three corners (how many).
    #[error("a face needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    /// A corner names a vertex the mesh does not have.
    #[error("vertex {0} is not in the mesh")]
    NoSuchVertex(VertexId),
    /// A vertex occurs twice in the face.
    #[error("vertex {0} appears twice in the face")]
    RepeatedVertex(VertexId),
    /// The vertex is surrounded by faces: no gap is left for the new one.
    #[error("vertex {0} is interior: no boundary gap is left for a new face")]
    ComplexVertex(VertexId),
    /// The edge already has a face on the side the new face needs.
    #[error("edge {0}-{1} already has a face on the side the new face needs")]
    ComplexEdge(VertexId, VertexId),
    /// The side runs along a non-manifold edge, which is stored cut open:
    /// its free half-edges are cuts, not boundary, and a face there would
    /// be one more side the edge does not list.
    #[error(
        "edge {0}-{1} is non-manifold (cut open): a face cannot be added along it incrementally"
    )]
    NonManifoldEdge(VertexId, VertexId),
    /// Round the vertex some twin is flipped or some edge is a self-loop:
    /// the re-linking assumes an oriented neighbourhood without loops.
    #[error("the faces round vertex {0} are glued orientation-reversingly or along a self-loop: add_face cannot re-link there")]
    TwistedVertex(VertexId),
    /// The fans round the vertex cannot be reordered to make room.
    #[error("the faces around vertex {0} cannot be re-linked to fit the new face")]
    PatchRelinkFailed(VertexId),
    /// The gap hint is not a boundary half-edge leaving the vertex.
    #[error("gap hint {hint} for vertex {vertex} is not a boundary half-edge leaving it")]
    BadGap {
        /// The vertex the face needs a gap at.
        vertex: VertexId,
        /// The half-edge given as its gap.
        hint: HalfEdgeId,
    },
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
            if let Some(h) = found {
                self.check_free_side(h, a, b)?;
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
            match *side {
                Some(h) => {
                    let runs_a_to_b =
                        h.index() < self.n_halfedges() && self.origin(h) == a && self.dest(h) == b;
                    if !runs_a_to_b {
                        return Err(AddFaceError::ComplexEdge(a, b));
                    }
                    self.check_free_side(h, a, b)?;
                }
                None => debug_assert!(self.find_halfedge(a, b).is_none()),
            }
        }
        self.add_face_on_sides(vertices, gaps, sides)
    }

    /// Whether some corner round `v` has a flipped side or a self-loop.
    fn is_twisted_at(&self, v: VertexId) -> bool {
        self.outgoing(v).any(|h| {
            let p = self.prev(h);
            self.is_twin_flipped(h)
                || self.is_twin_flipped(p)
                || self.dest(h) == v
                || self.origin(p) == v
        })
    }

    /// An existing half-edge `a → b` the new face would take as its side:
    /// it must be free, and a true boundary — a cut stands for one face side
    /// of a non-manifold edge, which lists its sides and keeps one free cut
    /// per side, so giving it a face would break invariant 6.
    fn check_free_side(&self, h: HalfEdgeId, a: VertexId, b: VertexId) -> Result<(), AddFaceError> {
        if self.is_non_manifold_edge(self.edge(h)) {
            return Err(AddFaceError::NonManifoldEdge(a, b));
        }
        if self.face(h).is_some() {
            return Err(AddFaceError::ComplexEdge(a, b));
        }
        Ok(())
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
        let spare = self.relink_patches(vertices, sides, &mut next_cache)?;
        // Only a mesh with cuts or bulk-built pinches can leave a corner
        // anchored where the circulator alone cannot fix it.
        let old_anchors: Corners<u32> = if self.non_manifold.is_empty() && !self.pinched {
            SmallVec::new()
        } else {
            vertices
                .iter()
                .map(|v| self.vertex_out[v.index()])
                .collect()
        };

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
                    // Where a patch moved, the gap it moved into stays open
                    // (and may lie in a fan the circulator could not reach
                    // once this corner closes its own fan round `v`).
                    match spare[ii] {
                        Some(gap) => self.vertex_out[v.index()] = gap.raw(),
                        None => needs_adjust.push(v),
                    }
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
        for (&v, &old) in vertices.iter().zip(&old_anchors) {
            self.settle_anchor(v, old);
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
            // A gap of either kind takes a corner: one between cuts leaves
            // the new face touching the non-manifold part at a vertex only.
            if self
                .vertex_halfedge(v)
                .is_some_and(|h| self.face(h).is_some())
            {
                return Err(AddFaceError::ComplexVertex(v));
            }
            if self.twisted && self.is_twisted_at(v) {
                return Err(AddFaceError::TwistedVertex(v));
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
    /// Returns, per corner, the free half-edge leaving it that ends that
    /// other gap (it stays free).
    fn relink_patches(
        &self,
        vertices: &[VertexId],
        sides: &[Option<HalfEdgeId>],
        next_cache: &mut SmallVec<[(HalfEdgeId, HalfEdgeId); 18]>,
    ) -> Result<Corners<Option<HalfEdgeId>>, AddFaceError> {
        let n = vertices.len();
        let mut spare: Corners<Option<HalfEdgeId>> = SmallVec::from_elem(None, n);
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
            spare[ii] = Some(boundary_next);
        }
        Ok(spare)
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

    /// Points `v`'s anchor at a free half-edge leaving it, a true boundary
    /// one if there is one (invariant 7), when its circulator finds any.
    fn adjust_anchor(&mut self, v: VertexId) {
        let mut best = None;
        for h in self.outgoing(v).filter(|&h| self.face(h).is_none()) {
            if self.is_boundary(h) {
                best = Some(h);
                break;
            }
            best = best.or(Some(h));
        }
        if let Some(h) = best {
            self.vertex_out[v.index()] = h.raw();
        }
    }

    /// Invariant 7 at corner `v` of a face just added (anchored at `old`
    /// before), on a mesh with cuts or bulk-built pinches: the anchor must
    /// be free if any half-edge leaving `v` is, and a true boundary one if
    /// any is. The old anchor, if still such, is kept; else the circulator
    /// looks; else, where `v` may have fans it cannot reach, the whole mesh.
    fn settle_anchor(&mut self, v: VertexId, old: u32) {
        let Some(anchor) = self.vertex_halfedge(v) else {
            return;
        };
        if self.is_boundary(anchor) {
            return;
        }
        let old = HalfEdgeId::from_raw(old).filter(|&h| self.is_boundary(h) && self.origin(h) == v);
        if let Some(h) = old {
            self.vertex_out[v.index()] = h.raw();
            return;
        }
        self.adjust_anchor(v);
        let anchor = HalfEdgeId(self.vertex_out[v.index()]);
        if self.pinched && !self.is_boundary(anchor) {
            // Rare (a fan closed at a vertex pinched in the input) and O(H).
            let leaving = |h: &HalfEdgeId| self.origin(*h) == v && self.face(*h).is_none();
            let best = self
                .halfedges()
                .filter(leaving)
                .find(|&h| self.is_boundary(h))
                .or_else(|| self.halfedges().find(leaving));
            if let Some(h) = best {
                self.vertex_out[v.index()] = h.raw();
            }
        }
    }
}
