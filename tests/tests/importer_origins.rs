//! The bifilm feedback of Casting.fmu through the C ABI, driven by the `fmi` crate's
//! importer: origins sent through `origin.density` reproduce the native
//! `add_pore_origins` run bit for bit, and a refused request (fmi2Error) leaves a
//! state that fmi2SetFMUstate brings back, after which the instance goes on as if
//! nothing had been refused (fmus/casting/src/origins.rs documents the semantics).

use castfmu::fmu::Fmu;
use castfmu_core::casting::CastingSimulation;
use castfmu_tests::{load_fmu, vr};
use casting::start_config;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::traits::FmiStatus;
use fmi::CS;

const STEP: f64 = 4.0;
/// A cell of the coarse plate where pores originate (fmus/casting/tests/model.rs).
const POINT: (f64, f64) = (0.011, 0.056);

/// The coarse porous plate without inclusions (n0 = 0), initialised at t = 0.
fn porous(import: &Fmu) -> Instance<CS> {
    let mut inst = import.instantiate("origins", true).expect("instantiate");
    let mesh = [vr(import, "mesh.nx"), vr(import, "mesh.ny")];
    inst.set_integer(&mesh, &[6, 40]).expect("set mesh");
    let physics = ["physics.flow", "physics.solutes.h", "physics.porosity"].map(|n| vr(import, n));
    inst.set_boolean(&physics, &[1, 1, 1]).expect("set physics");
    inst.set_real(&[vr(import, "porosity.n0")], &[0.0])
        .expect("set n0");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

fn get(import: &Fmu, inst: &mut Instance<CS>, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(import, name)], &mut v)
        .unwrap_or_else(|e| panic!("get {name}: {e:?}"));
    v[0]
}

fn send(import: &Fmu, inst: &mut Instance<CS>, x: f64, y: f64, density: f64) -> bool {
    let refs = ["origin.x", "origin.y", "origin.density"].map(|n| vr(import, n));
    inst.set_real(&refs, &[x, y, density]).is_ok()
}

#[test]
fn origins_through_the_c_abi_equal_the_native_run_and_a_refusal_is_undone_by_a_state() {
    let import = load_fmu("Casting");
    let mut inst = porous(&import);
    let mut config = start_config();
    config.mesh.nx = Some(6);
    config.mesh.ny = Some(40);
    config.physics.flow = true;
    config.physics.solutes.h = true;
    config.physics.porosity = true;
    config.porosity.n0 = 0.0;
    let mut native = CastingSimulation::new(&config).expect("native");
    let (x, y) = POINT;
    let mut t = 0.0;
    for k in 0..50 {
        if k == 3 {
            assert!(send(&import, &mut inst, x, y, 1e11));
            native.add_pore_origins(x, y, 1e11).expect("in the casting");
        }
        if k == 6 {
            let saved = inst.get_fmu_state().expect("get state");
            // A decrease: fmi2SetReal answers fmi2Error; getters still answer.
            assert!(!send(&import, &mut inst, x, y, 5e10));
            assert_eq!(get(&import, &mut inst, "origin.density"), 1e11);
            inst.set_fmu_state(&saved)
                .ok()
                .expect("leave the error state");
            // More origins at a point outside the window (x0 = 3 mm): the step is
            // refused with fmi2Error before anything changes.
            assert!(send(&import, &mut inst, 0.001, y, 2e11));
            assert!(inst.do_step(t, STEP, true).is_err());
            inst.set_fmu_state(&saved)
                .ok()
                .expect("leave the error state");
            assert_eq!(get(&import, &mut inst, "origin.density"), 1e11);
            assert_eq!(get(&import, &mut inst, "origin.x"), x);
        }
        inst.do_step(t, STEP, true).expect("doStep");
        native.advance(STEP).expect("native advance");
        t += STEP;
    }
    let cell = native.mesh().cell_at(x, y);
    let f = native.porosity().expect("porosity")[cell];
    assert!(f > 0.0, "no pore grew");
    // Bit for bit: the refusals left no trace.
    assert_eq!(
        get(&import, &mut inst, "casting.max_porosity").to_bits(),
        f.to_bits()
    );
    assert_eq!(
        get(&import, &mut inst, "casting.porosity").to_bits(),
        native.mean_porosity().to_bits()
    );
}
