//! The FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h), declared by hand.

#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance pointer handed to the master.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer, passed back to the logger unchanged.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (`int`: any non-zero value is true).
pub type fmi2Boolean = c_int;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Status` (an `int` enum).
pub type fmi2Status = c_int;
/// `fmi2Type` (an `int` enum).
pub type fmi2Type = c_int;
/// `fmi2StatusKind` (an `int` enum).
pub type fmi2StatusKind = c_int;

/// `fmi2OK`.
pub const FMI2_OK: fmi2Status = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: fmi2Status = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: fmi2Status = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: fmi2Status = 4;

/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2CallbackLogger` (variadic: always called with a `"%s"` format).
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory` (never called: the FMU declares
/// `canNotUseMemoryManagementFunctions`).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory` (never called).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished` (never called: steps are synchronous).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// The master's logger.
    pub logger: fmi2CallbackLogger,
    /// Unused.
    pub allocate_memory: fmi2CallbackAllocateMemory,
    /// Unused.
    pub free_memory: fmi2CallbackFreeMemory,
    /// Unused.
    pub step_finished: fmi2StepFinished,
    /// Passed back to the logger.
    pub component_environment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (Model Exchange, `fmi2NewDiscreteStates`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    /// Another `fmi2NewDiscreteStates` call is needed.
    pub new_discrete_states_needed: fmi2Boolean,
    /// The FMU requests the end of the simulation.
    pub terminate_simulation: fmi2Boolean,
    /// The nominals of the continuous states changed.
    pub nominals_of_continuous_states_changed: fmi2Boolean,
    /// The continuous states changed at the event.
    pub values_of_continuous_states_changed: fmi2Boolean,
    /// `next_event_time` holds a time event.
    pub next_event_time_defined: fmi2Boolean,
    /// The next time event.
    pub next_event_time: fmi2Real,
}
