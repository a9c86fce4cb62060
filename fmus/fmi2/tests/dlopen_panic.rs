//! A panic inside the dynamically loaded library, then unloading and reloading it (a
//! process of its own: after a panic the library stays mapped until the thread ends,
//! which would disturb the unload checks of tests/dlopen.rs).

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;
#[path = "support/session.rs"]
mod session;
mod support;

use castfmu_fmi2::ffi;
use fmi_sys::fmi2::Fmi2Binding;

/// A session whose step panics inside the library: fmi2Fatal, and the library can
/// be freed, unloaded and loaded again. (After a caught panic std's panic hook has
/// registered a thread-local destructor, so glibc keeps the library mapped until the
/// thread ends; dlopen then hands back the same mapping. Nothing crashes.)
fn panicking_cycle(lib: &std::path::Path, guid: &std::ffi::CStr) {
    let log = support::Capture::new();
    let callbacks = log.callbacks();
    let callbacks_ptr = &callbacks as *const ffi::fmi2CallbackFunctions
        as *const fmi_sys::fmi2::fmi2CallbackFunctions;
    let b = unsafe { Fmi2Binding::new(lib) }.unwrap();
    unsafe {
        let c = (b.fmi2Instantiate.as_ref().unwrap())(
            c"panics".as_ptr(),
            ffi::fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks_ptr,
            0,
            0,
        );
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
        let vr = cooling::vr::FAULT;
        assert_eq!(
            (b.fmi2SetInteger.as_ref().unwrap())(c, &vr, 1, &1),
            ffi::fmi2OK
        );
        assert_eq!(
            (b.fmi2DoStep.as_ref().unwrap())(c, 0.0, 1.0, 1),
            ffi::fmi2Fatal
        );
        (b.fmi2FreeInstance.as_ref().unwrap())(c);
    }
    drop(b);
    assert!(log.has("fmi2DoStep: internal error (panic): injected fault"));
}

#[test]
fn the_library_survives_panics_and_reloads() {
    let lib = session::library();
    let guid = support::guid();
    let normal = session::cycle(&lib, &guid);
    for _ in 0..3 {
        panicking_cycle(&lib, &guid);
        assert_eq!(session::cycle(&lib, &guid).to_bits(), normal.to_bits());
    }
}
