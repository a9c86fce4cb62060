//! A unit of the chain: one model instance seen by the master only through value
//! references, a step, and one saved state to roll back to ([`Unit`]). [`FmiUnit`] is
//! an FMU instance behind the C ABI, loaded by the `fmi` crate's importer as any
//! outside master loads it — the chain's units; `in_process` holds the same models
//! linked in, the reference the FMI route is compared with.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use castfmu_core::config::{ParamSpec, ParamValue};
use fmi::fmi2::instance::FmuState;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::fmi2::Fmi2Error;
use fmi::traits::{FmiImport as _, FmiStatus as _};
use fmi::CS;

use crate::fmu::Fmu;

/// How a unit's communication step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepStatus {
    /// The step is done.
    Completed,
    /// fmi2Discard: the unit could not complete the step (a smaller one may pass).
    Discarded(String),
    /// fmi2Error or fmi2Fatal: the unit cannot go on.
    Failed(String),
}

/// A unit call that failed, with the FMU's own messages.
#[derive(Debug, thiserror::Error)]
#[error("{unit}: {call} failed ({status}){}", if messages.is_empty() { String::new() } else { format!(": {messages}") })]
pub struct UnitError {
    pub unit: String,
    pub call: String,
    pub status: String,
    pub messages: String,
}

/// A model instance as the master drives it. Value references are those of the
/// model's modelDescription.xml.
pub trait Unit {
    /// The instance name (unique in a chain: the FMU logs under it).
    fn name(&self) -> &str;
    /// The value reference of `variable`, or an error naming both.
    fn vr(&self, variable: &str) -> anyhow::Result<u32>;
    /// Whether the model declares `variable`.
    fn declares(&self, variable: &str) -> bool;
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), UnitError>;
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), UnitError>;
    fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), UnitError>;
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), UnitError>;
    fn get_boolean(&mut self, vr: u32) -> Result<bool, UnitError>;
    /// Setup at `start` (no stop time: the master decides), enter and exit
    /// initialization with `inputs` set in between.
    fn initialize(&mut self, start: f64, inputs: (&[u32], &[f64])) -> Result<(), UnitError>;
    /// One communication step from `t` by `h`.
    fn do_step(&mut self, t: f64, h: f64) -> StepStatus;
    /// Saves the state into the unit's one slot (overwritten each time).
    fn save(&mut self) -> Result<(), UnitError>;
    /// Restores the state [`Unit::save`] saved.
    fn restore(&mut self) -> Result<(), UnitError>;

    fn get_real(&mut self, vr: u32) -> Result<f64, UnitError> {
        let mut v = [0.0];
        self.get_reals(&[vr], &mut v)?;
        Ok(v[0])
    }
}

/// Sets every parameter of `registry` that `unit` declares to its value in `config`.
pub fn set_parameters<C>(
    unit: &mut dyn Unit,
    registry: &[ParamSpec<C>],
    config: &C,
) -> Result<(), UnitError> {
    for spec in registry {
        if !unit.declares(spec.key) {
            continue;
        }
        let Ok(vr) = unit.vr(spec.key) else {
            continue;
        };
        match (spec.get)(config) {
            ParamValue::Real(x) => unit.set_reals(&[vr], &[x])?,
            ParamValue::Integer(i) => unit.set_integers(&[vr], &[i])?,
            ParamValue::Boolean(b) => unit.set_booleans(&[vr], &[b])?,
        }
    }
    Ok(())
}

/// An FMU instance of the chain.
pub struct FmiUnit {
    name: String,
    /// The name the FMU logs under: `name` made unique in the process, so that
    /// instances of one name in parallel chains (tests) never read each other's
    /// messages.
    log_name: String,
    instance: Instance<CS>,
    references: HashMap<String, u32>,
    saved: Option<FmuState>,
}

impl FmiUnit {
    /// Instantiates `fmu` as `name` (the name the FMU logs under: unique in a chain).
    pub fn instantiate(fmu: &Fmu, name: &str) -> anyhow::Result<Self> {
        install_message_recorder();
        static INSTANCES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let id = INSTANCES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let log_name = format!("{name}#{id}");
        let instance = fmu.instantiate(&log_name, false)?;
        let references = fmu
            .import()
            .model_description()
            .model_variables
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        Ok(Self {
            name: name.to_string(),
            log_name,
            instance,
            references,
            saved: None,
        })
    }

    fn error(&self, call: &str, e: Fmi2Error) -> UnitError {
        UnitError {
            unit: self.name.clone(),
            call: call.to_string(),
            status: format!("{e:?}"),
            messages: take_messages(&self.log_name).join("; "),
        }
    }
}

impl Unit for FmiUnit {
    fn name(&self) -> &str {
        &self.name
    }

