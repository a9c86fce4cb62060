//! `castfmu run` of a bifilm scene (`model = "bifilm"`): the IEFGM solver on the
//! scene's communication grid, with a progress bar, the CSV history of Bifilm.fmu's
//! outputs, VTK series of the fluid mesh (velocity, pressure) and of the particles,
//! PNG frames like the thesis figures, curves, and the summary.
//!
//! The run advances on fmpy's communication grid t_n = n · `output.interval` (the
//! last step shortened to land on `run.end`) and calls the same
//! `IefgmSimulation::advance` and the same output function as Bifilm.fmu's
//! fmi2DoStep, so an fmpy run of the FMU with `output_interval = output.interval`
//! gives the same history bit for bit.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{anyhow, bail, Context as _};
use bifilm::outputs::{output_values, Output, OUTPUTS};
use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::{BifilmConfig, FarField};

use super::options::{parse_preset, RunOptions};
use crate::output::csv::TimeSeriesWriter;
use crate::output::frame::{write_fsi_frame, FsiFrame};
use crate::output::png::{write_curves, Curve, CurveStyle};
use crate::output::progress::Progress;
use crate::output::summary::Summary;
use crate::output::vtk::{FieldSeries, UnstructuredPiece, VtkEncoding};

/// Runs a bifilm scene whose TOML text was read from `opts.scene`.
pub(super) fn run_bifilm(opts: &RunOptions, scene_toml: &str) -> anyhow::Result<Summary> {
    let scene = opts.scene.display().to_string();
    let mut config = BifilmConfig::from_toml_str(scene_toml)
        .map_err(|e| anyhow!("scene file `{scene}`: {e}"))?;
    if let Some(name) = &opts.preset {
        config.numerics.preset = parse_preset(name)?;
        config
            .validate()
            .map_err(|e| anyhow!("scene file `{scene}` with --preset {name}: {e}"))?;
    }
    let out_dir = opts.out_dir();
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create output directory `{}`", out_dir.display()))?;

    let wall = Instant::now();
    let setup = config
        .setup()
        .map_err(|e| anyhow!("scene `{scene}`: {e}"))?;
    let mut sim = IefgmSimulation::new(setup).map_err(|e| anyhow!("scene `{scene}`: {e}"))?;
    if config.farfield.enabled {
        // A native run has no master: the far field is a fluid at rest (the FMU's
        // start values of its inputs).
        FarField::at_rest(config.domain.width, config.domain.height)
            .apply(&mut sim)
            .map_err(|e| anyhow!("scene `{scene}`: {e}"))?;
    }
    // Thermal walls of kind `farfield` take the FMU's start values (550 K) in a native
    // run, as `setup` gave them.
    let mut writer = BifilmWriter::create(&out_dir, &config, &sim)?;
    let progress = Progress::start("bifilm", config.run.end);
    let end = config.run.end;
    let interval = config.output_interval();

    // The communication grid of fmpy's simulate_fmu: t_n = n · interval, the last
    // point clamped to the end unless within its 1e-9 relative isclose, so that an
    // fmpy run of Bifilm.fmu takes the very same steps h_n = t_{n+1} − t_n.
    let isclose = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
    let mut failure = None;
    let mut t = 0.0;
    let mut n = 0u64;
    while !(t > end || isclose(t, end)) {
        let mut next = (n + 1) as f64 * interval;
        if next > end && !isclose(next, end) {
            next = end;
        }
        if let Err(e) = sim.advance(next - t) {
            failure = Some(e);
            // The state is that of the last completed internal step: record it.
            writer.record(&sim, sim.time())?;
            break;
        }
        t = next;
        n += 1;
        progress.set_time(t);
        writer.record(&sim, t)?;
    }
    progress.finish();
    let summary = writer.finish(&sim, opts, &config, wall.elapsed().as_secs_f64())?;
    if let Some(e) = failure {
        bail!(
            "the run of `{scene}` stopped at t = {} s: {} — the results up to that time are in \
             `{}`; a smaller coupling.max_step or coupling.safety, or coupling.scheme = \
             \"implicit\", may get through",
            e.reached_time,
            e.error,
            out_dir.display()
        );
    }
    Ok(summary)
}

