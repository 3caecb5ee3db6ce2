//! The plant FMU's step through its exported C functions (`plant_fmu::fmi2_exports`, linked as
//! an rlib) allocates nothing: fmi2DoStep, and setReal + doStep + getReal, after the first step
//! at a step size; a new step size allocates at most its one shared discretisation, and a step
//! size seen before nothing (the bounded caches reuse their storage). Counted by a global
//! allocator of this test binary.

mod common;

use common::{allocations, vrs_of, vrs_with, CountingAllocator, Driver};
use seatvib_fmi::Causality;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn start() -> Driver {
    Driver::start(
        exports_of!(plant_fmu::fmi2_exports).0,
        &plant_fmu::description().guid,
    )
}

#[test]
fn plant_step_allocates_nothing() {
    let table = plant_fmu::description().variables;
    let inputs = vrs_of(
        &table,
        &[
            "seat_x",
            "seat_z",
            "seat_pitch",
            "seat_vx",
            "seat_vz",
            "seat_pitch_rate",
            "Fx",
            "Fz",
            "My",
        ],
    );
    let outputs = vrs_with(&table, Causality::Output);
    assert_eq!(outputs.len(), 26);
    let mut plant = start();
    let h = 1e-3;
    let mut values = [0.0; 9];
    let mut out = vec![0.0; outputs.len()];
    plant.set(&inputs, &values);
    plant.step(h); // the first step at h: discretisation

    let before = allocations();
    for k in 0..1000 {
        plant.step(h);
        let w = seatvib_bench::seat_motion(k, h);
        values[..6].copy_from_slice(&w);
        values[6] = 10.0 * (k as f64 * 0.01).sin();
        plant.set(&inputs, &values);
        plant.step(h);
        plant.get(&outputs, &mut out);
    }
    assert_eq!(allocations() - before, 0, "the plant's step path allocated");
    assert!(out.iter().all(|v| v.is_finite()));
    assert!(out.iter().any(|&v| v != 0.0));

    // 20 new step sizes: at most one allocation each (the discretisation, shared by every
    // instance of the same parameters); cycling through them again then allocates nothing
    // (this instance's cache of 8 misses and evicts, the shared store of 32 hits).
    let step_sizes: Vec<f64> = (0..20).map(|i| h * (1.0 + 0.01 * i as f64)).collect();
    let before = allocations();
    for &h in &step_sizes {
        plant.step(h);
    }
    assert!(
        allocations() - before <= step_sizes.len(),
        "more than one allocation per new step size"
    );
    let before = allocations();
    for _ in 0..2 {
        for &h in &step_sizes {
            plant.step(h);
        }
    }
    assert_eq!(allocations() - before, 0, "a step at a seen h allocated");
}

#[test]
fn the_counting_allocator_counts() {
    let before = allocations();
    let boxed = std::hint::black_box(Box::new([0u8; 64]));
    assert!(allocations() > before);
    drop(boxed);
}

/// Model Exchange: fmi2SetTime + fmi2SetContinuousStates + fmi2SetReal + fmi2GetDerivatives +
/// fmi2GetReal of every Real output in continuous-time mode allocate nothing.
#[test]
fn plant_continuous_time_mode_allocates_nothing() {
    let (api, me) = exports_of!(plant_fmu::fmi2_exports);
    common::assert_continuous_time_allocates_nothing(api, me, &plant_fmu::description());
}
