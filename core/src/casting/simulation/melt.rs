//! The coupled step of the casting model: energy (2.3), solutes (2.4) and the
//! mushy-zone flow (2.1)–(2.2) within one backward Euler sub-step.
//!
//! Per sub-step, iterate on the end-of-step liquid fraction: flow ([`MushyFlow::solve`],
//! then [`MushyFlow::reproject`]; buoyancy lagged) → the energy Newton with the upwind
//! advection of its face fluxes → closure ([`crate::casting::solute::Closure::state`])
//! → solutes ([`SoluteTransport::solve`]), until g_l and the solute contents change by
//! less than `solver.coupling_tolerance`. A sub-step that does not converge fails like
//! a Newton failure (it is halved); on success flow, solutes and energy are accepted
//! together. [`Melt`] holds the flow and the optional [`Solutes`] and [`Pores`].
//!
//! The loop and why: `docs/NUMERICS.md`, "The coupled melt step".

use serde::{Deserialize, Serialize};

use super::{cell_velocity, CastingSimulation, State};
use crate::casting::config::CastingConfig;
use crate::casting::mushy_flow::{
    FlowWall, FlowWalls, MushyFlow, MushyInputs, MushyNumerics, MushyProperties,
};
use crate::casting::porosity::{
    CellConditions, CellExchange, PoreField, PoreParams, PorePressure, Surroundings,
};
use crate::casting::solidification::EnthalpyTable;
use crate::casting::solute::{
    CellState, Closure, SoluteField, SoluteTransport, TransportStep, INCLUSIONS, INCLUSION_NOMINAL,
};
use crate::config::ConfigError;
use crate::numerics::mesh::{FaceFluxes, Mesh};

/// The flow and the transported solutes of a casting.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct Melt {
    flow: Option<MushyFlow>,
    solutes: Option<Solutes>,
    /// The hydrogen pores (2.5)–(2.12), with `physics.porosity`.
    #[serde(default)]
    pores: Option<Pores>,
    /// ∂g_l/∂t of the last accepted sub-step (1/s): the predictor of g^{n+1}.
    liquid_rate: Vec<f64>,
    /// Coupling iterations of the last accepted sub-step.
    last_iterations: usize,
    /// Sub-steps accepted at a relaxed criterion: a two-branch coupling cycle, or an
    /// energy residual within `RELAXED_FACTOR` × tolerance (thermal.rs).
    cycling_steps: u64,
    /// Melt volume that entered through open walls since t = 0 (m² per metre).
    fed_volume: f64,
    /// Shrinkage of liquid pockets cut off from every opening since t = 0 (m²/m).
    unfed_volume: f64,
}

/// Smallest cooling rate in λ2 = a Ṫ^(−n) (K/s).
const MIN_COOLING_FOR_LAMBDA2: f64 = 1e-3;

/// Largest accepted amplitude of a coupling cycle, in units of the tolerance.
const CYCLE_FACTOR: f64 = 200.0;

/// The solutes of (2.4): their closure, per-cell contents and the transport.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct Solutes {
    pub(crate) closure: Closure,
    pub(crate) field: SoluteField,
    /// Concentration of the melt entering through open walls (the nominal
    /// composition feeding the riser), per solute (mass fraction).
    inflow: Vec<f64>,
    /// Solute mass that entered through open walls since t = 0, per solute (kg/m).
    boundary_mass: Vec<f64>,
    /// Boundary inflow of the last transport solve of the current sub-step (kg/m).
    #[serde(skip)]
    pending_inflow: Vec<f64>,
    #[serde(skip)]
    transport: SoluteTransport,
}

/// The pore micro-model of a casting: parameters, per-cell pores, and where its
/// hydrogen and inclusions live in the solute field.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct Pores {
    pub(crate) params: PoreParams,
    pub(crate) field: PoreField,
    /// Index of hydrogen in the closure's solutes.
    hydrogen: usize,
    /// Index of the inclusion pseudo-solute (None: n0 = 0, no inclusions).
    inclusions: Option<usize>,
    /// Inclusions per m³ per kg/m³ of pseudo-content, n0/(ρl INCLUSION_NOMINAL).
    inclusion_scale: f64,
    /// The metallostatic pressure per cell (Pa) when the pores see it; `None`: the
    /// flow's pressure.
    metallostatic: Option<Vec<f64>>,
    #[serde(skip)]
    conditions: Vec<CellConditions>,
    #[serde(skip)]
    exchange: Vec<CellExchange>,
}

