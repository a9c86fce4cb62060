//! The parameter registry both models use: one [`ParamSpec`] per scalar of a model's
//! configuration (key, unit, description, allowed range, getter, setter), the range
//! check that names key, value, range and unit, and the macros each model's table is
//! written with. The casting's table is [`crate::casting::params`], the bifilm's
//! [`crate::bifilm::params`]; the FMU variable tables are generated from them.

use super::error::ConfigError;

/// A scalar value of a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamValue {
    /// A real number.
    Real(f64),
    /// An integer (counts and enumerations).
    Integer(i32),
    /// A flag.
    Boolean(bool),
}

impl ParamValue {
    /// The value as a real, if it is one (integers are not converted).
    pub fn as_real(self) -> Option<f64> {
        match self {
            ParamValue::Real(v) => Some(v),
            _ => None,
        }
    }
    /// The value as an integer, if it is one.
    pub fn as_integer(self) -> Option<i32> {
        match self {
            ParamValue::Integer(v) => Some(v),
            _ => None,
        }
    }
    /// The value as a boolean, if it is one.
    pub fn as_boolean(self) -> Option<bool> {
        match self {
            ParamValue::Boolean(v) => Some(v),
            _ => None,
        }
    }
}

/// Type and allowed values of a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamKind {
    /// Real in `[min, max]`, bounds open where flagged; NaN and ±inf always refused.
    Real {
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
        /// Lower bound excluded.
        min_open: bool,
        /// Upper bound excluded.
        max_open: bool,
        /// 0 is also accepted and means "from preset".
        zero_is_preset: bool,
    },
    /// Integer in `[min, max]`; `meanings` names enumeration values (and 0 = "from
    /// preset" for mesh counts).
    Integer {
        /// Lower bound (inclusive).
        min: i32,
        /// Upper bound (inclusive).
        max: i32,
        /// Named values.
        meanings: &'static [(i32, &'static str)],
    },
    /// A flag.
    Boolean,
}

/// One scalar of a model configuration `C` (the casting's
/// [`crate::casting::CastingConfig`], the bifilm's [`crate::bifilm::BifilmConfig`]).
pub struct ParamSpec<C> {
    /// Dotted key, the TOML path and the FMU variable name, e.g. `boundary.bottom.htc`.
    pub key: &'static str,
    /// Unit (FMI style, e.g. `W/(m2.K)`; `1` for dimensionless, empty for enums).
    pub unit: &'static str,
    /// One-line meaning.
    pub description: &'static str,
    /// Type and range.
    pub kind: ParamKind,
    /// Reads the value from a configuration.
    pub get: fn(&C) -> ParamValue,
    /// Writes the value (a value of the wrong type or an unknown enum code is ignored;
    /// call [`ParamSpec::check`] first, or use [`ParamSpec::apply`]).
    pub set: fn(&mut C, ParamValue),
}

// Written out rather than derived: a derive would require `C: Clone/Copy/Debug`,
// while only fn pointers to `C` are stored.
impl<C> Clone for ParamSpec<C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C> Copy for ParamSpec<C> {}

impl<C> std::fmt::Debug for ParamSpec<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ParamSpec")
            .field("key", &self.key)
            .field("unit", &self.unit)
            .field("kind", &self.kind)
            .finish()
    }
}

/// Formats a number for messages: `-3`, `0.026`, `1e4`, `1e-6`.
pub fn format_number(v: f64) -> String {
    if v.is_finite() && v != 0.0 && (v.abs() >= 1e4 || v.abs() < 1e-3) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Allowed range of a parameter kind as text, e.g. `(0, 1e4]`,
/// `{0 (from preset)} or [1e-6, 100]`, `[0, 2] (0 = fast, 1 = balanced, 2 = accurate)`.
/// Shared by every model's registry.
pub fn range_text(kind: ParamKind) -> String {
    match kind {
        ParamKind::Real {
            min,
            max,
            min_open,
            max_open,
            zero_is_preset,
        } => {
            let r = format!(
                "{}{}, {}{}",
                if min_open { "(" } else { "[" },
                format_number(min),
                format_number(max),
                if max_open { ")" } else { "]" }
            );
            if zero_is_preset {
                format!("{{0 (from preset)}} or {r}")
            } else {
                r
            }
        }
        ParamKind::Integer { min, max, meanings } => {
            if meanings.is_empty() {
                format!("[{min}, {max}]")
            } else {
                let names: Vec<String> =
                    meanings.iter().map(|(v, n)| format!("{v} = {n}")).collect();
                format!("[{min}, {max}] ({})", names.join(", "))
            }
        }
        ParamKind::Boolean => "{false, true}".to_string(),
    }
}

/// Checks `value` against a parameter `key` of `kind` (unit `unit`): the type, the
/// range, NaN and infinities; the error names the key, the value, the range and the
/// unit.
pub fn check_value(
    key: &str,
    unit: &str,
    kind: ParamKind,
    value: ParamValue,
) -> Result<(), ConfigError> {
    let refuse = |v: String| ConfigError::OutOfRange {
        key: key.to_string(),
        value: v,
        range: range_text(kind),
        unit: unit.to_string(),
    };
    match (kind, value) {
        (
            ParamKind::Real {
                min,
                max,
                min_open,
                max_open,
                zero_is_preset,
            },
            ParamValue::Real(x),
        ) => {
            let ok = x.is_finite()
                && ((zero_is_preset && x == 0.0)
                    || ((if min_open { x > min } else { x >= min })
                        && (if max_open { x < max } else { x <= max })));
            if ok {
                Ok(())
            } else {
                Err(refuse(format_number(x)))
            }
        }
        (ParamKind::Integer { min, max, .. }, ParamValue::Integer(i)) => {
            if (min..=max).contains(&i) {
                Ok(())
            } else {
                Err(refuse(i.to_string()))
            }
        }
        (ParamKind::Boolean, ParamValue::Boolean(_)) => Ok(()),
        (_, v) => Err(refuse(format!("{v:?} (wrong type)"))),
    }
}

impl<C> ParamSpec<C> {
    /// Allowed range as text, e.g. `(0, 1e4]`, `{0 (from preset)} ∪ [1e-6, 100]`.
    pub fn range_text(&self) -> String {
        range_text(self.kind)
    }

    /// Checks a value against this parameter's type and range.
    pub fn check(&self, value: ParamValue) -> Result<(), ConfigError> {
        check_value(self.key, self.unit, self.kind, value)
    }

    /// Checks, then sets.
    pub fn apply(&self, cfg: &mut C, value: ParamValue) -> Result<(), ConfigError> {
        self.check(value)?;
        (self.set)(cfg, value);
        Ok(())
    }
}

/// Real in `[min, max]`, each bound open where flagged.
pub(crate) const fn real(min: f64, max: f64, min_open: bool, max_open: bool) -> ParamKind {
    ParamKind::Real {
        min,
        max,
        min_open,
        max_open,
        zero_is_preset: false,
    }
}
/// 0 (= from preset) or a real in `[min, max]`.
pub(crate) const fn real_or_preset(min: f64, max: f64) -> ParamKind {
    ParamKind::Real {
        min,
        max,
        min_open: false,
        max_open: false,
        zero_is_preset: true,
    }
}
/// (0, max]
pub(crate) const fn positive(max: f64) -> ParamKind {
    real(0.0, max, true, false)
}
/// Integer in `[min, max]` with named values.
pub(crate) const fn integer(
    min: i32,
    max: i32,
    meanings: &'static [(i32, &'static str)],
) -> ParamKind {
    ParamKind::Integer { min, max, meanings }
}

