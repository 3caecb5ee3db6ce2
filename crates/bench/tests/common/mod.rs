//! Shared by the allocation tests: a global allocator that counts the allocations of the
//! current thread, and a driver for one FMU's exported C functions.

// Each test binary that includes this module uses only part of it.
#![allow(dead_code)]

use std::ffi::CString;
use std::ptr;

use seatvib_fmi::ffi::{
    fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2Status, fmi2Type, fmi2ValueReference,
    FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE, FMI2_OK,
};
use seatvib_fmi::fmi3::ffi::{
    fmi3Boolean, fmi3Instance, fmi3InstanceEnvironment, fmi3IntermediateUpdateCallback,
    fmi3LogMessageCallback, fmi3String, fmi3ValueReference,
};

pub use seatvib_alloc_count::{allocations, CountingAllocator};

/// The signature of `fmi2Instantiate`.
pub type Fmi2Instantiate = unsafe extern "C" fn(
    *const std::ffi::c_char,
    i32,
    *const std::ffi::c_char,
    *const std::ffi::c_char,
    *const fmi2CallbackFunctions,
    i32,
    i32,
) -> fmi2Component;

/// The signature of `fmi3InstantiateCoSimulation`.
pub type Fmi3InstantiateCoSimulation = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *const fmi3ValueReference,
    usize,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3IntermediateUpdateCallback,
) -> fmi3Instance;

/// Calls `instantiate` (an FMU's `fmi2Instantiate`) for an instance `name` of `kind` with
/// `guid`, no resource location, no logger and logging off; returns what it returns (NULL
/// when it refuses: the caller asserts).
pub fn instantiate2(
    instantiate: Fmi2Instantiate,
    name: &str,
    guid: &str,
    kind: fmi2Type,
) -> fmi2Component {
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    };
    // SAFETY: valid strings and callbacks for the duration of the call (the layer copies
    // the name and the callbacks).
    unsafe {
        instantiate(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            ptr::null(),
            &callbacks,
            0,
            0,
        )
    }
}

/// Calls `instantiate` (an FMU's `fmi3InstantiateCoSimulation`) for an instance `name` with
/// `token`: no resource location, not visible, logging off, no event mode, no intermediate
/// variables, no logger; returns what it returns (NULL when it refuses: the caller asserts).
pub fn instantiate3_co_simulation(
    instantiate: Fmi3InstantiateCoSimulation,
    name: &str,
    token: &str,
) -> fmi3Instance {
    let name = CString::new(name).unwrap();
    let token = CString::new(token).unwrap();
    // SAFETY: valid strings for the duration of the call (the layer copies the name); no
    // logger (NULL is allowed); no intermediate variables.
    unsafe {
        instantiate(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        )
    }
}

/// The exported functions of one FMU crate (linked as an rlib).
pub struct Exports {
    /// `fmi2Instantiate`.
    pub instantiate: Fmi2Instantiate,
    /// `fmi2SetupExperiment`.
    pub setup_experiment:
        unsafe extern "C" fn(fmi2Component, i32, f64, f64, i32, f64) -> fmi2Status,
    /// `fmi2EnterInitializationMode`.
    pub enter_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    /// `fmi2ExitInitializationMode`.
    pub exit_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    /// `fmi2SetReal`.
    pub set_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const f64,
    ) -> fmi2Status,
    /// `fmi2GetReal`.
    pub get_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut f64,
    ) -> fmi2Status,
    /// `fmi2DoStep`.
    pub do_step: unsafe extern "C" fn(fmi2Component, f64, f64, i32) -> fmi2Status,
    /// `fmi2FreeInstance`.
    pub free_instance: unsafe extern "C" fn(fmi2Component),
}

