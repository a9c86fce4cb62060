//! `castfmu run SCENE.toml`: read the scene, run it natively with a progress bar,
//! write the time series, fields and pictures, and return the [`Summary`] (printed by
//! `main`, and written as summary.json).
//!
//! The scene's top-level `model` key picks the model: [`casting`] (the default) or
//! [`bifilm`]. Each run is the same pipeline: parse and validate the scene (errors
//! name file, key, value and range), advance on the communication grid writing
//! probes, fields and pictures when due, then the end-of-run stages. [`pores`] holds
//! the pore statistics the casting run, `castfmu sweep` and `castfmu bench porosity`
//! share; [`cost`] what a run costs the machine.

mod bifilm;
mod casting;
pub mod cost;
pub mod pores;

use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context as _};
use castfmu_core::config::Preset;
use castfmu_core::config::{scene_model, SceneModel};

use crate::output::summary::Summary;

/// What `castfmu run` was asked to do.
#[derive(Debug, Clone)]
pub struct RunOptions {
    pub scene: PathBuf,
    /// Output directory; `None` means `out/<scene file stem>`.
    pub out: Option<PathBuf>,
    /// Preset name overriding the scene's (`fast`, `balanced`, `accurate`).
    pub preset: Option<String>,
}

impl RunOptions {
    /// The output directory this run writes to.
    pub fn out_dir(&self) -> PathBuf {
        self.out.clone().unwrap_or_else(|| {
            let stem = self
                .scene
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "run".into());
            Path::new("out").join(stem)
        })
    }
}

/// Runs a scene and returns its summary. The scene's top-level `model` key says
/// which model it is for: `model = "bifilm"` runs the IEFGM bifilm model
/// ([`bifilm`]); a scene without the key is a casting scene ([`casting`]).
pub fn run(opts: &RunOptions) -> anyhow::Result<Summary> {
    let text = std::fs::read_to_string(&opts.scene)
        .with_context(|| format!("cannot read scene file `{}`", opts.scene.display()))?;
    match scene_model(&text).map_err(|e| anyhow!("scene file `{}`: {e}", opts.scene.display()))? {
        SceneModel::Casting => casting::run_casting_scene(opts, &text),
        SceneModel::Bifilm => bifilm::run_bifilm(opts, &text),
    }
}

pub(crate) fn parse_preset(name: &str) -> anyhow::Result<Preset> {
    Preset::ALL
        .into_iter()
        .find(|p| p.name() == name)
        .ok_or_else(|| anyhow!("unknown preset `{name}`: use fast, balanced or accurate"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_scene_names_the_file() {
        let opts = RunOptions {
            scene: "no/such/scene.toml".into(),
            out: None,
            preset: None,
        };
        let err = run(&opts).unwrap_err();
        assert!(format!("{err:#}").contains("no/such/scene.toml"), "{err:#}");
    }

    #[test]
    fn default_out_dir_is_named_after_the_scene() {
        let opts = RunOptions {
            scene: "scenes/stefan.toml".into(),
            out: None,
            preset: None,
        };
        assert_eq!(opts.out_dir(), PathBuf::from("out/stefan"));
    }
}
