//! The Casting model through the `Fmi2Model` trait (the C ABI is tested on the packed
//! FMU in the workspace's `tests/` crate).

use castfmu_core::{CastingConfig, CastingSimulation};
use castfmu_fmi2::fmu_state::{self, Identity, LayerState, Snapshot};
use castfmu_fmi2::model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, VariableError};
use castfmu_fmi2::variables::{Causality, VariableKind};
use casting::outputs::{Output, WINDOW_NX, WINDOW_NY};
use casting::{fmu_params, start_config, CastingModel, PARAMETER_VR_BASE};

#[derive(Default)]
struct Collect(Vec<String>);
impl Log for Collect {
    fn log(&mut self, _level: LogLevel, category: &'static str, message: &str) {
        self.0.push(format!("[{category}] {message}"));
    }
}

fn vr_of(name: &str) -> u32 {
    CastingModel::model_info()
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// A small, fast configuration: a coarse plate for a few seconds.
fn coarse(model: &mut CastingModel) {
    let set_i = |m: &mut CastingModel, name: &str, v: i32| {
        m.set_integer(vr_of(name), v, SetPhase::Instantiated)
            .unwrap()
    };
    set_i(model, "mesh.nx", 6);
    set_i(model, "mesh.ny", 40);
}

#[test]
fn the_variable_table_is_valid_fmi() {
    let info = CastingModel::model_info();
    info.validate()
        .expect("variable table breaks an FMI 2.0 rule");
    let outputs = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    // 24 scalars and the 11 × 21 window of T, u and v.
    assert_eq!(outputs, 24 + 3 * WINDOW_NX * WINDOW_NY);
    assert_eq!(
        info.variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .count(),
        fmu_params().len()
    );
}

#[test]
fn parameter_start_values_are_the_scene_defaults() {
    let model = CastingModel::instantiate();
    let defaults = start_config();
    for (i, spec) in fmu_params().iter().enumerate() {
        let vr = PARAMETER_VR_BASE + i as u32;
        let var = CastingModel::model_info()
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
            }
            VariableKind::String { .. } => panic!("no string parameters expected"),
        }
    }
}

#[test]
fn an_impossible_value_is_refused_with_name_value_range_and_unit() {
    let mut model = CastingModel::instantiate();
    let err = model
        .set_real(vr_of("alloy.k_l"), -3.0, SetPhase::Instantiated)
        .unwrap_err();
    let VariableError::Invalid(msg) = err else {
        panic!("{err:?}")
    };
    assert!(
        msg.contains("alloy.k_l") && msg.contains("-3") && msg.contains("W/(m.K)"),
        "{msg}"
    );
    // the refused value did not replace the start value
    assert_eq!(
        model.get_real(vr_of("alloy.k_l")).unwrap(),
        CastingConfig::default().alloy.k_l
    );

    let err = model
        .set_real(vr_of("initial.temperature"), -1.0, SetPhase::Instantiated)
        .unwrap_err();
    assert!(err.to_string().contains("initial.temperature"), "{err}");
    // a Real setter on an Integer parameter, and an output, are refused
    assert!(model
        .set_real(vr_of("mesh.nx"), 4.0, SetPhase::Instantiated)
        .is_err());
    assert!(model
        .set_real(vr_of("probe.T"), 4.0, SetPhase::Instantiated)
        .is_err());
    assert!(matches!(
        model.get_real(999_999),
        Err(VariableError::UnknownReference(999_999))
    ));
}

#[test]
fn fixed_parameters_cannot_change_in_step_mode() {
    let mut model = CastingModel::instantiate();
    coarse(&mut model);
    model
        .exit_initialization(0.0, &mut Collect::default())
        .unwrap();
    let err = model
        .set_real(vr_of("alloy.k_l"), 90.0, SetPhase::StepMode)
        .unwrap_err();
    assert!(err.to_string().contains("alloy.k_l"), "{err}");
}

