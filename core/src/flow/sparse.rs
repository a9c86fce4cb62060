//! Sparse pattern of a Q4 nodal system and its faer LU: [`NodeSystem<D>`] with `D`
//! unknowns per node — the fluid's velocity system [`QuadSystem`] (`D = 2`) and the
//! heat solve's temperature system [`ScalarSystem`] (`D = 1`).
//!
//! Dof `D k + c` is component `c` of node `k`; a node couples to its 3 × 3 node
//! neighbourhood. The pattern, the scatter map and the symbolic LU are built once per
//! mesh (each nonlinear iteration refills the values and refactorises), sequentially
//! (`Par::Seq`). [`QuadSystem::set_dense_block`] adds the dense block of the IEFGM
//! implicit/rigid coupling over the solid's footprint, analysed again only when the
//! footprint's dofs change.
//!
//! `docs/NUMERICS.md`, "Sparse nodal systems".

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::mat::MatMut;
use faer::sparse::linalg::lu::{
    factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu,
};
use faer::sparse::linalg::LuError;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par};

use super::FluidError;
use crate::numerics::node_mesh::NodeMesh;

/// Largest half bandwidth (in dofs) for which a system is factorised by the banded
/// LU ([`BandFactor`]) instead of faer's sparse LU: the casting's narrow plates
/// (14 nodes across, 2 dofs: 31; the accurate preset 27 nodes: 55).
pub const MAX_BAND_HALF_WIDTH: usize = 64;

/// Relative residual ‖b − A x‖∞ / ‖b‖∞ above which a banded solve is redone by
/// faer's pivoting LU.
const BAND_RESIDUAL_TOLERANCE: f64 = 1e-9;

/// Pivot-free banded LU, row-major band storage `a[i (2b + 1) + (j + b − i)]`.
///
/// For the narrow node systems of the casting (a 26 mm plate: 14 nodes across) the
/// band is 2·31 + 1 wide and n·b² flops beat the sparse LU's fill by ~10×. No
/// pivoting: the Q4 systems are mass + viscous + penalty (+ drag) with the SUPG
/// advection, a matrix with a positive definite symmetric part, on which Gaussian
/// elimination needs no pivots; every banded solve is still checked by its residual
/// and redone by faer's pivoting LU when it is not accurate
/// ([`BAND_RESIDUAL_TOLERANCE`]), so the result never depends on that argument.
#[derive(Clone, Debug)]
struct BandFactor {
    n: usize,
    b: usize,
    a: Vec<f64>,
}

impl BandFactor {
    fn new(n: usize, b: usize) -> Self {
        Self {
            n,
            b,
            a: vec![0.0; n * (2 * b + 1)],
        }
    }

    /// Loads CSC values and eliminates; false on a vanishing pivot.
    fn factorize(&mut self, col_ptr: &[usize], row_idx: &[usize], values: &[f64]) -> bool {
        let (n, b) = (self.n, self.b);
        let w = 2 * b + 1;
        self.a.iter_mut().for_each(|v| *v = 0.0);
        for col in 0..n {
            for k in col_ptr[col]..col_ptr[col + 1] {
                let row = row_idx[k];
                self.a[row * w + col + b - row] = values[k];
            }
        }
        let scale = (0..n)
            .map(|i| self.a[i * w + b].abs())
            .fold(0.0f64, f64::max)
            .max(f64::MIN_POSITIVE);
        for k in 0..n {
            let pivot = self.a[k * w + b];
            if pivot.is_nan() || pivot.abs() <= 1e-14 * scale {
                return false;
            }
            let last = (k + b).min(n - 1);
            for i in k + 1..=last {
                let lik = self.a[i * w + k + b - i];
                if lik == 0.0 {
                    continue;
                }
                let l = lik / pivot;
                self.a[i * w + k + b - i] = l;
                for j in k + 1..=last {
                    let akj = self.a[k * w + j + b - k];
                    if akj != 0.0 {
                        self.a[i * w + j + b - i] -= l * akj;
                    }
                }
            }
        }
        true
    }

