//! The bifilm feedback input of Casting.fmu: pore origins that an external model
//! (Bifilm.fmu, an opened bifilm: Campbell's mechanism) adds in the sampling window,
//! which then follow PHYSICS.md (2.5b)–(2.10) like the casting's own inclusions.
//! `origin.density` (1/m³) is cumulative, each `fmi2DoStep` adding its increase at
//! (`origin.x`, `origin.y`); a decrease, a non-finite value, an increase with
//! `physics.porosity` off or outside the window is an `fmi2Error` that leaves the
//! state untouched. The full semantics: `docs/FMI.md`, section "Casting.fmu: the
//! pore-origin input" (also in the variables' descriptions).

use castfmu_core::casting::CastingConfig;
use castfmu_fmi2::model::{SetPhase, ValueReference};
use castfmu_fmi2::variables::{Causality, ScalarVariable, Variability, VariableKind};
use serde::{Deserialize, Serialize};

/// One of the three inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OriginInput {
    X,
    Y,
    Density,
}

/// (input, value reference, name, unit, description).
const INPUTS: [(OriginInput, ValueReference, &str, &str, &str); 3] = [
    (
        OriginInput::X,
        100,
        "origin.x",
        "m",
        "x of the point where external pore origins are added (casting coordinates); read \
         when origin.density has increased, then it must lie in [window.x0, window.x0 + \
         window.width]",
    ),
    (
        OriginInput::Y,
        101,
        "origin.y",
        "m",
        "y of the point where external pore origins are added; read when origin.density \
         has increased, then it must lie in [window.y0, window.y0 + window.height]",
    ),
    (
        OriginInput::Density,
        102,
        "origin.density",
        "1/m3",
        "Cumulative pore-origin density requested by an external model (the bifilm \
         feedback): each fmi2DoStep adds the increase since the previous fmi2DoStep to the \
         cell at (origin.x, origin.y) before advancing; these origins become pores where \
         p + 2 sigma/r0 < p_S (PHYSICS.md (2.5b)). Never decreases: a value below the one \
         already applied, or an increase with physics.porosity off, is an fmi2Error",
    ),
];

impl OriginInput {
    /// Every input in value-reference order.
    pub fn all() -> impl Iterator<Item = OriginInput> {
        INPUTS.iter().map(|r| r.0)
    }

    fn row(
        self,
    ) -> &'static (
        OriginInput,
        ValueReference,
        &'static str,
        &'static str,
        &'static str,
    ) {
        // Every variant has its row (tested below).
        INPUTS.iter().find(|r| r.0 == self).unwrap_or(&INPUTS[0])
    }

    pub fn value_reference(self) -> ValueReference {
        self.row().1
    }

    pub fn from_vr(vr: ValueReference) -> Option<OriginInput> {
        INPUTS.iter().find(|r| r.1 == vr).map(|r| r.0)
    }

    pub fn name(self) -> &'static str {
        self.row().2
    }

    pub fn unit(self) -> &'static str {
        self.row().3
    }

    pub fn variable(self) -> ScalarVariable {
        let start = PoreOrigins::start();
        ScalarVariable {
            name: self.name().to_string(),
            value_reference: self.value_reference(),
            description: self.row().4.to_string(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: VariableKind::Real {
                unit: castfmu_fmi2::units::fmi_unit(self.unit()),
                start: Some(start.get(self)),
                min: None,
                max: None,
            },
        }
    }
}

/// The inputs as last set, and the cumulative density already passed to the
/// simulation. Part of the FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoreOrigins {
    /// `origin.x` (m).
    pub x: f64,
    /// `origin.y` (m).
    pub y: f64,
    /// `origin.density` (1/m³), cumulative.
    pub density: f64,
    /// The cumulative density added to the simulation so far (1/m³).
    pub applied: f64,
}

/// A pore-origin request checked against the configuration: `density` (1/m³) to add
/// at (x, y) (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OriginRequest {
    pub x: f64,
    pub y: f64,
    pub density: f64,
}

