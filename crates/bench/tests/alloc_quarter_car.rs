//! The QuarterCarSeat vehicle FMU's step through its exported C functions (`quarter_car_fmu::fmi2_exports`,
//! linked as an rlib) allocates nothing after the first step at a step size: doStep, and
//! setReal + doStep + getReal of all its Real inputs and outputs. Counted by a global allocator
//! of this test binary.

mod common;

use common::{assert_steps_allocate_nothing, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn quarter_car_step_allocates_nothing() {
    assert_steps_allocate_nothing(
        exports_of!(quarter_car_fmu::fmi2_exports).0,
        &quarter_car_fmu::description(),
    );
}

/// Model Exchange: fmi2SetTime + fmi2SetContinuousStates + fmi2SetReal + fmi2GetDerivatives +
/// fmi2GetReal of every Real output in continuous-time mode allocate nothing.
#[test]
fn quarter_car_continuous_time_mode_allocates_nothing() {
    let (api, me) = exports_of!(quarter_car_fmu::fmi2_exports);
    common::assert_continuous_time_allocates_nothing(api, me, &quarter_car_fmu::description());
}
