//! The outputs of Casting.fmu: probe scalars, casting-wide results and the sampling
//! window `window.T[i,j]`, `window.u[i,j]`, `window.v[i,j]`,
//! `window.liquid_fraction[i,j]`, `window.porosity[i,j]` (DESIGN.md "Exchanging
//! fields": the temperature and superficial velocity the bifilm needs, the liquid
//! fraction that turns the superficial velocity into the liquid's own and tells when
//! the dendrites hold a bifilm, the porosity a bifilm's pore origins grow into).

use castfmu_core::casting::porosity::MASS_FRACTION_PER_CC_100G;
use castfmu_core::casting::solidification::EnthalpyTable;
use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_fmi2::grid::{Grid, GridField, GridPoint};
use castfmu_fmi2::model::ValueReference;
use castfmu_fmi2::variables::{Causality, Initial, ScalarVariable, Variability, VariableKind};

/// The sampling window: `window.T[i,j]`, `window.u[i,j]`, `window.v[i,j]`,
/// `window.liquid_fraction[i,j]`, `window.porosity[i,j]` on the exchange grid, in
/// that field order.
pub const WINDOW: Grid = Grid {
    fields: &[
        GridField {
            name: "window.T",
            base: 10_000,
            unit: "K",
            what: "Temperature at window",
        },
        GridField {
            name: "window.u",
            base: 20_000,
            unit: "m/s",
            what: "Superficial liquid velocity along x (zero without flow) at window",
        },
        GridField {
            name: "window.v",
            base: 30_000,
            unit: "m/s",
            what: "Superficial liquid velocity along y (zero without flow) at window",
        },
        GridField {
            name: "window.liquid_fraction",
            base: 40_000,
            unit: "1",
            what: "Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window",
        },
        GridField {
            name: "window.porosity",
            base: 50_000,
            unit: "1",
            what:
                "Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window",
        },
    ],
    causality: Causality::Output,
    initial: Some(Initial::Calculated),
    start: None,
    span: "spanning window.x0 .. x0 + width, window.y0 .. y0 + height",
};
/// The temperature field (K) of [`WINDOW`].
pub const WINDOW_T: usize = 0;
/// The liquid-fraction field of [`WINDOW`].
pub const WINDOW_LIQUID_FRACTION: usize = 3;

/// Every output of the FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    ProbeTemperature,
    ProbeLiquidFraction,
    ProbeCoolingRate,
    ProbeGradient,
    ProbeSolidificationTime,
    ProbeNiyama,
    SolidFraction,
    Enthalpy,
    BoundaryHeat,
    MinNiyama,
    SolidificationEnd,
    FullySolid,
    Substeps,
    ProbeVelocityX,
    ProbeVelocityY,
    ProbePressure,
    MaxSpeed,
    AdvectedHeat,
    ProbeSegregationSi,
    ProbeSegregationMg,
    MaxSegregationSi,
    MinSegregationSi,
    FedVolume,
    UnfedVolume,
    ProbePorosity,
    ProbePoreDiameter,
    ProbeHydrogen,
    MeanPorosity,
    MaxPorosity,
    PoreHydrogen,
    DissolvedHydrogen,
    FedHydrogen,
    /// A variable of the [`WINDOW`].
    Window(GridPoint),
}

