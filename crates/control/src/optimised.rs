//! `pole_mode = optimised`: a fixed gain chosen offline by minimising the ISO 2631-1 weighted
//! accelerations of bar B6 under the actuator limits of bar B7 (issue 15, part 2).
//!
//! The gain is designed on the default occupant (docs/model.md's parameter set) by
//! `scripts/generate/optimise_design.py` (run `.venv/bin/python scripts/generate/optimise_design.py`; it prints
//! [`OPTIMISED_GAIN`] in this form): the B6 road PSD through the quarter car and the exact
//! closed-loop transfer functions, the five B6 channels' log ratios as the cost, sigma(Fz),
//! sigma(Fx), sigma(My) and sigma(stroke) bounded (a peak proxy of 3.75-4.5 sigma for B7),
//! bar B1 as a penalty, started from the diagonal skyhook damper. A modal placement of the
//! same poles does not reproduce it (the eigenvectors are what the optimiser chose), so the
//! gain itself is shipped and its poles eig(A - Bu K) are reported. On another occupant the
//! gain stays the same (as in bar B9): the design is accepted when the closed loop is stable.

use nalgebra::{Complex, SMatrix};
use seatvib_model::LinearModel;

use crate::linalg::{self, fmt_c};
use crate::{Design, DesignError};

/// K = [Kp Kv] of `pole_mode = optimised`, row-major (rows Fx N, Fz N, My N m; columns x1, z1,
/// theta1, theta2, s3 relative to T ub, then their absolute rates), from
/// `scripts/generate/optimise_design.py`.
#[rustfmt::skip]
pub const OPTIMISED_GAIN: [f64; 30] = [
    -1.298517598e+02, -2.736434822e+01, -4.279006399e+02, 7.400735821e+02, -5.624941532e+01, 7.451748546e+02, -2.499841827e+01, -1.190260422e+02, 4.430553525e+01, 1.537067006e+02,
    -3.102754201e+02, -6.521152306e+02, 3.448450979e+03, -2.527137828e+03, -2.493162932e+03, -2.210397467e+02, 2.137225248e+03, 2.019564659e+02, -5.596037017e+01, -1.741055044e+03,
    -1.231367480e+01, -1.218618638e+01, -3.058168374e+01, -2.086991221e+02, -3.393557706e+01, -1.096762953e+01, 3.451378171e+00, 1.332549736e+02, -2.118256334e+01, -3.705439350e+01,
];

/// The gain [`OPTIMISED_GAIN`] as a matrix.
pub fn optimised_gain() -> SMatrix<f64, 3, 10> {
    SMatrix::<f64, 3, 10>::from_row_slice(&OPTIMISED_GAIN)
}

/// The optimised design on `model`: the fixed gain and its closed-loop poles eig(A - Bu K)
/// (sorted by modulus, ties by imaginary part; `requested` = `achieved`, error 0). Refuses a
/// model on which that gain does not give a stable closed loop, naming the worst pole.
pub fn optimised_design(model: &LinearModel) -> Result<Design, DesignError> {
    linalg::check_model(model)?;
    let gain = optimised_gain();
    let acl = model.a - model.bu * gain;
    let mut poles = linalg::eigenvalues(&acl)?;
    poles.sort_by(|a, b| {
        linalg::modulus(*a)
            .total_cmp(&linalg::modulus(*b))
            .then(b.im.total_cmp(&a.im))
    });
    let worst = poles
        .iter()
        .copied()
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .unwrap_or(Complex::new(f64::NAN, 0.0));
    if !(worst.re < 0.0) {
        return Err(DesignError::new(format!(
            "pole_mode = optimised: the fixed gain (designed on the default occupant by \
             scripts/generate/optimise_design.py) gives an unstable closed loop on this occupant \
             (pole {}); use pole_mode = rule or explicit",
            fmt_c(worst)
        )));
    }
    Ok(Design {
        gain,
        requested: poles,
        achieved: poles,
        max_pole_error: 0.0,
    })
}
