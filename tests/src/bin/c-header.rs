//! Rewrites `fmus/fmi2/include/castfmu_fmi2.h` from `export_fmi2!` (cbindgen):
//! `cargo run --release -p castfmu-tests --bin c-header`.

use castfmu_tests::{c_header, workspace_root};

fn main() -> std::process::ExitCode {
    let root = workspace_root();
    let path = c_header::header_path(&root);
    let result = c_header::generate(&root).and_then(|text| {
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    });
    match result {
        Ok(()) => {
            println!("wrote {}", path.display());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
