//! `castfmu bench NAME`: run a benchmark case at every preset, compare with its analytic
//! or published answer and time it; the result is a table (preset, mesh, Δt, error,
//! wall time) — the speed/accuracy trade, measured.

use std::fmt;

use anyhow::bail;
use castfmu_core::casting::{casting_params, CastingConfig};
use castfmu_core::config::{ParamValue, Preset};
use castfmu_core::verification::{
    observed_order, plate_config, run_plate, run_stefan, run_stefan_preset, stefan_config,
    StefanResult,
};
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::Fmi2Error;

use crate::fmu::Fmu;

/// One row of a benchmark table.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRow {
    /// Preset name, or the study the row belongs to (`space`, `time`).
    pub preset: String,
    /// Mesh as `nx×ny`.
    pub mesh: String,
    /// Time step (s).
    pub dt: f64,
    /// Error measure of the case (relative, unless the case says otherwise).
    pub error: f64,
    /// Median wall time over the repeats (s).
    pub wall_time: f64,
    /// Observed order of convergence against the previous row of the same study.
    pub order: Option<f64>,
}

/// A benchmark's result.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchTable {
    pub name: String,
    /// What `error` measures, e.g. "front position, relative to Neumann's solution".
    pub error_meaning: String,
    pub rows: Vec<BenchRow>,
    /// Further lines printed under the table (ratios, ranges, notes).
    pub notes: Vec<String>,
}

impl fmt::Display for BenchTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "benchmark {}: error = {}", self.name, self.error_meaning)?;
        writeln!(
            f,
            "{:<10} {:>10} {:>12} {:>12} {:>10} {:>7}",
            "preset", "mesh", "dt (s)", "error", "wall (s)", "order"
        )?;
        for r in &self.rows {
            let order = r.order.map_or(String::new(), |o| format!("{o:.2}"));
            writeln!(
                f,
                "{:<10} {:>10} {:>12.4e} {:>12.4e} {:>10.3} {:>7}",
                r.preset, r.mesh, r.dt, r.error, r.wall_time, order
            )?;
        }
        for n in &self.notes {
            writeln!(f, "{n}")?;
        }
        Ok(())
    }
}

/// Benchmarks `castfmu bench` knows.
pub const BENCHMARKS: &[&str] = &[
    "stefan",
    "plate",
    "fmu",
    "disk",
    "creeping",
    "sedimentation",
    "cavity",
    "softdisk",
    "stability",
    "modes",
    "plate-flow",
    "porosity",
];

/// Options of `castfmu bench`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BenchOptions {
    /// plate-flow: add the (long) accurate preset as the reference row; porosity:
    /// add the three castings at the accurate preset to the trend table.
    pub accurate: bool,
}

/// Runs benchmark `name` at every preset (default options).
pub fn bench(name: &str) -> anyhow::Result<BenchTable> {
    bench_with(name, BenchOptions::default())
}

/// Runs benchmark `name` at every preset.
pub fn bench_with(name: &str, options: BenchOptions) -> anyhow::Result<BenchTable> {
    match name {
        "stefan" => stefan(),
        "plate" => plate(),
        "fmu" => fmu_overhead(),
        "disk" => crate::bench_disk::disk(),
        "creeping" => crate::bench_disk::creeping(),
        "sedimentation" => crate::bench_disk::sedimentation(),
        "cavity" => crate::bench_cavity::cavity(),
        "softdisk" => crate::bench_bifilm::softdisk(),
        "stability" => crate::bench_bifilm::stability(),
        "modes" => crate::bench_bifilm::modes(),
        "plate-flow" => crate::bench_casting::plate_flow(options.accurate),
        "porosity" => crate::bench_porosity::porosity(options.accurate),
        _ => bail!(
            "unknown benchmark `{name}`; known: {}",
            BENCHMARKS.join(", ")
        ),
    }
}

/// Median of the wall times of `repeats` runs of `run` (these machines are noisy);
/// the other results are those of the last run (the solver is deterministic).
pub(crate) fn median_run<T>(
    repeats: usize,
    mut run: impl FnMut() -> anyhow::Result<T>,
    wall: impl Fn(&T) -> f64,
) -> anyhow::Result<(T, f64)> {
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let r = run()?;
        times.push(wall(&r));
        last = Some(r);
    }
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    // repeats.max(1) ≥ 1 iterations ran, so `last` is set.
    Ok((last.expect("at least one run"), median))
}

