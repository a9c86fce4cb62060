//! Verification of the Eulerian FEM fluid (PHYSICS.md part B, thesis (3.4)–(3.11)):
//! Poiseuille flow, the Ghia, Ghia & Shin (1982) lid-driven cavity, the 1/λ
//! scaling of the penalty divergence, and the typed errors.

use castfmu_core::flow::{
    FluidError, FluidNumerics, FluidProperties, FluidSolver, Nonlinear, TimeScheme, Wall, WallBc,
    WallConditions,
};
use castfmu_core::numerics::node_mesh::{Grading, NodeMesh};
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
        nonlinear: Nonlinear::Picard,
        reuse_factorisation: false,
        time_scheme: TimeScheme::BackwardEuler,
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

/// Ghia, U., Ghia, K. N. & Shin, C. T. (1982), "High-Re solutions for
/// incompressible flow using the Navier–Stokes equations and a multigrid
/// method", J. Comput. Phys. 48, 387–411. Table I: u/U on the vertical
/// centreline x = L/2 at y/L; Table II: v/U on the horizontal centreline
/// y = L/2 at x/L (129 × 129 grid).
const GHIA_Y: [f64; 17] = [
    1.0, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5, 0.4531, 0.2813, 0.1719,
    0.1016, 0.0703, 0.0625, 0.0547, 0.0,
];
const GHIA_U100: [f64; 17] = [
    1.0, 0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090,
    -0.15662, -0.10150, -0.06434, -0.04775, -0.04192, -0.03717, 0.0,
];
const GHIA_U400: [f64; 17] = [
    1.0, 0.75837, 0.68439, 0.61756, 0.55892, 0.29093, 0.16256, 0.02135, -0.11477, -0.17119,
    -0.32726, -0.24299, -0.14612, -0.10338, -0.09266, -0.08186, 0.0,
];
const GHIA_X: [f64; 17] = [
    1.0, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5, 0.2344, 0.2266, 0.1563,
    0.0938, 0.0781, 0.0703, 0.0625, 0.0,
];
const GHIA_V100: [f64; 17] = [
    0.0, -0.05906, -0.07391, -0.08864, -0.10313, -0.16914, -0.22445, -0.24533, 0.05454, 0.17527,
    0.17507, 0.16077, 0.12317, 0.10890, 0.10091, 0.09233, 0.0,
];
const GHIA_V400: [f64; 17] = [
    0.0, -0.12146, -0.15663, -0.19254, -0.22847, -0.23827, -0.44993, -0.38598, 0.05186, 0.30174,
    0.30203, 0.28124, 0.22965, 0.20920, 0.19713, 0.18360, 0.0,
];

/// Steady lid-driven cavity of side L = 10 mm in the Pb–Sn liquid, lid speed
/// U = Re μ/(ρL); returns (solver, U, L, Picard iterations, seconds).
fn cavity(
    n: usize,
    re: f64,
    grading: Grading,
    penalty_factor: f64,
) -> (FluidSolver, f64, f64, usize, f64) {
    let l = 0.01;
    let u = re * LIQUID.viscosity / (LIQUID.density * l);
    let mesh = NodeMesh::graded(l, l, n, n, grading, grading).unwrap();
    let walls = WallConditions {
        top: WallBc::Velocity([u, 0.0]),
        ..WallConditions::closed()
    };
    // λ = factor × ρUL: the penalty pressure p ~ ρU² then gives ∇·v ~ U/(L·factor).
    let penalty = penalty_factor * LIQUID.density * u * l;
    let mut fluid = FluidSolver::new(
        mesh,
        LIQUID,
        FluidNumerics {
            penalty,
            supg: true,
            tolerance: 1e-7,
            max_iterations: 200,
            nonlinear: Nonlinear::Picard,
            reuse_factorisation: false,
            time_scheme: TimeScheme::BackwardEuler,
        },
        walls,
    )
    .unwrap();
    let t0 = Instant::now();
    let report = fluid.solve_steady().unwrap();
    let secs = t0.elapsed().as_secs_f64();
    (fluid, u, l, report.iterations, secs)
}

/// Max |u/U − Ghia| on the vertical centreline and |v/U − Ghia| on the horizontal one.
fn ghia_deviation(
    fluid: &FluidSolver,
    u: f64,
    l: f64,
    gu: &[f64; 17],
    gv: &[f64; 17],
    skip_v: Option<usize>,
) -> (f64, f64) {
    let du = GHIA_Y
        .iter()
        .zip(gu)
        .map(|(&y, &g)| (fluid.velocity_at(0.5 * l, y * l)[0] / u - g).abs())
        .fold(0.0, f64::max);
    let dv = GHIA_X
        .iter()
        .zip(gv)
        .enumerate()
        .filter(|(k, _)| Some(*k) != skip_v)
        .map(|(_, (&x, &g))| (fluid.velocity_at(x * l, 0.5 * l)[1] / u - g).abs())
        .fold(0.0, f64::max);
    (du, dv)
}

