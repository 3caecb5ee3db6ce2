//! The pitch-plane half car with the seat on the body, and its simulator.
//!
//! A rigid body (mass m, pitch inertia J about its centre of gravity G) on a front and a rear
//! axle, each an unsprung mass on a tyre spring (point contact, no tyre damping) under a
//! suspension spring and damper. The front axle is a distance `a` ahead of G, the rear axle `b`
//! behind it (wheelbase L = a + b). Positions from static equilibrium, docs/model.md section 1
//! signs: body heave `z` up, body pitch `theta` about +Y positive for a forward lean (nose
//! down), so a body point a distance d ahead of G moves by `-d theta` vertically and a point a
//! height h above G by `+h theta` fore-and-aft (linearised).
//!
//! ```text
//! front suspension deflection  d_f = z - a theta - z_uf     F_f = -k_f d_f - c_f d_f'
//! rear suspension deflection   d_r = z + b theta - z_ur     F_r = -k_r d_r - c_r d_r'
//! m z''         = F_f + F_r + Fz
//! J theta''     = -a F_f + b F_r + h_seat Fx - x_seat Fz + My
//! m_uf z_uf''   = -F_f + k_tf (r_f - z_uf)
//! m_ur z_ur''   = -F_r + k_tr (r_r - z_ur)
//! ```
//!
//! The seat point O is fixed to the body at `x_seat` ahead of G and `h_seat` above it; the
//! occupant's loads (force of the body on the seat along +X and +Z, moment about +Y) act on
//! the body at O. Seat motion: `seat_x = h_seat theta`, `seat_z = z - x_seat theta`,
//! `seat_pitch = theta`, and their rates and accelerations. The body has no fore-and-aft
//! freedom (constant forward speed): seat_Fx acts through its moment `h_seat Fx` only.
//!
//! State `x = [z, theta, z_uf, z_ur, z', theta', z_uf', z_ur']`, input
//! `u = [r_f, r_r, Fx, Fz, My]`. The rear road is the front road delayed by L / speed.

use nalgebra::{Matrix4, SMatrix, SVector, Vector4};

use crate::discretise::{state_space_from_second_order, LinearSystem};
use crate::params::{inertia, non_negative, positive, ParamError, ParamKind, ParamSpec};

/// Refuses a seat-point offset from G that is not finite or beyond 10 m (fore-aft or
/// vertically): a geometry far outside any vehicle makes the exact discretisation overflow.
fn seat_offset(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() && value.abs() <= 10.0 {
        Ok(value)
    } else {
        Err(ParamError::new(
            name,
            value,
            "must be finite and within 10 m of the body's centre of gravity",
        ))
    }
}
use crate::road::{Road, RoadParams};
use crate::seat::{SeatLoads, SeatMotion};

/// Number of half-car states.
pub const HALF_CAR_STATES: usize = 8;
/// Number of half-car inputs (front and rear road height, seat loads Fx, Fz, My).
pub const HALF_CAR_INPUTS: usize = 5;
/// Number of half-car parameters (the length of [`HALF_CAR_PARAMETERS`]).
pub const N_HALF_CAR_PARAMS: usize = 14;

/// The half-car state matrix type (8 x 8).
pub type HalfCarA = SMatrix<f64, HALF_CAR_STATES, HALF_CAR_STATES>;
/// The half-car input matrix type (8 x 5).
pub type HalfCarB = SMatrix<f64, HALF_CAR_STATES, HALF_CAR_INPUTS>;
/// The half-car state vector type.
pub type HalfCarState = SVector<f64, HALF_CAR_STATES>;
/// The half-car input vector type.
pub type HalfCarInput = SVector<f64, HALF_CAR_INPUTS>;

const TWO_B6: &str =
    "derived: both wheels of an axle lumped, 2 x the docs/controller.md B6 quarter car";

