//! The casting-scale model (PHYSICS.md part A, thesis ch. II): dendritic
//! solidification of a multicomponent alloy with latent heat ((2.3),
//! [`solidification`]), mushy-zone Darcy flow with shrinkage feeding and
//! thermosolutal buoyancy ((2.1)–(2.2), [`mushy_flow`]), solute transport with
//! macrosegregation ((2.4), [`solute`]) and hydrogen microporosity ((2.5)–(2.12),
//! [`porosity`], with Scriven's [`similarity`] solution). [`CastingConfig`] is the
//! scene / FMU parameter struct, [`params`] its registry, [`scene`] its loading,
//! [`preset`] what the presets mean; [`CastingSimulation`] the model that advances it.

pub mod config;
pub mod mushy_flow;
pub mod params;
pub mod porosity;
pub mod preset;
pub mod scene;
pub mod similarity;
pub mod simulation;
pub mod solidification;
pub mod solute;

pub use config::{CastingConfig, Numerics, OutputConfig, WallKind};
pub use params::{casting_params, find_param, CastingParam};
pub use simulation::{
    CastingSimulation, Fields, Probe, StepError, StepReport, Totals, STATE_FORMAT_VERSION,
};
pub use solidification::Microsegregation;
