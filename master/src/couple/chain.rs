//! The master algorithm: the time line of a coupled scene, each communication step
//! with every state saved first, Gauss–Seidel or Jacobi ordering, optional
//! fixed-point passes, rollback and step halving on fmi2Discard.

use std::collections::VecDeque;
use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::bail;
use castfmu_core::casting::casting_params;
use castfmu_core::exchange::{ExchangeGrid, GRID_NX, GRID_NY, GRID_POINTS};

use super::bifilm::{BifilmRun, EndReason, Phase};
use super::in_process::UnitSource;
use super::scene::{Algorithm, CoupleScene};
use super::unit::{set_parameters, StepStatus, Unit};
use super::window::{self, CastingReferences, WindowSample};
use crate::output::csv::TimeSeriesWriter;
use crate::output::png::Track;
use crate::output::progress::Progress;

/// Times closer than this fraction of the smallest step are the same instant.
const TIME_TOLERANCE: f64 = 1e-9;

/// What the master spent its wall time on (s).
#[derive(Clone, Copy, Debug, Default)]
pub struct MasterTiming {
    /// fmi2DoStep of every unit.
    pub units: Duration,
    /// Window placement, reads and far-field writes.
    pub exchange: Duration,
    /// fmi2GetFMUstate / fmi2SetFMUstate.
    pub states: Duration,
    /// Bifilm instantiation and initialisation.
    pub setup: Duration,
}

/// Counts of the run.
#[derive(Clone, Copy, Debug, Default)]
pub struct ChainCounts {
    pub steps: u64,
    pub rollbacks: u64,
    /// Extra fixed-point passes (all units rolled back and the step repeated).
    pub repeated_passes: u64,
    /// Largest relative far-field change the last pass of a step left.
    pub max_pass_change: f64,
    pub smallest_step: f64,
}

/// A pore-origin request waiting for the casting's next step.
#[derive(Clone, Copy, Debug)]
struct PendingOrigin {
    bifilm: usize,
    density: f64,
}

/// How one attempt at a communication step ended.
enum Attempt {
    Accepted,
    Discarded { unit: String, reason: String },
}

/// The chain while it runs.
pub struct Chain {
    pub scene: CoupleScene,
    pub casting: Box<dyn Unit>,
    /// The casting without the feedback, on the same step grid.
    pub reference: Option<Box<dyn Unit>>,
    refs: CastingReferences,
    pub bifilms: Vec<BifilmRun>,
    source: Box<dyn UnitSource>,
    scalar_vrs: Vec<u32>,
    casting_csv: Option<TimeSeriesWriter>,
    reference_csv: Option<TimeSeriesWriter>,
    pending: VecDeque<PendingOrigin>,
    /// Cumulative origin.density sent to the casting (1/m³).
    pub origins_sent: f64,
    /// Hydrogen dissolved in the casting at t = 0 (kg/m; 0 without hydrogen).
    pub initial_hydrogen: f64,
    pub time: f64,
    pub timing: MasterTiming,
    pub counts: ChainCounts,
    out_dir: std::path::PathBuf,
}

/// The Real scalar outputs of Casting.fmu the chain records, by FMI name.
pub fn casting_scalar_names() -> Vec<String> {
    casting::outputs::Output::all()
        .filter(|o| o.is_real() && !matches!(o, casting::outputs::Output::Window(_)))
        .map(|o| o.name())
        .collect()
}

impl Chain {
    /// Instantiates and initialises the casting (and its reference) from `source`.
    pub fn new(
        scene: CoupleScene,
        out_dir: &Path,
        source: Box<dyn UnitSource>,
    ) -> anyhow::Result<Self> {
        let casting = casting_unit(source.as_ref(), "casting", &scene)?;
        let reference = if scene.master.reference {
            Some(casting_unit(source.as_ref(), "casting-reference", &scene)?)
        } else {
            None
        };
        let refs = CastingReferences::of(casting.as_ref())?;
        let names = casting_scalar_names();
        let scalar_vrs = names
            .iter()
            .map(|n| casting.vr(n))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let casting_csv = Some(TimeSeriesWriter::create(
            &out_dir.join("casting.csv"),
            &name_refs,
        )?);
        let reference_csv = match reference {
            Some(_) => Some(TimeSeriesWriter::create(
                &out_dir.join("casting-reference.csv"),
                &name_refs,
            )?),
            None => None,
        };
        let bifilms = scene.bifilms.iter().cloned().map(BifilmRun::new).collect();
        let mut chain = Self {
            scene,
            casting,
            reference,
            refs,
            bifilms,
            source,
            scalar_vrs,
            casting_csv,
            reference_csv,
            pending: VecDeque::new(),
            origins_sent: 0.0,
            initial_hydrogen: 0.0,
            time: 0.0,
            timing: MasterTiming::default(),
            counts: ChainCounts {
                smallest_step: f64::INFINITY,
                ..ChainCounts::default()
            },
            out_dir: out_dir.to_path_buf(),
        };
        chain.write_casting_rows()?;
        let dissolved = chain.casting.vr("casting.dissolved_hydrogen")?;
        chain.initial_hydrogen = chain.casting.get_real(dissolved)?;
        Ok(chain)
    }

