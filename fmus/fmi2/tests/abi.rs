//! The exported functions against the official fmi2Functions.h, as bindgen (fmi-sys)
//! reads it: each `const` below coerces an exported function to the header's
//! function-pointer type, so any signature mismatch fails to compile.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;

use std::mem::{align_of, offset_of, size_of};

use castfmu_fmi2::ffi;
use fmi_sys::fmi2 as sys;

const _: sys::fmi2GetTypesPlatformTYPE = Some(cooling::fmi2GetTypesPlatform);
const _: sys::fmi2GetVersionTYPE = Some(cooling::fmi2GetVersion);
const _: sys::fmi2SetDebugLoggingTYPE = Some(cooling::fmi2SetDebugLogging);
/// fmi2Instantiate takes the callbacks struct, which is a distinct (nominal) type in
/// each binding: every other parameter is checked against the header's types here,
/// and the struct's layout field by field in `callback_struct_has_the_header_layout`.
#[allow(clippy::type_complexity)]
const _: unsafe extern "C" fn(
    sys::fmi2String,
    sys::fmi2Type,
    sys::fmi2String,
    sys::fmi2String,
    *const ffi::fmi2CallbackFunctions,
    sys::fmi2Boolean,
    sys::fmi2Boolean,
) -> sys::fmi2Component = cooling::fmi2Instantiate;
const _: sys::fmi2FreeInstanceTYPE = Some(cooling::fmi2FreeInstance);
const _: sys::fmi2SetupExperimentTYPE = Some(cooling::fmi2SetupExperiment);
const _: sys::fmi2EnterInitializationModeTYPE = Some(cooling::fmi2EnterInitializationMode);
const _: sys::fmi2ExitInitializationModeTYPE = Some(cooling::fmi2ExitInitializationMode);
const _: sys::fmi2TerminateTYPE = Some(cooling::fmi2Terminate);
const _: sys::fmi2ResetTYPE = Some(cooling::fmi2Reset);
const _: sys::fmi2GetRealTYPE = Some(cooling::fmi2GetReal);
const _: sys::fmi2GetIntegerTYPE = Some(cooling::fmi2GetInteger);
const _: sys::fmi2GetBooleanTYPE = Some(cooling::fmi2GetBoolean);
const _: sys::fmi2GetStringTYPE = Some(cooling::fmi2GetString);
const _: sys::fmi2SetRealTYPE = Some(cooling::fmi2SetReal);
const _: sys::fmi2SetIntegerTYPE = Some(cooling::fmi2SetInteger);
const _: sys::fmi2SetBooleanTYPE = Some(cooling::fmi2SetBoolean);
const _: sys::fmi2SetStringTYPE = Some(cooling::fmi2SetString);
const _: sys::fmi2GetFMUstateTYPE = Some(cooling::fmi2GetFMUstate);
const _: sys::fmi2SetFMUstateTYPE = Some(cooling::fmi2SetFMUstate);
const _: sys::fmi2FreeFMUstateTYPE = Some(cooling::fmi2FreeFMUstate);
const _: sys::fmi2SerializedFMUstateSizeTYPE = Some(cooling::fmi2SerializedFMUstateSize);
const _: sys::fmi2SerializeFMUstateTYPE = Some(cooling::fmi2SerializeFMUstate);
const _: sys::fmi2DeSerializeFMUstateTYPE = Some(cooling::fmi2DeSerializeFMUstate);
const _: sys::fmi2GetDirectionalDerivativeTYPE = Some(cooling::fmi2GetDirectionalDerivative);
const _: sys::fmi2SetRealInputDerivativesTYPE = Some(cooling::fmi2SetRealInputDerivatives);
const _: sys::fmi2GetRealOutputDerivativesTYPE = Some(cooling::fmi2GetRealOutputDerivatives);
const _: sys::fmi2DoStepTYPE = Some(cooling::fmi2DoStep);
const _: sys::fmi2CancelStepTYPE = Some(cooling::fmi2CancelStep);
const _: sys::fmi2GetStatusTYPE = Some(cooling::fmi2GetStatus);
const _: sys::fmi2GetRealStatusTYPE = Some(cooling::fmi2GetRealStatus);
const _: sys::fmi2GetIntegerStatusTYPE = Some(cooling::fmi2GetIntegerStatus);
const _: sys::fmi2GetBooleanStatusTYPE = Some(cooling::fmi2GetBooleanStatus);
const _: sys::fmi2GetStringStatusTYPE = Some(cooling::fmi2GetStringStatus);

