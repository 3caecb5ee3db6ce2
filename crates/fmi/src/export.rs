//! The C side: generic implementations of the 34 FMI 2.0 Co-Simulation functions.
//!
//! [`crate::export_fmu!`] instantiates these for one model as `#[no_mangle]` symbols. Each
//! function checks its pointers, runs inside `catch_unwind` (a panic becomes `fmi2Fatal` and a
//! logged message, never an unwind into the master), checks the state machine mask, and hands
//! safe slices and strings to [`Instance`].

use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use crate::ffi::*;
use crate::instance::{Instance, Kind, Logger, Snapshot, StateList, Status, TableSlot};
use crate::machine::{Function, Interface};
use crate::model::Model;

const COMPONENT_MAGIC: u64 = 0x5345_4154_5649_4232; // "SEATVIB2"
const STATE_MAGIC: u64 = 0x5345_4154_5354_4154; // "SEATSTAT"

/// FNV-1a of a byte string, at compile time.
const fn const_fnv1a64(bytes: &[u8]) -> u64 {
    let mut h = crate::vars::FNV_OFFSET;
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// Per-model magic numbers: a component or FMU state of another seatvib FMU loaded in the same
/// process is recognised as foreign instead of being read as the wrong type.
trait Magic {
    const COMPONENT: u64;
    const STATE: u64;
}

impl<M: Model> Magic for M {
    const COMPONENT: u64 = COMPONENT_MAGIC ^ const_fnv1a64(M::INFO.model_identifier.as_bytes());
    const STATE: u64 = STATE_MAGIC ^ const_fnv1a64(M::INFO.model_identifier.as_bytes());
}

/// What an `fmi2Component` points to. `repr(C)`: the magic is the first field whatever `M`.
#[repr(C)]
pub struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
}

impl<M: Model> Component<M> {
    /// Boxes a new instance as the pointer handed to the master (`fmi2Component`,
    /// `fmi3Instance`).
    pub(crate) fn boxed(instance: Instance<M>) -> fmi2Component {
        Box::into_raw(Box::new(Component {
            magic: <M as Magic>::COMPONENT,
            instance,
        })) as fmi2Component
    }
}

/// The interface of the instance behind `c`, or `None` for NULL or a pointer that is not a
/// live component of model `M` (what [`with_instance`] would refuse).
///
/// # Safety
/// `c` must be NULL or a pointer returned by an instantiate function of `M` and not yet freed.
pub(crate) unsafe fn interface_of<M: Model>(c: fmi2Component) -> Option<Interface> {
    if c.is_null() {
        return None;
    }
    // SAFETY: caller contract.
    let component = unsafe { &*(c as *const Component<M>) };
    (component.magic == <M as Magic>::COMPONENT).then(|| component.instance.interface())
}

/// What an `fmi2FMUstate` points to. `repr(C)`: the magic is the first field whatever `M`.
#[repr(C)]
pub struct StateBox<M: Model> {
    magic: u64,
    snapshot: Snapshot<M>,
    /// The instance that owns this state (frees it at `fmi2FreeInstance` unless freed before).
    owner: StateList,
    /// Serialized bytes of `snapshot`, cached between `fmi2SerializedFMUstateSize` and
    /// `fmi2SerializeFMUstate`.
    serialized: Option<Vec<u8>>,
}

pub(crate) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `body` on the instance behind `c` after the NULL, magic and state checks.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `instantiate::<M>` and not yet freed.
pub(crate) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &str,
    which: Function,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2Status {
    if c.is_null() {
        return FMI2_ERROR;
    }
    // SAFETY: non-NULL component pointers come from `instantiate::<M>` (caller contract).
    let component = unsafe { &mut *(c as *mut Component<M>) };
    if component.magic != <M as Magic>::COMPONENT {
        return FMI2_ERROR;
    }
    let instance = &mut component.instance;
    let result = catch_unwind(AssertUnwindSafe(|| {
        if instance.log.tracing() {
            instance.log.trace(function);
        }
        match instance.allowed(function, which) {
            Ok(()) => {
                let status = body(instance);
                if status <= Status::Warning {
                    instance.advance(which);
                }
                status
            }
            Err(status) => status,
        }
    }));
    match result {
        Ok(status) => status.raw(),
        Err(payload) => {
            instance.set_fatal();
            let text = panic_text(payload.as_ref());
            instance
                .log
                .fatal(&format!("{function}: internal error (panic): {text}"))
                .raw()
        }
    }
}

