//! IEFGM coupling (PHYSICS.md part B, (3.17)–(3.24)): action–reaction, rigid
//! and elastic free bodies in rigid flow, tracers in Poiseuille flow, implicit
//! against explicit, divergence errors.

use castfmu_core::bifilm::efg::{Disk, EfgOptions};
use castfmu_core::bifilm::iefgm::coupling::{
    action_reaction, distribute_force, non_rigid_fraction, rigid_step, CouplingMap, RigidMotion,
};
use castfmu_core::bifilm::iefgm::{
    CouplingMode, CouplingScheme, IefgmError, IefgmSetup, IefgmSimulation,
};
use castfmu_core::bifilm::solid::{ElasticSolid, Material, MaterialModel};
use castfmu_core::flow::{FluidNumerics, FluidProperties, Nonlinear, Wall, WallBc, WallConditions};
use castfmu_core::numerics::node_mesh::NodeMesh;

/// Pb–Sn-like liquid of Table 3.1.
const LIQUID: FluidProperties = FluidProperties {
    density: 8800.0,
    viscosity: 2e-3,
};

fn numerics() -> FluidNumerics {
    let mut num = FluidNumerics::for_flow(LIQUID, 0.1, 2e-3);
    num.nonlinear = Nonlinear::Linearised;
    num
}

fn disk_solid(centre: [f64; 2], e: f64) -> ElasticSolid {
    ElasticSolid::new(
        &Disk::thesis(centre),
        &EfgOptions::default(),
        Material {
            model: MaterialModel::Hooke,
            youngs_modulus: e,
            poisson: 0.3,
        },
    )
    .unwrap()
}

/// Table 3.1 falling disk: 10 × 20 mm, `nx × ny` Q4, disk d = 2 mm at
/// (5, 15) mm, ρs = 12000, g = 9.81 down.
fn falling_disk(
    mode: CouplingMode,
    scheme: CouplingScheme,
    e: f64,
    rho_s: f64,
    nx: usize,
    ny: usize,
) -> IefgmSetup {
    IefgmSetup {
        fluid_mesh: NodeMesh::uniform(0.01, 0.02, nx, ny).unwrap(),
        fluid: LIQUID,
        fluid_numerics: numerics(),
        walls: WallConditions::closed(),
        solid: disk_solid([0.005, 0.015], e),
        solid_density: rho_s,
        mode,
        scheme,
        gravity: [0.0, -9.81],
        max_step: 1e-3,
        safety: 0.5,
        fluid_support: 2.0,
        thermal: None,
        refinement: None,
        ring: None,
    }
}

/// Σ_k F_k = Σ_I F_I every step (partition of unity of the fluid-node MLS,
/// Dirichlet/wall nodes included). Tolerance 1e-10 relative to Σ|F_I|: the
/// two sums differ only by the round-off of O(100) terms (≈ 1e-14 each).
#[test]
fn action_reaction_every_step_all_modes_and_schemes() {
    for mode in [CouplingMode::Rigid, CouplingMode::Elastic] {
        for scheme in [CouplingScheme::Explicit, CouplingScheme::Implicit] {
            let mut sim =
                IefgmSimulation::new(falling_disk(mode, scheme, 1e4, 12000.0, 41, 81)).unwrap();
            let mut worst = 0.0f64;
            let mut total = [0.0; 2];
            for _ in 0..8 {
                let dt = sim.stable_step().min(5e-4);
                let r = sim.step(dt).unwrap();
                worst = worst.max(r.action_reaction_residual);
                total = r.total_force;
            }
            let d = sim.diagnostics();
            eprintln!(
                "{mode:?} {scheme:?}: t = {:.3e} s, worst residual {worst:.2e}, total force {:?} N/m, v = {:?}",
                sim.time(),
                total,
                d.velocity
            );
            assert!(worst < 1e-10, "{mode:?} {scheme:?}: {worst:e}");
            assert!(d.velocity[1] < 0.0, "{mode:?} {scheme:?} falls");
        }
    }
}

