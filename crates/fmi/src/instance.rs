//! One FMU instance: the value array, the state machine and every argument check, in safe Rust.
//!
//! The C entry points in [`crate::export`] only turn pointers into slices and strings and call
//! the methods here. A method that refuses a call logs why and returns [`Status::Error`] without
//! changing anything (the master may correct the call and go on); only a failing model step
//! moves the instance to the `Error` state, and only a panic to `Fatal`.

use std::ffi::CString;
use std::sync::{Arc, Mutex, PoisonError, Weak};

use crate::ffi::{self, fmi2CallbackLogger, fmi2ComponentEnvironment};
use crate::model::{Known, Model, Unknown};
use crate::names::{Api, DerivativeCall, Names};
use crate::vars::{Causality, Initial, VarType, Variability, Variable};

/// Result of an FMI call.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// `fmi2OK`.
    Ok,
    /// `fmi2Warning`.
    Warning,
    /// `fmi2Discard`.
    Discard,
    /// `fmi2Error`.
    Error,
    /// `fmi2Fatal`.
    Fatal,
}

impl Status {
    /// The C value.
    pub fn raw(self) -> ffi::fmi2Status {
        match self {
            Status::Ok => ffi::FMI2_OK,
            Status::Warning => ffi::FMI2_WARNING,
            Status::Discard => ffi::FMI2_DISCARD,
            Status::Error => ffi::FMI2_ERROR,
            Status::Fatal => ffi::FMI2_FATAL,
        }
    }
}

pub use crate::machine::{Function, Interface, State};

/// The log categories (declared in modelDescription.xml under `<LogCategories>`).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls refused with fmi2Error or fmi2Fatal, and why",
    ),
    (
        "logStatusWarning",
        "Calls that returned fmi2Warning or fmi2Discard",
    ),
    (
        "logEvents",
        "State changes: initialisation, termination, reset, FMU state",
    ),
    ("logAll", "Everything, including every successful call"),
];

const CAT_ERROR: usize = 0;
const CAT_WARNING: usize = 1;
const CAT_EVENTS: usize = 2;
const CAT_ALL: usize = 3;

/// The master's logging callback: FMI 2.0 (variadic, with the instance name) or FMI 3.0.
#[derive(Clone, Copy)]
enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(crate::fmi3::ffi::fmi3LogMessageCallback),
}

/// The master's logger and the per-category switches.
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    categories: [bool; 4],
    /// The standard whose names the messages use.
    api: Api,
}

impl Logger {
    /// Wraps the master's FMI 2.0 callback (which may be absent).
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name: to_cstring(instance_name),
            logging_on,
            categories: [true; 4],
            api: Api::Fmi2,
        }
    }

    /// Wraps the master's FMI 3.0 `logMessage` callback (which may be absent).
    pub fn new_fmi3(
        callback: crate::fmi3::ffi::fmi3LogMessageCallback,
        environment: crate::fmi3::ffi::fmi3InstanceEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            environment,
            instance_name: to_cstring(instance_name),
            logging_on,
            categories: [true; 4],
            api: Api::Fmi3,
        }
    }

    /// The standard the instance was made through.
    pub fn api(&self) -> Api {
        self.api
    }

    /// That standard's function, argument and state names, for messages.
    pub fn names(&self) -> &'static Names {
        self.api.names()
    }

    fn has_callback(&self) -> bool {
        match self.callback {
            Callback::Fmi2(c) => c.is_some(),
            Callback::Fmi3(c) => c.is_some(),
        }
    }

    fn emit(&self, status: Status, category: usize, message: &str) {
        if !self.has_callback() {
            return;
        }
        let always = matches!(status, Status::Error | Status::Fatal);
        if !always && !(self.logging_on && (self.categories[category] || self.categories[CAT_ALL]))
        {
            return;
        }
        let category = to_cstring(LOG_CATEGORIES[category].0);
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                let message = to_cstring(message);
                // SAFETY: the callback comes from the master's fmi2CallbackFunctions; every
                // string is a valid NUL-terminated C string that lives across the call, and the
                // format is "%s" so a '%' in the message is printed, not interpreted.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status.raw(),
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        message.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                let message = to_cstring(message);
                // SAFETY: the callback is the master's fmi3LogMessageCallback; both strings are
                // valid NUL-terminated C strings that live across the call (FMI 3.0 passes the
                // message as is, no format).
                unsafe {
                    callback(
                        self.environment,
                        status.raw(),
                        category.as_ptr(),
                        message.as_ptr(),
                    );
                }
            }
            _ => {}
        }
    }

    /// Logs a refusal and returns `Status::Error`.
    pub fn error(&self, message: &str) -> Status {
        self.emit(Status::Error, CAT_ERROR, message);
        Status::Error
    }

    /// Logs a fatal error and returns `Status::Fatal`.
    pub fn fatal(&self, message: &str) -> Status {
        self.emit(Status::Fatal, CAT_ERROR, message);
        Status::Fatal
    }

    /// Logs a warning or discard.
    pub fn warning(&self, status: Status, message: &str) -> Status {
        self.emit(status, CAT_WARNING, message);
        status
    }

    /// Logs an event (state change).
    pub fn event(&self, message: &str) {
        self.emit(Status::Ok, CAT_EVENTS, message);
    }

    /// Whether per-call tracing (`logAll`) is on; checked before formatting a trace.
    pub fn tracing(&self) -> bool {
        self.has_callback() && self.logging_on && self.categories[CAT_ALL]
    }

    /// Logs a trace line (`logAll`).
    pub fn trace(&self, message: &str) {
        self.emit(Status::Ok, CAT_ALL, message);
    }
}

