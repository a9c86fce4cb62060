//! A minimal model behind the FMI 2.0 layer, and the fixture of its tests: a lumped
//! body cooling by Newton's law,
//!
//! m c dT/dt = −h A (T − T_amb),  so  T(t) = T_amb + (T₀ − T_amb) e^(−t/τ),  τ = m c/(h A),
//!
//! integrated in sub-steps of at most `sub_step` seconds with the exact exponential
//! of each sub-step (so the FMU reproduces the analytic solution to rounding for a
//! constant ambient). A step that would need more than `max_substeps` sub-steps is
//! discarded at the last sub-step reached; `fault` injects a panic or a failure.
//!
//! Built as a cdylib (`cargo build --example cooling`), it is a complete FMU binary.

use std::sync::OnceLock;

use castfmu_fmi2::{
    Causality, DefaultExperiment, Fmi2Model, Initial, Log, LogCategory, LogLevel, ModelInfo,
    ScalarVariable, SetPhase, StepOutcome, UnitDefinition, ValueReference, Variability,
    VariableError, VariableKind,
};
use serde::{Deserialize, Serialize};

/// Value references.
pub mod vr {
    pub const T0: u32 = 0;
    pub const T_AMB: u32 = 1;
    pub const H: u32 = 2;
    pub const AREA: u32 = 3;
    pub const MASS: u32 = 4;
    pub const HEAT_CAPACITY: u32 = 5;
    pub const T: u32 = 6;
    pub const Q: u32 = 7;
    pub const TAU: u32 = 8;
    pub const MAX_SUBSTEPS: u32 = 9;
    pub const FAULT: u32 = 10;
    pub const LABEL: u32 = 11;
    pub const LOG_SUBSTEPS: u32 = 12;
    pub const SUB_STEP: u32 = 13;
    pub const SIGMA: u32 = 14;
}

/// Stefan–Boltzmann constant, W/(m²K⁴): a constant of the table, never settable.
const SIGMA: f64 = 5.670_374_419e-8;

/// The model: parameters, the input, and the state (T, Q).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cooling {
    /// Initial temperature, K.
    pub t0: f64,
    /// Ambient temperature (input), K.
    pub t_amb: f64,
    /// Heat-transfer coefficient (tunable), W/(m²K).
    pub h: f64,
    /// Surface, m².
    pub area: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Specific heat capacity, J/(kg K).
    pub heat_capacity: f64,
    /// Largest internal sub-step, s.
    pub sub_step: f64,
    pub max_substeps: i32,
    /// 0 none, 1 panic in the next step, 2 fail the next step.
    pub fault: i32,
    pub label: String,
    pub log_substeps: bool,
    /// Temperature, K.
    pub t: f64,
    /// Heat given to the ambient since the start, J.
    pub q: f64,
}

impl Cooling {
    /// τ = m c/(h A), s (infinite for h = 0).
    pub fn tau(&self) -> f64 {
        self.mass * self.heat_capacity / (self.h * self.area)
    }

    /// The analytic solution for a constant ambient, K.
    pub fn analytic(t0: f64, t_amb: f64, tau: f64, t: f64) -> f64 {
        t_amb + (t0 - t_amb) * (-t / tau).exp()
    }
}

/// A Real variable: (name, value reference, unit, start, min, description).
type RealRow<'a> = (
    &'a str,
    ValueReference,
    &'a str,
    Option<f64>,
    Option<f64>,
    &'a str,
);

fn real(
    causality: Causality,
    variability: Variability,
    (name, vr, unit, start, min, description): RealRow<'_>,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: description.into(),
        causality,
        variability,
        initial: None,
        kind: VariableKind::Real {
            unit: Some(unit.into()),
            start,
            min,
            max: None,
        },
    }
}

fn unit(name: &str, kg: i32, m: i32, s: i32, k: i32) -> UnitDefinition {
    UnitDefinition {
        name: name.into(),
        kg,
        m,
        s,
        a: 0,
        k,
        mol: 0,
        cd: 0,
        rad: 0,
    }
}

