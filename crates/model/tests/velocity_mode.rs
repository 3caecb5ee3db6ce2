//! The velocity mode (seat displacements integrated from held seat velocities) against an
//! independent fine Runge-Kutta integration of the body plus a seat integrator, the default
//! mode's bit-identity with the plain discretisation, and the static seat loads.

use seatvib_model::{InputVec, LinearModel, Params, PlantSimulator, SeatInput, Vec10, Zoh};

fn default_model() -> LinearModel {
    LinearModel::new(&Params::DEFAULT).expect("the default parameter set is valid")
}

/// Classical RK4 of the 13-state system [x; p]' = [A x + B [p; r; u]; r] over one step with
/// r, u held (the seat displacement p ramps).
fn rk4_velocity(
    model: &LinearModel,
    x0: &Vec10,
    p0: [f64; 3],
    v: &InputVec,
    h: f64,
    substeps: usize,
) -> (Vec10, [f64; 3]) {
    let f = |x: &Vec10, p: &[f64; 3]| {
        let mut w = *v;
        w.as_mut_slice()[..3].copy_from_slice(p);
        (model.a * x + model.b * w, [v[3], v[4], v[5]])
    };
    let add = |x: &Vec10, p: &[f64; 3], k: &(Vec10, [f64; 3]), c: f64| {
        (
            x + k.0 * c,
            [p[0] + k.1[0] * c, p[1] + k.1[1] * c, p[2] + k.1[2] * c],
        )
    };
    let dt = h / substeps as f64;
    let (mut x, mut p) = (*x0, p0);
    for _ in 0..substeps {
        let k1 = f(&x, &p);
        let (x2, p2) = add(&x, &p, &k1, dt / 2.0);
        let k2 = f(&x2, &p2);
        let (x3, p3) = add(&x, &p, &k2, dt / 2.0);
        let k3 = f(&x3, &p3);
        let (x4, p4) = add(&x, &p, &k3, dt);
        let k4 = f(&x4, &p4);
        x += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
        for (i, s) in p.iter_mut().enumerate() {
            *s += (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i]) * (dt / 6.0);
        }
    }
    (x, p)
}

fn input(k: usize) -> InputVec {
    InputVec::from_fn(|i, _| {
        let s = ((i * 7 + k * 3) as f64 * 0.37).sin();
        if i < 6 {
            2e-2 * s
        } else {
            30.0 * s
        }
    })
}

#[test]
fn velocity_mode_equals_a_fine_rk4_of_body_and_seat_integrator() {
    let model = default_model();
    for h in [1e-3, 2e-2, 0.2] {
        let mut sim = PlantSimulator::with_seat_input(model.clone(), SeatInput::Velocity);
        let (mut x, mut p) = (Vec10::zeros(), [0.0; 3]);
        for k in 0..5 {
            let v = input(k);
            sim.step_checked(&v, h).expect("finite");
            (x, p) = rk4_velocity(&model, &x, p, &v, h, 2000);
        }
        let relative = (sim.x - x).norm() / x.norm();
        let seat = (0..3)
            .map(|i| (sim.seat[i] - p[i]).abs())
            .fold(0.0, f64::max);
        eprintln!("h = {h}: |x - rk4| / |rk4| = {relative:.3e}, seat {seat:.3e}");
        assert!(relative <= 1e-9, "h = {h}: {relative:e}");
        assert!(
            seat <= 1e-12 * p.iter().fold(0.0, |m, s| s.abs().max(m)),
            "h = {h}: {seat:e}"
        );
    }
}

#[test]
fn velocity_mode_ignores_the_displacement_inputs() {
    let model = default_model();
    let mut a = PlantSimulator::with_seat_input(model.clone(), SeatInput::Velocity);
    let mut b = a.clone();
    for k in 0..100 {
        let v = input(k);
        let mut w = v;
        w[0] += 1.0;
        w[1] -= 2.0;
        w[2] += 0.3;
        let qa = a.step_checked(&v, 1e-3).expect("finite");
        let qb = b.step_checked(&w, 1e-3).expect("finite");
        assert_eq!(qa, qb);
        assert_eq!(a.seat_loads(&v), b.seat_loads(&w));
    }
    assert_eq!(a.x, b.x);
    assert_eq!(a.seat, b.seat);
}