/// Makes a C string, replacing interior NULs (a message must never be cut or refused).
pub(crate) fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

/// Everything an FMU state snapshot holds (`fmi2GetFMUstate` boxes one of these).
#[derive(Clone)]
pub struct Snapshot<M: Model> {
    pub(crate) guid_hash: u64,
    pub(crate) interface: Interface,
    pub(crate) state: State,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) values: Vec<f64>,
    pub(crate) model: Option<M>,
    /// Parameters changed after the model was built (initialization mode): the model must be
    /// rebuilt from `values` before use.
    pub(crate) model_stale: bool,
}

/// What every instance of one model type shares, built from [`Model::declare`] when the first
/// instance is created and freed with the last: the variable table, the value references, the
/// start values and the derived index lists. Immutable, so sharing it keeps instances
/// independent while each instance's own memory is only its value array and model: a master
/// with many instances reads one table instead of one copy each.
pub struct Table<M: Model> {
    /// Where this table is registered (cleared when it is dropped).
    slot: &'static TableSlot<M>,
    pub(crate) guid: String,
    pub(crate) guid_hash: u64,
    pub(crate) vars: Vec<Variable>,
    pub(crate) refs: M::Vars,
    pub(crate) start_values: Vec<f64>,
    /// Value references of the Real outputs and calculated parameters: checked finite after
    /// every initialisation and step.
    checked_finite: Vec<usize>,
    /// The Real outputs among them: checked after every step (calculated parameters only
    /// change at initialisation).
    checked_after_step: Vec<usize>,
    /// ME: number of continuous states.
    pub(crate) n_states: usize,
    /// ME: number of event indicators (`numberOfEventIndicators`).
    pub(crate) n_event_indicators: usize,
    /// Per value reference: the index of the continuous state it is, if any.
    state_index: Vec<Option<usize>>,
    /// Per value reference: the index of the state whose derivative it is, if any.
    derivative_index: Vec<Option<usize>>,
    /// The FMI 3.0-only value references (`time`, `event_indicators`, arrays).
    pub(crate) fmi3: crate::fmi3::Fmi3Extras,
}

impl<M: Model> Table<M> {
    fn new(slot: &'static TableSlot<M>) -> Self {
        let (description, refs) = crate::model::describe_with_vars::<M>();
        let start_values = description.start_values();
        let real_with = |causalities: &[Causality]| -> Vec<usize> {
            description
                .variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.var_type == VarType::Real && causalities.contains(&v.causality))
                .map(|(vr, _)| vr)
                .collect()
        };
        let checked_after_step = real_with(&[Causality::Output]);
        let checked_finite = real_with(&[Causality::Output, Causality::CalculatedParameter]);
        let index_of = |list: &[usize]| -> Vec<Option<usize>> {
            (0..description.variables.len())
                .map(|vr| list.iter().position(|&s| s == vr))
                .collect()
        };
        let state_index = index_of(&description.states);
        let derivative_index = index_of(&description.derivatives);
        Table {
            fmi3: crate::fmi3::Fmi3Extras::of(&description),
            n_states: description.states.len(),
            n_event_indicators: description.capabilities.event_indicators,
            state_index,
            derivative_index,
            slot,
            guid_hash: crate::vars::fnv1a64(crate::vars::FNV_OFFSET, description.guid.as_bytes()),
            guid: description.guid,
            vars: description.variables,
            refs,
            start_values,
            checked_finite,
            checked_after_step,
        }
    }

    /// The GUID of the model (`{...}`).
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The registration this table lives in (also the registry of live FMU states).
    pub fn slot(&self) -> &'static TableSlot<M> {
        self.slot
    }
}

impl<M: Model> Drop for Table<M> {
    /// Clears the registration, so that nothing of the table outlives the last instance (an
    /// FMU library unloaded afterwards leaves no allocation behind).
    fn drop(&mut self) {
        let mut slot = self
            .slot
            .slot
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        if slot.strong_count() == 0 {
            *slot = Weak::new();
        }
    }
}

/// The registration of a model type's [`Table`]: one `static` per FMU (made by
/// [`crate::export_fmu!`]), holding the table weakly while instances hold it.
pub struct TableSlot<M: Model> {
    slot: Mutex<Weak<Table<M>>>,
    /// Addresses of every live FMU state of this model type in the process (any instance):
    /// a handle is only dereferenced after it is found here.
    live_states: Mutex<Vec<usize>>,
}

