//! `castfmu bench cylinder` and `castfmu bench shedding`: the held cylinder of
//! Schäfer–Turek 1996 (2D-1, Re = 20; 2D-2, Re = 100) on refined uniform meshes, the
//! force coefficients and Δp against the published intervals, with the observed order
//! and the extrapolated values (`castfmu_core::verification::cylinder`).

use castfmu_core::verification::cylinder::{
    richardson, run_cylinder, schafer_turek, two_term_limit, Benchmark, CylinderRun, Interval,
    ST_2D1_DRAG, ST_2D1_LIFT, ST_2D1_PRESSURE, ST_2D2_DRAG_MAX, ST_2D2_LIFT_MAX, ST_2D2_STROUHAL,
};

use castfmu_core::bifilm::TimeSchemeKind;

use super::table::{BenchRow, BenchTable};

fn mid(i: Interval) -> f64 {
    0.5 * (i[0] + i[1])
}

fn verdict(value: f64, i: Interval) -> String {
    if (i[0]..=i[1]).contains(&value) {
        "inside".into()
    } else {
        format!(
            "{:+.2} % from the nearest end",
            100.0 * (value / nearest(value, i) - 1.0)
        )
    }
}

fn nearest(value: f64, i: Interval) -> f64 {
    if value < i[0] {
        i[0]
    } else {
        i[1]
    }
}

/// One quantity on the three finest meshes: its values, the observed order and the
/// Richardson value, and (drag) the two-term limit, against the interval.
fn extrapolation_note(name: &str, f: [f64; 3], i: Interval, two_term: bool) -> String {
    let mut s = format!(
        "{name}: d/8, d/16, d/32 = {:.5}, {:.5}, {:.5}; reference [{}, {}]",
        f[0], f[1], f[2], i[0], i[1]
    );
    match richardson(f, 2.0) {
        Some((p, x)) => {
            s += &format!(
                "; observed order {p:.2}, Richardson {x:.5} ({})",
                verdict(x, i)
            )
        }
        None => s += "; not monotone: no observed order",
    }
    if two_term {
        let x = two_term_limit(f);
        s += &format!(
            "; C* + a h + b h² through the three: {x:.5} ({})",
            verdict(x, i)
        );
    }
    s
}

/// 2D-1 on h = d/4, d/8, d/16, d/32 (88 × 16 … 704 × 128), to the steady state.
pub fn cylinder() -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut runs: Vec<CylinderRun> = Vec::new();
    for refine in [1u32, 2, 4, 8] {
        let cfg = schafer_turek(Benchmark::Steady, refine);
        let run = run_cylinder(&cfg)?;
        let [cd, cl, dp] = run.last();
        let n = run.times.len() - 1;
        let error = (cd / mid(ST_2D1_DRAG) - 1.0).abs();
        let order = runs.last().map(|prev: &CylinderRun| {
            let e0 = (prev.last()[0] / mid(ST_2D1_DRAG) - 1.0).abs();
            (e0 / error).ln() / 2f64.ln()
        });
        notes.push(format!(
            "h = d/{}: C_D {cd:.5} (control volume {:.5}, {:+.3} %), C_L {cl:.5} (CV {:.5}), \
             dp {dp:.5} Pa, held body moved {:.1e} m, action-reaction {:.1e}",
            4 * refine,
            run.cv_drag[n],
            100.0 * (run.cv_drag[n] / cd - 1.0),
            run.cv_lift[n],
            run.max_displacement,
            run.max_residual
        ));
        rows.push(BenchRow {
            preset: "2D-1".into(),
            mesh: format!("{}x{}", 88 * refine, 16 * refine),
            dt: cfg.coupling.max_step.unwrap_or(0.0),
            error,
            wall_time: run.wall,
            order,
        });
        runs.push(run);
    }
    let pick = |k: usize| [runs[1].last()[k], runs[2].last()[k], runs[3].last()[k]];
    notes.push(extrapolation_note("C_D", pick(0), ST_2D1_DRAG, true));
    notes.push(extrapolation_note("C_L", pick(1), ST_2D1_LIFT, false));
    notes.push(extrapolation_note(
        "dp (Pa)",
        pick(2),
        ST_2D1_PRESSURE,
        false,
    ));
    Ok(BenchTable {
        name: "cylinder".into(),
        error_meaning: format!(
            "|C_D / {} - 1| (Schäfer-Turek 2D-1, Re = 20, held cylinder; order against the previous mesh)",
            mid(ST_2D1_DRAG)
        ),
        rows,
        notes,
    })
}

