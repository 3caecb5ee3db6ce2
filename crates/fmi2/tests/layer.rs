//! The FMI layer through its C entry points, on a toy model: an integrator y' = u with a gain
//! parameter, a tunable, a Boolean and an enumeration, and an input that makes the model panic.

use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;

use seatvib_fmi2::export as x;
use seatvib_fmi2::ffi::*;
use seatvib_fmi2::{
    describe, DefaultExperiment, EnumType, Model, ModelInfo, TableBuilder, VarType, Variability,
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
        model_identifier: "Toy",
        description: "toy integrator",
        version: "1",
        author: "",
        license: "",
        copyright: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
        },
        enum_types: &[&MODE],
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
static TOY_TABLE: seatvib_fmi2::instance::TableSlot<Toy> = seatvib_fmi2::instance::TableSlot::new();

fn callbacks() -> fmi2CallbackFunctions {
    // SAFETY: on x86-64 and aarch64 Linux a non-variadic function with these fixed arguments
    // is called correctly through the variadic pointer type (stable Rust cannot define a
    // C-variadic function).
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                i32,
                *const c_char,
                *const c_char,
                *const c_char,
            ),
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                i32,
                *const c_char,
                *const c_char,
                ...
            ),
        >(logger)
    });
    fmi2CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    }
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
    let name = CString::new("toy").unwrap();
    let guid = CString::new(guid).unwrap();
    let cb = callbacks();
    unsafe {
        x::instantiate::<Toy>(
            &TOY_TABLE,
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