impl<M: Model> TableSlot<M> {
    /// An empty slot (a `const`, for a `static`).
    pub const fn new() -> Self {
        TableSlot {
            slot: Mutex::new(Weak::new()),
            live_states: Mutex::new(Vec::new()),
        }
    }

    fn live(&self) -> std::sync::MutexGuard<'_, Vec<usize>> {
        // Pushes and removals are whole, so a poisoned list is still consistent.
        self.live_states
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
    }

    /// Records a new live FMU state of this model type.
    pub fn add_state(&self, address: usize) {
        self.live().push(address);
    }

    /// Forgets a freed FMU state.
    pub fn remove_state(&self, address: usize) {
        let mut live = self.live();
        live.retain(|&a| a != address);
        if live.is_empty() {
            // Release the buffer: nothing of a static outlives the last state (an FMU library
            // unloaded afterwards leaves no allocation behind).
            *live = Vec::new();
        }
    }

    /// True if `address` is a live FMU state of this model type (compares addresses only;
    /// reads nothing behind them).
    pub fn is_state(&self, address: usize) -> bool {
        address != 0 && self.live().contains(&address)
    }

    /// The live table, or a new one if no instance holds it.
    pub fn table(&'static self) -> Arc<Table<M>> {
        // A poisoned lock (a panicking declare) still holds a valid Weak.
        let mut slot = self.slot.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(table) = slot.upgrade() {
            return table;
        }
        let table = Arc::new(Table::new(self));
        *slot = Arc::downgrade(&table);
        table
    }
}

impl<M: Model> Default for TableSlot<M> {
    fn default() -> Self {
        Self::new()
    }
}

/// The FMU states an instance owns, by address (see [`Instance`]); shared between the
/// instance and each of its states.
#[derive(Clone, Debug, Default)]
pub struct StateList(Arc<Mutex<Vec<usize>>>);

impl StateList {
    fn list(&self) -> std::sync::MutexGuard<'_, Vec<usize>> {
        // Pushes and removals are whole, so a poisoned list is still consistent.
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Records a state of this owner.
    pub fn add(&self, address: usize) {
        self.list().push(address);
    }

    /// Forgets a state (freed, or taken over by another instance).
    pub fn remove(&self, address: usize) {
        self.list().retain(|&a| a != address);
    }

    /// Takes every address (the owner is being freed).
    pub fn take_all(&self) -> Vec<usize> {
        std::mem::take(&mut *self.list())
    }

    /// True if `address` is one of this owner's states.
    pub fn contains(&self, address: usize) -> bool {
        self.list().contains(&address)
    }

