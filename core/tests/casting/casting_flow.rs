//! The coupled casting model (PHYSICS.md part A): energy (2.3), solutes (2.4) and the
//! mushy-zone flow (2.1)–(2.2) together in `CastingSimulation`.
use castfmu_core::casting::{CastingConfig, CastingSimulation, StepError, WallKind};
use castfmu_core::config::Preset;
use castfmu_core::verification::plate_config;

/// The A356 plate at the fast preset (5 × 60) with flow and all three solutes.
fn plate_with_melt_physics() -> CastingConfig {
    let mut cfg = plate_config().expect("plate scene");
    cfg.preset = Preset::Fast;
    cfg.physics.flow = true;
    cfg.physics.solutes.si = true;
    cfg.physics.solutes.mg = true;
    cfg.physics.solutes.h = true;
    cfg
}

#[test]
fn the_plate_with_flow_and_solutes_solidifies_feeding_its_shrinkage_through_the_top() {
    let cfg = plate_with_melt_physics();
    let mut sim = CastingSimulation::new(&cfg).expect("plate");
    let mass0: Vec<f64> = ["Si", "Mg", "H"]
        .iter()
        .map(|s| sim.solute_mass(s).expect("transported"))
        .collect();
    sim.run_to_end(2.0, |_| {}).expect("plate run");
    let totals = sim.totals();
    assert!(totals.fully_solid, "{totals:?}");
    // Energy: ΔH = Q_walls + Q_advected by the conservative updates (round-off).
    assert!(totals.energy_balance_error.abs() < 1e-10, "{totals:?}");
    // Feeding, (2.1): the melt that entered through the open top plus the shrinkage of
    // pockets cut off from it (the porosity's share) equals β × the solidified volume.
    // Each sub-step's projection enforces (2.1) exactly for its liquid-fraction
    // estimate, which the coupling converges to 1e-4 per cell: the balance then holds
    // to ~1e-3, inside the must-show's 0.5 %.
    let a = &cfg.alloy;
    let beta = (a.rho_s - a.rho_l) / a.rho_l;
    let solid_volume = cfg.domain.width * cfg.domain.height * totals.solid_fraction;
    let (fed, unfed) = sim.feeding();
    eprintln!(
        "fed {fed:.6e} unfed {unfed:.6e} beta*Vs {:.6e} cycles {}",
        beta * solid_volume,
        sim.coupling_cycles()
    );
    assert!(((fed + unfed) / (beta * solid_volume) - 1.0).abs() < 5e-3);
    // Most of the plate is fed from the top; the rest froze in cut-off pockets.
    assert!(fed > 0.8 * beta * solid_volume && unfed > 0.0);
    // Solutes: each changes only by what crossed the open top (nominal melt in,
    // the top cells' liquid out where the convection leaves through it): the balance
    // to 1e-6 relative (must-show; the conservative updates give round-off).
    for (k, s) in ["Si", "Mg", "H"].iter().enumerate() {
        let gained = sim.solute_mass(s).expect("transported") - mass0[k];
        let crossed = sim.solute_boundary_inflow(s).expect("transported");
        assert!(
            ((gained - crossed) / mass0[k]).abs() < 1e-6,
            "{s}: gained {gained:e}, crossed the top {crossed:e}"
        );
    }
    // Macrosegregation appears but stays within physical bounds.
    let seg = sim.segregation("Si").expect("Si");
    let (lo, hi) = seg
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    assert!(
        hi > lo && lo > -0.07 && hi < 0.126 - 0.07,
        "Si segregation [{lo}, {hi}]"
    );
}

