//! One FMU instance and the behaviour of every fmi2 function on it, in safe Rust over
//! slices. The pointer handling, the state-machine gate and `catch_unwind` are in
//! [`crate::entry`]; a method here returns `Ok(status)` (it logged what it had to) or
//! `Err(reason)`, which the gate logs as `"fmi2X: reason"` and turns into `fmi2Error`
//! and the Error state.

// The standard's C constant names are matched on as they are.
#![allow(non_upper_case_globals)]

use std::collections::HashMap;
use std::ffi::{CStr, CString};

use crate::ffi::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2Discard, fmi2DoStepStatus, fmi2False,
    fmi2LastSuccessfulTime, fmi2OK, fmi2PendingStatus, fmi2Status, fmi2StatusKind, fmi2Terminated,
    fmi2True, fmi2Warning,
};
use crate::fmu_state::{self, FmuState, Identity, LayerState, Snapshot};
use crate::logging::{c_string, Logger, ModelLog};
use crate::model::{Fmi2Model, SetPhase, StepOutcome, ValueReference, VariableError};
use crate::state::MachineState;
use crate::variables::{ModelInfo, ScalarVariable, VariableKind, VariableType};

/// Tag of a live instance (`"CFMUINST"`), so that a pointer to something else or a
/// freed instance is refused instead of used.
pub(crate) const INSTANCE_MAGIC: u64 = 0x4346_4d55_494e_5354;

/// The relative tolerance of the communication-point check of `fmi2DoStep`:
/// `currentCommunicationPoint` is accepted when it differs from the instance's time
/// by at most `COMMUNICATION_POINT_TOLERANCE · max(1, |t|)`. That admits the rounding
/// of a master that accumulates `t += h` (about 1e-16 relative per step, so 1e-12
/// covers 10⁴ steps of drift) and refuses any real skip or rewind.
pub const COMMUNICATION_POINT_TOLERANCE: f64 = 1e-12;

/// A 64-bit FNV-1a hash: the owner tag of instances and FMU states (the hash of the
/// model identifier, cheap enough to check on every call),
/// so that a state of another FMU loaded in the same process is refused.
pub(crate) fn owner_tag(guid: &str) -> u64 {
    guid.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= COMMUNICATION_POINT_TOLERANCE * b.abs().max(1.0)
}

/// An FMU instance (what `fmi2Component` points to). `repr(C)` keeps the two tags at
/// the front, so that they can be read whatever model the pointer belongs to.
#[repr(C)]
pub struct Instance<M: Fmi2Model> {
    magic: u64,
    owner: u64,
    pub(crate) logger: Logger,
    pub(crate) info: &'static ModelInfo,
    guid: String,
    resource_location: Option<String>,
    pub(crate) layer: LayerState,
    pub(crate) model: M,
    /// (type, value reference) → index into `info.variables`.
    index: HashMap<(VariableType, ValueReference), usize>,
    /// The strings handed out by the last `fmi2GetString` (valid until the next one).
    strings: Vec<CString>,
}

impl<M: Fmi2Model> Instance<M> {
    pub(crate) fn new(
        callbacks: Option<fmi2CallbackFunctions>,
        instance_name: &str,
        guid: String,
        resource_location: Option<String>,
        logging_on: bool,
    ) -> Self {
        let info = M::model_info();
        let mut index = HashMap::with_capacity(info.variables.len());
        for (i, v) in info.variables.iter().enumerate() {
            index
                .entry((v.variable_type(), v.value_reference))
                .or_insert(i);
        }
        Self {
            magic: INSTANCE_MAGIC,
            owner: owner_tag(&info.model_identifier),
            logger: Logger::new(
                callbacks,
                instance_name,
                &info.all_log_categories(),
                logging_on,
            ),
            info,
            guid,
            resource_location,
            layer: LayerState::instantiated(),
            model: M::instantiate(),
            index,
            strings: Vec::new(),
        }
    }

    pub(crate) fn owner(&self) -> u64 {
        self.owner
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The `fmuResourceLocation` URI given to `fmi2Instantiate`, if any.
    pub fn resource_location(&self) -> Option<&str> {
        self.resource_location.as_deref()
    }

    pub fn machine_state(&self) -> MachineState {
        self.layer.machine
    }

    /// Logs an `fmi2OK` event under `logEvents`.
    pub(crate) fn event(&self, message: &str) {
        self.logger.log(fmi2OK, "logEvents", message);
    }

    fn identity(&self) -> Identity<'_> {
        Identity {
            model_identifier: &self.info.model_identifier,
            guid: &self.guid,
        }
    }

