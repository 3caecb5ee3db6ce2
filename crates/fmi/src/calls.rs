//! The C side both APIs share: the component and FMU-state boxes, the one prologue every
//! call goes through (`with_instance`: NULL and magic checks, `catch_unwind`, state
//! machine), the one prologue of the typed getters and setters (`access`: value-reference
//! and value arrays, their sizes), and the functions whose meaning is the same in FMI 2.0 and
//! FMI 3.0 (FMU state, directional derivatives, ME arrays, mode changes).
//!
//! Every function here takes the name of the C function the caller called; the argument
//! names in messages come from the instance's standard ([`crate::names`]). The sibling
//! modules [`crate::fmi2::export`] and [`crate::fmi3::export`] are thin wrappers that pass
//! their names and C types.

use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use crate::instance::{Instance, Kind, Snapshot, StateList, Status};
use crate::machine::{Function, Interface};
use crate::model::Model;
use crate::names::DerivativeCall;

/// The instance pointer of either API (`fmi2Component`, `fmi3Instance`).
pub type Handle = *mut std::os::raw::c_void;
/// An FMU-state handle of either API (`fmi2FMUstate`, `fmi3FMUState`).
pub type StateHandle = *mut std::os::raw::c_void;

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

/// What an `fmi2Component` / `fmi3Instance` points to. `repr(C)`: the magic is the first
/// field whatever `M`.
#[repr(C)]
pub struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
}

impl<M: Model> Component<M> {
    /// Boxes a new instance as the pointer handed to the master (`fmi2Component`,
    /// `fmi3Instance`).
    pub(crate) fn boxed(instance: Instance<M>) -> Handle {
        Box::into_raw(Box::new(Component {
            magic: <M as Magic>::COMPONENT,
            instance,
        })) as Handle
    }
}

/// The interface of the instance behind `c`, or `None` for NULL or a pointer that is not a
/// live component of model `M` (what [`with_instance`] would refuse).
///
/// # Safety
/// `c` must be NULL or a pointer returned by an instantiate function of `M` and not yet freed.
pub(crate) unsafe fn interface_of<M: Model>(c: Handle) -> Option<Interface> {
    if c.is_null() {
        return None;
    }
    // SAFETY: caller contract.
    let component = unsafe { &*(c as *const Component<M>) };
    (component.magic == <M as Magic>::COMPONENT).then(|| component.instance.interface())
}

