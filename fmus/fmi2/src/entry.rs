//! The generic entry points behind the exported C functions: one function per fmi2
//! function, generic over the model, which [`crate::export_fmi2!`] wraps in
//! `#[no_mangle] extern "C"` shells. Every call goes through one gate: the component
//! checked, the state machine consulted ("illegal call sequence" logged), the body run
//! under `catch_unwind` (a panic becomes `fmi2Fatal`), a body's error logged and the
//! instance put in Error (`docs/FMI.md`, section "Entry points and their gate").
//!
//! # Safety
//! Every function here is `unsafe`: pointers must be what the FMI 2.0 standard says
//! (arrays of the given length, NUL-terminated strings, a component returned by this
//! library's `fmi2Instantiate` and not freed). NULL pointers are checked; dangling
//! ones cannot be.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::any::Any;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use crate::ffi::*;
use crate::fmu_state::FmuState;
use crate::instance::{owner_tag, Instance, INSTANCE_MAGIC};
use crate::logging::Logger;
use crate::model::Fmi2Model;
use crate::state::{Function, MachineState};

/// The text of a panic payload (`panic!("...")` carries a `&str` or a `String`).
fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_string()
    }
}

/// The instance behind `c`, if `c` is a live instance of model `M`.
unsafe fn instance<'a, M: Fmi2Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: by the FMI contract `c` came from fmi2Instantiate of an FMU, so at least
    // the two u64 tags at the front of the repr(C) `Instance` are readable.
    let [magic, owner] = unsafe { ptr::read_unaligned(c as *const [u64; 2]) };
    if magic != INSTANCE_MAGIC || owner != owner_tag(&M::model_info().model_identifier) {
        return None;
    }
    // SAFETY: the tags say it is a live `Instance<M>`; the master calls one function
    // of an instance at a time, so this is the only reference.
    Some(unsafe { &mut *(c as *mut Instance<M>) })
}

/// Logs a failure and moves the instance into Error (or Fatal).
fn fail<M: Fmi2Model>(inst: &mut Instance<M>, status: fmi2Status, message: &str) {
    let category = if status == fmi2Fatal {
        "logStatusFatal"
    } else {
        "logStatusError"
    };
    inst.logger.log(status, category, message);
    if status == fmi2Fatal {
        inst.layer.machine = MachineState::FATAL;
    } else if inst.layer.machine != MachineState::FATAL {
        inst.layer.machine = MachineState::ERROR;
    }
}

/// The gate every instance function passes (see module docs).
unsafe fn gate<M: Fmi2Model>(
    c: fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, String>,
) -> fmi2Status {
    // SAFETY: forwarded contract of the caller.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return fmi2Error;
    };
    let state = inst.layer.machine;
    if !function.allowed().contains(state) {
        let message = format!(
            "{}: illegal call sequence in state {state} (allowed: {})",
            function.name(),
            function.allowed().names()
        );
        fail(inst, fmi2Error, &message);
        return fmi2Error;
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(reason)) => {
            fail(inst, fmi2Error, &format!("{}: {reason}", function.name()));
            fmi2Error
        }
        Err(payload) => {
            let message = format!(
                "{}: internal error (panic): {}; the instance is unusable, free it",
                function.name(),
                panic_message(payload.as_ref())
            );
            fail(inst, fmi2Fatal, &message);
            fmi2Fatal
        }
    }
}

