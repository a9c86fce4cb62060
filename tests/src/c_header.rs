//! The C header of the FMUs' exports, `fmus/fmi2/include/castfmu_fmi2.h`: cbindgen over
//! the text of the functions `export_fmi2!` defines
//! ([`castfmu_fmi2::EXPORTED_FUNCTIONS_SOURCE`]) with `fmus/fmi2/cbindgen.toml`.
//!
//! Generated here, at test time, rather than in a build script: the header is a pure
//! function of two committed files, so it is committed and checked for staleness like
//! modelDescription.xml (tests/tests/c_header.rs), and neither the FMU build of
//! `castfmu pack` nor any crate of the FMUs compiles cbindgen.

use std::path::{Path, PathBuf};

/// The committed header, relative to the workspace root.
pub const HEADER: &str = "fmus/fmi2/include/castfmu_fmi2.h";
/// cbindgen's configuration, relative to the workspace root.
pub const CONFIG: &str = "fmus/fmi2/cbindgen.toml";
/// The command that rewrites the committed header (printed by the staleness test).
pub const UPDATE_COMMAND: &str = "cargo run --release -p castfmu-tests --bin c-header";

/// `<root>/fmus/fmi2/include/castfmu_fmi2.h`.
pub fn header_path(root: &Path) -> PathBuf {
    root.join(HEADER)
}

/// The header as cbindgen writes it from the current `export_fmi2!` and configuration
/// of the workspace at `root`.
pub fn generate(root: &Path) -> Result<String, String> {
    // `stringify!` leaves the macro's `$crate` as it is; cbindgen (syn) needs a path,
    // and resolves a type by its last segment anyway (`fmi2Status`).
    let source = castfmu_fmi2::EXPORTED_FUNCTIONS_SOURCE.replace("$crate", "::castfmu_fmi2");
    let dir = tempfile::tempdir().map_err(|e| format!("no temporary directory: {e}"))?;
    let file = dir.path().join("exports.rs");
    std::fs::write(&file, source).map_err(|e| format!("cannot write {}: {e}", file.display()))?;
    let config =
        cbindgen::Config::from_file(root.join(CONFIG)).map_err(|e| format!("{CONFIG}: {e}"))?;
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(&file)
        .generate()
        .map_err(|e| format!("cbindgen: {e}"))?;
    let mut text = Vec::new();
    bindings.write(&mut text);
    String::from_utf8(text).map_err(|e| format!("cbindgen wrote non-UTF-8: {e}"))
}
