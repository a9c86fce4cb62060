//! The outputs of Bifilm.fmu (the solid's motion and shape, the flow, the heat, the
//! solver) and its far-field inputs `farfield.u[i,j]`, `farfield.v[i,j]`,
//! `farfield.T[i,j]` (DESIGN.md "Exchanging fields").

use castfmu_core::bifilm::iefgm::{IefgmSimulation, ThermalDiagnostics};
use castfmu_core::bifilm::{BifilmConfig, ShapeKind};
use castfmu_fmi2::grid::{Grid, GridField};
use castfmu_fmi2::model::ValueReference;
use castfmu_fmi2::variables::{Causality, Initial, ScalarVariable, Variability, VariableKind};

/// Every scalar output of the FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    CentroidX,
    CentroidY,
    VelocityX,
    VelocityY,
    Rotation,
    AngularVelocity,
    Area,
    AreaChange,
    FrontalWidth,
    MaxStrain,
    FluidMaxSpeed,
    Reynolds,
    ActionReaction,
    StableStep,
    Time,
    /// Integer: internal coupled steps since the start.
    Substeps,
    ForceX,
    ForceY,
    Torque,
    DragCoefficient,
    LiftCoefficient,
    ForceCvX,
    ForceCvY,
    PressureDifference,
    SolidTemperature,
    HeatContent,
    HeatFlowBottom,
    HeatFlowTop,
    HeatFlowLeft,
    HeatFlowRight,
    AdvectedHeat,
    ThermalBalance,
    RingWallMin,
    RingWallMax,
    RingInnerArea,
    RingInnerAreaChange,
    ReynoldsHeight,
}