/// The callback types are the header's, so a master's struct is ours.
const _: sys::fmi2CallbackLogger = None::<
    unsafe extern "C" fn(
        ffi::fmi2ComponentEnvironment,
        ffi::fmi2String,
        ffi::fmi2Status,
        ffi::fmi2String,
        ffi::fmi2String,
        ...
    ),
>;
const _: ffi::fmi2CallbackLogger = None::<
    unsafe extern "C" fn(
        sys::fmi2ComponentEnvironment,
        sys::fmi2String,
        sys::fmi2Status,
        sys::fmi2String,
        sys::fmi2String,
        ...
    ),
>;

#[test]
fn callback_struct_has_the_header_layout() {
    assert_eq!(
        size_of::<ffi::fmi2CallbackFunctions>(),
        size_of::<sys::fmi2CallbackFunctions>()
    );
    assert_eq!(
        align_of::<ffi::fmi2CallbackFunctions>(),
        align_of::<sys::fmi2CallbackFunctions>()
    );
    assert_eq!(
        offset_of!(ffi::fmi2CallbackFunctions, logger),
        offset_of!(sys::fmi2CallbackFunctions, logger)
    );
    assert_eq!(
        offset_of!(ffi::fmi2CallbackFunctions, allocateMemory),
        offset_of!(sys::fmi2CallbackFunctions, allocateMemory)
    );
    assert_eq!(
        offset_of!(ffi::fmi2CallbackFunctions, freeMemory),
        offset_of!(sys::fmi2CallbackFunctions, freeMemory)
    );
    assert_eq!(
        offset_of!(ffi::fmi2CallbackFunctions, stepFinished),
        offset_of!(sys::fmi2CallbackFunctions, stepFinished)
    );
    assert_eq!(
        offset_of!(ffi::fmi2CallbackFunctions, componentEnvironment),
        offset_of!(sys::fmi2CallbackFunctions, componentEnvironment)
    );
}

#[test]
fn enumeration_values_are_the_header_values() {
    assert_eq!(ffi::fmi2OK, sys::fmi2Status_fmi2OK);
    assert_eq!(ffi::fmi2Warning, sys::fmi2Status_fmi2Warning);
    assert_eq!(ffi::fmi2Discard, sys::fmi2Status_fmi2Discard);
    assert_eq!(ffi::fmi2Error, sys::fmi2Status_fmi2Error);
    assert_eq!(ffi::fmi2Fatal, sys::fmi2Status_fmi2Fatal);
    assert_eq!(ffi::fmi2Pending, sys::fmi2Status_fmi2Pending);
    assert_eq!(ffi::fmi2ModelExchange, sys::fmi2Type_fmi2ModelExchange);
    assert_eq!(ffi::fmi2CoSimulation, sys::fmi2Type_fmi2CoSimulation);
    assert_eq!(ffi::fmi2DoStepStatus, sys::fmi2StatusKind_fmi2DoStepStatus);
    assert_eq!(
        ffi::fmi2PendingStatus,
        sys::fmi2StatusKind_fmi2PendingStatus
    );
    assert_eq!(
        ffi::fmi2LastSuccessfulTime,
        sys::fmi2StatusKind_fmi2LastSuccessfulTime
    );
    assert_eq!(ffi::fmi2Terminated, sys::fmi2StatusKind_fmi2Terminated);
    assert_eq!(ffi::fmi2True as u32, sys::fmi2True);
    assert_eq!(ffi::fmi2False as u32, sys::fmi2False);
}

#[test]
fn platform_and_version_strings() {
    let platform = unsafe { std::ffi::CStr::from_ptr(cooling::fmi2GetTypesPlatform()) };
    assert_eq!(platform.to_bytes_with_nul(), sys::fmi2TypesPlatform);
    let version = unsafe { std::ffi::CStr::from_ptr(cooling::fmi2GetVersion()) };
    assert_eq!(version.to_bytes_with_nul(), sys::fmi2Version);
}

/// Each field type of the callbacks struct is the header's.
const _: fn(ffi::fmi2CallbackLogger) -> sys::fmi2CallbackLogger = |x| x;
const _: fn(ffi::fmi2CallbackAllocateMemory) -> sys::fmi2CallbackAllocateMemory = |x| x;
const _: fn(ffi::fmi2CallbackFreeMemory) -> sys::fmi2CallbackFreeMemory = |x| x;
const _: fn(ffi::fmi2StepFinished) -> sys::fmi2StepFinished = |x| x;
const _: fn(ffi::fmi2ComponentEnvironment) -> sys::fmi2ComponentEnvironment = |x| x;