    /// Forward and back substitution in place.
    fn solve(&self, x: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        let w = 2 * b + 1;
        for i in 0..n {
            let first = i.saturating_sub(b);
            let mut s = x[i];
            for j in first..i {
                s -= self.a[i * w + j + b - i] * x[j];
            }
            x[i] = s;
        }
        for i in (0..n).rev() {
            let last = (i + b).min(n - 1);
            let mut s = x[i];
            for j in i + 1..=last {
                s -= self.a[i * w + j + b - i] * x[j];
            }
            x[i] = s / self.a[i * w + b];
        }
    }
}

/// Local dofs of a Q4 element: 4 nodes × 2 components.
pub const ELEMENT_DOFS: usize = 8;

/// CSC pattern + scatter map + LU workspace of a Q4 system with `D` dofs per node.
pub struct NodeSystem<const D: usize> {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    lu_symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_mem: MemBuffer,
    solve_mem: MemBuffer,
    factor_req: StackReq,
    solve_req: StackReq,
    /// Q4 pattern alone (CSC), the base of the union with the dense block.
    base_col_ptr: Vec<usize>,
    base_row_idx: Vec<usize>,
    /// Sorted dofs of the dense block (empty: none).
    block_dofs: Vec<usize>,
    /// `block_pos[a·nb + b]`: position in `values` of block entry (row
    /// `block_dofs[a]`, column `block_dofs[b]`).
    pub block_pos: Vec<usize>,
    /// `numeric` holds a successful factorisation of some earlier `values`.
    factored: bool,
    /// Banded LU for narrow systems without a dense block (None otherwise).
    band: Option<BandFactor>,
    /// Half bandwidth of the Q4 pattern alone (the band's, once the block is gone).
    base_half_width: usize,
    /// The stored factorisation is the banded one.
    band_factored: bool,
    /// Matrix values in CSC order.
    pub values: Vec<f64>,
    /// Position in `values` of each column's diagonal entry.
    pub diag: Vec<usize>,
    /// `scatter[(4D)² e + 4D s + r]`: position in `values` of local entry (row r,
    /// column s) of element `e` (local dof `r` = component `r % D` of element node
    /// `r / D`): `64 e + 8 s + r` for the velocity, `16 e + 4 s + r` for heat.
    pub scatter: Vec<usize>,
}

/// The fluid velocity system: two dofs per node.
pub type QuadSystem = NodeSystem<2>;

/// A scalar (one dof per node) system: the heat solve's temperature.
pub type ScalarSystem = NodeSystem<1>;

impl<const D: usize> std::fmt::Debug for NodeSystem<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct(if D == 1 { "ScalarSystem" } else { "QuadSystem" })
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

impl<const D: usize> Clone for NodeSystem<D> {
    /// Deep copy; the LU workspaces are fresh buffers of the same size.
    fn clone(&self) -> Self {
        Self {
            n: self.n,
            symbolic: self.symbolic.clone(),
            lu_symbolic: self.lu_symbolic.clone(),
            numeric: self.numeric.clone(),
            factor_mem: MemBuffer::new(self.factor_req),
            solve_mem: MemBuffer::new(self.solve_req),
            factor_req: self.factor_req,
            solve_req: self.solve_req,
            base_col_ptr: self.base_col_ptr.clone(),
            base_row_idx: self.base_row_idx.clone(),
            block_dofs: self.block_dofs.clone(),
            block_pos: self.block_pos.clone(),
            band: self.band.clone(),
            base_half_width: self.base_half_width,
            band_factored: self.band_factored,
            factored: self.factored,
            values: self.values.clone(),
            diag: self.diag.clone(),
            scatter: self.scatter.clone(),
        }
    }
}

/// Symbolic LU and workspace sizes for a pattern.
fn symbolic_lu(
    symbolic: &SymbolicSparseColMat<usize>,
) -> Result<(SymbolicLu<usize>, StackReq, StackReq), FluidError> {
    let lu_symbolic = factorize_symbolic_lu(symbolic.as_ref(), LuSymbolicParams::default())
        .map_err(|e| FluidError::SingularMatrix {
            reason: format!("symbolic LU: {e:?}"),
        })?;
    let factor_req = lu_symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default());
    let solve_req = lu_symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
    Ok((lu_symbolic, factor_req, solve_req))
}

fn workspace(req: StackReq, what: &str) -> Result<MemBuffer, FluidError> {
    MemBuffer::try_new(req).map_err(|e| FluidError::SingularMatrix {
        reason: format!("{what}: {e:?}"),
    })
}

