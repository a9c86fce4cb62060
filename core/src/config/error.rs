//! Configuration errors: every refusal names the key, the value, what is allowed
//! and the unit; a scene file's parse error carries its line, column and dotted key.

use thiserror::Error;

/// A configuration error: the message names the key, the value, what is allowed
/// and the unit.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// A scalar outside its allowed range (or NaN / infinite). A dimensionless
    /// value (unit `1` or none) prints no unit word.
    #[error(
        "{key} = {value}{} is not allowed: must be in {range}{}",
        unit_suffix(unit),
        unit_suffix(unit)
    )]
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

/// ` unit` for a unit with a name, nothing for a dimensionless one (`1`, empty).
fn unit_suffix(unit: &str) -> String {
    match unit {
        "" | "1" => String::new(),
        u => format!(" {u}"),
    }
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
        .map(header_name);
    let line = line.trim();
    if line.starts_with('[') {
        return header_name(line);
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

/// The table of a `[table]` or `[[array]]` header line, a trailing comment dropped
/// (`[alloy]  # A356 defaults` is `alloy`).
fn header_name(line: &str) -> String {
    let mut quoted = false;
    let comment = line.char_indices().find(|&(_, c)| {
        if c == '"' {
            quoted = !quoted;
        }
        c == '#' && !quoted
    });
    let header = comment.map_or(line, |(i, _)| &line[..i]);
    header
        .trim()
        .trim_matches(|c| c == '[' || c == ']')
        .trim()
        .to_string()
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

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Scene {
        alloy: Alloy,
    }

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Alloy {
        rho_l: f64,
    }

    #[test]
    fn a_header_comment_stays_out_of_the_key_path() {
        let text = "[alloy]          # A356 property defaults [of PHYSICS.md]\nrho_l = true\n";
        let e = parse_toml::<Scene>(text).unwrap_err();
        match &e {
            ConfigError::Parse { key, line, .. } => {
                assert_eq!(key, "alloy.rho_l");
                assert_eq!(*line, 2);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_dimensionless_range_prints_no_unit_word() {
        let e = ConfigError::OutOfRange {
            key: "alloy.mg.k".into(),
            value: "inf".into(),
            range: "(0, 1)".into(),
            unit: "1".into(),
        };
        assert_eq!(
            e.to_string(),
            "alloy.mg.k = inf is not allowed: must be in (0, 1)"
        );
        let e = ConfigError::OutOfRange {
            key: "alloy.c_s".into(),
            value: "1e-300".into(),
            range: "[50, 1e4]".into(),
            unit: "J/(kg.K)".into(),
        };
        assert_eq!(
            e.to_string(),
            "alloy.c_s = 1e-300 J/(kg.K) is not allowed: must be in [50, 1e4] J/(kg.K)"
        );
    }
}
