//! Moving-least-squares (MLS) shape functions, PHYSICS.md part B, thesis
//! (3.12)–(3.16): linear basis p = [1, x, y], cubic-spline weight ([`cubic_spline`])
//! with a circular support of radius d = d_max·h ([`MlsSupport`]);
//! φ_I(x) = p(x)ᵀ A(x)⁻¹ w_I(x) p(x_I), A(x) = Σ_I w_I(x) p(x_I) p(x_I)ᵀ, and their
//! gradients ([`shape_functions`]).
//!
//! The basis is shifted and scaled about the evaluation point, so A is O(1) and its
//! condition estimate meaningful ([`DEFAULT_MAX_CONDITION`], [`MlsError`]). Scratch
//! ([`MlsScratch`]) is passed in: once its buffers reach the largest neighbour count,
//! evaluation allocates nothing.
//!
//! Derivatives and why: `docs/NUMERICS.md`, "MLS shape functions".

use nalgebra::{Matrix3, Vector3};
use thiserror::Error;

/// Default limit on the 1-norm condition estimate of the scaled moment matrix
/// A: beyond it the shape functions lose more than ~4 of 16 digits
/// (error ≈ cond·ε = 1e12·2.2e-16 ≈ 2e-4 relative), a sign that the neighbours
/// are (nearly) collinear or too few.
pub const DEFAULT_MAX_CONDITION: f64 = 1e12;

/// Cubic-spline weight w(s), s = |x − x_I|/d (Liu 2003; Belytschko et al. 1994):
///   w = 2/3 − 4s² + 4s³            for s ≤ 1/2,
///   w = 4/3 − 4s + 4s² − 4/3 s³    for 1/2 < s ≤ 1,
///   w = 0                          for s > 1.
/// C² at s = 1/2 and s = 1. Returns (w, w'(s)/s), the second finite at s = 0
/// (w'(s)/s → −8), so ∂w/∂x = (w'/s)·(x − x_I)/d² without dividing by s.
#[inline]
pub fn cubic_spline(s: f64) -> (f64, f64) {
    if s <= 0.5 {
        (2.0 / 3.0 - 4.0 * s * s + 4.0 * s * s * s, -8.0 + 12.0 * s)
    } else if s <= 1.0 {
        let w = 4.0 / 3.0 - 4.0 * s + 4.0 * s * s - 4.0 / 3.0 * s * s * s;
        let dw = -4.0 + 8.0 * s - 4.0 * s * s;
        (w, dw / s)
    } else {
        (0.0, 0.0)
    }
}

/// Support of the MLS weight: radius d = d_max·h [m], with h the nodal
/// spacing [m] and d_max the dimensionless support size (thesis; Liu 2003
/// recommends 2.0–4.0 for a linear basis).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MlsSupport {
    /// Dimensionless support size d_max (> 1 so every point sees ≥ 3 nodes).
    pub d_max: f64,
    /// Nodal spacing h [m].
    pub h: f64,
    /// Largest accepted 1-norm condition estimate of the scaled A.
    pub max_condition: f64,
}

impl MlsSupport {
    /// Support d_max·h with the default condition limit.
    pub fn new(d_max: f64, h: f64) -> Self {
        Self {
            d_max,
            h,
            max_condition: DEFAULT_MAX_CONDITION,
        }
    }

    /// Support radius d = d_max·h [m].
    #[inline]
    pub fn radius(&self) -> f64 {
        self.d_max * self.h
    }
}

/// MLS evaluation failure: the moment matrix A (3.14) cannot be inverted
/// reliably at the point.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum MlsError {
    /// A is singular: fewer than 3 neighbours with non-zero weight, or all of
    /// them collinear (A not positive definite).
    #[error(
        "MLS moment matrix A (3.14) singular at ({x:.6e}, {y:.6e}) m: {neighbours} neighbours \
         ({weighted} with non-zero weight) within the support d = {radius:.3e} m; the linear basis \
         needs at least 3 non-collinear ones (increase d_max or refine the particles)"
    )]
    Singular {
        /// Evaluation point x [m].
        x: f64,
        /// Evaluation point y [m].
        y: f64,
        /// Neighbours passed in.
        neighbours: usize,
        /// Neighbours with w_I > 0.
        weighted: usize,
        /// Support radius d [m].
        radius: f64,
    },
    /// A is invertible but its condition estimate exceeds the limit.
    #[error(
        "MLS moment matrix A (3.14) ill-conditioned at ({x:.6e}, {y:.6e}) m: condition estimate \
         {condition:.3e} > limit {limit:.1e} with {neighbours} neighbours within d = {radius:.3e} m \
         (nearly collinear neighbours; increase d_max)"
    )]
    IllConditioned {
        /// Evaluation point x [m].
        x: f64,
        /// Evaluation point y [m].
        y: f64,
        /// Neighbours passed in.
        neighbours: usize,
        /// ‖A‖₁‖A⁻¹‖₁ of the scaled moment matrix.
        condition: f64,
        /// The limit it exceeded.
        limit: f64,
        /// Support radius d [m].
        radius: f64,
    },
}