/// The FMU calls the same `advance` as the native run: identical bits.
#[test]
fn stepping_through_the_model_equals_the_native_simulation() {
    let mut model = CastingModel::instantiate();
    coarse(&mut model);
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();

    let mut config = start_config();
    config.mesh.nx = Some(6);
    config.mesh.ny = Some(40);
    let mut native = CastingSimulation::new(&config).unwrap();

    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(model.do_step(t, 2.0, &mut log), StepOutcome::Completed);
        native.advance(2.0).unwrap();
        t += 2.0;
        let probe = native.probe();
        assert_eq!(
            model.get_real(vr_of("probe.T")).unwrap().to_bits(),
            probe.temperature.to_bits()
        );
        let window = native.window_temperature();
        assert_eq!(
            model.get_real(vr_of("window.T[11,21]")).unwrap().to_bits(),
            window[WINDOW_NX * WINDOW_NY - 1].to_bits()
        );
    }
    assert!(model.get_integer(vr_of("solver.substeps")).unwrap() >= 1);
    // cooling has started at the chill: the probe is below the initial temperature
    assert!(model.get_real(vr_of("probe.T")).unwrap() <= start_config().initial.temperature);
}

#[test]
fn outputs_before_initialization_are_the_initial_state() {
    let model = CastingModel::instantiate();
    let t0 = start_config().initial.temperature;
    assert_eq!(model.get_real(vr_of("probe.T")).unwrap(), t0);
    assert_eq!(model.get_real(vr_of("window.T[6,11]")).unwrap(), t0);
    // 958 K is above the A356 liquidus (≈ 885 K): all liquid
    assert_eq!(model.get_real(vr_of("probe.liquid_fraction")).unwrap(), 1.0);
    assert!(matches!(
        Output::from_vr(vr_of("casting.fully_solid")),
        Some(Output::FullySolid)
    ));
}

/// A step the solver cannot complete accurately (Newton allowed one iteration at a
/// 1e-12 K tolerance, a 50 s internal step) is discarded, not failed: the model stops
/// at a consistent time before the end of the step, says why, and its outputs show
/// that state — nothing computed is lost.
#[test]
fn a_step_that_cannot_converge_is_discarded_with_the_time_reached() {
    let mut model = CastingModel::instantiate();
    coarse(&mut model);
    let set_r = |m: &mut CastingModel, name: &str, v: f64| {
        m.set_real(vr_of(name), v, SetPhase::Instantiated).unwrap()
    };
    set_r(&mut model, "solver.tolerance", 1e-12);
    set_r(&mut model, "time.dt", 50.0);
    model
        .set_integer(vr_of("solver.max_iterations"), 1, SetPhase::Instantiated)
        .unwrap();
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();
    match model.do_step(0.0, 100.0, &mut log) {
        StepOutcome::Discarded {
            reached_time,
            reason,
        } => {
            assert!(
                (0.0..100.0).contains(&reached_time),
                "reached {reached_time}"
            );
            assert!(reason.contains("could not be completed"), "{reason}");
            let t = model.get_real(vr_of("probe.T")).unwrap();
            assert!(
                t.is_finite() && t <= start_config().initial.temperature,
                "{t}"
            );
        }
        other => panic!("expected a discard, got {other:?}"),
    }
}

#[test]
fn the_melt_physics_switched_on_by_parameters_steps_like_the_native_model() {
    let mut model = CastingModel::instantiate();
    coarse(&mut model);
    for name in [
        "physics.flow",
        "physics.solutes.si",
        "physics.solutes.mg",
        "physics.solutes.h",
    ] {
        model
            .set_boolean(vr_of(name), true, SetPhase::Instantiated)
            .unwrap();
    }
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();
    let mut config = start_config();
    config.mesh.nx = Some(6);
    config.mesh.ny = Some(40);
    config.physics.flow = true;
    config.physics.solutes.si = true;
    config.physics.solutes.mg = true;
    config.physics.solutes.h = true;
    let mut native = CastingSimulation::new(&config).unwrap();
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(model.do_step(t, 4.0, &mut log), StepOutcome::Completed);
        native.advance(4.0).unwrap();
        t += 4.0;
    }
    // The same deterministic solver behind the FMU: bit-identical outputs.
    let u = native.window_velocity();
    assert_eq!(
        model.get_real(vr_of("window.v[6,11]")).unwrap().to_bits(),
        u[5 + 10 * WINDOW_NX][1].to_bits()
    );
    assert!(model.get_real(vr_of("casting.max_speed")).unwrap() > 0.0);
    let seg = model.get_real(vr_of("probe.segregation_si")).unwrap();
    let p = config.probe;
    assert_eq!(
        seg.to_bits(),
        (100.0 * native.segregation_at("Si", p.x, p.y)).to_bits()
    );
    // The pressure below the open top is at least the metallostatic head.
    let head = config.flow.ambient_pressure
        + config.alloy.rho_l * config.flow.gravity * (config.domain.height - p.y);
    assert!(model.get_real(vr_of("probe.pressure")).unwrap() > 0.99 * head);
}

