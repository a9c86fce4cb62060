//! `castfmu pack`: cross-build each model's shared library for glibc ≥ 2.28 and zip it
//! into an FMU with its generated modelDescription.xml and documentation.
//!
//! FMU layout (FMI 2.0 §2.3): `modelDescription.xml`, `binaries/linux64/<id>.so`,
//! `documentation/index.html`. The library is linked by cargo-zigbuild against zig's
//! glibc 2.28 stubs (`--target x86_64-unknown-linux-gnu.2.28`), so the FMU loads on any
//! Linux with glibc 2.28 or newer whatever this machine's glibc is.

pub mod models;

use std::ffi::OsString;
use std::fs::{self, File};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context as _};

pub use models::{fmus, FmuSpec};

/// The Rust target triple with the glibc version cargo-zigbuild links against.
pub const ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.28";
/// Where cargo puts the libraries of [`ZIG_TARGET`] (the triple without the suffix).
const TARGET_TRIPLE: &str = "x86_64-unknown-linux-gnu";
/// Oldest glibc the FMU binaries must load with.
pub const GLIBC_FLOOR: (u32, u32) = (2, 28);

/// Options of [`pack`].
#[derive(Debug, Clone, Default)]
pub struct PackOptions {
    /// Where the .fmu files go; `None` means `<workspace>/target/fmu`.
    pub out_dir: Option<PathBuf>,
    /// Cargo target directory of the build; `None` means `$CARGO_TARGET_DIR`, else
    /// `<workspace>/target`.
    pub target_dir: Option<PathBuf>,
    /// Also write `modelDescription/<id>.xml`.
    pub update_descriptions: bool,
    /// Run cargo-zigbuild first (false: zip libraries already built).
    pub build: bool,
}

/// One FMU written by [`pack`].
#[derive(Debug, Clone)]
pub struct PackedFmu {
    pub model_identifier: &'static str,
    pub path: PathBuf,
    /// `modelDescription/<id>.xml`, when it was (re)written.
    pub description_written: Option<PathBuf>,
}

/// The workspace this binary was built from (the FMU sources and the committed
/// descriptions live there).
pub fn workspace_root() -> anyhow::Result<PathBuf> {
    // master/ is one level below the workspace root.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    if !root.join("Cargo.toml").is_file() || !root.join("fmus").is_dir() {
        bail!(
            "`castfmu pack` builds the FMUs from the castfmu source tree, which was at `{}` \
             when this binary was built and is no longer there; run it from a checkout with \
             `cargo run --release -p castfmu -- pack`",
            root.display()
        );
    }
    Ok(root)
}

/// The default FMU output directory, `<workspace>/target/fmu` (what the README names).
pub fn default_out_dir(root: &Path) -> PathBuf {
    root.join("target").join("fmu")
}

/// The committed description of model `id`: `<workspace>/modelDescription/<id>.xml`.
pub fn committed_description_path(root: &Path, id: &str) -> PathBuf {
    root.join("modelDescription").join(format!("{id}.xml"))
}

/// The command that rewrites the committed descriptions (printed by the staleness test).
pub const UPDATE_COMMAND: &str = "cargo run --release -p castfmu -- pack --update-descriptions";

/// Builds and zips every FMU of [`fmus`].
pub fn pack(opts: &PackOptions) -> anyhow::Result<Vec<PackedFmu>> {
    let root = workspace_root()?;
    let target_dir = match &opts.target_dir {
        Some(d) => d.clone(),
        None => std::env::var_os("CARGO_TARGET_DIR")
            .map(|d| root.join(d)) // relative values are relative to the workspace
            .unwrap_or_else(|| root.join("target")),
    };
    let out_dir = opts
        .out_dir
        .clone()
        .unwrap_or_else(|| default_out_dir(&root));
    let specs = fmus();
    if opts.build {
        build_libraries(&root, &target_dir, specs)?;
    }
    fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create output directory `{}`", out_dir.display()))?;
    let mut packed = Vec::new();
    for spec in specs {
        let library = library_path(&target_dir, spec);
        if !library.is_file() {
            bail!(
                "the {} library `{}` has not been built; run `castfmu pack` without --no-build",
                spec.model_identifier,
                library.display()
            );
        }
        let xml = spec.model_description();
        let path = out_dir.join(format!("{}.fmu", spec.model_identifier));
        write_fmu(&path, spec, &library, &xml)?;
        let committed = committed_description_path(&root, spec.model_identifier);
        let description_written = if opts.update_descriptions {
            fs::create_dir_all(committed.parent().unwrap_or(&root))?;
            fs::write(&committed, &xml)
                .with_context(|| format!("cannot write `{}`", committed.display()))?;
            Some(committed)
        } else {
            if fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
                eprintln!(
                    "warning: `{}` differs from the generated description; refresh it with `{UPDATE_COMMAND}`",
                    committed.display()
                );
            }
            None
        };
        packed.push(PackedFmu {
            model_identifier: spec.model_identifier,
            path,
            description_written,
        });
    }
    Ok(packed)
}