/// Reusable buffers for one MLS evaluation; the results of the last
/// [`shape_functions`] call, in the order of the neighbour list.
#[derive(Debug, Clone, Default)]
pub struct MlsScratch {
    /// φ_I(x), one per neighbour.
    pub phi: Vec<f64>,
    /// ∂φ_I/∂x [1/m].
    pub dphi_dx: Vec<f64>,
    /// ∂φ_I/∂y [1/m].
    pub dphi_dy: Vec<f64>,
    w: Vec<f64>,
    wx: Vec<f64>,
    wy: Vec<f64>,
}

impl MlsScratch {
    /// Buffers sized for up to `n` neighbours (no reallocation below that).
    pub fn with_capacity(n: usize) -> Self {
        Self {
            phi: Vec::with_capacity(n),
            dphi_dx: Vec::with_capacity(n),
            dphi_dy: Vec::with_capacity(n),
            w: Vec::with_capacity(n),
            wx: Vec::with_capacity(n),
            wy: Vec::with_capacity(n),
        }
    }
}

#[inline]
fn norm1(m: &Matrix3<f64>) -> f64 {
    (0..3)
        .map(|j| m.column(j).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// MLS shape functions φ_I and their gradients at `x` [m] from the nodes
/// `nodes[neighbours[k]]` (3.14)–(3.16); results in `scratch.phi`,
/// `scratch.dphi_dx`, `scratch.dphi_dy` (index k of the neighbour list).
///
/// Nodes beyond the support radius may be passed: their weight is zero.
/// Errors when A is singular or its condition estimate exceeds
/// `support.max_condition`.
pub fn shape_functions(
    x: [f64; 2],
    nodes: &[[f64; 2]],
    neighbours: &[usize],
    support: &MlsSupport,
    scratch: &mut MlsScratch,
) -> Result<(), MlsError> {
    let d = support.radius();
    let inv_d = 1.0 / d;
    let n = neighbours.len();
    let s = scratch;
    s.w.clear();
    s.wx.clear();
    s.wy.clear();
    let mut a = Matrix3::<f64>::zeros();
    let mut ax = Matrix3::<f64>::zeros();
    let mut ay = Matrix3::<f64>::zeros();
    let mut weighted = 0usize;
    for &i in neighbours {
        let dx = x[0] - nodes[i][0];
        let dy = x[1] - nodes[i][1];
        let r = (dx * dx + dy * dy).sqrt() * inv_d;
        let (w, dw_over_s) = cubic_spline(r);
        // ∂s/∂x = (x − x_I)/(d² s): ∂w/∂x = (w'/s)(x − x_I)/d².
        let wx = dw_over_s * dx * inv_d * inv_d;
        let wy = dw_over_s * dy * inv_d * inv_d;
        let (wx, wy) = if w > 0.0 { (wx, wy) } else { (0.0, 0.0) };
        if w > 0.0 {
            weighted += 1;
        }
        // Scaled basis p̂_I = [1, (x_I − x)/d, (y_I − y)/d].
        let p = Vector3::new(1.0, -dx * inv_d, -dy * inv_d);
        let ppt = p * p.transpose();
        // (3.14) moment matrix and its derivatives.
        a += w * ppt;
        ax += wx * ppt;
        ay += wy * ppt;
        s.w.push(w);
        s.wx.push(wx);
        s.wy.push(wy);
    }
    let singular = || MlsError::Singular {
        x: x[0],
        y: x[1],
        neighbours: n,
        weighted,
        radius: d,
    };
    if weighted < 3 {
        return Err(singular());
    }
    let a_inv = a.cholesky().ok_or_else(singular)?.inverse();
    let condition = norm1(&a) * norm1(&a_inv);
    if condition.is_nan() || condition > support.max_condition {
        return Err(MlsError::IllConditioned {
            x: x[0],
            y: x[1],
            neighbours: n,
            condition,
            limit: support.max_condition,
            radius: d,
        });
    }
    // γ = A⁻¹ p̂(x), p̂(x) = e₁; γ_,k = A⁻¹(p̂_,k − A_,k γ).
    let gamma: Vector3<f64> = a_inv.column(0).into();
    let gx = a_inv * (Vector3::new(0.0, inv_d, 0.0) - ax * gamma);
    let gy = a_inv * (Vector3::new(0.0, 0.0, inv_d) - ay * gamma);
    s.phi.clear();
    s.dphi_dx.clear();
    s.dphi_dy.clear();
    for (k, &i) in neighbours.iter().enumerate() {
        let p = Vector3::new(
            1.0,
            (nodes[i][0] - x[0]) * inv_d,
            (nodes[i][1] - x[1]) * inv_d,
        );
        let gp = gamma.dot(&p);
        // (3.16) φ_I = w_I γᵀp̂_I and its gradient.
        s.phi.push(s.w[k] * gp);
        s.dphi_dx.push(s.w[k] * gx.dot(&p) + s.wx[k] * gp);
        s.dphi_dy.push(s.w[k] * gy.dot(&p) + s.wy[k] * gp);
    }
    Ok(())
}
