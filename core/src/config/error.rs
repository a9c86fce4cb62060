//! Configuration errors: every refusal names the key, the value, what is allowed
//! and the unit; a scene file's parse error carries its line, column and dotted key.

use thiserror::Error;

/// A configuration error: the message names the key, the value, what is allowed
/// and the unit.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// A scalar outside its allowed range (or NaN / infinite).
    #[error("{key} = {value} {unit} is not allowed: must be in {range} {unit}")]
    OutOfRange {
        /// Parameter key, e.g. `alloy.k_l`.
        key: String,
        /// The refused value, formatted.
        value: String,
        /// The allowed range, e.g. `(0, 1e4]`.
        range: String,
        /// The unit.
        unit: String,
    },
    /// A value that is fine alone but inconsistent with others.
    #[error("{key} = {value} is not allowed: {reason}")]
    Inconsistent {
        /// Parameter key.
        key: String,
        /// The refused value, formatted.
        value: String,
        /// Why.
        reason: String,
    },
    /// A scene file that does not parse or has an unknown key or a wrong type.
    #[error("scene line {line}, column {column}{}: {message}", if key.is_empty() { String::new() } else { format!(", key {key}") })]
    Parse {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// Dotted key at that place (e.g. `boundary.bottom.htc`), empty if unknown.
        key: String,
        /// The parser's message (names the key).
        message: String,
    },
    /// An unknown parameter key (registry look-up).
    #[error("unknown parameter {0}")]
    UnknownKey(String),
}

/// Parses a TOML scene into a model's configuration `T`; a parse error (syntax, an
/// unknown key, a wrong type) carries its line, column and dotted key.
pub fn parse_toml<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, ConfigError> {
    toml::from_str(text).map_err(|e| {
        let offset = e.span().map(|s| s.start);
        let (line, column) = offset.map(|o| line_column(text, o)).unwrap_or((0, 0));
        ConfigError::Parse {
            line,
            column,
            key: offset.map(|o| key_at(text, o)).unwrap_or_default(),
            message: e.message().trim().to_string(),
        }
    })
}

/// Dotted key of the `key = value` line at a byte offset, prefixed by the last
/// `[table]` header above it (best effort, for error messages).
fn key_at(text: &str, offset: usize) -> String {
    let offset = offset.min(text.len());
    let start = text[..offset].rfind('\n').map_or(0, |p| p + 1);
    let line = text[start..].lines().next().unwrap_or("");
    let table = text[..start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    let line = line.trim();
    if line.starts_with('[') {
        return line
            .trim_matches(|c| c == '[' || c == ']')
            .trim()
            .to_string();
    }
    match line.split_once('=') {
        Some((k, _)) => {
            let k = k.trim().trim_matches('"');
            match table {
                Some(t) if !t.is_empty() => format!("{t}.{k}"),
                _ => k.to_string(),
            }
        }
        None => String::new(),
    }
}

/// 1-based (line, column) of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before
        .rfind('\n')
        .map_or(before.len(), |p| before.len() - p - 1)
        + 1;
    (line, column)
}
