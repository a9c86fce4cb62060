//! Diffusion-controlled growth of one spherical gas bubble in an infinite liquid that is
//! initially uniformly supersaturated: an independent reference for the single-pore model
//! of PHYSICS.md (2.6)–(2.9), so that the pore model is checked against a solution that
//! does not share its closure.
//!
//! [`BubbleProblem`] (Sievert interface condition, liquid displaced by the bubble or
//! not), [`grow_bubble`] on a [`BubbleGrid`] (moving stretched radial grid, BDF2, fully
//! implicit interface), and the analytic limits: Scriven's similarity solution
//! ([`scriven_beta`]), pure diffusion ([`diffusive_supersaturation`]) and the
//! Epstein–Plesset closure ([`epstein_plesset_beta`], [`epstein_plesset_growth`]).
//!
//! Equations, numerics and limits: `docs/NUMERICS.md`, "Bubble growth reference"; what
//! they are held to: `core/tests/casting/pore_growth.rs`.

use std::f64::consts::PI;

use crate::casting::similarity::SimilarityError;

/// Error of the bubble reference solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BubbleError {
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
    /// Output times must be positive and increasing.
    #[error("output time {time} s is not positive and increasing")]
    BadOutputTime {
        /// Offending time (s).
        time: f64,
    },
    /// The bubble dissolved (R fell below 1e-3 R₀) before the last output time.
    #[error("the bubble dissolved at t = {time} s")]
    Dissolved {
        /// Time (s).
        time: f64,
    },
    /// The implicit step did not converge.
    #[error("the implicit bubble step at t = {time} s did not converge")]
    NoConvergence {
        /// Time (s).
        time: f64,
    },
    /// No root of the similarity equation (e.g. ε ≥ 1 without liquid displacement).
    #[error("no growth constant beta for supersaturation {epsilon}")]
    NoRoot {
        /// Supersaturation parameter ε.
        epsilon: f64,
    },
}

impl From<SimilarityError> for BubbleError {
    fn from(e: SimilarityError) -> Self {
        match e {
            SimilarityError::InvalidParameter {
                name,
                value,
                allowed,
            } => BubbleError::InvalidParameter {
                name,
                value,
                allowed,
            },
            SimilarityError::NoRoot { epsilon } => BubbleError::NoRoot { epsilon },
        }
    }
}

/// The physical problem; SI, concentrations as mass fractions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BubbleProblem {
    /// Hydrogen diffusivity in the liquid D (m²/s).
    pub diffusivity: f64,
    /// Temperature T (K).
    pub temperature: f64,
    /// Ambient liquid pressure p (Pa).
    pub pressure: f64,
    /// Surface tension σ (N/m); the gas pressure is p + 2σ/R.
    pub surface_tension: f64,
    /// Far-field (and initial) concentration C_∞ (mass fraction).
    pub far_concentration: f64,
    /// Sievert solubility at the standard pressure, S₁ = f S(T) (mass fraction):
    /// C_s = S₁ √(p_g/p°).
    pub solubility: f64,
    /// Standard pressure p° of the solubility law (Pa).
    pub standard_pressure: f64,
    /// Initial radius R₀ (m).
    pub initial_radius: f64,
    /// Liquid density ρ_l (kg/m³).
    pub liquid_density: f64,
    /// Specific gas constant of the bubble gas R_H (J/(kg K)), 4124 for H₂.
    pub gas_constant: f64,
    /// Liquid displaced by the growth (u = U R²/r²); false: u = 0.
    pub displacement: bool,
}

impl BubbleProblem {
    /// Gas pressure p + 2σ/R (Pa) at radius `r` (m).
    pub fn gas_pressure(&self, r: f64) -> f64 {
        self.pressure + 2.0 * self.surface_tension / r
    }

    /// Ideal-gas density ρ_g = p_g/(R_H T) (kg/m³) at radius `r`.
    pub fn gas_density(&self, r: f64) -> f64 {
        self.gas_pressure(r) / (self.gas_constant * self.temperature)
    }

    /// Gas mass m = ρ_g(R) 4/3 π R³ (kg).
    pub fn gas_mass(&self, r: f64) -> f64 {
        4.0 * PI / (3.0 * self.gas_constant * self.temperature)
            * (self.pressure * r * r * r + 2.0 * self.surface_tension * r * r)
    }

