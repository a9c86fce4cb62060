//! Issue 19: random fmi2SetReal / fmi2SetInteger / fmi2SetBoolean values — NaN, ±inf,
//! subnormals, extremes, random numbers — on every parameter and input of both FMUs
//! through the C ABI, before and after initialisation. Each is refused with an error
//! that names the variable, or accepted and then a step runs to finite outputs (or
//! ends in a discard or error whose message says why): never a panic (fmi2Fatal), a
//! NaN output or a hang. Fixed seed: a failure repeats.

use castfmu::couple::unit::{FmiUnit, StepStatus, Unit};
use castfmu::fmu::Fmu;
use castfmu_tests::load_fmu;
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport as _;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

/// A variable the master may set.
#[derive(Debug, Clone)]
struct Settable {
    name: String,
    vr: u32,
    kind: Kind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Real,
    Integer,
    Boolean,
}

/// A value of a setter call.
#[derive(Debug, Clone, Copy)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

fn settable(fmu: &Fmu) -> Vec<Settable> {
    fmu.import()
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        .filter_map(|v| {
            let kind = match v.elem {
                ScalarVariableElement::Real(_) => Kind::Real,
                ScalarVariableElement::Integer(_) => Kind::Integer,
                ScalarVariableElement::Boolean(_) => Kind::Boolean,
                _ => return None,
            };
            Some(Settable {
                name: v.name.clone(),
                vr: v.value_reference,
                kind,
            })
        })
        .collect()
}

/// Real outputs by value reference.
fn real_outputs(fmu: &Fmu) -> Vec<(String, u32)> {
    fmu.import()
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter(|v| matches!(v.elem, ScalarVariableElement::Real(_)))
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

fn reals() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(5e-324),
        Just(2.2e-308),
        Just(1e308),
        Just(-1e308),
        (-300.0f64..300.0, any::<bool>())
            .prop_map(|(e, neg)| if neg { -1.0 } else { 1.0 } * 10f64.powf(e)),
        -2.0f64..2.0,
    ]
}

fn integers() -> impl Strategy<Value = i32> {
    prop_oneof![
        Just(i32::MIN),
        Just(i32::MAX),
        Just(-1),
        Just(0),
        -5i32..60,
        any::<i32>()
    ]
}

/// The small model every case starts from (seconds per case, not minutes).
struct Model {
    id: &'static str,
    integers: &'static [(&'static str, i32)],
    step: f64,
}

const CASTING: Model = Model {
    id: "Casting",
    integers: &[("mesh.nx", 6), ("mesh.ny", 40)],
    step: 2.0,
};

const BIFILM: Model = Model {
    id: "Bifilm",
    integers: &[("mesh.nx", 10), ("mesh.ny", 20), ("numerics.preset", 0)],
    step: 0.004,
};

/// Counts of a run, printed for the note.
#[derive(Debug, Default)]
struct Tally {
    tried: u32,
    refused: u32,
    accepted_and_ran: u32,
    accepted_then_refused: u32,
    skipped_large_mesh: u32,
}

fn set(unit: &mut FmiUnit, v: &Settable, value: Value) -> Result<(), String> {
    match value {
        Value::Real(x) => unit.set_reals(&[v.vr], &[x]),
        Value::Integer(i) => unit.set_integers(&[v.vr], &[i]),
        Value::Boolean(b) => unit.set_booleans(&[v.vr], &[b]),
    }
    .map_err(|e| e.to_string())
}

