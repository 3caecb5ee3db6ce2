//! The FMI 2.0 C API (fmi2Functions.h): generic implementations of its 44 functions, thin
//! wrappers over the shared core ([`crate::calls`], [`crate::instance`]) that pass FMI 2.0's
//! function names and C types.
//!
//! [`crate::export_fmu!`] instantiates these for one model as `#[no_mangle]` symbols. Each
//! function checks its pointers, runs inside `catch_unwind` (a panic becomes `fmi2Fatal` and a
//! logged message, never an unwind into the master), checks the state machine mask, and hands
//! safe slices and strings to [`Instance`].

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::ffi::*;
use crate::calls::{self, c_str, get_converted, null_argument, set_converted, ValueCount};
pub use crate::calls::{CInteger, Component, StateArray, StateBox};
use crate::instance::{Instance, Kind, Logger, Status, TableSlot};
use crate::machine::{Function, Interface};
use crate::model::Model;
use crate::names::FMI2_DIRECTIONAL;

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Arguments as the FMI 2.0 standard defines them (any may be NULL). `table` is the model
/// type's one table registration (see [`crate::export_fmu!`]).
// The seven arguments of fmi2Instantiate, plus the model type's table registration.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    table: &'static TableSlot<M>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return ptr::null_mut();
    }
    // SAFETY: non-NULL, points to the master's callbacks for the duration of this call; copied.
    let callbacks = unsafe { *functions };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the master passes NUL-terminated strings or NULL.
        let name = unsafe { c_str(instance_name) }.unwrap_or_default();
        let log = Logger::new(
            callbacks.logger,
            callbacks.component_environment,
            if name.is_empty() { "?" } else { &name },
            logging_on != 0,
        );
        if name.is_empty() {
            log.error("fmi2Instantiate: instanceName must be a non-empty string");
            return ptr::null_mut();
        }
        let table = table.table();
        let expected = table.guid().to_owned();
        // SAFETY: as above.
        match unsafe { c_str(fmu_guid) } {
            None => {
                log.error(&format!(
                    "fmi2Instantiate: fmuGUID is NULL; {} has GUID {expected}",
                    M::INFO.model_identifier
                ));
                return ptr::null_mut();
            }
            Some(guid) if guid != expected => {
                log.error(&format!(
                    "fmi2Instantiate: wrong GUID '{guid}': this binary of {} has GUID {expected} \
                     (modelDescription.xml and binary do not belong together)",
                    M::INFO.model_identifier
                ));
                return ptr::null_mut();
            }
            Some(_) => {}
        }
        let interface = match fmu_type {
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE if M::CAPABILITIES.model_exchange => Interface::ModelExchange,
            FMI2_MODEL_EXCHANGE => {
                log.error(&format!(
                    "fmi2Instantiate: ModelExchange is not supported: {} is a Co-Simulation FMU \
                     only",
                    M::INFO.model_identifier
                ));
                return ptr::null_mut();
            }
            other => {
                log.error(&format!(
                    "fmi2Instantiate: fmuType {other} is neither fmi2ModelExchange (0) nor \
                     fmi2CoSimulation (1)"
                ));
                return ptr::null_mut();
            }
        };
        // The resource location may be NULL or any file URI form; this FMU reads no resources.
        // SAFETY: as above.
        let resources = unsafe { c_str(resource_location) };
        let instance = Instance::<M>::new(log, &name, table, interface);
        instance.log.event(&format!(
            "instantiated {} as {} (GUID {expected}), resources at {}",
            M::INFO.model_identifier,
            interface.name(),
            resources.as_deref().unwrap_or("(none)")
        ));
        Component::boxed(instance)
    }));
    result.unwrap_or(ptr::null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is NULL or a live component of model `M`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    unsafe { calls::free_instance::<M>(c) }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = "fmi2SetDebugLogging";
    unsafe { calls::set_debug_logging::<M>(c, f, logging_on != 0, n_categories, categories) }.raw()
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop = (stop_time_defined != 0).then_some(stop_time);
    let f = "fmi2SetupExperiment";
    unsafe {
        calls::call::<M>(c, f, Function::SetupExperiment, |i| {
            i.setup_experiment(start_time, stop)
        })
    }
    .raw()
}

