//! What the casting model reports: point values at the probe and on the sampling
//! window (bilinear among cell centres), casting-wide totals, borrowed per-cell
//! fields, and the solute, pore and flow fields of the melt physics.

use super::melt::Melt;
use super::CastingSimulation;
use crate::casting::config::WindowConfig;
use crate::config::ConfigError;
use crate::exchange::ExchangeGrid;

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

impl CastingSimulation {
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

    /// The sampling window's grid of points (the exchange grid of Casting.fmu's
    /// `window.*` outputs when nx × ny is the FMU's).
    pub fn window_grid(&self) -> ExchangeGrid {
        let w = &self.config.window;
        ExchangeGrid {
            x0: w.x0,
            y0: w.y0,
            width: w.width,
            height: w.height,
            nx: w.nx.max(1) as usize,
            ny: w.ny.max(1) as usize,
        }
    }

    /// Sample points of the window: `(x, y)` for `j in 0..ny`, `i in 0..nx`,
    /// row-major with i (x) fastest: index `j * nx + i`. Points span the rectangle
    /// edges inclusively (a single point sits at the centre).
    pub fn window_points(&self) -> Vec<(f64, f64)> {
        self.window_grid()
            .points()
            .into_iter()
            .map(|[x, y]| (x, y))
            .collect()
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

    /// Pore volume fraction at the window points (0 without porosity), order of
    /// [`Self::window_points`].
    pub fn window_porosity(&self) -> Vec<f64> {
        self.window_points()
            .into_iter()
            .map(|(x, y)| self.porosity_at(x, y))
            .collect()
    }

    /// Moves the sampling window (its grid size stays): a master following a body
    /// through the casting samples where the body is. Refused, and nothing changed,
    /// unless the window lies inside the casting.
    pub fn set_window(&mut self, window: &WindowConfig) -> Result<(), ConfigError> {
        window.check_inside(self.config.domain.width, self.config.domain.height)?;
        let grid = (self.config.window.nx, self.config.window.ny);
        self.config.window = WindowConfig {
            nx: grid.0,
            ny: grid.1,
            ..window.clone()
        };
        Ok(())
    }

    /// Σ V H (J/m), Neumaier-compensated so that the energy balance of a few
    /// small steps is not drowned in the round-off of a large total.
    pub(super) fn total_enthalpy(&self) -> f64 {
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

    /// Names of the transported-solute closure's solutes ("Si", "Mg", "H"), empty
    /// without solutes.
    pub fn solute_names(&self) -> Vec<String> {
        self.transported_solutes()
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
        let sol = self.transported_solutes()?;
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
        let sol = self.transported_solutes()?;
        let j = sol.closure.index_of(name)?;
        Some(sol.field.liquid_concentration(j))
    }

    /// Total mass of solute `name` in the casting, Σ V ρ̄C̄ (kg per metre of depth).
    pub fn solute_mass(&self, name: &str) -> Option<f64> {
        let sol = self.transported_solutes()?;
        let j = sol.closure.index_of(name)?;
        Some(sol.field.total_mass(j, &self.mesh))
    }

    /// Mass of solute `name` that entered through open walls since t = 0 (kg per
    /// metre of depth): with it, `solute_mass(t) − solute_mass(0)` closes.
    pub fn solute_boundary_inflow(&self, name: &str) -> Option<f64> {
        let sol = self.transported_solutes()?;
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
    /// (`casting/simulation/melt.rs`) or an energy residual within 10 × tolerance at a kink of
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
}
