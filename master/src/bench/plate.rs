//! `castfmu bench plate`: the conduction-only A356 plate to complete solidification
//! at every preset, against the accurate preset.

use castfmu_core::config::Preset;
use castfmu_core::verification::run_plate;

use super::table::{BenchRow, BenchTable};
use super::timing::median_run;

/// The conduction-only A356 plate to complete solidification at every preset; the
/// error is the time of complete solidification relative to the accurate preset.
pub fn plate() -> anyhow::Result<BenchTable> {
    let h = 2.0;
    let mut results = Vec::new();
    for preset in Preset::ALL {
        let repeats = if preset == Preset::Accurate { 1 } else { 3 };
        let (r, wall) = median_run(repeats, || Ok(run_plate(preset, h)?), |r| r.wall_time)?;
        results.push((preset, r, wall));
    }
    let reference = results
        .iter()
        .find(|(p, ..)| *p == Preset::Accurate)
        .map(|(_, r, _)| r.totals.solidification_end_time)
        .unwrap_or(f64::NAN);
    let mut notes = Vec::new();
    let rows = results
        .iter()
        .map(|(preset, r, wall)| {
            notes.push(format!(
                "{:<9} complete solidification at {:.1} s, energy balance error {:.1e}, \
                 centre-line mushy-zone cooling rates {:.3}–{:.2} K/s, {} Newton iterations",
                preset.name(),
                r.totals.solidification_end_time,
                r.totals.energy_balance_error,
                r.cooling_rate_range.0,
                r.cooling_rate_range.1,
                r.newton_iterations
            ));
            BenchRow {
                preset: preset.name().to_string(),
                mesh: format!("{}×{}", r.cells.0, r.cells.1),
                dt: r.dt,
                error: (r.totals.solidification_end_time - reference).abs() / reference,
                wall_time: *wall,
                order: None,
            }
        })
        .collect();
    Ok(BenchTable {
        name: "plate".into(),
        error_meaning: "time of complete solidification, relative to the accurate preset".into(),
        rows,
        notes,
    })
}
