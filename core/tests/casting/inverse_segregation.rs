//! Inverse segregation at a chill (issue 17): the binary column of
//! scenes/inverse-segregation-column.toml (Al–7 Si, Scheil with the eutectic,
//! shrinkage β = (ρs − ρl)/ρl = 0.0661, the feeding flow only, no solute diffusion,
//! an impermeable chill at the bottom, the riser at the top) against the closed form
//! of the chill-face composition (core/src/verification/segregation.rs).
//!
//! # The closed form
//!
//! One dimension, y up from the chill at y = 0; the solid is stationary, the liquid
//! moves with the superficial velocity u. Mass (2.1) and the solute (2.4) without
//! diffusion, in conservative form:
//!
//!   ∂ρ̄/∂t + ∂(ρl u)/∂y = 0,        ∂(ρ̄C̄)/∂t + ∂(ρl u C_l)/∂y = 0,
//!
//! ρ̄ = ρs g_s + ρl g_l. The chill is impermeable: u(0, t) = 0 at all times. Expanding
//! the solute flux, ∂(ρl u C_l)/∂y = C_l ∂(ρl u)/∂y + ρl u ∂C_l/∂y, and at y = 0 the
//! second term vanishes with u while the first is −C_l ∂ρ̄/∂t by the mass balance. So
//! the element at the chill face obeys, whatever the thermal history,
//!
//!   d(ρ̄C̄) = C_l dρ̄ = C_l (ρs − ρl) dg_s                                    (1)
//!
//! — Flemings and Nereo's local solute redistribution equation at the point where the
//! flow term v·∇T/ε vanishes: the element shrinks and is fed with its own
//! interdendritic liquid. Its solute content is ρ̄C̄ = ρs ∫ C_s dg_s + ρl g_l C_l.
//!
//! Scheil (no diffusion in the solid, C_s* = k C_l): d(ρ̄C̄) = ρs k C_l dg_s +
//! ρl d(g_l C_l). With (1), ρl g_l dC_l = ρs (1 − k) C_l dg_s, so
//!
//!   C_l = C0 (1 − g_s)^(−q),   q = (1 − k) ρs/ρl = (1 − k)(1 + β),
//!
//! until C_l = C_E at g_E = 1 − (C0/C_E)^(1/q); the rest (and the liquid fed to it)
//! freezes as eutectic at C_E. Fully solid, ρ̄ = ρs and the element holds the primary
//! solid plus the eutectic:
//!
//!   C̄ = k C0 [(1 − g_E)^(1−q) − 1]/(q − 1) + C_E (1 − g_E).                   (2)
//!
//! Lever (complete diffusion in the solid): ρ̄C̄ = C_l (ρs k g_s + ρl g_l); with (1),
//! dC_l/C_l = ρs (1 − k) dg_s/(ρl − (ρl − ρs k) g_s), so
//! C_l = C0 [1 − (1 − (1 + β)k) g_s]^(−p), p = (1 + β)(1 − k)/(1 − (1 + β)k), to C_E
//! at g_E = (1 − (C0/C_E)^(1/p))/(1 − (1 + β)k); then C̄ = C_E (1 − (1 − k) g_E).
//!
//! β → 0 gives C̄ = C0 for both (no flow, no segregation). For this alloy (C0 7,
//! k 0.13, C_E 12.6 wt%, ρl 2420, ρs 2580): q = 0.92752, g_E = 0.46938, C̄ = 7.2494
//! wt% (Scheil, C̄ − C0 = +0.2494 wt%); p = 1.07675, g_E = 0.48836, C̄ = 7.2466 wt%
//! (lever). The derivation is checked independently by
//! quadrature of (1) in the unit tests of core/src/verification/segregation.rs.
//!
//! # The discrete chill-face value
//!
//! A cell-centred mesh holds cell averages: the first cell's C̄ is the mean over
//! [0, Δy] of a profile that falls from the chill-face value over the distance the
//! mush spanned when the chill-face element froze, so it converges at first order.
//! The chill-face value of the discrete solution is the profile extrapolated to the
//! face from the first two cells, (3 C̄_1 − C̄_2)/2, second order. Both are measured;
//! the must-show (1 % of C̄ − C0 at the finest mesh) is asserted on the face value.
use castfmu_core::casting::solidification::Microsegregation;
use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::verification::segregation::BinaryAlloy;

const SCENE: &str = include_str!("../../../scenes/inverse-segregation-column.toml");

/// The column at `ny` cells, Δt ∝ Δy (0.5 s at 100 cells), under `model`.
fn column(ny: u32, model: Microsegregation) -> CastingConfig {
    let mut cfg = CastingConfig::from_toml_str(SCENE).expect("column scene");
    cfg.mesh.ny = Some(ny);
    cfg.time.dt = Some(0.5 * 100.0 / ny as f64);
    cfg.alloy.microsegregation = model;
    cfg
}

fn alloy(cfg: &CastingConfig) -> BinaryAlloy {
    BinaryAlloy {
        c0: cfg.alloy.si.c0 / 100.0,
        k: cfg.alloy.si.k,
        c_eutectic: cfg.alloy.si.c_eutectic / 100.0,
        rho_l: cfg.alloy.rho_l,
        rho_s: cfg.alloy.rho_s,
    }
}

