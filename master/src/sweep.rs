//! `castfmu sweep SCENE --d0 LIST --n0 LIST --alpha LIST`: the calibration aid of
//! the pore model — its free parameters (initial pore diameter d0, inclusion
//! density n0, shape factor α (2.10)) over their full-factorial grid, each run to
//! complete solidification, tabulated: f_P (2.11), the largest porosity, the mean
//! pore diameter, the mean activation liquid fraction, the slopes of porosity and
//! diameter against the local cooling rate, the hydrogen balance and the wall time.
//! A list left out keeps the scene's value.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context as _};
use castfmu_core::casting::CastingConfig;

use crate::output::table::{sci, sig, Table};
use crate::run::pores::{run_casting, CastingRun};

/// What `castfmu sweep` was asked to do (lists as typed on the command line).
#[derive(Debug, Clone, Default)]
pub struct SweepOptions {
    pub scene: PathBuf,
    /// Initial pore diameters (m), comma-separated.
    pub d0: Option<String>,
    /// Inclusion densities (1/m³), comma-separated.
    pub n0: Option<String>,
    /// Pore shape factors (–), comma-separated.
    pub alpha: Option<String>,
    pub preset: Option<String>,
    /// Output directory; `None` means `out/sweep-<scene file stem>`.
    pub out: Option<PathBuf>,
}

/// A bad sweep list, naming the flag and what would be right.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    #[error("{flag}: the list is empty; give one or more positive numbers in {unit}, comma-separated, e.g. {flag} {example}")]
    Empty {
        flag: &'static str,
        unit: &'static str,
        example: &'static str,
    },
    #[error("{flag}: `{text}` is not a number; give positive numbers in {unit}, comma-separated, e.g. {flag} {example}")]
    NotANumber {
        flag: &'static str,
        text: String,
        unit: &'static str,
        example: &'static str,
    },
    #[error("{flag}: {value} is not allowed; every value must be a finite number > 0 ({unit}), e.g. {flag} {example}")]
    NotPositive {
        flag: &'static str,
        value: f64,
        unit: &'static str,
        example: &'static str,
    },
}

/// One swept parameter: its flag, unit and an example list.
#[derive(Debug, Clone, Copy)]
pub struct SweepParam {
    pub flag: &'static str,
    pub unit: &'static str,
    pub example: &'static str,
}

pub const D0: SweepParam = SweepParam {
    flag: "--d0",
    unit: "m",
    example: "2e-6,3e-6,5e-6",
};
pub const N0: SweepParam = SweepParam {
    flag: "--n0",
    unit: "1/m³",
    example: "1e11,2e11,5e11",
};
pub const ALPHA: SweepParam = SweepParam {
    flag: "--alpha",
    unit: "1 (the pore shape factor, 1 = spherical)",
    example: "1,2,4",
};

/// Parses a comma-separated list of positive finite numbers for `param`; blanks
/// around the commas are allowed, empty entries are not.
pub fn parse_list(param: SweepParam, text: &str) -> Result<Vec<f64>, SweepError> {
    let SweepParam {
        flag,
        unit,
        example,
    } = param;
    if text.trim().is_empty() {
        return Err(SweepError::Empty {
            flag,
            unit,
            example,
        });
    }
    text.split(',')
        .map(|item| {
            let item = item.trim();
            let value: f64 = item.parse().map_err(|_| SweepError::NotANumber {
                flag,
                text: item.to_string(),
                unit,
                example,
            })?;
            if value.is_finite() && value > 0.0 {
                Ok(value)
            } else {
                Err(SweepError::NotPositive {
                    flag,
                    value,
                    unit,
                    example,
                })
            }
        })
        .collect()
}

/// One point of the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    /// Initial pore diameter (m).
    pub d0: f64,
    /// Inclusion density (1/m³).
    pub n0: f64,
    /// Pore shape factor (–).
    pub alpha: f64,
}

/// The full-factorial grid, d0 slowest, α fastest.
pub fn sweep_grid(d0: &[f64], n0: &[f64], alpha: &[f64]) -> Vec<SweepPoint> {
    d0.iter()
        .flat_map(|&d0| {
            n0.iter()
                .flat_map(move |&n0| alpha.iter().map(move |&alpha| SweepPoint { d0, n0, alpha }))
        })
        .collect()
}

/// One run of the sweep: its point and its result or why it did not finish.
#[derive(Debug, Clone)]
pub struct SweepRow {
    pub point: SweepPoint,
    pub outcome: Result<CastingRun, String>,
}

