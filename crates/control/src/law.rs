//! The run-time control law: relative displacement plus absolute velocity feedback with
//! per-axis saturation.

use nalgebra::{SMatrix, SVector, Vector3};

use seatvib_model::rigid_seat_map;

use crate::DesignError;

/// The control law u = -Kp (q - T ub) - Kv q' with per-axis force/moment limits.
///
/// `gain` = [Kp Kv] (3 x 10, rows Fx (N), Fz (N), My (N m); columns x1, z1, theta1, theta2, s3,
/// then their rates), T the rigid-seat map of docs/controller.md section 2. `limits` are the
/// magnitudes |Fx|, |Fz|, |My| at which each axis is clipped; `f64::INFINITY` means no limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlLaw {
    /// Feedback gain K = [Kp Kv] (3 x 10).
    pub gain: SMatrix<f64, 3, 10>,
    /// Saturation magnitude per axis [Fx N, Fz N, My N m]; `f64::INFINITY` = unlimited.
    pub limits: [f64; 3],
}

impl ControlLaw {
    /// Wraps a gain and limits without checking them. [`ControlLaw::evaluate`] treats a limit
    /// by its magnitude and a NaN limit as no limit; use [`ControlLaw::try_new`] to refuse
    /// such values instead.
    pub fn new(gain: SMatrix<f64, 3, 10>, limits: [f64; 3]) -> Self {
        ControlLaw { gain, limits }
    }

    /// Like [`ControlLaw::new`], but refuses a non-finite gain entry and a limit that is
    /// negative or NaN (`+inf` is allowed and means no limit; 0 forces the axis to zero).
    pub fn try_new(gain: SMatrix<f64, 3, 10>, limits: [f64; 3]) -> Result<Self, DesignError> {
        const AXES: [&str; 3] = ["Fx", "Fz", "My"];
        for (r, axis) in AXES.iter().enumerate() {
            for col in 0..10 {
                if !gain[(r, col)].is_finite() {
                    return Err(DesignError::new(format!(
                        "gain entry ({axis}, state {col}) is not finite: {}",
                        gain[(r, col)]
                    )));
                }
            }
            let l = limits[r];
            if l.is_nan() || l < 0.0 {
                return Err(DesignError::new(format!(
                    "limit of {axis} must be >= 0 (or +inf for none), got {l}"
                )));
            }
        }
        Ok(ControlLaw { gain, limits })
    }

    /// Evaluates u = -Kp (q - T ub) - Kv q' for the plant state `x` = [q; q'] and the seat
    /// displacement `ub` = [xs, zs, thetas], then clips each axis to [-limit, +limit].
    ///
    /// Returns the (clipped) actuator commands [Fx, Fz, My] and, per axis, whether clipping
    /// was active. Does not allocate. A NaN input gives a NaN command (not flagged).
    #[inline]
    pub fn evaluate(
        &self,
        x: &SVector<f64, 10>,
        seat_displacement: &Vector3<f64>,
    ) -> ([f64; 3], [bool; 3]) {
        // e = [q - T ub; q'], T = rigid-seat map (x1 <- xs, z1 <- zs, theta1, theta2 <- thetas).
        let mut e = *x;
        let rigid = rigid_seat_map() * seat_displacement;
        let mut q = e.fixed_rows_mut::<5>(0);
        q -= rigid;
        let u = -(self.gain * e);
        let mut out = [0.0; 3];
        let mut clipped = [false; 3];
        for i in 0..3 {
            let lim = self.limits[i].abs();
            let raw = u[i];
            out[i] = if raw > lim {
                clipped[i] = true;
                lim
            } else if raw < -lim {
                clipped[i] = true;
                -lim
            } else {
                raw
            };
        }
        (out, clipped)
    }
}
