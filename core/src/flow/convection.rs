//! Thermal (natural) convection: the penalty/SUPG fluid of [`super`] and the energy
//! equation of [`super::heat`] on one node mesh, coupled by the Boussinesq buoyancy of
//! (3.4) (PHYSICS.md part B; part A (2.2) with ρ(T) = ρ[1 − β_T (T − T_ref)]),
//! `f = −ρ β_T (T − T_ref) g` per node, the uniform ρ g left out as in the fluid.
//!
//! [`NaturalConvection::solve_steady`] alternates buoyancy → one fluid solve → one heat
//! solve (block Gauss–Seidel / Picard, with the under-relaxation, acceleration and
//! pseudo-time damping of [`CouplingNumerics`]); [`NaturalConvection::step`] is a
//! staggered backward-Euler step. [`Buoyancy`], [`ConvectionReport`].
//!
//! Why the alternation rather than a monolithic Newton: `docs/NUMERICS.md`, "Natural
//! convection".

use super::heat::{HeatError, HeatSolver};
use super::{FluidError, FluidSolver};
use thiserror::Error;

/// Failure of the coupled solve.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum ConvectionError {
    /// The fluid solver failed.
    #[error(transparent)]
    Fluid(#[from] FluidError),
    /// The heat solver failed.
    #[error(transparent)]
    Heat(#[from] HeatError),
    /// A coupling parameter is out of range.
    #[error("convection parameter {name} = {value} {unit}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// SI unit.
        unit: &'static str,
        /// Allowed range or reason.
        reason: &'static str,
    },
    /// Fluid and heat solvers live on different meshes.
    #[error("fluid and heat solvers must share one node mesh ({fluid} vs {heat} nodes, or different node lines)")]
    MeshMismatch {
        /// Fluid nodes.
        fluid: usize,
        /// Heat nodes.
        heat: usize,
    },
    /// The coupling iteration hit its cap.
    #[error(
        "natural convection not converged after {iterations} coupling iterations: \
         velocity change {velocity_change:.3e}, temperature change {temperature_change:.3e} \
         > tolerance {tolerance:.1e}"
    )]
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// Last ‖Δv‖∞/‖v‖∞.
        velocity_change: f64,
        /// Last ‖ΔT‖∞/(T_max − T_min).
        temperature_change: f64,
        /// Tolerance asked for.
        tolerance: f64,
    },
}

/// Boussinesq buoyancy parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Buoyancy {
    /// Thermal expansion coefficient β_T (1/K).
    pub expansion: f64,
    /// Reference temperature T_ref (K) at which the buoyancy vanishes.
    pub reference_temperature: f64,
    /// Gravity vector g (m/s²), e.g. `[0.0, -9.81]`.
    pub gravity: [f64; 2],
}

/// Parameters of the coupling iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CouplingNumerics {
    /// Tolerance on both ‖Δv‖∞/‖v‖∞ and ‖ΔT‖∞/(T_max − T_min) per iteration.
    pub tolerance: f64,
    /// Iteration cap of the steady solve.
    pub max_iterations: usize,
    /// Under-relaxation ω ∈ (0, 1] of the temperature: T ← T + ω (T_new − T).
    pub relaxation: f64,
    /// Anderson acceleration depth m (0: plain alternation): the next iterate is
    /// the combination of the last m + 1 map outputs whose residual
    /// G(x) − x is least in the 2-norm (Walker & Ni 2011), on v and T scaled
    /// by their ranges.
    pub anderson_depth: usize,
    /// Pseudo-time step Δτ (s): when set, the steady solve marches staggered
    /// backward-Euler steps ([`NaturalConvection::step`]) from the current
    /// fields until the change per step is below the tolerance (the clocks are
    /// restored), then solves the steady energy equation once with the final
    /// velocity. Its fixed point is the steady discretisation except that
    /// the SUPG τ is capped at Δτ/2 (inactive when Δτ/2 exceeds every element's
    /// τ, as in the cavity). For strongly coupled cases (Ra ≳ 5e5 in the cavity)
    /// where the alternation diverges; None: alternation only.
    pub pseudo_time_step: Option<f64>,
}

impl Default for CouplingNumerics {
    fn default() -> Self {
        Self {
            tolerance: 1e-7,
            max_iterations: 400,
            relaxation: 1.0,
            anderson_depth: 8,
            pseudo_time_step: None,
        }
    }
}

/// What a coupled solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvectionReport {
    /// Coupling iterations (steady) or 1 (step).
    pub iterations: usize,
    /// Last ‖Δv‖∞/‖v‖∞.
    pub velocity_change: f64,
    /// Last ‖ΔT‖∞/(T_max − T_min).
    pub temperature_change: f64,
    /// Wall time (s).
    pub seconds: f64,
}