/// The FMI 2.0 functions without arguments beyond the instance, by name and state-machine
/// entry, and what they do.
macro_rules! plain_calls {
    ($( $(#[$doc:meta])* $name:ident = $c_name:literal, $which:ident, |$inst:ident| $body:expr; )*) => {$(
        $(#[$doc])*
        ///
        /// # Safety
        /// FMI 2.0 argument contract.
        pub unsafe fn $name<M: Model>(c: fmi2Component) -> fmi2Status {
            unsafe { calls::call::<M>(c, $c_name, Function::$which, |$inst: &mut Instance<M>| $body) }.raw()
        }
    )*};
}

plain_calls! {
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode = "fmi2EnterInitializationMode", EnterInitializationMode, |i| i.enter_initialization_mode();
    /// `fmi2ExitInitializationMode`.
    exit_initialization_mode = "fmi2ExitInitializationMode", ExitInitializationMode, |i| i.exit_initialization_mode();
    /// `fmi2Terminate`.
    terminate = "fmi2Terminate", Terminate, |i| i.terminate();
    /// `fmi2Reset`.
    reset = "fmi2Reset", Reset, |i| i.reset();
}

/// The typed getters and setters: `(function, C name, state-machine entry, value pointer
/// type, body)`, all through the one prologue [`calls::access`] (FMI 2.0: one value per
/// value reference).
macro_rules! typed_access {
    ($( $(#[$doc:meta])* $name:ident = $c_name:literal, $which:ident, $ptr:ty, |$inst:ident, $f:ident, $vrs:ident, $values:ident| $body:expr; )*) => {$(
        $(#[$doc])*
        ///
        /// # Safety
        /// FMI 2.0 argument contract.
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: $ptr,
        ) -> fmi2Status {
            let $f = $c_name;
            unsafe {
                calls::access::<M, $ptr>(c, $f, Function::$which, vr, nvr, value, ValueCount::PerReference, |$inst, $vrs, $values| $body)
            }
            .raw()
        }
    )*};
}

typed_access! {
    /// `fmi2GetReal`.
    get_real = "fmi2GetReal", Get, *mut fmi2Real, |inst, f, vrs, out| inst.get(f, Kind::Real, vrs, out);
    /// `fmi2GetInteger` (values converted in stack chunks: no allocation).
    get_integer = "fmi2GetInteger", Get, *mut fmi2Integer, |inst, f, vrs, out| get_converted(inst, f, Kind::Integer, vrs, out);
    /// `fmi2GetBoolean` (values converted in stack chunks: no allocation).
    get_boolean = "fmi2GetBoolean", Get, *mut fmi2Boolean, |inst, f, vrs, out| get_converted(inst, f, Kind::Boolean, vrs, out);
    /// `fmi2GetString`: seatvib FMUs have no String variables.
    get_string = "fmi2GetString", Get, *mut fmi2String, |inst, f, vrs, _out| no_strings(inst, f, vrs);
    /// `fmi2SetReal`.
    set_real = "fmi2SetReal", Set, *const fmi2Real, |inst, f, vrs, values| inst.set(f, Kind::Real, vrs, values);
    /// `fmi2SetInteger` (all or nothing; no allocation).
    set_integer = "fmi2SetInteger", SetDiscrete, *const fmi2Integer, |inst, f, vrs, values| set_converted(inst, f, Kind::Integer, vrs, values);
    /// `fmi2SetBoolean` (all or nothing; no allocation).
    set_boolean = "fmi2SetBoolean", SetDiscrete, *const fmi2Boolean, |inst, f, vrs, values| set_converted(inst, f, Kind::Boolean, vrs, values);
    /// `fmi2SetString`: seatvib FMUs have no String variables.
    set_string = "fmi2SetString", SetDiscrete, *const fmi2String, |inst, f, vrs, _values| no_strings(inst, f, vrs);
}

/// Refuses String access: seatvib FMUs have no String variables.
fn no_strings(inst: &Instance<impl Model>, f: &str, vrs: &[u32]) -> Status {
    calls::no_such_type(inst, f, vrs, "String variable (this FMU has none)")
}

/// `fmi2GetFMUstate`: reuses `*state` when it is a state of this FMU.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { calls::get_fmu_state::<M>(c, "fmi2GetFMUstate", state) }.raw()
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { calls::set_fmu_state::<M>(c, "fmi2SetFMUstate", state) }.raw()
}

/// `fmi2FreeFMUstate`: accepts NULL and sets `*state = NULL`; a bare handle of this instance
/// (fmusim 0.0.39) is freed with `fmi2Warning` (`calls::free_fmu_state`).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { calls::free_fmu_state::<M>(c, "fmi2FreeFMUstate", state) }.raw()
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = "fmi2SerializedFMUstateSize";
    unsafe { calls::serialized_fmu_state_size::<M>(c, f, state, size) }.raw()
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = "fmi2SerializeFMUstate";
    unsafe { calls::serialize_fmu_state::<M>(c, f, state, serialized as *mut u8, size) }.raw()
}

/// `fmi2DeSerializeFMUstate`: reuses `*state` when it is a state of this FMU, else returns a
/// new one.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2DeSerializeFMUstate";
    let bytes = serialized as *const u8;
    unsafe { calls::de_serialize_fmu_state::<M>(c, f, bytes, size, state) }.raw()
}

