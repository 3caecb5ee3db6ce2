//! Every refusal names the function the caller called, in that standard's words: each FMI
//! 3.0 refusal path reachable here (wrong state, NULL, bad value reference, wrong sizes,
//! NaN, unsupported functions, FMU-state misuse) is driven through the exported `fmi3*`
//! symbols of a toy FMU with a capturing logger, and its message must start with the called
//! function's name and contain no "fmi2"; the FMI 2.0 mirror through the `fmi2*` symbols must
//! contain no "fmi3". Argument names are checked against fmi2Functions.h / fmi3Functions.h
//! where a message quotes one.

mod common;

use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;

use seatvib_fmi::ffi::*;
use seatvib_fmi::fmi3::ffi::*;
use seatvib_fmi::{
    Capabilities, Known, Model, ModelInfo, TableBuilder, Unknown, VarType, Variability, Variable,
};

/// x' = -k x + u, y = x + u; `nx` is a parameter (value reference 7, not a known).
#[derive(Clone)]
struct Msg {
    x: f64,
}

#[derive(Clone)]
struct MsgVars {
    k: usize,
    u: usize,
    x: usize,
    der_x: usize,
    y: usize,
}

impl Model for Msg {
    type Vars = MsgVars;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Msg",
        description: "toy for messages",
        ..common::INFO
    };
    const CAPABILITIES: Capabilities = Capabilities {
        model_exchange: true,
        directional_derivatives: true,
        event_indicators: 1,
        ..Capabilities::CO_SIMULATION
    };

    fn state_vars(v: &MsgVars) -> Vec<usize> {
        vec![v.x]
    }

    fn derivative_vars(v: &MsgVars) -> Vec<usize> {
        vec![v.der_x]
    }

    fn declare(t: &mut TableBuilder) -> MsgVars {
        let k = t.add(Variable::parameter("k", 1.0, None, "rate").with_range(Some(0.0), None));
        t.add(
            Variable::parameter("n", 1.0, None, "count")
                .with_type(VarType::Integer)
                .with_variability(Variability::Tunable),
        );
        t.add(
            Variable::parameter("on", 1.0, None, "switch")
                .with_type(VarType::Boolean)
                .with_variability(Variability::Tunable),
        );
        let u = t.add(Variable::input("u", 0.0, None, "input"));
        let x = t.add(Variable::local("x", None, "state"));
        let der_x = t.add(Variable::local("der(x)", None, "derivative"));
        let y = t.add(Variable::output("y", None, "x + u").with_dependencies(&[u]));
        let nx = t.add(Variable::parameter("nx", 1.0, None, "not a known"));
        assert_eq!(nx, 7);
        MsgVars { k, u, x, der_x, y }
    }

    fn initialize(_v: &MsgVars, _values: &mut [f64]) -> Result<Self, String> {
        Ok(Msg { x: 0.0 })
    }

    fn calculate_outputs(&mut self, v: &MsgVars, values: &mut [f64], _t: f64) {
        values[v.x] = self.x;
        values[v.der_x] = -values[v.k] * self.x + values[v.u];
        values[v.y] = self.x + values[v.u];
    }

    fn do_step(&mut self, v: &MsgVars, values: &mut [f64], t: f64, h: f64) -> Result<(), String> {
        self.x += h * (-values[v.k] * self.x + values[v.u]);
        self.calculate_outputs(v, values, t + h);
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x[0] = self.x;
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.x = x[0];
    }

    fn derivatives(&self, v: &MsgVars, values: &[f64], _t: f64, dx: &mut [f64]) {
        dx[0] = -values[v.k] * self.x + values[v.u];
    }

    fn event_indicators(&self, _v: &MsgVars, _values: &[f64], _t: f64, z: &mut [f64]) {
        z[0] = self.x - 1.0;
    }

    fn partial(&self, v: &MsgVars, unknown: Unknown, known: Known) -> Option<f64> {
        match (unknown, known) {
            (Unknown::Output(o), Known::Input(_)) if o == v.y => Some(1.0),
            (Unknown::Output(o), Known::State(_)) if o == v.y => Some(1.0),
            (Unknown::Derivative(_), Known::State(_)) => Some(-1.0),
            (Unknown::Derivative(_), Known::Input(_)) => Some(1.0),
            _ => None,
        }
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.x.to_le_bytes());
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let b: [u8; 8] = bytes.try_into().map_err(|_| "need 8 bytes".to_string())?;
        self.x = f64::from_le_bytes(b);
        Ok(())
    }
}

