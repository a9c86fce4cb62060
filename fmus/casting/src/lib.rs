//! Casting.fmu: the casting-scale model of PHYSICS.md part A behind the generic
//! FMI 2.0 co-simulation layer.
//!
//! This crate is thin on purpose: the variable table is generated from the core's
//! parameter registry ([`castfmu_core::casting::casting_params`], variable name = scene key)
//! plus the outputs declared in [`outputs`]; get/set map value references onto the
//! one [`CastingConfig`] struct that scene files fill too, and `fmi2DoStep` calls
//! [`CastingSimulation::advance`], the same function `castfmu run` calls, so that a
//! run through the FMU and a native run agree bit for bit on the same step grid.
//!
//! Inputs: the bifilm feedback [`origins`] (`origin.x`, `origin.y`,
//! `origin.density`), pore origins an external model adds in the window; their
//! semantics and refusals are documented there. The window's placement is tunable
//! (docs/FMI.md "Casting.fmu: the moving window").

pub mod origins;
pub mod outputs;

use castfmu_core::casting::{casting_params, CastingConfig, CastingParam, CastingSimulation};
use castfmu_core::config::{ParamKind, ParamValue};
use castfmu_core::exchange::{GRID_NX, GRID_NY};
use castfmu_fmi2::model::{
    Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, ValueReference, VariableError,
};
use castfmu_fmi2::params::{self, ParameterTable};
use castfmu_fmi2::units;
use castfmu_fmi2::variables::{DefaultExperiment, LogCategory, ModelInfo};
use serde::{Deserialize, Serialize};

use origins::{OriginInput, PoreOrigins};
use outputs::Output;

/// The registry keys the FMU does not expose: the window's sampling grid is the
/// structure of the FMU's outputs (`window.T[i,j]`), fixed at
/// [`GRID_NX`] × [`GRID_NY`] in modelDescription.xml.
const STRUCTURAL_KEYS: [&str; 2] = ["window.nx", "window.ny"];

/// The window's placement, tunable: a master following bifilms through the casting
/// moves the window between steps and reads the fields where each one is
/// (docs/FMI.md "Casting.fmu: the moving window").
const WINDOW_KEYS: [&str; 4] = ["window.x0", "window.y0", "window.width", "window.height"];

/// The parameters the FMU exposes: the registry less [`STRUCTURAL_KEYS`].
pub fn parameters() -> &'static ParameterTable<CastingConfig> {
    static PARAMS: std::sync::OnceLock<ParameterTable<CastingConfig>> = std::sync::OnceLock::new();
    PARAMS.get_or_init(|| {
        ParameterTable::new(casting_params(), &STRUCTURAL_KEYS).with_tunable(&WINDOW_KEYS)
    })
}

/// The configuration the FMU starts from: the registry defaults (the A356 plate)
/// with the window grid of the FMU's outputs.
pub fn start_config() -> CastingConfig {
    let mut config = CastingConfig::default();
    config.window.nx = GRID_NX as u32;
    config.window.ny = GRID_NY as u32;
    config
}

/// The Casting model: its configuration (the parameters) and, after
/// initialization, the simulation. The whole value is the FMU state.
#[derive(Clone, Serialize, Deserialize)]
pub struct CastingModel {
    config: CastingConfig,
    simulation: Option<CastingSimulation>,
    /// Every output after the last step ([`outputs::output_values`]); empty before
    /// initialization.
    outputs: Vec<f64>,
    /// `fmi2SetupExperiment`'s start time: the simulation counts from 0, outputs that
    /// are instants (the end of solidification) add this.
    start_time: f64,
    /// The bifilm feedback inputs and the pore origins already added.
    origins: PoreOrigins,
    /// Why the window last set in step mode cannot be sampled (it leaves the
    /// casting); the window outputs and fmi2DoStep are refused until it is mended.
    #[serde(default)]
    window_error: Option<String>,
}

impl CastingModel {
    fn wrong_type(vr: ValueReference, expected: &'static str) -> VariableError {
        Self::model_info().wrong_type(vr, expected)
    }

    /// Applies the window of the configuration to the running simulation and
    /// samples it there; a window outside the casting is remembered as the reason the
    /// window outputs and the next step are refused.
    fn move_window(&mut self) {
        let Some(sim) = self.simulation.as_mut() else {
            return;
        };
        match sim.set_window(&self.config.window) {
            Ok(()) => {
                self.window_error = None;
                let values = outputs::window_values(sim);
                self.outputs.truncate(outputs::WINDOW_START);
                self.outputs.extend(values);
            }
            Err(e) => {
                self.window_error = Some(format!(
                    "the window set in step mode cannot be sampled: {e}; set window.x0, \
                     window.y0, window.width and window.height to a rectangle inside the \
                     casting"
                ))
            }
        }
    }
}