/// Ghia's Table II entry v(x = 0.9063) = −0.23827 at Re = 400 breaks the
/// monotone sequence −0.22847, (·), −0.44993 of its neighbours and is a known
/// misprint (every converged solution, ours included, gives ≈ −0.38 there); it is
/// left out of the comparison.
const GHIA_RE400_MISPRINT: usize = 5;

/// Re = 100 on a uniform 64 × 64 Q4 mesh. Measured: max |Δu|/U = 0.0096,
/// max |Δv|/U = 0.0074 (13 Picard iterations, ≈ 1 s in release). Tolerance
/// 1.5 % of U: the Q4 error O(h²) at h = L/64 (the 32 → 96 study below drops it
/// from 1.6 % to 0.8 %), Ghia's own second-order 129 × 129 error (≈ 0.5 %) and the
/// linear interpolation between nodes to Ghia's abscissae (h²|u''|/8 ≲ 0.3 %).
#[test]
fn lid_driven_cavity_re100_matches_ghia() {
    let (fluid, u, l, its, secs) = cavity(64, 100.0, Grading::Uniform, 1e5);
    let (du, dv) = ghia_deviation(&fluid, u, l, &GHIA_U100, &GHIA_V100, None);
    eprintln!(
        "cavity Re=100 64x64: max |du|/U = {du:.4}, max |dv|/U = {dv:.4}, {its} iterations, {secs:.2} s"
    );
    assert!(du < 0.015, "u deviation {du}");
    assert!(dv < 0.015, "v deviation {dv}");
}

/// Re = 400 on a uniform 64 × 64 mesh. Measured: max |Δu|/U = 0.022, max |Δv|/U
/// = 0.018 (24 Picard iterations); on 96 × 96 0.012 / 0.008, the O(h²) trend.
/// Tolerance 3 % of U: thinner boundary layers than at Re = 100 (δ/L ∝ Re^−½)
/// resolved by fewer elements, and the SUPG diffusion at element Péclet ≈ 3.
#[test]
fn lid_driven_cavity_re400_matches_ghia() {
    let (fluid, u, l, its, secs) = cavity(64, 400.0, Grading::Uniform, 1e5);
    let (du, dv) = ghia_deviation(
        &fluid,
        u,
        l,
        &GHIA_U400,
        &GHIA_V400,
        Some(GHIA_RE400_MISPRINT),
    );
    eprintln!(
        "cavity Re=400 64x64: max |du|/U = {du:.4}, max |dv|/U = {dv:.4}, {its} iterations, {secs:.2} s"
    );
    assert!(du < 0.03, "u deviation {du}");
    assert!(dv < 0.03, "v deviation {dv}");
}

#[test]
#[ignore]
fn cavity_mesh_study() {
    for &(re, gu, gv) in &[
        (100.0, &GHIA_U100, &GHIA_V100),
        (400.0, &GHIA_U400, &GHIA_V400),
    ] {
        for &n in &[32usize, 48, 64, 96] {
            for &beta in &[0.0, 1.2] {
                let (fluid, u, l, its, secs) = cavity(n, re, Grading::BothEnds { beta }, 1e5);
                let (du, dv) = ghia_deviation(&fluid, u, l, gu, gv, None);
                let pu: Vec<String> = GHIA_Y
                    .iter()
                    .zip(gu.iter())
                    .map(|(&y, &g)| format!("{:+.3}", fluid.velocity_at(0.5 * l, y * l)[0] / u - g))
                    .collect();
                let pv: Vec<String> = GHIA_X
                    .iter()
                    .zip(gv.iter())
                    .map(|(&x, &g)| format!("{:+.3}", fluid.velocity_at(x * l, 0.5 * l)[1] / u - g))
                    .collect();
                eprintln!("Re {re} n {n} beta {beta}: du {du:.4} dv {dv:.4} its {its} {secs:.2}s\n  u {}\n  v {}", pu.join(" "), pv.join(" "));
            }
        }
    }
}

/// Pressure-driven Poiseuille: the parabola prescribed at both ends of the
/// channel, no body force. The driving gradient dp/dx = −8μu_max/H² must now be
/// carried by the penalty pressure p = −λ∇·v, i.e. by a divergence of order
/// p/λ: the velocity error is O(1/λ) (plus the Q1–P0 discretisation error).
fn pressure_poiseuille(penalty: f64) -> (f64, f64) {
    pressure_poiseuille_outlet(penalty, WallBc::Parabolic { v_max: 0.01 })
}

