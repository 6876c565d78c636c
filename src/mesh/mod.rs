//! The half-edge mesh: one structure for every surface chimesh touches —
//! planar triangulations under construction, closed and bordered surfaces,
//! non-orientable quotients (Möbius band, Klein bottle, RP²) and
//! non-manifold complexes read from files.
//!
//! # Representation
//!
//! Every face of degree *d* owns *d* **face half-edges**, one per side, linked
//! into a cycle by `next`/`prev`. Each half-edge has an `origin` vertex and a
//! `twin`. A side that no other face shares gets a **free half-edge** (no
//! face) as its twin; free half-edges are linked by `next` into closed
//! **boundary loops**, so "the boundary of the mesh" is a walk like any face.
//! The advancing-front mesher uses exactly these loops as its front.
//!
//! **Non-orientable gluing** is stored with an explicit orientation bit per
//! half-edge pair (as in geometry-central's general `SurfaceMesh`): `twin` is
//! always an involution, and [`Mesh::is_twin_flipped`] says whether the twin
//! runs the *same* way along the edge (both half-edges leave the same vertex).
//! We chose the bit over generalized maps (darts with three involutions)
//! because it keeps the familiar half-edge vocabulary (`next`, `twin`,
//! `origin`), costs one byte per half-edge, and degenerates to the ordinary
//! structure on oriented meshes: all the usual circulators work unchanged
//! where no bit is set, and every face of a Möbius band, Klein bottle or RP²
//! is kept as given, with its own winding. OpenMesh refuses such faces.
//!
//! **Non-manifold edges** (three or more faces on one vertex pair) are stored
//! *cut open*: each face side gets a private free half-edge flagged as a
//! *cut* (not a true boundary), and all of them share one [`EdgeId`]. The
//! half-edge connectivity is then that of a manifold with boundary (the
//! complex cut along its singular edges), while vertex and edge ids record
//! the true complex, so counts, χ and homology are computed on the complex
//! itself and a file round trip keeps every face. Non-manifold vertices
//! (fans pinched at one vertex) need nothing special: the bulk builder lets
//! each fan close its own boundary gap (the surface cut open at the pinch),
//! while `add_face` links a new corner into an existing gap as OpenMesh
//! does, which is what the mesher's front needs when it touches itself.
//! A circulator round a pinched vertex visits the fans reachable from its
//! anchor; [`Mesh::problems`] reports the vertex.
//!
//! # Invariants (checked by [`Mesh::validate`])
//!
//! 1. Every stored id is in range; `u32::MAX` means none.
//! 2. `next` and `prev` are inverse permutations of the half-edges; the
//!    cycles of `next` are exactly the face cycles and the boundary loops.
//! 3. All half-edges of one `next`-cycle have the same face (or none).
//!    `face_halfedge(f)` lies on the cycle of `f`.
//! 4. `twin` is a fixed-point-free involution; a half-edge and its twin have
//!    the same edge id, the same flip bit, and run between the same two
//!    vertices — in opposite directions unless flipped.
//! 5. Consecutive half-edges meet: `dest(h) == origin(next(h))`, where the
//!    destination of `h` is read from its twin.
//! 6. An edge of the complex is either *manifold* (exactly one twin pair)
//!    or *non-manifold* (k ≥ 3 face sides, each paired with its own cut
//!    half-edge, all recorded under the edge id).
//! 7. A vertex's anchor half-edge leaves that vertex; it is a free half-edge
//!    whenever the vertex lies on one — a true boundary one (not a cut)
//!    whenever one leaves the vertex — and none exactly when no half-edge
//!    leaves the vertex (an isolated vertex).

mod build;
mod data;
mod face_list;
mod flip;
mod ids;
mod incremental;
mod link;
mod problems;
pub mod quality;
mod split;
mod traverse;
mod validate;

use std::collections::BTreeMap;

use glam::DVec3;

pub use build::BuildError;
pub use data::{EdgeData, ElementData, ElementIndex, FaceData, MeshData, VertexData};
pub use face_list::FaceList;
pub use flip::FlipError;
pub use ids::{EdgeId, FaceId, HalfEdgeId, VertexId};
pub use incremental::AddFaceError;
pub use problems::{DuplicateFace, MeshProblems};
pub use split::SplitError;
pub use traverse::{BoundaryLoop, FaceHalfEdges, Outgoing};
pub use validate::{InvariantViolation, ValidationReport};

