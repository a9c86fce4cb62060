//! Scriven's similarity solution of diffusion-controlled growth of a gas bubble from
//! zero radius (Scriven 1959): R = 2β √(D t), with the growth constant β the root of
//! ε(β) = 2β² ∫₀¹ exp(β² [1 + 2κ − ξ⁻² − 2κξ]) dξ for the supersaturation ε and the
//! displacement factor κ = 1 − ρ_g/ρ_l; and the quasi-stationary Epstein–Plesset
//! constant it tends to. The pore model's similarity gradient ([`super::porosity`],
//! PHYSICS.md (2.9)) is built on it; `crate::verification::bubble` checks the pore
//! growth against it.

use std::f64::consts::PI;

use crate::numerics::special::erfc;

/// A similarity problem without a solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimilarityError {
    /// A parameter is outside its allowed range.
    #[error("bubble parameter {name} = {value} outside {allowed}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Allowed range, in words.
        allowed: &'static str,
    },
    /// No root of the similarity equation (e.g. ε ≥ 1 without liquid displacement).
    #[error("no growth constant beta for supersaturation {epsilon}")]
    NoRoot {
        /// The supersaturation.
        epsilon: f64,
    },
}

/// ∫_a^b f by adaptive Simpson to absolute tolerance `tol`.
fn adaptive_simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    fn rec(
        f: &dyn Fn(f64) -> f64,
        (a, fa): (f64, f64),
        (m, fm): (f64, f64),
        (b, fb): (f64, f64),
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
        let (flm, frm) = (f(lm), f(rm));
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        let delta = left + right - whole;
        if depth == 0 || delta.abs() <= 15.0 * tol {
            left + right + delta / 15.0
        } else {
            rec(f, (a, fa), (lm, flm), (m, fm), left, 0.5 * tol, depth - 1)
                + rec(f, (m, fm), (rm, frm), (b, fb), right, 0.5 * tol, depth - 1)
        }
    }
    let m = 0.5 * (a + b);
    let (fa, fm, fb) = (f(a), f(m), f(b));
    let whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    rec(f, (a, fa), (m, fm), (b, fb), whole, tol, 50)
}

/// Scriven's supersaturation ε(β) for displacement factor κ = 1 − ρ_g/ρ_l (module doc of `crate::verification::bubble`):
/// ε = 2β² ∫₀¹ exp(β² [1 + 2κ − ξ⁻² − 2κξ]) dξ.
pub fn scriven_supersaturation(beta: f64, kappa: f64) -> f64 {
    let b2 = beta * beta;
    let f = |xi: f64| {
        if xi <= 0.0 {
            0.0
        } else {
            (b2 * (1.0 + 2.0 * kappa - 1.0 / (xi * xi) - 2.0 * kappa * xi)).exp()
        }
    };
    // The integrand is ≤ 1 and the integral ≥ ~1/(2β) for large β; 1e-14 absolute is
    // far below the 1e-9 needed.
    2.0 * b2 * adaptive_simpson(&f, 0.0, 1.0, 1e-14)
}

/// The κ = 0 (no displacement) closed form ε = 2β² [1 − √π β e^{β²} erfc β].
pub fn diffusive_supersaturation(beta: f64) -> f64 {
    2.0 * beta * beta * (1.0 - PI.sqrt() * beta * (beta * beta).exp() * erfc(beta))
}

/// Scriven's growth constant β (R = 2β √(D t)) for supersaturation ε > 0 and
/// displacement factor κ ∈ [0, 1] (1 − ρ_g/ρ_l, or 0 without displacement): the root of
/// [`scriven_supersaturation`] by bisection to 1e-14 relative.
pub fn scriven_beta(epsilon: f64, kappa: f64) -> Result<f64, SimilarityError> {
    if !(epsilon.is_finite() && epsilon > 0.0) {
        return Err(SimilarityError::InvalidParameter {
            name: "epsilon",
            value: epsilon,
            allowed: "(0, inf)",
        });
    }
    if !(0.0..=1.0).contains(&kappa) {
        return Err(SimilarityError::InvalidParameter {
            name: "kappa",
            value: kappa,
            allowed: "[0, 1]",
        });
    }
    // ε(β) increases from 0; bracket by doubling (ε ≈ 2β² small, ≈ β √(π/3) large).
    let mut hi = (0.5 * epsilon).sqrt().max(1e-12);
    let mut iterations = 0;
    while scriven_supersaturation(hi, kappa) < epsilon {
        hi *= 2.0;
        iterations += 1;
        if iterations > 60 || hi > 1e3 {
            return Err(SimilarityError::NoRoot { epsilon });
        }
    }
    let mut lo = 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if scriven_supersaturation(mid, kappa) < epsilon {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-14 * hi {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Epstein–Plesset growth constant for R₀ → 0, σ = 0: the positive root of
/// β² − (ε/√π) β − ε/2 = 0.
pub fn epstein_plesset_beta(epsilon: f64) -> f64 {
    let b = epsilon / (2.0 * PI.sqrt());
    b + (b * b + 0.5 * epsilon).sqrt()
}
