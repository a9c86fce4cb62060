//! `castfmu bench softdisk | stability | modes`: the soft-body, stability and cost
//! studies on the Table 3.1 scenes (PHYSICS.md part B, "Cases") built through
//! `BifilmConfig::setup`.
//!
//! * `softdisk`: the soft disk (d = 2 mm, E = 3000 Pa) to t = 0.125 s for both
//!   material models and both coupling schemes: largest |ΔA/A0| over the run and
//!   the frontal width at t = 0.075 s beside the thesis's 4.46 mm; the soft square
//!   (1.5 mm, 121 particles) to t = 0.0875 s: fall speed beside the thesis's
//!   ≈ 0.1 m/s and the corner displacements relative to the centroid.
//! * `stability`: E 10 Pa–1e6 Pa, ρs/ρf 1.0–3, μ 2e-4–2 Pa s, one at a time around
//!   the soft disk plus corners, every mode and scheme, on the fast preset to a
//!   fixed short end time: what runs (with the conservation figures), what stops
//!   (with the error text), and the largest fixed step that still runs.
//! * `modes`: tracer vs rigid vs elastic on the soft-disk scene, medians of 3.

use std::time::Instant;

use anyhow::Context;
use castfmu_core::bifilm::iefgm::{Diagnostics, IefgmSimulation};
use castfmu_core::bifilm::{BifilmConfig, MaterialKind, ModeKind, SchemeKind};
use castfmu_core::config::Preset;

use super::table::{BenchRow, BenchTable};
use super::timing::median_run;

const SOFT_DISK: &str = include_str!("../../../scenes/bifilm-soft-disk.toml");
const SOFT_SQUARE: &str = include_str!("../../../scenes/bifilm-soft-square.toml");

/// Thesis ch. III figures (PHYSICS.md part B, Cases).
const THESIS_WIDTH: f64 = 4.46e-3;
const THESIS_SQUARE_SPEED: f64 = 0.1;

/// What one bounded run did.
#[derive(Debug, Clone)]
pub struct CaseRun {
    /// Time reached (s).
    pub reached: f64,
    /// Internal steps taken.
    pub steps: u64,
    /// The error text when the run stopped early (solver error or step cap).
    pub error: Option<String>,
    /// Wall time (s).
    pub wall: f64,
    /// Largest action–reaction residual (relative) over the steps.
    pub max_residual: f64,
    /// Largest |ΔA/A0| over the steps.
    pub max_area_change: f64,
    /// Largest E / (E0 + max(W, 0)) over the steps (the solver refuses > 1.5).
    pub max_energy_ratio: f64,
    /// Any non-finite diagnostic output after a completed step.
    pub non_finite: bool,
    /// Largest step taken (s).
    pub max_dt: f64,
    /// Diagnostics at the requested sample times (those reached).
    pub samples: Vec<(f64, Diagnostics)>,
}

fn finite(d: &Diagnostics) -> bool {
    let v = [
        d.centroid[0],
        d.centroid[1],
        d.velocity[0],
        d.velocity[1],
        d.rotation,
        d.angular_velocity,
        d.area,
        d.area_change,
        d.frontal_width,
        d.max_strain,
        d.fluid_max_speed,
        d.reynolds,
        d.action_reaction_residual,
    ];
    v.iter().all(|x| x.is_finite())
}

