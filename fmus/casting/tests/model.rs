//! The Casting model through the `Fmi2Model` trait (the C ABI is tested on the packed
//! FMU in the workspace's `tests/` crate).

use castfmu_core::casting::porosity::MASS_FRACTION_PER_CC_100G;
use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::exchange::{GRID_NX, GRID_NY};
use castfmu_fmi2::fmu_state::{self, Identity, LayerState, Snapshot};
use castfmu_fmi2::model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, VariableError};
use castfmu_fmi2::params::PARAMETER_VR_BASE;
use castfmu_fmi2::variables::{Causality, VariableKind};
use casting::outputs::Output;
use casting::{parameters, start_config, CastingModel};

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
    // 32 scalars and the 11 × 21 window of T, u, v, liquid fraction and porosity.
    assert_eq!(outputs, 32 + 5 * GRID_NX * GRID_NY);
    let inputs: Vec<&str> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(inputs, ["origin.x", "origin.y", "origin.density"]);
    // The porosity parameters come from the core's registry by themselves.
    for key in [
        "physics.porosity",
        "porosity.d0",
        "porosity.n0",
        "porosity.alpha",
        "porosity.sigma",
        "porosity.flux",
        "porosity.gas_pressure",
        "porosity.inclusion_y_max",
    ] {
        let v = info.variables.iter().find(|v| v.name == key);
        assert!(
            v.is_some_and(|v| v.causality == Causality::Parameter),
            "{key} is not an FMU parameter"
        );
    }
    assert_eq!(
        info.variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .count(),
        parameters().specs().len()
    );
}