/// What an FMU-state handle points to. `repr(C)`: the magic is the first field whatever `M`.
#[repr(C)]
pub struct StateBox<M: Model> {
    magic: u64,
    snapshot: Snapshot<M>,
    /// The instance that owns this state (frees it at its FreeInstance unless freed before).
    owner: StateList,
    /// Serialized bytes of `snapshot`, cached between the size query and the serialization.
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

/// Runs `body` on the instance behind `c` after the NULL, magic and state checks, the
/// prologue of every call of both APIs.
///
/// # Safety
/// `c` must be NULL or a pointer returned by an instantiate function of `M` and not yet freed.
pub(crate) unsafe fn with_instance<M: Model>(
    c: Handle,
    function: &str,
    which: Function,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: non-NULL component pointers come from an instantiate function (caller contract).
    let component = unsafe { &mut *(c as *mut Component<M>) };
    if component.magic != <M as Magic>::COMPONENT {
        return Status::Error;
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
        Ok(status) => status,
        Err(payload) => {
            instance.set_fatal();
            let text = panic_text(payload.as_ref());
            instance
                .log
                .fatal(&format!("{function}: internal error (panic): {text}"))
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

/// Logs "`function`: argument `name` must not be NULL" and returns `Status::Error`.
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

/// `fmi2FreeInstance`, `fmi3FreeInstance`: frees the instance and the FMU states it still
/// owns.
///
/// # Safety
/// `c` is NULL or a live component of model `M`; it is invalid afterwards.
pub(crate) unsafe fn free_instance<M: Model>(c: Handle) {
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
    // SAFETY: allocated by Box::into_raw in `Component::boxed`; the magic guards a double free
    // of a still-mapped block.
    let boxed = unsafe { Box::from_raw(c as *mut Component<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// How many values the value array of a typed getter or setter holds.
#[derive(Clone, Copy, Debug)]
pub(crate) enum ValueCount {
    /// FMI 2.0: one per value reference (`nvr`).
    PerReference,
    /// FMI 3.0: `nValues`, checked against the values the references hold (arrays hold
    /// several, [`crate::fmi3::Fmi3Extras::size`]).
    Declared(usize),
    /// The values are never read (a type no variable has: any value reference is refused).
    Unread,
}

/// A C value array of a getter (`*mut T`) or setter (`*const T`), as a slice.
pub(crate) trait ValueArray: Copy {
    /// The slice type.
    type Slice<'a>;
    /// The slice of `n` values, `None` for NULL with `n > 0`.
    ///
    /// # Safety
    /// As [`slice`].
    unsafe fn values<'a>(self, n: usize) -> Option<Self::Slice<'a>>;
}

impl<T: 'static> ValueArray for *const T {
    type Slice<'a> = &'a [T];
    unsafe fn values<'a>(self, n: usize) -> Option<&'a [T]> {
        // SAFETY: caller contract.
        unsafe { slice(self, n) }
    }
}

impl<T: 'static> ValueArray for *mut T {
    type Slice<'a> = &'a mut [T];
    unsafe fn values<'a>(self, n: usize) -> Option<&'a mut [T]> {
        // SAFETY: caller contract.
        unsafe { slice_mut(self, n) }
    }
}

/// The prologue of every typed getter and setter of both APIs (`fmi2GetReal` ...
/// `fmi3SetBoolean`): the instance and state checks of [`with_instance`], then the
/// value-reference array (NULL), the number of values ([`ValueCount`]) and the value array
/// (NULL), each refused with the standard's argument name; `body` gets the slices.
///
/// # Safety
/// `c` as [`with_instance`]; `vr` and `values` NULL or arrays of `nvr` and the counted values.
#[inline]
// The C arguments of a typed getter or setter, plus the call and its body.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn access<M: Model, A: ValueArray>(
    c: Handle,
    f: &str,
    which: Function,
    vr: *const u32,
    nvr: usize,
    values: A,
    count: ValueCount,
    body: impl FnOnce(&mut Instance<M>, &[u32], A::Slice<'_>) -> Status,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, which, |inst| {
            let names = inst.log.names();
            let Some(vrs) = slice(vr, nvr) else {
                return null_argument(inst, f, names.value_references);
            };
            let n = match count {
                ValueCount::PerReference => nvr,
                ValueCount::Unread => 0,
                ValueCount::Declared(n_values) => {
                    let n_table = inst.table.vars.len() as u32;
                    let needed = if vrs.iter().all(|&v| v < n_table) {
                        nvr
                    } else {
                        vrs.iter().map(|&v| inst.table.fmi3.size(v)).sum()
                    };
                    if n_values != needed {
                        return inst.log.error(&format!(
                            "{f}: nValues is {n_values}, the {nvr} value references hold \
                             {needed} values"
                        ));
                    }
                    n_values
                }
            };
            let Some(values) = values.values(n) else {
                return null_argument(inst, f, names.values);
            };
            body(inst, vrs, values)
        })
    }
}

/// A C integer type of the integer-valued getters and setters (fmi2Integer and fmi2Boolean are
/// `c_int`; FMI 3.0 has Int32, Int64 and a one-byte Boolean), converted to and from the layer's
/// `f64` values.
pub trait CInteger: Copy + 'static {
    /// The value as stored (Booleans 0.0 / 1.0).
    fn to_value(self, kind: Kind) -> f64;
    /// The stored value as this C type.
    fn from_value(value: f64) -> Self;
}

macro_rules! c_integer {
    ($($t:ty),*) => {$(
        impl CInteger for $t {
            #[inline]
            fn to_value(self, kind: Kind) -> f64 {
                match kind {
                    Kind::Boolean => f64::from(u8::from(self != 0)),
                    // Int64 values beyond 2^53 are not exact in f64, but they are far outside
                    // every enumeration's item range and are refused by the range check.
                    _ => self as f64,
                }
            }
            #[inline]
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
    vrs: &[u32],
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
/// every value before it stores one), each value converted where it is read (no allocation).
pub(crate) fn set_converted<M: Model, T: CInteger>(
    inst: &mut Instance<M>,
    f: &str,
    kind: Kind,
    vrs: &[u32],
    values: &[T],
) -> Status {
    let n = vrs.len().min(values.len());
    inst.set_with(f, kind, &vrs[..n], |i| values[i].to_value(kind))
}

/// Refuses access to a type no variable of this FMU has (String, FMI 3.0's Float32, ...):
/// no value references is fine, any value reference is refused with its type.
pub(crate) fn no_such_type(
    inst: &Instance<impl Model>,
    f: &str,
    vrs: &[u32],
    what: &str,
) -> Status {
    match vrs.first() {
        None => Status::Ok,
        Some(vr) => inst
            .log
            .error(&format!("{f}: value reference {vr} is not a {what}")),
    }
}

/// Boxes a new FMU state owned by `inst` and records it there.
fn new_state<M: Model>(inst: &Instance<M>, snapshot: Snapshot<M>) -> StateHandle {
    let boxed = Box::new(StateBox {
        magic: <M as Magic>::STATE,
        snapshot,
        owner: inst.states.clone(),
        serialized: None,
    });
    let raw = Box::into_raw(boxed);
    inst.states.add(raw as usize);
    inst.table.slot().add_state(raw as usize);
    raw as StateHandle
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

/// Looks up an FMU-state handle. Only a handle found among the live states of this model
/// type (compared by address, before any read through it) is dereferenced; NULL, a foreign or
/// freed state, or any other pointer gives `None`.
///
/// # Safety
/// Live states recorded in the registry are valid `StateBox<M>` allocations.
unsafe fn state_box<'a, M: Model>(
    inst: &Instance<M>,
    s: StateHandle,
) -> Option<&'a mut StateBox<M>> {
    if s.is_null() || !inst.table.slot().is_state(s as usize) {
        return None;
    }
    // SAFETY: a live state of this model type (registered at creation, removed when freed).
    let b = unsafe { &mut *(s as *mut StateBox<M>) };
    (b.magic == <M as Magic>::STATE).then_some(b)
}

/// Frees a live state of this model type.
///
/// # Safety
/// `b` is the live state at `address` (found by [`state_box`]); invalid afterwards.
unsafe fn free_state<M: Model>(inst: &Instance<M>, b: &mut StateBox<M>, address: usize) {
    b.magic = 0;
    b.owner.remove(address);
    inst.table.slot().remove_state(address);
    // SAFETY: allocated by Box::into_raw in `new_state`; unregistered above, so never freed
    // twice.
    drop(unsafe { Box::from_raw(address as *mut StateBox<M>) });
}

/// Refuses a pointer-to-handle argument that is itself a state handle (as fmusim 0.0.39
/// passes to its free function): decided by comparing the pointer with the live state
/// addresses, without reading through it.
fn handle_for_pointer<M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: *mut StateHandle,
) -> Option<Status> {
    inst.table.slot().is_state(state as usize).then(|| {
        let names = inst.log.names();
        inst.log.error(&format!(
            "{function}: {} is a state handle, not a pointer to one (pass the address of the \
             {} variable); nothing was done",
            names.fmu_state, names.fmu_state_type
        ))
    })
}

/// Checks a pointer-to-handle argument of Get and DeSerialize: not NULL, not a bare handle.
fn pointer_to_handle<M: Model>(
    inst: &Instance<M>,
    f: &str,
    state: *mut StateHandle,
) -> Result<(), Status> {
    if state.is_null() {
        return Err(null_argument(inst, f, inst.log.names().fmu_state));
    }
    handle_for_pointer(inst, f, state).map_or(Ok(()), Err)
}

/// `fmi2GetFMUstate`, `fmi3GetFMUState`: reuses `*state` when it is a state of this FMU.
///
/// # Safety
/// `c` as [`with_instance`]; `state` NULL or a valid pointer to a handle variable.
pub(crate) unsafe fn get_fmu_state<M: Model>(
    c: Handle,
    f: &str,
    state: *mut StateHandle,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if let Err(status) = pointer_to_handle(inst, f, state) {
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

/// Logs that the FMU-state argument is NULL or not a live state of this FMU.
fn not_a_state(inst: &Instance<impl Model>, f: &str) -> Status {
    inst.log.error(&format!(
        "{f}: {} is NULL or not a state of this FMU",
        inst.log.names().fmu_state
    ))
}

/// `fmi2SetFMUstate`, `fmi3SetFMUState`.
///
/// # Safety
/// `c` as [`with_instance`]; `state` any pointer (only a live state is read).
pub(crate) unsafe fn set_fmu_state<M: Model>(c: Handle, f: &str, state: StateHandle) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            match state_box::<M>(inst, state) {
                Some(b) => inst.restore(&b.snapshot),
                None => not_a_state(inst, f),
            }
        })
    }
}

/// `fmi2FreeFMUstate`, `fmi3FreeFMUState`: accepts NULL and sets `*state = NULL`.
///
/// Interoperability with fmusim 0.0.39, which passes the handle itself instead of a pointer
/// to it: the argument is then one of this instance's own live states (compared by address,
/// before any read through it), which no pointer to a handle variable can be. That state is
/// freed, the misuse logged, and the call returns a warning. A live state of another instance
/// passed this way is refused, as is a bare handle in every other function.
///
/// # Safety
/// `c` as [`with_instance`]; `state` NULL, a valid pointer to a handle variable, or a handle.
pub(crate) unsafe fn free_fmu_state<M: Model>(
    c: Handle,
    f: &str,
    state: *mut StateHandle,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if state.is_null() {
                return Status::Ok;
            }
            let bare = state as usize;
            if inst.states.contains(bare) {
                if let Some(b) = state_box::<M>(inst, bare as StateHandle) {
                    free_state(inst, b, bare);
                    let names = inst.log.names();
                    return inst.log.warning(
                        Status::Warning,
                        &format!(
                            "{f}: {} is a state handle, not a pointer to one (pass the address \
                             of the {} variable); the state was freed",
                            names.fmu_state, names.fmu_state_type
                        ),
                    );
                }
            }
            if let Some(status) = handle_for_pointer(inst, f, state) {
                return status;
            }
            if (*state).is_null() {
                return Status::Ok;
            }
            match state_box::<M>(inst, *state) {
                Some(b) => {
                    free_state(inst, b, *state as usize);
                    *state = ptr::null_mut();
                    Status::Ok
                }
                None => inst.log.error(&format!(
                    "{f}: {} is not a state of this FMU",
                    inst.log.names().fmu_state
                )),
            }
        })
    }
}

