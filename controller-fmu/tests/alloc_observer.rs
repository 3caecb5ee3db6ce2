//! Observer mode: a step at a step size the instance has seen allocates nothing (the filter
//! designs are cached per h); a new step size designs (and may allocate) once. Driven through
//! the `Model` trait, counted by the global allocator of this test binary.

use controller_fmu::Controller;
use seatvib_alloc_count::{allocations, CountingAllocator};
use seatvib_fmi::{describe_with_vars, Model};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn observer_step_allocates_nothing_at_a_seen_step_size() {
    let (desc, vars) = describe_with_vars::<Controller>();
    let vr = |name: &str| desc.value_reference(name).expect(name);
    let mut values = desc.start_values();
    values[vr("feedback")] = 2.0;
    let mut ctrl = Controller::initialize(&vars, &mut values).expect("observer mode");
    let inputs = [
        "seat_ax",
        "seat_az",
        "seat_pitch_acc",
        "seat_Fx",
        "seat_Fz",
        "seat_My",
        "theta1_dot",
    ]
    .map(vr);
    let (fz, est) = (vr("Fz"), vr("est_z1_rel"));
    let mut t = 0.0;
    let mut drive = |ctrl: &mut Controller, values: &mut [f64], k: usize, h: f64| {
        for (i, &j) in inputs.iter().enumerate() {
            values[j] = 0.3 * ((k + 3 * i) as f64 * 0.05).sin();
        }
        ctrl.do_step(&vars, values, t, h).expect("step");
        t += h;
    };
    drive(&mut ctrl, &mut values, 0, 1e-3);
    let before = allocations();
    for k in 1..2000 {
        drive(&mut ctrl, &mut values, k, 1e-3);
    }
    assert_eq!(
        allocations() - before,
        0,
        "a step at the design h allocated"
    );
    // a new step size designs once, then it and the first are cached
    drive(&mut ctrl, &mut values, 2000, 5e-4);
    let before = allocations();
    for k in 2001..3000 {
        drive(
            &mut ctrl,
            &mut values,
            k,
            if k % 2 == 0 { 5e-4 } else { 1e-3 },
        );
    }
    assert_eq!(
        allocations() - before,
        0,
        "alternating two seen step sizes allocated"
    );
    assert!(values[fz].is_finite() && values[fz] != 0.0);
    assert!(values[est] != 0.0);
}
