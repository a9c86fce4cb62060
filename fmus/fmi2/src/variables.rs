//! The variable table of a model: one Rust declaration per FMI variable, from which
//! modelDescription.xml and the documentation are generated.

/// In which part of the FMI life cycle a `set` arrives; lets a model refuse to change
/// a fixed parameter after initialization, while tunable parameters and inputs pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPhase {
    /// Instantiated, before `fmi2EnterInitializationMode`.
    Instantiated,
    /// Between enter and exit initialization mode.
    Initialization,
    /// In step mode (after `fmi2ExitInitializationMode`).
    StepMode,
}

/// A value reference as FMI 2.0 defines it (`fmi2ValueReference`).
pub type ValueReference = u32;

/// Why a variable access was refused. The layer turns it into `fmi2Error` and logs
/// the message, which must name the variable, the value and what would be allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VariableError {
    #[error("unknown value reference {0}")]
    UnknownReference(ValueReference),
    #[error("variable `{name}` (vr {vr}) is not of type {expected}")]
    WrongType {
        name: String,
        vr: ValueReference,
        expected: &'static str,
    },
    /// The value is out of range, NaN/infinite or otherwise impossible.
    #[error("{0}")]
    Invalid(String),
    /// The variable may not be set now (e.g. a fixed parameter after initialization).
    #[error("{0}")]
    NotSettable(String),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Type and type-specific attributes of a scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real {
        /// Name of a unit declared in [`ModelInfo::units`], SI.
        unit: Option<String>,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<String>,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// Structured name (`window.T[3,4]`, `boundary.bottom.htc`).
    pub name: String,
    pub value_reference: ValueReference,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: VariableKind,
}

/// A unit of the UnitDefinitions section, with its SI base-unit exponents.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDefinition {
    pub name: String,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
}

#[derive(Debug, Clone, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: Option<f64>,
    pub step_size: f64,
}

/// Everything modelDescription.xml says about one model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    pub model_name: String,
    /// Also the name of the shared library in `binaries/linux64/`.
    pub model_identifier: String,
    pub description: String,
    pub version: String,
    pub units: Vec<UnitDefinition>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<ScalarVariable>,
}

/// The four FMI 2.0 scalar types.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VariableType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VariableType {
    /// The element name in modelDescription.xml (`Real`, `Integer`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }
}

impl Causality {
    /// The attribute value in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
            Self::Independent => "independent",
        }
    }
}

impl Variability {
    /// The attribute value in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

impl Initial {
    /// The attribute value in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

impl VariableKind {
    pub fn variable_type(&self) -> VariableType {
        match self {
            Self::Real { .. } => VariableType::Real,
            Self::Integer { .. } => VariableType::Integer,
            Self::Boolean { .. } => VariableType::Boolean,
            Self::String { .. } => VariableType::String,
        }
    }

    /// Whether a start value is declared.
    pub fn has_start(&self) -> bool {
        match self {
            Self::Real { start, .. } => start.is_some(),
            Self::Integer { start, .. } => start.is_some(),
            Self::Boolean { start } => start.is_some(),
            Self::String { start } => start.is_some(),
        }
    }
}

impl ScalarVariable {
    pub fn variable_type(&self) -> VariableType {
        self.kind.variable_type()
    }

