//! Differential test: the report straight from a triangle list
//! (`report_triangles`, `info_triangles`) against the report of the built
//! half-edge mesh, on random complexes: glued polygons (orientable or not,
//! closed or bordered) in several components, with faces removed, added
//! across existing edges, rewound, repeated, and isolated vertices.

use crate::topology_support;

use chimesh::glam::DVec3;
use chimesh::topology::{report, report_triangles};
use chimesh::{FaceList, Mesh};
use proptest::prelude::*;
use topology_support::PolygonWord;

/// A random polygon word: 1–3 glued pairs, 0–2 free sides.
fn word() -> impl Strategy<Value = PolygonWord> {
    (1usize..=3, 0usize..=2, any::<u64>()).prop_map(|(pairs, free, seed)| {
        let k = 2 * pairs + free;
        let mut rng = seed;
        let mut next = move |n: usize| {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (rng >> 33) as usize % n
        };
        let mut order: Vec<usize> = (0..k).collect();
        for i in (1..k).rev() {
            order.swap(i, next(i + 1));
        }
        let mut sides = vec![None; k];
        for p in 0..pairs {
            let (a, b) = (order[2 * p], order[2 * p + 1]);
            let rev = next(2) == 0;
            sides[a] = Some((b, rev));
            sides[b] = Some((a, rev));
        }
        PolygonWord { sides }
    })
}

/// What is done to the disjoint union of the glued meshes.
#[derive(Clone, Debug)]
struct Edits {
    /// Faces removed, by index modulo the count.
    remove: Vec<usize>,
    /// Faces rewound.
    rewind: Vec<usize>,
    /// Faces repeated (reversed or not).
    repeat: Vec<(usize, bool)>,
    /// New triangles on a face's edge and any vertex (often non-manifold).
    add: Vec<(usize, usize)>,
    isolated: usize,
}

fn edits() -> impl Strategy<Value = Edits> {
    // Most draws stay surfaces (rewinding keeps them one); removals,
    // repeats and additions usually make pinches and singular edges.
    let rare = |n: usize| prop_oneof![4 => Just(0usize), 1 => 1..=n];
    let indices = |n| proptest::collection::vec(any::<usize>(), n);
    (rare(3), 0usize..=4, rare(1), rare(2), 0usize..=2)
        .prop_flat_map(move |(removes, rewinds, repeats, adds, isolated)| {
            (
                indices(removes),
                indices(rewinds),
                proptest::collection::vec((any::<usize>(), any::<bool>()), repeats),
                proptest::collection::vec((any::<usize>(), any::<usize>()), adds),
                Just(isolated),
            )
        })
        .prop_map(|(remove, rewind, repeat, add, isolated)| Edits {
            remove,
            rewind,
            repeat,
            add,
            isolated,
        })
}

/// The triangles of `meshes` side by side, then `edits` applied.
fn complex(meshes: &[Mesh], edits: &Edits) -> (usize, Vec<[u32; 3]>) {
    let mut tris = Vec::new();
    let mut n = 0u32;
    for m in meshes {
        for face in m.to_face_list().iter() {
            tris.push([face[0] + n, face[1] + n, face[2] + n]);
        }
        n += m.n_vertices() as u32;
    }
    for &i in &edits.rewind {
        let k = i % tris.len();
        tris[k].swap(1, 2);
    }
    for &(i, reversed) in &edits.repeat {
        let mut t = tris[i % tris.len()];
        if reversed {
            t.swap(0, 1);
        }
        tris.push(t);
    }
    for &(i, v) in &edits.add {
        let t = tris[i % tris.len()];
        let w = (v % n as usize) as u32;
        if !t.contains(&w) {
            tris.push([t[0], t[1], w]);
        }
    }
    for &i in &edits.remove {
        if tris.len() > 1 {
            tris.remove(i % tris.len());
        }
    }
    (n as usize + edits.isolated, tris)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn the_fast_path_agrees_with_the_general_one(
        words in proptest::collection::vec(word(), 1..=3),
        edits in edits(),
    ) {
        let meshes: Vec<Mesh> = words.iter().map(|w| w.mesh(3, 2)).collect();
        let (n, tris) = complex(&meshes, &edits);
        let faces = FaceList::from_triangles(&tris);
        let positions: Vec<DVec3> = (0..n)
            .map(|i| DVec3::new(i as f64, (i * i % 7) as f64, (i % 3) as f64 * 0.5))
            .collect();
        let mesh = Mesh::from_faces(positions.clone(), &faces).expect("indices in range");
        let general = report(&mesh);
        let surfaces = general.non_manifold_edges == 0
            && general.non_manifold_vertices == 0
            && general.degenerate_faces == 0
            && general.duplicate_faces == 0;
        let fast = report_triangles(n, &faces, |_, _| {});
        // The fast path covers exactly the complexes of surfaces and points.
        prop_assert_eq!(fast.is_some(), surfaces, "{:?}", general);
        if let Some(fast) = fast {
            prop_assert_eq!(&fast, &general);
            let info = chimesh::info_triangles(&positions, &faces).expect("same path");
            let full = chimesh::info(&mesh, None);
            prop_assert_eq!(&info.report, &full.report);
            prop_assert_eq!(info.mesh_diameter.to_bits(), full.mesh_diameter.to_bits());
        }
    }
}
