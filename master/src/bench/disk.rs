//! `castfmu bench disk` and `castfmu bench creeping`: the rigid-disk IEFGM
//! studies (PHYSICS.md part B "Verification references"), built on
//! `castfmu_core::verification::disk` (the setup is built directly, not from a preset).

use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::verification::disk::{
    added_mass_in_box, drag_ode, faxen_settling_velocity, fit_tanh, initial_acceleration, run_disk,
    DiskCase, DiskRun, DragLaw, Settling,
};

use super::table::{BenchRow, BenchTable};

/// End time of the Table 3.1 runs (s) and the history sampling (s).
const T_END: f64 = 0.125;
const SAMPLE: f64 = 0.0125;

/// The balanced setting: Table 3.1 mesh 41 × 81, implicit rigid coupling,
/// Δt = min(2 ms, h_f/|v|max) (safety 1).
fn balanced() -> DiskCase {
    let mut case = DiskCase::table_3_1();
    case.max_step = 2e-3;
    case.safety = 1.0;
    case
}

fn mesh(case: &DiskCase) -> String {
    format!("{}x{}", case.elements[0], case.elements[1])
}

fn last(run: &DiskRun) -> f64 {
    *run.velocity.last().unwrap_or(&f64::NAN)
}

/// Rigid disk of Table 3.1: history against the ODEs, mesh and time-step
/// studies, terminal velocity, cost of the balanced setting.
pub fn disk() -> anyhow::Result<BenchTable> {
    let s = Settling::TABLE_3_1;
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let (base, walls) = timed_balanced()?;
    history_notes(&s, &base, &mut notes);
    start_from_rest(&mut rows, &mut notes)?;
    let extrapolated = mesh_study(&s, &base, &mut rows, &mut notes)?;
    time_step_study(&base, &mut rows, &mut notes)?;
    cost_of_balanced(&base, walls, extrapolated, &mut rows, &mut notes);
    super::fsi_cost::per_step_rows(&mut rows, &mut notes)?;
    Ok(BenchTable {
        name: "disk".into(),
        error_meaning: format!(
            "|v(t = {T_END} s) - extrapolated| / extrapolated (mesh rows: Richardson over meshes; time rows: over steps; \
             start rows: |a(first step) / a0 - 1|, a0 the wall-corrected potential-flow start)"
        ),
        rows,
        notes,
    })
}

/// The balanced setting, timed: its last run and the sorted wall times of 3.
fn timed_balanced() -> anyhow::Result<(DiskRun, [f64; 3])> {
    let mut walls = Vec::new();
    let mut base = None;
    for _ in 0..3 {
        let r = run_disk(&balanced(), T_END, SAMPLE)?;
        walls.push(r.wall);
        base = Some(r);
    }
    walls.sort_by(f64::total_cmp);
    let base = base.expect("three runs");
    Ok((base, [walls[0], walls[1], walls[2]]))
}

/// The velocity history of the balanced run beside the reference ODEs.
fn history_notes(s: &Settling, base: &DiskRun, notes: &mut Vec<String>) {
    let c1 = drag_ode(s, DragLaw::Constant(1.0), 0.0, &base.times);
    let white = drag_ode(s, DragLaw::White, 0.0, &base.times);
    let white_am = drag_ode(s, DragLaw::White, 1.0, &base.times);
    notes.push(
        "velocity history, balanced 41x81 (m/s, downward): t | IEFGM | ODE C_D=1 | ODE White | ODE White + added mass C_a=1"
            .to_string(),
    );
    for i in 0..base.times.len() {
        notes.push(format!(
            "  {:.4} | {:.5} | {:.5} | {:.5} | {:.5}",
            base.times[i], base.velocity[i], c1[i], white[i], white_am[i]
        ));
    }
}

