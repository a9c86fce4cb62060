//! The Schäfer–Turek (1996) cylinder in a channel, benchmarks 2D-1 (steady, Re = 20)
//! and 2D-2 (periodic, Re = 100): the held-body test of the immersed interface
//! (issue 18; `scenes/bifilm-cylinder-channel.toml`, `bifilm-cylinder-shedding.toml`).
//!
//! The benchmark's channel 2.2 × 0.41 and cylinder d = 0.1 at (0.2, 0.2) scaled by
//! [`SCALE`] = 1e-3 at the same Reynolds number and mean speed, so the coefficients,
//! Δp (∝ ρ U²) and the Strouhal number are the benchmark's. Reference intervals:
//! Schäfer, Turek et al., "Benchmark computations of laminar flow around a cylinder",
//! Notes on Numerical Fluid Mechanics 52 (1996), Tables 4 and 5.

use crate::bifilm::config::{
    BifilmConfig, ModeKind, OutflowKind, SchemeKind, ShapeKind, TimeSchemeKind,
};
use crate::bifilm::iefgm::{IefgmError, IefgmSimulation};
use crate::config::ConfigError;

/// Length scale of the scenes against the benchmark's metres.
pub const SCALE: f64 = 1e-3;

/// Published reference interval [lower, upper].
pub type Interval = [f64; 2];

/// 2D-1 (Re = 20): C_D, C_L, Δp (Pa, with ρ = 1 and U_mean = 0.2 m/s).
pub const ST_2D1_DRAG: Interval = [5.57, 5.59];
/// 2D-1 lift coefficient.
pub const ST_2D1_LIFT: Interval = [0.0104, 0.0110];
/// 2D-1 pressure difference p(x_a) − p(x_e) (Pa).
pub const ST_2D1_PRESSURE: Interval = [0.1172, 0.1176];
/// 2D-2 (Re = 100): C_D max.
pub const ST_2D2_DRAG_MAX: Interval = [3.22, 3.24];
/// 2D-2 C_L max.
pub const ST_2D2_LIFT_MAX: Interval = [0.99, 1.01];
/// 2D-2 Strouhal number f d / U_mean.
pub const ST_2D2_STROUHAL: Interval = [0.295, 0.305];

/// Which benchmark.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Benchmark {
    /// Steady, Re = 20, U_mean = 0.2.
    Steady,
    /// Periodic shedding, Re = 100, U_mean = 1.
    Shedding,
}

/// The scene of `benchmark` on a uniform mesh of 88 r × 16 r elements (h = d/(4 r)).
pub fn schafer_turek(benchmark: Benchmark, refine: u32) -> BifilmConfig {
    let mut c = BifilmConfig::default();
    c.domain.width = 2.2 * SCALE;
    c.domain.height = 0.41 * SCALE;
    c.mesh.nx = Some(88 * refine);
    c.mesh.ny = Some(16 * refine);
    c.fluid.density = 1.0;
    c.fluid.viscosity = 1e-6;
    c.solid.shape = ShapeKind::Disk;
    c.solid.size = 0.1 * SCALE;
    c.solid.centre_x = 0.2 * SCALE;
    c.solid.centre_y = 0.2 * SCALE;
    c.solid.rings = Some(6);
    c.solid.density = 1.0;
    c.coupling.mode = ModeKind::Fixed;
    c.coupling.scheme = SchemeKind::Implicit;
    c.channel.enabled = true;
    c.channel.outflow = OutflowKind::DoNothing;
    c.gravity.x = 0.0;
    c.gravity.y = 0.0;
    let u = match benchmark {
        Benchmark::Steady => 0.2,
        Benchmark::Shedding => 1.0,
    };
    c.channel.mean_speed = u;
    c.reference.speed = Some(u);
    c.reference.length = Some(c.solid.size);
    match benchmark {
        Benchmark::Steady => {
            c.coupling.max_step = Some(1e-3);
            c.run.end = 0.02;
            c.output.interval = Some(1e-3);
        }
        Benchmark::Shedding => {
            // BDF2 at Δt ≈ T/130 of the shedding period T = d/(St Ū) = 3.3e-4 s:
            // backward Euler at T/33 damps C_L max to 0.86 and St to 0.245 on d/8,
            // BDF2 at T/130 gives St 0.293 (`castfmu bench shedding`).
            c.numerics.time_scheme = TimeSchemeKind::Bdf2;
            c.coupling.max_step = Some(2.5e-6);
            c.run.end = 0.008;
            c.output.interval = Some(2.5e-6);
        }
    }
    c
}

