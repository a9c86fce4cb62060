//! Verification and benchmark entry points, reused by `castfmu bench`.
//!
//! * Stefan/Neumann two-phase solidification of a pure metal with superheat
//!   (scenes/stefan.toml): [`neumann_lambda`], [`stefan_front`], [`run_stefan`].
//! * The conduction-only A356 plate (scenes/a356-plate-thermal.toml): [`run_plate`].
//! * Diffusion-controlled growth of one gas bubble (the independent reference
//!   for the single-pore model): [`bubble`].

pub mod bubble;
pub mod cavity;
pub mod cylinder;
pub mod disk;

use std::f64::consts::PI;
use std::time::Instant;

use crate::casting::config::CastingConfig;
use crate::casting::simulation::{CastingSimulation, StepError, Totals};
use crate::config::ConfigError;
use crate::config::Preset;
use crate::numerics::special::{erf, erfc};

/// The Stefan scene, embedded at compile time (one source of truth).
pub const STEFAN_SCENE: &str = include_str!("../../../scenes/stefan.toml");
/// The A356 plate scene, embedded at compile time.
pub const PLATE_SCENE: &str = include_str!("../../../scenes/a356-plate-thermal.toml");
/// The three porous A356 castings of the thesis (0.11, 0.25, 0.31 cc/100 g), embedded.
pub const POROSITY_SCENES: [(f64, &str); 3] = [
    (0.11, include_str!("../../../scenes/a356-porosity-011.toml")),
    (0.25, include_str!("../../../scenes/a356-porosity-025.toml")),
    (0.31, include_str!("../../../scenes/a356-porosity-031.toml")),
];

/// Error of a verification or benchmark run.
#[derive(Debug, thiserror::Error)]
pub enum VerificationError {
    /// The scene does not validate.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The run stopped.
    #[error(transparent)]
    Step(#[from] StepError),
    /// The transcendental equation has no bracketed root.
    #[error("no root of the Neumann equation in (0, 10)")]
    NoRoot,
}

/// Material data of a two-phase Neumann problem (equal densities).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NeumannProblem {
    /// Melting point (K).
    pub t_melt: f64,
    /// Wall temperature (K), below t_melt.
    pub t_wall: f64,
    /// Initial liquid temperature (K), above t_melt.
    pub t_initial: f64,
    /// Latent heat (J/kg).
    pub latent_heat: f64,
    /// Density (kg/m³).
    pub rho: f64,
    /// Solid, liquid specific heats (J/(kg K)).
    pub c_s: f64,
    /// Liquid specific heat (J/(kg K)).
    pub c_l: f64,
    /// Solid conductivity (W/(m K)).
    pub k_s: f64,
    /// Liquid conductivity (W/(m K)).
    pub k_l: f64,
}

impl NeumannProblem {
    /// The problem of a Stefan scene configuration (left wall fixed).
    pub fn from_config(c: &CastingConfig) -> Self {
        Self {
            t_melt: c.alloy.t_melt,
            t_wall: c.boundary.left.temperature,
            t_initial: c.initial.temperature,
            latent_heat: c.alloy.latent_heat,
            rho: c.alloy.rho_s,
            c_s: c.alloy.c_s,
            c_l: c.alloy.c_l,
            k_s: c.alloy.k_s,
            k_l: c.alloy.k_l,
        }
    }

    /// Solid diffusivity (m²/s).
    pub fn alpha_s(&self) -> f64 {
        self.k_s / (self.rho * self.c_s)
    }

    /// Liquid diffusivity (m²/s).
    pub fn alpha_l(&self) -> f64 {
        self.k_l / (self.rho * self.c_l)
    }

    /// f(λ) whose root is λ (Stefan condition at the front).
    fn equation(&self, lambda: f64) -> f64 {
        let st = self.c_s * (self.t_melt - self.t_wall) / self.latent_heat;
        let nu = (self.alpha_s() / self.alpha_l()).sqrt();
        // (k_l/k_s) (√α_s/√α_l) c_s (T_i − T_m)/L, with √α_s/√α_l = ν.
        let sup = (self.k_l / self.k_s) * nu * self.c_s * (self.t_initial - self.t_melt)
            / self.latent_heat;
        st * (-lambda * lambda).exp() / erf(lambda)
            - sup * (-nu * nu * lambda * lambda).exp() / erfc(nu * lambda)
            - lambda * PI.sqrt()
    }
}

