//! The FMI layer through its C entry points, on toy models: an integrator y' = u with a gain
//! parameter, a tunable, a Boolean and an enumeration, and an input that makes the model panic;
//! and a relay with an event indicator and a discrete state (Model Exchange events).

mod common;

use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;

use seatvib_fmi::export as x;
use seatvib_fmi::ffi::*;
use seatvib_fmi::{
    describe, Capabilities, EnumType, Model, ModelInfo, TableBuilder, VarType, Variability,
    Variable,
};

static MODE: EnumType = EnumType {
    name: "Mode",
    items: &[("plain", "y' = u"), ("double", "y' = 2 u")],
};

#[derive(Clone)]
struct Toy {
    y: f64,
}

#[derive(Clone)]
struct ToyVars {
    gain: usize,
    offset: usize,
    enabled: usize,
    mode: usize,
    u: usize,
    y: usize,
    y_plus_u: usize,
}

impl Model for Toy {
    type Vars = ToyVars;
    const INFO: ModelInfo = ModelInfo {
        enum_types: &[&MODE],
        ..common::INFO
    };

    fn declare(t: &mut TableBuilder) -> ToyVars {
        let gain =
            t.add(Variable::parameter("gain", 1.0, None, "gain").with_range(Some(0.0), None));
        let offset = t.add(
            Variable::parameter("offset", 0.0, None, "output offset")
                .with_variability(Variability::Tunable),
        );
        let enabled = t.add(
            Variable::parameter("enabled", 1.0, None, "integrate")
                .with_type(VarType::Boolean)
                .with_variability(Variability::Tunable),
        );
        let mode = t.add(
            Variable::parameter("mode", 1.0, None, "mode").with_type(VarType::Enumeration(&MODE)),
        );
        let u = t.add(Variable::input("u", 0.0, None, "input"));
        let y = t.add(Variable::output("y", None, "state"));
        let y_plus_u = t.add(Variable::output("y_plus_u", None, "y + u").with_dependencies(&[u]));
        ToyVars {
            gain,
            offset,
            enabled,
            mode,
            u,
            y,
            y_plus_u,
        }
    }

    fn initialize(v: &ToyVars, values: &mut [f64]) -> Result<Self, String> {
        if values[v.gain] == 13.0 {
            return Err("gain 13 is unlucky".into());
        }
        let toy = Toy { y: 0.0 };
        let mut toy2 = toy.clone();
        toy2.calculate_outputs(v, values, 0.0);
        Ok(toy)
    }

    fn calculate_outputs(&mut self, v: &ToyVars, values: &mut [f64], _t: f64) {
        values[v.y] = self.y + values[v.offset];
        values[v.y_plus_u] = self.y + values[v.u];
    }

    fn do_step(&mut self, v: &ToyVars, values: &mut [f64], _t: f64, h: f64) -> Result<(), String> {
        if values[v.u] == 666.0 {
            panic!("the toy model panics on u = 666");
        }
        if values[v.u] == 777.0 {
            return Err("u = 777 breaks the step".into());
        }
        if values[v.enabled] != 0.0 {
            self.y += values[v.gain] * values[v.mode] * values[v.u] * h;
        }
        self.calculate_outputs(v, values, 0.0);
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.y.to_le_bytes());
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let b: [u8; 8] = bytes.try_into().map_err(|_| "need 8 bytes".to_string())?;
        self.y = f64::from_le_bytes(b);
        Ok(())
    }
}

thread_local! {
    static LOG: RefCell<Vec<(i32, String)>> = const { RefCell::new(Vec::new()) };
}

unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    status: i32,
    _category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the layer always calls with format "%s" and one C string argument.
    let format = unsafe { CStr::from_ptr(format) }.to_str().unwrap();
    assert_eq!(format, "%s");
    let message = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.with(|l| l.borrow_mut().push((status, message)));
}

/// The toy's table registration, as `export_fmu!` makes one per model type.
static TOY_TABLE: seatvib_fmi::instance::TableSlot<Toy> = seatvib_fmi::instance::TableSlot::new();

fn callbacks() -> fmi2CallbackFunctions {
    common::callbacks_with(logger)
}