    /// The table entry of `vr` for a getter or setter of type `ty`.
    fn variable(
        &self,
        ty: VariableType,
        vr: ValueReference,
    ) -> Result<&'static ScalarVariable, String> {
        let info: &'static ModelInfo = self.info;
        if let Some(&i) = self.index.get(&(ty, vr)) {
            return Ok(&info.variables[i]);
        }
        match info.variables.iter().find(|v| v.value_reference == vr) {
            Some(v) => Err(VariableError::WrongType {
                name: v.name.clone(),
                vr,
                expected: ty.name(),
            }
            .to_string()),
            None => Err(format!(
                "unknown value reference {vr} (no {} variable has it)",
                ty.name()
            )),
        }
    }

    fn set_phase(&self) -> SetPhase {
        match self.layer.machine {
            MachineState::INSTANTIATED => SetPhase::Instantiated,
            MachineState::INITIALIZATION_MODE => SetPhase::Initialization,
            // The gate lets setters through only in these three states.
            _ => SetPhase::StepMode,
        }
    }

    fn model_error(v: &ScalarVariable, e: VariableError) -> String {
        match e {
            VariableError::Invalid(m) | VariableError::NotSettable(m) => {
                format!("`{}` (vr {}): {m}", v.name, v.value_reference)
            }
            // The layer found the variable in the table, so the model is missing a case.
            VariableError::UnknownReference(_) | VariableError::WrongType { .. } => format!(
                "`{}` (vr {}) is in the variable table, but the model does not handle it ({e})",
                v.name, v.value_reference
            ),
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, names: &[&CStr]) -> Result<fmi2Status, String> {
        self.logger.set_debug_logging(on, names)?;
        Ok(fmi2OK)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<fmi2Status, String> {
        if !start.is_finite() {
            return Err(format!("startTime = {start:?} refused: must be finite (s)"));
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("tolerance = {t:?} refused: must be finite and > 0"));
            }
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(format!(
                    "stopTime = {s:?} refused: must be finite and >= startTime = {start:?} (s)"
                ));
            }
        }
        self.model.setup_experiment(start, stop, tolerance)?;
        self.layer.start_time = start;
        self.layer.time = start;
        self.layer.last_successful_time = start;
        self.layer.stop_time = stop;
        self.layer.tolerance = tolerance;
        Ok(fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.layer.machine = MachineState::INITIALIZATION_MODE;
        self.event("fmi2EnterInitializationMode: initialization mode");
        Ok(fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        let mut log = ModelLog {
            logger: &self.logger,
            function: "fmi2ExitInitializationMode",
            warned: false,
        };
        self.model
            .exit_initialization(self.layer.start_time, &mut log)?;
        let warned = log.warned;
        self.layer.machine = MachineState::STEP_COMPLETE;
        self.event(&format!(
            "fmi2ExitInitializationMode: step mode at t = {:?} s",
            self.layer.time
        ));
        Ok(if warned { fmi2Warning } else { fmi2OK })
    }

    pub fn terminate(&mut self) -> Result<fmi2Status, String> {
        self.layer.machine = MachineState::TERMINATED;
        self.event(&format!(
            "fmi2Terminate: terminated at t = {:?} s",
            self.layer.time
        ));
        Ok(fmi2OK)
    }

    /// `fmi2Reset`: the model's start values and the Instantiated state, as right after
    /// `fmi2Instantiate`; the instance's own setup (name, callbacks, logging switches,
    /// resource location) is kept.
    pub fn reset(&mut self) -> Result<fmi2Status, String> {
        self.model = M::instantiate();
        self.layer = LayerState::instantiated();
        self.strings.clear();
        self.event("fmi2Reset: start values restored");
        Ok(fmi2OK)
    }

    pub fn get_real(
        &mut self,
        vr: &[ValueReference],
        out: &mut [f64],
    ) -> Result<fmi2Status, String> {
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let v = self.variable(VariableType::Real, *r)?;
            *o = self
                .model
                .get_real(*r)
                .map_err(|e| Self::model_error(v, e))?;
        }
        Ok(fmi2OK)
    }

    pub fn get_integer(
        &mut self,
        vr: &[ValueReference],
        out: &mut [i32],
    ) -> Result<fmi2Status, String> {
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let v = self.variable(VariableType::Integer, *r)?;
            *o = self
                .model
                .get_integer(*r)
                .map_err(|e| Self::model_error(v, e))?;
        }
        Ok(fmi2OK)
    }

    pub fn get_boolean(
        &mut self,
        vr: &[ValueReference],
        out: &mut [fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let v = self.variable(VariableType::Boolean, *r)?;
            let b = self
                .model
                .get_boolean(*r)
                .map_err(|e| Self::model_error(v, e))?;
            *o = if b { fmi2True } else { fmi2False };
        }
        Ok(fmi2OK)
    }

    /// Fills `self.strings`; the caller hands out pointers into it.
    pub fn get_string(&mut self, vr: &[ValueReference]) -> Result<&[CString], String> {
        let mut strings = Vec::with_capacity(vr.len());
        for r in vr {
            let v = self.variable(VariableType::String, *r)?;
            let s = self
                .model
                .get_string(*r)
                .map_err(|e| Self::model_error(v, e))?;
            strings.push(c_string(&s));
        }
        self.strings = strings;
        Ok(&self.strings)
    }

    pub fn set_real(
        &mut self,
        vr: &[ValueReference],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        let phase = self.set_phase();
        for (r, x) in vr.iter().zip(values) {
            let v = self.variable(VariableType::Real, *r)?;
            v.settable_in(phase)?;
            if !x.is_finite() {
                return Err(format!(
                    "`{}` = {x:?} refused: not a finite number (allowed: {})",
                    v.name,
                    v.range_text()
                ));
            }
            if let VariableKind::Real { min, max, .. } = &v.kind {
                if min.is_some_and(|lo| *x < lo) || max.is_some_and(|hi| *x > hi) {
                    return Err(format!(
                        "`{}` = {x:?} refused: outside the allowed range {}",
                        v.name,
                        v.range_text()
                    ));
                }
            }
            self.model
                .set_real(*r, *x, phase)
                .map_err(|e| Self::model_error(v, e))?;
        }
        Ok(fmi2OK)
    }

    pub fn set_integer(
        &mut self,
        vr: &[ValueReference],
        values: &[i32],
    ) -> Result<fmi2Status, String> {
        let phase = self.set_phase();
        for (r, x) in vr.iter().zip(values) {
            let v = self.variable(VariableType::Integer, *r)?;
            v.settable_in(phase)?;
            if let VariableKind::Integer { min, max, .. } = &v.kind {
                if min.is_some_and(|lo| *x < lo) || max.is_some_and(|hi| *x > hi) {
                    return Err(format!(
                        "`{}` = {x} refused: outside the allowed range {}",
                        v.name,
                        v.range_text()
                    ));
                }
            }
            self.model
                .set_integer(*r, *x, phase)
                .map_err(|e| Self::model_error(v, e))?;
        }
        Ok(fmi2OK)
    }

    pub fn set_boolean(
        &mut self,
        vr: &[ValueReference],
        values: &[fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        let phase = self.set_phase();
        for (r, x) in vr.iter().zip(values) {
            let v = self.variable(VariableType::Boolean, *r)?;
            v.settable_in(phase)?;
            self.model
                .set_boolean(*r, *x != fmi2False, phase)
                .map_err(|e| Self::model_error(v, e))?;
        }
        Ok(fmi2OK)
    }

    /// `values[i]` is `None` for a NULL pointer, which is refused.
    pub fn set_string(
        &mut self,
        vr: &[ValueReference],
        values: &[Option<&CStr>],
    ) -> Result<fmi2Status, String> {
        let phase = self.set_phase();
        for (r, x) in vr.iter().zip(values) {
            let v = self.variable(VariableType::String, *r)?;
            v.settable_in(phase)?;
            let x = x.ok_or_else(|| format!("`{}`: value pointer is NULL", v.name))?;
            let s = x
                .to_str()
                .map_err(|_| format!("`{}`: value is not UTF-8", v.name))?;
            self.model
                .set_string(*r, s, phase)
                .map_err(|e| Self::model_error(v, e))?;
        }
        Ok(fmi2OK)
    }

    /// A deep copy of the instance's state.
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            layer: self.layer.clone(),
            model: self.model.clone(),
        }
    }

    /// `fmi2SetFMUstate`: replaces the whole state (machine state included) by a copy.
    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Result<fmi2Status, String> {
        self.layer = snapshot.layer.clone();
        self.model = snapshot.model.clone();
        self.event(&format!(
            "fmi2SetFMUstate: state {} at t = {:?} s restored",
            self.layer.machine, self.layer.time
        ));
        Ok(fmi2OK)
    }

    pub fn serialize_state(&self, state: &FmuState<M>) -> Result<Vec<u8>, String> {
        fmu_state::serialize(&state.snapshot, self.identity()).map_err(|e| e.to_string())
    }

    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        fmu_state::deserialize(bytes, self.identity())
            .map_err(|e| format!("serialized FMU state refused: {e}"))
    }

    /// `fmi2DoStep` from `t` to `t + h` (see [`COMMUNICATION_POINT_TOLERANCE`]).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<fmi2Status, String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communicationStepSize = {h:?} refused: must be finite and > 0 (s)"
            ));
        }
        if !t.is_finite() || !close(t, self.layer.time) {
            return Err(format!(
                "currentCommunicationPoint = {t:?} s refused: this instance is at t = {:?} s \
                 (accepted within {COMMUNICATION_POINT_TOLERANCE:e}·max(1, |t|))",
                self.layer.time
            ));
        }
        let end = t + h;
        if let Some(stop) = self.layer.stop_time {
            if end > stop && !close(end, stop) {
                return Err(format!(
                    "a step of {h:?} s from t = {t:?} s ends at {end:?} s, beyond stopTime = {stop:?} s"
                ));
            }
        }
        let mut log = ModelLog {
            logger: &self.logger,
            function: "fmi2DoStep",
            warned: false,
        };
        let outcome = self.model.do_step(t, h, &mut log);
        let warned = log.warned;
        match outcome {
            StepOutcome::Completed => {
                self.layer.time = end;
                self.layer.last_successful_time = end;
                let status = if warned { fmi2Warning } else { fmi2OK };
                self.layer.last_step_status = status;
                Ok(status)
            }
            StepOutcome::Discarded {
                reached_time,
                reason,
            } => {
                if !(reached_time.is_finite()
                    && reached_time >= t
                    && (reached_time <= end || close(reached_time, end)))
                {
                    return Err(format!(
                        "the model discarded the step from {t:?} s to {end:?} s but reported \
                         reached_time = {reached_time:?} s outside it ({reason})"
                    ));
                }
                self.layer.time = reached_time;
                self.layer.last_successful_time = reached_time;
                self.layer.machine = MachineState::STEP_FAILED;
                self.layer.last_step_status = fmi2Discard;
                self.logger.log(
                    fmi2Discard,
                    "logStatusDiscard",
                    &format!(
                        "fmi2DoStep: step from {t:?} s to {end:?} s discarded at {reached_time:?} s: {reason}"
                    ),
                );
                Ok(fmi2Discard)
            }
            StepOutcome::Failed { reason } => {
                Err(format!("step from {t:?} s to {end:?} s failed: {reason}"))
            }
        }
    }

    /// The value of `fmi2GetStatus(fmi2DoStepStatus)`.
    pub fn do_step_status(&self, kind: fmi2StatusKind) -> Result<fmi2Status, String> {
        match kind {
            fmi2DoStepStatus => Ok(self.layer.last_step_status),
            _ => Err(self.no_such_status("fmi2GetStatus", kind)),
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, s.
    pub fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, String> {
        match kind {
            fmi2LastSuccessfulTime => Ok(self.layer.last_successful_time),
            _ => Err(self.no_such_status("fmi2GetRealStatus", kind)),
        }
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the FMU asks to end the
    /// simulation. Always false: a discarded step here means "retry with a smaller
    /// step or from an earlier FMU state", and a model that cannot go on fails with
    /// fmi2Error instead.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, String> {
        match kind {
            fmi2Terminated => Ok(false),
            _ => Err(self.no_such_status("fmi2GetBooleanStatus", kind)),
        }
    }

    /// The message for a status kind a getter cannot answer (returned as fmi2Discard).
    pub fn no_such_status(&self, function: &str, kind: fmi2StatusKind) -> String {
        let name = match kind {
            fmi2DoStepStatus => "fmi2DoStepStatus",
            fmi2PendingStatus => "fmi2PendingStatus",
            fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
            fmi2Terminated => "fmi2Terminated",
            _ => "an unknown status kind",
        };
        format!(
            "{function}: {name} ({kind}) is not available from this function \
             (answered: fmi2GetStatus(fmi2DoStepStatus), fmi2GetRealStatus(fmi2LastSuccessfulTime), \
             fmi2GetBooleanStatus(fmi2Terminated); no step is ever pending)"
        )
    }
}

impl<M: Fmi2Model> Drop for Instance<M> {
    fn drop(&mut self) {
        self.magic = 0;
    }
}
