//! Any bytes as a scene file: the model is read from its `model` key and the text goes
//! through that model's loader (parse, registry ranges, cross-field rules). A scene may
//! be refused with an error; it may never panic, and an error must say something.
#![no_main]

use castfmu_core::bifilm::BifilmConfig;
use castfmu_core::casting::CastingConfig;
use castfmu_core::config::{scene_model, SceneModel};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let message = match scene_model(text) {
        Err(e) => Some(e.to_string()),
        Ok(SceneModel::Casting) => CastingConfig::from_toml_str(text).err().map(|e| e.to_string()),
        Ok(SceneModel::Bifilm) => BifilmConfig::from_toml_str(text).err().map(|e| e.to_string()),
        // A coupled scene names other files: the master's loader, not this one.
        Ok(SceneModel::Couple) => None,
    };
    if let Some(m) = message {
        assert!(!m.is_empty(), "an empty error for a refused scene");
    }
});