/// The start from rest on the three meshes: one step of 1e-4 s (the viscous
/// layer √(νΔt) is 0.5 % of R), the acceleration against the potential-flow
/// a₀ = (ρs − ρf) g/(ρs + C_a ρf) with the box's C_a (method of images).
fn start_from_rest(rows: &mut Vec<BenchRow>, notes: &mut Vec<String>) -> anyhow::Result<()> {
    let dt = 1e-4;
    let mut ratios = Vec::new();
    for el in [[21, 41], [41, 81], [81, 161]] {
        let case = DiskCase {
            elements: el,
            ..balanced()
        };
        let s = case.settling;
        let c_a = added_mass_in_box(0.5 * s.diameter, case.centre, case.domain);
        let a0 = initial_acceleration(&s, c_a);
        let start = std::time::Instant::now();
        let mut sim = IefgmSimulation::new(case.setup()?)?;
        sim.step(dt)?;
        let a = -sim.diagnostics().velocity[1] / dt;
        rows.push(BenchRow {
            preset: "start".into(),
            mesh: mesh(&case),
            dt,
            error: (a / a0 - 1.0).abs(),
            wall_time: start.elapsed().as_secs_f64(),
            order: None,
        });
        ratios.push(format!("{a:.4} ({:.3} a0)", a / a0));
        if el == [41, 81] {
            notes.push(format!(
                "start from rest: a0 = (rho_s - rho_f) g / (rho_s + C_a rho_f) = {a0:.4} m/s2 with the box's C_a = {c_a:.4} \
                 (images; unbounded C_a = 1: {:.4} m/s2)",
                initial_acceleration(&s, 1.0)
            ));
        }
    }
    notes.push(format!(
        "  first-step acceleration (dt = {dt:.0e} s) on 21x41 / 41x81 / 81x161: {} m/s2",
        ratios.join(" / ")
    ));
    Ok(())
}

/// Mesh study at the balanced step rule: three meshes (ratio 2), the observed order,
/// Richardson extrapolation and the tanh fits; returns the extrapolated velocity.
fn mesh_study(
    s: &Settling,
    base: &DiskRun,
    rows: &mut Vec<BenchRow>,
    notes: &mut Vec<String>,
) -> anyhow::Result<f64> {
    let mut mesh_runs = Vec::new();
    for el in [[21, 41], [41, 81], [81, 161]] {
        let mut case = balanced();
        case.elements = el;
        let r = if el == [41, 81] {
            base.clone()
        } else {
            run_disk(&case, T_END, SAMPLE)?
        };
        mesh_runs.push((case, r));
    }
    let v: Vec<f64> = mesh_runs.iter().map(|(_, r)| last(r)).collect();
    // Observed order from three meshes (ratio 2) and Richardson extrapolation.
    let order = ((v[1] - v[0]) / (v[2] - v[1])).abs().log2();
    let extrapolated = v[2] + (v[2] - v[1]) / (2f64.powf(order) - 1.0);
    for (k, (case, r)) in mesh_runs.iter().enumerate() {
        rows.push(BenchRow {
            preset: "mesh".into(),
            mesh: mesh(case),
            dt: case.max_step,
            error: (last(r) - extrapolated).abs() / extrapolated,
            wall_time: r.wall,
            order: (k == 2).then_some(order),
        });
    }
    notes.push(format!(
        "mesh study, v(t = {T_END} s): {:.5} / {:.5} / {:.5} m/s (21x41 / 41x81 / 81x161), observed order {order:.2}, \
         Richardson extrapolation {extrapolated:.5} m/s",
        v[0], v[1], v[2]
    ));
    let mut fits = Vec::new();
    for (case, r) in &mesh_runs {
        let (vt, tau, rms) = fit_tanh(&r.times, &r.velocity);
        fits.push(vt);
        notes.push(format!(
            "  {}: tanh fit v_t = {vt:.5} m/s, tau = {tau:.4} s (rms {rms:.1e}); max Re {:.0}; max non-rigid fraction {:.1e}; \
             action-reaction residual <= {:.1e}",
            mesh(case),
            r.max_reynolds,
            r.max_non_rigid,
            r.max_residual
        ));
    }
    let vt_ext = fits[2] + (fits[2] - fits[1]) / (2f64.powf(order) - 1.0);
    notes.push(format!(
        "terminal velocity (tanh fit): {:.4} m/s on 81x161, extrapolated {vt_ext:.4} m/s, discretisation error of the \
         81x161 value ~ {:.4} m/s; references: ODE C_D = 1 {:.4}, ODE White {:.4} m/s (unconfined); thesis 0.118 (IEFGM, \
         rigid = mean velocity) and 0.105 (C_D = 1)",
        fits[2],
        (vt_ext - fits[2]).abs(),
        s.terminal_velocity(DragLaw::Constant(1.0)),
        s.terminal_velocity(DragLaw::White)
    ));
    Ok(extrapolated)
}

