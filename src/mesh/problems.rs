//! Mesh problems as data: what `chimesh check` reports and `info` counts.

use super::{EdgeId, FaceId, Mesh, VertexId};

/// A face whose vertex set equals an earlier face's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DuplicateFace {
    /// The later face.
    pub face: FaceId,
    /// The earlier face with the same vertex set.
    pub same_as: FaceId,
}

/// Everything about a mesh that is legal to store but that a user should
/// know about. Each list is in id order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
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
    pub isolated_vertices: Vec<VertexId>,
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
            && self.isolated_vertices.is_empty()
            && self.inconsistently_oriented_edges.is_empty()
    }
}

impl Mesh {
    /// Finds every problem listed in [`MeshProblems`], in linear time
    /// (plus a sort of each small bucket of faces sharing a smallest vertex).
    pub fn problems(&self) -> MeshProblems {
        let sorted = SortedFaces::of(self);
        MeshProblems {
            degenerate_faces: self.faces().filter(|&f| sorted.is_degenerate(f)).collect(),
            duplicate_faces: sorted.duplicates(self.n_vertices()),
            non_manifold_edges: self.non_manifold_edges().collect(),
            non_manifold_vertices: self.non_manifold_vertices(),
            isolated_vertices: self.vertices().filter(|&v| self.is_isolated(v)).collect(),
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
        vs.sort_unstable();
        is_degenerate(&vs)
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

/// A face's sorted vertex ids: fewer than 3, or one repeated.
fn is_degenerate<T: PartialEq>(sorted: &[T]) -> bool {
    sorted.len() < 3 || sorted.windows(2).any(|w| w[0] == w[1])
}

/// Each face's vertex ids, sorted, stored flat (one allocation for all faces).
struct SortedFaces {
    offsets: Vec<u32>,
    vertices: Vec<u32>,
}

impl SortedFaces {
    fn of(mesh: &Mesh) -> Self {
        let mut offsets = Vec::with_capacity(mesh.n_faces() + 1);
        let mut vertices = Vec::with_capacity(mesh.n_halfedges());
        offsets.push(0);
        for f in mesh.faces() {
            let start = vertices.len();
            vertices.extend(mesh.face_vertices(f).map(|v| v.raw()));
            vertices[start..].sort_unstable();
            offsets.push(vertices.len() as u32);
        }
        Self { offsets, vertices }
    }

    fn face(&self, f: usize) -> &[u32] {
        &self.vertices[self.offsets[f] as usize..self.offsets[f + 1] as usize]
    }

    fn is_degenerate(&self, f: FaceId) -> bool {
        is_degenerate(self.face(f.index()))
    }

    /// Faces whose vertex set equals an earlier face's. Equal sets share
    /// their smallest vertex, so a counting sort by it leaves tiny buckets.
    fn duplicates(&self, n_vertices: usize) -> Vec<DuplicateFace> {
        let n_faces = self.offsets.len() - 1;
        let mut start = vec![0u32; n_vertices + 1];
        for f in 0..n_faces {
            start[self.face(f)[0] as usize + 1] += 1;
        }
        for i in 1..start.len() {
            start[i] += start[i - 1];
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; n_faces];
        for f in 0..n_faces {
            let b = self.face(f)[0] as usize;
            order[fill[b] as usize] = f as u32;
            fill[b] += 1;
        }
        let mut dups = Vec::new();
        for w in start.windows(2) {
            let bucket = &mut order[w[0] as usize..w[1] as usize];
            if bucket.len() < 2 {
                continue;
            }
            bucket.sort_unstable_by(|&a, &b| {
                self.face(a as usize)
                    .cmp(self.face(b as usize))
                    .then(a.cmp(&b))
            });
            for run in bucket.chunk_by(|&a, &b| self.face(a as usize) == self.face(b as usize)) {
                dups.extend(run[1..].iter().map(|&f| DuplicateFace {
                    face: FaceId(f),
                    same_as: FaceId(run[0]),
                }));
            }
        }
        dups.sort_unstable_by_key(|d| d.face);
        dups
    }
}
