//! The hydrogen pores of a casting run as a person reads them: the casting
//! porosity f_P (2.11), the largest local porosity, the mean and largest pore
//! diameter, the liquid fraction at which pores activated, the hydrogen balance of
//! (2.12), and the least-squares power laws of porosity and pore diameter against
//! the local cooling rate (the thesis's figure 2.1). Shared by `castfmu run`,
//! `castfmu sweep` and `castfmu bench porosity`.

use std::path::Path;
use std::time::Instant;

use anyhow::anyhow;
use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::verification::{mushy_cooling_rate, power_fit, PowerFit};

use crate::output::png::{write_log_scatter, PngError, PowerLaw, ScatterPanel};

/// The per-cell pore fields of a casting, all in cell order and SI units.
#[derive(Debug, Clone, Copy)]
pub struct CellPores<'a> {
    /// Cell area (m² per metre of depth): the weight of every mean.
    pub area: &'a [f64],
    /// Pore volume fraction f = N V_P (–).
    pub porosity: &'a [f64],
    /// Mean pore diameter (m), 0 where no pore originated.
    pub diameter: &'a [f64],
    /// Liquid fraction at which the cell's pores originated (–), negative for none.
    pub origin_fraction: &'a [f64],
    /// Mean cooling rate through the mushy zone (K/s), negative where not solid.
    pub cooling_rate: &'a [f64],
}

/// What the pores of a casting come to.
#[derive(Debug, Clone, PartialEq)]
pub struct PoreStats {
    /// Casting porosity f_P = (1/V) ∫ N V_P dx (2.11) (–).
    pub mean_porosity: f64,
    /// Largest pore volume fraction of a cell (–).
    pub max_porosity: f64,
    /// Area-weighted mean pore diameter over the cells with pores (m); NaN if none.
    pub mean_diameter: f64,
    /// Largest mean pore diameter of a cell (m).
    pub max_diameter: f64,
    /// Area-weighted mean liquid fraction at which pores originated, over the cells
    /// with pores (–); NaN if none (the thesis: ≈ 0.45, 0.75, 0.85 for 0.11, 0.25,
    /// 0.31 cc/100 g).
    pub mean_activation_fraction: f64,
    /// Cells in which pores originated.
    pub cells_with_pores: usize,
    /// Cells in total.
    pub cells: usize,
    /// (H dissolved + H in pores − H at t = 0 − H fed through open walls) / H at
    /// t = 0 (–): the hydrogen conservation of (2.12).
    pub hydrogen_balance: f64,
    /// Lowest and highest local cooling rate of the cells with pores (K/s), the
    /// range the fits rest on; (NaN, NaN) if none.
    pub rate_range: (f64, f64),
    /// Power law of the pore volume fraction against the cooling rate (cells with
    /// both positive); `None` with fewer than two such cells.
    pub porosity_fit: Option<PowerFit>,
    /// Power law of the pore diameter (m) against the cooling rate.
    pub diameter_fit: Option<PowerFit>,
}

impl PoreStats {
    /// The statistics of `cells` with the given hydrogen balance.
    pub fn from_cells(cells: &CellPores, hydrogen_balance: f64) -> Self {
        let n = cells.area.len();
        let total_area: f64 = cells.area.iter().sum();
        let weighted = |f: &[f64]| -> f64 { cells.area.iter().zip(f).map(|(a, v)| a * v).sum() };
        let has_pores: Vec<bool> = cells.origin_fraction.iter().map(|&g| g >= 0.0).collect();
        let pore_area: f64 = cells
            .area
            .iter()
            .zip(&has_pores)
            .filter(|(_, &p)| p)
            .map(|(a, _)| a)
            .sum();
        let mean_over_pores = |f: &[f64]| -> f64 {
            if pore_area > 0.0 {
                let s: f64 = (0..n)
                    .filter(|&c| has_pores[c])
                    .map(|c| cells.area[c] * f[c])
                    .sum();
                s / pore_area
            } else {
                f64::NAN
            }
        };
        let max = |f: &[f64]| {
            f.iter()
                .copied()
                .filter(|v| v.is_finite())
                .fold(0.0, f64::max)
        };
        let rates: Vec<f64> = (0..n)
            .filter(|&c| has_pores[c] && cells.cooling_rate[c] > 0.0)
            .map(|c| cells.cooling_rate[c])
            .collect();
        let rate_range = if rates.is_empty() {
            (f64::NAN, f64::NAN)
        } else {
            (
                rates.iter().copied().fold(f64::INFINITY, f64::min),
                rates.iter().copied().fold(0.0, f64::max),
            )
        };
        Self {
            mean_porosity: weighted(cells.porosity) / total_area,
            max_porosity: max(cells.porosity),
            mean_diameter: mean_over_pores(cells.diameter),
            max_diameter: max(cells.diameter),
            mean_activation_fraction: mean_over_pores(cells.origin_fraction),
            cells_with_pores: has_pores.iter().filter(|&&p| p).count(),
            cells: n,
            hydrogen_balance,
            rate_range,
            porosity_fit: power_fit(cells.cooling_rate, cells.porosity),
            diameter_fit: power_fit(cells.cooling_rate, cells.diameter),
        }
    }