/// The shared library cargo-zigbuild writes for `spec`.
pub fn library_path(target_dir: &Path, spec: &FmuSpec) -> PathBuf {
    target_dir
        .join(TARGET_TRIPLE)
        .join("release")
        .join(format!("lib{}.so", spec.lib_name))
}

/// `PATH` with `<workspace>/.venv/bin` first: the ziglang package of scripts/setup.sh
/// lives there, and cargo-zigbuild finds zig through `python3 -m ziglang` when no `zig`
/// is on PATH.
fn path_with_venv(root: &Path) -> anyhow::Result<OsString> {
    let venv = root.join(".venv").join("bin");
    let mut dirs = vec![venv];
    if let Some(path) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&path));
    }
    Ok(std::env::join_paths(dirs)?)
}

/// Checks that zig can be found the way cargo-zigbuild looks for it.
fn check_zig(path: &OsString) -> anyhow::Result<()> {
    let ok = |mut c: Command| {
        c.env("PATH", path)
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false)
    };
    let mut zig = Command::new("zig");
    zig.arg("version");
    let mut py = Command::new("python3");
    py.args(["-m", "ziglang", "version"]);
    if ok(zig) || ok(py) {
        return Ok(());
    }
    bail!(
        "zig was not found (neither `zig` nor `python3 -m ziglang` with .venv/bin on PATH); \
         cargo-zigbuild needs it to link for glibc 2.28. Run scripts/setup.sh, which installs \
         the ziglang package into .venv"
    )
}

/// Runs `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.28` for every
/// model with its `fmu` feature (the one that exports the fmi2 symbols), in one cargo
/// invocation.
pub fn build_libraries(root: &Path, target_dir: &Path, specs: &[FmuSpec]) -> anyhow::Result<()> {
    let path = path_with_venv(root)?;
    check_zig(&path)?;
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root)
        .env("PATH", &path)
        // The shipped library carries no debug info (17 MB → a few MB); the exported
        // symbols stay. Native builds keep the workspace's line tables for profiling.
        .env("CARGO_PROFILE_RELEASE_STRIP", "debuginfo")
        .args(["zigbuild", "--release", "--target", ZIG_TARGET])
        .arg("--target-dir")
        .arg(target_dir);
    for spec in specs {
        cmd.args(["-p", spec.package]);
        cmd.args(["--features", &format!("{}/fmu", spec.package)]);
    }
    let shown = format!("{cmd:?}");
    eprintln!("building FMU libraries: cargo zigbuild --release --target {ZIG_TARGET}");
    let status = cmd.status().with_context(|| {
        format!(
            "cannot start `{}` (is cargo installed?)",
            cargo.to_string_lossy()
        )
    })?;
    if !status.success() {
        // Tell apart a missing cargo-zigbuild from a compile error (already printed).
        let has_zigbuild = Command::new(&cargo)
            .env("PATH", &path)
            .args(["zigbuild", "--help"])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false);
        if !has_zigbuild {
            bail!(
                "cargo-zigbuild is not installed; run scripts/setup.sh \
                 (`cargo install --locked cargo-zigbuild --version 0.24.1`)"
            );
        }
        bail!("building the FMU libraries failed ({status}): {shown}");
    }
    Ok(())
}

/// Writes the FMU zip at `path` (via a temporary file, so a failed pack never leaves a
/// truncated FMU behind).
pub fn write_fmu(path: &Path, spec: &FmuSpec, library: &Path, xml: &str) -> anyhow::Result<()> {
    let so = fs::read(library)
        .with_context(|| format!("cannot read the shared library `{}`", library.display()))?;
    let documentation = spec.documentation();
    let tmp = path.with_extension("fmu.tmp");
    let file = File::create(&tmp).with_context(|| format!("cannot create `{}`", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let text = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let binary = text.unix_permissions(0o755);
    let entries: [(String, &[u8], zip::write::SimpleFileOptions); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes(), text),
        (
            format!("binaries/linux64/{}.so", spec.model_identifier),
            &so,
            binary,
        ),
        (
            "documentation/index.html".into(),
            documentation.as_bytes(),
            text,
        ),
    ];
    for (name, bytes, options) in entries {
        zip.start_file(name.as_str(), options)
            .with_context(|| format!("cannot add `{name}` to `{}`", tmp.display()))?;
        zip.write_all(bytes)
            .with_context(|| format!("cannot add `{name}` to `{}`", tmp.display()))?;
    }
    zip.finish()
        .with_context(|| format!("cannot finish `{}`", tmp.display()))?
        .flush()?;
    fs::rename(&tmp, path).with_context(|| format!("cannot write `{}`", path.display()))?;
    Ok(())
}