/// (output, value reference, name, unit, description).
pub const OUTPUTS: [(Output, ValueReference, &str, &str, &str); 37] = [
    (
        Output::CentroidX,
        1,
        "solid.centroid_x",
        "m",
        "Centroid of the solid (area-weighted particle mean), x",
    ),
    (
        Output::CentroidY,
        2,
        "solid.centroid_y",
        "m",
        "Centroid of the solid, y",
    ),
    (
        Output::VelocityX,
        3,
        "solid.velocity_x",
        "m/s",
        "Mean velocity of the solid, x",
    ),
    (
        Output::VelocityY,
        4,
        "solid.velocity_y",
        "m/s",
        "Mean velocity of the solid, y (negative when falling)",
    ),
    (
        Output::Rotation,
        5,
        "solid.rotation",
        "rad",
        "Rotation angle of the solid since the start (counter-clockwise)",
    ),
    (
        Output::AngularVelocity,
        6,
        "solid.angular_velocity",
        "rad/s",
        "Angular velocity of the solid",
    ),
    (
        Output::Area,
        7,
        "solid.area",
        "m2",
        "Current area of the solid (per metre of depth: m2)",
    ),
    (
        Output::AreaChange,
        8,
        "solid.area_change",
        "1",
        "(A - A0)/A0: incompressibility error of the solid",
    ),
    (
        Output::FrontalWidth,
        9,
        "solid.frontal_width",
        "m",
        "Width of the solid across the fall (x extent of the particles)",
    ),
    (
        Output::MaxStrain,
        10,
        "solid.max_strain",
        "1",
        "Largest principal strain magnitude over the Gauss points",
    ),
    (
        Output::FluidMaxSpeed,
        11,
        "fluid.max_speed",
        "m/s",
        "Largest nodal speed of the fluid",
    ),
    (
        Output::Reynolds,
        12,
        "flow.reynolds",
        "1",
        "Reynolds number rho_f |v| d0 / mu of the solid",
    ),
    (
        Output::ActionReaction,
        13,
        "coupling.action_reaction_residual",
        "1",
        "Relative residual of the total force on fluid + solid in the last step (action-reaction)",
    ),
    (
        Output::StableStep,
        14,
        "solver.stable_step",
        "s",
        "The internal step the coupling scheme would take now",
    ),
    (
        Output::Time,
        15,
        "solver.time",
        "s",
        "Simulated time reached by the model",
    ),
    (
        Output::Substeps,
        16,
        "solver.substeps",
        "",
        "Internal coupled steps taken since the start",
    ),
    (
        Output::ForceX,
        17,
        "solid.force_x",
        "N/m",
        "Hydrodynamic force on the solid beyond hydrostatics, x (per metre of depth), from the interaction force",
    ),
    (
        Output::ForceY,
        18,
        "solid.force_y",
        "N/m",
        "Hydrodynamic force on the solid beyond hydrostatics, y (per metre of depth), from the interaction force",
    ),
    (
        Output::Torque,
        19,
        "solid.torque",
        "N",
        "Hydrodynamic torque on the solid about its centroid (N m per metre of depth), counter-clockwise",
    ),
    (
        Output::DragCoefficient,
        20,
        "solid.drag_coefficient",
        "1",
        "2 force_x / (rho_f U^2 L) with reference.speed U and reference.length L (0 without a reference speed)",
    ),
    (
        Output::LiftCoefficient,
        21,
        "solid.lift_coefficient",
        "1",
        "2 force_y / (rho_f U^2 L) (0 without a reference speed)",
    ),
    (
        Output::ForceCvX,
        22,
        "solid.force_cv_x",
        "N/m",
        "The same force from a control-volume momentum balance around the solid, x (cross-check)",
    ),
    (
        Output::ForceCvY,
        23,
        "solid.force_cv_y",
        "N/m",
        "The same force from a control-volume momentum balance around the solid, y (cross-check)",
    ),
    (
        Output::PressureDifference,
        24,
        "solid.pressure_difference",
        "Pa",
        "p(front) - p(back): the pressure at the solid's left edge minus its right edge on its centre line",
    ),
    (
        Output::SolidTemperature,
        40,
        "solid.temperature",
        "K",
        "Temperature of the liquid at the solid's centroid, the solid's own (physics.thermal; 0 when off)",
    ),
    (
        Output::HeatContent,
        41,
        "thermal.heat_content",
        "J/m",
        "Heat content of the domain, integral of rho c T (physics.thermal; 0 when off)",
    ),
    (
        Output::HeatFlowBottom,
        42,
        "thermal.wall_heat_flow_bottom",
        "W/m",
        "Heat entering the liquid through the bottom wall in the last internal step",
    ),
    (
        Output::HeatFlowTop,
        43,
        "thermal.wall_heat_flow_top",
        "W/m",
        "Heat entering the liquid through the top wall in the last internal step",
    ),
    (
        Output::HeatFlowLeft,
        44,
        "thermal.wall_heat_flow_left",
        "W/m",
        "Heat entering the liquid through the left wall in the last internal step",
    ),
    (
        Output::HeatFlowRight,
        45,
        "thermal.wall_heat_flow_right",
        "W/m",
        "Heat entering the liquid through the right wall in the last internal step",
    ),
    (
        Output::AdvectedHeat,
        46,
        "thermal.advected_heat",
        "W/m",
        "Heat carried in by the flow in the last internal step, -integral of rho c v.grad T",
    ),
    (
        Output::ThermalBalance,
        47,
        "thermal.balance_residual",
        "1",
        "Relative residual of the last internal step's heat balance (dH against dt times the wall and advected heat)",
    ),
    (
        Output::RingWallMin,
        48,
        "ring.wall_min",
        "m",
        "Thinnest wall round the ring bifilm (shape ring; 0 otherwise)",
    ),
    (
        Output::RingWallMax,
        49,
        "ring.wall_max",
        "m",
        "Thickest wall round the ring bifilm (shape ring; 0 otherwise)",
    ),
    (
        Output::RingInnerArea,
        50,
        "ring.inner_area",
        "m2",
        "Area the ring's wall encloses (shape ring; 0 otherwise)",
    ),
    (
        Output::RingInnerAreaChange,
        51,
        "ring.inner_area_change",
        "1",
        "Relative change of the enclosed area since the start: the bifilm's opening (> 0) (shape ring; 0 otherwise)",
    ),
    (
        Output::ReynoldsHeight,
        52,
        "fluid.reynolds_height",
        "1",
        "Reynolds number of the liquid on the domain height, rho_f |v|max H / mu",
    ),
];