/// As [`pressure_poiseuille`] with the given outlet (right wall) condition.
fn pressure_poiseuille_outlet(penalty: f64, outlet: WallBc) -> (f64, f64) {
    let (l, h, u_max) = (4e-3, 1e-3, 0.01);
    let mesh = NodeMesh::uniform(l, h, 16, 8).unwrap();
    let walls = WallConditions {
        bottom: WallBc::NoSlip,
        top: WallBc::NoSlip,
        left: WallBc::Parabolic { v_max: u_max },
        right: outlet,
    };
    let mut fluid = FluidSolver::new(mesh, LIQUID, numerics(penalty), walls).unwrap();
    fluid.solve_steady().unwrap();
    let mut err = 0.0f64;
    for k in 0..fluid.mesh().n_nodes() {
        let [_, y] = fluid.mesh().node_xy(k);
        let exact = 4.0 * u_max * y * (h - y) / (h * h);
        let [u, v] = fluid.node_velocity(k);
        err = err.max((u - exact).abs()).max(v.abs());
    }
    // Pressure drop across the channel from the element pressures (first and
    // last column of elements, centre row), against 8μu_max L'/H² with L' the
    // distance between those element centres.
    let p = fluid.element_pressure();
    let nx = fluid.mesh().nx();
    let row = 4 * nx;
    let dp = p[row] - p[row + nx - 1];
    let dp_exact = 8.0 * LIQUID.viscosity * u_max * (l - l / 16.0) / (h * h);
    (err / u_max, (dp - dp_exact).abs() / dp_exact)
}

#[test]
fn poiseuille_pressure_driven_penalty_error_scales_as_one_over_lambda() {
    let mu = LIQUID.viscosity;
    let (e3, p3) = pressure_poiseuille(1e3 * mu);
    let (e5, p5) = pressure_poiseuille(1e5 * mu);
    let (e7, p7) = pressure_poiseuille(1e7 * mu);
    eprintln!(
        "pressure-driven Poiseuille 16x8: max error / u_max = {e3:.3e} (λ = 1e3 μ), {e5:.3e} (1e5 μ), \
         {e7:.3e} (1e7 μ); pressure-drop error {p3:.2e}, {p5:.2e}, {p7:.2e}"
    );
    // Measured e ≈ 22.6 μ/λ (2.27e-2, 2.33e-4, 2.33e-6): the penalty error
    // O(μ/λ) and nothing else (the Q1–P0 limit reproduces the parabola at the
    // nodes). Bound asserted: e ≤ 30 μ/λ, and 100× per 100× in λ to 5 %.
    for (e, f) in [(e3, 1e3), (e5, 1e5), (e7, 1e7)] {
        assert!(e <= 30.0 / f, "error {e:e} at λ = {f:e} μ");
    }
    assert!((e3 / e5 - 100.0).abs() < 5.0 && (e5 / e7 - 100.0).abs() < 5.0);
    // The element pressures −λ∇·v carry the exact drop 8μu_max L'/H² to the
    // same O(μ/λ) (2.2e-6 at λ = 1e7 μ).
    assert!(
        p7 < 1e-5 && p5 < 1e-3,
        "pressure-drop errors {p5:e}, {p7:e}"
    );
}

/// Regularised lid-driven cavity (lid u = 16 U s²(1 − s)², s = x/L), Re = 100,
/// 24 × 24: returns Σ_e |∫_e ∇·v| / (U L), in total and without its
/// component along the checkerboard c_e = (−1)^{i+j}.
fn regularised_cavity_divergence(penalty_factor: f64) -> (f64, f64) {
    let (l, re, n) = (0.01, 100.0, 24);
    let u = re * LIQUID.viscosity / (LIQUID.density * l);
    let mesh = NodeMesh::uniform(l, l, n, n).unwrap();
    let lid: Vec<[f64; 2]> = mesh
        .xs()
        .iter()
        .map(|&x| {
            let s = x / l;
            [16.0 * u * s * s * (1.0 - s) * (1.0 - s), 0.0]
        })
        .collect();
    let walls = WallConditions {
        top: WallBc::Nodal(lid),
        ..WallConditions::closed()
    };
    let mut fluid = FluidSolver::new(
        mesh,
        LIQUID,
        numerics(penalty_factor * LIQUID.density * u * l),
        walls,
    )
    .unwrap();
    fluid.solve_steady().unwrap();
    let area = (l / n as f64).powi(2);
    let flux: Vec<f64> = (0..n * n)
        .map(|e| area * fluid.element_divergence(e))
        .collect();
    let sign = |e: usize| if (e % n + e / n) & 1 == 0 { 1.0 } else { -1.0 };
    let alpha = (0..n * n).map(|e| sign(e) * flux[e]).sum::<f64>() / (n * n) as f64;
    let rest: f64 = (0..n * n).map(|e| (flux[e] - alpha * sign(e)).abs()).sum();
    (fluid.divergence_flux_l1() / (u * l), rest / (u * l))
}