/// The half-car parameters, in the order of [`HalfCarParams::from_values`].
pub const HALF_CAR_PARAMETERS: [ParamSpec; N_HALF_CAR_PARAMS] = [
    ParamSpec {
        name: "body_mass",
        default: 1200.0,
        unit: Some("kg"),
        kind: ParamKind::Real,
        description: "Sprung body mass",
        source: "derived: 4 x the docs/controller.md B6 sprung mass (300 kg)",
    },
    ParamSpec {
        name: "body_pitch_inertia",
        default: 2160.0,
        unit: Some("kg.m2"),
        kind: ParamKind::Real,
        description: "Body pitch inertia about the centre of gravity G",
        source: "derived: dynamic index J / (m a b) = 1 (assumed; passenger cars 0.8-1.2)",
    },
    ParamSpec {
        name: "front_axle_to_cg",
        default: 1.2,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Distance a from the front axle back to G",
        source: "assumed: mid-size car, wheelbase 2.7 m, 56 % of the weight on the front axle",
    },
    ParamSpec {
        name: "rear_axle_to_cg",
        default: 1.5,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Distance b from G back to the rear axle",
        source: "assumed: mid-size car, wheelbase 2.7 m",
    },
    ParamSpec {
        name: "front_unsprung_mass",
        default: 80.0,
        unit: Some("kg"),
        kind: ParamKind::Real,
        description: "Front axle unsprung mass (both wheels)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "rear_unsprung_mass",
        default: 80.0,
        unit: Some("kg"),
        kind: ParamKind::Real,
        description: "Rear axle unsprung mass (both wheels)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "front_suspension_stiffness",
        default: 40_000.0,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Front suspension spring (both wheels)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "front_suspension_damping",
        default: 3_000.0,
        unit: Some("N.s/m"),
        kind: ParamKind::Real,
        description: "Front suspension damper (both wheels)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "rear_suspension_stiffness",
        default: 40_000.0,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Rear suspension spring (both wheels)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "rear_suspension_damping",
        default: 3_000.0,
        unit: Some("N.s/m"),
        kind: ParamKind::Real,
        description: "Rear suspension damper (both wheels)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "front_tyre_stiffness",
        default: 400_000.0,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Front tyre vertical stiffness (both wheels, no tyre damping)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "rear_tyre_stiffness",
        default: 400_000.0,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Rear tyre vertical stiffness (both wheels, no tyre damping)",
        source: TWO_B6,
    },
    ParamSpec {
        name: "seat_ahead_of_cg",
        default: 0.2,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Seat point O: distance ahead of G (negative: behind)",
        source: "assumed: driver seat 1.0 m behind the front axle",
    },
    ParamSpec {
        name: "seat_above_cg",
        default: 0.3,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Seat point O: height above G (negative: below)",
        source: "assumed",
    },
];

/// The half-car parameters, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfCarParams {
    /// Body mass m, kg.
    pub body_mass: f64,
    /// Body pitch inertia J about G, kg m2.
    pub body_pitch_inertia: f64,
    /// Front axle to G, a, m.
    pub front_axle_to_cg: f64,
    /// G to rear axle, b, m.
    pub rear_axle_to_cg: f64,
    /// Front unsprung mass, kg.
    pub front_unsprung_mass: f64,
    /// Rear unsprung mass, kg.
    pub rear_unsprung_mass: f64,
    /// Front suspension stiffness k_f, N/m.
    pub front_suspension_stiffness: f64,
    /// Front suspension damping c_f, N s/m.
    pub front_suspension_damping: f64,
    /// Rear suspension stiffness k_r, N/m.
    pub rear_suspension_stiffness: f64,
    /// Rear suspension damping c_r, N s/m.
    pub rear_suspension_damping: f64,
    /// Front tyre stiffness k_tf, N/m.
    pub front_tyre_stiffness: f64,
    /// Rear tyre stiffness k_tr, N/m.
    pub rear_tyre_stiffness: f64,
    /// Seat point ahead of G, x_seat, m.
    pub seat_ahead_of_cg: f64,
    /// Seat point above G, h_seat, m.
    pub seat_above_cg: f64,
}