/// Channel L × H = 4 × 1 mm, parabolic in- and outflow, body force G: the
/// steady Poiseuille profile u(y) = G y (H − y)/(2μ) is nodally exact (fluid
/// tests). Tracers then move along x only: x(t) = x0 + u(y0) t. The linear-basis
/// MLS reproduces the linear part of u exactly and leaves c Σ_k φ_k (y_k − y)²
/// of the quadratic part (c = −G/(2μ)); forward Euler is exact for a velocity
/// constant along the path, so |x − x_exact| ≤ t |c| max_path |m2| with
/// m2 = Σ_k φ_k (y_k − y)² measured along the path. Returns the worst error / (u_max t).
fn poiseuille_tracers(ny: usize) -> f64 {
    use castfmu_core::bifilm::efg::Square;
    use castfmu_core::numerics::mls::{shape_functions, MlsScratch, MlsSupport};
    let (l, h, u_max) = (4e-3, 1e-3, 0.01);
    let g = 8.0 * LIQUID.viscosity * u_max / (h * h);
    let c = -g / (2.0 * LIQUID.viscosity);
    let mesh = NodeMesh::uniform(l, h, 2 * ny, ny).unwrap();
    let walls = WallConditions {
        bottom: WallBc::NoSlip,
        top: WallBc::NoSlip,
        left: WallBc::Parabolic { v_max: u_max },
        right: WallBc::Parabolic { v_max: u_max },
    };
    let mut num = FluidNumerics::for_flow(LIQUID, u_max, h);
    num.tolerance = 1e-8;
    let solid = ElasticSolid::new(
        &Square {
            centre: [1e-3, 0.5e-3],
            side: 0.6e-3,
            per_side: 4,
        },
        &EfgOptions::default(),
        Material {
            model: MaterialModel::Hooke,
            youngs_modulus: 1e3,
            poisson: 0.3,
        },
    )
    .unwrap();
    let x0 = solid.positions().to_vec();
    let mut sim = IefgmSimulation::new(IefgmSetup {
        fluid_mesh: mesh.clone(),
        fluid: LIQUID,
        fluid_numerics: num,
        walls,
        solid,
        solid_density: LIQUID.density,
        mode: CouplingMode::Tracer,
        scheme: CouplingScheme::Explicit,
        gravity: [0.0, 0.0],
        // One sub-step per advance (safety·h/u_max ≥ 6.25 ms on both meshes),
        // so the positions sampled below are all the ones the map is built at.
        max_step: 5e-3,
        safety: 1.0,
        fluid_support: 2.0,
        thermal: None,
        refinement: None,
        ring: None,
    })
    .unwrap();
    sim.fluid_mut().set_body_force_with(|_, _, _| [g, 0.0]);
    sim.fluid_mut().solve_steady().unwrap();
    let nodes: Vec<[f64; 2]> = (0..mesh.n_nodes()).map(|k| mesh.node_xy(k)).collect();
    let all: Vec<usize> = (0..nodes.len()).collect();
    let support = MlsSupport::new(2.0, (l / (2 * ny) as f64).max(h / ny as f64));
    let mut scratch = MlsScratch::default();
    let mut m2_max = vec![0.0f64; x0.len()];
    let mut worst = 0.0f64;
    for _ in 0..20 {
        for (i, p) in sim.particles().iter().enumerate() {
            shape_functions(*p, &nodes, &all, &support, &mut scratch).unwrap();
            let m2: f64 = all
                .iter()
                .map(|&k| scratch.phi[k] * (nodes[k][1] - p[1]).powi(2))
                .sum();
            m2_max[i] = m2_max[i].max(m2.abs());
        }
        assert_eq!(sim.advance(5e-3).unwrap().steps, 1);
        let t = sim.time();
        for (i, (p, q)) in sim.particles().iter().zip(&x0).enumerate() {
            let exact = q[0] + g * q[1] * (h - q[1]) / (2.0 * LIQUID.viscosity) * t;
            let err = (p[0] - exact).abs();
            // Fluid solved to a Picard change of 1e-8: 1e-6 u_max t covers it.
            assert!(
                err <= t * c.abs() * m2_max[i] * (1.0 + 1e-6) + 1e-6 * u_max * t,
                "tracer {i}: error {err:e} > bound {:e}",
                t * c.abs() * m2_max[i]
            );
            // v = 0 up to the solver tolerance (1e-8 u_max) and MLS reproduces
            // it: the tracer stays on its streamline.
            assert!(
                (p[1] - q[1]).abs() < 1e-8 * u_max * t,
                "tracer {i} drifted in y by {:e}",
                p[1] - q[1]
            );
            worst = worst.max(err / (u_max * t));
        }
    }
    worst
}

/// Tracers in Poiseuille flow follow x0 + u(y0) t within the MLS interpolation
/// bound; the error is second order in the fluid spacing (ratio ≥ 3 on halving).
#[test]
fn tracers_follow_poiseuille_paths() {
    let coarse = poiseuille_tracers(8);
    let fine = poiseuille_tracers(16);
    eprintln!("Poiseuille tracers: worst |x − x_exact|/(u_max t) = {coarse:.3e} (ny 8), {fine:.3e} (ny 16)");
    // Measured 7.9e-2 and 2.0e-2 (ratio 4.0): the support is 2 max(hx, hy) = 0.5 and
    // 0.25 mm across a 1 mm channel.
    assert!(coarse < 0.1 && fine * 3.0 < coarse, "{coarse:e} {fine:e}");
}

