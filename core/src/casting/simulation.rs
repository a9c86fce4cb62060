//! The casting model: [`CastingSimulation`], built from a [`CastingConfig`] and
//! advanced by communication steps ([`CastingSimulation::advance`]) made of
//! sub-steps of Δt, each halved on a Newton failure and regrown after.
//!
//! A sub-step is the energy step (2.3) of `energy` — cell-centred finite volumes,
//! backward Euler in the enthalpy form — and, with `physics.flow`/`solutes`/
//! `porosity`, the coupled melt step of `melt` (mushy flow (2.1)–(2.2), solutes
//! (2.4), pores (2.5)–(2.12)). The outputs read from its fields (probe, window,
//! totals, solutes, pores) are in `outputs`. The discretisation and why:
//! `docs/NUMERICS.md`, "Casting energy" and "The coupled melt step".

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::casting::config::{CastingConfig, Numerics};
use crate::casting::solidification::{Alloy, EnthalpyTable, State};
use crate::config::ConfigError;
use crate::numerics::mesh::{FaceFluxes, Mesh};

mod energy;
mod melt;
mod outputs;

use energy::{Scratch, Wall};
use melt::{Melt, Solutes};
pub use outputs::{Fields, Probe, Totals};

/// One foundry Niyama unit (°C·s)^0.5/mm in SI K^0.5 s^0.5 m^-1.
pub const NIYAMA_SI_PER_FOUNDRY_UNIT: f64 = 1000.0;

/// Version of the serialised [`CastingSimulation`] layout; bump on any change of
/// its fields so that an FMU refuses a state saved by another build.
pub const STATE_FORMAT_VERSION: u32 = 2;

/// Largest number of sub-steps one `advance` may take (h/Δt); beyond it the call
/// is refused rather than running for hours.
pub const MAX_SUBSTEPS_PER_ADVANCE: u64 = 10_000_000;

/// Halvings of a sub-step after a Newton failure before giving up (Δt / 1024).
const MAX_HALVINGS: u32 = 10;
/// Accepted sub-steps at a halved size after which `step_to` doubles it again (up
/// to the nominal size): one hard sub-step does not set the size for the rest of
/// the interval.
const REGROW_AFTER: usize = 2;
/// Sub-step attempts (accepted + failed) of one `step_to` interval. With regrowth
/// the count is bounded by ≈ 1.5 × 2^MAX_HALVINGS (each accepted piece is at least
/// Δt/1024 of a gap of at most Δt, and at most MAX_HALVINGS failures more than
/// regrowths); the cap only guards against a bug turning into a hang.
const MAX_ATTEMPTS: usize = 4 << MAX_HALVINGS;

/// A step that could not be completed. The simulation stays consistent at
/// [`StepError::reached_time`]: everything computed before is kept.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    /// The step size is negative, NaN or infinite.
    #[error("invalid communication step h = {h} s: must be finite and >= 0")]
    InvalidStep {
        /// The refused step (s).
        h: f64,
        /// Time of the simulation (s).
        reached: f64,
    },
    /// h/Δt exceeds [`MAX_SUBSTEPS_PER_ADVANCE`].
    #[error("communication step h = {h} s needs {substeps} sub-steps of dt = {dt} s, more than the {max} allowed: use smaller communication steps or a larger time.dt")]
    TooManySubsteps {
        /// The refused step (s).
        h: f64,
        /// The internal time step (s).
        dt: f64,
        /// Sub-steps it would take.
        substeps: f64,
        /// The cap.
        max: u64,
        /// Time of the simulation (s).
        reached: f64,
    },
    /// A sub-step failed (energy Newton or the energy–solute–flow coupling, see
    /// `reason`) even halved 10 times.
    #[error(
        "no convergence at t = {reached} s even with the sub-step halved to {substep:e} s: {reason}"
    )]
    NotConverged {
        /// Time reached (s).
        reached: f64,
        /// Smallest sub-step tried (s).
        substep: f64,
        /// Last failure.
        reason: String,
    },
    /// One interval of Δt took more sub-step attempts than the cap: sub-steps kept
    /// failing at every size (no single one failed at the smallest).
    #[error(
        "sub-step cap reached at t = {reached} s, short of {target} s: {accepted} sub-steps \
         accepted and {failed} failed within one time step of {nominal} s (the cap is {cap} \
         attempts; smallest sub-step {smallest:e} s); last failure: {reason}. Sub-steps keep \
         failing at every size: raise solver.coupling_iterations or solver.max_iterations, \
         loosen solver.coupling_tolerance, or use a smaller time.dt"
    )]
    SubstepCap {
        /// Time reached (s).
        reached: f64,
        /// End of the interval (s).
        target: f64,
        /// Nominal sub-step Δt of the interval (s).
        nominal: f64,
        /// Sub-steps accepted in the interval.
        accepted: usize,
        /// Sub-steps that failed and were halved.
        failed: usize,
        /// The attempt cap.
        cap: usize,
        /// Smallest sub-step tried (s).
        smallest: f64,
        /// Last failure.
        reason: String,
    },
}

