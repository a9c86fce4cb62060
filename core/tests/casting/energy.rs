//! Energy balance: enthalpy change = boundary heat flow over the plate run.
use castfmu_core::casting::CastingSimulation;
use castfmu_core::config::Preset;
use castfmu_core::verification::plate_config;

#[test]
fn plate_energy_balance_over_the_run() {
    let mut cfg = plate_config().expect("scene");
    cfg.preset = Preset::Fast; // coarse mesh (5 × 60), the balance is mesh-independent
    let mut sim = CastingSimulation::new(&cfg).expect("sim");
    sim.run_to_end(5.0, |_| {}).expect("run");
    let t = sim.totals();
    assert!(t.fully_solid, "{t:?}");
    let dh = t.enthalpy - t.initial_enthalpy;
    // Must-show: ΔH = Q_in to 0.1 %; the conservative update makes it round-off
    // (~1e-15), so 1e-3 is the specification, not the expectation.
    assert!(
        ((dh - t.boundary_heat_in) / t.boundary_heat_in).abs() < 1e-3,
        "{t:?}"
    );
    assert!(t.energy_balance_error.abs() < 1e-10, "{t:?}");
    // The casting lost heat: ~1.48e7 J/m (all superheat and latent heat + cooling).
    assert!(t.boundary_heat_in < -1.0e7, "{t:?}");
}

#[test]
fn plate_outputs_are_physical() {
    let mut cfg = plate_config().expect("scene");
    cfg.preset = Preset::Fast;
    let mut sim = CastingSimulation::new(&cfg).expect("sim");
    sim.run_to_end(5.0, |_| {}).expect("run");
    let f = sim.fields();
    for k in 0..sim.mesh().len() {
        assert!(f.solidification_time[k] > 0.0);
        assert!(f.niyama[k] >= 0.0);
        assert!(f.temperature[k].is_finite() && f.gradient[k].is_finite());
    }
    // The chill end freezes first: local solidification time grows upwards.
    let m = sim.mesh();
    let bottom = f.solidification_time[m.index(m.nx / 2, 0)];
    let top = f.solidification_time[m.index(m.nx / 2, m.ny - 1)];
    assert!(top > 5.0 * bottom, "bottom {bottom} top {top}");
    let p = sim.probe();
    assert!(p.solidification_time > 0.0 && p.niyama > 0.0, "{p:?}");
    assert_eq!(sim.window_temperature().len(), 11 * 21);
}
