//! Heat in the IEFGM step (PHYSICS.md part B, (3.4) with the Boussinesq term; thesis
//! ch. IV): the thermal fluid against de Vahl Davis with the solid reduced to a tracer,
//! the step's heat balance, the far-field temperature as wall data, and the switch
//! that leaves the isothermal model untouched.

use castfmu_core::bifilm::efg::{Disk, EfgOptions};
use castfmu_core::bifilm::iefgm::thermal::ThermalSetup;
use castfmu_core::bifilm::iefgm::{CouplingMode, CouplingScheme, IefgmSetup, IefgmSimulation};
use castfmu_core::bifilm::solid::{ElasticSolid, Material, MaterialModel};
use castfmu_core::bifilm::{BifilmConfig, FarField, ModeKind, SchemeKind, ThermalWallKind};
use castfmu_core::exchange::GRID_POINTS;
use castfmu_core::flow::heat::{ThermalBc, ThermalProperties, ThermalWalls};
use castfmu_core::flow::{FluidNumerics, FluidProperties, Nonlinear, Wall, WallConditions};
use castfmu_core::numerics::node_mesh::{Grading, NodeMesh};
use castfmu_core::verification::cavity::DE_VAHL_DAVIS;

/// The de Vahl Davis cavity in unit scales (L = ρ = c = κ = β = 1, μ = Pr,
/// g = Ra Pr, so that velocities come out in α/L and Nu is the hot wall's heat
/// flow), on `n`² Q4 graded towards the walls as the casting side's cavity, with a
/// tracer particle set of a small disk: the solid reduced to nothing the fluid feels.
fn cavity_with_tracer(rayleigh: f64, n: usize) -> IefgmSetup {
    let prandtl = 0.71;
    let grading = Grading::BothEnds { beta: 1.0 };
    let mesh = NodeMesh::graded(1.0, 1.0, n, n, grading, grading).unwrap();
    let fluid = FluidProperties {
        density: 1.0,
        viscosity: prandtl,
    };
    let speed = 0.25 * rayleigh.sqrt();
    let fluid_numerics = FluidNumerics {
        penalty: 1e5 * speed,
        supg: true,
        tolerance: 1e-6,
        max_iterations: 1,
        nonlinear: Nonlinear::Linearised,
        reuse_factorisation: false,
        time_scheme: castfmu_core::flow::TimeScheme::BackwardEuler,
    };
    let solid = ElasticSolid::new(
        &Disk {
            centre: [0.3, 0.5],
            diameter: 0.05,
            rings: 2,
        },
        &EfgOptions::default(),
        Material {
            model: MaterialModel::Hooke,
            youngs_modulus: 1e3,
            poisson: 0.3,
        },
    )
    .unwrap();
    IefgmSetup {
        fluid_mesh: mesh,
        fluid,
        fluid_numerics,
        walls: WallConditions::closed(),
        solid,
        solid_density: 1.0,
        mode: CouplingMode::Tracer,
        scheme: CouplingScheme::Implicit,
        gravity: [0.0, -rayleigh * prandtl],
        max_step: 2e-3,
        safety: 1.0,
        fluid_support: 2.0,
        thermal: Some(ThermalSetup {
            properties: ThermalProperties {
                density: 1.0,
                specific_heat: 1.0,
                conductivity: 1.0,
            },
            walls: ThermalWalls {
                left: ThermalBc::Temperature(1.0),
                right: ThermalBc::Temperature(0.0),
                ..ThermalWalls::insulated()
            },
            initial: 0.5,
            initial_field: None,
            expansion: 1.0,
            reference_temperature: 0.5,
            preheat: 0.0,
        }),
        refinement: None,
        ring: None,
    }
}