/// `fmi2SerializedFMUstateSize`, `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `c` as [`with_instance`]; `size` NULL or writable.
pub(crate) unsafe fn serialized_fmu_state_size<M: Model>(
    c: Handle,
    f: &str,
    state: StateHandle,
    size: *mut usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if size.is_null() {
                return null_argument(inst, f, "size");
            }
            let Some(b) = state_box::<M>(inst, state) else {
                return not_a_state(inst, f);
            };
            let bytes = b
                .serialized
                .get_or_insert_with(|| crate::serial::serialize(&b.snapshot));
            *size = bytes.len();
            Status::Ok
        })
    }
}

/// `fmi2SerializeFMUstate`, `fmi3SerializeFMUState`.
///
/// # Safety
/// `c` as [`with_instance`]; `serialized` NULL or `size` writable bytes.
pub(crate) unsafe fn serialize_fmu_state<M: Model>(
    c: Handle,
    f: &str,
    state: StateHandle,
    serialized: *mut u8,
    size: usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            let Some(b) = state_box::<M>(inst, state) else {
                return not_a_state(inst, f);
            };
            let bytes = b
                .serialized
                .get_or_insert_with(|| crate::serial::serialize(&b.snapshot));
            if size != bytes.len() {
                return inst.log.error(&format!(
                    "{f}: size is {size}, the serialized state has {} bytes (ask {})",
                    bytes.len(),
                    inst.log.names().serialized_size
                ));
            }
            let Some(out) = slice_mut(serialized, size) else {
                return null_argument(inst, f, "serializedState");
            };
            out.copy_from_slice(bytes);
            Status::Ok
        })
    }
}