/// The Model Exchange functions of one FMU crate that a continuous-time loop calls.
pub struct MeExports {
    /// `fmi2NewDiscreteStates`.
    pub new_discrete_states: unsafe extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status,
    /// `fmi2EnterContinuousTimeMode`.
    pub enter_continuous_time_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    /// `fmi2SetTime`.
    pub set_time: unsafe extern "C" fn(fmi2Component, f64) -> fmi2Status,
    /// `fmi2SetContinuousStates`.
    pub set_continuous_states: unsafe extern "C" fn(fmi2Component, *const f64, usize) -> fmi2Status,
    /// `fmi2GetDerivatives`.
    pub get_derivatives: unsafe extern "C" fn(fmi2Component, *mut f64, usize) -> fmi2Status,
    /// `fmi2GetEventIndicators`.
    pub get_event_indicators: unsafe extern "C" fn(fmi2Component, *mut f64, usize) -> fmi2Status,
    /// `fmi2EnterEventMode`.
    pub enter_event_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
}

/// One initialised instance driven through the exported functions.
pub struct Driver {
    api: Exports,
    c: fmi2Component,
    /// Current communication time.
    pub time: f64,
}

impl Driver {
    /// Instantiates (NULL logger: the FMU then logs nothing), sets up from t = 0 and
    /// initialises with the default parameters.
    pub fn start(api: Exports, guid: &str) -> Driver {
        Self::start_as(api, guid, FMI2_CO_SIMULATION)
    }

