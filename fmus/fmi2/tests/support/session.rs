//! The master session both dlopen tests run against the example library: where the
//! library is, and one load → instantiate → step → free → unload cycle through
//! fmi-sys's loader. Included by `#[path]` from tests that declare `cooling` and
//! `support` at their root.

use std::path::PathBuf;

use castfmu_fmi2::ffi;
use fmi_sys::fmi2::Fmi2Binding;

use crate::{cooling, support};

pub fn library() -> PathBuf {
    // .../target/<profile>/deps/dlopen-<hash> → .../target/<profile>/examples/
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("examples");
    let lib = dir.join("libcooling.so");
    assert!(
        lib.exists(),
        "{} missing: run `cargo test -p castfmu-fmi2` (it builds the examples)",
        lib.display()
    );
    lib
}

/// One master session: load, instantiate, run a few steps with an FMU state round
/// trip, free, unload. Returns the final temperature.
pub fn cycle(lib: &std::path::Path, guid: &std::ffi::CStr) -> f64 {
    let log = support::Capture::new();
    let callbacks = log.callbacks();
    // The binding's callbacks struct is bindgen's; ours has the same layout (abi.rs).
    let callbacks_ptr = &callbacks as *const ffi::fmi2CallbackFunctions
        as *const fmi_sys::fmi2::fmi2CallbackFunctions;
    let b = unsafe { Fmi2Binding::new(lib) }.unwrap();
    let t;
    unsafe {
        let c = (b.fmi2Instantiate.as_ref().unwrap())(
            c"cycle".as_ptr(),
            ffi::fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks_ptr,
            0,
            1,
        );
        assert!(!c.is_null(), "{:#?}", log.records());
        assert_eq!(
            (b.fmi2SetupExperiment.as_ref().unwrap())(c, 0, 0.0, 0.0, 0, 0.0),
            ffi::fmi2OK
        );
        assert_eq!(
            (b.fmi2EnterInitializationMode.as_ref().unwrap())(c),
            ffi::fmi2OK
        );
        assert_eq!(
            (b.fmi2ExitInitializationMode.as_ref().unwrap())(c),
            ffi::fmi2OK
        );
        let mut s = std::ptr::null_mut();
        assert_eq!(
            (b.fmi2GetFMUstate.as_ref().unwrap())(c, &mut s),
            ffi::fmi2OK
        );
        let mut size = 0;
        assert_eq!(
            (b.fmi2SerializedFMUstateSize.as_ref().unwrap())(c, s, &mut size),
            ffi::fmi2OK
        );
        for i in 0..5 {
            assert_eq!(
                (b.fmi2DoStep.as_ref().unwrap())(c, i as f64, 1.0, 1),
                ffi::fmi2OK
            );
        }
        assert_eq!(
            (b.fmi2FreeFMUstate.as_ref().unwrap())(c, &mut s),
            ffi::fmi2OK
        );
        let vr = cooling::vr::T;
        let mut v = 0.0;
        assert_eq!(
            (b.fmi2GetReal.as_ref().unwrap())(c, &vr, 1, &mut v),
            ffi::fmi2OK
        );
        t = v;
        assert_eq!((b.fmi2Terminate.as_ref().unwrap())(c), ffi::fmi2OK);
        (b.fmi2FreeInstance.as_ref().unwrap())(c);
    }
    drop(b);
    t
}