/// The far-field inputs `farfield.u[i,j]`, `farfield.v[i,j]` (m/s) on the exchange grid
/// over the domain, in that field order.
pub const FARFIELD: Grid = Grid {
    fields: &[
        GridField {
            name: "farfield.u",
            base: 20_000,
            unit: "m/s",
            what: "Far-field fluid velocity, x component, at",
        },
        GridField {
            name: "farfield.v",
            base: 30_000,
            unit: "m/s",
            what: "Far-field fluid velocity, y component, at",
        },
        GridField {
            name: "farfield.T",
            base: 40_000,
            unit: "K",
            what: "Far-field temperature (the thermal walls of kind farfield; start 550 K) at",
        },
    ],
    causality: Causality::Input,
    initial: None,
    start: Some(0.0),
    span: "spanning [0, domain.width] × [0, domain.height]; the wall velocities when \
           farfield.enabled, the wall temperatures of the thermal walls of kind farfield",
};

impl Output {
    /// Every output, in value-reference order.
    pub fn all() -> impl Iterator<Item = Output> {
        OUTPUTS.iter().map(|o| o.0)
    }

    fn row(
        self,
    ) -> &'static (
        Output,
        ValueReference,
        &'static str,
        &'static str,
        &'static str,
    ) {
        // Every variant is listed in OUTPUTS (tested below), so the search succeeds.
        let k = OUTPUTS.iter().position(|o| o.0 == self).unwrap_or(0);
        &OUTPUTS[k]
    }

    pub fn value_reference(self) -> ValueReference {
        self.row().1
    }

    pub fn from_vr(vr: ValueReference) -> Option<Output> {
        OUTPUTS.iter().find(|o| o.1 == vr).map(|o| o.0)
    }

    pub fn name(self) -> &'static str {
        self.row().2
    }

    /// Position in [`Output::all`] and in [`output_values`].
    pub fn index(self) -> usize {
        OUTPUTS.iter().position(|o| o.0 == self).unwrap_or(0)
    }

    pub fn is_real(self) -> bool {
        self != Output::Substeps
    }

    pub fn variable(self) -> ScalarVariable {
        let (_, vr, name, unit, description) = *self.row();
        let (kind, variability) = if self.is_real() {
            (
                VariableKind::Real {
                    unit: castfmu_fmi2::units::fmi_unit(unit),
                    start: None,
                    min: None,
                    max: None,
                },
                Variability::Continuous,
            )
        } else {
            (
                VariableKind::Integer {
                    start: None,
                    min: None,
                    max: None,
                },
                Variability::Discrete,
            )
        };
        ScalarVariable {
            name: name.to_string(),
            value_reference: vr,
            description: description.to_string(),
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            kind,
        }
    }

    /// The value before the simulation is built: the solid at rest at its initial
    /// position, with its nominal area.
    pub fn initial_value(self, config: &BifilmConfig, start_time: f64) -> f64 {
        let s = &config.solid;
        match self {
            Output::CentroidX => s.centre_x,
            Output::CentroidY => s.centre_y,
            Output::Area => match s.shape {
                ShapeKind::Disk => 0.25 * std::f64::consts::PI * s.size * s.size,
                ShapeKind::Square => s.size * s.size,
                ShapeKind::Ring => castfmu_core::bifilm::efg::SolidShape::area(&config.ring()),
            },
            Output::RingWallMin | Output::RingWallMax if s.shape == ShapeKind::Ring => s.wall,
            Output::RingInnerArea if s.shape == ShapeKind::Ring => config.ring().inner_area(),
            Output::FrontalWidth => s.size,
            Output::Time => start_time,
            Output::SolidTemperature if config.physics.thermal => {
                config.thermal.initial_temperature
            }
            Output::HeatContent if config.physics.thermal => {
                config.fluid.density
                    * config.thermal.specific_heat
                    * config.thermal.initial_temperature
                    * config.domain.width
                    * config.domain.height
            }
            _ => 0.0,
        }
    }
}

