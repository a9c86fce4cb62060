//! `castfmu bench cavity`: the de Vahl Davis (1983) differentially heated cavity
//! (natural convection, PHYSICS.md part A "Verification references") at three
//! meshes per Rayleigh number, against the published benchmark values.

use castfmu_core::config::Preset;
use castfmu_core::verification::cavity::{reference_for, solve_cavity, CavitySetup};

use super::table::{BenchRow, BenchTable};
use super::timing::median_run;

/// Meshes of the cavity presets per Rayleigh number: (elements per side, tanh β).
const CAVITY_PRESETS: [(f64, [(usize, f64); 3]); 4] = [
    (1e3, [(20, 0.0), (32, 1.0), (64, 1.0)]),
    (1e4, [(32, 1.0), (48, 1.0), (64, 1.5)]),
    (1e5, [(40, 1.5), (64, 1.5), (96, 1.5)]),
    (1e6, [(48, 2.0), (64, 2.0), (96, 2.0)]),
];

/// The de Vahl Davis (1983) differentially heated cavity, Pr = 0.71, Ra = 1e3–1e6,
/// at three meshes each; error = the largest relative deviation of Nu, u_max and
/// v_max from the reference (de Vahl Davis; Le Quéré 1991 at Ra = 1e6), every
/// value in the notes.
pub fn cavity() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = vec![
        "Nu: hot-wall average from the FE residual at the wall nodes (consistent flux); \
         u_max on x = L/2, v_max on y = L/2 (α/L, parabola through the largest node \
         and its neighbours), positions in L; mesh n×n, tanh grading β on both axes"
            .to_string(),
        format!(
            "{:<6} {:<9} {:>9} {:>13} {:>8} {:>17} {:>8} {:>19} {:>8} {:>6} {:>6}",
            "Ra",
            "preset",
            "mesh",
            "Nu (ref)",
            "err %",
            "u_max@y (ref)",
            "err %",
            "v_max@x (ref)",
            "err %",
            "it",
            "Nu bal"
        ),
    ];
    for (ra, meshes) in CAVITY_PRESETS {
        let reference = reference_for(ra)
            .ok_or_else(|| anyhow::anyhow!("no cavity reference for Ra = {ra}"))?;
        for (preset, (n, beta)) in Preset::ALL.iter().zip(meshes) {
            let repeats = if *preset == Preset::Accurate { 1 } else { 3 };
            let setup = CavitySetup::new(ra, n, beta);
            let (r, wall) = median_run(repeats, || Ok(solve_cavity(&setup)?), |r| r.seconds)?;
            let rel = |a: f64, b: f64| (a - b) / b;
            let (en, eu, ev) = (
                rel(r.nusselt_hot, reference.nusselt),
                rel(r.u_max, reference.u_max),
                rel(r.v_max, reference.v_max),
            );
            notes.push(format!(
                "{:<6.0e} {:<9} {:>9} {:>6.4} ({:.4}) {:>+8.3} {:>7.3}@{:.3} ({:.3}) {:>+8.3} \
                 {:>8.3}@{:.4} ({:.3}) {:>+8.3} {:>6} {:>6.0e}",
                ra,
                preset.name(),
                format!("{n}² β{beta}"),
                r.nusselt_hot,
                reference.nusselt,
                100.0 * en,
                r.u_max,
                r.y_u_max,
                reference.u_max,
                100.0 * eu,
                r.v_max,
                r.x_v_max,
                reference.v_max,
                100.0 * ev,
                r.iterations,
                (r.nusselt_hot - r.nusselt_cold).abs() / r.nusselt_hot,
            ));
            rows.push(BenchRow {
                preset: format!("{}:{:.0e}", preset.name(), ra),
                mesh: format!("{n}×{n}"),
                dt: 0.0,
                error: en.abs().max(eu.abs()).max(ev.abs()),
                wall_time: wall,
                order: None,
            });
        }
    }
    notes.push(
        "references: de Vahl Davis (1983) Int. J. Numer. Meth. Fluids 3, 249-264 for Ra 1e3-1e5; \
         Le Quere (1991) Computers & Fluids 20, 29-41 for Ra 1e6; steady solves (dt = 0), \
         continuation from Ra 1e4 in steps of sqrt(10); wall time: median of 3 (fast, balanced), 1 (accurate)"
            .into(),
    );
    Ok(BenchTable {
        name: "cavity".into(),
        error_meaning: "max relative deviation of Nu, u_max, v_max from the published benchmark"
            .into(),
        rows,
        notes,
    })
}