impl HalfCarParams {
    /// The defaults of [`HALF_CAR_PARAMETERS`].
    pub const DEFAULT: HalfCarParams = HalfCarParams {
        body_mass: 1200.0,
        body_pitch_inertia: 2160.0,
        front_axle_to_cg: 1.2,
        rear_axle_to_cg: 1.5,
        front_unsprung_mass: 80.0,
        rear_unsprung_mass: 80.0,
        front_suspension_stiffness: 40_000.0,
        front_suspension_damping: 3_000.0,
        rear_suspension_stiffness: 40_000.0,
        rear_suspension_damping: 3_000.0,
        front_tyre_stiffness: 400_000.0,
        rear_tyre_stiffness: 400_000.0,
        seat_ahead_of_cg: 0.2,
        seat_above_cg: 0.3,
    };

    /// Reads and validates the values in the order of [`HALF_CAR_PARAMETERS`]: masses,
    /// inertia, axle distances and stiffnesses finite and > 0, dampings finite and >= 0, seat
    /// offsets finite.
    pub fn from_values(v: &[f64; N_HALF_CAR_PARAMS]) -> Result<Self, ParamError> {
        Ok(HalfCarParams {
            body_mass: inertia("body_mass", v[0])?,
            body_pitch_inertia: inertia("body_pitch_inertia", v[1])?,
            front_axle_to_cg: positive("front_axle_to_cg", v[2])?,
            rear_axle_to_cg: positive("rear_axle_to_cg", v[3])?,
            front_unsprung_mass: inertia("front_unsprung_mass", v[4])?,
            rear_unsprung_mass: inertia("rear_unsprung_mass", v[5])?,
            front_suspension_stiffness: positive("front_suspension_stiffness", v[6])?,
            front_suspension_damping: non_negative("front_suspension_damping", v[7])?,
            rear_suspension_stiffness: positive("rear_suspension_stiffness", v[8])?,
            rear_suspension_damping: non_negative("rear_suspension_damping", v[9])?,
            front_tyre_stiffness: positive("front_tyre_stiffness", v[10])?,
            rear_tyre_stiffness: positive("rear_tyre_stiffness", v[11])?,
            seat_ahead_of_cg: seat_offset("seat_ahead_of_cg", v[12])?,
            seat_above_cg: seat_offset("seat_above_cg", v[13])?,
        })
    }

    /// The values in the order of [`HALF_CAR_PARAMETERS`].
    pub fn to_values(&self) -> [f64; N_HALF_CAR_PARAMS] {
        [
            self.body_mass,
            self.body_pitch_inertia,
            self.front_axle_to_cg,
            self.rear_axle_to_cg,
            self.front_unsprung_mass,
            self.rear_unsprung_mass,
            self.front_suspension_stiffness,
            self.front_suspension_damping,
            self.rear_suspension_stiffness,
            self.rear_suspension_damping,
            self.front_tyre_stiffness,
            self.rear_tyre_stiffness,
            self.seat_ahead_of_cg,
            self.seat_above_cg,
        ]
    }

    /// Checks the parameters as [`HalfCarParams::from_values`] does.
    pub fn validate(&self) -> Result<(), ParamError> {
        Self::from_values(&self.to_values()).map(|_| ())
    }

    /// The wheelbase a + b, m.
    pub fn wheelbase(&self) -> f64 {
        self.front_axle_to_cg + self.rear_axle_to_cg
    }