/// Largest nodal value of `f(node)` along a node line, refined by the parabola
/// through the largest node and its neighbours.
fn line_peak(s: &[f64], v: &[f64]) -> f64 {
    let k = (0..v.len()).fold(0, |b, i| if v[i] > v[b] { i } else { b });
    if k == 0 || k + 1 == v.len() {
        return v[k];
    }
    let (x0, x1, x2) = (s[k - 1], s[k], s[k + 1]);
    let d1 = (v[k] - v[k - 1]) / (x1 - x0);
    let d2 = ((v[k + 1] - v[k]) / (x2 - x1) - d1) / (x2 - x0);
    let xm = 0.5 * (x0 + x1 - d1 / d2);
    v[k - 1] + d1 * (xm - x0) + d2 * (xm - x0) * (xm - x1)
}

/// With the solid a tracer, the coupled step's heat and buoyancy are the thermal
/// fluid alone: marched to its steady state it must give de Vahl Davis's Ra = 1e4
/// cavity. Tolerance 1 % on Nu, u_max and v_max: the casting side's steady solver
/// reaches −0.25 / −0.12 / −0.15 % on this mesh (core/tests/numerics/convection.rs),
/// the backward-Euler march adds only the SUPG τ cap of Δt/2 and the stop at a change
/// of 1e-6 per step; de Vahl Davis's own accuracy at 1e4 is about 0.1 %.
#[test]
fn thermal_fluid_with_a_tracer_reproduces_de_vahl_davis_ra1e4() {
    let n = 40;
    let mut sim = IefgmSimulation::new(cavity_with_tracer(1e4, n)).unwrap();
    let mut steps = 0;
    loop {
        let before = sim.fluid().velocity().to_vec();
        sim.advance(0.01).unwrap();
        let v = sim.fluid().velocity();
        let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let change = v
            .iter()
            .zip(&before)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        steps += 1;
        if change <= 1e-6 * scale || steps >= 150 {
            break;
        }
    }
    let th = sim.thermal().unwrap();
    let mesh = sim.fluid().mesh();
    let mid = n / 2;
    let (xs, ys) = (mesh.xs().to_vec(), mesh.ys().to_vec());
    let u: Vec<f64> = (0..ys.len())
        .map(|j| sim.fluid().node_velocity(mesh.node(mid, j))[0])
        .collect();
    let v: Vec<f64> = (0..xs.len())
        .map(|i| sim.fluid().node_velocity(mesh.node(i, mid))[1])
        .collect();
    let nusselt = th.heat().wall_heat_flow(Wall::Left);
    let (u_max, v_max) = (line_peak(&ys, &u), line_peak(&xs, &v));
    let r = DE_VAHL_DAVIS[1];
    for (what, got, want) in [
        ("Nu", nusselt, r.nusselt),
        ("u_max", u_max, r.u_max),
        ("v_max", v_max, r.v_max),
    ] {
        let err = (got - want) / want;
        println!(
            "Ra 1e4, {n}^2, t = {}: {what} {got:.4} vs {want} ({:+.3} %)",
            sim.time(),
            100.0 * err
        );
        assert!(
            err.abs() < 0.01,
            "{what} = {got} against {want} ({:+.3} %)",
            100.0 * err
        );
    }
    assert!(steps < 150, "not steady by t = {} s", sim.time());
}

/// A thermal scene: the Table 3.1 rigid disk (implicit) in a box whose right wall
/// is 100 K hotter than the liquid, the others insulated.
fn heated_box() -> BifilmConfig {
    let mut c = BifilmConfig::default();
    c.mesh.nx = Some(20);
    c.mesh.ny = Some(40);
    c.solid.rings = Some(4);
    c.coupling.scheme = SchemeKind::Implicit;
    c.physics.thermal = true;
    c.thermal.right.kind = ThermalWallKind::Fixed;
    c.thermal.right.temperature = 650.0;
    c
}

/// Every thermal wall of `c` takes `farfield.T`.
fn all_walls_from_the_far_field(c: &mut BifilmConfig) {
    let t = &mut c.thermal;
    for w in [&mut t.left, &mut t.right, &mut t.bottom, &mut t.top] {
        w.kind = ThermalWallKind::Farfield;
    }
}