/// Time-step study on 41x81: three maximum steps (ratio 2) and the observed order.
fn time_step_study(
    base: &DiskRun,
    rows: &mut Vec<BenchRow>,
    notes: &mut Vec<String>,
) -> anyhow::Result<()> {
    let mut time_v = Vec::new();
    for dt in [4e-3, 2e-3, 1e-3] {
        let mut case = balanced();
        case.max_step = dt;
        case.safety = 1.0;
        let r = if dt == 2e-3 {
            base.clone()
        } else {
            run_disk(&case, T_END, SAMPLE)?
        };
        time_v.push((case, r));
    }
    let tv: Vec<f64> = time_v.iter().map(|(_, r)| last(r)).collect();
    let t_order = ((tv[1] - tv[0]) / (tv[2] - tv[1])).abs().log2();
    let t_ext = tv[2] + (tv[2] - tv[1]) / (2f64.powf(t_order) - 1.0);
    for (k, (case, r)) in time_v.iter().enumerate() {
        rows.push(BenchRow {
            preset: "time".into(),
            mesh: mesh(case),
            dt: case.max_step,
            error: (last(r) - t_ext).abs() / t_ext,
            wall_time: r.wall,
            order: (k == 2).then_some(t_order),
        });
    }
    notes.push(format!(
        "time-step study 41x81, v(t = {T_END} s): {:.5} / {:.5} / {:.5} m/s (max step 4 / 2 / 1 ms, {} / {} / {} steps), \
         observed order {t_order:.2}",
        tv[0], tv[1], tv[2], time_v[0].1.steps, time_v[1].1.steps, time_v[2].1.steps
    ));
    Ok(())
}

/// The balanced row (median wall of 3) and where its time goes.
fn cost_of_balanced(
    base: &DiskRun,
    walls: [f64; 3],
    extrapolated: f64,
    rows: &mut Vec<BenchRow>,
    notes: &mut Vec<String>,
) {
    let wall = walls[1];
    let steps = base.steps as f64;
    let other = base.wall - base.lu - base.assembly;
    rows.push(BenchRow {
        preset: "balanced".into(),
        mesh: mesh(&balanced()),
        dt: balanced().max_step,
        error: (last(base) - extrapolated).abs() / extrapolated,
        wall_time: wall,
        order: None,
    });
    notes.push(format!(
        "balanced to t = {T_END} s: median wall {wall:.2} s of 3 ({:.2}/{:.2}/{:.2}), {} steps, {:.1} ms/step, {} fluid dofs, \
         {:.2} us per dof-step; time: fluid LU {:.0} %, fluid assembly {:.0} %, coupling (MLS map, footprint block, \
         symbolic LU when the footprint moves) {:.0} %",
        walls[0],
        walls[1],
        walls[2],
        base.steps,
        1e3 * base.wall / steps,
        base.dofs,
        1e6 * base.wall / (steps * base.dofs as f64),
        100.0 * base.lu / base.wall,
        100.0 * base.assembly / base.wall,
        100.0 * other / base.wall
    ));
}

/// Creeping flow (μ = 2 Pa s, Re ≈ 0.03): settling velocity against Faxén's
/// wall-corrected drag on a cylinder midway between walls 10 mm apart.
pub fn creeping() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut values = Vec::new();
    for el in [[21, 41], [41, 81], [81, 161]] {
        let case = creeping_case(el);
        let faxen = faxen_settling_velocity(&case.settling, case.domain[0]);
        let r = run_disk(&case, 0.1, 0.02)?;
        let v = last(&r);
        values.push(v);
        rows.push(BenchRow {
            preset: "creeping".into(),
            mesh: mesh(&case),
            dt: case.max_step,
            error: (v - faxen).abs() / faxen,
            wall_time: r.wall,
            order: None,
        });
        notes.push(format!(
            "  {}: v = {v:.5e} m/s, Faxen {faxen:.5e} m/s, ratio {:.4}, Re {:.3}, history {:?}",
            mesh(&case),
            v / faxen,
            r.max_reynolds,
            r.velocity
        ));
    }
    let order = ((values[1] - values[0]) / (values[2] - values[1]))
        .abs()
        .log2();
    let ext = values[2] + (values[2] - values[1]) / (2f64.powf(order) - 1.0);
    let faxen = faxen_settling_velocity(&creeping_case([41, 81]).settling, 0.01);
    notes.push(format!(
        "observed order {order:.2}; Richardson extrapolation {ext:.5e} m/s = {:.4} x Faxen",
        ext / faxen
    ));
    Ok(BenchTable {
        name: "creeping".into(),
        error_meaning: "|v - v_Faxen| / v_Faxen at t = 0.1 s (steady)".into(),
        rows,
        notes,
    })
}

