//! What `castfmu run` was asked to do, shared by the casting and the bifilm run.

use std::path::{Path, PathBuf};

use anyhow::anyhow;
use castfmu_core::config::Preset;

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

/// The preset named `name` (`fast`, `balanced`, `accurate`).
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
    fn default_out_dir_is_named_after_the_scene() {
        let opts = RunOptions {
            scene: "scenes/stefan.toml".into(),
            out: None,
            preset: None,
        };
        assert_eq!(opts.out_dir(), PathBuf::from("out/stefan"));
    }
}