#[test]
fn displacement_mode_is_the_plain_discretisation_bit_for_bit() {
    // The original behaviour: ad x + bd v, accelerations and loads from v itself; the seat
    // integrator runs alongside without touching the body.
    let model = default_model();
    let mut sim = PlantSimulator::new(model.clone());
    assert_eq!(sim.seat_input(), SeatInput::DisplacementAndVelocity);
    let mut x = Vec10::zeros();
    let mut p = [0.0; 3];
    for k in 0..200 {
        let v = input(k);
        let h = 1e-3 * (1 + k % 3) as f64;
        let qdd = sim.step_checked(&v, h).expect("finite");
        x = Zoh::new(&model.a, &model.b, h).step(&x, &v);
        for i in 0..3 {
            p[i] += h * v[3 + i];
        }
        assert_eq!(sim.x, x, "step {k}");
        assert_eq!(sim.seat, p, "step {k}");
        assert_eq!(qdd, model.accelerations(&x, &v), "step {k}");
        assert_eq!(sim.seat_loads(&v), model.seat_loads(&x, &v), "step {k}");
    }
}

#[test]
fn velocity_mode_converges_to_displacement_mode_fed_the_integral() {
    // The same held seat velocity, once integrated by the plant (velocity mode: the seat
    // ramps within each step), once as displacement input its integral at the start of each
    // step, held (displacement mode): the difference falls like h.
    let model = default_model();
    let rate = |t: f64| 0.05 * (2.0 * std::f64::consts::PI * 2.0 * t).sin();
    let mut errors = Vec::new();
    for h in [4e-3f64, 2e-3, 1e-3] {
        let mut vel = PlantSimulator::with_seat_input(model.clone(), SeatInput::Velocity);
        let mut disp = PlantSimulator::new(model.clone());
        let n = (1.0 / h).round() as usize;
        let mut worst: f64 = 0.0;
        let mut integral = 0.0;
        for k in 0..n {
            let t = k as f64 * h;
            let mut v = InputVec::zeros();
            v[4] = rate(t);
            vel.step(&v, h);
            v[1] = integral;
            disp.step(&v, h);
            integral += h * rate(t);
            worst = worst.max((vel.x[1] - disp.x[1]).abs());
        }
        errors.push(worst);
    }
    eprintln!("max |z1(velocity) - z1(displacement)|: {errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((1.7..2.3).contains(&ratio), "not first order: {errors:?}");
    }
}

#[test]
fn static_seat_loads_of_the_default_occupant() {
    let p = Params::DEFAULT;
    assert_eq!(p.seated_mass(), p.m1 + p.m2 + p.m3);
    assert!((p.seated_mass() - 57.76264875).abs() < 1e-9);
    let [fx, fz, my] = p.static_seat_loads();
    assert_eq!(fx, 0.0);
    assert!((fz + 57.76264875 * 9.81).abs() < 1e-9);
    // g (m1 d1x + m2 (nx + hx) + m3 vx), transcribed from SPEC's defaults.
    let moment = 9.81 * (45.05764875 * 0.0813152588 + 5.205 * 0.04 + 7.5 * 0.06);
    assert!((my - moment).abs() < 1e-9 * moment, "{my} vs {moment}");
}

#[test]
fn seat_input_codes() {
    assert_eq!(
        SeatInput::from_code(1.0),
        Ok(SeatInput::DisplacementAndVelocity)
    );
    assert_eq!(SeatInput::from_code(2.0), Ok(SeatInput::Velocity));
    for bad in [0.0, 3.0, 1.5, f64::NAN] {
        let e = SeatInput::from_code(bad).expect_err("refused");
        assert!(e.contains("seat_input"), "{e}");
    }
}