    /// Runs the time line to the end. On an error the rows computed so far are in the
    /// CSV files (flushed by [`Chain::finish`], which the caller runs either way).
    pub fn run(&mut self, progress: &Progress) -> anyhow::Result<()> {
        let end = self.scene.master.end;
        let mut limit = f64::INFINITY;
        loop {
            let tol = TIME_TOLERANCE * self.scene.master.min_step;
            self.immerse_due(tol)?;
            if self.time >= end - tol || self.done()? {
                break;
            }
            let nominal = if self.bifilms.iter().any(BifilmRun::is_immersed) {
                self.scene.master.immersed_step
            } else {
                self.scene.master.step
            };
            let event = self.next_event();
            let planned = nominal.min(limit);
            // Within round-off of the event: land on it, no sliver step after.
            let h = if event - self.time <= planned * (1.0 + 1e-6) {
                event - self.time
            } else {
                planned
            };
            match self.attempt(self.time, h)? {
                Attempt::Accepted => {
                    // A step that ends on an event lands on it exactly (no drift of
                    // the sum of steps).
                    self.time = if h == event - self.time {
                        event
                    } else {
                        self.time + h
                    };
                    self.counts.steps += 1;
                    self.counts.smallest_step = self.counts.smallest_step.min(h);
                    // Grow back after an accepted step, up to the nominal step.
                    limit = if limit * 2.0 >= nominal {
                        f64::INFINITY
                    } else {
                        limit * 2.0
                    };
                    self.after_step(tol)?;
                    progress.set_time(self.time);
                }
                Attempt::Discarded { unit, reason } => {
                    self.counts.rollbacks += 1;
                    // Half the planned step (not of its round-off stretch to an
                    // event): the grid a run started at the half step takes.
                    let half = 0.5 * h.min(planned);
                    if half < self.scene.master.min_step {
                        bail!(
                            "the step from t = {} s could not be completed: {unit} discarded it \
                             at every step down to {h} s, and half of it is below master.min_step \
                             = {} s; the last discard said: {reason}. Every result up to t = {} s \
                             is written; a smaller master.min_step, a finer preset or a gentler \
                             scene may get through",
                            self.time,
                            self.scene.master.min_step,
                            self.time
                        );
                    }
                    limit = half;
                }
            }
        }
        Ok(())
    }

    /// Whether nothing is left to do: the casting solid (if its scene stops there),
    /// every bifilm ended and every origin applied.
    fn done(&mut self) -> anyhow::Result<bool> {
        let all_ended = self
            .bifilms
            .iter()
            .all(|b| matches!(b.phase, Phase::Ended { .. }));
        if !(all_ended && self.pending.is_empty() && self.scene.casting.time.stop_when_solid) {
            return Ok(false);
        }
        Ok(self.casting.get_boolean(self.refs.fully_solid)?)
    }

    /// The next instant the step must land on: a bifilm's immersion start or end, or
    /// the chain's end.
    fn next_event(&self) -> f64 {
        let tol = TIME_TOLERANCE * self.scene.master.min_step;
        self.bifilms
            .iter()
            .flat_map(|b| match b.phase {
                Phase::Waiting => Some(b.spec.start),
                Phase::Immersed => Some(b.spec.start + b.spec.duration),
                Phase::Ended { .. } => None,
            })
            .filter(|&t| t > self.time + tol)
            .fold(self.scene.master.end, f64::min)
    }

