//! The C header of the exports, `fmus/fmi2/include/castfmu_fmi2.h`: current (what
//! cbindgen writes from `export_fmi2!` now), complete (every symbol the packed
//! libraries export, nothing else), and the standard's (it compiles beside
//! fmi2Functions.h under -Werror, and a changed signature does not).

use std::collections::BTreeSet;
use std::io::Read;
use std::path::Path;

use castfmu::pack::fmus;
use castfmu_tests::c::{compiler, run, GENERATED_HEADERS, STANDARD_HEADERS};
use castfmu_tests::c_header::{generate, header_path, HEADER, UPDATE_COMMAND};
use castfmu_tests::{ensure_fmu, workspace_root};
use goblin::elf::sym::{STB_GLOBAL, STB_WEAK};
use goblin::elf::Elf;

fn committed_header() -> String {
    let path = header_path(&workspace_root());
    std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{} cannot be read ({e}); write it with: {UPDATE_COMMAND}",
            path.display()
        )
    })
}

#[test]
fn committed_header_is_current() {
    let generated = generate(&workspace_root()).unwrap_or_else(|e| panic!("{e}"));
    let committed = committed_header();
    if committed != generated {
        let at = committed
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || "lengths differ".to_string(),
                |k| format!("first difference at line {}", k + 1),
            );
        panic!("{HEADER} is stale ({at})\nrefresh with: {UPDATE_COMMAND}");
    }
}

/// The function names the header declares: `type name(` at the start of a line.
fn declared_functions(header: &str) -> BTreeSet<String> {
    header
        .lines()
        .filter(|l| !l.starts_with([' ', '#', '/', '}']) && l.contains('('))
        .filter_map(|l| {
            let before = &l[..l.find('(')?];
            let name = before.rsplit([' ', '*']).next()?;
            Some(name.to_string())
        })
        .collect()
}

#[test]
fn header_declares_every_exported_symbol_and_nothing_else() {
    let declared = declared_functions(&committed_header());
    assert_eq!(
        declared.len(),
        34,
        "the FMI 2.0 common and co-simulation functions: {declared:?}"
    );
    for spec in fmus() {
        let id = spec.model_identifier;
        let file = std::fs::File::open(ensure_fmu(id)).expect("FMU opens");
        let mut archive = zip::ZipArchive::new(file).expect("the FMU is a zip");
        let mut so = Vec::new();
        archive
            .by_name(&format!("binaries/linux64/{id}.so"))
            .expect("the FMU holds its library")
            .read_to_end(&mut so)
            .expect("readable zip entry");
        let elf = Elf::parse(&so).expect("the FMU library is an ELF file");
        // Every symbol the library defines for others: functions and data alike.
        let exported: BTreeSet<String> = elf
            .dynsyms
            .iter()
            .filter(|s| (s.st_bind() == STB_GLOBAL || s.st_bind() == STB_WEAK) && s.st_shndx != 0)
            .filter_map(|s| elf.dynstrtab.get_at(s.st_name))
            .filter(|n| !n.is_empty())
            .map(str::to_string)
            .collect();
        assert_eq!(
            exported, declared,
            "{id}.so exports (left) what {HEADER} declares (right)"
        );
    }
}

