//! Bifilm.fmu: the bifilm-scale Immersed Element-Free Galerkin model of PHYSICS.md
//! part B behind the generic FMI 2.0 co-simulation layer. Thin on purpose: the
//! parameters are the core's registry ([`castfmu_core::bifilm::bifilm_params`],
//! variable name = scene key), the outputs and the far-field inputs are declared in
//! [`outputs`]; `fmi2DoStep` calls [`IefgmSimulation::advance`], the same function
//! `castfmu run` calls, so a run through the FMU and a native run agree bit for bit.
//! How the far field is applied and what a serialized state holds: `docs/FMI.md`,
//! section "Bifilm.fmu".

pub mod outputs;

use castfmu_core::bifilm::iefgm::{IefgmSimulation, IefgmState};
use castfmu_core::bifilm::{bifilm_params, BifilmConfig, BifilmParam, FarField, ThermalWallKind};
use castfmu_core::config::ParamValue;
use castfmu_fmi2::model::{
    Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, ValueReference, VariableError,
};
use castfmu_fmi2::params::{self, ParameterTable};
use castfmu_fmi2::units;
use castfmu_fmi2::variables::{DefaultExperiment, LogCategory, ModelInfo};
use serde::{Deserialize, Serialize};

use outputs::{Output, FARFIELD};

/// The parameters the FMU exposes: the whole registry.
pub fn parameters() -> &'static ParameterTable<BifilmConfig> {
    static PARAMS: std::sync::OnceLock<ParameterTable<BifilmConfig>> = std::sync::OnceLock::new();
    PARAMS.get_or_init(|| ParameterTable::new(bifilm_params(), &[]))
}

/// The configuration the FMU starts from: the registry defaults (the rigid disk of
/// Table 3.1).
pub fn start_config() -> BifilmConfig {
    BifilmConfig::default()
}

/// The Bifilm model: parameters, far-field inputs and, after initialization, the
/// simulation.
#[derive(Clone)]
pub struct BifilmModel {
    config: BifilmConfig,
    /// The inputs as last set by the master.
    farfield: FarField,
    /// The far field the simulation's walls were last set to (`None`: not applied).
    applied: Option<FarField>,
    simulation: Option<IefgmSimulation>,
    /// Every output after the last step ([`outputs::output_values`]); empty before
    /// initialization.
    outputs: Vec<f64>,
    /// `fmi2SetupExperiment`'s start time: the simulation counts from 0.
    start_time: f64,
}

/// The serialised form of [`BifilmModel`] (the payload of an FMU state).
#[derive(Serialize, Deserialize)]
struct Snapshot {
    config: BifilmConfig,
    farfield: FarField,
    applied: Option<FarField>,
    state: Option<IefgmState>,
    outputs: Vec<f64>,
    start_time: f64,
}

impl From<BifilmModel> for Snapshot {
    fn from(m: BifilmModel) -> Self {
        Snapshot {
            state: m.simulation.as_ref().map(IefgmSimulation::state),
            config: m.config,
            farfield: m.farfield,
            applied: m.applied,
            outputs: m.outputs,
            start_time: m.start_time,
        }
    }
}

impl TryFrom<Snapshot> for BifilmModel {
    type Error = String;
    fn try_from(s: Snapshot) -> Result<Self, String> {
        let simulation = match &s.state {
            None => None,
            Some(state) => {
                let mut sim = build_simulation(&s.config, s.applied.as_ref())?;
                sim.restore(state)
                    .map_err(|e| format!("cannot restore the bifilm state: {e}"))?;
                Some(sim)
            }
        };
        Ok(BifilmModel {
            config: s.config,
            farfield: s.farfield,
            applied: s.applied,
            simulation,
            outputs: s.outputs,
            start_time: s.start_time,
        })
    }
}

impl Serialize for BifilmModel {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        Snapshot::from(self.clone()).serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for BifilmModel {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let snapshot = Snapshot::deserialize(deserializer)?;
        BifilmModel::try_from(snapshot).map_err(serde::de::Error::custom)
    }
}

/// Whether the simulation reads the far-field inputs: the velocities with
/// `farfield.enabled`, the temperatures with a thermal wall of kind `farfield`.
fn uses_farfield(config: &BifilmConfig) -> bool {
    let t = &config.thermal;
    config.farfield.enabled
        || (config.physics.thermal
            && [&t.left, &t.right, &t.bottom, &t.top]
                .iter()
                .any(|w| w.kind == ThermalWallKind::Farfield))
}

/// The simulation of a configuration (validated by `setup`), its walls from
/// `farfield` when the far field is enabled.
fn build_simulation(
    config: &BifilmConfig,
    farfield: Option<&FarField>,
) -> Result<IefgmSimulation, String> {
    let setup = match farfield {
        Some(field) => config.setup_with_farfield(field),
        None => config.setup(),
    }
    .map_err(|e| e.to_string())?;
    IefgmSimulation::new(setup).map_err(|e| e.to_string())
}