/// Runs `sim` to `t_end` with the scheme's own step (`fixed = None`) or steps of
/// at most `fixed`, stopping after `max_steps` steps (no hang), sampling the
/// diagnostics at `samples` (s).
pub fn run_bounded(
    sim: &mut IefgmSimulation,
    t_end: f64,
    fixed: Option<f64>,
    max_steps: u64,
    samples: &[f64],
) -> CaseRun {
    let start = Instant::now();
    let mut run = CaseRun {
        reached: sim.time(),
        steps: 0,
        error: None,
        wall: 0.0,
        max_residual: 0.0,
        max_area_change: 0.0,
        max_energy_ratio: 0.0,
        non_finite: false,
        max_dt: 0.0,
        samples: Vec::new(),
    };
    let mut targets: Vec<f64> = samples.iter().copied().filter(|&t| t < t_end).collect();
    targets.push(t_end);
    'outer: for target in targets {
        while target - sim.time() > 1e-12 * target {
            if run.steps >= max_steps {
                run.error = Some(format!(
                    "step cap: {max_steps} steps reached at t = {:.4e} s (step {:.3e} s)",
                    sim.time(),
                    sim.stable_step()
                ));
                break 'outer;
            }
            let remaining = target - sim.time();
            let limit = fixed.unwrap_or_else(|| sim.stable_step());
            let n = (remaining / limit * (1.0 - 1e-9)).ceil().max(1.0);
            let dt = remaining / n;
            match sim.step(dt) {
                Ok(r) => {
                    run.steps += 1;
                    run.max_dt = run.max_dt.max(dt);
                    run.max_residual = run.max_residual.max(r.action_reaction_residual);
                    if r.energy_budget > 0.0 {
                        run.max_energy_ratio = run.max_energy_ratio.max(r.energy / r.energy_budget);
                    }
                    let d = sim.diagnostics();
                    run.non_finite |= !finite(&d);
                    run.max_area_change = run.max_area_change.max(d.area_change.abs());
                }
                Err(e) => {
                    run.error = Some(e.to_string());
                    break 'outer;
                }
            }
        }
        run.samples.push((sim.time(), sim.diagnostics()));
    }
    run.reached = sim.time();
    run.wall = start.elapsed().as_secs_f64();
    run
}

fn scene(text: &str) -> anyhow::Result<BifilmConfig> {
    BifilmConfig::from_toml_str(text).context("bundled bifilm scene")
}

fn sim_of(cfg: &BifilmConfig) -> anyhow::Result<IefgmSimulation> {
    let setup = cfg
        .setup()
        .with_context(|| format!("setup of {:?}", cfg.coupling))?;
    IefgmSimulation::new(setup).context("IefgmSimulation::new")
}

fn material_name(m: MaterialKind) -> &'static str {
    match m {
        MaterialKind::Hooke => "hooke",
        MaterialKind::NeoHooke => "neohooke",
    }
}

fn scheme_name(s: SchemeKind) -> &'static str {
    match s {
        SchemeKind::Explicit => "expl",
        SchemeKind::Implicit => "impl",
    }
}

fn mode_name(m: ModeKind) -> &'static str {
    match m {
        ModeKind::Tracer => "tracer",
        ModeKind::Rigid => "rigid",
        ModeKind::Elastic => "elastic",
        ModeKind::Fixed => "fixed",
    }
}

fn mesh_of(cfg: &BifilmConfig) -> String {
    let n = cfg.numerics();
    format!("{}x{}", n.nx, n.ny)
}

/// Diagnostics sampled closest to `t`.
fn at(run: &CaseRun, t: f64) -> Option<&Diagnostics> {
    run.samples
        .iter()
        .find(|(s, _)| (s - t).abs() < 1e-9)
        .map(|(_, d)| d)
}