impl<const D: usize> NodeSystem<D> {
    /// Builds the pattern, the scatter map and the symbolic LU for `mesh`.
    pub fn new(mesh: &NodeMesh) -> Result<Self, FluidError> {
        let (nxn, nyn) = (mesh.nx() + 1, mesh.ny() + 1);
        let n = D * mesh.n_nodes();
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(9 * D * n);
        col_ptr.push(0);
        for dof in 0..n {
            let (i, j) = mesh.node_ij(dof / D);
            // Rows sorted: node numbers increase with (j, i), dofs with (node, c).
            for jj in j.saturating_sub(1)..=(j + 1).min(nyn - 1) {
                for ii in i.saturating_sub(1)..=(i + 1).min(nxn - 1) {
                    let m = mesh.node(ii, jj);
                    for c in 0..D {
                        row_idx.push(D * m + c);
                    }
                }
            }
            col_ptr.push(row_idx.len());
        }
        let symbolic =
            SymbolicSparseColMat::new_checked(n, n, col_ptr.clone(), None, row_idx.clone());
        let (lu_symbolic, factor_req, solve_req) = symbolic_lu(&symbolic)?;
        let half_width = (0..n)
            .flat_map(|c| {
                row_idx[col_ptr[c]..col_ptr[c + 1]]
                    .iter()
                    .map(move |&r| r.abs_diff(c))
            })
            .max()
            .unwrap_or(0);
        let band = (half_width <= MAX_BAND_HALF_WIDTH).then(|| BandFactor::new(n, half_width));
        let mut system = Self {
            band,
            base_half_width: half_width,
            band_factored: false,
            n,
            symbolic,
            lu_symbolic,
            numeric: NumericLu::new(),
            factor_mem: workspace(factor_req, "LU workspace")?,
            solve_mem: workspace(solve_req, "LU solve workspace")?,
            factor_req,
            solve_req,
            base_col_ptr: col_ptr,
            base_row_idx: row_idx,
            block_dofs: Vec::new(),
            block_pos: Vec::new(),
            factored: false,
            values: Vec::new(),
            diag: Vec::new(),
            scatter: Vec::new(),
        };
        system.maps(mesh)?;
        Ok(system)
    }

    /// Diagonal positions, element scatter map and block positions for the
    /// current pattern; resets `values`.
    fn maps(&mut self, mesh: &NodeMesh) -> Result<(), FluidError> {
        let (col_ptr, row_idx) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        let find = |row: usize, col: usize| -> Result<usize, FluidError> {
            let rows = &row_idx[col_ptr[col]..col_ptr[col + 1]];
            rows.binary_search(&row)
                .map(|pos| col_ptr[col] + pos)
                .map_err(|_| {
                    FluidError::Mesh(format!(
                        "internal: entry ({row}, {col}) missing from the pattern"
                    ))
                })
        };
        let mut diag = Vec::with_capacity(self.n);
        for dof in 0..self.n {
            diag.push(find(dof, dof)?);
        }
        let element_dofs = 4 * D;
        let mut scatter = Vec::with_capacity(mesh.n_elements() * element_dofs * element_dofs);
        for e in 0..mesh.n_elements() {
            let nodes = mesh.element_nodes(e);
            for s in 0..element_dofs {
                let col = D * nodes[s / D] + s % D;
                for r in 0..element_dofs {
                    let row = D * nodes[r / D] + r % D;
                    scatter.push(find(row, col)?);
                }
            }
        }
        let mut block_pos = Vec::with_capacity(self.block_dofs.len().pow(2));
        for &row in &self.block_dofs {
            for &col in &self.block_dofs {
                block_pos.push(find(row, col)?);
            }
        }
        self.diag = diag;
        self.scatter = scatter;
        self.block_pos = block_pos;
        self.values = vec![0.0; row_idx.len()];
        Ok(())
    }

    /// Sorted dofs of the dense block (empty when there is none).
    pub fn block_dofs(&self) -> &[usize] {
        &self.block_dofs
    }