impl BifilmModel {
    /// The simulation, once initialised (for tests and masters linking the rlib).
    pub fn simulation(&self) -> Option<&IefgmSimulation> {
        self.simulation.as_ref()
    }

    /// The configuration the parameters describe.
    pub fn config(&self) -> &BifilmConfig {
        &self.config
    }

    fn wrong_type(vr: ValueReference, expected: &'static str) -> VariableError {
        Self::model_info().wrong_type(vr, expected)
    }

    fn output(&self, o: Output) -> f64 {
        self.outputs
            .get(o.index())
            .copied()
            .unwrap_or_else(|| o.initial_value(&self.config, self.start_time))
    }

    /// Applies the far-field inputs to the walls when they changed: the velocities
    /// with `farfield.enabled`, the temperatures to the thermal walls of kind
    /// `farfield`.
    fn apply_farfield(&mut self) -> Result<(), String> {
        let Some(sim) = self.simulation.as_mut() else {
            return Ok(());
        };
        if !uses_farfield(&self.config) || self.applied.as_ref() == Some(&self.farfield) {
            return Ok(());
        }
        if self.config.farfield.enabled {
            self.farfield
                .apply(sim)
                .map_err(|e| format!("the far-field inputs cannot be applied as wall data: {e}"))?;
        }
        self.farfield
            .apply_thermal(sim, &self.config)
            .map_err(|e| format!("the far-field temperatures cannot be applied: {e}"))?;
        self.applied = Some(self.farfield.clone());
        Ok(())
    }
}

/// The registry's description plus the meaning of enumeration codes.
fn param_description(spec: &BifilmParam) -> String {
    match params::codes_text(spec) {
        Some(codes) => {
            // "(0 = from preset)" may already be in the text of counts.
            let base = spec.description.trim_end_matches(" (0 = from preset)");
            format!("{base} ({codes})")
        }
        None => spec.description.to_string(),
    }
}

/// The units of the variables, in the order of the UnitDefinitions.
const UNITS: [&str; 21] = [
    "1", "m", "m2", "s", "m/s", "m/s2", "kg/m3", "Pa", "Pa.s", "rad", "rad/s", "N/m", "N", "K",
    "J/m", "W/m", "W/m2", "W/(m.K)", "W/(m2.K)", "J/(kg.K)", "1/K",
];

fn build_model_info() -> ModelInfo {
    let mut variables = parameters().variables(&start_config(), param_description);
    variables.extend(Output::all().map(Output::variable));
    variables.extend(FARFIELD.variables());
    let defaults = start_config();
    ModelInfo {
        model_name: "Bifilm".into(),
        model_identifier: "Bifilm".into(),
        description: "Bifilm-scale fluid-structure interaction by the Immersed Element-Free \
                      Galerkin method: a Q4 penalty/SUPG Navier-Stokes fluid on a fixed mesh, \
                      a meshfree EFG solid (tracer, rigid, Hooke or neo-Hooke) moving on top \
                      of it, coupled by moving least squares; far-field velocities on an \
                      11 x 21 grid as wall data (PHYSICS.md part B)"
            .into(),
        version: env!("CARGO_PKG_VERSION").into(),
        units: units::declared_units(&UNITS, &variables),
        log_categories: vec![LogCategory {
            name: "logSolver".into(),
            description: "Solver progress: internal coupled steps, stable step, far-field updates"
                .into(),
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: defaults.run.end,
            tolerance: None,
            step_size: defaults.output_interval(),
        }),
        variables,
    }
}