/// `n` elements at `p`, or an error naming the argument when `p` is NULL and `n > 0`.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("argument {what} is NULL (with {n} elements)"))
    } else {
        // SAFETY: the caller's array of `n` elements (FMI contract).
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Mutable version of [`slice`].
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("argument {what} is NULL (with {n} elements)"))
    } else {
        // SAFETY: the caller's array of `n` elements (FMI contract).
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The single value behind an out-pointer.
unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, String> {
    // SAFETY: non-NULL out-pointer of the caller (FMI contract).
    unsafe { p.as_mut() }.ok_or_else(|| format!("argument {what} is NULL"))
}

/// The FMU state behind `p`, if it is a live state of this model.
unsafe fn fmu_state<'a, M: Fmi2Model>(
    p: fmi2FMUstate,
    owner: u64,
) -> Result<&'a mut FmuState<M>, String> {
    if p.is_null() {
        return Err("argument FMUstate is NULL".into());
    }
    // SAFETY: by the FMI contract `p` came from fmi2GetFMUstate/fmi2DeSerializeFMUstate,
    // so the two u64 tags at the front of the repr(C) `FmuState` are readable.
    let [_, tag] = unsafe { ptr::read_unaligned(p as *const [u64; 2]) };
    if tag != owner {
        return Err("argument FMUstate is not an FMU state of this FMU".into());
    }
    // SAFETY: the owner tag says it is an `FmuState<M>`; its magic is checked next.
    let state = unsafe { &mut *(p as *mut FmuState<M>) };
    if !state.is_live_for(owner) {
        return Err("argument FMUstate is not a live FMU state of this FMU (freed?)".into());
    }
    Ok(state)
}

/// A C string argument, lossily decoded.
unsafe fn text(p: *const c_char) -> Option<String> {
    // SAFETY: a NUL-terminated string of the caller (FMI contract).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> *const c_char {
    VERSION.as_ptr()
}

/// `fmi2Instantiate`: refuses (NULL, with the reason logged when a logger was given) a
/// missing instance name, a model-exchange request, and a GUID other than
/// [`crate::description::guid`] of the model — the sign of a modelDescription.xml and
/// a binary from different builds.
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: NULL or the master's struct (FMI contract); copied by value.
    let callbacks = unsafe { functions.as_ref() }.copied();
    // SAFETY: NULL or NUL-terminated strings (FMI contract).
    let (name, guid, resources) =
        unsafe { (text(instance_name), text(fmu_guid), text(resource_location)) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = M::model_info();
        let logger = Logger::new(
            callbacks,
            name.as_deref().unwrap_or(""),
            &info.all_log_categories(),
            logging_on != fmi2False,
        );
        let refuse = |message: String| {
            logger.log(
                fmi2Error,
                "logStatusError",
                &format!("fmi2Instantiate: {message}"),
            );
            ptr::null_mut()
        };
        let Some(name) = name.as_deref() else {
            return refuse("argument instanceName is NULL".into());
        };
        if fmu_type != fmi2CoSimulation {
            return refuse(format!(
                "fmuType = {fmu_type} refused: {} implements co-simulation only (fmi2CoSimulation = 1)",
                info.model_identifier
            ));
        }
        let expected = crate::description::guid(info);
        match guid.as_deref() {
            None => return refuse("argument fmuGUID is NULL".into()),
            Some(g) if g != expected => {
                return refuse(format!(
                    "fmuGUID {g} refused: this binary of {} has GUID {expected} \
                     (modelDescription.xml and binary come from different builds)",
                    info.model_identifier
                ))
            }
            Some(_) => {}
        }
        let inst = Instance::<M>::new(
            callbacks,
            name,
            expected,
            resources.clone(),
            logging_on != fmi2False,
        );
        inst.event(&format!(
            "fmi2Instantiate: instance `{name}` of {} {} created",
            info.model_identifier,
            inst.guid()
        ));
        Box::into_raw(Box::new(inst)) as fmi2Component
    }));
    result.unwrap_or_else(|payload| {
        // A panic while building the model (or its table): log it with a bare logger.
        Logger::new(callbacks, name.as_deref().unwrap_or(""), &[], false).log(
            fmi2Fatal,
            "logStatusFatal",
            &format!(
                "fmi2Instantiate: internal error (panic): {}",
                panic_message(payload.as_ref())
            ),
        );
        ptr::null_mut()
    })
}