/// The columns of the sweep table (markdown and CSV share them).
const COLUMNS: [&str; 12] = [
    "d0 (µm)",
    "n0 (1/m³)",
    "alpha",
    "f_P",
    "max porosity",
    "mean d (µm)",
    "mean g_l at origin",
    "slope f vs rate",
    "slope d vs rate",
    "H balance",
    "wall (s)",
    "note",
];

/// The table of `rows`, numbers to `digits` significant digits.
pub fn sweep_table(rows: &[SweepRow], digits: usize) -> Table {
    let mut t = Table::new(&COLUMNS);
    for r in rows {
        let p = r.point;
        let mut cells = vec![
            sig(1e6 * p.d0, digits),
            sig(p.n0, digits),
            sig(p.alpha, digits),
        ];
        match &r.outcome {
            Ok(run) => match &run.pores {
                Some(s) => {
                    cells.extend([
                        sci(s.mean_porosity, digits),
                        sci(s.max_porosity, digits),
                        sig(1e6 * s.mean_diameter, digits),
                        sig(s.mean_activation_fraction, digits),
                        sig(s.porosity_slope(), digits),
                        sig(s.diameter_slope(), digits),
                        sci(s.hydrogen_balance, 2),
                        sig(run.wall_time, 3),
                        format!("{} of {} cells with pores", s.cells_with_pores, s.cells),
                    ]);
                }
                None => {
                    cells.resize(COLUMNS.len() - 1, String::new());
                    cells.push("porosity off".into());
                }
            },
            Err(e) => {
                cells.resize(COLUMNS.len() - 1, String::new());
                cells.push(e.clone());
            }
        }
        t.push(cells);
    }
    t
}

/// The result of a sweep: its rows and the CSV written.
#[derive(Debug)]
pub struct SweepReport {
    pub rows: Vec<SweepRow>,
    pub csv: PathBuf,
}

impl SweepReport {
    /// The markdown table (4 significant digits).
    pub fn markdown(&self) -> String {
        sweep_table(&self.rows, 4).markdown()
    }
}

/// The lists of `opts`, the scene's value where a list is left out.
fn lists(opts: &SweepOptions, cfg: &CastingConfig) -> Result<[Vec<f64>; 3], SweepError> {
    let list = |param: SweepParam, text: &Option<String>, default: f64| match text {
        Some(t) => parse_list(param, t),
        None => Ok(vec![default]),
    };
    Ok([
        list(D0, &opts.d0, cfg.porosity.d0)?,
        list(N0, &opts.n0, cfg.porosity.n0)?,
        list(ALPHA, &opts.alpha, cfg.porosity.alpha)?,
    ])
}

