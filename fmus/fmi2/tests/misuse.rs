//! The misuse suite: every wrong call gets the standard's status and a log line naming
//! the function and the reason, and the process goes on. Plus the normal life cycle
//! against the analytic solution of the fixture.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;
mod support;

use castfmu_fmi2::ffi::*;
use castfmu_fmi2::Fmi2Model;
use cooling::{vr, Cooling};
use support::Fmu;

#[test]
fn normal_run_matches_the_analytic_solution() {
    let f = Fmu::initialized("normal");
    let m = Cooling::instantiate();
    let tau = m.tau(); // 0.5·900/(25·0.01) = 1800 s
    assert_eq!(f.real(vr::TAU), tau);
    let temps = f.run(0.0, 10.0, 30);
    for (i, t) in temps.iter().enumerate() {
        let exact = Cooling::analytic(600.0, 300.0, tau, (i + 1) as f64 * 10.0);
        // Exact exponential per sub-step: only rounding, ~600 sub-steps of 1 ulp each.
        assert!((t - exact).abs() < 1e-9, "{t} vs {exact}");
    }
    // Energy: Q = m c (T0 − T).
    let q = f.real(vr::Q);
    assert!((q - 0.5 * 900.0 * (600.0 - temps[29])).abs() < 1e-6 * q);
    assert_eq!(f.terminate(), fmi2OK);
    // After terminate, getters still answer.
    assert_eq!(f.get_real(vr::T).0, fmi2OK);
}

#[test]
fn variable_step_sizes_are_accepted() {
    let f = Fmu::initialized("variable");
    let mut t = 0.0;
    for h in [0.1, 2.5, 0.001, 7.0, 1e-6, 30.0] {
        assert_eq!(f.do_step(t, h), fmi2OK);
        t += h;
    }
    let exact = Cooling::analytic(600.0, 300.0, Cooling::instantiate().tau(), t);
    assert!((f.real(vr::T) - exact).abs() < 1e-9);
}

#[test]
fn do_step_before_initialization() {
    let f = Fmu::new("early");
    assert_eq!(f.do_step(0.0, 1.0), fmi2Error);
    let r = f
        .log
        .find("fmi2DoStep: illegal call sequence in state Instantiated");
    assert_eq!(r.status, fmi2Error);
    assert_eq!(r.category, "logStatusError");
    assert!(
        r.message.contains("(allowed: StepComplete)"),
        "{}",
        r.message
    );
    // The instance is in Error now: only what the standard allows after fmi2Error.
    assert_eq!(f.enter(), fmi2Error);
    assert!(f
        .log
        .has("fmi2EnterInitializationMode: illegal call sequence in state Error"));
}

#[test]
fn unknown_value_reference_and_wrong_type() {
    let f = Fmu::initialized("unknown");
    let (s, _) = f.get_real(999);
    assert_eq!(s, fmi2Error);
    assert!(f.log.has("fmi2GetReal: unknown value reference 999"));

    let f = Fmu::initialized("wrongtype");
    let (s, _) = f.get_real(vr::MAX_SUBSTEPS);
    assert_eq!(s, fmi2Error);
    assert!(f.log.has("`solver.maxSubsteps` (vr 9) is not of type Real"));
}

#[test]
fn nan_infinite_and_out_of_range_parameters() {
    for (value, needle) in [
        (
            f64::NAN,
            "`surface.h` = NaN refused: not a finite number (allowed: [0.0, +inf] W/(m2.K))",
        ),
        (f64::INFINITY, "`surface.h` = inf refused"),
        (
            -1.0,
            "`surface.h` = -1.0 refused: outside the allowed range [0.0, +inf] W/(m2.K)",
        ),
    ] {
        let f = Fmu::new("nan");
        assert_eq!(f.set_real(vr::H, value), fmi2Error);
        let r = f.log.find(needle);
        assert!(r.message.starts_with("fmi2SetReal: "), "{}", r.message);
        assert_eq!(r.status, fmi2Error);
    }
    // The model's own validation (VariableError::Invalid) reaches the log with the name.
    let f = Fmu::new("label");
    let empty = c"";
    let vr_label = vr::LABEL;
    let s = unsafe { cooling::fmi2SetString(f.c, &vr_label, 1, &empty.as_ptr()) };
    assert_eq!(s, fmi2Error);
    assert!(f
        .log
        .has("fmi2SetString: `body.label` (vr 11): the label may not be empty"));
}

