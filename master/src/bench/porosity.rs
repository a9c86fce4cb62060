//! `castfmu bench porosity`: what the pores cost and what they come to.
//!
//! (a) The balanced plate of scenes/a356-plate.toml (flow, Si, Mg, H) with porosity
//!     off and on (scenes/a356-porosity-025.toml: the same plate with the pores at
//!     0.25 cc/100 g, d0 3 µm, n0 2e11 m⁻³, α 1), alternated, the median wall time of
//!     [`COST_REPEATS`] runs each, and their ratio (goal: ≤ 1.30, "porosity on adds
//!     at most 30 % to the plate's run time").
//! (b) The three castings of the thesis (0.11, 0.25, 0.31 cc/100 g; α 4, 1, 1) at the
//!     balanced preset: f_P (2.11), porosity and pore diameter from the least-squares
//!     power laws at 0.1, 1 and 10 K/s, the mean activation liquid fraction beside
//!     the thesis's ≈ 0.45, 0.75, 0.85, the slopes and the hydrogen balance; the
//!     figure 2.1 analogue of each casting is written to out/bench-porosity/.
//! (c) The trend against the resolution: the slopes, f_P and activation of the three
//!     castings at the fast and balanced presets (with `--accurate` also the accurate
//!     one, long), the speed/accuracy trade of the pore results.

use std::path::Path;

use castfmu_core::casting::CastingConfig;
use castfmu_core::config::Preset;
use castfmu_core::verification::porosity_config;

use super::table::{BenchRow, BenchTable};
use super::timing::median;
use crate::output::table::{sci, sig, Table};
use crate::run::pores::{run_casting, write_cooling_rate_figure, CastingRun};

/// Runs of each of porosity off and on for the cost ratio (medians).
pub const COST_REPEATS: usize = 3;

/// The three castings (scenes/a356-porosity-011/025/031.toml): initial hydrogen
/// (cc/100 g) and the thesis's activation liquid fraction.
pub const CASTINGS: [(f64, f64); 3] = [(0.11, 0.45), (0.25, 0.75), (0.31, 0.85)];

/// Cooling rates (K/s) at which the fits are tabulated.
pub const RATES: [f64; 3] = [0.1, 1.0, 10.0];

/// The balanced plate of scenes/a356-plate.toml (flow, Si, Mg, H).
pub fn plate() -> anyhow::Result<CastingConfig> {
    let mut cfg = CastingConfig::from_toml_str(include_str!("../../../scenes/a356-plate.toml"))?;
    cfg.preset = Preset::Balanced;
    Ok(cfg)
}

/// The casting scene at `h0` cc/100 g (embedded scenes/a356-porosity-*.toml) at
/// `preset`.
fn casting(h0: f64, preset: Preset) -> anyhow::Result<CastingConfig> {
    let mut cfg = porosity_config(h0)?;
    cfg.preset = preset;
    cfg.validate()?;
    Ok(cfg)
}

/// The table of the three castings' runs, numbers to 3 significant digits.
pub fn castings_table(runs: &[(f64, f64, f64, &CastingRun)]) -> Table {
    let mut header = vec!["H0 (cc/100g)".to_string(), "alpha".into(), "f_P".into()];
    header.extend(RATES.iter().map(|r| format!("f @ {r} K/s")));
    header.extend(RATES.iter().map(|r| format!("d @ {r} K/s (µm)")));
    header.extend([
        "rates with pores (K/s)".into(),
        "mean g_l at origin (thesis)".into(),
        "slope f".into(),
        "slope d".into(),
        "H balance".into(),
        "wall (s)".into(),
    ]);
    let mut t = Table {
        header,
        rows: Vec::new(),
    };
    for &(h0, alpha, thesis, run) in runs {
        let mut row = vec![sig(h0, 2), sig(alpha, 2)];
        match &run.pores {
            Some(s) => {
                row.push(sci(s.mean_porosity, 3));
                row.extend(RATES.iter().map(|&r| sci(s.porosity_at_rate(r), 3)));
                row.extend(RATES.iter().map(|&r| sig(1e6 * s.diameter_at_rate(r), 3)));
                row.push(format!(
                    "{}–{}",
                    sig(s.rate_range.0, 2),
                    sig(s.rate_range.1, 2)
                ));
                row.push(format!("{} ({thesis})", sig(s.mean_activation_fraction, 3)));
                row.push(sig(s.porosity_slope(), 3));
                row.push(sig(s.diameter_slope(), 3));
                row.push(sci(s.hydrogen_balance, 2));
            }
            None => row.resize(t.header.len() - 1, String::new()),
        }
        row.push(sig(run.wall_time, 3));
        t.push(row);
    }
    t
}