    /// As [`Driver::start`], instantiated as `kind` (`FMI2_CO_SIMULATION` or
    /// `FMI2_MODEL_EXCHANGE`); an ME instance is left in event mode after initialization.
    pub fn start_as(api: Exports, guid: &str, kind: fmi2Type) -> Driver {
        let c = instantiate2(api.instantiate, "alloc-test", guid, kind);
        assert!(!c.is_null(), "fmi2Instantiate failed");
        // SAFETY: live component.
        unsafe {
            assert_eq!((api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!((api.enter_initialization_mode)(c), FMI2_OK);
            assert_eq!((api.exit_initialization_mode)(c), FMI2_OK);
        }
        Driver { api, c, time: 0.0 }
    }

    /// `fmi2SetReal`; asserts OK.
    pub fn set(&mut self, vrs: &[u32], values: &[f64]) {
        // SAFETY: live component, arrays of vrs.len() elements.
        let s = unsafe { (self.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        assert_eq!(s, FMI2_OK, "fmi2SetReal");
    }

    /// `fmi2GetReal`; asserts OK.
    pub fn get(&mut self, vrs: &[u32], out: &mut [f64]) {
        // SAFETY: live component, arrays of vrs.len() elements.
        let s = unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, FMI2_OK, "fmi2GetReal");
    }

    /// `fmi2DoStep` by `h`; asserts OK.
    pub fn step(&mut self, h: f64) {
        // SAFETY: live component.
        let s = unsafe { (self.api.do_step)(self.c, self.time, h, 1) };
        assert_eq!(s, FMI2_OK, "fmi2DoStep at t = {}", self.time);
        self.time += h;
    }
}

/// One ME instance in continuous-time mode, driven through the exported functions.
pub struct MeDriver {
    /// The common functions (instantiated as ME).
    pub fmu: Driver,
    me: MeExports,
}

impl MeDriver {
    /// Instantiates as Model Exchange, initialises with the default parameters, and enters
    /// continuous-time mode (fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode).
    pub fn start(api: Exports, me: MeExports, guid: &str) -> MeDriver {
        let fmu = Driver::start_as(api, guid, FMI2_MODEL_EXCHANGE);
        let mut info = fmi2EventInfo::default();
        // SAFETY: live component, a valid event-info struct.
        unsafe {
            assert_eq!((me.new_discrete_states)(fmu.c, &mut info), FMI2_OK);
            assert_eq!((me.enter_continuous_time_mode)(fmu.c), FMI2_OK);
        }
        MeDriver { fmu, me }
    }

    /// `fmi2SetTime`; asserts OK.
    pub fn set_time(&mut self, t: f64) {
        // SAFETY: live component.
        assert_eq!(unsafe { (self.me.set_time)(self.fmu.c, t) }, FMI2_OK);
    }

    /// `fmi2SetContinuousStates`; asserts OK.
    pub fn set_states(&mut self, x: &[f64]) {
        // SAFETY: live component, an array of x.len() elements.
        let s = unsafe { (self.me.set_continuous_states)(self.fmu.c, x.as_ptr(), x.len()) };
        assert_eq!(s, FMI2_OK, "fmi2SetContinuousStates");
    }

    /// `fmi2GetDerivatives`; asserts OK.
    pub fn derivatives(&mut self, dx: &mut [f64]) {
        // SAFETY: live component, an array of dx.len() elements.
        let s = unsafe { (self.me.get_derivatives)(self.fmu.c, dx.as_mut_ptr(), dx.len()) };
        assert_eq!(s, FMI2_OK, "fmi2GetDerivatives");
    }

    /// `fmi2GetEventIndicators`; asserts OK.
    pub fn event_indicators(&mut self, z: &mut [f64]) {
        // SAFETY: live component, an array of z.len() elements.
        let s = unsafe { (self.me.get_event_indicators)(self.fmu.c, z.as_mut_ptr(), z.len()) };
        assert_eq!(s, FMI2_OK, "fmi2GetEventIndicators");
    }

    /// Sets Reals (e.g. tunable parameters) in event mode: fmi2EnterEventMode, fmi2SetReal,
    /// fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode.
    pub fn set_in_event_mode(&mut self, vrs: &[u32], values: &[f64]) {
        let mut info = fmi2EventInfo::default();
        // SAFETY: live component, a valid event-info struct.
        unsafe { assert_eq!((self.me.enter_event_mode)(self.fmu.c), FMI2_OK) };
        self.fmu.set(vrs, values);
        // SAFETY: as above.
        unsafe {
            assert_eq!(
                (self.me.new_discrete_states)(self.fmu.c, &mut info),
                FMI2_OK
            );
            assert_eq!((self.me.enter_continuous_time_mode)(self.fmu.c), FMI2_OK);
        }
    }

    /// An event iteration as a master does it at a located state event: fmi2EnterEventMode,
    /// fmi2NewDiscreteStates (once: the FMU never asks for another), fmi2EnterContinuousTimeMode.
    pub fn handle_event(&mut self) {
        let mut info = fmi2EventInfo::default();
        // SAFETY: live component, a valid event-info struct.
        unsafe {
            assert_eq!((self.me.enter_event_mode)(self.fmu.c), FMI2_OK);
            assert_eq!(
                (self.me.new_discrete_states)(self.fmu.c, &mut info),
                FMI2_OK
            );
            assert_eq!(
                info.new_discrete_states_needed, 0,
                "one event iteration suffices"
            );
            assert_eq!((self.me.enter_continuous_time_mode)(self.fmu.c), FMI2_OK);
        }
    }
}

/// The [`Exports`] and [`MeExports`] of an FMU crate's `fmi2_exports` module.
#[macro_export]
macro_rules! exports_of {
    ($fmu:path) => {{
        use $fmu as fmu;
        (
            $crate::common::Exports {
                instantiate: fmu::fmi2Instantiate,
                setup_experiment: fmu::fmi2SetupExperiment,
                enter_initialization_mode: fmu::fmi2EnterInitializationMode,
                exit_initialization_mode: fmu::fmi2ExitInitializationMode,
                set_real: fmu::fmi2SetReal,
                get_real: fmu::fmi2GetReal,
                do_step: fmu::fmi2DoStep,
                free_instance: fmu::fmi2FreeInstance,
            },
            $crate::common::MeExports {
                new_discrete_states: fmu::fmi2NewDiscreteStates,
                enter_continuous_time_mode: fmu::fmi2EnterContinuousTimeMode,
                set_time: fmu::fmi2SetTime,
                set_continuous_states: fmu::fmi2SetContinuousStates,
                get_derivatives: fmu::fmi2GetDerivatives,
                get_event_indicators: fmu::fmi2GetEventIndicators,
                enter_event_mode: fmu::fmi2EnterEventMode,
            },
        )
    }};
}

/// In continuous-time mode, after one warm-up round, 1000 rounds of what an ME integrator
/// calls per stage (fmi2SetTime, fmi2SetContinuousStates, fmi2SetReal of every Real input,
/// fmi2GetDerivatives, fmi2GetReal of every Real output) allocate nothing; and the derivatives
/// move with the states (the calls did something).
pub fn assert_continuous_time_allocates_nothing(
    api: Exports,
    me: MeExports,
    description: &seatvib_fmi::Description,
) {
    let inputs = vrs_with(&description.variables, seatvib_fmi::Causality::Input);
    let outputs = vrs_with(&description.variables, seatvib_fmi::Causality::Output);
    let id = description.info.model_identifier;
    let nx = description.states.len();
    assert!(nx > 0, "{id}: no continuous states");
    let mut fmu = MeDriver::start(api, me, &description.guid);
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    let mut u = vec![0.0; inputs.len()];
    let mut out = vec![0.0; outputs.len()];
    let mut round = |fmu: &mut MeDriver, k: usize, x: &mut [f64], dx: &mut [f64]| {
        for (i, v) in x.iter_mut().enumerate() {
            *v = 1e-3 * ((k + 5 * i) as f64 * 0.07).sin();
        }
        for (i, v) in u.iter_mut().enumerate() {
            *v = 1e-3 * ((k + 3 * i) as f64 * 0.05).cos();
        }
        fmu.set_time(k as f64 * 1e-3);
        fmu.set_states(x);
        fmu.fmu.set(&inputs, &u);
        fmu.derivatives(dx);
        fmu.fmu.get(&outputs, &mut out);
    };
    round(&mut fmu, 0, &mut x, &mut dx);
    let first = dx.clone();
    let before = allocations();
    for k in 1..=1000 {
        round(&mut fmu, k, &mut x, &mut dx);
    }
    let calls = 1000 * 5;
    assert_eq!(
        allocations() - before,
        0,
        "{id}: the continuous-time path allocated ({calls} calls)"
    );
    assert!(dx.iter().all(|v| v.is_finite()), "{id}: {dx:?}");
    assert!(
        dx != first,
        "{id}: the derivatives did not change with the states"
    );
    assert!(out.iter().all(|v| v.is_finite()), "{id}: {out:?}");
}

impl Drop for Driver {
    fn drop(&mut self) {
        // SAFETY: live component, freed once.
        unsafe { (self.api.free_instance)(self.c) }
    }
}

/// Value references of the variables named `names` in `variables` (name, causality pairs
/// given as the table order).
pub fn vrs_of(table: &[seatvib_fmi::Variable], names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| {
            table
                .iter()
                .position(|v| v.name == *n)
                .unwrap_or_else(|| panic!("no variable {n}")) as u32
        })
        .collect()
}

/// The value references of every Real variable of `causality`.
pub fn vrs_with(table: &[seatvib_fmi::Variable], causality: seatvib_fmi::Causality) -> Vec<u32> {
    table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == causality && v.var_type == seatvib_fmi::VarType::Real)
        .map(|(i, _)| i as u32)
        .collect()
}

/// Drives every Real input of the FMU behind `api` with small sines and asserts that, after the
/// first step at h, 1000 rounds of doStep and setReal + doStep + getReal (all Real outputs)
/// allocate nothing.
pub fn assert_steps_allocate_nothing(api: Exports, description: &seatvib_fmi::Description) {
    let inputs = vrs_with(&description.variables, seatvib_fmi::Causality::Input);
    let outputs = vrs_with(&description.variables, seatvib_fmi::Causality::Output);
    let id = description.info.model_identifier;
    let mut fmu = Driver::start(api, &description.guid);
    let h = 1e-3;
    let mut values = vec![0.0; inputs.len()];
    let mut out = vec![0.0; outputs.len()];
    fmu.set(&inputs, &values);
    fmu.step(h);
    let before = allocations();
    for k in 0..1000 {
        fmu.step(h);
        for (i, v) in values.iter_mut().enumerate() {
            *v = 1e-3 * ((k + 3 * i) as f64 * 0.05).sin();
        }
        fmu.set(&inputs, &values);
        fmu.step(h);
        fmu.get(&outputs, &mut out);
    }
    assert_eq!(allocations() - before, 0, "{id}: the step path allocated");
    assert!(out.iter().all(|v| v.is_finite()), "{id}: {out:?}");
}
