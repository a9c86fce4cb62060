//! `castfmu run SCENE.toml`: read the scene, run it natively with a progress bar,
//! write the time series, fields and pictures, and return the [`Summary`] (printed by
//! `main`, and written as summary.json).
//!
//! The scene's top-level `model` key picks the model: [`casting`] (the default) or
//! [`bifilm`]. Each run is the same pipeline: parse and validate the scene (errors
//! name file, key, value and range), advance on the communication grid writing
//! probes, fields and pictures when due, then the end-of-run stages. [`pores`] holds
//! the pore statistics the casting run, `castfmu sweep` and `castfmu bench porosity`
//! share; [`cost`] what a run costs the machine. The runs import only the leaf
//! modules `options`, [`pores`], [`cost`] and `crate::output`, never this one.

mod bifilm;
mod casting;
pub mod cost;
mod options;
pub mod pores;

use anyhow::{anyhow, Context as _};
use castfmu_core::config::{scene_model, SceneModel};

use crate::output::summary::Summary;
pub(crate) use options::parse_preset;
pub use options::RunOptions;

/// Runs a scene and returns its summary. The scene's top-level `model` key says
/// which model it is for: `model = "bifilm"` runs the IEFGM bifilm model
/// ([`bifilm`]); a scene without the key is a casting scene ([`casting`]).
pub fn run(opts: &RunOptions) -> anyhow::Result<Summary> {
    let text = std::fs::read_to_string(&opts.scene)
        .with_context(|| format!("cannot read scene file `{}`", opts.scene.display()))?;
    match scene_model(&text).map_err(|e| anyhow!("scene file `{}`: {e}", opts.scene.display()))? {
        SceneModel::Casting => casting::run_casting_scene(opts, &text),
        SceneModel::Bifilm => bifilm::run_bifilm(opts, &text),
        SceneModel::Couple => Err(anyhow!(
            "scene file `{}` is a coupled scene (model = \"couple\"): run it with `castfmu couple {}`",
            opts.scene.display(),
            opts.scene.display()
        )),
    }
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
    fn an_unknown_model_is_refused_with_the_file_name() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("quick.toml");
        std::fs::write(&scene, "model = \"plate\"\n").unwrap();
        let opts = RunOptions {
            scene,
            out: Some(dir.path().join("out")),
            preset: None,
        };
        let msg = format!("{:#}", run(&opts).unwrap_err());
        assert!(
            msg.contains("quick.toml") && msg.contains("bifilm"),
            "{msg}"
        );
    }
}
