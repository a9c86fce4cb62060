//! The force on the solid (issue 18): the held cylinder of Schäfer–Turek 2D-1 against
//! the published intervals, the two force estimates against each other, and a body
//! settling at its plateau against its buoyant weight. The three-mesh study with the
//! observed order and 2D-2 are `castfmu bench cylinder`.

use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::{BifilmConfig, ModeKind};
use castfmu_core::verification::cylinder::{
    run_cylinder, schafer_turek, Benchmark, ST_2D1_DRAG, ST_2D1_LIFT, ST_2D1_PRESSURE,
};

fn mid(i: [f64; 2]) -> f64 {
    0.5 * (i[0] + i[1])
}

fn scene(name: &str) -> BifilmConfig {
    let path = format!("{}/../scenes/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("scene file");
    BifilmConfig::from_toml_str(&text).expect("valid scene")
}

/// The scene files are the benchmark's set-up ([`schafer_turek`]), so the bench and
/// the tests run what a user runs.
#[test]
fn cylinder_scenes_are_the_benchmark() {
    let mut steady = schafer_turek(Benchmark::Steady, 1);
    let file = scene("bifilm-cylinder-channel.toml");
    steady.output = file.output.clone();
    assert_eq!(file, steady);
    let mut shedding = schafer_turek(Benchmark::Shedding, 2);
    let file = scene("bifilm-cylinder-shedding.toml");
    shedding.output = file.output.clone();
    assert_eq!(file, shedding);
    // Re = U_mean d / ν = 20 and 100.
    for (c, re) in [(&steady, 20.0), (&shedding, 100.0)] {
        let nu = c.fluid.viscosity / c.fluid.density;
        let r = c.channel.mean_speed * c.solid.size / nu;
        assert!((r - re).abs() < 1e-9 * re, "Re {r}");
    }
}

/// Schäfer–Turek 2D-1 (Re = 20) at h = d/4 and d/8 (88 × 16, 176 × 32; 0.5 s and
/// 2 s). Measured: C_D 5.951 / 5.420 (+6.6 %, −2.9 % against the interval's middle
/// 5.58), Δp 0.1007 / 0.1112 Pa (−14 %, −5.3 %), C_L −0.038 / 0.026 (the lift, 0.2 % of
/// the drag, needs d/32: 0.0108, `bench cylinder`). Asserted at d/8: C_D within 4 %
/// and Δp within 7 % of the references (the interface is first order in h: its
/// viscous boundary lies ≈ 0.25 h inside the body, docs/NUMERICS.md "IEFGM coupling";
/// about 1.5 × the measured errors), |C_L| below 3 × the reference; both errors smaller
/// than at d/4; the body held exactly (no particle moved) and action–reaction to
/// 1e-10; the control-volume drag within 1 % of the interaction drag (measured
/// 0.12 % / 0.52 %; the strong form's O(h) error on the box).
#[test]
fn schafer_turek_2d1_on_two_meshes() {
    let mut errors = Vec::new();
    for refine in [1, 2] {
        let run = run_cylinder(&schafer_turek(Benchmark::Steady, refine)).unwrap();
        let [cd, cl, dp] = run.last();
        let n = run.times.len();
        let cv = run.cv_drag[n - 1];
        eprintln!(
            "2D-1 h = d/{}: C_D {cd:.4} (CV {cv:.4}), C_L {cl:.5}, dp {dp:.5} Pa, {:.1} s",
            4 * refine,
            run.wall
        );
        // Steady: the last two samples agree to 1e-4.
        assert!((run.drag[n - 2] - cd).abs() < 1e-4 * cd);
        assert_eq!(run.max_displacement, 0.0);
        assert!(run.max_residual < 1e-10, "{}", run.max_residual);
        assert!((cv - cd).abs() < 0.01 * cd, "CV {cv} against {cd}");
        errors.push([
            (cd / mid(ST_2D1_DRAG) - 1.0).abs(),
            (dp / mid(ST_2D1_PRESSURE) - 1.0).abs(),
            cl,
        ]);
    }
    let (coarse, fine) = (errors[0], errors[1]);
    assert!(fine[0] < 0.04 && fine[1] < 0.07, "d/8: {fine:?}");
    assert!(fine[0] < coarse[0] && fine[1] < coarse[1], "{errors:?}");
    assert!(fine[2].abs() < 3.0 * ST_2D1_LIFT[1], "C_L {}", fine[2]);
}

/// A body settling at its plateau: the hydrodynamic force equals its buoyant weight
/// (ρs − ρf) π d²/4 |g| (the creeping disk of `scenes/bifilm-creeping.toml` on
/// 41 × 81, Re ≈ 0.03, steady within 1e-3 s). Measured: +0.31 % (interaction; the
/// particles' area is 0.31 % above π d²/4) and +0.42 % (control volume; +0.36 % on
/// 81 × 161); asserted within 1 % (the bound)
/// for both estimates, the first of which reads the body's equation only through its
/// acceleration (≈ 0 at the plateau), the second never reads the interaction force.
#[test]
fn settling_body_at_its_plateau_carries_its_buoyant_weight() {
    let mut cfg = scene("bifilm-creeping.toml");
    cfg.mesh.nx = Some(41);
    cfg.mesh.ny = Some(81);
    let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
    sim.advance(0.05).unwrap();
    let before = sim.diagnostics().velocity[1];
    sim.advance(0.01).unwrap();
    let d = sim.diagnostics();
    // The plateau: the speed changes by less than 1e-3 over 0.01 s (the slow drift as
    // the body nears the bottom wall).
    let drift = (d.velocity[1] / before - 1.0).abs();
    assert!(drift < 1e-3, "plateau: {before} -> {} m/s", d.velocity[1]);
    let s = &cfg.solid;
    let weight = (s.density - cfg.fluid.density)
        * std::f64::consts::PI
        * 0.25
        * s.size
        * s.size
        * cfg.gravity.y.abs();
    let f = d.body_force;
    eprintln!(
        "plateau: F_y {:.6e} (CV {:.6e}) N/m, buoyant weight {weight:.6e} N/m, F_x {:.2e}, drift {drift:.2e}",
        f.force[1], f.cv_force[1], f.force[0]
    );
    for fy in [f.force[1], f.cv_force[1]] {
        assert!((fy / weight - 1.0).abs() < 0.01, "{fy} against {weight}");
    }
    // Midway between the walls: no side force, no torque (to 1e-6 of the weight).
    assert!(f.force[0].abs() < 1e-6 * weight && f.cv_force[0].abs() < 1e-6 * weight);
    assert!(f.torque.abs() < 1e-6 * weight * s.size);
}

/// A held body in a closed box of fluid at rest, heavier than the fluid: the support
/// carries its weight, so the fluid stays at rest and the force on the body is zero
/// (to 1e-12 of its buoyant weight: the weight never enters the held body's equation),
/// and the particles never move.
#[test]
fn held_body_in_fluid_at_rest_feels_no_force() {
    let mut cfg = BifilmConfig::default();
    cfg.coupling.mode = ModeKind::Fixed;
    cfg.mesh.nx = Some(21);
    cfg.mesh.ny = Some(41);
    let mut sim = IefgmSimulation::new(cfg.setup().unwrap()).unwrap();
    let x0 = sim.particles().to_vec();
    sim.advance(0.01).unwrap();
    let d = sim.diagnostics();
    let weight = 3200.0 * std::f64::consts::PI * 1e-6 * 9.81;
    assert!(d.body_force.force[0].abs() < 1e-12 * weight);
    assert!(d.body_force.force[1].abs() < 1e-12 * weight);
    assert!(d.fluid_max_speed < 1e-12, "{}", d.fluid_max_speed);
    assert_eq!(sim.particles(), &x0[..]);
}

/// A channel and a far field together are refused, naming the key; `coupling.mode`
/// code 3 is "fixed" both ways.
#[test]
fn channel_and_farfield_are_exclusive() {
    let mut cfg = schafer_turek(Benchmark::Steady, 1);
    cfg.farfield.enabled = true;
    let err = cfg.validate().unwrap_err().to_string();
    assert!(
        err.contains("channel.enabled") && err.contains("farfield"),
        "{err}"
    );
    assert_eq!(ModeKind::from_code(3), Some(ModeKind::Fixed));
    assert_eq!(ModeKind::Fixed.code(), 3);
    let text = "model = \"bifilm\"\n[channel]\nenabled = true\nmean_speed = 1e4\n";
    let err = BifilmConfig::from_toml_str(text).unwrap_err().to_string();
    assert!(err.contains("channel.mean_speed"), "{err}");
}

/// The control-volume balance alone, on a flow with no body: steady Poiseuille flow in
/// a channel of 2.2 × 0.41 mm (the 2D-1 channel without the cylinder, 88 × 16), a box
/// of mesh lines in the fully developed middle. There the pressure on its ends, the
/// shear on its sides and the momentum fluxes cancel, so the box's "force" is the
/// balance's own discretisation error. Measured 2.6e-6 of the pressure force on one
/// end (the penalty's O(p/λ) compressibility and the element gradients' averaging);
/// asserted below 1e-4 of it, so the 0.1–0.5 % between the two estimates on the
/// cylinder is the interface's (the strong form near a smeared body), not the box's.
#[test]
fn control_volume_of_a_body_free_channel_balances() {
    use castfmu_core::bifilm::iefgm::force::{ControlVolume, InnerRate};
    use castfmu_core::flow::{FluidNumerics, FluidProperties, FluidSolver};
    use castfmu_core::numerics::node_mesh::NodeMesh;
    let cfg = schafer_turek(Benchmark::Steady, 1);
    let mesh = NodeMesh::uniform(cfg.domain.width, cfg.domain.height, 88, 16).unwrap();
    let props = FluidProperties {
        density: 1.0,
        viscosity: 1e-6,
    };
    let numerics = FluidNumerics::for_flow(props, 0.3, cfg.domain.height);
    let mut fluid = FluidSolver::new(mesh, props, numerics, cfg.channel.walls()).unwrap();
    fluid.solve_steady().unwrap();
    let v = fluid.velocity().to_vec();
    let cv = ControlVolume {
        i: (30, 50),
        j: (3, 13),
    };
    let (f, t) = cv.force(&fluid, &v, 1.0, [1.0e-3, 0.2e-3], &InnerRate::default());
    // The pressure force on one end: |p_left − p_right| × the box's height.
    let p = fluid.element_pressure();
    let nx = fluid.mesh().nx();
    let height = 10.0 * cfg.domain.height / 16.0;
    let end_force = (p[8 * nx + 30] - p[8 * nx + 49]).abs() * height;
    eprintln!(
        "body-free box: F = ({:.3e}, {:.3e}) N/m, T = {t:.3e}, pressure force {end_force:.3e} N/m",
        f[0], f[1]
    );
    assert!(end_force > 0.0);
    assert!(
        f[0].abs() < 1e-4 * end_force && f[1].abs() < 1e-4 * end_force,
        "{f:?}"
    );
}
