//! The example FMU in fmpy, a real master: `fmpy validate`, a simulation against the
//! analytic solution, and load/serialize/reset/free/unload cycles. Needs the project's
//! Python environment (`.venv` at the workspace root with fmpy, or `CASTFMU_PYTHON`);
//! without it the test says so and passes vacuously.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;

use std::path::PathBuf;
use std::process::Command;

use castfmu_fmi2::{documentation_html, model_description_xml, Fmi2Model};

fn python() -> Option<PathBuf> {
    let candidate = std::env::var_os("CASTFMU_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../.venv/bin/python")
        });
    let has_fmpy = Command::new(&candidate)
        .args(["-c", "import fmpy"])
        .status()
        .is_ok_and(|s| s.success());
    has_fmpy.then_some(candidate)
}

#[test]
fn fmpy_validates_simulates_and_cycles_the_example_fmu() {
    let Some(python) = python() else {
        eprintln!("fmpy not found (no .venv with fmpy, CASTFMU_PYTHON unset): not run");
        return;
    };
    let exe = std::env::current_exe().unwrap();
    let lib = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples/libcooling.so");
    assert!(
        lib.exists(),
        "{} missing: run `cargo test -p castfmu-fmi2`",
        lib.display()
    );

    let dir = std::env::temp_dir().join(format!("castfmu-fmi2-fmpy-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let content = dir.join("content");
    std::fs::create_dir_all(content.join("binaries/linux64")).unwrap();
    std::fs::create_dir_all(content.join("documentation")).unwrap();
    std::fs::copy(&lib, content.join("binaries/linux64/cooling.so")).unwrap();
    let info = cooling::Cooling::model_info();
    std::fs::write(
        content.join("modelDescription.xml"),
        model_description_xml(info),
    )
    .unwrap();
    std::fs::write(
        content.join("documentation/index.html"),
        documentation_html(info),
    )
    .unwrap();

    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/support/fmpy_check.py");
    let output = Command::new(&python)
        .arg(&script)
        .arg(&content)
        .arg(dir.join("cooling.fmu"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    println!("{stdout}");
    assert!(
        output.status.success() && stdout.contains("ALL OK"),
        "fmpy check failed:\n{stdout}\n{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
