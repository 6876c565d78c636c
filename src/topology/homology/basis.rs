//! Generators of H₁ and a basis of H₂ from the exact path's elimination (any complex).
//!
//! The rows of the reduced boundary matrix are the non-forest edges, each
//! standing for its fundamental cycle; H₁ is the matrix's cokernel. The
//! elimination is `D = R·M·C` with `D` diagonal, so `e_k ↦ R⁻¹·e_k` maps the
//! cokernel of `D` onto that of `M`: a row that never became a pivot is a
//! free generator, a pivot row with diagonal entry `d` (|d| > 1) a generator
//! of order |d|. `R⁻¹·e_k` is read back from the logged row operations
//! (`row[t] −= q·row[r]` has inverse `x[t] += q·x[r]`, applied last to
//! first). Over Z/2 every pivot is a unit and a source row is a pivot from
//! then on, so `R⁻¹·e_k = e_k` for every non-pivot row: one fundamental
//! cycle per generator.

use crate::{EdgeId, Mesh};

use super::chain;
use super::ring::{Ring, F2};
use super::sparse::{self, Elimination, Logs};
use super::HomologyOverflow;

/// H₁ generators as combinations of fundamental cycles of the forest
/// `in_forest` names, and (when asked) a basis of H₂ = ker ∂₂.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct ExactBasis {
    /// Over Z/2: one non-forest edge per generator.
    pub z2: Vec<EdgeId>,
    /// Over Z: the order (0 free) and the non-forest edges with coefficients.
    pub z: Vec<(u128, Vec<(EdgeId, i64)>)>,
    /// H₂ over Z/2: each class its face indices, ascending.
    pub h2_z2: Vec<Vec<u32>>,
    /// H₂ over Z: each class its face indices with coefficients, ascending.
    pub h2_z: Vec<Vec<(u32, i64)>>,
}

/// The generators over Z/2 and Z of the complex with the spanning forest
/// `in_forest`; with `h2`, a basis of ker ∂₂ over both as well.
///
/// A 2-complex has no 3-cells, so H₂ is ker ∂₂ itself. The elimination is
/// `D = R·M·C` with `D` diagonal; `ker D` is spanned by the columns that
/// never held a pivot, so `C·e_k` for those columns is a basis of `ker M`
/// (over Z too: `C` is unimodular). `C·e_k` is read back from the logged
/// column operations like `R⁻¹·e_k` from the row operations. Dropping the
/// forest's rows keeps the kernel: a 2-chain whose boundary lies on a
/// forest has boundary zero, since a forest carries no nonzero 1-cycle.
///
/// # Errors
/// [`HomologyOverflow`] when the integer elimination leaves `i64`.
pub(crate) fn exact_basis(
    mesh: &Mesh,
    in_forest: &[bool],
    h2: bool,
) -> Result<ExactBasis, HomologyOverflow> {
    let d2 = chain::reduced_boundary(mesh, in_forest);
    let row_edge: Vec<EdgeId> = mesh.edges().filter(|e| !in_forest[e.index()]).collect();
    let logs = |rows| Logs { rows, cols: h2 };
    let over_f2 = sparse::diagonalize_logged(&d2.map(F2::from_i64), logs(false))
        .map_err(|_| HomologyOverflow)?;
    let z2 = not_among(over_f2.n_rows, over_f2.pivots.iter().map(|p| p.0))
        .map(|k| row_edge[k as usize])
        .collect();
    let over_z = sparse::diagonalize_logged(&d2, logs(true)).map_err(|_| HomologyOverflow)?;
    let mut wanted: Vec<(u128, u32)> = not_among(over_z.n_rows, over_z.pivots.iter().map(|p| p.0))
        .map(|k| (0, k))
        .collect();
    wanted.extend(
        over_z
            .pivots
            .iter()
            .filter(|(_, d)| d.unsigned_abs() > 1)
            .map(|&(r, d)| (u128::from(d.unsigned_abs()), r)),
    );
    let rows: Vec<u32> = wanted.iter().map(|w| w.1).collect();
    let pulled = replay(&over_z.row_ops, Replay::InverseRows, over_z.n_rows, &rows)?;
    let z = wanted
        .iter()
        .zip(pulled)
        .map(|(&(order, _), terms)| {
            let terms = terms
                .into_iter()
                .map(|(r, c)| (row_edge[r as usize], c))
                .collect();
            (order, terms)
        })
        .collect();
    let (h2_z2, h2_z) = if h2 {
        let z2 = kernel(&over_f2)?
            .into_iter()
            .map(|v| v.into_iter().map(|(f, _)| f).collect())
            .collect();
        (z2, kernel(&over_z)?)
    } else {
        Default::default()
    };
    Ok(ExactBasis { z2, z, h2_z2, h2_z })
}

/// `C·e_k` for every column `k` that never held a pivot: a basis of the
/// matrix's kernel (the elimination must have logged its columns).
fn kernel<R: Ring>(e: &Elimination<R>) -> Result<Vec<Vec<(u32, R)>>, HomologyOverflow> {
    let free: Vec<u32> = not_among(e.n_cols, e.pivot_cols.iter().copied()).collect();
    replay(&e.col_ops, Replay::Columns, e.n_cols, &free)
}