/// `fmi2DeSerializeFMUstate`, `fmi3DeserializeFMUState`: reuses `*state` when it is a state of
/// this FMU, else returns a new one.
///
/// # Safety
/// `c` as [`with_instance`]; `serialized` NULL or `size` bytes; `state` NULL or a valid
/// pointer to a handle variable.
pub(crate) unsafe fn de_serialize_fmu_state<M: Model>(
    c: Handle,
    f: &str,
    serialized: *const u8,
    size: usize,
    state: *mut StateHandle,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::FmuState, |inst| {
            if let Err(status) = pointer_to_handle(inst, f, state) {
                return status;
            }
            let Some(bytes) = slice(serialized, size) else {
                return null_argument(inst, f, "serializedState");
            };
            match crate::serial::deserialize(inst, bytes) {
                Ok(snapshot) => {
                    // A state of this FMU passed in is reused (as the getter does), so a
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
/// `c` as [`with_instance`].
pub(crate) unsafe fn unsupported<M: Model>(
    c: Handle,
    function: &str,
    which: Function,
    why: &str,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, which, |inst| {
            inst.log.error(&format!("{function}: not supported: {why}"))
        })
    }
}

/// A call that only changes the state (or whose body takes no argument): `body` after the
/// checks of [`with_instance`].
///
/// # Safety
/// `c` as [`with_instance`].
pub(crate) unsafe fn call<M: Model>(
    c: Handle,
    function: &str,
    which: Function,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    unsafe { with_instance::<M>(c, function, which, body) }
}

/// `fmi2SetDebugLogging`, `fmi3SetDebugLogging`.
///
/// # Safety
/// `c` as [`with_instance`]; `categories` NULL or `n_categories` C strings.
pub(crate) unsafe fn set_debug_logging<M: Model>(
    c: Handle,
    f: &str,
    logging_on: bool,
    n_categories: usize,
    categories: *const *const c_char,
) -> Status {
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
            inst.set_debug_logging(logging_on, &refs)
        })
    }
}