impl StepError {
    /// Time up to which the step was completed (s); the state is valid there.
    pub fn reached_time(&self) -> f64 {
        match self {
            StepError::InvalidStep { reached, .. }
            | StepError::TooManySubsteps { reached, .. }
            | StepError::NotConverged { reached, .. }
            | StepError::SubstepCap { reached, .. } => *reached,
        }
    }

    /// The human-readable reason.
    pub fn message(&self) -> String {
        self.to_string()
    }
}

/// What an `advance` did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// Time after the step (s).
    pub time: f64,
    /// Sub-steps accepted.
    pub substeps: usize,
    /// Newton iterations spent.
    pub newton_iterations: usize,
    /// Sub-step halvings after Newton failures.
    pub halvings: usize,
}

/// A converged energy step before it is accepted.
struct EnergySolution {
    /// Enthalpy after the conservative update (J/m³).
    pub(super) enthalpy: Vec<f64>,
    /// Heat flow in through the walls (W/m).
    pub(super) boundary_heat: f64,
    /// Heat flow carried in by the liquid (W/m).
    pub(super) advected_heat: f64,
    /// Newton iterations.
    pub(super) iterations: usize,
    /// Accepted at the relaxed residual (see `solve_energy`).
    pub(super) relaxed: bool,
}

/// The casting thermal model. `Clone` is a deep copy; serde round trips are
/// bit-exact (all state is plain f64), solver scratch is rebuilt on demand.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CastingSimulation {
    config: CastingConfig,
    numerics: Numerics,
    mesh: Mesh,
    alloy: Alloy,
    table: EnthalpyTable,
    walls: [Wall; 4],
    /// Smallest volumetric heat capacity, scales the residual to kelvin.
    rho_c_min: f64,
    /// Niyama threshold enthalpy: lowest H with T ≥ T_sol + 0.1 (T_liq − T_sol).
    h_niyama: f64,
    time: f64,
    enthalpy: Vec<f64>,
    temperature: Vec<f64>,
    liquid_fraction: Vec<f64>,
    cooling_rate: Vec<f64>,
    gradient: Vec<f64>,
    /// Time the cell left the liquidus (s), −1 before.
    t_liquidus: Vec<f64>,
    /// Time the cell became fully solid (s), −1 before.
    t_solid: Vec<f64>,
    solidification_time: Vec<f64>,
    niyama: Vec<f64>,
    /// ∂H/∂t of the last accepted sub-step (J/(m³ s)), the Newton predictor.
    enthalpy_rate: Vec<f64>,
    initial_enthalpy: f64,
    boundary_heat_in: f64,
    advected_heat_in: f64,
    /// Face fluxes of the liquid flow (m²/s); `None` without flow.
    fluxes: Option<FaceFluxes>,
    /// The flow and the transported solutes (`physics.flow`, `physics.solutes`);
    /// `None` for the conduction-only model.
    melt: Option<Box<Melt>>,
    /// Cell-centre superficial velocity from the face fluxes (m/s).
    cell_velocity: Vec<[f64; 2]>,
    /// Cell pressure (Pa), metallostatic until a flow solution sets it.
    pressure: Vec<f64>,
    solidification_end_time: f64,
    #[serde(skip)]
    scratch: Scratch,
}

/// Cell-centre velocity from face fluxes: the mean of the two opposite face
/// velocities per axis (m/s).
fn cell_velocity(mesh: &Mesh, f: &FaceFluxes) -> Vec<[f64; 2]> {
    let mut v = vec![[0.0; 2]; mesh.len()];
    for j in 0..mesh.ny {
        for i in 0..mesh.nx {
            v[mesh.index(i, j)] = [
                0.5 * (f.x_face(mesh, i, j) + f.x_face(mesh, i + 1, j)) / mesh.dy[j],
                0.5 * (f.y_face(mesh, i, j) + f.y_face(mesh, i, j + 1)) / mesh.dx[i],
            ];
        }
    }
    v
}

