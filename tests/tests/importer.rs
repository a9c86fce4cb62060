//! Casting.fmu loaded and stepped from Rust through the `fmi` crate's importer — an
//! FMI master written by someone else — and compared bit for bit with the native
//! solver; FMU states through the C ABI; two instances on two threads.

use castfmu::fmu::Fmu;
use castfmu_core::casting::CastingSimulation;
use castfmu_tests::{load_fmu, vr};
use casting::start_config;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::traits::FmiStatus;
use fmi::CS;

/// The coarse plate every test runs: 6 × 40 cells, the defaults otherwise.
const NX: i32 = 6;
const NY: i32 = 40;
const STEP: f64 = 2.0;
const STEPS: usize = 6;

fn import() -> Fmu {
    load_fmu("Casting")
}

/// Instantiates, sets the coarse mesh and initialises at t = 0.
fn initialised(import: &Fmu, name: &str) -> Instance<CS> {
    let mut inst = import.instantiate(name, true).expect("instantiate");
    let mesh = [vr(import, "mesh.nx"), vr(import, "mesh.ny")];
    inst.set_integer(&mesh, &[NX, NY]).expect("set mesh");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

/// Steps `steps` times from `t0` and returns probe.T after each step.
fn probe_history(import: &Fmu, inst: &mut Instance<CS>, t0: f64, steps: usize) -> Vec<f64> {
    let probe = [vr(import, "probe.T")];
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        inst.do_step(t0 + k as f64 * STEP, STEP, true)
            .expect("doStep");
        let mut v = [0.0];
        inst.get_real(&probe, &mut v).expect("get probe.T");
        out.push(v[0]);
    }
    out
}

fn native_history(steps: usize) -> Vec<f64> {
    let mut config = start_config();
    config.mesh.nx = Some(NX as u32);
    config.mesh.ny = Some(NY as u32);
    let mut sim = CastingSimulation::new(&config).expect("native simulation");
    (0..steps)
        .map(|_| {
            sim.advance(STEP).expect("native advance");
            sim.probe().temperature
        })
        .collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_fmu_stepped_by_the_fmi_crate_equals_the_native_run_bit_for_bit() {
    let import = import();
    let mut inst = initialised(&import, "importer");
    let fmu = probe_history(&import, &mut inst, 0.0, STEPS);
    assert_eq!(bits(&fmu), bits(&native_history(STEPS)));
    // the chill is cooling the plate: the probe left the initial temperature
    assert!(fmu[STEPS - 1] < start_config().initial.temperature);
    inst.terminate().expect("terminate");
}

#[test]
fn get_set_fmu_state_and_a_serialized_state_in_a_new_instance_continue_bit_for_bit() {
    let import = import();
    let mut inst = initialised(&import, "state");
    probe_history(&import, &mut inst, 0.0, 2);
    let saved = inst.get_fmu_state().expect("get state");
    let reference = probe_history(&import, &mut inst, 2.0 * STEP, 3);

    // back in time in the same instance
    inst.set_fmu_state(&saved).ok().expect("set state");
    let again = probe_history(&import, &mut inst, 2.0 * STEP, 3);
    assert_eq!(bits(&again), bits(&reference));

    // serialized, then restored into a fresh instance of the same FMU
    let blob = inst.serialize_fmu_state(&saved).expect("serialize");
    let mut fresh = initialised(&import, "fresh");
    let restored = fresh.deserialize_fmu_state(&blob).expect("deserialize");
    fresh
        .set_fmu_state(&restored)
        .ok()
        .expect("set restored state");
    let continued = probe_history(&import, &mut fresh, 2.0 * STEP, 3);
    assert_eq!(bits(&continued), bits(&reference));

    // a corrupted or truncated blob is refused with fmi2Error; the instance is then in
    // the error state (FMI 2.0 §4.2.4), left by setting a good state, after which it
    // continues as before
    let mut corrupted = blob.clone();
    let middle = corrupted.len() / 2;
    corrupted[middle] ^= 0x5a;
    assert!(fresh.deserialize_fmu_state(&corrupted).is_err());
    assert!(fresh
        .deserialize_fmu_state(&blob[..blob.len() / 3])
        .is_err());
    fresh
        .set_fmu_state(&restored)
        .ok()
        .expect("a good state leaves the error state");
    let after_refusal = probe_history(&import, &mut fresh, 2.0 * STEP, 3);
    assert_eq!(bits(&after_refusal), bits(&reference));
}

#[test]
fn two_instances_on_two_threads_equal_sequential_runs() {
    let import = import();
    let sequential = {
        let mut inst = initialised(&import, "sequential");
        probe_history(&import, &mut inst, 0.0, STEPS)
    };
    let parallel: Vec<Vec<f64>> = std::thread::scope(|scope| {
        let runs: Vec<_> = (0..2)
            .map(|k| {
                let import = &import;
                scope.spawn(move || {
                    let mut inst = initialised(import, &format!("thread{k}"));
                    probe_history(import, &mut inst, 0.0, STEPS)
                })
            })
            .collect();
        runs.into_iter()
            .map(|r| r.join().expect("thread ran"))
            .collect()
    });
    for run in &parallel {
        assert_eq!(bits(run), bits(&sequential));
    }
}

#[test]
fn an_impossible_parameter_is_refused_and_the_instance_survives() {
    let import = import();
    let mut inst = import.instantiate("bad", true).expect("instantiate");
    let k_l = [vr(&import, "alloy.k_l")];
    assert!(inst.set_real(&k_l, &[f64::NAN]).is_err());
    // after fmi2Error the instance may only be freed or reset (FMI 2.0 §4.2.4); reset works
    assert!(inst.reset().is_ok());
    assert!(inst.set_real(&k_l, &[-3.0]).is_err());
    assert!(inst.reset().is_ok());
    inst.set_real(&k_l, &[90.0])
        .expect("a valid conductivity is accepted");
}
