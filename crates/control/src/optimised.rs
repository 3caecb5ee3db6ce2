//! `pole_mode = optimised`: a fixed gain chosen offline by minimising the ISO 2631-1 weighted
//! accelerations of bar B6 under the actuator limits of bar B7 (issue 15, part 2).
//!
//! The gain is designed on the default occupant (SPEC.md's parameter set) by
//! `scripts/optimise_design.py` (run `.venv/bin/python scripts/optimise_design.py`; it prints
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
/// `scripts/optimise_design.py`.
#[rustfmt::skip]
pub const OPTIMISED_GAIN: [f64; 30] = [
    -1.864862207e+02, -4.572916350e+01, -4.425633089e+02, 7.888051562e+02, -8.076340018e+01, 7.686753712e+02, -3.097564198e+01, -1.141434155e+02, 4.995957275e+01, 1.447791118e+02,
    -1.147313598e+03, -9.857451415e+02, 2.780459654e+03, -2.161852938e+03, -2.846454947e+03, -1.588189536e+02, 2.145017631e+03, 1.728435932e+02, -9.840627389e+01, -2.019347237e+03,
    -1.323325359e+01, -1.084513710e+01, -3.403945602e+01, -2.338961196e+02, -3.417567968e+01, -1.138443330e+01, 6.320136306e+00, 1.390608410e+02, -2.743602338e+01, -3.792572835e+01,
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
    poles.sort_by(|a, b| a.norm().total_cmp(&b.norm()).then(b.im.total_cmp(&a.im)));
    let worst = poles
        .iter()
        .copied()
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .unwrap_or(Complex::new(f64::NAN, 0.0));
    if !(worst.re < 0.0) {
        return Err(DesignError::new(format!(
            "pole_mode = optimised: the fixed gain (designed on the default occupant by \
             scripts/optimise_design.py) gives an unstable closed loop on this occupant \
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