/// Metallostatic pressure `p_top + ρl g (y_top − y)` at the cell centres (Pa).
pub(crate) fn metallostatic_pressure(mesh: &Mesh, config: &CastingConfig) -> Vec<f64> {
    let (rho, g, p0) = (
        config.alloy.rho_l,
        config.flow.gravity,
        config.flow.ambient_pressure,
    );
    let top = mesh.height();
    (0..mesh.len())
        .map(|k| p0 + rho * g * (top - mesh.yc[k / mesh.nx]))
        .collect()
}

/// Checks prescribed face fluxes: face counts, finite values, no flow through a
/// wall that is not open.
fn check_face_fluxes(mesh: &Mesh, walls: &[Wall; 4], f: &FaceFluxes) -> Result<(), ConfigError> {
    let (nx, ny) = (mesh.nx, mesh.ny);
    let bad = |key: &str, value: f64, reason: String| ConfigError::Inconsistent {
        key: key.to_string(),
        value: crate::config::format_number(value),
        reason,
    };
    if f.x.len() != (nx + 1) * ny || f.y.len() != nx * (ny + 1) {
        return Err(bad(
            "face_fluxes",
            f.x.len() as f64,
            format!(
                "expected {} x-face and {} y-face values for a {nx} x {ny} mesh, got {} and {}",
                (nx + 1) * ny,
                nx * (ny + 1),
                f.x.len(),
                f.y.len()
            ),
        ));
    }
    if let Some((k, &v)) =
        f.x.iter()
            .chain(&f.y)
            .enumerate()
            .find(|(_, v)| !v.is_finite())
    {
        return Err(bad("face_fluxes", v, format!("face {k} is not finite")));
    }
    let closed = |w: usize, q: f64, name: &str| -> Result<(), ConfigError> {
        if !walls[w].open && q != 0.0 {
            return Err(bad(
                &format!("boundary.{name}.open"),
                q,
                format!("a flux of {q:e} m2/s crosses the {name} wall, which is not open"),
            ));
        }
        Ok(())
    };
    for j in 0..ny {
        closed(LEFT, f.x_face(mesh, 0, j), "left")?;
        closed(RIGHT, f.x_face(mesh, nx, j), "right")?;
    }
    for i in 0..nx {
        closed(BOTTOM, f.y_face(mesh, i, 0), "bottom")?;
        closed(TOP, f.y_face(mesh, i, ny), "top")?;
    }
    Ok(())
}

/// Index order of `walls`.
const LEFT: usize = 0;
const RIGHT: usize = 1;
const BOTTOM: usize = 2;
const TOP: usize = 3;

