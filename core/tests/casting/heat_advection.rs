//! Heat advection of the casting energy equation (2.3) with prescribed (kinematic)
//! face fluxes: the upwind term against the 1D steady advection–diffusion solution,
//! its first-order convergence, the energy balance with advected heat, and the
//! maximum principle in a closed rotating flow.
use castfmu_core::casting::{CastingConfig, CastingSimulation, WallKind};
use castfmu_core::numerics::mesh::{FaceFluxes, Mesh};

/// A pure-liquid channel (all temperatures above the A356 liquidus, 885 K) of
/// `nx` cells, melt entering at the left wall at `t_in`, leaving at the right.
fn channel(nx: u32, t_in: f64, t_out: f64) -> CastingConfig {
    let mut cfg = CastingConfig::default();
    cfg.domain.width = 0.1;
    cfg.domain.height = 0.01;
    cfg.mesh.nx = Some(nx);
    cfg.mesh.ny = Some(1);
    cfg.initial.temperature = t_out;
    cfg.time.dt = Some(2.0);
    cfg.solver.tolerance = Some(1e-10);
    for (w, t) in [
        (&mut cfg.boundary.left, t_in),
        (&mut cfg.boundary.right, t_out),
    ] {
        w.kind = WallKind::Fixed;
        w.temperature = t;
        w.open = true;
    }
    cfg.boundary.bottom.kind = WallKind::Insulated;
    cfg.boundary.top.kind = WallKind::Insulated;
    cfg.boundary.top.open = false;
    cfg.probe.x = 0.05;
    cfg.probe.y = 0.005;
    cfg.window.x0 = 0.0;
    cfg.window.y0 = 0.0;
    cfg.window.width = 0.1;
    cfg.window.height = 0.01;
    cfg
}

/// Uniform flux `u dy` through every x-face (m²/s): divergence-free.
fn uniform_x_flow(mesh: &Mesh, u: f64) -> FaceFluxes {
    let mut f = FaceFluxes::zeros(mesh);
    for j in 0..mesh.ny {
        for i in 0..=mesh.nx {
            f.x[j * (mesh.nx + 1) + i] = u * mesh.dy[j];
        }
    }
    f
}

/// Largest |T − T_exact| / ΔT at the cell centres after reaching steady state.
fn channel_error(nx: u32, peclet: f64) -> (f64, f64) {
    let (t_in, t_out) = (1000.0, 960.0);
    let cfg = channel(nx, t_in, t_out);
    let alpha = cfg.alloy.k_l / (cfg.alloy.rho_l * cfg.alloy.c_l);
    let length = cfg.domain.width;
    let u = peclet * alpha / length;
    let mut sim = CastingSimulation::new(&cfg).expect("channel");
    let f = uniform_x_flow(sim.mesh(), u);
    sim.set_face_fluxes(Some(f)).expect("fluxes");
    // 20 diffusion times L²/α (357 s): steady to far below the discretisation error.
    sim.advance(20.0 * length * length / alpha).expect("run");
    let m = sim.mesh().clone();
    let t = sim.fields().temperature.to_vec();
    // u T' = α T'', T(0) = t_in, T(L) = t_out.
    let exact =
        |x: f64| t_in + (t_out - t_in) * ((peclet * x / length).exp() - 1.0) / (peclet.exp() - 1.0);
    let err = (0..m.nx)
        .map(|i| (t[i] - exact(m.xc[i])).abs() / (t_in - t_out))
        .fold(0.0, f64::max);
    (err, sim.totals().energy_balance_error)
}

#[test]
fn upwind_advection_matches_the_steady_channel_solution_at_first_order() {
    let peclet = 5.0;
    let e: Vec<(f64, f64)> = [50, 100, 200]
        .into_iter()
        .map(|n| channel_error(n, peclet))
        .collect();
    eprintln!("Pe {peclet}: errors {e:?}");
    // First-order upwind: numerical diffusion u Δx / 2, i.e. a relative diffusivity
    // error of Pe Δx / (2 L) = 1.25 % at 200 cells; the temperature error is of that
    // order. 1 % of ΔT bounds it with margin and would catch a sign or upwinding error
    // (central differencing or no advection gives > 10 %).
    assert!(e[2].0 < 0.01, "{e:?}");
    for w in e.windows(2) {
        let order = (w[0].0 / w[1].0).log2();
        // Observed order of a first-order scheme on halving Δx: 1 ± 0.3.
        assert!((0.7..1.3).contains(&order), "order {order}: {e:?}");
    }
    for (_, balance) in &e {
        // ΔH = Q_walls + Q_advected is exact by construction (round-off).
        assert!(balance.abs() < 1e-10, "{e:?}");
    }
}

