//! `castfmu couple SCENE.toml`: Casting.fmu and Bifilm.fmu instances chained through
//! their C ABI by our own master (docs/COUPLING.md).
//!
//! [`scene`] reads the coupled scene and the scenes it names; [`unit`] is an FMU
//! instance as the master sees it; [`window`] the exchange through Casting.fmu's
//! moving window (and which velocity a bifilm sees); [`bifilm`] one bifilm's life in
//! the chain; [`chain`] the master algorithm; [`in_process`] where the units come
//! from (the FMUs, or the same models linked in); [`pictures`] the casting's porosity
//! with the bifilms' paths. This module runs them and writes
//! summary.json.

pub mod bifilm;
pub mod chain;
pub mod in_process;
pub mod pictures;
pub mod scene;
pub mod ssp;
pub mod unit;
pub mod window;

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use serde_json::json;

use crate::output::progress::Progress;
use chain::Chain;
pub use scene::CoupleScene;

/// What `castfmu couple` was asked to do.
#[derive(Debug, Clone)]
pub struct CoupleOptions {
    pub scene: PathBuf,
    /// Output directory; `None` means `out/<scene file stem>`.
    pub out: Option<PathBuf>,
    /// Preset overriding every scene's.
    pub preset: Option<String>,
    /// Where Casting.fmu and Bifilm.fmu are when the scene names no path (default
    /// `target/fmu` of the workspace).
    pub fmu_dir: Option<PathBuf>,
    /// Run the models linked in instead of the FMUs ([`in_process`]): the reference
    /// the FMI route is compared with.
    pub in_process: bool,
}

/// The outcome: summary.json's content and where the files are.
#[derive(Debug)]
pub struct CoupleReport {
    pub out_dir: PathBuf,
    pub summary: serde_json::Value,
    pub files: Vec<PathBuf>,
}

impl std::fmt::Display for CoupleReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = &self.summary;
        writeln!(
            f,
            "coupled scene {}: {}",
            s["scene"].as_str().unwrap_or(""),
            s["status"].as_str().unwrap_or("")
        )?;
        writeln!(
            f,
            "  t = {} s in {} communication steps ({} rollbacks), {:.1} s wall, master share {:.2} %",
            s["end_time"], s["master"]["steps"], s["master"]["rollbacks"],
            s["wall_time"].as_f64().unwrap_or(0.0),
            100.0 * s["master"]["master_share"].as_f64().unwrap_or(0.0)
        )?;
        writeln!(
            f,
            "  casting porosity {:e} (without the feedback {:e})",
            s["casting"]["porosity"].as_f64().unwrap_or(0.0),
            s["casting"]["porosity_without_feedback"]
                .as_f64()
                .unwrap_or(f64::NAN)
        )?;
        if let Some(bifilms) = s["bifilms"].as_array() {
            for b in bifilms {
                writeln!(
                    f,
                    "  bifilm {}: {} at t = {} s, at ({:.4}, {:.4}) m, origins {:e} /m3, porosity there {:e} (without {:e})",
                    b["name"].as_str().unwrap_or(""),
                    b["end_reason"].as_str().unwrap_or(""),
                    b["ended_at"],
                    b["position"][0].as_f64().unwrap_or(f64::NAN),
                    b["position"][1].as_f64().unwrap_or(f64::NAN),
                    b["origins"].as_f64().unwrap_or(0.0),
                    b["porosity_at_position"].as_f64().unwrap_or(f64::NAN),
                    b["porosity_at_position_without_feedback"].as_f64().unwrap_or(f64::NAN)
                )?;
            }
        }
        for file in &self.files {
            writeln!(f, "  wrote {}", file.display())?;
        }
        Ok(())
    }
}

/// The directory `castfmu couple` looks for the FMUs in by default.
pub fn default_fmu_dir() -> anyhow::Result<PathBuf> {
    Ok(crate::pack::default_out_dir(&crate::pack::workspace_root()?))
}

/// Runs a coupled scene: the casting's time line, the bifilms immersed in it, their
/// feedback; writes casting.csv, casting-reference.csv, bifilm-NAME.csv and
/// summary.json (also after an error: then with the status and the error, and the
/// error is returned).
pub fn couple(opts: &CoupleOptions) -> anyhow::Result<CoupleReport> {
    let fmu_dir = match &opts.fmu_dir {
        Some(d) => d.clone(),
        None => default_fmu_dir()?,
    };
    let scene = CoupleScene::load(&opts.scene, opts.preset.as_deref(), &fmu_dir)?;
    let out_dir = opts.out.clone().unwrap_or_else(|| {
        let stem = opts
            .scene
            .file_stem()
            .map_or("couple".into(), |s| s.to_string_lossy().into_owned());
        Path::new("out").join(stem)
    });
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create the output directory `{}`", out_dir.display()))?;
    let source: Box<dyn in_process::UnitSource> = if opts.in_process {
        Box::new(in_process::InProcessSource)
    } else {
        Box::new(fmu_source(&scene)?)
    };
    let wall = std::time::Instant::now();
    let progress = Progress::start("couple", scene.master.end);
    let mut chain = Chain::new(scene, &out_dir, source)?;
    let outcome = chain.run(&progress);
    progress.finish();
    let mut files = chain.finish()?;
    files.extend(
        chain
            .bifilms
            .iter()
            .filter(|b| b.steps > 0 || !matches!(b.phase, bifilm::Phase::Waiting))
            .map(|b| out_dir.join(format!("bifilm-{}.csv", b.spec.name))),
    );
    let status = match &outcome {
        Ok(()) => "completed".to_string(),
        Err(e) => format!("failed: {e:#}"),
    };
    let summary = summarise(&mut chain, &status, wall.elapsed().as_secs_f64())?;
    let summary_path = out_dir.join("summary.json");
    std::fs::write(&summary_path, serde_json::to_string_pretty(&summary)?)
        .with_context(|| format!("cannot write `{}`", summary_path.display()))?;
    files.push(summary_path);
    outcome?;
    files.extend(chain.write_pictures()?);
    Ok(CoupleReport {
        out_dir,
        summary,
        files,
    })
}