seatvib_fmi::export_fmu!(Msg);
use fmi2_exports::*;
use fmi3_exports::*;

const K: u32 = 0;
const N: u32 = 1;
const ON: u32 = 2;
const U: u32 = 3;
const Y: u32 = 6;
const NX: u32 = 7;

thread_local! {
    /// The messages logged with a status other than OK (refusals and warnings).
    static LOG: RefCell<Vec<(i32, String)>> = const { RefCell::new(Vec::new()) };
}

fn record(status: i32, message: *const c_char) {
    // SAFETY: the layer passes a NUL-terminated message.
    let message = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    if status != 0 {
        LOG.with(|l| l.borrow_mut().push((status, message)));
    }
}

unsafe extern "C" fn log3(
    _env: *mut c_void,
    status: i32,
    _category: *const c_char,
    m: *const c_char,
) {
    record(status, m);
}

unsafe extern "C" fn log2(
    _env: *mut c_void,
    _name: *const c_char,
    status: i32,
    _category: *const c_char,
    _format: *const c_char,
    message: *const c_char,
) {
    record(status, message);
}

fn take_log() -> Vec<(i32, String)> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

/// The checker of one standard: every refusal logs exactly one message that starts with the
/// called function and does not mention the other standard.
struct Check {
    other: &'static str,
    seen: usize,
}

impl Check {
    /// `status` (what `function` returned) is `expected`, and its message starts with
    /// "`function`: " and contains `part`; returns the message.
    #[track_caller]
    fn refused(&mut self, function: &str, status: i32, expected: i32, part: &str) -> String {
        let log = take_log();
        assert_eq!(status, expected, "{function}: status; log {log:?}");
        assert_eq!(log.len(), 1, "{function}: one message, got {log:?}");
        let (logged, message) = &log[0];
        assert_eq!(*logged, expected, "{message}");
        assert!(
            message.starts_with(&format!("{function}: ")),
            "does not start with {function}: {message}"
        );
        assert!(
            !message.contains(self.other),
            "mentions {}: {message}",
            self.other
        );
        assert!(message.contains(part), "no '{part}' in: {message}");
        self.seen += 1;
        message.clone()
    }
}

fn token() -> CString {
    CString::new(description().guid).unwrap()
}

fn fmi3_instance(cs: bool) -> fmi3Instance {
    let name = CString::new("msg").unwrap();
    let token = token();
    let instance = unsafe {
        if cs {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                FMI3_FALSE,
                FMI3_TRUE,
                FMI3_FALSE,
                FMI3_FALSE,
                ptr::null(),
                0,
                ptr::null_mut(),
                Some(log3),
                None,
            )
        } else {
            fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                FMI3_FALSE,
                FMI3_TRUE,
                ptr::null_mut(),
                Some(log3),
            )
        }
    };
    assert!(!instance.is_null());
    instance
}