    /// The state space (A, B) for `x = [z, theta, z_uf, z_ur, z', theta', z_uf', z_ur']` and
    /// `u = [r_f, r_r, Fx, Fz, My]`, assembled from mass, damping and stiffness matrices.
    pub fn state_space(&self) -> (HalfCarA, HalfCarB) {
        let (a, b) = (self.front_axle_to_cg, self.rear_axle_to_cg);
        // Deflection vectors over q = [z, theta, z_uf, z_ur].
        let front = Vector4::new(1.0, -a, -1.0, 0.0);
        let rear = Vector4::new(1.0, b, 0.0, -1.0);
        let front_tyre = Vector4::new(0.0, 0.0, 1.0, 0.0);
        let rear_tyre = Vector4::new(0.0, 0.0, 0.0, 1.0);
        let outer = |g: &Vector4<f64>| g * g.transpose();
        let mass = Matrix4::from_diagonal(&Vector4::new(
            self.body_mass,
            self.body_pitch_inertia,
            self.front_unsprung_mass,
            self.rear_unsprung_mass,
        ));
        let stiffness = outer(&front) * self.front_suspension_stiffness
            + outer(&rear) * self.rear_suspension_stiffness
            + outer(&front_tyre) * self.front_tyre_stiffness
            + outer(&rear_tyre) * self.rear_tyre_stiffness;
        let damping = outer(&front) * self.front_suspension_damping
            + outer(&rear) * self.rear_suspension_damping;
        // Generalised forces (virtual work): road through the tyres; Fx at height h_seat
        // (moment h_seat Fx), Fz at x_seat ahead (heave, moment -x_seat Fz), My.
        let (x_seat, h_seat) = (self.seat_ahead_of_cg, self.seat_above_cg);
        let mut input = SMatrix::<f64, 4, HALF_CAR_INPUTS>::zeros();
        input[(2, 0)] = self.front_tyre_stiffness;
        input[(3, 1)] = self.rear_tyre_stiffness;
        input[(1, 2)] = h_seat;
        input[(0, 3)] = 1.0;
        input[(1, 3)] = -x_seat;
        input[(1, 4)] = 1.0;
        state_space_from_second_order::<4, 8, 5>(&mass, &damping, &stiffness, &input)
            .expect("positive masses give a regular mass matrix")
    }

    /// Seat motion from a state and its derivative (the linearised kinematics of the seat
    /// point on the body).
    pub fn seat_motion(&self, x: &HalfCarState, xd: &HalfCarState) -> SeatMotion {
        let (x_seat, h_seat) = (self.seat_ahead_of_cg, self.seat_above_cg);
        let point = |z: f64, theta: f64| (h_seat * theta, z - x_seat * theta, theta);
        let (px, pz, pitch) = point(x[0], x[1]);
        let (vx, vz, pitch_rate) = point(x[4], x[5]);
        let (ax, az, pitch_acc) = point(xd[4], xd[5]);
        SeatMotion {
            x: px,
            z: pz,
            pitch,
            vx,
            vz,
            pitch_rate,
            ax,
            az,
            pitch_acc,
        }
    }
}

/// The half car on its road: state and exact stepping. The time is the caller's (the FMU's one
/// clock), as for [`crate::QuarterCarSimulator`].
///
/// The rear wheel sees the front wheel's road `wheelbase / speed` later; in external mode both
/// heights are inputs. Hold order as for the quarter car: generated road heights with a
/// first-order hold, loads and external heights with a zero-order hold. No allocation after
/// construction.
#[derive(Clone, Debug)]
pub struct HalfCarSimulator {
    params: HalfCarParams,
    road: Road,
    system: LinearSystem<HALF_CAR_STATES, HALF_CAR_INPUTS, 18>,
    x: HalfCarState,
    rear_delay: f64,
    /// The time of the cached generated road heights `road_cached` (the end of the last step).
    road_time: f64,
    /// The generated [front, rear] road heights at `road_time`.
    road_cached: [f64; 2],
}

impl HalfCarSimulator {
    /// The half car at rest in static equilibrium (x = 0) at time 0. Outside external mode the
    /// speed must be > 0 (the rear wheel's delay is wheelbase / speed).
    pub fn new(params: &HalfCarParams, road: &RoadParams) -> Result<Self, ParamError> {
        params.validate()?;
        let road = Road::new(road)?;
        let speed = road.params().speed;
        if !road.is_external() && speed <= 0.0 {
            return Err(ParamError::new(
                "speed",
                speed,
                "must be > 0 for the half car outside external mode (the rear wheel sees the \
                 road wheelbase / speed after the front wheel)",
            ));
        }
        let rear_delay = if speed > 0.0 {
            params.wheelbase() / speed
        } else {
            0.0
        };
        let (a, b) = params.state_space();
        let mut sim = HalfCarSimulator {
            params: *params,
            road,
            system: LinearSystem::new(a, b),
            x: HalfCarState::zeros(),
            rear_delay,
            road_time: 0.0,
            road_cached: [0.0; 2],
        };
        sim.road_cached = sim.generated_road(0.0);
        Ok(sim)
    }

    /// The parameters.
    pub fn params(&self) -> &HalfCarParams {
        &self.params
    }