/// The directional and adjoint derivatives of both APIs (`call` names the function and its
/// arguments): sizes, NULL arrays and seed values checked here, value references by
/// [`Instance::directional_derivative`]. FMI 2.0 has no separate sizes: its wrapper passes
/// `nKnown` and `nUnknown`.
///
/// # Safety
/// `c` as [`with_instance`]; each array NULL or of its length.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn derivative<M: Model>(
    c: Handle,
    call: &DerivativeCall,
    unknowns: *const u32,
    n_unknowns: usize,
    knowns: *const u32,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> Status {
    let f = call.function;
    if !M::CAPABILITIES.directional_derivatives {
        let why = format!("{} is false", call.capability);
        return unsafe { unsupported::<M>(c, f, Function::GetDirectionalDerivative, &why) };
    }
    // Directional: seed per known, sensitivity per unknown; adjoint the other way round.
    let (seed_len, seed_of, sens_len, sens_of) = if call.adjoint {
        (n_unknowns, call.n_unknowns, n_knowns, call.n_knowns)
    } else {
        (n_knowns, call.n_knowns, n_unknowns, call.n_unknowns)
    };
    unsafe {
        with_instance::<M>(c, f, Function::GetDirectionalDerivative, |inst| {
            if n_seed != seed_len || n_sensitivity != sens_len {
                return inst.log.error(&format!(
                    "{f}: {} {n_seed} must equal {seed_of} {seed_len} and {} {n_sensitivity} \
                     must equal {sens_of} {sens_len} (scalar variables)",
                    call.n_seed, call.n_sensitivity
                ));
            }
            let Some(unknowns) = slice(unknowns, n_unknowns) else {
                return null_argument(inst, f, call.unknowns);
            };
            let Some(knowns) = slice(knowns, n_knowns) else {
                return null_argument(inst, f, call.knowns);
            };
            let Some(seed) = slice(seed, n_seed) else {
                return null_argument(inst, f, call.seed);
            };
            let Some(sensitivity) = slice_mut(sensitivity, n_sensitivity) else {
                return null_argument(inst, f, call.sensitivity);
            };
            if !call.adjoint {
                return inst.directional_derivative(call, unknowns, knowns, seed, sensitivity);
            }
            if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
                return inst.log.error(&format!(
                    "{f}: {}[{i}] is {}; must be finite",
                    call.seed, seed[i]
                ));
            }
            // sensitivity[j] = sum_i seed[i] d unknown_i / d known_j: column j of J per known.
            let mut column = vec![0.0; unknowns.len()];
            for (out, known) in sensitivity.iter_mut().zip(knowns.chunks(1)) {
                let status =
                    inst.directional_derivative(call, unknowns, known, &[1.0], &mut column);
                if status != Status::Ok {
                    return status;
                }
                *out = column.iter().zip(seed).map(|(j, s)| j * s).sum();
            }
            Status::Ok
        })
    }
}

