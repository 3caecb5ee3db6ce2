//! Pole-placement design for the seated-body model: pole rule, modal and robust placement,
//! control law.
//!
//! What it is for: computing, from a [`seatvib_model::LinearModel`], the full-state gain
//! K = [Kp Kv] (3 x 10) of the formulation of docs/controller.md section 2,
//! `u = -Kp (q - T ub) - Kv q'` (relative displacement, absolute velocity, T the rigid-seat
//! map), whose closed-loop poles are eig(A - Bu K); and evaluating that law at run time
//! ([`ControlLaw`]) with per-axis actuator limits.
//!
//! - [`rule_poles`]: the two-parameter pole rule (section 3); [`check_explicit_poles`]
//!   validates and orders a user's ten poles.
//! - [`modal_placement`]: the default eigenvector choice (section 4), closed-loop
//!   eigenvectors kept near the body's own damped mode shapes in the mass-weighted norm.
//! - [`robust_placement`]: a Tits-Yang-class "best conditioned eigenvectors" design, for
//!   comparison only (section 1: well-conditioned is not well-isolating).
//! - [`design`]: either placement, then verification that eig(A - Bu K) equals the requested
//!   poles to a relative 1e-9; a [`Design`] is never returned unverified.
//!
//! - [`optimised_design`]: `pole_mode = optimised`, a fixed gain designed offline for comfort
//!   on bar B6 under the actuator limits of B7 (`scripts/generate/optimise_design.py`), its poles
//!   computed and reported.
//!
//! - [`solve_discrete_are`] / [`kalman_predictor`]: the discrete algebraic Riccati equation
//!   (structure-preserving doubling) and the steady-state Kalman predictor gain.
//! - [`design_observer`]: output feedback, a Kalman predictor on the design model at the step
//!   size h that estimates the law's relative displacements and absolute velocities from the
//!   seat accelerometers, the seat load cells and optionally a trunk gyro (module
//!   [`observer`]).
//!
//! What it is not for: it does not simulate, compute transmissibilities or check the comfort
//! bars of section 6; it does not model
//! actuator dynamics or stroke limits beyond force clipping. Pole sets are restricted to five
//! distinct, stable complex-conjugate pairs (one per body mode); real poles are refused.
//!
//! Plain Rust on nalgebra fixed-size types: no FFI, no unsafe, no allocation in
//! [`ControlLaw::evaluate`].
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// `!(x > tol)` is deliberate throughout: a NaN must fail every acceptance check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod dare;
mod law;
mod linalg;
mod modal;
pub mod observer;
mod optimised;
mod robust;

use std::fmt;

use nalgebra::{Complex, SMatrix};
use seatvib_model::LinearModel;

pub use dare::{kalman_predictor, lu_solve, solve_discrete_are, spectral_radius_bound};
pub use law::ControlLaw;
pub use modal::modal_placement;
pub use observer::{design_observer, DiscreteObserver, NoiseLevels, Sensors};
pub use optimised::{optimised_design, optimised_gain, OPTIMISED_GAIN};
pub use robust::robust_placement;

use linalg::{fmt_c, modulus, C64};

/// Relative tolerance of the pole checks: duplicate detection, conjugate pairing and the
/// verification of the achieved closed-loop poles.
pub const POLE_TOLERANCE: f64 = 1e-9;

/// How the ten closed-loop poles are chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PoleSpec {
    /// docs/controller.md section 3: open-loop mode i (upper-half-plane eigenvalue lambda_i)
    /// gets wn_i = scale |lambda_i| and p_i = -damping wn_i + j wn_i sqrt(1 - damping^2),
    /// with its conjugate. Default scale 1.2, damping 0.75.
    Rule {
        /// Natural-frequency multiplier, finite and > 0.
        scale: f64,
        /// Closed-loop damping ratio, in (0, 1).
        damping: f64,
    },
    /// Ten poles given by the user, accepted as described at [`check_explicit_poles`].
    Explicit([Complex<f64>; 10]),
}

impl PoleSpec {
    /// The default rule: scale 1.2, damping 0.75.
    pub const DEFAULT: PoleSpec = PoleSpec::Rule {
        scale: 1.2,
        damping: 0.75,
    };
}

/// Which closed-loop eigenvectors the gain realises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Placement {
    /// Keep the body's own damped mode shapes (docs/controller.md section 4). The default.
    Modal,
    /// Best-conditioned eigenvectors (Tits-Yang class), for comparison.
    Robust,
}

/// A design or validation failure; `message` says what is wrong (which pole, which rule).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DesignError {
    /// Human-readable description of the problem.
    pub message: String,
}