impl Pores {
    /// Free inclusions per m³ in `cell` (the pseudo-solute's content, scaled).
    pub(crate) fn inclusions_in(&self, solutes: &Solutes, cell: usize) -> f64 {
        self.inclusions.map_or(0.0, |j| {
            self.inclusion_scale * solutes.field.content(j)[cell]
        })
    }
}

fn config_error(key: &str, reason: String) -> ConfigError {
    ConfigError::Inconsistent {
        key: key.to_string(),
        value: "true".to_string(),
        reason,
    }
}

impl Melt {
    /// The melt physics a configuration asks for; `None` when neither flow nor a
    /// solute is switched on.
    pub(crate) fn new(
        config: &CastingConfig,
        mesh: &Mesh,
        table: &EnthalpyTable,
    ) -> Result<Option<Self>, ConfigError> {
        let physics = &config.physics;
        if !physics.flow && !physics.solutes.any() {
            return Ok(None);
        }
        let solutes = if physics.solutes.any() {
            let closure = config
                .solute_closure()
                .map_err(|e| config_error("physics.solutes", e.to_string()))?;
            let field = SoluteField::liquid(&closure, mesh.len());
            let inflow: Vec<f64> = closure.solutes().iter().map(|s| s.c0).collect();
            Some(Solutes {
                boundary_mass: vec![0.0; inflow.len()],
                pending_inflow: Vec::new(),
                closure,
                field,
                inflow,
                transport: SoluteTransport::new(),
            })
        } else {
            None
        };
        let flow = if physics.flow {
            Some(build_flow(config, mesh, table, solutes.as_ref())?)
        } else {
            None
        };
        let mut solutes = solutes;
        let pores = match (physics.porosity, solutes.as_mut()) {
            (true, Some(sol)) => Some(build_pores(config, mesh, table, sol)?),
            (true, None) => {
                return Err(config_error(
                    "physics.porosity",
                    "the pores grow from the dissolved hydrogen: set physics.solutes.h = true"
                        .into(),
                ))
            }
            (false, _) => None,
        };
        Ok(Some(Self {
            flow,
            solutes,
            pores,
            liquid_rate: vec![0.0; mesh.len()],
            last_iterations: 0,
            cycling_steps: 0,
            fed_volume: 0.0,
            unfed_volume: 0.0,
        }))
    }

    /// The solutes, if transported.
    pub(crate) fn solutes(&self) -> Option<&Solutes> {
        self.solutes.as_ref()
    }

    /// The flow, if modelled.
    pub(crate) fn flow(&self) -> Option<&MushyFlow> {
        self.flow.as_ref()
    }

    /// True when the liquid flows.
    pub(crate) fn has_flow(&self) -> bool {
        self.flow.is_some()
    }

    /// Coupling iterations of the last accepted sub-step.
    pub(crate) fn last_iterations(&self) -> usize {
        self.last_iterations
    }

    /// Melt volume fed through open walls, and shrinkage of cut-off pockets, since
    /// t = 0 (m² per metre of depth).
    pub(crate) fn feeding(&self) -> (f64, f64) {
        (self.fed_volume, self.unfed_volume)
    }

    /// Sub-steps accepted with a coupling cycle (module doc).
    pub(crate) fn cycling_steps(&self) -> u64 {
        self.cycling_steps
    }

    /// The pores, with `physics.porosity`.
    pub(crate) fn pores(&self) -> Option<&Pores> {
        self.pores.as_ref()
    }

    /// The pores, mutably (external origins).
    pub(crate) fn pores_mut(&mut self) -> Option<&mut Pores> {
        self.pores.as_mut()
    }
}

