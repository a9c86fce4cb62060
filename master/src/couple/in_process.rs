//! The chain's units without the C ABI: Casting's and Bifilm's Rust models (the
//! `Fmi2Model` implementations the FMUs export) linked into the master and called
//! directly — the same value references, the same calls, no library, no FMU state
//! copies through C. `castfmu couple --in-process` runs a chain on them; the tests
//! compare it with the FMI route bit for bit.

use std::collections::HashMap;
use std::path::PathBuf;
use std::rc::Rc;

use castfmu_fmi2::model::{Fmi2Model, Log, LogLevel, SetPhase, StepOutcome, VariableError};

use super::unit::{no_state, FmiUnit, StepStatus, Unit, UnitError};
use crate::fmu::Fmu;

/// Where the chain's units come from.
pub trait UnitSource {
    /// A Casting instance named `name`.
    fn casting(&self, name: &str) -> anyhow::Result<Box<dyn Unit>>;
    /// A Bifilm instance named `name` for the chain's bifilm number `index`.
    fn bifilm(&self, index: usize, name: &str) -> anyhow::Result<Box<dyn Unit>>;
}

/// The packed FMUs, each loaded once and instantiated through the C ABI.
pub struct FmuSource {
    casting: Fmu,
    bifilms: Vec<Rc<Fmu>>,
}

impl FmuSource {
    /// Loads Casting.fmu and the Bifilm.fmu of each bifilm (one import per path).
    pub fn load(casting: &PathBuf, bifilms: &[PathBuf]) -> anyhow::Result<Self> {
        let mut loaded: Vec<(PathBuf, Rc<Fmu>)> = Vec::new();
        let mut per_bifilm = Vec::with_capacity(bifilms.len());
        for path in bifilms {
            let fmu = match loaded.iter().find(|(p, _)| p == path) {
                Some((_, f)) => f.clone(),
                None => {
                    let f = Rc::new(Fmu::load(path)?);
                    loaded.push((path.clone(), f.clone()));
                    f
                }
            };
            per_bifilm.push(fmu);
        }
        Ok(Self {
            casting: Fmu::load(casting)?,
            bifilms: per_bifilm,
        })
    }
}

impl UnitSource for FmuSource {
    fn casting(&self, name: &str) -> anyhow::Result<Box<dyn Unit>> {
        Ok(Box::new(FmiUnit::instantiate(&self.casting, name)?))
    }

    fn bifilm(&self, index: usize, name: &str) -> anyhow::Result<Box<dyn Unit>> {
        let fmu = self
            .bifilms
            .get(index)
            .ok_or_else(|| anyhow::anyhow!("no Bifilm.fmu loaded for bifilm {index}"))?;
        Ok(Box::new(FmiUnit::instantiate(fmu, name)?))
    }
}

/// The models linked in.
pub struct InProcessSource;

impl UnitSource for InProcessSource {
    fn casting(&self, name: &str) -> anyhow::Result<Box<dyn Unit>> {
        Ok(Box::new(InProcessUnit::<casting::CastingModel>::new(name)))
    }

    fn bifilm(&self, _index: usize, name: &str) -> anyhow::Result<Box<dyn Unit>> {
        Ok(Box::new(InProcessUnit::<bifilm::BifilmModel>::new(name)))
    }
}

/// A model called directly.
pub struct InProcessUnit<M: Fmi2Model> {
    name: String,
    model: M,
    saved: Option<M>,
    references: HashMap<String, u32>,
    phase: SetPhase,
}

/// Solver messages are dropped, as the FMU's are with debug logging off.
struct Quiet;

impl Log for Quiet {
    fn log(&mut self, _level: LogLevel, _category: &'static str, _message: &str) {}
}

impl<M: Fmi2Model> InProcessUnit<M> {
    pub fn new(name: &str) -> Self {
        let references = M::model_info()
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        Self {
            name: name.to_string(),
            model: M::instantiate(),
            saved: None,
            references,
            phase: SetPhase::Instantiated,
        }
    }

    fn error(&self, call: &str, e: impl std::fmt::Display) -> UnitError {
        UnitError {
            unit: self.name.clone(),
            call: call.to_string(),
            status: "Error".into(),
            messages: e.to_string(),
        }
    }

    fn each<T: Copy>(
        &mut self,
        call: &str,
        vrs: &[u32],
        values: &[T],
        set: impl Fn(&mut M, u32, T, SetPhase) -> Result<(), VariableError>,
    ) -> Result<(), UnitError> {
        for (&vr, &v) in vrs.iter().zip(values) {
            set(&mut self.model, vr, v, self.phase).map_err(|e| self.error(call, e))?;
        }
        Ok(())
    }
}

impl<M: Fmi2Model> Unit for InProcessUnit<M> {
    fn name(&self) -> &str {
        &self.name
    }

    fn vr(&self, variable: &str) -> anyhow::Result<u32> {
        self.references.get(variable).copied().ok_or_else(|| {
            anyhow::anyhow!("{}: the model declares no variable `{variable}`", self.name)
        })
    }

    fn declares(&self, variable: &str) -> bool {
        self.references.contains_key(variable)
    }

    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), UnitError> {
        self.each("set_real", vrs, values, |m, vr, v, p| m.set_real(vr, v, p))
    }

    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), UnitError> {
        self.each("set_integer", vrs, values, |m, vr, v, p| {
            m.set_integer(vr, v, p)
        })
    }

    fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), UnitError> {
        self.each("set_boolean", vrs, values, |m, vr, v, p| {
            m.set_boolean(vr, v, p)
        })
    }

    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), UnitError> {
        for (&vr, v) in vrs.iter().zip(values.iter_mut()) {
            *v = self
                .model
                .get_real(vr)
                .map_err(|e| self.error("get_real", e))?;
        }
        Ok(())
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, UnitError> {
        self.model
            .get_boolean(vr)
            .map_err(|e| self.error("get_boolean", e))
    }

    fn initialize(&mut self, start: f64, inputs: (&[u32], &[f64])) -> Result<(), UnitError> {
        self.model
            .setup_experiment(start, None, None)
            .map_err(|e| self.error("setup_experiment", e))?;
        self.phase = SetPhase::Initialization;
        self.set_reals(inputs.0, inputs.1)?;
        self.model
            .exit_initialization(start, &mut Quiet)
            .map_err(|e| self.error("exit_initialization", e))?;
        self.phase = SetPhase::StepMode;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepStatus {
        match self.model.do_step(t, h, &mut Quiet) {
            StepOutcome::Completed => StepStatus::Completed,
            StepOutcome::Discarded { reason, .. } => StepStatus::Discarded(reason),
            StepOutcome::Failed { reason } => {
                StepStatus::Failed(self.error("do_step", reason).to_string())
            }
        }
    }

    fn save(&mut self) -> Result<(), UnitError> {
        self.saved = Some(self.model.clone());
        Ok(())
    }

    fn restore(&mut self) -> Result<(), UnitError> {
        let saved = self.saved.clone().ok_or_else(|| no_state(&self.name))?;
        self.model = saved;
        Ok(())
    }
}