impl DesignError {
    pub(crate) fn new(message: impl Into<String>) -> Self {
        DesignError {
            message: message.into(),
        }
    }
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for DesignError {}

/// A verified pole-placement design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    /// K = [Kp Kv] (3 x 10): rows Fx (N), Fz (N), My (N m); columns x1, z1, theta1, theta2, s3
    /// (relative to T ub), then x1', z1', theta1', theta2', s3' (absolute).
    pub gain: SMatrix<f64, 3, 10>,
    /// The requested poles in canonical order: pairs (p, conj p) with Im p > 0, by |p|
    /// ascending (for the rule: pair i belongs to open-loop mode i).
    pub requested: [Complex<f64>; 10],
    /// eig(A - Bu K), each matched one-to-one to the requested pole of the same index.
    pub achieved: [Complex<f64>; 10],
    /// max_i |achieved_i - requested_i| / |requested_i| (at most [`POLE_TOLERANCE`]).
    pub max_pole_error: f64,
}

/// The pole rule of docs/controller.md section 3 applied to the open-loop modes of `model`.
///
/// Returns [p_1, conj p_1, ..., p_5, conj p_5] with Im p_i > 0, mode i ordered by
/// |lambda_i| as in `LinearModel::open_loop_poles`. Refuses a scale that is not finite and
/// positive, a damping outside the open interval (0, 1), an open loop without five oscillatory
/// modes, and open-loop modes of equal |lambda| (the rule would give duplicate poles).
pub fn rule_poles(
    model: &LinearModel,
    scale: f64,
    damping: f64,
) -> Result<[Complex<f64>; 10], DesignError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(DesignError::new(format!(
            "pole rule: scale must be a finite number > 0, got {scale}"
        )));
    }
    if !(damping.is_finite() && damping > 0.0 && damping < 1.0) {
        return Err(DesignError::new(format!(
            "pole rule: damping must lie strictly between 0 and 1 (complex pairs, stable), got \
             {damping}"
        )));
    }
    let ol = modal::open_loop_pairs(model)?;
    let mut out = [Complex::new(0.0, 0.0); 10];
    for (i, lam) in ol.iter().enumerate() {
        let wn = scale * modulus(*lam);
        let p = Complex::new(-damping * wn, wn * (1.0 - damping * damping).sqrt());
        out[2 * i] = p;
        out[2 * i + 1] = p.conj();
    }
    check_explicit_poles(&out).map_err(|e| {
        DesignError::new(format!(
            "pole rule (scale {scale}, damping {damping}) gives an unusable pole set: {}",
            e.message
        ))
    })
}

/// Validates a user's ten closed-loop poles and returns them in canonical order.
///
/// Accepted: ten finite poles forming five complex-conjugate pairs (a pole's partner must
/// equal its conjugate within a relative [`POLE_TOLERANCE`]; the returned set uses the exact
/// conjugate of the upper-half-plane member), every real part < 0, every imaginary part
/// nonzero (|Im p| > 1e-9 |p|: no real poles, because modal placement assigns one pair to each
/// of the five oscillatory body modes), and no two pairs equal within a relative
/// [`POLE_TOLERANCE`]. Any input order. Output: [p_1, conj p_1, ..., p_5, conj p_5] with
/// Im p_i > 0, sorted by |p_i| ascending (ties by Im); pair i is matched to open-loop mode i.
pub fn check_explicit_poles(poles: &[Complex<f64>; 10]) -> Result<[Complex<f64>; 10], DesignError> {
    for (i, p) in poles.iter().enumerate() {
        if !(p.re.is_finite() && p.im.is_finite()) {
            return Err(DesignError::new(format!(
                "pole {} = {} is not finite",
                i + 1,
                fmt_c(*p)
            )));
        }
    }
    for (i, p) in poles.iter().enumerate() {
        if !(p.re < 0.0) {
            return Err(DesignError::new(format!(
                "pole {} = {} is not stable: its real part must be < 0",
                i + 1,
                fmt_c(*p)
            )));
        }
    }
    for (i, p) in poles.iter().enumerate() {
        if !(p.im.abs() > POLE_TOLERANCE * modulus(*p)) {
            return Err(DesignError::new(format!(
                "pole {} = {} is real (|Im| <= 1e-9 |p|): only complex-conjugate pairs are \
                 accepted, one pair per body mode",
                i + 1,
                fmt_c(*p)
            )));
        }
    }
    let n_upper = poles.iter().filter(|p| p.im > 0.0).count();
    if n_upper != 5 {
        return Err(DesignError::new(format!(
            "expected five poles with positive and five with negative imaginary part (five \
             conjugate pairs), got {n_upper} and {}",
            10 - n_upper
        )));
    }
    let mut used = [false; 10];
    let mut upper: Vec<C64> = Vec::with_capacity(5);
    for (i, p) in poles.iter().enumerate() {
        if p.im <= 0.0 {
            continue;
        }
        let tol = POLE_TOLERANCE * modulus(*p);
        let partner = (0..10)
            .filter(|&j| !used[j] && poles[j].im < 0.0)
            .map(|j| (j, modulus(poles[j] - p.conj())))
            .filter(|&(_, d)| d <= tol)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        match partner {
            Some((j, _)) => used[j] = true,
            None => {
                return Err(DesignError::new(format!(
                    "pole {} = {} has no complex-conjugate partner in the set (within \
                     relative 1e-9)",
                    i + 1,
                    fmt_c(*p)
                )))
            }
        }
        upper.push(*p);
    }
    upper.sort_by(|a, b| {
        modulus(*a)
            .total_cmp(&modulus(*b))
            .then(a.im.total_cmp(&b.im))
    });
    for i in 0..5 {
        for j in (i + 1)..5 {
            let (a, b) = (upper[i], upper[j]);
            if modulus(a - b) <= POLE_TOLERANCE * modulus(a).max(modulus(b)) {
                return Err(DesignError::new(format!(
                    "poles {} and {} are duplicates (equal within relative 1e-9); each of the \
                     five pairs must be distinct",
                    fmt_c(a),
                    fmt_c(b)
                )));
            }
        }
    }
    let mut out = [Complex::new(0.0, 0.0); 10];
    for (i, p) in upper.iter().enumerate() {
        out[2 * i] = *p;
        out[2 * i + 1] = p.conj();
    }
    Ok(out)
}