/// Runs to complete solidification; returns the cell-centre heights (m), the
/// segregation C̄ − C0 of Si per cell (mass fraction), bottom first, and the
/// relative solute balance error (Si now − Si at t = 0 − Si fed through the top)/Si
/// at t = 0.
fn run(cfg: &CastingConfig) -> (Vec<f64>, Vec<f64>, f64) {
    let mut sim = CastingSimulation::new(cfg).expect("column");
    let m0 = sim.solute_mass("Si").expect("Si");
    sim.run_to_end(5.0, |_| {}).expect("column run");
    assert!(sim.totals().fully_solid, "the column solidifies");
    assert_eq!(sim.mesh().nx, 1);
    let fed = sim.solute_boundary_inflow("Si").expect("Si");
    let balance = (sim.solute_mass("Si").expect("Si") - m0 - fed) / m0;
    (
        sim.mesh().yc.clone(),
        sim.segregation("Si").expect("Si"),
        balance,
    )
}

/// (first cell, face extrapolation) of the chill-face segregation.
fn chill_face(seg: &[f64]) -> (f64, f64) {
    (seg[0], 1.5 * seg[0] - 0.5 * seg[1])
}

/// (first cell, face extrapolation, solute balance, largest |C̄ − C0| between 40 and
/// 60 mm) of a column run, mass fractions.
fn measures(cfg: &CastingConfig) -> (f64, f64, f64, f64) {
    let (yc, seg, balance) = run(cfg);
    let (cell, face) = chill_face(&seg);
    let mean = seg.iter().sum::<f64>() / seg.len() as f64;
    println!("  mean C-C0 over the column {:.2e} wt%", 100.0 * mean);
    let far = yc
        .iter()
        .zip(&seg)
        .filter(|(y, _)| (0.04..=0.06).contains(*y))
        .map(|(_, s)| s.abs())
        .fold(0.0, f64::max);
    (cell, face, balance, far)
}

#[test]
fn chill_face_composition_converges_to_the_closed_form() {
    let meshes = [25u32, 50, 100, 200];
    let a = alloy(&column(25, Microsegregation::Scheil));
    let exact = a.chill_face_scheil() - a.c0;
    let (mut face_errors, mut cell_errors) = (Vec::new(), Vec::new());
    for &ny in &meshes {
        let (cell, face, balance, far) = measures(&column(ny, Microsegregation::Scheil));
        println!(
            "ny {ny}: chill face C-C0 = {:.5} wt% (first cell {:.5}), closed form {:.5}; \
             Si balance {balance:.1e}, |C-C0| at 40-60 mm <= {:.4} wt%",
            100.0 * face,
            100.0 * cell,
            100.0 * exact,
            100.0 * far
        );
        face_errors.push((face / exact - 1.0).abs());
        cell_errors.push((cell / exact - 1.0).abs());
        // (2.4) conserves the solute: what the column holds is what it held plus
        // what the riser fed (round-off of ~1e3 steps: < 1e-12).
        assert!(balance.abs() < 1e-12, "ny {ny}: balance {balance:e}");
        // Away from the chill the segregation falls to a few hundredths of a wt%:
        // measured 0.040–0.042 wt% at 40–60 mm on the four meshes, 16 % of the
        // chill-face excess. Not to C0 exactly: Flemings and Nereo's far-field C0 is the
        // steady-state result (a mush of constant width moving at constant speed);
        // this front slows as it advances and its mush widens, so the feeding flow
        // ahead of each element is not the steady one. Bound 0.05 wt%.
        assert!(far < 5e-4, "ny {ny}: far field {far:e}");
    }
    let order = |e: &[f64], k: usize| (e[k - 1] / e[k]).log2();
    for k in 1..meshes.len() {
        println!(
            "observed order {} -> {}: face {:.2}, first cell {:.2}",
            meshes[k - 1],
            meshes[k],
            order(&face_errors, k),
            order(&cell_errors, k)
        );
    }
    println!("relative errors: face {face_errors:?}, first cell {cell_errors:?}");
    // The must-show: within 1 % of the closed form's C̄ − C0 at the finest mesh
    // (measured errors of the face value 13.7 / 6.7 / 2.7 / 0.49 %, observed orders
    // 1.03 / 1.33 / 2.45; 0.39 % above at 400 cells, 10 s, so `cargo test` keeps to
    // 200; the first cell 22.3 / 12.5 / 6.2 / 2.5 %).
    assert!(*face_errors.last().unwrap() < 0.01, "{face_errors:?}");
    // Convergence: both fall with every refinement; the first cell at least at
    // first order (measured 0.84, 1.01, 1.31: the profile the cell averages is
    // resolved better and better, the order rising towards 2 of its smooth part).
    assert!(
        face_errors.windows(2).all(|w| w[1] < w[0]),
        "{face_errors:?}"
    );
    for k in 1..meshes.len() {
        assert!(order(&cell_errors, k) > 0.8, "{cell_errors:?}");
    }
}

#[test]
fn the_lever_rule_column_reaches_its_own_closed_form() {
    // The same column with complete diffusion in the solid: the lever closed form
    // (C̄ − C0 = 0.2466 wt%, 1 % below Scheil's) at 200 cells to the Scheil
    // column's accuracy, 1 % (measured face 0.2457 wt%, −0.36 %).
    let cfg = column(200, Microsegregation::Lever);
    let a = alloy(&cfg);
    let exact = a.chill_face_lever() - a.c0;
    let (cell, face, balance, _) = measures(&cfg);
    println!(
        "lever, 200 cells: chill face {:.5} wt% (first cell {:.5}), closed form {:.5}",
        100.0 * face,
        100.0 * cell,
        100.0 * exact
    );
    assert!(balance.abs() < 1e-12, "balance {balance:e}");
    assert!((face / exact - 1.0).abs() < 0.01, "{face} vs {exact}");
}
