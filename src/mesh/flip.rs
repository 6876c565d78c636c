//! Edge flips: the diagonal of two triangles sharing an interior edge is
//! replaced by the other diagonal, in place (the same half-edge, edge and
//! face ids are reused, so V, E and F do not change). The mesher's cleanup
//! pass uses it where two fronts met and left a thin triangle.

use super::{HalfEdgeId, Mesh, VertexId};

/// Why an edge cannot be flipped.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum FlipError {
    /// The edge has a free side.
    #[error("half-edge {0} does not have a face on both sides")]
    NotInterior(HalfEdgeId),
    /// The edge is non-manifold or its twins are flipped.
    #[error("half-edge {0} is on a non-manifold or orientation-reversing edge")]
    NotOrdinary(HalfEdgeId),
    /// The edge is a constraint (see [`MeshData::constraint`](super::MeshData::constraint)).
    #[error("half-edge {0} is on a constraint edge")]
    Constrained(HalfEdgeId),
    /// A face beside it has more than three sides.
    #[error("a face beside half-edge {0} is not a triangle")]
    NotTriangles(HalfEdgeId),
    /// The other diagonal is already an edge.
    #[error("flipping half-edge {h} would duplicate the edge {c}-{d}")]
    EdgeExists {
        /// The half-edge asked to flip.
        h: HalfEdgeId,
        /// One end of the other diagonal.
        c: VertexId,
        /// The other end.
        d: VertexId,
    },
}

impl Mesh {
    /// The vertices across the edge of `h` = a→b: `c` opposite in `h`'s
    /// triangle, `d` opposite in its twin's. Flipping would make edge c–d.
    pub fn flip_opposites(&self, h: HalfEdgeId) -> Result<(VertexId, VertexId), FlipError> {
        let t = self.twin(h);
        if self.face(h).is_none() || self.face(t).is_none() {
            return Err(FlipError::NotInterior(h));
        }
        if self.is_twin_flipped(h) || self.is_cut(h) || self.is_cut(t) {
            return Err(FlipError::NotOrdinary(h));
        }
        if *self.data.constraint.get(self.edge(h)) {
            return Err(FlipError::Constrained(h));
        }
        let is_triangle = |x: HalfEdgeId| self.next(self.next(self.next(x))) == x;
        if !is_triangle(h) || !is_triangle(t) {
            return Err(FlipError::NotTriangles(h));
        }
        Ok((self.origin(self.prev(h)), self.origin(self.prev(t))))
    }

    /// Flips the edge of `h` (a→b, triangles a b c and b a d) to c–d: the
    /// triangles become d c a and c d b, `h` runs d→c and its twin c→d.
    /// Only connectivity changes; whether the new triangles are well shaped
    /// (the quad convex) is the caller's geometry.
    ///
    /// # Errors
    /// See [`FlipError`]; on error the mesh is unchanged.
    pub fn flip_edge(&mut self, h: HalfEdgeId) -> Result<(), FlipError> {
        let (c, d) = self.flip_opposites(h)?;
        if c == d || self.find_halfedge(c, d).is_some() {
            return Err(FlipError::EdgeExists { h, c, d });
        }
        let t = self.twin(h);
        let (h1, h2) = (self.next(h), self.prev(h));
        let (t1, t2) = (self.next(t), self.prev(t));
        let (a, b) = (self.origin(h), self.origin(t));
        let (f0, f1) = (
            self.halfedges[h.index()].face,
            self.halfedges[t.index()].face,
        );
        self.halfedges[h.index()].origin = d.raw();
        self.halfedges[t.index()].origin = c.raw();
        self.link_cycle([h, h2, t1], f0);
        self.link_cycle([t, t2, h1], f1);
        for (f, moved, stays) in [(f0, h1, h2), (f1, t1, t2)] {
            if self.face_start[f as usize] == moved.raw() {
                self.face_start[f as usize] = stays.raw();
            }
        }
        // a and b no longer start h and t; their other sides in the new faces do.
        for (v, gone, other) in [(a, h, t1), (b, t, h1)] {
            if self.vertex_out[v.index()] == gone.raw() {
                self.vertex_out[v.index()] = other.raw();
            }
        }
        Ok(())
    }

    pub(super) fn link_cycle(&mut self, cycle: [HalfEdgeId; 3], face: u32) {
        for i in 0..3 {
            let (x, y) = (cycle[i], cycle[(i + 1) % 3]);
            self.halfedges[x.index()].next = y.raw();
            self.halfedges[y.index()].prev = x.raw();
            self.halfedges[x.index()].face = face;
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;

    /// The unit square split by the diagonal 0–2.
    fn square() -> Mesh {
        let p = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(x, y)| DVec3::new(x, y, 0.0));
        Mesh::from_triangles(p.to_vec(), &[[0, 1, 2], [0, 2, 3]]).unwrap()
    }

    #[test]
    fn flip_swaps_the_diagonal_and_keeps_everything_valid() {
        let mut m = square();
        let v = |i| VertexId::new(i);
        let h = m.find_halfedge(v(0), v(2)).unwrap();
        assert_eq!(m.flip_opposites(h).unwrap(), (v(3), v(1)));
        m.flip_edge(h).unwrap();
        assert!(m.validate().is_ok(), "{:?}", m.validate());
        assert!(m.find_halfedge(v(0), v(2)).is_none());
        assert!(m.find_halfedge(v(1), v(3)).is_some());
        assert_eq!((m.n_vertices(), m.n_edges(), m.n_faces()), (4, 5, 2));
        let mut faces: Vec<Vec<usize>> = m
            .faces()
            .map(|f| m.face_vertices(f).map(|x| x.index()).collect())
            .collect();
        for f in &mut faces {
            let k = (0..3).min_by_key(|&i| f[i]).unwrap();
            f.rotate_left(k);
        }
        faces.sort();
        assert_eq!(faces, vec![vec![0, 1, 3], vec![1, 2, 3]]);
        // Flipping back restores the first diagonal.
        m.flip_edge(h).unwrap();
        assert!(m.validate().is_ok());
        assert!(m.find_halfedge(v(0), v(2)).is_some() || m.find_halfedge(v(2), v(0)).is_some());
    }

    #[test]
    fn boundary_and_duplicate_flips_are_refused() {
        let mut m = square();
        let v = |i| VertexId::new(i);
        let boundary = m.find_halfedge(v(0), v(1)).unwrap();
        assert_eq!(m.flip_edge(boundary), Err(FlipError::NotInterior(boundary)));
        // A tetrahedron: every flip would duplicate an existing edge.
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
        let mut t = Mesh::from_triangles(p.to_vec(), &[[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
            .unwrap();
        let h = t.find_halfedge(v(0), v(1)).unwrap();
        let before = t.clone();
        assert!(matches!(t.flip_edge(h), Err(FlipError::EdgeExists { .. })));
        assert_eq!(t, before);
    }
}