#[test]
fn every_fmi3_refusal_names_the_fmi3_function() {
    let mut ck = Check {
        other: "fmi2",
        seen: 0,
    };
    const E: i32 = FMI3_ERROR;
    let name = CString::new("msg").unwrap();
    let token = token();
    unsafe {
        // Instantiation.
        let wrong = CString::new("{wrong}").unwrap();
        let none = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            wrong.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            Some(log3),
            None,
        );
        assert!(none.is_null());
        ck.refused("fmi3InstantiateCoSimulation", E, E, "instantiationToken");
        let none = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            FMI3_TRUE,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            Some(log3),
            None,
        );
        assert!(none.is_null());
        ck.refused("fmi3InstantiateCoSimulation", E, E, "eventModeUsed");
        let none = fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            ptr::null_mut(),
            Some(log3),
            None,
            None,
            None,
        );
        assert!(none.is_null());
        ck.refused(
            "fmi3InstantiateScheduledExecution",
            E,
            E,
            "scheduled execution",
        );

        let c = fmi3_instance(true);
        let mut v = [0.0f64; 4];
        let mut i = [0i32; 2];
        let mut b = [0u8; 2];
        let (mut t1, mut t2, mut t3, mut t4) = (0u8, 0u8, 0u8, 0.0f64);
        // Wrong state: before initialization.
        let s = fmi3DoStep(c, 0.0, 0.1, 0, &mut t1, &mut t2, &mut t3, &mut t4);
        ck.refused("fmi3DoStep", s, E, "illegal call sequence");
        let s = fmi3ExitInitializationMode(c);
        ck.refused(
            "fmi3ExitInitializationMode",
            s,
            E,
            "not allowed in state Instantiated",
        );
        let s = fmi3GetContinuousStates(c, v.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetContinuousStates",
            s,
            E,
            "fmi3InstantiateModelExchange",
        );
        let s = fmi3SetTime(c, 0.0);
        ck.refused("fmi3SetTime", s, E, "not a function of CoSimulation");
        let s = fmi3EnterEventMode(c);
        ck.refused("fmi3EnterEventMode", s, E, "no event mode");
        // Experiment arguments.
        let s = fmi3EnterInitializationMode(c, 0, 0.0, f64::NAN, 0, 0.0);
        ck.refused(
            "fmi3EnterInitializationMode",
            s,
            E,
            "startTime must be finite",
        );
        let s = fmi3EnterInitializationMode(c, 0, 0.0, 1.0, 1, 0.5);
        ck.refused("fmi3EnterInitializationMode", s, E, "stopTime");
        // Logging.
        let s = fmi3SetDebugLogging(c, 1, 1, ptr::null());
        ck.refused(
            "fmi3SetDebugLogging",
            s,
            E,
            "argument categories must not be NULL",
        );
        let bogus = CString::new("logBogus").unwrap();
        let s = fmi3SetDebugLogging(c, 1, 1, &bogus.as_ptr());
        ck.refused("fmi3SetDebugLogging", s, E, "unknown log category");

        // Getters and setters (in initialization mode): NULL, value references, sizes,
        // values.
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0), FMI3_OK);
        let vr = [U, 999];
        let s = fmi3GetFloat64(c, ptr::null(), 1, v.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetFloat64",
            s,
            E,
            "argument valueReferences must not be NULL",
        );
        let s = fmi3GetFloat64(c, vr.as_ptr(), 1, ptr::null_mut(), 1);
        ck.refused("fmi3GetFloat64", s, E, "argument values must not be NULL");
        let s = fmi3GetFloat64(c, vr.as_ptr(), 1, v.as_mut_ptr(), 2);
        ck.refused("fmi3GetFloat64", s, E, "nValues is 2");
        let s = fmi3GetFloat64(c, vr.as_ptr(), 2, v.as_mut_ptr(), 2);
        ck.refused("fmi3GetFloat64", s, E, "unknown value reference 999");
        let s = fmi3SetFloat64(c, &U, 1, &f64::NAN, 1);
        ck.refused("fmi3SetFloat64", s, E, "must be finite");
        let s = fmi3SetFloat64(c, &K, 1, &-1.0, 1);
        ck.refused("fmi3SetFloat64", s, E, "below its minimum");
        let s = fmi3SetFloat64(c, &N, 1, &1.0, 1);
        ck.refused("fmi3SetFloat64", s, E, "is a Integer, not a Real");
        let s = fmi3SetFloat64(c, &Y, 1, &1.0, 1);
        ck.refused(
            "fmi3SetFloat64",
            s,
            E,
            "only inputs and parameters can be set",
        );
        let s = fmi3GetInt32(c, &U, 1, i.as_mut_ptr(), 1);
        ck.refused("fmi3GetInt32", s, E, "not a Int32");
        let s = fmi3SetInt32(c, &N, 1, ptr::null(), 1);
        ck.refused("fmi3SetInt32", s, E, "argument values must not be NULL");
        let s = fmi3SetInt32(c, &N, 1, i.as_ptr(), 0);
        ck.refused("fmi3SetInt32", s, E, "nValues is 0");
        let s = fmi3GetBoolean(c, &N, 1, b.as_mut_ptr(), 1);
        ck.refused("fmi3GetBoolean", s, E, "not a Boolean");
        let s = fmi3SetBoolean(c, &999, 1, b.as_ptr(), 1);
        ck.refused("fmi3SetBoolean", s, E, "unknown value reference 999");
        let s = fmi3GetInt64(c, &N, 1, ptr::null_mut(), 1);
        ck.refused("fmi3GetInt64", s, E, "argument values must not be NULL");
        let mut f32s = [0.0f32];
        let s = fmi3GetFloat32(c, &U, 1, f32s.as_mut_ptr(), 1);
        ck.refused("fmi3GetFloat32", s, E, "not a Float32 variable");
        let s = fmi3SetUInt16(c, ptr::null(), 1, ptr::null(), 1);
        ck.refused(
            "fmi3SetUInt16",
            s,
            E,
            "argument valueReferences must not be NULL",
        );
        let mut str_out: [fmi3String; 1] = [ptr::null()];
        let s = fmi3GetString(c, &U, 1, str_out.as_mut_ptr(), 1);
        ck.refused("fmi3GetString", s, E, "not a String variable");

        // Unsupported functions.
        let s = fmi3EnterConfigurationMode(c);
        ck.refused("fmi3EnterConfigurationMode", s, E, "not supported");
        let s = fmi3EnterStepMode(c);
        ck.refused("fmi3EnterStepMode", s, E, "not supported");
        let s = fmi3GetOutputDerivatives(c, &Y, 1, &1, v.as_mut_ptr(), 1);
        ck.refused("fmi3GetOutputDerivatives", s, E, "maxOutputDerivativeOrder");
        let s = fmi3GetIntervalDecimal(c, &Y, 1, v.as_mut_ptr(), ptr::null_mut());
        ck.refused("fmi3GetIntervalDecimal", s, E, "no clocks");
        let mut n = 0usize;
        let s = fmi3GetNumberOfVariableDependencies(c, Y, &mut n);
        ck.refused("fmi3GetNumberOfVariableDependencies", s, E, "not supported");
        let s = fmi3EvaluateDiscreteStates(c);
        ck.refused("fmi3EvaluateDiscreteStates", s, E, "not supported");

        // Initialization; stepping.
        let s = fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
        ck.refused("fmi3EnterInitializationMode", s, E, "InitializationMode");
        assert_eq!(fmi3ExitInitializationMode(c), FMI3_OK);
        take_log();
        let s = fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
        ck.refused(
            "fmi3EnterInitializationMode",
            s,
            E,
            "not allowed in state StepMode",
        );
        let s = fmi3SetFloat64(c, &K, 1, &2.0, 1);
        ck.refused(
            "fmi3SetFloat64",
            s,
            E,
            "before fmi3ExitInitializationMode (or call fmi3Reset first)",
        );
        let s = fmi3DoStep(c, 0.0, 0.1, 0, ptr::null_mut(), &mut t2, &mut t3, &mut t4);
        ck.refused(
            "fmi3DoStep",
            s,
            E,
            "argument eventHandlingNeeded must not be NULL",
        );
        let s = fmi3DoStep(c, 0.0, f64::NAN, 0, &mut t1, &mut t2, &mut t3, &mut t4);
        ck.refused("fmi3DoStep", s, E, "communicationStepSize");
        let s = fmi3DoStep(c, 0.5, 0.1, 0, &mut t1, &mut t2, &mut t3, &mut t4);
        ck.refused("fmi3DoStep", s, E, "currentCommunicationPoint");
        let s = fmi3DoStep(c, 0.0, 2.0, 0, &mut t1, &mut t2, &mut t3, &mut t4);
        ck.refused(
            "fmi3DoStep",
            s,
            E,
            "stopTime 1 of fmi3EnterInitializationMode",
        );

        // Directional and adjoint derivatives (CS: the knowns are the Real inputs).
        let mut sens = [0.0f64; 2];
        let s = fmi3GetAdjointDerivative(c, &Y, 1, &NX, 1, &1.0, 1, sens.as_mut_ptr(), 1);
        let m = ck.refused(
            "fmi3GetAdjointDerivative",
            s,
            E,
            "'nx' (knowns 7) is not a known",
        );
        assert!(!m.contains("vKnown_ref"), "{m}");
        let s = fmi3GetDirectionalDerivative(c, &Y, 1, &NX, 1, &1.0, 1, sens.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetDirectionalDerivative",
            s,
            E,
            "'nx' (knowns 7) is not a known",
        );
        let s = fmi3GetDirectionalDerivative(c, &U, 1, &U, 1, &1.0, 1, sens.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetDirectionalDerivative",
            s,
            E,
            "(unknowns 3) is not an unknown",
        );
        let s = fmi3GetAdjointDerivative(c, &Y, 1, &999, 1, &1.0, 1, sens.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetAdjointDerivative",
            s,
            E,
            "unknown value reference 999 in knowns",
        );
        let s = fmi3GetDirectionalDerivative(c, &Y, 1, &U, 1, &f64::NAN, 1, sens.as_mut_ptr(), 1);
        ck.refused("fmi3GetDirectionalDerivative", s, E, "seed[0] is NaN");
        let s = fmi3GetAdjointDerivative(c, &Y, 1, &U, 1, &f64::NAN, 1, sens.as_mut_ptr(), 1);
        ck.refused("fmi3GetAdjointDerivative", s, E, "seed[0] is NaN");
        let s = fmi3GetAdjointDerivative(c, &Y, 1, &U, 1, &1.0, 2, sens.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetAdjointDerivative",
            s,
            E,
            "nSeed 2 must equal nUnknowns 1",
        );
        let s = fmi3GetDirectionalDerivative(c, &Y, 1, &U, 1, &1.0, 1, sens.as_mut_ptr(), 2);
        ck.refused(
            "fmi3GetDirectionalDerivative",
            s,
            E,
            "nSensitivity 2 must equal nUnknowns 1",
        );
        let s = fmi3GetDirectionalDerivative(c, &Y, 1, &U, 1, ptr::null(), 1, sens.as_mut_ptr(), 1);
        ck.refused(
            "fmi3GetDirectionalDerivative",
            s,
            E,
            "argument seed must not be NULL",
        );
        let s = fmi3GetAdjointDerivative(c, &Y, 1, &U, 1, &1.0, 1, ptr::null_mut(), 1);
        ck.refused(
            "fmi3GetAdjointDerivative",
            s,
            E,
            "argument sensitivity must not be NULL",
        );

        // FMU state.
        let mut state: fmi3FMUState = ptr::null_mut();
        let s = fmi3GetFMUState(c, ptr::null_mut());
        ck.refused(
            "fmi3GetFMUState",
            s,
            E,
            "argument FMUState must not be NULL",
        );
        assert_eq!(fmi3GetFMUState(c, &mut state), FMI3_OK);
        let s = fmi3GetFMUState(c, state as *mut fmi3FMUState);
        ck.refused(
            "fmi3GetFMUState",
            s,
            E,
            "FMUState is a state handle, not a pointer to one",
        );
        let s = fmi3SetFMUState(c, &mut state as *mut fmi3FMUState as fmi3FMUState);
        ck.refused(
            "fmi3SetFMUState",
            s,
            E,
            "FMUState is NULL or not a state of this FMU",
        );
        let s = fmi3SerializedFMUStateSize(c, state, ptr::null_mut());
        ck.refused(
            "fmi3SerializedFMUStateSize",
            s,
            E,
            "argument size must not be NULL",
        );
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(c, state, &mut size), FMI3_OK);
        let mut bytes = vec![0u8; size];
        let s = fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size - 1);
        ck.refused(
            "fmi3SerializeFMUState",
            s,
            E,
            "ask fmi3SerializedFMUStateSize",
        );
        assert_eq!(
            fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size),
            FMI3_OK
        );
        let mut other: fmi3FMUState = ptr::null_mut();
        let s = fmi3DeserializeFMUState(c, bytes.as_ptr(), size - 1, &mut other);
        ck.refused("fmi3DeserializeFMUState", s, E, "refused");
        let s = fmi3DeserializeFMUState(c, ptr::null(), size, &mut other);
        ck.refused(
            "fmi3DeserializeFMUState",
            s,
            E,
            "argument serializedState must not be NULL",
        );
        let s = fmi3DeserializeFMUState(c, bytes.as_ptr(), size, state as *mut fmi3FMUState);
        ck.refused(
            "fmi3DeserializeFMUState",
            s,
            E,
            "FMUState is a state handle",
        );
        // fmusim 0.0.39's free: the handle itself is freed with a warning.
        let s = fmi3FreeFMUState(c, state as *mut fmi3FMUState);
        ck.refused("fmi3FreeFMUState", s, FMI3_WARNING, "the state was freed");
        let s = fmi3SetFMUState(c, state);
        ck.refused("fmi3SetFMUState", s, E, "not a state of this FMU");
        fmi3FreeInstance(c);

        // Model Exchange.
        let c = fmi3_instance(false);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), FMI3_OK);
        let s = fmi3GetContinuousStates(c, ptr::null_mut(), 1);
        ck.refused(
            "fmi3GetContinuousStates",
            s,
            E,
            "argument continuousStates must not be NULL",
        );
        let s = fmi3GetContinuousStates(c, v.as_mut_ptr(), 2);
        ck.refused("fmi3GetContinuousStates", s, E, "nContinuousStates is 2");
        let s = fmi3GetEventIndicators(c, v.as_mut_ptr(), 2);
        ck.refused("fmi3GetEventIndicators", s, E, "nEventIndicators is 2");
        let s = fmi3GetEventIndicators(c, ptr::null_mut(), 1);
        ck.refused(
            "fmi3GetEventIndicators",
            s,
            E,
            "argument eventIndicators must not be NULL",
        );
        let s = fmi3GetNumberOfContinuousStates(c, ptr::null_mut());
        ck.refused("fmi3GetNumberOfContinuousStates", s, E, "must not be NULL");
        assert_eq!(fmi3ExitInitializationMode(c), FMI3_OK);
        let s = fmi3GetNominalsOfContinuousStates(c, v.as_mut_ptr(), 3);
        ck.refused(
            "fmi3GetNominalsOfContinuousStates",
            s,
            E,
            "nContinuousStates is 3",
        );
        let s = fmi3UpdateDiscreteStates(
            c,
            ptr::null_mut(),
            &mut t2,
            &mut t3,
            &mut t4 as *mut f64 as *mut u8,
            &mut t1,
            &mut t4,
        );
        ck.refused(
            "fmi3UpdateDiscreteStates",
            s,
            E,
            "argument discreteStatesNeedUpdate",
        );
        let s = fmi3SetTime(c, f64::NAN);
        ck.refused("fmi3SetTime", s, E, "time must be finite");
        assert_eq!(fmi3EnterContinuousTimeMode(c), FMI3_OK);
        let s = fmi3SetContinuousStates(c, &f64::NAN, 1);
        ck.refused("fmi3SetContinuousStates", s, E, "must be finite");
        let s = fmi3SetContinuousStates(c, ptr::null(), 1);
        ck.refused(
            "fmi3SetContinuousStates",
            s,
            E,
            "argument continuousStates must not be NULL",
        );
        let s = fmi3GetContinuousStateDerivatives(c, v.as_mut_ptr(), 2);
        ck.refused(
            "fmi3GetContinuousStateDerivatives",
            s,
            E,
            "nContinuousStates is 2",
        );
        let s = fmi3GetContinuousStateDerivatives(c, ptr::null_mut(), 1);
        ck.refused(
            "fmi3GetContinuousStateDerivatives",
            s,
            E,
            "argument derivatives must not be NULL",
        );
        let s = fmi3CompletedIntegratorStep(c, 0, ptr::null_mut(), &mut t2);
        ck.refused(
            "fmi3CompletedIntegratorStep",
            s,
            E,
            "argument enterEventMode",
        );
        let s = fmi3SetInt32(c, &N, 1, &2, 1);
        ck.refused(
            "fmi3SetInt32",
            s,
            E,
            "not allowed in state ContinuousTimeMode",
        );
        let s = fmi3SetFloat64(c, &NX, 1, &2.0, 1);
        ck.refused("fmi3SetFloat64", s, E, "call fmi3EnterEventMode first");
        // ME knowns include the state: x' wrt u and x.
        let knowns = [U, 4];
        let s = fmi3GetDirectionalDerivative(
            c,
            &5,
            1,
            knowns.as_ptr(),
            2,
            [1.0, 1.0].as_ptr(),
            2,
            sens.as_mut_ptr(),
            1,
        );
        assert_eq!(s, FMI3_OK);
        let s = fmi3GetAdjointDerivative(c, &5, 1, &NX, 1, &1.0, 1, sens.as_mut_ptr(), 1);
        ck.refused("fmi3GetAdjointDerivative", s, E, "'nx' (knowns 7) is not a known: the knowns are the Real inputs and the continuous states");
        fmi3FreeInstance(c);
    }
    assert_eq!(ck.seen, 78, "refusals checked");
}