/// The pores of a configuration: hydrogen must be a solute; the inclusions start at
/// n0 inside the inclusion box and 0 outside (n(x, 0) of (2.5a)).
fn build_pores(
    config: &CastingConfig,
    mesh: &Mesh,
    table: &EnthalpyTable,
    sol: &mut Solutes,
) -> Result<Pores, ConfigError> {
    let mut params = config
        .porosity
        .pore_params(&config.alloy, config.flow.lambda2);
    params.arm_spacing.freezing_range = table.liquidus() - table.solidus();
    params
        .validate()
        .map_err(|e| config_error("physics.porosity", e.to_string()))?;
    let hydrogen = sol.closure.index_of("H").ok_or_else(|| {
        config_error(
            "physics.porosity",
            "the pores grow from the dissolved hydrogen: set physics.solutes.h = true".into(),
        )
    })?;
    let inclusions = sol.closure.index_of(INCLUSIONS);
    if let Some(j) = inclusions {
        for jj in 0..mesh.ny {
            for i in 0..mesh.nx {
                if !config.porosity.holds_inclusions(mesh.xc[i], mesh.yc[jj]) {
                    sol.field
                        .set_liquid(&sol.closure, j, mesh.index(i, jj), 0.0);
                }
            }
        }
    }
    let metallostatic = (config.porosity.pressure == PorePressure::Metallostatic)
        .then(|| super::metallostatic_pressure(mesh, config));
    Ok(Pores {
        metallostatic,
        inclusion_scale: config.porosity.n0 / (config.alloy.rho_l * INCLUSION_NOMINAL),
        params,
        field: PoreField::new(mesh.len()),
        hydrogen,
        inclusions,
        conditions: Vec::new(),
        exchange: Vec::new(),
    })
}

impl Solutes {
    /// Solute mass that entered through open walls since t = 0 (kg per metre).
    pub(crate) fn boundary_mass(&self, j: usize) -> f64 {
        self.boundary_mass.get(j).copied().unwrap_or(0.0)
    }

    /// Liquidus and end-of-solidification enthalpies of cell `k` (J/m³): the state
    /// function at the liquidus of the cell's liquid composition (g_l = 1), and
    /// fully solid at the cell's temperature `t` (on the eutectic plateau this is the
    /// plateau temperature).
    pub(crate) fn enthalpy_levels(&self, k: usize, t: f64) -> (f64, f64) {
        let alloy = self.closure.alloy();
        let t_liq = alloy.t_melt
            + self
                .closure
                .solutes()
                .iter()
                .enumerate()
                .map(|(j, s)| s.m * self.field.liquid_concentration(j)[k])
                .sum::<f64>();
        (alloy.enthalpy_at(t_liq, 1.0), alloy.enthalpy_at(t, 0.0))
    }
}