/// The registry's description plus the meaning of enumeration codes.
fn param_description(spec: &CastingParam) -> String {
    if let Some(codes) = params::codes_text(spec) {
        return format!("{} ({codes})", spec.description);
    }
    match spec.kind {
        ParamKind::Real {
            zero_is_preset: true,
            ..
        } => {
            format!("{} (0 = from preset)", spec.description)
        }
        _ => spec.description.to_string(),
    }
}

/// The units of the variables, in the order of the UnitDefinitions.
const UNITS: [&str; 28] = [
    "1",
    "m",
    "s",
    "K",
    "K/s",
    "K/m",
    "kg/m3",
    "J/kg",
    "J/(kg.K)",
    "J/m",
    "W/(m.K)",
    "W/(m2.K)",
    "1/K",
    "m/s",
    "m2",
    "kg/m",
    "N/m",
    "1/m3",
    "m/s2",
    "m2/s",
    "Pa",
    "Pa.s",
    "J/mol",
    "cc/100g",
    "wt%",
    "K/wt%",
    "1/wt%",
    "K0.5.s0.5/m",
];

fn build_model_info() -> ModelInfo {
    let mut variables = parameters().variables(&start_config(), param_description);
    variables.extend(Output::all().map(|o| o.variable()));
    variables.extend(OriginInput::all().map(OriginInput::variable));
    ModelInfo {
        model_name: "Casting".into(),
        model_identifier: "Casting".into(),
        description: "Casting-scale solidification of an A356 plate: energy with latent heat, \
                      multicomponent mushy zone (lever rule or Scheil), eutectic plateau; \
                      cooling rate, thermal gradient, solidification time, Niyama criterion, \
                      optional mushy-zone flow, macrosegregation and hydrogen microporosity \
                      (physics.porosity: pore volume fraction and diameter at the probe, the \
                      casting porosity f_P), and a sampling window of the temperature, \
                      superficial velocity, liquid fraction and porosity fields (PHYSICS.md \
                      part A); window.x0, window.y0, window.width and window.height are \
                      tunable, so a master moves the window between steps. \
                      Inputs origin.x, origin.y, \
                      origin.density: the bifilm feedback, pore origins an external model \
                      adds in the window; origin.density is cumulative (1/m3 requested so \
                      far), each fmi2DoStep adds its increase since the previous step at \
                      (origin.x, origin.y) before advancing; a decrease, a non-finite value, \
                      an increase with physics.porosity off or with the point outside the \
                      window is an fmi2Error that leaves the state untouched"
            .into(),
        version: env!("CARGO_PKG_VERSION").into(),
        units: units::declared_units(&UNITS, &variables),
        log_categories: vec![LogCategory {
            name: "logSolver".into(),
            description: "Solver progress: sub-steps, Newton iterations, step-size cuts".into(),
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: CastingConfig::default().time.end,
            tolerance: None,
            step_size: 1.0,
        }),
        variables,
    }
}