/// (output, value reference, name, unit, description) of the scalar outputs.
const SCALARS: [(Output, ValueReference, &str, &str, &str); 32] = [
    (Output::ProbeTemperature, 1, "probe.T", "K", "Temperature at the probe"),
    (Output::ProbeLiquidFraction, 2, "probe.liquid_fraction", "1", "Liquid volume fraction g_l at the probe"),
    (Output::ProbeCoolingRate, 3, "probe.cooling_rate", "K/s", "Local cooling rate -dT/dt at the probe"),
    (Output::ProbeGradient, 4, "probe.gradient", "K/m", "Thermal gradient |grad T| at the probe"),
    (Output::ProbeSolidificationTime, 5, "probe.solidification_time", "s", "Local solidification time at the probe (liquidus to end of solidification; -1 until solid)"),
    (Output::ProbeNiyama, 6, "probe.niyama", "K0.5.s0.5/m", "Niyama criterion G/sqrt(-dT/dt) at the probe, taken when it passes T_sol + 0.1 (T_liq - T_sol); -1 until then"),
    (Output::SolidFraction, 20, "casting.solid_fraction", "1", "Solid volume fraction of the whole casting"),
    (Output::Enthalpy, 21, "casting.enthalpy", "J/m", "Total enthalpy of the casting per metre of depth (PHYSICS.md (2.3))"),
    (Output::BoundaryHeat, 22, "casting.boundary_heat_in", "J/m", "Heat that entered through the walls since the start, per metre of depth (negative when cooling)"),
    (Output::MinNiyama, 23, "casting.min_niyama", "K0.5.s0.5/m", "Lowest Niyama value over the cells evaluated so far (-1 until the first)"),
    (Output::SolidificationEnd, 24, "casting.solidification_end", "s", "Time at which the whole casting became solid (-1 until then)"),
    (Output::FullySolid, 25, "casting.fully_solid", "", "The whole casting is solid"),
    (Output::Substeps, 26, "solver.substeps", "", "Internal sub-steps taken by the last fmi2DoStep"),
    (Output::ProbeVelocityX, 7, "probe.u", "m/s", "Superficial liquid velocity u = g_l v_l along x at the probe (zero without flow)"),
    (Output::ProbeVelocityY, 8, "probe.v", "m/s", "Superficial liquid velocity along y at the probe (zero without flow)"),
    (Output::ProbePressure, 9, "probe.pressure", "Pa", "Pressure at the probe: the flow solution, or without flow the metallostatic pressure below the open top"),
    (Output::MaxSpeed, 27, "casting.max_speed", "m/s", "Largest superficial liquid speed in the casting"),
    (Output::AdvectedHeat, 28, "casting.advected_heat_in", "J/m", "Heat carried into the casting by the liquid flow since the start, per metre of depth"),
    (Output::ProbeSegregationSi, 10, "probe.segregation_si", "wt%", "Si macrosegregation (mixture concentration - nominal) at the probe (zero unless Si is transported)"),
    (Output::ProbeSegregationMg, 11, "probe.segregation_mg", "wt%", "Mg macrosegregation at the probe (zero unless Mg is transported)"),
    (Output::MaxSegregationSi, 29, "casting.max_segregation_si", "wt%", "Largest Si macrosegregation in the casting"),
    (Output::MinSegregationSi, 30, "casting.min_segregation_si", "wt%", "Smallest (most negative) Si macrosegregation in the casting"),
    (Output::FedVolume, 31, "casting.fed_volume", "m2", "Melt volume fed through open walls since the start, per metre of depth"),
    (Output::UnfedVolume, 32, "casting.unfed_shrinkage", "m2", "Shrinkage of liquid pockets cut off from every opening since the start, per metre of depth (where shrinkage porosity forms)"),
    (Output::ProbePorosity, 12, "probe.porosity", "1", "Hydrogen pore volume fraction N V_P at the probe (PHYSICS.md (2.11) integrand; zero when physics.porosity is off)"),
    (Output::ProbePoreDiameter, 13, "probe.pore_diameter", "m", "Mean pore diameter in the cell containing the probe (zero when physics.porosity is off or before a pore originated there)"),
    (Output::ProbeHydrogen, 14, "probe.hydrogen", "cc/100g", "Hydrogen dissolved in the liquid at the probe, C_l,H, cc(STP) per 100 g (zero unless physics.solutes.h)"),
    (Output::MeanPorosity, 33, "casting.porosity", "1", "Porosity of the whole casting f_P = (1/V) integral of N V_P (PHYSICS.md (2.11); zero when physics.porosity is off)"),
    (Output::MaxPorosity, 34, "casting.max_porosity", "1", "Largest pore volume fraction of any cell (zero when physics.porosity is off)"),
    (Output::PoreHydrogen, 35, "casting.pore_hydrogen", "kg/m", "Hydrogen held in the pores per metre of depth: with the dissolved hydrogen it closes the hydrogen balance (2.12) (zero when physics.porosity is off)"),
    (Output::DissolvedHydrogen, 36, "casting.dissolved_hydrogen", "kg/m", "Hydrogen dissolved in liquid and solid per metre of depth (zero unless physics.solutes.h)"),
    (Output::FedHydrogen, 37, "casting.fed_hydrogen", "kg/m", "Hydrogen carried in by the melt fed through open walls since the start, per metre of depth: dissolved + pores - fed is the hydrogen at t = 0 (2.12)"),
];

impl Output {
    /// Every output, scalars first, then the window in value-reference order.
    pub fn all() -> impl Iterator<Item = Output> {
        SCALARS
            .iter()
            .map(|s| s.0)
            .chain(WINDOW.points().map(Output::Window))
    }

    pub fn value_reference(self) -> ValueReference {
        match self {
            Output::Window(p) => WINDOW.value_reference(p),
            scalar => SCALARS
                .iter()
                .find(|s| s.0 == scalar)
                .map(|s| s.1)
                // Every scalar variant is listed in SCALARS (tested below).
                .unwrap_or(0),
        }
    }

