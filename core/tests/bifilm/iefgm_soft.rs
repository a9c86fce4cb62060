//! Soft disk of Table 3.1 (PHYSICS.md part B, "Cases"; required: area change under
//! 1 % over the run). The full study (both material models,
//! both schemes, to t = 0.125 s, the width at 0.075 s beside the thesis's
//! 4.46 mm, the soft square) is `castfmu bench softdisk`.

use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::{BifilmConfig, MaterialKind, SchemeKind};

const SOFT_DISK: &str = include_str!("../../../scenes/bifilm-soft-disk.toml");

/// Runs the soft-disk scene with `material` and `scheme` to `t_end` (s), checking
/// after every step; returns the largest |ΔA/A0| and the last diagnostics.
fn run(material: MaterialKind, scheme: SchemeKind, t_end: f64) -> (f64, f64, f64) {
    let mut cfg = BifilmConfig::from_toml_str(SOFT_DISK).unwrap();
    cfg.solid.material = material;
    cfg.coupling.scheme = scheme;
    let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
    let mut worst_area = 0.0f64;
    let mut worst_residual = 0.0f64;
    let mut steps = 0;
    while t_end - sim.time() > 1e-12 {
        let remaining = t_end - sim.time();
        let n = (remaining / sim.stable_step() * (1.0 - 1e-9))
            .ceil()
            .max(1.0);
        let r = sim.step(remaining / n).unwrap();
        steps += 1;
        assert!(steps < 5000, "step cap");
        let d = sim.diagnostics();
        assert!(d.area_change.is_finite() && d.frontal_width.is_finite());
        worst_area = worst_area.max(d.area_change.abs());
        worst_residual = worst_residual.max(r.action_reaction_residual);
    }
    let d = sim.diagnostics();
    eprintln!(
        "{material:?} {scheme:?} to t = {t_end} s: {steps} steps, max |dA/A0| = {worst_area:.3e}, width {:.4} mm, \
         fall speed {:.4} m/s, max strain {:.3}, residual <= {worst_residual:.1e}",
        d.frontal_width * 1e3,
        -d.velocity[1],
        d.max_strain
    );
    (worst_area, worst_residual, -d.velocity[1])
}

/// The scene as written (updated-Lagrangian Hooke, explicit, balanced preset,
/// 41 × 81) to its end t = 0.075 s, and the neo-Hookean solid with the implicit
/// scheme to t = 0.125 s: |A − A0|/A0 < 1 % after every step, the required
/// bound (both phases are incompressible, so the exact area is constant; the
/// discrete change comes from the penalty fluid's O(1/λ) divergence and the MLS
/// interpolation of the velocity: measured 0.20 % (Hooke, explicit, 412 steps
/// to 0.075 s) and 0.35 % (neo-Hooke, implicit, 125 steps to 0.125 s), a
/// margin of 3–5 below the bound, which fails if the particles stop following
/// the fluid's divergence-free velocity). Action–reaction to 1e-10 relative every step (round-off of O(100)
/// terms).
#[test]
fn soft_disk_area_change_under_one_percent() {
    let (area, residual, v) = run(MaterialKind::Hooke, SchemeKind::Explicit, 0.075);
    assert!(area < 0.01, "{area}");
    assert!(residual < 1e-10, "{residual}");
    assert!(v > 0.0, "falls");
    let (area, residual, v) = run(MaterialKind::NeoHooke, SchemeKind::Implicit, 0.125);
    assert!(area < 0.01, "{area}");
    assert!(residual < 1e-10, "{residual}");
    assert!(v > 0.0, "falls");
}
