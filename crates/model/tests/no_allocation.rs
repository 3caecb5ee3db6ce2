//! The step path allocates nothing: counted with a global allocator that tallies the
//! allocations of the current thread.

use seatvib_alloc_count::{allocations, CountingAllocator};
use seatvib_model::{InputVec, LinearModel, Params, PlantSimulator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn stepping_allocates_nothing_once_a_step_size_was_seen() {
    let model = LinearModel::new(&Params::DEFAULT).expect("valid");
    let mut simulator = Box::new(PlantSimulator::new(model));
    let v = InputVec::from_column_slice(&[1e-3, 2e-3, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0]);
    let step_sizes: Vec<f64> = (1..=20).map(|i| 1e-3 * i as f64).collect();
    // The first step at each of 20 step sizes: one allocation each (the shared discretisation).
    let before = allocations();
    for &h in &step_sizes {
        simulator.step(&v, h);
    }
    assert!(
        allocations() - before <= step_sizes.len(),
        "more than one allocation per new step size"
    );
    // Again: the simulator's own cache (8) misses and evicts, the shared store (32) hits.
    let before = allocations();
    for _ in 0..2 {
        for &h in &step_sizes {
            simulator.step(&v, h);
        }
    }
    for _ in 0..100 {
        simulator.step(&v, 1e-3);
    }
    let _ = simulator.model().accelerations(simulator.state(), &v);
    let _ = simulator.model().seat_loads(simulator.state(), &v);
    assert_eq!(allocations() - before, 0, "the step path allocated");
    assert!(simulator.state().iter().all(|x| x.is_finite()));
}

#[test]
fn velocity_mode_stepping_allocates_nothing_once_a_step_size_was_seen() {
    use seatvib_model::SeatInput;
    let model = LinearModel::new(&Params::DEFAULT).expect("valid");
    let mut simulator = Box::new(PlantSimulator::with_seat_input(model, SeatInput::Velocity));
    let v = InputVec::from_column_slice(&[0.0, 0.0, 0.0, 1e-2, -2e-2, 3e-2, 1.0, 2.0, 3.0]);
    simulator.step(&v, 1e-3);
    let before = allocations();
    for _ in 0..100 {
        simulator.step_checked(&v, 1e-3).expect("finite");
        let _ = simulator.accelerations(&v);
        let _ = simulator.seat_loads(&v);
    }
    assert_eq!(
        allocations() - before,
        0,
        "the velocity-mode step path allocated"
    );
    assert!(simulator.seat.iter().all(|s| s.is_finite() && *s != 0.0));
}
