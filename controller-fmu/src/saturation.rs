//! Actuator saturation as a discrete state for Model Exchange.
//!
//! Co-Simulation evaluates the clipped law at every communication point, as it always has.
//! Model Exchange must not switch a Boolean output or a branch of a non-smooth function in
//! continuous-time mode (FMI 2.0 section 3.1): there each axis keeps the branch chosen at the
//! last event, free (the linear law, even a little beyond the limit until the event is
//! located) or held at +limit or -limit, and one event indicator per axis,
//!
//! ```text
//! z_i = limit_i - |u_i|,   u_i = the unclipped law of axis i (Fx, Fz, My),
//! ```
//!
//! positive inside the linear range and negative beyond the limit, changes sign where the axis
//! enters or leaves saturation. In event mode (end of initialisation, `fmi2NewDiscreteStates`)
//! the branches are set from the current inputs by the same strict comparison the clipped law
//! uses, so at an event the outputs equal the Co-Simulation law.

use seatvib_control::ControlLaw;
use seatvib_model::Vec10;

/// Which piece of the clipped law an axis is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// The linear law.
    Free,
    /// Held at +limit.
    Upper,
    /// Held at -limit.
    Lower,
}

impl Branch {
    fn code(self) -> u8 {
        match self {
            Branch::Free => 0,
            Branch::Upper => 1,
            Branch::Lower => 2,
        }
    }

    fn from_code(code: u8) -> Option<Branch> {
        [Branch::Free, Branch::Upper, Branch::Lower]
            .into_iter()
            .find(|b| b.code() == code)
    }

    /// The branch the clipped law takes for the unclipped command `raw` (the strict
    /// comparisons of [`ControlLaw::evaluate`]).
    fn of(raw: f64, limit: f64) -> Branch {
        let limit = limit.abs();
        if raw > limit {
            Branch::Upper
        } else if raw < -limit {
            Branch::Lower
        } else {
            Branch::Free
        }
    }
}

/// The FMU documentation's section on saturation in Model Exchange.
pub const DOCUMENTATION_HTML: &str = "<h2>Saturation in Model Exchange</h2>\n<p>The clipping \
     is a discrete state with one event indicator per axis (numberOfEventIndicators = 3, in \
     the order Fx, Fz, My): z_i = limit_i - |u_i|, u_i the unclipped law, positive in the \
     linear range and negative beyond the limit. In continuous-time mode each axis keeps the \
     branch of the last event (linear, +limit or -limit), so the forces are smooth there and \
     the *_saturated flags and the directional derivatives (0 on a saturated axis) belong to \
     that branch; fmi2ExitInitializationMode and fmi2NewDiscreteStates set the branches from \
     the current inputs. Co-Simulation evaluates the clipped law at every communication \
     point.</p>\n";

/// The number of event indicators: one per actuator axis.
pub const N_INDICATORS: usize = 3;

/// The saturation branches of the three axes: `None` until the first event update (always
/// for a Co-Simulation instance, which evaluates the clipped law directly).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Branches(Option<[Branch; 3]>);

/// The unclipped law u = -K (x - [T s; 0]) of every axis.
fn unclipped(law: &ControlLaw, x: &Vec10, seat: &nalgebra::Vector3<f64>) -> [f64; 3] {
    let free = ControlLaw {
        limits: [f64::INFINITY; 3],
        ..*law
    };
    free.evaluate(x, seat).0
}

impl Branches {
    /// The actuator commands and, per axis, whether it is saturated: the clipped law (CS, or
    /// before the first event), else the frozen branches. Does not allocate.
    pub fn evaluate(
        &self,
        law: &ControlLaw,
        x: &Vec10,
        seat: &nalgebra::Vector3<f64>,
    ) -> ([f64; 3], [bool; 3]) {
        let Some(branches) = self.0 else {
            return law.evaluate(x, seat);
        };
        let raw = unclipped(law, x, seat);
        let mut out = [0.0; 3];
        let mut saturated = [false; 3];
        for i in 0..3 {
            let limit = law.limits[i].abs();
            (out[i], saturated[i]) = match branches[i] {
                Branch::Free => (raw[i], false),
                Branch::Upper => (limit, true),
                Branch::Lower => (-limit, true),
            };
        }
        (out, saturated)
    }

    /// Event update: the branches from the current inputs (all free when `enabled` is false).
    pub fn update(
        &mut self,
        law: &ControlLaw,
        enabled: bool,
        x: &Vec10,
        seat: &nalgebra::Vector3<f64>,
    ) {
        let raw = unclipped(law, x, seat);
        let mut branches = [Branch::Free; 3];
        if enabled {
            for i in 0..3 {
                branches[i] = Branch::of(raw[i], law.limits[i]);
            }
        }
        self.0 = Some(branches);
    }