#[test]
fn parameter_start_values_are_the_scene_defaults() {
    let model = CastingModel::instantiate();
    let defaults = start_config();
    for (i, spec) in parameters().specs().iter().enumerate() {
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
            window[GRID_NX * GRID_NY - 1].to_bits()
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

/// The coarse plate with flow and Si, Mg, H switched on by parameters.
fn melt_model() -> CastingModel {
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
}

#[test]
fn the_melt_physics_switched_on_by_parameters_steps_like_the_native_model() {
    let mut model = melt_model();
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
        u[5 + 10 * GRID_NX][1].to_bits()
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

/// The serialized and the restored instance give the uninterrupted one's outputs,
/// bit for bit, at time `t`.
fn assert_same_outputs(
    uninterrupted: &CastingModel,
    serialized: &CastingModel,
    restored: &CastingModel,
    t: f64,
) {
    let reference = all_output_bits(uninterrupted);
    assert!(
        all_output_bits(serialized) == reference,
        "the serialized instance differs at t = {t}"
    );
    assert!(
        all_output_bits(restored) == reference,
        "the restored instance differs at t = {t}"
    );
}

/// fmi2SerializeFMUstate then fmi2DeSerializeFMUstate into a fresh model: the
/// restored model, checked to re-serialize to the very same bytes (the round trip is
/// exact).
fn round_trip(m: &CastingModel, id: Identity<'_>) -> CastingModel {
    let snapshot = |m: &CastingModel| Snapshot {
        layer: LayerState::instantiated(),
        model: m.clone(),
    };
    let blob = fmu_state::serialize(&snapshot(m), id).unwrap();
    let restored: Snapshot<CastingModel> = fmu_state::deserialize(&blob, id).unwrap();
    assert!(fmu_state::serialize(&snapshot(&restored.model), id).unwrap() == blob);
    restored.model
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
    // The round trip is exact (round_trip checks the bytes). After continuing, the
    // states differ only in the flow's solver-rebuild counter, which counts "since
    // construction or restore" by design.
    let mut restored = round_trip(&serialized, id);
    assert_eq!(all_output_bits(&restored), all_output_bits(&uninterrupted));
    for k in split..end {
        let t = k as f64 * h;
        assert_eq!(
            uninterrupted.do_step(t, h, &mut log),
            StepOutcome::Completed
        );
        assert_eq!(serialized.do_step(t, h, &mut log), StepOutcome::Completed);
        assert_eq!(restored.do_step(t, h, &mut log), StepOutcome::Completed);
        assert_same_outputs(&uninterrupted, &serialized, &restored, t + h);
    }
}

/// The coarse plate with flow, dissolved hydrogen and pores (PHYSICS.md (2.5)–(2.12)),
/// `porosity.n0` = `n0` inclusions per m³.
fn porous(model: &mut CastingModel, n0: f64) {
    coarse(model);
    for name in ["physics.flow", "physics.solutes.h", "physics.porosity"] {
        model
            .set_boolean(vr_of(name), true, SetPhase::Instantiated)
            .unwrap();
    }
    model
        .set_real(vr_of("porosity.n0"), n0, SetPhase::Instantiated)
        .unwrap();
}

/// The native configuration of [`porous`].
fn porous_config(n0: f64) -> CastingConfig {
    let mut config = start_config();
    config.mesh.nx = Some(6);
    config.mesh.ny = Some(40);
    config.physics.flow = true;
    config.physics.solutes.h = true;
    config.physics.porosity = true;
    config.porosity.n0 = n0;
    config
}

/// The six porosity outputs, as bits.
const POROSITY_OUTPUTS: [&str; 6] = [
    "probe.porosity",
    "probe.pore_diameter",
    "probe.hydrogen",
    "casting.porosity",
    "casting.max_porosity",
    "casting.pore_hydrogen",
];

fn porosity_output_bits(m: &CastingModel) -> Vec<u64> {
    POROSITY_OUTPUTS
        .iter()
        .map(|n| m.get_real(vr_of(n)).unwrap().to_bits())
        .collect()
}

/// The same six quantities from the native simulation's own accessors.
fn native_porosity_bits(sim: &CastingSimulation) -> Vec<u64> {
    let p = &sim.config().probe;
    let c = sim.liquid_concentration("H").expect("H transported");
    let hydrogen: f64 = sim
        .mesh()
        .bilinear(p.x, p.y)
        .iter()
        .map(|&(k, a)| a * c[k])
        .sum::<f64>()
        / MASS_FRACTION_PER_CC_100G;
    let max = sim
        .porosity()
        .expect("porosity on")
        .into_iter()
        .fold(0.0, f64::max);
    [
        sim.porosity_at(p.x, p.y),
        sim.pore_diameter_at(p.x, p.y),
        hydrogen,
        sim.mean_porosity(),
        max,
        sim.pore_hydrogen_mass(),
    ]
    .iter()
    .map(|v| v.to_bits())
    .collect()
}

/// Porosity switched on through parameters: the FMU's porosity outputs are the native
/// simulation's accessors, bit for bit (the same deterministic `advance`), and pores
/// form at the probe within the run.
#[test]
fn porosity_switched_on_by_parameters_steps_like_the_native_model() {
    let n0 = CastingConfig::default().porosity.n0;
    let mut model = CastingModel::instantiate();
    porous(&mut model, n0);
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();
    let mut native = CastingSimulation::new(&porous_config(n0)).unwrap();
    assert_eq!(porosity_output_bits(&model), native_porosity_bits(&native));
    // The uniform melt holds the nominal hydrogen: cc/100g → mass fraction → cc/100g
    // round-trips to a few ulp.
    let c0 = CastingConfig::default().alloy.h.c0;
    let h = model.get_real(vr_of("probe.hydrogen")).unwrap();
    assert!((h - c0).abs() < 1e-12 * c0, "probe.hydrogen {h} vs c0 {c0}");
    let mut t = 0.0;
    for _ in 0..30 {
        assert_eq!(model.do_step(t, 4.0, &mut log), StepOutcome::Completed);
        native.advance(4.0).unwrap();
        t += 4.0;
        assert_eq!(
            porosity_output_bits(&model),
            native_porosity_bits(&native),
            "t = {t} s"
        );
    }
    let get = |n: &str| model.get_real(vr_of(n)).unwrap();
    // By 120 s the probe (50 mm above the chill) is solid and holds pores.
    assert!(get("probe.porosity") > 0.0 && get("probe.pore_diameter") > 0.0);
    assert!(get("casting.porosity") > 0.0);
    assert!(get("casting.porosity") <= get("casting.max_porosity"));
    assert!(get("casting.pore_hydrogen") > 0.0);
}

/// With porosity off the porosity outputs are zero; the hydrogen output is zero unless
/// hydrogen is transported.
#[test]
fn porosity_outputs_are_zero_with_porosity_off() {
    let mut model = CastingModel::instantiate();
    coarse(&mut model);
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();
    for k in 0..5 {
        assert_eq!(
            model.do_step(4.0 * k as f64, 4.0, &mut log),
            StepOutcome::Completed
        );
    }
    for name in POROSITY_OUTPUTS {
        assert_eq!(model.get_real(vr_of(name)).unwrap(), 0.0, "{name}");
    }
}

/// The bifilm feedback: with no inclusions (n0 = 0) only the origins sent through
/// `origin.density` make pores, in the cell at (origin.x, origin.y). The FMU adds the
/// increase of the cumulative input before each step: the native run that calls
/// `add_pore_origins` with those increases is reproduced bit for bit. Bad inputs on
/// the way are refused with the variable, the value and what would be right, and
/// change nothing: the comparison goes on bit-identical after them.
#[test]
fn external_pore_origins_grow_and_bad_requests_change_nothing() {
    // A cell of the coarse plate where pores originate: with inclusions everywhere,
    // the 6 × 40 mesh has pores in the row at y = 56 mm, none in the row at 49 mm.
    let (x, y) = (0.011, 0.056);
    let mut model = CastingModel::instantiate();
    porous(&mut model, 0.0);
    let set = |m: &mut CastingModel, name: &str, v: f64, phase: SetPhase| {
        m.set_real(vr_of(name), v, phase)
    };
    // Requested before initialization: added at the first step.
    for (name, v) in [("origin.x", x), ("origin.y", y), ("origin.density", 4e10)] {
        set(&mut model, name, v, SetPhase::Instantiated).unwrap();
    }
    let mut log = Collect::default();
    model.exit_initialization(0.0, &mut log).unwrap();
    let mut native = CastingSimulation::new(&porous_config(0.0)).unwrap();
    native.add_pore_origins(x, y, 4e10).unwrap();
    let mut t = 0.0;
    for k in 0..50 {
        if k == 5 {
            // Cumulative: 1e11 in all, 6e10 more.
            set(&mut model, "origin.density", 1e11, SetPhase::StepMode).unwrap();
            native.add_pore_origins(x, y, 6e10).unwrap();
        }
        if k == 10 {
            let before = all_output_bits(&model);
            let e = set(&mut model, "origin.density", f64::NAN, SetPhase::StepMode)
                .unwrap_err()
                .to_string();
            assert!(e.contains("origin.density") && e.contains("finite"), "{e}");
            // A decrease: those origins are in the casting already.
            let e = set(&mut model, "origin.density", 5e10, SetPhase::StepMode)
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("origin.density = 5e10") && e.contains(">= 1e11"),
                "{e}"
            );
            assert_eq!(model.get_real(vr_of("origin.density")).unwrap(), 1e11);
            // A point outside the window (window.x0 = 3 mm) with an increase: the
            // step is refused before anything changes.
            set(&mut model, "origin.x", 0.001, SetPhase::StepMode).unwrap();
            set(&mut model, "origin.density", 1.5e11, SetPhase::StepMode).unwrap();
            match model.do_step(t, 4.0, &mut log) {
                StepOutcome::Failed { reason } => assert!(
                    reason.contains("origin.x = 0.001")
                        && reason.contains("outside the window [0.003, 0.023]")
                        && reason.contains(&format!("kept at t = {t} s")),
                    "{reason}"
                ),
                other => panic!("expected a refusal, got {other:?}"),
            }
            assert!(
                all_output_bits(&model) == before,
                "a refused step changed outputs"
            );
            // Corrected, the same request goes in.
            set(&mut model, "origin.x", x, SetPhase::StepMode).unwrap();
            native.add_pore_origins(x, y, 5e10).unwrap();
        }
        assert_eq!(model.do_step(t, 4.0, &mut log), StepOutcome::Completed);
        native.advance(4.0).unwrap();
        t += 4.0;
        assert_eq!(
            porosity_output_bits(&model),
            native_porosity_bits(&native),
            "t = {t} s"
        );
    }
    assert!(log.0.iter().any(|l| l.contains("5e10 pore origins per m3")));
    // Pores only in the cell the origins went to, and they grew from d0.
    let cell = native.mesh().cell_at(x, y);
    let f = native.porosity().unwrap();
    assert!(f[cell] > 0.0);
    assert!(f.iter().enumerate().all(|(k, &v)| k == cell || v == 0.0));
    let d = native.pore_diameter().unwrap()[cell];
    let d0 = CastingConfig::default().porosity.d0;
    assert!(d > d0, "pore diameter {d} m, d0 {d0} m");
    // Every origin sent became a pore: 4e10 + 6e10 + 5e10, exact in binary.
    assert_eq!(native.pore_count().unwrap()[cell], 1.5e11);
    assert_eq!(
        model.get_real(vr_of("casting.max_porosity")).unwrap(),
        f[cell]
    );
}

/// Origins asked for with porosity off: refused at initialization (the configuration
/// is final there) or, in step mode, by the setter; the model goes on.
#[test]
fn pore_origins_without_porosity_are_refused_and_the_model_goes_on() {
    let mut model = CastingModel::instantiate();
    coarse(&mut model);
    let vr = vr_of("origin.density");
    model.set_real(vr, 1e10, SetPhase::Instantiated).unwrap();
    let mut log = Collect::default();
    let e = model.exit_initialization(0.0, &mut log).unwrap_err();
    assert!(
        e.contains("origin.density = 1e10") && e.contains("physics.porosity = true"),
        "{e}"
    );
    model.set_real(vr, 0.0, SetPhase::Instantiated).unwrap();
    model.exit_initialization(0.0, &mut log).unwrap();
    let e = model
        .set_real(vr, 1e10, SetPhase::StepMode)
        .unwrap_err()
        .to_string();
    assert!(e.contains("physics.porosity is off"), "{e}");
    assert_eq!(model.get_real(vr).unwrap(), 0.0);
    assert_eq!(model.do_step(0.0, 4.0, &mut log), StepOutcome::Completed);
}

/// fmi2SerializeFMUstate with porosity on and external origins applied: the restored
/// instance continues bit for bit, carries the applied cumulative density (a
/// decrease below it is refused there too), and adds later origins like the
/// uninterrupted run. Bit-identity, as for the melt physics above.
#[test]
fn a_serialized_state_with_pores_continues_bit_for_bit() {
    let n0 = CastingConfig::default().porosity.n0;
    let porous_model = || {
        let mut m = CastingModel::instantiate();
        porous(&mut m, n0);
        m
    };
    let id = Identity {
        model_identifier: "Casting",
        guid: "test",
    };
    let mut log = Collect::default();
    let (h, split, end) = (4.0, 26, 40);
    let mut uninterrupted = porous_model();
    let mut serialized = porous_model();
    for m in [&mut uninterrupted, &mut serialized] {
        m.set_real(vr_of("origin.density"), 2e10, SetPhase::Instantiated)
            .unwrap();
        m.exit_initialization(0.0, &mut log).unwrap();
    }
    for k in 0..split {
        let t = k as f64 * h;
        assert_eq!(
            uninterrupted.do_step(t, h, &mut log),
            StepOutcome::Completed
        );
        assert_eq!(serialized.do_step(t, h, &mut log), StepOutcome::Completed);
    }
    // Pores exist at the split (so their state is in the blob).
    assert!(serialized.get_real(vr_of("casting.porosity")).unwrap() > 0.0);
    let mut restored = round_trip(&serialized, id);
    assert_eq!(all_output_bits(&restored), all_output_bits(&uninterrupted));
    assert!(restored
        .set_real(vr_of("origin.density"), 1e10, SetPhase::StepMode)
        .is_err());
    for k in split..end {
        let t = k as f64 * h;
        if k == split + 2 {
            for m in [&mut uninterrupted, &mut serialized, &mut restored] {
                m.set_real(vr_of("origin.y"), 0.07, SetPhase::StepMode)
                    .unwrap();
                m.set_real(vr_of("origin.density"), 5e10, SetPhase::StepMode)
                    .unwrap();
            }
        }
        for m in [&mut uninterrupted, &mut serialized, &mut restored] {
            assert_eq!(m.do_step(t, h, &mut log), StepOutcome::Completed);
        }
        assert_same_outputs(&uninterrupted, &serialized, &restored, t + h);
    }
}
