//! The controller FMU's step through its exported C functions (`controller_fmu::fmi2_exports`,
//! linked as an rlib) allocates nothing: fmi2DoStep, and setReal + doStep + getReal, after the
//! first step. Counted by a global allocator of this test binary.

mod common;

use common::{allocations, vrs_of, CountingAllocator, Driver};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn controller_step_allocates_nothing() {
    let table = controller_fmu::description().variables;
    let mut names: Vec<&str> = seatvib_bench::master::STATES.to_vec();
    names.extend_from_slice(&["seat_x", "seat_z", "seat_pitch"]);
    let inputs = vrs_of(&table, &names);
    let outputs = vrs_of(&table, &["Fx", "Fz", "My"]);
    let mut ctrl = Driver::start(
        exports_of!(controller_fmu::fmi2_exports).0,
        &controller_fmu::description().guid,
    );
    let h = 1e-3;
    let mut values = [0.0; 13];
    let mut out = [0.0; 3];
    ctrl.set(&inputs, &values);
    ctrl.step(h);

    let before = allocations();
    for k in 0..1000 {
        ctrl.step(h);
        for (i, v) in values.iter_mut().enumerate() {
            *v = 1e-3 * ((k + i) as f64 * 0.05).sin();
        }
        ctrl.set(&inputs, &values);
        ctrl.step(h);
        ctrl.get(&outputs, &mut out);
    }
    assert_eq!(
        allocations() - before,
        0,
        "the controller's step path allocated"
    );
    assert!(out.iter().all(|v| v.is_finite()));
    assert!(out.iter().any(|&v| v != 0.0));
}
