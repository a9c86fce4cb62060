//! Microsegregation: Scheil and lever-rule eutectic fractions of Al–7Si.
use castfmu_core::casting::config::WallKind;
use castfmu_core::casting::solidification::EnthalpyTable;
use castfmu_core::casting::{CastingConfig, CastingSimulation, Microsegregation};

fn binary(model: Microsegregation) -> CastingConfig {
    let mut cfg = CastingConfig::default();
    cfg.alloy.mg.c0 = 0.0;
    cfg.alloy.microsegregation = model;
    cfg
}

/// g_l reached on the eutectic plateau in a simulation: one cell cooled slowly,
/// the largest g_l among steps at the plateau temperature.
fn simulated_eutectic_fraction(cfg: &mut CastingConfig) -> f64 {
    cfg.mesh.nx = Some(1);
    cfg.mesh.ny = Some(1);
    cfg.domain.width = 0.01;
    cfg.domain.height = 0.01;
    cfg.probe.x = 0.005;
    cfg.probe.y = 0.005;
    cfg.window.x0 = 0.0;
    cfg.window.y0 = 0.0;
    cfg.window.width = 0.01;
    cfg.window.height = 0.01;
    for w in [
        &mut cfg.boundary.left,
        &mut cfg.boundary.right,
        &mut cfg.boundary.top,
    ] {
        w.kind = WallKind::Insulated;
    }
    cfg.boundary.bottom.kind = WallKind::Convective;
    cfg.boundary.bottom.htc = 100.0;
    cfg.time.dt = Some(0.5);
    let mut sim = CastingSimulation::new(cfg).expect("sim");
    let t_e = sim.enthalpy_table().solidus();
    let mut g_e: f64 = 0.0;
    for _ in 0..20000 {
        sim.advance(0.5).expect("step");
        let p = sim.probe();
        if (p.temperature - t_e).abs() < 1e-9 {
            g_e = g_e.max(p.liquid_fraction);
        }
        if sim.totals().fully_solid {
            break;
        }
    }
    g_e
}

#[test]
fn scheil_eutectic_fraction_al7si() {
    // Closed form g_E = (C_E/C0)^(1/(k−1)) = (12.6/7)^(1/(0.13−1)) = 0.5089.
    let exact = (12.6f64 / 7.0).powf(1.0 / (0.13 - 1.0));
    assert!((exact - 0.509).abs() < 5e-4);
    let mut cfg = binary(Microsegregation::Scheil);
    let table = EnthalpyTable::new(&cfg.alloy.to_alloy());
    // The table holds the closed form at its plateau node (round-off).
    assert!((table.eutectic_fraction() - exact).abs() < 1e-12);
    let g = simulated_eutectic_fraction(&mut cfg);
    println!("Scheil g_E: simulated {g:.5}, closed form {exact:.5}");
    // Must-show: within 2 %. The first step on the plateau has already frozen part
    // of the eutectic (≈ cooling power × Δt / (ρs L) ≈ 0.1 %), so g ≤ g_E.
    assert!(
        (g - exact).abs() / exact < 0.02,
        "simulated {g}, exact {exact}"
    );
}

#[test]
fn lever_rule_eutectic_fraction_al7si() {
    // Lever rule: C0 = C_E (k + (1 − k) g) ⇒ g_E = (C0/C_E − k)/(1 − k) = 0.4892.
    let exact = (7.0 / 12.6 - 0.13) / (1.0 - 0.13);
    let mut cfg = binary(Microsegregation::Lever);
    let table = EnthalpyTable::new(&cfg.alloy.to_alloy());
    assert!((table.eutectic_fraction() - exact).abs() < 1e-12);
    let g = simulated_eutectic_fraction(&mut cfg);
    println!("lever g_E: simulated {g:.5}, closed form {exact:.5}");
    assert!(
        (g - exact).abs() / exact < 0.02,
        "simulated {g}, exact {exact}"
    );
}

#[test]
fn plateau_temperature_is_the_liquidus_at_the_eutectic_point() {
    // Binary: 933.5 − 6.62 × 12.6 = 850.088 K; with 0.35 Mg (Scheil) ≈ 847.1 K.
    let t = EnthalpyTable::new(&binary(Microsegregation::Scheil).alloy.to_alloy());
    assert!((t.solidus() - 850.088).abs() < 1e-9);
    let t = EnthalpyTable::new(&CastingConfig::default().alloy.to_alloy());
    assert!((t.solidus() - 847.1).abs() < 0.1, "{}", t.solidus());
}