/// `0..n` without the members of `used`, ascending.
fn not_among(n: usize, used: impl Iterator<Item = u32>) -> impl Iterator<Item = u32> {
    let mut is_used = vec![false; n];
    used.for_each(|r| is_used[r as usize] = true);
    (0..n as u32).filter(move |&r| !is_used[r as usize])
}

/// What [`replay`] applies to a unit vector, walking a log last to first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Replay {
    /// The inverse of the row operations: `(t, q, r)`, logged as
    /// `row[t] −= q·row[r]`, becomes `x[t] += q·x[r]`, giving `R⁻¹·e_k`.
    InverseRows,
    /// The column operations themselves: `(j, q, c)`, logged as
    /// `col[j] −= q·col[c]`, is `x[c] −= q·x[j]` on `C`'s right factor
    /// first, giving `C·e_k`.
    Columns,
}

/// The vectors `replay` makes of `e_k` for each `k` of `wanted`, as
/// (index, coefficient) pairs, indices ascending. All at once, in one pass
/// over the log: per index, the wanted vectors it has a coefficient in, so
/// the pass costs the log's length plus the entries it moves, not the log
/// once per generator.
fn replay<R: Ring>(
    ops: &[(u32, R, u32)],
    kind: Replay,
    n: usize,
    wanted: &[u32],
) -> Result<Vec<Vec<(u32, R)>>, HomologyOverflow> {
    let one = R::from_i64(1);
    // x[index] = (generator, coefficient) pairs, generators ascending.
    let mut x: Vec<Vec<(u32, R)>> = vec![Vec::new(); n];
    for (g, &k) in wanted.iter().enumerate() {
        x[k as usize].push((g as u32, one));
    }
    for &(a, q, b) in ops.iter().rev() {
        let (target, source, q) = match kind {
            Replay::InverseRows => (
                a,
                b,
                R::zero().sub_mul(q, one).map_err(|_| HomologyOverflow)?,
            ),
            Replay::Columns => (b, a, q),
        };
        if x[source as usize].is_empty() || target == source {
            continue;
        }
        let from = x[source as usize].clone();
        let into = std::mem::take(&mut x[target as usize]);
        x[target as usize] = sub_scaled(into, &from, q)?;
    }
    let mut out = vec![Vec::new(); wanted.len()];
    for (index, terms) in x.into_iter().enumerate() {
        for (g, c) in terms {
            out[g as usize].push((index as u32, c));
        }
    }
    Ok(out)
}

/// `target − q·source`, both sorted by generator, zeros dropped.
fn sub_scaled<R: Ring>(
    target: Vec<(u32, R)>,
    source: &[(u32, R)],
    q: R,
) -> Result<Vec<(u32, R)>, HomologyOverflow> {
    let mut out = Vec::with_capacity(target.len() + source.len());
    let (mut i, mut j) = (0, 0);
    while i < target.len() || j < source.len() {
        let (tg, sg) = (
            target.get(i).map_or(u32::MAX, |e| e.0),
            source.get(j).map_or(u32::MAX, |e| e.0),
        );
        let (g, base, scaled) = if tg < sg {
            i += 1;
            (tg, target[i - 1].1, R::zero())
        } else if sg < tg {
            j += 1;
            (sg, R::zero(), source[j - 1].1)
        } else {
            i += 1;
            j += 1;
            (tg, target[i - 1].1, source[j - 1].1)
        };
        let c = base.sub_mul(q, scaled).map_err(|_| HomologyOverflow)?;
        if !c.is_zero() {
            out.push((g, c));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::sparse::SparseMatrix;
    use super::*;

    const ROWS: Logs = Logs {
        rows: true,
        cols: false,
    };

    #[test]
    fn a_pivot_of_two_is_a_generator_of_order_two() {
        let m = SparseMatrix {
            n_cols: 1,
            rows: vec![vec![(0u32, 2i64)]],
        };
        let e = sparse::diagonalize_logged(&m, ROWS).unwrap();
        assert_eq!(e.pivots, vec![(0, 2)]);
        assert_eq!(
            replay(&e.row_ops, Replay::InverseRows, 1, &[0]).unwrap(),
            vec![vec![(0, 1)]]
        );
    }

    #[test]
    fn pulled_back_rows_undo_the_row_operations() {
        // Rows e0 = (1, 1) and e1 = (1, 1): one is cleared by the other, and the
        // free generator read back must not lie in the image, the multiples of e0 + e1.
        let m = SparseMatrix {
            n_cols: 2,
            rows: vec![vec![(0u32, 1i64), (1, 1)], vec![(0, 1), (1, 1)]],
        };
        let e = sparse::diagonalize_logged(&m, ROWS).unwrap();
        let free: Vec<u32> = not_among(2, e.pivots.iter().map(|p| p.0)).collect();
        assert_eq!(free.len(), 1);
        let x = replay(&e.row_ops, Replay::InverseRows, 2, &free)
            .unwrap()
            .remove(0);
        // The generator must be outside the image: not a multiple of (1, 1).
        let coefficient = |r: u32| x.iter().find(|t| t.0 == r).map_or(0, |t| t.1);
        assert_ne!(coefficient(0), coefficient(1), "{x:?}");
    }
}