/// Mass conservation in a closed cavity: Σ_e |∫_e ∇·v| / (U L) is the
/// element-wise volume imbalance (∇·v is linear on a rectangle, so ∫_e ∇·v is
/// exactly A_e times the centre value the penalty acts on). p = −λ∇·v with
/// p ~ ρU² bounds it by ≈ ρUL/λ. On top of that sits a λ-independent part along
/// the Q1–P0 checkerboard pressure mode (−1)^{i+j}: the boundary data project on
/// it and no interior velocity can cancel it. For the classical discontinuous lid
/// that part is U h in the two corner elements (Σ = UL/n); for this regularised
/// lid it is measured at 2.4e-5 UL.
/// Measured (24 × 24): without the checkerboard part 2.33e-5 → 2.33e-7 for
/// λ = 1e3 → 1e5 ρUL (ratio 99.99); in total 3.3e-5 → 2.4e-5.
#[test]
fn cavity_divergence_scales_as_one_over_lambda() {
    let (t3, d3) = regularised_cavity_divergence(1e3);
    let (t5, d5) = regularised_cavity_divergence(1e5);
    eprintln!(
        "regularised cavity 24x24 Re=100: Σ|∫∇·v|/(UL) = {t3:.3e} / {t5:.3e} in total, \
         {d3:.3e} / {d5:.3e} without the checkerboard mode (λ = 1e3 / 1e5 ρUL), ratio {:.2}",
        d3 / d5
    );
    // 1/λ to 5 %: p = −λ∇·v itself depends on λ only through the O(1/λ) change
    // of the velocity field.
    assert!((d3 / d5 - 100.0).abs() < 5.0, "ratio {}", d3 / d5);
    // ≈ ρUL/λ with an O(1) constant: 2.3e-7 measured at λ = 1e5 ρUL.
    assert!(d5 < 1e-6, "divergence {d5:e}");
    // The checkerboard floor of the smooth lid stays below 5e-5 UL (2.4e-5 measured).
    assert!(t5 < 5e-5, "total divergence {t5:e}");
}

/// The typed errors name what failed and where; a failed solve leaves the
/// velocity as it was.
#[test]
fn errors_are_typed_and_located() {
    let mesh = || NodeMesh::uniform(1e-3, 1e-3, 8, 8).unwrap();
    // Penalty below the viscosity.
    let bad = FluidSolver::new(mesh(), LIQUID, numerics(1e-4), WallConditions::closed());
    assert!(matches!(
        bad,
        Err(FluidError::InvalidParameter {
            name: "penalty",
            ..
        })
    ));
    // Mesh lines not increasing.
    assert!(matches!(
        NodeMesh::from_lines(vec![0.0, 1.0, 1.0], vec![0.0, 1.0]).map_err(FluidError::from),
        Err(FluidError::Mesh(_))
    ));
    // Nodal wall data of the wrong length.
    let walls = WallConditions {
        top: WallBc::Nodal(vec![[0.0; 2]; 3]),
        ..WallConditions::closed()
    };
    assert!(matches!(
        FluidSolver::new(mesh(), LIQUID, numerics(1.0), walls),
        Err(FluidError::Boundary {
            wall: Wall::Top,
            ..
        })
    ));
    // A NaN body force is reported at its node and position.
    let mut fluid =
        FluidSolver::new(mesh(), LIQUID, numerics(1.0), WallConditions::closed()).unwrap();
    fluid.body_force[40] = [0.0, f64::NAN];
    match fluid.step(1e-3) {
        Err(FluidError::NonFinite {
            what: "body force",
            node: 40,
            component: 1,
            x,
            y,
        }) => assert!((x - 5e-4).abs() < 1e-12 && (y - 5e-4).abs() < 1e-12),
        other => panic!("expected a non-finite body force, got {other:?}"),
    }
    // An iteration cap too small for Re = 400: NotConverged, velocity untouched.
    let l = 0.01;
    let u = 400.0 * LIQUID.viscosity / (LIQUID.density * l);
    let walls = WallConditions {
        top: WallBc::Velocity([u, 0.0]),
        ..WallConditions::closed()
    };
    let mut numerics3 = numerics(1e5 * LIQUID.density * u * l);
    numerics3.max_iterations = 3;
    let mut fluid = FluidSolver::new(
        NodeMesh::uniform(l, l, 16, 16).unwrap(),
        LIQUID,
        numerics3,
        walls,
    )
    .unwrap();
    let before = fluid.velocity().to_vec();
    match fluid.solve_steady() {
        Err(FluidError::NotConverged {
            iterations: 3,
            change,
            ..
        }) => assert!(change > 1e-8),
        other => panic!("expected NotConverged, got {other:?}"),
    }
    assert_eq!(fluid.velocity(), &before[..]);
    // No Dirichlet condition anywhere and no inertia (steady): the velocity is
    // defined up to rigid motions and a net force has no steady answer.
    let free = WallConditions {
        bottom: WallBc::TractionFree,
        top: WallBc::TractionFree,
        left: WallBc::TractionFree,
        right: WallBc::TractionFree,
    };
    let mut fluid = FluidSolver::new(mesh(), LIQUID, numerics(1.0), free).unwrap();
    fluid.set_body_force_with(|_, _, _| [1.0, 0.0]);
    let result = fluid.solve_steady();
    eprintln!("singular steady Neumann problem: {result:?}");
    assert!(
        matches!(result, Err(FluidError::SingularMatrix { .. })),
        "{result:?}"
    );
}

