//! `castfmu bench fmu`: what stepping the packed Casting.fmu through an FMI importer
//! costs against the native solver.

use anyhow::bail;
use castfmu_core::casting::{casting_params, CastingConfig};
use castfmu_core::config::{ParamValue, Preset};
use castfmu_core::verification::{plate_config, run_plate};
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::Fmi2Error;

use super::table::{BenchRow, BenchTable};
use super::timing::{median, median_run};
use crate::fmu::Fmu;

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