/// Explicit coupling with a lagged excess inertia m̃ larger than the fluid
/// mass it acts on (the fluid under the body plus its added mass, ≈ 2ρf V for
/// a cylinder): each step amplifies the velocity error. Measured on this
/// case: stable at ρs/ρf = 3 and 4, EnergyGrowth at 6 (after two steps) and
/// 10 (first step). At ρs/ρf = 8 the run stops with EnergyGrowth, the state
/// stays that of the last good step, all outputs finite; the implicit
/// scheme runs the same case.
#[test]
fn explicit_heavy_body_stops_with_energy_growth() {
    let setup = falling_disk(
        CouplingMode::Rigid,
        CouplingScheme::Explicit,
        1e4,
        8.0 * LIQUID.density,
        41,
        81,
    );
    let mut sim = IefgmSimulation::new(setup.clone()).unwrap();
    let err = sim.advance(0.02).unwrap_err();
    eprintln!("heavy explicit: {err}");
    assert!(
        matches!(err.error, IefgmError::EnergyGrowth { .. }),
        "{err:?}"
    );
    assert!(err.reached_time < 0.02 && err.reached_time == sim.time());
    let d = sim.diagnostics();
    for v in [
        d.centroid[0],
        d.centroid[1],
        d.velocity[0],
        d.velocity[1],
        d.rotation,
        d.fluid_max_speed,
        d.reynolds,
    ] {
        assert!(v.is_finite());
    }
    let mut implicit = IefgmSimulation::new(IefgmSetup {
        scheme: CouplingScheme::Implicit,
        ..setup
    })
    .unwrap();
    implicit.advance(0.02).unwrap();
    assert!(implicit.diagnostics().velocity[1] < 0.0);
}

/// A tracer carried out through an open outlet: ParticleLeftDomain naming the
/// particle and the time; the state is the last one inside.
#[test]
fn particle_leaving_the_domain_is_reported() {
    use castfmu_core::bifilm::efg::Square;
    let solid = ElasticSolid::new(
        &Square {
            centre: [3.6e-3, 0.5e-3],
            side: 0.3e-3,
            per_side: 3,
        },
        &EfgOptions::default(),
        Material {
            model: MaterialModel::Hooke,
            youngs_modulus: 1e3,
            poisson: 0.3,
        },
    )
    .unwrap();
    let mut sim = IefgmSimulation::new(IefgmSetup {
        fluid_mesh: NodeMesh::uniform(4e-3, 1e-3, 16, 4).unwrap(),
        fluid: LIQUID,
        fluid_numerics: numerics(),
        walls: WallConditions {
            bottom: WallBc::Slip,
            top: WallBc::Slip,
            left: WallBc::Velocity([0.01, 0.0]),
            right: WallBc::TractionFree,
        },
        solid,
        solid_density: LIQUID.density,
        mode: CouplingMode::Tracer,
        scheme: CouplingScheme::Explicit,
        gravity: [0.0, 0.0],
        max_step: 5e-3,
        safety: 0.5,
        fluid_support: 2.0,
        thermal: None,
        refinement: None,
        ring: None,
    })
    .unwrap();
    let err = sim.advance(0.2).unwrap_err();
    eprintln!("{err}");
    match err.error {
        IefgmError::ParticleLeftDomain { position, time, .. } => {
            assert!(position[0] > 4e-3);
            assert!(time > err.reached_time);
        }
        e => panic!("expected ParticleLeftDomain, got {e:?}"),
    }
    assert!(sim.particles().iter().all(|p| p[0] <= 4e-3));
}