/// Everything a bifilm run writes.
struct BifilmWriter {
    out_dir: PathBuf,
    csv: TimeSeriesWriter,
    fluid_vtk: FieldSeries,
    solid_vtk: FieldSeries,
    fields_every: usize,
    intervals: usize,
    last_frame_time: f64,
    pictures: Vec<f64>,
    next_picture: usize,
    files: Vec<PathBuf>,
    /// (time, every output) after each communication step.
    history: Vec<(f64, Vec<f64>)>,
    /// Reference speed and length of the force coefficients.
    scales: Option<[f64; 2]>,
}

impl BifilmWriter {
    fn create(
        out_dir: &Path,
        config: &BifilmConfig,
        sim: &IefgmSimulation,
    ) -> anyhow::Result<Self> {
        let names: Vec<&str> = OUTPUTS.iter().map(|o| o.2).collect();
        let fields = out_dir.join("fields");
        let mut pictures: Vec<f64> = config.output.pictures.clone();
        pictures.sort_by(f64::total_cmp);
        let mut writer = Self {
            out_dir: out_dir.to_path_buf(),
            csv: TimeSeriesWriter::create(&out_dir.join("history.csv"), &names)?,
            fluid_vtk: FieldSeries::create(&fields, "fluid", VtkEncoding::Base64)?,
            solid_vtk: FieldSeries::create(&fields, "particles", VtkEncoding::Base64)?,
            fields_every: config.output.fields_every.max(1) as usize,
            intervals: 0,
            last_frame_time: f64::NEG_INFINITY,
            pictures,
            next_picture: 0,
            files: Vec::new(),
            history: Vec::new(),
            scales: config.coefficient_scales(),
        };
        writer.write_row(sim, 0.0)?;
        writer.write_fields(sim)?;
        // A picture asked for at t = 0 (the initial state).
        writer.write_due_pictures(sim)?;
        Ok(writer)
    }

    /// A CSV row at communication time `t` (s).
    fn write_row(&mut self, sim: &IefgmSimulation, t: f64) -> anyhow::Result<()> {
        let values = output_values(sim, self.scales, 0.0);
        self.csv.write_row(t, &values)?;
        self.history.push((t, values));
        Ok(())
    }

    fn write_fields(&mut self, sim: &IefgmSimulation) -> anyhow::Result<()> {
        let fluid = sim.fluid();
        let mesh = fluid.mesh();
        let mut piece = UnstructuredPiece::quads(mesh.xs(), mesh.ys());
        piece
            .point_data
            .push(("velocity", 2, fluid.velocity().to_vec()));
        piece.cell_data.push(("pressure", fluid.element_pressure()));
        if let Some(th) = sim.thermal() {
            piece
                .point_data
                .push(("temperature", 1, th.heat().temperature().to_vec()));
        }
        self.fluid_vtk.write_piece_step(sim.time(), &piece)?;
        let mut particles = UnstructuredPiece::point_set(sim.particles());
        let velocities: Vec<f64> = sim
            .particle_velocities()
            .iter()
            .flat_map(|v| [v[0], v[1]])
            .collect();
        particles.point_data.push(("velocity", 2, velocities));
        particles
            .point_data
            .push(("area", 1, sim.solid().particle_areas().to_vec()));
        self.solid_vtk.write_piece_step(sim.time(), &particles)?;
        self.last_frame_time = sim.time();
        Ok(())
    }