impl Fmi2Model for BifilmModel {
    fn model_info() -> &'static ModelInfo {
        static INFO: std::sync::OnceLock<ModelInfo> = std::sync::OnceLock::new();
        INFO.get_or_init(build_model_info)
    }

    fn instantiate() -> Self {
        let config = start_config();
        Self {
            farfield: FarField::at_rest(config.domain.width, config.domain.height),
            config,
            applied: None,
            simulation: None,
            outputs: Vec::new(),
            start_time: 0.0,
        }
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, VariableError> {
        let wrong = || Self::wrong_type(vr, "Real");
        if let Some(value) = parameters().get(vr, &self.config, ParamValue::as_real, wrong) {
            return value;
        }
        if let Some(p) = FARFIELD.from_vr(vr) {
            let values = match p.field {
                0 => &self.farfield.u,
                1 => &self.farfield.v,
                _ => &self.farfield.temperature,
            };
            return Ok(values[p.index()]);
        }
        match Output::from_vr(vr) {
            Some(o) if o.is_real() => Ok(self.output(o)),
            Some(_) => Err(Self::wrong_type(vr, "Real")),
            None => Err(VariableError::UnknownReference(vr)),
        }
    }

    fn set_real(
        &mut self,
        vr: ValueReference,
        value: f64,
        phase: SetPhase,
    ) -> Result<(), VariableError> {
        if let Some(p) = FARFIELD.from_vr(vr) {
            let points = self.farfield.u.len();
            let values = match p.field {
                0 | 1 if !value.is_finite() => {
                    return Err(VariableError::Invalid(format!(
                        "{} = {value} m/s is not allowed: must be a finite velocity",
                        FARFIELD.name(p)
                    )))
                }
                0 => &mut self.farfield.u,
                1 => &mut self.farfield.v,
                _ if !(value.is_finite() && value > 0.0 && value <= 1e4) => {
                    return Err(VariableError::Invalid(format!(
                        "{} = {value} K is not allowed: must be a temperature in (0, 1e4] K",
                        FARFIELD.name(p)
                    )))
                }
                _ => &mut self.farfield.temperature,
            };
            if values.len() != points {
                // A state written before the thermal far field: start from T0.
                *values = vec![self.config.thermal.initial_temperature; points];
            }
            values[p.index()] = value;
            return Ok(());
        }
        parameters().set(vr, &mut self.config, ParamValue::Real(value), phase, || {
            Self::wrong_type(vr, "Real")
        })
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, VariableError> {
        let wrong = || Self::wrong_type(vr, "Integer");
        if let Some(value) = parameters().get(vr, &self.config, ParamValue::as_integer, wrong) {
            return value;
        }
        match Output::from_vr(vr) {
            Some(Output::Substeps) => {
                let n = self.output(Output::Substeps);
                Ok(if n >= i32::MAX as f64 {
                    i32::MAX
                } else {
                    n as i32
                })
            }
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
        parameters()
            .get(vr, &self.config, ParamValue::as_boolean, wrong)
            .unwrap_or_else(|| Err(Self::wrong_type(vr, "Boolean")))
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
        // The grid spans the domain the parameters give.
        self.farfield.width = self.config.domain.width;
        self.farfield.height = self.config.domain.height;
        // The solver starts with the inputs set so far as its walls (`setup`
        // validates every parameter together: ranges and cross-field rules).
        let enabled = uses_farfield(&self.config);
        let sim = build_simulation(&self.config, enabled.then_some(&self.farfield))?;
        self.applied = enabled.then(|| self.farfield.clone());
        self.start_time = start_time;
        let n = self.config.numerics();
        log.log(
            LogLevel::Info,
            "logSolver",
            &format!(
                "Bifilm initialised at t = {start_time} s: {} × {} fluid elements, {} particles, \
                 internal step {} s now (bound {} s), far field {}",
                n.nx,
                n.ny,
                sim.solid().len(),
                sim.stable_step(),
                n.max_step,
                if self.config.farfield.enabled {
                    "on"
                } else {
                    "off"
                }
            ),
        );
        self.simulation = Some(sim);
        self.apply_farfield()?;
        if let Some(sim) = &self.simulation {
            self.outputs =
                outputs::output_values(sim, self.config.coefficient_scales(), start_time);
        }
        Ok(())
    }

    fn do_step(&mut self, current: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        if self.simulation.is_none() {
            return StepOutcome::Failed {
                reason: "the simulation was not built: fmi2ExitInitializationMode did not succeed"
                    .into(),
            };
        }
        if let Err(reason) = self.apply_farfield() {
            return StepOutcome::Failed { reason };
        }
        let start_time = self.start_time;
        let scales = self.config.coefficient_scales();
        let Some(sim) = self.simulation.as_mut() else {
            unreachable!("checked above");
        };
        if let Some(max) = self.config.numerics.max_substeps {
            // The count advance would plan now (core/src/bifilm/iefgm.rs `advance`).
            let needed = (h / sim.stable_step() * (1.0 - 1e-9)).ceil();
            if needed > f64::from(max) {
                return StepOutcome::Discarded {
                    reached_time: current,
                    reason: format!(
                        "the step from t = {current} s by {h} s needs {needed} internal steps of \
                         at most {} s, more than numerics.max_substeps = {max}: nothing was done; \
                         retry with a communication step of at most {} s",
                        sim.stable_step(),
                        f64::from(max) * sim.stable_step()
                    ),
                };
            }
        }
        let before = sim.diagnostics().substeps;
        match sim.advance(h) {
            Ok(_) => {
                self.outputs = outputs::output_values(sim, scales, start_time);
                let taken = sim.diagnostics().substeps - before;
                if taken > 1 {
                    log.log(
                        LogLevel::Info,
                        "logSolver",
                        &format!(
                            "t = {current} s + {h} s: {taken} internal steps (stable step now {} s)",
                            sim.stable_step()
                        ),
                    );
                }
                StepOutcome::Completed
            }
            Err(error) => {
                // The outputs show the consistent state the step stopped at.
                self.outputs = outputs::output_values(sim, scales, start_time);
                let reached = (start_time + error.reached_time).clamp(current, current + h);
                StepOutcome::Discarded {
                    reached_time: reached,
                    reason: format!(
                        "the step from t = {current} s by {h} s could not be completed: {}; the \
                         state is kept at t = {reached} s (fmi2LastSuccessfulTime): retry with a \
                         smaller communication step, a smaller coupling.max_step or \
                         coupling.safety, or the implicit coupling.scheme",
                        error.error
                    ),
                }
            }
        }
    }
}

#[cfg(feature = "fmu")]
castfmu_fmi2::export_fmi2!(BifilmModel);
