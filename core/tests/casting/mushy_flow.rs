//! Mushy-zone flow (PHYSICS.md (2.1)–(2.2)): Darcy's law, the Brinkman boundary layer,
//! exact shrinkage feeding through an open top, the solid box and bad input.

use castfmu_core::casting::mushy_flow::{
    permeability, FlowWall, FlowWalls, MushyFlow, MushyFlowError, MushyInputs, MushyNumerics,
    MushyProperties,
};
use castfmu_core::numerics::mesh::Mesh;
use castfmu_core::numerics::node_mesh::Grading;

/// A casting mesh with the given face lines (m).
fn mesh_from_faces(x_faces: Vec<f64>, y_faces: Vec<f64>) -> Mesh {
    let centres = |f: &[f64]| f.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let sizes = |f: &[f64]| f.windows(2).map(|w| w[1] - w[0]).collect();
    Mesh {
        nx: x_faces.len() - 1,
        ny: y_faces.len() - 1,
        xc: centres(&x_faces),
        yc: centres(&y_faces),
        dx: sizes(&x_faces),
        dy: sizes(&y_faces),
        x_faces,
        y_faces,
    }
}

/// Buoyancy force density (N/m³, along +y) of a uniform ΔT above T_ref: ρl g β_T ΔT.
fn thermal_force(p: &MushyProperties, dt_above: f64) -> f64 {
    p.liquid_density * p.gravity * p.thermal_expansion * dt_above
}

fn flow(mesh: Mesh, props: MushyProperties, walls: FlowWalls) -> MushyFlow {
    let numerics = MushyNumerics::for_flow(&props, 0.01, mesh.width().max(mesh.height()));
    MushyFlow::new(mesh, props, numerics, walls).expect("flow")
}

/// Test 1: Darcy's law: a uniform porous medium (uniform g_l, λ2) under a uniform buoyancy
/// force f, with slip sides and open top and bottom (no wall to make a boundary
/// layer): the steady solution is u = K f/μ everywhere.
#[test]
fn darcy_law_in_a_uniform_medium() {
    for g in [0.3, 0.7] {
        let mesh = Mesh::new(0.01, 0.02, 6, 10, 1.0, 2.0);
        let props = MushyProperties {
            arm_spacing: 300e-6,
            ..MushyProperties::default()
        };
        let walls = FlowWalls {
            bottom: FlowWall::Open,
            top: FlowWall::Open,
            left: FlowWall::Slip,
            right: FlowWall::Slip,
        };
        let mut f = flow(mesh.clone(), props.clone(), walls);
        let n = mesh.len();
        let gl = vec![g; n];
        let temperature = vec![props.reference_temperature + 10.0; n];
        let inputs = MushyInputs {
            liquid_fraction: &gl,
            liquid_fraction_old: &gl,
            temperature: &temperature,
            liquid_concentration: None,
        };
        // Backward Euler relaxes to steady state by ρl/(g Δt)/(μ/K) ≈ 1e-8 per step at
        // Δt = 1000 s: three steps are steady to round-off.
        for _ in 0..3 {
            f.step(1000.0, &inputs).expect("step");
        }
        let k = permeability(g, props.arm_spacing);
        let darcy = k * thermal_force(&props, 10.0) / props.viscosity;
        for (node, u) in f.nodal_velocity().iter().enumerate() {
            // Solver tolerance: the LU of the penalty system keeps ~1e-10 of u.
            assert!(
                (u[1] - darcy).abs() < 1e-9 * darcy,
                "g = {g}, node {node}: u_y = {} vs K f/mu = {darcy}",
                u[1]
            );
            assert!(u[0].abs() < 1e-9 * darcy, "node {node}: u_x = {}", u[0]);
        }
        for (c, u) in f.cell_velocity().iter().enumerate() {
            assert!((u[1] - darcy).abs() < 1e-9 * darcy, "cell {c}: {}", u[1]);
        }
        let report = f.last_report().expect("report");
        // A uniform flow is divergence free: the projection has nothing to correct.
        assert!(report.projection_correction < 1e-9, "{report:?}");
        // Open top and bottom, no dynamic pressure: ambient + metallostatic (the
        // dynamic part is λ times a round-off divergence, < 1e-6 Pa).
        for j in 0..mesh.ny {
            let expected =
                props.ambient_pressure + props.liquid_density * props.gravity * (0.02 - mesh.yc[j]);
            let p = f.pressure()[j * mesh.nx];
            assert!((p - expected).abs() < 1e-6, "row {j}: {p} vs {expected}");
        }
        println!(
            "Darcy g = {g}: u = {darcy:.6e} m/s, K = {k:.4e} m2, max rel error {:.2e}",
            f.nodal_velocity()
                .iter()
                .map(|u| (u[1] - darcy).abs() / darcy)
                .fold(0.0, f64::max)
        );
    }
}

