//! Face split: a new vertex inside a triangle, joined to its three corners
//! (one triangle becomes three: +1 V, +3 E, +2 F, so χ is unchanged). With
//! edge flips after it this is Lawson's point insertion; the mesher's
//! cleanup uses it to put a Steiner point where two fronts met badly.

use glam::DVec3;

use super::{FaceId, HalfEdgeId, HalfEdgeRecord, Mesh, VertexId};

/// Why a face cannot be split.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum SplitError {
    /// Only triangles are split.
    #[error("face {0} is not a triangle")]
    NotTriangle(FaceId),
}

impl Mesh {
    /// Splits triangle `f` = a b c (from its first side) at a new vertex v
    /// at `position`: `f` becomes a b v, and two new faces b c v and c a v
    /// follow it. Only connectivity is checked; whether `position` lies
    /// inside the triangle is the caller's geometry.
    ///
    /// # Errors
    /// See [`SplitError`]; on error the mesh is unchanged.
    pub fn split_face(&mut self, f: FaceId, position: DVec3) -> Result<VertexId, SplitError> {
        let h0 = self.face_halfedge(f);
        let (h1, h2) = (self.next(h0), self.prev(h0));
        if self.next(h1) != h2 {
            return Err(SplitError::NotTriangle(f));
        }
        let (a, b, c) = (self.origin(h0), self.origin(h1), self.origin(h2));
        let v = self.add_vertex(position);
        // Spokes b–v, c–v, a–v: the half-edge towards v, then its twin.
        let (bv, vb) = self.push_edge(b, v);
        let (cv, vc) = self.push_edge(c, v);
        let (av, va) = self.push_edge(a, v);
        let (f1, f2) = (self.push_face(h1), self.push_face(h2));
        // The pieces lie in the region of the face they split.
        let region = *self.data.region.get(f);
        for g in [f1, f2] {
            self.data.region.set(FaceId(g), region);
        }
        self.link_cycle([h0, bv, va], f.raw());
        self.link_cycle([h1, cv, vb], f1);
        self.link_cycle([h2, av, vc], f2);
        self.face_start[f.index()] = h0.raw();
        self.vertex_out[v.index()] = va.raw();
        Ok(v)
    }

    /// A new edge from `a` to `b` with both half-edges not yet in a face.
    fn push_edge(&mut self, a: VertexId, b: VertexId) -> (HalfEdgeId, HalfEdgeId) {
        let h = self.halfedges.len() as u32;
        let edge = self.edge_rep.len() as u32;
        self.edge_rep.push(h);
        for (origin, twin) in [(a, h + 1), (b, h)] {
            self.halfedges.push(HalfEdgeRecord {
                origin: origin.raw(),
                twin,
                edge,
                ..HalfEdgeRecord::EMPTY
            });
        }
        self.flags.extend([0, 0]);
        (HalfEdgeId(h), HalfEdgeId(h + 1))
    }

    fn push_face(&mut self, start: HalfEdgeId) -> u32 {
        self.face_start.push(start.raw());
        (self.face_start.len() - 1) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle() -> Mesh {
        let p = [(0., 0.), (1., 0.), (0., 1.)].map(|(x, y)| DVec3::new(x, y, 0.0));
        Mesh::from_triangles(p.to_vec(), &[[0, 1, 2]]).unwrap()
    }

    #[test]
    fn a_split_triangle_is_three_valid_triangles_with_the_same_chi() {
        let mut m = triangle();
        let chi = m.euler_characteristic();
        let v = m
            .split_face(FaceId::new(0), DVec3::new(0.25, 0.25, 0.0))
            .unwrap();
        assert!(m.validate().is_ok(), "{:?}", m.validate());
        assert_eq!((m.n_vertices(), m.n_edges(), m.n_faces()), (4, 6, 3));
        assert_eq!(m.euler_characteristic(), chi);
        let faces: Vec<Vec<usize>> = m
            .faces()
            .map(|f| m.face_vertices(f).map(|x| x.index()).collect())
            .collect();
        assert_eq!(faces, vec![vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]]);
        assert!(!m.is_boundary_vertex(v));
        assert_eq!(m.neighbours(v).count(), 3);
        // The boundary is still the original triangle's three sides.
        assert_eq!(m.boundary_loops().len(), 1);
        assert_eq!(m.boundary_loops()[0].len(), 3);
    }

    #[test]
    fn split_faces_can_be_split_and_flipped_again() {
        let mut m = triangle();
        m.split_face(FaceId::new(0), DVec3::new(0.25, 0.25, 0.0))
            .unwrap();
        m.split_face(FaceId::new(2), DVec3::new(0.1, 0.4, 0.0))
            .unwrap();
        assert!(m.validate().is_ok(), "{:?}", m.validate());
        let (a, b) = (VertexId::new(0), VertexId::new(3));
        let h = m.find_halfedge(a, b).unwrap();
        m.flip_edge(h).unwrap();
        assert!(m.validate().is_ok(), "{:?}", m.validate());
        assert_eq!(m.euler_characteristic(), 1);
        assert_eq!(m.n_faces(), 5);
    }

    #[test]
    fn a_quad_is_not_split() {
        let p = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(x, y)| DVec3::new(x, y, 0.0));
        let mut faces = crate::mesh::FaceList::new();
        faces.push(&[0, 1, 2, 3]);
        let mut m = Mesh::from_faces(p.to_vec(), &faces).unwrap();
        let before = m.clone();
        assert_eq!(
            m.split_face(FaceId::new(0), DVec3::new(0.5, 0.5, 0.0)),
            Err(SplitError::NotTriangle(FaceId::new(0)))
        );
        assert_eq!(m, before);
    }
}
