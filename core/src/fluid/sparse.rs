//! Sparse pattern of the Q4 velocity system and its faer LU.
//!
//! Two velocity unknowns per node, interleaved: dof `2k + c` is component `c`
//! (0 = x, 1 = y) of node `k`. A node couples to the nodes of the elements around
//! it (its 3 × 3 node neighbourhood), so column `2k + c` holds the 2 × 9 dofs of
//! that neighbourhood. The pattern, the scatter map from element matrices to
//! the CSC values and the symbolic LU (COLAMD ordering, elimination structure)
//! are built once per mesh; each nonlinear iteration only refills `values` and
//! redoes the numeric factorisation. Everything runs with `Par::Seq`: no thread
//! pool inside an FMU, and bit-reproducible results.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::mat::MatMut;
use faer::sparse::linalg::lu::{
    factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu,
};
use faer::sparse::linalg::LuError;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par};

use super::mesh::NodeMesh;
use super::FluidError;

/// Local dofs of a Q4 element: 4 nodes × 2 components.
pub const ELEMENT_DOFS: usize = 8;

/// CSC pattern + scatter map + LU workspace of the fluid velocity system.
pub struct QuadSystem {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    lu_symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_mem: MemBuffer,
    solve_mem: MemBuffer,
    /// `numeric` holds a successful factorisation of some earlier `values`.
    factored: bool,
    /// Matrix values in CSC order.
    pub values: Vec<f64>,
    /// Position in `values` of each column's diagonal entry.
    pub diag: Vec<usize>,
    /// `scatter[64 e + 8 s + r]`: position in `values` of local entry (row r,
    /// column s) of element `e`.
    pub scatter: Vec<usize>,
}

impl std::fmt::Debug for QuadSystem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("QuadSystem")
            .field("n", &self.n)
            .field("nnz", &self.values.len())
            .finish()
    }
}

fn lu_error(e: LuError, what: &str) -> FluidError {
    match e {
        LuError::SymbolicSingular { index } => FluidError::SingularMatrix {
            reason: format!("{what}: structurally singular, no pivot at elimination step {index}"),
        },
        LuError::Generic(g) => FluidError::SingularMatrix {
            reason: format!("{what}: {g:?}"),
        },
    }
}

impl QuadSystem {
    /// Builds the pattern, the scatter map and the symbolic LU for `mesh`.
    pub fn new(mesh: &NodeMesh) -> Result<Self, FluidError> {
        let (nxn, nyn) = (mesh.nx() + 1, mesh.ny() + 1);
        let n = 2 * mesh.n_nodes();
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(18 * n);
        let mut diag = Vec::with_capacity(n);
        col_ptr.push(0);
        for dof in 0..n {
            let (i, j) = mesh.node_ij(dof / 2);
            // Rows sorted: node numbers increase with (j, i), dofs with (node, c).
            for jj in j.saturating_sub(1)..=(j + 1).min(nyn - 1) {
                for ii in i.saturating_sub(1)..=(i + 1).min(nxn - 1) {
                    let m = mesh.node(ii, jj);
                    for c in 0..2 {
                        if 2 * m + c == dof {
                            diag.push(row_idx.len());
                        }
                        row_idx.push(2 * m + c);
                    }
                }
            }
            col_ptr.push(row_idx.len());
        }
        let nnz = row_idx.len();
        let mut scatter = Vec::with_capacity(mesh.n_elements() * 64);
        for e in 0..mesh.n_elements() {
            let nodes = mesh.element_nodes(e);
            for s in 0..ELEMENT_DOFS {
                let col = 2 * nodes[s / 2] + s % 2;
                let rows = &row_idx[col_ptr[col]..col_ptr[col + 1]];
                for r in 0..ELEMENT_DOFS {
                    let row = 2 * nodes[r / 2] + r % 2;
                    let pos = rows.binary_search(&row).map_err(|_| {
                        FluidError::Mesh(format!(
                            "internal: element {e} entry ({row}, {col}) missing from the pattern"
                        ))
                    })?;
                    scatter.push(col_ptr[col] + pos);
                }
            }
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let lu_symbolic = factorize_symbolic_lu(symbolic.as_ref(), LuSymbolicParams::default())
            .map_err(|e| FluidError::SingularMatrix {
                reason: format!("symbolic LU: {e:?}"),
            })?;
        let factor_mem = MemBuffer::try_new(
            lu_symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
        )
        .map_err(|e| FluidError::SingularMatrix {
            reason: format!("LU workspace: {e:?}"),
        })?;
        let solve_mem = MemBuffer::try_new(lu_symbolic.solve_in_place_scratch::<f64>(1, Par::Seq))
            .map_err(|e| FluidError::SingularMatrix {
                reason: format!("LU solve workspace: {e:?}"),
            })?;
        Ok(Self {
            n,
            symbolic,
            lu_symbolic,
            numeric: NumericLu::new(),
            factor_mem,
            solve_mem,
            factored: false,
            values: vec![0.0; nnz],
            diag,
            scatter,
        })
    }

    /// Number of unknowns.
    pub fn len(&self) -> usize {
        self.n
    }

    /// True for an empty system (never: a mesh has ≥ 4 nodes).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Column pointers and row indices (CSC).
    pub fn pattern(&self) -> (&[usize], &[usize]) {
        (self.symbolic.col_ptr(), self.symbolic.row_idx())
    }

    /// True once a factorisation (of some earlier `values`) is available.
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// Numeric LU of the current `values` (kept for [`Self::solve_factored`]).
    pub fn factorize(&mut self) -> Result<(), FluidError> {
        self.factored = false;
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), &self.values);
        self.lu_symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                mat,
                Par::Seq,
                MemStack::new(&mut self.factor_mem),
                Default::default(),
            )
            .map_err(|e| lu_error(e, "numeric LU"))?;
        self.factored = true;
        Ok(())
    }

    /// Solves `F x = rhs` in place with the stored factorisation F (of the
    /// `values` at the last [`Self::factorize`], not necessarily the current ones).
    pub fn solve_factored(&mut self, rhs: &mut [f64]) -> Result<(), FluidError> {
        if !self.factored {
            return Err(FluidError::SingularMatrix {
                reason: "solve requested before a successful factorisation".into(),
            });
        }
        // `numeric` is the output of `factorize_numeric_lu` on our own
        // `lu_symbolic` (guarded by `factored`), as `new_unchecked` requires.
        let lu = LuRef::new_unchecked(&self.lu_symbolic, &self.numeric);
        let rhs = MatMut::from_column_major_slice_mut(rhs, self.n, 1);
        lu.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut self.solve_mem));
        Ok(())
    }

    /// `out = b − A x` with the current `values`.
    pub fn residual(&self, x: &[f64], b: &[f64], out: &mut [f64]) {
        out.copy_from_slice(b);
        let (cp, ri) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        for col in 0..self.n {
            let xc = x[col];
            if xc != 0.0 {
                for k in cp[col]..cp[col + 1] {
                    out[ri[k]] -= self.values[k] * xc;
                }
            }
        }
    }

    /// Numeric LU of the current `values`, then `A x = rhs` solved in place.
    pub fn factorize_and_solve(&mut self, rhs: &mut [f64]) -> Result<(), FluidError> {
        self.factorize()?;
        self.solve_factored(rhs)
    }
}
