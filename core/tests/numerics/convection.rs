//! Verification of the energy equation on the fluid mesh and of thermal
//! convection (PHYSICS.md part B (3.4) with Boussinesq buoyancy; part A
//! "Verification references": a natural-convection benchmark): exact
//! conduction with every wall condition, the 1D steady advection–diffusion
//! profile with SUPG, the discrete energy balance of a transient step, the
//! de Vahl Davis (1983) differentially heated cavity, and the typed errors.

use castfmu_core::flow::convection::{
    Buoyancy, ConvectionError, CouplingNumerics, NaturalConvection,
};
use castfmu_core::flow::heat::{
    HeatError, HeatNumerics, HeatSolver, ThermalBc, ThermalProperties, ThermalWalls,
};
use castfmu_core::flow::{FluidNumerics, FluidProperties, FluidSolver, Wall, WallConditions};
use castfmu_core::numerics::node_mesh::{Grading, NodeMesh};
use castfmu_core::verification::cavity::{
    build_cavity, measure, reference_for, solve_cavity, CavityResult, CavitySetup,
};

/// Liquid-metal-like properties (PHYSICS.md part B thermal defaults, κ = 20
/// W/(m K), c = 180 J/(kg K), ρ = 8800 kg/m³).
const METAL: ThermalProperties = ThermalProperties {
    density: 8800.0,
    specific_heat: 180.0,
    conductivity: 20.0,
};

fn graded_mesh(lx: f64, ly: f64, nx: usize, ny: usize) -> NodeMesh {
    NodeMesh::graded(
        lx,
        ly,
        nx,
        ny,
        Grading::BothEnds { beta: 1.3 },
        Grading::Geometric { ratio: 1.08 },
    )
    .unwrap()
}

fn max_nodal_error(heat: &HeatSolver, exact: impl Fn(f64, f64) -> f64) -> f64 {
    (0..heat.mesh().n_nodes())
        .map(|k| {
            let [x, y] = heat.mesh().node_xy(k);
            (heat.temperature()[k] - exact(x, y)).abs()
        })
        .fold(0.0, f64::max)
}

/// Steady conduction between a hot and a cold wall with insulated sides on a
/// graded mesh: T linear in x, which Q4 reproduces exactly; the consistent wall
/// flows are ±κ ΔT H / L.
#[test]
fn conduction_between_walls_is_exact() {
    let (l, h) = (0.02, 0.01);
    let walls = ThermalWalls {
        left: ThermalBc::Temperature(600.0),
        right: ThermalBc::Temperature(550.0),
        ..ThermalWalls::insulated()
    };
    let mesh = graded_mesh(l, h, 17, 9);
    let n = mesh.n_nodes();
    let mut heat = HeatSolver::new(mesh, METAL, HeatNumerics::default(), walls, 560.0).unwrap();
    heat.solve_steady(&vec![0.0; 2 * n]).unwrap();
    let err = max_nodal_error(&heat, |x, _| 600.0 - 50.0 * x / l);
    let q = METAL.conductivity * 50.0 * h / l;
    let (ql, qr) = (
        heat.wall_heat_flow(Wall::Left),
        heat.wall_heat_flow(Wall::Right),
    );
    eprintln!("conduction: max nodal error {err:.2e} K, Q_left {ql:.12} W/m, Q_right {qr:.12} W/m, exact {q}");
    // The linear field is in the Q4 space and satisfies every element equation:
    // only the LU round-off of a system with entries ~κ remains (1e-11 of 600 K).
    assert!(err < 1e-9, "nodal error {err:e} K");
    assert!((ql - q).abs() < 1e-9 * q, "hot wall {ql} W/m, exact {q}");
    assert!(
        (qr + q).abs() < 1e-9 * q,
        "cold wall {qr} W/m, exact {}",
        -q
    );
}

