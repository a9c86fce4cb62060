//! A casting scene (no `model` key): [`CastingSimulation`] on the scene's
//! communication grid ([`OutputPlan`]); [`RunWriter`] writes probes.csv (the FMU's
//! output names as columns), the VTK series, PNG maps at the asked times and, at
//! the end, the foundry maps, the probe curves and the summary.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{anyhow, bail, Context as _};
use castfmu_core::casting::{CastingConfig, CastingSimulation};

use super::options::{parse_preset, RunOptions};
use super::pores::{write_cooling_rate_figure, PoreFields, PoreStats};
use crate::output::csv::TimeSeriesWriter;
use crate::output::field::StructuredField;
use crate::output::png::{
    number_label, write_curves, write_field_map, Curve, CurveStyle, FieldMapStyle,
};
use crate::output::progress::Progress;
use crate::output::summary::Summary;
use crate::output::vtk::{FieldSeries, VtkEncoding};

/// Runs a casting scene whose TOML text has been read from `opts.scene`.
pub(super) fn run_casting_scene(opts: &RunOptions, scene_toml: &str) -> anyhow::Result<Summary> {
    let scene = opts.scene.display().to_string();
    let mut config = CastingConfig::from_toml_str(scene_toml)
        .map_err(|e| anyhow!("scene file `{scene}`: {e}"))?;
    if let Some(name) = &opts.preset {
        config.preset = parse_preset(name)?;
        config
            .validate()
            .map_err(|e| anyhow!("scene file `{scene}` with --preset {name}: {e}"))?;
    }
    let out_dir = opts.out_dir();
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create output directory `{}`", out_dir.display()))?;

    let wall = Instant::now();
    let mut sim = CastingSimulation::new(&config).map_err(|e| anyhow!("scene `{scene}`: {e}"))?;
    let mut writer = RunWriter::create(&out_dir, &sim)?;
    let progress = Progress::start("casting", config.time.end);
    let plan = OutputPlan::new(&config);

    let mut steps = 0u64;
    let mut failure = None;
    while let Some(h) = plan.next_step(sim.time(), sim.totals().fully_solid) {
        match sim.advance(h) {
            Ok(report) => steps += report.substeps as u64,
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
        progress.set_time(sim.time());
        writer.record(&sim, &plan)?;
    }
    progress.finish();
    // Whatever happened, everything computed so far is written out.
    let summary = writer.finish(&sim, opts, &config, steps, wall.elapsed().as_secs_f64())?;
    if let Some(e) = failure {
        summary.write_json(&out_dir.join("summary.json"))?;
        bail!(
            "the run of `{scene}` stopped at t = {} s: {} — the results up to that time are in \
             `{}`; a smaller time.dt or a finer mesh may get through",
            e.reached_time(),
            e.message(),
            out_dir.display()
        );
    }
    Ok(summary)
}

/// When to stop and when to write: the communication grid of the run.
///
/// The run advances by `interval` (the last step shortened to land on `time.end`),
/// the same grid fmpy uses with `output_interval = interval`, so the FMU and the
/// native run take identical sub-steps.
struct OutputPlan {
    end: f64,
    interval: f64,
    stop_when_solid: bool,
    /// Times of the PNG field maps, ascending.
    pictures: Vec<f64>,
    /// Write a VTK frame every this many intervals.
    fields_every: usize,
}

impl OutputPlan {
    fn new(config: &CastingConfig) -> Self {
        let end = config.time.end;
        let out = &config.output;
        let mut pictures: Vec<f64> = out.pictures.iter().copied().filter(|&t| t <= end).collect();
        pictures.sort_by(f64::total_cmp);
        Self {
            end,
            interval: out.interval.unwrap_or(end / 200.0).min(end),
            stop_when_solid: config.time.stop_when_solid,
            pictures,
            fields_every: out.fields_every.max(1) as usize,
        }
    }

    /// The next communication step from `t`, or `None` when the run is over.
    fn next_step(&self, t: f64, fully_solid: bool) -> Option<f64> {
        // Relative slack so that a step landing within rounding of the end ends the run.
        let remaining = self.end - t;
        if remaining <= 1e-9 * self.end.max(1.0) || (self.stop_when_solid && fully_solid) {
            return None;
        }
        Some(self.interval.min(remaining))
    }
}

/// Everything a run writes: probes.csv, the VTK series, PNG maps and curves.
struct RunWriter {
    out_dir: PathBuf,
    csv: TimeSeriesWriter,
    vtk: FieldSeries,
    x_edges: Vec<f64>,
    y_edges: Vec<f64>,
    intervals: usize,
    /// Time of the last VTK frame written (s).
    last_frame_time: f64,
    next_picture: usize,
    files: Vec<PathBuf>,
    /// Probe history for the curve plot.
    time: Vec<f64>,
    probe_temperature: Vec<f64>,
    probe_liquid_fraction: Vec<f64>,
    /// Dissolved hydrogen at t = 0 (kg per metre of depth), for the balance of (2.12).
    initial_hydrogen: f64,
}

/// The time-series columns: the FMU's output names, so CSVs of a native run and of an
/// fmpy run of Casting.fmu compare column by column.
const SERIES: [&str; 14] = [
    "probe.T",
    "probe.liquid_fraction",
    "probe.cooling_rate",
    "probe.gradient",
    "probe.solidification_time",
    "probe.niyama",
    "casting.solid_fraction",
    "casting.enthalpy",
    "casting.boundary_heat_in",
    "probe.u",
    "probe.v",
    "probe.pressure",
    "casting.max_speed",
    "casting.advected_heat_in",
];

/// The pore columns, written when the scene has `physics.porosity`, named and
/// computed as Casting.fmu's outputs: the pore volume fraction (–), mean pore
/// diameter (m) and dissolved hydrogen (cc/100 g) at the probe; the casting's f_P
/// (2.11), its largest cell porosity (–) and the hydrogen in the pores (kg/m).
const PORE_SERIES: [&str; 6] = [
    "probe.porosity",
    "probe.pore_diameter",
    "probe.hydrogen",
    "casting.porosity",
    "casting.max_porosity",
    "casting.pore_hydrogen",
];

/// The columns of a run of `sim`.
fn series_names(sim: &CastingSimulation) -> Vec<&'static str> {
    let mut names = SERIES.to_vec();
    if sim.has_porosity() {
        names.extend(PORE_SERIES);
    }
    names
}