/// Test 2: Brinkman boundary layer: the same medium in a channel x ∈ [0, W] with no-slip
/// walls, flow along y driven by f. In the superficial form the coefficient on ∇²u is
/// μ/g_l ((2.2) × ρl/g_l; μ in (2.2) × ρl, where the drag is μ g_l u/K), so
///   (μ/g_l) u'' − (μ/K) u + f = 0,  u(0) = u(W) = 0
/// ⇒ u(x) = (K f/μ) (1 − cosh((x − W/2)/δ) / cosh(W/(2δ))),  δ = √(K/g_l).
/// The ends are fully developed in/outflows ([`FlowWall::Parallel`]: tangential
/// velocity zero, normal traction zero), so the exact solution is y-independent; it is
/// compared on the mid-height node row. (Stress-free ends would force a shear-free
/// exit and perturb the profile over the whole channel; on the open rows themselves
/// the SUPG weight, which omits the viscous second derivatives of the residual,
/// leaves a 1e-3 error that does not cancel against a neighbouring element row.)
#[test]
fn brinkman_boundary_layer() {
    let g: f64 = 0.3;
    let w = 2e-3;
    let delta = w / 20.0;
    let k = g * delta * delta;
    // Invert Kozeny–Carman for λ2 giving this K.
    let lambda2 = (k * 180.0 * (1.0 - g) * (1.0 - g) / (g * g * g)).sqrt();
    assert!((permeability(g, lambda2) - k).abs() < 1e-12 * k);
    let props = MushyProperties {
        arm_spacing: lambda2,
        ..MushyProperties::default()
    };
    let force = thermal_force(&props, 10.0);
    let darcy = k * force / props.viscosity;
    let exact =
        |x: f64| darcy * (1.0 - ((x - 0.5 * w) / delta).cosh() / (w / (2.0 * delta)).cosh());
    let walls = FlowWalls {
        bottom: FlowWall::Parallel,
        top: FlowWall::Parallel,
        left: FlowWall::NoSlip,
        right: FlowWall::NoSlip,
    };
    let height = w;
    let mut errors = Vec::new();
    let sizes = [16usize, 32, 64, 128];
    for &nx in &sizes {
        // tanh clustering: the wall element is 0.24 δ at nx = 16, 0.024 δ at 128.
        let xf = Grading::BothEnds { beta: 2.0 }.lines(w, nx);
        let yf = Grading::Uniform.lines(height, 2);
        let mesh = mesh_from_faces(xf, yf);
        let mut f = flow(mesh.clone(), props.clone(), walls.clone());
        let n = mesh.len();
        let gl = vec![g; n];
        let temperature = vec![props.reference_temperature + 10.0; n];
        let inputs = MushyInputs {
            liquid_fraction: &gl,
            liquid_fraction_old: &gl,
            temperature: &temperature,
            liquid_concentration: None,
        };
        // Steady: ρl/(g Δt) / (μ/K) = 2e-4 per step at Δt = 100 s; 5 steps ≈ 1e-18.
        for _ in 0..5 {
            f.step(100.0, &inputs).expect("step");
        }
        let jm = 1; // mid-height node row
        let err = (0..=nx)
            .map(|i| {
                let u = f.nodal_velocity()[jm * (nx + 1) + i][1];
                (u - exact(mesh.x_faces[i])).abs()
            })
            .fold(0.0, f64::max)
            / darcy;
        println!("Brinkman nx = {nx:3}: max nodal error / (K f/mu) = {err:.3e}");
        errors.push(err);
    }
    for k in 1..errors.len() {
        let order = (errors[k - 1] / errors[k]).log2();
        println!(
            "  observed order {} -> {}: {order:.2}",
            sizes[k - 1],
            sizes[k]
        );
    }
    for k in 1..errors.len() {
        let order = (errors[k - 1] / errors[k]).log2();
        // Q4 is second order in the nodal values (measured 2.00, 2.00, 2.01).
        assert!(order > 1.9, "observed order {order} at nx = {}", sizes[k]);
    }
    // Finest mesh (measured 1.39e-4 of the Darcy speed): second order from 8.9e-3 at
    // nx = 16 predicts 1.4e-4.
    assert!(errors[3] < 2e-4, "finest error {}", errors[3]);
}

/// The liquid fraction of a mushy band of width `w` whose lower edge (the solidus
/// front) is at `s`, at height y.
fn front(y: f64, s: f64, w: f64) -> f64 {
    ((y - s) / w).clamp(0.0, 1.0)
}

