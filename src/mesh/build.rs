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
        let keys = mesh.push_face_sides(faces);
        let order = sides_by_edge(&keys, mesh.positions.len());
        mesh.pair_sides(&order, &keys);
        mesh.link_free_halfedges(faces.n_corners());
        mesh.set_anchors(faces.n_corners());
        Ok(mesh)
    }

    /// [`Mesh::from_faces`] for triangles.
    pub fn from_triangles(
        positions: Vec<DVec3>,
        triangles: &[[u32; 3]],
    ) -> Result<Mesh, BuildError> {
        Self::from_faces(positions, &FaceList::from_triangles(triangles))
    }

    /// Lays out the face sides; returns each side's undirected key.
    fn push_face_sides(&mut self, faces: &FaceList) -> Vec<EdgeKey> {
        let mut keys = Vec::with_capacity(faces.n_corners());
        for (f, face) in faces.iter().enumerate() {
            let start = self.halfedges.len() as u32;
            let d = face.len() as u32;
            self.face_start.push(start);
            for (j, &v) in face.iter().enumerate() {
                let j = j as u32;
                let next = if j + 1 == d { 0 } else { j + 1 };
                let prev = if j == 0 { d - 1 } else { j - 1 };
                let w = face[next as usize];
                keys.push(EdgeKey {
                    lo: v.min(w),
                    hi: v.max(w),
                });
                self.halfedges.push(HalfEdgeRecord {
                    origin: v,
                    next: start + next,
                    prev: start + prev,
                    twin: NONE,
                    face: f as u32,
                    edge: NONE,
                });
            }
        }
        self.flags = vec![0; self.halfedges.len()];
        keys
    }

    /// Creates the edges: twins for edges with two sides, free half-edges for
    /// lone sides and for every side of a non-manifold edge.
    fn pair_sides(&mut self, order: &[u32], keys: &[EdgeKey]) {
        for group in order.chunk_by(|&a, &b| keys[a as usize] == keys[b as usize]) {
            let edge = self.edge_rep.len() as u32;
            self.edge_rep.push(group[0]);
            match *group {
                [lone] => self.attach_free(lone, edge, 0),
                [a, b] => {
                    let loop_edge = keys[a as usize].lo == keys[a as usize].hi;
                    self.join_twins(a, b, edge, loop_edge);
                }
                _ => {
                    for &s in group {
                        self.attach_free(s, edge, CUT);
                    }
                    self.non_manifold.insert(edge, group.to_vec());
                }
            }
        }
    }

    /// Twins two sides; they are flipped when both leave the same vertex
    /// (a self-loop runs both ways at once and is never flipped).
    fn join_twins(&mut self, a: u32, b: u32, edge: u32, loop_edge: bool) {
        let flipped =
            !loop_edge && self.halfedges[a as usize].origin == self.halfedges[b as usize].origin;
        for (x, y) in [(a, b), (b, a)] {
            let rec = &mut self.halfedges[x as usize];
            rec.twin = y;
            rec.edge = edge;
            if flipped {
                self.flags[x as usize] |= FLIPPED;
            }
        }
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
    fn set_anchors(&mut self, n_sides: usize) {
        for h in (n_sides..self.halfedges.len()).chain(0..n_sides) {
            let slot = &mut self.vertex_out[self.halfedges[h].origin as usize];
            if *slot == NONE {
                *slot = h as u32;
            }
        }
    }
}

/// The undirected vertex pair of a side, smaller id first.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct EdgeKey {
    lo: u32,
    hi: u32,
}

/// Side ids sorted by (key, id): a counting sort on the smaller vertex, then
/// an insertion sort of each (small) bucket on the larger one.
fn sides_by_edge(keys: &[EdgeKey], n_vertices: usize) -> Vec<u32> {
    let mut start = vec![0u32; n_vertices + 1];
    for k in keys {
        start[k.lo as usize + 1] += 1;
    }
    for i in 1..start.len() {
        start[i] += start[i - 1];
    }
    let mut fill = start.clone();
    let mut order = vec![0u32; keys.len()];
    for (s, k) in keys.iter().enumerate() {
        let slot = &mut fill[k.lo as usize];
        order[*slot as usize] = s as u32;
        *slot += 1;
    }
    for w in start.windows(2) {
        insertion_sort_by_hi(&mut order[w[0] as usize..w[1] as usize], keys);
    }
    order
}

/// Stable, so ids stay ascending within an edge; buckets average six sides.
fn insertion_sort_by_hi(bucket: &mut [u32], keys: &[EdgeKey]) {
    if bucket.len() > 32 {
        bucket.sort_by_key(|&s| keys[s as usize].hi);
        return;
    }
    for i in 1..bucket.len() {
        let s = bucket[i];
        let hi = keys[s as usize].hi;
        let mut j = i;
        while j > 0 && keys[bucket[j - 1] as usize].hi > hi {
            bucket[j] = bucket[j - 1];
            j -= 1;
        }
        bucket[j] = s;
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