/// Refuses a function this FMU does not provide (declared so in modelDescription.xml, from
/// [`Model::CAPABILITIES`]).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn unsupported<M: Model>(
    c: fmi2Component,
    function: &str,
    which: Function,
    why: &str,
) -> fmi2Status {
    unsafe { calls::unsupported::<M>(c, function, which, why) }.raw()
}

/// `fmi2GetDirectionalDerivative` (refused unless the model declares
/// `providesDirectionalDerivative`).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let call = &FMI2_DIRECTIONAL;
    // FMI 2.0 has no separate array sizes: dvKnown has nKnown values, dvUnknown nUnknown.
    unsafe {
        calls::derivative::<M>(
            c, call, unknown, n_unknown, known, n_known, dv_known, n_known, dv_unknown, n_unknown,
        )
    }
    .raw()
}

/// `fmi2EnterEventMode`, `fmi2EnterContinuousTimeMode` (ME): state changes only.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn enter_mode<M: Model>(
    c: fmi2Component,
    function: &str,
    which: Function,
) -> fmi2Status {
    unsafe { calls::call::<M>(c, function, which, |_| Status::Ok) }.raw()
}

/// `fmi2NewDiscreteStates` (ME): the model updates its discrete state; no time events.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    let f = "fmi2NewDiscreteStates";
    unsafe {
        calls::call::<M>(c, f, Function::NewDiscreteStates, |inst| {
            if info.is_null() {
                return null_argument(inst, f, "fmi2eventInfo");
            }
            *info = fmi2EventInfo::default();
            inst.new_discrete_states()
        })
    }
    .raw()
}

/// `fmi2CompletedIntegratorStep` (ME): never asks for an event or termination.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    let f = "fmi2CompletedIntegratorStep";
    unsafe {
        calls::completed_integrator_step::<M, fmi2Boolean>(
            c,
            f,
            enter_event_mode,
            terminate_simulation,
            0,
        )
    }
    .raw()
}

/// `fmi2SetTime` (ME).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_time<M: Model>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    unsafe { calls::call::<M>(c, "fmi2SetTime", Function::SetTime, |inst| inst.set_time(t)) }.raw()
}

/// `fmi2SetContinuousStates(c, x, nx)` (ME).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    unsafe { calls::set_continuous_states::<M>(c, "fmi2SetContinuousStates", "x", x, nx) }.raw()
}

/// `fmi2GetDerivatives`, `fmi2GetContinuousStates`, `fmi2GetNominalsOfContinuousStates`,
/// `fmi2GetEventIndicators` (ME).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_state_array<M: Model>(
    c: fmi2Component,
    which: StateArray,
    out: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    // fmi2Functions.h: derivatives[], x[], x_nominal[], eventIndicators[].
    let (f, array) = match which {
        StateArray::Derivatives => ("fmi2GetDerivatives", "derivatives"),
        StateArray::States => ("fmi2GetContinuousStates", "x"),
        StateArray::Nominals => ("fmi2GetNominalsOfContinuousStates", "x_nominal"),
        StateArray::EventIndicators => ("fmi2GetEventIndicators", "eventIndicators"),
    };
    unsafe { calls::get_state_array::<M>(c, f, array, which, out, n) }.raw()
}