    /// Radius (m) holding gas mass `m` (kg): the root of p R³ + 2σ R² = 3 m R_H T/(4π).
    pub fn radius_of_mass(&self, m: f64) -> f64 {
        let q = 3.0 * m * self.gas_constant * self.temperature / (4.0 * PI);
        let (p, s2) = (self.pressure, 2.0 * self.surface_tension);
        // f(R) = p R³ + s2 R² − q is increasing and convex on R > 0 and f((q/p)^⅓) ≥ 0:
        // Newton from there decreases monotonically to the root.
        let mut r = (q / p).cbrt();
        for _ in 0..100 {
            let f = p * r * r * r + s2 * r * r - q;
            let step = f / (3.0 * p * r * r + 2.0 * s2 * r);
            r -= step;
            if step.abs() <= 1e-15 * r {
                break;
            }
        }
        r
    }

    /// Interface concentration C_s = S₁ √(p_g/p°) at radius `r` (Sievert).
    pub fn interface_concentration(&self, r: f64) -> f64 {
        self.solubility * (self.gas_pressure(r) / self.standard_pressure).sqrt()
    }

    /// ρ_g/ρ_l at the ambient pressure (σ ignored).
    pub fn density_ratio(&self) -> f64 {
        self.pressure / (self.gas_constant * self.temperature) / self.liquid_density
    }

    /// Supersaturation parameter ε = ρ_l (C_∞ − C_s)/ρ_g at the ambient pressure (σ
    /// ignored), the parameter of [`scriven_beta`].
    pub fn supersaturation(&self) -> f64 {
        let cs = self.solubility * (self.pressure / self.standard_pressure).sqrt();
        (self.far_concentration - cs) / self.density_ratio()
    }

    /// κ = U/Ṙ of the similarity solution: 1 − ρ_g/ρ_l, or 0 without displacement.
    pub fn displacement_factor(&self) -> f64 {
        if self.displacement {
            1.0 - self.density_ratio()
        } else {
            0.0
        }
    }

    fn validate(&self) -> Result<(), BubbleError> {
        let positive: [(&'static str, f64); 7] = [
            ("diffusivity", self.diffusivity),
            ("temperature", self.temperature),
            ("pressure", self.pressure),
            ("standard_pressure", self.standard_pressure),
            ("initial_radius", self.initial_radius),
            ("liquid_density", self.liquid_density),
            ("gas_constant", self.gas_constant),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(BubbleError::InvalidParameter {
                    name,
                    value,
                    allowed: "(0, inf)",
                });
            }
        }
        let non_negative: [(&'static str, f64); 3] = [
            ("surface_tension", self.surface_tension),
            ("far_concentration", self.far_concentration),
            ("solubility", self.solubility),
        ];
        for (name, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return Err(BubbleError::InvalidParameter {
                    name,
                    value,
                    allowed: "[0, inf)",
                });
            }
        }
        Ok(())
    }
}

/// Discretisation controls of [`grow_bubble`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BubbleGrid {
    /// Radial cells N.
    pub cells: usize,
    /// Stretching a of φ(s) = (e^{a s} − 1)/(e^a − 1); last/first cell ≈ e^a.
    pub stretch: f64,
    /// Outer boundary K, in diffusion lengths √(D (t + τ)).
    pub extent: f64,
    /// Time-step growth θ: dt = θ (t + τ).
    pub step_growth: f64,
    /// λ of the clock offset √(D τ) = λ R₀ (the grid's initial diffusion length).
    pub start_layer: f64,
}

impl Default for BubbleGrid {
    /// N = 200, a = 6, K = 8 (erfc 4 ≈ 2e-8 of the disturbance at the outer boundary),
    /// θ = 0.01, λ = 0.1. a = 6 (first cell ≈ 6e-4 √(D t) at N = 200) keeps
    /// the error in β about uniform for ε from 6e-4 to 1, where a = 4 loses
    /// accuracy at small ε (the tests hold the default grid to its tolerance).
    fn default() -> Self {
        Self {
            cells: 200,
            stretch: 6.0,
            extent: 8.0,
            step_growth: 0.01,
            start_layer: 0.1,
        }
    }
}

impl BubbleGrid {
    /// The grid refined `k` times: cells × 2^k and step growth / 2^k (h and dt halve
    /// together; both are second order).
    pub fn refined(&self, k: u32) -> Self {
        let f = 2f64.powi(k as i32);
        Self {
            cells: self.cells << k,
            step_growth: self.step_growth / f,
            ..*self
        }
    }

