//! The Bifilm model through the `Fmi2Model` trait (the C ABI is tested on the packed
//! FMU in the workspace's `tests/` crate). These test the plumbing — parameters,
//! inputs, bit-identity with the native solver, the discard path, FMU states — not
//! the solver's numbers (castfmu-core's IEFGM tests do that).

use bifilm::outputs::{Output, FARFIELD, OUTPUTS};
use bifilm::{parameters, start_config, BifilmModel};
use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::{BifilmConfig, FarField};
use castfmu_core::config::Preset;
use castfmu_core::exchange::{GRID_NX, GRID_NY};
use castfmu_fmi2::fmu_state::{self, Identity, LayerState, Snapshot};
use castfmu_fmi2::model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, VariableError};
use castfmu_fmi2::params::PARAMETER_VR_BASE;
use castfmu_fmi2::variables::{Causality, VariableKind};

#[derive(Default)]
struct Collect(Vec<String>);
impl Log for Collect {
    fn log(&mut self, _level: LogLevel, category: &'static str, message: &str) {
        self.0.push(format!("[{category}] {message}"));
    }
}

fn vr_of(name: &str) -> u32 {
    BifilmModel::model_info()
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// The small, quick case every stepping test runs: the fast preset on a coarser
/// 11 × 21 box, 3 disk rings (37 particles), rigid mode.
fn quick_config() -> BifilmConfig {
    let mut c = start_config();
    c.numerics.preset = Preset::Fast;
    c.mesh.nx = Some(11);
    c.mesh.ny = Some(21);
    c.solid.rings = Some(3);
    c
}

fn quick_model() -> BifilmModel {
    let mut m = BifilmModel::instantiate();
    let set_i = |m: &mut BifilmModel, name: &str, v: i32| {
        m.set_integer(vr_of(name), v, SetPhase::Instantiated)
            .unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    set_i(&mut m, "numerics.preset", 0);
    set_i(&mut m, "mesh.nx", 11);
    set_i(&mut m, "mesh.ny", 21);
    set_i(&mut m, "solid.rings", 3);
    assert_eq!(m.config(), &quick_config());
    m
}

const H: f64 = 2e-3;

fn all_outputs(m: &BifilmModel) -> Vec<u64> {
    Output::all()
        .map(|o| {
            if o.is_real() {
                m.get_real(o.value_reference()).unwrap().to_bits()
            } else {
                m.get_integer(o.value_reference()).unwrap() as u64
            }
        })
        .collect()
}

fn native_outputs(sim: &IefgmSimulation) -> Vec<u64> {
    bifilm::outputs::output_values(sim, None, 0.0)
        .into_iter()
        .zip(Output::all())
        .map(|(v, o)| if o.is_real() { v.to_bits() } else { v as u64 })
        .collect()
}

#[test]
fn the_variable_table_is_valid_fmi() {
    let info = BifilmModel::model_info();
    info.validate()
        .expect("variable table breaks an FMI 2.0 rule");
    let count = |c: Causality| info.variables.iter().filter(|v| v.causality == c).count();
    assert_eq!(count(Causality::Output), OUTPUTS.len());
    // farfield.u, farfield.v and farfield.T.
    assert_eq!(count(Causality::Input), 3 * GRID_NX * GRID_NY);
    assert_eq!(count(Causality::Parameter), parameters().specs().len());
    assert_eq!(
        info.variables
            .iter()
            .find(|v| v.name == "farfield.v[11,21]")
            .map(|v| v.causality),
        Some(Causality::Input)
    );
    // enumeration codes are spelled out for masters (and scripts/castfmu_scene.py)
    let mode = info
        .variables
        .iter()
        .find(|v| v.name == "coupling.mode")
        .unwrap();
    assert!(
        mode.description
            .contains("0 = tracer, 1 = rigid, 2 = elastic"),
        "{}",
        mode.description
    );
}

#[test]
fn parameter_start_values_are_the_scene_defaults() {
    let model = BifilmModel::instantiate();
    let defaults = start_config();
    for (i, spec) in parameters().specs().iter().enumerate() {
        let vr = PARAMETER_VR_BASE + i as u32;
        let var = BifilmModel::model_info()
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.causality == Causality::Parameter)
            .unwrap();
        assert_eq!(var.name, spec.key);
        match &var.kind {
            VariableKind::Real { start, .. } => {
                assert_eq!(*start, (spec.get)(&defaults).as_real());
                assert_eq!(Some(model.get_real(vr).unwrap()), *start);
            }
            VariableKind::Integer { start, .. } => {
                assert_eq!(*start, (spec.get)(&defaults).as_integer());
                assert_eq!(Some(model.get_integer(vr).unwrap()), *start);
            }
            VariableKind::Boolean { start } => {
                assert_eq!(*start, (spec.get)(&defaults).as_boolean());
                assert_eq!(Some(model.get_boolean(vr).unwrap()), *start);
            }
            VariableKind::String { .. } => panic!("no string parameters expected"),
        }
    }
}

#[test]
fn parameters_round_trip_and_impossible_values_are_refused_with_name_range_and_unit() {
    let mut model = BifilmModel::instantiate();
    model
        .set_real(
            vr_of("solid.youngs_modulus"),
            3000.0,
            SetPhase::Instantiated,
        )
        .unwrap();
    assert_eq!(
        model.get_real(vr_of("solid.youngs_modulus")).unwrap(),
        3000.0
    );
    assert_eq!(model.config().solid.youngs_modulus, 3000.0);
    model
        .set_integer(vr_of("coupling.mode"), 2, SetPhase::Initialization)
        .unwrap();
    assert_eq!(model.get_integer(vr_of("coupling.mode")).unwrap(), 2);
    model
        .set_boolean(vr_of("farfield.enabled"), true, SetPhase::Instantiated)
        .unwrap();
    assert!(model.config().farfield.enabled);

    let err = model
        .set_real(vr_of("fluid.viscosity"), -1.0, SetPhase::Instantiated)
        .unwrap_err();
    let VariableError::Invalid(msg) = err else {
        panic!("{err:?}")
    };
    assert_eq!(
        msg,
        "fluid.viscosity = -1 Pa.s is not allowed: must be in [1e-6, 1e4] Pa.s"
    );
    assert_eq!(model.get_real(vr_of("fluid.viscosity")).unwrap(), 2e-3);
    let err = model
        .set_integer(vr_of("coupling.mode"), 7, SetPhase::Instantiated)
        .unwrap_err();
    assert!(err.to_string().contains("coupling.mode = 7"), "{err}");
    // wrong types, outputs and unknown references
    assert!(matches!(
        model.set_real(vr_of("mesh.nx"), 4.0, SetPhase::Instantiated),
        Err(VariableError::WrongType { .. })
    ));
    assert!(model
        .set_real(vr_of("solid.centroid_x"), 4.0, SetPhase::Instantiated)
        .is_err());
    assert!(matches!(
        model.get_real(999_999),
        Err(VariableError::UnknownReference(999_999))
    ));
    // the far-field inputs: any finite velocity, never NaN
    let u = vr_of("farfield.u[3,7]");
    model.set_real(u, 0.25, SetPhase::StepMode).unwrap();
    assert_eq!(model.get_real(u).unwrap(), 0.25);
    let err = model.set_real(u, f64::NAN, SetPhase::StepMode).unwrap_err();
    assert!(err.to_string().contains("farfield.u[3,7]"), "{err}");
    assert_eq!(model.get_real(u).unwrap(), 0.25);
}

#[test]
fn outputs_before_initialization_are_the_initial_state() {
    let model = BifilmModel::instantiate();
    let c = start_config();
    assert_eq!(
        model.get_real(vr_of("solid.centroid_y")).unwrap(),
        c.solid.centre_y
    );
    assert_eq!(model.get_real(vr_of("solid.velocity_y")).unwrap(), 0.0);
    assert_eq!(
        model.get_real(vr_of("solid.frontal_width")).unwrap(),
        c.solid.size
    );
    assert_eq!(model.get_integer(vr_of("solver.substeps")).unwrap(), 0);
}

#[test]
fn an_invalid_combination_fails_initialization_with_the_reason() {
    let mut model = BifilmModel::instantiate();
    // inside its own range, but the disk would stick out of the 20 mm box
    model
        .set_real(vr_of("solid.centre_y"), 0.0195, SetPhase::Instantiated)
        .unwrap();
    let err = model
        .exit_initialization(0.0, &mut Collect::default())
        .unwrap_err();
    assert!(err.contains("solid.centre_y"), "{err}");
}

/// The FMU calls the same `advance` as the native run: identical bits, here with the
/// far field on and a linear shear sent as input (a divergence-free far field).
#[test]
fn stepping_through_the_model_equals_the_native_simulation() {
    let mut model = quick_model();
    model
        .set_boolean(vr_of("farfield.enabled"), true, SetPhase::Instantiated)
        .unwrap();
    let shear = |_x: f64, y: f64| [0.5 * (y - 0.01), 0.0];
    let field = FarField::sampled(0.010, 0.020, shear);
    for p in FARFIELD.points().filter(|p| p.field == 0) {
        model
            .set_real(
                FARFIELD.value_reference(p),
                field.u[p.index()],
                SetPhase::Instantiated,
            )
            .unwrap();
    }
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();

    let mut config = quick_config();
    config.farfield.enabled = true;
    let mut native = IefgmSimulation::new(config.setup_with_farfield(&field).unwrap()).unwrap();
    assert_eq!(all_outputs(&model), native_outputs(&native));

    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(model.do_step(t, H, &mut log), StepOutcome::Completed);
        native.advance(H).unwrap();
        t += H;
        assert_eq!(all_outputs(&model), native_outputs(&native));
    }
    // the step really advanced the coupled state
    assert!(model.get_integer(vr_of("solver.substeps")).unwrap() >= 3);
    let time = model.get_real(vr_of("solver.time")).unwrap();
    assert!((time - 3.0 * H).abs() < 1e-12, "{time}");
    // the shear reached the fluid: the top wall moves at +0.005 m/s
    let top = model
        .simulation()
        .unwrap()
        .fluid()
        .velocity_at(0.005, 0.020);
    assert!((top[0] - 0.005).abs() < 1e-12, "{top:?}");
}

