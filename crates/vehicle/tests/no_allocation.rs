//! The step path allocates nothing, for both vehicles and every road mode, also on a cache
//! miss: counted with a global allocator that tallies the allocations of the current thread.

use seatvib_alloc_count::{allocations, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

use seatvib_vehicle::{
    HalfCarParams, HalfCarSimulator, QuarterCarParams, QuarterCarSimulator, RoadMode, RoadParams,
    SeatLoads,
};

const MODES: [RoadMode; 4] = [
    RoadMode::Iso8608,
    RoadMode::Sine,
    RoadMode::Bump,
    RoadMode::External,
];

#[test]
fn stepping_allocates_nothing_even_on_a_cache_miss() {
    let loads = SeatLoads {
        fx: 3.0,
        fz: -20.0,
        my: 1.0,
    };
    for mode in MODES {
        let road = RoadParams {
            mode,
            ..RoadParams::defaults()
        };
        let mut quarter =
            Box::new(QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &road).expect("valid"));
        let mut half =
            Box::new(HalfCarSimulator::new(&HalfCarParams::DEFAULT, &road).expect("valid"));
        let before = allocations();
        let mut t = 0.0;
        for i in 0..40 {
            // 20 distinct step sizes: misses, evictions and hits.
            let h = 1e-3 * (1 + i % 20) as f64;
            quarter.step(t, h, &loads, 0.01);
            half.step(t, h, &loads, [0.01, -0.01]);
            t += h;
            let _ = quarter.seat_motion(t, &loads, 0.01);
            let _ = half.seat_motion(t, &loads, [0.01, -0.01]);
            // Model Exchange evaluates off the step ends too.
            let _ = quarter.derivative(t - 0.5 * h, &loads, 0.01);
            let _ = half.derivative(t - 0.5 * h, &loads, [0.01, -0.01]);
        }
        assert_eq!(
            allocations() - before,
            0,
            "{mode:?}: the step path allocated"
        );
        assert!(quarter
            .state()
            .iter()
            .chain(half.state().iter())
            .all(|x| x.is_finite()));
    }
}
