//! Exact homology of the cell complex as stored: H₀, H₁, H₂ over Z (with
//! torsion), and from them the Betti numbers over Q and Z/p by the
//! universal coefficient theorem.
//!
//! [`exact`] works on any complex — non-manifold edges, pinched vertices,
//! degenerate and duplicate faces, isolated vertices — by diagonalizing the
//! face boundary matrix with sparse unimodular eliminations. Arithmetic is
//! checked `i64`, redone in `i128` in the (never yet seen) case of overflow.

pub(crate) mod basis;
pub(crate) mod chain;
mod group;
mod ring;
mod sparse;

pub use group::AbelianGroup;

use crate::Mesh;

use super::components::{spanning_forest, Components};
use ring::{Overflow, Ring};
use sparse::SparseMatrix;

/// H₀, H₁, H₂ of a 2-complex.
///
/// ```
/// use chimesh::SurfaceKind;
///
/// let rp2 = chimesh::glue(SurfaceKind::Rp2, 0.2)?;
/// let h = chimesh::homology(&rp2)?;
/// assert_eq!(h.to_strings(), ["Z", "Z/2", "0"]);
/// // Over Q the torsion vanishes; over Z/2 it shows in H₁ and H₂.
/// assert_eq!(h.betti_q(), [1, 0, 0]);
/// assert_eq!(h.betti_mod(2), [1, 1, 1]);
/// # Ok::<(), chimesh::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Homology {
    /// H₀, H₁, H₂.
    pub groups: [AbelianGroup; 3],
}

impl Homology {
    /// Betti numbers over Q: the free ranks.
    pub fn betti_q(&self) -> [u64; 3] {
        self.groups.clone().map(|g| g.rank)
    }

    /// Betti numbers over Z/p: dim Hᵢ ⊗ Z/p + dim Tor(Hᵢ₋₁, Z/p).
    pub fn betti_mod(&self, p: u128) -> [u64; 3] {
        let [h0, h1, h2] = &self.groups;
        [
            h0.dim_mod(p),
            h1.dim_mod(p) + h0.p_torsion(p),
            h2.dim_mod(p) + h1.p_torsion(p),
        ]
    }

    /// The groups as text: `["Z", "Z + Z/2", "0"]`.
    pub fn to_strings(&self) -> [String; 3] {
        self.groups.clone().map(|g| g.to_string())
    }
}

/// Why the exact path could not finish.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("integer homology overflowed 128-bit arithmetic while eliminating the boundary matrix")]
pub struct HomologyOverflow;

/// The homology of `mesh`'s complex, computed from its boundary matrices.
pub fn exact(mesh: &Mesh, components: &Components) -> Result<Homology, HomologyOverflow> {
    let d2 = chain::reduced_boundary(mesh, &spanning_forest(mesh));
    let diagonal = match integer_diagonal::<i64>(&d2) {
        Ok(d) => d,
        Err(Overflow) => integer_diagonal::<i128>(&d2).map_err(|_| HomologyOverflow)?,
    };
    let rank2 = diagonal.len() as u64;
    let h1 = AbelianGroup::from_diagonal(d2.rows.len() as u64 - rank2, diagonal.iter().copied())
        .map_err(|_| HomologyOverflow)?;
    Ok(Homology {
        groups: [
            AbelianGroup::free(components.count() as u64),
            h1,
            AbelianGroup::free(mesh.n_faces() as u64 - rank2),
        ],
    })
}

/// |dᵢ| of a diagonal form of `d2` over the integer ring `R`.
fn integer_diagonal<R: Ring + Into<i128>>(d2: &SparseMatrix<i64>) -> Result<Vec<u128>, Overflow> {
    let m = d2.map(R::from_i64);
    let d = sparse::diagonalize(&m)?;
    Ok(d.into_iter().map(|x| x.into().unsigned_abs()).collect())
}

/// When the integer path overflows: Betti numbers over Z/2 and Z/3 by
/// elimination over those fields (exact), over Q by elimination modulo
/// 2⁶¹ − 1 (exact unless that prime divides an invariant factor), and the
/// groups' free parts with the torsion of H₁ marked unknown.
pub(crate) fn field_fallback(
    mesh: &Mesh,
    components: &Components,
    _overflow: HomologyOverflow,
) -> ([u64; 3], [u64; 3], [u64; 3], [String; 3]) {
    let d2 = chain::reduced_boundary(mesh, &spanning_forest(mesh));
    let betti = |rank: usize| {
        let rank = rank as u64;
        [
            components.count() as u64,
            d2.rows.len() as u64 - rank,
            mesh.n_faces() as u64 - rank,
        ]
    };
    let field_rank = |m: Result<usize, Overflow>| m.expect("field arithmetic cannot overflow");
    let z2 = betti(field_rank(sparse::rank(&d2.map(ring::F2::from_i64))));
    let z3 = betti(field_rank(sparse::rank(&d2.map(ring::F3::from_i64))));
    let q = betti(field_rank(sparse::rank(&d2.map(ring::FBig::from_i64))));
    let free = |r: u64| AbelianGroup::free(r).to_string();
    let h1 = match q[1] {
        0 => "unknown torsion (overflow)".to_string(),
        r => format!("{} + unknown torsion (overflow)", free(r)),
    };
    let strings = [free(q[0]), h1, free(q[2])];
    (z2, z3, q, strings)
}

/// Betti numbers over Z/P computed directly by elimination over the field,
/// independently of the integer path (for cross-checks).
#[cfg(test)]
pub(crate) fn betti_over_field<const P: u64>(mesh: &Mesh) -> [u64; 3] {
    let d1 = chain::boundary_1(mesh).map(ring::Fp::<P>::from_i64);
    let d2 = chain::boundary_2(mesh, |_| true).map(ring::Fp::<P>::from_i64);
    let r1 = sparse::rank(&d1).expect("field arithmetic cannot overflow") as u64;
    let r2 = sparse::rank(&d2).expect("field arithmetic cannot overflow") as u64;
    let (v, e, f) = (
        mesh.n_vertices() as u64,
        mesh.n_edges() as u64,
        mesh.n_faces() as u64,
    );
    [v - r1, e - r1 - r2, f - r2]
}

#[cfg(test)]
pub(crate) mod tests;