/// The step's heat balance: ΔH = Δt (Σ wall heat flows + heat advected), every
/// step, to round-off. Bound 1e-9 relative: the discrete equations summed over the
/// nodes give it exactly (the SUPG weights sum to one, Σ ∇N_a = 0), so only the LU's
/// round-off (≈ 1e-13 of the wall flow at this size) and the heat content's sum of
/// ~1e3 terms of 5e9 J/m³ · 2.5e-7 m² remain.
#[test]
fn every_step_balances_the_heat_to_round_off() {
    for mode in [ModeKind::Rigid, ModeKind::Elastic, ModeKind::Tracer] {
        let mut c = heated_box();
        c.coupling.mode = mode;
        c.solid.youngs_modulus = 3e3;
        let mut sim = IefgmSimulation::new(c.setup().unwrap()).unwrap();
        let mut largest = 0.0f64;
        for _ in 0..20 {
            sim.step(2e-3).unwrap();
            let b = sim.thermal().unwrap().balance();
            assert!(
                b.wall_heat_flow[3] > 0.0,
                "the hot right wall heats the liquid"
            );
            largest = largest.max(b.residual);
        }
        println!("{mode:?}: largest heat-balance residual {largest:.2e}");
        assert!(
            largest < 1e-9,
            "{mode:?}: heat balance residual {largest:e}"
        );
        // The heat went in: the liquid is warmer than T0 on average.
        let d = sim.diagnostics().thermal.unwrap();
        let mean = d.heat_content / (8800.0 * 180.0 * 0.010 * 0.020);
        assert!(mean > 550.0 && mean < 650.0, "mean temperature {mean} K");
    }
}

/// With β_T = 0 the temperature is carried but pushes nothing: the rigid disk falls
/// bit for bit as in the isothermal model (the buoyancy written is exactly 0, and
/// the mechanics never read the temperature).
#[test]
fn without_expansion_the_mechanics_are_those_of_the_isothermal_model_bit_for_bit() {
    let mut thermal = heated_box();
    thermal.thermal.expansion = 0.0;
    let mut isothermal = heated_box();
    isothermal.physics.thermal = false;
    let mut a = IefgmSimulation::new(thermal.setup().unwrap()).unwrap();
    let mut b = IefgmSimulation::new(isothermal.setup().unwrap()).unwrap();
    assert!(b.thermal().is_none() && b.diagnostics().thermal.is_none());
    for _ in 0..10 {
        a.step(2e-3).unwrap();
        b.step(2e-3).unwrap();
    }
    assert_eq!(a.particles(), b.particles());
    assert_eq!(a.fluid().velocity(), b.fluid().velocity());
    let t = a.thermal().unwrap().heat().temperature();
    assert!(t.iter().any(|&x| x > 550.0 + 1e-6), "heat conducted in");
}

/// A uniform far field at the initial (= reference) temperature on every wall, at
/// rest, with the solid as heavy as the liquid: nothing drives a flow, and none
/// appears — the temperature stays uniform to the heat solve's round-off (1e-12
/// relative) and the fluid at rest to round-off: 1e-12 m/s against the 1e-3 m/s a
/// 50 K difference drives in this box (the rigid constraint's penalty solve of a
/// zero load leaves 5e-17 m/s).
#[test]
fn a_uniform_far_field_at_the_initial_temperature_gives_no_flow() {
    let mut c = heated_box();
    c.solid.density = c.fluid.density;
    c.farfield.enabled = true;
    all_walls_from_the_far_field(&mut c);
    let mut field = FarField::at_rest(c.domain.width, c.domain.height);
    field.temperature = vec![c.thermal.initial_temperature; GRID_POINTS];
    let mut sim = IefgmSimulation::new(c.setup_with_farfield(&field).unwrap()).unwrap();
    sim.advance(0.02).unwrap();
    let t = sim.thermal().unwrap().heat().temperature();
    let spread = t.iter().fold(0.0f64, |m, &x| m.max((x - 550.0).abs()));
    assert!(
        spread <= 1e-12 * 550.0,
        "temperature off 550 K by {spread} K"
    );
    let speed = sim.diagnostics().fluid_max_speed;
    assert!(speed < 1e-12, "fluid speed {speed} m/s");
}

