//! `castfmu bench stefan`: the one-dimensional Stefan problem against Neumann's
//! two-phase solution at every preset, with a space and a time convergence study.

use castfmu_core::config::Preset;
use castfmu_core::verification::{
    observed_order, run_stefan, run_stefan_preset, stefan_config, StefanResult,
};

use super::table::{BenchRow, BenchTable};
use super::timing::median_run;

/// Stefan/Neumann: every preset, then a space study (fine fixed Δt) and a time study
/// (fine fixed mesh), each row with the observed order against the previous one.
pub fn stefan() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let row = |label: &str, r: &StefanResult, wall: f64, order: Option<f64>| BenchRow {
        preset: label.to_string(),
        mesh: format!("{}×1", r.nx),
        dt: r.dt,
        error: r.error,
        wall_time: wall,
        order,
    };
    for preset in Preset::ALL {
        let (r, wall) = median_run(3, || Ok(run_stefan_preset(preset)?), |r| r.wall_time)?;
        rows.push(row(preset.name(), &r, wall, None));
    }
    let config = stefan_config()?;
    let length = config.domain.width.max(config.domain.height);
    // Space: Δt small enough that the time error is far below the space error.
    let mut previous: Option<StefanResult> = None;
    for nx in [25, 50, 100, 200] {
        let (r, wall) = median_run(1, || Ok(run_stefan(Some(nx), Some(0.01))?), |r| r.wall_time)?;
        let order = previous
            .map(|p| observed_order(p.error, r.error, length / p.nx as f64, length / r.nx as f64));
        rows.push(row("space", &r, wall, order));
        previous = Some(r);
    }
    // Time: a fine mesh; the order is measured on the time error alone, the front's
    // distance to a run on the same mesh with a 20× smaller step than the finest
    // (the analytic error there is floored by the space error of the mesh).
    let fine_nx = 400;
    let reference = run_stefan(Some(fine_nx), Some(0.025))?.front;
    let mut previous: Option<(f64, f64)> = None;
    for dt in [4.0, 2.0, 1.0, 0.5] {
        let (r, wall) = median_run(
            1,
            || Ok(run_stefan(Some(fine_nx), Some(dt))?),
            |r| r.wall_time,
        )?;
        let time_error = (r.front - reference).abs();
        let order = previous.map(|(e, h)| observed_order(e, time_error, h, r.dt));
        rows.push(row("time", &r, wall, order));
        previous = Some((time_error, r.dt));
    }
    Ok(BenchTable {
        name: "stefan".into(),
        error_meaning: "front position at time.end, relative to Neumann's two-phase solution"
            .into(),
        rows,
        notes: vec![
            "order: observed convergence order against the previous row of the same study; \
             space: Δt = 0.01 s fixed, order of the error against Neumann's solution; \
             time: 400 cells fixed, order of the distance to the same mesh at Δt = 0.025 s"
                .into(),
        ],
    })
}
