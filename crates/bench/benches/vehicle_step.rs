//! Criterion benches of the vehicle models' step at a fixed h, below the FMI layer: the
//! quarter car and the half car (with their default ISO 8608 road) that the QuarterCarSeat and
//! HalfCarSeat FMUs wrap, under a constant occupant load.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use seatvib_vehicle::{
    HalfCarParams, HalfCarSimulator, QuarterCarParams, QuarterCarSimulator, RoadParams, SeatLoads,
};

const H: f64 = 1e-3;

fn vehicle_steps(c: &mut Criterion) {
    let loads = SeatLoads {
        fx: 1.0,
        fz: -20.0,
        my: 0.5,
    };
    let mut quarter = QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &RoadParams::defaults())
        .expect("default quarter car");
    quarter.step(0.0, H, &loads, 0.0);
    let mut t = H;
    c.bench_function("vehicle_step/quarter_car", |b| {
        b.iter(|| {
            quarter.step(t, H, black_box(&loads), 0.0);
            t += H;
        })
    });
    let mut half = HalfCarSimulator::new(&HalfCarParams::DEFAULT, &RoadParams::defaults())
        .expect("default half car");
    half.step(0.0, H, &loads, [0.0; 2]);
    let mut t = H;
    c.bench_function("vehicle_step/half_car", |b| {
        b.iter(|| {
            half.step(t, H, black_box(&loads), [0.0; 2]);
            t += H;
        })
    });
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30)
}

criterion_group! {
    name = benches;
    config = config();
    targets = vehicle_steps
}
criterion_main!(benches);