impl CastingSimulation {
    /// Builds the model at t = 0 from a validated configuration.
    pub fn new(config: &CastingConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        let numerics = config.numerics();
        let mesh = Mesh::new(
            config.domain.width,
            config.domain.height,
            numerics.nx,
            numerics.ny,
            numerics.grading_x,
            numerics.grading_y,
        );
        let alloy = config.alloy.to_alloy();
        let table = EnthalpyTable::new(&alloy);
        let n = mesh.len();
        let t0 = config.initial.temperature;
        let h0 = table.enthalpy(t0);
        let s0 = table.state(h0);
        let b = &config.boundary;
        let t_ny = table.solidus() + 0.1 * (table.liquidus() - table.solidus());
        let mut sim = Self {
            numerics,
            walls: [
                (&b.left).into(),
                (&b.right).into(),
                (&b.bottom).into(),
                (&b.top).into(),
            ],
            rho_c_min: (alloy.rho_s * alloy.c_s).min(alloy.rho_l * alloy.c_l),
            h_niyama: table.enthalpy_lower(t_ny),
            time: 0.0,
            enthalpy: vec![h0; n],
            temperature: vec![s0.temperature; n],
            liquid_fraction: vec![s0.liquid_fraction; n],
            cooling_rate: vec![0.0; n],
            gradient: vec![0.0; n],
            t_liquidus: vec![
                if h0 < table.liquid_enthalpy() {
                    0.0
                } else {
                    -1.0
                };
                n
            ],
            t_solid: vec![
                if h0 <= table.solid_enthalpy() {
                    0.0
                } else {
                    -1.0
                };
                n
            ],
            solidification_time: vec![-1.0; n],
            niyama: vec![-1.0; n],
            enthalpy_rate: vec![0.0; n],
            initial_enthalpy: 0.0,
            boundary_heat_in: 0.0,
            advected_heat_in: 0.0,
            fluxes: None,
            melt: None,
            cell_velocity: vec![[0.0; 2]; n],
            pressure: metallostatic_pressure(&mesh, config),
            solidification_end_time: -1.0,
            scratch: Scratch(None),
            config: config.clone(),
            mesh,
            alloy,
            table,
        };
        sim.melt = Melt::new(config, &sim.mesh, &sim.table)?.map(Box::new);
        if sim.melt.as_ref().is_some_and(|m| m.has_flow()) {
            sim.fluxes = Some(FaceFluxes::zeros(&sim.mesh));
        }
        sim.initial_enthalpy = sim.total_enthalpy();
        if sim.t_solid.iter().all(|&t| t >= 0.0) {
            sim.solidification_end_time = 0.0;
        }
        sim.update_gradient();
        Ok(sim)
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &CastingConfig {
        &self.config
    }

    /// The numerical choices after the preset (mesh counts, Δt, tolerance).
    pub fn numerics(&self) -> &Numerics {
        &self.numerics
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The enthalpy table of the alloy.
    pub fn enthalpy_table(&self) -> &EnthalpyTable {
        &self.table
    }

    /// Per-cell enthalpy (J/m³).
    pub fn enthalpy(&self) -> &[f64] {
        &self.enthalpy
    }

    /// The transported solutes and their closure, `None` without `physics.solutes`.
    fn transported_solutes(&self) -> Option<&Solutes> {
        self.melt.as_deref().and_then(Melt::solutes)
    }

    /// Replaces the uniform initial temperature by a field `t(x, y)` (K) at the cell
    /// centres; only before the first step (t = 0), where it also resets the energy
    /// accounting.
    pub fn set_temperature_with(&mut self, t: impl Fn(f64, f64) -> f64) -> Result<(), ConfigError> {
        if self.time != 0.0 {
            return Err(ConfigError::Inconsistent {
                key: "initial.temperature".into(),
                value: crate::config::format_number(self.time),
                reason: "an initial temperature field can only be set at t = 0 s".into(),
            });
        }
        let m = self.mesh.clone();
        for j in 0..m.ny {
            for i in 0..m.nx {
                let v = t(m.xc[i], m.yc[j]);
                if !(v.is_finite() && v > 0.0) {
                    return Err(ConfigError::OutOfRange {
                        key: "initial.temperature".into(),
                        value: crate::config::format_number(v),
                        range: "(0, 1e4]".into(),
                        unit: "K".into(),
                    });
                }
                let k = m.index(i, j);
                let h = self.table.enthalpy(v);
                let st = self.table.state(h);
                self.enthalpy[k] = h;
                self.temperature[k] = st.temperature;
                self.liquid_fraction[k] = st.liquid_fraction;
                self.t_liquidus[k] = if h < self.table.liquid_enthalpy() {
                    0.0
                } else {
                    -1.0
                };
                self.t_solid[k] = if h <= self.table.solid_enthalpy() {
                    0.0
                } else {
                    -1.0
                };
            }
        }
        self.initial_enthalpy = self.total_enthalpy();
        self.update_gradient();
        Ok(())
    }

    /// The face fluxes the heat is advected with (m²/s), `None` without flow.
    pub fn face_fluxes(&self) -> Option<&FaceFluxes> {
        self.fluxes.as_ref()
    }

    /// Prescribes the liquid flow as face fluxes (a kinematic flow: verification
    /// cases, or an external flow model); `None` removes it. The fluxes must have the
    /// mesh's face counts, be finite and vanish through walls that are not `open`.
    pub fn set_face_fluxes(&mut self, fluxes: Option<FaceFluxes>) -> Result<(), ConfigError> {
        if let Some(f) = &fluxes {
            check_face_fluxes(&self.mesh, &self.walls, f)?;
        }
        self.fluxes = fluxes;
        self.cell_velocity = match &self.fluxes {
            Some(f) => cell_velocity(&self.mesh, f),
            None => vec![[0.0; 2]; self.mesh.len()],
        };
        Ok(())
    }

    /// Advances by `h` seconds in `n = ceil(h/Δt)` equal sub-steps (the same
    /// arithmetic for every caller, so FMU and native runs on the same
    /// communication grid are bit-identical). A sub-step that fails is halved,
    /// down to 1/1024 of its size, and grows back after accepted sub-steps
    /// (`step_to`); if the smallest fails too, the error carries the time reached,
    /// where the state is consistent.
    pub fn advance(&mut self, h: f64) -> Result<StepReport, StepError> {
        let mut report = StepReport {
            time: self.time,
            ..Default::default()
        };
        if !h.is_finite() || h < 0.0 {
            return Err(StepError::InvalidStep {
                h,
                reached: self.time,
            });
        }
        if h == 0.0 {
            return Ok(report);
        }
        let dt = self.numerics.dt;
        // 1e-9 slack: h = 2 dt computed in floating point must give 2 sub-steps.
        let n_real = ((h / dt) * (1.0 - 1e-9)).ceil().max(1.0);
        if n_real > MAX_SUBSTEPS_PER_ADVANCE as f64 {
            return Err(StepError::TooManySubsteps {
                h,
                dt,
                substeps: n_real,
                max: MAX_SUBSTEPS_PER_ADVANCE,
                reached: self.time,
            });
        }
        let n = n_real as u64;
        let sub = h / n as f64;
        let t0 = self.time;
        for k in 0..n {
            let target = if k + 1 == n {
                t0 + h
            } else {
                t0 + (k + 1) as f64 * sub
            };
            self.step_to(target, sub, &mut report)?;
        }
        report.time = self.time;
        Ok(report)
    }

    /// Reaches `target` with sub-steps of `sub`: a failed sub-step is halved (down
    /// to `sub`/1024, below which the step fails with the time reached), and after
    /// [`REGROW_AFTER`] accepted sub-steps a halved size doubles again.
    fn step_to(&mut self, target: f64, sub: f64, report: &mut StepReport) -> Result<(), StepError> {
        let mut size = sub;
        // Halvings not yet undone by regrowth.
        let mut depth = 0u32;
        let mut streak = 0;
        let (mut accepted, mut failed) = (0, 0);
        let mut smallest = sub;
        let mut last_failure = String::new();
        while accepted + failed < MAX_ATTEMPTS {
            let remaining = target - self.time;
            if remaining <= 0.0 {
                return Ok(());
            }
            let last = size >= remaining * (1.0 - 1e-12);
            let d = if last { remaining } else { size };
            smallest = smallest.min(d);
            match self.substep(d) {
                Ok(iterations) => {
                    accepted += 1;
                    report.substeps += 1;
                    report.newton_iterations += iterations;
                    self.time = if last { target } else { self.time + d };
                    streak += 1;
                    if depth > 0 && streak >= REGROW_AFTER {
                        depth -= 1;
                        size = (2.0 * size).min(sub);
                        streak = 0;
                    }
                }
                Err(reason) => {
                    failed += 1;
                    report.halvings += 1;
                    depth += 1;
                    streak = 0;
                    if depth > MAX_HALVINGS {
                        return Err(StepError::NotConverged {
                            reached: self.time,
                            substep: d,
                            reason,
                        });
                    }
                    size = d * 0.5;
                    last_failure = reason;
                }
            }
        }
        Err(StepError::SubstepCap {
            reached: self.time,
            target,
            nominal: sub,
            accepted,
            failed,
            cap: MAX_ATTEMPTS,
            smallest,
            reason: last_failure,
        })
    }

    /// Runs to `time.end` (or until fully solid when `time.stop_when_solid`) with
    /// communication steps `h`, calling `observe` after each. The last step is
    /// shortened to land on `time.end`.
    pub fn run_to_end(
        &mut self,
        h: f64,
        mut observe: impl FnMut(&CastingSimulation),
    ) -> Result<StepReport, StepError> {
        let end = self.config.time.end;
        let mut total = StepReport {
            time: self.time,
            ..Default::default()
        };
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::InvalidStep {
                h,
                reached: self.time,
            });
        }
        let steps = ((end - self.time) / h).ceil().max(0.0) as u64;
        let t0 = self.time;
        for k in 0..steps {
            if self.config.time.stop_when_solid && self.solidification_end_time >= 0.0 {
                break;
            }
            let target = (t0 + (k + 1) as f64 * h).min(end);
            let r = self.advance(target - self.time)?;
            total.substeps += r.substeps;
            total.newton_iterations += r.newton_iterations;
            total.halvings += r.halvings;
            observe(self);
        }
        total.time = self.time;
        Ok(total)
    }
}
