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
//!
//! # Using it
//! ```ignore
//! #[derive(Clone, serde::Serialize, serde::Deserialize)]
//! struct MyModel { /* parameters and state */ }
//!
//! impl castfmu_fmi2::Fmi2Model for MyModel {
//!     fn model_info() -> &'static castfmu_fmi2::ModelInfo { /* OnceLock of the table */ }
//!     fn instantiate() -> Self { /* start values */ }
//!     fn get_real(&self, vr: u32) -> Result<f64, castfmu_fmi2::VariableError> { /* ... */ }
//!     fn set_real(&mut self, vr: u32, v: f64, phase: castfmu_fmi2::SetPhase)
//!         -> Result<(), castfmu_fmi2::VariableError> { /* ... */ }
//!     fn exit_initialization(&mut self, t0: f64, log: &mut dyn castfmu_fmi2::Log)
//!         -> Result<(), String> { /* validate, build the solver */ }
//!     fn do_step(&mut self, t: f64, h: f64, log: &mut dyn castfmu_fmi2::Log)
//!         -> castfmu_fmi2::StepOutcome { /* sub-step to t + h */ }
//! }
//!
//! castfmu_fmi2::export_fmi2!(MyModel); // once, in the cdylib
//! ```
//! Packaging writes [`model_description_xml`] and [`documentation_html`] of
//! `MyModel::model_info()`; `fmi2Instantiate` accepts only the [`guid`] of that table.
//! `examples/cooling.rs` is a complete model (and the fixture of the tests).

// Panics are caught at every entry point; with panic = "abort" one would take the
// master's process down instead.
#[cfg(panic = "abort")]
compile_error!("castfmu-fmi2 needs panic = \"unwind\" (the default): entry points catch panics");

pub mod description;
pub mod entry;
mod export;
pub mod ffi;
pub mod fmu_state;
#[cfg(feature = "grid")]
pub mod grid;
pub mod instance;
pub mod logging;
pub mod model;
#[cfg(feature = "params")]
pub mod params;
pub mod state;
pub mod units;
pub mod variables;

pub use description::{documentation_html, guid, model_description_xml};
pub use instance::COMMUNICATION_POINT_TOLERANCE;
pub use model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, ValueReference, VariableError};
pub use variables::{
    Causality, DefaultExperiment, Initial, LogCategory, ModelInfo, ScalarVariable, UnitDefinition,
    Variability, VariableKind, VariableType,
};