/// `fmi2DoStep`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_time: fmi2Real,
    step: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        calls::call::<M>(c, "fmi2DoStep", Function::DoStep, |inst| {
            inst.do_step(current_time, step)
        })
    }
    .raw()
}

/// The status queries `fmi2Get{,Real,Integer,Boolean,String}Status`.
#[derive(Clone, Copy)]
pub enum StatusQuery {
    /// `fmi2GetStatus`.
    Status(*mut fmi2Status),
    /// `fmi2GetRealStatus`.
    Real(*mut fmi2Real),
    /// `fmi2GetIntegerStatus`.
    Integer(*mut fmi2Integer),
    /// `fmi2GetBooleanStatus`.
    Boolean(*mut fmi2Boolean),
    /// `fmi2GetStringStatus`.
    String(*mut fmi2String),
}

/// The status queries. Steps are synchronous, so only `fmi2LastSuccessfulTime` (Real) and
/// `fmi2Terminated` (Boolean, always false) have answers; the rest return `fmi2Discard`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    query: StatusQuery,
) -> fmi2Status {
    unsafe {
        calls::call::<M>(c, function, Function::GetStatus, |inst| {
            match (query, kind) {
                (StatusQuery::Real(p), FMI2_LAST_SUCCESSFUL_TIME) if !p.is_null() => {
                    *p = inst.time();
                    Status::Ok
                }
                (StatusQuery::Boolean(p), FMI2_TERMINATED) if !p.is_null() => {
                    *p = 0;
                    Status::Ok
                }
                (StatusQuery::Status(p), FMI2_DO_STEP_STATUS) if !p.is_null() => {
                    *p = FMI2_OK;
                    Status::Ok
                }
                _ => inst.log.warning(
                    Status::Discard,
                    &format!(
                        "{function}: status kind {kind} is not available (steps complete \
                         synchronously; NULL pointers are not written)"
                    ),
                ),
            }
        })
    }
    .raw()
}

/// Defines one exported C function per line: `name(arg: type, ...) -> ret = body;`, where
/// `body` is a call of this module's generic implementation for the model type `M`.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi2_symbols {
    ($( $name:ident ( $($arg:ident : $ty:ty),* ) -> $ret:ty = $body:expr; )*) => {
        $(
            #[no_mangle]
            #[allow(clippy::missing_safety_doc)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                #[allow(unused_unsafe)]
                unsafe { $body }
            }
        )*
    };
}

/// The typed getter and setter families, one line per FMI type:
/// `(get symbol, set symbol, C type, get implementation, set implementation)`.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi2_typed_symbols {
    ($( ($get:ident, $set:ident, $t:ty, $get_impl:ident, $set_impl:ident) )*) => {
        $crate::fmi2_symbols! {
            $(
                $get(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut $t)
                    -> fmi2Status = x::$get_impl::<M>(c, vr, n, v);
                $set(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const $t)
                    -> fmi2Status = x::$set_impl::<M>(c, vr, n, v);
            )*
        }
    };
}