#[test]
fn a_closed_mould_conserves_every_solute() {
    let mut cfg = plate_with_melt_physics();
    cfg.domain.height = 0.06;
    cfg.mesh.nx = Some(6);
    cfg.mesh.ny = Some(12);
    cfg.boundary.top.open = false;
    cfg.boundary.left.kind = WallKind::Convective;
    cfg.boundary.left.htc = 500.0;
    cfg.probe.y = 0.03;
    cfg.window.y0 = 0.0;
    cfg.window.height = 0.06;
    let mut sim = CastingSimulation::new(&cfg).expect("closed mould");
    let names = ["Si", "Mg", "H"];
    let mass0: Vec<f64> = names.iter().map(|s| sim.solute_mass(s).unwrap()).collect();
    sim.advance(15.0)
        .expect("15 s of solidification and convection");
    assert!(sim.totals().solid_fraction > 0.2, "{:?}", sim.totals());
    assert!(
        sim.max_speed() > 0.0,
        "the melt convects: {:?} {:?}",
        sim.flow_report(),
        sim.totals()
    );
    for (k, s) in names.iter().enumerate() {
        let m = sim.solute_mass(s).unwrap();
        // Must-show: closed boundaries conserve each solute to 1e-6 relative; the
        // conservative face-flux updates give round-off.
        assert!(
            ((m - mass0[k]) / mass0[k]).abs() < 1e-6,
            "{s}: {m:e} vs {:e}",
            mass0[k]
        );
    }
    let (fed, unfed) = sim.feeding();
    // No opening: nothing is fed, the whole shrinkage is reported as unfed.
    assert_eq!(fed, 0.0);
    assert!(unfed > 0.0);
}

#[test]
fn flow_with_nothing_to_drive_it_reproduces_the_conduction_model() {
    // Equal densities (no shrinkage) and no buoyancy: the flow stays at rest and the
    // coupled model must give the thermal model's answer.
    let mut thermal = plate_config().expect("plate");
    thermal.preset = Preset::Fast;
    thermal.alloy.rho_s = thermal.alloy.rho_l;
    let mut coupled = thermal.clone();
    coupled.physics.flow = true;
    coupled.flow.buoyancy_scale = 0.0;
    let mut a = CastingSimulation::new(&thermal).expect("thermal");
    let mut b = CastingSimulation::new(&coupled).expect("coupled");
    a.advance(200.0).expect("thermal");
    b.advance(200.0).expect("coupled");
    assert!(b.max_speed() < 1e-12, "speed {}", b.max_speed());
    let (ta, tb) = (a.fields().temperature, b.fields().temperature);
    let diff = ta
        .iter()
        .zip(tb)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    // Both converge the same Newton system to the 1e-3 K tolerance of the fast preset.
    assert!(diff < 5e-3, "largest temperature difference {diff} K");
}

// Stability at the extremes (required of the coupled model): permeability λ2 5–500 µm, buoyancy
// off to 10× nominal, steps 1e-4 to 1 s, coarse to fine meshes — each run either
// completes with finite fields and every solute balanced against what crossed the
// open top, or stops with an error that names what failed, the state intact at the
// time reached. Never NaN, never a hang.

/// Runs `cfg` for `duration` s in communication steps of `h`; returns a line for the
/// table and panics on any broken invariant.
fn check(label: &str, cfg: &CastingConfig, duration: f64, h: f64) -> String {
    let mut sim = CastingSimulation::new(cfg).expect(label);
    let names = ["Si", "Mg", "H"];
    let mass0: Vec<f64> = names.iter().map(|s| sim.solute_mass(s).unwrap()).collect();
    let mut outcome = String::from("completed");
    let steps = (duration / h).ceil() as usize;
    for _ in 0..steps {
        if let Err(e) = sim.advance(h) {
            let msg = e.to_string();
            // A clear error: it says what did not converge and when.
            assert!(
                msg.contains("converge") || msg.contains("flow") || msg.contains("solute"),
                "{label}: unclear error {msg}"
            );
            assert!(e.reached_time() >= 0.0 && e.reached_time() <= duration + h);
            outcome = format!("stopped at t = {:.3} s: {}", e.reached_time(), msg);
            break;
        }
    }
    // Whatever happened, the state reached is consistent.
    let f = sim.fields();
    assert!(
        f.temperature.iter().all(|t| t.is_finite() && *t > 0.0),
        "{label}"
    );
    assert!(
        f.liquid_fraction.iter().all(|g| (0.0..=1.0).contains(g)),
        "{label}"
    );
    assert!(sim
        .cell_velocity()
        .iter()
        .all(|v| v[0].is_finite() && v[1].is_finite()));
    for (k, s) in names.iter().enumerate() {
        let gained = sim.solute_mass(s).unwrap() - mass0[k];
        let crossed = sim.solute_boundary_inflow(s).unwrap();
        // Conservation holds at every extreme: 1e-6 relative (round-off expected).
        assert!(((gained - crossed) / mass0[k]).abs() < 1e-6, "{label} {s}");
    }
    let t = sim.totals();
    assert!(t.energy_balance_error.abs() < 1e-9, "{label}: {t:?}");
    format!(
        "{label:<28} t = {:>7.2} s, max |u| {:.2e} m/s, solid {:.3}: {outcome}",
        sim.time(),
        sim.max_speed(),
        t.solid_fraction
    )
}

