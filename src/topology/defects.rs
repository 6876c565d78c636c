//! Defect counts for the report, in linear time.
//!
//! [`Mesh::problems`] lists every defect with ids (what `chimesh check`
//! prints); the report needs only the numbers, and on a 2M-face mesh the
//! lists' per-face allocations and global sort of face keys dominate the
//! whole report. These counts use the same definitions (tests compare them
//! with `problems()` on every fixture and on random complexes): duplicates
//! are bucketed by their smallest vertex before any sorting, and face
//! vertex lists reuse one buffer.

use crate::{FaceId, Mesh};

/// How many of each defect the mesh has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DefectCounts {
    pub degenerate_faces: usize,
    pub duplicate_faces: usize,
    pub non_manifold_edges: usize,
    pub non_manifold_vertices: usize,
    pub isolated_vertices: usize,
    pub inconsistently_oriented_edges: usize,
}

impl DefectCounts {
    pub fn of(mesh: &Mesh) -> Self {
        let sorted = SortedFaces::of(mesh);
        Self {
            degenerate_faces: mesh.faces().filter(|&f| sorted.is_degenerate(f)).count(),
            duplicate_faces: sorted.duplicates(mesh.n_vertices()),
            non_manifold_edges: mesh.non_manifold_edges().count(),
            non_manifold_vertices: non_manifold_vertices(mesh),
            isolated_vertices: mesh.vertices().filter(|&v| mesh.is_isolated(v)).count(),
            inconsistently_oriented_edges: mesh
                .halfedges()
                .filter(|&h| {
                    // Count each edge once, from its smaller half-edge id.
                    let t = mesh.twin(h);
                    h < t
                        && mesh.is_twin_flipped(h)
                        && mesh.face(h).is_some()
                        && mesh.face(t).is_some()
                })
                .count(),
        }
    }
}

/// Each face's vertex ids, sorted, stored flat.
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
            vertices.extend(mesh.face_vertices(f).map(|v| v.index() as u32));
            vertices[start..].sort_unstable();
            offsets.push(vertices.len() as u32);
        }
        Self { offsets, vertices }
    }

    fn face(&self, f: usize) -> &[u32] {
        &self.vertices[self.offsets[f] as usize..self.offsets[f + 1] as usize]
    }

    /// Fewer than 3 corners, or a vertex repeated.
    fn is_degenerate(&self, f: FaceId) -> bool {
        let vs = self.face(f.index());
        vs.len() < 3 || vs.windows(2).any(|w| w[0] == w[1])
    }

    /// Faces whose vertex set equals an earlier face's. Equal sets share
    /// their smallest vertex, so a counting sort by it leaves tiny buckets.
    fn duplicates(&self, n_vertices: usize) -> usize {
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
        let mut count = 0;
        for w in start.windows(2) {
            let bucket = &mut order[w[0] as usize..w[1] as usize];
            if bucket.len() > 1 {
                bucket.sort_unstable_by(|&a, &b| self.face(a as usize).cmp(self.face(b as usize)));
                count += bucket
                    .chunk_by(|&a, &b| self.face(a as usize) == self.face(b as usize))
                    .map(|run| run.len() - 1)
                    .sum::<usize>();
            }
        }
        count
    }
}

/// Vertices whose faces are not one fan or one closed cycle (as in
/// `Mesh::problems`): on a cut side, with several boundary gaps, or with
/// corners the circulator does not reach from the anchor.
fn non_manifold_vertices(mesh: &Mesh) -> usize {
    let n = mesh.n_vertices();
    let mut corners = vec![0u32; n];
    let mut gaps = vec![0u32; n];
    let mut on_cut = vec![false; n];
    for h in mesh.halfedges() {
        let v = mesh.origin(h).index();
        if mesh.face(h).is_some() {
            corners[v] += 1;
        } else {
            gaps[v] += 1;
            on_cut[v] |= mesh.is_cut(h);
        }
    }
    mesh.vertices()
        .filter(|&v| {
            let i = v.index();
            corners[i] > 0
                && (on_cut[i]
                    || gaps[i] > 1
                    || mesh.outgoing(v).filter(|&h| mesh.face(h).is_some()).count()
                        != corners[i] as usize)
        })
        .count()
}
