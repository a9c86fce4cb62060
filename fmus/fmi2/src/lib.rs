//! The FMI 2.0 co-simulation layer of castfmu, written once and generic over a model.
//!
//! A model implements [`Fmi2Model`] (start values, get/set by value reference, exit
//! initialization, a communication step) and declares its variables once in a
//! [`ModelInfo`]. This crate supplies everything else, in the manner of the Reference
//! FMUs' generic `fmi2Functions.c`:
//!
//! - [`export_fmi2!`]: every fmi2 function of the common and co-simulation interfaces,
//!   exported by name from the model's cdylib, with the standard's signatures ([`ffi`]);
//! - the state machine ([`state`]): a call in the wrong state is `fmi2Error` with a
//!   logged reason; a panic is caught and becomes `fmi2Fatal` ([`entry`]);
//! - logging through the master's callback with categories ([`logging`]);
//! - per-instance state only ([`instance`]): no globals, no threads, so many instances
//!   per process on any thread, and the library can be unloaded and loaded again;
//! - FMU states as deep copies and a versioned, checksummed serialized form
//!   ([`fmu_state`]);
//! - modelDescription.xml, the GUID and documentation/index.html generated from the
//!   table ([`description`]).

// Panics are caught at every entry point; with panic = "abort" one would take the
// master's process down instead.
#[cfg(panic = "abort")]
compile_error!("castfmu-fmi2 needs panic = \"unwind\" (the default): entry points catch panics");

pub mod description;
pub mod entry;
mod export;
pub mod ffi;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod state;
pub mod variables;

pub use description::{documentation_html, guid, model_description_xml};
pub use instance::COMMUNICATION_POINT_TOLERANCE;
pub use model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, ValueReference, VariableError};
pub use variables::{
    Causality, DefaultExperiment, Initial, LogCategory, ModelInfo, ScalarVariable, UnitDefinition,
    Variability, VariableKind, VariableType,
};
