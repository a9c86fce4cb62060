//! [`export_fmi2!`]: the `#[no_mangle] extern "C"` functions of the FMI 2.0 common and
//! co-simulation interfaces for one model, each a one-line call into
//! [`crate::entry`].

/// Exports every fmi2 function of the common and co-simulation interfaces for the
/// model type given (a type implementing [`crate::Fmi2Model`]). Invoke it once, at the
/// root of the cdylib crate of the FMU:
///
/// ```ignore
/// castfmu_fmi2::export_fmi2!(CastingModel);
/// ```
///
/// Two invocations in one linked binary clash (the symbol names are the standard's),
/// so a crate that is also used as an rlib puts it behind a cargo feature.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// `fmi2GetTypesPlatform`: `"default"`.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::entry::get_types_platform()
        }

        /// `fmi2GetVersion`: `"2.0"`.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::entry::get_version()
        }

        /// `fmi2SetDebugLogging`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::ffi::fmi2Component,
            loggingOn: $crate::ffi::fmi2Boolean,
            nCategories: usize,
            categories: *const $crate::ffi::fmi2String,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::set_debug_logging::<$model>(c, loggingOn, nCategories, categories) }
        }

        /// `fmi2Instantiate`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::ffi::fmi2String,
            fmuType: $crate::ffi::fmi2Type,
            fmuGUID: $crate::ffi::fmi2String,
            fmuResourceLocation: $crate::ffi::fmi2String,
            functions: *const $crate::ffi::fmi2CallbackFunctions,
            visible: $crate::ffi::fmi2Boolean,
            loggingOn: $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Component {
            unsafe {
                $crate::entry::instantiate::<$model>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
        }

        /// `fmi2FreeInstance`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::ffi::fmi2Component) {
            unsafe { $crate::entry::free_instance::<$model>(c) }
        }

        /// `fmi2SetupExperiment`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::ffi::fmi2Component,
            toleranceDefined: $crate::ffi::fmi2Boolean,
            tolerance: $crate::ffi::fmi2Real,
            startTime: $crate::ffi::fmi2Real,
            stopTimeDefined: $crate::ffi::fmi2Boolean,
            stopTime: $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            unsafe {
                $crate::entry::setup_experiment::<$model>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }

        $crate::export_fmi2!(@simple $model, fmi2EnterInitializationMode, enter_initialization_mode);
        $crate::export_fmi2!(@simple $model, fmi2ExitInitializationMode, exit_initialization_mode);
        $crate::export_fmi2!(@simple $model, fmi2Terminate, terminate);
        $crate::export_fmi2!(@simple $model, fmi2Reset, reset);
        $crate::export_fmi2!(@simple $model, fmi2CancelStep, cancel_step);

        $crate::export_fmi2!(@get $model, fmi2GetReal, get_real, $crate::ffi::fmi2Real);
        $crate::export_fmi2!(@get $model, fmi2GetInteger, get_integer, $crate::ffi::fmi2Integer);
        $crate::export_fmi2!(@get $model, fmi2GetBoolean, get_boolean, $crate::ffi::fmi2Boolean);
        $crate::export_fmi2!(@get $model, fmi2GetString, get_string, $crate::ffi::fmi2String);
        $crate::export_fmi2!(@set $model, fmi2SetReal, set_real, $crate::ffi::fmi2Real);
        $crate::export_fmi2!(@set $model, fmi2SetInteger, set_integer, $crate::ffi::fmi2Integer);
        $crate::export_fmi2!(@set $model, fmi2SetBoolean, set_boolean, $crate::ffi::fmi2Boolean);
        $crate::export_fmi2!(@set $model, fmi2SetString, set_string, $crate::ffi::fmi2String);

        /// `fmi2GetFMUstate`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::ffi::fmi2Component,
            FMUstate: *mut $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::get_fmu_state::<$model>(c, FMUstate) }
        }

        /// `fmi2SetFMUstate`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::ffi::fmi2Component,
            FMUstate: $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::set_fmu_state::<$model>(c, FMUstate) }
        }

        /// `fmi2FreeFMUstate`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::ffi::fmi2Component,
            FMUstate: *mut $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::free_fmu_state::<$model>(c, FMUstate) }
        }

        /// `fmi2SerializedFMUstateSize`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::ffi::fmi2Component,
            FMUstate: $crate::ffi::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::serialized_fmu_state_size::<$model>(c, FMUstate, size) }
        }

        /// `fmi2SerializeFMUstate`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::ffi::fmi2Component,
            FMUstate: $crate::ffi::fmi2FMUstate,
            serializedState: *mut $crate::ffi::fmi2Byte,
            size: usize,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::serialize_fmu_state::<$model>(c, FMUstate, serializedState, size) }
        }

        /// `fmi2DeSerializeFMUstate`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::ffi::fmi2Component,
            serializedState: *const $crate::ffi::fmi2Byte,
            size: usize,
            FMUstate: *mut $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::de_serialize_fmu_state::<$model>(c, serializedState, size, FMUstate) }
        }

        /// `fmi2GetDirectionalDerivative` (not provided: fmi2Error).
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::ffi::fmi2Component,
            vUnknown_ref: *const $crate::ffi::fmi2ValueReference,
            nUnknown: usize,
            vKnown_ref: *const $crate::ffi::fmi2ValueReference,
            nKnown: usize,
            dvKnown: *const $crate::ffi::fmi2Real,
            dvUnknown: *mut $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            unsafe {
                $crate::entry::get_directional_derivative::<$model>(
                    c,
                    vUnknown_ref,
                    nUnknown,
                    vKnown_ref,
                    nKnown,
                    dvKnown,
                    dvUnknown,
                )
            }
        }

        /// `fmi2SetRealInputDerivatives` (inputs are not interpolated: fmi2Error).
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::ffi::fmi2Integer,
            value: *const $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::set_real_input_derivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2GetRealOutputDerivatives` (none provided: fmi2Error).
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::ffi::fmi2Integer,
            value: *mut $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::get_real_output_derivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2DoStep`.
        ///
        /// # Safety
        /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::ffi::fmi2Component,
            currentCommunicationPoint: $crate::ffi::fmi2Real,
            communicationStepSize: $crate::ffi::fmi2Real,
            noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Status {
            unsafe {
                $crate::entry::do_step::<$model>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                )
            }
        }

        $crate::export_fmi2!(@status $model, fmi2GetStatus, get_status, $crate::ffi::fmi2Status);
        $crate::export_fmi2!(@status $model, fmi2GetRealStatus, get_real_status, $crate::ffi::fmi2Real);
        $crate::export_fmi2!(@status $model, fmi2GetIntegerStatus, get_integer_status, $crate::ffi::fmi2Integer);
        $crate::export_fmi2!(@status $model, fmi2GetBooleanStatus, get_boolean_status, $crate::ffi::fmi2Boolean);
        $crate::export_fmi2!(@status $model, fmi2GetStringStatus, get_string_status, $crate::ffi::fmi2String);
    };

    (@simple $model:ty, $name:ident, $entry:ident) => {
        #[doc = concat!("`", stringify!($name), "`.\n\n# Safety\nFMI 2.0 pointer contract (see `castfmu_fmi2::entry`).")]
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::$entry::<$model>(c) }
        }
    };

    (@get $model:ty, $name:ident, $entry:ident, $t:ty) => {
        #[doc = concat!("`", stringify!($name), "`.\n\n# Safety\nFMI 2.0 pointer contract (see `castfmu_fmi2::entry`).")]
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::$entry::<$model>(c, vr, nvr, value) }
        }
    };

    (@set $model:ty, $name:ident, $entry:ident, $t:ty) => {
        #[doc = concat!("`", stringify!($name), "`.\n\n# Safety\nFMI 2.0 pointer contract (see `castfmu_fmi2::entry`).")]
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::$entry::<$model>(c, vr, nvr, value) }
        }
    };

    (@status $model:ty, $name:ident, $entry:ident, $t:ty) => {
        #[doc = concat!("`", stringify!($name), "`.\n\n# Safety\nFMI 2.0 pointer contract (see `castfmu_fmi2::entry`).")]
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(
            c: $crate::ffi::fmi2Component,
            s: $crate::ffi::fmi2StatusKind,
            value: *mut $t,
        ) -> $crate::ffi::fmi2Status {
            unsafe { $crate::entry::$entry::<$model>(c, s, value) }
        }
    };
}
