//! `castfmu bench fsicost` (also the cost rows of `castfmu bench disk`): the wall time of
//! one coupled IEFGM step per mode (tracer / rigid / elastic, implicit) on the Table 3.1
//! mesh (41 × 81) and a Glowinski-size channel (80 × 240), and the scaling of one step
//! with the fluid's unknowns, its exponent fitted (docs/NUMERICS.md "Sparse nodal
//! systems" has the figures and what they say about the LU).

use castfmu_core::bifilm::iefgm::{CouplingMode, IefgmSetup, IefgmSimulation};
use castfmu_core::flow::WallBc;
use castfmu_core::verification::disk::DiskCase;

use super::table::{BenchRow, BenchTable};
use super::timing::median;

/// Steps not timed (the first builds the block's pattern and its symbolic LU) and
/// steps timed (their median is the row).
const WARM_STEPS: usize = 1;
const TIMED_STEPS: usize = 5;

/// Largest step (s), the balanced disk's.
const STEP: f64 = 2e-3;

/// Lid speed (m/s) of the tracer rows: a fluid at rest with tracers is not solved
/// at all, so the tracer's box is driven to time its fluid solve.
const TRACER_LID: f64 = 0.05;

/// The Table 3.1 disk on an `nx × ny` mesh in `mode` (implicit). `ny = 3 nx`: the
/// 10 × 30 mm channel with the disk at (5, 20) mm (d/h_f = 16 at 80 × 240); otherwise
/// the 10 × 20 mm box. Elastic: the neo-Hookean disk of E = 1e5 Pa, ν = 0.3.
pub fn cost_setup(mode: CouplingMode, elements: [usize; 2]) -> anyhow::Result<IefgmSetup> {
    let mut case = DiskCase {
        elements,
        max_step: STEP,
        safety: 1.0,
        ..DiskCase::table_3_1()
    };
    if elements[1] == 3 * elements[0] {
        case.domain = [0.01, 0.03];
        case.centre = [0.005, 0.02];
    }
    let mut setup = case.setup()?;
    setup.mode = mode;
    if mode == CouplingMode::Tracer {
        setup.walls.top = WallBc::Velocity([TRACER_LID, 0.0]);
    }
    Ok(setup)
}

/// Median wall time (s) of one step after [`WARM_STEPS`], over [`TIMED_STEPS`], its
/// step (s), the fluid's unknowns and the median LU share of the step.
pub fn time_steps(setup: IefgmSetup) -> anyhow::Result<(f64, f64, usize, f64)> {
    let mut sim = IefgmSimulation::new(setup)?;
    let dt = sim.stable_step().min(STEP);
    let mut walls = Vec::with_capacity(TIMED_STEPS);
    let mut shares = Vec::with_capacity(TIMED_STEPS);
    for k in 0..WARM_STEPS + TIMED_STEPS {
        let start = std::time::Instant::now();
        let report = sim.step(dt)?;
        let wall = start.elapsed().as_secs_f64();
        if k >= WARM_STEPS {
            walls.push(wall);
            shares.push(report.fluid.map_or(0.0, |f| f.solve_seconds / wall));
        }
    }
    Ok((
        median(walls),
        dt,
        sim.fluid().velocity().len(),
        median(shares),
    ))
}

fn mode_name(mode: CouplingMode) -> &'static str {
    match mode {
        CouplingMode::Tracer => "tracer",
        CouplingMode::Rigid => "rigid",
        CouplingMode::Elastic => "elastic",
        CouplingMode::Fixed => "fixed",
    }
}

/// Rows `<mode>` (wall: median seconds per step) at 41 × 81 and 80 × 240.
pub fn per_step_rows(rows: &mut Vec<BenchRow>, notes: &mut Vec<String>) -> anyhow::Result<()> {
    let mut line = Vec::new();
    for elements in [[41, 81], [80, 240]] {
        for mode in [
            CouplingMode::Tracer,
            CouplingMode::Rigid,
            CouplingMode::Elastic,
        ] {
            let (wall, dt, dofs, lu) = time_steps(cost_setup(mode, elements)?)?;
            rows.push(BenchRow {
                preset: mode_name(mode).into(),
                mesh: format!("{}x{}", elements[0], elements[1]),
                dt,
                error: 0.0,
                wall_time: wall,
                order: None,
            });
            line.push(format!(
                "{} {}x{} {:.1} ms ({dofs} dofs, LU {:.0} %)",
                mode_name(mode),
                elements[0],
                elements[1],
                1e3 * wall,
                100.0 * lu
            ));
        }
    }
    notes.push(format!(
        "one implicit step (median of {TIMED_STEPS} after {WARM_STEPS}; wall column = s per step; tracer: lid \
         {TRACER_LID} m/s so the fluid is solved): {}",
        line.join("; ")
    ));
    Ok(())
}

/// Least-squares slope of log t against log n.
fn fitted_exponent(points: &[(usize, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .map(|&(n, t)| ((n as f64).ln(), t.ln()))
        .collect();
    let m = logs.len() as f64;
    let (sx, sy) = logs
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x, b + y));
    let (mx, my) = (sx / m, sy / m);
    let num: f64 = logs.iter().map(|&(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = logs.iter().map(|&(x, _)| (x - mx).powi(2)).sum();
    num / den
}

/// Scaling rows `n-<mode>`: one step against the fluid's unknowns on the 10 × 20 mm
/// box, n × 2n elements; the plain fluid (tracer, lid-driven) from 5k to 200k unknowns,
/// the implicit rigid step from 5k to 80k (its augmentation block is dense over the
/// footprint, estimated 2 × π (d/2h_f + 3)² dofs: ≈ 4.5k at 200k unknowns, 160 MB for
/// the block alone, so that point is not run).
pub fn scaling_rows(rows: &mut Vec<BenchRow>, notes: &mut Vec<String>) -> anyhow::Result<()> {
    let studies: [(CouplingMode, &[usize]); 2] = [
        (CouplingMode::Tracer, &[35, 70, 110, 160, 223]),
        (CouplingMode::Rigid, &[35, 50, 70, 100, 140]),
    ];
    for (mode, sizes) in studies {
        let mut points = Vec::new();
        for &n in sizes {
            let (wall, dt, dofs, _) = time_steps(cost_setup(mode, [n, 2 * n])?)?;
            points.push((dofs, wall));
            rows.push(BenchRow {
                preset: format!("n-{}", mode_name(mode)),
                mesh: format!("{n}x{}", 2 * n),
                dt,
                error: 0.0,
                wall_time: wall,
                order: None,
            });
        }
        notes.push(format!(
            "scaling of one {} step: {}; fitted exponent t ~ n^{:.2}",
            mode_name(mode),
            points
                .iter()
                .map(|(n, t)| format!("{n} dofs {:.1} ms", 1e3 * t))
                .collect::<Vec<_>>()
                .join(", "),
            fitted_exponent(&points)
        ));
    }
    Ok(())
}

/// `castfmu bench fsicost`: the per-step and scaling rows alone.
pub fn fsicost() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    per_step_rows(&mut rows, &mut notes)?;
    scaling_rows(&mut rows, &mut notes)?;
    Ok(BenchTable {
        name: "fsicost".into(),
        error_meaning: "(none: a cost study; wall = median seconds of one step)".into(),
        rows,
        notes,
    })
}