/// The mushy-zone flow of a configuration: walls from `boundary.*.open`, the
/// Boussinesq reference at the liquidus unless `flow.t_ref` is given, solutal
/// expansion of the transported solutes.
fn build_flow(
    config: &CastingConfig,
    mesh: &Mesh,
    table: &EnthalpyTable,
    solutes: Option<&Solutes>,
) -> Result<MushyFlow, ConfigError> {
    let f = &config.flow;
    let a = &config.alloy;
    let (solutal_expansion, reference_concentration) = match solutes {
        Some(s) => s
            .closure
            .solutes()
            .iter()
            .map(|sp| {
                // β_C per wt% at the edge, per unit mass fraction inside.
                let beta = match sp.name.as_str() {
                    "Si" => a.si.beta_c * 100.0,
                    "Mg" => a.mg.beta_c * 100.0,
                    _ => 0.0,
                };
                (beta, sp.c0)
            })
            .unzip(),
        None => (Vec::new(), Vec::new()),
    };
    let props = MushyProperties {
        liquid_density: a.rho_l,
        solid_density: a.rho_s,
        viscosity: f.viscosity,
        thermal_expansion: f.beta_t,
        reference_temperature: f.t_ref.unwrap_or_else(|| table.liquidus()),
        solutal_expansion,
        reference_concentration,
        gravity: f.gravity,
        ambient_pressure: f.ambient_pressure,
        arm_spacing: f.lambda2,
    };
    // An open wall is a free surface: only the shrinkage feeding crosses it (a
    // stress-free opening lets the convection leave and re-enter through it,
    // exchanging the casting's enriched liquid with a nominal reservoir: measured on
    // the fast plate, the top cells washed down to 1.3 wt% Si).
    let wall = |open: bool| {
        if open {
            FlowWall::FreeSurface
        } else {
            FlowWall::NoSlip
        }
    };
    let b = &config.boundary;
    let walls = FlowWalls {
        left: wall(b.left.open),
        right: wall(b.right.open),
        bottom: wall(b.bottom.open),
        top: wall(b.top.open),
    };
    // Velocity scale of the natural convection, √(g β_T ΔT L) with ΔT the superheat
    // (at least 1 K): sets the penalty and the Picard floor.
    let superheat = (config.initial.temperature - table.liquidus()).max(1.0);
    let length = config.domain.width.min(config.domain.height);
    let speed = (f.gravity * f.beta_t.abs() * superheat * length)
        .sqrt()
        .max(1e-6);
    // One linearised (Oseen) solve per coupling iteration, advected by the last
    // accepted velocity: Picard on the transient convection of a 70 K superheat
    // (Ra ~ 1e7 across the plate) does not converge at the thermal time step
    // (measured: 50 iterations at Δt 0.5–2 s leave a 20–100 % change), while the
    // linearised backward-Euler step is stable at any Δt and first order in time
    // like the rest of the coupling.
    let numerics = MushyNumerics {
        linearised: true,
        ..MushyNumerics::for_flow(&props, speed, length)
    };
    let mut flow = MushyFlow::new(mesh.clone(), props, numerics, walls)
        .map_err(|e| config_error("physics.flow", e.to_string()))?;
    flow.set_buoyancy_scale(f.buoyancy_scale)
        .map_err(|e| config_error("flow.buoyancy_scale", e.to_string()))?;
    Ok(flow)
}

impl CastingSimulation {
    /// One coupled sub-step (module doc). On failure the state is untouched (the
    /// solute iterate is reset, the fluxes restored) and the reason returned.
    pub(super) fn coupled_substep(&mut self, dt: f64) -> Result<usize, String> {
        let saved_fluxes = self.fluxes.clone();
        let result = self.coupled_iterations(dt);
        if result.is_err() {
            self.fluxes = saved_fluxes;
            if let Some(sol) = self.melt.as_deref_mut().and_then(|m| m.solutes.as_mut()) {
                sol.field.reset_iterate();
            }
        }
        result
    }

    /// The energy-solute-flow coupling of one sub-step (module doc): per iteration
    /// the flow (2.1)-(2.2), the energy (2.3), the closure's g_l, the solutes (2.4),
    /// then the convergence test and the Aitken-relaxed g_l estimate.
    fn coupled_iterations(&mut self, dt: f64) -> Result<usize, String> {
        let n = self.mesh.len();
        let g_old = self.liquid_fraction.clone();
        let tol = self.config.solver.coupling_tolerance;
        let max_iterations = self.config.solver.coupling_iterations.max(1) as usize;
        let melt = self.melt.as_deref_mut().ok_or("no melt physics")?;
        if let Some(sol) = melt.solutes.as_mut() {
            sol.field.reset_iterate();
        }
        let mut g_iter: Vec<f64> = g_old
            .iter()
            .zip(&melt.liquid_rate)
            .map(|(g, r)| (g + dt * r).clamp(0.0, 1.0))
            .collect();
        let t_old = self.temperature.clone();
        let mut newton = 0;
        let mut cell_states: Vec<CellState> = Vec::with_capacity(n);
        let mut history = String::new();
        let mut relaxation = AitkenRelaxation::new();
        for iteration in 1..=max_iterations {
            // 1. Flow with the current estimate of g^{n+1}.
            self.coupled_flow(dt, iteration, &g_iter, &g_old, &t_old)?;
            // 2. Energy with those fluxes and the current solute iterate.
            let energy = self.solve_energy(dt)?;
            newton += energy.iterations;
            // 3. The closure at the new enthalpy.
            let g_new = self.closure_liquid_fraction(&energy.enthalpy, &mut cell_states)?;
            // 4. Solutes with the same fluxes.
            let solute_change = self.coupled_solutes(dt, &cell_states)?;
            // 5. Convergence of the liquid fraction and the solute contents.
            let change = g_new
                .iter()
                .zip(&g_iter)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            history = format!("{history} {change:.1e}");
            let converged = change <= tol && solute_change <= tol;
            // A cell finishing its eutectic under a feeding flow can cycle between two
            // closure branches with no fixed point in between: on the plateau (C_l,Si
            // pinned at C_E) and off it with a hypereutectic liquid brought in by the
            // flow (the closure has no primary-Si branch; measured on the balanced
            // plate: a cell at g ≈ 0.01 alternating 0.007 / 0.018). At the iteration
            // cap such a cycle of amplitude ≤ CYCLE_FACTOR × tolerance is accepted and
            // counted ([`CastingSimulation::coupling_cycles`]); conservation is
            // unaffected: every update is conservative whatever the iterate.
            let cycling = iteration == max_iterations && change <= CYCLE_FACTOR * tol;
            relaxation.update(&mut g_iter, &g_new);
            let melt = self.melt.as_deref_mut().ok_or("no melt physics")?;
            if converged || cycling || (melt.flow.is_none() && melt.solutes.is_none()) {
                if cycling || energy.relaxed {
                    melt.cycling_steps += 1;
                }
                self.finish_coupled_step(dt, energy, &g_old, iteration, &mut cell_states)?;
                return Ok(newton);
            }
        }
        Err(format!(
            "energy-solute-flow coupling not converged in {max_iterations} iterations \
             (largest liquid-fraction change per iteration:{history}; tolerance {tol:e})"
        ))
    }

