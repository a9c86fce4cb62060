//! Parameters from a castfmu-core registry ([`ParamSpec`]), generic over the model's
//! configuration `C` (feature `params`): the [`ParameterTable`] a model exposes at
//! [`PARAMETER_VR_BASE`] + index, its ScalarVariables, and get / checked set by value
//! reference, shared by Casting.fmu and Bifilm.fmu.

use castfmu_core::config::{ParamKind, ParamSpec, ParamValue};

use crate::model::{SetPhase, ValueReference, VariableError};
use crate::units::fmi_unit;
use crate::variables::{Causality, Initial, ScalarVariable, Variability, VariableKind};

/// Value references of parameters start here: `PARAMETER_VR_BASE + index` in the
/// model's [`ParameterTable`] (outputs and inputs sit below it).
pub const PARAMETER_VR_BASE: ValueReference = 1000;

/// The registry entries a model exposes as FMU parameters, in value-reference order.
pub struct ParameterTable<C: 'static> {
    specs: Vec<&'static ParamSpec<C>>,
    /// Keys declared `tunable`: settable in step mode too (the model then applies the
    /// new value to its running simulation); every other parameter is `fixed`.
    tunable: Vec<&'static str>,
}

impl<C: 'static> ParameterTable<C> {
    /// The entries of `registry` except those whose key is in `hidden` (keys that are
    /// the structure of the FMU rather than parameters of it).
    pub fn new(registry: &'static [ParamSpec<C>], hidden: &[&str]) -> Self {
        Self {
            specs: registry
                .iter()
                .filter(|p| !hidden.contains(&p.key))
                .collect(),
            tunable: Vec::new(),
        }
    }

    /// The same table with the parameters of `keys` declared tunable.
    pub fn with_tunable(mut self, keys: &[&'static str]) -> Self {
        self.tunable.extend_from_slice(keys);
        self
    }

    /// Whether the parameter `key` is tunable.
    pub fn is_tunable(&self, key: &str) -> bool {
        self.tunable.contains(&key)
    }

    /// The exposed entries, in value-reference order.
    pub fn specs(&self) -> &[&'static ParamSpec<C>] {
        &self.specs
    }

    /// The parameter at value reference `vr`, if `vr` is one.
    pub fn at(&self, vr: ValueReference) -> Option<&'static ParamSpec<C>> {
        let index = vr.checked_sub(PARAMETER_VR_BASE)? as usize;
        self.specs.get(index).copied()
    }

    /// The ScalarVariables of the parameters, start values read from `defaults`, each
    /// description worded by `describe`.
    pub fn variables(
        &self,
        defaults: &C,
        describe: impl Fn(&ParamSpec<C>) -> String,
    ) -> Vec<ScalarVariable> {
        self.specs
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                let vr = PARAMETER_VR_BASE + i as ValueReference;
                let mut variable = parameter_variable(spec, defaults, vr, describe(spec));
                if self.is_tunable(spec.key) {
                    variable.variability = Variability::Tunable;
                }
                variable
            })
            .collect()
    }

    /// `fmi2GetReal`/`Integer`/`Boolean` of a parameter: `None` when `vr` is no
    /// parameter (the model's outputs and inputs answer then), else its value as `T`
    /// (`as_type`, e.g. [`ParamValue::as_real`]) or `wrong_type()`.
    pub fn get<T>(
        &self,
        vr: ValueReference,
        config: &C,
        as_type: fn(ParamValue) -> Option<T>,
        wrong_type: impl FnOnce() -> VariableError,
    ) -> Option<Result<T, VariableError>> {
        let spec = self.at(vr)?;
        Some(as_type((spec.get)(config)).ok_or_else(wrong_type))
    }

    /// `fmi2SetReal`/`Integer`/`Boolean` of a parameter ([`set_typed`]).
    pub fn set(
        &self,
        vr: ValueReference,
        config: &mut C,
        value: ParamValue,
        phase: SetPhase,
        wrong_type: impl FnOnce() -> VariableError,
    ) -> Result<(), VariableError> {
        let spec = self.at(vr);
        // A tunable parameter is set in step mode like in initialization mode.
        let phase = match spec {
            Some(spec) if self.is_tunable(spec.key) => SetPhase::Initialization,
            _ => phase,
        };
        set_typed(spec, vr, config, value, phase, wrong_type)
    }
}

