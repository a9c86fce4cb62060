//! `castfmu bench convection`: the thermal bifilm (PHYSICS.md part B (3.4), thesis
//! ch. IV) on the scene of case I (scenes/bifilm-convection-i.toml).
//!
//! * the **transitional field** (thesis Fig. 4.5): the disk placed into the liquid
//!   after the 1 s pre-heat, E = 200, 500, 800, 1000 Pa, 6e-5 s later: the largest
//!   change of the fluid's nodal velocity since the immersion (the field the disk's
//!   resistance to the imposed shear creates) and the disk's largest strain; the
//!   thesis reports a field whose strength grows with E;
//! * the **cost of heat**: the same disk as a tracer and as an elastic body, thermal
//!   on, and the elastic body isothermal, 0.01 s after immersion (medians of 3):
//!   what the energy equation and the convection it drives add (isothermal, the
//!   neutrally buoyant disk of case I leaves the liquid at rest), and what a tracer
//!   saves.

use std::time::Instant;

use anyhow::Context;
use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::{BifilmConfig, ModeKind};

use super::table::{BenchRow, BenchTable};
use super::timing::median_run;

const CONVECTION_I: &str = include_str!("../../../scenes/bifilm-convection-i.toml");

/// The thesis's transitional-field moduli (Fig. 4.5), Pa.
const MODULI: [f64; 4] = [200.0, 500.0, 800.0, 1000.0];
/// Time after immersion of Fig. 4.5 (s).
const TRANSITION_TIME: f64 = 6e-5;

fn case_i() -> anyhow::Result<BifilmConfig> {
    BifilmConfig::from_toml_str(CONVECTION_I).context("bundled scene bifilm-convection-i.toml")
}

fn simulation(cfg: &BifilmConfig) -> anyhow::Result<IefgmSimulation> {
    IefgmSimulation::new(cfg.setup().context("setup of the convection scene")?)
        .context("IefgmSimulation::new (pre-heat included)")
}

fn mesh_of(cfg: &BifilmConfig) -> String {
    let n = cfg.numerics();
    format!("{}x{}", n.nx, n.ny)
}

/// Largest |v − v0| over the fluid nodes (m/s).
fn largest_change(v: &[f64], v0: &[f64]) -> f64 {
    (0..v.len() / 2)
        .map(|k| (v[2 * k] - v0[2 * k]).hypot(v[2 * k + 1] - v0[2 * k + 1]))
        .fold(0.0, f64::max)
}

/// The transitional field against E: one row per modulus (error column: the
/// largest velocity change in m/s).
fn transitional(rows: &mut Vec<BenchRow>, notes: &mut Vec<String>) -> anyhow::Result<()> {
    notes.push(format!(
        "transitional field (case I scene, pre-heat 1 s, then {TRANSITION_TIME:e} s): \
         E Pa | max |v - v_immersion| m/s | max strain | convection max |v| m/s | steps | wall s"
    ));
    for e in MODULI {
        let mut cfg = case_i()?;
        cfg.solid.youngs_modulus = e;
        let start = Instant::now();
        let mut sim = simulation(&cfg)?;
        let v0 = sim.fluid().velocity().to_vec();
        let convection = sim.diagnostics().fluid_max_speed;
        let report = sim
            .advance(TRANSITION_TIME)
            .with_context(|| format!("E = {e} Pa"))?;
        let wall = start.elapsed().as_secs_f64();
        let change = largest_change(sim.fluid().velocity(), &v0);
        let d = sim.diagnostics();
        notes.push(format!(
            "  {e:6.0} | {change:.4e} | {:.4e} | {convection:.4e} | {} | {wall:.1}",
            d.max_strain, report.steps
        ));
        rows.push(BenchRow {
            preset: format!("E={e:.0}"),
            mesh: mesh_of(&cfg),
            dt: report.dt,
            error: change,
            wall_time: wall,
            order: None,
        });
    }
    Ok(())
}

/// Wall time (s, median of 3) of 0.01 s after immersion, pre-heat excluded.
fn after_immersion(cfg: &BifilmConfig) -> anyhow::Result<(f64, u64)> {
    let (steps, wall) = median_run(
        3,
        || {
            let mut sim = simulation(cfg)?;
            let start = Instant::now();
            let r = sim.advance(0.01).context("0.01 s after immersion")?;
            Ok((r.steps, start.elapsed().as_secs_f64()))
        },
        |r| r.1,
    )?;
    Ok((wall, steps.0))
}

/// The cost of heat and of the solid's model.
fn cost(rows: &mut Vec<BenchRow>, notes: &mut Vec<String>) -> anyhow::Result<()> {
    let mut cases = Vec::new();
    for (name, mode, thermal) in [
        ("tracer-thermal", ModeKind::Tracer, true),
        ("elastic-thermal", ModeKind::Elastic, true),
        ("elastic-isothermal", ModeKind::Elastic, false),
    ] {
        let mut cfg = case_i()?;
        cfg.coupling.mode = mode;
        cfg.physics.thermal = thermal;
        let (wall, steps) = after_immersion(&cfg)?;
        cases.push((name, wall, steps));
        rows.push(BenchRow {
            preset: name.into(),
            mesh: mesh_of(&cfg),
            dt: 0.01 / steps.max(1) as f64,
            error: 0.0,
            wall_time: wall,
            order: None,
        });
    }
    let (t, e, i) = (cases[0], cases[1], cases[2]);
    notes.push(format!(
        "cost, 0.01 s after immersion (median of 3, pre-heat excluded): tracer {:.3} s ({} steps), \
         elastic {:.3} s ({} steps), elastic isothermal {:.3} s ({} steps); elastic/tracer = {:.1}; \
         heat and the convection it drives add {:.0} % to the elastic step ({:.3} vs {:.3} s per \
         step: isothermal, the neutrally buoyant disk's liquid stays at rest)",
        t.1,
        t.2,
        e.1,
        e.2,
        i.1,
        i.2,
        e.1 / t.1,
        100.0 * ((e.1 / e.2 as f64) / (i.1 / i.2 as f64) - 1.0),
        e.1 / e.2 as f64,
        i.1 / i.2 as f64
    ));
    Ok(())
}

/// `castfmu bench convection`.
pub fn convection() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    transitional(&mut rows, &mut notes)?;
    cost(&mut rows, &mut notes)?;
    Ok(BenchTable {
        name: "convection".into(),
        error_meaning: "E rows: largest change of the fluid's nodal velocity 6e-5 s after \
                        immersion (m/s); cost rows: none"
            .into(),
        rows,
        notes,
    })
}
