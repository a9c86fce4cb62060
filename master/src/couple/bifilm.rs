//! One bifilm of the chain: its Bifilm.fmu instance from immersion to the end of its
//! run, where it is in the casting, why its run ended and what it sends back.

use std::path::Path;

use bifilm::outputs::OUTPUTS;
use castfmu_core::bifilm::{bifilm_params, ShapeKind};
use castfmu_core::exchange::{ExchangeGrid, GRID_NX, GRID_NY, GRID_POINTS};

use super::scene::{BifilmSpec, Feedback};
use super::unit::{set_parameters, Unit, UnitError};
use super::window::WindowSample;
use crate::output::csv::TimeSeriesWriter;

/// Columns the master adds to a bifilm's CSV after the FMU's outputs.
pub const CHAIN_COLUMNS: [&str; 4] = [
    "chain.x",
    "chain.y",
    "chain.liquid_fraction",
    "chain.farfield_max_speed",
];

/// The Real outputs of Bifilm.fmu, by FMI name, in their table's order.
pub fn real_outputs() -> impl Iterator<Item = &'static str> {
    OUTPUTS.iter().filter(|o| o.0.is_real()).map(|o| o.2)
}

/// Where a bifilm is in its life.
#[derive(Clone, Debug, PartialEq)]
pub enum Phase {
    /// Not immersed yet.
    Waiting,
    /// Immersed: its FMU steps with the casting.
    Immersed,
    /// Its run ended at `time` for `reason`.
    Ended { time: f64, reason: EndReason },
}

/// Why a bifilm's run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndReason {
    /// The liquid fraction at its centroid fell below the scene's threshold.
    HeldByDendrites,
    /// Its immersion duration is over.
    ImmersionOver,
    /// The chain's end time came first.
    ChainEnded,
}

impl EndReason {
    pub fn text(self) -> &'static str {
        match self {
            EndReason::HeldByDendrites => "held by the dendrites",
            EndReason::ImmersionOver => "immersion over",
            EndReason::ChainEnded => "the chain ended",
        }
    }
}

/// A bifilm of the chain.
pub struct BifilmRun {
    pub spec: BifilmSpec,
    pub phase: Phase,
    unit: Option<Box<dyn Unit>>,
    /// farfield.u[...] then farfield.v[...] (then farfield.T[...] for a thermal bifilm).
    farfield: Vec<u32>,
    outputs: Vec<u32>,
    /// The last outputs read, in [`real_outputs`] order.
    pub last: Vec<f64>,
    /// Position in the casting (m) and the liquid fraction there, at the last step.
    pub position: [f64; 2],
    pub liquid_fraction: f64,
    /// The far field last sent (interstitial velocity, then the temperature for a
    /// thermal bifilm), `[u..., v...(, T...)]`.
    pub sent: Vec<f64>,
    /// Pore origins (1/m³) it sent back, and whether the casting has them.
    pub origins: f64,
    pub steps: u64,
    /// Its centroid in the casting (m) at every communication point of its run.
    pub track: Vec<[f64; 2]>,
    csv: Option<TimeSeriesWriter>,
}

impl BifilmRun {
    pub fn new(spec: BifilmSpec) -> Self {
        let centre = [
            spec.x0 + spec.config.solid.centre_x,
            spec.y0 + spec.config.solid.centre_y,
        ];
        Self {
            spec,
            phase: Phase::Waiting,
            unit: None,
            farfield: Vec::new(),
            outputs: Vec::new(),
            last: Vec::new(),
            position: centre,
            liquid_fraction: f64::NAN,
            sent: vec![0.0; 2 * GRID_POINTS],
            origins: 0.0,
            steps: 0,
            track: Vec::new(),
            csv: None,
        }
    }

    /// The exchange grid over its domain, in casting coordinates.
    pub fn grid(&self) -> ExchangeGrid {
        let (width, height) = self.spec.size();
        ExchangeGrid {
            x0: self.spec.x0,
            y0: self.spec.y0,
            width,
            height,
            nx: GRID_NX,
            ny: GRID_NY,
        }
    }

    pub fn is_immersed(&self) -> bool {
        self.phase == Phase::Immersed
    }

    pub fn unit_mut(&mut self) -> Option<&mut (dyn Unit + 'static)> {
        self.unit.as_deref_mut()
    }

    /// The instance name of its unit.
    pub fn unit_name(&self) -> String {
        format!("bifilm-{}", self.spec.name)
    }