    fn validate(&self) -> Result<(), BubbleError> {
        if self.cells < 4 || self.cells > 1 << 20 {
            return Err(BubbleError::InvalidParameter {
                name: "cells",
                value: self.cells as f64,
                allowed: "[4, 2^20]",
            });
        }
        let checks: [(&'static str, f64, f64, f64, &'static str); 4] = [
            ("stretch", self.stretch, 0.0, 20.0, "[0, 20]"),
            ("extent", self.extent, 1.0, 50.0, "[1, 50]"),
            ("step_growth", self.step_growth, 1e-6, 0.5, "[1e-6, 0.5]"),
            ("start_layer", self.start_layer, 1e-6, 1e3, "[1e-6, 1e3]"),
        ];
        for (name, value, lo, hi, allowed) in checks {
            if !(value >= lo && value <= hi) {
                return Err(BubbleError::InvalidParameter {
                    name,
                    value,
                    allowed,
                });
            }
        }
        Ok(())
    }
}

/// The bubble at one output time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BubbleSample {
    /// Time since the start (s).
    pub time: f64,
    /// Radius R (m).
    pub radius: f64,
    /// Gas mass m (kg).
    pub gas_mass: f64,
    /// Gas pressure p + 2σ/R (Pa).
    pub gas_pressure: f64,
    /// Concentration gradient at the interface ∂c/∂r|_R (1/m).
    pub interface_gradient: f64,
}

/// Largest relative change of R in one step; larger steps are halved.
const MAX_STEP_CHANGE: f64 = 0.1;

/// Most consecutive halvings of one step before [`BubbleError::NoConvergence`].
const MAX_HALVINGS: u32 = 60;

/// Variable-step BDF2 weights (a0, a1, a2) of y' ≈ (a0 y^{n+1} + a1 y^n + a2 y^{n−1})/dt,
/// ω = dt/dt_prev; `first`: backward Euler.
fn bdf_weights(dt: f64, dt_prev: f64, first: bool) -> (f64, f64, f64) {
    if first {
        (1.0, -1.0, 0.0)
    } else {
        let w = dt / dt_prev;
        ((1.0 + 2.0 * w) / (1.0 + w), -(1.0 + w), w * w / (1.0 + w))
    }
}

/// The moving-grid solver state.
struct Solver<'a> {
    p: &'a BubbleProblem,
    phi: Vec<f64>,
    extent: f64,
    tau: f64,
    // Level n and n−1.
    t: f64,
    r: f64,
    m: f64,
    c: Vec<f64>,
    r_prev: f64,
    m_prev: f64,
    c_prev: Vec<f64>,
    dt_prev: f64,
    first: bool,
    // Scratch: trial solution and the tridiagonal system.
    trial: Vec<f64>,
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    rhs: Vec<f64>,
}

impl<'a> Solver<'a> {
    fn new(p: &'a BubbleProblem, g: &BubbleGrid) -> Self {
        let n = g.cells;
        let a = g.stretch;
        let phi: Vec<f64> = (0..=n)
            .map(|i| {
                let s = i as f64 / n as f64;
                if a < 1e-8 {
                    s
                } else {
                    (a * s).exp_m1() / a.exp_m1()
                }
            })
            .collect();
        let tau = (g.start_layer * p.initial_radius).powi(2) / p.diffusivity;
        let mut c = vec![p.far_concentration; n + 1];
        c[0] = p.interface_concentration(p.initial_radius);
        let r = p.initial_radius;
        Self {
            p,
            phi,
            extent: g.extent,
            tau,
            t: 0.0,
            r,
            m: p.gas_mass(r),
            c_prev: c.clone(),
            trial: c.clone(),
            c,
            r_prev: r,
            m_prev: p.gas_mass(r),
            dt_prev: 0.0,
            first: true,
            lower: vec![0.0; n + 1],
            diag: vec![0.0; n + 1],
            upper: vec![0.0; n + 1],
            rhs: vec![0.0; n + 1],
        }
    }