    /// The statistics of a simulation with porosity (`None` without), with
    /// `initial_hydrogen` the dissolved hydrogen at t = 0 (kg per metre of depth).
    pub fn of(sim: &CastingSimulation, initial_hydrogen: f64) -> Option<Self> {
        let fields = PoreFields::of(sim)?;
        let balance = hydrogen_balance(sim, initial_hydrogen);
        let mut stats = Self::from_cells(&fields.cells(), balance);
        // The simulation's own (2.11), compensated summation: the FMU's and the CSV's
        // casting.porosity to the last bit.
        stats.mean_porosity = sim.mean_porosity();
        Some(stats)
    }

    /// The fitted porosity at cooling rate `rate` (K/s); NaN without a fit.
    pub fn porosity_at_rate(&self, rate: f64) -> f64 {
        self.porosity_fit.map_or(f64::NAN, |f| f.at(rate))
    }

    /// The fitted pore diameter (m) at cooling rate `rate` (K/s); NaN without a fit.
    pub fn diameter_at_rate(&self, rate: f64) -> f64 {
        self.diameter_fit.map_or(f64::NAN, |f| f.at(rate))
    }

    /// Slope of the porosity power law (NaN without a fit).
    pub fn porosity_slope(&self) -> f64 {
        self.porosity_fit.map_or(f64::NAN, |f| f.slope)
    }

    /// Slope of the pore-diameter power law (NaN without a fit).
    pub fn diameter_slope(&self) -> f64 {
        self.diameter_fit.map_or(f64::NAN, |f| f.slope)
    }
}

/// The relative hydrogen balance of (2.12), with `initial` the dissolved hydrogen
/// at t = 0; NaN without hydrogen or with none at the start.
pub fn hydrogen_balance(sim: &CastingSimulation, initial: f64) -> f64 {
    match (sim.solute_mass("H"), sim.solute_boundary_inflow("H")) {
        (Some(now), Some(inflow)) if initial > 0.0 => {
            (now + sim.pore_hydrogen_mass() - initial - inflow) / initial
        }
        _ => f64::NAN,
    }
}

/// The pore fields of a simulation, owned (the simulation computes some on demand).
#[derive(Debug, Clone)]
pub struct PoreFields {
    pub area: Vec<f64>,
    pub porosity: Vec<f64>,
    pub diameter: Vec<f64>,
    pub origin_fraction: Vec<f64>,
    pub cooling_rate: Vec<f64>,
}

impl PoreFields {
    /// The fields of `sim`, `None` without porosity.
    pub fn of(sim: &CastingSimulation) -> Option<Self> {
        let m = sim.mesh();
        let mut area = vec![0.0; m.len()];
        for j in 0..m.ny {
            for i in 0..m.nx {
                area[m.index(i, j)] = m.volume(i, j);
            }
        }
        Some(Self {
            area,
            porosity: sim.porosity()?,
            diameter: sim.pore_diameter()?,
            origin_fraction: sim.pore_origin_fraction()?.to_vec(),
            cooling_rate: mushy_cooling_rate(sim),
        })
    }

    pub fn cells(&self) -> CellPores<'_> {
        CellPores {
            area: &self.area,
            porosity: &self.porosity,
            diameter: &self.diameter,
            origin_fraction: &self.origin_fraction,
            cooling_rate: &self.cooling_rate,
        }
    }
}

/// The thesis's figure 2.1 for one casting: pore volume fraction (%) and pore
/// diameter (µm) against the local cooling rate (K/s), one dot per cell, log axes,
/// with the least-squares power laws and their slopes.
pub fn write_cooling_rate_figure(
    path: &Path,
    title: &str,
    fields: &PoreFields,
    stats: &PoreStats,
) -> Result<(u32, u32), PngError> {
    let percent: Vec<f64> = fields.porosity.iter().map(|f| 100.0 * f).collect();
    let micron: Vec<f64> = fields.diameter.iter().map(|d| 1e6 * d).collect();
    let line = |fit: Option<PowerFit>, scale: f64, what: &str| {
        fit.map(|f| PowerLaw {
            label: format!("line: least squares {what} ∝ rate^{:.3}", f.slope),
            prefactor: scale * 10f64.powf(f.intercept),
            exponent: f.slope,
        })
    };
    let panels = [
        ScatterPanel {
            title: "Pore volume fraction",
            x_label: "local cooling rate (K/s)",
            y_label: "pore volume fraction (%)",
            x: &fields.cooling_rate,
            y: &percent,
            line: line(stats.porosity_fit, 100.0, "f"),
        },
        ScatterPanel {
            title: "Pore diameter",
            x_label: "local cooling rate (K/s)",
            y_label: "pore diameter (µm)",
            x: &fields.cooling_rate,
            y: &micron,
            line: line(stats.diameter_fit, 1e6, "d"),
        },
    ];
    write_log_scatter(path, title, &panels, (640, 520))
}

