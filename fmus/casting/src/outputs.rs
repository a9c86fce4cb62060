//! The outputs of Casting.fmu: probe scalars, casting-wide results and the sampling
//! window `window.T[i,j]` (DESIGN.md "Exchanging fields").

use castfmu_core::solidification::EnthalpyTable;
use castfmu_core::{CastingConfig, CastingSimulation};
use castfmu_fmi2::model::ValueReference;
use castfmu_fmi2::variables::{Causality, Initial, ScalarVariable, Variability, VariableKind};

/// Window grid points along x (i = 1..=WINDOW_NX in the variable names).
pub const WINDOW_NX: usize = 11;
/// Window grid points along y (j = 1..=WINDOW_NY).
pub const WINDOW_NY: usize = 21;

/// Value reference of `window.T[1,1]`; `window.T[i,j]` is
/// `WINDOW_T_VR_BASE + (i-1) + (j-1)·WINDOW_NX`.
pub const WINDOW_T_VR_BASE: ValueReference = 10_000;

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
    /// `window.T[i,j]` with 0-based (i, j).
    WindowTemperature(usize, usize),
}

/// (output, value reference, name, unit, description) of the scalar outputs.
const SCALARS: [(Output, ValueReference, &str, &str, &str); 13] = [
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
];

impl Output {
    /// Every output, scalars first, then the window in value-reference order.
    pub fn all() -> impl Iterator<Item = Output> {
        SCALARS.iter().map(|s| s.0).chain(
            (0..WINDOW_NY)
                .flat_map(|j| (0..WINDOW_NX).map(move |i| Output::WindowTemperature(i, j))),
        )
    }

    pub fn value_reference(self) -> ValueReference {
        match self {
            Output::WindowTemperature(i, j) => {
                WINDOW_T_VR_BASE + (i + j * WINDOW_NX) as ValueReference
            }
            scalar => SCALARS
                .iter()
                .find(|s| s.0 == scalar)
                .map(|s| s.1)
                // Every scalar variant is listed in SCALARS (tested below).
                .unwrap_or(0),
        }
    }

    pub fn from_vr(vr: ValueReference) -> Option<Output> {
        if let Some(k) = vr.checked_sub(WINDOW_T_VR_BASE) {
            let k = k as usize;
            return (k < WINDOW_NX * WINDOW_NY)
                .then_some(Output::WindowTemperature(k % WINDOW_NX, k / WINDOW_NX));
        }
        SCALARS.iter().find(|s| s.1 == vr).map(|s| s.0)
    }

    /// The structured name, 1-based window indices: `window.T[3,7]`.
    pub fn name(self) -> String {
        match self {
            Output::WindowTemperature(i, j) => format!("window.T[{},{}]", i + 1, j + 1),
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
        let (unit, description) = match self {
            Output::WindowTemperature(i, j) => (
                "K",
                format!(
                    "Temperature at window grid point ({}, {}) of {WINDOW_NX} × {WINDOW_NY} \
                     spanning window.x0 .. x0 + width, window.y0 .. y0 + height",
                    i + 1,
                    j + 1
                ),
            ),
            scalar => SCALARS
                .iter()
                .find(|s| s.0 == scalar)
                .map(|s| (s.3, s.4.to_string()))
                .unwrap_or_default(),
        };
        let kind = match self {
            Output::FullySolid => VariableKind::Boolean { start: None },
            Output::Substeps => VariableKind::Integer {
                start: None,
                min: None,
                max: None,
            },
            _ => VariableKind::Real {
                unit: crate::units::fmi_unit(unit),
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
            description,
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            kind,
        }
    }

    /// Position of this output in [`Output::all`] and in [`output_values`].
    pub fn index(self) -> usize {
        match self {
            Output::WindowTemperature(i, j) => SCALARS.len() + i + j * WINDOW_NX,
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
            Output::ProbeTemperature | Output::WindowTemperature(..) => config.initial.temperature,
            Output::ProbeLiquidFraction => liquid_fraction(),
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
            Output::WindowTemperature(..) => f64::NAN,
        })
        .collect();
    values.extend(sim.window_temperature());
    values
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(seen.len(), SCALARS.len() + WINDOW_NX * WINDOW_NY);
    }

    #[test]
    fn window_names_are_one_based_structured() {
        assert_eq!(Output::WindowTemperature(0, 0).name(), "window.T[1,1]");
        assert_eq!(
            Output::WindowTemperature(WINDOW_NX - 1, WINDOW_NY - 1).name(),
            format!("window.T[{WINDOW_NX},{WINDOW_NY}]")
        );
    }
}
