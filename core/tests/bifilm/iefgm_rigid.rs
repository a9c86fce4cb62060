//! The rigid mode's constraint (PHYSICS.md part B, (3.3)/(3.7) and (3.24)
//! generalised; `docs/NUMERICS.md`, "IEFGM coupling"): the added mass of the
//! start from rest against the method of images, the fluid outside the body
//! (creeping, and beside the body at Re ≈ 16), and the momentum balances of
//! the constrained step.

use castfmu_core::bifilm::iefgm::{CouplingMode, IefgmSetup, IefgmSimulation};
use castfmu_core::flow::{WallBc, WallConditions};
use castfmu_core::verification::disk::{added_mass_in_box, initial_acceleration, DiskCase};

/// The image sum reduces to the known limits (the derivation is in
/// `added_mass_in_box`): a cylinder at h = 3R from one wall of a box 200R
/// across moves normal to it with C_a = 1 + R²/(2h²) (the other walls are
/// ~100R away: ~1e-4 of the increment); midway in a channel of half-width
/// b = 5R, 200R long, C_a = 1 + π²R²/(6b²) (the end walls act through the
/// channel's exponentially decaying images, e^(−100π/5)). Tolerances 1e-3 and
/// 1e-5 of C_a − 1 leave a margin of ~10 over those remainders.
#[test]
fn added_mass_images_reduce_to_the_known_limits() {
    let r = 1e-3;
    let wall = added_mass_in_box(r, [100.0 * r, 3.0 * r], [200.0 * r, 200.0 * r]);
    let single = 1.0 / 18.0;
    assert!(((wall - 1.0) - single).abs() < 1e-3 * single, "{wall}");
    let channel = added_mass_in_box(r, [5.0 * r, 100.0 * r], [10.0 * r, 200.0 * r]);
    let faxen_like = std::f64::consts::PI.powi(2) / 150.0;
    assert!(
        ((channel - 1.0) - faxen_like).abs() < 1e-5 * faxen_like,
        "{channel}"
    );
    let case = DiskCase::table_3_1();
    let ca = added_mass_in_box(r, case.centre, case.domain);
    eprintln!(
        "C_a: single wall {wall:.5} ({:.5}), channel {channel:.5} ({:.5}), Table 3.1 box {ca:.5}",
        1.0 + single,
        1.0 + faxen_like
    );
    // The Table 3.1 box: side walls 4R away dominate, the top wall 4R above
    // adds a little less than alone (its images in the side walls oppose).
    assert!(
        ca > 1.0 + faxen_like && ca < 1.0 + faxen_like + 0.01,
        "{ca}"
    );
}

/// The Table 3.1 disk released from rest: one step of 1e-4 s. The viscous
/// layer √(νΔt) = 5 μm is 2 % of h_f and 0.5 % of R, so drag and history
/// forces are below 0.5 %; the penalty's compressibility ρR²/(λΔt) is 5e-5;
/// measured a/a₀ 0.976 / 0.974 / 0.971 at Δt = 1e-5 / 1e-4 / 1e-3 s on 41×81.
/// a₀ = (ρs − ρf) g/(ρs + C_a ρf) with the box's C_a = 1.067 (the walls take
/// 2.8 % off the unbounded 1.509 m/s², more than the tolerance, hence the
/// correction). Measured 0.974 and 1.009 of a₀ on 41×81 and 81×161 (the
/// penalty at every particle gave 0.686 and 0.839); tolerance 3 %, the
/// issue's requirement (over 9 positions of the disk on the mesh the ratio
/// stays within 0.974–0.979 and 1.009–1.015: not a lucky position).
#[test]
fn initial_acceleration_matches_the_added_mass() {
    let dt = 1e-4;
    for elements in [[41, 81], [81, 161]] {
        let case = DiskCase {
            elements,
            ..DiskCase::table_3_1()
        };
        let r = 0.5 * case.settling.diameter;
        let a0 = initial_acceleration(
            &case.settling,
            added_mass_in_box(r, case.centre, case.domain),
        );
        let mut sim = IefgmSimulation::new(case.setup().unwrap()).unwrap();
        let x0 = sim.particles().to_vec();
        let report = sim.step(dt).unwrap();
        let d = sim.diagnostics();
        let a = -d.velocity[1] / dt;
        eprintln!(
            "{}x{}: a = {a:.4} m/s2, a0 = {a0:.4} m/s2, ratio {:.4}; non-rigid {:.1e}, residual {:.1e}",
            elements[0],
            elements[1],
            a / a0,
            report.non_rigid,
            report.action_reaction_residual
        );
        assert!((a / a0 - 1.0).abs() < 0.03, "{elements:?}: {a} vs {a0}");
        // Rigid: the particles moved by one rigid motion (round-off of the
        // 1e-2 m coordinates, 1e-12 of the particle distances); the constraint
        // holds to O(1/κ), κ = 1e3; action–reaction to round-off.
        assert!(max_distance_change(&x0, sim.particles()) < 1e-12);
        assert!(report.non_rigid < 1e-2 && report.action_reaction_residual < 1e-10);
    }
}