    fn vr(&self, variable: &str) -> anyhow::Result<u32> {
        self.references.get(variable).copied().ok_or_else(|| {
            anyhow::anyhow!("{}: the FMU declares no variable `{variable}`", self.name)
        })
    }

    fn declares(&self, variable: &str) -> bool {
        self.references.contains_key(variable)
    }

    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), UnitError> {
        if vrs.is_empty() {
            return Ok(());
        }
        self.instance
            .set_real(vrs, values)
            .map(|_| ())
            .map_err(|e| self.error("fmi2SetReal", e))
    }

    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), UnitError> {
        self.instance
            .set_integer(vrs, values)
            .map(|_| ())
            .map_err(|e| self.error("fmi2SetInteger", e))
    }

    fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), UnitError> {
        let values: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
        self.instance
            .set_boolean(vrs, &values)
            .map(|_| ())
            .map_err(|e| self.error("fmi2SetBoolean", e))
    }

    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), UnitError> {
        self.instance
            .get_real(vrs, values)
            .map(|_| ())
            .map_err(|e| self.error("fmi2GetReal", e))
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, UnitError> {
        let mut v = [0];
        self.instance
            .get_boolean(&[vr], &mut v)
            .map_err(|e| self.error("fmi2GetBoolean", e))?;
        Ok(v[0] != 0)
    }

    fn initialize(&mut self, start: f64, inputs: (&[u32], &[f64])) -> Result<(), UnitError> {
        self.instance
            .setup_experiment(None, start, None)
            .map_err(|e| self.error("fmi2SetupExperiment", e))?;
        self.instance
            .enter_initialization_mode()
            .map_err(|e| self.error("fmi2EnterInitializationMode", e))?;
        self.set_reals(inputs.0, inputs.1)?;
        self.instance
            .exit_initialization_mode()
            .map_err(|e| self.error("fmi2ExitInitializationMode", e))?;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepStatus {
        match self.instance.do_step(t, h, true) {
            Ok(_) => StepStatus::Completed,
            Err(Fmi2Error::Discard) => {
                StepStatus::Discarded(take_messages(&self.log_name).join("; "))
            }
            Err(e) => StepStatus::Failed(self.error("fmi2DoStep", e).to_string()),
        }
    }

    fn save(&mut self) -> Result<(), UnitError> {
        match &self.saved {
            Some(state) => {
                let status = self.instance.update_fmu_state(state);
                status
                    .ok()
                    .map(|_| ())
                    .map_err(|e| self.error("fmi2GetFMUstate", e))
            }
            None => {
                let state = self
                    .instance
                    .get_fmu_state()
                    .map_err(|e| self.error("fmi2GetFMUstate", e))?;
                self.saved = Some(state);
                Ok(())
            }
        }
    }

    fn restore(&mut self) -> Result<(), UnitError> {
        let Some(state) = &self.saved else {
            return Err(no_state(&self.name));
        };
        let status = self.instance.set_fmu_state(state);
        status
            .ok()
            .map(|_| ())
            .map_err(|e| self.error("fmi2SetFMUstate", e))
    }
}

/// The error of a restore without a saved state.
pub(super) fn no_state(unit: &str) -> UnitError {
    UnitError {
        unit: unit.to_string(),
        call: "fmi2SetFMUstate".into(),
        status: "no state saved".into(),
        messages: String::new(),
    }
}

/// The FMUs' log messages, per instance name: the `fmi` crate hands every message of
/// an FMU's logger callback to the `log` facade with the instance name as target; the
/// master keeps the last few of each instance to name why a step was discarded.
struct MessageRecorder;

const KEPT_MESSAGES: usize = 8;

fn messages() -> &'static Mutex<HashMap<String, Vec<String>>> {
    static MESSAGES: OnceLock<Mutex<HashMap<String, Vec<String>>>> = OnceLock::new();
    MESSAGES.get_or_init(|| Mutex::new(HashMap::new()))
}

impl log::Log for MessageRecorder {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        // Info is the FMUs' debug logging (off in the chain); Discard arrives as Trace.
        metadata.level() != log::Level::Info && metadata.level() != log::Level::Debug
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        if let Ok(mut map) = messages().lock() {
            let kept = map.entry(record.target().to_string()).or_default();
            kept.push(record.args().to_string());
            if kept.len() > KEPT_MESSAGES {
                kept.remove(0);
            }
        }
    }

    fn flush(&self) {}
}

fn install_message_recorder() {
    static RECORDER: MessageRecorder = MessageRecorder;
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        // Another logger installed first (a test harness) keeps its place.
        if log::set_logger(&RECORDER).is_ok() {
            log::set_max_level(log::LevelFilter::Trace);
        }
    });
}

/// The messages instance `name` logged since the last call (oldest first).
fn take_messages(name: &str) -> Vec<String> {
    messages()
        .lock()
        .map(|mut map| map.remove(name).unwrap_or_default())
        .unwrap_or_default()
}