/// Start-up of body-force channel flow from rest (Stokes' second problem in a
/// slot): u(y, t) = u_s(y) − Σ_{n odd} 4GH²/(μπ³n³) sin(nπy/H) exp(−n²π²νt/H²).
/// Returns max nodal |u − u_exact| / u_max at t_end after `steps` backward-Euler steps.
fn startup_error(steps: usize) -> f64 {
    let (l, h, u_max) = (5e-4, 1e-3, 0.01);
    let g = 8.0 * LIQUID.viscosity * u_max / (h * h);
    let nu = LIQUID.viscosity / LIQUID.density;
    let t_end = 0.05 * h * h / nu;
    let mesh = NodeMesh::uniform(l, h, 2, 32).unwrap();
    let walls = WallConditions {
        bottom: WallBc::NoSlip,
        top: WallBc::NoSlip,
        left: WallBc::ParallelFlow,
        right: WallBc::ParallelFlow,
    };
    // SUPG off: with free inflow/outflow nodes its ∫τ(u ∂N/∂x) f load would
    // act at the side walls; the flow is x-independent and needs none.
    let mut num = numerics(1e7 * LIQUID.viscosity);
    num.supg = false;
    let mut fluid = FluidSolver::new(mesh, LIQUID, num, walls).unwrap();
    fluid.set_body_force_with(|_, _, _| [g, 0.0]);
    let dt = t_end / steps as f64;
    for _ in 0..steps {
        fluid.step(dt).unwrap();
    }
    let pi = std::f64::consts::PI;
    let mut err = 0.0f64;
    for k in 0..fluid.mesh().n_nodes() {
        let [_, y] = fluid.mesh().node_xy(k);
        let mut exact = g * y * (h - y) / (2.0 * LIQUID.viscosity);
        for n in (1..200).step_by(2) {
            let nf = n as f64;
            exact -= 4.0 * g * h * h / (LIQUID.viscosity * pi.powi(3) * nf.powi(3))
                * (nf * pi * y / h).sin()
                * (-nf * nf * pi * pi * nu * fluid.time() / (h * h)).exp();
        }
        err = err.max((fluid.node_velocity(k)[0] - exact).abs());
    }
    err / u_max
}

#[test]
fn startup_channel_flow_backward_euler_is_first_order() {
    let t0 = Instant::now();
    let e20 = startup_error(20);
    let e40 = startup_error(40);
    let e80 = startup_error(80);
    eprintln!(
        "start-up channel flow 2x32: max error / u_max = {e20:.3e} (20 steps), {e40:.3e} (40), {e80:.3e} (80), {:.2} s",
        t0.elapsed().as_secs_f64()
    );
    // Measured 3.32e-3, 1.56e-3, 6.65e-4: backward Euler's O(Δt) error of the
    // decaying modes (≈ t k² Δt/2 · e^{−kt} for the first, k = π²ν/H²), ratio
    // 2.1–2.3 per halving (the O(h²) space error of the 32 elements adds ≈ 1e-4).
    assert!(e40 < 2e-3 && e80 < 1e-3, "errors {e40:e}, {e80:e}");
    let (r1, r2) = (e20 / e40, e40 / e80);
    assert!(
        (1.8..2.6).contains(&r1) && (1.8..2.6).contains(&r2),
        "ratios {r1}, {r2}"
    );
}

