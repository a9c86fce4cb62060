//! Configuration machinery both models share: errors that name key, value, range and
//! unit (with TOML line and column for scene files), the parameter registry the scene
//! loaders and the FMU variable tables are built from, the speed/accuracy presets, and
//! which model a scene file is for. Knows no physics: the models' own configurations
//! are `crate::casting::config` and `crate::bifilm::config`.

pub mod error;
pub mod preset;
pub mod registry;
pub mod scene_model;

pub use error::ConfigError;
pub use preset::Preset;
pub use registry::{check_value, format_number, range_text, ParamKind, ParamSpec, ParamValue};
pub use scene_model::{scene_model, SceneModel, BIFILM_MODEL_NAME, COUPLE_MODEL_NAME};
