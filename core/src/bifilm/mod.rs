//! The bifilm-scale model (PHYSICS.md part B, thesis ch. III): the Immersed
//! Element-Free Galerkin method — the FEM fluid of [`crate::flow`] on a fixed mesh, a
//! meshfree EFG solid ([`efg`], [`solid`]) on top, coupled by moving least squares
//! ([`iefgm`], (3.17)–(3.21)). [`BifilmConfig`] is the scene / FMU parameter struct,
//! [`params`] its registry, [`preset`] what the presets mean, [`scene`] the loading
//! (parse, validate, resolve the preset), [`farfield`] the exchange-grid input;
//! `BifilmConfig::setup` builds the IEFGM problem.

pub mod channel;
pub mod config;
pub mod efg;
pub mod farfield;
pub mod iefgm;
pub mod params;
pub mod preset;
pub mod ring;
pub mod scene;
pub mod setup;
pub mod solid;

pub use config::{
    terminal_speed_estimate, BifilmConfig, BifilmDomainConfig, BifilmMeshConfig, BifilmNumerics,
    BifilmOutputConfig, BifilmPhysicsConfig, BifilmThermalConfig, ChannelConfig, CouplingConfig,
    FarFieldConfig, FluidConfig, GravityConfig, MaterialKind, ModeKind, NonlinearKind,
    NumericsConfig, OutflowKind, ReferenceConfig, RunConfig, SchemeKind, ShapeKind, SolidConfig,
    ThermalWallConfig, ThermalWallKind, TimeSchemeKind, MODEL_NAME,
};
pub use farfield::FarField;
pub use params::{bifilm_params, find_bifilm_param, BifilmParam};
pub use preset::{rule as preset_rule, BifilmPresetRule};