/// The common and Co-Simulation functions (one line per symbol), expanded inside
/// [`crate::export_fmu!`]'s module, where `M`, `x`, `Fun`, `CAPS` and `SHARED_TABLE` are defined.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi2_common_symbols {
    () => {
        $crate::fmi2_symbols! {
                fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, cats: *const fmi2String) -> fmi2Status = x::set_debug_logging::<M>(c, on, n, cats);
                fmi2Instantiate(name: fmi2String, kind: fmi2Type, guid: fmi2String, resources: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean) -> fmi2Component = x::instantiate::<M>(&SHARED_TABLE, name, kind, guid, resources, functions, visible, logging_on);
                fmi2FreeInstance(c: fmi2Component) -> () = x::free_instance::<M>(c);
                fmi2SetupExperiment(c: fmi2Component, tol_defined: fmi2Boolean, tol: fmi2Real, start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real) -> fmi2Status = x::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop);
                fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status = x::enter_initialization_mode::<M>(c);
                fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status = x::exit_initialization_mode::<M>(c);
                fmi2Terminate(c: fmi2Component) -> fmi2Status = x::terminate::<M>(c);
                fmi2Reset(c: fmi2Component) -> fmi2Status = x::reset::<M>(c);
                fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status = x::get_fmu_state::<M>(c, s);
                fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status = x::set_fmu_state::<M>(c, s);
                fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status = x::free_fmu_state::<M>(c, s);
                fmi2SerializedFMUstateSize(c: fmi2Component, s: fmi2FMUstate, size: *mut usize) -> fmi2Status = x::serialized_fmu_state_size::<M>(c, s, size);
                fmi2SerializeFMUstate(c: fmi2Component, s: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> fmi2Status = x::serialize_fmu_state::<M>(c, s, bytes, size);
                fmi2DeSerializeFMUstate(c: fmi2Component, bytes: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate) -> fmi2Status = x::de_serialize_fmu_state::<M>(c, bytes, size, s);
                fmi2GetDirectionalDerivative(c: fmi2Component, unknown: *const fmi2ValueReference, n_unknown: usize, known: *const fmi2ValueReference, n_known: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real) -> fmi2Status = x::get_directional_derivative::<M>(c, unknown, n_unknown, known, n_known, dv_known, dv_unknown);
                // Co-Simulation.
                fmi2SetRealInputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _v: *const fmi2Real) -> fmi2Status = x::unsupported::<M>(c, "fmi2SetRealInputDerivatives", Fun::SetRealInputDerivatives, if CAPS.can_interpolate_inputs { "internal error" } else { "canInterpolateInputs is false" });
                fmi2GetRealOutputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _v: *mut fmi2Real) -> fmi2Status = x::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", Fun::GetRealOutputDerivatives, if CAPS.max_output_derivative_order == 0 { "maxOutputDerivativeOrder is 0" } else { "internal error" });
                fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_prior: fmi2Boolean) -> fmi2Status = x::do_step::<M>(c, t, h, no_prior);
                fmi2CancelStep(c: fmi2Component) -> fmi2Status = x::unsupported::<M>(c, "fmi2CancelStep", Fun::CancelStep, if CAPS.can_cancel_step { "internal error" } else { "steps complete synchronously; there is nothing to cancel" });
                fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, v: *mut fmi2Status) -> fmi2Status = x::get_status::<M>(c, "fmi2GetStatus", kind, x::StatusQuery::Status(v));
                fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status = x::get_status::<M>(c, "fmi2GetRealStatus", kind, x::StatusQuery::Real(v));
                fmi2GetIntegerStatus(c: fmi2Component, kind: fmi2StatusKind, v: *mut fmi2Integer) -> fmi2Status = x::get_status::<M>(c, "fmi2GetIntegerStatus", kind, x::StatusQuery::Integer(v));
                fmi2GetBooleanStatus(c: fmi2Component, kind: fmi2StatusKind, v: *mut fmi2Boolean) -> fmi2Status = x::get_status::<M>(c, "fmi2GetBooleanStatus", kind, x::StatusQuery::Boolean(v));
                fmi2GetStringStatus(c: fmi2Component, kind: fmi2StatusKind, v: *mut fmi2String) -> fmi2Status = x::get_status::<M>(c, "fmi2GetStringStatus", kind, x::StatusQuery::String(v));
        }
    };
}

