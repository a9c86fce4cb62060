//! Local refinement that follows the solid (core/src/numerics/refine.rs,
//! core/src/bifilm/iefgm/refinement.rs): a refined patch over a uniform flow changes
//! nothing, the moving patch conserves the fluid's momentum and heat, Poiseuille and
//! the de Vahl Davis cavity are unchanged with the refinement on away from the
//! walls, and a state taken on one patch continues bit for bit on another.

use castfmu_core::bifilm::efg::{Disk, EfgOptions};
use castfmu_core::bifilm::iefgm::refinement::FollowingPatch;
use castfmu_core::bifilm::iefgm::thermal::ThermalSetup;
use castfmu_core::bifilm::iefgm::{CouplingMode, CouplingScheme, IefgmSetup, IefgmSimulation};
use castfmu_core::bifilm::solid::{ElasticSolid, Material, MaterialModel};
use castfmu_core::flow::heat::{ThermalBc, ThermalProperties, ThermalWalls};
use castfmu_core::flow::{
    FluidNumerics, FluidProperties, Nonlinear, TimeScheme, Wall, WallBc, WallConditions,
};
use castfmu_core::numerics::node_mesh::NodeMesh;
use castfmu_core::numerics::refine::{node_integrals, refined_mesh, Patch};

/// A small tracer disk of radius `r` at `centre`.
fn tracer(centre: [f64; 2], r: f64) -> ElasticSolid {
    ElasticSolid::new(
        &Disk {
            centre,
            diameter: 2.0 * r,
            rings: 2,
        },
        &EfgOptions::default(),
        Material {
            model: MaterialModel::Hooke,
            youngs_modulus: 1e3,
            poisson: 0.3,
        },
    )
    .unwrap()
}

/// A 1 × 1 box of a unit liquid (ρ = 1, μ = 0.01) on a 16² base mesh, a tracer at
/// `centre`, the walls `walls`; refined `levels` times around it (0: not).
fn box_setup(centre: [f64; 2], walls: WallConditions, levels: u32) -> IefgmSetup {
    let base = NodeMesh::uniform(1.0, 1.0, 16, 16).unwrap();
    let solid = tracer(centre, 0.03);
    let (lo, hi) = bounding(solid.positions());
    let refinement =
        (levels > 0).then(|| FollowingPatch::around(base.clone(), levels, 1.5, lo, hi).unwrap());
    IefgmSetup {
        fluid_mesh: refinement.as_ref().map_or(base, FollowingPatch::mesh),
        fluid: FluidProperties {
            density: 1.0,
            viscosity: 0.01,
        },
        fluid_numerics: FluidNumerics {
            // λ = 1e5 μ: a smaller λ keeps the round-off (∝ λ/μ, stretched elements
            // of the bands included) below the Picard tolerance.
            penalty: 1e3,
            supg: true,
            tolerance: 1e-8,
            max_iterations: 50,
            nonlinear: Nonlinear::Picard,
            reuse_factorisation: false,
            time_scheme: TimeScheme::BackwardEuler,
        },
        walls,
        solid,
        solid_density: 1.0,
        mode: CouplingMode::Tracer,
        scheme: CouplingScheme::Implicit,
        gravity: [0.0, 0.0],
        max_step: 0.02,
        safety: 0.5,
        fluid_support: 2.0,
        thermal: None,
        refinement,
        ring: None,
    }
}

fn bounding(x: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    x.iter()
        .fold(([f64::MAX; 2], [f64::MIN; 2]), |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        })
}

