//! An independent check of homology generators: the boundary matrices
//! rebuilt from the faces, ranks by dense Gaussian elimination over GF(p).

use chimesh::topology::generators::FaceCycle;
use chimesh::topology::{AbelianGroup, Generators, TopologyReport};
use chimesh::Mesh;

/// Vectors over GF(p) on the edges (or faces), p prime and small.
fn rank(mut vectors: Vec<Vec<u64>>, p: u64) -> usize {
    let Some(len) = vectors.first().map(Vec::len) else {
        return 0;
    };
    let mut rank = 0;
    for col in 0..len {
        let Some(pivot) = (rank..vectors.len()).find(|&i| !vectors[i][col].is_multiple_of(p))
        else {
            continue;
        };
        vectors.swap(rank, pivot);
        let inv = (1..p).find(|x| x * vectors[rank][col] % p == 1).unwrap();
        let pivot_row: Vec<u64> = vectors[rank].iter().map(|x| x * inv % p).collect();
        for (i, v) in vectors.iter_mut().enumerate() {
            if i != rank && v[col] % p != 0 {
                let f = v[col] % p;
                for (x, y) in v.iter_mut().zip(&pivot_row) {
                    *x = (*x + p * p - f * y % p) % p;
                }
            }
        }
        vectors[rank] = pivot_row;
        rank += 1;
    }
    rank
}

/// ∂₂ of each face over Z as a vector on the mesh's edges (a side from the
/// smaller vertex to the larger counts +1).
fn face_boundaries(mesh: &Mesh) -> Vec<Vec<i64>> {
    mesh.faces()
        .map(|f| {
            let mut v = vec![0i64; mesh.n_edges()];
            for h in mesh.face_halfedges(f) {
                let (a, b) = (mesh.origin(h), mesh.dest(h));
                v[mesh.edge(h).index()] += if a <= b { 1 } else { -1 };
            }
            v
        })
        .collect()
}

fn modp(v: &[i64], p: u64) -> Vec<u64> {
    v.iter().map(|&x| x.rem_euclid(p as i64) as u64).collect()
}

/// The boundary of an edge chain, per vertex.
fn vertex_boundary(mesh: &Mesh, chain: &[i64]) -> Vec<i64> {
    let mut b = vec![0; mesh.n_vertices()];
    for e in mesh.edges() {
        let (u, v) = mesh.edge_vertices(e);
        b[u.min(v).index()] -= chain[e.index()];
        b[u.max(v).index()] += chain[e.index()];
    }
    b
}

/// How many of `cycles` are independent modulo the boundaries over GF(p).
fn rank_mod_boundaries(boundaries: &[Vec<i64>], cycles: &[Vec<i64>], p: u64) -> usize {
    let b: Vec<Vec<u64>> = boundaries.iter().map(|v| modp(v, p)).collect();
    let mut all = b.clone();
    all.extend(cycles.iter().map(|c| modp(c, p)));
    rank(all, p) - rank(b, p)
}

