//! Cross-crate tests live in `tests/tests/`; this library holds what they share, and
//! the generator of the C header of the exports ([`c_header`], the `c-header` binary).

pub mod c;
pub mod c_header;

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use castfmu::fmu::Fmu;

/// The workspace root (this crate is one level below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from(".."))
}

/// `<workspace>/target/fmu/<id>.fmu`, where `castfmu pack` writes by default.
pub fn fmu_path(id: &str) -> PathBuf {
    workspace_root()
        .join("target")
        .join("fmu")
        .join(format!("{id}.fmu"))
}

/// Builds the FMUs with `castfmu pack` unless `target/fmu/<id>.fmu` exists already
/// (scripts/test.sh packs before `cargo test`, so this is the fallback for a bare
/// `cargo test`). The build uses its own target directory, `target/pack-for-tests`,
/// so it never waits on the lock of the `cargo test` that runs it.
pub fn ensure_fmu(id: &str) -> PathBuf {
    static BUILD: Mutex<()> = Mutex::new(());
    let path = fmu_path(id);
    // A poisoned lock only means another test panicked; the file check still holds.
    let _guard = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    if !path.is_file() {
        eprintln!("{} is missing: running castfmu pack", path.display());
        let opts = castfmu::pack::PackOptions {
            target_dir: Some(workspace_root().join("target").join("pack-for-tests")),
            build: true,
            ..Default::default()
        };
        if let Err(e) = castfmu::pack::pack(&opts) {
            panic!("castfmu pack failed: {e:#}");
        }
    }
    path
}

/// The packed FMU `id` (`Casting`, `Bifilm`) imported through castfmu's importer
/// handle, packed first when missing ([`ensure_fmu`]).
pub fn load_fmu(id: &str) -> Fmu {
    Fmu::load(ensure_fmu(id)).unwrap_or_else(|e| panic!("{id}.fmu does not import: {e}"))
}

/// The value reference of the variable `name` of `fmu`; panics naming the FMU and
/// the variable when it does not declare it.
pub fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.value_reference(name).unwrap_or_else(|e| panic!("{e}"))
}
