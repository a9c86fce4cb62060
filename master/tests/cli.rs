//! The `castfmu` binary as a user meets it: help that explains, errors that are
//! messages with exit status 1, never a panic report.

use std::process::{Command, Output};

fn castfmu(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_castfmu"))
        .args(args)
        .env_remove("RUST_BACKTRACE")
        .output()
        .expect("the castfmu binary starts")
}

fn assert_message_error(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "exit status; stderr:\n{stderr}");
    assert!(
        stderr.contains(needle),
        "`{needle}` not in stderr:\n{stderr}"
    );
    for bad in ["panicked", "RUST_BACKTRACE", "stack backtrace"] {
        assert!(!stderr.contains(bad), "stderr shows a panic:\n{stderr}");
    }
}

#[test]
fn help_lists_every_command() {
    let out = castfmu(&["--help"]);
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    for cmd in ["run", "sweep", "pack", "bench"] {
        assert!(stdout.contains(cmd), "`{cmd}` missing in --help:\n{stdout}");
    }
    let run = castfmu(&["run", "--help"]);
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(
        text.contains("SCENE.toml") && text.contains("--preset") && text.contains("--out"),
        "{text}"
    );
}

#[test]
fn missing_scene_is_a_message() {
    let out = castfmu(&["run", "definitely/not/here.toml"]);
    assert_message_error(&out, "definitely/not/here.toml");
}

#[test]
fn bad_arguments_are_a_message_with_status_1() {
    assert_message_error(
        &castfmu(&["run", "x.toml", "--preset", "quick"]),
        "possible values",
    );
    assert_message_error(&castfmu(&["frobnicate"]), "unrecognized subcommand");
    assert_message_error(&castfmu(&["bench", "nope"]), "stefan");
}

/// The thesis's 0.25 cc/100g casting (tests run in master/).
const POROUS_SCENE: &str = "../scenes/a356-porosity-025.toml";

#[test]
fn sweep_refuses_bad_lists_naming_the_flag() {
    let scene = POROUS_SCENE;
    for (flag, value, needle) in [
        ("--d0", "", "--d0: the list is empty"),
        ("--n0", "2e11,-1", "--n0: -1 is not allowed"),
        ("--alpha", "1,x", "--alpha: `x` is not a number"),
    ] {
        assert_message_error(&castfmu(&["sweep", scene, flag, value]), needle);
    }
    // A scene without pores is refused with what to change.
    assert_message_error(
        &castfmu(&["sweep", "../scenes/a356-plate.toml", "--alpha", "1"]),
        "physics.porosity = false",
    );
}

#[test]
fn sweep_smoke_fast_preset_prints_the_table_and_writes_the_csv() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    let run = castfmu(&[
        "sweep",
        POROUS_SCENE,
        "--alpha",
        "1,4",
        "--preset",
        "fast",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    // Header, rule, one row per alpha.
    let table: Vec<&str> = stdout.lines().filter(|l| l.starts_with('|')).collect();
    assert_eq!(table.len(), 4, "{stdout}");
    assert!(
        table[0].contains("f_P") && table[0].contains("H balance"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
}
