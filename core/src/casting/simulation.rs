//! The casting thermal solver: energy (2.3) with u = 0,
//! `∂H/∂t = ∇·(κ̄ ∇T)`, H the volumetric enthalpy of [`EnthalpyTable`].
//!
//! # Why finite volumes rather than FEM
//! Cell-centred finite volumes on the structured (graded) mesh give one flux per
//! face, used with opposite signs by its two cells: the discrete heat content
//! `Σ V H` can only change through the boundary faces, whatever the mesh grading,
//! the phase-dependent κ̄ (harmonic means at faces) or the plateau of a pure metal or
//! eutectic. With the final conservative update below the energy balance
//! `ΔH_total = ∫ boundary heat in` holds to round-off, independently of the Newton
//! tolerance, which is what the 0.1 % energy check needs. Bilinear FEM would need a
//! lumped (diagonal) enthalpy mass matrix to stay monotone through the latent-heat
//! jump, its "nodal fluxes" are reaction forces rather than face fluxes, and its
//! extra accuracy on smooth fields buys nothing at a front that is a jump in H. On a
//! rectangle the FV five-point stencil is also exactly the lumped-mass Q1 scheme
//! on the dual mesh, at lower cost.
//!
//! # Time integration
//! Backward Euler in the enthalpy form, per sub-step Δt and cell i of volume V_i:
//! `R_i(H) = V_i (H_i − H_i^n)/Δt − Σ_f G_f (T_j − T_i) − Σ_b G_b (T_b − T_i) = 0`,
//! `T_i = T(H_i)` from the table (exact inverse; dT/dH = 0 on a plateau). Newton on
//! H with the Jacobian `V/Δt + A·diag(dT/dH)` (never singular: V/Δt > 0), a
//! backtracking line search on the scaled residual, convergence when the largest
//! cell residual is below `tolerance` kelvin (`|R_i| Δt / (V_i ρc_min)`). The face
//! conductances use κ̄ of the start of the sub-step (lagged coefficients: the scheme
//! stays first order in time and conservative). After convergence the enthalpy is
//! set by the explicit conservative update `H^{n+1} = H^n + Δt/V · F(T*)` with the
//! converged temperatures T*, and the boundary heat is recorded from the same
//! fluxes: the balance is exact, and the correction is the Newton residual
//! (≤ tolerance).
//!
//! # Outputs per cell
//! * cooling rate `Ṫ = −(T^{n+1} − T^n)/Δt` of the last sub-step (K/s);
//! * thermal gradient `G = |∇T|` from flux-continuous face temperatures (K/m);
//! * local solidification time `t_f`: from the moment H drops below the liquidus
//!   enthalpy to the moment it reaches the fully-solid enthalpy (end of the
//!   eutectic plateau), both crossing times interpolated linearly in H inside the
//!   sub-step (s; −1 until the cell is solid);
//! * Niyama criterion `Ny = G/√Ṫ`, evaluated once, in the sub-step in which the
//!   cell passes the threshold temperature `T_sol + 0.1 (T_liq − T_sol)` (the
//!   usual choice: near the end of solidification, where feeding stops; T_sol is
//!   the end-of-solidification temperature). Units K^0.5 s^0.5 m^-1; the foundry's
//!   (°C·s)^0.5/mm is 1e-3 of it ([`NIYAMA_SI_PER_FOUNDRY_UNIT`]), so the classic
//!   critical value ≈ 1 (°C·s)^0.5/mm is 1000 in SI. −1 until evaluated. For a pure
//!   metal the threshold is the end of the plateau.
//!
//! # Advection (2.3)
//! With a liquid flow the cells exchange heat through the volumetric face fluxes
//! F_f ([`FaceFluxes`], the superficial velocity integrated over the face):
//! `ρl cl ∫ u·∇T dV ≈ ρl cl Σ_{inflow f} |F_f| (T_P − T_up,f)`, first-order upwind in
//! the non-conservative form of (2.3). Implicit (inside the Newton residual and
//! Jacobian), so the time step is not bound by a Courant number, and monotone: the
//! system stays an M-matrix at any cell Péclet number. An inflow through an open
//! wall brings melt at the wall temperature for a `fixed` wall and at the cell's own
//! temperature otherwise (a riser at the temperature of the melt it feeds). The heat
//! this term moves into the casting is recorded from the same fluxes
//! (`advected_heat_in`), so the energy balance `ΔH = Q_walls + Q_advected` still
//! holds to round-off.
//!
//! Boundary faces: insulated (G_b = 0); fixed temperature, `G_b = A_f / (Δ/2κ_P)`;
//! heat-transfer coefficient h to an ambient, `G_b = A_f / (1/h + Δ/2κ_P)`
//! (half-cell resistance in series with the film).

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::casting::config::{CastingConfig, Numerics, WallConfig, WallKind};
use crate::casting::solidification::{Alloy, EnthalpyTable, State};
use crate::config::ConfigError;
use crate::numerics::linalg::JacobianSolver;
use crate::numerics::mesh::{FaceFluxes, Mesh};

mod melt;
use melt::Melt;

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
/// Fraction of the diagonal-dominance bound up to which a negative dT/dH enters
/// the energy Jacobian (`solve_energy`).
const NEGATIVE_SLOPE_MARGIN: f64 = 0.9;
/// Backtracking steps of the line search.
const LINE_SEARCH_STEPS: usize = 6;
/// Smallest cooling rate used in the Niyama criterion (K/s), avoids 1/0.
const MIN_COOLING_RATE: f64 = 1e-9;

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

/// Point values at the probe (bilinear interpolation of cell values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    /// Temperature (K).
    pub temperature: f64,
    /// Liquid fraction g_l (–).
    pub liquid_fraction: f64,
    /// Local cooling rate −∂T/∂t over the last sub-step (K/s).
    pub cooling_rate: f64,
    /// Thermal gradient |∇T| (K/m).
    pub gradient: f64,
    /// Local solidification time, liquidus → end of solidification (s); −1 until known.
    pub solidification_time: f64,
    /// Niyama criterion G/√Ṫ (K^0.5 s^0.5 m^-1); −1 until evaluated.
    pub niyama: f64,
    /// Superficial liquid velocity u = g_l v_l (m/s); zero without flow.
    pub velocity: [f64; 2],
    /// Pressure (Pa): the flow's pressure, or without flow the metallostatic
    /// `p_top + ρl g (y_top − y)`.
    pub pressure: f64,
}

