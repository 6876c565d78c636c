//! Sparse diagonalization by unimodular row and column operations.
//!
//! The result is a list of nonzero diagonal entries `d₁ … d_r` such that the
//! matrix is equivalent (over the ring) to `diag(d₁ … d_r, 0 …)`: over a
//! field `r` is the rank; over Z the cokernel is `Z^(m − r) ⊕ ⊕ Z/dᵢ`, and
//! [`super::group`] turns the dᵢ into invariant factors.
//!
//! Pivots are chosen to keep fill low: the shortest live row first, and in
//! it the entry whose column has the fewest live entries (Markowitz). Over
//! Z, unit pivots are used for as long as any row has one — they never grow
//! coefficients — and only the remaining core (no units anywhere) gets the
//! Euclidean treatment: the pivot is reduced against its column and row
//! until it divides all of them, each step strictly shrinking it.
//!
//! On a mesh-like complex a row (an edge) has at most two entries, a pivot
//! on a two-entry row merges the smaller face region into the larger, and
//! the whole elimination runs in O(F log F).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::ring::{Overflow, Ring};

/// A sparse matrix as rows of `(column, value)` sorted by column, no zeros.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SparseMatrix<R> {
    pub n_cols: usize,
    pub rows: Vec<Vec<(u32, R)>>,
}

impl<R: Ring> SparseMatrix<R> {
    /// The same matrix over another ring (entries mapped through i64).
    pub fn map<S: Ring>(&self, f: impl Fn(R) -> S) -> SparseMatrix<S> {
        let rows = self
            .rows
            .iter()
            .map(|row| {
                row.iter()
                    .map(|&(c, v)| (c, f(v)))
                    .filter(|(_, v)| !v.is_zero())
                    .collect()
            })
            .collect();
        SparseMatrix {
            n_cols: self.n_cols,
            rows,
        }
    }
}

/// The nonzero diagonal entries of an equivalent diagonal matrix.
pub(crate) fn diagonalize<R: Ring>(matrix: &SparseMatrix<R>) -> Result<Vec<R>, Overflow> {
    let mut e = Eliminator::new(matrix);
    e.run(true)?;
    e.run(false)?;
    Ok(e.diagonal)
}

/// A diagonalization with what it did to the rows and columns: enough to
/// name the cokernel's generators in the matrix's own row basis and the
/// kernel's in its column basis.
#[derive(Clone, Debug)]
pub(crate) struct Elimination<R> {
    /// Each nonzero diagonal entry with the row and the column it ended in.
    pub pivots: Vec<(u32, R)>,
    pub pivot_cols: Vec<u32>,
    /// The row operations in order: `(t, q, r)` is `row[t] −= q · row[r]`.
    pub row_ops: Vec<(u32, R, u32)>,
    /// The column operations in order: `(j, q, c)` is `col[j] −= q · col[c]`.
    pub col_ops: Vec<(u32, R, u32)>,
    pub n_rows: usize,
    pub n_cols: usize,
}

/// Which operations [`diagonalize_logged`] records: the rows name the
/// cokernel's generators (over a field the pivot rows alone do), the
/// columns the kernel's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Logs {
    pub rows: bool,
    pub cols: bool,
}

/// [`diagonalize`], recording the pivots and the operations `logs` asks for.
pub(crate) fn diagonalize_logged<R: Ring>(
    matrix: &SparseMatrix<R>,
    logs: Logs,
) -> Result<Elimination<R>, Overflow> {
    let mut e = Eliminator::new(matrix);
    e.log = logs.rows.then(Vec::new);
    e.col_log = logs.cols.then(Vec::new);
    e.run(true)?;
    e.run(false)?;
    Ok(Elimination {
        pivots: e.pivot_rows.into_iter().zip(e.diagonal).collect(),
        pivot_cols: e.pivot_cols,
        row_ops: e.log.unwrap_or_default(),
        col_ops: e.col_log.unwrap_or_default(),
        n_rows: matrix.rows.len(),
        n_cols: matrix.n_cols,
    })
}

/// The rank of the matrix (meaningful over a field).
pub(crate) fn rank<R: Ring>(matrix: &SparseMatrix<R>) -> Result<usize, Overflow> {
    diagonalize(matrix).map(|d| d.len())
}