/// Stefan/Neumann: every preset, then a space study (fine fixed Δt) and a time study
/// (fine fixed mesh), each row with the observed order against the previous one.
fn stefan() -> anyhow::Result<BenchTable> {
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

/// The conduction-only A356 plate to complete solidification at every preset; the
/// error is the time of complete solidification relative to the accurate preset.
fn plate() -> anyhow::Result<BenchTable> {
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

/// What stepping the balanced plate through the packed Casting.fmu costs against the
/// native solver: the FMU loaded by the `fmi` crate's importer (no Python in the
/// loop), the same parameters and the same 2 s communication grid, every Real output
/// read after every step as a master recording all outputs would.
pub fn fmu_overhead() -> anyhow::Result<BenchTable> {
    let h = 2.0;
    let repeats = 5;
    let path = crate::pack::default_out_dir(&crate::pack::workspace_root()?).join("Casting.fmu");
    if !path.is_file() {
        bail!(
            "{} is missing: run `cargo run --release -p castfmu -- pack` first",
            path.display()
        );
    }
    let fmu = Fmu::load(&path)?;
    let outputs: Vec<u32> = casting::outputs::Output::all()
        .filter(|o| o.is_real())
        .map(|o| o.value_reference())
        .collect();
    let config = plate_config()?;

    let (native, native_wall) = median_run(
        repeats,
        || Ok(run_plate(Preset::Balanced, h)?),
        |r| r.wall_time,
    )?;
    let steps = (native.totals.solidification_end_time / h).ceil() as usize;

    let mut loop_walls = Vec::new();
    let mut total_walls = Vec::new();
    for _ in 0..repeats {
        let (loop_wall, total_wall) = step_through(&fmu, &config, &outputs, steps, h)?;
        loop_walls.push(loop_wall);
        total_walls.push(total_wall);
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (loop_wall, total_wall) = (median(loop_walls), median(total_walls));
    let mesh = format!("{}×{}", native.cells.0, native.cells.1);
    let row = |label: &str, wall: f64| BenchRow {
        preset: label.to_string(),
        mesh: mesh.clone(),
        dt: native.dt,
        error: wall / native_wall,
        wall_time: wall,
        order: None,
    };
    Ok(BenchTable {
        name: "fmu".into(),
        error_meaning: "wall time relative to the native solver (the cost ratio)".into(),
        rows: vec![
            row("native", native_wall),
            row("fmu-loop", loop_wall),
            row("fmu-all", total_wall),
        ],
        notes: vec![format!(
            "balanced plate, {steps} communication steps of {h} s, medians of {repeats}; \
             fmu-loop: fmi2DoStep + fmi2GetReal of {} outputs per step; fmu-all: also \
             instantiate, set {} parameters, initialise, free",
            outputs.len(),
            casting_params().len()
        )],
    })
}

/// One run through the FMU: instantiate, set every parameter of `config` the FMU
/// declares, initialise, `steps` steps of `h` reading `outputs` after each, free.
/// Returns the wall time of the stepping loop and of the whole (s).
fn step_through(
    fmu: &Fmu,
    config: &CastingConfig,
    outputs: &[u32],
    steps: usize,
    h: f64,
) -> anyhow::Result<(f64, f64)> {
    let fmu_err = |what: &str| {
        let what = what.to_string();
        move |e: Fmi2Error| anyhow::anyhow!("Casting.fmu {what}: {e:?}")
    };
    let total = std::time::Instant::now();
    let mut inst = fmu.instantiate("bench", false)?;
    for spec in casting_params() {
        let Ok(r) = fmu.value_reference(spec.key) else {
            continue;
        };
        match (spec.get)(config) {
            ParamValue::Real(x) => inst.set_real(&[r], &[x]).map(|_| ()),
            ParamValue::Integer(i) => inst.set_integer(&[r], &[i]).map(|_| ()),
            ParamValue::Boolean(b) => inst.set_boolean(&[r], &[i32::from(b)]).map(|_| ()),
        }
        .map_err(fmu_err(spec.key))?;
    }
    inst.setup_experiment(None, 0.0, None)
        .map_err(fmu_err("setup"))?;
    inst.enter_initialization_mode()
        .map_err(fmu_err("enter init"))?;
    inst.exit_initialization_mode()
        .map_err(fmu_err("exit init"))?;
    let mut values = vec![0.0; outputs.len()];
    let stepping = std::time::Instant::now();
    for k in 0..steps {
        inst.do_step(k as f64 * h, h, true)
            .map_err(fmu_err("doStep"))?;
        inst.get_real(outputs, &mut values)
            .map_err(fmu_err("getReal"))?;
    }
    let loop_wall = stepping.elapsed().as_secs_f64();
    drop(inst);
    Ok((loop_wall, total.elapsed().as_secs_f64()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_benchmark_lists_the_known_ones() {
        let err = bench("nope").unwrap_err().to_string();
        assert!(err.contains("stefan"), "{err}");
    }

    #[test]
    fn table_prints_every_column() {
        let t = BenchTable {
            name: "stefan".into(),
            error_meaning: "front position, relative".into(),
            rows: vec![BenchRow {
                preset: "fast".into(),
                mesh: "60×1".into(),
                dt: 0.5,
                error: 0.012,
                wall_time: 0.02,
                order: Some(1.98),
            }],
            notes: vec!["a note".into()],
        };
        let s = t.to_string();
        assert!(
            s.contains("fast")
                && s.contains("60×1")
                && s.contains("1.2000e-2")
                && s.contains("1.98")
                && s.contains("a note"),
            "{s}"
        );
    }
}