/// Casting-wide results. Energies are per metre of depth (2D): J/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Totals {
    /// Time (s).
    pub time: f64,
    /// Total enthalpy Σ V H (J/m).
    pub enthalpy: f64,
    /// Enthalpy at t = 0 (J/m).
    pub initial_enthalpy: f64,
    /// Heat that entered through the walls since t = 0 (J/m; negative when cooling).
    pub boundary_heat_in: f64,
    /// Heat carried in by the liquid flow since t = 0, the upwind advection term of
    /// (2.3) summed over the casting (J/m).
    pub advected_heat_in: f64,
    /// Energy balance error `(ΔH − Q_in) / max(|Q_in|, |ΔH|)` with
    /// `Q_in = boundary_heat_in + advected_heat_in` (–).
    pub energy_balance_error: f64,
    /// Volume fraction of solid (–).
    pub solid_fraction: f64,
    /// True when every cell is fully solid.
    pub fully_solid: bool,
    /// Smallest Niyama value among evaluated cells (K^0.5 s^0.5 m^-1); −1 if none.
    pub min_niyama: f64,
    /// Time when the last cell finished solidifying (s); −1 until then.
    pub solidification_end_time: f64,
    /// Lowest and highest temperatures (K).
    pub min_temperature: f64,
    /// Highest temperature (K).
    pub max_temperature: f64,
}

/// Borrowed per-cell fields (cell `j*nx + i`, see [`Mesh`]) for VTK/PNG output.
#[derive(Debug, Clone, Copy)]
pub struct Fields<'a> {
    /// Temperature (K).
    pub temperature: &'a [f64],
    /// Liquid fraction (–).
    pub liquid_fraction: &'a [f64],
    /// Cooling rate −∂T/∂t (K/s).
    pub cooling_rate: &'a [f64],
    /// Thermal gradient |∇T| (K/m).
    pub gradient: &'a [f64],
    /// Local solidification time (s), −1 until the cell is solid.
    pub solidification_time: &'a [f64],
    /// Niyama G/√Ṫ (K^0.5 s^0.5 m^-1), −1 until evaluated.
    pub niyama: &'a [f64],
}

/// A converged energy step before it is accepted.
struct EnergySolution {
    /// Enthalpy after the conservative update (J/m³).
    enthalpy: Vec<f64>,
    /// Heat flow in through the walls (W/m).
    boundary_heat: f64,
    /// Heat flow carried in by the liquid (W/m).
    advected_heat: f64,
    /// Newton iterations.
    iterations: usize,
    /// Accepted at the relaxed residual (see `solve_energy`).
    relaxed: bool,
}

/// Largest energy residual accepted, in units of the tolerance, when the closure of
/// transported solutes stalls Newton (see `solve_energy`).
const RELAXED_FACTOR: f64 = 10.0;

/// Solver scratch: never serialised, rebuilt lazily (same pattern ⇒ same
/// symbolic factorisation ⇒ bit-identical continuation). Cloning drops it.
#[derive(Default)]
struct Scratch(Option<Box<JacobianSolver>>);

impl Clone for Scratch {
    fn clone(&self) -> Self {
        Scratch(None)
    }
}

impl std::fmt::Debug for Scratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Scratch(built)"
        } else {
            "Scratch(empty)"
        })
    }
}

/// One boundary condition resolved for the solver.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
struct Wall {
    kind: WallKind,
    /// Wall or ambient temperature (K).
    temperature: f64,
    /// h (W/(m² K)).
    htc: f64,
    /// An opening of the flow (stress-free, feeds shrinkage).
    open: bool,
}

impl From<&WallConfig> for Wall {
    fn from(w: &WallConfig) -> Self {
        match w.kind {
            WallKind::Fixed => Wall {
                kind: w.kind,
                temperature: w.temperature,
                htc: 0.0,
                open: w.open,
            },
            _ => Wall {
                kind: w.kind,
                temperature: w.ambient,
                htc: w.htc,
                open: w.open,
            },
        }
    }
}

impl Wall {
    /// Conductance of a boundary face (W/(m K) per metre of depth): area `a` (m),
    /// centre-to-wall distance `d` (m), cell conductivity `k` (W/(m K)).
    fn conductance(&self, a: f64, d: f64, k: f64) -> f64 {
        match self.kind {
            WallKind::Insulated => 0.0,
            WallKind::Fixed => a * k / d,
            WallKind::Convective => {
                if self.htc <= 0.0 {
                    0.0
                } else {
                    a / (1.0 / self.htc + d / k)
                }
            }
        }
    }
}

/// Face and boundary conductances of one sub-step (lagged κ̄).
#[derive(Debug, Clone, Default)]
struct Conductances {
    /// x faces between (i, j) and (i+1, j): index j*(nx-1) + i.
    gx: Vec<f64>,
    /// y faces between (i, j) and (i, j+1): index j*nx + i.
    gy: Vec<f64>,
    /// Σ of all conductances of each cell, including boundary faces.
    sum: Vec<f64>,
    /// Σ_b G_b T_b of each cell (W/m).
    source: Vec<f64>,
    /// Σ_b G_b of each cell (boundary part only).
    boundary: Vec<f64>,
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

/// Neighbour directions of the advection coefficients.
const WEST: usize = 0;
const EAST: usize = 1;
const SOUTH: usize = 2;
const NORTH: usize = 3;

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

