//! Rigid-disk references and the creeping-flow check (PHYSICS.md part B
//! "Verification references"); the long studies are `castfmu bench disk`.

use castfmu_core::verification::disk::{
    drag_ode, faxen_settling_velocity, fit_tanh, run_disk, DiskCase, DragLaw, Settling,
};

/// The reference ODE: terminal velocities quoted in PHYSICS.md (≈ 0.106 m/s
/// for C_D = 1, ≈ 0.101 m/s with White's C_D), and the RK4 solution equals
/// the closed form v_t tanh(t/τ), τ = v_t/((1 − ρf/ρs) g), for constant C_D
/// (RK4 with 1e-5 s steps: error ~1e-12, bound 1e-9 m/s).
#[test]
fn reference_odes_match_physics_md() {
    let s = Settling::TABLE_3_1;
    let v1 = s.terminal_velocity(DragLaw::Constant(1.0));
    let vw = s.terminal_velocity(DragLaw::White);
    eprintln!("terminal velocity: C_D = 1 {v1:.5} m/s, White {vw:.5} m/s");
    assert!((v1 - 0.106).abs() < 5e-4 && (vw - 0.101).abs() < 5e-4);
    let times: Vec<f64> = (1..=20).map(|k| 0.01 * k as f64).collect();
    let ode = drag_ode(&s, DragLaw::Constant(1.0), 0.0, &times);
    let tau = v1 / ((1.0 - s.rho_f / s.rho_s) * s.gravity);
    for (t, v) in times.iter().zip(&ode) {
        assert!((v - v1 * (t / tau).tanh()).abs() < 1e-9, "t = {t}: {v}");
    }
    // The tanh fit recovers (v_t, τ) from that history.
    let (vt, tf, rms) = fit_tanh(&times, &ode);
    assert!((vt - v1).abs() < 1e-6 * v1 && (tf - tau).abs() < 1e-5 * tau && rms < 1e-8);
    // Added mass slows the transient, not the terminal velocity.
    let am = drag_ode(&s, DragLaw::White, 1.0, &[0.05, 2.0]);
    let no = drag_ode(&s, DragLaw::White, 0.0, &[0.05, 2.0]);
    assert!(am[0] < no[0] && (am[1] - vw).abs() < 1e-6 && (no[1] - vw).abs() < 1e-6);
}

/// Creeping flow (μ = 2 Pa s, Re ≈ 0.025): the rigid disk midway between the
/// walls (10 mm apart, d/W = 0.2, end walls 1 W away) against Faxén's
/// wall-corrected drag. Measured ratios (t = 0.1 s) 1.058 / 1.071 / 1.045 on
/// 21×41 / 41×81 / 81×161 (the penalty at every particle gave 0.777 / 0.905 /
/// 0.965: a body ~0.3 h_f too large). The viscous boundary of the inset ring
/// (docs/NUMERICS.md, "IEFGM coupling") lies ≈ 0.25 h_f inside the body
/// (δv/v ≈ −(δR/R)/0.76 at d/W = 0.2): a first-order error. Asserted: the
/// disk settles too fast on both meshes; the error shrinks with h_f at about
/// first order (error ratio 81×161 / 41×81 measured 0.64, a pure first-order
/// error gives 0.5; bounds 0.45–0.8); 81×161 within 5 % (measured 4.5 %).
#[test]
fn creeping_settling_converges_to_faxen() {
    let mut ratios = Vec::new();
    for el in [[41, 81], [81, 161]] {
        let mut case = DiskCase::table_3_1();
        case.settling.mu = 2.0;
        case.centre = [0.005, 0.01];
        case.elements = el;
        case.max_step = 5e-3;
        case.safety = 1.0;
        let faxen = faxen_settling_velocity(&case.settling, case.domain[0]);
        let r = run_disk(&case, 0.1, 0.02).unwrap();
        let v = *r.velocity.last().unwrap();
        // Steady: the last two samples agree to 1e-4.
        let prev = r.velocity[r.velocity.len() - 2];
        assert!((v - prev).abs() < 1e-4 * v);
        assert!(r.max_reynolds < 0.5, "Re {}", r.max_reynolds);
        assert!(r.max_residual < 1e-10);
        eprintln!(
            "creeping {}x{}: v = {v:.5e} m/s, Faxen {faxen:.5e} m/s, ratio {:.4}, Re {:.3}, {:.1} s",
            el[0],
            el[1],
            v / faxen,
            r.max_reynolds,
            r.wall
        );
        ratios.push(v / faxen);
    }
    let (coarse, fine) = (ratios[0] - 1.0, ratios[1] - 1.0);
    assert!(coarse > 0.0 && fine > 0.0, "settles too fast: {ratios:?}");
    assert!(
        (0.45..0.8).contains(&(fine / coarse)),
        "first order: {ratios:?}"
    );
    assert!(fine < 0.05, "81x161: {}", ratios[1]);
}
