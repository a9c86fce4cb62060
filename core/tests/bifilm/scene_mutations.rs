//! Issue 19: every bifilm scene in scenes/, one value mutated at random, through the
//! scene loader: refused with a message that names the key, or accepted and then one
//! coupled step with finite outputs (or a clear error) — never a panic, a NaN or a hang.

use castfmu_core::bifilm::iefgm::IefgmSimulation;
use castfmu_core::bifilm::BifilmConfig;
use castfmu_core::config::SceneModel;

#[path = "../support/mutations.rs"]
mod mutations;

use mutations::{leaf_paths, runner, scenes_of, set_leaf, values, Tally};

/// Fluid elements a mutated scene may have and still be stepped here.
const MAX_ELEMENTS: u64 = 4_000;

fn check(tally: &mut Tally, name: &str, path: &str, table: &toml::Table) -> Result<(), String> {
    tally.tried += 1;
    let text = toml::to_string(table).map_err(|e| e.to_string())?;
    let mut config = match BifilmConfig::from_toml_str(&text) {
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
    // The scenes' own 41 × 81 meshes halved unless the mutation chose the mesh: one
    // step is the claim, not the resolution.
    if !path.starts_with("mesh.") {
        config.mesh.nx = Some(21);
        config.mesh.ny = Some(41);
    }
    // The refined mesh's elements when the scene refines (a ring's patch).
    let elements = config
        .fluid_mesh()
        .map_or(u64::MAX, |m| m.n_elements() as u64);
    if elements > MAX_ELEMENTS {
        tally.too_large += 1;
        return Ok(());
    }
    let setup = match config.setup() {
        Ok(s) => s,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            tally.step_refused += 1;
            return Ok(());
        }
    };
    let mut sim = match IefgmSimulation::new(setup) {
        Ok(s) => s,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            tally.step_refused += 1;
            return Ok(());
        }
    };
    let dt = sim.stable_step();
    match sim.step(dt) {
        Ok(_) => {
            let c = sim.diagnostics().centroid;
            if !(c[0].is_finite() && c[1].is_finite()) {
                return Err(format!("{name}: {path}: centroid {c:?} after a step"));
            }
            tally.ran += 1;
        }
        Err(e) if !e.to_string().is_empty() => tally.step_refused += 1,
        Err(_) => return Err(format!("{name}: {path}: an empty step error")),
    }
    Ok(())
}

#[test]
fn mutated_bifilm_scenes_are_refused_naming_the_key_or_step_finitely() {
    let scenes = scenes_of(SceneModel::Bifilm);
    assert!(scenes.len() >= 6, "{} bifilm scenes", scenes.len());
    let tally = std::cell::RefCell::new(Tally::default());
    let mut runner = runner(600);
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
    eprintln!("bifilm scene mutations: {tally:?}");
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(tally.refused > 20 && tally.ran > 10, "{tally:?}");
}
