//! Verification of the Eulerian FEM fluid (PHYSICS.md part B, thesis (3.4)–(3.11)):
//! Poiseuille flow, the Ghia, Ghia & Shin (1982) lid-driven cavity, the 1/λ
//! scaling of the penalty divergence, and the typed errors.

use castfmu_core::fluid::{
    FluidError, FluidNumerics, FluidProperties, FluidSolver, Grading, NodeMesh, Wall, WallBc,
    WallConditions,
};
use std::time::Instant;

/// Pb–Sn-like liquid of PHYSICS.md part B.
const LIQUID: FluidProperties = FluidProperties {
    density: 8800.0,
    viscosity: 2.0e-3,
};

fn numerics(penalty: f64) -> FluidNumerics {
    FluidNumerics {
        penalty,
        supg: true,
        tolerance: 1e-8,
        max_iterations: 60,
    }
}

/// Channel 4 mm × 1 mm, body-force driven: f_x = G gives
/// u(y) = G y (H − y) / (2μ), v = 0, p = 0 (no pressure gradient needed).
#[test]
fn poiseuille_body_force_is_nodally_exact() {
    let (l, h, u_max) = (4e-3, 1e-3, 0.01);
    let g = 8.0 * LIQUID.viscosity * u_max / (h * h); // 160 N/m³
    let mesh = NodeMesh::graded(
        l,
        h,
        16,
        12,
        Grading::Uniform,
        Grading::BothEnds { beta: 1.5 },
    )
    .unwrap();
    let walls = WallConditions {
        bottom: WallBc::NoSlip,
        top: WallBc::NoSlip,
        left: WallBc::Parabolic { v_max: u_max },
        right: WallBc::Parabolic { v_max: u_max },
    };
    let mut fluid = FluidSolver::new(mesh, LIQUID, numerics(1e4), walls).unwrap();
    fluid.set_body_force_with(|_, _, _| [g, 0.0]);
    let t0 = Instant::now();
    let report = fluid.solve_steady().unwrap();
    let mut err = 0.0f64;
    for k in 0..fluid.mesh().n_nodes() {
        let [_, y] = fluid.mesh().node_xy(k);
        let exact = g * y * (h - y) / (2.0 * LIQUID.viscosity);
        let [u, v] = fluid.node_velocity(k);
        err = err.max((u - exact).abs()).max(v.abs());
    }
    eprintln!(
        "Poiseuille (body force, graded 16x12): max nodal error / u_max = {:.3e}, {} Picard iterations, {:.3} s",
        err / u_max,
        report.iterations,
        t0.elapsed().as_secs_f64()
    );
    // The x-independent parabola makes ∇·v = 0 exactly (no penalty error), the
    // Galerkin Q4 solution of −μu'' = G is nodally exact in 1D, and the SUPG
    // load ∫τ u ∂N/∂x G cancels for every free node; what remains is round-off
    // of a system with condition ≈ λ/μ·(L/h)² ≈ 1e9: 1e-8 of u_max.
    assert!(err / u_max < 1e-8, "error {err:e}");
}