/// The speed/accuracy preset codes (casting `preset`, bifilm `numerics.preset`).
pub(crate) const PRESETS: &[(i32, &str)] = &[(0, "fast"), (1, "balanced"), (2, "accurate")];

/// Type of the registry entries the macros below build: each registry module declares
/// `type Spec = ParamSpec<ItsConfig>;` (a macro_rules path resolves where the macro
/// is invoked), so the closures' argument type is known.
///
/// A plain real field `$($f).+` of the configuration.
macro_rules! real_param {
    ($key:expr, $unit:literal, $desc:literal, $kind:expr, $($f:ident).+) => {
        Spec {
            key: $key,
            unit: $unit,
            description: $desc,
            kind: $kind,
            get: |c| ParamValue::Real(c.$($f).+),
            set: |c, v| {
                if let Some(x) = v.as_real() {
                    c.$($f).+ = x;
                }
            },
        }
    };
}
pub(crate) use real_param;

/// An `Option<f64>` field: 0 = `None` (from preset).
macro_rules! optional_real_param {
    ($key:expr, $unit:literal, $desc:literal, $kind:expr, $($f:ident).+) => {
        Spec {
            key: $key,
            unit: $unit,
            description: $desc,
            kind: $kind,
            get: |c| ParamValue::Real(c.$($f).+.unwrap_or(0.0)),
            set: |c, v| {
                if let Some(x) = v.as_real() {
                    c.$($f).+ = if x == 0.0 { None } else { Some(x) };
                }
            },
        }
    };
}
pub(crate) use optional_real_param;

/// A plain `bool` field.
macro_rules! bool_param {
    ($key:expr, $desc:literal, $($f:ident).+) => {
        Spec {
            key: $key,
            unit: "",
            description: $desc,
            kind: ParamKind::Boolean,
            get: |c| ParamValue::Boolean(c.$($f).+),
            set: |c, v| {
                if let Some(b) = v.as_boolean() {
                    c.$($f).+ = b;
                }
            },
        }
    };
}
pub(crate) use bool_param;

/// An integer count field (u32) in `[min, max]`.
macro_rules! count_param {
    ($key:expr, $desc:literal, $min:expr, $max:expr, $($f:ident).+) => {
        Spec {
            key: $key,
            unit: "",
            description: $desc,
            kind: ParamKind::Integer {
                min: $min,
                max: $max,
                meanings: &[],
            },
            get: |c| ParamValue::Integer(c.$($f).+ as i32),
            set: |c, v| {
                if let Some(i) = v.as_integer() {
                    c.$($f).+ = i.max($min) as u32;
                }
            },
        }
    };
}
pub(crate) use count_param;

/// A field of a unit-variant enum as an integer parameter: one list of
/// `(code, name, variant)` gives the meanings, `get` (an exhaustive match: a new
/// variant without a code does not compile) and `set` (any other code is
/// ignored). The codes must run 0, 1, … in list order (the kind's range).
macro_rules! enum_param {
    ($key:expr, $desc:literal, $group:ident . $field:ident, [$(($code:literal, $name:literal, $variant:path)),+ $(,)?]) => {
        Spec {
            key: $key,
            unit: "",
            description: $desc,
            kind: ParamKind::Integer {
                min: 0,
                max: [$($code),+].len() as i32 - 1,
                meanings: &[$(($code, $name)),+],
            },
            get: |c| {
                ParamValue::Integer(match c.$group.$field {
                    $($variant => $code,)+
                })
            },
            set: |c, v| match v.as_integer() {
                $(Some($code) => c.$group.$field = $variant,)+
                _ => {}
            },
        }
    };
}
pub(crate) use enum_param;