/// The ME functions that fill or read an array of continuous-state length (or of the event
/// indicators).
#[derive(Clone, Copy, Debug)]
pub enum StateArray {
    /// `fmi2GetDerivatives`, `fmi3GetContinuousStateDerivatives`.
    Derivatives,
    /// `fmi2GetContinuousStates`, `fmi3GetContinuousStates`.
    States,
    /// `fmi2GetNominalsOfContinuousStates`, `fmi3GetNominalsOfContinuousStates`.
    Nominals,
    /// `fmi2GetEventIndicators`, `fmi3GetEventIndicators`.
    EventIndicators,
}

impl StateArray {
    /// The state-machine entry of this getter.
    fn function(self) -> Function {
        match self {
            StateArray::Derivatives => Function::GetDerivatives,
            StateArray::States => Function::GetContinuousStates,
            StateArray::Nominals => Function::GetNominalsOfContinuousStates,
            StateArray::EventIndicators => Function::GetEventIndicators,
        }
    }
}

/// The ME getters of [`StateArray`]; `f` and `array` are the called function and its array
/// argument.
///
/// # Safety
/// `c` as [`with_instance`]; `out` NULL or `n` writable values.
pub(crate) unsafe fn get_state_array<M: Model>(
    c: Handle,
    f: &str,
    array: &str,
    which: StateArray,
    out: *mut f64,
    n: usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, which.function(), |inst| {
            let Some(out) = slice_mut(out, n) else {
                return null_argument(inst, f, array);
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

/// `fmi2SetContinuousStates`, `fmi3SetContinuousStates` (ME); `array` is the argument name.
///
/// # Safety
/// `c` as [`with_instance`]; `x` NULL or `nx` values.
pub(crate) unsafe fn set_continuous_states<M: Model>(
    c: Handle,
    f: &str,
    array: &str,
    x: *const f64,
    nx: usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::SetContinuousStates, |inst| {
            let Some(x) = slice(x, nx) else {
                return null_argument(inst, f, array);
            };
            inst.set_continuous_states(x)
        })
    }
}

/// `fmi2CompletedIntegratorStep`, `fmi3CompletedIntegratorStep` (ME): never asks for an event
/// or termination (`F` is the C Boolean, `false_value` its false).
///
/// # Safety
/// `c` as [`with_instance`]; both pointers NULL or writable.
pub(crate) unsafe fn completed_integrator_step<M: Model, B: Copy>(
    c: Handle,
    f: &str,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
    false_value: B,
) -> Status {
    unsafe {
        with_instance::<M>(c, f, Function::CompletedIntegratorStep, |inst| {
            if enter_event_mode.is_null() {
                return null_argument(inst, f, "enterEventMode");
            }
            if terminate_simulation.is_null() {
                return null_argument(inst, f, "terminateSimulation");
            }
            *enter_event_mode = false_value;
            *terminate_simulation = false_value;
            Status::Ok
        })
    }
}