struct Eliminator<R> {
    rows: Vec<Vec<(u32, R)>>,
    row_alive: Vec<bool>,
    /// Rows that may hold each column: a superset, filtered on use.
    col_rows: Vec<Vec<u32>>,
    /// Exact number of live entries per column.
    col_count: Vec<u32>,
    /// Live rows by length; stale keys are skipped when popped.
    queue: BinaryHeap<Reverse<(u32, u32)>>,
    diagonal: Vec<R>,
    /// The row and column each diagonal entry ended in.
    pivot_rows: Vec<u32>,
    pivot_cols: Vec<u32>,
    /// Row and column operations, when asked for ([`diagonalize_logged`]).
    log: Option<Vec<(u32, R, u32)>>,
    col_log: Option<Vec<(u32, R, u32)>>,
    scratch: Vec<(u32, R)>,
}

impl<R: Ring> Eliminator<R> {
    fn new(matrix: &SparseMatrix<R>) -> Self {
        let mut col_rows = vec![Vec::new(); matrix.n_cols];
        let mut col_count = vec![0u32; matrix.n_cols];
        for (r, row) in matrix.rows.iter().enumerate() {
            for &(c, _) in row {
                col_rows[c as usize].push(r as u32);
                col_count[c as usize] += 1;
            }
        }
        Self {
            rows: matrix.rows.clone(),
            row_alive: vec![true; matrix.rows.len()],
            col_rows,
            col_count,
            queue: BinaryHeap::new(),
            diagonal: Vec::new(),
            pivot_rows: Vec::new(),
            pivot_cols: Vec::new(),
            log: None,
            col_log: None,
            scratch: Vec::new(),
        }
    }

    /// Pivots until no live row has an acceptable pivot: with `units_only`,
    /// rows without a unit entry are set aside (a later change to them
    /// re-queues them); otherwise every nonzero row is pivoted.
    fn run(&mut self, units_only: bool) -> Result<(), Overflow> {
        for r in 0..self.rows.len() {
            if self.row_alive[r] {
                self.enqueue(r as u32);
            }
        }
        while let Some(Reverse((len, r))) = self.queue.pop() {
            let ri = r as usize;
            if !self.row_alive[ri] || self.rows[ri].len() != len as usize {
                continue;
            }
            if len == 0 {
                // A zero row: a free generator of the cokernel, nothing to pivot.
                self.row_alive[ri] = false;
                continue;
            }
            if let Some(c) = self.choose_pivot(r, units_only) {
                self.pivot(r, c)?;
            }
        }
        Ok(())
    }

    fn enqueue(&mut self, r: u32) {
        self.queue
            .push(Reverse((self.rows[r as usize].len() as u32, r)));
    }

    /// The entry of smallest size, ties to the sparsest column, then the
    /// lowest column id.
    fn choose_pivot(&self, r: u32, units_only: bool) -> Option<u32> {
        self.rows[r as usize]
            .iter()
            .filter(|(_, v)| !units_only || v.is_unit())
            .min_by_key(|&&(c, v)| (v.size(), self.col_count[c as usize], c))
            .map(|&(c, _)| c)
    }

    fn get(&self, r: u32, c: u32) -> Option<R> {
        let row = &self.rows[r as usize];
        row.binary_search_by_key(&c, |&(j, _)| j)
            .ok()
            .map(|i| row[i].1)
    }

    /// Live rows other than `except` holding column `c`, ascending; also
    /// prunes the column's candidate list.
    fn rows_in_col(&mut self, c: u32, except: u32) -> Vec<u32> {
        let mut cands = std::mem::take(&mut self.col_rows[c as usize]);
        cands.sort_unstable();
        cands.dedup();
        cands.retain(|&r| self.row_alive[r as usize] && self.get(r, c).is_some());
        self.col_rows[c as usize] = cands.clone();
        cands.retain(|&r| r != except);
        cands
    }

