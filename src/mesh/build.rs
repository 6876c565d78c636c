//! Bulk construction from a face list in O(F) time: sides are bucketed by
//! their smaller vertex (a counting sort), each bucket sorted by the larger
//! vertex, so edge ids come out in (min, max) order — deterministic and
//! independent of hashing.
//!
//! Building a 2-million-triangle mesh fills ~200 MB of fresh memory, so the
//! large arrays sit on huge pages (4 KiB page faults cost more than the
//! build itself), the buckets are filled without zeroing them first, and
//! the pairing pass reads only the buckets, never the face records it writes.

use glam::DVec3;

use super::ids::NONE;
use super::{FaceList, HalfEdgeRecord, Mesh, CUT, FLIPPED};
use crate::huge;

/// Why a face list cannot become a mesh.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum BuildError {
    /// A corner names a vertex past the last one.
    #[error("face {face} corner {corner} refers to vertex {index}, but there are only {vertices} vertices")]
    IndexOutOfRange {
        /// The face, by index in the list.
        face: usize,
        /// The corner, by position in its face.
        corner: usize,
        /// The vertex index it holds.
        index: u32,
        /// How many vertices there are.
        vertices: usize,
    },
    /// A face without corners.
    #[error("face {face} has no vertices")]
    EmptyFace {
        /// Its index in the list.
        face: usize,
    },
    /// More elements than `u32` handles can number.
    #[error("the mesh is too large: {what} exceeds the 2^32 - 1 limit of chimesh's u32 handles")]
    TooLarge {
        /// Which elements.
        what: &'static str,
    },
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
            vertex_out: huge_filled(positions.len(), NONE),
            positions,
            halfedges: huge::vec_with_capacity(faces.n_corners() + faces.n_corners() / 8),
            face_start: huge::vec_with_capacity(faces.len()),
            edge_rep: huge::vec_with_capacity(faces.n_corners() / 2 + 1),
            ..Mesh::default()
        };
        let mut buckets = SideBuckets::new(mesh.positions.len());
        mesh.push_face_sides(faces, &mut buckets)?;
        buckets.fill(faces);
        mesh.pair_sides(&mut buckets);
        mesh.link_free_halfedges(faces.n_corners());
        mesh.anchor_free_halfedges(faces.n_corners());
        Ok(mesh)
    }

    /// Whether [`Mesh::from_faces`] would build `faces` over `n_vertices`
    /// vertices, without building: the same error it would give, or `Ok`.
    ///
    /// # Errors
    /// As [`Mesh::from_faces`].
    pub fn check_faces(n_vertices: usize, faces: &FaceList) -> Result<(), BuildError> {
        check_sizes(n_vertices, faces)?;
        // The common case in one vectorized pass; the walk finds the face.
        let in_range = faces.indices().iter().all(|&v| (v as usize) < n_vertices);
        if in_range && faces.offsets().windows(2).all(|w| w[0] < w[1]) {
            return Ok(());
        }
        for (f, face) in faces.iter().enumerate() {
            if face.is_empty() {
                return Err(BuildError::EmptyFace { face: f });
            }
            if let Some(corner) = face.iter().position(|&v| v as usize >= n_vertices) {
                return Err(BuildError::IndexOutOfRange {
                    face: f,
                    corner,
                    index: face[corner],
                    vertices: n_vertices,
                });
            }
        }
        Ok(())
    }

    /// [`Mesh::from_faces`] for triangles.
    pub fn from_triangles(
        positions: Vec<DVec3>,
        triangles: &[[u32; 3]],
    ) -> Result<Mesh, BuildError> {
        Self::from_faces(positions, &FaceList::from_triangles(triangles))
    }

    /// Lays out the face sides, each face's cycle in order, and anchors
    /// every vertex at its first side ([`Mesh::anchor_free_halfedges`]
    /// moves the anchors of boundary vertices), counting the sides of each
    /// bucket on the way.
    ///
    /// # Errors
    /// The first face with no vertex or an index out of range.
    fn push_face_sides(
        &mut self,
        faces: &FaceList,
        buckets: &mut SideBuckets,
    ) -> Result<(), BuildError> {
        for (f, face) in faces.iter().enumerate() {
            // Fixed sizes let the compiler unroll the corner loop.
            match *face {
                [a, b, c] => self.push_face_corners(f, &[a, b, c], buckets)?,
                [a, b, c, d] => self.push_face_corners(f, &[a, b, c, d], buckets)?,
                [] => return Err(BuildError::EmptyFace { face: f }),
                _ => self.push_face_corners(f, face, buckets)?,
            }
        }
        self.flags = vec![0; self.halfedges.len()];
        Ok(())
    }

    #[inline(always)]
    fn push_face_corners(
        &mut self,
        f: usize,
        face: &[u32],
        buckets: &mut SideBuckets,
    ) -> Result<(), BuildError> {
        let start = self.halfedges.len() as u32;
        let d = face.len() as u32;
        self.face_start.push(start);
        for (j, &v) in face.iter().enumerate() {
            let vertices = self.vertex_out.len();
            let Some(anchor) = self.vertex_out.get_mut(v as usize) else {
                return Err(BuildError::IndexOutOfRange {
                    face: f,
                    corner: j,
                    index: v,
                    vertices,
                });
            };
            let j = j as u32;
            if *anchor == NONE {
                *anchor = start + j;
            }
            let next = if j + 1 == d { 0 } else { j + 1 };
            let prev = if j == 0 { d - 1 } else { j - 1 };
            // In range: `v` is, and the smaller of two vertices is at most `v`.
            buckets.count(v.min(face[next as usize]));
            self.halfedges.push(HalfEdgeRecord {
                origin: v,
                next: start + next,
                prev: start + prev,
                twin: NONE,
                face: f as u32,
                edge: NONE,
            });
        }
        Ok(())
    }

    /// Creates the edges: twins for edges with two sides, free half-edges for
    /// lone sides and for every side of a non-manifold edge.
    fn pair_sides(&mut self, buckets: &mut SideBuckets) {
        for lo in 0..buckets.n_buckets() {
            let bucket = buckets.bucket(lo);
            insertion_sort(bucket);
            for group in bucket.chunk_by(|a, b| a.hi() == b.hi()) {
                let edge = self.edge_rep.len() as u32;
                self.edge_rep.push(group[0].id());
                self.twisted |= group[0].hi() == lo as u32;
                match *group {
                    [lone] => self.attach_free(lone.id(), edge, 0),
                    [a, b] => self.join_twins(a, b, edge, a.hi() == lo as u32),
                    _ => {
                        for s in group {
                            self.attach_free(s.id(), edge, CUT);
                        }
                        self.non_manifold
                            .insert(edge, group.iter().map(|s| s.id()).collect());
                    }
                }
            }
        }
    }

    /// Twins two sides; they are flipped when both leave the same vertex
    /// (a self-loop runs both ways at once and is never flipped).
    fn join_twins(&mut self, a: Side, b: Side, edge: u32, loop_edge: bool) {
        let flipped = !loop_edge && a.leaves_hi() == b.leaves_hi();
        self.twisted |= flipped;
        for (x, y) in [(a.id(), b.id()), (b.id(), a.id())] {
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

    /// Boundary vertices are anchored at their first free half-edge, and
    /// where cuts exist at their first true boundary one if any (invariant 7).
    fn anchor_free_halfedges(&mut self, n_sides: usize) {
        // Backwards, so the first free half-edge leaving a vertex is written last.
        for h in (n_sides..self.halfedges.len()).rev() {
            let anchor = &mut self.vertex_out[self.halfedges[h].origin as usize];
            // Already moved to a free half-edge: the vertex has a second gap.
            self.pinched |= *anchor as usize >= n_sides && *anchor != NONE;
            *anchor = h as u32;
        }
        if self.non_manifold.is_empty() {
            return;
        }
        for h in (n_sides..self.halfedges.len()).rev() {
            if self.flags[h] & CUT == 0 {
                self.vertex_out[self.halfedges[h].origin as usize] = h as u32;
            }
        }
    }
}

/// A face side filed under its smaller vertex: the larger vertex in the
/// high half, and in the low half the *tag*, the side id with one bit for
/// its direction (`side << 1 | 1` when it leaves the larger vertex). One
/// integer compare orders sides by (larger vertex, side id), and pairing
/// reads no face records.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Side(u64);

impl Side {
    fn new(hi: u32, tag: u32) -> Self {
        Side(u64::from(hi) << 32 | u64::from(tag))
    }
    fn hi(self) -> u32 {
        (self.0 >> 32) as u32
    }
    fn id(self) -> u32 {
        self.0 as u32 >> 1
    }
    fn leaves_hi(self) -> bool {
        self.0 & 1 == 1
    }
}

/// Face sides grouped by their smaller vertex (a counting sort), each group
/// sorted by the larger vertex and then by side id. Sorting and grouping
/// then read memory in order: no indirection through a key array.
struct SideBuckets {
    /// First counts (bucket lo's at lo + 2), then the fill cursors (lo + 1),
    /// then the starts (lo), shifting down one slot at each stage.
    start: Vec<u32>,
    sides: Vec<Side>,
}

impl SideBuckets {
    fn new(n_vertices: usize) -> Self {
        Self {
            start: huge_filled(n_vertices + 2, 0),
            sides: Vec::new(),
        }
    }

    #[inline]
    fn count(&mut self, lo: u32) {
        self.start[lo as usize + 2] += 1;
    }

    /// Files every side of `faces` in its bucket (after [`Self::count`]ed).
    fn fill(&mut self, faces: &FaceList) {
        for i in 2..self.start.len() {
            self.start[i] += self.start[i - 1];
        }
        // Bucket lo is filled from start[lo + 1] upward, which then ends
        // where bucket lo + 1 begins: the cursors become the starts.
        #[cfg(debug_assertions)]
        let begins = self.start.clone();
        let mut sides = huge::vec_with_capacity(faces.n_corners());
        let slots = &mut sides.spare_capacity_mut()[..faces.n_corners()];
        for_each_side(faces, |tag, lo, hi| {
            let cursor = &mut self.start[lo as usize + 1];
            slots[*cursor as usize].write(Side::new(hi, tag));
            *cursor += 1;
        });
        // What the SAFETY argument rests on: each bucket got exactly the
        // sides counted for it, so it ends where the next begins.
        #[cfg(debug_assertions)]
        debug_assert!((1..self.start.len() - 1).all(|k| self.start[k] == begins[k + 1]));
        // SAFETY: the counts sum to n_corners and every bucket's sides went
        // to its own slots, one each, so every slot is initialised.
        unsafe { sides.set_len(faces.n_corners()) };
        self.start.pop();
        self.sides = sides;
    }

    fn n_buckets(&self) -> usize {
        self.start.len() - 1
    }

    fn bucket(&mut self, lo: usize) -> &mut [Side] {
        &mut self.sides[self.start[lo] as usize..self.start[lo + 1] as usize]
    }
}

/// A vector of `n` copies of `value`, on huge pages when it is large.
fn huge_filled(n: usize, value: u32) -> Vec<u32> {
    let mut v = huge::vec_with_capacity(n);
    v.resize(n, value);
    v
}

/// Calls `visit(tag, smaller vertex, larger vertex)` for every face side,
/// in side-id order (side j of a face runs from its corner j to j + 1; the
/// tag is [`Side`]'s).
fn for_each_side(faces: &FaceList, mut visit: impl FnMut(u32, u32, u32)) {
    let mut side = 0u32;
    for face in faces.iter() {
        // Fixed sizes let the compiler unroll the corner loop.
        match *face {
            [a, b, c] => face_sides(&[a, b, c], &mut side, &mut visit),
            [a, b, c, d] => face_sides(&[a, b, c, d], &mut side, &mut visit),
            _ => face_sides(face, &mut side, &mut visit),
        }
    }
}

#[inline(always)]
fn face_sides(face: &[u32], side: &mut u32, visit: &mut impl FnMut(u32, u32, u32)) {
    for (j, &a) in face.iter().enumerate() {
        let b = face[if j + 1 == face.len() { 0 } else { j + 1 }];
        visit(*side << 1 | u32::from(a > b), a.min(b), a.max(b));
        *side += 1;
    }
}

/// By (larger vertex, side id); buckets average six sides.
fn insertion_sort(bucket: &mut [Side]) {
    if bucket.len() > 32 {
        bucket.sort_unstable();
        return;
    }
    for i in 1..bucket.len() {
        let s = bucket[i];
        let mut j = i;
        while j > 0 && bucket[j - 1] > s {
            bucket[j] = bucket[j - 1];
            j -= 1;
        }
        bucket[j] = s;
    }
}

fn check_sizes(vertices: usize, faces: &FaceList) -> Result<(), BuildError> {
    // Face sides plus at most as many free half-edges must fit below
    // u32::MAX; so does a `Side`'s tag, a side id shifted by one bit.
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
    Ok(())
}