    /// The road.
    pub fn road(&self) -> &Road {
        &self.road
    }

    /// The linear system (A, B and the discretisation cache).
    pub fn system(&self) -> &LinearSystem<HALF_CAR_STATES, HALF_CAR_INPUTS, 18> {
        &self.system
    }

    /// The delay of the rear wheel's road behind the front wheel's, s (wheelbase / speed; 0 if
    /// the speed is not positive, external mode only).
    pub fn rear_delay(&self) -> f64 {
        self.rear_delay
    }

    /// The state `[z, theta, z_uf, z_ur, z', theta', z_uf', z_ur']`.
    pub fn state(&self) -> &HalfCarState {
        &self.x
    }

    /// Replaces the state (restoring a saved FMU state, or Model Exchange's
    /// `fmi2SetContinuousStates`).
    pub fn set_state(&mut self, x: HalfCarState) {
        self.x = x;
    }

    fn generated_road(&self, t: f64) -> [f64; 2] {
        [self.road.height(t), self.road.height(t - self.rear_delay)]
    }

    /// The [front, rear] road heights at `t`: generated, or `external` in external mode.
    pub fn road_heights(&self, t: f64, external: [f64; 2]) -> [f64; 2] {
        if self.road.is_external() {
            external
        } else if t == self.road_time {
            self.road_cached
        } else {
            self.generated_road(t)
        }
    }

    fn input(road: [f64; 2], loads: &SeatLoads) -> HalfCarInput {
        HalfCarInput::from_column_slice(&[road[0], road[1], loads.fx, loads.fz, loads.my])
    }

    /// Advances from `t` by `h` (> 0, finite) with `loads` and the external road heights held.
    pub fn step(&mut self, t: f64, h: f64, loads: &SeatLoads, external: [f64; 2]) {
        let end = t + h;
        let generated_end = self.generated_road(end);
        let road_end = if self.road.is_external() {
            external
        } else {
            generated_end
        };
        let u0 = Self::input(self.road_heights(t, external), loads);
        let u1 = Self::input(road_end, loads);
        self.x = self.system.step(&self.x, &u0, &u1, h);
        self.road_time = end;
        self.road_cached = generated_end;
    }

    /// The state derivative at `t` for the given loads and external road heights.
    pub fn derivative(&self, t: f64, loads: &SeatLoads, external: [f64; 2]) -> HalfCarState {
        self.system
            .derivative(&self.x, &Self::input(self.road_heights(t, external), loads))
    }