/// Soft disk and soft square of Table 3.1.
pub fn softdisk() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = vec![format!(
        "soft disk (scenes/bifilm-soft-disk.toml: d = 2 mm, rho_s 12000, E 3000 Pa, nu 0.3, 41x81), to t = 0.125 s; \
         thesis width at t = 0.075 s: {:.2} mm (updated-Lagrangian Hooke, rigid-average coupling)",
        THESIS_WIDTH * 1e3
    )];
    notes.push(
        "  model/scheme | steps | width(0.075) mm | width(0.125) mm | max|dA/A0| to 0.075 | to 0.125 | fall speed 0.075 m/s | \
         max strain 0.075 | max residual | max E/budget | wall s"
            .into(),
    );
    for material in [MaterialKind::Hooke, MaterialKind::NeoHooke] {
        for scheme in [SchemeKind::Explicit, SchemeKind::Implicit] {
            let mut cfg = scene(SOFT_DISK)?;
            cfg.solid.material = material;
            cfg.coupling.scheme = scheme;
            let mut sim = sim_of(&cfg)?;
            let mut to_075 = run_bounded(&mut sim, 0.075, None, 20_000, &[]);
            let area_075 = to_075.max_area_change;
            let d075 = at(&to_075, 0.075).copied();
            let rest = if to_075.error.is_none() {
                run_bounded(&mut sim, 0.125, None, 20_000, &[])
            } else {
                to_075.clone()
            };
            to_075.steps += if to_075.error.is_none() {
                rest.steps
            } else {
                0
            };
            let label = format!("{}-{}", material_name(material), scheme_name(scheme));
            let wall = to_075.wall
                + if to_075.error.is_none() {
                    rest.wall
                } else {
                    0.0
                };
            let max_area = area_075.max(rest.max_area_change);
            let width = |d: Option<&Diagnostics>| d.map_or(f64::NAN, |d| d.frontal_width * 1e3);
            notes.push(format!(
                "  {label:<14} | {} | {:.3} | {:.3} | {:.2e} | {:.2e} | {:.4} | {:.3} | {:.1e} | {:.3} | {:.1}{}",
                to_075.steps,
                width(d075.as_ref()),
                width(rest.samples.last().map(|(_, d)| d)),
                area_075,
                max_area,
                d075.map_or(f64::NAN, |d| -d.velocity[1]),
                d075.map_or(f64::NAN, |d| d.max_strain),
                to_075.max_residual.max(rest.max_residual),
                to_075.max_energy_ratio.max(rest.max_energy_ratio),
                wall,
                rest.error
                    .as_ref()
                    .map_or(String::new(), |e| format!(" STOPPED: {e}"))
            ));
            rows.push(BenchRow {
                preset: label,
                mesh: mesh_of(&cfg),
                dt: to_075.max_dt.max(rest.max_dt),
                error: max_area,
                wall_time: wall,
                order: None,
            });
        }
    }

    // The same scene with a rigid body (implicit), for the fall speed.
    let mut cfg = scene(SOFT_DISK)?;
    cfg.coupling.mode = ModeKind::Rigid;
    cfg.coupling.scheme = SchemeKind::Implicit;
    let mut sim = sim_of(&cfg)?;
    let rigid = run_bounded(&mut sim, 0.075, None, 20_000, &[]);
    let v_rigid = at(&rigid, 0.075).map_or(f64::NAN, |d| -d.velocity[1]);
    notes.push(format!(
        "  rigid-impl (same scene, rigid body) | {} | 2.000 | - | - | - | {v_rigid:.4} | 0 | {:.1e} | {:.3} | {:.1}",
        rigid.steps, rigid.max_residual, rigid.max_energy_ratio, rigid.wall
    ));
    // Cauchy-number estimate of the deformation: the loads on the disk are
    // the excess weight per area (ρs − ρf) g d and the dynamic pressure ½ρf v²;
    // against E they give the strain scale.
    let load = (cfg.solid.density - cfg.fluid.density) * 9.81 * cfg.solid.size;
    let dynamic = 0.5 * cfg.fluid.density * v_rigid * v_rigid;
    notes.push(format!(
        "  strain scale: (rho_s - rho_f) g d = {load:.0} Pa, 0.5 rho_f v^2 = {dynamic:.0} Pa against E = {:.0} Pa: \
         eps ~ {:.1} %, a width change ~ {:.3} mm; the thesis's 4.46 mm is a 123 % change of the 2 mm diameter",
        cfg.solid.youngs_modulus,
        100.0 * (load + dynamic) / cfg.solid.youngs_modulus,
        1e3 * cfg.solid.size * (load + dynamic) / cfg.solid.youngs_modulus
    ));

    // Soft square.
    notes.push(
        "soft square (scenes/bifilm-soft-square.toml: 1.5 mm, 121 particles, E 3000 Pa), t = 0.0875 s; thesis v ~ 0.1 m/s, \
         corners swept back"
            .into(),
    );
    notes.push(
        "  model/scheme | steps | v(0.0875) m/s | max|dA/A0| | corner displacement relative to the centroid (um): \
         bottom-left, bottom-right, top-left, top-right (dx, dy); swept back = bottom corners dy > 0 | wall s"
            .into(),
    );
    for material in [MaterialKind::Hooke, MaterialKind::NeoHooke] {
        for scheme in [SchemeKind::Explicit, SchemeKind::Implicit] {
            let mut cfg = scene(SOFT_SQUARE)?;
            cfg.solid.material = material;
            cfg.coupling.scheme = scheme;
            let mut sim = sim_of(&cfg)?;
            let r = run_bounded(&mut sim, 0.0875, None, 20_000, &[]);
            let v = at(&r, 0.0875).map_or(f64::NAN, |d| -d.velocity[1]);
            let corners = corner_displacements(&sim);
            let label = format!("sq-{}-{}", material_name(material), scheme_name(scheme));
            notes.push(format!(
                "  {label:<17} | {} | {v:.4} | {:.2e} | {} | {:.1}{}",
                r.steps,
                r.max_area_change,
                corners
                    .iter()
                    .map(|c| format!("({:+.1}, {:+.1})", c[0] * 1e6, c[1] * 1e6))
                    .collect::<Vec<_>>()
                    .join(" "),
                r.wall,
                r.error
                    .as_ref()
                    .map_or(String::new(), |e| format!(" STOPPED: {e}"))
            ));
            rows.push(BenchRow {
                preset: label,
                mesh: mesh_of(&cfg),
                dt: r.max_dt,
                error: (v - THESIS_SQUARE_SPEED).abs() / THESIS_SQUARE_SPEED,
                wall_time: r.wall,
                order: None,
            });
        }
    }
    Ok(BenchTable {
        name: "softdisk".into(),
        error_meaning:
            "disk rows: max |A - A0|/A0 over 0..0.125 s; sq rows: |v(0.0875 s) - 0.1| / 0.1 \
                        (thesis figure)"
                .into(),
        rows,
        notes,
    })
}