    /// Immerses every waiting bifilm whose start has come.
    fn immerse_due(&mut self, tol: f64) -> anyhow::Result<()> {
        for k in 0..self.bifilms.len() {
            let due = self.bifilms[k].phase == Phase::Waiting
                && self.bifilms[k].spec.start <= self.time + tol;
            if !due {
                continue;
            }
            let clock = Instant::now();
            let sample = window::sample(self.casting.as_mut(), &self.refs, self.bifilms[k].grid())?;
            let unit = self.source.bifilm(k, &self.bifilms[k].unit_name())?;
            self.bifilms[k].immerse(unit, self.time, &sample, &self.out_dir)?;
            self.timing.setup += clock.elapsed();
            // Immersed where the dendrites already hold it: its run ends at once.
            if let Some(reason) = self.bifilms[k].end_reason(self.time, tol) {
                if reason == EndReason::HeldByDendrites {
                    self.end_bifilm(k, reason)?;
                }
            }
        }
        Ok(())
    }

    /// Samples the window of every immersed bifilm.
    fn sample_immersed(&mut self) -> anyhow::Result<Vec<Option<WindowSample>>> {
        let clock = Instant::now();
        let mut samples = Vec::with_capacity(self.bifilms.len());
        for b in &self.bifilms {
            samples.push(if b.is_immersed() {
                Some(window::sample(self.casting.as_mut(), &self.refs, b.grid())?)
            } else {
                None
            });
        }
        self.timing.exchange += clock.elapsed();
        Ok(samples)
    }

    /// Every unit that steps: the casting, its reference, the immersed bifilms.
    fn for_each_unit(
        &mut self,
        mut f: impl FnMut(&mut dyn Unit) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        f(self.casting.as_mut())?;
        if let Some(r) = self.reference.as_deref_mut() {
            f(r)?;
        }
        for b in self.bifilms.iter_mut().filter(|b| b.is_immersed()) {
            if let Some(unit) = b.unit_mut() {
                f(unit)?;
            }
        }
        Ok(())
    }

    fn save_all(&mut self) -> anyhow::Result<()> {
        let clock = Instant::now();
        self.for_each_unit(|u| Ok(u.save()?))?;
        self.timing.states += clock.elapsed();
        Ok(())
    }

    fn restore_all(&mut self) -> anyhow::Result<()> {
        let clock = Instant::now();
        self.for_each_unit(|u| Ok(u.restore()?))?;
        self.timing.states += clock.elapsed();
        Ok(())
    }

    /// One communication step from `t` by `h`, every state saved first; with
    /// `master.iterations` > 1 repeated (all rolled back) until the far fields settle.
    fn attempt(&mut self, t: f64, h: f64) -> anyhow::Result<Attempt> {
        self.save_all()?;
        let iterations = self.scene.master.iterations;
        let mut given: Option<Vec<Option<WindowSample>>> = None;
        for pass in 0..iterations {
            if pass > 0 {
                self.restore_all()?;
                self.counts.repeated_passes += 1;
            }
            let (used, status) = self.pass(t, h, given.take())?;
            if let Some((unit, reason)) = status {
                self.restore_all()?;
                return Ok(Attempt::Discarded { unit, reason });
            }
            let reached = self.sample_immersed()?;
            let change = far_field_change(&used, &reached);
            self.counts.max_pass_change = change;
            if iterations == 1 || change <= self.scene.master.tolerance || pass + 1 == iterations {
                self.accept(t + h, &reached)?;
                return Ok(Attempt::Accepted);
            }
            given = Some(reached);
        }
        unreachable!("the last pass accepts")
    }

    /// The units step once; returns the windows the bifilms were given and, if a unit
    /// discarded the step, which one and why.
    #[allow(clippy::type_complexity)]
    fn pass(
        &mut self,
        t: f64,
        h: f64,
        given: Option<Vec<Option<WindowSample>>>,
    ) -> anyhow::Result<(Vec<Option<WindowSample>>, Option<(String, String)>)> {
        // Jacobi: every unit from the values at t (or those of the previous pass).
        let mut windows = match (given, self.scene.master.algorithm) {
            (Some(w), _) => Some(w),
            (None, Algorithm::Jacobi) => Some(self.sample_immersed()?),
            (None, Algorithm::GaussSeidel) => None,
        };
        self.send_pending_origin()?;
        let clock = Instant::now();
        let mut status = vec![("casting".to_string(), self.casting.do_step(t, h))];
        if let Some(r) = self.reference.as_deref_mut() {
            status.push((r.name().to_string(), r.do_step(t, h)));
        }
        self.timing.units += clock.elapsed();
        if let Some(d) = first_problem(status)? {
            return Ok((Vec::new(), Some(d)));
        }
        // Gauss–Seidel: the bifilms see the casting at t + h.
        let windows = match windows.take() {
            Some(w) => w,
            None => self.sample_immersed()?,
        };
        let mut status = Vec::new();
        for (b, w) in self.bifilms.iter_mut().zip(&windows) {
            let Some(w) = w else { continue };
            let clock = Instant::now();
            b.send(w)?;
            self.timing.exchange += clock.elapsed();
            let clock = Instant::now();
            if let Some(unit) = b.unit_mut() {
                status.push((unit.name().to_string(), unit.do_step(t, h)));
            }
            self.timing.units += clock.elapsed();
        }
        Ok((windows, first_problem(status)?))
    }