/// Test 3: Shrinkage feeding: a mushy band rising from the chill (no-slip bottom and sides,
/// open top). (2.1) integrated over the casting: the volume entering through the top
/// equals β × the solidified volume. With the projection, every cell's net outflow is
/// β V Δg_l/Δt to round-off, so the totals agree to round-off.
#[test]
fn shrinkage_feeding_through_the_open_top() {
    let mesh = Mesh::new(0.01, 0.04, 8, 32, 1.0, 1.0);
    let props = MushyProperties::default();
    let beta = props.shrinkage();
    let mut f = flow(mesh.clone(), props.clone(), FlowWalls::open_top());
    let n = mesh.len();
    let (w, v, dt) = (0.008, 2e-4, 1.0);
    let field = |t: f64| -> Vec<f64> {
        (0..n)
            .map(|c| front(mesh.yc[c / mesh.nx], -w + v * t, w))
            .collect()
    };
    // Cooler below (stable stratification): buoyancy on, nominal.
    let temperature: Vec<f64> = (0..n)
        .map(|c| props.reference_temperature - 20.0 + 500.0 * mesh.yc[c / mesh.nx])
        .collect();
    let (mut fed, mut fed_raw, mut solidified) = (0.0, 0.0, 0.0);
    let steps = 100;
    let mut max_correction = 0.0f64;
    for s in 0..steps {
        let g_old = field(s as f64 * dt);
        let g_new = field((s + 1) as f64 * dt);
        let inputs = MushyInputs {
            liquid_fraction: &g_new,
            liquid_fraction_old: &g_old,
            temperature: &temperature,
            liquid_concentration: None,
        };
        let report = f.step(dt, &inputs).expect("step");
        max_correction = max_correction.max(report.projection_correction);
        // Every cell balanced to round-off of its fluxes.
        let scale = beta * mesh.volume(0, 0) * v / w;
        assert!(report.imbalance < 1e-12 * scale, "step {s}: {report:?}");
        assert_eq!(report.unfed_shrinkage, 0.0);
        for j in 0..mesh.ny {
            for i in 0..mesh.nx {
                let c = mesh.index(i, j);
                let s_c = beta * mesh.volume(i, j) * (g_new[c] - g_old[c]) / dt;
                let net = f.face_fluxes().net_outflow(&mesh, i, j);
                assert!(
                    (net - s_c).abs() < 1e-12 * scale,
                    "cell {c}: {net} vs {s_c}"
                );
            }
        }
        fed += f.face_fluxes().top_inflow(&mesh) * dt;
        fed_raw += f.unprojected_fluxes().top_inflow(&mesh) * dt;
        solidified += (0..n)
            .map(|c| mesh.volume(c % mesh.nx, c / mesh.nx) * (g_old[c] - g_new[c]))
            .sum::<f64>();
    }
    // The front solidifies 9 of the 32 rows; the box keeps up to 25 % solid slack, so
    // it is rebuilt a few times (measured 2: the first build and one shrink), not once
    // per row.
    println!(
        "feeding: {} solver rebuilds, final box {:?}",
        f.rebuilds(),
        f.solve_box()
    );
    assert!(f.rebuilds() <= 4, "rebuilds {}", f.rebuilds());
    let expected = beta * solidified;
    let rel = (fed - expected).abs() / expected;
    let rel_raw = (fed_raw - expected).abs() / expected;
    println!(
        "feeding: beta x solidified = {expected:.6e} m2, projected inflow {fed:.6e} (rel {rel:.2e}), \
         nodal-flux inflow {fed_raw:.6e} (rel {rel_raw:.2e}), max projection correction {max_correction:.2e}"
    );
    assert!(expected > 0.0);
    // Round-off of sums of ~1e2 fluxes per step over 100 steps.
    assert!(rel < 1e-10, "projected feeding error {rel}");
}

/// Test 4: An all-solid mesh does no solve; a half-solid one solves only on the liquid box.
#[test]
fn solid_regions_cost_nothing() {
    let mesh = Mesh::new(0.01, 0.04, 6, 20, 1.0, 1.0);
    let props = MushyProperties::default();
    let mut f = flow(mesh.clone(), props.clone(), FlowWalls::open_top());
    let n = mesh.len();
    let solid = vec![0.0; n];
    let temperature = vec![props.reference_temperature + 5.0; n];
    let inputs = MushyInputs {
        liquid_fraction: &solid,
        liquid_fraction_old: &solid,
        temperature: &temperature,
        liquid_concentration: None,
    };
    let report = f.step(0.1, &inputs).expect("step");
    assert!(!report.solved);
    assert_eq!(report.solve_box, None);
    assert_eq!(f.rebuilds(), 0);
    assert!(f.nodal_velocity().iter().all(|u| u == &[0.0, 0.0]));
    assert!(f
        .face_fluxes()
        .x
        .iter()
        .chain(&f.face_fluxes().y)
        .all(|&v| v == 0.0));

    // Upper half liquid (rows 10..20), hot at the left: convection there only.
    let gl: Vec<f64> = (0..n)
        .map(|c| if c / mesh.nx >= 10 { 1.0 } else { 0.0 })
        .collect();
    let temperature: Vec<f64> = (0..n)
        .map(|c| props.reference_temperature + 10.0 - 2.0 * (c % mesh.nx) as f64)
        .collect();
    let inputs = MushyInputs {
        liquid_fraction: &gl,
        liquid_fraction_old: &gl,
        temperature: &temperature,
        liquid_concentration: None,
    };
    for step in 0..3 {
        let report = f.step(0.1, &inputs).expect("step");
        assert!(report.solved);
        let b = report.solve_box.expect("box");
        assert_eq!((b.i0, b.i1, b.j0, b.j1), (0, 6, 10, 20));
        // Built once, reused while the box stays.
        assert_eq!(f.rebuilds(), 1, "step {step}");
        assert_eq!(report.rebuilt, step == 0);
    }
    assert!(f.max_speed() > 0.0);
    for j in 0..=10 {
        for i in 0..=mesh.nx {
            // Nodes of solid rows (and the box's lower edge) stay at rest exactly.
            assert_eq!(f.nodal_velocity()[j * (mesh.nx + 1) + i], [0.0, 0.0]);
        }
    }
}