/// A decaying shear mode between no-slip walls, u = U sin(πy/H) e^{−λ_h t}, v = 0,
/// run to λ_h t = 1 in steps `steps` (each a pattern entry × the mean step, the
/// pattern's mean 1). Returns max nodal |u − u_exact| / U. u_exact is the exact
/// solution of the space-discrete problem: on a uniform mesh the nodal sine is an
/// eigenvector of the Q4 stiffness and consistent mass of an x-independent field,
/// rows (μ/h)(−1, 2, −1) and (ρh/6)(1, 4, 1), so
/// λ_h = ν (6/h²)(1 − cos kh)/(2 + cos kh), k = π/H, and the error is the time
/// scheme's alone (∇·v = 0: no penalty error; SUPG off as in the start-up test).
fn decaying_mode_error(scheme: TimeScheme, steps: usize, pattern: &[f64]) -> f64 {
    let (l, h, u0) = (5e-4, 1e-3, 0.01);
    let ny = 32;
    let nu = LIQUID.viscosity / LIQUID.density;
    let (k, dy) = (std::f64::consts::PI / h, h / ny as f64);
    let rate = nu * 6.0 / (dy * dy) * (1.0 - (k * dy).cos()) / (2.0 + (k * dy).cos());
    let t_end = 1.0 / rate;
    let walls = WallConditions {
        bottom: WallBc::NoSlip,
        top: WallBc::NoSlip,
        left: WallBc::ParallelFlow,
        right: WallBc::ParallelFlow,
    };
    let mut num = numerics(1e7 * LIQUID.viscosity);
    num.supg = false;
    num.time_scheme = scheme;
    let mesh = NodeMesh::uniform(l, h, 2, ny).unwrap();
    let mut fluid = FluidSolver::new(mesh, LIQUID, num, walls).unwrap();
    let v0: Vec<f64> = (0..fluid.mesh().n_nodes())
        .flat_map(|n| [u0 * (k * fluid.mesh().node_xy(n)[1]).sin(), 0.0])
        .collect();
    fluid.set_velocity(&v0).unwrap();
    let dt = t_end / steps as f64;
    for n in 0..steps {
        fluid.step(dt * pattern[n % pattern.len()]).unwrap();
    }
    assert!((fluid.time() / t_end - 1.0).abs() < 1e-12, "pattern mean 1");
    let mut err = 0.0f64;
    for n in 0..fluid.mesh().n_nodes() {
        let exact = v0[2 * n] * (-rate * fluid.time()).exp();
        err = err.max((fluid.node_velocity(n)[0] - exact).abs());
    }
    err / u0
}

#[test]
fn decaying_mode_bdf2_is_second_order_backward_euler_first() {
    let t0 = Instant::now();
    let orders = |scheme, pattern: &[f64]| {
        let e: Vec<f64> = [10, 20, 40]
            .iter()
            .map(|&n| decaying_mode_error(scheme, n, pattern))
            .collect();
        let p = [(e[0] / e[1]).log2(), (e[1] / e[2]).log2()];
        (e, p)
    };
    let (e_be, p_be) = orders(TimeScheme::BackwardEuler, &[1.0]);
    let (e_bdf, p_bdf) = orders(TimeScheme::Bdf2, &[1.0]);
    // Steps alternating 1.25 and 0.75 of the mean (ω = 5/3, 3/5): variable-step BDF2.
    let (e_var, p_var) = orders(TimeScheme::Bdf2, &[1.25, 0.75]);
    let show = |e: &[f64], p: [f64; 2]| {
        format!(
            "{:.3e}, {:.3e}, {:.3e} (orders {:.3}, {:.3})",
            e[0], e[1], e[2], p[0], p[1]
        )
    };
    eprintln!(
        "decaying shear mode to λt = 1 in 10/20/40 steps: backward Euler {}; BDF2 {}; \
         BDF2 with steps 1.25/0.75 of the mean {}; {:.2} s",
        show(&e_be, p_be),
        show(&e_bdf, p_bdf),
        show(&e_var, p_var),
        t0.elapsed().as_secs_f64()
    );
    // Backward Euler's amplification 1/(1 + λΔt) against e^{−λΔt}: error
    // ≈ e^{−1} λΔt/2 (1.8e-2 at 10 steps), order 1 − O(λΔt) (measured 0.971,
    // 0.985); ± 0.06 for the higher terms.
    assert!(
        p_be.iter().all(|p| (p - 1.0).abs() < 0.06),
        "backward Euler orders {p_be:?}"
    );
    // BDF2: global error C (λΔt)² e^{−1} (measured C ≈ 0.42, the backward-Euler
    // first step's local λ²Δt²/2 of the same order): order 2 ± 0.15 (the coarsest
    // pair, λΔt = 0.1, still carries O(Δt³) terms; measured 2.07, 2.03 and 2.03,
    // 2.01 with the alternating steps).
    for p in p_bdf.iter().chain(&p_var) {
        assert!((p - 2.0).abs() < 0.15, "BDF2 orders {p_bdf:?}, {p_var:?}");
    }
    // The gain grows as 1/Δt: (λΔt/2)/(0.42 (λΔt)²) ≈ 48 at 40 steps (measured 47).
    assert!(e_be[2] > 30.0 * e_bdf[2], "{e_be:?} vs {e_bdf:?}");
}

