//! Mesh problems as data: what `chimesh check` reports and `info` counts.

use super::{EdgeId, FaceId, Mesh, VertexId};

/// A face whose vertex set equals an earlier face's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct DuplicateFace {
    pub face: FaceId,
    pub same_as: FaceId,
}

/// Everything about a mesh that is legal to store but that a user should
/// know about. Each list is in id order.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct MeshProblems {
    /// Faces with fewer than 3 corners or a repeated vertex.
    pub degenerate_faces: Vec<FaceId>,
    /// Faces on the same vertex set as an earlier face.
    pub duplicate_faces: Vec<DuplicateFace>,
    /// Edges with three or more faces.
    pub non_manifold_edges: Vec<EdgeId>,
    /// Vertices whose link is not a single fan or cycle.
    pub non_manifold_vertices: Vec<VertexId>,
    /// Vertices no face uses.
    pub unreferenced_vertices: Vec<VertexId>,
    /// Interior edges whose two faces run the same way along them.
    pub inconsistently_oriented_edges: Vec<EdgeId>,
}

impl MeshProblems {
    /// True when nothing was found.
    pub fn is_clean(&self) -> bool {
        self.degenerate_faces.is_empty()
            && self.duplicate_faces.is_empty()
            && self.non_manifold_edges.is_empty()
            && self.non_manifold_vertices.is_empty()
            && self.unreferenced_vertices.is_empty()
            && self.inconsistently_oriented_edges.is_empty()
    }
}

impl Mesh {
    /// Finds every problem listed in [`MeshProblems`].
    pub fn problems(&self) -> MeshProblems {
        MeshProblems {
            degenerate_faces: self
                .faces()
                .filter(|&f| self.is_degenerate_face(f))
                .collect(),
            duplicate_faces: self.duplicate_faces(),
            non_manifold_edges: self.non_manifold_edges().collect(),
            non_manifold_vertices: self.non_manifold_vertices(),
            unreferenced_vertices: self.vertices().filter(|&v| self.is_isolated(v)).collect(),
            inconsistently_oriented_edges: self
                .edges()
                .filter(|&e| {
                    let h = self.edge_halfedge(e);
                    !self.is_non_manifold_edge(e)
                        && self.is_twin_flipped(h)
                        && self.face(h).is_some()
                        && self.face(self.twin(h)).is_some()
                })
                .collect(),
        }
    }

    /// Fewer than 3 corners, or a vertex repeated.
    pub fn is_degenerate_face(&self, f: FaceId) -> bool {
        let mut vs: Vec<VertexId> = self.face_vertices(f).collect();
        let degree = vs.len();
        vs.sort_unstable();
        vs.dedup();
        degree < 3 || vs.len() < degree
    }

    fn duplicate_faces(&self) -> Vec<DuplicateFace> {
        let list = self.to_face_list();
        let mut sorted = list.clone();
        for i in 0..sorted.len() {
            let (a, b) = (
                sorted.offsets()[i] as usize,
                sorted.offsets()[i + 1] as usize,
            );
            sorted.indices_mut()[a..b].sort_unstable();
        }
        let mut order: Vec<u32> = (0..list.len() as u32).collect();
        order.sort_by(|&a, &b| {
            sorted
                .face(a as usize)
                .cmp(sorted.face(b as usize))
                .then(a.cmp(&b))
        });
        let mut dups: Vec<DuplicateFace> = order
            .chunk_by(|&a, &b| sorted.face(a as usize) == sorted.face(b as usize))
            .flat_map(|run| {
                run[1..].iter().map(move |&f| DuplicateFace {
                    face: FaceId(f),
                    same_as: FaceId(run[0]),
                })
            })
            .collect();
        dups.sort_unstable_by_key(|d| d.face);
        dups
    }

    /// Vertices where the faces do not form one fan or one closed cycle:
    /// pinched fans, several boundary gaps, or a non-manifold edge.
    fn non_manifold_vertices(&self) -> Vec<VertexId> {
        let n = self.n_vertices();
        let mut corners = vec![0u32; n];
        let mut gaps = vec![0u32; n];
        let mut on_cut = vec![false; n];
        for h in self.halfedges() {
            let v = self.origin(h).index();
            if self.face(h).is_some() {
                corners[v] += 1;
            } else {
                gaps[v] += 1;
                on_cut[v] |= self.is_cut(h);
            }
        }
        self.vertices()
            .filter(|&v| {
                let i = v.index();
                if corners[i] == 0 {
                    return false;
                }
                if on_cut[i] || gaps[i] > 1 {
                    return true;
                }
                let reached = self.outgoing(v).filter(|&h| self.face(h).is_some()).count();
                reached as u32 != corners[i]
            })
            .collect()
    }
}
