//! `castfmu couple`: Casting.fmu and Bifilm.fmu chained through their C ABI
//! (master/src/couple, docs/COUPLING.md). The exchange arrives unchanged, moving the
//! window changes nothing in the casting, a discarded step is rolled back and halved
//! and then equals the run at the smaller step, the step floor ends the run with what
//! was computed kept, and the tracer chain's feedback reaches the casting.

use std::path::{Path, PathBuf};

use castfmu::couple::bifilm::BifilmRun;
use castfmu::couple::scene::CoupleScene;
use castfmu::couple::unit::{set_parameters, FmiUnit, StepStatus, Unit};
use castfmu::couple::window::{self, CastingReferences};
use castfmu::couple::{couple, CoupleOptions};
use castfmu_core::casting::{casting_params, CastingSimulation};
use castfmu_core::exchange::{ExchangeGrid, GRID_NX, GRID_NY, GRID_POINTS};
use castfmu_tests::{ensure_fmu, load_fmu, workspace_root};

fn fmu_dir() -> PathBuf {
    ensure_fmu("Casting");
    ensure_fmu("Bifilm")
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

fn scene_path(name: &str) -> PathBuf {
    workspace_root().join("scenes").join(name)
}

/// A coupled scene in `dir`: the fast porous plate with `bifilms` (TOML `[[bifilm]]`
/// tables) and `master` (the `[master]` table's lines).
fn write_scene(dir: &Path, master: &str, bifilms: &str) -> PathBuf {
    let casting = scene_path("a356-porosity-025.toml");
    let text = format!(
        "model = \"couple\"\n[casting]\nscene = {casting:?}\npreset = \"fast\"\n[master]\n{master}\n{bifilms}"
    );
    let path = dir.join("chain.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// A tracer bifilm table: `extra` lines go into its table.
fn tracer(name: &str, scene: &Path, y0: f64, start: f64, duration: f64, extra: &str) -> String {
    format!(
        "[[bifilm]]\nname = \"{name}\"\nscene = {scene:?}\nx0 = 0.008\ny0 = {y0}\nstart = {start}\n\
         duration = {duration}\norigin_density = 2e11\n{extra}\n"
    )
}

/// Runs a coupled scene; the error as its full message.
fn run(scene: &Path, out: &Path) -> Result<castfmu::couple::CoupleReport, String> {
    couple(&CoupleOptions {
        scene: scene.to_path_buf(),
        out: Some(out.to_path_buf()),
        preset: None,
        fmu_dir: Some(fmu_dir()),
        in_process: false,
    })
    .map_err(|e| format!("{e:#}"))
}

fn summary(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn the_tracer_chain_feeds_its_bifilms_back_as_pore_origins() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run(&scene_path("coupled-plate-tracer.toml"), &out).expect("the tracer chain runs");
    let s = summary(&out);
    assert_eq!(s["status"], "completed");
    let bifilms = s["bifilms"].as_array().unwrap();
    let reasons: Vec<&str> = bifilms
        .iter()
        .map(|b| b["end_reason"].as_str().unwrap())
        .collect();
    // riser and middle stay liquid for their second; the chill one is caught by the
    // mush from the chill (the scene's comment).
    assert_eq!(
        reasons,
        ["immersion over", "immersion over", "held by the dendrites"]
    );
    // Origins sent = origins the bifilms gave: 3 × 2e11, none left unapplied.
    assert_eq!(s["casting"]["origins_sent"].as_f64(), Some(6e11));
    assert_eq!(s["casting"]["origins_unapplied"].as_f64(), Some(0.0));
    for b in bifilms {
        let with = b["porosity_at_position"].as_f64().unwrap();
        let without = b["porosity_at_position_without_feedback"].as_f64().unwrap();
        // The feedback matters where the origins went, and every value is a porosity.
        assert!(with != without, "{}: {with} = {without}", b["name"]);
        assert!(
            (0.0..0.1).contains(&with) && (0.0..0.1).contains(&without),
            "{b}"
        );
        // Carried by the casting's flow: it moved, by less than its box.
        let (p, q) = (&b["start_position"], &b["position"]);
        let moved = (p[0].as_f64().unwrap() - q[0].as_f64().unwrap())
            .hypot(p[1].as_f64().unwrap() - q[1].as_f64().unwrap());
        assert!(
            moved > 0.0 && moved < 0.01,
            "{}: moved {moved} m",
            b["name"]
        );
    }
    assert!(s["casting"]["porosity"] != s["casting"]["porosity_without_feedback"]);
    // Hydrogen is conserved with the bifilm-made pores (2.12): the casting's own
    // balance closes to ~1e-16 (bench porosity); 1e-8 is the bound, far above
    // round-off and far below any missing or doubled origin's hydrogen.
    for key in ["hydrogen_balance", "hydrogen_balance_without_feedback"] {
        let balance = s["casting"][key].as_f64().unwrap();
        assert!(balance.abs() <= 1e-8, "{key} = {balance}");
    }
    for csv in ["casting.csv", "casting-reference.csv", "bifilm-chill.csv"] {
        let text = std::fs::read_to_string(out.join(csv)).unwrap();
        assert!(
            !text.contains("NaN") && !text.contains("inf"),
            "{csv} holds a non-finite value"
        );
    }
}

#[test]
fn the_fmi_route_equals_the_models_linked_in_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_path("coupled-plate-tracer.toml");
    let (fmi, linked) = (dir.path().join("fmi"), dir.path().join("linked"));
    run(&scene, &fmi).expect("through the C ABI");
    couple(&CoupleOptions {
        scene,
        out: Some(linked.clone()),
        preset: None,
        fmu_dir: None,
        in_process: true,
    })
    .expect("linked in");
    for csv in [
        "casting.csv",
        "casting-reference.csv",
        "bifilm-riser.csv",
        "bifilm-chill.csv",
    ] {
        let a = std::fs::read_to_string(fmi.join(csv)).unwrap();
        let b = std::fs::read_to_string(linked.join(csv)).unwrap();
        assert!(a == b, "{csv}: the C ABI changed a value");
    }
}

#[test]
fn moving_the_window_and_sending_no_origins_leaves_the_casting_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_path("bifilm-tracer-melt.toml");
    let bifilms = tracer("a", &scene, 0.1, 10.0, 0.5, "feedback = \"none\"")
        + &tracer("b", &scene, 0.2, 10.2, 0.5, "feedback = \"none\"");
    let path = write_scene(dir.path(), "end = 60.0", &bifilms);
    let out = dir.path().join("out");
    run(&path, &out).expect("runs");
    // The reference instance steps the same grid and its window never moves.
    let with = std::fs::read(out.join("casting.csv")).unwrap();
    let without = std::fs::read(out.join("casting-reference.csv")).unwrap();
    assert!(with.len() > 1000);
    assert_eq!(with, without, "moving the window changed the casting");
}

/// A chain scene with one bifilm of `bifilm_scene` low in the plate, the casting
/// stepped through Casting.fmu to 34 s (into the mush), its window sampled over the
/// bifilm's box (checked against the native model's), and the bifilm immersed there.
fn immersed_at_34_s(dir: &Path, bifilm_scene: &str) -> (BifilmRun, window::WindowSample) {
    let path = write_scene(
        dir,
        "",
        &tracer("low", &scene_path(bifilm_scene), 0.02, 34.0, 1.0, ""),
    );
    let scene = CoupleScene::load(&path, None, &fmu_dir()).unwrap();
    let casting_fmu = load_fmu("Casting");
    let mut casting = FmiUnit::instantiate(&casting_fmu, "exchange-casting").unwrap();
    set_parameters(&mut casting, casting_params(), &scene.casting).unwrap();
    casting.initialize(0.0, (&[], &[])).unwrap();
    let mut native = CastingSimulation::new(&scene.casting).unwrap();
    for k in 0..17 {
        assert_eq!(casting.do_step(2.0 * k as f64, 2.0), StepStatus::Completed);
        native.advance(2.0).unwrap();
    }
    let refs = CastingReferences::of(&casting).unwrap();
    let bifilm_fmu = load_fmu("Bifilm");
    let mut bifilm = BifilmRun::new(scene.bifilms[0].clone());
    let grid = bifilm.grid();
    let sample = window::sample(&mut casting, &refs, grid).unwrap();
    // The window moved in step mode samples what the native model samples there.
    let mut placed = scene.casting.window.clone();
    (placed.x0, placed.y0, placed.width, placed.height) =
        (grid.x0, grid.y0, grid.width, grid.height);
    native.set_window(&placed).unwrap();
    assert_eq!(sample.temperature, native.window_temperature());
    assert_eq!(sample.liquid_fraction, native.window_liquid_fraction());
    bifilm
        .immerse(
            Box::new(FmiUnit::instantiate(&bifilm_fmu, "exchange-bifilm").unwrap()),
            34.0,
            &sample,
            dir,
        )
        .unwrap();
    (bifilm, sample)
}

/// The values of the grid inputs `fields` of `unit`, field after field.
fn grid_inputs(unit: &mut dyn Unit, fields: &[&str]) -> Vec<f64> {
    let mut names = Vec::new();
    for field in fields {
        for j in 1..=GRID_NY {
            for i in 1..=GRID_NX {
                names.push(format!("{field}[{i},{j}]"));
            }
        }
    }
    let vrs: Vec<u32> = names.iter().map(|n| unit.vr(n).unwrap()).collect();
    let mut received = vec![0.0; vrs.len()];
    unit.get_reals(&vrs, &mut received).unwrap();
    received
}

#[test]
fn the_far_field_is_the_window_over_the_liquid_fraction_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let (mut bifilm, sample) = immersed_at_34_s(dir.path(), "bifilm-tracer-melt.toml");
    let grid = bifilm.grid();
    let mushy = sample
        .liquid_fraction
        .iter()
        .filter(|&&g| g > 0.0 && g < 1.0)
        .count();
    assert!(mushy > 0, "the window should reach into the mush at 34 s");
    let received = grid_inputs(bifilm.unit_mut().unwrap(), &["farfield.u", "farfield.v"]);
    // Exact: the division is the only arithmetic between the two FMUs.
    for k in 0..GRID_POINTS {
        let g = sample.liquid_fraction[k];
        let expect = |s: f64| if g > 1e-9 { s / g } else { 0.0 };
        assert_eq!(received[k], expect(sample.u[k]), "farfield.u point {k}");
        assert_eq!(
            received[GRID_POINTS + k],
            expect(sample.v[k]),
            "farfield.v point {k}"
        );
    }
    // And the grid is the one over the bifilm's domain.
    assert_eq!(
        grid,
        ExchangeGrid {
            x0: 0.008,
            y0: 0.02,
            width: 0.01,
            height: 0.02,
            nx: GRID_NX,
            ny: GRID_NY
        }
    );
}