/// The fixed, exact parameter `spec` at `value_reference`, its start value read from
/// `defaults`, with `description` (each model words its own).
pub fn parameter_variable<C>(
    spec: &ParamSpec<C>,
    defaults: &C,
    value_reference: ValueReference,
    description: String,
) -> ScalarVariable {
    let start = (spec.get)(defaults);
    let kind = match (spec.kind, start) {
        (
            ParamKind::Real {
                min,
                max,
                zero_is_preset,
                ..
            },
            ParamValue::Real(s),
        ) => VariableKind::Real {
            unit: fmi_unit(spec.unit),
            start: Some(s),
            // 0 = "from preset" lies outside a positive range: declare no min then.
            min: (!zero_is_preset).then_some(min),
            max: Some(max),
        },
        (ParamKind::Integer { min, max, .. }, ParamValue::Integer(s)) => VariableKind::Integer {
            start: Some(s),
            min: Some(min),
            max: Some(max),
        },
        (_, ParamValue::Boolean(s)) => VariableKind::Boolean { start: Some(s) },
        // The registry's getter returns the kind it declares (castfmu-core tests it).
        (_, other) => unreachable!("parameter {} returned {other:?}", spec.key),
    };
    ScalarVariable {
        name: spec.key.to_string(),
        value_reference,
        description,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind,
    }
}

/// The enumeration codes of an Integer parameter as `0 = a, 1 = b` (None for other
/// kinds and plain counts).
pub fn codes_text<C>(spec: &ParamSpec<C>) -> Option<String> {
    match spec.kind {
        ParamKind::Integer { meanings, .. } if !meanings.is_empty() => {
            let codes: Vec<String> = meanings.iter().map(|(c, m)| format!("{c} = {m}")).collect();
            Some(codes.join(", "))
        }
        _ => None,
    }
}

/// Sets the fixed parameter `spec` (None: `vr` is not one) of `config` to `value`,
/// range-checked; refused in step mode.
pub fn set_parameter<C>(
    spec: Option<&ParamSpec<C>>,
    vr: ValueReference,
    config: &mut C,
    value: ParamValue,
    phase: SetPhase,
) -> Result<(), VariableError> {
    let spec = spec.ok_or(VariableError::UnknownReference(vr))?;
    if phase == SetPhase::StepMode {
        return Err(VariableError::NotSettable(format!(
            "`{}` is a fixed parameter: set it before fmi2ExitInitializationMode",
            spec.key
        )));
    }
    spec.apply(config, value)
        .map_err(|e| VariableError::Invalid(e.to_string()))
}

/// Whether `value` is of the type `kind` declares.
pub fn kind_matches(kind: ParamKind, value: ParamValue) -> bool {
    matches!(
        (kind, value),
        (ParamKind::Real { .. }, ParamValue::Real(_))
            | (ParamKind::Integer { .. }, ParamValue::Integer(_))
            | (ParamKind::Boolean, ParamValue::Boolean(_))
    )
}

/// `fmi2SetReal`/`Integer`/`Boolean` of a parameter: [`set_parameter`] when `spec`
/// is a parameter of `value`'s type, else `wrong_type()` (also for a `vr` that is
/// no parameter: the model names it or reports it unknown).
pub fn set_typed<C>(
    spec: Option<&ParamSpec<C>>,
    vr: ValueReference,
    config: &mut C,
    value: ParamValue,
    phase: SetPhase,
    wrong_type: impl FnOnce() -> VariableError,
) -> Result<(), VariableError> {
    match spec {
        Some(spec) if kind_matches(spec.kind, value) => {
            set_parameter(Some(spec), vr, config, value, phase)
        }
        _ => Err(wrong_type()),
    }
}