    /// Splits off one diagonal entry, starting from pivot `(r, c)`.
    ///
    /// Over a field, or with a unit pivot, one pass clears the column by row
    /// operations and the row by column operations. Otherwise a remainder
    /// that the pivot does not divide becomes the new, strictly smaller,
    /// pivot and the pass repeats — so this terminates.
    fn pivot(&mut self, mut r: u32, mut c: u32) -> Result<(), Overflow> {
        loop {
            if let Some(t) = self.clear_column(r, c)? {
                r = t;
                continue;
            }
            if let Some(j) = self.clear_row(r, c)? {
                c = j;
                continue;
            }
            let a = self.get(r, c).expect("the pivot entry is live");
            self.diagonal.push(a);
            self.pivot_rows.push(r);
            self.pivot_cols.push(c);
            self.rows[r as usize].clear();
            self.row_alive[r as usize] = false;
            self.col_count[c as usize] = 0;
            return Ok(());
        }
    }

    /// Row operations reducing column `c` below pivot `(r, c)`; returns a row
    /// left with a nonzero remainder (the smallest), if any.
    fn clear_column(&mut self, r: u32, c: u32) -> Result<Option<u32>, Overflow> {
        let a = self.get(r, c).expect("the pivot entry is live");
        let mut smallest: Option<(u128, u32)> = None;
        for t in self.rows_in_col(c, r) {
            let b = self.get(t, c).expect("rows_in_col checked it");
            let (q, rem) = R::div_rem(b, a)?;
            if !q.is_zero() {
                self.subtract_row(t, q, r)?;
            }
            if !rem.is_zero() {
                keep_smaller(&mut smallest, (rem.size(), t));
            }
        }
        Ok(smallest.map(|(_, t)| t))
    }

    /// `row[t] −= q · row[r]`, keeping the column bookkeeping exact. Nothing
    /// changes on overflow.
    fn subtract_row(&mut self, t: u32, q: R, r: u32) -> Result<(), Overflow> {
        let mut out = std::mem::take(&mut self.scratch);
        out.clear();
        let (target, source) = (&self.rows[t as usize], &self.rows[r as usize]);
        let (mut i, mut j) = (0, 0);
        let mut created = Vec::new();
        let mut cancelled = Vec::new();
        while i < target.len() || j < source.len() {
            let tc = target.get(i).map_or(u32::MAX, |e| e.0);
            let sc = source.get(j).map_or(u32::MAX, |e| e.0);
            if tc < sc {
                out.push(target[i]);
                i += 1;
            } else if sc < tc {
                let v = R::zero().sub_mul(q, source[j].1)?;
                out.push((sc, v));
                created.push(sc);
                j += 1;
            } else {
                let v = target[i].1.sub_mul(q, source[j].1)?;
                if v.is_zero() {
                    cancelled.push(tc);
                } else {
                    out.push((tc, v));
                }
                i += 1;
                j += 1;
            }
        }
        for c in created {
            self.col_count[c as usize] += 1;
            self.col_rows[c as usize].push(t);
        }
        for c in cancelled {
            self.col_count[c as usize] -= 1;
        }
        self.scratch = std::mem::replace(&mut self.rows[t as usize], out);
        self.enqueue(t);
        if let Some(log) = &mut self.log {
            log.push((t, q, r));
        }
        Ok(())
    }

    /// Column operations reducing row `r` against pivot `(r, c)`, whose
    /// column holds only the pivot (so they touch row `r` alone). Returns a
    /// column left with a nonzero remainder (the smallest), if any.
    fn clear_row(&mut self, r: u32, c: u32) -> Result<Option<u32>, Overflow> {
        let a = self.get(r, c).expect("the pivot entry is live");
        let mut row = std::mem::take(&mut self.rows[r as usize]);
        let mut smallest: Option<(u128, u32)> = None;
        let mut result = Ok(());
        row.retain_mut(|(j, v)| {
            if *j == c || result.is_err() {
                return true;
            }
            let quotient = R::div_rem(*v, a);
            // The operation is col[j] −= q·col[c]; it touches row r alone
            // because column c holds only the pivot.
            if let (Ok((q, _)), Some(log)) = (&quotient, &mut self.col_log) {
                if !q.is_zero() {
                    log.push((*j, *q, c));
                }
            }
            match quotient {
                Ok((_, rem)) if rem.is_zero() => {
                    self.col_count[*j as usize] -= 1;
                    false
                }
                Ok((_, rem)) => {
                    *v = rem;
                    keep_smaller(&mut smallest, (rem.size(), *j));
                    true
                }
                Err(e) => {
                    result = Err(e);
                    true
                }
            }
        });
        self.rows[r as usize] = row;
        result?;
        Ok(smallest.map(|(_, j)| j))
    }
}