    pub fn from_vr(vr: ValueReference) -> Option<Output> {
        if let Some(p) = WINDOW.from_vr(vr) {
            return Some(Output::Window(p));
        }
        SCALARS.iter().find(|s| s.1 == vr).map(|s| s.0)
    }

    /// The structured name, 1-based window indices: `window.T[3,7]`.
    pub fn name(self) -> String {
        match self {
            Output::Window(p) => WINDOW.name(p),
            scalar => SCALARS
                .iter()
                .find(|s| s.0 == scalar)
                .map(|s| s.2.to_string())
                .unwrap_or_default(),
        }
    }

    pub fn is_real(self) -> bool {
        !matches!(self, Output::FullySolid | Output::Substeps)
    }

    pub fn variable(self) -> ScalarVariable {
        if let Output::Window(p) = self {
            return WINDOW.variable(p);
        }
        let (unit, description) = SCALARS
            .iter()
            .find(|s| s.0 == self)
            .map(|s| (s.3, s.4))
            .unwrap_or_default();
        let kind = match self {
            Output::FullySolid => VariableKind::Boolean { start: None },
            Output::Substeps => VariableKind::Integer {
                start: None,
                min: None,
                max: None,
            },
            _ => VariableKind::Real {
                unit: castfmu_fmi2::units::fmi_unit(unit),
                start: None,
                min: None,
                max: None,
            },
        };
        let variability = match self {
            Output::FullySolid | Output::Substeps => Variability::Discrete,
            _ => Variability::Continuous,
        };
        ScalarVariable {
            name: self.name(),
            value_reference: self.value_reference(),
            description: description.to_string(),
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            kind,
        }
    }

    /// Position of this output in [`Output::all`] and in [`output_values`].
    pub fn index(self) -> usize {
        match self {
            Output::Window(p) => SCALARS.len() + WINDOW.position(p),
            // Every scalar variant is listed in SCALARS (tested below).
            scalar => SCALARS.iter().position(|s| s.0 == scalar).unwrap_or(0),
        }
    }

    /// The value before the simulation is built (initialization mode): the uniform
    /// initial state of the configuration.
    pub fn initial_value(self, config: &CastingConfig) -> f64 {
        let liquid_fraction = || {
            let table = EnthalpyTable::new(&config.alloy.to_alloy());
            table
                .state(table.enthalpy(config.initial.temperature))
                .liquid_fraction
        };
        match self {
            Output::ProbeTemperature
            | Output::Window(GridPoint {
                field: WINDOW_T, ..
            }) => config.initial.temperature,
            Output::ProbePressure => {
                config.flow.ambient_pressure
                    + config.alloy.rho_l
                        * config.flow.gravity
                        * (config.domain.height - config.probe.y)
            }
            Output::ProbeLiquidFraction
            | Output::Window(GridPoint {
                field: WINDOW_LIQUID_FRACTION,
                ..
            }) => liquid_fraction(),
            // The melt starts at the nominal hydrogen c0 (above the liquidus; a mushy
            // start enriches the liquid, which only the built simulation computes).
            Output::ProbeHydrogen if config.physics.solutes.h => config.alloy.h.c0,
            Output::SolidFraction => 1.0 - liquid_fraction(),
            Output::SolidificationEnd
            | Output::MinNiyama
            | Output::ProbeNiyama
            | Output::ProbeSolidificationTime => -1.0,
            _ => 0.0,
        }
    }
}