/// Test 5: Bad input: a typed error naming the cell, never a panic.
#[test]
fn bad_input_names_the_cell() {
    let mesh = Mesh::new(0.01, 0.02, 4, 5, 1.0, 1.0);
    let props = MushyProperties::default();
    let mut f = flow(mesh.clone(), props.clone(), FlowWalls::open_top());
    let n = mesh.len();
    let gl = vec![1.0; n];
    let mut temperature = vec![900.0; n];
    temperature[7] = f64::NAN;
    let err = f
        .step(
            0.1,
            &MushyInputs {
                liquid_fraction: &gl,
                liquid_fraction_old: &gl,
                temperature: &temperature,
                liquid_concentration: None,
            },
        )
        .expect_err("NaN temperature");
    match &err {
        MushyFlowError::BadInput {
            what, cell, i, j, ..
        } => {
            assert_eq!((*what, *cell, *i, *j), ("temperature", 7, 3, 1));
        }
        e => panic!("wrong error {e:?}"),
    }
    println!("{err}");
    let temperature = vec![900.0; n];
    let mut bad = gl.clone();
    bad[13] = 1.2;
    let err = f
        .step(
            0.1,
            &MushyInputs {
                liquid_fraction: &bad,
                liquid_fraction_old: &gl,
                temperature: &temperature,
                liquid_concentration: None,
            },
        )
        .expect_err("g > 1");
    assert!(
        matches!(
            err,
            MushyFlowError::BadInput {
                what: "liquid fraction",
                cell: 13,
                ..
            }
        ),
        "{err:?}"
    );
    println!("{err}");
    bad[13] = f64::NAN;
    let err = f
        .step(
            0.1,
            &MushyInputs {
                liquid_fraction: &gl,
                liquid_fraction_old: &bad,
                temperature: &temperature,
                liquid_concentration: None,
            },
        )
        .expect_err("NaN g old");
    assert!(
        matches!(
            err,
            MushyFlowError::BadInput {
                what: "old liquid fraction",
                cell: 13,
                ..
            }
        ),
        "{err:?}"
    );
    let err = f
        .step(
            0.1,
            &MushyInputs {
                liquid_fraction: &gl[..n - 1],
                liquid_fraction_old: &gl,
                temperature: &temperature,
                liquid_concentration: None,
            },
        )
        .expect_err("short");
    assert!(matches!(err, MushyFlowError::InputLength { .. }), "{err:?}");
    // Nothing was accepted.
    assert_eq!(f.time(), 0.0);
    assert!(!f.is_pending());
}

/// A rising mushy band on `mesh` (see [`front`]): (g_l at t, g_l at t + dt).
fn band(mesh: &Mesh, t: f64, dt: f64, w: f64, v: f64) -> (Vec<f64>, Vec<f64>) {
    let g = |t: f64| -> Vec<f64> {
        (0..mesh.len())
            .map(|c| front(mesh.yc[c / mesh.nx], -w + v * t, w))
            .collect()
    };
    (g(t), g(t + dt))
}

/// Save/restore: the serialized state (solvers rebuilt) continues bit-identically, and
/// a clone is independent of its original.
#[test]
fn state_round_trip_is_exact() {
    let mesh = Mesh::new(0.01, 0.04, 6, 24, 1.0, 1.0);
    let props = MushyProperties::default();
    let mut f = flow(mesh.clone(), props.clone(), FlowWalls::open_top());
    let n = mesh.len();
    let temperature: Vec<f64> = (0..n)
        .map(|c| props.reference_temperature + 5.0 - 800.0 * mesh.xc[c % mesh.nx])
        .collect();
    let (w, v, dt) = (0.008, 5e-4, 0.5);
    let inputs_at = |s: usize| band(&mesh, s as f64 * dt, dt, w, v);
    for s in 0..6 {
        let (g0, g1) = inputs_at(s);
        let inputs = MushyInputs {
            liquid_fraction: &g1,
            liquid_fraction_old: &g0,
            temperature: &temperature,
            liquid_concentration: None,
        };
        f.step(dt, &inputs).expect("step");
    }
    let saved = serde_json::to_string(&f).expect("serialize");
    let mut restored: MushyFlow = serde_json::from_str(&saved).expect("deserialize");
    let mut cloned = f.clone();
    for s in 6..9 {
        let (g0, g1) = inputs_at(s);
        let inputs = MushyInputs {
            liquid_fraction: &g1,
            liquid_fraction_old: &g0,
            temperature: &temperature,
            liquid_concentration: None,
        };
        f.step(dt, &inputs).expect("original");
        restored.step(dt, &inputs).expect("restored");
        if s == 6 {
            cloned.step(dt, &inputs).expect("clone");
        }
    }
    // Same arithmetic on the same data: bit-identical.
    assert_eq!(f.nodal_velocity(), restored.nodal_velocity());
    assert_eq!(f.face_fluxes(), restored.face_fluxes());
    assert_eq!(f.pressure(), restored.pressure());
    assert_eq!(f.time(), restored.time());
    // The clone stopped after one more step: it did not follow the original.
    assert_eq!(cloned.time(), 3.5);
    assert_eq!(f.time(), 4.5);
    assert!(f.max_speed() > 0.0);
}

