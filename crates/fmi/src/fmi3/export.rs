//! The FMI 3.0 C API (fmi3Functions.h): generic implementations of the fmi3 functions, thin
//! wrappers over the shared core ([`crate::calls`], [`crate::instance`]) that pass FMI 3.0's
//! function names and C types, beside [`crate::fmi2::export`].
//!
//! [`crate::export_fmu!`] instantiates these for one model as `#[no_mangle]` symbols beside
//! the fmi2 ones. Functions with the same meaning in both standards share their body in
//! [`crate::calls`]; every message is written with the FMI 3.0 names where it is made.

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::ffi::*;
pub use crate::calls::StateArray;
use crate::calls::{
    self, c_str, get_converted, interface_of, null_argument, set_converted, CInteger, ValueCount,
};
use crate::instance::{Instance, Kind, Logger, Status, TableSlot};
use crate::machine::{Function, Interface};
use crate::model::Model;
pub use crate::names::{DerivativeCall, FMI3_ADJOINT, FMI3_DIRECTIONAL};

/// `fmi3GetVersion`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// Logs through a bare FMI 3.0 callback (before an instance exists).
fn log_without_instance(
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    name: &str,
    message: &str,
) {
    Logger::new_fmi3(callback, environment, name, false).error(message);
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateCoSimulation`: checks the instance name
/// and the instantiation token (the FMI 2.0 GUID, same table hash) and makes an instance of
/// `interface`. `refusal` is a reason (given by the CS instantiate for options this FMU does
/// not support) to refuse after the logger exists.
///
/// # Safety
/// Strings NULL or NUL-terminated; the callback NULL or a valid `fmi3LogMessageCallback`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    table: &'static TableSlot<M>,
    function: &str,
    interface: Interface,
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    refusal: Option<String>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: caller contract.
        let name = unsafe { c_str(instance_name) }.unwrap_or_default();
        let log = Logger::new_fmi3(
            log_message,
            environment,
            if name.is_empty() { "?" } else { &name },
            logging_on != 0,
        );
        if name.is_empty() {
            log.error(&format!(
                "{function}: instanceName must be a non-empty string"
            ));
            return ptr::null_mut();
        }
        if let Some(why) = refusal {
            log.error(&format!("{function}: {why}"));
            return ptr::null_mut();
        }
        if interface == Interface::ModelExchange && !M::CAPABILITIES.model_exchange {
            log.error(&format!(
                "{function}: {} is a Co-Simulation FMU only",
                M::INFO.model_identifier
            ));
            return ptr::null_mut();
        }
        let table = table.table();
        let expected = table.guid().to_owned();
        // SAFETY: caller contract.
        match unsafe { c_str(token) } {
            Some(given) if given == expected => {}
            given => {
                log.error(&format!(
                    "{function}: wrong instantiationToken {}: this binary of {} has \
                     instantiationToken {expected} (modelDescription.xml and binary do not \
                     belong together)",
                    given.map_or("NULL".to_string(), |g| format!("'{g}'")),
                    M::INFO.model_identifier
                ));
                return ptr::null_mut();
            }
        }
        // SAFETY: caller contract. This FMU reads no resources.
        let resources = unsafe { c_str(resource_path) };
        let instance = Instance::<M>::new(log, &name, table, interface);
        instance.log.event(&format!(
            "instantiated {} as FMI 3.0 {} (instantiationToken {expected}), resources at {}",
            M::INFO.model_identifier,
            interface.name(),
            resources.as_deref().unwrap_or("(none)")
        ));
        calls::Component::boxed(instance)
    }));
    result.unwrap_or(ptr::null_mut())
}

/// The reason `fmi3InstantiateCoSimulation` refuses its options, if any.
pub fn co_simulation_refusal(
    event_mode_used: fmi3Boolean,
    n_required_intermediate: usize,
) -> Option<String> {
    if event_mode_used != 0 {
        return Some(
            "eventModeUsed is true, but this FMU has no event mode in Co-Simulation \
             (hasEventMode=\"false\"); instantiate with eventModeUsed = false"
                .into(),
        );
    }
    if n_required_intermediate != 0 {
        return Some(format!(
            "{n_required_intermediate} requiredIntermediateVariables, but this FMU has no \
             intermediate update (canReturnEarlyAfterIntermediateUpdate=\"false\"); pass none"
        ));
    }
    None
}

/// `fmi3InstantiateScheduledExecution`: not supported (returns NULL with the reason).
///
/// # Safety
/// As [`instantiate`].
pub unsafe fn instantiate_scheduled<M: Model>(
    instance_name: fmi3String,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: caller contract.
        let name = unsafe { c_str(instance_name) }.unwrap_or_else(|| "?".into());
        log_without_instance(
            log_message,
            environment,
            &name,
            &format!(
                "fmi3InstantiateScheduledExecution: {} does not support scheduled execution \
                 (no <ScheduledExecution> in modelDescription.xml); use Co-Simulation or Model \
                 Exchange",
                M::INFO.model_identifier
            ),
        );
    }));
    ptr::null_mut()
}

/// `fmi3EnterInitializationMode`: the experiment (FMI 2.0's `fmi2SetupExperiment`) and the
/// mode change in one call.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    let f = "fmi3EnterInitializationMode";
    unsafe {
        calls::call::<M>(c, f, Function::EnterInitializationMode, |inst| {
            let status =
                inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time));
            if status != Status::Ok {
                return status;
            }
            inst.enter_initialization_mode()
        })
    }
    .raw()
}

/// `fmi3EnterEventMode`: ME only (CS has no event mode here).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    let f = "fmi3EnterEventMode";
    unsafe {
        if interface_of::<M>(c) == Some(Interface::CoSimulation) {
            return unsupported::<M>(
                c,
                f,
                "this FMU has no event mode in Co-Simulation (hasEventMode=\"false\")",
            );
        }
        calls::call::<M>(c, f, Function::EnterEventMode, |_| Status::Ok).raw()
    }
}

/// The FMI 3.0 functions without arguments beyond the instance, by name and state-machine
/// entry, and what they do.
macro_rules! plain_calls {
    ($( $(#[$doc:meta])* $name:ident = $c_name:literal, $which:ident, |$inst:ident| $body:expr; )*) => {$(
        $(#[$doc])*
        ///
        /// # Safety
        /// FMI 3.0 argument contract.
        pub unsafe fn $name<M: Model>(c: fmi3Instance) -> fmi3Status {
            unsafe { calls::call::<M>(c, $c_name, Function::$which, |$inst: &mut Instance<M>| $body) }.raw()
        }
    )*};
}

plain_calls! {
    /// `fmi3ExitInitializationMode`.
    exit_initialization_mode = "fmi3ExitInitializationMode", ExitInitializationMode, |i| i.exit_initialization_mode();
    /// `fmi3Terminate`.
    terminate = "fmi3Terminate", Terminate, |i| i.terminate();
    /// `fmi3Reset`.
    reset = "fmi3Reset", Reset, |i| i.reset();
    /// `fmi3EnterContinuousTimeMode` (ME).
    enter_continuous_time_mode = "fmi3EnterContinuousTimeMode", EnterContinuousTimeMode, |_i| Status::Ok;
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `c` is NULL or a live instance of model `M`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    unsafe { calls::free_instance::<M>(c) }
}

/// Refuses a function of the FMI 3.0 API this FMU does not support, with the reason.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, function: &str, why: &str) -> fmi3Status {
    unsafe { calls::unsupported::<M>(c, function, Function::Unsupported, why) }.raw()
}

/// True if every value reference is a scalar of the table (no FMI 3.0-only variable): the
/// common case of the Float64 getter and setter, one value per reference.
fn table_scalars(inst: &Instance<impl Model>, vrs: &[u32]) -> bool {
    let n_table = inst.table.vars.len() as u32;
    vrs.iter().all(|&v| v < n_table)
}

/// `fmi3GetFloat64`: table variables through the shared getter; `time`, `event_indicators`
/// and the arrays ([`super::Fmi3Extras`]) here.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    let f = "fmi3GetFloat64";
    let count = ValueCount::Declared(n_values);
    let body = |inst: &mut Instance<M>, vrs: &[u32], out: &mut [f64]| {
        if table_scalars(inst, vrs) {
            // Only scalars of the table: the common case.
            return inst.get(f, Kind::Real, vrs, out);
        }
        let table = inst.table.clone();
        let extras = &table.fmi3;
        let mut at = 0;
        for &v in vrs {
            let n = extras.size(v);
            let slot = &mut out[at..at + n];
            let status = if v == extras.time {
                slot[0] = inst.time();
                Status::Ok
            } else if extras.event_indicators.is_some_and(|(ei, _)| ei == v) {
                inst.event_indicators_for(f, slot)
            } else if let Some(a) = extras.array(v) {
                // The elements, one scalar get each (they are consecutive in the table).
                let mut status = Status::Ok;
                for (k, x) in slot.iter_mut().enumerate() {
                    let element = (a.first + k) as u32;
                    status = inst.get(f, Kind::Real, &[element], std::slice::from_mut(x));
                    if status != Status::Ok {
                        break;
                    }
                }
                status
            } else {
                inst.get(f, Kind::Real, &[v], slot)
            };
            if status != Status::Ok {
                return status;
            }
            at += n;
        }
        Status::Ok
    };
    unsafe { calls::access::<M, _>(c, f, Function::Get, vr, nvr, values, count, body) }.raw()
}

/// `fmi3SetFloat64`.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    let f = "fmi3SetFloat64";
    let count = ValueCount::Declared(n_values);
    let body = |inst: &mut Instance<M>, vrs: &[u32], values: &[f64]| {
        if table_scalars(inst, vrs) {
            return inst.set(f, Kind::Real, vrs, values);
        }
        // FMI 3.0-only value references: arrays expand to their elements (then all or
        // nothing, as for scalars); `time` and `event_indicators` are not settable.
        let table = inst.table.clone();
        let extras = &table.fmi3;
        let mut elements = Vec::with_capacity(values.len());
        for &v in vrs {
            if v == extras.time || extras.event_indicators.is_some_and(|(ei, _)| ei == v) {
                let name = if v == extras.time {
                    super::TIME_NAME
                } else {
                    super::EVENT_INDICATORS_NAME
                };
                return inst.log.error(&format!(
                    "{f}: cannot set '{name}' (value reference {v}): it is calculated by the \
                     FMU; nothing was set"
                ));
            }
            match extras.array(v) {
                Some(a) => elements.extend((a.first..a.first + a.len()).map(|e| e as u32)),
                None => elements.push(v),
            }
        }
        inst.set(f, Kind::Real, &elements, values)
    };
    unsafe { calls::access::<M, _>(c, f, Function::Set, vr, nvr, values, count, body) }.raw()
}

/// `fmi3GetInt32` (Integer variables), `fmi3GetInt64` (Enumerations), `fmi3GetBoolean`:
/// values converted in stack chunks (no allocation).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_integers<M: Model, T: CInteger>(
    c: fmi3Instance,
    f: &str,
    kind: Kind,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> fmi3Status {
    let count = ValueCount::Declared(n_values);
    let body =
        |inst: &mut Instance<M>, vrs: &[u32], out: &mut [T]| get_converted(inst, f, kind, vrs, out);
    unsafe { calls::access::<M, _>(c, f, Function::Get, vr, nvr, values, count, body) }.raw()
}

/// `fmi3SetInt32`, `fmi3SetInt64`, `fmi3SetBoolean`: all or nothing, no allocation.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_integers<M: Model, T: CInteger>(
    c: fmi3Instance,
    f: &str,
    kind: Kind,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> fmi3Status {
    let count = ValueCount::Declared(n_values);
    let which = Function::SetDiscrete;
    unsafe {
        calls::access::<M, _>(c, f, which, vr, nvr, values, count, |inst, vrs, values| {
            set_converted(inst, f, kind, vrs, values)
        })
    }
    .raw()
}

/// The getters and setters of the types no variable of this FMU has (Float32, Int8, UInt8,
/// Int16, UInt16, UInt32, UInt64, String, Binary, Clock): `nValueReferences = 0` is fine,
/// any value reference is refused with its type.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn no_such_type<M: Model>(
    c: fmi3Instance,
    f: &str,
    set: bool,
    type_name: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    let which = if set {
        Function::SetDiscrete
    } else {
        Function::Get
    };
    let what = format!(
        "{type_name} variable (this FMU has none: its variables are Float64, Int32, Boolean and \
         Enumeration)"
    );
    let unread = std::ptr::null::<u8>();
    let body =
        |inst: &mut Instance<M>, vrs: &[u32], _: &[u8]| calls::no_such_type(inst, f, vrs, &what);
    let count = ValueCount::Unread;
    unsafe { calls::access::<M, _>(c, f, which, vr, nvr, unread, count, body) }.raw()
}

/// `fmi3GetDirectionalDerivative` (`call` is [`FMI3_DIRECTIONAL`]: `sensitivity = J seed`)
/// and `fmi3GetAdjointDerivative` ([`FMI3_ADJOINT`]: `sensitivity = J^T seed`), with the
/// model's exact partials.
///
/// # Safety
/// FMI 3.0 argument contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_derivative<M: Model>(
    c: fmi3Instance,
    call: &DerivativeCall,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    unsafe {
        calls::derivative::<M>(
            c,
            call,
            unknowns,
            n_unknowns,
            knowns,
            n_knowns,
            seed,
            n_seed,
            sensitivity,
            n_sensitivity,
        )
    }
    .raw()
}

/// `fmi3GetFMUState`: reuses `*state` when it is a state of this FMU.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { calls::get_fmu_state::<M>(c, "fmi3GetFMUState", state) }.raw()
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    unsafe { calls::set_fmu_state::<M>(c, "fmi3SetFMUState", state) }.raw()
}

/// `fmi3FreeFMUState`: accepts NULL and sets `*state = NULL`; a bare handle of this instance
/// (fmusim 0.0.39) is freed with `fmi3Warning` (`calls::free_fmu_state`).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { calls::free_fmu_state::<M>(c, "fmi3FreeFMUState", state) }.raw()
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let f = "fmi3SerializedFMUStateSize";
    unsafe { calls::serialized_fmu_state_size::<M>(c, f, state, size) }.raw()
}

/// `fmi3SerializeFMUState`.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    serialized: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let f = "fmi3SerializeFMUState";
    unsafe { calls::serialize_fmu_state::<M>(c, f, state, serialized, size) }.raw()
}

/// `fmi3DeserializeFMUState`: reuses `*state` when it is a state of this FMU, else returns a
/// new one.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    serialized: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    let f = "fmi3DeserializeFMUState";
    unsafe { calls::de_serialize_fmu_state::<M>(c, f, serialized, size, state) }.raw()
}

/// `fmi3SetTime` (ME).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_time<M: Model>(c: fmi3Instance, t: fmi3Float64) -> fmi3Status {
    unsafe { calls::call::<M>(c, "fmi3SetTime", Function::SetTime, |inst| inst.set_time(t)) }.raw()
}

/// `fmi3SetContinuousStates(instance, continuousStates, nContinuousStates)` (ME).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    let f = "fmi3SetContinuousStates";
    unsafe { calls::set_continuous_states::<M>(c, f, "continuousStates", x, nx) }.raw()
}

/// `fmi3GetContinuousStateDerivatives`, `fmi3GetContinuousStates`,
/// `fmi3GetNominalsOfContinuousStates`, `fmi3GetEventIndicators` (ME).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_state_array<M: Model>(
    c: fmi3Instance,
    which: StateArray,
    out: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    // fmi3Functions.h: derivatives[], continuousStates[], nominals[], eventIndicators[].
    let (f, array) = match which {
        StateArray::Derivatives => ("fmi3GetContinuousStateDerivatives", "derivatives"),
        StateArray::States => ("fmi3GetContinuousStates", "continuousStates"),
        StateArray::Nominals => ("fmi3GetNominalsOfContinuousStates", "nominals"),
        StateArray::EventIndicators => ("fmi3GetEventIndicators", "eventIndicators"),
    };
    unsafe { calls::get_state_array::<M>(c, f, array, which, out, n) }.raw()
}

/// `fmi3UpdateDiscreteStates` (ME): the model updates its discrete state; no further
/// iteration, no time events, states and nominals unchanged.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    let f = "fmi3UpdateDiscreteStates";
    unsafe {
        calls::call::<M>(c, f, Function::NewDiscreteStates, |inst| {
            for (p, name) in [
                (discrete_states_need_update, "discreteStatesNeedUpdate"),
                (terminate_simulation, "terminateSimulation"),
                (nominals_changed, "nominalsOfContinuousStatesChanged"),
                (values_changed, "valuesOfContinuousStatesChanged"),
                (next_event_time_defined, "nextEventTimeDefined"),
            ] {
                if p.is_null() {
                    return null_argument(inst, f, name);
                }
            }
            if next_event_time.is_null() {
                return null_argument(inst, f, "nextEventTime");
            }
            let status = inst.new_discrete_states();
            *discrete_states_need_update = FMI3_FALSE;
            *terminate_simulation = FMI3_FALSE;
            *nominals_changed = FMI3_FALSE;
            *values_changed = FMI3_FALSE;
            *next_event_time_defined = FMI3_FALSE;
            *next_event_time = 0.0;
            status
        })
    }
    .raw()
}

/// `fmi3CompletedIntegratorStep` (ME): never asks for an event or termination.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    _no_set_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    let f = "fmi3CompletedIntegratorStep";
    unsafe {
        calls::completed_integrator_step::<M, fmi3Boolean>(
            c,
            f,
            enter_event_mode,
            terminate_simulation,
            FMI3_FALSE,
        )
    }
    .raw()
}

/// The two ME size queries.
#[derive(Clone, Copy, Debug)]
pub enum Count {
    /// `fmi3GetNumberOfContinuousStates`.
    ContinuousStates,
    /// `fmi3GetNumberOfEventIndicators`.
    EventIndicators,
}

/// `fmi3GetNumberOfContinuousStates`, `fmi3GetNumberOfEventIndicators` (ME).
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_number_of<M: Model>(c: fmi3Instance, which: Count, n: *mut usize) -> fmi3Status {
    let f = match which {
        Count::ContinuousStates => "fmi3GetNumberOfContinuousStates",
        Count::EventIndicators => "fmi3GetNumberOfEventIndicators",
    };
    unsafe {
        calls::call::<M>(c, f, Function::GetNumberOf, |inst| {
            if n.is_null() {
                return null_argument(inst, f, "the count");
            }
            *n = match which {
                Count::ContinuousStates => inst.table.n_states,
                Count::EventIndicators => inst.table.n_event_indicators,
            };
            Status::Ok
        })
    }
    .raw()
}

/// `fmi3DoStep` (CS): the FMI 2.0 step; never needs event handling, never terminates or
/// returns early; `lastSuccessfulTime` is the FMU's time afterwards (the step's end, or its
/// start when the step was refused or failed).
///
/// # Safety
/// FMI 3.0 argument contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_time: fmi3Float64,
    step: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let f = "fmi3DoStep";
    unsafe {
        calls::call::<M>(c, f, Function::DoStep, |inst| {
            if event_handling_needed.is_null() {
                return null_argument(inst, f, "eventHandlingNeeded");
            }
            if terminate_simulation.is_null() {
                return null_argument(inst, f, "terminateSimulation");
            }
            if early_return.is_null() {
                return null_argument(inst, f, "earlyReturn");
            }
            if last_successful_time.is_null() {
                return null_argument(inst, f, "lastSuccessfulTime");
            }
            let status = inst.do_step(current_time, step);
            *event_handling_needed = FMI3_FALSE;
            *terminate_simulation = FMI3_FALSE;
            *early_return = FMI3_FALSE;
            *last_successful_time = inst.time();
            status
        })
    }
    .raw()
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let f = "fmi3SetDebugLogging";
    unsafe { calls::set_debug_logging::<M>(c, f, logging_on != 0, n_categories, categories) }.raw()
}

/// Defines the exported FMI 3.0 symbols, one per line (as [`crate::fmi2_symbols!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_symbols {
    ($( $name:ident ( $($arg:ident : $ty:ty),* ) -> $ret:ty = $body:expr; )*) => {
        $crate::fmi2_symbols! { $( $name ( $($arg : $ty),* ) -> $ret = $body; )* }
    };
}

/// Every function of fmi3Functions.h: common, Model Exchange, Co-Simulation, and scheduled
/// execution's `fmi3ActivateModelPartition` (refused: importers load every symbol). Expanded inside
/// [`crate::export_fmu!`]'s `fmi3_exports` module, where `M`, `x3`, `CAPS` and
/// `SHARED_TABLE` are defined.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_all_symbols {
    () => {
        $crate::fmi3_symbols! {
            fmi3SetDebugLogging(c: fmi3Instance, on: fmi3Boolean, n: usize, cats: *const fmi3String) -> fmi3Status = x3::set_debug_logging::<M>(c, on, n, cats);
            fmi3InstantiateModelExchange(name: fmi3String, token: fmi3String, resources: fmi3String, _visible: fmi3Boolean, logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback) -> fmi3Instance = x3::instantiate::<M>(&SHARED_TABLE, "fmi3InstantiateModelExchange", Interface::ModelExchange, name, token, resources, logging_on, env, log, None);
            fmi3InstantiateCoSimulation(name: fmi3String, token: fmi3String, resources: fmi3String, _visible: fmi3Boolean, logging_on: fmi3Boolean, event_mode_used: fmi3Boolean, _early_return_allowed: fmi3Boolean, _required: *const fmi3ValueReference, n_required: usize, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, _update: fmi3IntermediateUpdateCallback) -> fmi3Instance = x3::instantiate::<M>(&SHARED_TABLE, "fmi3InstantiateCoSimulation", Interface::CoSimulation, name, token, resources, logging_on, env, log, x3::co_simulation_refusal(event_mode_used, n_required));
            fmi3InstantiateScheduledExecution(name: fmi3String, _token: fmi3String, _resources: fmi3String, _visible: fmi3Boolean, _logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, _clock: fmi3ClockUpdateCallback, _lock: fmi3LockPreemptionCallback, _unlock: fmi3UnlockPreemptionCallback) -> fmi3Instance = x3::instantiate_scheduled::<M>(name, env, log);
            fmi3FreeInstance(c: fmi3Instance) -> () = x3::free_instance::<M>(c);
            fmi3EnterInitializationMode(c: fmi3Instance, tol_defined: fmi3Boolean, tol: fmi3Float64, start: fmi3Float64, stop_defined: fmi3Boolean, stop: fmi3Float64) -> fmi3Status = x3::enter_initialization_mode::<M>(c, tol_defined, tol, start, stop_defined, stop);
            fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status = x3::exit_initialization_mode::<M>(c);
            fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status = x3::enter_event_mode::<M>(c);
            fmi3Terminate(c: fmi3Instance) -> fmi3Status = x3::terminate::<M>(c);
            fmi3Reset(c: fmi3Instance) -> fmi3Status = x3::reset::<M>(c);
            fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *mut fmi3Float64, nv: usize) -> fmi3Status = x3::get_float64::<M>(c, vr, n, v, nv);
            fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *const fmi3Float64, nv: usize) -> fmi3Status = x3::set_float64::<M>(c, vr, n, v, nv);
            fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *mut fmi3Int32, nv: usize) -> fmi3Status = x3::get_integers::<M, fmi3Int32>(c, "fmi3GetInt32", Kind::Int32, vr, n, v, nv);
            fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *const fmi3Int32, nv: usize) -> fmi3Status = x3::set_integers::<M, fmi3Int32>(c, "fmi3SetInt32", Kind::Int32, vr, n, v, nv);
            fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *mut fmi3Int64, nv: usize) -> fmi3Status = x3::get_integers::<M, fmi3Int64>(c, "fmi3GetInt64", Kind::Int64, vr, n, v, nv);
            fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *const fmi3Int64, nv: usize) -> fmi3Status = x3::set_integers::<M, fmi3Int64>(c, "fmi3SetInt64", Kind::Int64, vr, n, v, nv);
            fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *mut fmi3Boolean, nv: usize) -> fmi3Status = x3::get_integers::<M, fmi3Boolean>(c, "fmi3GetBoolean", Kind::Boolean, vr, n, v, nv);
            fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, v: *const fmi3Boolean, nv: usize) -> fmi3Status = x3::set_integers::<M, fmi3Boolean>(c, "fmi3SetBoolean", Kind::Boolean, vr, n, v, nv);
            fmi3GetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3Float32, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetFloat32", false, "Float32", vr, n);
            fmi3SetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3Float32, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetFloat32", true, "Float32", vr, n);
            fmi3GetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3Int8, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetInt8", false, "Int8", vr, n);
            fmi3SetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3Int8, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetInt8", true, "Int8", vr, n);
            fmi3GetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3UInt8, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetUInt8", false, "UInt8", vr, n);
            fmi3SetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3UInt8, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetUInt8", true, "UInt8", vr, n);
            fmi3GetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3Int16, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetInt16", false, "Int16", vr, n);
            fmi3SetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3Int16, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetInt16", true, "Int16", vr, n);
            fmi3GetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3UInt16, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetUInt16", false, "UInt16", vr, n);
            fmi3SetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3UInt16, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetUInt16", true, "UInt16", vr, n);
            fmi3GetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3UInt32, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetUInt32", false, "UInt32", vr, n);
            fmi3SetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3UInt32, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetUInt32", true, "UInt32", vr, n);
            fmi3GetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3UInt64, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetUInt64", false, "UInt64", vr, n);
            fmi3SetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3UInt64, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetUInt64", true, "UInt64", vr, n);
            fmi3GetString(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3String, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetString", false, "String", vr, n);
            fmi3SetString(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3String, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetString", true, "String", vr, n);
            fmi3GetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _sizes: *mut usize, _v: *mut fmi3Binary, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetBinary", false, "Binary", vr, n);
            fmi3SetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _sizes: *const usize, _v: *const fmi3Binary, _nv: usize) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetBinary", true, "Binary", vr, n);
            fmi3GetClock(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *mut fmi3Clock) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3GetClock", false, "Clock", vr, n);
            fmi3SetClock(c: fmi3Instance, vr: *const fmi3ValueReference, n: usize, _v: *const fmi3Clock) -> fmi3Status = x3::no_such_type::<M>(c, "fmi3SetClock", true, "Clock", vr, n);
            fmi3GetNumberOfVariableDependencies(c: fmi3Instance, _vr: fmi3ValueReference, _n: *mut usize) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies is false: the dependencies are in <ModelStructure>");
            fmi3GetVariableDependencies(c: fmi3Instance, _dependent: fmi3ValueReference, _ed: *mut usize, _independents: *mut fmi3ValueReference, _ei: *mut usize, _kinds: *mut fmi3DependencyKind, _n: usize) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetVariableDependencies", "providesPerElementDependencies is false: the dependencies are in <ModelStructure>");
            fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status = x3::get_fmu_state::<M>(c, s);
            fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status = x3::set_fmu_state::<M>(c, s);
            fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status = x3::free_fmu_state::<M>(c, s);
            fmi3SerializedFMUStateSize(c: fmi3Instance, s: fmi3FMUState, size: *mut usize) -> fmi3Status = x3::serialized_fmu_state_size::<M>(c, s, size);
            fmi3SerializeFMUState(c: fmi3Instance, s: fmi3FMUState, bytes: *mut fmi3Byte, size: usize) -> fmi3Status = x3::serialize_fmu_state::<M>(c, s, bytes, size);
            fmi3DeserializeFMUState(c: fmi3Instance, bytes: *const fmi3Byte, size: usize, s: *mut fmi3FMUState) -> fmi3Status = x3::deserialize_fmu_state::<M>(c, bytes, size, s);
            fmi3GetDirectionalDerivative(c: fmi3Instance, unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sens: *mut fmi3Float64, n_sens: usize) -> fmi3Status = x3::get_derivative::<M>(c, &x3::FMI3_DIRECTIONAL, unknowns, n_unknowns, knowns, n_knowns, seed, n_seed, sens, n_sens);
            fmi3GetAdjointDerivative(c: fmi3Instance, unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sens: *mut fmi3Float64, n_sens: usize) -> fmi3Status = x3::get_derivative::<M>(c, &x3::FMI3_ADJOINT, unknowns, n_unknowns, knowns, n_knowns, seed, n_seed, sens, n_sens);
            fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status = x3::unsupported::<M>(c, "fmi3EnterConfigurationMode", "this FMU has no structural parameters");
            fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status = x3::unsupported::<M>(c, "fmi3ExitConfigurationMode", "this FMU has no structural parameters");
            fmi3GetIntervalDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _i: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetIntervalDecimal", "this FMU has no clocks");
            fmi3GetIntervalFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetIntervalFraction", "this FMU has no clocks");
            fmi3GetShiftDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _s: *mut fmi3Float64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetShiftDecimal", "this FMU has no clocks");
            fmi3GetShiftFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetShiftFraction", "this FMU has no clocks");
            fmi3SetIntervalDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _i: *const fmi3Float64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3SetIntervalDecimal", "this FMU has no clocks");
            fmi3SetIntervalFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3SetIntervalFraction", "this FMU has no clocks");
            fmi3SetShiftDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _s: *const fmi3Float64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3SetShiftDecimal", "this FMU has no clocks");
            fmi3SetShiftFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3SetShiftFraction", "this FMU has no clocks");
            fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status = x3::unsupported::<M>(c, "fmi3EvaluateDiscreteStates", "this FMU has no clocks and no event mode in Co-Simulation");
            fmi3UpdateDiscreteStates(c: fmi3Instance, need: *mut fmi3Boolean, term: *mut fmi3Boolean, nominals: *mut fmi3Boolean, values: *mut fmi3Boolean, defined: *mut fmi3Boolean, next: *mut fmi3Float64) -> fmi3Status = x3::update_discrete_states::<M>(c, need, term, nominals, values, defined, next);
            // Model Exchange.
            fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status = x3::enter_continuous_time_mode::<M>(c);
            fmi3CompletedIntegratorStep(c: fmi3Instance, no_prior: fmi3Boolean, enter: *mut fmi3Boolean, term: *mut fmi3Boolean) -> fmi3Status = x3::completed_integrator_step::<M>(c, no_prior, enter, term);
            fmi3SetTime(c: fmi3Instance, t: fmi3Float64) -> fmi3Status = x3::set_time::<M>(c, t);
            fmi3SetContinuousStates(c: fmi3Instance, xs: *const fmi3Float64, nx: usize) -> fmi3Status = x3::set_continuous_states::<M>(c, xs, nx);
            fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut fmi3Float64, nx: usize) -> fmi3Status = x3::get_state_array::<M>(c, x3::StateArray::Derivatives, dx, nx);
            fmi3GetEventIndicators(c: fmi3Instance, z: *mut fmi3Float64, nz: usize) -> fmi3Status = x3::get_state_array::<M>(c, x3::StateArray::EventIndicators, z, nz);
            fmi3GetContinuousStates(c: fmi3Instance, xs: *mut fmi3Float64, nx: usize) -> fmi3Status = x3::get_state_array::<M>(c, x3::StateArray::States, xs, nx);
            fmi3GetNominalsOfContinuousStates(c: fmi3Instance, xn: *mut fmi3Float64, nx: usize) -> fmi3Status = x3::get_state_array::<M>(c, x3::StateArray::Nominals, xn, nx);
            fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut usize) -> fmi3Status = x3::get_number_of::<M>(c, x3::Count::EventIndicators, n);
            fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut usize) -> fmi3Status = x3::get_number_of::<M>(c, x3::Count::ContinuousStates, n);
            // Co-Simulation.
            fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status = x3::unsupported::<M>(c, "fmi3EnterStepMode", "this FMU has no event mode in Co-Simulation: it is in Step Mode after fmi3ExitInitializationMode");
            fmi3GetOutputDerivatives(c: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _orders: *const fmi3Int32, _v: *mut fmi3Float64, _nv: usize) -> fmi3Status = x3::unsupported::<M>(c, "fmi3GetOutputDerivatives", if CAPS.max_output_derivative_order == 0 { "maxOutputDerivativeOrder is 0" } else { "internal error" });
            // Scheduled execution (never instantiated: fmi3InstantiateScheduledExecution
            // refuses; importers such as fmpy load every symbol of the header).
            fmi3ActivateModelPartition(c: fmi3Instance, _clock: fmi3ValueReference, _t: fmi3Float64) -> fmi3Status = x3::unsupported::<M>(c, "fmi3ActivateModelPartition", "this FMU has no scheduled execution");
            fmi3DoStep(c: fmi3Instance, t: fmi3Float64, h: fmi3Float64, no_prior: fmi3Boolean, event: *mut fmi3Boolean, term: *mut fmi3Boolean, early: *mut fmi3Boolean, last: *mut fmi3Float64) -> fmi3Status = x3::do_step::<M>(c, t, h, no_prior, event, term, early, last);
        }
    };
}