    fn write_picture(&mut self, sim: &IefgmSimulation, tag: &str) -> anyhow::Result<()> {
        let fluid = sim.fluid();
        let gauss = gauss_points_now(sim);
        let path = self.out_dir.join(format!("frame_{tag}.png"));
        write_fsi_frame(
            &path,
            &FsiFrame {
                xs: fluid.mesh().xs(),
                ys: fluid.mesh().ys(),
                velocity: fluid.velocity(),
                particles: sim.particles(),
                gauss_points: &gauss,
                temperature: sim.thermal().map(|th| th.heat().temperature()),
                time: sim.time(),
                title: if sim.thermal().is_some() {
                    "Temperature, fluid velocity and solid"
                } else {
                    "Fluid velocity and solid"
                },
            },
        )?;
        self.files.push(path);
        Ok(())
    }

    fn write_due_pictures(&mut self, sim: &IefgmSimulation) -> anyhow::Result<()> {
        let slack = 1e-9 * sim.time().abs().max(1e-3);
        while let Some(&t) = self.pictures.get(self.next_picture) {
            if sim.time() < t - slack {
                break;
            }
            self.write_picture(sim, &format!("t{:.4}", sim.time()))?;
            self.next_picture += 1;
        }
        Ok(())
    }

    /// After each communication step: a CSV row, VTK frames and pictures when due.
    fn record(&mut self, sim: &IefgmSimulation, t: f64) -> anyhow::Result<()> {
        self.write_row(sim, t)?;
        self.intervals += 1;
        if self.intervals.is_multiple_of(self.fields_every) {
            self.write_fields(sim)?;
        }
        self.write_due_pictures(sim)
    }

    fn column(&self, o: Output) -> Vec<f64> {
        self.history.iter().map(|(_, v)| v[o.index()]).collect()
    }

    /// The end of the run, in stages: the last frame and picture, the curves, then the
    /// summary (also written as summary.json).
    fn finish(
        mut self,
        sim: &IefgmSimulation,
        opts: &RunOptions,
        config: &BifilmConfig,
        wall_time: f64,
    ) -> anyhow::Result<Summary> {
        if self.last_frame_time < sim.time() {
            self.write_fields(sim)?;
        }
        self.write_picture(sim, "final")?;
        let ode = CylinderFall::of(config);
        self.write_curves(&ode)?;
        let mut summary = self.summary(sim, opts, config, wall_time, &ode);
        self.files.push(self.csv.finish()?);
        self.files.push(self.fluid_vtk.pvd_path());
        self.files.push(self.solid_vtk.pvd_path());
        summary.set_files(&self.out_dir, &self.files);
        summary.write_json(&self.out_dir.join("summary.json"))?;
        Ok(summary)
    }

    /// The fall speed beside the rigid-cylinder ODE, and the area change, against
    /// time.
    fn write_curves(&mut self, ode: &CylinderFall) -> anyhow::Result<()> {
        let time: Vec<f64> = self.history.iter().map(|(t, _)| *t).collect();
        let fall: Vec<f64> = self.column(Output::VelocityY).iter().map(|v| -v).collect();
        let ode_speed: Vec<f64> = time.iter().map(|&t| ode.speed(t)).collect();
        let speed_path = self.out_dir.join("fall_speed.png");
        write_curves(
            &speed_path,
            &time,
            &[
                Curve {
                    label: "-solid.velocity_y (m/s)",
                    y: &fall,
                },
                Curve {
                    label: "rigid cylinder ODE, C_D = 1, no walls",
                    y: &ode_speed,
                },
            ],
            &CurveStyle {
                title: "Fall speed of the solid",
                y_label: "v (m/s)",
                ..Default::default()
            },
        )?;
        let area = self.column(Output::AreaChange);
        let area_path = self.out_dir.join("area_change.png");
        write_curves(
            &area_path,
            &time,
            &[Curve {
                label: "solid.area_change",
                y: &area,
            }],
            &CurveStyle {
                title: "Area change (A - A0)/A0 of the solid",
                y_label: "(1)",
                ..Default::default()
            },
        )?;
        self.files.push(speed_path);
        self.files.push(area_path);
        Ok(())
    }

