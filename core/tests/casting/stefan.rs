//! Stefan/Neumann two-phase solidification with superheat (scenes/stefan.toml).
use castfmu_core::config::Preset;
use castfmu_core::numerics::special::{erf, erfc};
use castfmu_core::verification::*;

#[test]
fn neumann_root_matches_the_one_phase_classic() {
    // One-phase limit (no superheat): λ e^{λ²} erf λ = St/√π; for St = 1 the
    // tabulated root is λ = 0.6200 (Carslaw & Jaeger; Alexiades & Solomon tab. 2.1).
    let p = NeumannProblem {
        t_melt: 1.0,
        t_wall: 0.0,
        t_initial: 1.0,
        latent_heat: 1.0,
        rho: 1.0,
        c_s: 1.0,
        c_l: 1.0,
        k_s: 1.0,
        k_l: 1.0,
    };
    let lambda = neumann_lambda(&p).expect("root");
    // Tabulated to 4 digits.
    assert!((lambda - 0.6200).abs() < 1e-4, "{lambda}");
}

#[test]
fn erf_reference_values() {
    // Abramowitz & Stegun 7.1 values to 1e-12 (our series/continued fraction ~1e-15).
    assert!((erf(0.5) - 0.520_499_877_813_047).abs() < 1e-12);
    assert!((erf(1.0) - 0.842_700_792_949_715).abs() < 1e-12);
    assert!((erfc(3.0) - 2.209_049_699_858_544e-5).abs() < 1e-17);
}

#[test]
fn stefan_accurate_within_one_percent() {
    let r = run_stefan_preset(Preset::Accurate).expect("run");
    // Must-show criterion: front within 1 % at the accurate preset (measured 0.50 %).
    assert!(r.error < 0.01, "{r:?}");
    // Conservative FV: energy balance to round-off (1e-9 leaves 6 orders of margin).
    assert!(r.energy_balance_error.abs() < 1e-9, "{r:?}");
}

#[test]
fn stefan_coarse_mesh_is_fast_and_close() {
    // 40 cells, Δt = 2 s: first-order enthalpy front error ≈ 1.2/nx (measured 3 % at
    // 50 cells) ⇒ allow 5 %.
    let r = run_stefan(Some(40), Some(2.0)).expect("run");
    assert!(r.error < 0.05, "{r:?}");
}

#[test]
fn stefan_error_decreases_with_the_mesh() {
    // The front error must fall by ≥ 1.6× per mesh doubling (observed first order, 2×;
    // 1.6 leaves room for the cell-crossing oscillation of the enthalpy method).
    let a = run_stefan(Some(50), Some(0.05)).expect("run");
    let b = run_stefan(Some(100), Some(0.05)).expect("run");
    assert!(a.error / b.error > 1.6, "{a:?} {b:?}");
}