/// Linear T = a + b x + c y with nodal wall temperatures on the left/right walls
/// (the form the far-field data of Casting.fmu will arrive in) and the matching
/// fluxes q_in = ±κ c on top/bottom; then a convective wall h (T∞ − T) in
/// series with conduction, T linear again with q = (T∞ − T_R)/(1/h + L/κ).
#[test]
fn nodal_flux_and_convective_walls_are_exact() {
    let (l, h) = (0.01, 0.015);
    let (a, b, c) = (550.0, 2000.0, -1500.0);
    let t = |x: f64, y: f64| a + b * x + c * y;
    let mesh = graded_mesh(l, h, 10, 12);
    let n = mesh.n_nodes();
    let ys = mesh.ys().to_vec();
    let walls = ThermalWalls {
        left: ThermalBc::NodalTemperature(ys.iter().map(|&y| t(0.0, y)).collect()),
        right: ThermalBc::NodalTemperature(ys.iter().map(|&y| t(l, y)).collect()),
        top: ThermalBc::HeatFlux(METAL.conductivity * c),
        bottom: ThermalBc::HeatFlux(-METAL.conductivity * c),
    };
    let mut heat =
        HeatSolver::new(mesh.clone(), METAL, HeatNumerics::default(), walls, 500.0).unwrap();
    heat.solve_steady(&vec![0.0; 2 * n]).unwrap();
    let err = max_nodal_error(&heat, t);
    // Energy balance: the four wall flows sum to zero in a steady state.
    let total: f64 = Wall::ALL.iter().map(|&w| heat.wall_heat_flow(w)).sum();
    eprintln!("nodal + flux walls: max nodal error {err:.2e} K, sum of wall flows {total:.2e} W/m");
    assert!(err < 1e-9, "nodal error {err:e} K");
    assert!(
        total.abs() < 1e-9 * METAL.conductivity * b * h,
        "imbalance {total}"
    );

    let (hc, ambient, tr) = (5000.0, 700.0, 550.0);
    let walls = ThermalWalls {
        left: ThermalBc::Convective { h: hc, ambient },
        right: ThermalBc::Temperature(tr),
        ..ThermalWalls::insulated()
    };
    let mut heat = HeatSolver::new(mesh, METAL, HeatNumerics::default(), walls, 600.0).unwrap();
    heat.solve_steady(&vec![0.0; 2 * n]).unwrap();
    let q = (ambient - tr) / (1.0 / hc + l / METAL.conductivity);
    let err = max_nodal_error(&heat, |x, _| tr + q * (l - x) / METAL.conductivity);
    let (ql, qr) = (
        heat.wall_heat_flow(Wall::Left),
        heat.wall_heat_flow(Wall::Right),
    );
    eprintln!("convective wall: max nodal error {err:.2e} K, Q_left {ql:.9} W/m, Q_right {qr:.9}, exact ±{}", q * h);
    assert!(err < 1e-9, "nodal error {err:e} K");
    assert!((ql - q * h).abs() < 1e-9 * q * h, "convective flow {ql}");
    assert!((qr + q * h).abs() < 1e-9 * q * h, "fixed-wall flow {qr}");
}

/// 1D steady advection–diffusion, uniform u along x, T(0) = 0, T(L) = 1:
/// T = (e^{Pe x/L} − 1)/(e^{Pe} − 1), Pe = uL/α. With the Brooks–Hughes
/// ξ = coth Pe_h − 1/Pe_h the SUPG solution with linear elements is nodally
/// exact on a uniform mesh at any element Péclet number (the optimal-upwind
/// result); the y direction of the Q4 mesh adds nothing for a y-independent
/// field. Returns (max nodal error, min T) for the given flags and mesh.
fn advection_diffusion(pe: f64, nx: usize, supg: bool, grading: Grading) -> (f64, f64) {
    let (l, h) = (0.1, 0.02);
    let alpha = METAL.diffusivity();
    let u = pe * alpha / l;
    let mesh = NodeMesh::graded(l, h, nx, 3, grading, Grading::Uniform).unwrap();
    let n = mesh.n_nodes();
    let walls = ThermalWalls {
        left: ThermalBc::Temperature(0.0),
        right: ThermalBc::Temperature(1.0),
        ..ThermalWalls::insulated()
    };
    let mut heat = HeatSolver::new(mesh, METAL, HeatNumerics { supg }, walls, 0.5).unwrap();
    let velocity: Vec<f64> = (0..n).flat_map(|_| [u, 0.0]).collect();
    heat.solve_steady(&velocity).unwrap();
    let exact = |x: f64| ((pe * x / l).exp() - 1.0) / (pe.exp() - 1.0);
    let err = max_nodal_error(&heat, |x, _| exact(x));
    let min = heat
        .temperature()
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    (err, min)
}