/// Builds a slice from a C array, allowing NULL when `n == 0`.
///
/// # Safety
/// When `n > 0` and `p` is not NULL, `p` must point to `n` valid elements.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: caller contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Mutable counterpart of [`slice`].
///
/// # Safety
/// When `n > 0` and `p` is not NULL, `p` must point to `n` valid, writable elements.
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: caller contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(crate) fn null_argument(instance: &Instance<impl Model>, function: &str, name: &str) -> Status {
    instance
        .log
        .error(&format!("{function}: argument {name} must not be NULL"))
}

/// Reads a C string (NULL gives `None`; invalid UTF-8 is replaced).
///
/// # Safety
/// `s` must be NULL or a NUL-terminated string.
pub(crate) unsafe fn c_str(s: *const c_char) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: caller contract.
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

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
/// type's one table registration (see [`export_fmu!`]).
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
    if c.is_null() {
        return;
    }
    // SAFETY: caller contract.
    let component = unsafe { &mut *(c as *mut Component<M>) };
    if component.magic != <M as Magic>::COMPONENT {
        return;
    }
    component.magic = 0;
    // The FMU states the master did not free: they are the instance's allocations too.
    let slot = component.instance.table.slot();
    for address in component.instance.states.take_all() {
        slot.remove_state(address);
        let state = address as *mut StateBox<M>;
        // SAFETY: recorded when made by Box::into_raw below and removed when freed, so this
        // is a live state of this FMU.
        unsafe { (*state).magic = 0 };
        // SAFETY: as above; not referenced afterwards.
        let boxed = unsafe { Box::from_raw(state) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
    }
    // SAFETY: allocated by Box::into_raw in `instantiate`; the magic guards a double free of a
    // still-mapped block.
    let boxed = unsafe { Box::from_raw(c as *mut Component<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// Boxes a new FMU state owned by `inst` and records it there.
fn new_state<M: Model>(inst: &Instance<M>, snapshot: Snapshot<M>) -> fmi2FMUstate {
    let boxed = Box::new(StateBox {
        magic: <M as Magic>::STATE,
        snapshot,
        owner: inst.states.clone(),
        serialized: None,
    });
    let raw = Box::into_raw(boxed);
    inst.states.add(raw as usize);
    inst.table.slot().add_state(raw as usize);
    raw as fmi2FMUstate
}

/// Makes `inst` the owner of a state it reuses (it may come from another instance of this
/// FMU): the state then lives as long as `inst` unless freed before.
fn take_over<M: Model>(inst: &Instance<M>, state: &mut StateBox<M>) {
    if !state.owner.same_owner(&inst.states) {
        let address = state as *mut StateBox<M> as usize;
        state.owner.remove(address);
        inst.states.add(address);
        state.owner = inst.states.clone();
    }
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
    unsafe {
        with_instance::<M>(c, f, Function::SetDebugLogging, |inst| {
            let Some(list) = slice(categories, n_categories) else {
                return null_argument(inst, f, "categories");
            };
            let mut names = Vec::with_capacity(list.len());
            for &p in list {
                match c_str(p) {
                    Some(s) => names.push(s),
                    None => return null_argument(inst, f, "categories[i]"),
                }
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            inst.set_debug_logging(logging_on != 0, &refs)
        })
    }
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
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetupExperiment",
            Function::SetupExperiment,
            |inst| inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time)),
        )
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    let f = "fmi2EnterInitializationMode";
    unsafe {
        with_instance::<M>(c, f, Function::EnterInitializationMode, |inst| {
            inst.enter_initialization_mode()
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    let f = "fmi2ExitInitializationMode";
    unsafe {
        with_instance::<M>(c, f, Function::ExitInitializationMode, |inst| {
            inst.exit_initialization_mode()
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2Terminate", Function::Terminate, |inst| {
            inst.terminate()
        })
    }
}

/// `fmi2Reset`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, "fmi2Reset", Function::Reset, |inst| inst.reset()) }
}

/// `fmi2GetReal`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = "fmi2GetReal";
    unsafe {
        with_instance::<M>(c, f, Function::Get, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, "vr");
            };
            let Some(out) = slice_mut(value, nvr) else {
                return null_argument(inst, f, "value");
            };
            inst.get(f, Kind::Real, vrs, out)
        })
    }
}