impl Fmi2Model for CastingModel {
    fn model_info() -> &'static ModelInfo {
        static INFO: std::sync::OnceLock<ModelInfo> = std::sync::OnceLock::new();
        INFO.get_or_init(build_model_info)
    }

    fn instantiate() -> Self {
        Self {
            config: start_config(),
            simulation: None,
            outputs: Vec::new(),
            start_time: 0.0,
            origins: PoreOrigins::start(),
            window_error: None,
        }
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, VariableError> {
        let wrong = || Self::wrong_type(vr, "Real");
        if let Some(value) = parameters().get(vr, &self.config, ParamValue::as_real, wrong) {
            return value;
        }
        match Output::from_vr(vr) {
            Some(Output::Window(_)) if self.window_error.is_some() => Err(VariableError::Invalid(
                self.window_error.clone().unwrap_or_default(),
            )),
            Some(output) if output.is_real() => Ok(self
                .outputs
                .get(output.index())
                .copied()
                .unwrap_or_else(|| output.initial_value(&self.config))),
            Some(_) => Err(Self::wrong_type(vr, "Real")),
            None => OriginInput::from_vr(vr)
                .map(|input| self.origins.get(input))
                .ok_or(VariableError::UnknownReference(vr)),
        }
    }

    fn set_real(
        &mut self,
        vr: ValueReference,
        value: f64,
        phase: SetPhase,
    ) -> Result<(), VariableError> {
        if let Some(input) = OriginInput::from_vr(vr) {
            return self
                .origins
                .set(input, value, phase, &self.config)
                .map_err(VariableError::Invalid);
        }
        parameters().set(vr, &mut self.config, ParamValue::Real(value), phase, || {
            Self::wrong_type(vr, "Real")
        })?;
        let moves_window = parameters()
            .at(vr)
            .is_some_and(|spec| WINDOW_KEYS.contains(&spec.key));
        if phase == SetPhase::StepMode && moves_window {
            self.move_window();
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, VariableError> {
        let wrong = || Self::wrong_type(vr, "Integer");
        if let Some(value) = parameters().get(vr, &self.config, ParamValue::as_integer, wrong) {
            return value;
        }
        match Output::from_vr(vr) {
            Some(Output::Substeps) => Ok(self
                .outputs
                .get(Output::Substeps.index())
                .map_or(0, |&n| n as i32)),
            _ => Err(Self::wrong_type(vr, "Integer")),
        }
    }

    fn set_integer(
        &mut self,
        vr: ValueReference,
        value: i32,
        phase: SetPhase,
    ) -> Result<(), VariableError> {
        parameters().set(
            vr,
            &mut self.config,
            ParamValue::Integer(value),
            phase,
            || Self::wrong_type(vr, "Integer"),
        )
    }

    fn get_boolean(&self, vr: ValueReference) -> Result<bool, VariableError> {
        let wrong = || Self::wrong_type(vr, "Boolean");
        if let Some(value) = parameters().get(vr, &self.config, ParamValue::as_boolean, wrong) {
            return value;
        }
        match Output::from_vr(vr) {
            Some(Output::FullySolid) => Ok(self
                .outputs
                .get(Output::FullySolid.index())
                .is_some_and(|&v| v == 1.0)),
            _ => Err(Self::wrong_type(vr, "Boolean")),
        }
    }

    fn set_boolean(
        &mut self,
        vr: ValueReference,
        value: bool,
        phase: SetPhase,
    ) -> Result<(), VariableError> {
        parameters().set(
            vr,
            &mut self.config,
            ParamValue::Boolean(value),
            phase,
            || Self::wrong_type(vr, "Boolean"),
        )
    }

    fn exit_initialization(&mut self, start_time: f64, log: &mut dyn Log) -> Result<(), String> {
        // Origins requested before initialization need the porosity and a point in
        // the window: refused here, where the configuration is final.
        self.origins.request(&self.config)?;
        // `new` validates every parameter together (ranges and cross-field rules).
        let sim = CastingSimulation::new(&self.config).map_err(|e| e.to_string())?;
        self.start_time = start_time;
        let n = self.config.numerics();
        log.log(
            LogLevel::Info,
            "logSolver",
            &format!(
                "Casting initialised at t = {start_time} s: {} × {} cells, internal Δt ≤ {} s, \
                 tolerance {} K",
                n.nx, n.ny, n.dt, n.tolerance
            ),
        );
        self.outputs = outputs::output_values(&sim, start_time, 0);
        self.simulation = Some(sim);
        Ok(())
    }

    fn do_step(&mut self, current: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        let Some(sim) = self.simulation.as_mut() else {
            return StepOutcome::Failed {
                reason: "the simulation was not built: fmi2ExitInitializationMode did not succeed"
                    .into(),
            };
        };
        if let Some(reason) = &self.window_error {
            return StepOutcome::Failed {
                reason: format!("{reason}; nothing was done, the state is kept at t = {current} s"),
            };
        }
        // The bifilm feedback: the increase of the cumulative origin.density goes in
        // before the step; a bad request changes nothing (checked before adding).
        let added = self.origins.request(&self.config).and_then(|request| {
            request
                .map(|r| sim.add_pore_origins(r.x, r.y, r.density).map(|()| r))
                .transpose()
                .map_err(|e| e.to_string())
        });
        match added {
            Ok(Some(r)) => {
                self.origins.mark_applied();
                log.log(
                    LogLevel::Info,
                    "logSolver",
                    &format!(
                        "t = {current} s: {:e} pore origins per m3 added at ({} m, {} m), {:e} \
                         in all",
                        r.density, r.x, r.y, self.origins.applied
                    ),
                );
            }
            Ok(None) => {}
            Err(reason) => {
                return StepOutcome::Failed {
                    reason: format!(
                        "{reason}; nothing was done, the state is kept at t = {current} s"
                    ),
                }
            }
        }
        match sim.advance(h) {
            Ok(report) => {
                let substeps = i32::try_from(report.substeps).unwrap_or(i32::MAX);
                self.outputs = outputs::output_values(sim, self.start_time, substeps);
                if report.substeps > 1 || report.halvings > 0 {
                    log.log(
                        LogLevel::Info,
                        "logSolver",
                        &format!(
                            "t = {current} s + {h} s: {} sub-steps, {} halvings, {} Newton \
                             iterations",
                            report.substeps, report.halvings, report.newton_iterations
                        ),
                    );
                }
                StepOutcome::Completed
            }
            Err(error) => {
                // The outputs show the consistent state the step stopped at.
                self.outputs = outputs::output_values(sim, self.start_time, 0);
                StepOutcome::Discarded {
                    reached_time: error.reached_time(),
                    reason: format!(
                    "the step from t = {current} s by {h} s could not be completed accurately: \
                     {error}; the state is kept at t = {} s (fmi2LastSuccessfulTime): retry with \
                     a smaller communication step or set time.dt",
                    error.reached_time()
                ),
                }
            }
        }
    }
}

#[cfg(feature = "fmu")]
castfmu_fmi2::export_fmi2!(CastingModel);
