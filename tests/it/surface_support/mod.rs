//! Helpers shared by the surface tests: checks the half-edge core does not
//! offer directly (until the topology report lands).

use std::collections::VecDeque;

use chimesh::{FaceId, Mesh};

/// Whether the faces can be oriented consistently: a face keeps its side of
/// each interior edge's orientation across an unflipped twin and changes it
/// across a flipped one.
pub fn orientable(mesh: &Mesh) -> bool {
    let mut sign: Vec<Option<bool>> = vec![None; mesh.n_faces()];
    for start in mesh.faces() {
        if sign[start.index()].is_some() {
            continue;
        }
        sign[start.index()] = Some(true);
        let mut queue = VecDeque::from([start]);
        while let Some(f) = queue.pop_front() {
            let s = sign[f.index()].unwrap();
            for h in mesh.face_halfedges(f) {
                let Some(g) = mesh.face(mesh.twin(h)) else {
                    continue;
                };
                let want = s ^ mesh.is_twin_flipped(h);
                match sign[g.index()] {
                    None => {
                        sign[g.index()] = Some(want);
                        queue.push_back(g);
                    }
                    Some(t) if t != want => return false,
                    Some(_) => {}
                }
            }
        }
    }
    true
}

pub fn connected(mesh: &Mesh) -> bool {
    let mut seen = vec![false; mesh.n_faces()];
    let mut queue = VecDeque::from([FaceId::new(0)]);
    seen[0] = true;
    while let Some(f) = queue.pop_front() {
        for h in mesh.face_halfedges(f) {
            if let Some(g) = mesh.face(mesh.twin(h)) {
                if !seen[g.index()] {
                    seen[g.index()] = true;
                    queue.push_back(g);
                }
            }
        }
    }
    seen.iter().all(|&s| s)
}