/// The trend of the castings against the preset: one row per casting and preset.
pub fn presets_table(runs: &[(f64, Preset, &CastingRun)]) -> Table {
    let header = [
        "H0 (cc/100g)",
        "preset",
        "mesh",
        "dt (s)",
        "f_P",
        "slope f",
        "slope d",
        "mean g_l at origin",
        "H balance",
        "wall (s)",
    ];
    let mut t = Table {
        header: header.iter().map(|h| h.to_string()).collect(),
        rows: Vec::new(),
    };
    for &(h0, preset, run) in runs {
        let mut row = vec![
            sig(h0, 2),
            preset.name().to_string(),
            format!("{}×{}", run.cells.0, run.cells.1),
            sig(run.dt, 3),
        ];
        match &run.pores {
            Some(s) => row.extend([
                sci(s.mean_porosity, 3),
                sig(s.porosity_slope(), 3),
                sig(s.diameter_slope(), 3),
                sig(s.mean_activation_fraction, 3),
                sci(s.hydrogen_balance, 2),
            ]),
            None => row.resize(t.header.len() - 1, String::new()),
        }
        row.push(sig(run.wall_time, 3));
        t.push(row);
    }
    t
}

/// The benchmark: the cost rows (porosity off, on), the castings table in the notes;
/// with `accurate` the trend table holds the accurate preset too.
pub fn porosity(accurate: bool) -> anyhow::Result<BenchTable> {
    let (cost, rows, mut notes) = cost_study()?;
    let runs = castings_study(&cost, &mut notes)?;
    trend_study(&runs, accurate, &mut notes)?;
    Ok(BenchTable {
        name: "porosity".into(),
        error_meaning: "wall time relative to porosity off (the cost ratio)".into(),
        rows,
        notes,
    })
}

/// What the cost study leaves to the castings study: the off medians it compares
/// with and the balanced 0.25 cc/100 g run it can reuse.
struct Cost {
    off_wall: f64,
    off_cpu: f64,
    on_cfg: CastingConfig,
    on: CastingRun,
}