/// One row of the columns of [`series_names`].
fn series_values(sim: &CastingSimulation) -> Vec<f64> {
    let p = sim.probe();
    let t = sim.totals();
    let mut row = vec![
        p.temperature,
        p.liquid_fraction,
        p.cooling_rate,
        p.gradient,
        p.solidification_time,
        p.niyama,
        t.solid_fraction,
        t.enthalpy,
        t.boundary_heat_in,
        p.velocity[0],
        p.velocity[1],
        p.pressure,
        sim.max_speed(),
        t.advected_heat_in,
    ];
    if sim.has_porosity() {
        let probe = &sim.config().probe;
        let max_porosity = sim
            .porosity()
            .map_or(0.0, |f| f.into_iter().fold(0.0, f64::max));
        row.extend([
            sim.porosity_at(probe.x, probe.y),
            sim.pore_diameter_at(probe.x, probe.y),
            casting::outputs::probe_hydrogen(sim, probe.x, probe.y),
            sim.mean_porosity(),
            max_porosity,
            sim.pore_hydrogen_mass(),
        ]);
    }
    row
}

/// (cell array name, picture title, unit) of every field written.
const FIELDS: [(&str, &str, &str); 6] = [
    ("T", "Temperature T", "K"),
    ("liquid_fraction", "Liquid fraction g_l", "1"),
    ("cooling_rate", "Cooling rate -dT/dt", "K/s"),
    ("gradient", "Thermal gradient G", "K/m"),
    ("solidification_time", "Local solidification time", "s"),
    ("niyama", "Niyama G/sqrt(-dT/dt)", "K^0.5 s^0.5/m"),
];

/// (array name, solute, picture title, unit) of the macrosegregation maps, written
/// for the solutes the model carries.
const SEGREGATION_FIELDS: [(&str, &str, &str, &str); 2] = [
    ("segregation_si", "Si", "Si macrosegregation C - C0", "wt%"),
    ("segregation_mg", "Mg", "Mg macrosegregation C - C0", "wt%"),
];

