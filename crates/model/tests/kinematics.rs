//! Head acceleration and seat loads against the nonlinear kinematics of docs/model.md section 2.

use seatvib_model::{InputVec, LinearModel, Params, Vec10, Vec5};

/// Body-fixed (a forward, b up) rotated by t: R(t)(a, b) = (a cos t + b sin t, -a sin t + b cos t).
fn rotate(t: f64, a: f64, b: f64) -> (f64, f64) {
    (a * t.cos() + b * t.sin(), -a * t.sin() + b * t.cos())
}

/// Nonlinear position of the head centre G2 relative to its equilibrium position.
fn head_position(p: &Params, q: &[f64; 5]) -> (f64, f64) {
    let (nx, nz) = rotate(q[2], p.nx, p.nz);
    let (hx, hz) = rotate(q[3], p.hx, p.hz);
    (q[0] + nx + hx - p.nx - p.hx, q[1] + nz + hz - p.nz - p.hz)
}

#[test]
fn head_acceleration_is_the_linearised_head_kinematics() {
    // For a linear map, the acceleration coefficient of each q'' is the position Jacobian at
    // q = 0: compare with central differences of the nonlinear positions.
    let model = LinearModel::new(&Params::DEFAULT).expect("valid");
    let step = 1e-6;
    for j in 0..5 {
        let mut plus = [0.0; 5];
        let mut minus = [0.0; 5];
        plus[j] = step;
        minus[j] = -step;
        let (xp, zp) = head_position(&model.params, &plus);
        let (xm, zm) = head_position(&model.params, &minus);
        let jacobian = ((xp - xm) / (2.0 * step), (zp - zm) / (2.0 * step));
        let mut unit = Vec5::zeros();
        unit[j] = 1.0;
        let (ax, az) = model.head_acceleration(&unit);
        assert!(
            (ax - jacobian.0).abs() <= 1e-8,
            "coordinate {j}: ax {ax} vs {}",
            jacobian.0
        );
        assert!(
            (az - jacobian.1).abs() <= 1e-8,
            "coordinate {j}: az {az} vs {}",
            jacobian.1
        );
    }
}

#[test]
fn accelerations_solve_the_equations_of_motion() {
    let model = LinearModel::new(&Params::DEFAULT).expect("valid");
    let x = Vec10::from_fn(|i, _| 1e-3 * (i as f64 - 4.5));
    let v = InputVec::from_column_slice(&[1e-3, -2e-3, 5e-3, 0.01, 0.02, -0.03, 10.0, -20.0, 2.0]);
    let qdd = model.accelerations(&x, &v);
    let q = x.fixed_rows::<5>(0);
    let qd = x.fixed_rows::<5>(5);
    let ub = v.fixed_rows::<3>(0);
    let ubd = v.fixed_rows::<3>(3);
    let u = v.fixed_rows::<3>(6);
    let residual =
        model.m * qdd + model.c * qd + model.k * q - model.kb * ub - model.cb * ubd - model.s * u;
    assert!(
        residual.norm() <= 1e-12 * (model.s * u).norm(),
        "{residual}"
    );
}

#[test]
fn seat_loads_are_spring_and_damper_loads_minus_actuator_loads() {
    let model = LinearModel::new(&Params::DEFAULT).expect("valid");
    let p = Params::DEFAULT;
    let mut x = Vec10::zeros();
    x[0] = 1e-3;
    x[6] = 0.02;
    x[7] = -0.1;
    let v = InputVec::from_column_slice(&[0.0, 1e-3, 0.0, 0.0, 0.0, 0.0, 5.0, 6.0, 7.0]);
    let [fx, fz, my] = model.seat_loads(&x, &v);
    assert!((fx - (p.kx * 1e-3 - 5.0)).abs() < 1e-12);
    assert!((fz - (-p.kz * 1e-3 + p.cz * 0.02 - 6.0)).abs() < 1e-9);
    assert!((my - (-p.ctheta * 0.1 - 7.0)).abs() < 1e-12);
}
