//! `castfmu run SCENE.toml`: load the scene, run it natively with a progress bar, write
//! the time series, fields and pictures, and return the summary.
//!
//! The pipeline, each stage a function the solver wiring fills in:
//! 1. `load_scene` — parse and validate the TOML (errors name file, key, value, range);
//! 2. the solver loop — advance, feed [`crate::output::progress::Progress`], and at the
//!    output times write probes ([`crate::output::csv::TimeSeriesWriter`]) and fields
//!    ([`crate::output::vtk::FieldSeries`], [`crate::output::png::write_field_map`]);
//! 3. the end — probe curves ([`crate::output::png::write_curves`]) and the
//!    [`Summary`] (printed by `main`, and written as summary.json).

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _};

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

/// Runs a scene and returns its summary.
pub fn run(opts: &RunOptions) -> anyhow::Result<Summary> {
    let text = std::fs::read_to_string(&opts.scene)
        .with_context(|| format!("cannot read scene file `{}`", opts.scene.display()))?;
    run_scene(opts, &text)
}

/// Runs a scene whose TOML text has been read from `opts.scene`.
fn run_scene(opts: &RunOptions, _scene_toml: &str) -> anyhow::Result<Summary> {
    bail!(
        "`castfmu run` is not wired to the solver yet: it reads `{}` but cannot simulate it \
         (the thermal solver lands in castfmu-core; see issue 2)",
        opts.scene.display()
    )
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