    /// The seat motion at `t` (accelerations with the current loads).
    pub fn seat_motion(&self, t: f64, loads: &SeatLoads, external: [f64; 2]) -> SeatMotion {
        self.params
            .seat_motion(&self.x, &self.derivative(t, loads, external))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::RoadMode;

    fn road(mode: RoadMode) -> RoadParams {
        RoadParams {
            mode,
            ..RoadParams::defaults()
        }
    }

    #[test]
    fn matrices_of_the_defaults_match_hand_derived_values() {
        let (a, b) = HalfCarParams::DEFAULT.state_space();
        // m 1200, J 2160, a 1.2, b 1.5, k_f = k_r = 4e4, c_f = c_r = 3000, m_u 80, k_t 4e5,
        // seat 0.2 ahead, 0.3 above.
        let (m, j, fa, rb) = (1200.0, 2160.0, 1.2, 1.5);
        let (k, c, mu, kt) = (4e4, 3000.0, 80.0, 4e5);
        #[rustfmt::skip]
        let expected_a = HalfCarA::from_row_slice(&[
            0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            // body heave
            -2.0 * k / m, (k * fa - k * rb) / m, k / m, k / m,
            -2.0 * c / m, (c * fa - c * rb) / m, c / m, c / m,
            // body pitch
            (fa * k - rb * k) / j, -(fa * fa * k + rb * rb * k) / j, -fa * k / j, rb * k / j,
            (fa * c - rb * c) / j, -(fa * fa * c + rb * rb * c) / j, -fa * c / j, rb * c / j,
            // front axle
            k / mu, -fa * k / mu, -(k + kt) / mu, 0.0, c / mu, -fa * c / mu, -c / mu, 0.0,
            // rear axle
            k / mu, rb * k / mu, 0.0, -(k + kt) / mu, c / mu, rb * c / mu, 0.0, -c / mu,
        ]);
        #[rustfmt::skip]
        let expected_b = HalfCarB::from_row_slice(&[
            0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 1.0 / m, 0.0,
            0.0, 0.0, 0.3 / j, -0.2 / j, 1.0 / j,
            kt / mu, 0.0, 0.0, 0.0, 0.0,
            0.0, kt / mu, 0.0, 0.0, 0.0,
        ]);
        assert!((a - expected_a).abs().max() < 1e-9, "{a}");
        assert!((b - expected_b).abs().max() < 1e-15, "{b}");
        // A few numbers written out: heave stiffness 66.67, pitch -68.33, front tyre 5000.
        assert!((a[(4, 0)] + 66.666_666_666_666_67).abs() < 1e-9);
        assert!((a[(5, 1)] + 68.333_333_333_333_33).abs() < 1e-9);
        assert!((b[(6, 0)] - 5000.0).abs() < 1e-9);
    }

    #[test]
    fn static_equilibrium_under_a_seat_load_matches_the_lever_rule() {
        let p = HalfCarParams::DEFAULT;
        let mut sim = HalfCarSimulator::new(&p, &road(RoadMode::External)).expect("valid");
        let loads = SeatLoads {
            fx: 0.0,
            fz: -600.0,
            my: 0.0,
        };
        for k in 0..60 {
            sim.step(k as f64, 1.0, &loads, [0.0, 0.0]);
        }
        // Axle reactions of an upward force F at x ahead of G: the front spring pair carries
        // F (b + x) / L, the rear F (a - x) / L (tension for F > 0).
        let (a, b, x, l) = (1.2, 1.5, 0.2, 2.7);
        let series = |k: f64, kt: f64| 1.0 / (1.0 / k + 1.0 / kt);
        let front_point = loads.fz * (b + x) / (l * series(4e4, 4e5));
        let rear_point = loads.fz * (a - x) / (l * series(4e4, 4e5));
        let theta = (rear_point - front_point) / l;
        let heave = front_point + a * theta;
        let seat = sim.seat_motion(60.0, &loads, [0.0, 0.0]);
        assert!((sim.state()[0] - heave).abs() < 1e-10, "{}", sim.state()[0]);
        assert!((sim.state()[1] - theta).abs() < 1e-10);
        assert!((seat.z - (heave - x * theta)).abs() < 1e-10);
        assert!((seat.x - 0.3 * theta).abs() < 1e-12);
        assert!(seat.az.abs() < 1e-9 && seat.vz.abs() < 1e-12);
        // A downward push ahead of G pitches the body forward (nose down).
        assert!(theta > 0.0 && seat.pitch > 0.0 && seat.x > 0.0);
    }

    #[test]
    fn seat_kinematics_signs_follow_spec_section_1() {
        // A pure forward pitch moment: the body leans forward, the seat above G moves forward
        // and the seat ahead of G moves down.
        let p = HalfCarParams::DEFAULT;
        let sim = HalfCarSimulator::new(&p, &road(RoadMode::External)).expect("valid");
        let loads = SeatLoads {
            my: 100.0,
            ..SeatLoads::default()
        };
        let eq = sim
            .system()
            .equilibrium(&HalfCarSimulator::input([0.0, 0.0], &loads))
            .expect("regular");
        let motion = p.seat_motion(&eq, &HalfCarState::zeros());
        assert!(motion.pitch > 0.0);
        assert!(motion.x > 0.0 && (motion.x - 0.3 * motion.pitch).abs() < 1e-15);
        assert!((motion.z - (eq[0] - 0.2 * eq[1])).abs() < 1e-15);
        // The front axle point (1.2 m ahead) is lower than the rear one.
        assert!(eq[0] - 1.2 * eq[1] < eq[0] + 1.5 * eq[1]);
        // Instantaneous accelerations: Fx above G pitches forward, Fz ahead of G nose-up.
        let d = |loads: SeatLoads| sim.seat_motion(0.0, &loads, [0.0, 0.0]);
        let forward = d(SeatLoads {
            fx: 10.0,
            ..SeatLoads::default()
        });
        assert!((forward.pitch_acc - 0.3 * 10.0 / 2160.0).abs() < 1e-15);
        assert!((forward.ax - 0.3 * forward.pitch_acc).abs() < 1e-15);
        let up = d(SeatLoads {
            fz: 10.0,
            ..SeatLoads::default()
        });
        assert!((up.pitch_acc + 0.2 * 10.0 / 2160.0).abs() < 1e-15);
        assert!((up.az - (10.0 / 1200.0 + 0.2 * 0.2 * 10.0 / 2160.0)).abs() < 1e-15);
        // Motion outputs do not feed through from the loads.
        assert_eq!((up.z, up.vz, up.x, up.pitch), (0.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn a_bump_reaches_the_rear_wheel_wheelbase_over_speed_later() {
        let params = RoadParams {
            mode: RoadMode::Bump,
            speed: 15.0,
            bump_height: 0.03,
            bump_length: 0.6,
            bump_position: 3.0,
            ..RoadParams::defaults()
        };
        let p = HalfCarParams::DEFAULT;
        let mut sim = HalfCarSimulator::new(&p, &params).expect("valid");
        let delay = 2.7 / 15.0;
        assert!((sim.rear_delay() - delay).abs() < 1e-15);
        let h = 1e-3;
        let (mut front_start, mut rear_start) = (None, None);
        let mut first_pitch_sign = 0.0;
        let mut front_wheel_moves = None;
        // Rear wheel travel before its bump (through the body only) and 20 ms into it.
        let (mut rear_wheel_before, mut rear_wheel_on_bump) = (0.0f64, 0.0);
        let mut t = 0.0;
        for _ in 0..1000 {
            sim.step(t, h, &SeatLoads::default(), [0.0, 0.0]);
            t += h;
            let [front, rear] = sim.road_heights(t, [0.0, 0.0]);
            assert!((rear - sim.road().height(t - delay)).abs() < 1e-15);
            if front > 0.0 && front_start.is_none() {
                front_start = Some(t);
            }
            if rear > 0.0 && rear_start.is_none() {
                rear_start = Some(t);
            }
            if sim.state()[2].abs() > 1e-9 && front_wheel_moves.is_none() {
                front_wheel_moves = Some(t);
                first_pitch_sign = sim.state()[1].signum();
            }
            if t < 0.2 + delay - h {
                rear_wheel_before = rear_wheel_before.max(sim.state()[3].abs());
            }
            if (t - (0.2 + delay + 0.02)).abs() < h / 2.0 {
                rear_wheel_on_bump = sim.state()[3];
            }
        }
        let (fs, rs) = (front_start.expect("front"), rear_start.expect("rear"));
        // The bump starts at 3 m: 0.2 s for the front wheel, 0.2 s + 0.18 s for the rear.
        assert!((fs - 0.2).abs() <= h + 1e-12, "{fs}");
        assert!((rs - (0.2 + delay)).abs() <= h + 1e-12, "{rs}");
        assert!(front_wheel_moves.expect("front wheel") <= 0.2 + 2.0 * h);
        println!("rear wheel: before its bump {rear_wheel_before:e} m, 20 ms on it {rear_wheel_on_bump:e} m");
        assert!(rear_wheel_on_bump > 20.0 * rear_wheel_before);
        // The front wheel on the bump lifts the nose: pitch backward (negative).
        assert_eq!(first_pitch_sign, -1.0);
    }

    #[test]
    fn rear_road_is_the_delayed_front_road_in_every_generated_mode() {
        for mode in [RoadMode::Iso8608, RoadMode::Sine, RoadMode::Bump] {
            let mut sim =
                HalfCarSimulator::new(&HalfCarParams::DEFAULT, &road(mode)).expect("valid");
            let delay = sim.rear_delay();
            let mut t = 0.0;
            for _ in 0..2000 {
                sim.step(t, 1e-3, &SeatLoads::default(), [0.0, 0.0]);
                t += 1e-3;
                let [_, rear] = sim.road_heights(t, [0.0, 0.0]);
                assert_eq!(rear, sim.road().height(t - delay));
                // Off the cached step end, the heights are evaluated at the given time.
                let [_, rear_mid] = sim.road_heights(t - 5e-4, [0.0, 0.0]);
                assert_eq!(rear_mid, sim.road().height(t - 5e-4 - delay));
            }
        }
    }

    #[test]
    fn external_mode_takes_both_road_heights_from_the_inputs() {
        let mut sim = HalfCarSimulator::new(
            &HalfCarParams::DEFAULT,
            &RoadParams {
                speed: 0.0,
                ..road(RoadMode::External)
            },
        )
        .expect("speed is not used in external mode");
        assert_eq!(sim.road_heights(0.0, [0.01, -0.02]), [0.01, -0.02]);
        for k in 0..20_000 {
            sim.step(k as f64 * 1e-3, 1e-3, &SeatLoads::default(), [0.01, 0.01]);
        }
        // Both wheels 10 mm up: the whole car 10 mm up, no pitch.
        assert!((sim.state()[0] - 0.01).abs() < 1e-9 && sim.state()[1].abs() < 1e-9);
    }

    #[test]
    fn first_order_hold_step_matches_fine_rk4() {
        let mut sim =
            HalfCarSimulator::new(&HalfCarParams::DEFAULT, &road(RoadMode::Sine)).expect("valid");
        let x0 = HalfCarState::from_column_slice(&[2e-3, -1e-3, 1e-3, -5e-4, 0.1, 0.05, -0.2, 0.3]);
        let (a, b) = (*sim.system().a(), *sim.system().b());
        let h = 4e-3;
        let u0 = HalfCarInput::from_column_slice(&[0.004, -0.003, 5.0, -40.0, 3.0]);
        let u1 = HalfCarInput::from_column_slice(&[-0.002, 0.001, 5.0, -40.0, 3.0]);
        let exact = sim.system.step(&x0, &u0, &u1, h);
        let x = crate::discretise::rk4(&a, &b, &x0, &u0, &u1, h, 8000);
        assert!((exact - x).norm() < 1e-10 * x.norm(), "{exact} vs {x}");
    }

    #[test]
    fn bad_parameters_are_refused_with_their_name() {
        let good = HalfCarParams::DEFAULT.to_values();
        for (index, value, name) in [
            (0, 0.0, "body_mass"),
            (1, -1.0, "body_pitch_inertia"),
            (2, 0.0, "front_axle_to_cg"),
            (3, f64::NAN, "rear_axle_to_cg"),
            (4, -80.0, "front_unsprung_mass"),
            (5, 0.0, "rear_unsprung_mass"),
            (6, 0.0, "front_suspension_stiffness"),
            (7, -1.0, "front_suspension_damping"),
            (10, 0.0, "front_tyre_stiffness"),
            (12, f64::INFINITY, "seat_ahead_of_cg"),
            // found by the fuzzer: f64::MAX made the discretisation's exponential hang
            (12, f64::MAX, "seat_ahead_of_cg"),
            (13, -11.0, "seat_above_cg"),
        ] {
            let mut v = good;
            v[index] = value;
            let e = HalfCarParams::from_values(&v).expect_err("refused");
            assert_eq!(e.parameter, name);
        }
        for mode in [RoadMode::Iso8608, RoadMode::Sine, RoadMode::Bump] {
            let e = HalfCarSimulator::new(
                &HalfCarParams::DEFAULT,
                &RoadParams {
                    speed: 0.0,
                    ..road(mode)
                },
            )
            .expect_err("refused");
            assert_eq!(e.parameter, "speed", "{mode:?}");
        }
    }

    #[test]
    fn parameter_table_matches_the_defaults() {
        let values = HalfCarParams::DEFAULT.to_values();
        for (spec, v) in HALF_CAR_PARAMETERS.iter().zip(values) {
            assert_eq!(spec.default, v, "{}", spec.name);
        }
        let p = HalfCarParams::DEFAULT;
        let index = p.body_pitch_inertia / (p.body_mass * p.front_axle_to_cg * p.rear_axle_to_cg);
        assert!((index - 1.0).abs() < 1e-12);
    }
}
