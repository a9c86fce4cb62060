//! The packed FMU: zip layout, a current modelDescription.xml, every fmi2 function
//! exported, and a shared library that loads with glibc 2.28 (FMI 2.0 §2.3), so that
//! the FMUs run on older Linux than the build machine's.

use std::collections::BTreeSet;
use std::io::Read;

use castfmu::pack::{fmus, GLIBC_FLOOR};
use castfmu_tests::ensure_fmu;
use goblin::elf::sym::{STB_GLOBAL, STB_WEAK, STT_FUNC};
use goblin::elf::Elf;

/// Every function of the FMI 2.0 common and co-simulation interfaces
/// (fmi2Functions.h); masters look all of them up when loading.
const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Libraries an FMU may need: glibc's own and the unwinder every glibc system has.
const ALLOWED_NEEDED: [&str; 7] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "librt.so.1",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
];

fn read_entry(archive: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut entry = archive
        .by_name(name)
        .unwrap_or_else(|e| panic!("FMU has no `{name}`: {e}"));
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).expect("readable zip entry");
    bytes
}

fn open(id: &str) -> zip::ZipArchive<std::fs::File> {
    let path = ensure_fmu(id);
    let file = std::fs::File::open(&path).expect("FMU file opens");
    zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{} is not a zip: {e}", path.display()))
}

/// `GLIBC_2.28` → (2, 28); `GLIBC_2.2.5` → (2, 2); other names → None.
fn glibc_version(name: &str) -> Option<(u32, u32)> {
    let rest = name.strip_prefix("GLIBC_")?;
    let mut parts = rest.split('.');
    let major = parts.next()?.parse().ok()?;
    let minor = parts.next()?.parse().ok()?;
    Some((major, minor))
}

#[test]
fn glibc_version_parsing() {
    assert_eq!(glibc_version("GLIBC_2.2.5"), Some((2, 2)));
    assert_eq!(glibc_version("GLIBC_2.34"), Some((2, 34)));
    assert_eq!(glibc_version("GLIBC_PRIVATE"), None);
    assert_eq!(glibc_version("GCC_3.0"), None);
    assert!((2, 9) < (2, 28), "tuple order is numeric, not lexical");
}

#[test]
fn zip_layout_is_fmi2() {
    for spec in fmus() {
        let id = spec.model_identifier;
        let mut archive = open(id);
        let names: BTreeSet<String> = archive
            .file_names()
            .map(|n| n.expect("zip entry names are UTF-8").into_owned())
            .filter(|n| !n.ends_with('/'))
            .collect();
        let expected: BTreeSet<String> = [
            "modelDescription.xml".to_string(),
            format!("binaries/linux64/{id}.so"),
            "documentation/index.html".to_string(),
        ]
        .into();
        assert_eq!(names, expected, "{id}.fmu layout");
        let xml = String::from_utf8(read_entry(&mut archive, "modelDescription.xml")).unwrap();
        assert!(
            xml.contains(&format!("modelIdentifier=\"{id}\"")),
            "modelIdentifier of {id}.fmu"
        );
        assert_eq!(
            xml,
            spec.model_description(),
            "{id}.fmu holds an old modelDescription.xml: run `cargo run --release -p castfmu -- pack`"
        );
        let doc = String::from_utf8(read_entry(&mut archive, "documentation/index.html")).unwrap();
        assert!(doc.contains("<html"), "documentation/index.html is HTML");
    }
}

#[test]
fn library_exports_every_fmi2_function_and_needs_glibc_2_28_at_most() {
    for spec in fmus() {
        let id = spec.model_identifier;
        let so = read_entry(&mut open(id), &format!("binaries/linux64/{id}.so"));
        let elf = Elf::parse(&so).expect("the FMU library is an ELF file");
        assert!(
            elf.is_64 && elf.is_lib,
            "{id}.so is a 64-bit shared library"
        );

        let exported: BTreeSet<&str> = elf
            .dynsyms
            .iter()
            .filter(|s| {
                s.st_type() == STT_FUNC
                    && (s.st_bind() == STB_GLOBAL || s.st_bind() == STB_WEAK)
                    && s.st_shndx != 0 // defined here, not imported
            })
            .filter_map(|s| elf.dynstrtab.get_at(s.st_name))
            .collect();
        let missing: Vec<_> = FMI2_FUNCTIONS
            .iter()
            .filter(|f| !exported.contains(**f))
            .collect();
        assert!(missing.is_empty(), "{id}.so does not export {missing:?}");

        let unexpected: Vec<_> = elf
            .libraries
            .iter()
            .filter(|l| !ALLOWED_NEEDED.contains(l))
            .collect();
        assert!(unexpected.is_empty(), "{id}.so needs {unexpected:?}");

        let verneed = elf
            .verneed
            .as_ref()
            .expect("a library linked against glibc has version needs");
        let mut versions = Vec::new();
        for need in verneed.iter() {
            for aux in need.iter() {
                if let Some(name) = elf.dynstrtab.get_at(aux.vna_name) {
                    if let Some(v) = glibc_version(name) {
                        versions.push((v, name.to_string()));
                    }
                }
            }
        }
        let (highest, name) = versions
            .iter()
            .max()
            .expect("at least one GLIBC_ version is needed")
            .clone();
        assert!(
            highest <= GLIBC_FLOOR,
            "{id}.so needs {name}, newer than glibc {}.{}: it was not linked with cargo-zigbuild's \
             x86_64-unknown-linux-gnu.2.28 target",
            GLIBC_FLOOR.0,
            GLIBC_FLOOR.1
        );
        eprintln!("{id}.so: highest glibc symbol version needed is {name}");
    }
}