/// Inlet parabola, open outlet. With the parallel-flow outlet (v = 0, zero normal
/// traction −p + 2μ ∂u/∂x = 0) the fully developed profile and p(outlet) = 0
/// satisfy it exactly; a fully traction-free outlet also asks μ ∂u/∂y = 0, which
/// the parabola violates, so the profile bends near the outlet.
#[test]
fn poiseuille_open_outlet() {
    let mu = LIQUID.viscosity;
    let (e_par, p_par) = pressure_poiseuille_outlet(1e7 * mu, WallBc::ParallelFlow);
    let (e_free, _) = pressure_poiseuille_outlet(1e7 * mu, WallBc::TractionFree);
    eprintln!(
        "Poiseuille with outlet 16x8: parallel-flow outlet max error / u_max = {e_par:.3e} (pressure drop {p_par:.2e}), traction-free outlet {e_free:.3e}"
    );
    // O(μ/λ) again (constant ≈ 96 against 22.6 with both ends prescribed: the
    // outlet nodes are free and carry the largest pressure); 1e-4 bound.
    assert!(
        e_par < 1e-4 && p_par < 1e-4,
        "parallel outlet {e_par:e}, {p_par:e}"
    );
    // Not a discretisation error: the symmetric-stress natural condition also
    // zeroes the shear traction μ(∂u/∂y + ∂v/∂x), which the parabola does not
    // have; measured 4.3 % of u_max near the outlet, bound 6 %.
    assert!(e_free < 0.06, "traction-free outlet {e_free:e}");
}

/// The Table 3.1 fluid (10 × 20 mm, 41 × 81 Q4, Pb–Sn liquid) driven by the
/// buoyancy-corrected weight (ρs − ρf) g of a 2 mm disk (ρs = 12000 kg/m³) as a
/// body force: the shape of the IEFGM forcing (3.21). `steps` steps of 1e-4 s.
/// Returns (max speed, seconds per step, Picard iterations per step, assembly
/// and LU seconds).
fn falling_disk_forcing(
    nonlinear: Nonlinear,
    reuse: bool,
    steps: usize,
) -> (FluidSolver, f64, f64, f64, f64) {
    let mesh = NodeMesh::uniform(0.01, 0.02, 41, 81).unwrap();
    let mut num = FluidNumerics::for_flow(LIQUID, 0.1, 2e-3);
    num.nonlinear = nonlinear;
    num.reuse_factorisation = reuse;
    num.tolerance = 1e-6;
    let mut fluid = FluidSolver::new(mesh, LIQUID, num, WallConditions::closed()).unwrap();
    let (cx, cy, r) = (0.005, 0.015, 1e-3);
    let df = -(12000.0 - LIQUID.density) * 9.81;
    fluid.set_body_force_with(|_, [x, y], _| {
        if (x - cx).powi(2) + (y - cy).powi(2) <= r * r {
            [0.0, df]
        } else {
            [0.0, 0.0]
        }
    });
    let t0 = Instant::now();
    let (mut its, mut asm, mut lu) = (0, 0.0, 0.0);
    for _ in 0..steps {
        let rep = fluid.step(1e-4).unwrap();
        its += rep.iterations;
        asm += rep.assembly_seconds;
        lu += rep.solve_seconds;
    }
    let per_step = t0.elapsed().as_secs_f64() / steps as f64;
    (fluid, per_step, its as f64 / steps as f64, asm, lu)
}

/// Cost per step on the thesis mesh, Picard against one linearised solve per
/// step, and their agreement (the O(Δt) linearisation error).
#[test]
fn table31_mesh_step_cost_and_linearised_agreement() {
    let steps = 20;
    let (picard, tp, ip, ap, lp) = falling_disk_forcing(Nonlinear::Picard, false, steps);
    let (lin, tl, il, al, ll) = falling_disk_forcing(Nonlinear::Linearised, false, steps);
    let (reuse, tr, ir, ar, lr) = falling_disk_forcing(Nonlinear::Picard, true, steps);
    let diff_reuse = picard
        .velocity()
        .iter()
        .zip(reuse.velocity())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "41x81 Picard with LU reuse: {tr:.4} s/step ({ir:.1} it/step; assembly {ar:.3} s, solves {lr:.3} s), \
         max |fresh − reused LU| = {diff_reuse:.3e} m/s"
    );
    let vmax = (0..picard.mesh().n_nodes())
        .map(|k| {
            let [u, v] = picard.node_velocity(k);
            u.hypot(v)
        })
        .fold(0.0, f64::max);
    let diff = picard
        .velocity()
        .iter()
        .zip(lin.velocity())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let dofs = picard.velocity().len();
    eprintln!(
        "41x81 ({dofs} dofs), {steps} steps of 1e-4 s: Picard {tp:.4} s/step ({ip:.1} it/step; assembly {ap:.3} s, LU {lp:.3} s), \
         linearised {tl:.4} s/step ({il:.1} it; assembly {al:.3} s, LU {ll:.3} s); max speed {vmax:.3e} m/s, \
         max |Picard − linearised| = {diff:.3e} m/s"
    );
    // Measured (release): LU 29 ms per factorisation of 6888 dofs, assembly
    // 1.7 ms; Picard needs 3 iterations per step, the linearised step 1.
    // Start-up under the disk's buoyancy-corrected weight: after 2 ms the speed
    // is ≈ (ρs−ρf) g t/ρs-like, measured 4.35e-3 m/s; bound it loosely, the
    // check is that the forcing reaches the flow with the right order.
    assert!(vmax > 1e-3 && vmax < 1e-2, "max speed {vmax:e}");
    // a = vⁿ instead of v^{n+1} changes the advection by O(Δt ∂v/∂t): the two
    // agree to 2.8e-4 of the speed (measured); bound 1e-3.
    assert!(diff < 1e-3 * vmax, "Picard − linearised {diff:e}");
    assert!(ip >= il);
    // Reusing the LU (defect correction to 1e-2 × the Picard tolerance 1e-6)
    // must not change the answer beyond that tolerance: measured 4e-11 m/s;
    // and it cut the step from 77 ms to 14 ms in release (not asserted: timing
    // on a shared machine).
    assert!(
        diff_reuse < 1e-6 * vmax,
        "reused LU differs by {diff_reuse:e}"
    );
    assert_eq!(ir, ip);
}

