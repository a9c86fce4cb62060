//! Sparse LU of the five-point Newton Jacobian on the structured mesh (faer).
//!
//! The sparsity pattern of a 2D five-point stencil never changes, so the
//! symbolic factorisation (COLAMD ordering, elimination structure) is built once
//! per mesh and only the numeric factorisation is refilled each Newton iteration.
//! Everything runs sequentially (`Par::Seq`): no thread pool inside the FMU, and
//! bit-reproducible results whatever the caller.
//!
//! The Jacobian `J = V/Δt + A D` (A the conductance matrix, D = diag(dT/dH) ≥ 0) is
//! not symmetric but column diagonally dominant, so LU with partial pivoting is
//! stable on it; a Cholesky factorisation would need D > 0, which fails on the
//! eutectic and pure-metal plateaus (dT/dH = 0).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::mat::MatMut;
use faer::sparse::linalg::lu::{factorize_symbolic_lu, NumericLu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par};
use thiserror::Error;

/// Failure of the linear solver.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum LinalgError {
    /// The symbolic analysis or the numeric factorisation failed.
    #[error("sparse LU factorisation failed: {0}")]
    Factorization(String),
}

/// Five-point pattern (CSC, rows sorted) plus the LU factorisation scratch.
pub struct FivePointLu {
    n: usize,
    nx: usize,
    symbolic: SymbolicSparseColMat<usize>,
    lu_symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_mem: MemBuffer,
    solve_mem: MemBuffer,
    /// Values in CSC order.
    pub values: Vec<f64>,
    /// Position of the diagonal entry of each column in `values`.
    pub diag: Vec<usize>,
}

impl std::fmt::Debug for FivePointLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FivePointLu").field("n", &self.n).finish()
    }
}

impl FivePointLu {
    /// Builds the pattern of an `nx × ny` five-point stencil (cell `j*nx + i`) and
    /// its symbolic LU.
    pub fn new(nx: usize, ny: usize) -> Result<Self, LinalgError> {
        let n = nx * ny;
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(5 * n);
        let mut diag = Vec::with_capacity(n);
        col_ptr.push(0);
        for k in 0..n {
            let (i, j) = (k % nx, k / nx);
            if j > 0 {
                row_idx.push(k - nx);
            }
            if i > 0 {
                row_idx.push(k - 1);
            }
            diag.push(row_idx.len());
            row_idx.push(k);
            if i + 1 < nx {
                row_idx.push(k + 1);
            }
            if j + 1 < ny {
                row_idx.push(k + nx);
            }
            col_ptr.push(row_idx.len());
        }
        let nnz = row_idx.len();
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let lu_symbolic = factorize_symbolic_lu(symbolic.as_ref(), Default::default())
            .map_err(|e| LinalgError::Factorization(format!("{e:?}")))?;
        let factor_mem = MemBuffer::try_new(
            lu_symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
        )
        .map_err(|e| LinalgError::Factorization(format!("{e:?}")))?;
        let solve_mem = MemBuffer::try_new(lu_symbolic.solve_in_place_scratch::<f64>(1, Par::Seq))
            .map_err(|e| LinalgError::Factorization(format!("{e:?}")))?;
        Ok(Self {
            n,
            nx,
            symbolic,
            lu_symbolic,
            numeric: NumericLu::new(),
            factor_mem,
            solve_mem,
            values: vec![0.0; nnz],
            diag,
        })
    }

    /// Mesh cells along x the pattern was built for.
    pub fn nx(&self) -> usize {
        self.nx
    }

    /// Number of unknowns.
    pub fn len(&self) -> usize {
        self.n
    }

    /// True for an empty system (never: a mesh has ≥ 1 cell).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Row indices of column `k` and the matching range of `values`.
    pub fn column(&self, k: usize) -> (&[usize], std::ops::Range<usize>) {
        let cp = self.symbolic.col_ptr();
        let r = cp[k]..cp[k + 1];
        (&self.symbolic.row_idx()[r.clone()], r)
    }

    /// Factorises the current `values` and solves `J x = rhs` in place.
    pub fn factorize_and_solve(&mut self, rhs: &mut [f64]) -> Result<(), LinalgError> {
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), &self.values);
        let lu = self
            .lu_symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                mat,
                Par::Seq,
                MemStack::new(&mut self.factor_mem),
                Default::default(),
            )
            .map_err(|e| LinalgError::Factorization(format!("{e:?}")))?;
        let rhs = MatMut::from_column_major_slice_mut(rhs, self.n, 1);
        lu.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut self.solve_mem));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_small_nonsymmetric_system() {
        let (nx, ny) = (3, 4);
        let mut lu = FivePointLu::new(nx, ny).expect("symbolic");
        // J = 4 I − off-diagonals scaled per column: column diagonally dominant.
        for k in 0..nx * ny {
            let (rows, r) = lu.column(k);
            let rows = rows.to_vec();
            for (p, &i) in r.zip(rows.iter()) {
                lu.values[p] = if i == k {
                    4.0
                } else {
                    -0.5 - 0.1 * k as f64 / 12.0
                };
            }
        }
        let x_true: Vec<f64> = (0..nx * ny).map(|k| (k as f64).sin()).collect();
        let mut b = vec![0.0; nx * ny];
        for k in 0..nx * ny {
            let (rows, r) = lu.column(k);
            for (p, &i) in r.zip(rows.iter()) {
                b[i] += lu.values[p] * x_true[k];
            }
        }
        lu.factorize_and_solve(&mut b).expect("factorise");
        for k in 0..nx * ny {
            // Direct solve of a well-conditioned 12×12 system: round-off only.
            assert!((b[k] - x_true[k]).abs() < 1e-12);
        }
    }
}