fn last_log() -> String {
    LOG.with(|l| l.borrow().last().map(|m| m.1.clone()).unwrap_or_default())
}

struct Fmu {
    c: fmi2Component,
    v: ToyVars,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { x::free_instance::<Toy>(self.c) };
    }
}

fn instantiate_with(guid: &str, kind: fmi2Type) -> fmi2Component {
    instantiate_in(&TOY_TABLE, guid, kind)
}

fn instantiate_in<M: Model>(
    table: &'static seatvib_fmi::instance::TableSlot<M>,
    guid: &str,
    kind: fmi2Type,
) -> fmi2Component {
    let name = CString::new("toy").unwrap();
    let guid = CString::new(guid).unwrap();
    let cb = callbacks();
    unsafe {
        x::instantiate::<M>(
            table,
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    }
}

fn new_fmu() -> Fmu {
    let c = instantiate_with(&describe::<Toy>().guid, FMI2_CO_SIMULATION);
    assert!(!c.is_null());
    let v = Toy::declare(&mut TableBuilder::new());
    Fmu { c, v }
}

impl Fmu {
    fn set(&self, vr: usize, value: f64) -> i32 {
        let vr = vr as u32;
        unsafe { x::set_real::<Toy>(self.c, &vr, 1, &value) }
    }
    fn get(&self, vr: usize) -> f64 {
        let vr = vr as u32;
        let mut value = f64::NAN;
        assert_eq!(
            unsafe { x::get_real::<Toy>(self.c, &vr, 1, &mut value) },
            FMI2_OK
        );
        value
    }
    fn init(&self) {
        unsafe {
            assert_eq!(
                x::setup_experiment::<Toy>(self.c, 0, 0.0, 0.0, 0, 0.0),
                FMI2_OK
            );
            assert_eq!(x::enter_initialization_mode::<Toy>(self.c), FMI2_OK);
            assert_eq!(x::exit_initialization_mode::<Toy>(self.c), FMI2_OK);
        }
    }
    fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { x::do_step::<Toy>(self.c, t, h, 0) }
    }
}