/// The Model Exchange functions, expanded inside [`crate::export_fmu!`]'s module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi2_model_exchange_symbols {
    () => {
        $crate::fmi2_symbols! {
                fmi2EnterEventMode(c: fmi2Component) -> fmi2Status = x::enter_mode::<M>(c, "fmi2EnterEventMode", Fun::EnterEventMode);
                fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status = x::new_discrete_states::<M>(c, info);
                fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status = x::enter_mode::<M>(c, "fmi2EnterContinuousTimeMode", Fun::EnterContinuousTimeMode);
                fmi2CompletedIntegratorStep(c: fmi2Component, no_prior: fmi2Boolean, enter_event_mode: *mut fmi2Boolean, terminate: *mut fmi2Boolean) -> fmi2Status = x::completed_integrator_step::<M>(c, no_prior, enter_event_mode, terminate);
                fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status = x::set_time::<M>(c, t);
                fmi2SetContinuousStates(c: fmi2Component, xs: *const fmi2Real, nx: usize) -> fmi2Status = x::set_continuous_states::<M>(c, xs, nx);
                fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status = x::get_state_array::<M>(c, x::StateArray::Derivatives, dx, nx);
                fmi2GetEventIndicators(c: fmi2Component, z: *mut fmi2Real, ni: usize) -> fmi2Status = x::get_state_array::<M>(c, x::StateArray::EventIndicators, z, ni);
                fmi2GetContinuousStates(c: fmi2Component, xs: *mut fmi2Real, nx: usize) -> fmi2Status = x::get_state_array::<M>(c, x::StateArray::States, xs, nx);
                fmi2GetNominalsOfContinuousStates(c: fmi2Component, xn: *mut fmi2Real, nx: usize) -> fmi2Status = x::get_state_array::<M>(c, x::StateArray::Nominals, xn, nx);
        }
    };
}

/// Exports the FMI 2.0 functions for a model type, plus `pub fn description()` returning its
/// [`crate::Description`].
///
/// `seatvib_fmi::export_fmu!(MyModel);` exports the 34 common and Co-Simulation functions and
/// the 10 Model Exchange ones of FMI 2.0, and the FMI 3.0 functions of [`crate::fmi3`]
/// (`fmi3_exports`: all 75 functions of fmi3Functions.h) (one binary serves both interfaces; a model without
/// [`crate::Capabilities::model_exchange`] refuses an ME `fmi2Instantiate`).
/// Every FMU of this workspace declares both interfaces, so the exported symbols are exactly
/// those of the declared interfaces (the ELF check of the shipped binaries requires it). Two
/// FMU rlibs cannot be linked into one binary (their `#[no_mangle]` symbols clash), which is why
/// each FMU crate packages itself through its own `examples/package.rs`. Use once per FMU crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::export_fmu!(@fmu $model; $crate::fmi2_model_exchange_symbols!(););
    };
    // The body; `$interface` adds the interface-specific symbols (FMI 2.0 ME today).
    (@fmu $model:ty; $($interface:tt)*) => {
        /// The static description (variables, GUID) of this FMU.
        pub fn description() -> $crate::Description {
            $crate::describe::<$model>()
        }

        /// The registration of the variable table the live instances share.
        static SHARED_TABLE: $crate::instance::TableSlot<$model> =
            $crate::instance::TableSlot::new();

        #[allow(missing_docs)]
        pub mod fmi2_exports {
            use super::*;
            use std::os::raw::c_char;
            use $crate::fmi2::export as x;
            use $crate::fmi2::ffi::*;
            use $crate::machine::Function as Fun;
            type M = $model;
            const CAPS: $crate::Capabilities = <M as $crate::Model>::CAPABILITIES;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                x::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                x::get_version()
            }

            $crate::fmi2_typed_symbols! {
                (fmi2GetReal, fmi2SetReal, fmi2Real, get_real, set_real)
                (fmi2GetInteger, fmi2SetInteger, fmi2Integer, get_integer, set_integer)
                (fmi2GetBoolean, fmi2SetBoolean, fmi2Boolean, get_boolean, set_boolean)
                (fmi2GetString, fmi2SetString, fmi2String, get_string, set_string)
            }

            $crate::fmi2_common_symbols!();
            $($interface)*
        }

        /// The FMI 3.0 functions (fmi3Functions.h), on the same instances' layer.
        #[allow(missing_docs)]
        pub mod fmi3_exports {
            use super::*;
            use std::os::raw::c_char;
            use $crate::fmi3::export as x3;
            use $crate::fmi3::ffi::*;
            use $crate::instance::Kind;
            use $crate::machine::{Function, Interface};
            type M = $model;
            const CAPS: $crate::Capabilities = <M as $crate::Model>::CAPABILITIES;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                x3::get_version()
            }

            $crate::fmi3_all_symbols!();
        }
    };
}