/// One casting run to complete solidification.
#[derive(Debug, Clone)]
pub struct CastingRun {
    /// Wall-clock time of the run (s), construction included.
    pub wall_time: f64,
    /// CPU time of the process during the run (s), where the OS tells it.
    pub cpu_time: Option<f64>,
    /// Simulated end time (s).
    pub end_time: f64,
    /// Mesh (nx, ny).
    pub cells: (usize, usize),
    /// Internal time step (s).
    pub dt: f64,
    /// The pores, `None` with porosity off.
    pub pores: Option<PoreStats>,
    /// The pore fields at the end (for the figure), `None` with porosity off.
    pub fields: Option<PoreFields>,
}

/// Runs `cfg` to its end (complete solidification with `time.stop_when_solid`) on a
/// 2 s communication grid, the grid of the plate scenes' output interval.
pub fn run_casting(cfg: &CastingConfig) -> anyhow::Result<CastingRun> {
    let start = Instant::now();
    let cpu_start = super::cost::process_cpu_time();
    let mut sim = CastingSimulation::new(cfg)?;
    let initial_h = sim.solute_mass("H").unwrap_or(0.0);
    sim.run_to_end(2.0, |_| {}).map_err(|e| {
        anyhow!(
            "the run stopped at t = {} s: {}",
            e.reached_time(),
            e.message()
        )
    })?;
    let wall_time = start.elapsed().as_secs_f64();
    let cpu_time = cpu_start
        .zip(super::cost::process_cpu_time())
        .map(|(a, b)| b - a);
    Ok(CastingRun {
        wall_time,
        cpu_time,
        end_time: sim.time(),
        cells: (sim.mesh().nx, sim.mesh().ny),
        dt: sim.numerics().dt,
        pores: PoreStats::of(&sim, initial_h),
        fields: PoreFields::of(&sim),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four cells, two with pores, on a graded mesh (areas 1, 1, 2, 4).
    fn four() -> PoreFields {
        PoreFields {
            area: vec![1.0, 1.0, 2.0, 4.0],
            porosity: vec![0.0, 0.0, 1e-3, 1e-4],
            diameter: vec![0.0, 0.0, 40e-6, 10e-6],
            origin_fraction: vec![-1.0, -1.0, 0.8, 0.5],
            // Rate 1 and 10 K/s at the pores; the first cells are not solid.
            cooling_rate: vec![-1.0, -1.0, 1.0, 10.0],
        }
    }

    #[test]
    fn statistics_weight_by_area_over_the_cells_with_pores() {
        let s = PoreStats::from_cells(&four().cells(), 1e-12);
        // f_P = (2·1e-3 + 4·1e-4)/8 = 3e-4: the (2.11) area average, all cells.
        assert!(
            (s.mean_porosity - 3e-4).abs() < 1e-18,
            "{}",
            s.mean_porosity
        );
        assert_eq!(s.max_porosity, 1e-3);
        // Over the pores only: (2·40 + 4·10)/6 µm = 20 µm; (2·0.8 + 4·0.5)/6 = 0.6.
        assert!((s.mean_diameter - 20e-6).abs() < 1e-18);
        assert_eq!(s.max_diameter, 40e-6);
        assert!((s.mean_activation_fraction - 0.6).abs() < 1e-15);
        assert_eq!((s.cells_with_pores, s.cells), (2, 4));
        // Two points a decade apart: porosity falls one decade (slope −1), the
        // diameter by 4 (slope −log10 4); exact up to round-off.
        assert!((s.porosity_slope() + 1.0).abs() < 1e-12);
        assert!((s.diameter_slope() + 4f64.log10()).abs() < 1e-12);
        assert!((s.porosity_at_rate(1.0) - 1e-3).abs() < 1e-15);
        assert!((s.diameter_at_rate(10.0) - 10e-6).abs() < 1e-17);
        assert_eq!(s.hydrogen_balance, 1e-12);
        assert_eq!(s.rate_range, (1.0, 10.0));
    }

    #[test]
    fn no_pores_give_nan_means_and_no_fit() {
        let mut f = four();
        f.porosity = vec![0.0; 4];
        f.diameter = vec![0.0; 4];
        f.origin_fraction = vec![-1.0; 4];
        let s = PoreStats::from_cells(&f.cells(), 0.0);
        assert_eq!(s.mean_porosity, 0.0);
        assert!(s.mean_diameter.is_nan() && s.mean_activation_fraction.is_nan());
        assert!(s.porosity_fit.is_none() && s.porosity_at_rate(1.0).is_nan());
    }

    #[test]
    fn the_figure_draws_two_panels() {
        let f = four();
        let s = PoreStats::from_cells(&f.cells(), 0.0);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fig.png");
        let (w, h) = write_cooling_rate_figure(&path, "0.25 cc/100g", &f, &s).unwrap();
        assert_eq!((w, h), (1280, 520 + 40));
        assert!(path.is_file());
    }
}
