//! Bulk construction from a face list in O(F) time: sides are bucketed by
//! their smaller vertex (a counting sort), each bucket sorted by the larger
//! vertex, so edge ids come out in (min, max) order — deterministic and
//! independent of hashing.

use glam::DVec3;

use super::ids::NONE;
use super::{FaceList, HalfEdgeRecord, Mesh, CUT, FLIPPED};

/// Why a face list cannot become a mesh.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BuildError {
    #[error("face {face} corner {corner} refers to vertex {index}, but there are only {vertices} vertices")]
    IndexOutOfRange {
        face: usize,
        corner: usize,
        index: u32,
        vertices: usize,
    },
    #[error("face {face} has no vertices")]
    EmptyFace { face: usize },
    #[error("the mesh is too large: {what} exceeds the 2^32 - 1 limit of chimesh's u32 handles")]
    TooLarge { what: &'static str },
}

impl Mesh {
    /// Builds the half-edge mesh of `faces` over `positions`.
    ///
    /// Every face is kept, in order, with its winding and its first vertex:
    /// degenerate faces, duplicate faces, non-manifold edges and vertices and
    /// inconsistently wound neighbours are all represented (see the module
    /// docs) and reported by [`Mesh::problems`], never dropped.
    ///
    /// # Errors
    /// A face with no vertex, an index out of range, or more elements than
    /// `u32` handles can address.
    pub fn from_faces(positions: Vec<DVec3>, faces: &FaceList) -> Result<Mesh, BuildError> {
        check_sizes(positions.len(), faces)?;
        let mut mesh = Mesh {
            vertex_out: vec![NONE; positions.len()],
            positions,
            halfedges: Vec::with_capacity(faces.n_corners() + faces.n_corners() / 8),
            face_start: Vec::with_capacity(faces.len()),
            ..Mesh::default()
        };
        mesh.push_face_sides(faces);
        let order = mesh.sides_by_edge();
        mesh.pair_sides(&order);
        mesh.link_free_halfedges();
        mesh.set_anchors();
        Ok(mesh)
    }

    /// [`Mesh::from_faces`] for triangles.
    pub fn from_triangles(
        positions: Vec<DVec3>,
        triangles: &[[u32; 3]],
    ) -> Result<Mesh, BuildError> {
        Self::from_faces(positions, &FaceList::from_triangles(triangles))
    }

    fn push_face_sides(&mut self, faces: &FaceList) {
        for (f, face) in faces.iter().enumerate() {
            let start = self.halfedges.len() as u32;
            let d = face.len() as u32;
            self.face_start.push(start);
            for (j, &v) in face.iter().enumerate() {
                let j = j as u32;
                self.halfedges.push(HalfEdgeRecord {
                    origin: v,
                    next: start + (j + 1) % d,
                    prev: start + (j + d - 1) % d,
                    twin: NONE,
                    face: f as u32,
                    edge: NONE,
                });
            }
        }
        self.flags = vec![0; self.halfedges.len()];
    }

    /// Face sides sorted by (smaller vertex, larger vertex, side id).
    fn sides_by_edge(&self) -> Vec<u32> {
        let n = self.halfedges.len();
        let key = |s: usize| {
            let a = self.halfedges[s].origin;
            let b = self.halfedges[self.halfedges[s].next as usize].origin;
            (a.min(b), a.max(b))
        };
        let mut start = vec![0u32; self.positions.len() + 1];
        for s in 0..n {
            start[key(s).0 as usize + 1] += 1;
        }
        for i in 1..start.len() {
            start[i] += start[i - 1];
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; n];
        for s in 0..n {
            let bucket = key(s).0 as usize;
            order[fill[bucket] as usize] = s as u32;
            fill[bucket] += 1;
        }
        for w in start.windows(2) {
            let bucket = &mut order[w[0] as usize..w[1] as usize];
            if bucket.len() > 1 {
                // Sides were scattered in id order, so a stable sort by the
                // larger vertex keeps ids ascending within an edge.
                bucket.sort_by_key(|&s| key(s as usize).1);
            }
        }
        order
    }