/// `fmi2FreeInstance`: a NULL or foreign component is ignored.
pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return;
    };
    inst.event("fmi2FreeInstance: instance freed");
    // SAFETY: `c` is a live `Box<Instance<M>>` from fmi2Instantiate; after this call the
    // master no longer uses it. A panic in a model's Drop is contained.
    let boxed = unsafe { Box::from_raw(c as *mut Instance<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetDebugLogging, |inst| {
            let ptrs = slice(categories, n_categories, "categories")?;
            let mut names = Vec::with_capacity(ptrs.len());
            for (i, p) in ptrs.iter().enumerate() {
                if p.is_null() {
                    return Err(format!("categories[{i}] is NULL"));
                }
                names.push(CStr::from_ptr(*p));
            }
            inst.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

pub unsafe fn setup_experiment<M: Fmi2Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetupExperiment, |inst| {
            inst.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::EnterInitializationMode, |inst| {
            inst.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::ExitInitializationMode, |inst| {
            inst.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe { gate::<M>(c, Function::Terminate, |inst| inst.terminate()) }
}

pub unsafe fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe { gate::<M>(c, Function::Reset, |inst| inst.reset()) }
}

pub unsafe fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetReal, |inst| {
            inst.get_real(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

pub unsafe fn get_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetInteger, |inst| {
            inst.get_integer(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

pub unsafe fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetBoolean, |inst| {
            inst.get_boolean(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

/// `fmi2GetString`: the strings stay valid until the next `fmi2GetString` of the
/// instance (or its reset or freeing).
pub unsafe fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetString, |inst| {
            let vr = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            let strings = inst.get_string(vr)?;
            for (o, s) in out.iter_mut().zip(strings) {
                *o = s.as_ptr();
            }
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn set_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetReal, |inst| {
            inst.set_real(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

pub unsafe fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetInteger, |inst| {
            inst.set_integer(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

pub unsafe fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetBoolean, |inst| {
            inst.set_boolean(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

pub unsafe fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetString, |inst| {
            let vr = slice(vr, nvr, "vr")?;
            let values: Vec<Option<&CStr>> = slice(value, nvr, "value")?
                .iter()
                .map(|p| (!p.is_null()).then(|| CStr::from_ptr(*p)))
                .collect();
            inst.set_string(vr, &values)
        })
    }
}

/// `fmi2GetFMUstate`: a new deep copy when `*state` is NULL, else the copy is written
/// into the (live) state `*state` points to.
pub unsafe fn get_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetFmuState, |inst| {
            let slot = out(state, "FMUstate")?;
            let snapshot = inst.snapshot();
            if slot.is_null() {
                *slot =
                    Box::into_raw(Box::new(FmuState::new(snapshot, inst.owner()))) as fmi2FMUstate;
            } else {
                fmu_state::<M>(*slot, inst.owner())?.snapshot = snapshot;
            }
            inst.event(&format!(
                "fmi2GetFMUstate: state {} at t = {:?} s saved",
                inst.machine_state(),
                inst.layer.time
            ));
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetFmuState, |inst| {
            let s = fmu_state::<M>(state, inst.owner())?;
            inst.restore(&s.snapshot)
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL; a NULL `*state` is a no-op.
pub unsafe fn free_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::FreeFmuState, |inst| {
            let slot = out(state, "FMUstate")?;
            if slot.is_null() {
                return Ok(fmi2OK);
            }
            fmu_state::<M>(*slot, inst.owner())?;
            // SAFETY: checked above to be a live `Box<FmuState<M>>` of this FMU.
            drop(Box::from_raw(*slot as *mut FmuState<M>));
            *slot = ptr::null_mut();
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SerializedFmuStateSize, |inst| {
            let size = out(size, "size")?;
            let s = fmu_state::<M>(state, inst.owner())?;
            *size = inst.serialize_state(s)?.len();
            Ok(fmi2OK)
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be what `fmi2SerializedFMUstateSize` answered.
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SerializeFmuState, |inst| {
            let s = fmu_state::<M>(state, inst.owner())?;
            let bytes = inst.serialize_state(s)?;
            if bytes.len() != size {
                return Err(format!(
                        "size = {size} refused: the serialized state has {} bytes (fmi2SerializedFMUstateSize)",
                        bytes.len()
                    ));
            }
            let buffer = slice_mut(serialized as *mut u8, size, "serializedState")?;
            buffer.copy_from_slice(&bytes);
            Ok(fmi2OK)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: refuses a foreign, truncated, wrong-version or
/// corrupted blob (see [`crate::fmu_state`]) with the reason logged.
pub unsafe fn de_serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::DeSerializeFmuState, |inst| {
            let slot = out(state, "FMUstate")?;
            let bytes = slice(serialized as *const u8, size, "serializedState")?;
            let snapshot = inst.deserialize_state(bytes)?;
            if slot.is_null() {
                *slot =
                    Box::into_raw(Box::new(FmuState::new(snapshot, inst.owner()))) as fmi2FMUstate;
            } else {
                fmu_state::<M>(*slot, inst.owner())?.snapshot = snapshot;
            }
            Ok(fmi2OK)
        })
    }
}

pub unsafe fn get_directional_derivative<M: Fmi2Model>(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetDirectionalDerivative, |_| {
            Err("not provided by this FMU (providesDirectionalDerivative=\"false\")".into())
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::SetRealInputDerivatives, |_| {
            Err("this FMU cannot interpolate inputs (canInterpolateInputs=\"false\")".into())
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetRealOutputDerivatives, |_| {
            Err("this FMU provides no output derivatives (maxOutputDerivativeOrder=\"0\")".into())
        })
    }
}

/// `fmi2DoStep`; `noSetFMUStatePriorToCurrentPoint` is accepted and needs nothing (an
/// FMU state is a self-contained copy).
pub unsafe fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::DoStep, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2CancelStep`: steps are synchronous, so the state machine never allows it.
pub unsafe fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::CancelStep, |_| {
            Err("no asynchronous step is ever in progress".into())
        })
    }
}

/// Answers a status query, or fmi2Discard with the reason logged (no state change).
fn status_answer<M: Fmi2Model, T>(
    inst: &mut Instance<M>,
    answer: Result<T, String>,
    slot: &mut T,
) -> Result<fmi2Status, String> {
    match answer {
        Ok(v) => {
            *slot = v;
            Ok(fmi2OK)
        }
        Err(message) => {
            inst.logger.log(fmi2Discard, "logStatusDiscard", &message);
            Ok(fmi2Discard)
        }
    }
}

pub unsafe fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetStatus, |inst| {
            let slot = out(value, "value")?;
            let answer = inst.do_step_status(kind);
            status_answer(inst, answer, slot)
        })
    }
}

/// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the time the last step reached, s.
pub unsafe fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetRealStatus, |inst| {
            let slot = out(value, "value")?;
            let answer = inst.real_status(kind);
            status_answer(inst, answer, slot)
        })
    }
}

pub unsafe fn get_integer_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetIntegerStatus, |inst| {
            let slot = out(value, "value")?;
            let answer = Err(inst.no_such_status("fmi2GetIntegerStatus", kind));
            status_answer(inst, answer, slot)
        })
    }
}

pub unsafe fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetBooleanStatus, |inst| {
            let slot = out(value, "value")?;
            let answer = inst
                .boolean_status(kind)
                .map(|b| if b { fmi2True } else { fmi2False });
            status_answer(inst, answer, slot)
        })
    }
}

pub unsafe fn get_string_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        gate::<M>(c, Function::GetStringStatus, |inst| {
            let slot = out(value, "value")?;
            let answer = Err(inst.no_such_status("fmi2GetStringStatus", kind));
            status_answer(inst, answer, slot)
        })
    }
}
