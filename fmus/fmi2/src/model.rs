//! What a model supplies to the generic FMI 2.0 layer: its variable table and its
//! behaviour. The layer owns the C ABI, the state machine, logging and FMU-state
//! handling; a model only maps value references to its data and advances time.

use serde::{de::DeserializeOwned, Serialize};

use crate::variables::ModelInfo;
pub use crate::variables::{SetPhase, ValueReference, VariableError};

/// The outcome of advancing a model by one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step was completed to `current + h`.
    Completed,
    /// The step could not be completed accurately; the model stopped at
    /// `reached_time` (≤ current + h) with a consistent state there. Maps to
    /// fmi2Discard, and `reached_time` answers `fmi2LastSuccessfulTime`.
    Discarded { reached_time: f64, reason: String },
    /// The model cannot go on (diverged, non-finite state). Maps to fmi2Error.
    Failed { reason: String },
}

/// Severity of a log message a model emits through [`Log`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogLevel {
    Info,
    Warning,
}

/// The sink a model logs into; the layer forwards to the master's callback with the
/// category given (which must be one of the model's declared log categories).
pub trait Log {
    fn log(&mut self, level: LogLevel, category: &'static str, message: &str);
}

/// A model that the FMI 2.0 co-simulation layer can expose.
///
/// The model value itself *is* the FMU state: `Clone` is the deep copy behind
/// `fmi2GetFMUstate`, serde is the payload of the serialized FMU state (CBOR, so every
/// serde feature works; f64 round-trips exactly).
///
/// Rules the layer relies on:
/// - all state lives in the value: no mutable statics, no thread-locals (an
///   immutable table behind a `OnceLock` for [`Fmi2Model::model_info`] is fine);
/// - no threads that outlive a call (no global rayon pool): masters such as fmpy
///   unload the library after `fmi2FreeInstance`, and a thread still running its code
///   would crash the process; scoped threads or a pool owned by the value are fine;
/// - errors are values (`Err`, [`StepOutcome::Failed`]); a panic is caught, but it
///   ends the instance with fmi2Fatal.
pub trait Fmi2Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The variable table (built once); modelDescription.xml is generated from it.
    fn model_info() -> &'static ModelInfo;

    /// A model holding the start values of every variable (also what fmi2Reset restores).
    fn instantiate() -> Self;

    fn get_real(&self, vr: ValueReference) -> Result<f64, VariableError>;
    fn set_real(
        &mut self,
        vr: ValueReference,
        value: f64,
        phase: SetPhase,
    ) -> Result<(), VariableError>;

    fn get_integer(&self, vr: ValueReference) -> Result<i32, VariableError> {
        Err(VariableError::UnknownReference(vr))
    }
    fn set_integer(
        &mut self,
        vr: ValueReference,
        _value: i32,
        _phase: SetPhase,
    ) -> Result<(), VariableError> {
        Err(VariableError::UnknownReference(vr))
    }
    fn get_boolean(&self, vr: ValueReference) -> Result<bool, VariableError> {
        Err(VariableError::UnknownReference(vr))
    }
    fn set_boolean(
        &mut self,
        vr: ValueReference,
        _value: bool,
        _phase: SetPhase,
    ) -> Result<(), VariableError> {
        Err(VariableError::UnknownReference(vr))
    }
    fn get_string(&self, vr: ValueReference) -> Result<String, VariableError> {
        Err(VariableError::UnknownReference(vr))
    }
    fn set_string(
        &mut self,
        vr: ValueReference,
        _value: &str,
        _phase: SetPhase,
    ) -> Result<(), VariableError> {
        Err(VariableError::UnknownReference(vr))
    }

    /// `fmi2SetupExperiment` (already checked by the layer: finite start, stop ≥ start,
    /// tolerance > 0). A model that uses the tolerance or the stop time takes them here;
    /// an `Err` becomes fmi2Error with the message logged.
    fn setup_experiment(
        &mut self,
        _start_time: f64,
        _stop_time: Option<f64>,
        _tolerance: Option<f64>,
    ) -> Result<(), String> {
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: validate every parameter together and build the
    /// solver at `start_time`. An `Err` is logged and returned as fmi2Error; its text
    /// names the parameter, the value, the allowed range and unit.
    fn exit_initialization(&mut self, start_time: f64, log: &mut dyn Log) -> Result<(), String>;

    /// `fmi2DoStep` from `current` to `current + h` (h > 0, checked by the layer),
    /// sub-stepping internally as the model's accuracy requires.
    fn do_step(&mut self, current: f64, h: f64, log: &mut dyn Log) -> StepOutcome;
}