#[test]
fn advection_diffusion_profile_with_supg() {
    // Pe = 50 on 20 elements: element Péclet u h/(2α) = 1.25.
    let (err, min) = advection_diffusion(50.0, 20, true, Grading::Uniform);
    let (err_g, min_g) = advection_diffusion(50.0, 20, false, Grading::Uniform);
    // Graded towards the outflow layer (element Péclet 0.2 … 3): τ is set per
    // element from its own length, which keeps the 1D nodal exactness.
    let (err_s, min_s) = advection_diffusion(50.0, 16, true, Grading::Geometric { ratio: 0.85 });
    let (err_h, _) = advection_diffusion(400.0, 10, true, Grading::Uniform);
    eprintln!(
        "advection-diffusion Pe 50: SUPG uniform 20 max error {err:.2e} (min T {min:.2e}); \
         Galerkin {err_g:.3e} (min T {min_g:.3e}); SUPG graded 16 {err_s:.2e} (min T {min_s:.1e}); \
         Pe 400 on 10 elements (element Pe 20) {err_h:.2e}"
    );
    // Nodally exact up to round-off of the e^{Pe}-sized ratios: 1e-10.
    assert!(err < 1e-10, "SUPG uniform error {err:e}");
    assert!(err_s < 1e-10, "SUPG graded error {err_s:e}");
    assert!(err_h < 1e-10, "SUPG element Pe 20 error {err_h:e}");
    // Plain Galerkin at element Péclet > 1 oscillates: T dips below the
    // inflow value 0 (the bound the exact profile never leaves), error ~ 20 %.
    assert!(min_g < -1e-2 && err_g > 1e-1, "Galerkin {err_g} {min_g}");
    assert!(
        min >= -1e-12 && min_s >= -1e-12,
        "SUPG undershoot {min} {min_s}"
    );
}

/// Backward Euler conserves heat discretely: the shape functions sum to one, so
/// (H^{n+1} − Hⁿ)/Δt = Σ wall flows + ∫ s dA exactly, with the wall flows of
/// the fixed walls from the FE residual (the consistent flux) and a convective
/// wall from its boundary integral.
#[test]
fn transient_step_balances_heat() {
    let (l, h) = (0.01, 0.01);
    let mesh = graded_mesh(l, h, 12, 12);
    let n = mesh.n_nodes();
    let walls = ThermalWalls {
        left: ThermalBc::Temperature(600.0),
        right: ThermalBc::Convective {
            h: 2e4,
            ambient: 500.0,
        },
        ..ThermalWalls::insulated()
    };
    let mut heat = HeatSolver::new(mesh, METAL, HeatNumerics::default(), walls, 550.0).unwrap();
    let s = 5e7;
    heat.source = vec![s; n];
    let dt = 0.05;
    let mut worst = 0.0f64;
    for _ in 0..10 {
        let before = heat.heat_content();
        heat.step(dt, &vec![0.0; 2 * n]).unwrap();
        let gained = (heat.heat_content() - before) / dt;
        let supplied =
            heat.wall_heat_flow(Wall::Left) + heat.wall_heat_flow(Wall::Right) + s * l * h;
        worst = worst.max((gained - supplied).abs() / supplied.abs().max(gained.abs()));
    }
    eprintln!("transient balance: worst relative imbalance {worst:.2e} over 10 steps");
    // The convective flow is the edge integral h(T∞ − T̄_edge) with the
    // trapezoidal mean, equal to the consistent ∫N_a h(T∞ − T) summed over the
    // wall (Σ_a N_a = 1): exact to round-off.
    assert!(worst < 1e-9, "imbalance {worst:e}");
}

