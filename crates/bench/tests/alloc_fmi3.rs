//! The FMI 3.0 hot paths of the plant (`plant_fmu::fmi3_exports`, linked as an rlib) allocate
//! nothing, as their FMI 2.0 counterparts: fmi3SetFloat64 + fmi3DoStep + fmi3GetFloat64 after
//! the first step at a step size, and in Model Exchange fmi3SetTime,
//! fmi3SetContinuousStates, fmi3SetFloat64, fmi3GetContinuousStateDerivatives and
//! fmi3GetFloat64. Counted by a global allocator of this test binary.

mod common;

use std::ffi::CString;
use std::ptr;

use common::{allocations, instantiate3_co_simulation, vrs_with, CountingAllocator};
use plant_fmu::fmi3_exports as fmu;
use seatvib_fmi::fmi3::ffi::{fmi3Instance, FMI3_OK};
use seatvib_fmi::Causality;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Instantiates (CS or ME), initialises with the default parameters; ME also leaves event mode.
fn start(me: bool) -> fmi3Instance {
    let desc = plant_fmu::description();
    let c = if me {
        let name = CString::new("alloc3").unwrap();
        let token = CString::new(desc.guid).unwrap();
        // SAFETY: valid strings; no logger (NULL is allowed).
        unsafe {
            fmu::fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                0,
                0,
                ptr::null_mut(),
                None,
            )
        }
    } else {
        instantiate3_co_simulation(fmu::fmi3InstantiateCoSimulation, "alloc3", &desc.guid)
    };
    assert!(!c.is_null());
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            fmu::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            FMI3_OK
        );
        assert_eq!(fmu::fmi3ExitInitializationMode(c), FMI3_OK);
        if me {
            let (mut a, mut b, mut d, mut e, mut f) = (0u8, 0u8, 0u8, 0u8, 0u8);
            let mut next = 0.0;
            assert_eq!(
                fmu::fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut next),
                FMI3_OK
            );
            assert_eq!(fmu::fmi3EnterContinuousTimeMode(c), FMI3_OK);
        }
    }
    c
}

fn set(c: fmi3Instance, vrs: &[u32], values: &[f64]) {
    // SAFETY: a live instance, arrays of vrs.len() elements.
    let s = unsafe { fmu::fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), vrs.len()) };
    assert_eq!(s, FMI3_OK);
}

fn get(c: fmi3Instance, vrs: &[u32], out: &mut [f64]) {
    // SAFETY: a live instance, arrays of vrs.len() elements.
    let s = unsafe { fmu::fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len()) };
    assert_eq!(s, FMI3_OK);
}

fn step(c: fmi3Instance, t: f64, h: f64) {
    let (mut event, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: a live instance, valid out-pointers.
    let s = unsafe { fmu::fmi3DoStep(c, t, h, 1, &mut event, &mut term, &mut early, &mut last) };
    assert_eq!(s, FMI3_OK);
    assert_eq!((event, term, early), (0, 0, 0));
}

#[test]
fn fmi3_do_step_allocates_nothing() {
    let table = plant_fmu::description().variables;
    let inputs = vrs_with(&table, Causality::Input);
    let outputs = vrs_with(&table, Causality::Output);
    let c = start(false);
    let h = 1e-3;
    let mut u = vec![0.0; inputs.len()];
    let mut out = vec![0.0; outputs.len()];
    step(c, 0.0, h); // the first step at h: discretisation
    let before = allocations();
    for k in 1..=1000 {
        let w = seatvib_bench::seat_motion(k, h);
        u[..6].copy_from_slice(&w);
        set(c, &inputs, &u);
        step(c, k as f64 * h, h);
        get(c, &outputs, &mut out);
    }
    assert_eq!(allocations() - before, 0, "the fmi3DoStep path allocated");
    assert!(out.iter().all(|v| v.is_finite()) && out.iter().any(|&v| v != 0.0));
    // SAFETY: a live instance, freed once.
    unsafe { fmu::fmi3FreeInstance(c) };
}

#[test]
fn fmi3_continuous_time_allocates_nothing() {
    let desc = plant_fmu::description();
    let inputs = vrs_with(&desc.variables, Causality::Input);
    let outputs = vrs_with(&desc.variables, Causality::Output);
    let nx = desc.states.len();
    let c = start(true);
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    let mut u = vec![0.0; inputs.len()];
    let mut out = vec![0.0; outputs.len()];
    let mut round = |k: usize, x: &mut [f64], dx: &mut [f64]| {
        for (i, v) in x.iter_mut().enumerate() {
            *v = 1e-3 * ((k + 5 * i) as f64 * 0.07).sin();
        }
        for (i, v) in u.iter_mut().enumerate() {
            *v = 1e-3 * ((k + 3 * i) as f64 * 0.05).cos();
        }
        // SAFETY: a live ME instance in continuous-time mode; arrays of nx elements.
        unsafe {
            assert_eq!(fmu::fmi3SetTime(c, k as f64 * 1e-3), FMI3_OK);
            assert_eq!(fmu::fmi3SetContinuousStates(c, x.as_ptr(), nx), FMI3_OK);
        }
        set(c, &inputs, &u);
        // SAFETY: as above.
        let s = unsafe { fmu::fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), nx) };
        assert_eq!(s, FMI3_OK);
        get(c, &outputs, &mut out);
    };
    round(0, &mut x, &mut dx);
    let first = dx.clone();
    let before = allocations();
    for k in 1..=1000 {
        round(k, &mut x, &mut dx);
    }
    assert_eq!(
        allocations() - before,
        0,
        "the FMI 3.0 continuous-time path allocated"
    );
    assert!(dx.iter().all(|v| v.is_finite()) && dx != first);
    // SAFETY: a live instance, freed once.
    unsafe { fmu::fmi3FreeInstance(c) };
}