/// (array name, picture title, unit) of the pore fields (written when the scene has
/// `physics.porosity`; pore diameter in µm in the files, like wt% for segregation).
/// "inclusions" are the free inclusions (1/m³), the pseudo-solute of (2.5a) — a
/// field of their own, never a segregation map.
const PORE_FIELDS: [(&str, &str, &str); 4] = [
    ("porosity", "Pore volume fraction f", "1"),
    ("pore_diameter", "Mean pore diameter", "µm"),
    (
        "pore_origin_fraction",
        "Liquid fraction at pore origin (-1: none)",
        "1",
    ),
    ("inclusions", "Free inclusions n", "1/m³"),
];

/// The flow fields (written when the scene has `physics.flow`).
const FLOW_FIELDS: [(&str, &str, &str); 3] = [
    ("u", "Superficial velocity u", "m/s"),
    ("v", "Superficial velocity v", "m/s"),
    ("pressure", "Pressure p", "Pa"),
];

impl RunWriter {
    fn create(out_dir: &Path, sim: &CastingSimulation) -> anyhow::Result<Self> {
        let mesh = sim.mesh();
        let csv_path = out_dir.join("probes.csv");
        let mut writer = Self {
            out_dir: out_dir.to_path_buf(),
            csv: TimeSeriesWriter::create(&csv_path, &series_names(sim))?,
            vtk: FieldSeries::create(&out_dir.join("fields"), "casting", VtkEncoding::Base64)?,
            x_edges: mesh.x_faces.clone(),
            y_edges: mesh.y_faces.clone(),
            intervals: 0,
            last_frame_time: f64::NEG_INFINITY,
            next_picture: 0,
            files: Vec::new(),
            time: Vec::new(),
            probe_temperature: Vec::new(),
            probe_liquid_fraction: Vec::new(),
            initial_hydrogen: sim.solute_mass("H").unwrap_or(0.0),
        };
        writer.write_row(sim)?;
        writer.write_frame(sim)?;
        Ok(writer)
    }

    fn write_row(&mut self, sim: &CastingSimulation) -> anyhow::Result<()> {
        let values = series_values(sim);
        self.csv.write_row(sim.time(), &values)?;
        self.time.push(sim.time());
        self.probe_temperature.push(values[0]);
        self.probe_liquid_fraction.push(values[1]);
        Ok(())
    }

    /// Writes a VTK frame of the current fields.
    fn write_frame(&mut self, sim: &CastingSimulation) -> anyhow::Result<()> {
        let arrays = field_arrays(&self.x_edges, &self.y_edges, sim);
        let views = arrays.views();
        self.vtk.write_step(sim.time(), &arrays.field(&views))?;
        self.last_frame_time = sim.time();
        Ok(())
    }

    /// After each communication step: a CSV row, VTK frames and pictures when due.
    fn record(&mut self, sim: &CastingSimulation, plan: &OutputPlan) -> anyhow::Result<()> {
        self.write_row(sim)?;
        self.intervals += 1;
        if self.intervals.is_multiple_of(plan.fields_every) {
            self.write_frame(sim)?;
        }
        while self
            .next_picture_time(plan)
            .is_some_and(|t| sim.time() >= t - 1e-9 * plan.end.max(1.0))
        {
            self.write_maps(sim, &format!("t{:06.1}", sim.time()))?;
            self.next_picture += 1;
        }
        Ok(())
    }

    fn next_picture_time(&self, plan: &OutputPlan) -> Option<f64> {
        plan.pictures.get(self.next_picture).copied()
    }