/// Root λ of the Neumann equation by bisection on (1e-9, 10): f is +∞ at 0⁺ and
/// decreasing, so the bracket is safe; 200 halvings reach machine precision.
pub fn neumann_lambda(p: &NeumannProblem) -> Result<f64, VerificationError> {
    let (mut lo, mut hi) = (1e-9, 10.0);
    if !(p.equation(lo) > 0.0 && p.equation(hi) < 0.0) {
        return Err(VerificationError::NoRoot);
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if p.equation(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Analytic front position s(t) = 2 λ √(α_s t) (m).
pub fn stefan_front(p: &NeumannProblem, t: f64) -> Result<f64, VerificationError> {
    Ok(2.0 * neumann_lambda(p)? * (p.alpha_s() * t).sqrt())
}

/// The Stefan scene configuration.
pub fn stefan_config() -> Result<CastingConfig, ConfigError> {
    CastingConfig::from_toml_str(STEFAN_SCENE)
}

/// Numerical front of a strip: solid thickness Σ (1 − g_l) Δx averaged over rows (m).
pub fn solid_thickness(sim: &CastingSimulation) -> f64 {
    let m = sim.mesh();
    let g = sim.fields().liquid_fraction;
    let mut s = 0.0;
    for j in 0..m.ny {
        for i in 0..m.nx {
            s += (1.0 - g[m.index(i, j)]) * m.dx[i] * m.dy[j];
        }
    }
    s / m.height()
}

/// One Stefan run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StefanResult {
    /// Cells along the strip.
    pub nx: usize,
    /// Time step (s).
    pub dt: f64,
    /// Numerical front at `time.end` (m).
    pub front: f64,
    /// Analytic front (m).
    pub exact: f64,
    /// Relative error |s − s_exact| / s_exact (–).
    pub error: f64,
    /// Wall-clock time of the run (s).
    pub wall_time: f64,
    /// Energy balance error of the run (–).
    pub energy_balance_error: f64,
}

/// Runs the Stefan scene with `nx` cells along the strip and time step `dt` (s)
/// (`None` for the scene's preset value) and measures the front error at `time.end`.
pub fn run_stefan(nx: Option<usize>, dt: Option<f64>) -> Result<StefanResult, VerificationError> {
    let mut cfg = stefan_config()?;
    if let Some(nx) = nx {
        cfg.mesh.nx = Some(nx as u32);
    }
    if dt.is_some() {
        cfg.time.dt = dt;
    }
    run_stefan_config(&cfg)
}

/// Runs a Stefan configuration (any preset) and measures the front error.
pub fn run_stefan_config(cfg: &CastingConfig) -> Result<StefanResult, VerificationError> {
    let p = NeumannProblem::from_config(cfg);
    let start = Instant::now();
    let mut sim = CastingSimulation::new(cfg)?;
    let end = cfg.time.end;
    sim.advance(end)?;
    let wall_time = start.elapsed().as_secs_f64();
    let front = solid_thickness(&sim);
    let exact = stefan_front(&p, end)?;
    Ok(StefanResult {
        nx: sim.mesh().nx,
        dt: sim.numerics().dt,
        front,
        exact,
        error: (front - exact).abs() / exact,
        wall_time,
        energy_balance_error: sim.totals().energy_balance_error,
    })
}

/// Stefan run at a preset.
pub fn run_stefan_preset(preset: Preset) -> Result<StefanResult, VerificationError> {
    let mut cfg = stefan_config()?;
    cfg.preset = preset;
    run_stefan_config(&cfg)
}

/// Observed order of convergence from two errors at two resolutions:
/// `log(e_coarse/e_fine) / log(h_coarse/h_fine)`.
pub fn observed_order(e_coarse: f64, e_fine: f64, h_coarse: f64, h_fine: f64) -> f64 {
    (e_coarse / e_fine).ln() / (h_coarse / h_fine).ln()
}

/// The porous casting at `hydrogen` cc/100 g (0.11, 0.25 or 0.31), its scene file.
pub fn porosity_config(hydrogen: f64) -> Result<CastingConfig, ConfigError> {
    let (_, text) = POROSITY_SCENES
        .iter()
        .find(|(h, _)| *h == hydrogen)
        .ok_or_else(|| ConfigError::Inconsistent {
            key: "alloy.h.c0".into(),
            value: format!("{hydrogen}"),
            reason: "the porous castings are at 0.11, 0.25 and 0.31 cc/100g".into(),
        })?;
    CastingConfig::from_toml_str(text)
}

/// The plate scene configuration.
pub fn plate_config() -> Result<CastingConfig, ConfigError> {
    CastingConfig::from_toml_str(PLATE_SCENE)
}

/// One plate run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlateResult {
    /// Cells (nx, ny).
    pub cells: (usize, usize),
    /// Time step (s).
    pub dt: f64,
    /// Wall-clock time (s).
    pub wall_time: f64,
    /// Final totals.
    pub totals: Totals,
    /// Newton iterations spent.
    pub newton_iterations: usize,
    /// Smallest and largest mean cooling rate through the mushy zone along the
    /// centre column (K/s), see [`cooling_rate_range`].
    pub cooling_rate_range: (f64, f64),
}

/// Runs the plate at a preset until fully solid (communication step `h`, s).
pub fn run_plate(preset: Preset, h: f64) -> Result<PlateResult, VerificationError> {
    let mut cfg = plate_config()?;
    cfg.preset = preset;
    run_plate_config(&cfg, h)
}

/// Runs any plate configuration until `time.end` or fully solid.
pub fn run_plate_config(cfg: &CastingConfig, h: f64) -> Result<PlateResult, VerificationError> {
    let start = Instant::now();
    let mut sim = CastingSimulation::new(cfg)?;
    let report = sim.run_to_end(h, |_| {})?;
    let wall_time = start.elapsed().as_secs_f64();
    Ok(PlateResult {
        cells: (sim.mesh().nx, sim.mesh().ny),
        dt: sim.numerics().dt,
        wall_time,
        totals: sim.totals(),
        newton_iterations: report.newton_iterations,
        cooling_rate_range: cooling_rate_range(&sim),
    })
}

/// Mean cooling rate through the mushy zone per cell, `(T_liq − T_sol) / t_f` with
/// t_f the local solidification time (K/s); −1 where the cell is not solid yet.
/// The "local cooling rate" of the plate figures (the cooling-rate map along the
/// plate, the thesis's fig. 2.1).
pub fn mushy_cooling_rate(sim: &CastingSimulation) -> Vec<f64> {
    let tab = sim.enthalpy_table();
    let range = tab.liquidus() - tab.solidus();
    sim.fields()
        .solidification_time
        .iter()
        .map(|&t| if t > 0.0 { range / t } else { -1.0 })
        .collect()
}

/// Smallest and largest mean cooling rate through the mushy zone
/// ([`mushy_cooling_rate`]) over the cells of the vertical centre column of a
/// solidified casting (K/s).
pub fn cooling_rate_range(sim: &CastingSimulation) -> (f64, f64) {
    let m = sim.mesh();
    let rate = mushy_cooling_rate(sim);
    let i = m.nx / 2;
    let rates: Vec<f64> = (0..m.ny)
        .map(|j| rate[m.index(i, j)])
        .filter(|&r| r > 0.0)
        .collect();
    let lo = rates.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = rates.iter().copied().fold(0.0, f64::max);
    (lo, hi)
}

/// A least-squares line through points (log10 x, log10 y), i.e. the power law
/// `y = 10^intercept x^slope`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerFit {
    /// Exponent (slope in log–log).
    pub slope: f64,
    /// log10 of the prefactor.
    pub intercept: f64,
    /// Points used (x > 0 and y > 0).
    pub points: usize,
}