    /// The oldest pending origin request goes to the casting before its step: the
    /// window over that bifilm's domain (the point must lie in it) and the cumulative
    /// density raised by its share (docs/FMI.md "Casting.fmu: the pore-origin input").
    fn send_pending_origin(&mut self) -> anyhow::Result<()> {
        let Some(p) = self.pending.front().copied() else {
            return Ok(());
        };
        let b = &self.bifilms[p.bifilm];
        let grid = b.grid();
        let [x, y] = b.position;
        window::place(self.casting.as_mut(), &self.refs, grid)?;
        let refs = [
            self.refs.origin_x,
            self.refs.origin_y,
            self.refs.origin_density,
        ];
        self.casting
            .set_reals(&refs, &[x, y, self.origins_sent + p.density])?;
        Ok(())
    }

    /// An accepted step reaching `time`: the origin sent is counted, every unit's row
    /// written, the bifilms read where they are.
    fn accept(&mut self, time: f64, reached: &[Option<WindowSample>]) -> anyhow::Result<()> {
        if let Some(p) = self.pending.pop_front() {
            self.origins_sent += p.density;
        }
        self.write_casting_rows_at(time)?;
        let clock = Instant::now();
        for (b, w) in self.bifilms.iter_mut().zip(reached) {
            if let Some(w) = w {
                b.read(time, w)?;
                b.steps += 1;
            }
        }
        self.timing.exchange += clock.elapsed();
        Ok(())
    }

    /// After an accepted step: end the runs that are due.
    fn after_step(&mut self, tol: f64) -> anyhow::Result<()> {
        for k in 0..self.bifilms.len() {
            if !self.bifilms[k].is_immersed() {
                continue;
            }
            if let Some(reason) = self.bifilms[k].end_reason(self.time, tol) {
                self.end_bifilm(k, reason)?;
            }
        }
        Ok(())
    }

    fn end_bifilm(&mut self, k: usize, reason: EndReason) -> anyhow::Result<()> {
        let density = self.bifilms[k].end(self.time, reason)?;
        if density > 0.0 {
            self.pending.push_back(PendingOrigin { bifilm: k, density });
        }
        Ok(())
    }

    fn write_casting_rows(&mut self) -> anyhow::Result<()> {
        self.write_casting_rows_at(self.time)
    }

    fn write_casting_rows_at(&mut self, time: f64) -> anyhow::Result<()> {
        let mut values = vec![0.0; self.scalar_vrs.len()];
        self.casting.get_reals(&self.scalar_vrs, &mut values)?;
        if let Some(csv) = self.casting_csv.as_mut() {
            csv.write_row(time, &values)?;
        }
        if let Some(r) = self.reference.as_deref_mut() {
            r.get_reals(&self.scalar_vrs, &mut values)?;
            if let Some(csv) = self.reference_csv.as_mut() {
                csv.write_row(time, &values)?;
            }
        }
        Ok(())
    }

    /// Ends the runs still going (the chain ended), closes every CSV. Runs after an
    /// error too, so that what was computed is kept.
    pub fn finish(&mut self) -> anyhow::Result<Vec<std::path::PathBuf>> {
        for k in 0..self.bifilms.len() {
            if self.bifilms[k].is_immersed() {
                // Its origins can no longer be applied: they count as unapplied.
                self.end_bifilm(k, EndReason::ChainEnded)?;
            }
        }
        let mut files = Vec::new();
        for csv in [self.casting_csv.take(), self.reference_csv.take()]
            .into_iter()
            .flatten()
        {
            files.push(csv.finish()?);
        }
        Ok(files)
    }