    /// Temperature and liquid-fraction maps at the current time.
    fn write_maps(&mut self, sim: &CastingSimulation, tag: &str) -> anyhow::Result<()> {
        let arrays = field_arrays(&self.x_edges, &self.y_edges, sim);
        let views = arrays.views();
        let field = arrays.field(&views);
        let mut written = Vec::new();
        if sim.config().physics.flow {
            // The liquid velocity over the liquid fraction (the mushy zone's flow).
            let path = self.out_dir.join(format!("velocity_{tag}.png"));
            let title = format!(
                "Liquid fraction and velocity (max |u| {} m/s)",
                crate::output::png::number_label(sim.max_speed())
            );
            let style = FieldMapStyle {
                title: &title,
                unit: "1",
                time: Some(sim.time()),
                range: Some((0.0, 1.0)),
                arrows: Some(sim.cell_velocity()),
                ..Default::default()
            };
            write_field_map(&path, &field, "liquid_fraction", &style)?;
            written.push(path);
        }
        for (name, title, unit) in &FIELDS[..2] {
            let path = self.out_dir.join(format!("{name}_{tag}.png"));
            let range = (*name == "liquid_fraction").then_some((0.0, 1.0));
            let style = FieldMapStyle {
                title,
                unit,
                time: Some(sim.time()),
                range,
                ..Default::default()
            };
            write_field_map(&path, &field, name, &style)?;
            written.push(path);
        }
        self.files.extend(written);
        Ok(())
    }

    /// The end of the run, in stages: the last frame, the end-of-run maps, the probe
    /// curves, then the summary (also written as summary.json).
    fn finish(
        mut self,
        sim: &CastingSimulation,
        opts: &RunOptions,
        config: &CastingConfig,
        steps: u64,
        wall_time: f64,
    ) -> anyhow::Result<Summary> {
        if self.last_frame_time < sim.time() {
            self.write_frame(sim)?;
        }
        self.write_maps(sim, "final")?;
        let pores = self.write_final_maps(sim)?;
        self.write_probe_curves()?;
        self.files.push(self.csv.finish()?);
        self.files.push(self.vtk.pvd_path());
        let mut summary = Summary::new(
            opts.scene.clone(),
            config.preset.name(),
            sim.time(),
            steps,
            wall_time,
        );
        thermal_metrics(&mut summary, sim, config);
        physics_metrics(&mut summary, sim, config, pores.as_ref());
        summary.set_files(&self.out_dir, &self.files);
        summary.write_json(&self.out_dir.join("summary.json"))?;
        Ok(summary)
    }

    /// The maps only the end of a run has: the foundry maps (cooling rate, gradient,
    /// local solidification time, Niyama), the macrosegregation and the pores;
    /// returns the pore statistics (`None` without porosity).
    fn write_final_maps(&mut self, sim: &CastingSimulation) -> anyhow::Result<Option<PoreStats>> {
        let arrays = field_arrays(&self.x_edges, &self.y_edges, sim);
        let views = arrays.views();
        let field = arrays.field(&views);
        let mut maps = write_foundry_maps(&self.out_dir, sim, &field);
        write_segregation_maps(&self.out_dir, &mut maps, sim, &field)?;
        let pores =
            write_pore_pictures(&self.out_dir, &mut maps, self.initial_hydrogen, sim, &field)?;
        self.files.extend(maps);
        Ok(pores)
    }

    /// Temperature and liquid fraction at the probe against time.
    fn write_probe_curves(&mut self) -> anyhow::Result<()> {
        let curves_path = self.out_dir.join("probe_temperature.png");
        write_curves(
            &curves_path,
            &self.time,
            &[Curve {
                label: "probe.T (K)",
                y: &self.probe_temperature,
            }],
            &CurveStyle {
                title: "Temperature at the probe",
                y_label: "T (K)",
                ..Default::default()
            },
        )?;
        let fraction_path = self.out_dir.join("probe_liquid_fraction.png");
        write_curves(
            &fraction_path,
            &self.time,
            &[Curve {
                label: "probe.liquid_fraction",
                y: &self.probe_liquid_fraction,
            }],
            &CurveStyle {
                title: "Liquid fraction at the probe",
                y_label: "g_l (1)",
                ..Default::default()
            },
        )?;
        self.files.push(curves_path);
        self.files.push(fraction_path);
        Ok(())
    }
}

/// Foundry maps at the end: where and how fast each cell solidified. A field with no
/// finite value yet (Niyama before any cell solidified) has nothing to draw; that
/// is not an error of the run, and its map is left out.
fn write_foundry_maps(
    out_dir: &Path,
    sim: &CastingSimulation,
    field: &StructuredField,
) -> Vec<PathBuf> {
    let mut maps = Vec::new();
    for (name, title, unit) in &FIELDS[2..] {
        let path = out_dir.join(format!("{name}_final.png"));
        let style = FieldMapStyle {
            title,
            unit,
            time: Some(sim.time()),
            ..Default::default()
        };
        if write_field_map(&path, field, name, &style).is_ok() {
            maps.push(path);
        }
    }
    maps
}