/// Fluid nodes in two rows 2 nm apart with a 1 mm spacing along x: the MLS
/// moment matrix at the particles is numerically singular (condition ≫ 1e12):
/// SingularMls at construction, naming the particle.
#[test]
fn singular_fluid_mls_is_reported() {
    let mesh =
        NodeMesh::from_lines((0..=10).map(|i| i as f64 * 1e-3).collect(), vec![0.0, 2e-9]).unwrap();
    let solid = ElasticSolid::new(
        &Disk {
            centre: [5e-3, 1e-9],
            diameter: 1e-9,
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
    let err = IefgmSimulation::new(IefgmSetup {
        fluid_mesh: mesh,
        fluid: LIQUID,
        fluid_numerics: numerics(),
        walls: WallConditions::closed(),
        solid,
        solid_density: LIQUID.density,
        mode: CouplingMode::Tracer,
        scheme: CouplingScheme::Explicit,
        gravity: [0.0, 0.0],
        max_step: 1e-3,
        safety: 0.5,
        fluid_support: 2.0,
        thermal: None,
        refinement: None,
        ring: None,
    })
    .unwrap_err();
    eprintln!("{err}");
    assert!(matches!(err, IefgmError::SingularMls { .. }), "{err:?}");
}

/// A NaN forcing gives a typed error, never NaN outputs; bad parameters are
/// refused by name.
#[test]
fn non_finite_input_and_bad_parameters() {
    let mut sim = IefgmSimulation::new(falling_disk(
        CouplingMode::Rigid,
        CouplingScheme::Implicit,
        1e4,
        12000.0,
        21,
        41,
    ))
    .unwrap();
    sim.advance(2e-3).unwrap();
    let before = sim.diagnostics();
    sim.fluid_mut().body_force[100] = [f64::NAN, 0.0];
    let err = sim.advance(1e-3).unwrap_err();
    eprintln!("{err}");
    assert!(matches!(err.error, IefgmError::Fluid(_)), "{err:?}");
    assert_eq!(sim.diagnostics().centroid, before.centroid);
    assert!(sim.diagnostics().velocity[1].is_finite());
    for (name, setup) in [
        (
            "safety",
            IefgmSetup {
                safety: 1.5,
                ..falling_disk(
                    CouplingMode::Rigid,
                    CouplingScheme::Explicit,
                    1e4,
                    12000.0,
                    11,
                    21,
                )
            },
        ),
        (
            "gravity",
            IefgmSetup {
                gravity: [0.0, f64::NAN],
                ..falling_disk(
                    CouplingMode::Rigid,
                    CouplingScheme::Explicit,
                    1e4,
                    12000.0,
                    11,
                    21,
                )
            },
        ),
    ] {
        match IefgmSimulation::new(setup) {
            Err(IefgmError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}

/// Implicit coupling at ≥ 10× the explicit limit, E = 1e5 Pa. The explicit
/// scheme fails (EnergyGrowth) at 5 Δt_e = 3.1e-4 s, so its limit lies below
/// that; the implicit scheme runs at 10 × 3.1e-4 s = 3.1e-3 s and matches the
/// explicit run at Δt_e (stable) within its own time-discretisation error,
/// estimated by halving its step (backward Euler, first order: the error at
/// Δt is ≈ 2 |v(Δt) − v(Δt/2)|, bound taken 3 ×, covering the explicit
/// run's own O(Δt_e) error too).
#[test]
fn implicit_at_ten_times_the_explicit_limit_matches_explicit() {
    let setup = || {
        falling_disk(
            CouplingMode::Elastic,
            CouplingScheme::Explicit,
            1e5,
            12000.0,
            41,
            81,
        )
    };
    let mut failing = IefgmSimulation::new(setup()).unwrap();
    let dt_e = failing.elastic_limit();
    let unstable = 5.0 * dt_e;
    let mut failed = None;
    for _ in 0..40 {
        if let Err(e) = failing.step(unstable) {
            failed = Some(e);
            break;
        }
    }
    eprintln!("explicit at {unstable:.3e} s: {failed:?}");
    assert!(matches!(failed, Some(IefgmError::EnergyGrowth { .. })));

    let dt_i = 10.0 * unstable;
    let t_end = 8.0 * dt_i;
    let run = |scheme: CouplingScheme, dt: f64| {
        let mut sim = IefgmSimulation::new(IefgmSetup { scheme, ..setup() }).unwrap();
        let n = (t_end / dt).round() as usize;
        let mut worst = 0.0f64;
        for _ in 0..n {
            worst = worst.max(sim.step(t_end / n as f64).unwrap().action_reaction_residual);
        }
        assert!(worst < 1e-10);
        sim.diagnostics()
    };
    let explicit = run(CouplingScheme::Explicit, dt_e);
    let implicit = run(CouplingScheme::Implicit, dt_i);
    let half = run(CouplingScheme::Implicit, 0.5 * dt_i);
    let err_est = 2.0 * (implicit.velocity[1] - half.velocity[1]).abs();
    let diff = (implicit.velocity[1] - explicit.velocity[1]).abs();
    eprintln!(
        "E = 1e5, t = {t_end:.4} s: explicit (dt {dt_e:.2e}) v = {:.5e}, implicit (dt {dt_i:.2e}) v = {:.5e}, \
         implicit dt/2 v = {:.5e}; |imp − exp| = {diff:.2e}, error estimate {err_est:.2e}; strain {:.3e} / {:.3e}, \
         area change {:.2e} / {:.2e}",
        explicit.velocity[1],
        implicit.velocity[1],
        half.velocity[1],
        explicit.max_strain,
        implicit.max_strain,
        explicit.area_change,
        implicit.area_change
    );
    assert!(dt_i >= 10.0 * unstable);
    assert!(diff <= 3.0 * err_est, "{diff:e} > 3 x {err_est:e}");
    let pos_est = 2.0 * (implicit.centroid[1] - half.centroid[1]).abs();
    let pos_diff = (implicit.centroid[1] - explicit.centroid[1]).abs();
    eprintln!("centroid: |imp − exp| = {pos_diff:.2e} m, error estimate {pos_est:.2e} m");
    assert!(pos_diff <= 3.0 * pos_est, "{pos_diff:e} > 3 x {pos_est:e}");
}

/// Nodal wall values of the rigid motion U + ω × (x − c).
fn rigid_walls(mesh: &NodeMesh, u: [f64; 2], omega: f64, c: [f64; 2]) -> WallConditions {
    let field = |p: [f64; 2]| [u[0] - omega * (p[1] - c[1]), u[1] + omega * (p[0] - c[0])];
    let wall = |w: Wall| {
        WallBc::Nodal(
            mesh.wall_nodes(w)
                .into_iter()
                .map(|k| field(mesh.node_xy(k)))
                .collect(),
        )
    };
    WallConditions {
        bottom: wall(Wall::Bottom),
        top: wall(Wall::Top),
        left: wall(Wall::Left),
        right: wall(Wall::Right),
    }
}

/// A neutrally buoyant free body (ρs = ρf, g = 0) in a fluid moving rigidly
/// (walls and initial field U + ω × (x − c), an exact Navier–Stokes solution;
/// with the penalty pressure p = −λ∇·v it holds to O(ρω²L²/λ)).
fn body_in_rigid_flow(
    mode: CouplingMode,
    u: [f64; 2],
    omega: f64,
    dt: f64,
    steps: usize,
) -> (IefgmSimulation, Vec<[f64; 2]>) {
    let (l, c) = (4e-3, [2e-3, 2e-3]);
    let mesh = NodeMesh::uniform(l, l, 20, 20).unwrap();
    let walls = rigid_walls(&mesh, u, omega, c);
    let mut sim = IefgmSimulation::new(IefgmSetup {
        fluid_mesh: mesh.clone(),
        fluid: LIQUID,
        fluid_numerics: FluidNumerics::for_flow(LIQUID, 0.01, l),
        walls,
        solid: ElasticSolid::new(
            &Disk {
                centre: c,
                diameter: 1.2e-3,
                rings: 4,
            },
            &EfgOptions::default(),
            Material {
                model: MaterialModel::NeoHooke,
                youngs_modulus: 1e3,
                poisson: 0.3,
            },
        )
        .unwrap(),
        solid_density: LIQUID.density,
        mode,
        scheme: CouplingScheme::Implicit,
        gravity: [0.0, 0.0],
        max_step: dt,
        safety: 1.0,
        fluid_support: 2.0,
        thermal: None,
        refinement: None,
        ring: None,
    })
    .unwrap();
    let v: Vec<f64> = (0..mesh.n_nodes())
        .flat_map(|k| {
            let p = mesh.node_xy(k);
            [u[0] - omega * (p[1] - c[1]), u[1] + omega * (p[0] - c[0])]
        })
        .collect();
    sim.fluid_mut().set_velocity(&v).unwrap();
    let x0 = sim.particles().to_vec();
    for _ in 0..steps {
        sim.step(dt).unwrap();
    }
    (sim, x0)
}

/// Largest relative change of the pairwise particle distances (0 for a rigid motion).
fn distance_change(x0: &[[f64; 2]], x: &[[f64; 2]]) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..x0.len() {
        for j in 0..i {
            let d0 = (x0[i][0] - x0[j][0]).hypot(x0[i][1] - x0[j][1]);
            let d = (x[i][0] - x[j][0]).hypot(x[i][1] - x[j][1]);
            worst = worst.max((d - d0).abs() / d0);
        }
    }
    worst
}

/// Rigid and elastic free bodies translating and rotating with a rigidly
/// moving fluid stay strain-free: translation exactly (MLS reproduces a
/// uniform field), rotation exactly for the rigid body (rotated by ωΔt) and
/// up to the stretch of the explicit position update (3.22) for the elastic
/// body: |z + iωΔt z| = |z|√(1 + ω²Δt²), strain ≈ n ω²Δt²/2 after n steps.
#[test]
fn free_bodies_in_rigid_flow_stay_strain_free() {
    // Translation, 20 steps of 1 ms at 5 mm/s (a quarter of the body's size).
    for mode in [CouplingMode::Rigid, CouplingMode::Elastic] {
        let (sim, x0) = body_in_rigid_flow(mode, [5e-3, -2e-3], 0.0, 1e-3, 20);
        let d = sim.diagnostics();
        let dist = distance_change(&x0, sim.particles());
        eprintln!(
            "{mode:?} translation: v = {:?}, distance change {dist:.2e}, strain {:.2e}",
            d.velocity, d.max_strain
        );
        // The solve's round-off (condition ≈ λ/μ (L/h)², velocity noise
        // measured 5e-13 m/s, 1e-10 relative) is all that deforms the body:
        // 20 steps × 1 ms × 1e-12 m/s over the 0.15 mm particle spacing gives
        // distance and strain noise ~1e-10; bound 1e-9.
        assert!((d.velocity[0] - 5e-3).abs() < 1e-10 && (d.velocity[1] + 2e-3).abs() < 1e-10);
        assert!(
            dist < 1e-9 && d.max_strain < 1e-9,
            "{dist:e} {:e}",
            d.max_strain
        );
    }
    // Rotation at ω = 5 rad/s, 0.5 rad in 100 steps of 1 ms.
    let (omega, dt, n) = (5.0, 1e-3, 100);
    let (rigid, x0) = body_in_rigid_flow(CouplingMode::Rigid, [0.0; 2], omega, dt, n);
    let d = rigid.diagnostics();
    let dist = distance_change(&x0, rigid.particles());
    eprintln!(
        "Rigid rotation: angle {:.6} rad (ωt = {:.6}), ω = {:.6}, distance change {dist:.2e}",
        d.rotation,
        omega * dt * n as f64,
        d.angular_velocity
    );
    assert!(dist < 1e-12, "rigid body distorted by {dist:e}");
    // The fluid keeps rigid rotation to the penalty error O(ρω²L²/λ) and the
    // Q1–P0 pressure error; angle to 1e-3 relative.
    assert!((d.rotation - omega * dt * n as f64).abs() < 1e-3 * omega * dt * n as f64);
    // n ω²Δt²/2 = ω²Δt t/2 at t = n Δt = 0.1 s.
    let t = dt * n as f64;
    let bound = |dt: f64| omega * omega * dt * t / 2.0;
    let (el, _) = body_in_rigid_flow(CouplingMode::Elastic, [0.0; 2], omega, dt, n);
    let (el_half, _) = body_in_rigid_flow(CouplingMode::Elastic, [0.0; 2], omega, dt / 2.0, 2 * n);
    let (s1, s2) = (
        el.diagnostics().max_strain,
        el_half.diagnostics().max_strain,
    );
    eprintln!(
        "Elastic rotation: strain {s1:.3e} (bound {:.3e}), at dt/2 {s2:.3e} (bound {:.3e}), angle {:.6}",
        bound(dt),
        bound(dt / 2.0),
        el.diagnostics().rotation
    );
    // Measured 1.22 and 1.26 × the stretch bound; the rest is the fluid's own
    // departure from rigid rotation (penalty/Q1–P0 pressure, no-slip walls):
    // bound 1.5 ×. The strain is the integrator's, first order in Δt.
    assert!(s1 <= 1.5 * bound(dt) && s2 <= 1.5 * bound(dt / 2.0));
    assert!(s2 < 0.6 * s1, "first order in dt: {s1:e} {s2:e}");
}

/// Clone is a deep copy and state()/restore() through serde JSON reproduces
/// the run bit for bit, for the updated-Lagrangian Hooke solid (path-dependent
/// stress history) and the neo-Hookean one.
#[test]
fn state_restore_and_clone_reproduce_the_run() {
    for model in [MaterialModel::Hooke, MaterialModel::NeoHooke] {
        let setup = || {
            let mut s = falling_disk(
                CouplingMode::Elastic,
                CouplingScheme::Implicit,
                3e3,
                12000.0,
                21,
                41,
            );
            s.solid = ElasticSolid::new(
                &Disk::thesis([0.005, 0.015]),
                &EfgOptions::default(),
                Material {
                    model,
                    youngs_modulus: 3e3,
                    poisson: 0.3,
                },
            )
            .unwrap();
            s
        };
        let mut sim = IefgmSimulation::new(setup()).unwrap();
        sim.advance(3e-3).unwrap();
        let state: castfmu_core::bifilm::iefgm::IefgmState =
            serde_json::from_str(&serde_json::to_string(&sim.state()).unwrap()).unwrap();
        let copy = sim.clone();
        sim.advance(3e-3).unwrap();
        let reference = sim.diagnostics();
        let mut cloned = copy.clone();
        cloned.advance(3e-3).unwrap();
        let mut restored = IefgmSimulation::new(setup()).unwrap();
        restored.restore(&state).unwrap();
        restored.advance(3e-3).unwrap();
        for other in [cloned.diagnostics(), restored.diagnostics()] {
            assert_eq!(other.centroid, reference.centroid, "{model:?}");
            assert_eq!(other.velocity, reference.velocity, "{model:?}");
            assert_eq!(other.max_strain, reference.max_strain, "{model:?}");
            assert_eq!(other.substeps, reference.substeps);
        }
    }
}

/// With BDF2 the previous step's fluid velocity is part of the state: a restore
/// through serde JSON continues bit for bit; a state without it (the layout before
/// BDF2) still loads, its next step backward Euler, and so departs from the run.
#[test]
fn bdf2_state_carries_the_previous_velocity() {
    let setup = || {
        let mut s = falling_disk(
            CouplingMode::Rigid,
            CouplingScheme::Implicit,
            3e3,
            12000.0,
            21,
            41,
        );
        s.fluid_numerics.time_scheme = castfmu_core::flow::TimeScheme::Bdf2;
        s
    };
    let mut sim = IefgmSimulation::new(setup()).unwrap();
    sim.advance(3e-3).unwrap();
    let state: castfmu_core::bifilm::iefgm::IefgmState =
        serde_json::from_str(&serde_json::to_string(&sim.state()).unwrap()).unwrap();
    let history = state.fluid_history.as_ref().expect("BDF2 keeps v^{n-1}");
    assert_eq!(history.velocity.len(), state.fluid_velocity.len());
    sim.advance(3e-3).unwrap();
    let reference = sim.diagnostics();
    let mut restored = IefgmSimulation::new(setup()).unwrap();
    restored.restore(&state).unwrap();
    restored.advance(3e-3).unwrap();
    assert_eq!(restored.diagnostics().centroid, reference.centroid);
    assert_eq!(restored.diagnostics().velocity, reference.velocity);
    assert_eq!(restored.fluid().velocity(), sim.fluid().velocity());
    let mut old_layout = state.clone();
    old_layout.fluid_history = None;
    let mut restarted = IefgmSimulation::new(setup()).unwrap();
    restarted.restore(&old_layout).unwrap();
    restarted.advance(3e-3).unwrap();
    let (a, b) = (restarted.diagnostics().velocity, reference.velocity);
    eprintln!("BDF2 restart without history: velocity {a:?} against {b:?}");
    assert_ne!(a, b, "the history must matter");
    // One backward-Euler step instead of BDF2: an O(Δt²) change of the body's speed.
    assert!((a[1] - b[1]).abs() < 1e-2 * b[1].abs(), "{a:?} vs {b:?}");
}

/// Model only what the scene needs: in a fluid at rest, tracers do not move
/// the fluid, so no step solves it (IefgmStepReport::fluid is None), the fluid stays
/// exactly at rest and the tracers exactly where they were; the elastic run of
/// the same scene solves the fluid every step. Deterministic counts only (the
/// project forbids timed unit tests): the cost ratio is measured by
/// `castfmu bench modes` (tracer vs rigid vs elastic, medians of 3).
#[test]
fn tracer_mode_skips_the_solve() {
    let run = |mode: CouplingMode| {
        let mut sim = IefgmSimulation::new(falling_disk(
            mode,
            CouplingScheme::Implicit,
            1e4,
            12000.0,
            41,
            81,
        ))
        .unwrap();
        let x0 = sim.particles().to_vec();
        let mut solved = 0;
        for _ in 0..10 {
            if sim.step(1e-3).unwrap().fluid.is_some() {
                solved += 1;
            }
        }
        let fluid_at_rest = sim.fluid().velocity().iter().all(|&v| v == 0.0);
        let unmoved = sim.particles() == &x0[..];
        (solved, fluid_at_rest, unmoved, sim.diagnostics())
    };
    let (tracer_solves, tracer_rest, tracer_unmoved, d) = run(CouplingMode::Tracer);
    let (elastic_solves, elastic_rest, elastic_unmoved, e) = run(CouplingMode::Elastic);
    eprintln!(
        "10 steps: tracer {tracer_solves} solves, elastic {elastic_solves} solves (v = {:?})",
        e.velocity
    );
    assert_eq!(tracer_solves, 0);
    assert!(tracer_rest && tracer_unmoved);
    assert_eq!(d.velocity, [0.0, 0.0]);
    assert_eq!(d.substeps, 10);
    assert_eq!(elastic_solves, 10);
    assert!(!elastic_rest && !elastic_unmoved && e.velocity[1] < 0.0);
    assert_eq!(e.substeps, 10);
}

/// A neutrally buoyant elastic disk (ρs = ρf) in a fluid at rest stays at rest
/// in both schemes: no spurious EnergyGrowth from round-off (the floor of
/// the energy check), no motion beyond round-off.
#[test]
fn neutral_body_stays_at_rest() {
    for scheme in [CouplingScheme::Explicit, CouplingScheme::Implicit] {
        let mut sim = IefgmSimulation::new(falling_disk(
            CouplingMode::Elastic,
            scheme,
            1e6,
            LIQUID.density,
            21,
            41,
        ))
        .unwrap();
        sim.advance(2e-3).unwrap();
        let d = sim.diagnostics();
        // Round-off only (f_int(X) = 0 to ε E h_s, solve condition λ/μ):
        // measured 2e-14 m/s and strain 2e-12 after 100 explicit steps; bound 1e-10.
        assert!(
            d.velocity[1].abs() < 1e-10 && d.max_strain < 1e-10,
            "{scheme:?}: {d:?}"
        );
    }
}

/// A wall that starts moving after construction (the far field of Bifilm.fmu
/// arrives as wall data between steps) does work the energy budget does not
/// count: the energy-growth check must not stop the run. A neutral body in a
/// box whose lid starts at 0.05 m/s: its budget is only the round-off floor,
/// while the lid puts ~1e-4 J/m of kinetic energy into the fluid within 5 ms.
#[test]
fn a_wall_driven_after_construction_is_not_energy_growth() {
    for mode in [CouplingMode::Rigid, CouplingMode::Elastic] {
        let mut sim = IefgmSimulation::new(falling_disk(
            mode,
            CouplingScheme::Implicit,
            1e4,
            LIQUID.density,
            21,
            41,
        ))
        .unwrap();
        sim.advance(1e-3).unwrap();
        sim.fluid_mut()
            .set_wall(Wall::Top, WallBc::Velocity([0.05, 0.0]))
            .unwrap();
        sim.advance(5e-3)
            .unwrap_or_else(|e| panic!("{mode:?}: {e}"));
        assert!(sim.diagnostics().fluid_max_speed > 0.04, "{mode:?}");
        // The lid stops again: the energy it supplied stays, still no stop.
        sim.fluid_mut().set_wall(Wall::Top, WallBc::NoSlip).unwrap();
        sim.advance(2e-3)
            .unwrap_or_else(|e| panic!("{mode:?} after the lid stopped: {e}"));
    }
}

// ---- The step's stages over plain data (coupling::action_reaction, rigid_step) ----

/// A hand-built map over 3 fluid nodes: particle 0 on nodes 0, 1 (Φ = ½, ½),
/// particle 1 on nodes 0, 1, 2 (¼, ¼, ½); dyadic weights, so that the
/// distribution and the sums below are exact in floating point.
fn dyadic_map() -> CouplingMap {
    CouplingMap {
        start: vec![0, 2, 5],
        node: vec![0, 1, 0, 1, 2],
        phi: vec![0.5, 0.5, 0.25, 0.25, 0.5],
    }
}

#[test]
fn action_and_reaction_sum_to_zero() {
    // (3.19)–(3.21) with a partition of unity: Σ_k F_k = Σ_I F_I. Dyadic
    // numbers make every product and sum exact, so the residual is exactly 0.
    let map = dyadic_map();
    let forces = [[1.0, -2.0], [0.5, 4.0]];
    let mut loads = [[0.0; 2]; 3];
    distribute_force(&map, &forces, &mut loads);
    let none = [[0.0; 2]; 2];
    let (total, residual) = action_reaction(&forces, &none, &loads, None, &[0.0; 6]);
    assert_eq!(total, [1.5, 2.0]);
    assert_eq!(residual, 0.0);

    // The implicit part: X u on the particles against B v on the fluid. B =
    // identity on node 0's dofs and v = (Σ X u, 0, …) balances it exactly.
    let xu = [[1.0, 2.0], [0.5, -1.0]];
    let dofs = [0, 1, 2, 3];
    let mut block = [0.0; 16];
    for a in 0..4 {
        block[a * 4 + a] = 1.0;
    }
    let v = [1.5, 1.0, 0.0, 0.0, 0.0, 0.0];
    let (total, residual) = action_reaction(&forces, &xu, &loads, Some((&dofs, &block)), &v);
    assert_eq!(total, [0.0, 1.0]);
    assert_eq!(residual, 0.0);
    // Without the reaction on the fluid side the imbalance is Σ X u = (1.5, 1),
    // its ∞-norm 1.5 over the scale Σ |F| + |X u| = 7.5 + 4.5.
    let (_, residual) = action_reaction(&forces, &xu, &loads, None, &v);
    assert_eq!(residual, 1.5 / 12.0);
}

/// Particles of a 3 × 3 patch (m) with unequal masses (kg/m).
fn patch() -> (Vec<f64>, Vec<[f64; 2]>) {
    let mut x = Vec::new();
    let mut m = Vec::new();
    for j in 0..3 {
        for i in 0..3 {
            x.push([0.004 + 1e-4 * i as f64, 0.012 + 1.5e-4 * j as f64]);
            m.push(1.0 + (i + 2 * j) as f64);
        }
    }
    (m, x)
}

#[test]
fn rigid_projection_of_a_translation_is_itself() {
    // Exact: dyadic masses (total 8) and velocity make V = Σ m u / Σ m exact,
    // u − V = 0 exactly, so ω = 0 and the moved field is u itself.
    let mass = [1.0, 2.0, 1.0, 4.0];
    let x = [
        [0.001, 0.002],
        [0.0013, 0.0021],
        [0.0011, 0.0027],
        [0.0017, 0.0019],
    ];
    let u = [[0.125, -0.25]; 4];
    let moved = rigid_step(&mass, &x, &u, 1e-3);
    assert_eq!(moved.velocities, u.to_vec());
    assert_eq!(moved.rotation, 0.0);
    assert_eq!(moved.non_rigid, 0.0);
}

#[test]
fn rigid_projection_of_a_rigid_field_is_itself() {
    let (mass, x) = patch();
    let motion = RigidMotion::project(&mass, &x, &vec![[0.0; 2]; x.len()]);
    let motion = RigidMotion {
        velocity: [0.03, -0.1],
        angular_velocity: 40.0,
        ..motion
    };
    let u: Vec<[f64; 2]> = x.iter().map(|&p| motion.velocity_at(p)).collect();
    // Exact: the field about its own motion has no non-rigid part.
    assert_eq!(non_rigid_fraction(&mass, &x, &u, &motion), 0.0);
    // The projection recovers the motion: V and ω to round-off (|u| ≈ 0.1 m/s,
    // sums of 9 terms: 1e-15 m/s and 1e-12 rad/s, |ω r| ≈ 1e-2 m/s over
    // r ≈ 2e-4 m).
    let p = RigidMotion::project(&mass, &x, &u);
    for c in 0..2 {
        assert!((p.velocity[c] - motion.velocity[c]).abs() < 1e-15, "{p:?}");
    }
    assert!(
        (p.angular_velocity - motion.angular_velocity).abs() < 1e-10,
        "{p:?}"
    );
    // Moved by the exact rigid motion: no stretch, rotation ωΔt, and the new
    // velocities are again that rigid motion (projecting them changes nothing).
    let dt = 1e-3;
    let moved = rigid_step(&mass, &x, &u, dt);
    assert!(moved.non_rigid < 1e-12, "{}", moved.non_rigid);
    assert!((moved.rotation - 40.0 * dt).abs() < 1e-13);
    for i in 0..x.len() {
        for j in 0..x.len() {
            let d0 = (x[i][0] - x[j][0]).hypot(x[i][1] - x[j][1]);
            let q = &moved.positions;
            let d1 = (q[i][0] - q[j][0]).hypot(q[i][1] - q[j][1]);
            // Round-off of the ≈ 1e-2 m coordinates is ≈ 2e-18 m; 1e-16 m
            // (1e-12 of the ≈ 3e-4 m distances) leaves a margin of 50 ulp.
            assert!((d1 - d0).abs() < 1e-16, "{i} {j}: {d0} {d1}");
        }
    }
    let again = rigid_step(&mass, &moved.positions, &moved.velocities, dt);
    assert!(again.non_rigid < 1e-12, "{}", again.non_rigid);
}