/// A step the fluid cannot complete (Picard allowed one iteration at a 1e-14
/// tolerance) is discarded, not failed: the model stops at a consistent time inside
/// the step, says why, and its outputs show that state.
#[test]
fn a_step_that_cannot_be_completed_is_discarded_with_the_time_reached() {
    let mut model = quick_model();
    let set_i = |m: &mut BifilmModel, name: &str, v: i32| {
        m.set_integer(vr_of(name), v, SetPhase::Instantiated)
            .unwrap()
    };
    set_i(&mut model, "numerics.nonlinear", 1);
    set_i(&mut model, "numerics.fluid_max_iterations", 1);
    model
        .set_real(
            vr_of("numerics.fluid_tolerance"),
            1e-14,
            SetPhase::Instantiated,
        )
        .unwrap();
    let mut log = Collect::default();
    model.exit_initialization(0.5, &mut log).unwrap();
    match model.do_step(0.5, H, &mut log) {
        StepOutcome::Discarded {
            reached_time,
            reason,
        } => {
            assert!((0.5..0.5 + H).contains(&reached_time), "{reached_time}");
            assert!(reason.contains("could not be completed"), "{reason}");
            let time = model.get_real(vr_of("solver.time")).unwrap();
            assert_eq!(time, reached_time);
            for o in Output::all().filter(|o| o.is_real()) {
                let v = model.get_real(o.value_reference()).unwrap();
                assert!(v.is_finite(), "{} = {v}", o.name());
            }
        }
        other => panic!("expected a discard, got {other:?}"),
    }
}