fn cavity_check(r: &CavityResult, tol_nu: f64, tol_u: f64, tol_v: f64) {
    let re = reference_for(r.setup.rayleigh).unwrap();
    let rel = |a: f64, b: f64| (a - b) / b;
    eprintln!(
        "cavity Ra {:.0e} {}² β {}: Nu {:.4} ({}, {:+.2} %), u_max {:.3} at y {:.3} ({} at {}, {:+.2} %), \
         v_max {:.3} at x {:.4} ({} at {}, {:+.2} %), {} iterations, {:.2} s",
        r.setup.rayleigh,
        r.setup.elements,
        r.setup.grading,
        r.nusselt_hot,
        re.nusselt,
        100.0 * rel(r.nusselt_hot, re.nusselt),
        r.u_max,
        r.y_u_max,
        re.u_max,
        re.y_u_max,
        100.0 * rel(r.u_max, re.u_max),
        r.v_max,
        r.x_v_max,
        re.v_max,
        re.x_v_max,
        100.0 * rel(r.v_max, re.v_max),
        r.iterations,
        r.seconds
    );
    assert!(
        rel(r.nusselt_hot, re.nusselt).abs() < tol_nu,
        "Nu {}",
        r.nusselt_hot
    );
    assert!(rel(r.u_max, re.u_max).abs() < tol_u, "u_max {}", r.u_max);
    assert!(rel(r.v_max, re.v_max).abs() < tol_v, "v_max {}", r.v_max);
    // Positions to within the 3 digits of the reference plus the spacing-
    // limited parabola refinement: 0.01 L.
    assert!(
        (r.y_u_max - re.y_u_max).abs() < 0.01,
        "y(u_max) {}",
        r.y_u_max
    );
    assert!(
        (r.x_v_max - re.x_v_max).abs() < 0.01,
        "x(v_max) {}",
        r.x_v_max
    );
    // Steady state: what enters at the hot wall leaves at the cold wall (the
    // consistent fluxes of the final steady heat solve balance to its
    // LU round-off; 1e-5 leaves room).
    assert!(
        (r.nusselt_hot - r.nusselt_cold).abs() < 1e-5 * r.nusselt_hot,
        "hot {} cold {}",
        r.nusselt_hot,
        r.nusselt_cold
    );
}

/// Ra = 1e3 on 32² (tanh β = 1): measured Nu −0.07 %, u_max +0.16 %, v_max +0.23 %
/// (20² uniform: −0.19/+0.49/+0.43 %, the O(h²) trend). Tolerance 0.5 %: the
/// Q4 error at this mesh with a margin, above de Vahl Davis's 0.1 % accuracy.
#[test]
fn de_vahl_davis_ra1e3() {
    let r = solve_cavity(&CavitySetup::new(1e3, 32, 1.0)).unwrap();
    cavity_check(&r, 0.005, 0.005, 0.005);
}

/// Ra = 1e4 on 40² (β = 1): measured Nu −0.25 %, u_max −0.12 %, v_max −0.15 %.
/// Tolerance 0.6 %.
#[test]
fn de_vahl_davis_ra1e4() {
    let r = solve_cavity(&CavitySetup::new(1e4, 40, 1.0)).unwrap();
    cavity_check(&r, 0.006, 0.006, 0.006);
}

/// Ra = 1e5 on a modest 40² (β = 1.5): measured Nu −0.66 %, u_max −1.4 %,
/// v_max −0.83 % (the finer presets of `castfmu bench cavity` reach < 1 %).
/// Tolerance 2 %: thinner boundary layers (δ ~ Ra^−1/4 L) on few elements.
#[test]
fn de_vahl_davis_ra1e5_modest_mesh() {
    let r = solve_cavity(&CavitySetup::new(1e5, 40, 1.5)).unwrap();
    cavity_check(&r, 0.02, 0.02, 0.02);
}

