//! Heat in the coupled step (PHYSICS.md part B, (3.4) with the Boussinesq term, thesis
//! ch. IV): the energy equation on the fluid's Q4 mesh ([`HeatSolver`], SUPG
//! advection–diffusion, backward Euler) and its buoyancy −ρf β_T (T − T_ref) g on the
//! fluid nodes.
//!
//! The order within a step is the staggered one of
//! [`crate::flow::convection::NaturalConvection::step`]: T^{n+1} advected by vⁿ, then
//! the coupled fluid–solid solve under the buoyancy of T^{n+1}.
//!
//! **The solid's heat.** The energy equation spans the whole domain with the liquid's
//! properties, the region under the solid included (the fictitious-domain view of
//! the IEFGM fluid): the solid is at the fluid's temperature where it overlaps. The
//! bodies of ch. IV–V are a 0.2 mm disk and a 20 µm oxide wall in a liquid of
//! diffusivity κ/(ρc) ≈ 1.3e-5 m²/s: their conduction times d²/α are 3 ms and 30 µs,
//! far below the seconds of a convection cell's turnover, so a body's own temperature
//! never lags the liquid's around it. The fluid inside the body carries the same
//! buoyancy, so the body's effective density is ρs − ρf β_T (T − T_ref): it expands
//! with the melt (for an oxide film of 20 µm a difference of no consequence).
//!
//! [`ThermalSetup`], [`Thermal`], [`ThermalBalance`].

use serde::{Deserialize, Serialize};

use crate::flow::heat::{HeatError, HeatNumerics, HeatSolver, ThermalProperties, ThermalWalls};
use crate::flow::{shape, FluidSolver, Wall, GAUSS};
use crate::numerics::node_mesh::NodeMesh;

/// Everything the energy equation of a coupled simulation needs.
#[derive(Debug, Clone, PartialEq)]
pub struct ThermalSetup {
    /// ρ c κ of the liquid (ρ is the fluid's density).
    pub properties: ThermalProperties,
    /// Thermal conditions of the four walls.
    pub walls: ThermalWalls,
    /// Uniform initial temperature T0 (K).
    pub initial: f64,
    /// Initial nodal temperatures (K) instead of the uniform T0 (the far field's,
    /// interpolated: a bifilm immersed in a casting's temperature field).
    pub initial_field: Option<Vec<f64>>,
    /// Thermal expansion coefficient β_T (1/K) of the buoyancy.
    pub expansion: f64,
    /// T_ref (K): the buoyancy vanishes there; the solid's excess density ρs − ρf
    /// is that at T_ref.
    pub reference_temperature: f64,
    /// Pre-heat (s): the liquid convects this long before the solid is placed in it
    /// (thesis ch. IV, 1 s); the clock then starts at 0 with the solid at rest.
    pub preheat: f64,
}

/// The thermal energy balance of one step (W per metre of depth, and J/m).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ThermalBalance {
    /// Heat entering through each wall in the step, in [`Wall::ALL`] order (W/m).
    pub wall_heat_flow: [f64; 4],
    /// Heat carried in by the flow −∫ ρc v·∇T (W/m).
    pub advected: f64,
    /// H^{n+1} − Hⁿ (J/m).
    pub heat_change: f64,
    /// Hⁿ, the heat content before the step (J/m).
    pub heat_before: f64,
    /// The step Δt (s).
    pub step: f64,
    /// |ΔH − Δt (Σ Q_wall + advected)| / max(|ΔH|, Δt Σ|Q_wall|, Δt |advected|,
    /// 1e-12 H): round-off when the step conserves heat.
    pub residual: f64,
}

/// The energy equation of a coupled simulation and its buoyancy.
#[derive(Debug, Clone)]
pub struct Thermal {
    heat: HeatSolver,
    expansion: f64,
    reference_temperature: f64,
    last: ThermalBalance,
}

/// Serialisable state of [`Thermal`]: the temperature, the heat solver's clock and
/// the last balance (an output).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ThermalState {
    /// Nodal temperatures (K).
    pub temperature: Vec<f64>,
    /// The heat solver's time (s).
    pub time: f64,
    /// The last step's balance.
    pub balance: ThermalBalance,
}

impl Thermal {
    /// The energy equation on `fluid`'s mesh at the uniform initial temperature.
    pub fn new(setup: ThermalSetup, fluid: &FluidSolver) -> Result<Self, HeatError> {
        for (name, value, unit) in [
            ("thermal expansion", setup.expansion, "1/K"),
            ("reference temperature", setup.reference_temperature, "K"),
        ] {
            if !value.is_finite() {
                return Err(HeatError::InvalidParameter {
                    name,
                    value,
                    unit,
                    reason: "must be finite",
                });
            }
        }
        let mut heat = HeatSolver::new(
            fluid.mesh().clone(),
            setup.properties,
            HeatNumerics { supg: true },
            setup.walls,
            setup.initial,
        )?;
        if let Some(field) = &setup.initial_field {
            heat.set_temperature(field)?;
        }
        Ok(Self {
            heat,
            expansion: setup.expansion,
            reference_temperature: setup.reference_temperature,
            last: ThermalBalance::default(),
        })
    }

    /// The heat solver (temperature, walls, heat flows).
    pub fn heat(&self) -> &HeatSolver {
        &self.heat
    }

    /// The heat solver, for wall changes between steps (the far field).
    pub fn heat_mut(&mut self) -> &mut HeatSolver {
        &mut self.heat
    }

    /// β_T (1/K).
    pub fn expansion(&self) -> f64 {
        self.expansion
    }

    /// T_ref (K).
    pub fn reference_temperature(&self) -> f64 {
        self.reference_temperature
    }

