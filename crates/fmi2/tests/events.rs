//! Event indicators and discrete states through the layer's C entry points, on a toy relay:
//! output `high` = u > threshold, with one event indicator z = u - threshold. In Model Exchange
//! the relay's state changes only in event mode (fmi2ExitInitializationMode and
//! fmi2NewDiscreteStates call `Model::update_discrete_states`); Co-Simulation never calls it.

use std::ffi::CString;
use std::ptr;

use seatvib_fmi2::export as x;
use seatvib_fmi2::ffi::*;
use seatvib_fmi2::{
    describe, Capabilities, DefaultExperiment, Model, ModelInfo, TableBuilder, VarType, Variable,
};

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
        version: "1",
        author: "",
        license: "",
        copyright: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
        },
        enum_types: &[],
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

static RELAY_TABLE: seatvib_fmi2::instance::TableSlot<Relay> =
    seatvib_fmi2::instance::TableSlot::new();

struct Instance {
    c: fmi2Component,
    v: RelayVars,
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: a live component of this test.
        unsafe { x::free_instance::<Relay>(self.c) };
    }
}

impl Instance {
    fn new(kind: fmi2Type) -> Instance {
        let name = CString::new("relay").unwrap();
        let guid = CString::new(describe::<Relay>().guid).unwrap();
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: ptr::null_mut(),
        };
        // SAFETY: valid C strings and callbacks that outlive the call.
        let c = unsafe {
            x::instantiate::<Relay>(
                &RELAY_TABLE,
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                ptr::null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        let v = Relay::declare(&mut TableBuilder::new());
        Instance { c, v }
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

    fn enter(&self, name: &str, which: seatvib_fmi2::machine::Function) {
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
    use seatvib_fmi2::machine::Function;
    let me = Instance::new(FMI2_MODEL_EXCHANGE);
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
    let cs = Instance::new(FMI2_CO_SIMULATION);
    cs.initialize();
    cs.set_u(2.0);
    assert!(cs.high());
    cs.set_u(0.5);
    assert!(!cs.high());
    assert_eq!(cs.indicators(1).0, FMI2_ERROR, "not a CS function");
}
