//! The seat port: what every vehicle model gives the seated body, and what it takes back.
//!
//! Signs as docs/model.md section 1: X forward, Z up, pitch about +Y positive for a forward lean
//! (nose down). All quantities are perturbations from the static equilibrium in which the
//! occupant's weight is already carried.

/// The motion of the seat point O (the plant's seat inputs, plus absolute accelerations for
/// ISO 2631 evaluation at the seat).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeatMotion {
    /// Fore-and-aft displacement, m (forward +).
    pub x: f64,
    /// Vertical displacement, m (up +).
    pub z: f64,
    /// Pitch, rad (forward lean +).
    pub pitch: f64,
    /// Fore-and-aft velocity, m/s.
    pub vx: f64,
    /// Vertical velocity, m/s.
    pub vz: f64,
    /// Pitch rate, rad/s.
    pub pitch_rate: f64,
    /// Absolute fore-and-aft acceleration, m/s2.
    pub ax: f64,
    /// Absolute vertical acceleration (without g), m/s2.
    pub az: f64,
    /// Pitch acceleration, rad/s2.
    pub pitch_acc: f64,
}

/// The occupant's dynamic load on the seat at O (the plant's outputs `seat_Fx`, `seat_Fz`,
/// `seat_My`): the force of the body on the seat along +X and +Z and its moment about +Y,
/// without the static weight.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeatLoads {
    /// Force along +X, N.
    pub fx: f64,
    /// Force along +Z, N (positive pushes the seat up).
    pub fz: f64,
    /// Moment about +Y, N m (positive pitches the seat forward).
    pub my: f64,
}