use ids::NONE;

const FLIPPED: u8 = 1;
const CUT: u8 = 2;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct HalfEdgeRecord {
    origin: u32,
    next: u32,
    prev: u32,
    twin: u32,
    face: u32,
    edge: u32,
}

impl HalfEdgeRecord {
    const EMPTY: Self = Self {
        origin: NONE,
        next: NONE,
        prev: NONE,
        twin: NONE,
        face: NONE,
        edge: NONE,
    };
}

/// A polygon mesh in half-edge form. See the [module docs](self) for the
/// representation and its invariants.
///
/// Built in bulk from a face list ([`Mesh::from_faces`]) or face by face
/// ([`Mesh::add_face`]); read through handles.
///
/// ```
/// use chimesh::{glam::DVec3, FaceList, Mesh};
///
/// // A square of two triangles.
/// let positions = vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let faces = FaceList::from_triangles(&[[0, 1, 2], [0, 2, 3]]);
/// let mesh = Mesh::from_faces(positions, &faces)?;
/// assert!(mesh.validate().is_ok());
/// assert_eq!((mesh.n_vertices(), mesh.n_edges(), mesh.n_faces()), (4, 5, 2));
/// assert_eq!(mesh.euler_characteristic(), 1);
/// // The diagonal is the one edge with two faces.
/// let inner: Vec<_> = mesh.edges().filter(|&e| mesh.edge_face_count(e) == 2).collect();
/// assert_eq!(inner.len(), 1);
/// let (a, b) = mesh.edge_vertices(inner[0]);
/// assert_eq!((a.index().min(b.index()), a.index().max(b.index())), (0, 2));
/// # Ok::<(), chimesh::mesh::BuildError>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    positions: Vec<DVec3>,
    /// Anchor half-edge per vertex (invariant 7).
    vertex_out: Vec<u32>,
    halfedges: Vec<HalfEdgeRecord>,
    /// `FLIPPED` and `CUT` bits per half-edge.
    flags: Vec<u8>,
    /// First side of each face: the face's vertex list starts at its origin.
    face_start: Vec<u32>,
    /// One half-edge per edge.
    edge_rep: Vec<u32>,
    /// Face sides of each non-manifold edge, in input order.
    non_manifold: BTreeMap<u32, Vec<u32>>,
    /// Some twin pair is flipped or some edge is a self-loop (set by the
    /// bulk builder, never cleared): `add_face`, whose re-linking assumes
    /// an oriented mesh without loops, then checks each corner's
    /// neighbourhood first. Oriented meshes skip that walk.
    twisted: bool,
    /// Some vertex has several gaps, each closed by its own fan (set by
    /// the bulk builder, never cleared): a circulator sees one fan only, so
    /// when `add_face` closes the fan it sees, it looks for the vertex's
    /// other free half-edges in the whole mesh (invariant 7).
    pinched: bool,
    /// Per-element data (constraints, markers, regions); see [`MeshData`].
    data: MeshData,
}

impl Mesh {
    /// An empty mesh.
    pub fn new() -> Self {
        Self::default()
    }

    /// Makes room for about this many more vertices, edges and faces, so a
    /// mesh grown face by face (the mesher) does not copy its arrays as
    /// they double. Untouched reserved pages cost no memory, but they do
    /// count against an address-space limit (`ulimit -v`), so this is a
    /// hint: what cannot be reserved is skipped, never an abort.
    pub fn reserve(&mut self, vertices: usize, edges: usize, faces: usize) {
        // The results are ignored on purpose: the arrays grow as needed.
        let _ = self.positions.try_reserve(vertices);
        let _ = self.vertex_out.try_reserve(vertices);
        let _ = self.halfedges.try_reserve(edges.saturating_mul(2));
        let _ = self.flags.try_reserve(edges.saturating_mul(2));
        let _ = self.edge_rep.try_reserve(edges);
        let _ = self.face_start.try_reserve(faces);
    }