/// The staggered transient step from rest reaches the steady solution: Ra =
/// 1e3 on 20², t = 1.5 L²/α in steps of 0.01 L²/α; the slowest decay of the
/// start-up is diffusive (rate ≈ 2π²α/L² ≈ 20/s), so after 1.5 s the distance
/// to the steady Nusselt number is far below 1e-4.
#[test]
fn transient_cavity_reaches_steady_state() {
    let setup = CavitySetup::new(1e3, 20, 0.0);
    let steady = solve_cavity(&setup).unwrap();
    let mut model = build_cavity(&setup).unwrap();
    let dt = 0.01;
    for _ in 0..150 {
        model.step(dt).unwrap();
    }
    let r = measure(&model, setup, 150, 0.0);
    let d_nu = (r.nusselt_hot - steady.nusselt_hot).abs() / steady.nusselt_hot;
    let d_u = (r.u_max - steady.u_max).abs() / steady.u_max;
    eprintln!(
        "transient cavity at t = 1.5: Nu {:.6} vs steady {:.6} ({d_nu:.1e}), u_max {:.5} vs {:.5} ({d_u:.1e}), t_fluid {}",
        r.nusselt_hot, steady.nusselt_hot, r.u_max, steady.u_max, model.fluid.time()
    );
    assert!(
        d_nu < 1e-4 && d_u < 1e-4,
        "not at steady state: {d_nu:e} {d_u:e}"
    );
    assert!((model.fluid.time() - 1.5).abs() < 1e-9 && (model.heat.time() - 1.5).abs() < 1e-9);
}