    /// Solves the concentration at t + dt for the trial radius `rn` into `self.trial` and
    /// returns (residual ṁ − 4π R² ρ_l D ∂c/∂r|_R, interface gradient).
    fn residual(&mut self, rn: f64, dt: f64) -> (f64, f64) {
        let p = self.p;
        let n = self.phi.len() - 1;
        let (a0, a1, a2) = bdf_weights(dt, self.dt_prev, self.first);
        let tn = self.t + dt;
        let mn = p.gas_mass(rn);
        let rdot = (a0 * rn + a1 * self.r + a2 * self.r_prev) / dt;
        let mdot = (a0 * mn + a1 * self.m + a2 * self.m_prev) / dt;
        let x = self.extent * (p.diffusivity * (tn + self.tau)).sqrt();
        let xdot = x / (2.0 * (tn + self.tau));
        // Interface liquid velocity from continuity (only hydrogen crosses the interface).
        let u_r = if p.displacement {
            rdot - mdot / (4.0 * PI * rn * rn * p.liquid_density)
        } else {
            0.0
        };
        let d = p.diffusivity;
        let radius = |i: usize| rn + x * self.phi[i];
        self.trial[0] = p.interface_concentration(rn);
        self.trial[n] = p.far_concentration;
        for i in 1..n {
            let (rm, ri, rp) = (radius(i - 1), radius(i), radius(i + 1));
            let (hm, hp) = (ri - rm, rp - ri);
            // Three-point first and second derivatives on the non-uniform grid.
            let d1 = [
                -hp / (hm * (hm + hp)),
                (hp - hm) / (hm * hp),
                hm / (hp * (hm + hp)),
            ];
            let d2 = [
                2.0 / (hm * (hm + hp)),
                -2.0 / (hm * hp),
                2.0 / (hp * (hm + hp)),
            ];
            let u = u_r * rn * rn / (ri * ri);
            let w = rdot + xdot * self.phi[i];
            let adv = u - w - 2.0 * d / ri;
            let coef = |k: usize| adv * d1[k] - d * d2[k];
            self.lower[i] = coef(0);
            self.diag[i] = a0 / dt + coef(1);
            self.upper[i] = coef(2);
            self.rhs[i] = -(a1 * self.c[i] + a2 * self.c_prev[i]) / dt;
        }
        // Dirichlet ends into the right-hand side, then Thomas elimination on 1..n−1.
        self.rhs[1] -= self.lower[1] * self.trial[0];
        self.rhs[n - 1] -= self.upper[n - 1] * self.trial[n];
        for i in 2..n {
            let f = self.lower[i] / self.diag[i - 1];
            self.diag[i] -= f * self.upper[i - 1];
            self.rhs[i] -= f * self.rhs[i - 1];
        }
        self.trial[n - 1] = self.rhs[n - 1] / self.diag[n - 1];
        for i in (1..n - 1).rev() {
            self.trial[i] = (self.rhs[i] - self.upper[i] * self.trial[i + 1]) / self.diag[i];
        }
        // One-sided second-order gradient at the interface.
        let (h1, h2) = (x * self.phi[1], x * (self.phi[2] - self.phi[1]));
        let grad = -(2.0 * h1 + h2) / (h1 * (h1 + h2)) * self.trial[0]
            + (h1 + h2) / (h1 * h2) * self.trial[1]
            - h1 / (h2 * (h1 + h2)) * self.trial[2];
        let flux = 4.0 * PI * rn * rn * p.liquid_density * d * grad;
        (mdot - flux, grad)
    }

    /// One implicit step of `dt`; returns the interface gradient.
    fn step(&mut self, dt: f64) -> Result<f64, BubbleError> {
        let fail = BubbleError::NoConvergence { time: self.t + dt };
        // Predictor: linear extrapolation of R in time.
        let mut r0 = if self.first {
            self.r
        } else {
            self.r + (self.r - self.r_prev) * dt / self.dt_prev
        };
        if r0 <= 0.0 {
            r0 = 0.5 * self.r;
        }
        let mut r1 = r0 * (1.0 + 1e-6);
        let (mut g0, _) = self.residual(r0, dt);
        let (mut g1, mut grad) = self.residual(r1, dt);
        let mut converged = false;
        for _ in 0..60 {
            if g1 == 0.0 || g1 == g0 {
                converged = g1 == 0.0 || (r1 - r0).abs() <= 1e-12 * r1;
                break;
            }
            let mut r2 = r1 - g1 * (r1 - r0) / (g1 - g0);
            if !r2.is_finite() {
                return Err(fail);
            }
            if r2 <= 0.0 {
                r2 = 0.5 * r1;
            }
            r0 = r1;
            g0 = g1;
            r1 = r2;
            (g1, grad) = self.residual(r1, dt);
            if (r1 - r0).abs() <= 1e-13 * r1 {
                converged = true;
                break;
            }
        }
        // A step may change R by at most MAX_STEP_CHANGE (a collapsing bubble accelerates).
        if !converged || (r1 - self.r).abs() > MAX_STEP_CHANGE * self.r {
            return Err(fail);
        }
        // `trial` holds the solution at r1 (the last residual evaluated).
        std::mem::swap(&mut self.c_prev, &mut self.c);
        std::mem::swap(&mut self.c, &mut self.trial);
        self.r_prev = self.r;
        self.m_prev = self.m;
        self.r = r1;
        self.m = self.p.gas_mass(r1);
        self.t += dt;
        self.dt_prev = dt;
        self.first = false;
        if self.r < 1e-3 * self.p.initial_radius {
            return Err(BubbleError::Dissolved { time: self.t });
        }
        Ok(grad)
    }
}