/// Segregation maps at the end of the solutes the model carries, with a colour range
/// symmetric around 0; the paths pushed to `files`.
fn write_segregation_maps(
    out_dir: &Path,
    files: &mut Vec<PathBuf>,
    sim: &CastingSimulation,
    field: &StructuredField,
) -> anyhow::Result<()> {
    let names: Vec<&str> = field.cell_arrays.iter().map(|v| v.0).collect();
    for (name, _, title, unit) in SEGREGATION_FIELDS {
        if !names.contains(&name) || !sim.config().physics.solutes.any() {
            continue;
        }
        let values = field.array(name)?;
        let m = values.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-12);
        let path = out_dir.join(format!("{name}_final.png"));
        let style = FieldMapStyle {
            title,
            unit,
            time: Some(sim.time()),
            range: Some((-m, m)),
            ..Default::default()
        };
        write_field_map(&path, field, name, &style)?;
        files.push(path);
    }
    Ok(())
}

/// The summary lines every casting run has: mesh, step, solidification and the
/// energy balance, the temperature range at the end.
fn thermal_metrics(summary: &mut Summary, sim: &CastingSimulation, config: &CastingConfig) {
    let totals = sim.totals();
    let n = config.numerics();
    summary.metric(
        "cells",
        (n.nx * n.ny) as f64,
        "1",
        &format!("{} × {} finite volumes", n.nx, n.ny),
    );
    summary.metric("dt", n.dt, "s", "internal time step (upper bound)");
    summary.metric(
        "solid_fraction",
        totals.solid_fraction,
        "1",
        "solid volume fraction of the casting",
    );
    summary.metric(
        "solidification_end",
        totals.solidification_end_time,
        "s",
        "time the last liquid disappeared (-1: not yet)",
    );
    summary.metric(
        "min_niyama",
        totals.min_niyama,
        "K^0.5 s^0.5/m",
        "lowest Niyama value (-1: none evaluated)",
    );
    summary.metric(
        "energy_balance_error",
        totals.energy_balance_error,
        "1",
        "(enthalpy change - boundary heat in) / heat in",
    );
    summary.metric(
        "min_temperature",
        totals.min_temperature,
        "K",
        "coldest cell at the end",
    );
    summary.metric(
        "max_temperature",
        totals.max_temperature,
        "K",
        "hottest cell at the end",
    );
}

/// The summary lines of the physics the scene switched on: feeding (flow),
/// macrosegregation (solutes), pores, and the coupling cycles of flow and solutes.
fn physics_metrics(
    summary: &mut Summary,
    sim: &CastingSimulation,
    config: &CastingConfig,
    pores: Option<&PoreStats>,
) {
    if config.physics.flow {
        let (fed, unfed) = sim.feeding();
        summary.metric(
            "fed_volume",
            fed,
            "m2",
            "melt fed through open walls (per metre of depth)",
        );
        summary.metric(
            "unfed_shrinkage",
            unfed,
            "m2",
            "shrinkage of liquid pockets cut off from every opening (per metre of depth)",
        );
    }
    for (name, solute, _, _) in SEGREGATION_FIELDS {
        if let Some((lo, hi)) = sim.segregation_range(solute) {
            summary.metric(
                &format!("{name}_min"),
                100.0 * lo,
                "wt%",
                "lowest mixture-minus-nominal concentration",
            );
            summary.metric(
                &format!("{name}_max"),
                100.0 * hi,
                "wt%",
                "highest mixture-minus-nominal concentration",
            );
        }
    }
    if let Some(p) = pores {
        pore_metrics(summary, p);
    }
    if config.physics.flow || config.physics.solutes.any() {
        summary.metric(
            "coupling_cycles",
            sim.coupling_cycles() as f64,
            "1",
            "sub-steps accepted on a two-branch coupling cycle",
        );
    }
}