#[test]
fn errors_are_typed() {
    let mesh = NodeMesh::uniform(1.0, 1.0, 4, 4).unwrap();
    let n = mesh.n_nodes();
    let bad = ThermalProperties {
        conductivity: -1.0,
        ..METAL
    };
    let e = HeatSolver::new(
        mesh.clone(),
        bad,
        HeatNumerics::default(),
        ThermalWalls::insulated(),
        300.0,
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            HeatError::InvalidParameter {
                name: "conductivity",
                ..
            }
        ),
        "{e}"
    );
    let walls = ThermalWalls {
        left: ThermalBc::NodalTemperature(vec![300.0; 3]),
        ..ThermalWalls::insulated()
    };
    let e =
        HeatSolver::new(mesh.clone(), METAL, HeatNumerics::default(), walls, 300.0).unwrap_err();
    assert!(
        matches!(
            e,
            HeatError::Boundary {
                wall: Wall::Left,
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains("3 nodal temperatures for 5 wall nodes"),
        "{e}"
    );
    let walls = ThermalWalls {
        top: ThermalBc::Convective {
            h: -2.0,
            ambient: 300.0,
        },
        ..ThermalWalls::insulated()
    };
    let e =
        HeatSolver::new(mesh.clone(), METAL, HeatNumerics::default(), walls, 300.0).unwrap_err();
    assert!(
        matches!(
            e,
            HeatError::Boundary {
                wall: Wall::Top,
                ..
            }
        ),
        "{e}"
    );

    let mut heat = HeatSolver::new(
        mesh.clone(),
        METAL,
        HeatNumerics::default(),
        ThermalWalls::insulated(),
        300.0,
    )
    .unwrap();
    let e = heat.solve_steady(&vec![0.0; 2 * n]).unwrap_err();
    assert!(matches!(e, HeatError::SingularMatrix { .. }), "{e}");
    let e = heat.step(0.1, &[0.0; 3]).unwrap_err();
    assert!(
        matches!(
            e,
            HeatError::Size {
                got: 3,
                expected: 50,
                ..
            }
        ),
        "{e}"
    );
    let e = heat.step(-0.1, &vec![0.0; 2 * n]).unwrap_err();
    assert!(
        matches!(e, HeatError::InvalidParameter { name: "dt", .. }),
        "{e}"
    );
    heat.source[7] = f64::NAN;
    let e = heat.step(0.1, &vec![0.0; 2 * n]).unwrap_err();
    assert!(
        matches!(
            e,
            HeatError::NonFinite {
                what: "source",
                node: 7,
                ..
            }
        ),
        "{e}"
    );
    heat.source[7] = 0.0;
    // A failed wall change leaves the old one.
    let e = heat
        .set_wall(Wall::Right, ThermalBc::Temperature(f64::INFINITY))
        .unwrap_err();
    assert!(
        matches!(
            e,
            HeatError::Boundary {
                wall: Wall::Right,
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(heat.walls().right, ThermalBc::Insulated);
    heat.step(0.1, &vec![0.0; 2 * n]).unwrap();
    assert!(heat.temperature().iter().all(|&t| (t - 300.0).abs() < 1e-9));

    let props = FluidProperties {
        density: 1.0,
        viscosity: 1.0,
    };
    let other = NodeMesh::uniform(1.0, 1.0, 5, 4).unwrap();
    let fluid = FluidSolver::new(
        other,
        props,
        FluidNumerics::for_flow(props, 1.0, 1.0),
        WallConditions::closed(),
    )
    .unwrap();
    let b = Buoyancy {
        expansion: 1e-4,
        reference_temperature: 300.0,
        gravity: [0.0, -9.81],
    };
    let e = NaturalConvection::new(fluid, heat, b, CouplingNumerics::default()).unwrap_err();
    assert!(
        matches!(
            e,
            ConvectionError::MeshMismatch {
                fluid: 30,
                heat: 25
            }
        ),
        "{e}"
    );
    let fluid = FluidSolver::new(
        mesh.clone(),
        props,
        FluidNumerics::for_flow(props, 1.0, 1.0),
        WallConditions::closed(),
    )
    .unwrap();
    let heat = HeatSolver::new(
        mesh,
        METAL,
        HeatNumerics::default(),
        ThermalWalls::insulated(),
        300.0,
    )
    .unwrap();
    let numerics = CouplingNumerics {
        relaxation: 1.5,
        ..CouplingNumerics::default()
    };
    let e = NaturalConvection::new(fluid, heat, b, numerics).unwrap_err();
    assert!(
        matches!(
            e,
            ConvectionError::InvalidParameter {
                name: "relaxation",
                ..
            }
        ),
        "{e}"
    );
    let e = build_cavity(&CavitySetup::new(1e3, 7, 0.0)).unwrap_err();
    assert!(
        matches!(
            e,
            ConvectionError::InvalidParameter {
                name: "elements",
                ..
            }
        ),
        "{e}"
    );
}

/// Mesh study by hand: `CASES=1e6:96:2.0,1e5:64:1.5 cargo test --release -p
/// castfmu-core --test convection cavity_probe -- --ignored --nocapture`
/// (Ra:elements:tanh β per case); the tabled study is `castfmu bench cavity`.
#[test]
#[ignore]
fn cavity_probe() {
    let list: Vec<(f64, usize, f64)> = std::env::var("CASES")
        .ok()
        .map(|s| {
            s.split(',')
                .map(|c| {
                    let p: Vec<&str> = c.split(':').collect();
                    (
                        p[0].parse().unwrap(),
                        p[1].parse().unwrap(),
                        p[2].parse().unwrap(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    for (ra, n, beta) in list {
        let r = match solve_cavity(&CavitySetup::new(ra, n, beta)) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("Ra {ra:e}: {e}");
                continue;
            }
        };
        let re = reference_for(ra).unwrap();
        eprintln!(
            "Ra {ra:e} n {n} beta {beta}: Nu {:.4} ({:.4}) cold {:.4}, u {:.3} @ {:.3} ({:.3}), v {:.3} @ {:.4} ({:.3}), {} it, {:.2} s",
            r.nusselt_hot, re.nusselt, r.nusselt_cold, r.u_max, r.y_u_max, re.u_max, r.v_max, r.x_v_max, re.v_max, r.iterations, r.seconds
        );
    }
}