fn build_info() -> ModelInfo {
    use Causality::*;
    use Variability::*;
    let mut variables = vec![
        real(
            Parameter,
            Fixed,
            (
                "body.T0",
                vr::T0,
                "K",
                Some(600.0),
                Some(0.0),
                "Initial temperature of the body",
            ),
        ),
        real(
            Input,
            Continuous,
            (
                "ambient.T",
                vr::T_AMB,
                "K",
                Some(300.0),
                Some(0.0),
                "Ambient temperature",
            ),
        ),
        real(
            Parameter,
            Tunable,
            (
                "surface.h",
                vr::H,
                "W/(m2.K)",
                Some(25.0),
                Some(0.0),
                "Heat-transfer coefficient",
            ),
        ),
        real(
            Parameter,
            Fixed,
            (
                "surface.A",
                vr::AREA,
                "m2",
                Some(0.01),
                Some(1e-12),
                "Surface of the body",
            ),
        ),
        real(
            Parameter,
            Fixed,
            (
                "body.m",
                vr::MASS,
                "kg",
                Some(0.5),
                Some(1e-12),
                "Mass of the body",
            ),
        ),
        real(
            Parameter,
            Fixed,
            (
                "body.c",
                vr::HEAT_CAPACITY,
                "J/(kg.K)",
                Some(900.0),
                Some(1e-12),
                "Specific heat capacity",
            ),
        ),
        real(
            Output,
            Continuous,
            ("body.T", vr::T, "K", None, None, "Temperature of the body"),
        ),
        real(
            Output,
            Continuous,
            (
                "body.Q",
                vr::Q,
                "J",
                None,
                None,
                "Heat given to the ambient since the start",
            ),
        ),
        real(
            CalculatedParameter,
            Fixed,
            (
                "body.tau",
                vr::TAU,
                "s",
                None,
                None,
                "Time constant m c/(h A)",
            ),
        ),
        ScalarVariable {
            name: "solver.maxSubsteps".into(),
            value_reference: vr::MAX_SUBSTEPS,
            description: "Sub-steps allowed per communication step before the step is discarded"
                .into(),
            causality: Parameter,
            variability: Fixed,
            initial: None,
            kind: VariableKind::Integer {
                start: Some(1000),
                min: Some(1),
                max: Some(1_000_000),
            },
        },
        ScalarVariable {
            name: "test.fault".into(),
            value_reference: vr::FAULT,
            description: "Injected fault of the next step: 0 none, 1 panic, 2 failure".into(),
            causality: Parameter,
            variability: Tunable,
            initial: None,
            kind: VariableKind::Integer {
                start: Some(0),
                min: Some(0),
                max: Some(2),
            },
        },
        ScalarVariable {
            name: "body.label".into(),
            value_reference: vr::LABEL,
            description: "A name for the body <free text & \"quotes\">".into(),
            causality: Parameter,
            variability: Fixed,
            initial: None,
            kind: VariableKind::String {
                start: Some("block".into()),
            },
        },
        ScalarVariable {
            name: "solver.logSubsteps".into(),
            value_reference: vr::LOG_SUBSTEPS,
            description: "Log the sub-step count of every step (category logSolver)".into(),
            causality: Parameter,
            variability: Tunable,
            initial: None,
            kind: VariableKind::Boolean { start: Some(false) },
        },
        real(
            Parameter,
            Fixed,
            (
                "solver.subStep",
                vr::SUB_STEP,
                "s",
                Some(0.5),
                Some(1e-9),
                "Largest internal sub-step",
            ),
        ),
        ScalarVariable {
            name: "sigma".into(),
            value_reference: vr::SIGMA,
            description: "Stefan-Boltzmann constant".into(),
            causality: Local,
            variability: Constant,
            initial: None,
            kind: VariableKind::Real {
                unit: Some("W/(m2.K4)".into()),
                start: Some(SIGMA),
                min: None,
                max: None,
            },
        },
    ];
    variables[8].initial = Some(Initial::Calculated);
    ModelInfo {
        model_name: "Cooling".into(),
        model_identifier: "cooling".into(),
        description: "Lumped body cooling by Newton's law (castfmu-fmi2 example and test fixture)"
            .into(),
        version: "1.0".into(),
        units: vec![
            unit("K", 0, 0, 0, 1),
            unit("W/(m2.K)", 1, 0, -3, -1),
            unit("W/(m2.K4)", 1, 0, -3, -4),
            unit("m2", 0, 2, 0, 0),
            unit("kg", 1, 0, 0, 0),
            unit("J/(kg.K)", 0, 2, -2, -1),
            unit("J", 1, 2, -2, 0),
            unit("s", 0, 0, 1, 0),
        ],
        log_categories: vec![LogCategory {
            name: "logSolver".into(),
            description: "Sub-steps of every communication step".into(),
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: 100.0,
            tolerance: None,
            step_size: 1.0,
        }),
        variables,
    }
}

