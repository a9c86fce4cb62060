//! Which model a scene file is for, read from its top-level `model` key before the
//! model's own parser sees it.

use super::error::ConfigError;

/// The `model` key a bifilm scene carries at its top level.
pub const BIFILM_MODEL_NAME: &str = "bifilm";

/// The `model` key of a coupled scene: a casting and bifilms chained through their
/// FMUs by `castfmu couple`.
pub const COUPLE_MODEL_NAME: &str = "couple";

/// Which model a scene file is for: the top-level `model` key (`"bifilm"`); a scene
/// without one is a casting scene (the casting scenes predate the key).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneModel {
    /// Casting scene (`crate::casting::CastingConfig`).
    Casting,
    /// Bifilm scene (`crate::bifilm::BifilmConfig`).
    Bifilm,
    /// Coupled scene: a casting scene and bifilm scenes chained by the master.
    Couple,
}

/// Reads the top-level `model` key of a TOML scene. A text that does not parse is
/// reported by the model's own parser (with line and key), so it counts as casting
/// here unless it names a model.
pub fn scene_model(text: &str) -> Result<SceneModel, ConfigError> {
    let Ok(table) = text.parse::<toml::Table>() else {
        // Best effort on a broken file: a `model = "bifilm"` line still routes it to
        // the bifilm parser, which then names the error.
        let bifilm = text.lines().any(|l| {
            let l = l.trim();
            l.starts_with("model") && l.contains(&format!("\"{BIFILM_MODEL_NAME}\""))
        });
        return Ok(if bifilm {
            SceneModel::Bifilm
        } else {
            SceneModel::Casting
        });
    };
    match table.get("model") {
        None => Ok(SceneModel::Casting),
        Some(toml::Value::String(s)) if s == BIFILM_MODEL_NAME => Ok(SceneModel::Bifilm),
        Some(toml::Value::String(s)) if s == COUPLE_MODEL_NAME => Ok(SceneModel::Couple),
        Some(other) => Err(ConfigError::Inconsistent {
            key: "model".into(),
            value: other.to_string(),
            reason: format!(
                "the models are \"{BIFILM_MODEL_NAME}\" (model = \"{BIFILM_MODEL_NAME}\"), the coupled \
                 chain (model = \"{COUPLE_MODEL_NAME}\") and the casting (no model key)"
            ),
        }),
    }
}