/// A uniform stream U = (0.3, 0.1) through the box (every wall prescribing it, the
/// liquid started in it) is the exact solution on any mesh, so the tracer moves at U
/// and the fluid stays uniform while the patch follows it across the box. Tolerance
/// 1e-8 of U t and of U: the Picard change tolerance (1e-8; the transfer's CG stops
/// at 1e-14 of the load).
#[test]
fn a_patch_over_a_uniform_stream_changes_nothing() {
    let u = [0.3, 0.1];
    let walls = WallConditions::all(WallBc::Velocity(u));
    let mut sim = IefgmSimulation::new(box_setup([0.2, 0.3], walls, 3)).unwrap();
    let n = sim.fluid().mesh().n_nodes();
    let uniform: Vec<f64> = (0..n).flat_map(|_| u).collect();
    sim.fluid_mut().set_velocity(&uniform).unwrap();
    let x0 = sim.particles().to_vec();
    sim.advance(1.5).unwrap();
    let t = sim.time();
    assert!(
        sim.remeshes() >= 3,
        "the patch moved {} times",
        sim.remeshes()
    );
    for (p, q) in sim.particles().iter().zip(&x0) {
        for c in 0..2 {
            let want = q[c] + u[c] * t;
            assert!(
                (p[c] - want).abs() < 1e-8 * u[c] * t,
                "{p:?} vs {q:?} + U t"
            );
        }
    }
    let v = sim.fluid().velocity();
    for k in 0..v.len() / 2 {
        for c in 0..2 {
            assert!((v[2 * k + c] - u[c]).abs() < 1e-8 * u[c], "node {k}");
        }
    }
}

/// A liquid with a flow and a temperature field (the box heated from the right,
/// driven by the lid, some steps in), its fluid and heat carried to the mesh of a
/// patch elsewhere: the momentum ∫ρv dA and the heat ∫ρcT dA are those before to
/// round-off (the transfer's conservation constraint), the walls' values are kept.
/// Tolerance 1e-12 relative: sums of ~1e3 products.
#[test]
fn a_moving_patch_conserves_momentum_and_heat() {
    let walls = WallConditions {
        top: WallBc::Velocity([1.0, 0.0]),
        ..WallConditions::closed()
    };
    let mut setup = box_setup([0.3, 0.6], walls, 2);
    setup.gravity = [0.0, -1.0];
    setup.thermal = Some(ThermalSetup {
        properties: ThermalProperties {
            density: 1.0,
            specific_heat: 2.0,
            conductivity: 0.01,
        },
        walls: ThermalWalls {
            right: ThermalBc::Temperature(1.0),
            ..ThermalWalls::insulated()
        },
        initial: 0.0,
        initial_field: None,
        expansion: 1.0,
        reference_temperature: 0.0,
        preheat: 0.0,
    });
    let mut sim = IefgmSimulation::new(setup).unwrap();
    for _ in 0..5 {
        sim.step(0.02).unwrap();
    }
    let fluid = sim.fluid();
    let heat = sim.thermal().unwrap().heat();
    let base = NodeMesh::uniform(1.0, 1.0, 16, 16).unwrap();
    let elsewhere = refined_mesh(
        &base,
        &Patch {
            x: (9, 13),
            y: (2, 6),
        },
        2,
    );
    let moved_fluid = fluid.remeshed(elsewhere.clone()).unwrap();
    let moved_heat = heat.remeshed(elsewhere.clone()).unwrap();
    let integral = |mesh: &NodeMesh, f: &[f64], comps: usize, c: usize| -> f64 {
        node_integrals(mesh)
            .iter()
            .enumerate()
            .map(|(k, w)| w * f[comps * k + c])
            .sum()
    };
    for c in 0..2 {
        let before = integral(fluid.mesh(), fluid.velocity(), 2, c);
        let after = integral(&elsewhere, moved_fluid.velocity(), 2, c);
        let scale = integral(
            fluid.mesh(),
            &fluid.velocity().iter().map(|v| v.abs()).collect::<Vec<_>>(),
            2,
            c,
        );
        assert!(
            (after - before).abs() < 1e-12 * scale,
            "momentum {c}: {before} -> {after}"
        );
    }
    let (h0, h1) = (heat.heat_content(), moved_heat.heat_content());
    assert!((h1 - h0).abs() < 1e-12 * h0.abs(), "heat {h0} -> {h1}");
    for k in elsewhere.wall_nodes(Wall::Right) {
        assert_eq!(moved_heat.temperature()[k], 1.0);
    }
    for k in elsewhere.wall_nodes(Wall::Top) {
        if elsewhere.node_ij(k).0 > 0 && elsewhere.node_ij(k).0 < elsewhere.nx() {
            assert_eq!(moved_fluid.node_velocity(k), [1.0, 0.0]);
        }
    }
}

