//! Random one-value mutations of a TOML scene for the property tests of the scene
//! loaders (issue 19): a leaf value replaced by NaN, ±inf, 0, ±1e308, 1e-300, a
//! subnormal, a random number over 600 decades, a random integer, a string, an array
//! or a boolean. Deterministic: the runner's seed is fixed, so a failure repeats.

use castfmu_core::config::{scene_model, SceneModel};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// The dotted paths of every leaf value of `table` (arrays of tables excluded).
pub fn leaf_paths(table: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (key, value) in table {
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            toml::Value::Table(t) => leaf_paths(t, &path, out),
            _ => out.push(path),
        }
    }
}

/// Sets the leaf at dotted `path` of `table` to `value`.
pub fn set_leaf(table: &mut toml::Table, path: &str, value: toml::Value) {
    let mut parts: Vec<&str> = path.split('.').collect();
    let last = parts.pop().unwrap_or_default();
    let mut t = table;
    for p in parts {
        t = match t.get_mut(p) {
            Some(toml::Value::Table(inner)) => inner,
            _ => return,
        };
    }
    t.insert(last.to_string(), value);
}

/// The replacement values.
pub fn values() -> impl Strategy<Value = toml::Value> {
    prop_oneof![
        Just(toml::Value::Float(f64::NAN)),
        Just(toml::Value::Float(f64::INFINITY)),
        Just(toml::Value::Float(f64::NEG_INFINITY)),
        Just(toml::Value::Float(0.0)),
        Just(toml::Value::Float(1e308)),
        Just(toml::Value::Float(-1e308)),
        Just(toml::Value::Float(1e-300)),
        Just(toml::Value::Float(5e-324)),
        (-300.0f64..300.0, any::<bool>())
            .prop_map(|(e, neg)| toml::Value::Float(if neg { -1.0 } else { 1.0 } * 10f64.powf(e))),
        any::<i32>().prop_map(|i| toml::Value::Integer(i64::from(i))),
        (-3i64..50).prop_map(toml::Value::Integer),
        Just(toml::Value::String("x".into())),
        Just(toml::Value::Array(vec![toml::Value::Integer(1)])),
        any::<bool>().prop_map(toml::Value::Boolean),
    ]
}

/// A runner with a fixed seed and `cases` cases, no failure files.
pub fn runner(cases: u32) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

/// How the mutations of a property test ended.
#[derive(Debug, Default)]
pub struct Tally {
    pub tried: u32,
    /// Refused by the loader with a message naming the mutated key.
    pub refused: u32,
    /// Accepted and run a short step to finite outputs.
    pub ran: u32,
    /// Accepted, and the short step ended with a clear error (no panic, no NaN).
    pub step_refused: u32,
    /// Accepted but too large to step in a unit test (the cell count is printed).
    pub too_large: u32,
}

/// Every scene in `scenes/` of `model`, parsed, sorted by file name.
pub fn scenes_of(model: SceneModel) -> Vec<(String, toml::Table)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
    let mut scenes = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        if scene_model(&text) == Ok(model) {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            scenes.push((name, text.parse::<toml::Table>().unwrap()));
        }
    }
    scenes.sort_by(|a, b| a.0.cmp(&b.0));
    scenes
}