/// A closed mould (no open wall): the shrinkage cannot be fed. The projection keeps
/// every boundary flux zero, spreads the deficit uniformly and reports it.
#[test]
fn closed_mould_reports_unfed_shrinkage() {
    let mesh = Mesh::new(0.01, 0.03, 5, 15, 1.0, 1.0);
    let props = MushyProperties::default();
    let beta = props.shrinkage();
    let mut f = flow(
        mesh.clone(),
        props.clone(),
        FlowWalls::all(FlowWall::NoSlip),
    );
    let temperature = vec![props.reference_temperature; mesh.len()];
    let (w, v, dt) = (0.006, 1e-3, 1.0);
    for s in 0..8 {
        let (g0, g1) = band(&mesh, s as f64 * dt, dt, w, v);
        let inputs = MushyInputs {
            liquid_fraction: &g1,
            liquid_fraction_old: &g0,
            temperature: &temperature,
            liquid_concentration: None,
        };
        let report = f.step(dt, &inputs).expect("step");
        let shrink: f64 = (0..mesh.len())
            .map(|c| beta * mesh.volume(c % mesh.nx, c / mesh.nx) * (g1[c] - g0[c]) / dt)
            .sum();
        // All of it unfed (round-off of a sum of 75 terms).
        assert!(
            (report.unfed_shrinkage + shrink).abs() <= 1e-12 * shrink.abs().max(1e-30),
            "step {s}: unfed {} vs {}",
            report.unfed_shrinkage,
            -shrink
        );
        assert_eq!(f.face_fluxes().top_inflow(&mesh), 0.0);
        let total: f64 = (0..mesh.ny)
            .flat_map(|j| (0..mesh.nx).map(move |i| (i, j)))
            .map(|(i, j)| f.face_fluxes().net_outflow(&mesh, i, j))
            .sum();
        // Interior faces cancel: zero total outflow to round-off.
        let scale = f
            .face_fluxes()
            .y
            .iter()
            .fold(1e-30f64, |m, v| m.max(v.abs()));
        assert!(total.abs() < 1e-12 * scale, "step {s}: {total}");
    }
}

/// Stability at the extremes: λ2 from 5 to 500 µm, buoyancy off to 10× nominal,
/// steps 1e-4 to 1 s, a coarse and a wide (sparse-projection) mesh: every step either
/// runs with (2.1) exact per cell and finite fields, or fails with a typed error.
#[test]
fn extremes_stay_finite_and_conservative() {
    let props = MushyProperties::default();
    let beta = props.shrinkage();
    let mut ran = 0;
    let cases = [
        (4usize, 12usize, 5e-6, 0.0, 1e-4),
        (4, 12, 500e-6, 10.0, 1.0),
        (4, 12, 5e-6, 10.0, 1.0),
        (4, 12, 500e-6, 0.0, 1e-4),
        (8, 32, 500e-6, 10.0, 1e-2),
        (66, 66, 30e-6, 1.0, 0.1),
    ];
    for (nx, ny, lambda2, scale, dt) in cases {
        let mesh = Mesh::new(0.01, 0.03, nx, ny, 1.0, 1.0);
        let p = MushyProperties {
            arm_spacing: lambda2,
            ..props.clone()
        };
        let mut f = flow(mesh.clone(), p.clone(), FlowWalls::open_top());
        f.set_buoyancy_scale(scale).expect("scale");
        let n = mesh.len();
        // Hot at the right: a convection cell over the rising mush.
        let temperature: Vec<f64> = (0..n)
            .map(|c| p.reference_temperature - 10.0 + 2000.0 * mesh.xc[c % mesh.nx])
            .collect();
        let (w, v) = (0.01, 2e-3);
        for s in 0..3 {
            // The front moves 1 mm per step whatever Δt (∂g_l/∂t up to 1e3 /s).
            let t = 5.0 + s as f64;
            let (g0, g1) = band(&mesh, t * 0.5 / v * 1e-3, 0.5e-3 / v, w, v);
            let inputs = MushyInputs {
                liquid_fraction: &g1,
                liquid_fraction_old: &g0,
                temperature: &temperature,
                liquid_concentration: None,
            };
            match f.step(dt, &inputs) {
                Ok(report) => {
                    ran += 1;
                    let mut scale_s = 0.0f64;
                    for c in 0..n {
                        let (i, j) = (c % nx, c / nx);
                        let s_c = beta * mesh.volume(i, j) * (g1[c] - g0[c]) / dt;
                        scale_s = scale_s.max(s_c.abs());
                    }
                    for c in 0..n {
                        let (i, j) = (c % nx, c / nx);
                        let s_c = beta * mesh.volume(i, j) * (g1[c] - g0[c]) / dt;
                        let net = f.face_fluxes().net_outflow(&mesh, i, j);
                        let flux_scale = f
                            .face_fluxes()
                            .x
                            .iter()
                            .chain(&f.face_fluxes().y)
                            .fold(scale_s, |m, v| m.max(v.abs()));
                        // Round-off of the projection, relative to the fluxes at play.
                        assert!(
                            (net - s_c).abs() <= 1e-11 * flux_scale,
                            "{nx}x{ny} l2 {lambda2} b {scale} dt {dt}: cell {c} {net} vs {s_c}"
                        );
                    }
                    assert!(f.pressure().iter().all(|p| p.is_finite()));
                    assert!(f
                        .nodal_velocity()
                        .iter()
                        .all(|u| u[0].is_finite() && u[1].is_finite()));
                    println!(
                        "{nx}x{ny} lambda2 {lambda2:.0e} buoyancy {scale} dt {dt:.0e}: picard {}, \
                         max speed {:.2e} m/s, projection correction {:.2e}, rebuilds {}",
                        report.picard_iterations,
                        report.max_speed,
                        report.projection_correction,
                        report.rebuilds
                    );
                }
                Err(e) => {
                    // A clear, typed error is acceptable; a NaN or a panic is not.
                    println!("{nx}x{ny} lambda2 {lambda2:.0e} buoyancy {scale} dt {dt:.0e}: {e}");
                    assert!(matches!(e, MushyFlowError::Momentum { .. }), "{e:?}");
                }
            }
        }
    }
    assert!(ran >= 12, "only {ran} steps ran");
}