/// Every output of the model as bits (Booleans as 0/1).
fn all_output_bits(m: &CastingModel) -> Vec<u64> {
    Output::all()
        .map(|o| {
            let vr = o.value_reference();
            match o {
                Output::FullySolid => u64::from(m.get_boolean(vr).unwrap()),
                Output::Substeps => m.get_integer(vr).unwrap() as u64,
                _ => m.get_real(vr).unwrap().to_bits(),
            }
        })
        .collect()
}

/// fmi2SerializeFMUstate / fmi2DeSerializeFMUstate with the melt physics: the coarse
/// plate with flow and Si, Mg, H, serialized mid-solidification (mushy zone, flow,
/// Scheil history, coupling predictor all live), continues bit for bit — in the
/// instance that was serialized and in a fresh one built from the bytes — like the
/// uninterrupted run. Bit-identity is the right tolerance: the solver is
/// deterministic and CBOR keeps every f64's bits, so anything lost in the state
/// (a skipped field that matters) shows as a difference.
#[test]
fn a_serialized_state_with_the_melt_physics_continues_bit_for_bit() {
    let melt_model = || {
        let mut model = CastingModel::instantiate();
        coarse(&mut model);
        for name in [
            "physics.flow",
            "physics.solutes.si",
            "physics.solutes.mg",
            "physics.solutes.h",
        ] {
            model
                .set_boolean(vr_of(name), true, SetPhase::Instantiated)
                .unwrap();
        }
        model
    };
    let id = Identity {
        model_identifier: "Casting",
        guid: "test",
    };
    let mut log = Collect::default();
    let (h, split, end) = (4.0, 30, 60);
    let mut uninterrupted = melt_model();
    uninterrupted.exit_initialization(0.0, &mut log).unwrap();
    let mut serialized = melt_model();
    serialized.exit_initialization(0.0, &mut log).unwrap();
    for k in 0..split {
        let t = k as f64 * h;
        assert_eq!(
            uninterrupted.do_step(t, h, &mut log),
            StepOutcome::Completed
        );
        assert_eq!(serialized.do_step(t, h, &mut log), StepOutcome::Completed);
    }
    // Mid-solidification: part of the casting solid, the flow running.
    let solid = serialized
        .get_real(vr_of("casting.solid_fraction"))
        .unwrap();
    assert!(
        solid > 0.1 && solid < 0.9,
        "solid fraction {solid} at the split"
    );
    assert!(serialized.get_real(vr_of("casting.max_speed")).unwrap() > 0.0);
    let snapshot = |m: &CastingModel| Snapshot {
        layer: LayerState::instantiated(),
        model: m.clone(),
    };
    let blob = fmu_state::serialize(&snapshot(&serialized), id).unwrap();
    let restored: Snapshot<CastingModel> = fmu_state::deserialize(&blob, id).unwrap();
    let mut restored = restored.model;
    // The round trip is exact: the restored instance serializes to the same bytes.
    // (After continuing, the states differ only in the flow's solver-rebuild
    // counter, which counts "since construction or restore" by design.)
    assert!(fmu_state::serialize(&snapshot(&restored), id).unwrap() == blob);
    assert_eq!(all_output_bits(&restored), all_output_bits(&uninterrupted));
    for k in split..end {
        let t = k as f64 * h;
        assert_eq!(
            uninterrupted.do_step(t, h, &mut log),
            StepOutcome::Completed
        );
        assert_eq!(serialized.do_step(t, h, &mut log), StepOutcome::Completed);
        assert_eq!(restored.do_step(t, h, &mut log), StepOutcome::Completed);
        let reference = all_output_bits(&uninterrupted);
        assert!(
            all_output_bits(&serialized) == reference,
            "the serialized instance differs at t = {}",
            t + h
        );
        assert!(
            all_output_bits(&restored) == reference,
            "the restored instance differs at t = {}",
            t + h
        );
    }
}