#[test]
fn instantiate_checks_guid_and_type() {
    assert!(instantiate_with("{wrong}", FMI2_CO_SIMULATION).is_null());
    assert!(last_log().contains("wrong GUID"), "{}", last_log());
    let guid = describe::<Toy>().guid;
    assert!(instantiate_with(&guid, FMI2_MODEL_EXCHANGE).is_null());
    assert!(last_log().contains("ModelExchange"), "{}", last_log());
    let cb = callbacks();
    let c = unsafe {
        x::instantiate::<Toy>(
            &TOY_TABLE,
            ptr::null(),
            FMI2_CO_SIMULATION,
            ptr::null(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let no_callbacks = unsafe {
        x::instantiate::<Toy>(
            &TOY_TABLE,
            ptr::null(),
            1,
            ptr::null(),
            ptr::null(),
            ptr::null(),
            0,
            0,
        )
    };
    assert!(no_callbacks.is_null());
}

#[test]
fn integrates_and_keeps_time() {
    let f = new_fmu();
    f.init();
    f.set(f.v.u, 2.0);
    assert_eq!(
        f.get(f.v.y_plus_u),
        2.0,
        "direct feedthrough recomputed on get"
    );
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(f.step(t, 0.1), FMI2_OK);
        t += 0.1;
    }
    assert!((f.get(f.v.y) - 2.0).abs() < 1e-12);
    assert_eq!(f.step(0.5, 0.1), FMI2_ERROR, "wrong communication point");
    assert!(last_log().contains("currentCommunicationPoint"));
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(f.step(t, h), FMI2_ERROR);
        assert!(last_log().contains("communicationStepSize"));
    }
    assert_eq!(
        f.step(t, 0.1),
        FMI2_OK,
        "refusals leave the instance usable"
    );
}

#[test]
fn refused_sets_change_nothing() {
    let f = new_fmu();
    f.init();
    assert_eq!(f.set(f.v.u, f64::NAN), FMI2_ERROR);
    assert!(last_log().contains("'u'"), "{}", last_log());
    assert_eq!(f.get(f.v.u), 0.0);
    // All or nothing: a good value and a bad value in one call set neither.
    let vrs = [f.v.u as u32, f.v.offset as u32];
    let values = [5.0, f64::INFINITY];
    assert_eq!(
        unsafe { x::set_real::<Toy>(f.c, vrs.as_ptr(), 2, values.as_ptr()) },
        FMI2_ERROR
    );
    assert_eq!(f.get(f.v.u), 0.0);
    assert_eq!(
        f.set(f.v.gain, 2.0),
        FMI2_ERROR,
        "fixed parameter after init"
    );
    assert!(last_log().contains("fixed parameter"), "{}", last_log());
    assert_eq!(
        f.set(f.v.offset, 0.5),
        FMI2_OK,
        "tunable parameter after init"
    );
    assert_eq!(f.get(f.v.y), 0.5);
    assert_eq!(f.set(f.v.y, 1.0), FMI2_ERROR, "outputs cannot be set");
    assert_eq!(f.set(99, 1.0), FMI2_ERROR);
    assert!(last_log().contains("unknown value reference 99"));
    // n = 0 with NULL arrays is fine; n > 0 with NULL is refused.
    unsafe {
        assert_eq!(
            x::set_real::<Toy>(f.c, ptr::null(), 0, ptr::null()),
            FMI2_OK
        );
        assert_eq!(
            x::get_real::<Toy>(f.c, ptr::null(), 0, ptr::null_mut()),
            FMI2_OK
        );
        assert_eq!(
            x::get_real::<Toy>(f.c, ptr::null(), 1, ptr::null_mut()),
            FMI2_ERROR
        );
        assert_eq!(
            x::get_real::<Toy>(ptr::null_mut(), ptr::null(), 0, ptr::null_mut()),
            FMI2_ERROR
        );
    }
}

#[test]
fn range_boolean_and_enumeration() {
    let f = new_fmu();
    assert_eq!(f.set(f.v.gain, -1.0), FMI2_ERROR, "below min");
    assert!(last_log().contains("minimum"));
    let vr = f.v.mode as u32;
    unsafe {
        assert_eq!(
            x::set_integer::<Toy>(f.c, &vr, 1, &3),
            FMI2_ERROR,
            "enum out of range"
        );
        assert_eq!(x::set_integer::<Toy>(f.c, &vr, 1, &2), FMI2_OK);
        assert_eq!(
            x::set_real::<Toy>(f.c, &vr, 1, &2.0),
            FMI2_ERROR,
            "wrong type"
        );
        let b = f.v.enabled as u32;
        assert_eq!(
            x::set_boolean::<Toy>(f.c, &b, 1, &42),
            FMI2_OK,
            "any non-zero is true"
        );
        f.init();
        let mut out = 0;
        assert_eq!(x::get_boolean::<Toy>(f.c, &b, 1, &mut out), FMI2_OK);
        assert_eq!(out, 1);
        assert_eq!(x::get_integer::<Toy>(f.c, &vr, 1, &mut out), FMI2_OK);
        assert_eq!(out, 2);
    }
    f.set(f.v.u, 1.0);
    f.step(0.0, 1.0);
    assert_eq!(f.get(f.v.y), 2.0, "mode double");
}

#[test]
fn state_machine() {
    let f = new_fmu();
    assert_eq!(f.step(0.0, 0.1), FMI2_ERROR, "step before init");
    assert!(last_log().contains("illegal call sequence"));
    unsafe {
        assert_eq!(x::exit_initialization_mode::<Toy>(f.c), FMI2_ERROR);
        assert_eq!(x::enter_initialization_mode::<Toy>(f.c), FMI2_OK);
        // A refused parameter set keeps initialization mode; correcting it succeeds.
        assert_eq!(f.set(f.v.gain, 13.0), FMI2_OK);
        assert_eq!(x::exit_initialization_mode::<Toy>(f.c), FMI2_ERROR);
        assert!(last_log().contains("unlucky"));
        assert_eq!(f.set(f.v.gain, 1.0), FMI2_OK);
        assert_eq!(x::exit_initialization_mode::<Toy>(f.c), FMI2_OK);
        assert_eq!(x::terminate::<Toy>(f.c), FMI2_OK);
        assert_eq!(f.step(0.0, 0.1), FMI2_ERROR, "step after terminate");
        assert_eq!(x::reset::<Toy>(f.c), FMI2_OK);
    }
    f.init();
    assert_eq!(f.step(0.0, 0.1), FMI2_OK);
}

#[test]
fn step_failure_and_panic() {
    let f = new_fmu();
    f.init();
    f.set(f.v.u, 777.0);
    assert_eq!(f.step(0.0, 0.1), FMI2_ERROR);
    assert_eq!(f.step(0.0, 0.1), FMI2_ERROR, "doStep after an error");
    assert!(last_log().contains("illegal call sequence"));
    unsafe { assert_eq!(x::reset::<Toy>(f.c), FMI2_OK) };
    f.init();
    f.set(f.v.u, 666.0);
    assert_eq!(f.step(0.0, 0.1), FMI2_FATAL);
    assert!(last_log().contains("panic"));
    assert_eq!(f.set(f.v.u, 1.0), FMI2_ERROR, "fatal: only free allowed");
}

#[test]
fn fmu_state_copy_and_serialization() {
    let f = new_fmu();
    f.init();
    f.set(f.v.u, 1.0);
    f.step(0.0, 0.5);
    let mut state: fmi2FMUstate = ptr::null_mut();
    unsafe { assert_eq!(x::get_fmu_state::<Toy>(f.c, &mut state), FMI2_OK) };
    f.step(0.5, 0.5);
    let y_end = f.get(f.v.y);
    unsafe { assert_eq!(x::set_fmu_state::<Toy>(f.c, state), FMI2_OK) };
    assert_eq!(f.get(f.v.y), 0.5);
    f.step(0.5, 0.5);
    assert_eq!(f.get(f.v.y).to_bits(), y_end.to_bits());

    let mut size = 0usize;
    unsafe {
        assert_eq!(
            x::serialized_fmu_state_size::<Toy>(f.c, state, &mut size),
            FMI2_OK
        )
    };
    let mut bytes = vec![0 as c_char; size];
    unsafe {
        assert_eq!(
            x::serialize_fmu_state::<Toy>(f.c, state, bytes.as_mut_ptr(), size),
            FMI2_OK
        );
        assert_eq!(
            x::serialize_fmu_state::<Toy>(f.c, state, bytes.as_mut_ptr(), size - 1),
            FMI2_ERROR
        );
    }
    let g = new_fmu();
    let mut restored: fmi2FMUstate = ptr::null_mut();
    unsafe {
        assert_eq!(
            x::de_serialize_fmu_state::<Toy>(g.c, bytes.as_ptr(), size, &mut restored),
            FMI2_OK
        );
        assert_eq!(x::set_fmu_state::<Toy>(g.c, restored), FMI2_OK);
    }
    assert_eq!(g.get(f.v.y), 0.5);
    assert_eq!(g.step(0.5, 0.5), FMI2_OK);
    assert_eq!(g.get(f.v.y).to_bits(), y_end.to_bits());

    for corrupt in [
        {
            let mut b = bytes.clone();
            b[size / 2] ^= 1;
            b
        },
        bytes[..size - 3].to_vec(),
        Vec::new(),
    ] {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let status = unsafe {
            x::de_serialize_fmu_state::<Toy>(g.c, corrupt.as_ptr(), corrupt.len(), &mut s)
        };
        assert_eq!(status, FMI2_ERROR);
        assert!(s.is_null());
    }
    unsafe {
        assert_eq!(x::free_fmu_state::<Toy>(f.c, &mut state), FMI2_OK);
        assert!(state.is_null());
        assert_eq!(
            x::free_fmu_state::<Toy>(f.c, &mut state),
            FMI2_OK,
            "NULL accepted"
        );
        assert_eq!(x::free_fmu_state::<Toy>(g.c, &mut restored), FMI2_OK);
    }
}

#[test]
fn instances_are_independent_across_threads() {
    let run = |u: f64| {
        let f = new_fmu();
        f.init();
        f.set(f.v.u, u);
        let mut t = 0.0;
        for _ in 0..1000 {
            f.step(t, 1e-3);
            t += 1e-3;
        }
        f.get(f.v.y)
    };
    let serial: Vec<f64> = (0..8).map(|i| run(i as f64)).collect();
    let threads: Vec<_> = (0..8)
        .map(|i| std::thread::spawn(move || run(i as f64)))
        .collect();
    let parallel: Vec<f64> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(serial, parallel);
}

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(
            CStr::from_ptr(x::get_types_platform()).to_str().unwrap(),
            "default"
        );
        assert_eq!(CStr::from_ptr(x::get_version()).to_str().unwrap(), "2.0");
    }
}