    /// Makes the pattern the union of the Q4 pattern and a dense block over
    /// `dofs` (sorted, unique, < [`Self::len`]); rebuilds the maps and the
    /// symbolic LU only when `dofs` differs from the current block. Returns
    /// whether the pattern changed (then `values` is zeroed and the stored
    /// factorisation dropped).
    pub fn set_dense_block(&mut self, mesh: &NodeMesh, dofs: &[usize]) -> Result<bool, FluidError> {
        if dofs == self.block_dofs.as_slice() {
            return Ok(false);
        }
        if let Some(w) = dofs.windows(2).find(|w| w[1] <= w[0]) {
            return Err(FluidError::Mesh(format!(
                "dense block dofs not sorted and unique ({} then {})",
                w[0], w[1]
            )));
        }
        if let Some(&d) = dofs.iter().find(|&&d| d >= self.n) {
            return Err(FluidError::Mesh(format!(
                "dense block dof {d} beyond the {} unknowns",
                self.n
            )));
        }
        let mut col_ptr = Vec::with_capacity(self.n + 1);
        let mut row_idx = Vec::with_capacity(self.base_row_idx.len() + dofs.len() * dofs.len());
        col_ptr.push(0);
        for col in 0..self.n {
            let base = &self.base_row_idx[self.base_col_ptr[col]..self.base_col_ptr[col + 1]];
            if dofs.binary_search(&col).is_ok() {
                // Merge two sorted lists.
                let (mut a, mut b) = (0, 0);
                while a < base.len() || b < dofs.len() {
                    let next = match (base.get(a), dofs.get(b)) {
                        (Some(&x), Some(&y)) if x == y => {
                            a += 1;
                            b += 1;
                            x
                        }
                        (Some(&x), Some(&y)) if x < y => {
                            a += 1;
                            x
                        }
                        (Some(_), Some(&y)) => {
                            b += 1;
                            y
                        }
                        (Some(&x), None) => {
                            a += 1;
                            x
                        }
                        (None, Some(&y)) => {
                            b += 1;
                            y
                        }
                        (None, None) => unreachable!("loop condition"),
                    };
                    row_idx.push(next);
                }
            } else {
                row_idx.extend_from_slice(base);
            }
            col_ptr.push(row_idx.len());
        }
        let symbolic = SymbolicSparseColMat::new_checked(self.n, self.n, col_ptr, None, row_idx);
        let (lu_symbolic, factor_req, solve_req) = symbolic_lu(&symbolic)?;
        self.factor_mem = workspace(factor_req, "LU workspace")?;
        self.solve_mem = workspace(solve_req, "LU solve workspace")?;
        self.factor_req = factor_req;
        self.solve_req = solve_req;
        self.symbolic = symbolic;
        self.lu_symbolic = lu_symbolic;
        self.numeric = NumericLu::new();
        self.factored = false;
        // A dense block couples distant dofs: the band would span the system. Without
        // one the band is back, so the factorisation used depends on the current
        // block only, not on whether there ever was one (a restored state continues
        // bit for bit).
        self.band = (dofs.is_empty() && self.base_half_width <= MAX_BAND_HALF_WIDTH)
            .then(|| BandFactor::new(self.n, self.base_half_width));
        self.band_factored = false;
        self.block_dofs = dofs.to_vec();
        self.maps(mesh)?;
        Ok(true)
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
        self.band_factored = false;
        if let Some(band) = self.band.as_mut() {
            if band.factorize(
                self.symbolic.col_ptr(),
                self.symbolic.row_idx(),
                &self.values,
            ) {
                self.band_factored = true;
                self.factored = true;
                return Ok(());
            }
        }
        self.factorize_sparse()
    }

    /// faer's pivoting sparse LU of the current `values`.
    fn factorize_sparse(&mut self) -> Result<(), FluidError> {
        self.factored = false;
        self.band_factored = false;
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
        if self.band_factored {
            if let Some(band) = &self.band {
                band.solve(rhs);
                return Ok(());
            }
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
        if !self.band_factored {
            return self.solve_factored(rhs);
        }
        // The banded solve is checked by its residual; faer's pivoting LU redoes it
        // when it is not accurate.
        let b = rhs.to_vec();
        self.solve_factored(rhs)?;
        let mut r = vec![0.0; b.len()];
        self.residual(rhs, &b, &mut r);
        let norm = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let accurate = norm(&r) <= BAND_RESIDUAL_TOLERANCE * norm(&b).max(f64::MIN_POSITIVE);
        if accurate && rhs.iter().all(|x| x.is_finite()) {
            return Ok(());
        }
        rhs.copy_from_slice(&b);
        self.factorize_sparse()?;
        self.solve_factored(rhs)
    }
}
