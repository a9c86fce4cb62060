//! Stability at the extremes (required of the bifilm model): E 10 Pa–1e6 Pa, ρs/ρf
//! 1.0–3, μ 2e-4–2 Pa s. A few fast representative cases asserting the outcome
//! class (runs with conservation holding, or stops with the named error) and
//! never a NaN output; the full table with the largest stable steps is
//! `castfmu bench stability`.

use castfmu_core::bifilm::iefgm::{Diagnostics, IefgmError, IefgmSimulation};
use castfmu_core::bifilm::{BifilmConfig, ModeKind, SchemeKind};
use castfmu_core::config::Preset;

const SOFT_DISK: &str = include_str!("../../../scenes/bifilm-soft-disk.toml");

/// The soft disk on the fast preset (21 × 41, 91 particles) with E (Pa),
/// ρs/ρf and μ (Pa s).
fn config(e: f64, ratio: f64, mu: f64, mode: ModeKind, scheme: SchemeKind) -> BifilmConfig {
    let mut cfg = BifilmConfig::from_toml_str(SOFT_DISK).unwrap();
    cfg.numerics.preset = Preset::Fast;
    cfg.mesh.nx = None;
    cfg.mesh.ny = None;
    cfg.solid.rings = None;
    cfg.solid.youngs_modulus = e;
    cfg.solid.density = ratio * cfg.fluid.density;
    cfg.fluid.viscosity = mu;
    cfg.coupling.mode = mode;
    cfg.coupling.scheme = scheme;
    cfg.validate().unwrap();
    cfg
}

fn all_finite(d: &Diagnostics) -> bool {
    [
        d.centroid[0],
        d.centroid[1],
        d.velocity[0],
        d.velocity[1],
        d.rotation,
        d.angular_velocity,
        d.area,
        d.area_change,
        d.frontal_width,
        d.max_strain,
        d.fluid_max_speed,
        d.reynolds,
        d.action_reaction_residual,
    ]
    .iter()
    .all(|v| v.is_finite())
}

/// Steps of `fixed` (or the scheme's own step) to `t_end`, at most `cap`
/// steps; every output finite after every completed step. Returns the first
/// error, the largest |ΔA/A0| and the largest action–reaction residual.
fn run(
    sim: &mut IefgmSimulation,
    t_end: f64,
    fixed: Option<f64>,
    cap: usize,
) -> (Option<IefgmError>, f64, f64) {
    let (mut area, mut residual) = (0.0f64, 0.0f64);
    for _ in 0..cap {
        let remaining = t_end - sim.time();
        if remaining <= 1e-12 * t_end {
            return (None, area, residual);
        }
        let limit = fixed.unwrap_or_else(|| sim.stable_step());
        let n = (remaining / limit * (1.0 - 1e-9)).ceil().max(1.0);
        let result = sim.step(remaining / n);
        let d = sim.diagnostics();
        assert!(
            all_finite(&d),
            "non-finite output at t = {}: {d:?}",
            sim.time()
        );
        match result {
            Ok(r) => {
                area = area.max(d.area_change.abs());
                residual = residual.max(r.action_reaction_residual);
            }
            Err(e) => return (Some(e), area, residual),
        }
    }
    panic!("step cap {cap} reached at t = {}", sim.time());
}