    /// Adds an isolated vertex.
    pub fn add_vertex(&mut self, position: DVec3) -> VertexId {
        let id = VertexId::new(self.positions.len());
        self.positions.push(position);
        self.vertex_out.push(NONE);
        id
    }

    /// The per-element data.
    pub fn data(&self) -> &MeshData {
        &self.data
    }
    /// The per-element data, to change it.
    pub fn data_mut(&mut self) -> &mut MeshData {
        &mut self.data
    }

    /// How many vertices, isolated ones included.
    pub fn n_vertices(&self) -> usize {
        self.positions.len()
    }
    /// How many faces.
    pub fn n_faces(&self) -> usize {
        self.face_start.len()
    }
    /// Distinct undirected edges of the complex (a non-manifold edge counts once).
    pub fn n_edges(&self) -> usize {
        self.edge_rep.len()
    }
    /// How many half-edges, free ones included (see the [module docs](self) for how sides pair up).
    pub fn n_halfedges(&self) -> usize {
        self.halfedges.len()
    }

    /// V − E + F of the whole complex, isolated vertices included.
    pub fn euler_characteristic(&self) -> i64 {
        self.n_vertices() as i64 - self.n_edges() as i64 + self.n_faces() as i64
    }

    /// The position of `v`.
    pub fn position(&self, v: VertexId) -> DVec3 {
        self.positions[v.index()]
    }
    /// Moves `v` to `p`.
    pub fn set_position(&mut self, v: VertexId, p: DVec3) {
        self.positions[v.index()] = p;
    }
    /// Every position, by vertex id.
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }
    /// Every position, to move vertices in place.
    pub fn positions_mut(&mut self) -> &mut [DVec3] {
        &mut self.positions
    }

    #[inline]
    fn he(&self, h: HalfEdgeId) -> &HalfEdgeRecord {
        &self.halfedges[h.index()]
    }

    /// The vertex `h` leaves.
    #[inline]
    pub fn origin(&self, h: HalfEdgeId) -> VertexId {
        VertexId(self.he(h).origin)
    }
    /// The vertex `h` points to.
    #[inline]
    pub fn dest(&self, h: HalfEdgeId) -> VertexId {
        self.origin(self.next(h))
    }
    /// The next half-edge round `h`'s face (or boundary loop).
    #[inline]
    pub fn next(&self, h: HalfEdgeId) -> HalfEdgeId {
        HalfEdgeId(self.he(h).next)
    }
    /// The previous half-edge round `h`'s face (or boundary loop).
    #[inline]
    pub fn prev(&self, h: HalfEdgeId) -> HalfEdgeId {
        HalfEdgeId(self.he(h).prev)
    }
    /// The half-edge on the other side of `h`'s edge.
    #[inline]
    pub fn twin(&self, h: HalfEdgeId) -> HalfEdgeId {
        HalfEdgeId(self.he(h).twin)
    }
    /// The face `h` bounds, or `None` for a free half-edge (boundary or cut).
    #[inline]
    pub fn face(&self, h: HalfEdgeId) -> Option<FaceId> {
        FaceId::from_raw(self.he(h).face)
    }
    /// The edge `h` is a side of.
    #[inline]
    pub fn edge(&self, h: HalfEdgeId) -> EdgeId {
        EdgeId(self.he(h).edge)
    }
    /// True for a free half-edge on the true boundary of the complex
    /// (an edge with exactly one face).
    #[inline]
    pub fn is_boundary(&self, h: HalfEdgeId) -> bool {
        self.he(h).face == NONE && self.flags[h.index()] & CUT == 0
    }
    /// True for a free half-edge that stands for one side of a non-manifold edge.
    #[inline]
    pub fn is_cut(&self, h: HalfEdgeId) -> bool {
        self.flags[h.index()] & CUT != 0
    }
    /// True when `h` and its twin leave the same vertex: the faces on the two
    /// sides of this edge are wound the same way along it (an
    /// orientation-reversing gluing, or a badly wound file).
    #[inline]
    pub fn is_twin_flipped(&self, h: HalfEdgeId) -> bool {
        self.flags[h.index()] & FLIPPED != 0
    }

    /// The first side of `f`; its origin is the face's first vertex.
    pub fn face_halfedge(&self, f: FaceId) -> HalfEdgeId {
        HalfEdgeId(self.face_start[f.index()])
    }
    /// The anchor half-edge leaving `v`: a boundary one when `v` is on the
    /// boundary, none when `v` is isolated.
    pub fn vertex_halfedge(&self, v: VertexId) -> Option<HalfEdgeId> {
        HalfEdgeId::from_raw(self.vertex_out[v.index()])
    }
    /// One half-edge of `e`.
    pub fn edge_halfedge(&self, e: EdgeId) -> HalfEdgeId {
        HalfEdgeId(self.edge_rep[e.index()])
    }
    /// True when `v` has no face.
    pub fn is_isolated(&self, v: VertexId) -> bool {
        self.vertex_out[v.index()] == NONE
    }
    /// True when `v` is isolated or lies on the true boundary of the
    /// complex (a free half-edge that is not a cut leaves it). A vertex whose
    /// only free half-edges are cuts of non-manifold edges is not: the
    /// complex has no boundary there. O(1): invariant 7 anchors `v` at a
    /// true boundary half-edge whenever one leaves it.
    pub fn is_boundary_vertex(&self, v: VertexId) -> bool {
        self.vertex_halfedge(v).is_none_or(|h| self.is_boundary(h))
    }
    /// True when the edge has three or more faces.
    pub fn is_non_manifold_edge(&self, e: EdgeId) -> bool {
        self.non_manifold.contains_key(&e.raw())
    }
    /// Edges with three or more faces, in id order.
    pub fn non_manifold_edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        self.non_manifold.keys().map(|&e| EdgeId(e))
    }

    /// Every vertex id, in order.
    pub fn vertices(&self) -> impl ExactSizeIterator<Item = VertexId> + Clone {
        (0..self.n_vertices() as u32).map(VertexId)
    }
    /// Every face id, in order.
    pub fn faces(&self) -> impl ExactSizeIterator<Item = FaceId> + Clone {
        (0..self.n_faces() as u32).map(FaceId)
    }
    /// Every edge id, in order.
    pub fn edges(&self) -> impl ExactSizeIterator<Item = EdgeId> + Clone {
        (0..self.n_edges() as u32).map(EdgeId)
    }
    /// Every half-edge id, in order.
    pub fn halfedges(&self) -> impl ExactSizeIterator<Item = HalfEdgeId> + Clone {
        (0..self.n_halfedges() as u32).map(HalfEdgeId)
    }

    /// Number of faces on edge `e` (0 is impossible; 1 boundary; 2 interior; 3+ non-manifold).
    pub fn edge_face_count(&self, e: EdgeId) -> usize {
        match self.non_manifold.get(&e.raw()) {
            Some(sides) => sides.len(),
            None => {
                let h = self.edge_halfedge(e);
                usize::from(self.face(h).is_some()) + usize::from(self.face(self.twin(h)).is_some())
            }
        }
    }

    /// The face half-edges on edge `e`, in a fixed order.
    pub fn edge_sides(&self, e: EdgeId) -> Vec<HalfEdgeId> {
        match self.non_manifold.get(&e.raw()) {
            Some(sides) => sides.iter().map(|&h| HalfEdgeId(h)).collect(),
            None => {
                let h = self.edge_halfedge(e);
                [h, self.twin(h)]
                    .into_iter()
                    .filter(|&x| self.face(x).is_some())
                    .collect()
            }
        }
    }

    /// The two end vertices of `e`, smaller id first.
    pub fn edge_vertices(&self, e: EdgeId) -> (VertexId, VertexId) {
        let h = self.edge_halfedge(e);
        let (a, b) = (self.origin(h), self.dest(h));
        (a.min(b), a.max(b))
    }

    /// The length of `e`: the distance between its two end vertices.
    pub fn edge_length(&self, e: EdgeId) -> f64 {
        let (a, b) = self.edge_vertices(e);
        self.position(a).distance(self.position(b))
    }
}

#[cfg(test)]
pub(crate) mod fixtures;
#[cfg(test)]
mod tests;
