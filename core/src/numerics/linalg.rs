//! Sparse LU of the five-point Newton Jacobian on the structured mesh (faer), for the
//! casting energy (2.3) and the solute transport (2.4).
//!
//! The pattern never changes, so the symbolic factorisation is built once per mesh and
//! only the numeric one refilled each Newton iteration; sequential (`Par::Seq`): no
//! thread pool inside the FMU, and bit-reproducible results. [`JacobianSolver::new`]
//! chooses [`BandLu`] (banded, no pivoting, ordered along the shorter axis: the strips
//! and plates) or [`FivePointLu`] (faer's sparse LU, COLAMD, partial pivoting: wide
//! meshes). The Jacobian `V/Δt + A diag(dT/dH)` is column diagonally dominant but not
//! symmetric, and dT/dH = 0 on the plateaus: LU, not Cholesky.
//!
//! `docs/NUMERICS.md`, "Newton Jacobian solve".

//! Pivoting is not needed in [`BandLu`]: Gaussian elimination on a strictly
//! column diagonally dominant matrix is stable without it and keeps the dominance
//! (Wilkinson), and J is strictly so because V/Δt > 0.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::mat::MatMut;
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuSymbolicParams, NumericLu, SymbolicLu};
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
        let lu_symbolic = factorize_symbolic_lu(symbolic.as_ref(), LuSymbolicParams::default())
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

/// Largest half bandwidth for which the band LU is used.
pub const MAX_BAND: usize = 64;

/// Banded LU (no pivoting) of a five-point matrix, unknowns ordered along the
/// shorter axis.
#[derive(Debug, Clone)]
pub struct BandLu {
    n: usize,
    bw: usize,
    /// Cell index → band position.
    perm: Vec<usize>,
    /// Row-major band storage: row r holds columns r − bw ..= r + bw.
    a: Vec<f64>,
    work: Vec<f64>,
}

impl BandLu {
    /// For an `nx × ny` mesh (cell `j*nx + i`).
    pub fn new(nx: usize, ny: usize) -> Self {
        let n = nx * ny;
        let (bw, perm) = if nx <= ny {
            (nx, (0..n).collect())
        } else {
            (ny, (0..n).map(|k| (k % nx) * ny + k / nx).collect())
        };
        Self {
            n,
            bw,
            perm,
            a: vec![0.0; n * (2 * bw + 1)],
            work: vec![0.0; n],
        }
    }

    /// Zeroes all entries.
    pub fn clear(&mut self) {
        self.a.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Sets entry (row cell, column cell); they must be equal or mesh neighbours.
    #[inline]
    pub fn set(&mut self, row: usize, col: usize, v: f64) {
        let (r, c) = (self.perm[row], self.perm[col]);
        let w = 2 * self.bw + 1;
        self.a[r * w + c + self.bw - r] = v;
    }

    /// Factorises in place and solves `J x = rhs` (rhs in cell order, overwritten).
    pub fn factorize_and_solve(&mut self, rhs: &mut [f64]) -> Result<(), LinalgError> {
        let (n, bw) = (self.n, self.bw);
        let w = 2 * bw + 1;
        let a = &mut self.a;
        for k in 0..n {
            let piv = a[k * w + bw];
            if !(piv.is_finite() && piv.abs() > 0.0) {
                return Err(LinalgError::Factorization(format!(
                    "zero or non-finite pivot {piv} at row {k}"
                )));
            }
            let end = (k + bw + 1).min(n);
            let len = end - k - 1;
            let (top, rest) = a.split_at_mut((k + 1) * w);
            let urow = &top[k * w + bw + 1..k * w + bw + 1 + len];
            for i in k + 1..end {
                let base = (i - k - 1) * w;
                let off = base + k + bw - i; // column k in row i
                let l = rest[off] / piv;
                rest[off] = l;
                if l != 0.0 {
                    let row = &mut rest[off + 1..off + 1 + len];
                    for (x, u) in row.iter_mut().zip(urow) {
                        *x -= l * u;
                    }
                }
            }
        }
        let y = &mut self.work;
        for (k, &p) in self.perm.iter().enumerate() {
            y[p] = rhs[k];
        }
        for i in 0..n {
            let lo = i.saturating_sub(bw);
            let mut s = y[i];
            for j in lo..i {
                s -= a[i * w + j + bw - i] * y[j];
            }
            y[i] = s;
        }
        for i in (0..n).rev() {
            let hi = (i + bw + 1).min(n);
            let mut s = y[i];
            for j in i + 1..hi {
                s -= a[i * w + j + bw - i] * y[j];
            }
            y[i] = s / a[i * w + bw];
        }
        for (k, &p) in self.perm.iter().enumerate() {
            rhs[k] = y[p];
        }
        Ok(())
    }
}

/// The Jacobian factorisation of a mesh: band or sparse.
#[derive(Debug)]
pub enum JacobianSolver {
    /// Banded LU (narrow meshes).
    Band(BandLu),
    /// faer sparse LU (wide meshes).
    Sparse(Box<FivePointLu>),
}

impl JacobianSolver {
    /// Band LU when `min(nx, ny) <= MAX_BAND`, else faer's sparse LU.
    pub fn new(nx: usize, ny: usize) -> Result<Self, LinalgError> {
        if nx.min(ny) <= MAX_BAND {
            Ok(JacobianSolver::Band(BandLu::new(nx, ny)))
        } else {
            Ok(JacobianSolver::Sparse(Box::new(FivePointLu::new(nx, ny)?)))
        }
    }

