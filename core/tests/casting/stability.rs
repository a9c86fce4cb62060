//! Stability at the extremes: superheat 0 and 300 K, htc 1…1e5 W/(m²K), meshes
//! 4×40…200×2000, Δt 1e-4…10 s. Each case either runs with energy conserved or
//! stops with a clear error; never a NaN, never a hang (iteration caps).
use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::verification::plate_config;

/// Runs `steps` communication steps of `h`, checks finiteness and the balance.
fn check(cfg: &CastingConfig, h: f64, steps: usize) {
    let mut sim = CastingSimulation::new(cfg).expect("valid config");
    for _ in 0..steps {
        match sim.advance(h) {
            Ok(_) => {}
            Err(e) => {
                // A clear error: with the time reached and a reason.
                assert!(!e.message().is_empty());
                assert_eq!(sim.time(), e.reached_time());
                break;
            }
        }
    }
    let f = sim.fields();
    for v in [
        f.temperature,
        f.liquid_fraction,
        f.cooling_rate,
        f.gradient,
        f.solidification_time,
        f.niyama,
    ] {
        assert!(v.iter().all(|x| x.is_finite()), "non-finite field");
    }
    assert!(sim.window_temperature().iter().all(|x| x.is_finite()));
    let p = sim.probe();
    assert!([
        p.temperature,
        p.liquid_fraction,
        p.cooling_rate,
        p.gradient,
        p.niyama
    ]
    .iter()
    .all(|x| x.is_finite()));
    let t = sim.totals();
    let dh = t.enthalpy - t.initial_enthalpy;
    // 0.1 % of the heat exchanged, plus a round-off floor of 1e-13 of the total
    // enthalpy (a few small steps exchange little heat compared to Σ V H).
    let floor = 1e-13 * t.initial_enthalpy.abs();
    assert!(
        (dh - t.boundary_heat_in).abs() <= 1e-3 * t.boundary_heat_in.abs() + floor,
        "{t:?}"
    );
    // Physically bounded: between the coldest ambient and the initial temperature,
    // up to the Newton tolerance (the conservative update moves T by ≤ 1e-4 K at the
    // balanced preset; 1e-3 K margin).
    assert!(
        t.min_temperature >= 300.0 - 1e-3 && t.max_temperature <= cfg.initial.temperature + 1e-3,
        "{t:?}"
    );
}

fn plate() -> CastingConfig {
    let mut c = plate_config().expect("scene");
    c.mesh.nx = Some(6);
    c.mesh.ny = Some(60);
    c
}

#[test]
fn superheat_zero_and_300_kelvin() {
    for t0 in [885.095, 1185.0] {
        let mut c = plate();
        c.initial.temperature = t0;
        check(&c, 20.0, 40);
    }
}

#[test]
fn htc_from_1_to_1e5() {
    for htc in [1.0, 1e5] {
        let mut c = plate();
        for w in [
            &mut c.boundary.bottom,
            &mut c.boundary.left,
            &mut c.boundary.right,
        ] {
            w.htc = htc;
        }
        check(&c, 10.0, 50);
    }
}

#[test]
fn time_steps_from_1e_4_to_10_s() {
    let mut c = plate();
    c.time.dt = Some(1e-4);
    check(&c, 1e-3, 5);
    c.time.dt = Some(10.0);
    check(&c, 10.0, 80); // 800 s: fully solid, through the eutectic plateau
                         // Pure metal with 10 s steps: the whole latent heat on one plateau.
    c.alloy.si.c0 = 0.0;
    c.alloy.mg.c0 = 0.0;
    c.initial.temperature = 1000.0;
    check(&c, 10.0, 80);
}

#[test]
fn meshes_from_4x40_to_200x2000() {
    let mut c = plate();
    c.mesh.nx = Some(4);
    c.mesh.ny = Some(40);
    c.time.dt = Some(10.0);
    check(&c, 10.0, 80);
    // 400 000 cells through faer's sparse LU: a single small step (≈ 3 s).
    c.mesh.nx = Some(200);
    c.mesh.ny = Some(2000);
    c.time.dt = Some(0.01);
    check(&c, 0.01, 1);
}

#[test]
fn graded_mesh_conserves_energy() {
    // Cells refined towards the chill (last/first = 5) and towards the centre plane.
    let mut c = plate();
    c.mesh.grading_y = Some(5.0);
    c.mesh.grading_x = Some(0.5);
    check(&c, 20.0, 40);
}