    /// Borrowed per-cell fields.
    pub fn fields(&self) -> Fields<'_> {
        Fields {
            temperature: &self.temperature,
            liquid_fraction: &self.liquid_fraction,
            cooling_rate: &self.cooling_rate,
            gradient: &self.gradient,
            solidification_time: &self.solidification_time,
            niyama: &self.niyama,
        }
    }

    /// Values at the configured probe point.
    pub fn probe(&self) -> Probe {
        self.probe_at(self.config.probe.x, self.config.probe.y)
    }

    /// Values at any point (m), bilinear among cell centres (constant within half
    /// a cell of a wall). Not-yet-known quantities (−1) are returned as −1 unless
    /// all four neighbouring cells know them.
    pub fn probe_at(&self, x: f64, y: f64) -> Probe {
        let w = self.mesh.bilinear(x, y);
        let lerp = |f: &[f64]| w.iter().map(|&(c, a)| a * f[c]).sum::<f64>();
        let known = |f: &[f64]| {
            if w.iter().all(|&(c, a)| a == 0.0 || f[c] >= 0.0) {
                lerp(f)
            } else {
                -1.0
            }
        };
        let lerp2 = |c: usize| {
            w.iter()
                .map(|&(k, a)| a * self.cell_velocity[k][c])
                .sum::<f64>()
        };
        Probe {
            velocity: [lerp2(0), lerp2(1)],
            pressure: lerp(&self.pressure),
            temperature: lerp(&self.temperature),
            liquid_fraction: lerp(&self.liquid_fraction),
            cooling_rate: lerp(&self.cooling_rate),
            gradient: lerp(&self.gradient),
            solidification_time: known(&self.solidification_time),
            niyama: known(&self.niyama),
        }
    }

    /// Sample points of the window: `(x, y)` for `j in 0..ny`, `i in 0..nx`,
    /// row-major with i (x) fastest: index `j * nx + i`. Points span the rectangle
    /// edges inclusively (a single point sits at the centre).
    pub fn window_points(&self) -> Vec<(f64, f64)> {
        let w = &self.config.window;
        let (nx, ny) = (w.nx.max(1) as usize, w.ny.max(1) as usize);
        let coord = |o: f64, len: f64, k: usize, n: usize| {
            if n == 1 {
                o + 0.5 * len
            } else {
                o + len * k as f64 / (n - 1) as f64
            }
        };
        let mut p = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                p.push((coord(w.x0, w.width, i, nx), coord(w.y0, w.height, j, ny)));
            }
        }
        p
    }

    /// Temperature (K) at the window points, order of [`Self::window_points`].
    pub fn window_temperature(&self) -> Vec<f64> {
        self.window_points()
            .into_iter()
            .map(|(x, y)| self.probe_at(x, y).temperature)
            .collect()
    }

    /// Liquid fraction at the window points, order of [`Self::window_points`].
    pub fn window_liquid_fraction(&self) -> Vec<f64> {
        self.window_points()
            .into_iter()
            .map(|(x, y)| self.probe_at(x, y).liquid_fraction)
            .collect()
    }

    /// Σ V H (J/m), Neumaier-compensated so that the energy balance of a few
    /// small steps is not drowned in the round-off of a large total.
    fn total_enthalpy(&self) -> f64 {
        self.mesh.integrate(&self.enthalpy)
    }

    /// Casting-wide totals.
    pub fn totals(&self) -> Totals {
        let m = &self.mesh;
        let (mut solid, mut vol) = (0.0, 0.0);
        for j in 0..m.ny {
            for i in 0..m.nx {
                let v = m.volume(i, j);
                solid += v * (1.0 - self.liquid_fraction[m.index(i, j)]);
                vol += v;
            }
        }
        let enthalpy = self.total_enthalpy();
        let dh = enthalpy - self.initial_enthalpy;
        let q_in = self.boundary_heat_in + self.advected_heat_in;
        let scale = dh.abs().max(q_in.abs());
        let min_niyama = self
            .niyama
            .iter()
            .copied()
            .filter(|&v| v >= 0.0)
            .fold(f64::INFINITY, f64::min);
        Totals {
            time: self.time,
            enthalpy,
            initial_enthalpy: self.initial_enthalpy,
            boundary_heat_in: self.boundary_heat_in,
            advected_heat_in: self.advected_heat_in,
            energy_balance_error: if scale > 0.0 {
                (dh - q_in) / scale
            } else {
                0.0
            },
            solid_fraction: solid / vol,
            fully_solid: self.solidification_end_time >= 0.0,
            min_niyama: if min_niyama.is_finite() {
                min_niyama
            } else {
                -1.0
            },
            solidification_end_time: self.solidification_end_time,
            min_temperature: self
                .temperature
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min),
            max_temperature: self
                .temperature
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
        }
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

    /// Names of the transported-solute closure's solutes ("Si", "Mg", "H"), empty
    /// without solutes.
    pub fn solute_names(&self) -> Vec<String> {
        self.melt
            .as_deref()
            .and_then(Melt::solutes)
            .map(|s| {
                s.closure
                    .solutes()
                    .iter()
                    .map(|sp| sp.name.clone())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Macrosegregation C̄ − C0 of solute `name` per cell (mass fraction), `None`
    /// when that solute is not in the model.
    pub fn segregation(&self, name: &str) -> Option<Vec<f64>> {
        let sol = self.melt.as_deref().and_then(Melt::solutes)?;
        let j = sol.closure.index_of(name)?;
        Some(sol.field.segregation_field(&sol.closure, j))
    }

    /// Lowest and highest macrosegregation C̄ − C0 of solute `name` over the cells
    /// (mass fraction), `None` when that solute is not in the model.
    pub fn segregation_range(&self, name: &str) -> Option<(f64, f64)> {
        let seg = self.segregation(name)?;
        Some(
            seg.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                    (l.min(v), h.max(v))
                }),
        )
    }

    /// Liquid concentration of solute `name` per cell (mass fraction).
    pub fn liquid_concentration(&self, name: &str) -> Option<&[f64]> {
        let sol = self.melt.as_deref().and_then(Melt::solutes)?;
        let j = sol.closure.index_of(name)?;
        Some(sol.field.liquid_concentration(j))
    }

    /// Total mass of solute `name` in the casting, Σ V ρ̄C̄ (kg per metre of depth).
    pub fn solute_mass(&self, name: &str) -> Option<f64> {
        let sol = self.melt.as_deref().and_then(Melt::solutes)?;
        let j = sol.closure.index_of(name)?;
        Some(sol.field.total_mass(j, &self.mesh))
    }

    /// Mass of solute `name` that entered through open walls since t = 0 (kg per
    /// metre of depth): with it, `solute_mass(t) − solute_mass(0)` closes.
    pub fn solute_boundary_inflow(&self, name: &str) -> Option<f64> {
        let sol = self.melt.as_deref().and_then(Melt::solutes)?;
        Some(sol.boundary_mass(sol.closure.index_of(name)?))
    }

    /// Segregation of solute `name` at a point (mass fraction; bilinear among cell
    /// centres), 0 when the solute is not transported (no macrosegregation).
    pub fn segregation_at(&self, name: &str, x: f64, y: f64) -> f64 {
        self.interpolate(self.segregation(name).as_deref(), x, y)
    }

    /// True when the scene models the hydrogen pores (`physics.porosity`).
    pub fn has_porosity(&self) -> bool {
        self.melt.as_deref().and_then(Melt::pores).is_some()
    }

    /// Pore volume fraction f = N V_P per cell (–), `None` without porosity.
    pub fn porosity(&self) -> Option<Vec<f64>> {
        Some(self.melt.as_deref()?.pores()?.field.porosity())
    }

    /// Mean pore diameter per cell (m; 0 where no pore originated), `None` without
    /// porosity.
    pub fn pore_diameter(&self) -> Option<Vec<f64>> {
        Some(self.melt.as_deref()?.pores()?.field.diameter())
    }

    /// Liquid fraction at which each cell's pores originated (−1: none yet).
    pub fn pore_origin_fraction(&self) -> Option<&[f64]> {
        Some(self.melt.as_deref()?.pores()?.field.origin_fraction())
    }

    /// Pores per m³ per cell.
    pub fn pore_count(&self) -> Option<&[f64]> {
        Some(self.melt.as_deref()?.pores()?.field.count())
    }

    /// Free inclusions per m³ per cell (not yet pores), `None` without porosity.
    pub fn inclusion_density(&self) -> Option<Vec<f64>> {
        let melt = self.melt.as_deref()?;
        let (pores, sol) = (melt.pores()?, melt.solutes()?);
        Some(
            (0..self.mesh.len())
                .map(|k| pores.inclusions_in(sol, k))
                .collect(),
        )
    }

    /// The casting's porosity (2.11), f_P = (1/V) ∫ N V_P dx (–); 0 without porosity.
    pub fn mean_porosity(&self) -> f64 {
        self.porosity().map_or(0.0, |f| {
            self.mesh.integrate(&f) / (self.mesh.width() * self.mesh.height())
        })
    }

    /// Hydrogen held in the pores (kg per metre of depth); 0 without porosity.
    pub fn pore_hydrogen_mass(&self) -> f64 {
        self.melt
            .as_deref()
            .and_then(Melt::pores)
            .map_or(0.0, |p| self.mesh.integrate(&p.field.hydrogen()))
    }

    /// Pore volume fraction at a point (bilinear among cell centres); 0 without
    /// porosity.
    pub fn porosity_at(&self, x: f64, y: f64) -> f64 {
        self.interpolate(self.porosity().as_deref(), x, y)
    }

    /// Mean pore diameter at a point (m): that of the cell containing it — a mean
    /// size does not interpolate between a cell with pores and one without (the
    /// bilinear value would read below d0); 0 where no pore originated or without
    /// porosity.
    pub fn pore_diameter_at(&self, x: f64, y: f64) -> f64 {
        self.pore_diameter()
            .map_or(0.0, |d| d[self.mesh.cell_at(x, y)])
    }

    /// A cell field at a point, bilinear among cell centres; 0 for `None`.
    fn interpolate(&self, field: Option<&[f64]>, x: f64, y: f64) -> f64 {
        field.map_or(0.0, |f| {
            self.mesh
                .bilinear(x, y)
                .iter()
                .map(|&(c, a)| a * f[c])
                .sum()
        })
    }

    /// Adds `density` pore origins per m³ (an opened bifilm, DESIGN.md "Exchanging
    /// fields") in the cell containing (x, y); they originate like inclusions when
    /// (2.5b) holds there. Errors name what is wrong: porosity off, a point outside
    /// the casting, a negative or non-finite density.
    pub fn add_pore_origins(
        &mut self,
        x: f64,
        y: f64,
        density: f64,
    ) -> Result<(), crate::casting::porosity::PoreError> {
        use crate::casting::porosity::PoreError;
        if !(density.is_finite() && density >= 0.0) {
            return Err(PoreError::InvalidParameter {
                parameter: "pore origin density",
                value: density,
                allowed: "finite and >= 0 (1/m³)".into(),
            });
        }
        let (w, h) = (self.config.domain.width, self.config.domain.height);
        for (parameter, v, max) in [("pore origin x", x, w), ("pore origin y", y, h)] {
            if !(v.is_finite() && (0.0..=max).contains(&v)) {
                return Err(PoreError::InvalidParameter {
                    parameter,
                    value: v,
                    allowed: format!("inside the casting, [0, {max}] m"),
                });
            }
        }
        let cell = self.mesh.cell_at(x, y);
        let pores = self.melt.as_deref_mut().and_then(Melt::pores_mut).ok_or(
            PoreError::InvalidParameter {
                parameter: "physics.porosity",
                value: 0.0,
                allowed: "true to add pore origins".into(),
            },
        )?;
        pores.field.add_origins(cell, density);
        Ok(())
    }

    /// Coupled sub-steps accepted at a relaxed criterion: a two-branch coupling cycle
    /// (`thermal/coupled.rs`) or an energy residual within 10 × tolerance at a kink of
    /// the solute closure; 0 without flow or solutes.
    pub fn coupling_cycles(&self) -> u64 {
        self.melt.as_deref().map_or(0, Melt::cycling_steps)
    }

    /// Coupling iterations of the last accepted sub-step (0 without flow or solutes).
    pub fn coupling_iterations(&self) -> usize {
        self.melt.as_deref().map_or(0, Melt::last_iterations)
    }

    /// (fed, unfed) shrinkage volumes since t = 0 (m² per metre of depth): melt that
    /// entered through the open top, and the shrinkage of liquid pockets cut off from
    /// it (the porosity model's input). Zero without flow.
    pub fn feeding(&self) -> (f64, f64) {
        self.melt.as_deref().map_or((0.0, 0.0), Melt::feeding)
    }

    /// The mushy-zone flow's last step report, if the flow is modelled.
    pub fn flow_report(&self) -> Option<crate::casting::mushy_flow::FlowReport> {
        self.melt.as_deref()?.flow()?.last_report().copied()
    }

    /// Cell-centre superficial velocity (m/s), cell order of [`Mesh`].
    pub fn cell_velocity(&self) -> &[[f64; 2]] {
        &self.cell_velocity
    }

    /// Cell pressure (Pa).
    pub fn pressure(&self) -> &[f64] {
        &self.pressure
    }

    /// Superficial velocity (m/s) at the window points, order of
    /// [`Self::window_points`].
    pub fn window_velocity(&self) -> Vec<[f64; 2]> {
        self.window_points()
            .into_iter()
            .map(|(x, y)| self.probe_at(x, y).velocity)
            .collect()
    }

    /// Largest cell-centre speed |u| (m/s).
    pub fn max_speed(&self) -> f64 {
        self.cell_velocity
            .iter()
            .map(|v| v[0].hypot(v[1]))
            .fold(0.0, f64::max)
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

    /// Face and boundary conductances from the current κ̄ (lagged).
    fn conductances(&self) -> Conductances {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let kappa: Vec<f64> = self
            .liquid_fraction
            .iter()
            .map(|&g| self.alloy.conductivity(g))
            .collect();
        let mut c = Conductances {
            gx: vec![0.0; (nx - 1) * ny],
            gy: vec![0.0; nx * (ny - 1)],
            sum: vec![0.0; nx * ny],
            source: vec![0.0; nx * ny],
            boundary: vec![0.0; nx * ny],
        };
        // Interior faces: harmonic mean, resistance d_P/κ_P + d_N/κ_N.
        for j in 0..ny {
            for i in 0..nx.saturating_sub(1) {
                let (p, e) = (m.index(i, j), m.index(i + 1, j));
                let g = m.dy[j] / (0.5 * m.dx[i] / kappa[p] + 0.5 * m.dx[i + 1] / kappa[e]);
                c.gx[j * (nx - 1) + i] = g;
                c.sum[p] += g;
                c.sum[e] += g;
            }
        }
        for j in 0..ny.saturating_sub(1) {
            for i in 0..nx {
                let (p, nn) = (m.index(i, j), m.index(i, j + 1));
                let g = m.dx[i] / (0.5 * m.dy[j] / kappa[p] + 0.5 * m.dy[j + 1] / kappa[nn]);
                c.gy[j * nx + i] = g;
                c.sum[p] += g;
                c.sum[nn] += g;
            }
        }
        let mut add_wall = |p: usize, wall: &Wall, a: f64, d: f64| {
            let g = wall.conductance(a, d, kappa[p]);
            c.sum[p] += g;
            c.boundary[p] += g;
            c.source[p] += g * wall.temperature;
        };
        for j in 0..ny {
            add_wall(m.index(0, j), &self.walls[LEFT], m.dy[j], 0.5 * m.dx[0]);
            add_wall(
                m.index(nx - 1, j),
                &self.walls[RIGHT],
                m.dy[j],
                0.5 * m.dx[nx - 1],
            );
        }
        for i in 0..nx {
            add_wall(m.index(i, 0), &self.walls[BOTTOM], m.dx[i], 0.5 * m.dy[0]);
            add_wall(
                m.index(i, ny - 1),
                &self.walls[TOP],
                m.dx[i],
                0.5 * m.dy[ny - 1],
            );
        }
        c
    }

    /// Net heat flow into each cell (W/m): Σ_f G_f (T_j − T_i) + Σ_b G_b (T_b − T_i).
    fn heat_flow(&self, c: &Conductances, t: &[f64], out: &mut [f64]) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        for k in 0..nx * ny {
            out[k] = c.source[k] - c.boundary[k] * t[k];
        }
        for j in 0..ny {
            for i in 0..nx.saturating_sub(1) {
                let (p, e) = (m.index(i, j), m.index(i + 1, j));
                let q = c.gx[j * (nx - 1) + i] * (t[e] - t[p]);
                out[p] += q;
                out[e] -= q;
            }
        }
        for j in 0..ny.saturating_sub(1) {
            for i in 0..nx {
                let (p, nn) = (m.index(i, j), m.index(i, j + 1));
                let q = c.gy[j * nx + i] * (t[nn] - t[p]);
                out[p] += q;
                out[nn] -= q;
            }
        }
    }

    /// Scaled residual (K) of the backward Euler system at enthalpy `h`; fills
    /// `t`, `dtdh`, `res` (W/m) and returns (max |r|, Σ r²).
    #[allow(clippy::too_many_arguments)]
    fn residual(
        &self,
        c: &Conductances,
        dt: f64,
        h: &[f64],
        t: &mut [f64],
        dtdh: &mut [f64],
        flow: &mut [f64],
        res: &mut [f64],
    ) -> Result<(f64, f64), String> {
        for k in 0..h.len() {
            let s = self.cell_state(k, h[k])?;
            t[k] = s.temperature;
            dtdh[k] = s.dt_dh;
        }
        self.heat_flow(c, t, flow);
        if let Some(f) = &self.fluxes {
            self.advective_heat(f, t, flow);
        }
        let m = &self.mesh;
        let (mut max, mut sq) = (0.0f64, 0.0);
        for j in 0..m.ny {
            for i in 0..m.nx {
                let k = m.index(i, j);
                let v = m.volume(i, j);
                res[k] = v * (h[k] - self.enthalpy[k]) / dt - flow[k];
                let r = res[k] * dt / (v * self.rho_c_min);
                max = max.max(r.abs());
                sq += r * r;
            }
        }
        if !sq.is_finite() {
            return Ok((f64::INFINITY, f64::INFINITY));
        }
        Ok((max, sq))
    }

    /// One backward Euler sub-step of `dt` s. On success the state is advanced
    /// (except `time`) and the Newton iteration count returned; on failure the
    /// state is untouched.
    fn substep(&mut self, dt: f64) -> Result<usize, String> {
        if self.melt.is_some() {
            return self.coupled_substep(dt);
        }
        let e = self.solve_energy(dt)?;
        self.advected_heat_in += dt * e.advected_heat;
        self.accept(e.enthalpy, dt, dt * e.boundary_heat, None);
        Ok(e.iterations)
    }

    /// Newton solve of the backward Euler energy step of `dt` s with the current
    /// face fluxes and cell closure, and the conservative update. Changes nothing
    /// but the solver scratch.
    fn solve_energy(&mut self, dt: f64) -> Result<EnergySolution, String> {
        let n = self.mesh.len();
        let (nx, ny) = (self.mesh.nx, self.mesh.ny);
        let c = self.conductances();
        // The fluxes are fixed within a sub-step: the advection part of the
        // Jacobian is computed once.
        let adv = self.fluxes.as_ref().map(|f| self.advection_coefficients(f));
        // The band LU needs a column diagonally dominant Jacobian. Column k's sum is
        // V/Δt + (G_b + A_in − A_out) dT/dH_k with 0 ≤ dT/dH ≤ 1/ρc_min; the upwind
        // advection can make A_in < A_out (a cell passing on an open wall's inflow),
        // so the pivoting LU is used when that could break the dominance.
        let pivoting = adv.as_ref().is_some_and(|(a_in, a_out)| {
            (0..n).any(|k| {
                let (i, j) = (k % nx, k / nx);
                let out: f64 = a_out[4 * k..4 * k + 4].iter().sum();
                let margin = (c.boundary[k] + a_in[k] - out).min(0.0) / self.rho_c_min;
                self.mesh.volume(i, j) / dt + margin < 0.0
            })
        });
        if self
            .scratch
            .0
            .as_ref()
            .is_none_or(|lu| pivoting != lu.is_pivoting())
        {
            let lu = if pivoting {
                JacobianSolver::with_pivoting(nx, ny)
            } else {
                JacobianSolver::new(nx, ny)
            }
            .map_err(|e| e.to_string())?;
            self.scratch.0 = Some(Box::new(lu));
        }
        let tol = self.numerics.tolerance;
        let max_it = self.numerics.max_iterations;
        // Predictor: the last sub-step's rate ∂H/∂t extrapolated (a starting guess
        // only; the converged solution does not depend on it beyond the tolerance).
        let mut h: Vec<f64> = self
            .enthalpy
            .iter()
            .zip(&self.enthalpy_rate)
            .map(|(h, r)| h + dt * r)
            .collect();
        let mut t = vec![0.0; n];
        let mut dtdh = vec![0.0; n];
        let mut flow = vec![0.0; n];
        let mut res = vec![0.0; n];
        let mut trial = vec![0.0; n];
        let mut delta = vec![0.0; n];
        // The previous Newton iterate: secant slopes where T(H) decreases (below).
        let transported = self.melt.as_deref().and_then(Melt::solutes).is_some();
        let mut h_prev = vec![0.0; n];
        let mut t_prev = vec![0.0; n];
        let (mut max_r, mut sq) =
            self.residual(&c, dt, &h, &mut t, &mut dtdh, &mut flow, &mut res)?;
        let mut iterations = 0;
        let mut converged = max_r <= tol;
        let (a_in, a_out) = match &adv {
            Some((a_in, a_out)) => (Some(a_in), Some(a_out)),
            None => (None, None),
        };
        while !converged && iterations < max_it {
            iterations += 1;
            // The scratch was built above and is only dropped by clone/deserialize.
            let Some(lu) = self.scratch.0.as_deref_mut() else {
                return Err("solver scratch missing".into());
            };
            // J_ik = ∂R_i/∂H_k = V_i/Δt δ_ik + (S_i δ_ik − G_ik) dT/dH_k, plus the
            // upwind advection ρl cl (A_in,i δ_ik − F_{k→i}) dT/dH_k.
            // Advective coupling of column k into its neighbour in direction `dir`.
            let out_to = |k: usize, dir: usize| a_out.map_or(0.0, |a| a[4 * k + dir]);
            lu.begin();
            for j in 0..ny {
                for i in 0..nx {
                    let k = self.mesh.index(i, j);
                    let inflow = a_in.map_or(0.0, |a| a[k]);
                    // A negative slope (below) only as far as column k stays
                    // diagonally dominant, which the band LU needs: the diagonal
                    // V/Δt − (sum + inflow)|d| must exceed the off-diagonal
                    // (sum − G_b + Σ_f F_out,f)|d|; with margin,
                    // |d| (2 sum + inflow + Σ_f F_out,f) ≤ NEGATIVE_SLOPE_MARGIN V/Δt.
                    let d = if dtdh[k] < 0.0 {
                        let out: f64 = (0..4).map(|dir| out_to(k, dir)).sum();
                        let bound = NEGATIVE_SLOPE_MARGIN * self.mesh.volume(i, j)
                            / (dt * (2.0 * c.sum[k] + inflow + out));
                        dtdh[k].max(-bound)
                    } else {
                        dtdh[k]
                    };
                    lu.set(k, k, self.mesh.volume(i, j) / dt + (c.sum[k] + inflow) * d);
                    if i > 0 {
                        lu.set(
                            k - 1,
                            k,
                            -(c.gx[j * (nx - 1) + i - 1] + out_to(k, WEST)) * d,
                        );
                    }
                    if i + 1 < nx {
                        lu.set(k + 1, k, -(c.gx[j * (nx - 1) + i] + out_to(k, EAST)) * d);
                    }
                    if j > 0 {
                        lu.set(k - nx, k, -(c.gy[(j - 1) * nx + i] + out_to(k, SOUTH)) * d);
                    }
                    if j + 1 < ny {
                        lu.set(k + nx, k, -(c.gy[j * nx + i] + out_to(k, NORTH)) * d);
                    }
                }
            }
            for k in 0..n {
                delta[k] = -res[k];
            }
            lu.factorize_and_solve(&mut delta)
                .map_err(|e| e.to_string())?;
            if delta.iter().any(|d| !d.is_finite()) {
                return Err("non-finite Newton update".into());
            }
            h_prev.copy_from_slice(&h);
            t_prev.copy_from_slice(&t);
            // Backtracking line search on Σ r².
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..LINE_SEARCH_STEPS {
                for k in 0..n {
                    trial[k] = h[k] + alpha * delta[k];
                }
                let (m2, s2) =
                    self.residual(&c, dt, &trial, &mut t, &mut dtdh, &mut flow, &mut res)?;
                if s2 < sq || m2 <= tol {
                    std::mem::swap(&mut h, &mut trial);
                    max_r = m2;
                    sq = s2;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                // No decrease: take the full step anyway (piecewise-linear kinks can
                // need it); the iteration cap bounds the cost.
                for k in 0..n {
                    h[k] += delta[k];
                }
                let (m2, s2) = self.residual(&c, dt, &h, &mut t, &mut dtdh, &mut flow, &mut res)?;
                max_r = m2;
                sq = s2;
            }
            if !sq.is_finite() {
                return Err("non-finite residual".into());
            }
            converged = max_r <= tol;
            // The closure reports dT/dH clamped at 0 (an M-matrix Jacobian), but
            // with transported solutes T(H) can decrease: a cell freezing the last
            // of a hypereutectic liquid at fixed solute contents (the lumped
            // eutectic-and-primary branch of crate::casting::solute) dilutes its Mg as the
            // denser solid forms, and its eutectic temperature rises. With the
            // slope taken as 0 Newton contracts only linearly there (measured on
            // the accurate plate: side-wall cells at g_l ≈ 0.01, factor 0.77 per
            // iteration, 30 iterations leaving 2e-4 K of a 1e-5 K tolerance). Such
            // cells use the secant slope of the last Newton step in the next
            // Jacobian, limited for the band LU (above). Only the Jacobian
            // changes: the converged solution is the same.
            for k in 0..n {
                let dh = h[k] - h_prev[k];
                if transported && dtdh[k] == 0.0 && dh != 0.0 {
                    dtdh[k] = ((t[k] - t_prev[k]) / dh).min(0.0);
                }
            }
        }
        // With transported solutes the closure's T(H) has kinks where a cell changes
        // branch (on/off the eutectic plateau), and Newton can stall just above the
        // tolerance; up to RELAXED_FACTOR × tolerance the step is accepted and counted
        // (the conservative update keeps the energy balance exact whatever the
        // residual; the residual is the temperature mismatch it leaves, in K).
        let relaxed = !converged
            && max_r <= RELAXED_FACTOR * tol
            && self.melt.as_deref().and_then(Melt::solutes).is_some();
        if !converged && !relaxed {
            return Err(format!(
                "no convergence in {max_it} Newton iterations (largest residual {max_r:.3e} K > tolerance {tol:e} K)"
            ));
        }
        // Conservative update with the converged temperatures: ΣV ΔH = Δt Σ_b Q_b
        // (+ the advected heat, recorded from the same fluxes).
        self.heat_flow(&c, &t, &mut flow);
        let mut q_adv = 0.0;
        if let Some(f) = &self.fluxes {
            let mut adv = vec![0.0; n];
            self.advective_heat(f, &t, &mut adv);
            for k in 0..n {
                flow[k] += adv[k];
                q_adv += adv[k];
            }
        }
        let m = &self.mesh;
        let mut new_h = vec![0.0; n];
        for j in 0..ny {
            for i in 0..nx {
                let k = m.index(i, j);
                new_h[k] = self.enthalpy[k] + dt * flow[k] / m.volume(i, j);
            }
        }
        let mut q_in = 0.0;
        for k in 0..n {
            q_in += c.source[k] - c.boundary[k] * t[k];
        }
        if new_h.iter().any(|v| !v.is_finite()) || !q_in.is_finite() || !q_adv.is_finite() {
            return Err("non-finite enthalpy".into());
        }
        Ok(EnergySolution {
            enthalpy: new_h,
            boundary_heat: q_in,
            advected_heat: q_adv,
            iterations,
            relaxed,
        })
    }

    /// Temperature, liquid fraction and dT/dH of cell `k` at enthalpy `h`: the
    /// alloy's table, or with transported solutes the cell's local-equilibrium
    /// closure at its current composition.
    fn cell_state(&self, k: usize, h: f64) -> Result<State, String> {
        match self.melt.as_deref().and_then(Melt::solutes) {
            Some(sol) => sol
                .closure
                .state(&sol.field, k, h)
                .map(|c| c.state())
                .map_err(|e| e.to_string()),
            None => Ok(self.table.state(h)),
        }
    }

    /// Installs the new enthalpy and updates the derived fields and histories;
    /// `states` are the cells' closure states at `new_h` when solutes are
    /// transported (else the table is used).
    fn accept(&mut self, new_h: Vec<f64>, dt: f64, heat_in: f64, states: Option<&[State]>) {
        let t_n = self.time;
        let (h_liq, h_sol, h_ny) = (
            self.table.liquid_enthalpy(),
            self.table.solid_enthalpy(),
            self.h_niyama,
        );
        // Liquidus and end-of-solidification enthalpies per cell: the table's, or
        // with transported solutes those of each cell's own composition.
        let levels: Option<Vec<(f64, f64)>> = self
            .melt
            .as_deref()
            .and_then(Melt::solutes)
            .filter(|_| states.is_some())
            .map(|sol| {
                (0..self.mesh.len())
                    .map(|k| sol.enthalpy_levels(k, self.temperature[k]))
                    .collect()
            });
        let old_h = std::mem::replace(&mut self.enthalpy, new_h);
        for k in 0..old_h.len() {
            self.enthalpy_rate[k] = (self.enthalpy[k] - old_h[k]) / dt;
            let s = match states {
                Some(st) => st[k],
                None => self.table.state(self.enthalpy[k]),
            };
            self.cooling_rate[k] = -(s.temperature - self.temperature[k]) / dt;
            self.temperature[k] = s.temperature;
            self.liquid_fraction[k] = s.liquid_fraction;
        }
        self.update_gradient();
        self.boundary_heat_in += heat_in;
        // Crossing time of an enthalpy level inside the sub-step (linear in H).
        let crossing = |h0: f64, h1: f64, level: f64| {
            let f = if h0 > h1 {
                ((h0 - level) / (h0 - h1)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            t_n + f * dt
        };
        let mut all_solid = true;
        for k in 0..old_h.len() {
            let (h0, h1) = (old_h[k], self.enthalpy[k]);
            let (h_liq, h_sol) = levels.as_ref().map_or((h_liq, h_sol), |l| l[k]);
            let h1 = if levels.is_some() && self.liquid_fraction[k] <= 0.0 {
                h1.min(h_sol) // fully solid by the closure: the level is reached
            } else {
                h1
            };
            if self.t_liquidus[k] < 0.0 && h1 < h_liq {
                self.t_liquidus[k] = crossing(h0, h1, h_liq);
            }
            if self.niyama[k] < 0.0 && h1 <= h_ny {
                // Niyama G/√Ṫ at the threshold T_sol + 0.1 (T_liq − T_sol).
                self.niyama[k] =
                    self.gradient[k] / self.cooling_rate[k].max(MIN_COOLING_RATE).sqrt();
            }
            if self.t_solid[k] < 0.0 && h1 <= h_sol {
                self.t_solid[k] = crossing(h0, h1, h_sol);
                self.solidification_time[k] = self.t_solid[k] - self.t_liquidus[k].max(0.0);
            }
            all_solid &= self.t_solid[k] >= 0.0;
        }
        if all_solid && self.solidification_end_time < 0.0 {
            self.solidification_end_time = self.t_solid.iter().copied().fold(0.0, f64::max);
        }
    }

    /// Temperature of the melt entering through an open wall: the wall temperature of
    /// a `fixed` wall, else `None` (the cell's own temperature: no advective heat).
    fn inflow_temperature(&self, wall: usize) -> Option<f64> {
        let w = &self.walls[wall];
        (w.kind == WallKind::Fixed).then_some(w.temperature)
    }

    /// Adds the upwind advection of (2.3), `−ρl cl Σ_{inflow f} |F_f| (T_P − T_up)`,
    /// to the net heat flow of each cell (W/m).
    fn advective_heat(&self, f: &FaceFluxes, t: &[f64], out: &mut [f64]) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let rc = self.alloy.rho_l * self.alloy.c_l;
        // Face between upwind cell `from` (or a wall) and downwind cell `to`.
        let mut exchange = |to: usize, t_up: f64, q: f64| out[to] -= rc * q * (t[to] - t_up);
        for j in 0..ny {
            for i in 0..=nx {
                let q = f.x_face(m, i, j);
                if q > 0.0 && i > 0 && i < nx {
                    exchange(m.index(i, j), t[m.index(i - 1, j)], q);
                } else if q < 0.0 && i > 0 && i < nx {
                    exchange(m.index(i - 1, j), t[m.index(i, j)], -q);
                } else if q > 0.0 && i == 0 {
                    if let Some(tw) = self.inflow_temperature(LEFT) {
                        exchange(m.index(0, j), tw, q);
                    }
                } else if q < 0.0 && i == nx {
                    if let Some(tw) = self.inflow_temperature(RIGHT) {
                        exchange(m.index(nx - 1, j), tw, -q);
                    }
                }
            }
        }
        for j in 0..=ny {
            for i in 0..nx {
                let q = f.y_face(m, i, j);
                if q > 0.0 && j > 0 && j < ny {
                    exchange(m.index(i, j), t[m.index(i, j - 1)], q);
                } else if q < 0.0 && j > 0 && j < ny {
                    exchange(m.index(i, j - 1), t[m.index(i, j)], -q);
                } else if q > 0.0 && j == 0 {
                    if let Some(tw) = self.inflow_temperature(BOTTOM) {
                        exchange(m.index(i, 0), tw, q);
                    }
                } else if q < 0.0 && j == ny {
                    if let Some(tw) = self.inflow_temperature(TOP) {
                        exchange(m.index(i, ny - 1), tw, -q);
                    }
                }
            }
        }
    }

    /// Jacobian coefficients of the advection (W/(m K)): per cell the total inflow
    /// `ρl cl Σ_in |F|` (diagonal), and per cell and direction (west, east, south,
    /// north) the outflow `ρl cl F` into that neighbour (its column entry).
    fn advection_coefficients(&self, f: &FaceFluxes) -> (Vec<f64>, Vec<f64>) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let rc = self.alloy.rho_l * self.alloy.c_l;
        let mut inflow = vec![0.0; m.len()];
        let mut outflow = vec![0.0; 4 * m.len()];
        for j in 0..ny {
            for i in 0..=nx {
                let q = rc * f.x_face(m, i, j);
                if i > 0 && i < nx {
                    let (w, e) = (m.index(i - 1, j), m.index(i, j));
                    if q > 0.0 {
                        inflow[e] += q;
                        outflow[4 * w + EAST] += q;
                    } else {
                        inflow[w] -= q;
                        outflow[4 * e + WEST] -= q;
                    }
                } else if i == 0 && q > 0.0 && self.inflow_temperature(LEFT).is_some() {
                    inflow[m.index(0, j)] += q;
                } else if i == nx && q < 0.0 && self.inflow_temperature(RIGHT).is_some() {
                    inflow[m.index(nx - 1, j)] -= q;
                }
            }
        }
        for j in 0..=ny {
            for i in 0..nx {
                let q = rc * f.y_face(m, i, j);
                if j > 0 && j < ny {
                    let (s, n) = (m.index(i, j - 1), m.index(i, j));
                    if q > 0.0 {
                        inflow[n] += q;
                        outflow[4 * s + NORTH] += q;
                    } else {
                        inflow[s] -= q;
                        outflow[4 * n + SOUTH] -= q;
                    }
                } else if j == 0 && q > 0.0 && self.inflow_temperature(BOTTOM).is_some() {
                    inflow[m.index(i, 0)] += q;
                } else if j == ny && q < 0.0 && self.inflow_temperature(TOP).is_some() {
                    inflow[m.index(i, ny - 1)] -= q;
                }
            }
        }
        (inflow, outflow)
    }

    /// |∇T| per cell from flux-continuous face temperatures (K/m).
    fn update_gradient(&mut self) {
        let m = &self.mesh;
        let (nx, ny) = (m.nx, m.ny);
        let t = &self.temperature;
        let kappa: Vec<f64> = self
            .liquid_fraction
            .iter()
            .map(|&g| self.alloy.conductivity(g))
            .collect();
        // Face temperature between P and N: (κ_P/d_P T_P + κ_N/d_N T_N) / (κ_P/d_P + κ_N/d_N).
        let face = |p: usize, dp: f64, q: usize, dq: f64| {
            let (a, b) = (kappa[p] / dp, kappa[q] / dq);
            (a * t[p] + b * t[q]) / (a + b)
        };
        let wall_face = |p: usize, d: f64, wall: &Wall| match wall.kind {
            WallKind::Insulated => t[p],
            WallKind::Fixed => wall.temperature,
            WallKind::Convective => {
                if wall.htc <= 0.0 {
                    t[p]
                } else {
                    // Film and half cell in series: T_f = T_P + (T_b − T_P) (d/κ)/(1/h + d/κ).
                    let r = d / kappa[p];
                    t[p] + (wall.temperature - t[p]) * r / (1.0 / wall.htc + r)
                }
            }
        };
        for j in 0..ny {
            for i in 0..nx {
                let p = m.index(i, j);
                let (hx, hy) = (0.5 * m.dx[i], 0.5 * m.dy[j]);
                let tw = if i > 0 {
                    face(p, hx, p - 1, 0.5 * m.dx[i - 1])
                } else {
                    wall_face(p, hx, &self.walls[LEFT])
                };
                let te = if i + 1 < nx {
                    face(p, hx, p + 1, 0.5 * m.dx[i + 1])
                } else {
                    wall_face(p, hx, &self.walls[RIGHT])
                };
                let ts = if j > 0 {
                    face(p, hy, p - nx, 0.5 * m.dy[j - 1])
                } else {
                    wall_face(p, hy, &self.walls[BOTTOM])
                };
                let tn = if j + 1 < ny {
                    face(p, hy, p + nx, 0.5 * m.dy[j + 1])
                } else {
                    wall_face(p, hy, &self.walls[TOP])
                };
                let gx = (te - tw) / m.dx[i];
                let gy = (tn - ts) / m.dy[j];
                self.gradient[p] = (gx * gx + gy * gy).sqrt();
            }
        }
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
