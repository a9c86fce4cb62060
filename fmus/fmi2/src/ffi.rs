//! The C types of the FMI 2.0 standard headers (`fmi2TypesPlatform.h`,
//! `fmi2FunctionTypes.h`), declared here so that the layer depends on no binding
//! crate at run time. A test checks every exported function against the bindgen
//! types of the official headers (`fmi-sys`), so a mismatch fails to compile.
//!
//! Enumerations (`fmi2Status`, `fmi2Type`, `fmi2StatusKind`) are plain `c_uint`
//! aliases with constants rather than Rust enums: a value arriving from C outside the
//! enumeration must not be undefined behaviour.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance handle; here a `Box<Instance<M>>` turned into a pointer.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer handed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved FMU state; here a `Box<FmuState<M>>` turned into a pointer.
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
/// `fmi2Boolean` is an `int`: 0 is false, every other value true.
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status` (a C enum).
pub type fmi2Status = c_uint;
pub const fmi2OK: fmi2Status = 0;
pub const fmi2Warning: fmi2Status = 1;
pub const fmi2Discard: fmi2Status = 2;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;
pub const fmi2Pending: fmi2Status = 5;

/// `fmi2Type` (a C enum).
pub type fmi2Type = c_uint;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind` (a C enum).
pub type fmi2StatusKind = c_uint;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: a printf-like variadic function. The layer always calls it
/// with the format `"%s"` and one preformatted message, so no text of a user or a
/// model is ever interpreted as a format.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// `fmi2CallbackFunctions`. The layer copies it at instantiation and uses only
/// `logger` and `componentEnvironment` (the FMU declares
/// `canNotUseMemoryManagementFunctions="true"` and never runs asynchronously).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2TypesPlatform` as the standard header defines it.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version` as the standard header defines it.
pub const VERSION: &std::ffi::CStr = c"2.0";