    /// Coupling stage 1: the flow (2.1)-(2.2) with the liquid-fraction estimate
    /// `g_iter` (the momentum at the first iteration, with λ2 from the cooling rate;
    /// later only the re-projection), and its face fluxes installed.
    fn coupled_flow(
        &mut self,
        dt: f64,
        iteration: usize,
        g_iter: &[f64],
        g_old: &[f64],
        t_old: &[f64],
    ) -> Result<(), String> {
        let arm_spacing = (iteration == 1)
            .then(|| self.arm_spacing_from_cooling())
            .flatten();
        let melt = self.melt.as_deref_mut().ok_or("no melt physics")?;
        if let Some(flow) = melt.flow.as_mut() {
            if let Some(l2) = &arm_spacing {
                flow.set_arm_spacing(l2).map_err(|e| format!("flow: {e}"))?;
            }
            let inputs = MushyInputs {
                liquid_fraction: g_iter,
                liquid_fraction_old: g_old,
                temperature: t_old,
                liquid_concentration: melt
                    .solutes
                    .as_ref()
                    .map(|s| s.field.liquid_concentrations()),
            };
            // The momentum once per sub-step; later iterations only re-project
            // onto the updated shrinkage target (MushyFlow::reproject).
            if iteration == 1 {
                flow.solve(dt, &inputs)
            } else {
                flow.reproject(dt, &inputs)
            }
            .map_err(|e| format!("flow: {e}"))?;
            self.fluxes = Some(flow.face_fluxes().clone());
        }
        Ok(())
    }

    /// Coupling stage 3: the liquid fraction at enthalpy `enthalpy`, from the
    /// cells' local-equilibrium closure (states into `cell_states`) with
    /// transported solutes, else from the alloy's table.
    fn closure_liquid_fraction(
        &self,
        enthalpy: &[f64],
        cell_states: &mut Vec<CellState>,
    ) -> Result<Vec<f64>, String> {
        let melt = self.melt.as_deref().ok_or("no melt physics")?;
        Ok(match melt.solutes.as_ref() {
            Some(sol) => {
                sol.closure
                    .states(&sol.field, enthalpy, cell_states)
                    .map_err(|e| e.to_string())?;
                cell_states.iter().map(|c| c.liquid_fraction).collect()
            }
            None => enthalpy
                .iter()
                .map(|&h| self.table.state(h).liquid_fraction)
                .collect(),
        })
    }