/// Displacement of the four corner particles of a square relative to the
/// centroid, (x_c − x̄) − (X_c − X̄) (m): bottom-left, bottom-right, top-left,
/// top-right (corners = extreme reference x ± y).
pub fn corner_displacements(sim: &IefgmSimulation) -> [[f64; 2]; 4] {
    let reference = sim.solid().reference_positions();
    let x = sim.particles();
    let areas = sim.solid().particle_areas();
    let total: f64 = areas.iter().sum();
    let mut c0 = [0.0; 2];
    let mut c = [0.0; 2];
    for ((a, p0), p) in areas.iter().zip(reference).zip(x) {
        for k in 0..2 {
            c0[k] += a * p0[k] / total;
            c[k] += a * p[k] / total;
        }
    }
    let pick = |score: &dyn Fn(&[f64; 2]) -> f64| {
        (0..reference.len())
            .max_by(|&a, &b| score(&reference[a]).total_cmp(&score(&reference[b])))
            .unwrap_or(0)
    };
    let corners = [
        pick(&|p| -p[0] - p[1]),
        pick(&|p| p[0] - p[1]),
        pick(&|p| -p[0] + p[1]),
        pick(&|p| p[0] + p[1]),
    ];
    corners.map(|i| {
        [
            (x[i][0] - c[0]) - (reference[i][0] - c0[0]),
            (x[i][1] - c[1]) - (reference[i][1] - c0[1]),
        ]
    })
}

/// End time of the stability runs (s) and the step cap of each run.
const STABILITY_END: f64 = 0.025;
const STABILITY_CAP: u64 = 4000;

/// One parameter point of the stability study.
#[derive(Debug, Clone, Copy)]
pub struct StabilityPoint {
    /// Label.
    pub name: &'static str,
    /// Young's modulus (Pa).
    pub youngs: f64,
    /// ρs/ρf.
    pub ratio: f64,
    /// μ (Pa s).
    pub viscosity: f64,
}

/// One at a time around the soft disk (E 3000 Pa, ρs/ρf = 12000/8800, μ 2e-3),
/// then four corners of the box.
pub const STABILITY_POINTS: &[StabilityPoint] = &[
    StabilityPoint {
        name: "base",
        youngs: 3000.0,
        ratio: 12000.0 / 8800.0,
        viscosity: 2e-3,
    },
    StabilityPoint {
        name: "E-low",
        youngs: 10.0,
        ratio: 12000.0 / 8800.0,
        viscosity: 2e-3,
    },
    StabilityPoint {
        name: "E-high",
        youngs: 1e6,
        ratio: 12000.0 / 8800.0,
        viscosity: 2e-3,
    },
    StabilityPoint {
        name: "r-1.0",
        youngs: 3000.0,
        ratio: 1.0,
        viscosity: 2e-3,
    },
    StabilityPoint {
        name: "r-3",
        youngs: 3000.0,
        ratio: 3.0,
        viscosity: 2e-3,
    },
    StabilityPoint {
        name: "mu-low",
        youngs: 3000.0,
        ratio: 12000.0 / 8800.0,
        viscosity: 2e-4,
    },
    StabilityPoint {
        name: "mu-high",
        youngs: 3000.0,
        ratio: 12000.0 / 8800.0,
        viscosity: 2.0,
    },
    StabilityPoint {
        name: "Elo-r3-mulo",
        youngs: 10.0,
        ratio: 3.0,
        viscosity: 2e-4,
    },
    StabilityPoint {
        name: "Ehi-r3-mulo",
        youngs: 1e6,
        ratio: 3.0,
        viscosity: 2e-4,
    },
    StabilityPoint {
        name: "Elo-r1-muhi",
        youngs: 10.0,
        ratio: 1.0,
        viscosity: 2.0,
    },
    StabilityPoint {
        name: "Ehi-r1-muhi",
        youngs: 1e6,
        ratio: 1.0,
        viscosity: 2.0,
    },
];