/// `Option::min` would prefer `None`; this keeps the smallest candidate seen.
fn keep_smaller(best: &mut Option<(u128, u32)>, candidate: (u128, u32)) {
    match best {
        Some(b) if *b <= candidate => {}
        _ => *best = Some(candidate),
    }
}

#[cfg(test)]
mod tests {
    use super::super::ring::{F2, F3};
    use super::*;

    fn matrix(n_cols: usize, dense: &[&[i64]]) -> SparseMatrix<i64> {
        let rows = dense
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(_, &v)| v != 0)
                    .map(|(c, &v)| (c as u32, v))
                    .collect()
            })
            .collect();
        SparseMatrix { n_cols, rows }
    }

    fn abs_sorted(mut d: Vec<i64>) -> Vec<i64> {
        d.iter_mut().for_each(|x| *x = x.abs());
        d.sort_unstable();
        d
    }

    #[test]
    fn diagonal_of_a_matrix_without_units_is_found_by_euclid() {
        // Invariant factors 2, 6 (det 12, gcd of entries 2): diagonal
        // entries must multiply to ±12 and reduce to the same group.
        let m = matrix(2, &[&[4, 6], &[2, 6]]);
        let d = abs_sorted(diagonalize(&m).unwrap());
        assert_eq!(d.iter().product::<i64>(), 12);
        assert_eq!(d, vec![2, 6]);
    }

    #[test]
    fn coprime_entries_reduce_to_a_unit() {
        let m = matrix(2, &[&[3, 5]]);
        assert_eq!(abs_sorted(diagonalize(&m).unwrap()), vec![1]);
    }

    #[test]
    fn rank_depends_on_the_field() {
        // The boundary of RP²'s one-cell model: a single 2-cell on 2a.
        let m = matrix(1, &[&[2]]);
        assert_eq!(rank(&m.map(F2::from_i64)).unwrap(), 0);
        assert_eq!(rank(&m.map(F3::from_i64)).unwrap(), 1);
        assert_eq!(abs_sorted(diagonalize(&m).unwrap()), vec![2]);
    }

    #[test]
    fn zero_rows_and_dependent_rows_do_not_count() {
        let m = matrix(
            3,
            &[&[1, 1, 0], &[0, 0, 0], &[2, 2, 0], &[0, 1, 1], &[1, 2, 1]],
        );
        assert_eq!(diagonalize(&m).unwrap().len(), 2);
        assert_eq!(rank(&m.map(F2::from_i64)).unwrap(), 2);
    }

    #[test]
    fn overflow_is_an_error_not_a_wrong_answer() {
        let big = i64::MAX / 2 + 7;
        let m = matrix(2, &[&[3, big], &[big, -big]]);
        assert_eq!(diagonalize(&m), Err(Overflow));
        let wide = m.map(|v| v as i128);
        let d = diagonalize(&wide).unwrap();
        assert_eq!(d.len(), 2);
    }

    #[test]
    fn random_dense_matrices_match_a_determinant() {
        // 3×3 integer matrices: |∏ dᵢ| equals |det| when nonsingular.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) % 7) as i64 - 3
        };
        for _ in 0..200 {
            let a: Vec<Vec<i64>> = (0..3).map(|_| (0..3).map(|_| next()).collect()).collect();
            let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
            let rows: Vec<&[i64]> = a.iter().map(|r| r.as_slice()).collect();
            let d = diagonalize(&matrix(3, &rows)).unwrap();
            if det != 0 {
                assert_eq!(d.len(), 3, "{a:?}");
                assert_eq!(d.iter().product::<i64>().abs(), det.abs(), "{a:?}");
            } else {
                assert!(d.len() < 3, "{a:?}");
            }
        }
    }
}