    /// The `initial` attribute in force: the declared one, or the default of the FMI
    /// 2.0 table (section 2.2.7) for this causality and variability; `None` where the
    /// standard defines none (inputs and the independent variable).
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() {
            return self.initial;
        }
        match (self.causality, self.variability) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Variability::Constant) => Some(Initial::Exact),
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter | Causality::Output | Causality::Local, _) => {
                Some(Initial::Calculated)
            }
        }
    }

    /// The unit of a Real variable.
    pub fn unit(&self) -> Option<&str> {
        match &self.kind {
            VariableKind::Real { unit, .. } => unit.as_deref(),
            _ => None,
        }
    }

    /// The allowed range with its unit for messages: `"[0, 1e5] W/(m2.K)"`, or
    /// `"any finite value"` when no bound is declared.
    pub fn range_text(&self) -> String {
        fn bounds<T: std::fmt::Debug>(min: Option<T>, max: Option<T>) -> Option<String> {
            match (min, max) {
                (None, None) => None,
                (lo, hi) => Some(format!(
                    "[{}, {}]",
                    lo.map_or("-inf".to_string(), |v| format!("{v:?}")),
                    hi.map_or("+inf".to_string(), |v| format!("{v:?}"))
                )),
            }
        }
        let range = match &self.kind {
            VariableKind::Real { min, max, .. } => bounds(*min, *max),
            VariableKind::Integer { min, max, .. } => bounds(*min, *max),
            _ => None,
        };
        match (range, self.unit()) {
            (Some(r), Some(u)) => format!("{r} {u}"),
            (Some(r), None) => r,
            (None, Some(u)) => format!("any finite value in {u}"),
            (None, None) => "any finite value".to_string(),
        }
    }

    /// Checks causality, variability, initial and type against the FMI 2.0 tables
    /// (section 2.2.7): which combinations exist and which `initial` each allows.
    pub fn check_combination(&self) -> Result<(), String> {
        use Causality as C;
        use Variability as V;
        let combination_ok = match self.causality {
            C::Parameter | C::CalculatedParameter => {
                matches!(self.variability, V::Fixed | V::Tunable)
            }
            C::Input => matches!(self.variability, V::Discrete | V::Continuous),
            C::Output => matches!(self.variability, V::Constant | V::Discrete | V::Continuous),
            C::Local => true,
            C::Independent => self.variability == V::Continuous,
        };
        if !combination_ok {
            return Err(format!(
                "causality {} with variability {} is not allowed",
                self.causality.name(),
                self.variability.name()
            ));
        }
        if self.variability == V::Continuous && self.variable_type() != VariableType::Real {
            return Err(format!(
                "variability continuous is only for Real, not {}",
                self.variable_type().name()
            ));
        }
        let Some(initial) = self.initial else {
            return Ok(());
        };
        let allowed: &[Initial] = match (self.causality, self.variability) {
            (C::Input | C::Independent, _) => &[],
            (_, V::Constant) => &[Initial::Exact],
            (C::Parameter, _) => &[Initial::Exact],
            (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
                &[Initial::Calculated, Initial::Approx]
            }
            (C::Output | C::Local, _) => &[Initial::Calculated, Initial::Exact, Initial::Approx],
        };
        if allowed.contains(&initial) {
            Ok(())
        } else {
            Err(format!(
                "initial {} is not allowed for causality {} with variability {}",
                initial.name(),
                self.causality.name(),
                self.variability.name()
            ))
        }
    }

    /// Whether the standard lets a master set this variable in `phase`
    /// (FMI 2.0.4 section 4.2.4, footnotes of `fmi2SetXXX`):
    /// - Instantiated: a non-constant variable with initial exact or approx, and inputs;
    /// - InitializationMode: a non-constant variable with initial exact, and inputs;
    /// - StepMode: tunable parameters and inputs.
    ///
    /// Outputs with initial calculated (the default), calculated parameters,
    /// constants and the independent variable can never be set.
    pub fn settable_in(&self, phase: SetPhase) -> Result<(), String> {
        let what = format!(
            "`{}` (causality {}, variability {}, initial {})",
            self.name,
            self.causality.name(),
            self.variability.name(),
            self.effective_initial().map_or("none", Initial::name)
        );
        if self.variability == Variability::Constant {
            return Err(format!("{what} is a constant and can never be set"));
        }
        if self.causality == Causality::Independent {
            return Err(format!(
                "{what} is the independent variable and can never be set"
            ));
        }
        let input = self.causality == Causality::Input;
        let initial = self.effective_initial();
        let ok = match phase {
            SetPhase::Instantiated => {
                input || matches!(initial, Some(Initial::Exact | Initial::Approx))
            }
            SetPhase::Initialization => input || initial == Some(Initial::Exact),
            SetPhase::StepMode => {
                input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
        };
        if ok {
            Ok(())
        } else {
            let when = match phase {
                SetPhase::Instantiated => {
                    "before initialization (only initial exact/approx and inputs)"
                }
                SetPhase::Initialization => {
                    "in initialization mode (only initial exact and inputs)"
                }
                SetPhase::StepMode => "in step mode (only tunable parameters and inputs)",
            };
            Err(format!("{what} may not be set {when}"))
        }
    }
}

/// The log categories the layer itself emits; always declared in modelDescription.xml
/// and always accepted by `fmi2SetDebugLogging`, in addition to the model's own.
pub const LAYER_LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Life-cycle events: instantiation, initialization, reset, FMU states",
    ),
    (
        "logStatusWarning",
        "Messages of functions returning fmi2Warning",
    ),
    (
        "logStatusDiscard",
        "Messages of functions returning fmi2Discard (a step not completed)",
    ),
    (
        "logStatusError",
        "Messages of functions returning fmi2Error (logged unless switched off explicitly)",
    ),
    (
        "logStatusFatal",
        "Messages of functions returning fmi2Fatal (logged unless switched off explicitly)",
    ),
    ("logAll", "Every category"),
];

/// A defect of a variable table found by [`ModelInfo::validate`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("model `{model}`: {problems:?}")]
pub struct TableError {
    pub model: String,
    pub problems: Vec<String>,
}

impl ModelInfo {
    /// The layer's categories followed by the model's own ones not already among them.
    pub fn all_log_categories(&self) -> Vec<LogCategory> {
        let mut all: Vec<LogCategory> = LAYER_LOG_CATEGORIES
            .iter()
            .map(|(n, d)| LogCategory {
                name: n.to_string(),
                description: d.to_string(),
            })
            .collect();
        for c in &self.log_categories {
            if !all.iter().any(|a| a.name == c.name) {
                all.push(c.clone());
            }
        }
        all
    }