    /// True if both are the same owner's list.
    pub fn same_owner(&self, other: &StateList) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// One instance of model `M`.
pub struct Instance<M: Model> {
    /// The logger (public so the C layer can log pointer errors).
    pub log: Logger,
    pub(crate) name: String,
    /// The model type's shared, immutable table.
    pub(crate) table: Arc<Table<M>>,
    pub(crate) values: Vec<f64>,
    pub(crate) model: Option<M>,
    /// Outputs must be recomputed before the next get (inputs or tunables changed).
    outputs_stale: bool,
    /// Parameters changed since the model was last built (before the end of initialisation).
    model_stale: bool,
    /// The interface the instance was instantiated for (fixed for its life).
    pub(crate) interface: Interface,
    pub(crate) state: State,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    /// Addresses of the FMU states this instance made (or took over) that the master has not
    /// freed: `fmi2FreeInstance` frees them (FMI 2.0: it frees all the instance allocated).
    /// Shared with each state, which removes itself when freed first.
    pub(crate) states: StateList,
}

impl<M: Model> Instance<M> {
    /// A new instance with the start values of the model's shared table.
    pub fn new(log: Logger, name: &str, table: Arc<Table<M>>, interface: Interface) -> Self {
        Instance {
            interface,
            log,
            name: name.to_owned(),
            values: table.start_values.clone(),
            table,
            model: None,
            outputs_stale: true,
            model_stale: true,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            states: StateList::default(),
        }
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The interface the instance was instantiated for.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// Moves to the state after a successful call of `function` ([`crate::machine::next`]).
    #[inline]
    pub fn advance(&mut self, function: Function) {
        self.state = crate::machine::next(self.interface, self.state, function);
    }

    /// The current communication time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Checks that `function` (called as `name`) may be called now, by the table of
    /// [`crate::machine::allowed`]; logs "illegal call sequence" if not.
    #[inline]
    pub fn allowed(&self, name: &str, function: Function) -> Result<(), Status> {
        let mask = crate::machine::allowed(self.interface, function);
        if self.state.bit() & mask != 0 {
            Ok(())
        } else {
            Err(self.refuse_sequence(name, mask))
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_sequence(&self, function: &str, mask: u32) -> Status {
        let names = self.log.names();
        if mask == 0 {
            self.log.error(&format!(
                "{function}: not a function of {}: the instance '{}' was instantiated as {} \
                 ({})",
                self.interface.name(),
                self.name,
                self.interface.name(),
                names.instantiate_type
            ))
        } else if self.state == State::Fatal {
            self.log.error(&format!(
                "{function}: illegal call sequence: the instance '{}' had a fatal error; only \
                 {} is allowed",
                self.name, names.free_instance
            ))
        } else {
            self.log.error(&format!(
                "{function}: illegal call sequence: not allowed in state {}",
                names.state(self.state)
            ))
        }
    }

    /// Marks the instance unusable after a caught panic.
    pub fn set_fatal(&mut self) {
        self.state = State::Fatal;
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        let mut switches = self.log.categories;
        if categories.is_empty() {
            switches = [logging_on; 4];
        } else {
            for name in categories {
                match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                    Some(i) => switches[i] = logging_on,
                    None => {
                        let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                        return self.log.error(&format!(
                            "{}: unknown log category '{name}' (known: {})",
                            self.log.names().set_debug_logging,
                            known.join(", ")
                        ));
                    }
                }
            }
        }
        self.log.categories = switches;
        self.log.logging_on = switches.iter().any(|&on| on);
        Status::Ok
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        let f = self.log.names().setup_experiment;
        if !start_time.is_finite() {
            return self
                .log
                .error(&format!("{f}: startTime must be finite, got {start_time}"));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return self.log.error(&format!(
                    "{f}: stopTime {stop} must be finite and >= startTime {start_time}"
                ));
            }
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        Status::Ok
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        self.log.event("entered initialization mode");
        Status::Ok
    }

    /// True if every Real output is finite: `v * 0` is 0 for a finite `v` and NaN otherwise,
    /// so one branch-free pass decides.
    #[inline]
    fn outputs_finite(&self) -> bool {
        let values = &self.values;
        self.table
            .checked_after_step
            .iter()
            .fold(0.0, |acc, &vr| acc + values[vr] * 0.0)
            == 0.0
    }

    /// The first Real output or calculated parameter that is not finite.
    #[cold]
    #[inline(never)]
    fn non_finite_output(&self) -> Option<(String, f64)> {
        self.table
            .checked_finite
            .iter()
            .map(|&vr| (vr, self.values[vr]))
            .find(|(_, v)| !v.is_finite())
            .map(|(vr, v)| (self.table.vars[vr].name.to_string(), v))
    }

    /// Builds the model from the current values if parameters changed.
    fn ensure_model(&mut self, function: &str) -> Result<(), Status> {
        if self.model.is_some() && !self.model_stale {
            return Ok(());
        }
        let built = M::initialize(&self.table.refs, &mut self.values).and_then(|model| {
            model
                .check_interface(&self.table.refs, &self.values, self.interface)
                .map(|()| model)
        });
        match built {
            Ok(mut model) => {
                // The outputs at the FMU's clock (a time-varying model such as a road).
                model.calculate_outputs(&self.table.refs, &mut self.values, self.time);
                if let Some((name, value)) = self.non_finite_output() {
                    self.model = None;
                    return Err(self.log.error(&format!(
                        "{function}: the parameters and inputs give {value} for '{name}': a \
                         parameter is too small or too large for this model"
                    )));
                }
                self.model = Some(model);
                self.model_stale = false;
                self.outputs_stale = false;
                Ok(())
            }
            Err(message) => {
                self.model = None;
                Err(self.log.error(&format!("{function}: {message}")))
            }
        }
    }

    /// `fmi2ExitInitializationMode`: validates the parameters and builds the model. A refused
    /// parameter set leaves the instance in initialization mode, so the master can correct it.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.ensure_model(self.log.names().exit_initialization_mode) {
            return status;
        }
        if self.interface == Interface::ModelExchange {
            // The discrete state from the inputs at the end of initialisation: ME leaves
            // initialisation in event mode.
            self.update_discrete_states();
        }
        self.refresh_outputs();
        self.log.event(&format!(
            "initialization done at t = {}; {}",
            self.time,
            match self.interface {
                Interface::CoSimulation => "stepping",
                Interface::ModelExchange => "in event mode",
            }
        ));
        Status::Ok
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        self.log.event("terminated");
        Status::Ok
    }

    /// `fmi2Reset`: back to the start values, as after `fmi2Instantiate`.
    pub fn reset(&mut self) -> Status {
        self.values.copy_from_slice(&self.table.start_values);
        self.model = None;
        self.model_stale = true;
        self.outputs_stale = true;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.log.event("reset to the start values");
        Status::Ok
    }

    fn refresh_outputs(&mut self) {
        if self.outputs_stale {
            if let Some(model) = self.model.as_mut() {
                model.calculate_outputs(&self.table.refs, &mut self.values, self.time);
            }
            self.outputs_stale = false;
        }
    }