impl PoreOrigins {
    /// Start values: nothing requested, the point at the centre of the default window.
    pub fn start() -> Self {
        let w = CastingConfig::default().window;
        Self {
            x: w.x0 + 0.5 * w.width,
            y: w.y0 + 0.5 * w.height,
            density: 0.0,
            applied: 0.0,
        }
    }

    pub fn get(&self, input: OriginInput) -> f64 {
        match input {
            OriginInput::X => self.x,
            OriginInput::Y => self.y,
            OriginInput::Density => self.density,
        }
    }

    /// `fmi2SetReal` of `input`; the refusal says what would be right. A refused value
    /// is not taken.
    pub fn set(
        &mut self,
        input: OriginInput,
        value: f64,
        phase: SetPhase,
        config: &CastingConfig,
    ) -> Result<(), String> {
        let (name, unit) = (input.name(), input.unit());
        if !value.is_finite() {
            return Err(format!(
                "{name} = {value} {unit} is not allowed: must be a finite number"
            ));
        }
        if input == OriginInput::Density {
            if value < self.applied {
                return Err(format!(
                    "{name} = {value:e} {unit} is not allowed: it is cumulative and may only \
                     stay or grow, and {:e} {unit} have already been added to the casting \
                     (set {name} >= {:e})",
                    self.applied, self.applied
                ));
            }
            if value > self.applied && phase == SetPhase::StepMode && !config.physics.porosity {
                return Err(porosity_off(value, self.applied));
            }
        }
        match input {
            OriginInput::X => self.x = value,
            OriginInput::Y => self.y = value,
            OriginInput::Density => self.density = value,
        }
        Ok(())
    }

    /// The origins the coming step adds (`None` when `origin.density` has not
    /// increased), checked: porosity on, the point in the window.
    pub fn request(&self, config: &CastingConfig) -> Result<Option<OriginRequest>, String> {
        let increase = self.density - self.applied;
        if increase <= 0.0 {
            return Ok(None);
        }
        if !config.physics.porosity {
            return Err(porosity_off(self.density, self.applied));
        }
        let w = &config.window;
        for (input, v, lo, len, key) in [
            (OriginInput::X, self.x, w.x0, w.width, "x"),
            (OriginInput::Y, self.y, w.y0, w.height, "y"),
        ] {
            let size = if key == "x" { "width" } else { "height" };
            if !(lo..=lo + len).contains(&v) {
                return Err(format!(
                    "{} = {v} m is outside the window [{lo}, {}] m (window.{key}0 .. \
                     window.{key}0 + window.{size}): origin.density rose by {increase:e} 1/m3, \
                     and pore origins are added in the window only; move the point inside \
                     it",
                    input.name(),
                    lo + len
                ));
            }
        }
        Ok(Some(OriginRequest {
            x: self.x,
            y: self.y,
            density: increase,
        }))
    }

    /// Records that the simulation holds every origin requested so far.
    pub fn mark_applied(&mut self) {
        self.applied = self.density;
    }
}

fn porosity_off(density: f64, applied: f64) -> String {
    format!(
        "origin.density = {density:e} 1/m3 asks for pore origins, but physics.porosity is \
         off: set physics.porosity = true (with physics.solutes.h = true) before \
         fmi2ExitInitializationMode, or keep origin.density at {applied:e}"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_round_trip_their_value_references() {
        for i in OriginInput::all() {
            assert_eq!(OriginInput::from_vr(i.value_reference()), Some(i));
            assert_eq!(i.row().0, i);
        }
        assert_eq!(OriginInput::all().count(), INPUTS.len());
    }

    #[test]
    fn the_start_point_is_in_the_default_window() {
        let config = CastingConfig::default();
        let mut o = PoreOrigins::start();
        o.density = 1.0;
        let mut porous = config.clone();
        porous.physics.porosity = true;
        assert_eq!(o.request(&porous).unwrap().map(|r| r.density), Some(1.0));
    }
}