/// The stability configuration: the soft disk on the fast preset (21 × 41,
/// 91 particles) with the point's E, ρs and μ.
pub fn stability_config(
    p: &StabilityPoint,
    mode: ModeKind,
    scheme: SchemeKind,
) -> anyhow::Result<BifilmConfig> {
    let mut cfg = scene(SOFT_DISK)?;
    cfg.numerics.preset = Preset::Fast;
    cfg.mesh.nx = None;
    cfg.mesh.ny = None;
    cfg.solid.rings = None;
    cfg.solid.youngs_modulus = p.youngs;
    cfg.solid.density = p.ratio * cfg.fluid.density;
    cfg.fluid.viscosity = p.viscosity;
    cfg.coupling.mode = mode;
    cfg.coupling.scheme = scheme;
    cfg.validate().context("stability point")?;
    Ok(cfg)
}

/// Stability at the extremes.
pub fn stability() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = vec![
        format!(
            "soft disk on the fast preset (21x41, 91 particles), from rest to t = {STABILITY_END} s, each run capped at \
             {STABILITY_CAP} steps; auto = the scheme's own step (stable_step), largest stable = largest fixed step \
             auto x 2^k (k = 1..) that still reaches the end time (halving from auto when auto fails)"
        ),
        "  point | E Pa | rho_s/rho_f | mu Pa s | mode-scheme | auto: steps, outcome | max residual | max|dA/A0| | max \
         E/budget | NaN | largest stable fixed step s | first failing step: error | wall s"
            .into(),
    ];
    for p in STABILITY_POINTS {
        for mode in [ModeKind::Tracer, ModeKind::Rigid, ModeKind::Elastic] {
            for scheme in [SchemeKind::Explicit, SchemeKind::Implicit] {
                let start = Instant::now();
                let cfg = stability_config(p, mode, scheme)?;
                let mut sim = match sim_of(&cfg) {
                    Ok(s) => s,
                    Err(e) => {
                        notes.push(format!(
                            "  {} {}-{}: setup refused: {e:#}",
                            p.name,
                            mode_name(mode),
                            scheme_name(scheme)
                        ));
                        continue;
                    }
                };
                let fresh = sim.clone();
                let auto_dt = sim.stable_step();
                let run = run_bounded(&mut sim, STABILITY_END, None, STABILITY_CAP, &[]);
                // Step search with fixed steps.
                let mut largest = None;
                let mut failing: Option<(f64, String)> = None;
                if run.error.is_none() {
                    largest = Some(run.max_dt);
                    let mut dt = run.max_dt;
                    while dt * 2.0 <= STABILITY_END / 2.0 {
                        dt *= 2.0;
                        let mut s = fresh.clone();
                        let r = run_bounded(&mut s, STABILITY_END, Some(dt), STABILITY_CAP, &[]);
                        if r.non_finite {
                            failing = Some((dt, "NaN in the outputs".into()));
                            break;
                        }
                        match r.error {
                            None => largest = Some(dt),
                            Some(e) => {
                                failing = Some((dt, e));
                                break;
                            }
                        }
                    }
                } else {
                    let mut dt = auto_dt;
                    for _ in 0..4 {
                        dt *= 0.5;
                        let mut s = fresh.clone();
                        let r = run_bounded(&mut s, STABILITY_END, Some(dt), STABILITY_CAP, &[]);
                        if r.error.is_none() && !r.non_finite {
                            largest = Some(dt);
                            break;
                        }
                    }
                }
                let label = format!("{}-{}", mode_name(mode), scheme_name(scheme));
                // Conservation: action–reaction to 1e-10 relative, |ΔA/A0| < 1 %,
                // energy within the solver's budget (checked by it).
                let conserving = run.max_residual < 1e-10 && run.max_area_change < 0.01;
                let outcome = match &run.error {
                    None if conserving => "runs, conserving".to_string(),
                    None => "runs, CONSERVATION FAILS (area or residual)".to_string(),
                    Some(e) => format!("STOPS at t = {:.4e} s: {e}", run.reached),
                };
                let wall = start.elapsed().as_secs_f64();
                notes.push(format!(
                    "  {} | {:.0e} | {:.3} | {:.0e} | {label} | {}, {outcome} | {:.1e} | {:.2e} | {:.3} | {} | {} | {} | {:.1}",
                    p.name,
                    p.youngs,
                    p.ratio,
                    p.viscosity,
                    run.steps,
                    run.max_residual,
                    run.max_area_change,
                    run.max_energy_ratio,
                    if run.non_finite { "NaN!" } else { "no" },
                    largest.map_or("none".into(), |d| format!("{d:.3e}")),
                    failing.map_or(
                        if largest.is_some() { "- (search cap end/2: largest stable >= the value)".into() } else { "-".into() },
                        |(d, e)| format!("{d:.3e}: {e}")
                    ),
                    wall
                ));
                rows.push(BenchRow {
                    preset: format!("{}/{label}", p.name),
                    mesh: mesh_of(&cfg),
                    dt: largest.unwrap_or(f64::NAN),
                    error: run.max_area_change,
                    wall_time: wall,
                    order: None,
                });
            }
        }
    }
    Ok(BenchTable {
        name: "stability".into(),
        error_meaning: "max |A - A0|/A0 of the auto-step run (0 for tracer/rigid); dt = largest stable fixed step"
            .into(),
        rows,
        notes,
    })
}

