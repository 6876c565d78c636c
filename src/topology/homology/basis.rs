//! Generators of H₁ from the exact path's elimination (any complex).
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
use super::sparse;
use super::HomologyOverflow;

/// H₁ generators as combinations of fundamental cycles of the forest
/// `in_forest` names.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct ExactBasis {
    /// Over Z/2: one non-forest edge per generator.
    pub z2: Vec<EdgeId>,
    /// Over Z: the order (0 free) and the non-forest edges with coefficients.
    pub z: Vec<(u128, Vec<(EdgeId, i64)>)>,
}

/// The generators over Z/2 and Z of the complex with the spanning forest
/// `in_forest`.
///
/// # Errors
/// [`HomologyOverflow`] when the integer elimination leaves `i64`.
pub(crate) fn exact_basis(mesh: &Mesh, in_forest: &[bool]) -> Result<ExactBasis, HomologyOverflow> {
    let d2 = chain::reduced_boundary(mesh, in_forest);
    let row_edge: Vec<EdgeId> = mesh.edges().filter(|e| !in_forest[e.index()]).collect();
    let over_f2 =
        sparse::diagonalize_logged(&d2.map(F2::from_i64), false).map_err(|_| HomologyOverflow)?;
    let z2 = non_pivot_rows(over_f2.n_rows, over_f2.pivots.iter().map(|p| p.0))
        .map(|k| row_edge[k as usize])
        .collect();
    let over_z = sparse::diagonalize_logged(&d2, true).map_err(|_| HomologyOverflow)?;
    let mut wanted: Vec<(u128, u32)> =
        non_pivot_rows(over_z.n_rows, over_z.pivots.iter().map(|p| p.0))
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
    let pulled = pull_back(&over_z.row_ops, over_z.n_rows, &rows)?;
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
    Ok(ExactBasis { z2, z })
}

/// Rows `0..n` that are not among `pivots`, ascending.
fn non_pivot_rows(n: usize, pivots: impl Iterator<Item = u32>) -> impl Iterator<Item = u32> {
    let mut is_pivot = vec![false; n];
    pivots.for_each(|r| is_pivot[r as usize] = true);
    (0..n as u32).filter(move |&r| !is_pivot[r as usize])
}

/// `R⁻¹·e_k` for each `k` of `wanted`, as (row, coefficient) pairs, rows
/// ascending. All at once, in one pass over the log: per row, the wanted
/// vectors it has a coefficient in, so the pass costs the log's length plus
/// the entries it moves, not the log once per generator.
fn pull_back(
    ops: &[(u32, i64, u32)],
    n_rows: usize,
    wanted: &[u32],
) -> Result<Vec<Vec<(u32, i64)>>, HomologyOverflow> {
    // x[row] = (generator, coefficient) pairs, generators ascending.
    let mut x: Vec<Vec<(u32, i64)>> = vec![Vec::new(); n_rows];
    for (g, &k) in wanted.iter().enumerate() {
        x[k as usize].push((g as u32, 1));
    }
    for &(t, q, r) in ops.iter().rev() {
        if x[r as usize].is_empty() || t == r {
            continue;
        }
        let source = x[r as usize].clone();
        let target = std::mem::take(&mut x[t as usize]);
        x[t as usize] = merge(target, &source, q)?;
    }
    let mut out = vec![Vec::new(); wanted.len()];
    for (row, terms) in x.into_iter().enumerate() {
        for (g, c) in terms {
            out[g as usize].push((row as u32, c));
        }
    }
    Ok(out)
}

/// `target + q·source`, both sorted by generator, zeros dropped.
fn merge(
    target: Vec<(u32, i64)>,
    source: &[(u32, i64)],
    q: i64,
) -> Result<Vec<(u32, i64)>, HomologyOverflow> {
    let mut out = Vec::with_capacity(target.len() + source.len());
    let (mut i, mut j) = (0, 0);
    while i < target.len() || j < source.len() {
        let (tg, sg) = (
            target.get(i).map_or(u32::MAX, |e| e.0),
            source.get(j).map_or(u32::MAX, |e| e.0),
        );
        let scaled = |c: i64| q.checked_mul(c).ok_or(HomologyOverflow);
        let (g, c) = if tg < sg {
            i += 1;
            target[i - 1]
        } else if sg < tg {
            j += 1;
            (sg, scaled(source[j - 1].1)?)
        } else {
            let v = target[i]
                .1
                .checked_add(scaled(source[j].1)?)
                .ok_or(HomologyOverflow)?;
            i += 1;
            j += 1;
            (tg, v)
        };
        if c != 0 {
            out.push((g, c));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::sparse::SparseMatrix;
    use super::*;

    #[test]
    fn a_pivot_of_two_is_a_generator_of_order_two() {
        let m = SparseMatrix {
            n_cols: 1,
            rows: vec![vec![(0u32, 2i64)]],
        };
        let e = sparse::diagonalize_logged(&m, true).unwrap();
        assert_eq!(e.pivots, vec![(0, 2)]);
        assert_eq!(pull_back(&e.row_ops, 1, &[0]).unwrap(), vec![vec![(0, 1)]]);
    }

    #[test]
    fn pulled_back_rows_undo_the_row_operations() {
        // Rows e0 = (1, 1) and e1 = (1, 1): one is cleared by the other, and the
        // free generator read back must not lie in the image, the multiples of e0 + e1.
        let m = SparseMatrix {
            n_cols: 2,
            rows: vec![vec![(0u32, 1i64), (1, 1)], vec![(0, 1), (1, 1)]],
        };
        let e = sparse::diagonalize_logged(&m, true).unwrap();
        let free: Vec<u32> = non_pivot_rows(2, e.pivots.iter().map(|p| p.0)).collect();
        assert_eq!(free.len(), 1);
        let x = pull_back(&e.row_ops, 2, &free).unwrap().remove(0);
        // The generator must be outside the image: not a multiple of (1, 1).
        let coefficient = |r: u32| x.iter().find(|t| t.0 == r).map_or(0, |t| t.1);
        assert_ne!(coefficient(0), coefficient(1), "{x:?}");
    }
}
