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
            edge_rep: Vec::with_capacity(faces.n_corners() / 2 + 1),
            ..Mesh::default()
        };
        mesh.push_face_sides(faces);
        let buckets = SideBuckets::new(faces, mesh.positions.len());
        mesh.pair_sides(&buckets);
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

    /// Lays out the face sides, each face's cycle in order.
    fn push_face_sides(&mut self, faces: &FaceList) {
        for (f, face) in faces.iter().enumerate() {
            let start = self.halfedges.len() as u32;
            let d = face.len() as u32;
            self.face_start.push(start);
            for (j, &v) in face.iter().enumerate() {
                let j = j as u32;
                let next = if j + 1 == d { 0 } else { j + 1 };
                let prev = if j == 0 { d - 1 } else { j - 1 };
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
    }

    /// Creates the edges: twins for edges with two sides, free half-edges for
    /// lone sides and for every side of a non-manifold edge.
    fn pair_sides(&mut self, buckets: &SideBuckets) {
        for lo in 0..buckets.n_buckets() {
            for group in buckets.bucket(lo).chunk_by(|a, b| a.hi == b.hi) {
                let edge = self.edge_rep.len() as u32;
                self.edge_rep.push(group[0].side);
                match *group {
                    [lone] => self.attach_free(lone.side, edge, 0),
                    [a, b] => self.join_twins(a.side, b.side, edge, a.hi == lo as u32),
                    _ => {
                        for s in group {
                            self.attach_free(s.side, edge, CUT);
                        }
                        self.non_manifold
                            .insert(edge, group.iter().map(|s| s.side).collect());
                    }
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

/// A face side filed under its smaller vertex: the larger vertex and the side id.
#[derive(Clone, Copy)]
struct Side {
    hi: u32,
    side: u32,
}

/// Face sides grouped by their smaller vertex (a counting sort), each group
/// sorted by the larger vertex and then by side id. Sorting and grouping
/// then read memory in order: no indirection through a key array.
struct SideBuckets {
    start: Vec<u32>,
    sides: Vec<Side>,
}

impl SideBuckets {
    fn new(faces: &FaceList, n_vertices: usize) -> Self {
        let mut start = vec![0u32; n_vertices + 1];
        for_each_side(faces, |_, lo, _| start[lo as usize + 1] += 1);
        for i in 1..start.len() {
            start[i] += start[i - 1];
        }
        let mut fill = start.clone();
        let mut sides = vec![Side { hi: 0, side: 0 }; faces.n_corners()];
        for_each_side(faces, |side, lo, hi| {
            let slot = &mut fill[lo as usize];
            sides[*slot as usize] = Side { hi, side };
            *slot += 1;
        });
        for w in start.windows(2) {
            insertion_sort(&mut sides[w[0] as usize..w[1] as usize]);
        }
        Self { start, sides }
    }

    fn n_buckets(&self) -> usize {
        self.start.len() - 1
    }

    fn bucket(&self, lo: usize) -> &[Side] {
        &self.sides[self.start[lo] as usize..self.start[lo + 1] as usize]
    }
}

/// Calls `visit(side id, smaller vertex, larger vertex)` for every face side,
/// in side-id order (side j of a face runs from its corner j to j + 1).
fn for_each_side(faces: &FaceList, mut visit: impl FnMut(u32, u32, u32)) {
    let mut side = 0u32;
    for face in faces.iter() {
        for (j, &a) in face.iter().enumerate() {
            let b = face[if j + 1 == face.len() { 0 } else { j + 1 }];
            visit(side, a.min(b), a.max(b));
            side += 1;
        }
    }
}

/// By (larger vertex, side id); buckets average six sides.
fn insertion_sort(bucket: &mut [Side]) {
    let key = |s: &Side| (u64::from(s.hi) << 32) | u64::from(s.side);
    if bucket.len() > 32 {
        bucket.sort_unstable_by_key(key);
        return;
    }
    for i in 1..bucket.len() {
        let s = bucket[i];
        let mut j = i;
        while j > 0 && key(&bucket[j - 1]) > key(&s) {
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
