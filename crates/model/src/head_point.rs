//! The head measurement point: where on the head the plant's `head_ax`, `head_az` outputs are
//! taken.
//!
//! Seat-to-head transmissibilities are measured with an accelerometer on a bite bar or a head
//! band, not at the head's centre of mass G2, and on a pitching head the point matters (ISO
//! 5982:2001 averages such measurements). The point is given by its offsets from G2 along the
//! head axes (forward, upward). It changes no dynamics, only the two head outputs. The default
//! offsets are zero, and then [`HeadPoint::acceleration`] returns the centre-of-mass
//! accelerations unchanged (bit for bit), so every existing output stays as it was.

use crate::linear::Vec5;
use crate::params::{Origin, ParamInfo};

/// The two head-point parameters (name, default, unit, description), in the order of
/// [`HeadPoint::from_array`]: forward and upward offset of the point from G2 in head axes.
pub const HEAD_POINT_PARAMETERS: [ParamInfo; 2] = [
    ParamInfo {
        name: "head_point_x",
        default: 0.0,
        unit: Some("m"),
        description: "Forward offset of the head measurement point (head_ax, head_az) from \
                      the head centre G2 (head axes); 0 = G2",
        origin: Origin::Assumed,
    },
    ParamInfo {
        name: "head_point_z",
        default: 0.0,
        unit: Some("m"),
        description: "Upward offset of the head measurement point (head_ax, head_az) from the \
                      head centre G2 (head axes); 0 = G2",
        origin: Origin::Assumed,
    },
];

/// Offsets (m) of the head measurement point from G2 along the head axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeadPoint {
    /// Forward offset from G2 in head axes, m.
    pub x: f64,
    /// Upward offset from G2 in head axes, m.
    pub z: f64,
}

impl HeadPoint {
    /// The centre of mass G2 itself (both offsets zero, the default).
    pub const CENTRE: HeadPoint = HeadPoint { x: 0.0, z: 0.0 };

    /// From the values of [`HEAD_POINT_PARAMETERS`], in that order; refuses non-finite
    /// offsets with a message naming the parameter.
    pub fn from_array(values: &[f64; 2]) -> Result<HeadPoint, String> {
        for (info, value) in HEAD_POINT_PARAMETERS.iter().zip(values) {
            if !value.is_finite() {
                return Err(format!(
                    "parameter {} = {value} is not a finite number",
                    info.name
                ));
            }
        }
        Ok(HeadPoint {
            x: values[0],
            z: values[1],
        })
    }

    /// Linearised absolute acceleration (fore-aft, vertical) of the point, from that of G2
    /// (`centre`, as [`crate::LinearModel::head_acceleration`] gives it) and the generalised
    /// accelerations: the head pitches by theta2, so a point (x, z) from G2 in head axes adds
    /// `z theta2''` fore-aft and `-x theta2''` vertically. At [`HeadPoint::CENTRE`] it returns
    /// `centre` unchanged.
    #[inline]
    pub fn acceleration(&self, centre: (f64, f64), qdd: &Vec5) -> (f64, f64) {
        if self.x == 0.0 && self.z == 0.0 {
            return centre;
        }
        (centre.0 + self.z * qdd[3], centre.1 - self.x * qdd[3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centre_returns_the_centre_accelerations_bit_for_bit() {
        let qdd = Vec5::new(0.1, -0.2, 0.3, -7.5, 0.4);
        for centre in [(1.5, -2.25), (-0.0, 0.0), (f64::MIN_POSITIVE, -1e300)] {
            let got = HeadPoint::CENTRE.acceleration(centre, &qdd);
            assert_eq!(got.0.to_bits(), centre.0.to_bits());
            assert_eq!(got.1.to_bits(), centre.1.to_bits());
        }
    }

    #[test]
    fn an_offset_point_adds_the_head_pitch_terms() {
        // Head pitching forward (theta2'' > 0): a point forward of G2 moves down, a point
        // above G2 moves forward.
        let qdd = Vec5::new(0.0, 0.0, 0.0, 2.0, 0.0);
        let p = HeadPoint { x: 0.08, z: 0.05 };
        let (ax, az) = p.acceleration((1.0, 1.0), &qdd);
        assert!((ax - (1.0 + 0.05 * 2.0)).abs() < 1e-15);
        assert!((az - (1.0 - 0.08 * 2.0)).abs() < 1e-15);
    }

    #[test]
    fn non_finite_offsets_are_refused_by_name() {
        let err = HeadPoint::from_array(&[0.0, f64::NAN]).unwrap_err();
        assert!(err.contains("head_point_z"), "{err}");
        assert_eq!(
            HeadPoint::from_array(&[-0.07, 0.0]),
            Ok(HeadPoint { x: -0.07, z: 0.0 })
        );
    }
}
