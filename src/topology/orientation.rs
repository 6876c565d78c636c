//! Orientability by 2-colouring the dual graph.
//!
//! Two faces across a manifold edge agree when they run opposite ways along
//! it (the twin is not flipped). Colour each face by "keep" or "reverse" so
//! that, after reversing, every pair agrees: a breadth-first search sets
//! colour(g) = colour(f) XOR flipped(f, g) and a contradiction proves the
//! component non-orientable. Cut sides of non-manifold edges have no face
//! twin and constrain nothing.

use std::collections::VecDeque;

use crate::Mesh;

use super::components::Components;

const UNSEEN: u8 = 2;

/// Per component: can its faces be oriented consistently?
pub fn orientable_components(mesh: &Mesh, components: &Components) -> Vec<bool> {
    face_orientation(mesh, components).1
}

/// Per face, 0 to keep its winding or 1 to reverse it (an orientation
/// where its component has one), and per component whether it has one.
pub fn face_orientation(mesh: &Mesh, components: &Components) -> (Vec<u8>, Vec<bool>) {
    let mut orientable = vec![true; components.count()];
    let mut colour = vec![UNSEEN; mesh.n_faces()];
    let mut queue = VecDeque::new();
    for seed in mesh.faces() {
        if colour[seed.index()] != UNSEEN {
            continue;
        }
        let component = components.of_vertex(mesh.origin(mesh.face_halfedge(seed)));
        colour[seed.index()] = 0;
        queue.push_back(seed);
        while let Some(f) = queue.pop_front() {
            for h in mesh.face_halfedges(f) {
                let Some(g) = mesh.face(mesh.twin(h)) else {
                    continue;
                };
                let want = colour[f.index()] ^ u8::from(mesh.is_twin_flipped(h));
                match colour[g.index()] {
                    UNSEEN => {
                        colour[g.index()] = want;
                        queue.push_back(g);
                    }
                    c if c != want => orientable[component] = false,
                    _ => {}
                }
            }
        }
    }
    (colour, orientable)
}
