//! The FMI 2.0 co-simulation layer of castfmu, written once and generic over a model,
//! in the manner of the Reference FMUs' generic `fmi2Functions.c`. A model implements
//! [`Fmi2Model`] and declares its variables once in a [`ModelInfo`]; this crate exports
//! every fmi2 function ([`export_fmi2!`], [`ffi`]), runs the state machine ([`state`],
//! [`entry`]), logs through the master's callback ([`logging`]), keeps per-instance
//! state only ([`instance`]), copies and serializes FMU states ([`fmu_state`]) and
//! generates modelDescription.xml, the GUID and the documentation ([`description`]).
//! The parameter table of a registry-backed model is `params`, the exchange-grid
//! variables `grid`. A worked example of a model, and the rules each part follows:
//! `docs/FMI.md`, section "The generic layer and how a model uses it"; `examples/cooling.rs` is a complete
//! model (and the fixture of the tests).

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
pub use export::EXPORTED_FUNCTIONS_SOURCE;
pub use instance::COMMUNICATION_POINT_TOLERANCE;
pub use model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, ValueReference, VariableError};
pub use variables::{
    Causality, DefaultExperiment, Initial, LogCategory, ModelInfo, ScalarVariable, UnitDefinition,
    Variability, VariableKind, VariableType,
};