impl Fmi2Model for Cooling {
    fn model_info() -> &'static ModelInfo {
        // An immutable table built once; no mutable global state.
        static INFO: OnceLock<ModelInfo> = OnceLock::new();
        INFO.get_or_init(build_info)
    }

    fn instantiate() -> Self {
        Self {
            t0: 600.0,
            t_amb: 300.0,
            h: 25.0,
            area: 0.01,
            mass: 0.5,
            heat_capacity: 900.0,
            sub_step: 0.5,
            max_substeps: 1000,
            fault: 0,
            label: "block".into(),
            log_substeps: false,
            t: 600.0,
            q: 0.0,
        }
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, VariableError> {
        Ok(match vr {
            vr::T0 => self.t0,
            vr::T_AMB => self.t_amb,
            vr::H => self.h,
            vr::AREA => self.area,
            vr::MASS => self.mass,
            vr::HEAT_CAPACITY => self.heat_capacity,
            vr::T => self.t,
            vr::Q => self.q,
            vr::TAU => self.tau(),
            vr::SUB_STEP => self.sub_step,
            vr::SIGMA => SIGMA,
            _ => return Err(VariableError::UnknownReference(vr)),
        })
    }

    fn set_real(
        &mut self,
        vr: ValueReference,
        value: f64,
        phase: SetPhase,
    ) -> Result<(), VariableError> {
        match vr {
            vr::T0 => {
                self.t0 = value;
                if phase != SetPhase::StepMode {
                    self.t = value;
                }
            }
            vr::T_AMB => self.t_amb = value,
            vr::H => self.h = value,
            vr::AREA => self.area = value,
            vr::MASS => self.mass = value,
            vr::HEAT_CAPACITY => self.heat_capacity = value,
            vr::SUB_STEP => self.sub_step = value,
            _ => return Err(VariableError::UnknownReference(vr)),
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, VariableError> {
        match vr {
            vr::MAX_SUBSTEPS => Ok(self.max_substeps),
            vr::FAULT => Ok(self.fault),
            _ => Err(VariableError::UnknownReference(vr)),
        }
    }

    fn set_integer(
        &mut self,
        vr: ValueReference,
        value: i32,
        _phase: SetPhase,
    ) -> Result<(), VariableError> {
        match vr {
            vr::MAX_SUBSTEPS => self.max_substeps = value,
            vr::FAULT => self.fault = value,
            _ => return Err(VariableError::UnknownReference(vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> Result<bool, VariableError> {
        match vr {
            vr::LOG_SUBSTEPS => Ok(self.log_substeps),
            _ => Err(VariableError::UnknownReference(vr)),
        }
    }

    fn set_boolean(
        &mut self,
        vr: ValueReference,
        value: bool,
        _phase: SetPhase,
    ) -> Result<(), VariableError> {
        match vr {
            vr::LOG_SUBSTEPS => self.log_substeps = value,
            _ => return Err(VariableError::UnknownReference(vr)),
        }
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> Result<String, VariableError> {
        match vr {
            vr::LABEL => Ok(self.label.clone()),
            _ => Err(VariableError::UnknownReference(vr)),
        }
    }

    fn set_string(
        &mut self,
        vr: ValueReference,
        value: &str,
        _phase: SetPhase,
    ) -> Result<(), VariableError> {
        match vr {
            vr::LABEL if value.is_empty() => {
                Err(VariableError::Invalid("the label may not be empty".into()))
            }
            vr::LABEL => {
                self.label = value.into();
                Ok(())
            }
            _ => Err(VariableError::UnknownReference(vr)),
        }
    }

    fn exit_initialization(&mut self, _start_time: f64, log: &mut dyn Log) -> Result<(), String> {
        if self.h == 0.0 {
            log.log(
                LogLevel::Warning,
                "logSolver",
                "surface.h = 0 W/(m2.K): the body never cools",
            );
        }
        self.t = self.t0;
        self.q = 0.0;
        Ok(())
    }

    fn do_step(&mut self, current: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        match self.fault {
            1 => panic!("injected fault in {} at t = {current}", self.label),
            2 => {
                return StepOutcome::Failed {
                    reason: "injected failure".into(),
                }
            }
            _ => {}
        }
        let n = (h / self.sub_step).ceil().max(1.0);
        let allowed = f64::from(self.max_substeps);
        let (substeps, reached, dt) = if n > allowed {
            (allowed, current + allowed * self.sub_step, self.sub_step)
        } else {
            (n, current + h, h / n)
        };
        let tau = self.tau();
        let decay = (-dt / tau).exp();
        for _ in 0..substeps as usize {
            let t_next = self.t_amb + (self.t - self.t_amb) * decay;
            self.q += self.mass * self.heat_capacity * (self.t - t_next);
            self.t = t_next;
        }
        if self.log_substeps {
            log.log(
                LogLevel::Info,
                "logSolver",
                &format!("{substeps} sub-steps of {dt} s from t = {current} s"),
            );
        }
        if n > allowed {
            StepOutcome::Discarded {
                reached_time: reached,
                reason: format!(
                    "a step of {h} s needs {n} sub-steps of at most {} s, solver.maxSubsteps = {}",
                    self.sub_step, self.max_substeps
                ),
            }
        } else {
            StepOutcome::Completed
        }
    }
}

castfmu_fmi2::export_fmi2!(Cooling);