/// Checks `g` against the report `r` of `mesh`; the message names what failed.
pub fn check_generators(mesh: &Mesh, r: &TopologyReport, g: &Generators) -> Result<(), String> {
    let n = mesh.n_edges();
    let boundaries = face_boundaries(mesh);
    // Z/2: cycles, as many as b₁, independent modulo boundaries.
    let z2: Vec<Vec<i64>> =
        g.z2.iter()
            .map(|c| {
                let mut v = vec![0i64; n];
                c.iter().for_each(|e| v[e.index()] = 1);
                v
            })
            .collect();
    for (i, c) in z2.iter().enumerate() {
        if vertex_boundary(mesh, c).iter().any(|x| x % 2 != 0) {
            return Err(format!("Z/2 cycle {i} is not closed"));
        }
    }
    if z2.len() as u64 != r.betti_z2[1] {
        return Err(format!(
            "{} Z/2 cycles for b1 = {}",
            z2.len(),
            r.betti_z2[1]
        ));
    }
    if rank_mod_boundaries(&boundaries, &z2, 2) != z2.len() {
        return Err("the Z/2 cycles are dependent modulo boundaries".into());
    }
    // Z: closed integer cycles, free count b₁(Q), torsion product.
    let z: Vec<Vec<i64>> =
        g.z.iter()
            .map(|gen| {
                let mut v = vec![0i64; n];
                gen.chain.iter().for_each(|&(e, c)| v[e.index()] = c);
                v
            })
            .collect();
    for (i, c) in z.iter().enumerate() {
        if vertex_boundary(mesh, c).iter().any(|&x| x != 0) {
            return Err(format!("integer generator {i} is not a cycle"));
        }
    }
    let free = g.z.iter().filter(|x| x.order == 0).count() as u64;
    let orders = g.z.iter().map(|x| x.order).filter(|&o| o > 0);
    let group = AbelianGroup::from_diagonal(free, orders).map_err(|e| e.to_string())?;
    if group.to_string() != r.homology_z[1] {
        return Err(format!(
            "generators make {group}, H1 is {}",
            r.homology_z[1]
        ));
    }
    // Over GF(p), the free generators and those of order divisible by p
    // are independent modulo boundaries (H₁ ⊗ Z/p embeds in H₁(Z/p));
    // the others are boundaries there.
    for p in [2u64, 3] {
        let (keep, vanish): (Vec<usize>, Vec<usize>) =
            (0..z.len()).partition(|&i| g.z[i].order.is_multiple_of(u128::from(p)));
        let kept: Vec<Vec<i64>> = keep.iter().map(|&i| z[i].clone()).collect();
        if rank_mod_boundaries(&boundaries, &kept, p) != kept.len() {
            return Err(format!("integer generators dependent over GF({p})"));
        }
        for i in vanish {
            if rank_mod_boundaries(&boundaries, &[z[i].clone()], p) != 0 {
                return Err(format!(
                    "generator {i} of order {} is not a boundary mod {p}",
                    g.z[i].order
                ));
            }
        }
    }
    check_h2(mesh, r, g, &boundaries)
}

/// H₂ = ker ∂₂: over Z each class an integer cycle, over Z/2 a cycle mod 2;
/// as many as b₂ over Q (resp. Z/2), independent. The Z classes are
/// checked independent mod 2 and mod 3, which holds for a basis of the
/// whole kernel (a direct summand of Z^F) and for no proper sublattice of
/// index divisible by 2 or 3.
fn check_h2(
    mesh: &Mesh,
    r: &TopologyReport,
    g: &Generators,
    boundaries: &[Vec<i64>],
) -> Result<(), String> {
    let dense = |cycle: &FaceCycle| {
        let mut v = vec![0i64; mesh.n_faces()];
        cycle.faces.iter().for_each(|&(f, c)| v[f.index()] = c);
        v
    };
    let boundary = |v: &[i64]| {
        let mut sum = vec![0i64; mesh.n_edges()];
        for (f, &c) in v.iter().enumerate().filter(|(_, c)| **c != 0) {
            for (x, b) in sum.iter_mut().zip(&boundaries[f]) {
                *x += c * b;
            }
        }
        sum
    };
    for (over, classes, p, b2) in [
        ("Z", &g.h2.z, None, r.betti_q[2]),
        ("Z/2", &g.h2.z2, Some(2), r.betti_z2[2]),
    ] {
        let vectors: Vec<Vec<i64>> = classes.iter().map(dense).collect();
        for (i, v) in vectors.iter().enumerate() {
            let reduced = |x: &i64| p.map_or(*x, |p| x.rem_euclid(p));
            if boundary(v).iter().map(reduced).any(|x| x != 0) {
                return Err(format!("H2 class {i} over {over} is not a cycle"));
            }
            if classes[i].faces.is_empty() {
                return Err(format!("H2 class {i} over {over} is empty"));
            }
        }
        if vectors.len() as u64 != b2 {
            return Err(format!(
                "{} H2 classes over {over}, b2 = {b2}",
                vectors.len()
            ));
        }
        for q in p.map_or(vec![2u64, 3], |p| vec![p as u64]) {
            let m: Vec<Vec<u64>> = vectors.iter().map(|v| modp(v, q)).collect();
            if rank(m, q) != vectors.len() {
                return Err(format!("H2 classes over {over} dependent mod {q}"));
            }
        }
    }
    Ok(())
}