/// 2D-2 (24 shedding periods; the maxima and the Strouhal number over the last 2.5 ms,
/// ≈ 7 periods), the time scheme in the first column: BDF2 at h = d/8 with Δt = 1e-5 s
/// (≈ T/33), 5e-6 s (≈ T/65) and 2.5e-6 s (≈ T/130, the scene's), h = d/16 at 1e-5 s;
/// `accurate` adds d/16 at 5e-6 s
/// and backward Euler's rows (d/8 at T/33 and T/130, d/16 at T/33) — the time scheme,
/// the step and the mesh each measured.
pub fn shedding(accurate: bool) -> anyhow::Result<BenchTable> {
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut cases = vec![
        (TimeSchemeKind::Bdf2, 2u32, 1e-5),
        (TimeSchemeKind::Bdf2, 2, 5e-6),
        (TimeSchemeKind::Bdf2, 2, 2.5e-6),
        (TimeSchemeKind::Bdf2, 4, 1e-5),
    ];
    if accurate {
        cases.extend([
            (TimeSchemeKind::Bdf2, 4, 5e-6),
            (TimeSchemeKind::BackwardEuler, 2, 1e-5),
            (TimeSchemeKind::BackwardEuler, 2, 2.5e-6),
            (TimeSchemeKind::BackwardEuler, 4, 1e-5),
        ]);
    }
    for (scheme, refine, dt) in cases {
        let mut cfg = schafer_turek(Benchmark::Shedding, refine);
        cfg.numerics.time_scheme = scheme;
        cfg.coupling.max_step = Some(dt);
        cfg.output.interval = Some(dt);
        let run = run_cylinder(&cfg)?;
        let [u, l] = cfg.coefficient_scales().unwrap_or([1.0, 1.0]);
        let [cd, cl, st] = run.shedding(cfg.run.end - 2.5e-3, l, u);
        let name = match scheme {
            TimeSchemeKind::BackwardEuler => "backward Euler",
            TimeSchemeKind::Bdf2 => "BDF2",
        };
        notes.push(format!(
            "{name}, h = d/{}, dt = {dt:.1e} s: C_D max {cd:.4} ([{}, {}], {}), C_L max {cl:.4} ([{}, {}], {}), \
             St {st:.4} ([{}, {}], {})",
            4 * refine,
            ST_2D2_DRAG_MAX[0],
            ST_2D2_DRAG_MAX[1],
            verdict(cd, ST_2D2_DRAG_MAX),
            ST_2D2_LIFT_MAX[0],
            ST_2D2_LIFT_MAX[1],
            verdict(cl, ST_2D2_LIFT_MAX),
            ST_2D2_STROUHAL[0],
            ST_2D2_STROUHAL[1],
            verdict(st, ST_2D2_STROUHAL),
        ));
        rows.push(BenchRow {
            preset: format!("2D-2 {name}"),
            mesh: format!("{}x{}", 88 * refine, 16 * refine),
            dt,
            error: (st / mid(ST_2D2_STROUHAL) - 1.0).abs(),
            wall_time: run.wall,
            order: None,
        });
    }
    Ok(BenchTable {
        name: "shedding".into(),
        error_meaning: format!(
            "|St / {} - 1| (Schäfer-Turek 2D-2, Re = 100, held cylinder)",
            mid(ST_2D2_STROUHAL)
        ),
        rows,
        notes,
    })
}
