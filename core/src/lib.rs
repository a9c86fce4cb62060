//! castfmu-core: the casting-scale thermal solidification model of PHYSICS.md
//! part A (energy (2.3) with u = 0, multicomponent mushy zone), with its typed
//! configuration, parameter registry and presets. Knows nothing of FMI or files.
//!
//! Entry points: [`CastingConfig`] (scene / parameters), [`casting_params`]
//! (registry), [`CastingSimulation`] (the model: `new`, `advance`, `probe`,
//! `window_temperature`, `totals`, `fields`), [`verification`] (Stefan/Neumann and
//! plate benchmarks the CLI times).

// Index loops over several parallel cell arrays read like the formulas they
// implement (R_i, J_ik); iterator zips of 4–6 slices would not.
#![allow(clippy::needless_range_loop)]

pub mod bifilm;
pub mod efg;
pub mod fluid;
pub mod iefgm;
pub mod linalg;
pub mod mesh;
pub mod mls;
pub mod mushy_flow;
pub mod neighbours;
pub mod params;
pub mod porosity;
pub mod preset;
pub mod scene;
pub mod solid;
pub mod solidification;
pub mod solute;
pub mod thermal;
pub mod verification;

pub use bifilm::{bifilm_params, BifilmConfig};
pub use params::{casting_params, find_param, ParamKind, ParamSpec, ParamValue};
pub use preset::Preset;
pub use scene::{CastingConfig, ConfigError, Numerics, OutputConfig, WallKind};
pub use solidification::Microsegregation;
pub use thermal::{
    CastingSimulation, Fields, Probe, StepError, StepReport, Totals, STATE_FORMAT_VERSION,
};