/// Every output's value from a running simulation, in [`Output::all`] order (the
/// Integer sub-step count as a float), `scales` the reference speed and length of the
/// force coefficients ([`BifilmConfig::coefficient_scales`]). Computed once per
/// communication step.
pub fn output_values(sim: &IefgmSimulation, scales: Option<[f64; 2]>, start_time: f64) -> Vec<f64> {
    let d = sim.diagnostics();
    let f = d.body_force;
    let rho = sim.fluid().properties().density;
    // C = 2 F / (ρf U² L) (Schäfer–Turek 1996); 0 without a reference speed.
    let coefficient = |force: f64| scales.map_or(0.0, |[u, l]| 2.0 * force / (rho * u * u * l));
    Output::all()
        .map(|o| match o {
            Output::CentroidX => d.centroid[0],
            Output::CentroidY => d.centroid[1],
            Output::VelocityX => d.velocity[0],
            Output::VelocityY => d.velocity[1],
            Output::Rotation => d.rotation,
            Output::AngularVelocity => d.angular_velocity,
            Output::Area => d.area,
            Output::AreaChange => d.area_change,
            Output::FrontalWidth => d.frontal_width,
            Output::MaxStrain => d.max_strain,
            Output::FluidMaxSpeed => d.fluid_max_speed,
            Output::Reynolds => d.reynolds,
            Output::ActionReaction => d.action_reaction_residual,
            Output::StableStep => sim.stable_step(),
            Output::Time => start_time + sim.time(),
            Output::Substeps => d.substeps as f64,
            Output::ForceX => f.force[0],
            Output::ForceY => f.force[1],
            Output::Torque => f.torque,
            Output::DragCoefficient => coefficient(f.force[0]),
            Output::LiftCoefficient => coefficient(f.force[1]),
            Output::ForceCvX => f.cv_force[0],
            Output::ForceCvY => f.cv_force[1],
            Output::PressureDifference => f.pressure_difference,
            Output::RingWallMin => d.ring.map_or(0.0, |r| r.wall_min),
            Output::RingWallMax => d.ring.map_or(0.0, |r| r.wall_max),
            Output::RingInnerArea => d.ring.map_or(0.0, |r| r.inner_area),
            Output::RingInnerAreaChange => d.ring.map_or(0.0, |r| r.inner_area_change),
            Output::ReynoldsHeight => d.reynolds_height,
            o => thermal_output(o, d.thermal.as_ref()),
        })
        .collect()
}

/// A thermal output (0 for an isothermal simulation).
fn thermal_output(o: Output, t: Option<&ThermalDiagnostics>) -> f64 {
    let Some(t) = t else {
        return 0.0;
    };
    // Wall::ALL order: bottom, top, left, right.
    let q = t.balance.wall_heat_flow;
    match o {
        Output::SolidTemperature => t.solid_temperature,
        Output::HeatContent => t.heat_content,
        Output::HeatFlowBottom => q[0],
        Output::HeatFlowTop => q[1],
        Output::HeatFlowLeft => q[2],
        Output::HeatFlowRight => q[3],
        Output::AdvectedHeat => t.balance.advected,
        Output::ThermalBalance => t.balance.residual,
        _ => 0.0,
    }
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
            assert!(seen.insert(vr), "{o:?} reuses vr {vr}");
            assert_eq!(Output::from_vr(vr), Some(o));
            assert_eq!(Output::all().nth(o.index()), Some(o));
        }
        for p in FARFIELD.points() {
            let vr = FARFIELD.value_reference(p);
            assert!(seen.insert(vr), "{p:?} reuses vr {vr}");
        }
        assert_eq!(seen.len(), OUTPUTS.len() + 3 * GRID_NX * GRID_NY);
    }
}