    /// Largest |value| of output `o` over the communication points.
    fn max_abs(&self, o: Output) -> f64 {
        self.column(o).iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    /// The summary's metrics: the sizes and cost, where the solid ended, and the
    /// extremes over the run.
    fn summary(
        &self,
        sim: &IefgmSimulation,
        opts: &RunOptions,
        config: &BifilmConfig,
        wall_time: f64,
        ode: &CylinderFall,
    ) -> Summary {
        let d = sim.diagnostics();
        let n = config.numerics();
        let steps = d.substeps;
        let mut summary = Summary::new(
            opts.scene.clone(),
            config.numerics.preset.name(),
            sim.time(),
            steps,
            wall_time,
        );
        let mesh = sim.fluid().mesh();
        let elements = match sim.refinement() {
            Some(r) => format!(
                "{} × {} Q4 elements: the {} × {} base refined {} times over the solid's patch ({} moves)",
                mesh.nx(),
                mesh.ny(),
                n.nx,
                n.ny,
                r.levels,
                sim.remeshes()
            ),
            None => format!("{} × {} Q4 elements", n.nx, n.ny),
        };
        summary.metric("fluid_elements", mesh.n_elements() as f64, "1", &elements);
        summary.metric(
            "particles",
            sim.solid().len() as f64,
            "1",
            "solid particles",
        );
        summary.metric(
            "time_per_step",
            if steps > 0 {
                wall_time / steps as f64
            } else {
                0.0
            },
            "s",
            "wall time per internal coupled step",
        );
        summary.metric(
            "fall_speed",
            -d.velocity[1],
            "m/s",
            "-solid.velocity_y at the end",
        );
        summary.metric(
            "ode_terminal_speed",
            ode.terminal_speed,
            "m/s",
            "terminal speed of the C_D = 1 rigid-cylinder ODE (no walls)",
        );
        summary.metric(
            "centroid_y",
            d.centroid[1],
            "m",
            "solid centroid y at the end",
        );
        summary.metric(
            "frontal_width",
            d.frontal_width,
            "m",
            "x extent of the solid at the end",
        );
        summary.metric(
            "max_area_change",
            self.max_abs(Output::AreaChange),
            "1",
            "largest |A - A0|/A0 over the communication points",
        );
        summary.metric(
            "max_strain",
            d.max_strain,
            "1",
            "largest principal strain at the end",
        );
        summary.metric(
            "max_reynolds",
            self.max_abs(Output::Reynolds),
            "1",
            "largest Reynolds number rho_f |v| d / mu seen",
        );
        summary.metric(
            "max_action_reaction_residual",
            self.max_abs(Output::ActionReaction),
            "1",
            "largest relative force-balance residual seen at a communication point",
        );
        if let Some(t) = d.thermal {
            summary.metric(
                "solid_temperature",
                t.solid_temperature,
                "K",
                "temperature at the solid's centroid at the end",
            );
            summary.metric(
                "max_thermal_balance_residual",
                self.max_abs(Output::ThermalBalance),
                "1",
                "largest relative heat-balance residual of a step seen at a communication point",
            );
            summary.metric(
                "max_fluid_speed",
                self.max_abs(Output::FluidMaxSpeed),
                "m/s",
                "largest nodal fluid speed seen (the convection's strength)",
            );
        }
        self.force_metrics(&mut summary, &d);
        if d.ring.is_some() {
            self.ring_metrics(&mut summary);
        }
        summary
    }

    /// The ring bifilm's wall and opening over the run (thesis ch. V: 20 µm → 6–61 µm,
    /// Re ≈ 200 on the domain height at 4.22 s).
    fn ring_metrics(&self, summary: &mut Summary) {
        let column = |o: Output| self.column(o);
        let min = |o: Output| column(o).iter().copied().fold(f64::INFINITY, f64::min);
        let max = |o: Output| column(o).iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let last = |o: Output| column(o).last().copied().unwrap_or(0.0);
        let rows = [
            (
                "wall_min",
                last(Output::RingWallMin),
                "m",
                "thinnest wall at the end",
            ),
            (
                "wall_max",
                last(Output::RingWallMax),
                "m",
                "thickest wall at the end",
            ),
            (
                "wall_min_seen",
                min(Output::RingWallMin),
                "m",
                "thinnest wall at any communication point",
            ),
            (
                "wall_max_seen",
                max(Output::RingWallMax),
                "m",
                "thickest wall at any communication point",
            ),
            (
                "inner_area",
                last(Output::RingInnerArea),
                "m2",
                "area the wall encloses at the end",
            ),
            (
                "inner_area_change",
                last(Output::RingInnerAreaChange),
                "1",
                "the opening at the end, (A_in - A_in0)/A_in0",
            ),
            (
                "max_inner_area_change",
                max(Output::RingInnerAreaChange),
                "1",
                "largest opening at a communication point",
            ),
            (
                "reynolds_height",
                last(Output::ReynoldsHeight),
                "1",
                "rho_f |v|max H / mu at the end",
            ),
        ];
        for (key, value, unit, what) in rows {
            summary.metric(key, value, unit, what);
        }
    }

    /// The force on the solid at the end (both estimates) and, with a reference speed,
    /// its coefficients: the last value and the extremes over the communication points
    /// (C_D max, C_L max of an unsteady wake).
    fn force_metrics(&self, summary: &mut Summary, d: &castfmu_core::bifilm::iefgm::Diagnostics) {
        let f = d.body_force;
        let rows = [
            (
                "force_x",
                f.force[0],
                "N/m",
                "solid.force_x at the end (interaction force)",
            ),
            (
                "force_y",
                f.force[1],
                "N/m",
                "solid.force_y at the end (interaction force)",
            ),
            (
                "torque",
                f.torque,
                "N",
                "solid.torque at the end (N m per metre)",
            ),
            (
                "force_cv_x",
                f.cv_force[0],
                "N/m",
                "force x at the end, control-volume balance",
            ),
            (
                "force_cv_y",
                f.cv_force[1],
                "N/m",
                "force y at the end, control-volume balance",
            ),
            (
                "pressure_difference",
                f.pressure_difference,
                "Pa",
                "p(front) - p(back) across the solid at the end",
            ),
        ];
        for (key, value, unit, what) in rows {
            summary.metric(key, value, unit, what);
        }
        if self.scales.is_none() {
            return;
        }
        let last = |o: Output| self.column(o).last().copied().unwrap_or(0.0);
        let max = |o: Output| {
            self.column(o)
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max)
        };
        summary.metric(
            "drag_coefficient",
            last(Output::DragCoefficient),
            "1",
            "C_D = 2 F_x/(rho_f U^2 L) at the end",
        );
        summary.metric(
            "lift_coefficient",
            last(Output::LiftCoefficient),
            "1",
            "C_L = 2 F_y/(rho_f U^2 L) at the end",
        );
        summary.metric(
            "max_drag_coefficient",
            max(Output::DragCoefficient),
            "1",
            "largest C_D at a communication point",
        );
        summary.metric(
            "max_lift_coefficient",
            max(Output::LiftCoefficient),
            "1",
            "largest C_L at a communication point",
        );
    }
}

