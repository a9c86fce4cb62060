//! The coupled scene (`model = "couple"`): which casting scene, which bifilm scenes,
//! where and when each bifilm is immersed, how the master steps the chain, and the
//! feedback rule. Read, validated against the scenes it names, and resolved to the
//! configurations the FMUs get, before any FMU is loaded.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context as _};
use castfmu_core::bifilm::{BifilmConfig, ThermalWallKind};
use castfmu_core::casting::CastingConfig;
use castfmu_core::config::error::parse_toml;
use castfmu_core::config::COUPLE_MODEL_NAME;
use serde::Deserialize;

use crate::run::parse_preset;

/// The scene file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    model: String,
    casting: CastingPart,
    #[serde(default)]
    master: MasterConfig,
    #[serde(default, rename = "bifilm")]
    bifilms: Vec<BifilmPart>,
}

/// `[casting]`: the casting scene and where its FMU is.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CastingPart {
    /// The casting scene file, relative to the coupled scene.
    scene: PathBuf,
    /// Overrides the casting scene's preset.
    preset: Option<String>,
    /// Casting.fmu (default `target/fmu/Casting.fmu` of the workspace), relative to
    /// the coupled scene.
    fmu: Option<PathBuf>,
}

/// The casting-alone communication step (s) when neither the coupled scene nor the
/// casting scene names one.
pub const DEFAULT_STEP: f64 = 1.0;

/// How the master orders the units within a communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// The casting steps first; the bifilms then see the window at the step's end.
    GaussSeidel,
    /// Every unit steps from the values at the step's start.
    Jacobi,
}

/// `[master]`: the co-simulation algorithm and its steps.
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MasterConfig {
    /// Unit ordering within a step.
    pub algorithm: Algorithm,
    /// Communication step (s) while no bifilm is immersed (0: the casting scene's
    /// `output.interval`, else [`DEFAULT_STEP`]).
    pub step: f64,
    /// Communication step (s) while a bifilm is immersed.
    pub immersed_step: f64,
    /// Smallest step (s) the rollback may halve to; below it the run ends with an error.
    pub min_step: f64,
    /// Passes per communication step (1: none): with more, every unit is rolled back
    /// and the step repeated with the exchanged values of the previous pass until the
    /// far fields change by less than `tolerance` (relative to their largest value).
    pub iterations: u32,
    /// Convergence of the fixed-point passes.
    pub tolerance: f64,
    /// End time (s; 0: the casting scene's `time.end`). The run also ends when the
    /// casting is solid (if its scene says `stop_when_solid`) and no bifilm is to come.
    pub end: f64,
    /// Also step a second Casting instance that gets no pore origins: the porosity
    /// without the feedback, on the same step grid, for summary.json.
    pub reference: bool,
}

impl Default for MasterConfig {
    fn default() -> Self {
        Self {
            algorithm: Algorithm::GaussSeidel,
            step: 0.0,
            immersed_step: 0.01,
            min_step: 1e-5,
            iterations: 1,
            tolerance: 1e-6,
            end: 0.0,
            reference: true,
        }
    }
}

/// What a bifilm's end of immersion sends back to the casting as pore origins.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Feedback {
    /// Every bifilm the dendrites hold becomes `origin_density` pore origins where it
    /// is held (Campbell: the entrained bifilm is the pore's initiator).
    FrozenIn,
    /// Only a bifilm that opened: a ring bifilm whose enclosed area grew by at least
    /// `opening_threshold` (`ring.inner_area_change` at its end: the unfurled film of
    /// thesis ch. V); another solid whose |solid.area_change| reached it.
    Opened,
    /// None: the bifilm is only carried.
    None,
}

/// One `[[bifilm]]`: a bifilm case immersed in the casting.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BifilmPart {
    name: String,
    /// The bifilm scene, relative to the coupled scene.
    scene: PathBuf,
    /// Overrides the bifilm scene's preset.
    preset: Option<String>,
    /// Bifilm.fmu (default `target/fmu/Bifilm.fmu`).
    fmu: Option<PathBuf>,
    /// Lower-left corner of the bifilm's domain in the casting (m): the window the
    /// casting is sampled on is that domain.
    x0: f64,
    y0: f64,
    /// Immersion start (s, casting time) and longest duration (s).
    start: f64,
    duration: f64,
    /// The bifilm is held (its run ends) once the liquid fraction at its centroid falls
    /// below this.
    #[serde(default = "default_freeze")]
    freeze_liquid_fraction: f64,
    #[serde(default = "default_feedback")]
    feedback: Feedback,
    /// Pore origins (1/m³) the bifilm gives the casting cell it ends in.
    #[serde(default)]
    origin_density: f64,
    /// `feedback = "opened"`: the relative growth of a ring's enclosed area (or the
    /// |area change| of another solid) that counts as opened.
    #[serde(default = "default_opening")]
    opening_threshold: f64,
}