/// Largest relative change of the pairwise particle distances.
fn max_distance_change(x0: &[[f64; 2]], x: &[[f64; 2]]) -> f64 {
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

/// Nodal fluid speed over the body's speed, mean and max by distance from the
/// body boundary in fluid spacings, bins (−∞, −½], (−½, 0], (0, ½], …, (2, 3],
/// leaving out the nodes within `rear` degrees of the axis behind the body.
fn speed_profile(sim: &IefgmSimulation, radius: f64, h: f64, rear: f64) -> Vec<(f64, f64, f64)> {
    let d = sim.diagnostics();
    let u = d.velocity[0].hypot(d.velocity[1]);
    let behind = [-d.velocity[0] / u, -d.velocity[1] / u];
    let edges = [f64::NEG_INFINITY, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 3.0];
    let mesh = sim.fluid().mesh();
    let mut bins = vec![(0.0, 0.0f64, 0usize); edges.len() - 1];
    for k in 0..mesh.n_nodes() {
        let p = mesh.node_xy(k);
        let r = [p[0] - d.centroid[0], p[1] - d.centroid[1]];
        let dist = r[0].hypot(r[1]);
        let cos = (r[0] * behind[0] + r[1] * behind[1]) / dist.max(1e-300);
        if cos > rear.to_radians().cos() {
            continue;
        }
        let s = (dist - radius) / h;
        let v = sim.fluid().node_velocity(k);
        let ratio = v[0].hypot(v[1]) / u;
        if let Some(b) = (0..bins.len()).find(|&b| s > edges[b] && s <= edges[b + 1]) {
            bins[b].0 += ratio;
            bins[b].1 = bins[b].1.max(ratio);
            bins[b].2 += 1;
        }
    }
    (0..bins.len())
        .map(|b| (edges[b + 1], bins[b].0 / bins[b].2.max(1) as f64, bins[b].1))
        .collect()
}

/// Runs `case` to `t_end` (s) and checks that no node beyond R + h_f/2 (and
/// outside `rear` degrees about the rear axis) is faster than the body.
fn check_outside_speeds(case: &DiskCase, t_end: f64, rear: f64, label: &str) {
    let mut sim = IefgmSimulation::new(case.setup().unwrap()).unwrap();
    sim.advance(t_end).unwrap();
    let h = case.domain[0] / case.elements[0] as f64;
    let profile = speed_profile(&sim, 0.5 * case.settling.diameter, h, rear);
    eprintln!(
        "{label} {}x{}, Re {:.1}: (r − R)/h_f ≤ edge: mean, max |v|/U",
        case.elements[0],
        case.elements[1],
        sim.diagnostics().reynolds
    );
    for (edge, mean, max) in &profile {
        eprintln!("  {edge:>5.1}: {mean:.3} {max:.3}");
    }
    for (edge, _, max) in &profile[3..] {
        assert!(
            *max <= 1.0,
            "{label} {:?}, bin to {edge}: {max}",
            case.elements
        );
    }
}

/// No fluid node farther than h_f/2 outside the body moves faster than the
/// body (bound 1: the claim itself), where that is the physics:
/// * creeping flow (the disk of `creeping_settling_converges_to_faxen`,
///   steady after ~1e-3 s, t = 0.02 s), in every direction: in Stokes flow
///   around a translating cylinder the lab-frame speed falls off from the
///   body. Measured max 0.972 and 0.987 on 41×81 and 81×161;
/// * the Table 3.1 disk at μ = 0.06 Pa s (Re ≈ 16, the regime), at
///   t = 0.15 s (98 % of its plateau speed), outside the 45° about the rear
///   axis: there the recirculating near wake of a cylinder at Re ≳ 6 does move
///   faster than the body in the lab frame (measured up to 1.06, all within
///   36° of the rear axis). Outside that sector measured max 0.909; the penalty at every particle gave 1.059 and 1.027
///   at (R, R + h/2] and (R + h/2, R + h] beside the body (the issue's
///   1.02–1.075: a ring of fluid dragged along).
#[test]
fn fluid_outside_never_outruns_the_body() {
    for elements in [[41, 81], [81, 161]] {
        let mut case = DiskCase::table_3_1();
        case.settling.mu = 2.0;
        case.centre = [0.005, 0.01];
        case.elements = elements;
        case.max_step = 5e-3;
        case.safety = 1.0;
        check_outside_speeds(&case, 0.02, 0.0, "creeping");
    }
    let mut case = DiskCase::table_3_1();
    case.settling.mu = 0.06;
    case.max_step = 2e-3;
    case.safety = 1.0;
    check_outside_speeds(&case, 0.15, 45.0, "Re 16, outside the rear 90 deg");
}

/// The constrained step balances momentum: in a box whose walls are all
/// traction-free (no wall takes momentum), the first step from rest (no
/// advection: a = vⁿ = 0) gives the fluid's momentum ∫ρf v plus the body's
/// excess m̃U exactly the impulse Δt m̃ g of the excess weight, and the
/// angular momentum about the box centre o, ∫ρf r × v + m̃ (c − o) × U + Ĩ ω,
/// exactly the torque impulse Δt (c − o) × m̃ g: the rows of the rigid motion
/// reproduce rigid fields, the constraint's forces have no resultant and no
/// moment, the viscous and penalty terms none either. ∫ by 2 × 2 Gauss per
/// element (exact for the bilinear v and r × v). Tolerance 1e-8 of the
/// impulse (times R for the angular one): the balance is exact in exact
/// arithmetic; the rows of the penalty λ∇·v that cancel in the sum are
/// λΔt/(ρf h_f²) ≈ 3e6 times the inertia rows, so the LU's round-off is
/// ≈ 3e6 ε ≈ 1e-9 of the impulse (measured 3e-10), bound 10 × that.
#[test]
fn first_step_balances_momentum_and_angular_momentum() {
    let mut case = DiskCase::table_3_1();
    case.centre = [0.0037, 0.013];
    let setup = IefgmSetup {
        walls: WallConditions::all(WallBc::TractionFree),
        ..case.setup().unwrap()
    };
    let rho_f = case.settling.rho_f;
    let r = 0.5 * case.settling.diameter;
    let mut sim = IefgmSimulation::new(setup).unwrap();
    // The load acts at the centroid cⁿ of the start of the step.
    let c0 = sim.diagnostics().centroid;
    let dt = 1e-3;
    sim.step(dt).unwrap();
    let o = [0.5 * case.domain[0], 0.5 * case.domain[1]];
    let (p_fluid, l_fluid) = fluid_momenta(&sim, o, rho_f);
    // The body: excess mass and moment of the particles, its rigid motion.
    let areas = sim.solid().particle_areas();
    let m: Vec<f64> = areas
        .iter()
        .map(|a| (case.settling.rho_s - rho_f) * a)
        .collect();
    let mass: f64 = m.iter().sum();
    let d = sim.diagnostics();
    let c = d.centroid;
    let x = sim.particles();
    let arm = [c0[0] - o[0], c0[1] - o[1]];
    let inertia: f64 = m
        .iter()
        .zip(x)
        .map(|(mi, p)| mi * ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)))
        .sum();
    let u = d.velocity;
    let p = [p_fluid[0] + mass * u[0], p_fluid[1] + mass * u[1]];
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    // (c^{n+1} − cⁿ) × U = Δt U × U = 0: either centroid for the body's part.
    let l = l_fluid + mass * cross(arm, u) + inertia * d.angular_velocity;
    let g = -case.settling.gravity;
    let impulse = dt * mass * g.abs();
    let torque = dt * mass * cross(arm, [0.0, g]);
    eprintln!(
        "momentum {p:?} against [0, {:.6e}] (relative error {:.1e}, {:.1e}), angular {l:.6e} against \
         {torque:.6e} (relative to the impulse x R: {:.1e})",
        dt * mass * g,
        p[0].abs() / impulse,
        (p[1] - dt * mass * g).abs() / impulse,
        (l - torque).abs() / (impulse * r)
    );
    assert!(p[0].abs() < 1e-8 * impulse, "{p:?}");
    assert!((p[1] - dt * mass * g).abs() < 1e-8 * impulse, "{p:?}");
    assert!((l - torque).abs() < 1e-8 * impulse * r, "{l} {torque}");
}