    /// Creates the edges: twins for edges with two sides, free half-edges for
    /// lone sides and for every side of a non-manifold edge.
    fn pair_sides(&mut self, order: &[u32]) {
        let mut i = 0;
        while i < order.len() {
            let key = self.side_key(order[i]);
            let mut j = i + 1;
            while j < order.len() && self.side_key(order[j]) == key {
                j += 1;
            }
            let edge = self.edge_rep.len() as u32;
            self.edge_rep.push(order[i]);
            let group = &order[i..j];
            match group {
                [lone] => self.attach_free(*lone, edge, 0),
                [a, b] => self.join_twins(*a, *b, edge),
                sides => {
                    for &s in sides {
                        self.attach_free(s, edge, CUT);
                    }
                    self.non_manifold.insert(edge, sides.to_vec());
                }
            }
            i = j;
        }
    }

    fn side_key(&self, s: u32) -> (u32, u32) {
        let a = self.halfedges[s as usize].origin;
        let b = self.halfedges[self.halfedges[s as usize].next as usize].origin;
        (a.min(b), a.max(b))
    }

    fn join_twins(&mut self, a: u32, b: u32, edge: u32) {
        let flipped = self.halfedges[a as usize].origin == self.halfedges[b as usize].origin
            && !self.is_self_loop_side(a);
        for (x, y) in [(a, b), (b, a)] {
            let rec = &mut self.halfedges[x as usize];
            rec.twin = y;
            rec.edge = edge;
            if flipped {
                self.flags[x as usize] |= FLIPPED;
            }
        }
    }

    fn is_self_loop_side(&self, s: u32) -> bool {
        let (a, b) = self.side_key(s);
        a == b
    }

    /// Gives face side `s` a free twin running the other way (`flag` marks
    /// the twin as a cut side of a non-manifold edge).
    fn attach_free(&mut self, s: u32, edge: u32, flag: u8) {
        let free = self.halfedges.len() as u32;
        let dest = self.halfedges[self.halfedges[s as usize].next as usize].origin;
        self.halfedges.push(HalfEdgeRecord {
            origin: dest,
            twin: s,
            edge,
            ..HalfEdgeRecord::EMPTY
        });
        self.flags.push(flag);
        let rec = &mut self.halfedges[s as usize];
        rec.twin = free;
        rec.edge = edge;
    }

    /// Anchors: the first free half-edge leaving each vertex, else its first side.
    pub(super) fn set_anchors(&mut self) {
        let free_first = self
            .halfedges
            .iter()
            .enumerate()
            .filter(|(_, r)| r.face == NONE);
        let sides = self
            .halfedges
            .iter()
            .enumerate()
            .filter(|(_, r)| r.face != NONE);
        for (h, rec) in free_first.chain(sides) {
            let slot = &mut self.vertex_out[rec.origin as usize];
            if *slot == NONE {
                *slot = h as u32;
            }
        }
    }
}

fn check_sizes(vertices: usize, faces: &FaceList) -> Result<(), BuildError> {
    // Face sides plus at most as many free half-edges must fit below u32::MAX.
    if vertices >= NONE as usize {
        return Err(BuildError::TooLarge {
            what: "the vertex count",
        });
    }
    if faces.n_corners().saturating_mul(2) >= NONE as usize {
        return Err(BuildError::TooLarge {
            what: "twice the corner count",
        });
    }
    for (f, face) in faces.iter().enumerate() {
        if face.is_empty() {
            return Err(BuildError::EmptyFace { face: f });
        }
        if let Some((corner, &index)) = face
            .iter()
            .enumerate()
            .find(|(_, &i)| i as usize >= vertices)
        {
            return Err(BuildError::IndexOutOfRange {
                face: f,
                corner,
                index,
                vertices,
            });
        }
    }
    Ok(())
}