/// A thermal bifilm gets the casting's temperature: `window.T` arrives as
/// `farfield.T` unchanged (exact: nothing between the two FMUs), and the liquid in
/// the box starts at it — the solid's temperature is the window's at its centroid to
/// 1 % of the window's temperature range (the box's Q4 field interpolates the grid's
/// bilinear samples at its nodes: equal at the grid points, within the grid's
/// curvature between them).
#[test]
fn a_thermal_bifilm_gets_window_t_as_its_far_field_and_starts_at_it() {
    let dir = tempfile::tempdir().unwrap();
    let (mut bifilm, sample) = immersed_at_34_s(dir.path(), "bifilm-tracer-melt-thermal.toml");
    let received = grid_inputs(bifilm.unit_mut().unwrap(), &["farfield.T"]);
    assert_eq!(received, sample.temperature);
    let (lo, hi) = sample
        .temperature
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &t| {
            (l.min(t), h.max(t))
        });
    assert!(
        hi - lo > 0.1,
        "the window should span a temperature gradient at 34 s"
    );
    let index = |name: &str| {
        castfmu::couple::bifilm::real_outputs()
            .position(|o| o == name)
            .unwrap()
    };
    let solid_t = bifilm.last[index("solid.temperature")];
    let [x, y] = bifilm.position;
    let want = sample.at(&sample.temperature, x, y);
    assert!(
        (solid_t - want).abs() <= 0.01 * (hi - lo),
        "solid.temperature {solid_t} K, the window's {want} K there (range {lo}..{hi} K)"
    );
}