/// A run's force history at the sample times.
#[derive(Debug, Clone, Default)]
pub struct CylinderRun {
    /// Sample times (s).
    pub times: Vec<f64>,
    /// C_D, C_L from the interaction force.
    pub drag: Vec<f64>,
    /// C_L from the interaction force.
    pub lift: Vec<f64>,
    /// C_D, C_L from the control-volume balance.
    pub cv_drag: Vec<f64>,
    /// C_L from the control-volume balance.
    pub cv_lift: Vec<f64>,
    /// Δp (Pa).
    pub pressure: Vec<f64>,
    /// Largest action–reaction residual.
    pub max_residual: f64,
    /// Largest displacement of a particle from its start (m): 0 for a held body.
    pub max_displacement: f64,
    /// Wall time (s).
    pub wall: f64,
}

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum CylinderError {
    /// The scene is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The coupled solve failed.
    #[error(transparent)]
    Iefgm(#[from] IefgmError),
}

impl CylinderRun {
    /// The last sample: (C_D, C_L, Δp).
    pub fn last(&self) -> [f64; 3] {
        let n = self.times.len().saturating_sub(1);
        [
            self.drag.get(n).copied().unwrap_or(f64::NAN),
            self.lift.get(n).copied().unwrap_or(f64::NAN),
            self.pressure.get(n).copied().unwrap_or(f64::NAN),
        ]
    }

    /// Over the samples after `from` (s): C_D max, C_L max and the Strouhal number
    /// f d/U from the mean period between upward zero crossings of C_L − mean(C_L)
    /// (linear interpolation), `length`/`speed` the reference scales.
    pub fn shedding(&self, from: f64, length: f64, speed: f64) -> [f64; 3] {
        let idx: Vec<usize> = (0..self.times.len())
            .filter(|&k| self.times[k] >= from)
            .collect();
        let max = |v: &[f64]| idx.iter().map(|&k| v[k]).fold(f64::NEG_INFINITY, f64::max);
        let mean = idx.iter().map(|&k| self.lift[k]).sum::<f64>() / idx.len().max(1) as f64;
        let mut crossings = Vec::new();
        for w in idx.windows(2) {
            let (a, b) = (self.lift[w[0]] - mean, self.lift[w[1]] - mean);
            if a < 0.0 && b >= 0.0 {
                let (ta, tb) = (self.times[w[0]], self.times[w[1]]);
                crossings.push(ta + (tb - ta) * (-a) / (b - a));
            }
        }
        let st = if crossings.len() >= 2 {
            let period =
                (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
            length / (period * speed)
        } else {
            f64::NAN
        };
        [max(&self.drag), max(&self.lift), st]
    }
}

/// Runs `config` (a held body with a reference speed) to `run.end`, sampling the
/// forces every `output.interval`.
pub fn run_cylinder(config: &BifilmConfig) -> Result<CylinderRun, CylinderError> {
    let start = std::time::Instant::now();
    let [u, l] = config.coefficient_scales().unwrap_or([1.0, 1.0]);
    let rho = config.fluid.density;
    let coefficient = |f: f64| 2.0 * f / (rho * u * u * l);
    let mut sim = IefgmSimulation::new(config.setup()?)?;
    let x0 = sim.particles().to_vec();
    let mut run = CylinderRun::default();
    let interval = config.output_interval();
    let n = (config.run.end / interval).round() as usize;
    for _ in 0..n {
        let report = sim.advance(interval).map_err(|e| e.error)?;
        run.max_residual = run.max_residual.max(report.max_action_reaction_residual);
        let f = sim.diagnostics().body_force;
        run.times.push(sim.time());
        run.drag.push(coefficient(f.force[0]));
        run.lift.push(coefficient(f.force[1]));
        run.cv_drag.push(coefficient(f.cv_force[0]));
        run.cv_lift.push(coefficient(f.cv_force[1]));
        run.pressure.push(f.pressure_difference);
    }
    run.max_displacement = sim
        .particles()
        .iter()
        .zip(&x0)
        .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]))
        .fold(0.0, f64::max);
    run.wall = start.elapsed().as_secs_f64();
    Ok(run)
}

/// Observed order and Richardson extrapolation of three values on meshes refined by
/// `ratio` each time: p = log(|f₂ − f₁| / |f₃ − f₂|)/log r and f* = f₃ + (f₃ − f₂)/(r^p − 1);
/// `None` when the differences change sign (no asymptotic convergence to extrapolate).
pub fn richardson(f: [f64; 3], ratio: f64) -> Option<(f64, f64)> {
    let (d1, d2) = (f[1] - f[0], f[2] - f[1]);
    if d1 * d2 <= 0.0 {
        return None;
    }
    let p = (d1 / d2).abs().ln() / ratio.ln();
    Some((p, f[2] + d2 / (ratio.powf(p) - 1.0)))
}

/// The limit C* of f(h) = C* + a h + b h² through three values on meshes refined by 2
/// (h, h/2, h/4): f* = (8 f₃ − 6 f₂ + f₁)/3, the extrapolation that assumes a first-
/// plus a second-order error instead of measuring one order.
pub fn two_term_limit(f: [f64; 3]) -> f64 {
    (8.0 * f[2] - 6.0 * f[1] + f[0]) / 3.0
}