    /// This energy equation on `mesh` (the fluid's after a refinement moved): the
    /// temperature transferred conservatively ([`HeatSolver::remeshed`]).
    pub fn remeshed(&self, mesh: NodeMesh) -> Result<Self, HeatError> {
        Ok(Self {
            heat: self.heat.remeshed(mesh)?,
            expansion: self.expansion,
            reference_temperature: self.reference_temperature,
            last: self.last,
        })
    }

    /// The balance of the last step.
    pub fn balance(&self) -> ThermalBalance {
        self.last
    }

    /// (3.4) energy: T^{n+1} by one backward-Euler step advected by the fluid's vⁿ,
    /// with its balance; on error the temperature is unchanged.
    pub fn advance(&mut self, dt: f64, fluid: &FluidSolver) -> Result<ThermalBalance, HeatError> {
        let before = self.heat.heat_content();
        let velocity = fluid.velocity();
        self.heat.step(dt, velocity)?;
        let wall_heat_flow = Wall::ALL.map(|w| self.heat.wall_heat_flow(w));
        let advected = self.heat.advected_heat(velocity);
        let heat_change = self.heat.heat_content() - before;
        let inflow: f64 = wall_heat_flow.iter().sum::<f64>() + advected;
        // The floor 1e-12 H: the round-off of the heat content's own sum, so that a
        // step that exchanges no heat at all reads 0-ish, not round-off/round-off.
        let scale = heat_change
            .abs()
            .max(dt * wall_heat_flow.iter().map(|q| q.abs()).sum::<f64>())
            .max(dt * advected.abs())
            .max(1e-12 * before.abs());
        let residual = if scale > 0.0 {
            (heat_change - dt * inflow).abs() / scale
        } else {
            0.0
        };
        self.last = ThermalBalance {
            wall_heat_flow,
            advected,
            heat_change,
            heat_before: before,
            step: dt,
            residual,
        };
        Ok(self.last)
    }

    /// (3.4) Boussinesq: the fluid's body force f_k = −ρf β_T (T_k − T_ref) g at
    /// every node (replacing what was there).
    pub fn apply_buoyancy(&self, fluid: &mut FluidSolver, gravity: [f64; 2]) {
        let rho = fluid.properties().density;
        let t = self.heat.temperature();
        fluid.set_body_force_with(|k, _, _| self.buoyancy(rho, t[k], gravity));
    }

    /// (3.4) −ρ β_T (T − T_ref) g (N/m³) at temperature `t` (K), density `rho`.
    fn buoyancy(&self, rho: f64, t: f64, gravity: [f64; 2]) -> [f64; 2] {
        let s = -rho * self.expansion * (t - self.reference_temperature);
        [s * gravity[0], s * gravity[1]]
    }

    /// Work of the buoyancy on the fluid's velocity over `dt` (J/m): Δt ∫ f·v dA with
    /// both interpolated by the Q4 shape functions and the assembly's 2 × 2 Gauss rule
    /// — the work the discrete load does. (A lumped Σ_k A_k f_k·v_k misses the thin
    /// hot layer of a wall whose nodes do not move, and the energy check would then
    /// take the convection it drives for an instability.)
    pub fn buoyancy_work(&self, fluid: &FluidSolver, dt: f64) -> f64 {
        let mesh = fluid.mesh();
        let (v, f) = (fluid.velocity(), &fluid.body_force);
        let mut work = 0.0;
        for e in 0..mesh.n_elements() {
            let nodes = mesh.element_nodes(e);
            let (_, _, hx, hy) = mesh.element_box(e);
            let w = 0.25 * hx * hy;
            for &[xi, eta] in &GAUSS {
                let (n, _, _) = shape(xi, eta, hx, hy);
                let (mut fg, mut vg) = ([0.0; 2], [0.0; 2]);
                for a in 0..4 {
                    let k = nodes[a];
                    for c in 0..2 {
                        fg[c] += n[a] * f[k][c];
                        vg[c] += n[a] * v[2 * k + c];
                    }
                }
                work += (fg[0] * vg[0] + fg[1] * vg[1]) * w;
            }
        }
        dt * work
    }

    /// The buoyancy −ρf β_T (T − T_ref) g on particles of areas `areas` at `x` (N/m)
    /// and its moment about `about` (N m/m): Σ_I V_I f_b(x_I), T interpolated from the
    /// nodes — the buoyancy the fluid inside a body carries.
    pub fn buoyancy_on(
        &self,
        x: &[[f64; 2]],
        areas: &[f64],
        about: [f64; 2],
        gravity: [f64; 2],
    ) -> ([f64; 2], f64) {
        let rho = self.heat.properties().density;
        let (mut f, mut t) = ([0.0; 2], 0.0);
        for (p, a) in x.iter().zip(areas) {
            let fb = self
                .buoyancy(rho, self.heat.temperature_at(p[0], p[1]), gravity)
                .map(|f| f * a);
            f[0] += fb[0];
            f[1] += fb[1];
            t += (p[0] - about[0]) * fb[1] - (p[1] - about[1]) * fb[0];
        }
        (f, t)
    }

    /// The state ([`ThermalState`]).
    pub fn state(&self) -> ThermalState {
        ThermalState {
            temperature: self.heat.temperature().to_vec(),
            time: self.heat.time(),
            balance: self.last,
        }
    }

    /// Restores [`Self::state`]; the walls stay as they are.
    pub fn restore(&mut self, state: &ThermalState) -> Result<(), HeatError> {
        self.heat.set_temperature(&state.temperature)?;
        self.heat.set_time(state.time);
        self.last = state.balance;
        Ok(())
    }
}