/// The tracer bifilm scene with `numerics.max_substeps` = `max`, written into `dir`.
fn bounded_tracer(dir: &Path, max: u32) -> PathBuf {
    let text = std::fs::read_to_string(scene_path("bifilm-tracer-melt.toml")).unwrap();
    let text = text.replace(
        "preset = \"fast\"",
        &format!("preset = \"fast\"\nmax_substeps = {max}"),
    );
    let path = dir.join(format!("tracer-{max}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_discarded_step_is_rolled_back_halved_and_equals_the_run_at_the_half_step() {
    let dir = tempfile::tempdir().unwrap();
    // 0.05 s needs 25 internal steps of 2e-3 s (fast), 0.025 s needs 13: with at most
    // 13 every 0.05 s attempt is discarded, rolled back and done as 0.025 s.
    let bounded = bounded_tracer(dir.path(), 13);
    let bifilm = tracer("t", &bounded, 0.14, 20.0, 0.5, "");
    let halving = dir.path().join("halving");
    std::fs::create_dir_all(&halving).unwrap();
    let scene = write_scene(&halving, "immersed_step = 0.05\nend = 24.0", &bifilm);
    run(&scene, &halving.join("out")).expect("recovers by halving");
    let s = summary(&halving.join("out"));
    assert!(
        s["master"]["rollbacks"].as_u64().unwrap() >= 10,
        "{}",
        s["master"]
    );
    assert_eq!(s["master"]["smallest_step"].as_f64(), Some(0.025));
    let direct = dir.path().join("direct");
    std::fs::create_dir_all(&direct).unwrap();
    let scene = write_scene(&direct, "immersed_step = 0.025\nend = 24.0", &bifilm);
    run(&scene, &direct.join("out")).expect("runs at the half step");
    assert_eq!(
        summary(&direct.join("out"))["master"]["rollbacks"].as_u64(),
        Some(0)
    );
    // Bit for bit: a rolled-back attempt leaves nothing behind.
    for csv in ["casting.csv", "bifilm-t.csv"] {
        let a = std::fs::read_to_string(halving.join("out").join(csv)).unwrap();
        let b = std::fs::read_to_string(direct.join("out").join(csv)).unwrap();
        assert_eq!(a.lines().count(), b.lines().count(), "{csv}: rows");
        for (k, (x, y)) in a.lines().zip(b.lines()).enumerate() {
            assert_eq!(
                x, y,
                "{csv} line {k}: the halved run and the half-step run differ"
            );
        }
    }
}

#[test]
fn the_step_floor_ends_the_run_with_a_clear_error_and_keeps_the_results() {
    let dir = tempfile::tempdir().unwrap();
    let bounded = bounded_tracer(dir.path(), 1);
    let bifilm = tracer("t", &bounded, 0.14, 20.0, 0.5, "");
    let scene = write_scene(
        dir.path(),
        "immersed_step = 0.05\nmin_step = 0.01\nend = 24.0",
        &bifilm,
    );
    let out = dir.path().join("out");
    let message = run(&scene, &out).unwrap_err();
    for needle in [
        "bifilm-t",
        "master.min_step",
        "numerics.max_substeps",
        "t = 20 s",
    ] {
        assert!(
            message.contains(needle),
            "`{needle}` missing from: {message}"
        );
    }
    // What was computed is there: the casting to t = 20 s, and the summary says why.
    let s = summary(&out);
    assert!(
        s["status"].as_str().unwrap().starts_with("failed"),
        "{}",
        s["status"]
    );
    assert_eq!(s["end_time"].as_f64(), Some(20.0));
    let rows = std::fs::read_to_string(out.join("casting.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1 + 11, "header and t = 0, 2, ..., 20 s");
}

#[test]
fn bad_coupled_scenes_are_refused_naming_the_key_and_what_would_be_right() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_path("bifilm-tracer-melt.toml");
    let cases = [
        (tracer("a", &scene, 0.29, 1.0, 1.0, ""), "bifilm `a` y0"),
        (tracer("a", &scene, 0.1, -1.0, 1.0, ""), "bifilm `a` start"),
        (
            tracer("a", &scene, 0.1, 1.0, 1.0, "freeze_liquid_fraction = 1.5"),
            "freeze_liquid_fraction",
        ),
        (tracer("a", &scene, 0.1, 1.0, 1.0, "colour = 3"), "colour"),
        (
            tracer("a", &scene, 0.1, 1.0, 1.0, "") + &tracer("a", &scene, 0.2, 1.0, 1.0, ""),
            "used twice",
        ),
    ];
    for (bifilms, needle) in cases {
        let path = write_scene(dir.path(), "", &bifilms);
        let message = format!(
            "{:#}",
            CoupleScene::load(&path, None, &fmu_dir()).unwrap_err()
        );
        assert!(
            message.contains(needle),
            "`{needle}` missing from: {message}"
        );
    }
    let path = write_scene(dir.path(), "algorithm = \"newton\"", "");
    let message = format!(
        "{:#}",
        CoupleScene::load(&path, None, &fmu_dir()).unwrap_err()
    );
    assert!(
        message.contains("algorithm") && message.contains("gauss-seidel"),
        "{message}"
    );
}

/// Every number of a summary is finite or null (no NaN, no inf slipped through).
fn assert_finite(value: &serde_json::Value, path: &str) {
    match value {
        serde_json::Value::Number(n) => {
            assert!(n.as_f64().is_some_and(f64::is_finite), "{path} = {n}")
        }
        serde_json::Value::Array(a) => {
            for (k, v) in a.iter().enumerate() {
                assert_finite(v, &format!("{path}[{k}]"));
            }
        }
        serde_json::Value::Object(o) => {
            for (k, v) in o {
                assert_finite(v, &format!("{path}.{k}"));
            }
        }
        _ => {}
    }
}

#[test]
fn extremes_give_a_valid_result_at_the_wall_overlapping_after_solidification_and_at_any_step() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_path("bifilm-tracer-melt.toml");
    // The whole immersion in one communication step; a bifilm against the casting's
    // left wall (x0 = 0) and one against the chill (y0 = 0); two whose boxes are the
    // same; one immersed in the mush; one immersed after the casting is solid
    // (complete solidification at ~515 s, scenes/coupled-plate-tracer.toml).
    let bifilms = tracer("whole", &scene, 0.15, 20.0, 1.0, "")
        + &tracer("wall", &scene, 0.1, 20.0, 1.0, "").replace("x0 = 0.008", "x0 = 0.0")
        + &tracer("chill", &scene, 0.0, 20.0, 1.0, "")
        + &tracer("twin-a", &scene, 0.2, 20.0, 1.0, "")
        + &tracer("twin-b", &scene, 0.2, 20.0, 1.0, "")
        + &tracer("mush", &scene, 0.0, 40.0, 1.0, "")
        + &tracer("solid", &scene, 0.1, 560.0, 1.0, "");
    let path = write_scene(dir.path(), "immersed_step = 1.0\nend = 600.0", &bifilms);
    let out = dir.path().join("whole");
    run(&path, &out).expect("one step per immersion");
    let s = summary(&out);
    assert_finite(&s, "summary");
    let reason = |name: &str| {
        s["bifilms"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["name"] == name)
            .map(|b| b["end_reason"].as_str().unwrap().to_string())
            .unwrap()
    };
    assert_eq!(reason("whole"), "immersion over");
    assert_eq!(reason("twin-a"), "immersion over");
    assert_eq!(reason("mush"), "held by the dendrites");
    assert_eq!(reason("solid"), "held by the dendrites");
    // Seven bifilms' origins, one request per step, all applied.
    assert_eq!(s["casting"]["origins_sent"].as_f64(), Some(7.0 * 2e11));
    assert!(s["casting"]["hydrogen_balance"].as_f64().unwrap().abs() <= 1e-8);
    // The smallest communication step: 1e-4 s over a short immersion.
    let path = write_scene(
        dir.path(),
        "immersed_step = 1e-4\nmin_step = 1e-5\nend = 22.0",
        &tracer("tiny", &scene, 0.15, 20.0, 0.01, ""),
    );
    let out = dir.path().join("tiny");
    run(&path, &out).expect("1e-4 s steps");
    let s = summary(&out);
    assert_finite(&s, "summary");
    assert_eq!(s["bifilms"][0]["steps"].as_u64(), Some(100));
}