    /// Immerses it at `time` in `unit` (a fresh Bifilm instance): sets its scene's
    /// parameters and initialises it with the far field of `window` (the casting at
    /// `time`).
    pub fn immerse(
        &mut self,
        mut unit: Box<dyn Unit>,
        time: f64,
        window: &WindowSample,
        out_dir: &Path,
    ) -> anyhow::Result<()> {
        set_parameters(unit.as_mut(), bifilm_params(), &self.spec.config)?;
        let grid = ExchangeGrid::fmu(1.0, 1.0);
        let mut farfield = Vec::with_capacity(3 * GRID_POINTS);
        for field in self.farfield_names() {
            for j in 0..grid.ny {
                for i in 0..grid.nx {
                    farfield.push(unit.vr(&format!("{field}[{},{}]", i + 1, j + 1))?);
                }
            }
        }
        self.outputs = real_outputs()
            .map(|name| unit.vr(name))
            .collect::<anyhow::Result<_>>()?;
        self.sent = self.far_field(window);
        unit.initialize(time, (&farfield, &self.sent))?;
        self.farfield = farfield;
        self.unit = Some(unit);
        self.phase = Phase::Immersed;
        let mut names: Vec<&str> = real_outputs().collect();
        names.extend(CHAIN_COLUMNS);
        let path = out_dir.join(format!("bifilm-{}.csv", self.spec.name));
        self.csv = Some(TimeSeriesWriter::create(&path, &names)?);
        self.read(time, window)?;
        Ok(())
    }

    /// The far-field inputs it takes: velocities, and the temperature with heat.
    fn farfield_names(&self) -> &'static [&'static str] {
        if self.spec.config.physics.thermal {
            &["farfield.u", "farfield.v", "farfield.T"]
        } else {
            &["farfield.u", "farfield.v"]
        }
    }

    /// Its far field from `window`: the interstitial velocity (window.rs), then
    /// `window.T` for a thermal bifilm.
    fn far_field(&self, window: &WindowSample) -> Vec<f64> {
        let mut sent = window.interstitial();
        if self.spec.config.physics.thermal {
            sent.extend_from_slice(&window.temperature);
        }
        sent
    }

    /// Sends the far field of `window` for the coming step.
    pub fn send(&mut self, window: &WindowSample) -> Result<(), UnitError> {
        self.sent = self.far_field(window);
        match self.unit.as_deref_mut() {
            Some(unit) => unit.set_reals(&self.farfield, &self.sent),
            None => Ok(()),
        }
    }

    /// Reads its outputs at `time` and where it is in `window` (its domain), writes
    /// its CSV row.
    pub fn read(&mut self, time: f64, window: &WindowSample) -> anyhow::Result<()> {
        let Some(unit) = self.unit.as_deref_mut() else {
            return Ok(());
        };
        let mut values = vec![0.0; self.outputs.len()];
        unit.get_reals(&self.outputs, &mut values)?;
        let index = |name: &str| real_outputs().position(|o| o == name).unwrap_or(0);
        let (cx, cy) = (
            values[index("solid.centroid_x")],
            values[index("solid.centroid_y")],
        );
        self.position = [self.spec.x0 + cx, self.spec.y0 + cy];
        self.track.push(self.position);
        self.liquid_fraction =
            window.at(&window.liquid_fraction, self.position[0], self.position[1]);
        let far_max = (0..GRID_POINTS)
            .map(|k| self.sent[k].hypot(self.sent[GRID_POINTS + k]))
            .fold(0.0, f64::max);
        self.last = values.clone();
        values.extend([
            self.position[0],
            self.position[1],
            self.liquid_fraction,
            far_max,
        ]);
        if let Some(csv) = self.csv.as_mut() {
            csv.write_row(time, &values)?;
        }
        Ok(())
    }

    /// The value of output `name` after the last step.
    pub fn output(&self, name: &str) -> Option<f64> {
        let k = real_outputs().position(|o| o == name)?;
        self.last.get(k).copied()
    }

    /// Why its run should end after a step that reached `time`, if it should.
    pub fn end_reason(&self, time: f64, time_tolerance: f64) -> Option<EndReason> {
        if self.liquid_fraction < self.spec.freeze_liquid_fraction {
            Some(EndReason::HeldByDendrites)
        } else if time >= self.spec.start + self.spec.duration - time_tolerance {
            Some(EndReason::ImmersionOver)
        } else {
            None
        }
    }

    /// Ends its run at `time`: frees its FMU (its last outputs stay), closes its CSV,
    /// and returns the pore origins (1/m³) it gives the casting by its feedback rule.
    pub fn end(&mut self, time: f64, reason: EndReason) -> anyhow::Result<f64> {
        self.phase = Phase::Ended { time, reason };
        self.unit = None;
        if let Some(csv) = self.csv.take() {
            csv.finish()?;
        }
        // A ring bifilm opens when the area its wall encloses grows (ring.inner_area_change,
        // the unfurling of ch. V); any other solid by the change of its own area.
        let opened = if self.spec.config.solid.shape == ShapeKind::Ring {
            self.output("ring.inner_area_change")
                .is_some_and(|a| a >= self.spec.opening_threshold)
        } else {
            self.output("solid.area_change")
                .is_some_and(|a| a.abs() >= self.spec.opening_threshold)
        };
        let origins = match self.spec.feedback {
            Feedback::FrozenIn => self.spec.origin_density,
            Feedback::Opened if opened => self.spec.origin_density,
            Feedback::Opened | Feedback::None => 0.0,
        };
        self.origins = origins;
        Ok(origins)
    }
}