/// A closed-box rotating flow from a stream function on the cell corners (zero on
/// the walls): every cell's net outflow is zero exactly.
fn rotating_flow(mesh: &Mesh, strength: f64) -> FaceFluxes {
    let (nx, ny) = (mesh.nx, mesh.ny);
    let (w, h) = (mesh.width(), mesh.height());
    let psi = |i: usize, j: usize| {
        if i == 0 || j == 0 || i == nx || j == ny {
            return 0.0; // exactly: sin(π) is not 0 in floating point
        }
        let (x, y) = (mesh.x_faces[i] / w, mesh.y_faces[j] / h);
        strength * (std::f64::consts::PI * x).sin() * (std::f64::consts::PI * y).sin()
    };
    let mut f = FaceFluxes::zeros(mesh);
    for j in 0..ny {
        for i in 0..=nx {
            f.x[j * (nx + 1) + i] = psi(i, j + 1) - psi(i, j);
        }
    }
    for j in 0..=ny {
        for i in 0..nx {
            f.y[j * nx + i] = -(psi(i + 1, j) - psi(i, j));
        }
    }
    f
}

#[test]
fn closed_rotating_flow_keeps_the_maximum_principle_and_the_energy() {
    let mut cfg = CastingConfig::default();
    cfg.domain.width = 0.05;
    cfg.domain.height = 0.05;
    cfg.mesh.nx = Some(24);
    cfg.mesh.ny = Some(24);
    cfg.time.dt = Some(0.5);
    for w in [
        &mut cfg.boundary.left,
        &mut cfg.boundary.right,
        &mut cfg.boundary.bottom,
        &mut cfg.boundary.top,
    ] {
        w.kind = WallKind::Insulated;
        w.open = false;
    }
    cfg.initial.temperature = 960.0;
    cfg.probe.x = 0.025;
    cfg.probe.y = 0.025;
    cfg.window.x0 = 0.0;
    cfg.window.y0 = 0.0;
    cfg.window.width = 0.05;
    cfg.window.height = 0.05;
    let sim0 = CastingSimulation::new(&cfg).expect("box");
    // A strong vortex: 5e-4 m²/s peak stream function ⇒ cell Courant numbers ≫ 1 at
    // dt = 0.5 s and cell Péclet numbers ~10³ (the implicit upwind must stay monotone).
    let f = rotating_flow(sim0.mesh(), 5e-4);

    // Uniform temperature stays uniform exactly under a divergence-free flow.
    let mut uniform = sim0.clone();
    uniform.set_face_fluxes(Some(f.clone())).expect("fluxes");
    uniform.advance(20.0).expect("uniform");
    let t = uniform.fields().temperature;
    let spread = t.iter().fold(0.0f64, |a, &v| a.max((v - 960.0).abs()));
    // No source in a closed insulated box: round-off of the Newton tolerance only.
    assert!(spread < 1e-8, "spread {spread}");

    // A hot left half and a cold right half (both liquid): no new extrema.
    let mut stirred = CastingConfig { ..cfg.clone() };
    stirred.initial.temperature = 960.0;
    let mut sim = CastingSimulation::new(&stirred).expect("box");
    sim.set_face_fluxes(Some(f)).expect("fluxes");
    sim.set_temperature_with(|x, _| if x < 0.025 { 1000.0 } else { 920.0 })
        .expect("initial field");
    let h0 = sim.totals().enthalpy;
    sim.advance(30.0).expect("stir");
    let t = sim.fields().temperature;
    let (lo, hi) = t
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    // Monotone scheme: the field stays within the initial [920, 1000] K up to the
    // Newton tolerance.
    assert!(lo > 920.0 - 1e-6 && hi < 1000.0 + 1e-6, "[{lo}, {hi}]");
    assert!(hi - lo < 79.0, "the vortex must mix: [{lo}, {hi}]");
    let totals = sim.totals();
    // Closed insulated box: the enthalpy is conserved to round-off.
    assert!(((totals.enthalpy - h0) / h0).abs() < 1e-13, "{totals:?}");
}

#[test]
fn fluxes_through_a_closed_wall_are_refused() {
    let cfg = channel(10, 1000.0, 960.0);
    let mut closed = cfg.clone();
    closed.boundary.left.open = false;
    let mut sim = CastingSimulation::new(&closed).expect("channel");
    let f = uniform_x_flow(sim.mesh(), 1e-3);
    let err = sim.set_face_fluxes(Some(f)).expect_err("closed wall");
    let msg = err.to_string();
    assert!(
        msg.contains("boundary.left.open") && msg.contains("not open"),
        "{msg}"
    );
    let mut sim = CastingSimulation::new(&cfg).expect("channel");
    sim.set_face_fluxes(Some(uniform_x_flow(sim.mesh(), 1e-3)))
        .expect("open walls");
    // The velocity outputs are the face fluxes per face length (exact for a uniform flow).
    let p = sim.probe();
    assert!(
        (p.velocity[0] - 1e-3).abs() < 1e-15 && p.velocity[1] == 0.0,
        "{p:?}"
    );
    assert!((sim.max_speed() - 1e-3).abs() < 1e-15);
    assert!(sim
        .window_velocity()
        .iter()
        .all(|v| (v[0] - 1e-3).abs() < 1e-15));
    let mut f = uniform_x_flow(sim.mesh(), 1e-3);
    f.x[3] = f64::NAN;
    let msg = sim.set_face_fluxes(Some(f)).expect_err("NaN").to_string();
    assert!(msg.contains("not finite"), "{msg}");
}