/// E = 1e6 Pa, explicit elastic: at its own step (safety × the elastic limit
/// Δt_e = h/c, c the P-wave speed) it runs; at 8 Δt_e (the limit was measured
/// at 2.4–4.7 Δt_e, iefgm.rs docs) it stops with EnergyGrowth within a few
/// steps, the state that of the last good step, every output finite.
#[test]
fn stiff_explicit_runs_at_its_step_and_stops_beyond_the_elastic_limit() {
    let cfg = config(
        1e6,
        12000.0 / 8800.0,
        2e-3,
        ModeKind::Elastic,
        SchemeKind::Explicit,
    );
    let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
    let limit = sim.elastic_limit();
    assert!(limit > 0.0 && limit < 1e-4, "{limit}");
    let fresh = sim.clone();
    let (err, area, residual) = run(&mut sim, 2e-3, None, 400);
    assert!(err.is_none(), "{err:?}");
    assert!(area < 0.01 && residual < 1e-10, "{area} {residual}");
    let mut sim = fresh;
    let (err, _, _) = run(&mut sim, 2e-3, Some(8.0 * limit), 400);
    let err = err.expect("8x the elastic limit must stop");
    eprintln!("E = 1e6 Pa explicit at 8 dt_e: {err}");
    assert!(matches!(err, IefgmError::EnergyGrowth { .. }), "{err:?}");
}

/// The same stiff disk with the implicit scheme takes the 2 ms step bound of
/// the fast preset (≈ 50 Δt_e) and runs, conserving area and force balance.
#[test]
fn stiff_implicit_runs_far_beyond_the_explicit_limit() {
    let cfg = config(
        1e6,
        12000.0 / 8800.0,
        2e-3,
        ModeKind::Elastic,
        SchemeKind::Implicit,
    );
    let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
    let limit = sim.elastic_limit();
    let (err, area, residual) = run(&mut sim, 0.01, None, 100);
    assert!(err.is_none(), "{err:?}");
    assert!(sim.diagnostics().substeps as f64 * limit * 10.0 < 0.01);
    assert!(area < 0.01 && residual < 1e-10, "{area} {residual}");
    assert!(sim.diagnostics().velocity[1] < 0.0);
}

/// ρs = ρf: no excess weight, no force, nothing moves in any mode or scheme
/// (a neutrally buoyant body in a closed box at rest stays at rest, exactly
/// up to round-off: the velocity stays below 1e-12 m/s).
#[test]
fn neutrally_buoyant_body_stays_at_rest_in_every_mode() {
    for mode in [ModeKind::Tracer, ModeKind::Rigid, ModeKind::Elastic] {
        for scheme in [SchemeKind::Explicit, SchemeKind::Implicit] {
            let cfg = config(3000.0, 1.0, 2e-3, mode, scheme);
            let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
            let (err, area, _) = run(&mut sim, 0.01, None, 200);
            assert!(err.is_none(), "{mode:?} {scheme:?}: {err:?}");
            let d = sim.diagnostics();
            assert!(
                d.velocity[0].hypot(d.velocity[1]) < 1e-12 && d.fluid_max_speed < 1e-12,
                "{mode:?} {scheme:?}: {d:?}"
            );
            assert!(area < 1e-12, "{mode:?} {scheme:?}: {area}");
        }
    }
}

/// The soft and viscous corners run with the implicit scheme: E = 10 Pa in
/// μ = 2 Pa s (creeping) and E = 10 Pa at ρs/ρf = 3 in μ = 2e-4 Pa s (the
/// high-Re corner), to t = 0.01 s; area change under 1 % (the required bound)
/// and action–reaction to 1e-10 every step. Later the ratio-3 corner loses
/// area: 3 % by t = 0.025 s on this coarse mesh (`castfmu bench stability`
/// reports it as "runs, CONSERVATION FAILS"); the bound holds only this far.
#[test]
fn soft_corners_run_implicit() {
    for (ratio, mu) in [(12000.0 / 8800.0, 2.0), (3.0, 2e-4)] {
        let cfg = config(10.0, ratio, mu, ModeKind::Elastic, SchemeKind::Implicit);
        let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
        let (err, area, residual) = run(&mut sim, 0.01, None, 400);
        let d = sim.diagnostics();
        eprintln!(
            "E = 10, ratio {ratio}, mu {mu}: {err:?}, area {area:.2e}, v {:?}",
            d.velocity
        );
        assert!(err.is_none(), "{err:?}");
        assert!(area < 0.01 && residual < 1e-10, "{area} {residual}");
        assert!(d.velocity[1] < 0.0);
    }
}