// ---- event indicators and discrete states: a toy relay ------------------------------------------
//
// Output `high` = u > threshold, one event indicator z = u - threshold. In Model Exchange the
// relay's state changes only in event mode (fmi2ExitInitializationMode and
// fmi2NewDiscreteStates call `Model::update_discrete_states`); Co-Simulation never calls it.

#[derive(Clone)]
struct Relay {
    /// ME: the branch frozen at the last event; `None`: evaluate directly (CS).
    frozen: Option<bool>,
}

#[derive(Clone)]
struct RelayVars {
    threshold: usize,
    u: usize,
    high: usize,
}

impl Model for Relay {
    type Vars = RelayVars;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Relay",
        description: "toy relay",
        enum_types: &[],
        ..Toy::INFO
    };
    const CAPABILITIES: Capabilities = Capabilities {
        model_exchange: true,
        event_indicators: 1,
        ..Capabilities::CO_SIMULATION
    };

    fn declare(t: &mut TableBuilder) -> RelayVars {
        let threshold = t.add(Variable::parameter(
            "threshold",
            1.0,
            None,
            "switching level",
        ));
        let u = t.add(Variable::input("u", 0.0, None, "input"));
        let high = t.add(
            Variable::output("high", None, "u > threshold")
                .with_type(VarType::Boolean)
                .with_dependencies(&[u]),
        );
        RelayVars { threshold, u, high }
    }

    fn initialize(_v: &RelayVars, _values: &mut [f64]) -> Result<Self, String> {
        Ok(Relay { frozen: None })
    }

    fn calculate_outputs(&mut self, v: &RelayVars, values: &mut [f64], _t: f64) {
        let high = self.frozen.unwrap_or(values[v.u] > values[v.threshold]);
        values[v.high] = f64::from(u8::from(high));
    }

    fn do_step(&mut self, v: &RelayVars, values: &mut [f64], t: f64, h: f64) -> Result<(), String> {
        self.calculate_outputs(v, values, t + h);
        Ok(())
    }

    fn event_indicators(&self, v: &RelayVars, values: &[f64], _t: f64, z: &mut [f64]) {
        z[0] = values[v.u] - values[v.threshold];
    }

    fn update_discrete_states(&mut self, v: &RelayVars, values: &[f64], _t: f64) {
        self.frozen = Some(values[v.u] > values[v.threshold]);
    }

    fn save_state(&self, _out: &mut Vec<u8>) {}

    fn load_state(&mut self, _bytes: &[u8]) -> Result<(), String> {
        Ok(())
    }
}