fn fmi2_instance(kind: fmi2Type) -> fmi2Component {
    let callbacks = common::callbacks_with(log2);
    let name = CString::new("msg").unwrap();
    let token = token();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            kind,
            token.as_ptr(),
            ptr::null(),
            &callbacks,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    c
}

#[test]
fn every_fmi2_refusal_names_the_fmi2_function() {
    let mut ck = Check {
        other: "fmi3",
        seen: 0,
    };
    const E: i32 = FMI2_ERROR;
    unsafe {
        let c = fmi2_instance(FMI2_CO_SIMULATION);
        let mut v = [0.0f64; 4];
        let mut i = [0i32; 2];
        let s = fmi2DoStep(c, 0.0, 0.1, 0);
        ck.refused("fmi2DoStep", s, E, "not allowed in state Instantiated");
        let s = fmi2GetContinuousStates(c, v.as_mut_ptr(), 1);
        ck.refused(
            "fmi2GetContinuousStates",
            s,
            E,
            "(fmuType in fmi2Instantiate)",
        );
        let s = fmi2SetupExperiment(c, 0, 0.0, f64::NAN, 0, 0.0);
        ck.refused("fmi2SetupExperiment", s, E, "startTime must be finite");
        let s = fmi2SetDebugLogging(c, 1, 1, ptr::null());
        ck.refused(
            "fmi2SetDebugLogging",
            s,
            E,
            "argument categories must not be NULL",
        );
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), FMI2_OK);
        assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
        let s = fmi2GetReal(c, ptr::null(), 1, v.as_mut_ptr());
        ck.refused("fmi2GetReal", s, E, "argument vr must not be NULL");
        let s = fmi2GetReal(c, &U, 1, ptr::null_mut());
        ck.refused("fmi2GetReal", s, E, "argument value must not be NULL");
        let s = fmi2GetReal(c, &999, 1, v.as_mut_ptr());
        ck.refused("fmi2GetReal", s, E, "unknown value reference 999");
        let s = fmi2SetReal(c, &U, 1, &f64::NAN);
        ck.refused("fmi2SetReal", s, E, "must be finite");
        let s = fmi2SetInteger(c, &U, 1, i.as_ptr());
        ck.refused("fmi2SetInteger", s, E, "not a Integer");
        let s = fmi2GetBoolean(c, &N, 1, i.as_mut_ptr());
        ck.refused("fmi2GetBoolean", s, E, "not a Boolean");
        let s = fmi2SetBoolean(c, &ON, 1, ptr::null());
        ck.refused("fmi2SetBoolean", s, E, "argument value must not be NULL");
        let mut str_out: [fmi2String; 1] = [ptr::null()];
        let s = fmi2GetString(c, &U, 1, str_out.as_mut_ptr());
        ck.refused("fmi2GetString", s, E, "not a String variable");
        let s = fmi2CancelStep(c);
        ck.refused("fmi2CancelStep", s, E, "not supported");
        let s = fmi2GetRealOutputDerivatives(c, &Y, 1, &1, v.as_mut_ptr());
        ck.refused(
            "fmi2GetRealOutputDerivatives",
            s,
            E,
            "maxOutputDerivativeOrder",
        );

        assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
        take_log();
        let s = fmi2EnterInitializationMode(c);
        ck.refused(
            "fmi2EnterInitializationMode",
            s,
            E,
            "not allowed in state StepComplete",
        );
        let s = fmi2SetReal(c, &K, 1, &2.0);
        ck.refused(
            "fmi2SetReal",
            s,
            E,
            "before fmi2ExitInitializationMode (or call fmi2Reset first)",
        );
        let s = fmi2DoStep(c, 0.0, 2.0, 0);
        ck.refused("fmi2DoStep", s, E, "stopTime 1 of fmi2SetupExperiment");
        let mut dv = [0.0f64; 2];
        let s = fmi2GetDirectionalDerivative(c, &Y, 1, &NX, 1, &1.0, dv.as_mut_ptr());
        ck.refused(
            "fmi2GetDirectionalDerivative",
            s,
            E,
            "'nx' (vKnown_ref 7) is not a known",
        );
        let s = fmi2GetDirectionalDerivative(c, &U, 1, &U, 1, &1.0, dv.as_mut_ptr());
        ck.refused(
            "fmi2GetDirectionalDerivative",
            s,
            E,
            "(vUnknown_ref 3) is not an unknown",
        );
        let s = fmi2GetDirectionalDerivative(c, &Y, 1, &U, 1, &f64::NAN, dv.as_mut_ptr());
        ck.refused("fmi2GetDirectionalDerivative", s, E, "dvKnown[0] is NaN");
        let s = fmi2GetDirectionalDerivative(c, &Y, 1, &U, 1, ptr::null(), dv.as_mut_ptr());
        ck.refused(
            "fmi2GetDirectionalDerivative",
            s,
            E,
            "argument dvKnown must not be NULL",
        );
        let s = fmi2GetDirectionalDerivative(c, &Y, 1, &U, 1, &1.0, ptr::null_mut());
        ck.refused(
            "fmi2GetDirectionalDerivative",
            s,
            E,
            "argument dvUnknown must not be NULL",
        );

        let mut state: fmi2FMUstate = ptr::null_mut();
        let s = fmi2GetFMUstate(c, ptr::null_mut());
        ck.refused(
            "fmi2GetFMUstate",
            s,
            E,
            "argument FMUstate must not be NULL",
        );
        assert_eq!(fmi2GetFMUstate(c, &mut state), FMI2_OK);
        let s = fmi2GetFMUstate(c, state as *mut fmi2FMUstate);
        ck.refused("fmi2GetFMUstate", s, E, "FMUstate is a state handle, not a pointer to one (pass the address of the fmi2FMUstate variable)");
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), FMI2_OK);
        let mut bytes = vec![0 as c_char; size];
        let s = fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size + 1);
        ck.refused(
            "fmi2SerializeFMUstate",
            s,
            E,
            "ask fmi2SerializedFMUstateSize",
        );
        let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), 3, &mut state);
        ck.refused("fmi2DeSerializeFMUstate", s, E, "refused 3 bytes");
        let s = fmi2FreeFMUstate(c, state as *mut fmi2FMUstate);
        ck.refused("fmi2FreeFMUstate", s, FMI2_WARNING, "the state was freed");
        let s = fmi2SetFMUstate(c, state);
        ck.refused(
            "fmi2SetFMUstate",
            s,
            E,
            "FMUstate is NULL or not a state of this FMU",
        );
        fmi2FreeInstance(c);

        let c = fmi2_instance(FMI2_MODEL_EXCHANGE);
        assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
        let s = fmi2GetContinuousStates(c, ptr::null_mut(), 1);
        ck.refused(
            "fmi2GetContinuousStates",
            s,
            E,
            "argument x must not be NULL",
        );
        let s = fmi2GetEventIndicators(c, v.as_mut_ptr(), 2);
        ck.refused("fmi2GetEventIndicators", s, E, "ni is 2");
        assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
        let s = fmi2GetNominalsOfContinuousStates(c, v.as_mut_ptr(), 2);
        ck.refused("fmi2GetNominalsOfContinuousStates", s, E, "nx is 2");
        let s = fmi2NewDiscreteStates(c, ptr::null_mut());
        ck.refused("fmi2NewDiscreteStates", s, E, "must not be NULL");
        assert_eq!(fmi2EnterContinuousTimeMode(c), FMI2_OK);
        let s = fmi2SetTime(c, f64::INFINITY);
        ck.refused("fmi2SetTime", s, E, "time must be finite");
        let s = fmi2SetContinuousStates(c, &f64::NAN, 1);
        ck.refused("fmi2SetContinuousStates", s, E, "must be finite");
        let s = fmi2GetDerivatives(c, ptr::null_mut(), 1);
        ck.refused(
            "fmi2GetDerivatives",
            s,
            E,
            "argument derivatives must not be NULL",
        );
        let s = fmi2SetReal(c, &NX, 1, &2.0);
        ck.refused("fmi2SetReal", s, E, "call fmi2EnterEventMode first");
        let s = fmi2CompletedIntegratorStep(c, 0, ptr::null_mut(), i.as_mut_ptr());
        ck.refused(
            "fmi2CompletedIntegratorStep",
            s,
            E,
            "argument enterEventMode",
        );
        let s = fmi2GetDirectionalDerivative(c, &5, 1, &NX, 1, &1.0, dv.as_mut_ptr());
        ck.refused("fmi2GetDirectionalDerivative", s, E, "'nx' (vKnown_ref 7) is not a known: the knowns are the Real inputs and the continuous states");
        fmi2FreeInstance(c);
    }
    assert_eq!(ck.seen, 38, "refusals checked");
}