/// Cost per step on the A356 plate (26 mm × 300 mm) meshes 13 × 150 and 26 × 300:
/// a mushy band 30 mm wide rising from y = 60 mm (the liquid box is the upper ~80 %),
/// nominal buoyancy of a laterally cooled melt, Δt = 0.1 s. Prints, asserts nothing
/// about time: `cargo test --release -p castfmu-core --test mushy_flow -- --ignored
/// --nocapture plate_cost`.
#[test]
#[ignore]
fn plate_cost_per_step() {
    for (nx, ny, mode) in [
        (13usize, 150usize, "picard"),
        (13, 150, "picard+reuse"),
        (13, 150, "linearised"),
        (13, 150, "linearised+reuse"),
        (13, 150, "picard-1e-5"),
        (26, 300, "picard"),
        (26, 300, "picard-1e-5"),
        (26, 300, "linearised"),
        (26, 300, "linearised+reuse"),
        (13, 150, "potential"),
        (26, 300, "potential"),
    ] {
        let mesh = Mesh::new(0.026, 0.3, nx, ny, 1.0, 1.0);
        let props = MushyProperties::default();
        let mut numerics = MushyNumerics::for_flow(&props, 0.01, 0.3);
        numerics.reuse_factorisation = mode.ends_with("reuse");
        numerics.linearised = mode.starts_with("linearised");
        numerics.momentum = mode != "potential";
        if mode.ends_with("1e-5") {
            numerics.tolerance = 1e-5;
        }
        let mut f = MushyFlow::new(mesh.clone(), props.clone(), numerics, FlowWalls::open_top())
            .expect("flow");
        let n = mesh.len();
        // Liquidus at 888 K; 1 K/mm upward, 5 K cooler at the side walls.
        let temperature: Vec<f64> = (0..n)
            .map(|c| {
                let (x, y) = (mesh.xc[c % nx], mesh.yc[c / nx]);
                let s = (x - 0.013) / 0.013;
                870.0 + 100.0 * y - 5.0 * s * s
            })
            .collect();
        let (w, v, dt) = (0.03, 2e-4, 0.1);
        let steps = 10;
        let t0 = std::time::Instant::now();
        let mut picard = 0;
        let mut momentum = 0.0;
        let mut assembly = 0.0;
        for s in 0..steps {
            let (g0, g1) = band(&mesh, (0.06 + w) / v + s as f64 * dt, dt, w, v);
            let inputs = MushyInputs {
                liquid_fraction: &g1,
                liquid_fraction_old: &g0,
                temperature: &temperature,
                liquid_concentration: None,
            };
            let r = f.step(dt, &inputs).expect("step");
            picard += r.picard_iterations;
            momentum += r.momentum_seconds;
            assembly += r.assembly_seconds;
        }
        let per_step = t0.elapsed().as_secs_f64() / steps as f64;
        let b = f.solve_box().expect("box");
        println!(
            "plate {nx}x{ny} {mode}: {:.1} ms/step (momentum {:.1} ms, of which assembly {:.1} ms), {:.1} Picard iterations/step, \
             box {b} ({} of {} cells), max speed {:.2e} m/s, rebuilds {}",
            1e3 * per_step,
            1e3 * momentum / steps as f64,
            1e3 * assembly / steps as f64,
            picard as f64 / steps as f64,
            b.cells(),
            n,
            f.max_speed(),
            f.rebuilds()
        );
    }
}

