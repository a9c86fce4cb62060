//! Logging through a real variadic C callback: always format "%s", categories
//! filtered by fmi2SetDebugLogging, status messages always.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;
mod support;

use std::ptr;

use castfmu_fmi2::ffi::*;
use cooling::vr;
use support::Fmu;

fn set_debug_logging(f: &Fmu, on: bool, categories: &[&std::ffi::CStr]) -> fmi2Status {
    let ptrs: Vec<fmi2String> = categories.iter().map(|c| c.as_ptr()).collect();
    unsafe {
        cooling::fmi2SetDebugLogging(
            f.c,
            on as fmi2Boolean,
            ptrs.len(),
            if ptrs.is_empty() {
                ptr::null()
            } else {
                ptrs.as_ptr()
            },
        )
    }
}

#[test]
fn every_message_is_passed_with_the_format_percent_s() {
    let f = Fmu::new("fmt");
    // A value with printf directives in the name of a label: if it were used as the
    // format, vsnprintf would read random memory or print something else.
    let label = c"%s %n %d 100%";
    let vr_label = vr::LABEL;
    assert_eq!(
        unsafe { cooling::fmi2SetString(f.c, &vr_label, 1, &label.as_ptr()) },
        fmi2OK
    );
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.set_integer(vr::FAULT, 1), fmi2OK);
    assert_eq!(f.do_step(0.0, 1.0), fmi2Fatal);
    let r = f.log.find("injected fault in %s %n %d 100% at t = 0");
    assert_eq!(r.format, "%s");
    assert_eq!(r.instance, "fmt");
    let records = f.log.records();
    assert!(!records.is_empty());
    assert!(records.iter().all(|r| r.format == "%s"));
}

#[test]
fn events_only_with_logging_on() {
    let quiet = Fmu::try_new("quiet", &support::guid(), false).ok().unwrap();
    assert_eq!(quiet.setup(0.0, None), fmi2OK);
    assert_eq!(quiet.enter(), fmi2OK);
    assert!(quiet.log.records().is_empty(), "{:#?}", quiet.log.records());
    // ... but an error is logged anyway.
    assert_eq!(quiet.do_step(0.0, 1.0), fmi2Error);
    assert_eq!(quiet.log.records().len(), 1);
    assert_eq!(quiet.log.records()[0].category, "logStatusError");

    let loud = Fmu::new("loud");
    assert_eq!(loud.setup(0.0, None), fmi2OK);
    assert_eq!(loud.enter(), fmi2OK);
    let r = loud
        .log
        .find("fmi2EnterInitializationMode: initialization mode");
    assert_eq!((r.status, r.category.as_str()), (fmi2OK, "logEvents"));
}

#[test]
fn categories_filter_debug_messages() {
    let f = Fmu::new("cats");
    assert_eq!(
        unsafe { cooling::fmi2SetBoolean(f.c, &vr::LOG_SUBSTEPS, 1, &fmi2True) },
        fmi2OK
    );
    assert_eq!(set_debug_logging(&f, true, &[c"logSolver"]), fmi2OK);
    f.log.clear(); // the instantiation event, logged before the switch
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.do_step(0.0, 2.0), fmi2OK);
    let records = f.log.records();
    assert!(
        records.iter().all(|r| r.category == "logSolver"),
        "{records:#?}"
    );
    let r = f.log.find("fmi2DoStep: 4 sub-steps of 0.5 s from t = 0 s");
    assert_eq!(r.status, fmi2OK);

    f.log.clear();
    assert_eq!(set_debug_logging(&f, false, &[c"logSolver"]), fmi2OK);
    assert_eq!(f.do_step(2.0, 2.0), fmi2OK);
    assert!(f.log.records().is_empty());

    // An undeclared category is refused with the declared ones listed.
    assert_eq!(set_debug_logging(&f, true, &[c"logNonsense"]), fmi2Error);
    let r = f
        .log
        .find("fmi2SetDebugLogging: unknown log category \"logNonsense\" (declared: logEvents,");
    assert!(r.message.contains("logSolver"));
}

#[test]
fn errors_can_be_switched_off_explicitly() {
    let f = Fmu::new("noerrors");
    assert_eq!(set_debug_logging(&f, false, &[c"logStatusError"]), fmi2OK);
    f.log.clear(); // the instantiation event
    assert_eq!(f.do_step(0.0, 1.0), fmi2Error);
    assert!(f.log.records().is_empty());
}

#[test]
fn model_warnings_make_the_status_a_warning() {
    let f = Fmu::new("warn");
    assert_eq!(f.set_real(vr::H, 0.0), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2Warning);
    let r = f
        .log
        .find("fmi2ExitInitializationMode: surface.h = 0 W/(m2.K): the body never cools");
    assert_eq!((r.status, r.category.as_str()), (fmi2Warning, "logSolver"));
    // fmi2Warning leaves the instance usable.
    assert_eq!(f.do_step(0.0, 1.0), fmi2OK);
}