/// Solves the bubble problem (module doc) and samples it at the increasing output
/// `times` (s).
pub fn grow_bubble(
    problem: &BubbleProblem,
    grid: &BubbleGrid,
    times: &[f64],
) -> Result<Vec<BubbleSample>, BubbleError> {
    problem.validate()?;
    grid.validate()?;
    let mut last = 0.0;
    for &t in times {
        if !(t.is_finite() && t > last) {
            return Err(BubbleError::BadOutputTime { time: t });
        }
        last = t;
    }
    let mut s = Solver::new(problem, grid);
    let mut out = Vec::with_capacity(times.len());
    let mut grad = 0.0;
    for &t_out in times {
        while s.t < t_out {
            let mut dt = grid.step_growth * (s.t + s.tau);
            if !s.first {
                dt = dt.min(2.0 * s.dt_prev);
            }
            let remaining = t_out - s.t;
            if remaining <= dt {
                dt = remaining;
            } else if remaining < 2.0 * dt {
                dt = 0.5 * remaining;
            }
            // Rejected steps (no convergence, or R changing too fast) are halved.
            let mut halvings = 0;
            grad = loop {
                match s.step(dt) {
                    Ok(g) => break g,
                    Err(BubbleError::NoConvergence { time }) => {
                        halvings += 1;
                        if halvings > MAX_HALVINGS {
                            return Err(BubbleError::NoConvergence { time });
                        }
                        dt *= 0.5;
                    }
                    Err(e) => return Err(e),
                }
            };
            if (t_out - s.t).abs() <= 1e-14 * t_out {
                s.t = t_out;
            }
        }
        out.push(BubbleSample {
            time: s.t,
            radius: s.r,
            gas_mass: s.m,
            gas_pressure: problem.gas_pressure(s.r),
            interface_gradient: grad,
        });
    }
    Ok(out)
}

/// Integrates the Epstein–Plesset closure dm/dt = 4π R² ρ_l D (C_∞ − C_s(R))
/// (1/R + 1/√(π D t)) with the exact ideal-gas m(R) of `problem` (σ included; the
/// displacement flag is ignored) from R₀ at t = 0, and samples R at `times`. Classical RK4
/// in z = √t (which removes the 1/√t singularity), steps h = θ (z + z₀), z₀ = 0.01 R₀/√D.
pub fn epstein_plesset_growth(
    problem: &BubbleProblem,
    step_growth: f64,
    times: &[f64],
) -> Result<Vec<BubbleSample>, BubbleError> {
    problem.validate()?;
    if !(step_growth > 0.0 && step_growth <= 0.5) {
        return Err(BubbleError::InvalidParameter {
            name: "step_growth",
            value: step_growth,
            allowed: "(0, 0.5]",
        });
    }
    let p = problem;
    let d = p.diffusivity;
    let grad = |m: f64, z: f64| {
        let r = p.radius_of_mass(m);
        (p.far_concentration - p.interface_concentration(r)) * (1.0 / r + 1.0 / (PI * d).sqrt() / z)
    };
    // dm/dz = 2 z dm/dt = 8π R² ρ_l D ΔC (z/R + 1/√(π D)).
    let rate = |m: f64, z: f64| {
        let r = p.radius_of_mass(m);
        let dc = p.far_concentration - p.interface_concentration(r);
        8.0 * PI * r * r * p.liquid_density * d * dc * (z / r + 1.0 / (PI * d).sqrt())
    };
    let z0 = 0.01 * p.initial_radius / d.sqrt();
    let (mut z, mut m) = (0.0, p.gas_mass(p.initial_radius));
    let mut out = Vec::with_capacity(times.len());
    let mut last = 0.0;
    for &t in times {
        if !(t.is_finite() && t > last) {
            return Err(BubbleError::BadOutputTime { time: t });
        }
        last = t;
        let z_out = t.sqrt();
        while z < z_out {
            let h = (step_growth * (z + z0)).min(z_out - z);
            let k1 = rate(m, z);
            let k2 = rate(m + 0.5 * h * k1, z + 0.5 * h);
            let k3 = rate(m + 0.5 * h * k2, z + 0.5 * h);
            let k4 = rate(m + h * k3, z + h);
            m += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            z = if z_out - z <= h { z_out } else { z + h };
            if m.is_nan() || m <= 0.0 {
                return Err(BubbleError::Dissolved { time: z * z });
            }
        }
        let r = p.radius_of_mass(m);
        out.push(BubbleSample {
            time: t,
            radius: r,
            gas_mass: m,
            gas_pressure: p.gas_pressure(r),
            interface_gradient: grad(m, z_out),
        });
    }
    Ok(out)
}