/// Fluid + heat on one mesh, coupled by buoyancy (the OpenIFEM split: each
/// solver stays alone, this object only couples).
#[derive(Debug)]
pub struct NaturalConvection {
    /// The fluid.
    pub fluid: FluidSolver,
    /// The temperature.
    pub heat: HeatSolver,
    buoyancy: Buoyancy,
    numerics: CouplingNumerics,
}

fn relative_change(new: &[f64], old: &[f64], scale: f64) -> f64 {
    let d = new
        .iter()
        .zip(old)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    if scale > 0.0 {
        d / scale
    } else {
        d
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn range(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    hi - lo
}

/// Anderson mixing of a fixed-point iteration x ← G(x) (Walker & Ni 2011,
/// "Anderson acceleration for fixed-point iterations", SIAM J. Numer. Anal.
/// 49, 1715–1735): with f = G(x) − x and the differences ΔF, ΔG of the last
/// m residuals and outputs, γ = argmin ‖f_k − ΔF γ‖₂ and
/// x_{k+1} = G(x_k) − ΔG γ.
#[derive(Debug)]
struct Anderson {
    depth: usize,
    last: Option<(Vec<f64>, Vec<f64>)>,
    df: Vec<Vec<f64>>,
    dg: Vec<Vec<f64>>,
}

impl Anderson {
    fn new(depth: usize) -> Self {
        Self {
            depth,
            last: None,
            df: Vec::new(),
            dg: Vec::new(),
        }
    }

    /// The next iterate from x_k and g_k = G(x_k).
    fn update(&mut self, x: &[f64], g: Vec<f64>) -> Vec<f64> {
        if self.depth == 0 {
            return g;
        }
        let f: Vec<f64> = g.iter().zip(x).map(|(g, x)| g - x).collect();
        if let Some((f_prev, g_prev)) = self.last.take() {
            self.df
                .push(f.iter().zip(&f_prev).map(|(a, b)| a - b).collect());
            self.dg
                .push(g.iter().zip(&g_prev).map(|(a, b)| a - b).collect());
            if self.df.len() > self.depth {
                self.df.remove(0);
                self.dg.remove(0);
            }
        }
        let m = self.df.len();
        let mut next = g.clone();
        if m > 0 {
            let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
            let a = nalgebra::DMatrix::from_fn(m, m, |i, j| dot(&self.df[i], &self.df[j]));
            let b = nalgebra::DVector::from_fn(m, |i, _| dot(&self.df[i], &f));
            // Normal equations through an SVD with a relative cut-off: nearly
            // dependent differences (late iterations) must not blow up γ.
            let cutoff = 1e-12 * a.amax();
            if let Ok(gamma) = a.svd(true, true).solve(&b, cutoff) {
                if gamma.iter().all(|c| c.is_finite()) {
                    for (i, dg) in self.dg.iter().enumerate() {
                        for (n, d) in next.iter_mut().zip(dg) {
                            *n -= gamma[i] * d;
                        }
                    }
                }
            }
        }
        self.last = Some((f, g));
        next
    }
}

fn check_numerics(numerics: &CouplingNumerics) -> Result<(), ConvectionError> {
    let bad = |name, value, unit, reason| {
        Err(ConvectionError::InvalidParameter {
            name,
            value,
            unit,
            reason,
        })
    };
    if !(numerics.tolerance.is_finite() && numerics.tolerance > 0.0) {
        return bad(
            "tolerance",
            numerics.tolerance,
            "1",
            "must be finite and > 0",
        );
    }
    if numerics.max_iterations == 0 {
        return bad("max_iterations", 0.0, "1", "must be at least 1");
    }
    if let Some(dt) = numerics.pseudo_time_step {
        if !(dt.is_finite() && dt > 0.0) {
            return bad("pseudo_time_step", dt, "s", "must be finite and > 0");
        }
    }
    if !(numerics.relaxation > 0.0 && numerics.relaxation <= 1.0) {
        return bad("relaxation", numerics.relaxation, "1", "must be in (0, 1]");
    }
    Ok(())
}

fn check_buoyancy(b: &Buoyancy) -> Result<(), ConvectionError> {
    let values = [
        ("expansion", b.expansion, "1/K"),
        ("reference_temperature", b.reference_temperature, "K"),
        ("gravity", b.gravity[0], "m/s2"),
        ("gravity", b.gravity[1], "m/s2"),
    ];
    for (name, value, unit) in values {
        if !value.is_finite() {
            return Err(ConvectionError::InvalidParameter {
                name,
                value,
                unit,
                reason: "must be finite",
            });
        }
    }
    Ok(())
}

impl NaturalConvection {
    /// Couples `fluid` and `heat` (which must share one mesh).
    pub fn new(
        fluid: FluidSolver,
        heat: HeatSolver,
        buoyancy: Buoyancy,
        numerics: CouplingNumerics,
    ) -> Result<Self, ConvectionError> {
        if fluid.mesh() != heat.mesh() {
            return Err(ConvectionError::MeshMismatch {
                fluid: fluid.mesh().n_nodes(),
                heat: heat.mesh().n_nodes(),
            });
        }
        check_buoyancy(&buoyancy)?;
        check_numerics(&numerics)?;
        Ok(Self {
            fluid,
            heat,
            buoyancy,
            numerics,
        })
    }

    /// The buoyancy parameters.
    pub fn buoyancy(&self) -> Buoyancy {
        self.buoyancy
    }

    /// Replaces the buoyancy (e.g. a continuation in gravity / Rayleigh number).
    pub fn set_buoyancy(&mut self, buoyancy: Buoyancy) -> Result<(), ConvectionError> {
        check_buoyancy(&buoyancy)?;
        self.buoyancy = buoyancy;
        Ok(())
    }

    /// The coupling parameters.
    pub fn numerics(&self) -> CouplingNumerics {
        self.numerics
    }

    /// Replaces the coupling parameters (checked as in [`Self::new`]).
    pub fn set_numerics(&mut self, numerics: CouplingNumerics) -> Result<(), ConvectionError> {
        check_numerics(&numerics)?;
        self.numerics = numerics;
        Ok(())
    }

    /// (3.4) Boussinesq: f_k = −ρ β_T (T_k − T_ref) g at every node, written
    /// into the fluid's body force (replacing what was there).
    pub fn apply_buoyancy(&mut self) {
        let rho = self.fluid.properties().density;
        let Buoyancy {
            expansion,
            reference_temperature,
            gravity,
        } = self.buoyancy;
        let t = self.heat.temperature();
        self.fluid.set_body_force_with(|k, _, _| {
            let s = -rho * expansion * (t[k] - reference_temperature);
            [s * gravity[0], s * gravity[1]]
        });
    }

    /// Steady state by alternation (module notes) from the current fields,
    /// accelerated by Anderson mixing when [`CouplingNumerics::anderson_depth`] > 0.
    pub fn solve_steady(&mut self) -> Result<ConvectionReport, ConvectionError> {
        let t0 = std::time::Instant::now();
        let mut pseudo_steps = 0;
        if let Some(dt) = self.numerics.pseudo_time_step {
            let clocks = (self.fluid.time(), self.heat.time());
            let mut converged = None;
            let mut last = (f64::INFINITY, f64::INFINITY);
            let mut anderson = Anderson::new(self.numerics.anderson_depth);
            let mut scale = None;
            for k in 1..=self.numerics.max_iterations {
                let v_old = self.fluid.velocity().to_vec();
                let t_old = self.heat.temperature().to_vec();
                let r = self.step(dt);
                let r = match r {
                    Ok(r) => r,
                    Err(e) => {
                        self.fluid.set_time(clocks.0);
                        self.heat.set_time(clocks.1);
                        return Err(e);
                    }
                };
                last = (r.velocity_change, r.temperature_change);
                if r.velocity_change <= self.numerics.tolerance
                    && r.temperature_change <= self.numerics.tolerance
                {
                    converged = Some(k);
                    break;
                }
                // The step is a contraction towards the steady state; Anderson
                // mixing of its iterates accelerates the approach.
                if let Err(e) = self.mix(&mut anderson, &mut scale, &v_old, &t_old, 1.0) {
                    self.fluid.set_time(clocks.0);
                    self.heat.set_time(clocks.1);
                    return Err(e);
                }
            }
            self.fluid.set_time(clocks.0);
            self.heat.set_time(clocks.1);
            match converged {
                Some(k) => pseudo_steps = k,
                None => {
                    return Err(ConvectionError::NotConverged {
                        iterations: self.numerics.max_iterations,
                        velocity_change: last.0,
                        temperature_change: last.1,
                        tolerance: self.numerics.tolerance,
                    })
                }
            }
        }
        let mut report = if pseudo_steps > 0 {
            // At the pseudo-time fixed point (v − vⁿ)/Δτ and (T − Tⁿ)/Δτ are
            // below the tolerance; a last steady heat solve with the final v
            // makes the wall flows those of the steady energy equation.
            let t_old = self.heat.temperature().to_vec();
            self.heat.solve_steady(self.fluid.velocity())?;
            let t = self.heat.temperature();
            ConvectionReport {
                iterations: 0,
                velocity_change: 0.0,
                temperature_change: relative_change(t, &t_old, range(t)),
                seconds: 0.0,
            }
        } else {
            self.alternate()?
        };
        report.iterations += pseudo_steps;
        report.seconds = t0.elapsed().as_secs_f64();
        Ok(report)
    }

    /// Replaces the current (map output) fields by the Anderson combination
    /// from the map input (`v_old`, `t_old`), on v and T scaled by the range of
    /// the first output; `omega` under-relaxes T first.
    fn mix(
        &mut self,
        anderson: &mut Anderson,
        scale: &mut Option<(f64, f64)>,
        v_old: &[f64],
        t_old: &[f64],
        omega: f64,
    ) -> Result<(), ConvectionError> {
        let nv = v_old.len();
        let (v_new, t_new) = (self.fluid.velocity(), self.heat.temperature());
        let (sv, st) = *scale.get_or_insert_with(|| {
            let m = max_abs(v_new);
            let r = range(t_new);
            (
                if m > 0.0 { 1.0 / m } else { 1.0 },
                if r > 0.0 { 1.0 / r } else { 1.0 },
            )
        });
        let mut x: Vec<f64> = v_old.iter().map(|v| v * sv).collect();
        x.extend(t_old.iter().map(|t| t * st));
        let mut g: Vec<f64> = v_new.iter().map(|v| v * sv).collect();
        g.extend(t_new.iter().map(|t| t * st));
        for (gi, xi) in g[nv..].iter_mut().zip(&x[nv..]) {
            *gi = xi + omega * (*gi - xi);
        }
        let next = anderson.update(&x, g);
        let v_next: Vec<f64> = next[..nv].iter().map(|v| v / sv).collect();
        let t_next: Vec<f64> = next[nv..].iter().map(|t| t / st).collect();
        self.fluid.set_velocity(&v_next)?;
        self.heat.set_temperature(&t_next)?;
        Ok(())
    }

    /// The alternation (with Anderson mixing) of [`Self::solve_steady`].
    fn alternate(&mut self) -> Result<ConvectionReport, ConvectionError> {
        let t0 = std::time::Instant::now();
        let omega = self.numerics.relaxation;
        let depth = self.numerics.anderson_depth;
        let (mut dv, mut dt) = (f64::INFINITY, f64::INFINITY);
        let mut anderson = Anderson::new(depth);
        let mut scale: Option<(f64, f64)> = None;
        for iteration in 1..=self.numerics.max_iterations {
            // The fixed-point map G(v, T) = (v', T'): buoyancy of T, one fluid
            // solve advected by v, then T' advected by v'.
            let v_old = self.fluid.velocity().to_vec();
            let t_old = self.heat.temperature().to_vec();
            self.apply_buoyancy();
            self.fluid.solve_steady()?;
            self.heat.solve_steady(self.fluid.velocity())?;
            let (v_new, t_new) = (self.fluid.velocity(), self.heat.temperature());
            dv = relative_change(v_new, &v_old, max_abs(v_new));
            dt = relative_change(t_new, &t_old, range(t_new));
            if dv <= self.numerics.tolerance && dt <= self.numerics.tolerance {
                // (v', T') is the last map output: the wall flows belong to it.
                return Ok(ConvectionReport {
                    iterations: iteration,
                    velocity_change: dv,
                    temperature_change: dt,
                    seconds: t0.elapsed().as_secs_f64(),
                });
            }
            self.mix(&mut anderson, &mut scale, &v_old, &t_old, omega)?;
        }
        Err(ConvectionError::NotConverged {
            iterations: self.numerics.max_iterations,
            velocity_change: dv,
            temperature_change: dt,
            tolerance: self.numerics.tolerance,
        })
    }

    /// One staggered backward-Euler step of `dt` (s): T^{n+1} with vⁿ, then
    /// v^{n+1} under the buoyancy of T^{n+1}.
    pub fn step(&mut self, dt: f64) -> Result<ConvectionReport, ConvectionError> {
        let t0 = std::time::Instant::now();
        let t_old = self.heat.temperature().to_vec();
        let v_old = self.fluid.velocity().to_vec();
        self.heat.step(dt, &v_old)?;
        self.apply_buoyancy();
        if let Err(e) = self.fluid.step(dt) {
            // Leave both fields at tⁿ (the fluid restores its own velocity).
            self.heat.set_temperature(&t_old)?;
            return Err(e.into());
        }
        let t = self.heat.temperature();
        Ok(ConvectionReport {
            iterations: 1,
            velocity_change: relative_change(
                self.fluid.velocity(),
                &v_old,
                max_abs(self.fluid.velocity()),
            ),
            temperature_change: relative_change(t, &t_old, range(t)),
            seconds: t0.elapsed().as_secs_f64(),
        })
    }
}
