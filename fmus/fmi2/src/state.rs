//! The FMI 2.0 co-simulation state machine (FMI 2.0.4, section 4.2.4), as a bit mask:
//! every entry point declares the set of states it may be called in, and a call in
//! any other state is refused with `fmi2Error` and the log line
//! `"fmi2DoStep: illegal call sequence in state Instantiated (allowed: StepComplete)"`.
//!
//! `StepInProgress` and `StepCanceled` exist in the standard but are never entered:
//! `fmi2DoStep` always runs synchronously (`canRunAsynchronuously="false"`).

use std::fmt;

use serde::{Deserialize, Serialize};

/// One state of the co-simulation state machine, a single bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "u32", into = "u32")]
pub struct MachineState(u32);

impl MachineState {
    pub const INSTANTIATED: Self = Self(1 << 0);
    pub const INITIALIZATION_MODE: Self = Self(1 << 1);
    pub const STEP_COMPLETE: Self = Self(1 << 2);
    pub const STEP_IN_PROGRESS: Self = Self(1 << 3);
    pub const STEP_FAILED: Self = Self(1 << 4);
    pub const STEP_CANCELED: Self = Self(1 << 5);
    pub const TERMINATED: Self = Self(1 << 6);
    /// Entered whenever a function returned `fmi2Error`.
    pub const ERROR: Self = Self(1 << 7);
    /// Entered whenever a function returned `fmi2Fatal` (also after a caught panic).
    pub const FATAL: Self = Self(1 << 8);

    const ALL: [(Self, &'static str); 9] = [
        (Self::INSTANTIATED, "Instantiated"),
        (Self::INITIALIZATION_MODE, "InitializationMode"),
        (Self::STEP_COMPLETE, "StepComplete"),
        (Self::STEP_IN_PROGRESS, "StepInProgress"),
        (Self::STEP_FAILED, "StepFailed"),
        (Self::STEP_CANCELED, "StepCanceled"),
        (Self::TERMINATED, "Terminated"),
        (Self::ERROR, "Error"),
        (Self::FATAL, "Fatal"),
    ];

    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(s, _)| *s == self)
            .map_or("Unknown", |(_, n)| n)
    }
}

impl fmt::Display for MachineState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl From<MachineState> for u32 {
    fn from(s: MachineState) -> u32 {
        s.0
    }
}

impl TryFrom<u32> for MachineState {
    type Error = String;
    /// Accepts exactly one known state bit (used when reading a serialized FMU state).
    fn try_from(bits: u32) -> Result<Self, String> {
        Self::ALL
            .iter()
            .map(|(s, _)| *s)
            .find(|s| s.0 == bits)
            .ok_or_else(|| format!("invalid machine state bits {bits:#x}"))
    }
}

/// A set of states: where a function may be called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateMask(u32);

impl StateMask {
    pub const fn of(states: &[MachineState]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].0;
            i += 1;
        }
        Self(bits)
    }

    pub fn contains(self, s: MachineState) -> bool {
        self.0 & s.0 != 0
    }

    /// `"StepComplete, StepFailed"`, or `"none"` for an empty mask.
    pub fn names(self) -> String {
        let names: Vec<&str> = MachineState::ALL
            .iter()
            .filter(|(s, _)| self.contains(*s))
            .map(|(_, n)| *n)
            .collect();
        if names.is_empty() {
            "none".to_string()
        } else {
            names.join(", ")
        }
    }
}

use MachineState as S;

/// Every state in which an instance exists and is not broken.
const ALIVE: StateMask = StateMask::of(&[
    S::INSTANTIATED,
    S::INITIALIZATION_MODE,
    S::STEP_COMPLETE,
    S::STEP_FAILED,
    S::STEP_CANCELED,
    S::TERMINATED,
]);

const fn with(mask: StateMask, extra: &[MachineState]) -> StateMask {
    let other = StateMask::of(extra);
    StateMask(mask.0 | other.0)
}