/// A constant force density G and its lumped nodal equivalent F_k = G ∫N_k dA
/// give the same discrete load (Σ_b M_ab = ∫N_a), so without SUPG the two
/// solutions agree to round-off; the nodal loads sum exactly to G·(area).
#[test]
fn nodal_loads_equal_lumped_body_force() {
    let (l, h, g) = (2e-3, 1e-3, 160.0);
    let mesh = NodeMesh::graded(
        l,
        h,
        8,
        10,
        Grading::Uniform,
        Grading::BothEnds { beta: 1.0 },
    )
    .unwrap();
    let walls = WallConditions {
        left: WallBc::ParallelFlow,
        right: WallBc::ParallelFlow,
        ..WallConditions::closed()
    };
    let mut num = numerics(1e6 * LIQUID.viscosity);
    num.supg = false;
    let mut density = FluidSolver::new(mesh.clone(), LIQUID, num, walls.clone()).unwrap();
    density.set_body_force_with(|_, _, _| [g, 0.0]);
    density.solve_steady().unwrap();
    let mut point = FluidSolver::new(mesh.clone(), LIQUID, num, walls).unwrap();
    let mut total = 0.0;
    for e in 0..mesh.n_elements() {
        let (_, _, hx, hy) = mesh.element_box(e);
        for k in mesh.element_nodes(e) {
            point.nodal_load[k][0] += g * 0.25 * hx * hy;
            total += g * 0.25 * hx * hy;
        }
    }
    point.solve_steady().unwrap();
    let diff = density
        .velocity()
        .iter()
        .zip(point.velocity())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let u_max = g * h * h / (8.0 * LIQUID.viscosity);
    eprintln!(
        "nodal loads vs body force: max difference / u_max = {:.3e}",
        diff / u_max
    );
    // Same discrete problem up to the summation order of the load; both
    // Picard runs stop at a relative change ≤ 1e-8, measured 2.5e-10.
    assert!(diff < 1e-8 * u_max, "difference {diff:e}");
    assert!((total - g * l * h).abs() < 1e-12 * g * l * h);
}

/// Graded node lines: exact end points, strictly increasing, the requested
/// clustering; element nodes counter-clockwise from the lower left.
#[test]
fn graded_mesh_lines_and_numbering() {
    let l = 0.02;
    for g in [
        Grading::Uniform,
        Grading::BothEnds { beta: 2.0 },
        Grading::Geometric { ratio: 1.1 },
        Grading::Geometric { ratio: 0.9 },
    ] {
        let x = g.lines(l, 20);
        assert_eq!(x.len(), 21);
        assert_eq!((x[0], x[20]), (0.0, l));
        assert!(x.windows(2).all(|w| w[1] > w[0]), "{g:?}");
    }
    // β = 2: wall element ≈ tanh-stretched, ≥ 3× finer than the centre one.
    let x = Grading::BothEnds { beta: 2.0 }.lines(l, 20);
    assert!((x[10] - x[9]) > 3.0 * (x[1] - x[0]));
    // Geometric ratio 1.1: consecutive sizes in that ratio to round-off.
    let x = Grading::Geometric { ratio: 1.1 }.lines(l, 20);
    assert!((((x[2] - x[1]) / (x[1] - x[0])) - 1.1).abs() < 1e-12);
    let mesh = NodeMesh::uniform(1.0, 2.0, 3, 2).unwrap();
    assert_eq!(mesh.n_nodes(), 12);
    assert_eq!(mesh.element_nodes(4), [5, 6, 10, 9]);
    assert_eq!(mesh.node_xy(10), [2.0 / 3.0, 2.0]);
}