fn default_freeze() -> f64 {
    0.7
}
fn default_feedback() -> Feedback {
    Feedback::FrozenIn
}
fn default_opening() -> f64 {
    0.05
}

/// A bifilm of the chain, resolved.
#[derive(Clone, Debug)]
pub struct BifilmSpec {
    pub name: String,
    pub config: BifilmConfig,
    pub fmu: PathBuf,
    /// Lower-left corner of its domain in the casting (m).
    pub x0: f64,
    pub y0: f64,
    pub start: f64,
    pub duration: f64,
    pub freeze_liquid_fraction: f64,
    pub feedback: Feedback,
    pub origin_density: f64,
    pub opening_threshold: f64,
}

impl BifilmSpec {
    /// The domain's extent (m).
    pub fn size(&self) -> (f64, f64) {
        (self.config.domain.width, self.config.domain.height)
    }
}

/// The coupled scene, resolved: configurations read, paths absolute, values checked.
#[derive(Clone, Debug)]
pub struct CoupleScene {
    pub path: PathBuf,
    pub casting: CastingConfig,
    pub casting_fmu: PathBuf,
    pub master: MasterConfig,
    pub bifilms: Vec<BifilmSpec>,
}

impl CoupleScene {
    /// Reads the coupled scene at `path` and the scenes it names; `preset` overrides
    /// every preset (the casting's and the bifilms').
    pub fn load(path: &Path, preset: Option<&str>, fmu_dir: &Path) -> anyhow::Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read scene file `{}`", path.display()))?;
        let file: SceneFile =
            parse_toml(&text).map_err(|e| anyhow!("scene file `{}`: {e}", path.display()))?;
        if file.model != COUPLE_MODEL_NAME {
            bail!(
                "scene file `{}`: model = \"{}\" is not a coupled scene (model = \"{COUPLE_MODEL_NAME}\")",
                path.display(),
                file.model
            );
        }
        let dir = path.parent().unwrap_or(Path::new("."));
        let casting = load_casting(
            &dir.join(&file.casting.scene),
            preset.or(file.casting.preset.as_deref()),
        )?;
        let casting_fmu = file
            .casting
            .fmu
            .map_or_else(|| fmu_dir.join("Casting.fmu"), |p| dir.join(p));
        let mut master = file.master;
        if master.step == 0.0 {
            master.step = casting.output.interval.unwrap_or(DEFAULT_STEP);
        }
        if master.end == 0.0 {
            master.end = casting.time.end;
        }
        let bifilms = file
            .bifilms
            .into_iter()
            .map(|part| resolve_bifilm(part, dir, preset, fmu_dir))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let scene = Self {
            path: path.to_path_buf(),
            casting,
            casting_fmu,
            master,
            bifilms,
        };
        scene
            .validate()
            .map_err(|e| anyhow!("scene file `{}`: {e}", path.display()))?;
        Ok(scene)
    }

    /// Every value against its range and the casting: a message that names the key,
    /// the value and what would be right.
    fn validate(&self) -> anyhow::Result<()> {
        let m = &self.master;
        let positive = |key: &str, v: f64| -> anyhow::Result<()> {
            if !(v.is_finite() && v > 0.0) {
                bail!("master.{key} = {v} is not allowed: must be a finite time > 0 s");
            }
            Ok(())
        };
        positive("step", m.step)?;
        positive("immersed_step", m.immersed_step)?;
        positive("min_step", m.min_step)?;
        positive("end", m.end)?;
        if m.min_step > m.immersed_step.min(m.step) {
            bail!(
                "master.min_step = {} s is not allowed: must not exceed master.step and \
                 master.immersed_step ({} s)",
                m.min_step,
                m.immersed_step.min(m.step)
            );
        }
        if !(1..=50).contains(&m.iterations) {
            bail!(
                "master.iterations = {} is not allowed: must be in [1, 50]",
                m.iterations
            );
        }
        if !(m.tolerance.is_finite() && m.tolerance > 0.0) {
            bail!(
                "master.tolerance = {} is not allowed: must be > 0",
                m.tolerance
            );
        }
        let (w, h) = (self.casting.domain.width, self.casting.domain.height);
        let mut names = std::collections::HashSet::new();
        for b in &self.bifilms {
            if !names.insert(b.name.as_str()) {
                bail!(
                    "bifilm name `{}` is used twice: each bifilm needs its own name",
                    b.name
                );
            }
            check_bifilm(b, w, h, m.end)?;
            if b.feedback != Feedback::None
                && b.origin_density > 0.0
                && !self.casting.physics.porosity
            {
                bail!(
                    "bifilm `{}` sends pore origins (feedback = {:?}, origin_density = {} 1/m3) but \
                     the casting scene has physics.porosity = false: turn the porosity on or set \
                     feedback = \"none\"",
                    b.name,
                    b.feedback,
                    b.origin_density
                );
            }
        }
        Ok(())
    }

    /// Number of bifilms.
    pub fn bifilm_count(&self) -> usize {
        self.bifilms.len()
    }
}