static RELAY_TABLE: seatvib_fmi::instance::TableSlot<Relay> =
    seatvib_fmi::instance::TableSlot::new();

struct RelayFmu {
    c: fmi2Component,
    v: RelayVars,
}

impl Drop for RelayFmu {
    fn drop(&mut self) {
        // SAFETY: a live component of this test.
        unsafe { x::free_instance::<Relay>(self.c) };
    }
}

impl RelayFmu {
    fn new(kind: fmi2Type) -> RelayFmu {
        let c = instantiate_in(&RELAY_TABLE, &describe::<Relay>().guid, kind);
        assert!(!c.is_null());
        let v = Relay::declare(&mut TableBuilder::new());
        RelayFmu { c, v }
    }

    fn set_u(&self, value: f64) {
        let vr = self.v.u as u32;
        // SAFETY: live component, one value.
        assert_eq!(
            unsafe { x::set_real::<Relay>(self.c, &vr, 1, &value) },
            FMI2_OK
        );
    }

    fn high(&self) -> bool {
        let vr = self.v.high as u32;
        let mut value = -1;
        // SAFETY: live component, one value.
        assert_eq!(
            unsafe { x::get_boolean::<Relay>(self.c, &vr, 1, &mut value) },
            FMI2_OK
        );
        value != 0
    }