/// ∫ρf v dA and ∫ρf (r − o) × v dA over the fluid, 2 × 2 Gauss per element.
fn fluid_momenta(sim: &IefgmSimulation, o: [f64; 2], rho: f64) -> ([f64; 2], f64) {
    let g = 0.5 / 3f64.sqrt();
    let mesh = sim.fluid().mesh();
    let (mut p, mut l) = ([0.0; 2], 0.0);
    for e in 0..mesh.n_elements() {
        let (x0, y0, hx, hy) = mesh.element_box(e);
        for (sx, sy) in [(-g, -g), (g, -g), (g, g), (-g, g)] {
            let (x, y) = (x0 + (0.5 + sx) * hx, y0 + (0.5 + sy) * hy);
            let v = sim.fluid().velocity_at(x, y);
            let w = 0.25 * hx * hy * rho;
            p[0] += w * v[0];
            p[1] += w * v[1];
            l += w * ((x - o[0]) * v[1] - (y - o[1]) * v[0]);
        }
    }
    (p, l)
}

/// Issue 20's question asked of the elastic mode: does an elastic body's MLS
/// footprint drag the fluid outside it along? The Table 3.1 disk at Re ≈ 16 as in
/// [`fluid_outside_never_outruns_the_body`], elastic (Hooke, E = 1e5 Pa: nearly
/// rigid at this load, implicit), beside the rigid constraint. Measured (t = 0.15 s,
/// 41 × 81, outside the rear 90°), mean |v|/U by (r − R)/h_f:
///
/// | mode | (0, ½] | (½, 1] | (1, 1.5] | (1.5, 2] | Re |
/// |---|---|---|---|---|---|
/// | rigid (ring constraint) | 0.68 | 0.71 | 0.45 | 0.49 | 16.0 |
/// | elastic | 1.006 | 1.004 | 0.89 | 0.78 | 12.3 |
///
/// Yes: the elastic body still moves a ring of fluid 1.5 h_f thick with it — its
/// particles' f_int and implicit operator act through Φ, whose support reaches
/// R + 2 h_f, the over-constraint issue 20 removed from the rigid mode — and settles
/// 23 % slower than the rigid body. Not fixed: this test pins the finding (the
/// elastic ring within 2 % of the body's speed, Re at most 85 % of the rigid one),
/// so that a fix of the elastic coupling fails it and its doc is rewritten.
#[test]
fn the_elastic_footprint_drags_fluid_the_rigid_constraint_does_not() {
    let mut case = DiskCase::table_3_1();
    case.settling.mu = 0.06;
    case.max_step = 2e-3;
    case.safety = 1.0;
    case.scheme = castfmu_core::bifilm::iefgm::CouplingScheme::Implicit;
    let h = case.domain[0] / case.elements[0] as f64;
    let mut measured = Vec::new();
    for mode in [CouplingMode::Rigid, CouplingMode::Elastic] {
        let setup = IefgmSetup {
            mode,
            ..case.setup().unwrap()
        };
        let mut sim = IefgmSimulation::new(setup).unwrap();
        sim.advance(0.15).unwrap();
        let profile = speed_profile(&sim, 0.5 * case.settling.diameter, h, 45.0);
        eprintln!(
            "{mode:?} Re {:.1}: (r − R)/h_f ≤ edge: mean, max |v|/U",
            sim.diagnostics().reynolds
        );
        for (edge, mean, max) in &profile {
            eprintln!("  {edge:>5.1}: {mean:.3} {max:.3}");
        }
        measured.push((sim.diagnostics().reynolds, profile[2].1, profile[3].1));
    }
    let (rigid, elastic) = (measured[0], measured[1]);
    assert!(rigid.1 < 0.9 && rigid.2 < 0.9, "rigid: {rigid:?}");
    assert!(
        (elastic.1 - 1.0).abs() < 0.02 && (elastic.2 - 1.0).abs() < 0.02,
        "elastic: {elastic:?}"
    );
    assert!(
        elastic.0 < 0.85 * rigid.0,
        "Re elastic {} rigid {}",
        elastic.0,
        rigid.0
    );
}