/// The fall of a rigid cylinder with C_D = 1 and no walls (PHYSICS.md part B,
/// "Verification references"), the curve beside the solid's fall speed:
/// v(t) = v_t tanh(t sqrt(a b)), a = (1 − ρf/ρs)|g|, b = 2 ρf C_D / (π ρs d),
/// v_t = sqrt(a/b).
struct CylinderFall {
    /// a (m/s²).
    a: f64,
    /// b (1/m).
    b: f64,
    /// Terminal speed v_t (m/s), signed as a (negative for a solid lighter than
    /// the fluid).
    terminal_speed: f64,
}

impl CylinderFall {
    fn of(config: &BifilmConfig) -> Self {
        let (rf, rs) = (config.fluid.density, config.solid.density);
        let g = config.gravity.x.hypot(config.gravity.y);
        let a = (1.0 - rf / rs) * g;
        let b = 2.0 * rf / (std::f64::consts::PI * rs * config.solid.size);
        let terminal_speed = (a / b).abs().sqrt() * a.signum();
        Self {
            a,
            b,
            terminal_speed,
        }
    }

    /// v(t) (m/s).
    fn speed(&self, t: f64) -> f64 {
        self.terminal_speed * (t * (self.a * self.b).abs().sqrt()).tanh()
    }
}

