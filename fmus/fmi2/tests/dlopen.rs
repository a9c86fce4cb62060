//! The example FMU as a real shared library (target/<profile>/examples/libcooling.so,
//! built by `cargo test` with the examples): every fmi2 function a master looks up is
//! exported, and 200 load/instantiate/step/free/unload cycles neither leak memory nor
//! leave the library mapped (fmpy unloads it in fmi2FreeInstance).

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;
#[path = "support/session.rs"]
mod session;
mod support;

use fmi_sys::fmi2::Fmi2Binding;

/// The tests of this file load the same library; the unload checks need them one at a
/// time.
static LIBRARY_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn mapped(lib: &std::path::Path) -> bool {
    std::fs::read_to_string("/proc/self/maps")
        .unwrap()
        .contains(lib.file_name().unwrap().to_str().unwrap())
}

fn rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap()
}

#[test]
fn every_common_and_co_simulation_function_is_exported() {
    let _one_at_a_time = LIBRARY_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let lib = session::library();
    let b = unsafe { Fmi2Binding::new(&lib) }.unwrap();
    let missing: Vec<&str> = [
        ("fmi2GetTypesPlatform", b.fmi2GetTypesPlatform.is_ok()),
        ("fmi2GetVersion", b.fmi2GetVersion.is_ok()),
        ("fmi2SetDebugLogging", b.fmi2SetDebugLogging.is_ok()),
        ("fmi2Instantiate", b.fmi2Instantiate.is_ok()),
        ("fmi2FreeInstance", b.fmi2FreeInstance.is_ok()),
        ("fmi2SetupExperiment", b.fmi2SetupExperiment.is_ok()),
        (
            "fmi2EnterInitializationMode",
            b.fmi2EnterInitializationMode.is_ok(),
        ),
        (
            "fmi2ExitInitializationMode",
            b.fmi2ExitInitializationMode.is_ok(),
        ),
        ("fmi2Terminate", b.fmi2Terminate.is_ok()),
        ("fmi2Reset", b.fmi2Reset.is_ok()),
        ("fmi2GetReal", b.fmi2GetReal.is_ok()),
        ("fmi2GetInteger", b.fmi2GetInteger.is_ok()),
        ("fmi2GetBoolean", b.fmi2GetBoolean.is_ok()),
        ("fmi2GetString", b.fmi2GetString.is_ok()),
        ("fmi2SetReal", b.fmi2SetReal.is_ok()),
        ("fmi2SetInteger", b.fmi2SetInteger.is_ok()),
        ("fmi2SetBoolean", b.fmi2SetBoolean.is_ok()),
        ("fmi2SetString", b.fmi2SetString.is_ok()),
        ("fmi2GetFMUstate", b.fmi2GetFMUstate.is_ok()),
        ("fmi2SetFMUstate", b.fmi2SetFMUstate.is_ok()),
        ("fmi2FreeFMUstate", b.fmi2FreeFMUstate.is_ok()),
        (
            "fmi2SerializedFMUstateSize",
            b.fmi2SerializedFMUstateSize.is_ok(),
        ),
        ("fmi2SerializeFMUstate", b.fmi2SerializeFMUstate.is_ok()),
        ("fmi2DeSerializeFMUstate", b.fmi2DeSerializeFMUstate.is_ok()),
        (
            "fmi2GetDirectionalDerivative",
            b.fmi2GetDirectionalDerivative.is_ok(),
        ),
        (
            "fmi2SetRealInputDerivatives",
            b.fmi2SetRealInputDerivatives.is_ok(),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            b.fmi2GetRealOutputDerivatives.is_ok(),
        ),
        ("fmi2DoStep", b.fmi2DoStep.is_ok()),
        ("fmi2CancelStep", b.fmi2CancelStep.is_ok()),
        ("fmi2GetStatus", b.fmi2GetStatus.is_ok()),
        ("fmi2GetRealStatus", b.fmi2GetRealStatus.is_ok()),
        ("fmi2GetIntegerStatus", b.fmi2GetIntegerStatus.is_ok()),
        ("fmi2GetBooleanStatus", b.fmi2GetBooleanStatus.is_ok()),
        ("fmi2GetStringStatus", b.fmi2GetStringStatus.is_ok()),
    ]
    .into_iter()
    .filter(|(_, ok)| !ok)
    .map(|(n, _)| n)
    .collect();
    assert!(missing.is_empty(), "not exported: {missing:?}");
}

#[test]
fn load_instantiate_free_unload_cycles_without_growth() {
    let _one_at_a_time = LIBRARY_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let lib = session::library();
    let guid = support::guid();
    let first = session::cycle(&lib, &guid);
    assert!(!mapped(&lib), "the library stays mapped after dlclose");
    for _ in 0..20 {
        assert_eq!(session::cycle(&lib, &guid).to_bits(), first.to_bits());
    }
    let before = rss_kib();
    for _ in 0..200 {
        assert_eq!(session::cycle(&lib, &guid).to_bits(), first.to_bits());
    }
    let after = rss_kib();
    assert!(!mapped(&lib));
    // Allocator noise is well below 2 MiB; a leaked instance or mapping per cycle is not
    // (an instance with its index is ~10 KiB, a mapping of the library ~4 MiB).
    assert!(
        after <= before + 2048,
        "RSS grew from {before} KiB to {after} KiB over 200 cycles"
    );
}
