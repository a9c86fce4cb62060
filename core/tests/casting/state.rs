//! Clone and serde: bit-identical continuation; sub-stepping arithmetic; errors.
use castfmu_core::casting::{CastingConfig, CastingSimulation, StepError};
use castfmu_core::config::Preset;
use castfmu_core::verification::plate_config;

fn coarse() -> CastingConfig {
    let mut cfg = plate_config().expect("scene");
    cfg.preset = Preset::Fast;
    cfg.time.dt = Some(2.0);
    cfg
}

fn bits(sim: &CastingSimulation) -> Vec<u64> {
    let f = sim.fields();
    [
        f.temperature,
        f.liquid_fraction,
        f.cooling_rate,
        f.gradient,
        f.solidification_time,
        f.niyama,
    ]
    .iter()
    .flat_map(|v| v.iter().map(|x| x.to_bits()))
    .chain(std::iter::once(sim.time().to_bits()))
    .chain(std::iter::once(sim.totals().boundary_heat_in.to_bits()))
    .collect()
}

#[test]
fn clone_and_serde_continue_bit_identically() {
    let mut a = CastingSimulation::new(&coarse()).expect("sim");
    for _ in 0..20 {
        a.advance(5.0).expect("step");
    }
    let mut b = a.clone();
    let json = serde_json::to_string(&a).expect("serialise");
    let mut c: CastingSimulation = serde_json::from_str(&json).expect("deserialise");
    assert_eq!(bits(&a), bits(&c), "round trip must be bit-exact");
    for _ in 0..60 {
        a.advance(5.0).expect("a");
        b.advance(5.0).expect("b");
        c.advance(5.0).expect("c");
    }
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(bits(&a), bits(&c));
}

#[test]
fn same_communication_grid_same_bits() {
    let mut a = CastingSimulation::new(&coarse()).expect("sim");
    let mut b = CastingSimulation::new(&coarse()).expect("sim");
    // 7 s with Δt = 2 s ⇒ 4 sub-steps of 1.75 s in both.
    for _ in 0..10 {
        let ra = a.advance(7.0).expect("a");
        b.advance(7.0).expect("b");
        assert_eq!(ra.substeps, 4);
    }
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a.time(), 70.0);
}

#[test]
fn invalid_steps_are_refused_without_change() {
    let mut a = CastingSimulation::new(&coarse()).expect("sim");
    let before = bits(&a);
    for h in [-1.0, f64::NAN, f64::INFINITY] {
        let e = a.advance(h).expect_err("refused");
        assert_eq!(e.reached_time(), 0.0);
        assert!(e.message().contains("invalid communication step"));
    }
    assert_eq!(bits(&a), before);
    // 1e8 s at Δt = 2 s is 5e7 sub-steps: refused, not a hang.
    let e = a.advance(1e8).expect_err("too many");
    assert!(e.message().contains("sub-steps"), "{e}");
    assert_eq!(bits(&a), before);
    a.advance(0.0).expect("zero step is a no-op");
    assert_eq!(bits(&a), before);
}

#[test]
fn newton_failure_reports_reached_time_and_keeps_state() {
    let mut cfg = coarse();
    cfg.solver.max_iterations = 1;
    cfg.solver.tolerance = Some(1e-12);
    let mut sim = CastingSimulation::new(&cfg).expect("sim");
    // Liquid cooling is linear: one Newton step converges while no cell changes
    // phase; the first step into the mushy zone cannot meet 1e-12 K in 1 iteration.
    let mut err = None;
    for _ in 0..200 {
        match sim.advance(5.0) {
            Ok(_) => {}
            Err(e) => {
                err = Some(e);
                break;
            }
        }
    }
    let e = err.expect("must fail somewhere");
    assert!(matches!(e, StepError::NotConverged { .. }), "{e}");
    // The state is consistent at the reached time: finite and balanced.
    assert_eq!(sim.time(), e.reached_time());
    let t = sim.totals();
    assert!(t.energy_balance_error.abs() < 1e-9, "{t:?}");
    assert!(sim.fields().temperature.iter().all(|v| v.is_finite()));
}