/// Designs the gain for `poles` with the chosen `placement` and verifies it.
///
/// The poles are those of the rule ([`rule_poles`]) or the explicit set
/// ([`check_explicit_poles`]); the gain is then checked by computing eig(A - Bu K) (real
/// Schur form), matching each achieved pole one-to-one to the nearest requested one, and
/// requiring a relative error <= [`POLE_TOLERANCE`] for every pole; otherwise an error naming
/// the worst pole is returned.
pub fn design(
    model: &LinearModel,
    poles: &PoleSpec,
    placement: Placement,
) -> Result<Design, DesignError> {
    linalg::check_model(model)?;
    let requested = match poles {
        PoleSpec::Rule { scale, damping } => rule_poles(model, *scale, *damping)?,
        PoleSpec::Explicit(p) => check_explicit_poles(p)?,
    };
    let gain = match placement {
        Placement::Modal => modal_placement(model, &requested)?,
        Placement::Robust => robust_placement(model, &requested)?,
    };
    let (achieved, max_pole_error) = verify(model, &gain, &requested)?;
    if !(max_pole_error <= POLE_TOLERANCE) {
        let worst = (0..10)
            .max_by(|&i, &j| {
                let ei = modulus(achieved[i] - requested[i]) / modulus(requested[i]);
                let ej = modulus(achieved[j] - requested[j]) / modulus(requested[j]);
                ei.total_cmp(&ej)
            })
            .unwrap_or(0);
        return Err(DesignError::new(format!(
            "{placement:?} placement missed the requested poles: pole {} was placed at {} \
             (relative error {max_pole_error:.3e} > 1e-9)",
            fmt_c(requested[worst]),
            fmt_c(achieved[worst])
        )));
    }
    Ok(Design {
        gain,
        requested,
        achieved,
        max_pole_error,
    })
}

/// eig(A - Bu K) matched to `requested` and the largest relative error.
fn verify(
    model: &LinearModel,
    gain: &SMatrix<f64, 3, 10>,
    requested: &[C64; 10],
) -> Result<([C64; 10], f64), DesignError> {
    let acl = model.a - model.bu * gain;
    let eig = linalg::eigenvalues(&acl)?;
    Ok(linalg::match_poles(requested, &eig))
}

/// eig(A - Bu K) of `model` with `gain`, matched one-to-one to `requested` (same index), and
/// the largest relative error |achieved - requested| / |requested|.
pub fn closed_loop_poles(
    model: &LinearModel,
    gain: &SMatrix<f64, 3, 10>,
    requested: &[Complex<f64>; 10],
) -> Result<([Complex<f64>; 10], f64), DesignError> {
    verify(model, gain, requested)
}

#[cfg(test)]
mod tests;