    /// Coupling stage 4: the solute transport (2.4) with the same fluxes at the
    /// closure `cell_states`; the largest relative change of any solute (0 without).
    fn coupled_solutes(&mut self, dt: f64, cell_states: &[CellState]) -> Result<f64, String> {
        let melt = self.melt.as_deref_mut().ok_or("no melt physics")?;
        let mut solute_change = 0.0f64;
        if let Some(sol) = melt.solutes.as_mut() {
            let zero;
            let fluxes = match &self.fluxes {
                Some(f) => f,
                None => {
                    zero = FaceFluxes::zeros(&self.mesh);
                    &zero
                }
            };
            let step = TransportStep {
                mesh: &self.mesh,
                fluxes,
                states: cell_states,
                dt,
                inflow: &sol.inflow,
            };
            let report = sol
                .transport
                .solve(&sol.closure, &mut sol.field, &step)
                .map_err(|e| format!("solutes: {e}"))?;
            solute_change = report
                .max_relative_change
                .iter()
                .copied()
                .fold(0.0, f64::max);
            sol.pending_inflow = report.boundary_inflow;
        }
        Ok(solute_change)
    }

    /// λ2 per cell from the local cooling rate, `a max(Ṫ, Ṫ_min)^(−n)` with the
    /// cooling rate of the last sub-step (`flow.lambda2_coefficient` > 0; `None`
    /// keeps the constant λ2). Ṫ_min = 1e-3 K/s bounds λ2 in cells that are not
    /// cooling (liquid cells: the permeability there is irrelevant, g_l = 1).
    fn arm_spacing_from_cooling(&self) -> Option<Vec<f64>> {
        let f = &self.config.flow;
        (f.lambda2_coefficient > 0.0).then(|| {
            self.cooling_rate
                .iter()
                .map(|&r| {
                    f.lambda2_coefficient * r.max(MIN_COOLING_FOR_LAMBDA2).powf(-f.lambda2_exponent)
                })
                .collect()
        })
    }

    /// Secondary dendrite arm spacing per cell used by the flow (m), `None` without
    /// flow.
    pub fn arm_spacing(&self) -> Option<&[f64]> {
        Some(self.melt.as_deref()?.flow()?.arm_spacing())
    }

    /// Accepts a converged coupled sub-step: the solutes' closure at the final
    /// contents, the energy, the flow, the solid content (Scheil history).
    fn finish_coupled_step(
        &mut self,
        dt: f64,
        energy: super::EnergySolution,
        g_old: &[f64],
        iterations: usize,
        cell_states: &mut Vec<CellState>,
    ) -> Result<(), String> {
        let melt = self.melt.as_deref_mut().ok_or("no melt physics")?;
        let states: Option<Vec<State>> = match melt.solutes.as_ref() {
            Some(sol) => {
                sol.closure
                    .states(&sol.field, &energy.enthalpy, cell_states)
                    .map_err(|e| e.to_string())?;
                Some(cell_states.iter().map(CellState::state).collect())
            }
            None => None,
        };
        if let Some(sol) = melt.solutes.as_mut() {
            sol.field
                .commit(&sol.closure, cell_states)
                .map_err(|e| e.to_string())?;
            for (total, step) in sol.boundary_mass.iter_mut().zip(&sol.pending_inflow) {
                *total += step;
            }
        }
        if let Some(flow) = melt.flow.as_mut() {
            let unfed = flow.last_report().map_or(0.0, |r| r.unfed_shrinkage);
            flow.accept().map_err(|e| format!("flow: {e}"))?;
            self.pressure = flow.pressure().to_vec();
            melt.fed_volume += dt * flow.face_fluxes().top_inflow(&self.mesh);
            melt.unfed_volume += dt * unfed;
        }
        melt.last_iterations = iterations;
        self.advected_heat_in += dt * energy.advected_heat;
        self.accept(
            energy.enthalpy,
            dt,
            dt * energy.boundary_heat,
            states.as_deref(),
        );
        if let Some(f) = &self.fluxes {
            self.cell_velocity = cell_velocity(&self.mesh, f);
        }
        let melt = self.melt.as_deref_mut().ok_or("no melt physics")?;
        for (k, r) in melt.liquid_rate.iter_mut().enumerate() {
            *r = (self.liquid_fraction[k] - g_old[k]) / dt;
        }
        self.grow_pores(dt, g_old)
    }