/// Tracer vs rigid vs elastic on the soft-disk scene (its explicit scheme and
/// balanced preset), from rest to t = 0.02 s; medians of 3.
pub fn modes() -> anyhow::Result<BenchTable> {
    let t_end = 0.02;
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut walls = Vec::new();
    for scheme in [SchemeKind::Explicit, SchemeKind::Implicit] {
        for mode in [ModeKind::Tracer, ModeKind::Rigid, ModeKind::Elastic] {
            let mut cfg = scene(SOFT_DISK)?;
            cfg.coupling.mode = mode;
            cfg.coupling.scheme = scheme;
            let (run, wall) = median_run(
                3,
                || {
                    let mut sim = sim_of(&cfg)?;
                    let r = run_bounded(&mut sim, t_end, None, 100_000, &[]);
                    if let Some(e) = &r.error {
                        anyhow::bail!("{}: {e}", mode_name(mode));
                    }
                    Ok(r)
                },
                |r| r.wall,
            )?;
            walls.push((scheme, mode, wall, run.steps));
            rows.push(BenchRow {
                preset: format!("{}-{}", mode_name(mode), scheme_name(scheme)),
                mesh: mesh_of(&cfg),
                dt: run.max_dt,
                error: 0.0,
                wall_time: wall,
                order: None,
            });
        }
    }
    for scheme in [SchemeKind::Explicit, SchemeKind::Implicit] {
        let of = |m: ModeKind| {
            walls
                .iter()
                .find(|w| w.0 == scheme && w.1 == m)
                .map_or((f64::NAN, 0), |w| (w.2, w.3))
        };
        let (t, ts) = of(ModeKind::Tracer);
        let (r, rs) = of(ModeKind::Rigid);
        let (e, es) = of(ModeKind::Elastic);
        notes.push(format!(
            "{}: to t = {t_end} s: tracer {t:.4} s ({ts} steps), rigid {r:.4} s ({rs} steps), elastic {e:.4} s ({es} steps); \
             elastic/tracer = {:.0}, rigid/tracer = {:.0}, elastic/rigid = {:.2}; per step: elastic/tracer = {:.0}",
            scheme_name(scheme),
            e / t,
            r / t,
            e / r,
            (e / es as f64) / (t / ts as f64)
        ));
    }
    notes.push(
        "tracer: the fluid at rest with no load is not solved (IefgmSimulation::step), particles stay put".into(),
    );
    Ok(BenchTable {
        name: "modes".into(),
        error_meaning: "(none: a cost study, wall = median of 3)".into(),
        rows,
        notes,
    })
}