#[test]
fn causality_and_variability_rules_of_setters() {
    // A fixed parameter in step mode.
    let f = Fmu::initialized("fixed");
    assert_eq!(f.set_real(vr::AREA, 0.02), fmi2Error);
    assert!(f.log.has("`surface.A` (causality parameter, variability fixed, initial exact) may not be set in step mode"));
    // A tunable parameter and an input in step mode are fine.
    let f = Fmu::initialized("tunable");
    assert_eq!(f.set_real(vr::H, 50.0), fmi2OK);
    assert_eq!(f.set_real(vr::T_AMB, 280.0), fmi2OK);
    assert_eq!(f.set_integer(vr::FAULT, 0), fmi2OK);
    // An output, ever.
    for phase in 0..3 {
        let f = Fmu::new("output");
        assert_eq!(f.setup(0.0, None), fmi2OK);
        if phase >= 1 {
            assert_eq!(f.enter(), fmi2OK);
        }
        if phase >= 2 {
            assert_eq!(f.exit(), fmi2OK);
        }
        assert_eq!(f.set_real(vr::T, 1.0), fmi2Error);
        assert!(
            f.log.has("`body.T` (causality output"),
            "{:#?}",
            f.log.records()
        );
    }
    // A constant and a calculated parameter, even before initialization.
    let f = Fmu::new("constant");
    assert_eq!(f.set_real(vr::SIGMA, 1.0), fmi2Error);
    assert!(f.log.has("`sigma` (causality local, variability constant, initial exact) is a constant and can never be set"));
    let f = Fmu::new("calculated");
    assert_eq!(f.set_real(vr::TAU, 1.0), fmi2Error);
    assert!(f.log.has("`body.tau`"));
}

#[test]
fn negative_zero_and_non_finite_steps() {
    for h in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let f = Fmu::initialized("negative");
        assert_eq!(f.do_step(0.0, h), fmi2Error);
        assert!(f.log.has("fmi2DoStep: communicationStepSize = "), "{h}");
        assert!(f.log.has("refused: must be finite and > 0 (s)"));
    }
}

#[test]
fn wrong_communication_point() {
    let f = Fmu::initialized("point");
    assert_eq!(f.do_step(0.0, 1.0), fmi2OK);
    // Rounding of t += h is accepted (documented tolerance 1e-12·max(1,|t|)) ...
    assert_eq!(f.do_step(1.0 + 4e-16, 1.0), fmi2OK);
    // ... a skip or a rewind is not.
    assert_eq!(f.do_step(5.0, 1.0), fmi2Error);
    assert!(f
        .log
        .has("fmi2DoStep: currentCommunicationPoint = 5.0 s refused: this instance is at t = 2.0"));
}

#[test]
fn stop_time_is_respected() {
    let f = Fmu::new("stop");
    assert_eq!(f.setup(0.0, Some(10.0)), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.do_step(0.0, 10.0), fmi2OK);
    let f = Fmu::new("stop2");
    assert_eq!(f.setup(0.0, Some(10.0)), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.do_step(0.0, 11.0), fmi2Error);
    assert!(f.log.has("beyond stopTime = 10.0 s"));
    let f = Fmu::new("stop3");
    assert_eq!(f.setup(5.0, Some(1.0)), fmi2Error);
    assert!(f.log.has("fmi2SetupExperiment: stopTime = 1.0 refused"));
}

#[test]
fn terminate_twice() {
    let f = Fmu::initialized("twice");
    assert_eq!(f.terminate(), fmi2OK);
    assert_eq!(f.terminate(), fmi2Error);
    assert!(f
        .log
        .has("fmi2Terminate: illegal call sequence in state Terminated"));
}

#[test]
fn calls_after_an_error() {
    let f = Fmu::initialized("after");
    assert_eq!(f.do_step(0.0, -1.0), fmi2Error);
    // Refused after fmi2Error: stepping, setting, terminating, status queries.
    assert_eq!(f.do_step(0.0, 1.0), fmi2Error);
    assert!(f
        .log
        .has("fmi2DoStep: illegal call sequence in state Error"));
    assert_eq!(f.set_real(vr::H, 10.0), fmi2Error);
    assert_eq!(f.terminate(), fmi2Error);
    let mut b = 0;
    assert_eq!(
        unsafe { cooling::fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b) },
        fmi2Error
    );
    // Allowed: getters for debugging, debug logging, reset.
    assert_eq!(f.get_real(vr::T).0, fmi2OK);
    assert_eq!(
        unsafe { cooling::fmi2SetDebugLogging(f.c, fmi2True, 0, std::ptr::null()) },
        fmi2OK
    );
    assert_eq!(f.reset(), fmi2OK);
    // And after the reset a full run works again.
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.do_step(0.0, 1.0), fmi2OK);
}