/// The scene's FMUs, loaded once each; a missing one is named with the command that
/// makes it.
fn fmu_source(scene: &CoupleScene) -> anyhow::Result<in_process::FmuSource> {
    let bifilms: Vec<PathBuf> = scene.bifilms.iter().map(|b| b.fmu.clone()).collect();
    for fmu in std::iter::once(&scene.casting_fmu).chain(&bifilms) {
        if !fmu.is_file() {
            anyhow::bail!(
                "{} is missing: run `cargo run --release -p castfmu -- pack` first, or name the \
                 FMU in the scene (casting.fmu, bifilm.fmu)",
                fmu.display()
            );
        }
    }
    in_process::FmuSource::load(&scene.casting_fmu, &bifilms)
}

fn summarise(chain: &mut Chain, status: &str, wall_time: f64) -> anyhow::Result<serde_json::Value> {
    let t = chain.timing;
    let master_time = (t.exchange + t.states).as_secs_f64();
    let porosity_vr = chain.casting.vr("casting.porosity")?;
    let porosity = chain.casting.get_real(porosity_vr)?;
    let reference_porosity = match chain.reference.as_deref_mut() {
        Some(r) => Some(r.get_real(porosity_vr)?),
        None => None,
    };
    let balance = chain::hydrogen_balance(chain.casting.as_mut(), chain.initial_hydrogen)?;
    let reference_balance = match chain.reference.as_deref_mut() {
        Some(r) => Some(chain::hydrogen_balance(r, chain.initial_hydrogen)?),
        None => None,
    };
    let mut bifilms = Vec::new();
    for k in 0..chain.bifilms.len() {
        let (position, size) = (chain.bifilms[k].position, chain.bifilms[k].spec.size());
        let started = !matches!(chain.bifilms[k].phase, bifilm::Phase::Waiting);
        let (with, without) = if started {
            chain.porosity_at(position[0], position[1], size)?
        } else {
            (f64::NAN, None)
        };
        let b = &chain.bifilms[k];
        let (ended_at, reason) = match &b.phase {
            bifilm::Phase::Ended { time, reason } => (json!(time), json!(reason.text())),
            _ => (serde_json::Value::Null, json!("never immersed")),
        };
        let start = [
            b.spec.x0 + b.spec.config.solid.centre_x,
            b.spec.y0 + b.spec.config.solid.centre_y,
        ];
        bifilms.push(json!({
            "name": b.spec.name,
            "mode": format!("{:?}", b.spec.config.coupling.mode).to_lowercase(),
            "immersed_at": b.spec.start,
            "ended_at": ended_at,
            "end_reason": reason,
            "steps": b.steps,
            "start_position": start,
            "position": b.position,
            "liquid_fraction_at_end": finite_or_null(b.liquid_fraction),
            "area_change": b.output("solid.area_change").map(finite_or_null),
            "origins": b.origins,
            "porosity_at_position": finite_or_null(with),
            "porosity_at_position_without_feedback": without.map(finite_or_null),
        }));
    }
    Ok(json!({
        "scene": chain.scene.path.display().to_string(),
        "status": status,
        "end_time": chain.time,
        "wall_time": wall_time,
        "master": {
            "algorithm": format!("{:?}", chain.scene.master.algorithm),
            "steps": chain.counts.steps,
            "rollbacks": chain.counts.rollbacks,
            "repeated_passes": chain.counts.repeated_passes,
            "smallest_step": finite_or_null(chain.counts.smallest_step),
            "units_time": t.units.as_secs_f64(),
            "exchange_time": t.exchange.as_secs_f64(),
            "state_time": t.states.as_secs_f64(),
            "setup_time": t.setup.as_secs_f64(),
            "master_share": if wall_time > 0.0 { master_time / wall_time } else { 0.0 },
        },
        "casting": {
            "porosity": porosity,
            "porosity_without_feedback": reference_porosity,
            "origins_sent": chain.origins_sent,
            "hydrogen_balance": finite_or_null(balance),
            "hydrogen_balance_without_feedback": reference_balance.map(finite_or_null),
            "origins_unapplied": chain.unapplied_origins(),
        },
        "bifilms": bifilms,
    }))
}

fn finite_or_null(x: f64) -> serde_json::Value {
    if x.is_finite() {
        json!(x)
    } else {
        serde_json::Value::Null
    }
}
