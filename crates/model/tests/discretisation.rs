//! Exact zero-order-hold stepping against an independent fine Runge-Kutta integration, its
//! composition property, the cache, and the static (rigid-seat) equilibrium.

use seatvib_model::{
    rigid_seat_map, InputVec, LinearModel, Mat10, Mat10x9, Params, PlantSimulator, SharedZohs,
    Vec10, Zoh, ZohCache,
};

fn default_model() -> LinearModel {
    LinearModel::new(&Params::DEFAULT).expect("the default parameter set is valid")
}

/// A state away from equilibrium with every component non-zero.
fn some_state() -> Vec10 {
    Vec10::from_fn(|i, _| 1e-3 * (i as f64 + 1.0) * if i % 2 == 0 { 1.0 } else { -0.7 })
}

/// An input with every component non-zero (seat motion and actuator loads).
fn some_input() -> InputVec {
    InputVec::from_column_slice(&[2e-3, -3e-3, 1e-2, 0.05, -0.02, 0.1, 15.0, -40.0, 3.0])
}

/// Classical fourth-order Runge-Kutta for x' = a x + b v with v constant.
fn rk4(a: &Mat10, b: &Mat10x9, x0: &Vec10, v: &InputVec, h: f64, substeps: usize) -> Vec10 {
    let forcing = b * v;
    let f = |x: &Vec10| a * x + forcing;
    let dt = h / substeps as f64;
    let mut x = *x0;
    for _ in 0..substeps {
        let k1 = f(&x);
        let k2 = f(&(x + k1 * (dt / 2.0)));
        let k3 = f(&(x + k2 * (dt / 2.0)));
        let k4 = f(&(x + k3 * dt));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    x
}

#[test]
fn zoh_step_equals_fine_rk4() {
    let model = default_model();
    let (x0, v) = (some_state(), some_input());
    for h in [1e-3, 2e-2, 0.5] {
        let exact = Zoh::new(&model.a, &model.b, h).step(&x0, &v);
        let substeps = ((h / 1e-5).ceil() as usize).max(1000);
        let integrated = rk4(&model.a, &model.b, &x0, &v, h, substeps);
        let relative = (exact - integrated).norm() / integrated.norm();
        eprintln!("h = {h}: |zoh - rk4| / |rk4| = {relative:.3e} ({substeps} RK4 steps)");
        assert!(
            relative <= 1e-10,
            "h = {h}: relative difference {relative:e}"
        );
    }
}

#[test]
fn zoh_over_h_equals_two_half_steps() {
    let model = default_model();
    for h in [1e-3, 2e-2, 0.5] {
        let full = Zoh::new(&model.a, &model.b, h);
        let half = Zoh::new(&model.a, &model.b, h / 2.0);
        let ad2 = half.ad * half.ad;
        let bd2 = half.ad * half.bd + half.bd;
        let ad_error = (full.ad - ad2).norm() / full.ad.norm();
        let bd_error = (full.bd - bd2).norm() / full.bd.norm();
        eprintln!("h = {h}: composition error Ad {ad_error:.3e}, Bd {bd_error:.3e}");
        assert!(ad_error <= 1e-12 && bd_error <= 1e-12, "h = {h}");
        let (x0, v) = (some_state(), some_input());
        let twice = half.step(&half.step(&x0, &v), &v);
        assert!((full.step(&x0, &v) - twice).norm() <= 1e-12 * twice.norm());
    }
}

#[test]
fn zoh_of_zero_step_is_identity_and_non_finite_step_is_nan() {
    let model = default_model();
    let zero = Zoh::new(&model.a, &model.b, 0.0);
    assert_eq!(zero.ad, Mat10::identity());
    assert_eq!(zero.bd, Mat10x9::zeros());
    let nan = Zoh::new(&model.a, &model.b, f64::NAN);
    assert!(nan.ad.iter().all(|x| x.is_nan()));
}

#[test]
fn cache_returns_the_same_entry_for_the_same_step() {
    let model = default_model();
    let mut cache = ZohCache::new(&model.a, &model.b);
    assert!(cache.is_empty());
    let first: *const Zoh = cache.get(0.01);
    let second: *const Zoh = cache.get(0.01);
    assert!(std::ptr::eq(first, second));
    assert_eq!(cache.len(), 1);
    assert_eq!(*cache.get(0.01), Zoh::new(&model.a, &model.b, 0.01));
    // A step a few ulps away (as libcosim's nanosecond clock gives) reuses the entry; a step
    // 1e-12 away relative is a different entry.
    let next = f64::from_bits(0.01f64.to_bits() + 3);
    assert!(std::ptr::eq(first, cache.get(next)));
    assert_eq!(cache.len(), 1);
    cache.get(0.01 * (1.0 + 1e-12));
    assert_eq!(cache.len(), 2);
}

#[test]
fn cache_is_bounded_and_evicts_least_recently_used() {
    let model = default_model();
    let mut cache = ZohCache::new(&model.a, &model.b);
    let steps: Vec<f64> = (1..=ZohCache::CAPACITY + 3)
        .map(|i| i as f64 * 1e-3)
        .collect();
    for &h in &steps[..ZohCache::CAPACITY] {
        cache.get(h);
    }
    assert_eq!(cache.len(), ZohCache::CAPACITY);
    // Touch the oldest so the second oldest is the one evicted.
    cache.get(steps[0]);
    cache.get(steps[ZohCache::CAPACITY]);
    assert_eq!(cache.len(), ZohCache::CAPACITY);
    assert!(cache.contains(steps[0]));
    assert!(!cache.contains(steps[1]));
    assert!(cache.contains(steps[ZohCache::CAPACITY]));
    for &h in &steps {
        let zoh = cache.get(h);
        assert_eq!(zoh.h, h);
        assert!(cache.len() <= ZohCache::CAPACITY);
    }
}

#[test]
fn caches_over_one_store_share_entries_and_the_store_is_bounded() {
    let model = default_model();
    let store = std::sync::Arc::new(SharedZohs::new(&model.a, &model.b));
    let mut first = ZohCache::with_store(store.clone());
    let mut second = ZohCache::with_store(store.clone());
    let a: *const Zoh = first.get(2e-3);
    let b: *const Zoh = second.get(2e-3);
    assert!(std::ptr::eq(a, b), "one computation for both caches");
    assert_eq!(store.len(), 1);
    // The per-cache tolerance does not leak: a step a few ulps away is a new exact entry in
    // the store for a cache that never saw 2e-3.
    let near = f64::from_bits(2e-3f64.to_bits() + 3);
    let mut third = ZohCache::with_store(store.clone());
    assert_eq!(third.get(near).h, near);
    assert_eq!(*third.get(near), Zoh::new(&model.a, &model.b, near));
    assert_eq!(store.len(), 2);
    for i in 0..3 * SharedZohs::CAPACITY {
        let h = 1e-4 * (1 + i) as f64;
        assert_eq!(*first.get(h), Zoh::new(&model.a, &model.b, h));
        assert!(store.len() <= SharedZohs::CAPACITY);
    }
    assert_eq!(store.len(), SharedZohs::CAPACITY);
}

#[test]
fn simulator_steps_with_the_exact_discretisation() {
    let model = default_model();
    let mut simulator = PlantSimulator::new(model.clone());
    assert_eq!(*simulator.state(), Vec10::zeros());
    simulator.set_state(some_state());
    let v = some_input();
    let zoh = Zoh::new(&model.a, &model.b, 0.005);
    let mut expected = some_state();
    for _ in 0..10 {
        simulator.step(&v, 0.005);
        expected = zoh.step(&expected, &v);
    }
    assert_eq!(*simulator.state(), expected);
    assert_eq!(simulator.cached_step_sizes(), 1);
    let copy = simulator.clone();
    assert_eq!(copy.state(), simulator.state());
    simulator.reset();
    assert_eq!(*simulator.state(), Vec10::zeros());
}

/// Seat displacement input with no rates and no actuator load.
fn seat_displacement(xs: f64, zs: f64, thetas: f64) -> InputVec {
    InputVec::from_column_slice(&[xs, zs, thetas, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
}

/// The equilibrium x with A x + B v = 0.
fn equilibrium(model: &LinearModel, v: &InputVec) -> Vec10 {
    -model.a.lu().solve(&(model.b * v)).expect("A is regular")
}

#[test]
fn rigid_seat_map_deforms_no_spring_or_damper() {
    let model = default_model();
    let t = rigid_seat_map();
    assert_eq!(model.ks * t, model.kb);
    assert_eq!(model.c * t, model.cb);
}

#[test]
fn body_follows_a_translated_seat_rigidly() {
    let model = default_model();
    let t = rigid_seat_map();
    for (xs, zs) in [(0.01, 0.0), (0.0, 0.01), (-0.02, 0.005)] {
        let v = seat_displacement(xs, zs, 0.0);
        let ub = nalgebra::Vector3::new(xs, zs, 0.0);
        let mut expected = Vec10::zeros();
        expected.fixed_rows_mut::<5>(0).copy_from(&(t * ub));
        let solved = equilibrium(&model, &v);
        assert!((solved - expected).norm() <= 1e-12 * expected.norm());
        // Stepping long (100 s, slowest decay 1.3/s) reaches the same state.
        let mut simulator = PlantSimulator::new(model.clone());
        for _ in 0..1000 {
            simulator.step(&v, 0.1);
        }
        let error = (simulator.state() - expected).norm() / expected.norm();
        assert!(
            error <= 1e-9,
            "xs = {xs}, zs = {zs}: relative error {error:e}"
        );
        // The dynamic seat load vanishes: the weight is carried by the preload alone.
        let loads = model.seat_loads(simulator.state(), &v);
        assert!(loads.iter().all(|l| l.abs() <= 1e-9), "{loads:?}");
    }
}

#[test]
fn tilted_seat_leans_the_body_by_gravity_and_rigidly_without_it() {
    // With gravity, K T != Kb in the pitch column (Kg): the static lean is K^-1 Kb ub, more
    // than the seat tilt. Without gravity the body follows the tilted seat rigidly.
    let thetas = 0.01;
    let v = seat_displacement(0.0, 0.0, thetas);
    let model = default_model();
    let q = model
        .k
        .lu()
        .solve(&(model.kb * nalgebra::Vector3::new(0.0, 0.0, thetas)))
        .expect("K is regular");
    let solved = equilibrium(&model, &v);
    assert!((solved.fixed_rows::<5>(0) - q).norm() <= 1e-12 * q.norm());
    assert!(solved.fixed_rows::<5>(5).norm() <= 1e-15);
    assert!(
        q[2] > thetas && q[3] > q[2],
        "gravity adds forward lean: {q:?}"
    );

    let weightless = LinearModel::new(&Params {
        g: 0.0,
        ..Params::DEFAULT
    })
    .expect("valid");
    let mut simulator = PlantSimulator::new(weightless.clone());
    for _ in 0..1000 {
        simulator.step(&v, 0.1);
    }
    let mut expected = Vec10::zeros();
    expected
        .fixed_rows_mut::<5>(0)
        .copy_from(&(rigid_seat_map() * nalgebra::Vector3::new(0.0, 0.0, thetas)));
    let error = (simulator.state() - expected).norm() / expected.norm();
    assert!(error <= 1e-9, "relative error {error:e}");
}
