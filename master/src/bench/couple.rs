//! `castfmu bench couple`: what the chain costs and where the time goes — the tracer
//! and the rigid chain through the FMUs' C ABI, the tracer chain on the models linked
//! in, each to the casting's complete solidification (medians of repeated runs).

use std::path::{Path, PathBuf};

use anyhow::Context as _;

use super::table::{BenchRow, BenchTable};
use super::timing::median;
use crate::couple::{couple, CoupleOptions};

/// One chain's medians.
struct ChainTiming {
    wall: f64,
    master_share: f64,
    steps: u64,
    smallest_step: f64,
}

fn time_chain(scene: &Path, in_process: bool, repeats: usize) -> anyhow::Result<ChainTiming> {
    let out = tempdir()?;
    let mut walls = Vec::new();
    let mut shares = Vec::new();
    let mut steps = 0;
    let mut smallest_step = f64::NAN;
    for _ in 0..repeats {
        let report = couple(&CoupleOptions {
            scene: scene.to_path_buf(),
            out: Some(out.clone()),
            preset: None,
            fmu_dir: None,
            in_process,
        })?;
        let s = &report.summary;
        walls.push(s["wall_time"].as_f64().unwrap_or(f64::NAN));
        shares.push(s["master"]["master_share"].as_f64().unwrap_or(f64::NAN));
        steps = s["master"]["steps"].as_u64().unwrap_or(0);
        smallest_step = s["master"]["smallest_step"].as_f64().unwrap_or(f64::NAN);
    }
    std::fs::remove_dir_all(&out).ok();
    Ok(ChainTiming {
        wall: median(walls),
        master_share: median(shares),
        steps,
        smallest_step,
    })
}

/// A fresh directory for the runs' files.
fn tempdir() -> anyhow::Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("castfmu-bench-couple-{}", std::process::id()));
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create `{}`", dir.display()))?;
    Ok(dir)
}

/// The tracer chain (FMI and linked in) and the rigid chain (FMI), medians of 3.
pub fn couple_bench() -> anyhow::Result<BenchTable> {
    let repeats = 3;
    let scenes = crate::pack::workspace_root()?.join("scenes");
    let tracer = scenes.join("coupled-plate-tracer.toml");
    let rigid = scenes.join("coupled-plate-rigid.toml");
    let runs = [
        ("tracer-fmi", &tracer, false),
        ("tracer-linked", &tracer, true),
        ("rigid-fmi", &rigid, false),
    ];
    let mut rows = Vec::new();
    let mut walls = Vec::new();
    for (label, scene, in_process) in runs {
        let t = time_chain(scene, in_process, repeats)?;
        walls.push(t.wall);
        rows.push(BenchRow {
            preset: label.to_string(),
            mesh: format!("{} steps", t.steps),
            dt: t.smallest_step,
            error: t.master_share,
            wall_time: t.wall,
            order: None,
        });
    }
    Ok(BenchTable {
        name: "couple".into(),
        error_meaning: "the master's share of the wall time (window exchange and FMU-state \
                        saves; target <= 5 %)"
            .into(),
        rows,
        notes: vec![
            format!(
                "the fast porous plate to complete solidification with three bifilms of 1, 1 and \
                 8 s (scenes/coupled-plate-*.toml), medians of {repeats}; target: the cheap \
                 chain in <= 60 s"
            ),
            format!(
                "C ABI / linked in (tracer): {:.3}; rigid / tracer (FMI): {:.2}",
                walls[0] / walls[1],
                walls[2] / walls[0]
            ),
        ],
    })
}