/// Feeding pressure: a column with slip sides, a closed bottom and an open top; a
/// uniform mush (g_l = 0.5) below y_m solidifies at a uniform rate r (g_lⁿ − g_l^{n+1}
/// = r Δt), liquid above. (2.1) gives u(y) = −β r y in the mush, −β r y_m above, and
/// Darcy's law dp/dy = −μ u/K the dynamic pressure
///   p(y) − p(y_m) = −μ β r (y_m² − y²) / (2K),   y ≤ y_m,
/// 0 above (a uniform liquid flow carries no gradient). This is the suction the
/// porosity model reads from [`MushyFlow::pressure`] (penalty pressure + the
/// projection's Darcy correction).
#[test]
fn feeding_pressure_drop_in_a_uniform_mush() {
    let (w, h, ym) = (0.005, 0.02, 0.01);
    let props = MushyProperties::default();
    let beta = props.shrinkage();
    let walls = FlowWalls {
        bottom: FlowWall::NoSlip,
        top: FlowWall::Open,
        left: FlowWall::Slip,
        right: FlowWall::Slip,
    };
    let (gm, rate, dt) = (0.5, 1e-4, 1.0);
    let k = permeability(gm, props.arm_spacing);
    let drop = props.viscosity * beta * rate * ym * ym / (2.0 * k);
    for momentum in [true, false] {
        let mut errors = Vec::new();
        for ny in [20usize, 40, 80] {
            let mesh = Mesh::new(w, h, 2, ny, 1.0, 1.0);
            let mut numerics = MushyNumerics::for_flow(&props, 0.01, h);
            numerics.momentum = momentum;
            let mut f =
                MushyFlow::new(mesh.clone(), props.clone(), numerics, walls.clone()).expect("flow");
            let n = mesh.len();
            let in_mush = |c: usize| mesh.yc[c / mesh.nx] < ym;
            let g1: Vec<f64> = (0..n).map(|c| if in_mush(c) { gm } else { 1.0 }).collect();
            let g0: Vec<f64> = (0..n)
                .map(|c| if in_mush(c) { gm + rate * dt } else { 1.0 })
                .collect();
            let temperature = vec![props.reference_temperature; n];
            let inputs = MushyInputs {
                liquid_fraction: &g1,
                liquid_fraction_old: &g0,
                temperature: &temperature,
                liquid_concentration: None,
            };
            // The same step repeated: steady (inertia ρl/(g Δt) is 1e-5 of μ/K).
            for _ in 0..3 {
                f.step(dt, &inputs).expect("step");
            }
            let mut err = 0.0f64;
            for j in 0..ny {
                let y = mesh.yc[j];
                let hydro = props.ambient_pressure + props.liquid_density * props.gravity * (h - y);
                let dynamic = f.pressure()[j * mesh.nx] - hydro;
                let exact = if y < ym {
                    -props.viscosity * beta * rate * (ym * ym - y * y) / (2.0 * k)
                } else {
                    0.0
                };
                err = err.max((dynamic - exact).abs());
            }
            let top = f.face_fluxes().top_inflow(&mesh);
            // Feeding flux: β r × mush volume, to round-off.
            assert!((top - beta * rate * w * ym).abs() < 1e-12 * top, "{top}");
            println!(
            "feeding pressure (momentum {momentum}) ny = {ny}: drop {drop:.4} Pa, max error {:.3e} Pa ({:.2e} of the drop), \
             projection correction {:.2e}",
            err,
            err / drop,
            f.last_report().expect("report").projection_correction
        );
            errors.push(err / drop);
        }
        // Measured 1.9e-3, 1.7e-4, 2.6e-4 of the drop with the momentum solve (2.5e-3,
        // 6.1e-4, 3.3e-4 in potential-flow mode): the spatial error falls to a floor
        // set by the projection's mobility at the step-mean g_l (Δg_l = 1e-4 per step moves
        // K by 5e-4; with Δg_l = 1e-2 the floor is 4e-2). 1e-3 bounds both meshes.
        assert!(errors[1] < 1e-3 && errors[2] < 1e-3, "{errors:?}");
    }
}

/// Potential-flow mode (no momentum solve): the projection alone feeds (2.1) exactly,
/// with no FEM solver ever built.
#[test]
fn potential_flow_mode_feeds_exactly() {
    let mesh = Mesh::new(0.01, 0.04, 8, 32, 1.0, 1.0);
    let props = MushyProperties::default();
    let beta = props.shrinkage();
    let mut numerics = MushyNumerics::for_flow(&props, 0.01, 0.04);
    numerics.momentum = false;
    let mut f =
        MushyFlow::new(mesh.clone(), props.clone(), numerics, FlowWalls::open_top()).expect("flow");
    let n = mesh.len();
    let temperature = vec![props.reference_temperature + 30.0; n];
    let (w, v, dt) = (0.008, 2e-4, 1.0);
    let (mut fed, mut solidified) = (0.0, 0.0);
    for s in 0..100 {
        let (g0, g1) = band(&mesh, s as f64 * dt, dt, w, v);
        let inputs = MushyInputs {
            liquid_fraction: &g1,
            liquid_fraction_old: &g0,
            temperature: &temperature,
            liquid_concentration: None,
        };
        let report = f.step(dt, &inputs).expect("step");
        assert!(report.solved && report.picard_iterations == 0);
        fed += f.face_fluxes().top_inflow(&mesh) * dt;
        solidified += (0..n)
            .map(|c| mesh.volume(c % mesh.nx, c / mesh.nx) * (g0[c] - g1[c]))
            .sum::<f64>();
    }
    let rel = (fed - beta * solidified).abs() / (beta * solidified);
    println!("potential flow feeding: rel error {rel:.2e}");
    // Round-off, as with the momentum solve.
    assert!(rel < 1e-10, "{rel}");
    assert_eq!(f.rebuilds(), 0);
    assert!(f.nodal_velocity().iter().all(|u| u == &[0.0, 0.0]));
    assert!(f.max_speed() > 0.0);
}