/// With porosity: maps of the pore volume fraction and diameter into `out_dir`, and
/// the thesis's figure 2.1 (both against the local cooling rate), the paths pushed
/// to `files`; returns the statistics (`None` without porosity).
fn write_pore_pictures(
    out_dir: &Path,
    files: &mut Vec<PathBuf>,
    initial_hydrogen: f64,
    sim: &CastingSimulation,
    field: &StructuredField,
) -> anyhow::Result<Option<PoreStats>> {
    let Some(fields) = PoreFields::of(sim) else {
        return Ok(None);
    };
    let Some(stats) = PoreStats::of(sim, initial_hydrogen) else {
        return Ok(None);
    };
    for (name, title, unit) in &PORE_FIELDS[..2] {
        let path = out_dir.join(format!("{name}_final.png"));
        let style = FieldMapStyle {
            title,
            unit,
            time: Some(sim.time()),
            ..Default::default()
        };
        write_field_map(&path, field, name, &style)?;
        files.push(path);
    }
    // The scatter needs cells that are solid and hold pores; a run stopped before
    // any has nothing to draw, which is not an error of the run.
    if stats.porosity_fit.is_some() {
        let path = out_dir.join("porosity_cooling_rate.png");
        let title = format!(
            "Pores vs local cooling rate, {} cc/100g H, f_P {}",
            number_label(sim.config().alloy.h.c0),
            number_label(stats.mean_porosity)
        );
        write_cooling_rate_figure(&path, &title, &fields, &stats)?;
        files.push(path);
    }
    Ok(Some(stats))
}

/// The pore lines of the summary.
fn pore_metrics(summary: &mut Summary, p: &PoreStats) {
    summary.metric(
        "porosity_mean",
        p.mean_porosity,
        "1",
        "casting porosity f_P (2.11), the area average of the pore volume fraction",
    );
    summary.metric(
        "porosity_max",
        p.max_porosity,
        "1",
        "largest pore volume fraction of a cell",
    );
    summary.metric(
        "pore_diameter_mean",
        1e6 * p.mean_diameter,
        "µm",
        "area-weighted mean pore diameter over the cells with pores",
    );
    summary.metric(
        "pore_diameter_max",
        1e6 * p.max_diameter,
        "µm",
        "largest mean pore diameter of a cell",
    );
    summary.metric(
        "activation_liquid_fraction_mean",
        p.mean_activation_fraction,
        "1",
        &format!(
            "area-weighted mean liquid fraction at pore origin over the {} of {} cells with pores",
            p.cells_with_pores, p.cells
        ),
    );
    summary.metric(
        "porosity_cooling_rate_slope",
        p.porosity_slope(),
        "1",
        "least-squares exponent of pore volume fraction against local cooling rate",
    );
    summary.metric(
        "pore_diameter_cooling_rate_slope",
        p.diameter_slope(),
        "1",
        "least-squares exponent of pore diameter against local cooling rate",
    );
    summary.metric(
        "hydrogen_balance",
        p.hydrogen_balance,
        "1",
        "(H dissolved + H in pores - H at t = 0 - H fed through the top) / H at t = 0",
    );
}

/// The fields of `sim` on the mesh with edges `x_edges` × `y_edges`.
fn field_arrays<'s>(
    x_edges: &'s [f64],
    y_edges: &'s [f64],
    sim: &'s CastingSimulation,
) -> FieldArrays<'s> {
    let f = sim.fields();
    let mut derived = if sim.config().physics.flow {
        let u = sim.cell_velocity();
        vec![
            (FLOW_FIELDS[0].0, u.iter().map(|v| v[0]).collect()),
            (FLOW_FIELDS[1].0, u.iter().map(|v| v[1]).collect()),
            (FLOW_FIELDS[2].0, sim.pressure().to_vec()),
        ]
    } else {
        Vec::new()
    };
    for (name, solute, _, _) in SEGREGATION_FIELDS {
        if let Some(seg) = sim.segregation(solute) {
            // Mass fraction inside, wt% in the files.
            derived.push((name, seg.iter().map(|v| 100.0 * v).collect()));
        }
    }
    if let (Some(f), Some(d), Some(g), Some(n)) = (
        sim.porosity(),
        sim.pore_diameter(),
        sim.pore_origin_fraction(),
        sim.inclusion_density(),
    ) {
        derived.push((PORE_FIELDS[0].0, f));
        derived.push((PORE_FIELDS[1].0, d.iter().map(|d| 1e6 * d).collect()));
        derived.push((PORE_FIELDS[2].0, g.to_vec()));
        derived.push((PORE_FIELDS[3].0, n));
    }
    FieldArrays {
        x_edges,
        y_edges,
        arrays: [
            (FIELDS[0].0, f.temperature),
            (FIELDS[1].0, f.liquid_fraction),
            (FIELDS[2].0, f.cooling_rate),
            (FIELDS[3].0, f.gradient),
            (FIELDS[4].0, f.solidification_time),
            (FIELDS[5].0, f.niyama),
        ],
        derived,
    }
}