    #[inline]
    fn check_vr(&self, function: &str, vr: u32, kind: Kind) -> Result<&Variable, Status> {
        match self.table.vars.get(vr as usize) {
            Some(var) if kind.matches(var.var_type) => Ok(var),
            _ => Err(self.refuse_vr(function, vr, kind)),
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_vr(&self, function: &str, vr: u32, kind: Kind) -> Status {
        match self.table.vars.get(vr as usize) {
            None => self.log.error(&format!(
                "{function}: unknown value reference {vr} (this FMU has 0..{})",
                self.table.vars.len().saturating_sub(1)
            )),
            Some(var) => self.log.error(&format!(
                "{function}: value reference {vr} ('{}') is a {}, not a {}",
                var.name,
                type_name(var.var_type),
                kind.name()
            )),
        }
    }

    /// `fmi2Get{Real,Integer,Boolean}`: fills `out` (same length as `vrs`) or refuses all.
    pub fn get(&mut self, function: &str, kind: Kind, vrs: &[u32], out: &mut [f64]) -> Status {
        for &vr in vrs {
            if let Err(status) = self.check_vr(function, vr, kind) {
                return status;
            }
        }
        if self.state == State::InitializationMode {
            let wants_calculated = vrs.iter().any(|&vr| {
                let v = &self.table.vars[vr as usize];
                v.initial == Some(Initial::Calculated)
            });
            if wants_calculated {
                if let Err(status) = self.ensure_model(function) {
                    return status;
                }
                self.refresh_outputs();
            }
        } else {
            self.refresh_outputs();
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = self.values[vr as usize];
        }
        Status::Ok
    }

    #[inline]
    fn check_settable(&self, function: &str, var: &Variable, value: f64) -> Result<(), Status> {
        // The common case, decided without formatting anything: a finite value for an input
        // within its range (inputs are never enumerations here; those go the full way).
        if var.causality == Causality::Input
            && (var.variability == Variability::Continuous
                || self.state != State::ContinuousTimeMode)
            && value.is_finite()
            && var.min.is_none_or(|m| value >= m)
            && var.max.is_none_or(|m| value <= m)
            && !matches!(var.var_type, VarType::Enumeration(_))
        {
            return Ok(());
        }
        self.check_settable_slow(function, var, value)
    }

    #[cold]
    #[inline(never)]
    fn check_settable_slow(
        &self,
        function: &str,
        var: &Variable,
        value: f64,
    ) -> Result<(), Status> {
        let name = &var.name;
        // FMI 2.0 section 3.2.3, footnote 5: in continuous-time mode only continuous inputs
        // change; tunable parameters and discrete inputs wait for event mode.
        let continuous_time = self.state == State::ContinuousTimeMode;
        let names = self.log.names();
        let settable = match var.causality {
            Causality::Input => !continuous_time || var.variability == Variability::Continuous,
            Causality::Parameter => match self.state {
                State::Instantiated | State::InitializationMode => {
                    var.variability != Variability::Constant
                }
                State::ContinuousTimeMode => false,
                _ => var.variability == Variability::Tunable,
            },
            _ => false,
        };
        if !settable {
            let why = match (var.causality, var.variability) {
                (Causality::Input | Causality::Parameter, _) if continuous_time => format!(
                    "in continuous-time mode only continuous inputs can be set: call {} first",
                    names.enter_event_mode
                ),
                (Causality::Parameter, Variability::Fixed) => format!(
                    "it is a fixed parameter: set it before {} (or call {} first)",
                    names.exit_initialization_mode, names.reset
                ),
                (causality, _) => format!(
                    "its causality is {:?}: only inputs and parameters can be set",
                    causality
                ),
            };
            return Err(self.log.error(&format!(
                "{function}: cannot set '{name}' in state {}: {why}",
                names.state(self.state)
            )));
        }
        if !value.is_finite() {
            return Err(self.log.error(&format!(
                "{function}: refused {value} for '{name}': values must be finite; nothing was set"
            )));
        }
        if let Some(min) = var.min {
            if value < min {
                return Err(self.log.error(&format!(
                    "{function}: refused {value} for '{name}': below its minimum {min}; nothing \
                     was set"
                )));
            }
        }
        if let Some(max) = var.max {
            if value > max {
                return Err(self.log.error(&format!(
                    "{function}: refused {value} for '{name}': above its maximum {max}; nothing \
                     was set"
                )));
            }
        }
        if let VarType::Enumeration(e) = var.var_type {
            if value < 1.0 || value > e.items.len() as f64 {
                return Err(self.log.error(&format!(
                    "{function}: refused {value} for '{name}': {} has items 1..{}",
                    e.name,
                    e.items.len()
                )));
            }
        }
        Ok(())
    }

    /// `fmi2Set{Real,Integer,Boolean}`: checks every value first, then sets all or nothing.
    pub fn set(&mut self, function: &str, kind: Kind, vrs: &[u32], values: &[f64]) -> Status {
        let n = vrs.len().min(values.len());
        self.set_with(function, kind, &vrs[..n], |i| values[i])
    }

    /// [`Instance::set`] with value `i` given by `value(i)` (called twice per value: once to
    /// check, once to store), so that a converting setter needs no buffer.
    #[inline]
    pub(crate) fn set_with(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[u32],
        value: impl Fn(usize) -> f64,
    ) -> Status {
        for (i, &vr) in vrs.iter().enumerate() {
            let value = value(i);
            let var = match self.check_vr(function, vr, kind) {
                Ok(var) => var,
                Err(status) => return status,
            };
            if let Err(status) = self.check_settable(function, var, value) {
                return status;
            }
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let value = value(i);
            let index = vr as usize;
            if self.values[index] != value {
                self.values[index] = value;
                if self.table.vars[index].causality == Causality::Parameter
                    && matches!(self.state, State::Instantiated | State::InitializationMode)
                {
                    self.model_stale = true;
                }
                self.outputs_stale = true;
            }
        }
        Status::Ok
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, current_time: f64, step: f64) -> Status {
        let names = self.log.names();
        let f = names.do_step;
        if !step.is_finite() || step <= 0.0 {
            return self.log.error(&format!(
                "{f}: communicationStepSize must be finite and > 0, got {step}"
            ));
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !current_time.is_finite() || (current_time - self.time).abs() > tolerance {
            return self.log.error(&format!(
                "{f}: currentCommunicationPoint {current_time} is not the FMU's time {} \
                 (tolerance {tolerance:e}); restore an FMU state to step from another time",
                self.time
            ));
        }
        // One clock: the model steps from the communication point (the FMU's time, to the
        // tolerance above) and the FMU's time becomes its end (FMI 2.0).
        let start = current_time;
        let end = start + step;
        if !end.is_finite() {
            return self.log.error(&format!(
                "{f}: the step from {current_time} by {step} does not end at a finite time"
            ));
        }
        if let Some(stop) = self.stop_time {
            if end > stop + 1e-9 * stop.abs().max(1.0) {
                return self.log.error(&format!(
                    "{f}: the step to {end} goes past stopTime {stop} of {}",
                    names.setup_experiment
                ));
            }
        }
        let Some(model) = self.model.as_mut() else {
            return self
                .log
                .error(&format!("{f}: the model was not built (internal error)"));
        };
        match model.do_step(&self.table.refs, &mut self.values, start, step) {
            Ok(()) => {
                self.time = end;
                self.outputs_stale = false;
                if self.outputs_finite() {
                    return Status::Ok;
                }
                if let Some((name, value)) = self.non_finite_output() {
                    self.state = State::Error;
                    return self.log.error(&format!(
                        "{f}: step from t = {current_time} by {step} gives {value} for \
                         '{name}' (inputs or parameters far outside the model's range?); the \
                         instance is in the Error state (restore an FMU state or reset)"
                    ));
                }
                Status::Ok
            }
            Err(message) => {
                self.state = State::Error;
                self.log.error(&format!(
                    "{f}: step from t = {current_time} by {step} failed: {message}; the \
                     instance is in the Error state (restore an FMU state or reset)"
                ))
            }
        }
    }

    /// `fmi2GetFMUstate`: a copy of everything.
    pub fn snapshot(&mut self) -> Snapshot<M> {
        self.refresh_outputs();
        Snapshot {
            guid_hash: self.table.guid_hash,
            interface: self.interface,
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.clone(),
            model: self.model.clone(),
            model_stale: self.model_stale,
        }
    }

    /// Overwrites `into` with the current state without reallocating where possible.
    pub fn snapshot_into(&mut self, into: &mut Snapshot<M>) {
        self.refresh_outputs();
        into.guid_hash = self.table.guid_hash;
        into.interface = self.interface;
        into.state = self.state;
        into.time = self.time;
        into.start_time = self.start_time;
        into.stop_time = self.stop_time;
        into.values.clone_from(&self.values);
        into.model.clone_from(&self.model);
        into.model_stale = self.model_stale;
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Status {
        if snapshot.guid_hash != self.table.guid_hash || snapshot.values.len() != self.values.len()
        {
            return self.log.error(&format!(
                "{}: the FMU state belongs to another FMU; nothing restored",
                self.log.names().set_fmu_state
            ));
        }
        if snapshot.interface != self.interface {
            return self.log.error(&format!(
                "{}: the FMU state was saved by a {} instance, this one is {}; \
                 nothing restored",
                self.log.names().set_fmu_state,
                snapshot.interface.name(),
                self.interface.name()
            ));
        }
        self.state = snapshot.state;
        self.time = snapshot.time;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.values.clone_from(&snapshot.values);
        self.model.clone_from(&snapshot.model);
        self.model_stale = self.model.is_none() || snapshot.model_stale;
        self.outputs_stale = false;
        self.log.event(&format!(
            "FMU state restored: t = {}, state {}",
            self.time,
            self.log.names().state(self.state)
        ));
        Status::Ok
    }

    /// Rebuilds the model of a deserialized state from its saved values.
    pub(crate) fn rebuild_model(&self, values: &[f64], model_bytes: &[u8]) -> Result<M, String> {
        let mut scratch = values.to_vec();
        let mut model = M::initialize(&self.table.refs, &mut scratch)?;
        model.load_state(model_bytes)?;
        Ok(model)
    }
}

/// Model Exchange and directional derivatives.
impl<M: Model> Instance<M> {
    fn model_or_error(&self, function: &str) -> Result<&M, Status> {
        self.model.as_ref().ok_or_else(|| {
            self.log.error(&format!(
                "{function}: the model was not built (internal error)"
            ))
        })
    }

    fn check_n_states(&self, function: &str, n: usize) -> Result<(), Status> {
        if n == self.table.n_states {
            Ok(())
        } else {
            Err(self.log.error(&format!(
                "{function}: {} is {n}, this FMU has {} continuous states",
                self.log.names().n_states,
                self.table.n_states
            )))
        }
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Status {
        if !t.is_finite() {
            return self.log.error(&format!(
                "{}: time must be finite, got {t}; nothing was set",
                self.log.names().set_time
            ));
        }
        if t != self.time {
            self.time = t;
            self.outputs_stale = true;
        }
        Status::Ok
    }

    /// `fmi2SetContinuousStates`: all or nothing.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let f = self.log.names().set_continuous_states;
        if let Err(status) = self.check_n_states(f, x.len()) {
            return status;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return self.log.error(&format!(
                "{f}: refused {} for state {i} ('{}'): states must be finite; nothing was set",
                x[i],
                self.table.vars[self.state_vr(i)].name
            ));
        }
        let Some(model) = self.model.as_mut() else {
            return self
                .log
                .error(&format!("{f}: the model was not built (internal error)"));
        };
        model.set_continuous_states(x);
        self.outputs_stale = true;
        Status::Ok
    }

    fn state_vr(&self, i: usize) -> usize {
        self.table
            .state_index
            .iter()
            .position(|&s| s == Some(i))
            .unwrap_or(0)
    }

    /// `fmi2GetContinuousStates` (in initialization mode the model is built first).
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        let f = self.log.names().get_continuous_states;
        if let Err(status) = self.check_n_states(f, x.len()) {
            return status;
        }
        if let Err(status) = self.ensure_model(f) {
            return status;
        }
        match self.model_or_error(f) {
            Ok(model) => {
                model.continuous_states(x);
                Status::Ok
            }
            Err(status) => status,
        }
    }

    /// `fmi2GetDerivatives`: the derivatives at the current time, states and inputs. Does not
    /// allocate.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        let f = self.log.names().get_derivatives;
        if let Err(status) = self.check_n_states(f, dx.len()) {
            return status;
        }
        let model = match self.model_or_error(f) {
            Ok(model) => model,
            Err(status) => return status,
        };
        model.derivatives(&self.table.refs, &self.values, self.time, dx);
        self.finite_result(f, "derivatives", dx)
    }

    /// `Ok` if every value `function` computed is finite; else the instance moves to the
    /// Error state with a message naming `what`.
    #[inline]
    fn finite_result(&mut self, function: &str, what: &str, out: &[f64]) -> Status {
        // `v * 0` is 0 for a finite `v` and NaN otherwise: one branch-free pass decides.
        if out.iter().fold(0.0, |acc, &v| acc + v * 0.0) == 0.0 {
            return Status::Ok;
        }
        self.state = State::Error;
        self.log.error(&format!(
            "{function}: the {what} at t = {} are not finite (states or inputs far outside the \
             model's range?); the instance is in the Error state",
            self.time
        ))
    }

    /// `fmi2GetNominalsOfContinuousStates`: 1 for every state (the states are perturbations
    /// from equilibrium of order one in SI units).
    pub fn get_nominals(&self, x: &mut [f64]) -> Status {
        if let Err(status) = self.check_n_states(self.log.names().get_nominals, x.len()) {
            return status;
        }
        x.fill(1.0);
        Status::Ok
    }

    /// `fmi2GetEventIndicators`: the model's indicators at the current time, states and
    /// inputs (in initialization mode the model is built first). Does not allocate.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Status {
        self.event_indicators_for(self.log.names().get_event_indicators, z)
    }

    /// The event indicators for `function` (`fmi3GetFloat64` reads them as a variable).
    pub(crate) fn event_indicators_for(&mut self, f: &str, z: &mut [f64]) -> Status {
        if z.len() != self.table.n_event_indicators {
            return self.log.error(&format!(
                "{f}: {} is {}, this FMU has {} event indicators (numberOfEventIndicators)",
                self.log.names().n_event_indicators,
                z.len(),
                self.table.n_event_indicators
            ));
        }
        if z.is_empty() {
            return Status::Ok;
        }
        if let Err(status) = self.ensure_model(f) {
            return status;
        }
        let model = match self.model_or_error(f) {
            Ok(model) => model,
            Err(status) => return status,
        };
        model.event_indicators(&self.table.refs, &self.values, self.time, z);
        self.finite_result(f, "event indicators", z)
    }

    /// `fmi2NewDiscreteStates`: the model updates its discrete state from the current time
    /// and inputs ([`Model::update_discrete_states`]); the outputs follow. No time events, no
    /// further iteration needed (the event info stays all false).
    pub fn new_discrete_states(&mut self) -> Status {
        self.update_discrete_states();
        Status::Ok
    }

    fn update_discrete_states(&mut self) {
        if let Some(model) = self.model.as_mut() {
            model.update_discrete_states(&self.table.refs, &self.values, self.time);
            self.outputs_stale = true;
        }
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J dv_known` with the exact partials of
    /// [`Model::partial`]. Unknowns: outputs and (ME) state derivatives; knowns: inputs and
    /// (ME) continuous states. Anything else is refused with the offending reference.
    pub fn directional_derivative(
        &mut self,
        call: &DerivativeCall,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        let f = call.function;
        let me = self.interface == Interface::ModelExchange;
        let mut known_kinds = [Known::Input(0); 64];
        if knowns.len() > known_kinds.len() {
            return self.log.error(&format!(
                "{f}: {} knowns; at most {} per call (call again for the rest)",
                knowns.len(),
                known_kinds.len()
            ));
        }
        for (slot, &vr) in known_kinds.iter_mut().zip(knowns) {
            let vr = vr as usize;
            let Some(var) = self.table.vars.get(vr) else {
                return self.log.error(&format!(
                    "{f}: unknown value reference {vr} in {}",
                    call.knowns
                ));
            };
            *slot = match (self.table.state_index[vr], var.causality) {
                (Some(i), _) if me => Known::State(i),
                (_, Causality::Input) if var.var_type == VarType::Real => Known::Input(vr),
                _ => {
                    return self.log.error(&format!(
                        "{f}: '{}' ({} {vr}) is not a known: the knowns are the Real inputs{}",
                        var.name,
                        call.knowns,
                        if me {
                            " and the continuous states"
                        } else {
                            " (CoSimulation)"
                        }
                    ))
                }
            };
        }
        if let Some(i) = dv_known.iter().position(|v| !v.is_finite()) {
            return self.log.error(&format!(
                "{f}: {}[{i}] is {}; must be finite",
                call.seed, dv_known[i]
            ));
        }
        for &vr in unknowns {
            let vr = vr as usize;
            let ok = self.table.vars.get(vr).is_some_and(|v| {
                v.var_type == VarType::Real
                    && (v.causality == Causality::Output
                        || (me && self.table.derivative_index[vr].is_some()))
            });
            if !ok {
                let name = self
                    .table
                    .vars
                    .get(vr)
                    .map_or("?".into(), |v| v.name.to_string());
                return self.log.error(&format!(
                    "{f}: '{name}' ({} {vr}) is not an unknown of ModelStructure: the \
                     unknowns are the Real outputs{}",
                    call.unknowns,
                    if me { " and the state derivatives" } else { "" }
                ));
            }
        }
        if self.state == State::InitializationMode {
            if let Err(status) = self.ensure_model(f) {
                return status;
            }
        }
        let Some(model) = self.model.as_ref() else {
            return self
                .log
                .error(&format!("{f}: the model was not built (internal error)"));
        };
        let refs = &self.table.refs;
        for (out, &vr) in dv_unknown.iter_mut().zip(unknowns) {
            let vr = vr as usize;
            let unknown = match self.table.derivative_index[vr] {
                Some(i) if me => Unknown::Derivative(i),
                _ => Unknown::Output(vr),
            };
            let mut sum = 0.0;
            for (&known, &dv) in known_kinds.iter().zip(dv_known) {
                if let Some(p) = model.partial(refs, unknown, known) {
                    sum += p * dv;
                }
            }
            *out = sum;
        }
        Status::Ok
    }
}

/// Which typed getter/setter a call came through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2GetReal` / `fmi2SetReal`.
    Real,
    /// `fmi2GetInteger` / `fmi2SetInteger` (Integer and Enumeration variables).
    Integer,
    /// `fmi2GetBoolean` / `fmi2SetBoolean`, `fmi3GetBoolean` / `fmi3SetBoolean`.
    Boolean,
    /// `fmi3GetInt32` / `fmi3SetInt32`: Integer variables only.
    Int32,
    /// `fmi3GetInt64` / `fmi3SetInt64`: Enumeration variables (FMI 3.0 reads and writes them
    /// as Int64).
    Int64,
}

impl Kind {
    fn matches(self, t: VarType) -> bool {
        matches!(
            (self, t),
            (Kind::Real, VarType::Real)
                | (Kind::Integer, VarType::Integer)
                | (Kind::Integer, VarType::Enumeration(_))
                | (Kind::Boolean, VarType::Boolean)
                | (Kind::Int32, VarType::Integer)
                | (Kind::Int64, VarType::Enumeration(_))
        )
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::Int32 => "Int32",
            Kind::Int64 => "Int64 (Enumeration)",
        }
    }
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::Enumeration(_) => "Enumeration",
    }
}