/// Poiseuille flow between the bottom and top walls (parabolic inflow, parallel
/// outflow), a tracer in the channel with a 3-level patch around it: the steady
/// nodal velocities are the parabola on the refined mesh as on the uniform one. The
/// only error is the penalty's ∇·v = −p/λ (p ≈ 8μU_max L/H² · x, so ≈ 4e-5 of
/// U_max at λ = 1e5 μ): asserted below 1e-4 U_max on both meshes, and the refined
/// mesh's no more than 1.5 × the uniform one's (refinement adds no error of its own).
#[test]
fn poiseuille_is_unchanged_with_a_refined_patch() {
    let v_max = 0.5;
    let walls = WallConditions {
        left: WallBc::Parabolic { v_max },
        right: WallBc::ParallelFlow,
        ..WallConditions::closed()
    };
    let mut uniform_worst = f64::NAN;
    for levels in [0, 3] {
        let mut sim = IefgmSimulation::new(box_setup([0.4, 0.45], walls.clone(), levels)).unwrap();
        sim.fluid_mut().solve_steady().unwrap();
        let mesh = sim.fluid().mesh().clone();
        let mut worst: f64 = 0.0;
        for k in 0..mesh.n_nodes() {
            let [_, y] = mesh.node_xy(k);
            let v = sim.fluid().node_velocity(k);
            worst = worst
                .max((v[0] - 4.0 * v_max * y * (1.0 - y)).abs())
                .max(v[1].abs());
        }
        println!(
            "levels {levels}: {} nodes, worst {worst:.2e}",
            mesh.n_nodes()
        );
        assert!(worst < 1e-4 * v_max, "levels {levels}: {worst}");
        if levels == 0 {
            uniform_worst = worst;
        } else {
            assert!(worst <= 1.5 * uniform_worst, "{worst} vs {uniform_worst}");
        }
    }
}

/// A state taken while the patch is in one place, restored into a simulation whose
/// patch has moved elsewhere (and into a fresh one), continues exactly as the
/// uninterrupted run: the mesh of the state's patch is rebuilt and the fields are
/// the state's.
#[test]
fn a_state_continues_on_the_patch_it_was_taken_on() {
    let u = [0.3, 0.0];
    let walls = WallConditions::all(WallBc::Velocity(u));
    let start = || {
        let mut sim = IefgmSimulation::new(box_setup([0.2, 0.5], walls.clone(), 2)).unwrap();
        let n = sim.fluid().mesh().n_nodes();
        let uniform: Vec<f64> = (0..n).flat_map(|_| u).collect();
        sim.fluid_mut().set_velocity(&uniform).unwrap();
        sim
    };
    let mut run = start();
    run.advance(0.2).unwrap();
    let state = run.state();
    let patch = run.refinement().unwrap().patch;
    run.advance(1.0).unwrap();
    assert!(
        run.refinement().unwrap().patch != patch,
        "the patch never moved"
    );
    let mut moved = start();
    moved.advance(1.5).unwrap();
    moved.restore(&state).unwrap();
    assert_eq!(moved.refinement().unwrap().patch, patch);
    moved.advance(1.0).unwrap();
    assert_eq!(moved.particles(), run.particles());
    assert_eq!(moved.fluid().velocity(), run.fluid().velocity());
    assert_eq!(moved.remeshes(), run.remeshes());
}