/// The Gauss points of the solid's background cells in the current configuration,
/// x_g = Σ_I φ_I(X_g) x_I with the reference shape functions and the simulation's
/// particle positions (in tracer and rigid modes the solid itself is never
/// re-committed, so its own configuration stays the reference one).
fn gauss_points_now(sim: &IefgmSimulation) -> Vec<[f64; 2]> {
    let table = &sim.solid().efg().gauss_shapes;
    let x = sim.particles();
    (0..table.start.len().saturating_sub(1))
        .map(|g| {
            (table.start[g]..table.start[g + 1]).fold([0.0; 2], |acc, k| {
                let p = x[table.node[k]];
                [acc[0] + table.phi[k] * p[0], acc[1] + table.phi[k] * p[1]]
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::options::RunOptions;
    use super::run_bifilm;
    use crate::output::csv::read_time_series;
    use bifilm::outputs::OUTPUTS;

    /// The quick case: fast preset on an 11 × 21 box, a 37-particle disk.
    const QUICK: &str = r#"
model = "bifilm"
[mesh]
nx = 11
ny = 21
[solid]
rings = 3
[numerics]
preset = "fast"
[run]
end = 0.01
[output]
interval = 0.002
pictures = [0.004]
fields_every = 2
"#;

    fn run_text(
        text: &str,
    ) -> (
        tempfile::TempDir,
        anyhow::Result<crate::output::summary::Summary>,
    ) {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("quick.toml");
        std::fs::write(&scene, text).unwrap();
        let opts = RunOptions {
            scene,
            out: Some(dir.path().join("out")),
            preset: None,
        };
        let result = run_bifilm(&opts, text);
        (dir, result)
    }

    #[test]
    fn a_bifilm_scene_writes_history_fields_frames_and_summary() {
        let (dir, result) = run_text(QUICK);
        let summary = result.expect("the quick scene runs");
        let out = dir.path().join("out");
        assert!((summary.end_time - 0.01).abs() < 1e-12);
        let history = read_time_series(&out.join("history.csv")).unwrap();
        // the FMU's output names are the columns: a CSV of an fmpy run compares
        // column by column
        for o in OUTPUTS {
            assert!(history.column(o.2).is_some(), "column {}", o.2);
        }
        let y = history.column("solid.centroid_y").unwrap();
        assert_eq!(y.len(), 6, "t = 0 and 5 intervals");
        assert!(y[5] < y[0], "the disk falls: {y:?}");
        for name in [
            "summary.json",
            "frame_t0.0040.png",
            "frame_final.png",
            "fall_speed.png",
            "fields/fluid.pvd",
            "fields/particles.pvd",
            "fields/fluid_0003.vtu",
        ] {
            assert!(out.join(name).is_file(), "{name} missing");
        }
    }

    /// A step that cannot be completed (Picard allowed one iteration at 1e-14) stops
    /// the run with the time reached; everything computed is written.
    #[test]
    fn a_failed_step_still_writes_everything_computed() {
        let text = QUICK.replace(
            "preset = \"fast\"",
            "preset = \"fast\"\nnonlinear = \"picard\"\nfluid_max_iterations = 1\nfluid_tolerance = 1e-14",
        );
        let (dir, result) = run_text(&text);
        let err = result.expect_err("the run cannot complete");
        let msg = format!("{err:#}");
        assert!(
            msg.contains("stopped at t = ") && msg.contains("quick.toml"),
            "{msg}"
        );
        let out = dir.path().join("out");
        for name in [
            "history.csv",
            "summary.json",
            "frame_final.png",
            "fields/fluid.pvd",
        ] {
            assert!(out.join(name).is_file(), "{name} missing");
        }
    }
}