/// The arrays of one frame: borrowed from the simulation, or derived from it (the
/// velocity components, the pressure); [`StructuredField`] views over them.
struct FieldArrays<'s> {
    x_edges: &'s [f64],
    y_edges: &'s [f64],
    arrays: [(&'static str, &'s [f64]); 6],
    derived: Vec<(&'static str, Vec<f64>)>,
}

impl FieldArrays<'_> {
    /// Every array as (name, values).
    fn views(&self) -> Vec<(&'static str, &[f64])> {
        self.arrays
            .iter()
            .copied()
            .chain(self.derived.iter().map(|(n, v)| (*n, v.as_slice())))
            .collect()
    }

    fn field<'v>(&'v self, views: &'v [(&'static str, &'v [f64])]) -> StructuredField<'v> {
        StructuredField {
            x_edges: self.x_edges,
            y_edges: self.y_edges,
            cell_arrays: views,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_porosity_run_writes_pore_columns_arrays_maps_figure_and_summary() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("porous.toml");
        // scenes/a356-porosity-025.toml, the thesis's 0.25 cc/100g casting.
        let (_, text) = castfmu_core::verification::POROSITY_SCENES[1];
        std::fs::write(&scene, text).unwrap();
        let out = dir.path().join("out");
        let opts = RunOptions {
            scene,
            out: Some(out.clone()),
            preset: Some("fast".into()),
        };
        let summary = run_casting_scene(&opts, text).unwrap();
        let metric = |name: &str| {
            summary
                .metrics
                .iter()
                .find(|m| m.name == name)
                .unwrap_or_else(|| panic!("metric {name} missing"))
                .value
        };
        // (2.12) conserves hydrogen to round-off (core/tests/casting/porosity.rs: 1e-8 is
        // the must-show); the summary must report that, not a sign-flipped sum.
        assert!(metric("hydrogen_balance").abs() < 1e-8);
        let f_p = metric("porosity_mean");
        assert!(f_p > 0.0 && f_p <= metric("porosity_max"));
        assert!(metric("pore_diameter_mean") <= metric("pore_diameter_max"));
        let g = metric("activation_liquid_fraction_mean");
        assert!((0.0..=1.0).contains(&g), "{g}");
        let csv = crate::output::csv::read_time_series(&out.join("probes.csv")).unwrap();
        let cast = csv
            .column("casting.porosity")
            .expect("casting.porosity column");
        // The last row is the summary's f_P (same function, same state).
        assert_eq!(*cast.last().unwrap(), f_p);
        for name in PORE_SERIES {
            assert!(csv.column(name).is_some(), "{name} column missing");
        }
        assert_eq!(
            *csv.column("casting.max_porosity").unwrap().last().unwrap(),
            metric("porosity_max")
        );
        let frames: Vec<_> = std::fs::read_dir(out.join("fields"))
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "vtu"))
            .collect();
        let vtu = std::fs::read_to_string(&frames[0]).unwrap();
        for (name, _, _) in PORE_FIELDS {
            assert!(
                vtu.contains(&format!("Name=\"{name}\"")),
                "{name} not in the VTK frame"
            );
        }
        for png in [
            "porosity_final.png",
            "pore_diameter_final.png",
            "porosity_cooling_rate.png",
        ] {
            assert!(out.join(png).is_file(), "{png} not written");
        }
        // The inclusions are a pseudo-solute, never a segregation map.
        assert!(!out.join("segregation_inclusions_final.png").exists());
    }
}