    /// Always faer's sparse LU with partial pivoting: for Jacobians that need not be
    /// column diagonally dominant (the upwind advection of an open wall's inflow).
    pub fn with_pivoting(nx: usize, ny: usize) -> Result<Self, LinalgError> {
        Ok(JacobianSolver::Sparse(Box::new(FivePointLu::new(nx, ny)?)))
    }

    /// True for the pivoting sparse factorisation.
    pub fn is_pivoting(&self) -> bool {
        matches!(self, JacobianSolver::Sparse(_))
    }

    /// Starts a new fill: the band factorisation works in place, so its fill-in
    /// must be zeroed (the sparse values are all overwritten by `set`).
    pub fn begin(&mut self) {
        if let JacobianSolver::Band(b) = self {
            b.clear();
        }
    }

    /// Sets entry (row cell, column cell), a diagonal or a mesh neighbour.
    #[inline]
    pub fn set(&mut self, row: usize, col: usize, v: f64) {
        match self {
            JacobianSolver::Band(b) => b.set(row, col, v),
            JacobianSolver::Sparse(s) => {
                let (rows, range) = s.column(col);
                let pos = range.start + rows.iter().position(|&r| r == row).unwrap_or(0);
                s.values[pos] = v;
            }
        }
    }

    /// Factorises and solves in place.
    pub fn factorize_and_solve(&mut self, rhs: &mut [f64]) -> Result<(), LinalgError> {
        match self {
            JacobianSolver::Band(b) => b.factorize_and_solve(rhs),
            JacobianSolver::Sparse(s) => s.factorize_and_solve(rhs),
        }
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

    #[test]
    fn band_and_sparse_agree() {
        for (nx, ny) in [(3, 5), (6, 2), (1, 4), (4, 1)] {
            let n = nx * ny;
            let mut band = JacobianSolver::Band(BandLu::new(nx, ny));
            let mut sparse =
                JacobianSolver::Sparse(Box::new(FivePointLu::new(nx, ny).expect("lu")));
            band.begin();
            for k in 0..n {
                let (i, j) = (k % nx, k / nx);
                let mut nb = vec![];
                if i > 0 {
                    nb.push(k - 1)
                }
                if i + 1 < nx {
                    nb.push(k + 1)
                }
                if j > 0 {
                    nb.push(k - nx)
                }
                if j + 1 < ny {
                    nb.push(k + nx)
                }
                for s in [&mut band, &mut sparse] {
                    s.set(k, k, 5.0 + k as f64 * 0.01);
                    for &r in &nb {
                        s.set(r, k, -1.0 - 0.02 * r as f64);
                    }
                }
            }
            let b0: Vec<f64> = (0..n).map(|k| (k as f64 * 0.7).cos()).collect();
            let (mut x1, mut x2) = (b0.clone(), b0.clone());
            band.factorize_and_solve(&mut x1).expect("band");
            sparse.factorize_and_solve(&mut x2).expect("sparse");
            for k in 0..n {
                // Two direct solves of a diagonally dominant system: round-off apart.
                assert!((x1[k] - x2[k]).abs() < 1e-12, "{nx}x{ny} {k}");
            }
        }
    }
}