#[test]
fn permeability_buoyancy_step_and_mesh_extremes_hold_or_fail_clearly() {
    let mut lines = Vec::new();
    for lambda2 in [5e-6, 500e-6] {
        let mut cfg = plate_with_melt_physics();
        cfg.flow.lambda2 = lambda2;
        lines.push(check(&format!("lambda2 {lambda2:e} m"), &cfg, 120.0, 4.0));
    }
    for scale in [0.0, 10.0] {
        let mut cfg = plate_with_melt_physics();
        cfg.flow.buoyancy_scale = scale;
        lines.push(check(&format!("buoyancy x{scale}"), &cfg, 120.0, 4.0));
    }
    for dt in [1e-4, 1.0] {
        let mut cfg = plate_with_melt_physics();
        cfg.time.dt = Some(dt);
        let duration = if dt < 1e-3 { 0.05 } else { 60.0 };
        lines.push(check(
            &format!("dt {dt:e} s"),
            &cfg,
            duration,
            duration / 5.0,
        ));
    }
    for (nx, ny) in [(3, 20), (10, 120)] {
        let mut cfg = plate_with_melt_physics();
        cfg.mesh.nx = Some(nx);
        cfg.mesh.ny = Some(ny);
        lines.push(check(&format!("mesh {nx}x{ny}"), &cfg, 40.0, 4.0));
    }
    for l in &lines {
        eprintln!("{l}");
    }
}

#[test]
fn arm_spacing_follows_the_local_cooling_rate_when_asked() {
    let mut cfg = plate_with_melt_physics();
    // λ2 = a Ṫ^(−1/3) with a = 30 µm at 1 K/s (the PHYSICS.md default λ2 there).
    cfg.flow.lambda2_coefficient = 30e-6;
    cfg.flow.lambda2_exponent = 1.0 / 3.0;
    let mut sim = CastingSimulation::new(&cfg).expect("plate");
    sim.advance(60.0).expect("60 s");
    let rates = sim.fields().cooling_rate.to_vec();
    let dt = sim.numerics().dt;
    sim.advance(dt).expect("one sub-step");
    let l2 = sim.arm_spacing().expect("flow").to_vec();
    for (k, (&r, &l)) in rates.iter().zip(&l2).enumerate() {
        // The sub-step's flow used the previous sub-step's cooling rate, floored at
        // 1e-3 K/s: the same arithmetic, so equal to the bit.
        let expected = 30e-6 * r.max(1e-3).powf(-1.0 / 3.0);
        assert_eq!(l.to_bits(), expected.to_bits(), "cell {k}: rate {r}");
    }
    let (lo, hi) = l2
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
    // Cooling rates of ~0.1–10 K/s give λ2 of ~14–65 µm in the mush.
    assert!(lo < 30e-6 && hi > 30e-6, "lambda2 range [{lo:e}, {hi:e}]");
}

/// A coupling that cannot converge (one iteration, a tolerance no iterate of a
/// solidifying casting meets) stops the step with the time reached and says that
/// the coupling failed even with the sub-step halved, not that Newton did; the
/// state is consistent at the time reached (energy balance to round-off, 1e-9 as
/// in the other conservation checks).
#[test]
fn a_coupling_that_cannot_converge_is_named_in_the_error() {
    let mut cfg = plate_with_melt_physics();
    cfg.solver.coupling_iterations = 1;
    cfg.solver.coupling_tolerance = 1e-14;
    let mut sim = CastingSimulation::new(&cfg).expect("plate");
    let mut failure = None;
    for _ in 0..100 {
        if let Err(e) = sim.advance(10.0) {
            failure = Some(e);
            break;
        }
    }
    let e = failure.expect("the mushy zone forms within 1000 s");
    assert!(matches!(e, StepError::NotConverged { .. }), "{e}");
    let m = e.message();
    assert!(
        m.contains("even with the sub-step halved to")
            && m.contains("coupling not converged in 1 iterations")
            && !m.contains("Newton did not converge"),
        "{m}"
    );
    assert_eq!(sim.time(), e.reached_time());
    let t = sim.totals();
    assert!(t.energy_balance_error.abs() < 1e-9, "{t:?}");
}