fn check_bifilm(b: &BifilmSpec, w: f64, h: f64, end: f64) -> anyhow::Result<()> {
    let key = |k: &str| format!("bifilm `{}` {k}", b.name);
    let (bw, bh) = b.size();
    for (k, v, lo, hi) in [("x0", b.x0, 0.0, w - bw), ("y0", b.y0, 0.0, h - bh)] {
        let tol = 1e-12 * w.max(h);
        if !(v.is_finite() && v >= lo - tol && v <= hi + tol) {
            bail!(
                "{} = {v} m is not allowed: the bifilm's {bw} m × {bh} m domain must lie in the \
                 {w} m × {h} m casting, so {k} must be in [0, {}] m",
                key(k),
                hi.max(0.0)
            );
        }
    }
    if !(b.start.is_finite() && b.start >= 0.0 && b.start < end) {
        bail!(
            "{} = {} s is not allowed: must be in [0, {end}) s (master.end)",
            key("start"),
            b.start
        );
    }
    if !(b.duration.is_finite() && b.duration > 0.0) {
        bail!(
            "{} = {} s is not allowed: must be > 0 s",
            key("duration"),
            b.duration
        );
    }
    if !(b.freeze_liquid_fraction > 0.0 && b.freeze_liquid_fraction <= 1.0) {
        bail!(
            "{} = {} is not allowed: must be in (0, 1]",
            key("freeze_liquid_fraction"),
            b.freeze_liquid_fraction
        );
    }
    if !(b.origin_density.is_finite() && b.origin_density >= 0.0) {
        bail!(
            "{} = {} 1/m3 is not allowed: must be finite and >= 0",
            key("origin_density"),
            b.origin_density
        );
    }
    if !(b.opening_threshold.is_finite() && b.opening_threshold > 0.0) {
        bail!(
            "{} = {} is not allowed: must be > 0",
            key("opening_threshold"),
            b.opening_threshold
        );
    }
    Ok(())
}

fn load_casting(path: &Path, preset: Option<&str>) -> anyhow::Result<CastingConfig> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read casting scene `{}`", path.display()))?;
    let mut config = CastingConfig::from_toml_str(&text)
        .map_err(|e| anyhow!("casting scene `{}`: {e}", path.display()))?;
    if let Some(name) = preset {
        config.preset = parse_preset(name)?;
    }
    Ok(config)
}

fn resolve_bifilm(
    part: BifilmPart,
    dir: &Path,
    preset: Option<&str>,
    fmu_dir: &Path,
) -> anyhow::Result<BifilmSpec> {
    let path = dir.join(&part.scene);
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "bifilm `{}`: cannot read its scene `{}`",
            part.name,
            path.display()
        )
    })?;
    let mut config = BifilmConfig::from_toml_str(&text)
        .map_err(|e| anyhow!("bifilm `{}`: scene `{}`: {e}", part.name, path.display()))?;
    if let Some(name) = preset.or(part.preset.as_deref()) {
        config.numerics.preset = parse_preset(name)?;
    }
    // The far field is the chain's point: the casting's window drives the walls —
    // with heat, their temperatures too, and the liquid starts at the casting's
    // temperature over the box (buoyancy relative to the scene's T_ref).
    config.farfield.enabled = true;
    if config.physics.thermal {
        let t = &mut config.thermal;
        for wall in [&mut t.left, &mut t.right, &mut t.bottom, &mut t.top] {
            wall.kind = ThermalWallKind::Farfield;
        }
        t.initial_from_farfield = true;
    }
    Ok(BifilmSpec {
        fmu: part
            .fmu
            .map_or_else(|| fmu_dir.join("Bifilm.fmu"), |p| dir.join(p)),
        name: part.name,
        config,
        x0: part.x0,
        y0: part.y0,
        start: part.start,
        duration: part.duration,
        freeze_liquid_fraction: part.freeze_liquid_fraction,
        feedback: part.feedback,
        origin_density: part.origin_density,
        opening_threshold: part.opening_threshold,
    })
}