/// Every output's value from a running simulation, in [`Output::all`] order
/// (Boolean and Integer outputs as 0/1 and counts). Computed once per
/// communication step: a getter then only reads, however many outputs the master asks
/// for (the window alone is 231 of them).
///
/// `start_time` is the FMU's start (the simulation counts from 0).
pub fn output_values(sim: &CastingSimulation, start_time: f64, substeps: i32) -> Vec<f64> {
    let probe = sim.probe();
    let totals = sim.totals();
    // Si segregation range in wt% (0, 0 when Si is not transported).
    let si_range = sim
        .segregation_range("Si")
        .map_or((0.0, 0.0), |(lo, hi)| (100.0 * lo, 100.0 * hi));
    let (probe_x, probe_y) = (sim.config().probe.x, sim.config().probe.y);
    // Pore volume fractions are >= 0: 0 is also the value without porosity.
    let max_porosity = sim
        .porosity()
        .map_or(0.0, |f| f.into_iter().fold(0.0, f64::max));
    let mut values: Vec<f64> = SCALARS
        .iter()
        .map(|s| match s.0 {
            Output::ProbeTemperature => probe.temperature,
            Output::ProbeLiquidFraction => probe.liquid_fraction,
            Output::ProbeCoolingRate => probe.cooling_rate,
            Output::ProbeGradient => probe.gradient,
            Output::ProbeSolidificationTime => probe.solidification_time,
            Output::ProbeNiyama => probe.niyama,
            Output::SolidFraction => totals.solid_fraction,
            Output::Enthalpy => totals.enthalpy,
            Output::BoundaryHeat => totals.boundary_heat_in,
            Output::MinNiyama => totals.min_niyama,
            Output::SolidificationEnd if totals.solidification_end_time < 0.0 => -1.0,
            Output::SolidificationEnd => start_time + totals.solidification_end_time,
            Output::FullySolid => f64::from(u8::from(totals.fully_solid)),
            Output::Substeps => f64::from(substeps),
            Output::ProbeVelocityX => probe.velocity[0],
            Output::ProbeVelocityY => probe.velocity[1],
            Output::ProbePressure => probe.pressure,
            Output::MaxSpeed => sim.max_speed(),
            Output::AdvectedHeat => totals.advected_heat_in,
            Output::ProbeSegregationSi => {
                100.0 * sim.segregation_at("Si", sim.config().probe.x, sim.config().probe.y)
            }
            Output::ProbeSegregationMg => {
                100.0 * sim.segregation_at("Mg", sim.config().probe.x, sim.config().probe.y)
            }
            Output::MaxSegregationSi => si_range.1,
            Output::MinSegregationSi => si_range.0,
            Output::FedVolume => sim.feeding().0,
            Output::UnfedVolume => sim.feeding().1,
            Output::ProbePorosity => sim.porosity_at(probe_x, probe_y),
            Output::ProbePoreDiameter => sim.pore_diameter_at(probe_x, probe_y),
            Output::ProbeHydrogen => probe_hydrogen(sim, probe_x, probe_y),
            Output::MeanPorosity => sim.mean_porosity(),
            Output::MaxPorosity => max_porosity,
            Output::PoreHydrogen => sim.pore_hydrogen_mass(),
            Output::DissolvedHydrogen => sim.solute_mass("H").unwrap_or(0.0),
            Output::FedHydrogen => sim.solute_boundary_inflow("H").unwrap_or(0.0),
            Output::Window(..) => f64::NAN,
        })
        .collect();
    values.extend(window_values(sim));
    values
}

/// The [`WINDOW`] fields from a running simulation, in value-reference order (the
/// tail of [`output_values`], recomputed alone when a master moves the window).
pub fn window_values(sim: &CastingSimulation) -> Vec<f64> {
    let mut values = sim.window_temperature();
    let velocity = sim.window_velocity();
    values.extend(velocity.iter().map(|v| v[0]));
    values.extend(velocity.iter().map(|v| v[1]));
    values.extend(sim.window_liquid_fraction());
    values.extend(sim.window_porosity());
    values
}

/// Index of the first [`WINDOW`] value in [`output_values`].
pub const WINDOW_START: usize = SCALARS.len();

/// Dissolved hydrogen in the liquid at (x, y), bilinear among cell centres
/// (cc/100g; 0 when hydrogen is not transported).
pub fn probe_hydrogen(sim: &CastingSimulation, x: f64, y: f64) -> f64 {
    sim.liquid_concentration("H").map_or(0.0, |c| {
        let mass_fraction: f64 = sim
            .mesh()
            .bilinear(x, y)
            .iter()
            .map(|&(k, a)| a * c[k])
            .sum();
        mass_fraction / MASS_FRACTION_PER_CC_100G
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use castfmu_core::exchange::{GRID_NX, GRID_NY};

    #[test]
    fn value_references_are_unique_and_round_trip() {
        let mut seen = std::collections::HashSet::new();
        for o in Output::all() {
            let vr = o.value_reference();
            assert!(vr != 0, "{o:?} has no value reference");
            assert!(seen.insert(vr), "{o:?} reuses vr {vr}");
            assert_eq!(Output::from_vr(vr), Some(o));
            assert_eq!(Output::all().nth(o.index()), Some(o));
        }
        assert_eq!(seen.len(), SCALARS.len() + WINDOW.len());
    }

    #[test]
    fn window_names_are_one_based_structured() {
        let first = GridPoint {
            field: WINDOW_T,
            i: 0,
            j: 0,
        };
        assert_eq!(Output::Window(first).name(), "window.T[1,1]");
        let last = Output::all().last().map(Output::name);
        assert_eq!(last, Some(format!("window.porosity[{GRID_NX},{GRID_NY}]")));
    }
}