/// A rigid implicit state round trip through serde JSON: restored into a fresh
/// simulation of the same setup, the run continues as the uninterrupted one bit for
/// bit (fluid velocities, centroid, body velocity). The step depends on the state
/// alone: a fresh LU every solve and the augmentation block's node set (history: it
/// is kept while it covers the constraint's footprint) carried in the state
/// (docs/NUMERICS.md "Sparse nodal systems"). The disk falls ≈ 2 fluid spacings
/// after the save, so the block is re-padded on the way (checked): the restored
/// node set is exercised, not just the first one.
#[test]
fn a_rigid_state_restores_and_continues_bit_for_bit() {
    let case = DiskCase {
        elements: [21, 41],
        max_step: 2e-3,
        safety: 1.0,
        ..DiskCase::table_3_1()
    };
    let mut sim = IefgmSimulation::new(case.setup().unwrap()).unwrap();
    sim.advance(0.03).unwrap();
    let json = serde_json::to_string(&sim.state()).unwrap();
    let state: castfmu_core::bifilm::iefgm::IefgmState = serde_json::from_str(&json).unwrap();
    assert!(!state.block_nodes.is_empty(), "the rigid step sets a block");
    let mut restored = IefgmSimulation::new(case.setup().unwrap()).unwrap();
    restored.restore(&state).unwrap();
    sim.advance(0.03).unwrap();
    restored.advance(0.03).unwrap();
    assert_ne!(
        sim.state().block_nodes,
        state.block_nodes,
        "the block moved with the disk after the save"
    );
    let (a, b) = (sim.diagnostics(), restored.diagnostics());
    assert_eq!(a.centroid, b.centroid);
    assert_eq!(a.velocity, b.velocity);
    assert_eq!(a.angular_velocity, b.angular_velocity);
    assert_eq!(a.substeps, b.substeps);
    assert_eq!(sim.fluid().velocity(), restored.fluid().velocity());
    assert_eq!(sim.state().block_nodes, restored.state().block_nodes);
    // Without the history (a state as written before it was stored) the run is the
    // same to the LU's round-off only: what this test holds is not vacuous.
    for forget in [0, 1] {
        let mut old = state.clone();
        if forget == 0 {
            old.block_nodes.clear();
        } else {
            old.ring_spacing = None;
        }
        let mut c = IefgmSimulation::new(case.setup().unwrap()).unwrap();
        c.restore(&old).unwrap();
        c.advance(0.03).unwrap();
        let (y, y_ref) = (c.diagnostics().centroid[1], a.centroid[1]);
        assert_ne!(y, y_ref, "forgetting history {forget} changed nothing");
        assert!((y - y_ref).abs() < 1e-9 * y_ref, "{y} vs {y_ref}");
    }
}