    /// The pictures of the casting with the bifilms' tracks (`pictures`).
    pub fn write_pictures(&mut self) -> anyhow::Result<Vec<std::path::PathBuf>> {
        let size = (
            self.scene.casting.domain.width,
            self.scene.casting.domain.height,
        );
        let tracks: Vec<Track> = self
            .bifilms
            .iter()
            .filter(|b| !b.track.is_empty())
            .map(|b| Track {
                label: &b.spec.name,
                points: &b.track,
            })
            .collect();
        super::pictures::write_pictures(
            &self.out_dir,
            self.casting.as_mut(),
            self.reference.as_mut(),
            &self.refs,
            size,
            &tracks,
            self.time,
        )
    }

    /// Pore origins requested but never applied (the chain ended first), 1/m³.
    pub fn unapplied_origins(&self) -> f64 {
        self.pending.iter().fold(0.0, |sum, p| sum + p.density)
    }

    /// The porosity at casting point (x, y) of the casting and of its reference: the
    /// window centred there (moved inside the casting if need be).
    pub fn porosity_at(
        &mut self,
        x: f64,
        y: f64,
        size: (f64, f64),
    ) -> anyhow::Result<(f64, Option<f64>)> {
        let (w, h) = (
            self.scene.casting.domain.width,
            self.scene.casting.domain.height,
        );
        let grid = ExchangeGrid {
            x0: (x - 0.5 * size.0).clamp(0.0, (w - size.0).max(0.0)),
            y0: (y - 0.5 * size.1).clamp(0.0, (h - size.1).max(0.0)),
            width: size.0.min(w),
            height: size.1.min(h),
            nx: GRID_NX,
            ny: GRID_NY,
        };
        let with = window::sample(self.casting.as_mut(), &self.refs, grid)?;
        let without = match self.reference.as_deref_mut() {
            Some(r) => Some(window::sample(r, &self.refs, grid)?),
            None => None,
        };
        Ok((
            with.at(&with.porosity, x, y),
            without.map(|s| s.at(&s.porosity, x, y)),
        ))
    }
}

/// A Casting instance with the scene's parameters, initialised at t = 0.
fn casting_unit(
    source: &dyn UnitSource,
    name: &str,
    scene: &CoupleScene,
) -> anyhow::Result<Box<dyn Unit>> {
    let mut unit = source.casting(name)?;
    set_parameters(unit.as_mut(), casting_params(), &scene.casting)?;
    unit.initialize(0.0, (&[], &[]))?;
    Ok(unit)
}

/// The relative hydrogen balance (2.12) of a Casting unit: (dissolved + in pores −
/// fed through the walls − `initial`) / `initial`; NaN without hydrogen.
pub fn hydrogen_balance(casting: &mut dyn Unit, initial: f64) -> anyhow::Result<f64> {
    let mut v = [0.0; 3];
    let names = [
        "casting.dissolved_hydrogen",
        "casting.pore_hydrogen",
        "casting.fed_hydrogen",
    ];
    let vrs = names
        .map(|n| casting.vr(n))
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    casting.get_reals(&vrs, &mut v)?;
    Ok(if initial > 0.0 {
        (v[0] + v[1] - v[2] - initial) / initial
    } else {
        f64::NAN
    })
}

/// The first discarded unit's name and reason; an error ends the run.
fn first_problem(status: Vec<(String, StepStatus)>) -> anyhow::Result<Option<(String, String)>> {
    for (unit, s) in &status {
        if let StepStatus::Failed(reason) = s {
            bail!("{unit} failed its step: {reason}");
        }
    }
    Ok(status.into_iter().find_map(|(unit, s)| match s {
        StepStatus::Discarded(reason) => Some((unit, reason)),
        _ => None,
    }))
}

/// Largest change of the far fields between what the bifilms were given and the
/// windows reached, relative to the largest interstitial speed reached (0 if none).
fn far_field_change(used: &[Option<WindowSample>], reached: &[Option<WindowSample>]) -> f64 {
    let mut change: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for (a, b) in used.iter().zip(reached) {
        if let (Some(a), Some(b)) = (a, b) {
            let (fa, fb) = (a.interstitial(), b.interstitial());
            for k in 0..2 * GRID_POINTS {
                change = change.max((fa[k] - fb[k]).abs());
                scale = scale.max(fb[k].abs());
            }
        }
    }
    if scale > 0.0 {
        change / scale
    } else {
        change
    }
}