    /// The error of a get/set of the wrong type at `vr`: it names the variable, or
    /// reports `vr` unknown when no variable has it.
    pub fn wrong_type(&self, vr: ValueReference, expected: &'static str) -> VariableError {
        match self.variables.iter().find(|v| v.value_reference == vr) {
            Some(v) => VariableError::WrongType {
                name: v.name.clone(),
                vr,
                expected,
            },
            None => VariableError::UnknownReference(vr),
        }
    }

    /// The variable with this type and value reference (the first one if aliased).
    pub fn find(&self, ty: VariableType, vr: ValueReference) -> Option<&ScalarVariable> {
        self.variables
            .iter()
            .find(|v| v.value_reference == vr && v.variable_type() == ty)
    }

    /// Checks the table against the FMI 2.0 rules the generated XML relies on: unique
    /// names, a value reference used by one type only, declared units, start values
    /// where the standard requires or forbids them, finite numbers, min ≤ start ≤ max,
    /// a model identifier usable as a file and C name.
    pub fn validate(&self) -> Result<(), TableError> {
        let mut problems = Vec::new();
        let id_ok = !self.model_identifier.is_empty()
            && self
                .model_identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !self
                .model_identifier
                .starts_with(|c: char| c.is_ascii_digit());
        if !id_ok {
            problems.push(format!(
                "modelIdentifier `{}` must be a C identifier",
                self.model_identifier
            ));
        }
        let mut names = std::collections::HashSet::new();
        let mut refs = std::collections::HashMap::new();
        for v in &self.variables {
            if !names.insert(v.name.as_str()) {
                problems.push(format!("duplicate variable name `{}`", v.name));
            }
            if let Some(other) = refs.insert(v.value_reference, v.variable_type()) {
                if other != v.variable_type() {
                    problems.push(format!(
                        "value reference {} used by a {} and a {} variable",
                        v.value_reference,
                        other.name(),
                        v.variable_type().name()
                    ));
                }
            }
            if let Err(why) = v.check_combination() {
                problems.push(format!("`{}`: {why}", v.name));
            }
            let initial = v.effective_initial();
            let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input)
                || v.variability == Variability::Constant
                || matches!(initial, Some(Initial::Exact | Initial::Approx));
            let forbids_start =
                initial == Some(Initial::Calculated) || v.causality == Causality::Independent;
            if needs_start && !v.kind.has_start() {
                problems.push(format!("`{}` needs a start value", v.name));
            }
            if forbids_start && v.kind.has_start() {
                problems.push(format!(
                    "`{}` has initial calculated (or is independent) and may not have a start value",
                    v.name
                ));
            }
            if v.causality == Causality::Parameter && initial != Some(Initial::Exact) {
                problems.push(format!("parameter `{}` must have initial exact", v.name));
            }
            match &v.kind {
                VariableKind::Real {
                    unit,
                    start,
                    min,
                    max,
                } => {
                    if let Some(u) = unit {
                        if !self.units.iter().any(|d| &d.name == u) {
                            problems.push(format!("`{}` uses undeclared unit `{u}`", v.name));
                        }
                    }
                    for (what, x) in [("start", start), ("min", min), ("max", max)] {
                        if x.is_some_and(|x| !x.is_finite()) {
                            problems.push(format!("`{}` has a non-finite {what}", v.name));
                        }
                    }
                    if let (Some(lo), Some(hi)) = (min, max) {
                        if lo > hi {
                            problems.push(format!("`{}` has min > max", v.name));
                        }
                    }
                    if let Some(s) = start {
                        if min.is_some_and(|lo| *s < lo) || max.is_some_and(|hi| *s > hi) {
                            problems.push(format!(
                                "`{}` start {s:?} outside {}",
                                v.name,
                                v.range_text()
                            ));
                        }
                    }
                }
                VariableKind::Integer { start, min, max } => {
                    if let (Some(lo), Some(hi)) = (min, max) {
                        if lo > hi {
                            problems.push(format!("`{}` has min > max", v.name));
                        }
                    }
                    if let Some(s) = start {
                        if min.is_some_and(|lo| *s < lo) || max.is_some_and(|hi| *s > hi) {
                            problems.push(format!(
                                "`{}` start {s} outside {}",
                                v.name,
                                v.range_text()
                            ));
                        }
                    }
                }
                VariableKind::Boolean { .. } | VariableKind::String { .. } => {}
            }
        }
        let mut cats = std::collections::HashSet::new();
        for c in &self.log_categories {
            if !cats.insert(c.name.as_str()) {
                problems.push(format!("duplicate log category `{}`", c.name));
            }
        }
        if let Some(d) = &self.default_experiment {
            let finite =
                d.start_time.is_finite() && d.stop_time.is_finite() && d.step_size.is_finite();
            if !finite || d.stop_time <= d.start_time || d.step_size <= 0.0 {
                problems
                    .push("DefaultExperiment needs finite start < stop and a positive step".into());
            }
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(TableError {
                model: self.model_name.clone(),
                problems,
            })
        }
    }
}