/// A C integer type of the integer-valued getters and setters (fmi2Integer and fmi2Boolean are
/// `c_int`; FMI 3.0 has Int32, Int64 and a one-byte Boolean), converted to and from the layer's
/// `f64` values.
pub trait CInteger: Copy {
    /// The value as stored (Booleans 0.0 / 1.0).
    fn to_value(self, kind: Kind) -> f64;
    /// The stored value as this C type.
    fn from_value(value: f64) -> Self;
}

macro_rules! c_integer {
    ($($t:ty),*) => {$(
        impl CInteger for $t {
            fn to_value(self, kind: Kind) -> f64 {
                match kind {
                    Kind::Boolean => f64::from(u8::from(self != 0)),
                    // Int64 values beyond 2^53 are not exact in f64, but they are far outside
                    // every enumeration's item range and are refused by the range check.
                    _ => self as f64,
                }
            }
            fn from_value(value: f64) -> Self {
                value as $t
            }
        }
    )*};
}
c_integer!(i32, i64, u8);

/// The body of every integer-valued getter of both APIs (fmi2GetInteger/Boolean,
/// fmi3GetInt32/Int64/Boolean): the values converted in stack chunks (no allocation).
pub(crate) fn get_converted<M: Model, T: CInteger>(
    inst: &mut Instance<M>,
    f: &str,
    kind: Kind,
    vrs: &[fmi2ValueReference],
    out: &mut [T],
) -> Status {
    let mut buffer = [0.0f64; 32];
    for (vr_chunk, out_chunk) in vrs.chunks(32).zip(out.chunks_mut(32)) {
        let buf = &mut buffer[..vr_chunk.len()];
        let status = inst.get(f, kind, vr_chunk, buf);
        if status != Status::Ok {
            return status;
        }
        for (o, &v) in out_chunk.iter_mut().zip(buf.iter()) {
            *o = T::from_value(v);
        }
    }
    Status::Ok
}

/// The body of every integer-valued setter of both APIs: all or nothing (the instance checks
/// every value before it stores one).
pub(crate) fn set_converted<M: Model, T: CInteger>(
    inst: &mut Instance<M>,
    f: &str,
    kind: Kind,
    vrs: &[fmi2ValueReference],
    values: &[T],
) -> Status {
    let converted: Vec<f64> = values.iter().map(|v| v.to_value(kind)).collect();
    inst.set(f, kind, vrs, &converted)
}

/// Shared body of `fmi2GetInteger` and `fmi2GetBoolean` (values converted in stack chunks).
unsafe fn get_int_like<M: Model>(
    c: fmi2Component,
    f: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, f, Function::Get, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, "vr");
            };
            let Some(out) = slice_mut(value, nvr) else {
                return null_argument(inst, f, "value");
            };
            get_converted(inst, f, kind, vrs, out)
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { get_int_like::<M>(c, "fmi2GetInteger", Kind::Integer, vr, nvr, value) }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { get_int_like::<M>(c, "fmi2GetBoolean", Kind::Boolean, vr, nvr, value) }
}