/// The FMI 2.0 entry points of the common and co-simulation interfaces that take an
/// instance, with the states each may be called in (FMI 2.0.4 table of section 4.2.4;
/// `Error` is included where the standard allows a call after `fmi2Error`: getters "for
/// debugging", the FMU-state functions to recover, `fmi2Reset` and `fmi2FreeInstance`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Function {
    /// The C name, e.g. `"fmi2DoStep"`, used in every log line.
    pub fn name(self) -> &'static str {
        use Function::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            FreeInstance => "fmi2FreeInstance",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFmuState => "fmi2GetFMUstate",
            SetFmuState => "fmi2SetFMUstate",
            FreeFmuState => "fmi2FreeFMUstate",
            SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            SerializeFmuState => "fmi2SerializeFMUstate",
            DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The states in which the function may be called.
    pub fn allowed(self) -> StateMask {
        use Function::*;
        match self {
            // Freeing is allowed even after fmi2Fatal (the standard allows no call
            // there, but refusing to free would only leak the instance).
            FreeInstance => with(ALIVE, &[S::ERROR, S::FATAL]),
            SetDebugLogging
            | Reset
            | SetFmuState
            | FreeFmuState
            | SerializedFmuStateSize
            | SerializeFmuState
            | DeSerializeFmuState => with(ALIVE, &[S::ERROR]),
            GetFmuState => with(ALIVE, &[S::ERROR]),
            SetupExperiment | EnterInitializationMode => StateMask::of(&[S::INSTANTIATED]),
            ExitInitializationMode => StateMask::of(&[S::INITIALIZATION_MODE]),
            Terminate => StateMask::of(&[S::STEP_COMPLETE, S::STEP_FAILED, S::STEP_CANCELED]),
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => {
                StateMask::of(&[
                    S::INITIALIZATION_MODE,
                    S::STEP_COMPLETE,
                    S::STEP_FAILED,
                    S::STEP_CANCELED,
                    S::TERMINATED,
                    S::ERROR,
                ])
            }
            SetReal | SetInteger | SetBoolean | SetString => {
                StateMask::of(&[S::INSTANTIATED, S::INITIALIZATION_MODE, S::STEP_COMPLETE])
            }
            SetRealInputDerivatives => {
                StateMask::of(&[S::INSTANTIATED, S::INITIALIZATION_MODE, S::STEP_COMPLETE])
            }
            GetRealOutputDerivatives => StateMask::of(&[
                S::STEP_COMPLETE,
                S::STEP_FAILED,
                S::STEP_CANCELED,
                S::TERMINATED,
                S::ERROR,
            ]),
            DoStep => StateMask::of(&[S::STEP_COMPLETE]),
            CancelStep => StateMask::of(&[S::STEP_IN_PROGRESS]),
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                StateMask::of(&[
                    S::STEP_COMPLETE,
                    S::STEP_IN_PROGRESS,
                    S::STEP_FAILED,
                    S::STEP_CANCELED,
                    S::TERMINATED,
                ])
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_in_step_complete() {
        let m = Function::DoStep.allowed();
        assert!(m.contains(S::STEP_COMPLETE));
        for s in [
            S::INSTANTIATED,
            S::INITIALIZATION_MODE,
            S::TERMINATED,
            S::ERROR,
            S::FATAL,
        ] {
            assert!(!m.contains(s), "{s}");
        }
        assert_eq!(m.names(), "StepComplete");
    }

    #[test]
    fn after_error_only_recovery_and_debug_getters() {
        for f in [
            Function::GetReal,
            Function::Reset,
            Function::FreeInstance,
            Function::SetFmuState,
        ] {
            assert!(f.allowed().contains(S::ERROR), "{}", f.name());
        }
        for f in [
            Function::DoStep,
            Function::SetReal,
            Function::Terminate,
            Function::GetStatus,
        ] {
            assert!(!f.allowed().contains(S::ERROR), "{}", f.name());
        }
    }

    #[test]
    fn state_bits_round_trip_and_refuse_garbage() {
        for (s, _) in MachineState::ALL {
            assert_eq!(MachineState::try_from(u32::from(s)), Ok(s));
        }
        assert!(MachineState::try_from(3).is_err());
        assert!(MachineState::try_from(0).is_err());
    }
}