/// Runs the sweep, calling `on_row` after each run (progress), and writes
/// `sweep.csv` (full precision) to the output directory. A run that fails or that
/// the model refuses is a row with the reason, not the end of the sweep.
pub fn sweep(
    opts: &SweepOptions,
    mut on_row: impl FnMut(usize, usize, &SweepRow),
) -> anyhow::Result<SweepReport> {
    let scene = opts.scene.display().to_string();
    let text = std::fs::read_to_string(&opts.scene)
        .with_context(|| format!("cannot read scene file `{scene}`"))?;
    let mut base =
        CastingConfig::from_toml_str(&text).map_err(|e| anyhow!("scene file `{scene}`: {e}"))?;
    if let Some(name) = &opts.preset {
        base.preset = crate::run::parse_preset(name)?;
    }
    if !base.physics.porosity {
        bail!(
            "scene file `{scene}` has physics.porosity = false: the sweep varies the pore \
             model; use a porosity scene (physics.porosity = true with physics.solutes.h)"
        );
    }
    base.validate()
        .map_err(|e| anyhow!("scene file `{scene}`: {e}"))?;
    let [d0, n0, alpha] = lists(opts, &base)?;
    let grid = sweep_grid(&d0, &n0, &alpha);
    let out_dir = opts.out.clone().unwrap_or_else(|| {
        let stem = opts
            .scene
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene".into());
        Path::new("out").join(format!("sweep-{stem}"))
    });
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create output directory `{}`", out_dir.display()))?;
    let mut rows = Vec::with_capacity(grid.len());
    for (k, point) in grid.iter().enumerate() {
        let mut cfg = base.clone();
        cfg.porosity.d0 = point.d0;
        cfg.porosity.n0 = point.n0;
        cfg.porosity.alpha = point.alpha;
        let outcome = cfg
            .validate()
            .map_err(|e| e.to_string())
            .and_then(|()| run_casting(&cfg).map_err(|e| format!("{e:#}")));
        let row = SweepRow {
            point: *point,
            outcome,
        };
        on_row(k + 1, grid.len(), &row);
        rows.push(row);
    }
    let csv = out_dir.join("sweep.csv");
    std::fs::write(&csv, sweep_table(&rows, 17).csv())
        .with_context(|| format!("cannot write `{}`", csv.display()))?;
    Ok(SweepReport { rows, csv })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::pores::PoreStats;

    #[test]
    fn lists_parse_and_bad_input_names_the_flag_and_the_remedy() {
        assert_eq!(
            parse_list(D0, "2e-6, 3e-6 ,5e-6").unwrap(),
            vec![2e-6, 3e-6, 5e-6]
        );
        assert_eq!(parse_list(ALPHA, "4").unwrap(), vec![4.0]);
        for (text, needle) in [
            ("", "--n0: the list is empty"),
            (" ", "--n0: the list is empty"),
            ("1e11,,2e11", "--n0: `` is not a number"),
            ("2e11,abc", "--n0: `abc` is not a number"),
            ("0", "--n0: 0 is not allowed"),
            ("-1e11", "--n0: -100000000000 is not allowed"),
            ("inf", "--n0: inf is not allowed"),
            ("NaN", "--n0: NaN is not allowed"),
        ] {
            let e = parse_list(N0, text).unwrap_err().to_string();
            assert!(e.contains(needle), "`{text}`: {e}");
            assert!(
                e.contains("e.g. --n0 1e11,2e11,5e11") && e.contains("1/m³"),
                "{e}"
            );
        }
    }

    #[test]
    fn the_grid_is_full_factorial_alpha_fastest() {
        let g = sweep_grid(&[1e-6, 3e-6], &[2e11], &[1.0, 2.0, 4.0]);
        assert_eq!(g.len(), 6);
        assert_eq!(
            g[0],
            SweepPoint {
                d0: 1e-6,
                n0: 2e11,
                alpha: 1.0
            }
        );
        assert_eq!(g[2].alpha, 4.0);
        assert_eq!((g[3].d0, g[3].alpha), (3e-6, 1.0));
        assert!(sweep_grid(&[], &[1.0], &[1.0]).is_empty());
    }

    #[test]
    fn the_table_has_a_row_per_run_and_the_failures_say_why() {
        let stats = PoreStats {
            mean_porosity: 1.25e-3,
            max_porosity: 6e-3,
            mean_diameter: 26.5e-6,
            max_diameter: 38e-6,
            mean_activation_fraction: 0.45,
            cells_with_pores: 257,
            cells: 300,
            hydrogen_balance: 3.8e-17,
            rate_range: (0.1, 3.0),
            porosity_fit: None,
            diameter_fit: None,
        };
        let ok = SweepRow {
            point: SweepPoint {
                d0: 3e-6,
                n0: 2e11,
                alpha: 1.0,
            },
            outcome: Ok(CastingRun {
                wall_time: 25.04,
                cpu_time: None,
                end_time: 516.0,
                cells: (5, 60),
                dt: 0.5,
                pores: Some(stats),
                fields: None,
            }),
        };
        let failed = SweepRow {
            point: SweepPoint {
                d0: 50e-6,
                n0: 1e15,
                alpha: 1.0,
            },
            outcome: Err("porosity.n0 = 1e15: use a smaller d0".into()),
        };
        let t = sweep_table(&[ok, failed], 3);
        let md = t.markdown();
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines.len(), 4, "{md}");
        for cell in [
            "| 3.00 ",
            "2.00e11",
            "1.25e-3",
            "26.5",
            "0.450",
            "n/a",
            "3.8e-17",
            "25.0",
            "257 of 300",
        ] {
            assert!(lines[2].contains(cell), "`{cell}` not in {}", lines[2]);
        }
        assert!(
            lines[3].contains("use a smaller d0") && lines[3].contains("50.0"),
            "{}",
            lines[3]
        );
        let csv = t.csv();
        assert_eq!(csv.lines().count(), 3);
        assert!(
            csv.lines().all(|l| l.split(',').count() >= COLUMNS.len()),
            "{csv}"
        );
    }
}