/// Refuses String access: seatvib FMUs have no String variables.
fn no_strings(inst: &Instance<impl Model>, f: &str, vrs: &[u32]) -> Status {
    match vrs.first() {
        None => Status::Ok,
        Some(vr) => inst.log.error(&format!(
            "{f}: value reference {vr} is not a String variable (this FMU has none)"
        )),
    }
}

/// `fmi2GetString`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let f = "fmi2GetString";
    unsafe {
        with_instance::<M>(c, f, Function::Get, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, "vr");
            };
            if slice_mut(value, nvr).is_none() {
                return null_argument(inst, f, "value");
            }
            no_strings(inst, f, vrs)
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    let f = "fmi2SetReal";
    unsafe {
        with_instance::<M>(c, f, Function::Set, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, "vr");
            };
            let Some(values) = slice(value, nvr) else {
                return null_argument(inst, f, "value");
            };
            inst.set(f, Kind::Real, vrs, values)
        })
    }
}

/// Shared body of `fmi2SetInteger` and `fmi2SetBoolean`.
unsafe fn set_int_like<M: Model>(
    c: fmi2Component,
    f: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, f, Function::SetDiscrete, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, "vr");
            };
            let Some(values) = slice(value, nvr) else {
                return null_argument(inst, f, "value");
            };
            set_converted(inst, f, kind, vrs, values)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe { set_int_like::<M>(c, "fmi2SetInteger", Kind::Integer, vr, nvr, value) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe { set_int_like::<M>(c, "fmi2SetBoolean", Kind::Boolean, vr, nvr, value) }
}

/// `fmi2SetString`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let f = "fmi2SetString";
    unsafe {
        with_instance::<M>(c, f, Function::SetDiscrete, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, "vr");
            };
            if slice(value, nvr).is_none() {
                return null_argument(inst, f, "value");
            }
            no_strings(inst, f, vrs)
        })
    }
}

/// Looks up an `fmi2FMUstate` handle. Only a handle found among the live states of this model
/// type (compared by address, before any read through it) is dereferenced; NULL, a foreign or
/// freed state, or any other pointer gives `None`.
///
/// # Safety
/// Live states recorded in the registry are valid `StateBox<M>` allocations.
unsafe fn state_box<'a, M: Model>(
    inst: &Instance<M>,
    s: fmi2FMUstate,
) -> Option<&'a mut StateBox<M>> {
    if s.is_null() || !inst.table.slot().is_state(s as usize) {
        return None;
    }
    // SAFETY: a live state of this model type (registered at creation, removed when freed).
    let b = unsafe { &mut *(s as *mut StateBox<M>) };
    (b.magic == <M as Magic>::STATE).then_some(b)
}

/// Refuses a pointer-to-handle argument (`fmi2FMUstate*`) that is itself a state handle (as
/// fmusim 0.0.39 passes to fmi2FreeFMUstate): decided by comparing the pointer with the live
/// state addresses, without reading through it.
fn handle_for_pointer<M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: *mut fmi2FMUstate,
) -> Option<Status> {
    inst.table.slot().is_state(state as usize).then(|| {
        inst.log.error(&format!(
            "{function}: FMUstate is a state handle, not a pointer to one (pass the address \
             of the fmi2FMUstate variable); nothing was done"
        ))
    })
}

/// `fmi2GetFMUstate`: reuses `*state` when it is a state of this FMU.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = "fmi2GetFMUstate";
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if state.is_null() {
                return null_argument(inst, f, "FMUstate");
            }
            if let Some(status) = handle_for_pointer(inst, f, state) {
                return status;
            }
            if let Some(existing) = state_box::<M>(inst, *state) {
                inst.snapshot_into(&mut existing.snapshot);
                existing.serialized = None;
                take_over(inst, existing);
            } else {
                let snapshot = inst.snapshot();
                *state = new_state(inst, snapshot);
            }
            Status::Ok
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let f = "fmi2SetFMUstate";
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            match state_box::<M>(inst, state) {
                Some(b) => inst.restore(&b.snapshot),
                None => inst
                    .log
                    .error("fmi2SetFMUstate: FMUstate is NULL or not a state of this FMU"),
            }
        })
    }
}