/// Solutal buoyancy enters like thermal: in the Darcy medium of test 1, a uniform
/// liquid concentration excess ΔC with β_C gives u = K ρl g β_C ΔC/μ (a lighter
/// solute, β_C > 0, rises), and with both it is the sum.
#[test]
fn solutal_buoyancy_adds_to_thermal() {
    let mesh = Mesh::new(0.01, 0.02, 3, 6, 1.0, 1.0);
    let props = MushyProperties {
        arm_spacing: 300e-6,
        solutal_expansion: vec![0.5, -0.2],
        reference_concentration: vec![0.07, 0.0035],
        ..MushyProperties::default()
    };
    let walls = FlowWalls {
        bottom: FlowWall::Open,
        top: FlowWall::Open,
        left: FlowWall::Slip,
        right: FlowWall::Slip,
    };
    let n = mesh.len();
    let g = 0.5;
    let gl = vec![g; n];
    let k = permeability(g, props.arm_spacing);
    let rg = props.liquid_density * props.gravity;
    for (d_t, d_si, d_mg) in [(0.0, 0.01, 0.0), (0.0, 0.0, 0.002), (5.0, 0.01, 0.002)] {
        let mut f = flow(mesh.clone(), props.clone(), walls.clone());
        let temperature = vec![props.reference_temperature + d_t; n];
        let conc = vec![vec![0.07 + d_si; n], vec![0.0035 + d_mg; n]];
        let inputs = MushyInputs {
            liquid_fraction: &gl,
            liquid_fraction_old: &gl,
            temperature: &temperature,
            liquid_concentration: Some(&conc),
        };
        for _ in 0..3 {
            f.step(1000.0, &inputs).expect("step");
        }
        let force = rg * (props.thermal_expansion * d_t + 0.5 * d_si - 0.2 * d_mg);
        let darcy = k * force / props.viscosity;
        for u in f.nodal_velocity() {
            // As test 1: the penalty LU keeps ~1e-10 of u.
            assert!(
                (u[1] - darcy).abs() < 1e-9 * darcy.abs(),
                "{} vs {darcy}",
                u[1]
            );
        }
    }
    // A concentration count that does not match the properties is a typed error.
    let mut f = flow(mesh.clone(), props.clone(), walls);
    let temperature = vec![props.reference_temperature; n];
    let one = vec![vec![0.07; n]];
    let err = f
        .step(
            1.0,
            &MushyInputs {
                liquid_fraction: &gl,
                liquid_fraction_old: &gl,
                temperature: &temperature,
                liquid_concentration: Some(&one),
            },
        )
        .expect_err("one solute of two");
    assert!(matches!(err, MushyFlowError::InputLength { .. }), "{err:?}");
}

/// Buoyancy sign: a closed square cavity of liquid, hot left wall region, cold right:
/// the melt rises at the hot side and sinks at the cold one.
#[test]
fn hot_melt_rises() {
    let mesh = Mesh::new(0.01, 0.01, 10, 10, 1.0, 1.0);
    let props = MushyProperties::default();
    let mut f = flow(
        mesh.clone(),
        props.clone(),
        FlowWalls::all(FlowWall::NoSlip),
    );
    let n = mesh.len();
    let gl = vec![1.0; n];
    let temperature: Vec<f64> = (0..n)
        .map(|c| props.reference_temperature + 5.0 - 1000.0 * mesh.xc[c % mesh.nx])
        .collect();
    let inputs = MushyInputs {
        liquid_fraction: &gl,
        liquid_fraction_old: &gl,
        temperature: &temperature,
        liquid_concentration: None,
    };
    for _ in 0..5 {
        let r = f.step(0.5, &inputs).expect("step");
        // A liquid with no solidification and closed walls: nothing to feed.
        assert!(r.unfed_shrinkage.abs() < 1e-18, "{r:?}");
    }
    let mid = 5 * mesh.nx;
    let (left, right) = (f.cell_velocity()[mid + 1][1], f.cell_velocity()[mid + 8][1]);
    assert!(left > 0.0 && right < 0.0, "left {left}, right {right}");
    // Top centre flows from hot to cold (+x).
    assert!(f.cell_velocity()[8 * mesh.nx + 5][0] > 0.0);
}