/// `farfield.T` as wall data: the grid's bilinear interpolation reproduces a field
/// linear in x and y exactly at every wall node (to the round-off of the bilinear
/// weights, 1e-12 relative), before and after a change of the far field.
#[test]
fn a_linear_far_field_temperature_is_reproduced_exactly_on_the_walls() {
    let mut c = heated_box();
    all_walls_from_the_far_field(&mut c);
    let linear = |a: f64, b: f64| move |x: f64, y: f64| 600.0 + a * x + b * y;
    let sample = |f: &dyn Fn(f64, f64) -> f64| {
        let mut field = FarField::at_rest(c.domain.width, c.domain.height);
        for (k, [x, y]) in field.grid().points().into_iter().enumerate() {
            field.temperature[k] = f(x, y);
        }
        field
    };
    let first = linear(4000.0, -2500.0);
    let mut sim = IefgmSimulation::new(c.setup_with_farfield(&sample(&first)).unwrap()).unwrap();
    let check = |sim: &IefgmSimulation, f: &dyn Fn(f64, f64) -> f64| {
        let heat = sim.thermal().unwrap().heat();
        let mesh = heat.mesh();
        for wall in Wall::ALL {
            for k in mesh.wall_nodes(wall) {
                let [x, y] = mesh.node_xy(k);
                let (got, want) = (heat.temperature()[k], f(x, y));
                assert!(
                    (got - want).abs() <= 1e-12 * want,
                    "{wall:?} node {k} at ({x}, {y}): {got} K, the linear field {want} K"
                );
            }
        }
    };
    check(&sim, &first);
    let second = linear(-1000.0, 3000.0);
    sample(&second).apply_thermal(&mut sim, &c).unwrap();
    check(&sim, &second);
    // The walls keep their values through steps (Dirichlet data).
    sim.step(1e-3).unwrap();
    check(&sim, &second);
}

/// A thermal state round trip: restored into a fresh simulation of the same setup
/// the run continues as the uninterrupted one bit for bit (temperature and particles:
/// the step depends on the state alone, a fresh LU every solve and the augmentation
/// block's node set in the state, docs/FMI.md), and a thermal state is refused by an
/// isothermal simulation.
#[test]
fn a_thermal_state_restores_and_continues() {
    let c = heated_box();
    let mut a = IefgmSimulation::new(c.setup().unwrap()).unwrap();
    for _ in 0..5 {
        a.step(2e-3).unwrap();
    }
    let state = a.state();
    let json = serde_json::to_string(&state).unwrap();
    let back = serde_json::from_str(&json).unwrap();
    let mut b = IefgmSimulation::new(c.setup().unwrap()).unwrap();
    b.restore(&back).unwrap();
    for _ in 0..5 {
        a.step(2e-3).unwrap();
        b.step(2e-3).unwrap();
    }
    let (ta, tb) = (
        a.thermal().unwrap().heat().temperature(),
        b.thermal().unwrap().heat().temperature(),
    );
    assert_eq!(ta, tb, "temperature");
    assert_eq!(a.diagnostics().centroid, b.diagnostics().centroid);
    assert_eq!(a.fluid().velocity(), b.fluid().velocity());
    let mut iso = c.clone();
    iso.physics.thermal = false;
    let mut cold = IefgmSimulation::new(iso.setup().unwrap()).unwrap();
    let err = cold.restore(&back).unwrap_err().to_string();
    assert!(err.contains("temperature"), "{err}");
}

