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
    for cmd in ["run", "pack", "bench"] {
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