/// `fmi2FreeFMUstate`: accepts NULL and sets `*state = NULL`.
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = "fmi2FreeFMUstate";
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if state.is_null() {
                return Status::Ok;
            }
            if let Some(status) = handle_for_pointer(inst, f, state) {
                return status;
            }
            if (*state).is_null() {
                return Status::Ok;
            }
            match state_box::<M>(inst, *state) {
                Some(b) => {
                    b.magic = 0;
                    b.owner.remove(*state as usize);
                    inst.table.slot().remove_state(*state as usize);
                    drop(Box::from_raw(*state as *mut StateBox<M>));
                    *state = ptr::null_mut();
                    Status::Ok
                }
                None => inst
                    .log
                    .error("fmi2FreeFMUstate: FMUstate is not a state of this FMU"),
            }
        })
    }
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
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if size.is_null() {
                return null_argument(inst, f, "size");
            }
            let Some(b) = state_box::<M>(inst, state) else {
                return inst
                    .log
                    .error(&format!("{f}: FMUstate is NULL or not a state of this FMU"));
            };
            let bytes = b
                .serialized
                .get_or_insert_with(|| crate::serial::serialize(&b.snapshot));
            *size = bytes.len();
            Status::Ok
        })
    }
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
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            let Some(b) = state_box::<M>(inst, state) else {
                return inst
                    .log
                    .error(&format!("{f}: FMUstate is NULL or not a state of this FMU"));
            };
            let bytes = b
                .serialized
                .get_or_insert_with(|| crate::serial::serialize(&b.snapshot));
            if size != bytes.len() {
                return inst.log.error(&format!(
                    "{f}: size is {size}, the serialized state has {} bytes (ask \
                     fmi2SerializedFMUstateSize)",
                    bytes.len()
                ));
            }
            let Some(out) = slice_mut(serialized as *mut u8, size) else {
                return null_argument(inst, f, "serializedState");
            };
            out.copy_from_slice(bytes);
            Status::Ok
        })
    }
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
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if state.is_null() {
                return null_argument(inst, f, "FMUstate");
            }
            if let Some(status) = handle_for_pointer(inst, f, state) {
                return status;
            }
            let Some(bytes) = slice(serialized as *const u8, size) else {
                return null_argument(inst, f, "serializedState");
            };
            match crate::serial::deserialize(inst, bytes) {
                Ok(snapshot) => {
                    // A state of this FMU passed in is reused (as fmi2GetFMUstate does), so a
                    // master that hands its previous state back does not leak it.
                    if let Some(existing) = state_box::<M>(inst, *state) {
                        existing.snapshot = snapshot;
                        existing.serialized = None;
                        take_over(inst, existing);
                    } else {
                        *state = new_state(inst, snapshot);
                    }
                    Status::Ok
                }
                Err(why) => inst.log.error(&format!("{f}: refused {size} bytes: {why}")),
            }
        })
    }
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
    unsafe {
        with_instance::<M>(c, function, which, |inst| {
            inst.log.error(&format!("{function}: not supported: {why}"))
        })
    }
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
    let f = "fmi2GetDirectionalDerivative";
    if !M::CAPABILITIES.directional_derivatives {
        return unsafe {
            unsupported::<M>(
                c,
                f,
                Function::GetDirectionalDerivative,
                "providesDirectionalDerivative is false",
            )
        };
    }
    unsafe {
        with_instance::<M>(c, f, Function::GetDirectionalDerivative, |inst| {
            let Some(unknowns) = slice(unknown, n_unknown) else {
                return null_argument(inst, f, "vUnknown_ref");
            };
            let Some(knowns) = slice(known, n_known) else {
                return null_argument(inst, f, "vKnown_ref");
            };
            let Some(dv_known) = slice(dv_known, n_known) else {
                return null_argument(inst, f, "dvKnown");
            };
            let Some(dv_unknown) = slice_mut(dv_unknown, n_unknown) else {
                return null_argument(inst, f, "dvUnknown");
            };
            inst.directional_derivative(unknowns, knowns, dv_known, dv_unknown)
        })
    }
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
    unsafe { with_instance::<M>(c, function, which, |_| Status::Ok) }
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
        with_instance::<M>(c, f, Function::NewDiscreteStates, |inst| {
            if info.is_null() {
                return null_argument(inst, f, "fmi2eventInfo");
            }
            *info = fmi2EventInfo::default();
            inst.new_discrete_states()
        })
    }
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
        with_instance::<M>(c, f, Function::CompletedIntegratorStep, |inst| {
            if enter_event_mode.is_null() {
                return null_argument(inst, f, "enterEventMode");
            }
            if terminate_simulation.is_null() {
                return null_argument(inst, f, "terminateSimulation");
            }
            *enter_event_mode = 0;
            *terminate_simulation = 0;
            Status::Ok
        })
    }
}

