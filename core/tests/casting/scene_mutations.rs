//! Issue 19: every casting scene in scenes/, one value mutated at random, through the
//! scene loader: refused with a message that names the key, or accepted and then a
//! short step with finite outputs (or a clear error) — never a panic, a NaN or a hang.

use castfmu_core::casting::{CastingConfig, CastingSimulation};
use castfmu_core::config::SceneModel;

#[path = "../support/mutations.rs"]
mod mutations;

use mutations::{leaf_paths, runner, scenes_of, set_leaf, values, Tally};

/// Cells a mutated scene may have and still be stepped here (a 4000 × 4000 mesh is a
/// valid scene, not a unit test).
const MAX_CELLS: u64 = 20_000;

/// Loads the mutated scene; refused: the message names the key; accepted: a short
/// step, finite probe values.
fn check(tally: &mut Tally, name: &str, path: &str, table: &toml::Table) -> Result<(), String> {
    tally.tried += 1;
    let text = toml::to_string(table).map_err(|e| e.to_string())?;
    let mut config = match CastingConfig::from_toml_str(&text) {
        Err(e) => {
            let message = e.to_string();
            let last = path.rsplit('.').next().unwrap_or(path);
            if !message.contains(last) {
                return Err(format!(
                    "{name}: {path} refused without naming it: {message}"
                ));
            }
            tally.refused += 1;
            return Ok(());
        }
        Ok(c) => c,
    };
    // A short step at the fast preset (unless the scene's own mesh is given).
    config.preset = castfmu_core::config::Preset::Fast;
    let n = config.numerics();
    if (n.nx as u64) * (n.ny as u64) > MAX_CELLS {
        tally.too_large += 1;
        return Ok(());
    }
    let mut sim = match CastingSimulation::new(&config) {
        Ok(s) => s,
        Err(e) => {
            if e.to_string().is_empty() {
                return Err(format!("{name}: {path}: an empty error"));
            }
            tally.step_refused += 1;
            return Ok(());
        }
    };
    match sim.advance(n.dt.min(1.0)) {
        Ok(_) => {
            let p = sim.probe();
            for (what, v) in [("T", p.temperature), ("g_l", p.liquid_fraction)] {
                if !v.is_finite() {
                    return Err(format!("{name}: {path}: probe {what} = {v} after a step"));
                }
            }
            tally.ran += 1;
        }
        Err(e) if !e.to_string().is_empty() => tally.step_refused += 1,
        Err(_) => return Err(format!("{name}: {path}: an empty step error")),
    }
    Ok(())
}

#[test]
fn mutated_casting_scenes_are_refused_naming_the_key_or_run_finitely() {
    let scenes = scenes_of(SceneModel::Casting);
    assert!(scenes.len() >= 8, "{} casting scenes", scenes.len());
    let tally = std::cell::RefCell::new(Tally::default());
    let mut runner = runner(1000);
    let strategy = (0..scenes.len(), proptest::num::usize::ANY, values());
    let result = runner.run(&strategy, |(s, k, value)| {
        let (name, table) = &scenes[s];
        let mut paths = Vec::new();
        leaf_paths(table, "", &mut paths);
        let path = &paths[k % paths.len()];
        let mut mutated = table.clone();
        set_leaf(&mut mutated, path, value);
        check(&mut tally.borrow_mut(), name, path, &mutated)
            .map_err(proptest::test_runner::TestCaseError::fail)
    });
    let tally = tally.into_inner();
    eprintln!("casting scene mutations: {tally:?}");
    if let Err(e) = result {
        panic!("{e}");
    }
    // Both outcomes occur (the test would not notice a loader that refuses all).
    assert!(tally.refused > 50 && tally.ran > 20, "{tally:?}");
}
