//! Bifilm.fmu loaded and stepped through the `fmi` crate's importer (an FMI master
//! written by others) and compared bit for bit with the native IEFGM solver; FMU
//! states through the C ABI.

use bifilm::start_config;
use castfmu::fmu::Fmu;
use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::config::Preset;
use castfmu_tests::{load_fmu, vr};
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::traits::FmiStatus;
use fmi::CS;

const STEP: f64 = 2e-3;

fn import() -> Fmu {
    load_fmu("Bifilm")
}

/// The quick case: fast preset, 11 × 21 elements, a 37-particle disk.
fn initialised(import: &Fmu, name: &str) -> Instance<CS> {
    let mut inst = import.instantiate(name, true).expect("instantiate");
    let names = ["numerics.preset", "mesh.nx", "mesh.ny", "solid.rings"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(import, n)).collect();
    inst.set_integer(&vrs, &[0, 11, 21, 3])
        .expect("set quick case");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

fn history(import: &Fmu, inst: &mut Instance<CS>, t0: f64, steps: usize) -> Vec<f64> {
    let outs = [
        vr(import, "solid.centroid_y"),
        vr(import, "solid.velocity_y"),
    ];
    let mut out = Vec::new();
    for k in 0..steps {
        inst.do_step(t0 + k as f64 * STEP, STEP, true)
            .expect("doStep");
        let mut v = [0.0; 2];
        inst.get_real(&outs, &mut v).expect("get outputs");
        out.extend(v);
    }
    out
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_fmu_stepped_by_the_fmi_crate_equals_the_native_run_bit_for_bit() {
    let import = import();
    let mut inst = initialised(&import, "importer");
    let fmu = history(&import, &mut inst, 0.0, 4);
    let mut config = start_config();
    config.numerics.preset = Preset::Fast;
    config.mesh.nx = Some(11);
    config.mesh.ny = Some(21);
    config.solid.rings = Some(3);
    let mut sim = IefgmSimulation::new(config.setup().unwrap()).unwrap();
    let native: Vec<f64> = (0..4)
        .flat_map(|_| {
            sim.advance(STEP).unwrap();
            let d = sim.diagnostics();
            [d.centroid[1], d.velocity[1]]
        })
        .collect();
    assert_eq!(bits(&fmu), bits(&native));
    assert!(fmu[7] < 0.0, "the disk falls");
    inst.terminate().expect("terminate");
}

#[test]
fn get_and_set_fmu_state_continue_bit_for_bit_and_a_serialized_one_restores() {
    let import = import();
    let mut inst = initialised(&import, "state");
    history(&import, &mut inst, 0.0, 2);
    let saved = inst.get_fmu_state().expect("get state");
    let reference = history(&import, &mut inst, 2.0 * STEP, 2);
    inst.set_fmu_state(&saved).ok().expect("set state");
    let again = history(&import, &mut inst, 2.0 * STEP, 2);
    assert_eq!(bits(&again), bits(&reference));

    // serialized into a fresh instance: the solver is rebuilt and its dynamic state
    // restored; the step depends on that state alone (a fresh fluid LU every solve,
    // the augmentation block's node set in the state), so it continues bit for bit
    let blob = inst.serialize_fmu_state(&saved).expect("serialize");
    let mut fresh = initialised(&import, "fresh");
    let restored = fresh.deserialize_fmu_state(&blob).expect("deserialize");
    fresh.set_fmu_state(&restored).ok().expect("set restored");
    let continued = history(&import, &mut fresh, 2.0 * STEP, 2);
    assert_eq!(bits(&continued), bits(&reference));
    let mut corrupted = blob.clone();
    let middle = corrupted.len() / 2;
    corrupted[middle] ^= 0x5a;
    assert!(fresh.deserialize_fmu_state(&corrupted).is_err());
}

#[test]
fn a_nan_far_field_input_is_refused_and_the_instance_survives() {
    let import = import();
    let mut inst = import.instantiate("bad", true).expect("instantiate");
    let u = [vr(&import, "farfield.u[6,11]")];
    assert!(inst.set_real(&u, &[f64::NAN]).is_err());
    assert!(inst.reset().is_ok());
    inst.set_real(&u, &[0.01])
        .expect("a finite velocity is accepted");
    // readable from initialization mode on (fmi2GetReal is not allowed before)
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    let mut back = [0.0];
    inst.get_real(&u, &mut back).expect("get input");
    assert_eq!(back[0], 0.01);
}

/// A step the fluid cannot complete (Picard allowed one iteration at a 1e-14
/// tolerance) answers fmi2Discard through the C ABI, and fmi2LastSuccessfulTime says
/// how far the model got (here: the start of the step, before the first sub-step).
#[test]
fn a_step_that_cannot_be_completed_is_discarded_with_the_last_successful_time() {
    let import = import();
    let mut inst = import.instantiate("discard", true).expect("instantiate");
    let names = [
        "numerics.preset",
        "mesh.nx",
        "mesh.ny",
        "solid.rings",
        "numerics.nonlinear",
        "numerics.fluid_max_iterations",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(&import, n)).collect();
    inst.set_integer(&vrs, &[0, 11, 21, 3, 1, 1]).expect("set");
    inst.set_real(&[vr(&import, "numerics.fluid_tolerance")], &[1e-14])
        .expect("set tolerance");
    inst.setup_experiment(None, 0.25, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    let err = inst.do_step(0.25, STEP, true).unwrap_err();
    assert!(matches!(err, fmi::fmi2::Fmi2Error::Discard), "{err:?}");
    let t = inst.last_successful_time().expect("fmi2LastSuccessfulTime");
    assert!((0.25..0.25 + STEP).contains(&t), "{t}");
}