    /// The event indicators z_i = limit_i - |u_i| (module docs); with the controller disabled
    /// the limits themselves (no crossing).
    pub fn indicators(
        law: &ControlLaw,
        enabled: bool,
        x: &Vec10,
        seat: &nalgebra::Vector3<f64>,
        z: &mut [f64],
    ) {
        let raw = unclipped(law, x, seat);
        for (i, zi) in z.iter_mut().enumerate().take(N_INDICATORS) {
            let limit = law.limits[i].abs();
            *zi = if enabled { limit - raw[i].abs() } else { limit };
        }
    }

    /// The serialized form: nothing before the first event update (so a Co-Simulation
    /// state's bytes are as before), else one code per axis.
    pub fn save(&self, out: &mut Vec<u8>) {
        if let Some(branches) = self.0 {
            out.extend(branches.iter().map(|b| b.code()));
        }
    }

    /// Restores what [`Branches::save`] wrote.
    pub fn load(bytes: &[u8]) -> Result<Branches, String> {
        match bytes {
            [] => Ok(Branches(None)),
            [a, b, c] => {
                let decode = |code: u8| {
                    Branch::from_code(code)
                        .ok_or_else(|| format!("saturation branch code {code} is not 0, 1 or 2"))
                };
                Ok(Branches(Some([decode(*a)?, decode(*b)?, decode(*c)?])))
            }
            _ => Err(format!(
                "the controller's state is its 3 saturation branches (or none), got {} bytes",
                bytes.len()
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{SMatrix, Vector3};

    fn law(limits: [f64; 3]) -> ControlLaw {
        let mut k = SMatrix::<f64, 3, 10>::zeros();
        k[(0, 5)] = 100.0; // Fx = -100 x1_dot
        k[(1, 6)] = 1000.0; // Fz = -1000 z1_dot
        k[(2, 7)] = 10.0; // My = -10 theta1_dot
        ControlLaw::new(k, limits)
    }

    fn state(x1d: f64, z1d: f64, t1d: f64) -> Vec10 {
        let mut x = Vec10::zeros();
        x[5] = x1d;
        x[6] = z1d;
        x[7] = t1d;
        x
    }

    #[test]
    fn before_the_first_event_it_is_the_clipped_law_bit_for_bit() {
        let l = law([5.0, 50.0, 0.5]);
        let s = Vector3::new(0.01, -0.02, 0.003);
        let x = state(0.1, -0.1, 0.01);
        assert_eq!(Branches::default().evaluate(&l, &x, &s), l.evaluate(&x, &s));
    }

    #[test]
    fn frozen_branches_hold_until_the_next_update() {
        let l = law([5.0, 50.0, 0.5]);
        let s = Vector3::zeros();
        let mut b = Branches::default();
        // Fx = -10 (beyond -5), Fz = 20 (free), My = 1 (beyond 0.5)
        b.update(&l, true, &state(0.1, -0.02, -0.1), &s);
        assert_eq!(
            b.0,
            Some([Branch::Lower, Branch::Free, Branch::Upper]),
            "branches from the inputs"
        );
        // The inputs move back inside / beyond: the outputs keep the frozen pieces.
        let x = state(0.01, -0.1, 0.0);
        let (u, sat) = b.evaluate(&l, &x, &s);
        assert_eq!(u, [-5.0, 100.0, 0.5]);
        assert_eq!(sat, [true, false, true]);
        let mut z = [0.0; 3];
        Branches::indicators(&l, true, &x, &s, &mut z);
        assert_eq!(z, [5.0 - 1.0, 50.0 - 100.0, 0.5]);
        b.update(&l, true, &x, &s);
        assert_eq!(b.evaluate(&l, &x, &s), l.evaluate(&x, &s));
        b.update(&l, false, &state(1.0, 1.0, 1.0), &s);
        assert_eq!(b.0, Some([Branch::Free; 3]));
    }

    #[test]
    fn save_load_round_trips_and_refuses_garbage() {
        let mut bytes = Vec::new();
        Branches::default().save(&mut bytes);
        assert!(bytes.is_empty());
        let b = Branches(Some([Branch::Upper, Branch::Free, Branch::Lower]));
        b.save(&mut bytes);
        assert_eq!(Branches::load(&bytes), Ok(b));
        assert!(Branches::load(&[0, 3, 0]).unwrap_err().contains("code 3"));
        assert!(Branches::load(&[0]).unwrap_err().contains("1 bytes"));
    }
}