    fn indicators(&self, n: usize) -> (i32, [f64; 2]) {
        let mut z = [f64::NAN; 2];
        // SAFETY: live component; z holds 2 >= n values.
        let status = unsafe {
            x::get_state_array::<Relay>(self.c, x::StateArray::EventIndicators, z.as_mut_ptr(), n)
        };
        (status, z)
    }

    fn initialize(&self) {
        // SAFETY: live component.
        unsafe {
            assert_eq!(
                x::setup_experiment::<Relay>(self.c, 0, 0.0, 0.0, 0, 0.0),
                FMI2_OK
            );
            assert_eq!(x::enter_initialization_mode::<Relay>(self.c), FMI2_OK);
            assert_eq!(x::exit_initialization_mode::<Relay>(self.c), FMI2_OK);
        }
    }

    fn new_discrete_states(&self) -> fmi2EventInfo {
        let mut info = fmi2EventInfo::default();
        // SAFETY: live component, a valid event info.
        assert_eq!(
            unsafe { x::new_discrete_states::<Relay>(self.c, &mut info) },
            FMI2_OK
        );
        info
    }

    fn enter(&self, name: &str, which: seatvib_fmi::machine::Function) {
        // SAFETY: live component.
        assert_eq!(
            unsafe { x::enter_mode::<Relay>(self.c, name, which) },
            FMI2_OK
        );
    }
}

#[test]
fn the_description_carries_the_indicator_count() {
    assert_eq!(describe::<Relay>().capabilities.event_indicators, 1);
}

#[test]
fn model_exchange_changes_the_discrete_state_only_in_event_mode() {
    use seatvib_fmi::machine::Function;
    let me = RelayFmu::new(FMI2_MODEL_EXCHANGE);
    me.set_u(2.0);
    me.initialize(); // event mode: the branch from u = 2 > 1
    assert!(me.high());
    let (status, z) = me.indicators(1);
    assert_eq!((status, z[0]), (FMI2_OK, 1.0));
    let info = me.new_discrete_states();
    assert_eq!(info.new_discrete_states_needed, 0);
    me.enter(
        "fmi2EnterContinuousTimeMode",
        Function::EnterContinuousTimeMode,
    );
    me.set_u(0.5); // crossed: the indicator says so, the output waits for the event
    let (status, z) = me.indicators(1);
    assert_eq!((status, z[0]), (FMI2_OK, -0.5));
    assert!(me.high(), "switched outside event mode");
    // wrong sizes and NULL are refused
    assert_eq!(me.indicators(0).0, FMI2_ERROR);
    assert_eq!(me.indicators(2).0, FMI2_ERROR);
    // SAFETY: live component; a NULL array with n = 1 is checked before use.
    let null = unsafe {
        x::get_state_array::<Relay>(me.c, x::StateArray::EventIndicators, ptr::null_mut(), 1)
    };
    assert_eq!(null, FMI2_ERROR);
    me.enter("fmi2EnterEventMode", Function::EnterEventMode);
    assert!(me.high(), "switched before fmi2NewDiscreteStates");
    me.new_discrete_states();
    assert!(!me.high());
}

#[test]
fn co_simulation_evaluates_directly_and_has_no_indicators() {
    let cs = RelayFmu::new(FMI2_CO_SIMULATION);
    cs.initialize();
    cs.set_u(2.0);
    assert!(cs.high());
    cs.set_u(0.5);
    assert!(!cs.high());
    assert_eq!(cs.indicators(1).0, FMI2_ERROR, "not a CS function");
}