/// `fmi2SetTime` (ME).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_time<M: Model>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    unsafe { with_instance::<M>(c, "fmi2SetTime", Function::SetTime, |inst| inst.set_time(t)) }
}

/// `fmi2SetContinuousStates` (ME).
///
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = "fmi2SetContinuousStates";
    unsafe {
        with_instance::<M>(c, f, Function::SetContinuousStates, |inst| {
            let Some(x) = slice(x, nx) else {
                return null_argument(inst, f, "x");
            };
            inst.set_continuous_states(x)
        })
    }
}

/// The ME functions that fill an array of `nx` (or `ni`) Reals.
#[derive(Clone, Copy, Debug)]
pub enum StateArray {
    /// `fmi2GetDerivatives`.
    Derivatives,
    /// `fmi2GetContinuousStates`.
    States,
    /// `fmi2GetNominalsOfContinuousStates`.
    Nominals,
    /// `fmi2GetEventIndicators`.
    EventIndicators,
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
    let (f, function) = match which {
        StateArray::Derivatives => ("fmi2GetDerivatives", Function::GetDerivatives),
        StateArray::States => ("fmi2GetContinuousStates", Function::GetContinuousStates),
        StateArray::Nominals => (
            "fmi2GetNominalsOfContinuousStates",
            Function::GetNominalsOfContinuousStates,
        ),
        StateArray::EventIndicators => ("fmi2GetEventIndicators", Function::GetEventIndicators),
    };
    unsafe {
        with_instance::<M>(c, f, function, |inst| {
            let Some(out) = slice_mut(out, n) else {
                return null_argument(inst, f, "the array");
            };
            match which {
                StateArray::Derivatives => inst.get_derivatives(out),
                StateArray::States => inst.get_continuous_states(out),
                StateArray::Nominals => inst.get_nominals(out),
                StateArray::EventIndicators => inst.get_event_indicators(out),
            }
        })
    }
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
        with_instance::<M>(c, "fmi2DoStep", Function::DoStep, |inst| {
            inst.do_step(current_time, step)
        })
    }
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
        with_instance::<M>(c, function, Function::GetStatus, |inst| {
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
/// those of the declared interfaces (the ELF check of the shipped binaries requires it). A
/// binary that links several FMU rlibs (the packager) links only while they all export the same
/// symbol set: rustc references every `#[no_mangle]` symbol of its dependencies. Use once per
/// FMU crate.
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
            use $crate::export as x;
            use $crate::ffi::*;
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
            use $crate::export as x2;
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