/// Table 3.1 disk with μ = 2 Pa s, centred in the box (end walls 1 W away).
pub fn creeping_case(elements: [usize; 2]) -> DiskCase {
    let mut case = DiskCase::table_3_1();
    case.settling.mu = 2.0;
    case.centre = [0.005, 0.01];
    case.elements = elements;
    case.max_step = 5e-3;
    case.safety = 1.0;
    case
}

/// Wachs (2009), Computers & Fluids 38, 1608–1628 (DEM-DLM/FD; the 2D
/// cylinder-settling case after Yu et al. 2002, also the Basilisk
/// `cylinder-confined-settling` test): a cylinder settling in a channel of
/// width W = 4d at density ratio ρs/ρf = 1.5 with Re_ref = u_ref d/ν = 346.8,
/// u_ref = √(πd/2 (ρs/ρf − 1) g): steady settling Reynolds number 259.5 and
/// C_D = 1.785. Here in SI with d = 2 mm, g = 9.81, ρf = 1000 (ν from
/// Re_ref), released on the axis 16 d above the bottom of an 8 × 40 mm box.
const WACHS_RE: f64 = 259.5;
const WACHS_CD: f64 = 1.785;

/// The Wachs (2009) r = 1.5 case on an `nx × ny` mesh.
pub fn wachs_case(elements: [usize; 2]) -> DiskCase {
    let (d, g, rho_f, r) = (2e-3, 9.81, 1000.0, 1.5);
    let u_ref = (std::f64::consts::PI * d / 2.0 * (r - 1.0) * g).sqrt();
    let nu = u_ref * d / 346.8;
    let mut case = DiskCase::table_3_1();
    case.settling = Settling {
        rho_f,
        mu: nu * rho_f,
        rho_s: r * rho_f,
        diameter: d,
        gravity: g,
    };
    case.domain = [4.0 * d, 20.0 * d];
    case.centre = [2.0 * d, 16.0 * d];
    case.elements = elements;
    case.max_step = 2e-3;
    case.safety = 1.0;
    case
}

/// Published sedimentation benchmark: steady settling Reynolds number and
/// drag coefficient beside Wachs (2009).
pub fn sedimentation() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut res = Vec::new();
    for el in [[20, 100], [30, 150], [40, 200]] {
        let case = wachs_case(el);
        let s = case.settling;
        let r = run_disk(&case, 0.3, 0.01)?;
        let (i, v_max) =
            r.velocity.iter().enumerate().fold(
                (0, 0.0f64),
                |(j, m), (k, &v)| if v > m { (k, v) } else { (j, m) },
            );
        let re = s.rho_f * v_max * s.diameter / s.mu;
        // C_D from the force balance at the plateau: (ρs−ρf) g πd²/4 = ½ρf C_D v² d.
        let cd = (s.rho_s - s.rho_f) * s.gravity * std::f64::consts::PI * s.diameter
            / (2.0 * s.rho_f * v_max * v_max);
        res.push(re);
        rows.push(BenchRow {
            preset: "wachs2009".into(),
            mesh: mesh(&case),
            dt: case.max_step,
            error: (re - WACHS_RE).abs() / WACHS_RE,
            wall_time: r.wall,
            order: None,
        });
        notes.push(format!(
            "  {}: d/h = {:.1}, max settling velocity {v_max:.5} m/s at t = {:.2} s (height {:.1} d), Re = {re:.1}, \
             C_D = {cd:.3}; {} steps; history {:?}",
            mesh(&case),
            s.diameter / (case.domain[0] / el[0] as f64),
            r.times[i],
            r.height[i] / s.diameter,
            r.steps,
            r.velocity.iter().step_by(3).map(|v| (v * 1e4).round() / 1e4).collect::<Vec<_>>()
        ));
    }
    // Spacing ratios 1.5 : 1.33; first-order extrapolation in h.
    let (h1, h2) = (1.0 / 30.0, 1.0 / 40.0);
    let ext = res[2] + (res[2] - res[1]) * h2 / (h1 - h2);
    notes.push(format!(
        "Wachs (2009) r = 1.5, W/d = 4: Re = {WACHS_RE}, C_D = {WACHS_CD}; IEFGM first-order extrapolation in h: Re = {ext:.1} \
         ({:+.1} %)",
        100.0 * (ext - WACHS_RE) / WACHS_RE
    ));
    Ok(BenchTable {
        name: "sedimentation".into(),
        error_meaning:
            "|Re_max - 259.5| / 259.5 (Wachs 2009, settling cylinder, W = 4d, rho_s/rho_f = 1.5)"
                .into(),
        rows,
        notes,
    })
}
