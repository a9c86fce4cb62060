//! [`export_fmi2!`]: the `#[no_mangle] extern "C"` functions of the FMI 2.0 common and
//! co-simulation interfaces for one model, each a one-line call into
//! [`crate::entry`]; and [`EXPORTED_FUNCTIONS_SOURCE`], the Rust text of those same
//! functions, which cbindgen turns into the C header `fmus/fmi2/include/castfmu_fmi2.h`.
//!
//! The functions are written once, in the macro's `@functions` arm. `export_fmi2!(Model)`
//! passes them on as items (`@emit`); `@source` hands the very same tokens to
//! `stringify!`. cbindgen does not expand macros on stable Rust (its `parse.expand`
//! needs nightly's `-Zunpretty=expanded`), so this is how it reads, on stable and
//! without compiling anything, exactly what the cdylibs export.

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
///
/// The arms `@functions`, `@emit` and `@source` are the macro's own (see the module
/// documentation); a model only ever writes `export_fmi2!(Model)`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::export_fmi2! { @functions emit $model }
    };

    // Every exported function, once; `$mode` is `emit` (the items) or `source` (their text).
    (@functions $mode:ident $model:ty) => {
        $crate::export_fmi2! { @$mode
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

            /// `fmi2EnterInitializationMode`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::enter_initialization_mode::<$model>(c) }
            }

            /// `fmi2ExitInitializationMode`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::exit_initialization_mode::<$model>(c) }
            }

            /// `fmi2Terminate`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2Terminate(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::terminate::<$model>(c) }
            }

            /// `fmi2Reset`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2Reset(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::reset::<$model>(c) }
            }

            /// `fmi2CancelStep`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2CancelStep(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::cancel_step::<$model>(c) }
            }

            /// `fmi2GetReal`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::ffi::fmi2Real,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_real::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2GetInteger`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::ffi::fmi2Integer,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_integer::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2GetBoolean`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::ffi::fmi2Boolean,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_boolean::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2GetString`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetString(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::ffi::fmi2String,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_string::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2SetReal`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::ffi::fmi2Real,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::set_real::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2SetInteger`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::ffi::fmi2Integer,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::set_integer::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2SetBoolean`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::ffi::fmi2Boolean,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::set_boolean::<$model>(c, vr, nvr, value) }
            }

            /// `fmi2SetString`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2SetString(
                c: $crate::ffi::fmi2Component,
                vr: *const $crate::ffi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::ffi::fmi2String,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::set_string::<$model>(c, vr, nvr, value) }
            }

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

            /// `fmi2GetStatus`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: $crate::ffi::fmi2Component,
                s: $crate::ffi::fmi2StatusKind,
                value: *mut $crate::ffi::fmi2Status,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_status::<$model>(c, s, value) }
            }

            /// `fmi2GetRealStatus`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: $crate::ffi::fmi2Component,
                s: $crate::ffi::fmi2StatusKind,
                value: *mut $crate::ffi::fmi2Real,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_real_status::<$model>(c, s, value) }
            }

            /// `fmi2GetIntegerStatus`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: $crate::ffi::fmi2Component,
                s: $crate::ffi::fmi2StatusKind,
                value: *mut $crate::ffi::fmi2Integer,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_integer_status::<$model>(c, s, value) }
            }

            /// `fmi2GetBooleanStatus`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: $crate::ffi::fmi2Component,
                s: $crate::ffi::fmi2StatusKind,
                value: *mut $crate::ffi::fmi2Boolean,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_boolean_status::<$model>(c, s, value) }
            }

            /// `fmi2GetStringStatus`.
            ///
            /// # Safety
            /// FMI 2.0 pointer contract (see `castfmu_fmi2::entry`).
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: $crate::ffi::fmi2Component,
                s: $crate::ffi::fmi2StatusKind,
                value: *mut $crate::ffi::fmi2String,
            ) -> $crate::ffi::fmi2Status {
                unsafe { $crate::entry::get_string_status::<$model>(c, s, value) }
            }
        }
    };

    (@emit $($item:item)*) => {
        $($item)*
    };

    (@source $($item:item)*) => {
        stringify!($($item)*)
    };
}

/// The Rust source of every function [`export_fmi2!`] exports: `stringify!` of the
/// macro's items, one line of tokens, with `$crate` where the macro names this crate and
/// `Model` for the model type. cbindgen reads it (after `$crate` becomes a path it can
/// parse) to write `fmus/fmi2/include/castfmu_fmi2.h`; the tests crate checks the
/// committed header against it and the header against the packed libraries' symbols.
pub const EXPORTED_FUNCTIONS_SOURCE: &str = export_fmi2! { @functions source Model };