#[test]
fn reset_restores_start_values() {
    let f = Fmu::new("reset");
    assert_eq!(f.set_real(vr::T0, 900.0), fmi2OK);
    assert_eq!(f.set_real(vr::H, 100.0), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    f.run(0.0, 5.0, 4);
    assert_eq!(f.reset(), fmi2OK);
    assert!(f.log.has("fmi2Reset: start values restored"));
    // Back in Instantiated: stepping is illegal, initialization is legal.
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let start = Cooling::instantiate();
    assert_eq!(f.real(vr::T0), start.t0);
    assert_eq!(f.real(vr::H), start.h);
    assert_eq!(f.real(vr::T), start.t0);
    assert_eq!(f.exit(), fmi2OK);
    // The continuation equals a fresh instance's, bit for bit.
    let fresh = Fmu::initialized("fresh");
    let a = f.run(0.0, 5.0, 4);
    let b = fresh.run(0.0, 5.0, 4);
    assert_eq!(
        a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

#[test]
fn panic_becomes_fatal_with_the_message_logged() {
    let f = Fmu::initialized("panic");
    assert_eq!(f.set_integer(vr::FAULT, 1), fmi2OK);
    assert_eq!(f.do_step(0.0, 1.0), fmi2Fatal);
    let r = f
        .log
        .find("fmi2DoStep: internal error (panic): injected fault in block at t = 0");
    assert_eq!(r.status, fmi2Fatal);
    assert_eq!(r.category, "logStatusFatal");
    // Fatal: nothing but freeing (done by Drop, which must not crash).
    assert_eq!(f.get_real(vr::T).0, fmi2Error);
    assert_eq!(f.reset(), fmi2Error);
    assert!(f.log.has("fmi2Reset: illegal call sequence in state Fatal"));
}

#[test]
fn model_failure_is_an_error() {
    let f = Fmu::initialized("fail");
    assert_eq!(f.set_integer(vr::FAULT, 2), fmi2OK);
    assert_eq!(f.do_step(0.0, 1.0), fmi2Error);
    assert!(f
        .log
        .has("fmi2DoStep: step from 0.0 s to 1.0 s failed: injected failure"));
}

#[test]
fn discard_reports_the_last_successful_time() {
    let f = Fmu::new("discard");
    // 4 sub-steps of at most 0.5 s: a step of 10 s cannot be completed.
    assert_eq!(f.set_integer(vr::MAX_SUBSTEPS, 4), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.do_step(0.0, 1.0), fmi2OK);
    assert_eq!(f.do_step(1.0, 10.0), fmi2Discard);
    let r = f
        .log
        .find("fmi2DoStep: step from 1.0 s to 11.0 s discarded at 3.0 s");
    assert_eq!(r.status, fmi2Discard);
    assert_eq!(r.category, "logStatusDiscard");
    assert!(r.message.contains("solver.maxSubsteps = 4"));
    let mut t = f64::NAN;
    assert_eq!(
        unsafe { cooling::fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, &mut t) },
        fmi2OK
    );
    assert_eq!(t, 3.0);
    let mut b = 7;
    assert_eq!(
        unsafe { cooling::fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b) },
        fmi2OK
    );
    assert_eq!(b, fmi2False);
    let mut s = 99;
    assert_eq!(
        unsafe { cooling::fmi2GetStatus(f.c, fmi2DoStepStatus, &mut s) },
        fmi2OK
    );
    assert_eq!(s, fmi2Discard);
    // The state is consistent at the reached time.
    let exact = Cooling::analytic(600.0, 300.0, Cooling::instantiate().tau(), 3.0);
    assert!((f.real(vr::T) - exact).abs() < 1e-9);
    // StepFailed: no further step, but terminate is allowed.
    assert_eq!(f.do_step(3.0, 1.0), fmi2Error);
    assert!(f
        .log
        .has("fmi2DoStep: illegal call sequence in state StepFailed"));
}

#[test]
fn unsupported_functions_refuse_with_a_reason() {
    let f = Fmu::initialized("unsupported");
    let vr0 = 0u32;
    let mut x = 0.0;
    let s = unsafe { cooling::fmi2GetDirectionalDerivative(f.c, &vr0, 1, &vr0, 1, &1.0, &mut x) };
    assert_eq!(s, fmi2Error);
    assert!(f.log.has("providesDirectionalDerivative"));
    let f = Fmu::initialized("unsupported2");
    let s = unsafe { cooling::fmi2SetRealInputDerivatives(f.c, &vr0, 1, &1, &1.0) };
    assert_eq!(s, fmi2Error);
    assert!(f.log.has("canInterpolateInputs"));
    let f = Fmu::initialized("unsupported3");
    assert_eq!(unsafe { cooling::fmi2CancelStep(f.c) }, fmi2Error);
    assert!(f
        .log
        .has("fmi2CancelStep: illegal call sequence in state StepComplete"));
    let f = Fmu::initialized("unsupported4");
    let mut p: fmi2String = std::ptr::null();
    assert_eq!(
        unsafe { cooling::fmi2GetStringStatus(f.c, fmi2PendingStatus, &mut p) },
        fmi2Discard
    );
    assert!(f
        .log
        .has("fmi2GetStringStatus: fmi2PendingStatus (1) is not available"));
    // fmi2Discard of a status query leaves the instance usable.
    assert_eq!(f.do_step(0.0, 1.0), fmi2OK);
}

#[test]
fn null_pointers_are_refused_without_a_crash() {
    unsafe {
        let null = std::ptr::null_mut();
        assert_eq!(cooling::fmi2DoStep(null, 0.0, 1.0, fmi2True), fmi2Error);
        assert_eq!(cooling::fmi2Terminate(null), fmi2Error);
        assert_eq!(
            cooling::fmi2GetReal(null, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Error
        );
        cooling::fmi2FreeInstance(null);
        let f = Fmu::initialized("nulls");
        assert_eq!(
            cooling::fmi2GetReal(f.c, std::ptr::null(), 1, std::ptr::null_mut()),
            fmi2Error
        );
        assert!(f
            .log
            .has("fmi2GetReal: argument vr is NULL (with 1 elements)"));
        // nvr = 0 with NULL arrays is a legal no-op.
        let g = Fmu::initialized("nulls2");
        assert_eq!(
            cooling::fmi2GetReal(g.c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(
            cooling::fmi2GetFMUstate(g.c, std::ptr::null_mut()),
            fmi2Error
        );
        assert!(g.log.has("fmi2GetFMUstate: argument FMUstate is NULL"));
        // An FMU state pointer is not a component.
        let h = Fmu::initialized("nulls3");
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(cooling::fmi2GetFMUstate(h.c, &mut s), fmi2OK);
        assert_eq!(cooling::fmi2DoStep(s, 0.0, 1.0, fmi2True), fmi2Error);
        assert_eq!(cooling::fmi2SetFMUstate(h.c, h.c), fmi2Error);
        assert!(h.log.has("not a live FMU state of this FMU"));
        // h is in Error now, where freeing an FMU state is still allowed.
        assert_eq!(cooling::fmi2FreeFMUstate(h.c, &mut s), fmi2OK);
        assert!(s.is_null());
        assert_eq!(cooling::fmi2FreeFMUstate(h.c, &mut s), fmi2OK); // NULL: no-op
        assert_eq!(cooling::fmi2Reset(h.c), fmi2OK);
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_name() {
    let bad = c"{00000000-0000-0000-0000-000000000000}";
    let log = Fmu::try_new("guid", bad, false).err().expect("refused");
    let r = log.find("fmi2Instantiate: fmuGUID {00000000-0000-0000-0000-000000000000} refused");
    assert!(r.message.contains("different builds"));
    assert_eq!(r.status, fmi2Error);
    unsafe {
        let log = support::Capture::new();
        let cb = log.callbacks();
        let g = support::guid();
        let c = cooling::fmi2Instantiate(
            c"me".as_ptr(),
            fmi2ModelExchange,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.has("co-simulation only"));
        let c = cooling::fmi2Instantiate(
            std::ptr::null(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.has("instanceName is NULL"));
        // No callbacks at all: works, logs nothing.
        let c = cooling::fmi2Instantiate(
            c"quiet".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            1,
        );
        assert!(!c.is_null());
        assert_eq!(cooling::fmi2DoStep(c, 0.0, 1.0, 0), fmi2Error);
        cooling::fmi2FreeInstance(c);
    }
}

#[test]
fn strings_booleans_and_integers() {
    let f = Fmu::new("types");
    let vr_label = vr::LABEL;
    let vr_bool = vr::LOG_SUBSTEPS;
    unsafe {
        let value = c"a 100% \"odd\" label";
        assert_eq!(
            cooling::fmi2SetString(f.c, &vr_label, 1, &value.as_ptr()),
            fmi2OK
        );
        assert_eq!(cooling::fmi2SetBoolean(f.c, &vr_bool, 1, &fmi2True), fmi2OK);
        assert_eq!(f.setup(0.0, None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        let mut p: fmi2String = std::ptr::null();
        assert_eq!(cooling::fmi2GetString(f.c, &vr_label, 1, &mut p), fmi2OK);
        assert_eq!(std::ffi::CStr::from_ptr(p), value);
        let mut b = 0;
        assert_eq!(cooling::fmi2GetBoolean(f.c, &vr_bool, 1, &mut b), fmi2OK);
        assert_eq!(b, fmi2True);
        let mut i = 0;
        let vr_max = vr::MAX_SUBSTEPS;
        assert_eq!(cooling::fmi2GetInteger(f.c, &vr_max, 1, &mut i), fmi2OK);
        assert_eq!(i, 1000);
        assert_eq!(f.set_integer(vr::MAX_SUBSTEPS, 0), fmi2Error);
        assert!(f
            .log
            .has("`solver.maxSubsteps` = 0 refused: outside the allowed range [1, 1000000]"));
    }
}
