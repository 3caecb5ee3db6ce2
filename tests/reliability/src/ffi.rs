//! The FMI 2.0 C types and the 34 function pointer types, declared from the standard's headers
//! (fmi2TypesPlatform.h, fmi2FunctionTypes.h): the tests use no FMU-side crate.

#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`.
pub type Env = *mut c_void;
/// `fmi2FMUstate`.
pub type FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Vr = c_uint;
/// `fmi2Status`.
pub type Status = c_int;
/// `fmi2String`.
pub type Str = *const c_char;

/// `fmi2OK`.
pub const OK: Status = 0;
/// `fmi2Warning`.
pub const WARNING: Status = 1;
/// `fmi2Discard`.
pub const DISCARD: Status = 2;
/// `fmi2Error`.
pub const ERROR: Status = 3;
/// `fmi2Fatal`.
pub const FATAL: Status = 4;
/// `fmi2Pending`.
pub const PENDING: Status = 5;

/// `fmi2ModelExchange`.
pub const MODEL_EXCHANGE: c_int = 0;
/// `fmi2CoSimulation`.
pub const CO_SIMULATION: c_int = 1;

/// `fmi2DoStepStatus`.
pub const DO_STEP_STATUS: c_int = 0;
/// `fmi2PendingStatus`.
pub const PENDING_STATUS: c_int = 1;
/// `fmi2LastSuccessfulTime`.
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
/// `fmi2Terminated`.
pub const TERMINATED: c_int = 3;

/// Name of a status value, for reports.
pub fn status_name(s: Status) -> String {
    match s {
        OK => "OK".into(),
        WARNING => "Warning".into(),
        DISCARD => "Discard".into(),
        ERROR => "Error".into(),
        FATAL => "Fatal".into(),
        PENDING => "Pending".into(),
        other => format!("status({other})"),
    }
}

/// `fmi2CallbackLogger` (C-variadic).
pub type LoggerFn = unsafe extern "C" fn(Env, Str, Status, Str, Str, ...);
/// `fmi2CallbackAllocateMemory`.
pub type AllocateFn = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub type FreeFn = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`.
pub type StepFinishedFn = unsafe extern "C" fn(Env, Status);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory`.
    pub allocate_memory: Option<AllocateFn>,
    /// `freeMemory`.
    pub free_memory: Option<FreeFn>,
    /// `stepFinished`.
    pub step_finished: Option<StepFinishedFn>,
    /// `componentEnvironment`.
    pub component_environment: Env,
}

/// `fmi2GetTypesPlatform` / `fmi2GetVersion`.
pub type GetStringFn = unsafe extern "C" fn() -> Str;
/// `fmi2SetDebugLogging`.
pub type SetDebugLoggingFn = unsafe extern "C" fn(Component, c_int, usize, *const Str) -> Status;
/// `fmi2Instantiate`.
pub type InstantiateFn =
    unsafe extern "C" fn(Str, c_int, Str, Str, *const CallbackFunctions, c_int, c_int) -> Component;
/// `fmi2FreeInstance`.
pub type FreeInstanceFn = unsafe extern "C" fn(Component);
/// `fmi2SetupExperiment`.
pub type SetupExperimentFn = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
/// Functions of a component only (`fmi2EnterInitializationMode`, ..., `fmi2CancelStep`).
pub type ComponentFn = unsafe extern "C" fn(Component) -> Status;
/// `fmi2GetReal`.
pub type GetRealFn = unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status;
/// `fmi2GetInteger` / `fmi2GetBoolean`.
pub type GetIntFn = unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status;
/// `fmi2GetString`.
pub type GetStrFn = unsafe extern "C" fn(Component, *const Vr, usize, *mut Str) -> Status;
/// `fmi2SetReal`.
pub type SetRealFn = unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> Status;
/// `fmi2SetInteger` / `fmi2SetBoolean`.
pub type SetIntFn = unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status;
/// `fmi2SetString`.
pub type SetStrFn = unsafe extern "C" fn(Component, *const Vr, usize, *const Str) -> Status;
/// `fmi2GetFMUstate` / `fmi2FreeFMUstate`.
pub type StatePtrFn = unsafe extern "C" fn(Component, *mut FmuState) -> Status;
/// `fmi2SetFMUstate`.
pub type SetStateFn = unsafe extern "C" fn(Component, FmuState) -> Status;
/// `fmi2SerializedFMUstateSize`.
pub type StateSizeFn = unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status;
/// `fmi2SerializeFMUstate`.
pub type SerializeFn = unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> Status;
/// `fmi2DeSerializeFMUstate`.
pub type DeserializeFn =
    unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> Status;
/// `fmi2GetDirectionalDerivative`.
pub type DirDerivFn = unsafe extern "C" fn(
    Component,
    *const Vr,
    usize,
    *const Vr,
    usize,
    *const f64,
    *mut f64,
) -> Status;
/// `fmi2SetRealInputDerivatives`.
pub type SetInputDerivFn =
    unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *const f64) -> Status;
/// `fmi2GetRealOutputDerivatives`.
pub type GetOutputDerivFn =
    unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> Status;
/// `fmi2DoStep`.
pub type DoStepFn = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
/// `fmi2GetStatus`.
pub type GetStatusFn = unsafe extern "C" fn(Component, c_int, *mut Status) -> Status;
/// `fmi2GetRealStatus`.
pub type GetRealStatusFn = unsafe extern "C" fn(Component, c_int, *mut f64) -> Status;
/// `fmi2GetIntegerStatus` / `fmi2GetBooleanStatus`.
pub type GetIntStatusFn = unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status;
/// `fmi2GetStringStatus`.
pub type GetStrStatusFn = unsafe extern "C" fn(Component, c_int, *mut Str) -> Status;

/// `fmi2SetTime`.
pub type SetTimeFn = unsafe extern "C" fn(Component, f64) -> Status;
/// `fmi2SetContinuousStates`.
pub type SetStatesFn = unsafe extern "C" fn(Component, *const f64, usize) -> Status;
/// `fmi2GetDerivatives`, `fmi2GetEventIndicators`, `fmi2GetContinuousStates`,
/// `fmi2GetNominalsOfContinuousStates`.
pub type GetVectorFn = unsafe extern "C" fn(Component, *mut f64, usize) -> Status;
/// `fmi2NewDiscreteStates`.
pub type NewDiscreteStatesFn = unsafe extern "C" fn(Component, *mut EventInfo) -> Status;
/// `fmi2CompletedIntegratorStep`.
pub type CompletedStepFn = unsafe extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> Status;

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
#[allow(missing_docs)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_of_continuous_states_changed: c_int,
    pub values_of_continuous_states_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}

/// The 34 FMI 2.0 Co-Simulation functions in the standard's order, then the 10 functions
/// only Model Exchange has.
pub const FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
];

/// Index of a function in [`FUNCTIONS`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
#[allow(missing_docs)]
pub enum F {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
}

impl F {
    /// The C name.
    pub fn name(self) -> &'static str {
        FUNCTIONS[self as usize]
    }
}
