//! Serialized FMU states written by an earlier build still load into today's FMUs
//! and continue as they did there: Casting.fmu bit for bit, Bifilm.fmu to the fluid
//! tolerance, 1e-6 relative (its fixture was written before the state carried the
//! augmentation block's node set and while the fluid reused a stale LU across steps,
//! so its recorded continuation and today's differ at the LU's round-off; a state
//! written today continues bit for bit, importer_bifilm).
//!
//! Casting: the continued outputs (`casting_continued.txt`) are those of the build
//! before the core's reorganisation (`tests/fixtures/make_old_layout_states.py` made
//! them); its state carries the GUID it was written for, rewritten in place when the
//! model description changes on purpose (last for `porosity.origin`), and it still
//! continues to the old build's outputs bit for bit.
//!
//! Bifilm: its physics changed on purpose (issue 20's rigid constraint: the default
//! bifilm is rigid) and so did its description (the force outputs, the thermal model),
//! so its state and continuation are today's build's (`make_old_layout_states.py DIR`
//! for the pair, `--continue Bifilm` for the continuation alone): what this test holds
//! for it is that a state serialized to disk by an earlier process loads into a fresh
//! FMU and continues as recorded.

use castfmu::fmu::Fmu;
use castfmu_tests::{load_fmu, vr, workspace_root};
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::traits::FmiStatus;
use fmi::CS;

/// The case a fixture was written with (the generator's CASES).
struct Case {
    model: &'static str,
    integers: &'static [(&'static str, i32)],
    /// The state was saved after two steps of this size (s).
    step: f64,
    /// Relative tolerance of the continued outputs against the old build's.
    tolerance: f64,
}

const CASTING: Case = Case {
    model: "Casting",
    integers: &[("mesh.nx", 6), ("mesh.ny", 40)],
    step: 2.0,
    // The casting's state is everything its step reads: exact continuation.
    tolerance: 0.0,
};

const BIFILM: Case = Case {
    model: "Bifilm",
    integers: &[("mesh.nx", 10), ("mesh.ny", 20), ("numerics.preset", 0)],
    step: 0.005,
    tolerance: 1e-6,
};

/// `(step, output name, value)` rows of `<model>_continued.txt`.
fn expected(model: &str) -> Vec<(usize, String, f64)> {
    let path = workspace_root()
        .join("tests/fixtures")
        .join(format!("{}_continued.txt", model.to_lowercase()));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    text.lines()
        .map(|line| {
            let mut f = line.split_whitespace();
            let (Some(k), Some(name), Some(bits)) = (f.next(), f.next(), f.next()) else {
                panic!("{path:?}: malformed line {line:?}");
            };
            let bits = u64::from_str_radix(bits, 16).expect("16 hex digits");
            (
                k.parse().expect("step index"),
                name.to_string(),
                f64::from_bits(bits),
            )
        })
        .collect()
}

fn initialised(import: &Fmu, case: &Case) -> Instance<CS> {
    let mut inst = import.instantiate("old-layout", true).expect("instantiate");
    let (names, values): (Vec<u32>, Vec<i32>) = case
        .integers
        .iter()
        .map(|&(n, v)| (vr(import, n), v))
        .unzip();
    inst.set_integer(&names, &values).expect("set mesh");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

fn continues_like_the_old_build(case: &Case) {
    let import = load_fmu(case.model);
    let mut inst = initialised(&import, case);
    let path = workspace_root()
        .join("tests/fixtures")
        .join(format!("{}_state.bin", case.model.to_lowercase()));
    let blob = std::fs::read(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let state = inst
        .deserialize_fmu_state(&blob)
        .expect("a state of the old layout deserializes");
    inst.set_fmu_state(&state).ok().expect("and is accepted");
    let rows = expected(case.model);
    let steps = rows.iter().map(|r| r.0).max().expect("rows") + 1;
    for k in 0..steps {
        let t = (2 + k) as f64 * case.step;
        inst.do_step(t, case.step, true).expect("doStep");
        for (_, name, old) in rows.iter().filter(|r| r.0 == k) {
            let mut v = [0.0];
            inst.get_real(&[vr(&import, name)], &mut v).expect("get");
            assert!(
                (v[0] - old).abs() <= case.tolerance * old.abs(),
                "{}: {name} after continued step {k} is {} (old build {old})",
                case.model,
                v[0]
            );
        }
    }
}

#[test]
fn a_casting_state_of_the_old_layout_continues_bit_for_bit() {
    continues_like_the_old_build(&CASTING);
}

#[test]
fn a_bifilm_state_of_the_old_layout_continues_to_the_fluid_tolerance() {
    continues_like_the_old_build(&BIFILM);
}