/// Compiles `source` (C99, -Wall -Wextra -Werror -pedantic, syntax only) with the
/// standard headers and `generated_dir` on the include path; returns the compiler's
/// success and messages.
fn compile(source: &str, generated_dir: &Path) -> (bool, String) {
    let dir = tempfile::tempdir().expect("temporary directory");
    let file = dir.path().join("check.c");
    std::fs::write(&file, source).expect("write the translation unit");
    let mut cmd = compiler(&[&workspace_root().join(STANDARD_HEADERS), generated_dir]);
    cmd.args(["-std=c99", "-pedantic", "-fsyntax-only"])
        .arg(&file);
    let out = run(cmd, "the header check");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// One translation unit, the standard's declarations first: each function is then
/// declared twice, and C refuses two declarations of one function with different types.
const BOTH_HEADERS: &str = "#include \"fmi2Functions.h\"\n#include \"castfmu_fmi2.h\"\n";

#[test]
fn header_compiles_with_the_standard_headers() {
    let root = workspace_root();
    let (ok, messages) = compile(BOTH_HEADERS, &root.join(GENERATED_HEADERS));
    assert!(
        ok,
        "{HEADER} with {STANDARD_HEADERS}/fmi2Functions.h:\n{messages}"
    );
    assert!(messages.trim().is_empty(), "warnings: {messages}");
    // Alone too: it includes the standard types it needs.
    let (ok, messages) = compile(
        "#include \"castfmu_fmi2.h\"\n",
        &root.join(GENERATED_HEADERS),
    );
    assert!(ok, "{HEADER} alone:\n{messages}");
}

#[test]
fn a_wrong_signature_does_not_compile() {
    // The check must bite: a scratch copy of the header whose fmi2DoStep takes its step
    // size as float is refused, naming the function.
    let header = committed_header();
    let wrong = header.replace(
        "fmi2Real communicationStepSize",
        "float communicationStepSize",
    );
    assert_ne!(
        wrong, header,
        "the header declares fmi2DoStep's communicationStepSize"
    );
    let scratch = tempfile::tempdir().expect("temporary directory");
    std::fs::write(scratch.path().join("castfmu_fmi2.h"), wrong).expect("write the scratch header");
    let (ok, messages) = compile(BOTH_HEADERS, scratch.path());
    assert!(!ok, "a wrong fmi2DoStep compiled:\n{messages}");
    assert!(
        messages.contains("conflicting types") && messages.contains("fmi2DoStep"),
        "the compiler's complaint names the conflict and the function:\n{messages}"
    );
}

/// The host's target triple (`rustc -vV`).
fn host_triple() -> String {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let mut cmd = std::process::Command::new(rustc);
    cmd.arg("-vV");
    let out = run(cmd, "rustc -vV");
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .expect("rustc -vV names the host")
        .to_string()
}

/// The directory of the fmi-sys package the workspace builds (its bindgen input).
/// Offline and for the host only: a fresh machine has downloaded just the packages
/// its own build needs, not those of other platforms in Cargo.lock.
fn fmi_sys_dir(root: &Path) -> std::path::PathBuf {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = std::process::Command::new(cargo);
    cmd.args(["metadata", "--format-version", "1", "--offline"])
        .args(["--filter-platform", &host_triple()])
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"));
    let out = run(cmd, "cargo metadata");
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).expect("cargo metadata JSON");
    let manifest = meta["packages"]
        .as_array()
        .and_then(|ps| ps.iter().find(|p| p["name"] == "fmi-sys"))
        .and_then(|p| p["manifest_path"].as_str())
        .expect("the workspace depends on fmi-sys");
    Path::new(manifest)
        .parent()
        .expect("a manifest has a directory")
        .to_path_buf()
}

#[test]
fn vendored_standard_headers_are_the_ones_bindgen_checks_against() {
    // The C check and the Rust check (fmus/fmi2/tests/abi.rs, bindgen over fmi-sys)
    // hold the exports against the same standard text.
    let root = workspace_root();
    let theirs = fmi_sys_dir(&root).join("fmi-standard2").join("headers");
    for name in [
        "fmi2Functions.h",
        "fmi2FunctionTypes.h",
        "fmi2TypesPlatform.h",
    ] {
        let ours = std::fs::read(root.join(STANDARD_HEADERS).join(name)).expect("vendored header");
        let bindgen = std::fs::read(theirs.join(name))
            .unwrap_or_else(|e| panic!("{}: {e}", theirs.join(name).display()));
        assert!(
            ours == bindgen,
            "{STANDARD_HEADERS}/{name} differs from {}",
            theirs.display()
        );
    }
}

#[test]
fn declared_function_names_are_read_from_declarations_only() {
    let header = "// doc (x)\nconst char *fmi2GetVersion(void);\nfmi2Status fmi2DoStep(fmi2Component c,\n                      fmi2Real h);\n#endif // (y)\n}  // extern \"C\"\n";
    let names: Vec<_> = declared_functions(header).into_iter().collect();
    assert_eq!(names, ["fmi2DoStep", "fmi2GetVersion"]);
}
