//! The controller FMU's step through its exported C functions (`controller_fmu::fmi2_exports`,
//! linked as an rlib) allocates nothing: fmi2DoStep, and setReal + doStep + getReal, after the
//! first step; and Model Exchange: the continuous-time calls with the saturation event
//! indicators, and event iterations at the switches. Counted by a global allocator of this test
//! binary.

mod common;

use common::{allocations, vrs_of, CountingAllocator, Driver, MeDriver};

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

/// Model Exchange (no continuous states, 3 event indicators): fmi2SetTime + fmi2SetReal of the
/// law's inputs + fmi2GetEventIndicators + fmi2GetReal of the forces, with an event iteration
/// (fmi2EnterEventMode, fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode) whenever an
/// indicator changed sign, allocate nothing; the inputs drive Fz through its limit, so the
/// events really switch the saturation branch.
#[test]
fn controller_model_exchange_with_events_allocates_nothing() {
    let description = controller_fmu::description();
    let table = &description.variables;
    let mut names: Vec<&str> = seatvib_bench::master::STATES.to_vec();
    names.extend_from_slice(&["seat_x", "seat_z", "seat_pitch"]);
    let inputs = vrs_of(table, &names);
    let outputs = vrs_of(table, &["Fx", "Fz", "My"]);
    // a limit the sweep below crosses (the default, 1e6 N, is never reached)
    let fz_max = 200.0;
    let nz = description.capabilities.event_indicators;
    assert_eq!(nz, 3);
    let (api, me) = exports_of!(controller_fmu::fmi2_exports);
    let mut ctrl = MeDriver::start(api, me, &description.guid);
    ctrl.set_in_event_mode(&vrs_of(table, &["Fz_max"]), &[fz_max]);
    let z1 = names
        .iter()
        .position(|&n| n == "z1")
        .expect("z1 is an input");
    let mut values = [0.0; 13];
    let mut z = [0.0; 3];
    let mut z_last = [0.0; 3];
    let mut out = [0.0; 3];
    let mut round = |ctrl: &mut MeDriver, k: usize, z: &mut [f64; 3], out: &mut [f64; 3]| {
        // z1 sweeps +-50 mm: far past the default Fz limit and back
        values[z1] = 0.05 * (k as f64 * 0.01).sin();
        ctrl.set_time(k as f64 * 1e-3);
        ctrl.fmu.set(&inputs, &values);
        ctrl.event_indicators(z);
        ctrl.fmu.get(&outputs, out);
    };
    round(&mut ctrl, 0, &mut z_last, &mut out);
    let before = allocations();
    let mut events = 0;
    let mut saturated_seen = false;
    for k in 1..=2000 {
        round(&mut ctrl, k, &mut z, &mut out);
        if z.iter().zip(&z_last).any(|(a, b)| (*a > 0.0) != (*b > 0.0)) {
            ctrl.handle_event();
            events += 1;
            ctrl.fmu.get(&outputs, &mut out);
            saturated_seen |= out[1].abs() == fz_max;
        }
        z_last = z;
    }
    assert_eq!(
        allocations() - before,
        0,
        "the controller's Model Exchange path allocated ({events} events)"
    );
    assert!(
        events >= 4,
        "the sweep crossed the Fz limit only {events} times"
    );
    assert!(saturated_seen, "no event switched Fz to its limit");
    assert!(out.iter().all(|v| v.is_finite()));
}