    /// The pores over the accepted sub-step (2.5)–(2.10), at its end state (T, g_l,
    /// p, C_l,H), and the sink (2.12): exactly the hydrogen that entered the pores
    /// leaves the cells' dissolved hydrogen, the inclusions of new pores leave the
    /// pseudo-solute (operator split after the coupled step; the pore growth is
    /// implicit in C_l, [`crate::casting::porosity`]).
    fn grow_pores(&mut self, dt: f64, g_old: &[f64]) -> Result<(), String> {
        let Some(melt) = self.melt.as_deref_mut() else {
            return Ok(());
        };
        let (Some(pores), Some(sol)) = (melt.pores.as_mut(), melt.solutes.as_mut()) else {
            return Ok(());
        };
        let alloy = sol.closure.alloy();
        let (rl, rs) = (alloy.rho_l, alloy.rho_s);
        let h = pores.hydrogen;
        let k_h = sol.closure.solutes()[h].k;
        let mut conditions = std::mem::take(&mut pores.conditions);
        conditions.clear();
        for k in 0..self.mesh.len() {
            let g = self.liquid_fraction[k];
            conditions.push(CellConditions {
                surroundings: Surroundings {
                    temperature: self.temperature[k],
                    pressure: pores
                        .metallostatic
                        .as_ref()
                        .map_or(self.pressure[k], |p| p[k]),
                    liquid_fraction: g,
                    liquid_hydrogen: sol.field.liquid_concentration(h)[k],
                    // The pore field sets the arm-spacing bound (its mush time).
                    confinement: f64::INFINITY,
                },
                capacity: rl * g + rs * k_h * (1.0 - g),
                inclusions: pores.inclusions_in(sol, k),
                liquid_fraction_start: g_old[k],
            });
        }
        let mut exchange = std::mem::take(&mut pores.exchange);
        pores
            .field
            .step(
                &pores.params,
                &conditions,
                self.time + dt,
                dt,
                &mut exchange,
            )
            .map_err(|e| e.to_string())?;
        for (k, ex) in exchange.iter().enumerate() {
            if ex.hydrogen > 0.0 {
                sol.field.withdraw(&sol.closure, h, k, ex.hydrogen);
            }
            if ex.inclusions > 0.0 {
                if let Some(j) = pores.inclusions {
                    let free = pores.inclusions_in(sol, k);
                    let keep = if free > 0.0 {
                        (1.0 - ex.inclusions / free).max(0.0)
                    } else {
                        0.0
                    };
                    sol.field.scale(j, k, keep);
                }
            }
        }
        pores.conditions = conditions;
        pores.exchange = exchange;
        Ok(())
    }
}

/// Aitken's dynamic relaxation of the liquid-fraction estimate (Irons & Tuck
/// 1969; Küttler & Wall 2008 for partitioned coupling): ω_{k+1} =
/// −ω_k r_k·(r_{k+1} − r_k)/|r_{k+1} − r_k|², r = g_new − g_iter, clamped to
/// [1/20, 1]; the first iteration is a plain fixed-point step.
struct AitkenRelaxation {
    omega: f64,
    last_residual: Option<Vec<f64>>,
}

impl AitkenRelaxation {
    /// ω = 1, no residual yet.
    fn new() -> Self {
        Self {
            omega: 1.0,
            last_residual: None,
        }
    }

    /// g_iter ← clamp(g_iter + ω r, 0, 1) with r = g_new − g_iter and ω updated
    /// from the last two residuals.
    fn update(&mut self, g_iter: &mut [f64], g_new: &[f64]) {
        let residual: Vec<f64> = g_new.iter().zip(&*g_iter).map(|(a, b)| a - b).collect();
        if let Some(last) = &self.last_residual {
            let (mut num, mut den) = (0.0, 0.0);
            for (r1, r0) in residual.iter().zip(last) {
                num += r0 * (r1 - r0);
                den += (r1 - r0) * (r1 - r0);
            }
            if den > 0.0 {
                self.omega = (-self.omega * num / den).clamp(0.05, 1.0);
            }
        }
        for (g, r) in g_iter.iter_mut().zip(&residual) {
            *g = (*g + self.omega * r).clamp(0.0, 1.0);
        }
        self.last_residual = Some(residual);
    }
}