/// Stability at the extremes: the hot wall 0 to 1000 K above the liquid, β_T from 0
/// to 10× the nominal 1.2e-4 1/K, the elastic disk of ch. IV's stiffness in the
/// implicit scheme: every run either completes with finite fields and its heat
/// balance to round-off (1e-9, as above), or stops with an error that names the
/// step's time — never a NaN, never a hang (each run is 0.05 s of simulated time).
#[test]
fn heat_at_the_extremes_gives_a_valid_run_or_a_clear_error() {
    for delta_t in [0.0, 50.0, 1000.0] {
        for expansion in [0.0, 1.2e-4, 1.2e-3] {
            let mut c = heated_box();
            c.coupling.mode = ModeKind::Elastic;
            c.solid.youngs_modulus = 3e3;
            c.thermal.right.temperature = c.thermal.initial_temperature + delta_t;
            c.thermal.expansion = expansion;
            let mut sim = IefgmSimulation::new(c.setup().unwrap()).unwrap();
            match sim.advance(0.05) {
                Ok(_) => {
                    let d = sim.diagnostics();
                    let t = d.thermal.unwrap();
                    assert!(d.fluid_max_speed.is_finite() && t.solid_temperature.is_finite());
                    // The balance in absolute terms: 1e-9 of the heat exchanged
                    // plus 1e-15 of the heat content (its sum's round-off) — with
                    // ΔT = 0 nothing is exchanged and only round-off is left.
                    let b = t.balance;
                    let inflow = b.wall_heat_flow.iter().sum::<f64>() + b.advected;
                    let exchanged = b.heat_change.abs().max(
                        b.step
                            * (b.wall_heat_flow.iter().map(|q| q.abs()).sum::<f64>()
                                + b.advected.abs()),
                    );
                    let error = (b.heat_change - b.step * inflow).abs();
                    assert!(
                        error <= 1e-9 * exchanged + 1e-15 * b.heat_before,
                        "ΔT {delta_t} K, β {expansion}: heat balance off by {error:e} J/m \
                         ({exchanged:e} J/m exchanged)"
                    );
                    let heat = sim.thermal().unwrap().heat();
                    let (lo, hi) = heat
                        .temperature()
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
                            (l.min(x), h.max(x))
                        });
                    // Backward Euler with SUPG: no overshoot beyond the data's range
                    // by more than a few per cent of ΔT.
                    let slack = 0.05 * delta_t + 1e-9;
                    assert!(
                        lo >= 550.0 - slack && hi <= 550.0 + delta_t + slack,
                        "ΔT {delta_t} K, β {expansion}: T in [{lo}, {hi}] K"
                    );
                    println!(
                        "ΔT {delta_t:6} K, β {expansion:.1e}: ok, max |v| {:.3e} m/s, T in [{lo:.2}, {hi:.2}] K",
                        d.fluid_max_speed
                    );
                }
                Err(e) => {
                    let text = e.to_string();
                    println!("ΔT {delta_t} K, β {expansion}: {text}");
                    assert!(text.contains("t = "), "the error names the time: {text}");
                }
            }
        }
    }
}

/// Under heat the two force estimates (issue 18's interaction and control-volume
/// balances) still agree: the CV balance counts the buoyancy of the fluid in its box,
/// and the buoyancy the fluid inside the body carries is the body's own, off both.
/// The rigid disk in a liquid 10 K above T_ref (and beside the 100 K hotter wall),
/// β_T 10× nominal: the buoyancy in the control volume (≈ 6 × 6 mm) is ≈ 0.037 N/m
/// against the disk's ≈ 0.056 N/m of force, so an estimate that missed it would be off
/// by 60 %. Agreement within 2 % of the force (the isothermal bound of
/// core/tests/bifilm/cylinder.rs is 1 %; the buoyancy's interpolation at the particles
/// against its Q4 integral adds the rest).
#[test]
fn under_heat_the_two_force_estimates_agree() {
    let mut c = heated_box();
    c.thermal.expansion = 1.2e-3;
    c.thermal.initial_temperature = 560.0;
    let mut sim = IefgmSimulation::new(c.setup().unwrap()).unwrap();
    sim.advance(0.02).unwrap();
    let f = sim.diagnostics().body_force;
    let (a, b) = (f.force[1], f.cv_force[1]);
    println!("force_y {a:e}, control volume {b:e}");
    assert!(a.abs() > 0.0);
    assert!(
        (a - b).abs() <= 0.02 * a.abs(),
        "force_y {a} against the control volume's {b}"
    );
}