/// An FMU state: the deep copy of fmi2GetFMUstate continues bit for bit, and so does
/// one serialised (CBOR, fmi2SerializeFMUstate's format) and restored into a fresh
/// instance: the step depends on the dynamic state alone (a fresh fluid LU every
/// solve, the augmentation block's node set in the state; docs/FMI.md).
#[test]
fn a_state_continues_bit_for_bit_serialized_or_not() {
    let mut model = quick_model();
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();
    for k in 0..2 {
        assert_eq!(
            model.do_step(k as f64 * H, H, &mut log),
            StepOutcome::Completed
        );
    }
    let mut copy = model.clone();
    let id = Identity {
        model_identifier: "Bifilm",
        guid: "test",
    };
    let blob = fmu_state::serialize(
        &Snapshot {
            layer: LayerState::instantiated(),
            model: model.clone(),
        },
        id,
    )
    .unwrap();
    let restored: Snapshot<BifilmModel> = fmu_state::deserialize(&blob, id).unwrap();
    let mut restored = restored.model;
    assert_eq!(all_outputs(&restored), all_outputs(&model));
    assert_eq!(restored.config(), model.config());
    for k in 2..6 {
        let t = k as f64 * H;
        assert_eq!(model.do_step(t, H, &mut log), StepOutcome::Completed);
        assert_eq!(copy.do_step(t, H, &mut log), StepOutcome::Completed);
        assert_eq!(restored.do_step(t, H, &mut log), StepOutcome::Completed);
        assert_eq!(all_outputs(&copy), all_outputs(&model));
        assert_eq!(all_outputs(&restored), all_outputs(&model), "t = {t}");
    }
    // fixed parameters stay fixed after initialization
    let err = model
        .set_real(vr_of("solid.density"), 9000.0, SetPhase::StepMode)
        .unwrap_err();
    assert!(err.to_string().contains("solid.density"), "{err}");
}