impl PowerFit {
    /// The fitted y at x.
    pub fn at(&self, x: f64) -> f64 {
        10f64.powf(self.intercept + self.slope * x.log10())
    }
}

/// Least-squares power law through the pairs with x > 0 and y > 0; `None` with
/// fewer than two such points or all x equal.
pub fn power_fit(x: &[f64], y: &[f64]) -> Option<PowerFit> {
    let pts: Vec<(f64, f64)> = x
        .iter()
        .zip(y)
        .filter(|(a, b)| **a > 0.0 && **b > 0.0)
        .map(|(a, b)| (a.log10(), b.log10()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    (sxx > 0.0).then(|| PowerFit {
        slope: sxy / sxx,
        intercept: my - sxy / sxx * mx,
        points: pts.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_power_law_is_fitted_exactly_and_nonpositive_points_are_skipped() {
        // y = 3 x^-0.7 sampled at 5 points plus two that must be ignored: the
        // least-squares line in log–log is the law itself (round-off).
        let x = [0.1, 0.5, 1.0, 4.0, 10.0, -1.0, 2.0];
        let y: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, &v): (usize, &f64)| {
                if i == 6 {
                    0.0
                } else {
                    3.0 * v.abs().powf(-0.7)
                }
            })
            .collect();
        let fit = power_fit(&x, &y).expect("five points");
        assert_eq!(fit.points, 5);
        assert!((fit.slope + 0.7).abs() < 1e-12);
        assert!((fit.at(2.0) / (3.0 * 2f64.powf(-0.7)) - 1.0).abs() < 1e-12);
        assert!(power_fit(&[1.0], &[1.0]).is_none());
    }
}