/// (a) Porosity off and on, alternated: the two rows and the notes on the cost.
fn cost_study() -> anyhow::Result<(Cost, Vec<BenchRow>, Vec<String>)> {
    let off_cfg = plate()?;
    let on_cfg = casting(0.25, Preset::Balanced)?;
    let (mut off_runs, mut on_runs) = (Vec::new(), Vec::new());
    // Alternate off and on so that a slow spell of the shared machine hits both.
    for _ in 0..COST_REPEATS {
        off_runs.push(run_casting(&off_cfg)?);
        on_runs.push(run_casting(&on_cfg)?);
    }
    let wall = |runs: &[CastingRun]| median(runs.iter().map(|r| r.wall_time).collect());
    let cpu = |runs: &[CastingRun]| {
        median(
            runs.iter()
                .map(|r| r.cpu_time.unwrap_or(f64::NAN))
                .collect(),
        )
    };
    let (off_wall, on_wall) = (wall(&off_runs), wall(&on_runs));
    let (off_cpu, on_cpu) = (cpu(&off_runs), cpu(&on_runs));
    let ratio = on_wall / off_wall;
    let cpu_ratio = on_cpu / off_cpu;
    // COST_REPEATS ≥ 1 runs of each happened.
    let (off, on) = (
        off_runs.last().expect("a run").clone(),
        on_runs.last().expect("a run").clone(),
    );
    let row = |label: &str, r: &CastingRun, wall: f64| BenchRow {
        preset: label.to_string(),
        mesh: format!("{}×{}", r.cells.0, r.cells.1),
        dt: r.dt,
        error: wall / off_wall,
        wall_time: wall,
        order: None,
    };
    let rows = vec![row("off", &off, off_wall), row("on", &on, on_wall)];
    let list = |runs: &[CastingRun], f: fn(&CastingRun) -> f64| {
        runs.iter()
            .map(|r| format!("{:.2}", f(r)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let notes = vec![
        format!(
            "balanced plate (scenes/a356-plate.toml: flow, Si, Mg, H) to complete \
             solidification (off {:.0} s, on {:.0} s simulated); on: scenes/a356-porosity-025.toml \
             (the same plate with pores: 0.25 cc/100g, d0 3 µm, n0 2e11 1/m³, alpha 1); \
             {COST_REPEATS} alternated runs each, medians",
            off.end_time, on.end_time
        ),
        format!(
            "wall (s): off {}; on {}",
            list(&off_runs, |r| r.wall_time),
            list(&on_runs, |r| r.wall_time)
        ),
        format!(
            "CPU (s, user + system of the process): off {}; on {}",
            list(&off_runs, |r| r.cpu_time.unwrap_or(f64::NAN)),
            list(&on_runs, |r| r.cpu_time.unwrap_or(f64::NAN))
        ),
        format!(
            "porosity on / off: wall {ratio:.3}, CPU {cpu_ratio:.3} (goal ≤ 1.30: {})",
            if ratio.max(cpu_ratio) <= 1.30 {
                "met"
            } else if ratio.min(cpu_ratio) <= 1.30 {
                "met on one measure only"
            } else {
                "NOT met"
            }
        ),
    ];
    let cost = Cost {
        off_wall,
        off_cpu,
        on_cfg,
        on,
    };
    Ok((cost, rows, notes))
}

/// (b) The three castings at the balanced preset, each with its figure 2.1
/// analogue; the table in the notes. Returns (h0, alpha, thesis activation, run).
fn castings_study(
    cost: &Cost,
    notes: &mut Vec<String>,
) -> anyhow::Result<Vec<(f64, f64, f64, CastingRun)>> {
    let (off_wall, off_cpu) = (cost.off_wall, cost.off_cpu);
    let out_dir = Path::new("out").join("bench-porosity");
    std::fs::create_dir_all(&out_dir)?;
    let mut runs = Vec::new();
    for (h0, thesis) in CASTINGS {
        let cfg = casting(h0, Preset::Balanced)?;
        let alpha = cfg.porosity.alpha;
        let source = format!(
            "scenes/a356-porosity-{:03.0}.toml (flux {:?}, gas pressure {:?})",
            100.0 * h0,
            cfg.porosity.flux,
            cfg.porosity.gas_pressure
        );
        let run = if cfg == cost.on_cfg {
            cost.on.clone()
        } else {
            run_casting(&cfg)?
        };
        if let (Some(fields), Some(stats)) = (&run.fields, &run.pores) {
            let path = out_dir.join(format!("porosity_cooling_rate_{:03.0}.png", 100.0 * h0));
            let title = format!(
                "Pores vs local cooling rate, {h0} cc/100g H, alpha {alpha} (balanced plate)"
            );
            match write_cooling_rate_figure(&path, &title, fields, stats) {
                Ok(_) => notes.push(format!("figure 2.1 analogue: {}", path.display())),
                Err(e) => notes.push(format!("{h0} cc/100g: no figure: {e}")),
            }
        }
        notes.push(format!(
            "{h0} cc/100g from {source}: wall {:.1} s ({:.2} x the off median), CPU {:.1} s \
             ({:.2} x)",
            run.wall_time,
            run.wall_time / off_wall,
            run.cpu_time.unwrap_or(f64::NAN),
            run.cpu_time.unwrap_or(f64::NAN) / off_cpu
        ));
        runs.push((h0, alpha, thesis, run));
    }
    let refs: Vec<_> = runs.iter().map(|(h, a, t, r)| (*h, *a, *t, r)).collect();
    notes.push(
        "the three castings, balanced preset (f: pore volume fraction, d: mean pore diameter, \
         at the rates from the least-squares power law over the cells; the thesis reports \
         fig. 2.1 only as a picture, its activation liquid fractions in brackets):"
            .into(),
    );
    notes.push(castings_table(&refs).markdown());
    Ok(runs)
}

/// (c) The trend against the preset; the balanced runs are those of (b).
fn trend_study(
    runs: &[(f64, f64, f64, CastingRun)],
    accurate: bool,
    notes: &mut Vec<String>,
) -> anyhow::Result<()> {
    let mut by_preset = Vec::new();
    for (h0, _) in CASTINGS {
        by_preset.push((h0, Preset::Fast, run_casting(&casting(h0, Preset::Fast)?)?));
    }
    if accurate {
        for (h0, _) in CASTINGS {
            by_preset.push((
                h0,
                Preset::Accurate,
                run_casting(&casting(h0, Preset::Accurate)?)?,
            ));
        }
    }
    let mut trend: Vec<(f64, Preset, &CastingRun)> = by_preset
        .iter()
        .map(|(h, p, r)| (*h, *p, r))
        .chain(runs.iter().map(|(h, _, _, r)| (*h, Preset::Balanced, r)))
        .collect();
    let rank = |p: Preset| Preset::ALL.iter().position(|&q| q == p);
    trend.sort_by(|a, b| a.0.total_cmp(&b.0).then(rank(a.1).cmp(&rank(b.1))));
    notes.push(format!(
        "the trend against the resolution (slopes of the least-squares power laws over the \
         cells; {}):",
        if accurate {
            "fast, balanced, accurate"
        } else {
            "fast and balanced; `--accurate` adds the accurate preset, ~15 min a casting"
        }
    ));
    notes.push(presets_table(&trend).markdown());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::pores::PoreStats;
    use castfmu_core::verification::PowerFit;

    /// A run whose fits are f = 1e-3 · rate^-0.5 and d = 20 µm · rate^-0.1.
    fn run_with_fits() -> CastingRun {
        let fit = |prefactor: f64, slope: f64| PowerFit {
            slope,
            intercept: prefactor.log10(),
            points: 10,
        };
        CastingRun {
            wall_time: 30.0,
            cpu_time: None,
            end_time: 516.0,
            cells: (13, 150),
            dt: 0.25,
            pores: Some(PoreStats {
                mean_porosity: 1.1e-3,
                max_porosity: 5e-3,
                mean_diameter: 20e-6,
                max_diameter: 40e-6,
                mean_activation_fraction: 0.5,
                cells_with_pores: 100,
                cells: 1950,
                hydrogen_balance: 1e-16,
                rate_range: (0.09, 3.1),
                porosity_fit: Some(fit(1e-3, -0.5)),
                diameter_fit: Some(fit(20e-6, -0.1)),
            }),
            fields: None,
        }
    }

    #[test]
    fn the_castings_table_evaluates_the_fits_at_the_rates() {
        let run = run_with_fits();
        let t = castings_table(&[(0.25, 1.0, 0.75, &run)]);
        let r = &t.rows[0];
        assert_eq!(r.len(), t.header.len());
        // At 0.1, 1, 10 K/s: 1e-3 · 10^(0.5, 0, -0.5); 20 · 10^(0.1, 0, -0.1) µm.
        assert_eq!(&r[3..6], ["3.16e-3", "1.00e-3", "3.16e-4"]);
        assert_eq!(&r[6..9], ["25.2", "20.0", "15.9"]);
        assert_eq!(r[9], "0.090–3.1");
        assert_eq!(r[10], "0.500 (0.75)");
    }

    #[test]
    fn the_presets_table_lists_the_slopes_and_blanks_a_run_without_pores() {
        let with = run_with_fits();
        let without = CastingRun {
            pores: None,
            ..run_with_fits()
        };
        let t = presets_table(&[
            (0.11, Preset::Fast, &with),
            (0.11, Preset::Accurate, &without),
        ]);
        assert!(t.rows.iter().all(|r| r.len() == t.header.len()));
        let r = &t.rows[0];
        assert_eq!(&r[..4], ["0.11", "fast", "13×150", "0.250"]);
        assert_eq!(&r[4..8], ["1.10e-3", "-0.500", "-0.100", "0.500"]);
        assert_eq!(r[9], "30.0");
        let r = &t.rows[1];
        assert_eq!(r[1], "accurate");
        assert!(r[4..9].iter().all(|c| c.is_empty()), "{r:?}");
        assert_eq!(r[9], "30.0");
    }

    #[test]
    fn the_castings_are_valid_porosity_scenes() {
        // The cost run's "on" is the 0.25 casting: the "off" plate plus the pores.
        let (on, off) = (casting(0.25, Preset::Balanced).unwrap(), plate().unwrap());
        assert!(on.physics.porosity && on.physics.flow && on.physics.solutes.h);
        let mut on_off = on.clone();
        on_off.physics.porosity = false;
        on_off.porosity = off.porosity.clone();
        on_off.alloy.h = off.alloy.h.clone();
        assert_eq!(on_off, off);
        for (h0, _) in CASTINGS {
            let cfg = casting(h0, Preset::Balanced).unwrap();
            assert!(cfg.physics.porosity && cfg.preset == Preset::Balanced);
            assert_eq!(cfg.alloy.h.c0, h0);
        }
    }
}