/// One case: instantiate the small model, set `v` to `value` before or after
/// initialisation, then step once and read every Real output.
fn case(
    fmu: &Fmu,
    model: &Model,
    outputs: &[(String, u32)],
    v: &Settable,
    value: Value,
    after_init: bool,
    tally: &mut Tally,
) -> Result<(), String> {
    tally.tried += 1;
    let mut unit = FmiUnit::instantiate(fmu, "setters").map_err(|e| e.to_string())?;
    for (name, i) in model.integers {
        let vr = unit.vr(name).map_err(|e| e.to_string())?;
        unit.set_integers(&[vr], &[*i]).map_err(|e| e.to_string())?;
    }
    let names_it = |message: &str| message.contains(v.name.as_str());
    // A mesh count that large is a valid model, not a unit test.
    let large_mesh = v.name.starts_with("mesh.n") && matches!(value, Value::Integer(i) if i > 200);
    if !after_init {
        if let Err(message) = set(&mut unit, v, value) {
            if !names_it(&message) {
                return Err(format!(
                    "{} = {value:?} refused without naming it: {message}",
                    v.name
                ));
            }
            tally.refused += 1;
            return Ok(());
        }
        if large_mesh {
            tally.skipped_large_mesh += 1;
            return Ok(());
        }
    }
    if let Err(e) = unit.initialize(0.0, (&[], &[])) {
        // Refused at initialisation: the variable (or the rule it broke) is named.
        let message = e.to_string();
        if !after_init && !message.contains(v.name.rsplit('.').next().unwrap_or("")) {
            return Err(format!(
                "{} = {value:?}: initialisation refused without naming it: {message}",
                v.name
            ));
        }
        if after_init {
            return Err(format!(
                "the small {} model does not initialise: {message}",
                model.id
            ));
        }
        tally.accepted_then_refused += 1;
        return Ok(());
    }
    if after_init {
        if let Err(message) = set(&mut unit, v, value) {
            if !names_it(&message) {
                return Err(format!(
                    "{} = {value:?} refused in step mode without naming it: {message}",
                    v.name
                ));
            }
            tally.refused += 1;
            return Ok(());
        }
    }
    match unit.do_step(0.0, model.step) {
        StepStatus::Completed => {}
        StepStatus::Discarded(m) | StepStatus::Failed(m) => {
            if m.is_empty() || m.contains("Fatal") || m.contains("panic") {
                return Err(format!(
                    "{} = {value:?}: the step ended without a reason or in a panic: {m}",
                    v.name
                ));
            }
            tally.accepted_then_refused += 1;
            return Ok(());
        }
    }
    let vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let mut values = vec![0.0; vrs.len()];
    unit.get_reals(&vrs, &mut values)
        .map_err(|e| e.to_string())?;
    if let Some(k) = values.iter().position(|x| !x.is_finite()) {
        return Err(format!(
            "{} = {value:?}: output {} = {} after a step",
            v.name, outputs[k].0, values[k]
        ));
    }
    tally.accepted_and_ran += 1;
    Ok(())
}

fn run_model(model: &Model, cases: u32) -> Tally {
    let fmu = load_fmu(model.id);
    let variables = settable(&fmu);
    let outputs = real_outputs(&fmu);
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    let tally = std::cell::RefCell::new(Tally::default());
    let strategy = (
        proptest::num::usize::ANY,
        reals(),
        integers(),
        any::<bool>(),
        any::<bool>(),
    );
    let result = runner.run(&strategy, |(k, x, i, b, after_init)| {
        let v = &variables[k % variables.len()];
        let value = match v.kind {
            Kind::Real => Value::Real(x),
            Kind::Integer => Value::Integer(i),
            Kind::Boolean => Value::Boolean(b),
        };
        case(
            &fmu,
            model,
            &outputs,
            v,
            value,
            after_init,
            &mut tally.borrow_mut(),
        )
        .map_err(TestCaseError::fail)
    });
    let tally = tally.into_inner();
    eprintln!("{} setters: {tally:?}", model.id);
    if let Err(e) = result {
        panic!("{}: {e}", model.id);
    }
    assert!(
        tally.refused > 5 && tally.accepted_and_ran > 5,
        "{}: {tally:?}",
        model.id
    );
    tally
}

#[test]
fn casting_setters_refuse_naming_the_variable_or_step_finitely() {
    run_model(&CASTING, 600);
}

#[test]
fn bifilm_setters_refuse_naming_the_variable_or_step_finitely() {
    run_model(&BIFILM, 400);
}
