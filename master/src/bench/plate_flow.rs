//! `castfmu bench plate-flow`: the A356 plate with flow and solutes against the
//! conduction-only plate — what modelling the melt costs (the goal: flow off at
//! least 5× cheaper), and what the presets give.

use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::config::Preset;
use castfmu_core::verification::{plate_config, run_plate_config, PlateResult};

use super::table::{BenchRow, BenchTable};
use super::timing::median_run;

/// The plate scene at `preset` with the given physics.
fn plate(preset: Preset, flow: bool, solutes: bool) -> anyhow::Result<CastingConfig> {
    let mut cfg = plate_config()?;
    cfg.preset = preset;
    cfg.physics.flow = flow;
    cfg.physics.solutes.si = solutes;
    cfg.physics.solutes.mg = solutes;
    cfg.physics.solutes.h = solutes;
    Ok(cfg)
}

/// One plate run with flow and solutes: the Si macrosegregation range C̄ − C0
/// (wt%), the run, the feeding, and what the sub-stepping did.
struct MeltRun {
    si_low: f64,
    si_high: f64,
    result: PlateResult,
    fed: f64,
    unfed: f64,
    /// Sub-steps accepted at a relaxed criterion (coupling cycle or energy residual).
    relaxed: u64,
    /// Sub-step halvings.
    halvings: usize,
    substeps: usize,
}

fn melt_run(cfg: &CastingConfig) -> anyhow::Result<MeltRun> {
    let start = std::time::Instant::now();
    let mut sim = CastingSimulation::new(cfg)?;
    let report = sim.run_to_end(2.0, |_| {})?;
    let wall_time = start.elapsed().as_secs_f64();
    let (lo, hi) = sim
        .segregation_range("Si")
        .unwrap_or((f64::INFINITY, f64::NEG_INFINITY));
    let result = PlateResult {
        cells: (sim.mesh().nx, sim.mesh().ny),
        dt: sim.numerics().dt,
        wall_time,
        totals: sim.totals(),
        newton_iterations: report.newton_iterations,
        cooling_rate_range: castfmu_core::verification::cooling_rate_range(&sim),
    };
    let (fed, unfed) = sim.feeding();
    Ok(MeltRun {
        si_low: 100.0 * lo,
        si_high: 100.0 * hi,
        result,
        fed,
        unfed,
        relaxed: sim.coupling_cycles(),
        halvings: report.halvings,
        substeps: report.substeps,
    })
}

/// The table: conduction only (median of 3), flow only, flow with Si, Mg and H at
/// the fast and balanced presets (and with `accurate` the accurate preset, tens of
/// minutes, as the reference of the other two); notes with the cost ratio, the
/// segregation range, the feeding balance, the cooling-rate range and the
/// sub-stepping.
pub fn plate_flow(accurate: bool) -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let thermal_cfg = plate(Preset::Balanced, false, false)?;
    let (thermal, thermal_wall) = median_run(
        3,
        || Ok(run_plate_config(&thermal_cfg, 2.0)?),
        |r| r.wall_time,
    )?;
    let reference_end = thermal.totals.solidification_end_time;
    let row = |label: &str, r: &PlateResult, wall: f64| BenchRow {
        preset: label.to_string(),
        mesh: format!("{}×{}", r.cells.0, r.cells.1),
        dt: r.dt,
        error: (r.totals.solidification_end_time - reference_end).abs() / reference_end,
        wall_time: wall,
        order: None,
    };
    rows.push(row("thermal", &thermal, thermal_wall));
    let flow_cfg = plate(Preset::Balanced, true, false)?;
    let flow = run_plate_config(&flow_cfg, 2.0)?;
    rows.push(row("flow", &flow, flow.wall_time));
    let beta = {
        let a = &thermal_cfg.alloy;
        (a.rho_s - a.rho_l) / a.rho_l
    };
    let volume = thermal_cfg.domain.width * thermal_cfg.domain.height;
    let mut balanced_wall = f64::NAN;
    let presets: &[Preset] = if accurate {
        &[Preset::Fast, Preset::Balanced, Preset::Accurate]
    } else {
        &[Preset::Fast, Preset::Balanced]
    };
    let mut runs = Vec::new();
    for &preset in presets {
        let cfg = plate(preset, true, true)?;
        // A run that stops is a result of the benchmark, not a failure of it.
        let run = match melt_run(&cfg) {
            Ok(v) => v,
            Err(e) => {
                notes.push(format!("{:<9} flow+Si+Mg+H: {e}", preset.name()));
                continue;
            }
        };
        let r = &run.result;
        if preset == Preset::Balanced {
            balanced_wall = r.wall_time;
        }
        rows.push(row(&format!("{}+sol", preset.name()), r, r.wall_time));
        let shrink = beta * volume * r.totals.solid_fraction;
        notes.push(format!(
            "{:<9} flow+Si+Mg+H: solid at {:.1} s, Si segregation {:+.3} .. {:+.3} wt%, \
             fed through the top {:.4} and cut off {:.4} of beta x V_s ((fed + cut off)/(beta V_s) - 1 = {:.1e}), \
             energy balance {:.1e}, centre-line cooling rates {:.3}–{:.2} K/s, \
             {} sub-steps ({} halvings, {} relaxed)",
            preset.name(),
            r.totals.solidification_end_time,
            run.si_low,
            run.si_high,
            run.fed / shrink,
            run.unfed / shrink,
            (run.fed + run.unfed) / shrink - 1.0,
            r.totals.energy_balance_error,
            r.cooling_rate_range.0,
            r.cooling_rate_range.1,
            run.substeps,
            run.halvings,
            run.relaxed,
        ));
        runs.push((preset, run));
    }
    if let Some((_, reference)) = runs.iter().find(|(p, _)| *p == Preset::Accurate) {
        let a = &reference.result;
        for (preset, run) in runs.iter().filter(|(p, _)| *p != Preset::Accurate) {
            let r = &run.result;
            let end = r.totals.solidification_end_time;
            let end_a = a.totals.solidification_end_time;
            notes.push(format!(
                "{:<9} against accurate: solid at {:+.1} s ({:+.2} %), centre-line cooling rates \
                 {:+.1} % / {:+.1} % (slowest / fastest), Si segregation extremes {:+.3} / {:+.3} wt%",
                preset.name(),
                end - end_a,
                100.0 * (end - end_a) / end_a,
                100.0 * (r.cooling_rate_range.0 / a.cooling_rate_range.0 - 1.0),
                100.0 * (r.cooling_rate_range.1 / a.cooling_rate_range.1 - 1.0),
                run.si_low - reference.si_low,
                run.si_high - reference.si_high,
            ));
        }
    }
    notes.push(format!(
        "cost of the melt physics at the balanced preset: flow only {:.1}× the conduction run, \
         flow + Si, Mg, H {:.1}× (goal: conduction at least 5× cheaper)",
        flow.wall_time / thermal_wall,
        balanced_wall / thermal_wall
    ));
    Ok(BenchTable {
        name: "plate-flow".into(),
        error_meaning:
            "time of complete solidification, relative to the conduction-only balanced plate".into(),
        rows,
        notes,
    })
}
