//! The end-of-run summary: what ran, how long it took, the results a user looks at
//! first, and where the files are. Printed as plain text and written as summary.json
//! for scripts.

use std::fmt;
use std::path::{Path, PathBuf};

use serde::Serialize;

/// One result of a run, e.g. `("solidification_time", 412.3, "s", "last liquid gone")`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metric {
    pub name: String,
    /// Non-finite values are written as `null` in JSON.
    pub value: f64,
    pub unit: String,
    pub description: String,
}

/// What `castfmu run` (or `bench`) reports at the end.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Scene file that ran.
    pub scene: PathBuf,
    /// Preset used (`fast`, `balanced`, `accurate`).
    pub preset: String,
    /// Simulated end time (s).
    pub end_time: f64,
    /// Number of solver steps taken.
    pub steps: u64,
    /// Wall-clock time of the run (s).
    pub wall_time: f64,
    pub metrics: Vec<Metric>,
    /// Files written, relative to the output directory where possible.
    pub files: Vec<PathBuf>,
}

impl Summary {
    /// A summary with no metrics and no files yet; `preset` is the preset's name.
    pub fn new(scene: PathBuf, preset: &str, end_time: f64, steps: u64, wall_time: f64) -> Self {
        Self {
            scene,
            preset: preset.to_string(),
            end_time,
            steps,
            wall_time,
            metrics: Vec::new(),
            files: Vec::new(),
        }
    }

    /// Sets the files written, each relative to `out_dir` where it lies below it.
    pub fn set_files(&mut self, out_dir: &Path, files: &[PathBuf]) {
        self.files = files
            .iter()
            .map(|p| {
                p.strip_prefix(out_dir)
                    .map(Path::to_path_buf)
                    .unwrap_or_else(|_| p.clone())
            })
            .collect();
    }

    pub fn metric(&mut self, name: &str, value: f64, unit: &str, description: &str) {
        self.metrics.push(Metric {
            name: name.into(),
            value,
            unit: unit.into(),
            description: description.into(),
        });
    }

    /// Writes the summary as pretty JSON to `path`.
    pub fn write_json(&self, path: &Path) -> std::io::Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        std::fs::write(path, text + "\n")
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "scene     {}", self.scene.display())?;
        writeln!(f, "preset    {}", self.preset)?;
        writeln!(
            f,
            "simulated {} s in {} steps, wall time {:.2} s",
            self.end_time, self.steps, self.wall_time
        )?;
        if !self.metrics.is_empty() {
            let w = self.metrics.iter().map(|m| m.name.len()).max().unwrap_or(0);
            writeln!(f, "results")?;
            for m in &self.metrics {
                write!(
                    f,
                    "  {:w$}  {:>14} {}",
                    m.name,
                    format!("{:.6e}", m.value),
                    m.unit
                )?;
                if !m.description.is_empty() {
                    write!(f, "  ({})", m.description)?;
                }
                writeln!(f)?;
            }
        }
        if !self.files.is_empty() {
            writeln!(f, "files")?;
            for p in &self.files {
                writeln!(f, "  {}", p.display())?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Summary {
        let mut s = Summary {
            scene: "scenes/a356-plate-thermal.toml".into(),
            preset: "balanced".into(),
            end_time: 600.0,
            steps: 1200,
            wall_time: 3.25,
            metrics: vec![],
            files: vec!["probes.csv".into(), "fields/casting.pvd".into()],
        };
        s.metric("solidification_time", 412.5, "s", "last liquid gone");
        s.metric("energy_error", f64::NAN, "1", "");
        s
    }

    #[test]
    fn text_names_everything() {
        let text = sample().to_string();
        for needle in [
            "a356-plate-thermal",
            "balanced",
            "1200 steps",
            "4.125000e2 s",
            "probes.csv",
        ] {
            assert!(text.contains(needle), "`{needle}` missing in\n{text}");
        }
    }

    #[test]
    fn json_parses_back() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("summary.json");
        sample().write_json(&path).unwrap();
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(v["steps"], 1200);
        assert_eq!(v["metrics"][0]["value"], 412.5);
        assert!(v["metrics"][1]["value"].is_null());
    }
}
