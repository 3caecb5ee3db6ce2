//! The quarter car with a suspended seat frame, and its simulator.
//!
//! Three masses on a vertical line, positions up positive from static equilibrium: the
//! unsprung mass `z_u` on the tyre spring (road contact, no tyre damping), the sprung mass
//! (cab floor) `z_s` on the suspension spring and damper, and the seat frame `z_f` on the seat
//! suspension spring and damper. The occupant's vertical load `seat_Fz` (the force of the body
//! on the seat along +Z) acts on the seat frame:
//!
//! ```text
//! m_u z_u'' = k_t (r - z_u) - k_s (z_u - z_s) - c_s (z_u' - z_s')
//! m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s') - k_f (z_s - z_f) - c_f (z_s' - z_f')
//! m_f z_f'' = k_f (z_s - z_f) + c_f (z_s' - z_f') + Fz
//! ```
//!
//! State `x = [z_u, z_s, z_f, z_u', z_s', z_f']`, input `u = [r, Fz]`. The seat point moves
//! with the seat frame: seat_z = z_f; a quarter car has no fore-and-aft or pitch freedom, so
//! seat_x = seat_pitch = 0 and the occupant's seat_Fx and seat_My do no work on it.

use nalgebra::{Matrix3, Matrix3x2, SMatrix, SVector};

use crate::discretise::{state_space_from_second_order, LinearSystem};
use crate::params::{inertia, non_negative, positive, ParamError, ParamKind, ParamSpec};
use crate::road::{Road, RoadParams};
use crate::seat::{SeatLoads, SeatMotion};

/// Number of quarter-car states.
pub const QUARTER_CAR_STATES: usize = 6;
/// Number of quarter-car inputs (road height, seat load Fz).
pub const QUARTER_CAR_INPUTS: usize = 2;
/// Number of quarter-car parameters (the length of [`QUARTER_CAR_PARAMETERS`]).
pub const N_QUARTER_CAR_PARAMS: usize = 8;

/// The quarter-car state matrix type (6 x 6).
pub type QuarterCarA = SMatrix<f64, QUARTER_CAR_STATES, QUARTER_CAR_STATES>;
/// The quarter-car input matrix type (6 x 2).
pub type QuarterCarB = SMatrix<f64, QUARTER_CAR_STATES, QUARTER_CAR_INPUTS>;
/// The quarter-car state vector type.
pub type QuarterCarState = SVector<f64, QUARTER_CAR_STATES>;

const B6: &str = "docs/controller.md section 6, B6 quarter car";

/// The quarter-car parameters, in the order of [`QuarterCarParams::from_values`].
pub const QUARTER_CAR_PARAMETERS: [ParamSpec; N_QUARTER_CAR_PARAMS] = [
    ParamSpec {
        name: "sprung_mass",
        default: 300.0,
        unit: Some("kg"),
        kind: ParamKind::Real,
        description: "Sprung mass (cab floor, a quarter of the vehicle body)",
        source: B6,
    },
    ParamSpec {
        name: "unsprung_mass",
        default: 40.0,
        unit: Some("kg"),
        kind: ParamKind::Real,
        description: "Unsprung mass (wheel, hub, brake, axle share)",
        source: B6,
    },
    ParamSpec {
        name: "suspension_stiffness",
        default: 20_000.0,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Suspension spring between unsprung and sprung mass",
        source: B6,
    },
    ParamSpec {
        name: "suspension_damping",
        default: 1_500.0,
        unit: Some("N.s/m"),
        kind: ParamKind::Real,
        description: "Suspension damper between unsprung and sprung mass",
        source: B6,
    },
    ParamSpec {
        name: "tyre_stiffness",
        default: 200_000.0,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Tyre vertical stiffness (point contact, no tyre damping)",
        source: B6,
    },
    ParamSpec {
        name: "seat_mass",
        default: 10.0,
        unit: Some("kg"),
        kind: ParamKind::Real,
        description: "Seat frame mass (cushion, pan, slide) above the seat suspension",
        source: "assumed",
    },
    ParamSpec {
        name: "seat_stiffness",
        default: 1.0e6,
        unit: Some("N/m"),
        kind: ParamKind::Real,
        description: "Seat suspension spring between sprung mass and seat frame (default: a \
                      stiff mount, seat = sprung mass as in B6; a passive suspension seat is \
                      about 8e3)",
        source: "assumed: stiff mount (seat mode near 50 Hz) reproducing B6's seat on the \
                 sprung mass",
    },
    ParamSpec {
        name: "seat_damping",
        default: 2_000.0,
        unit: Some("N.s/m"),
        kind: ParamKind::Real,
        description: "Seat suspension damper between sprung mass and seat frame (a passive \
                      suspension seat is about 400)",
        source: "assumed: damping ratio about 0.3 of the stiff seat mount",
    },
];

/// The quarter-car parameters, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuarterCarParams {
    /// Sprung mass m_s, kg.
    pub sprung_mass: f64,
    /// Unsprung mass m_u, kg.
    pub unsprung_mass: f64,
    /// Suspension stiffness k_s, N/m.
    pub suspension_stiffness: f64,
    /// Suspension damping c_s, N s/m.
    pub suspension_damping: f64,
    /// Tyre stiffness k_t, N/m.
    pub tyre_stiffness: f64,
    /// Seat frame mass m_f, kg.
    pub seat_mass: f64,
    /// Seat suspension stiffness k_f, N/m.
    pub seat_stiffness: f64,
    /// Seat suspension damping c_f, N s/m.
    pub seat_damping: f64,
}

impl QuarterCarParams {
    /// The defaults of [`QUARTER_CAR_PARAMETERS`].
    pub const DEFAULT: QuarterCarParams = QuarterCarParams {
        sprung_mass: 300.0,
        unsprung_mass: 40.0,
        suspension_stiffness: 20_000.0,
        suspension_damping: 1_500.0,
        tyre_stiffness: 200_000.0,
        seat_mass: 10.0,
        seat_stiffness: 1.0e6,
        seat_damping: 2_000.0,
    };

    /// Reads and validates the values in the order of [`QUARTER_CAR_PARAMETERS`]: masses and
    /// stiffnesses finite and > 0, dampings finite and >= 0.
    pub fn from_values(v: &[f64; N_QUARTER_CAR_PARAMS]) -> Result<Self, ParamError> {
        Ok(QuarterCarParams {
            sprung_mass: inertia("sprung_mass", v[0])?,
            unsprung_mass: inertia("unsprung_mass", v[1])?,
            suspension_stiffness: positive("suspension_stiffness", v[2])?,
            suspension_damping: non_negative("suspension_damping", v[3])?,
            tyre_stiffness: positive("tyre_stiffness", v[4])?,
            seat_mass: inertia("seat_mass", v[5])?,
            seat_stiffness: positive("seat_stiffness", v[6])?,
            seat_damping: non_negative("seat_damping", v[7])?,
        })
    }

    /// The values in the order of [`QUARTER_CAR_PARAMETERS`].
    pub fn to_values(&self) -> [f64; N_QUARTER_CAR_PARAMS] {
        [
            self.sprung_mass,
            self.unsprung_mass,
            self.suspension_stiffness,
            self.suspension_damping,
            self.tyre_stiffness,
            self.seat_mass,
            self.seat_stiffness,
            self.seat_damping,
        ]
    }

    /// Checks the parameters as [`QuarterCarParams::from_values`] does.
    pub fn validate(&self) -> Result<(), ParamError> {
        Self::from_values(&self.to_values()).map(|_| ())
    }

    /// The compliance (m/N) of the tyre, suspension and seat springs in series: the static
    /// seat deflection per newton of seat load.
    pub fn series_compliance(&self) -> f64 {
        1.0 / self.tyre_stiffness + 1.0 / self.suspension_stiffness + 1.0 / self.seat_stiffness
    }

    /// The state space (A, B) for `x = [z_u, z_s, z_f, z_u', z_s', z_f']`, `u = [r, Fz]`,
    /// assembled from the mass, damping and stiffness matrices of the three masses.
    pub fn state_space(&self) -> (QuarterCarA, QuarterCarB) {
        // Deflection vectors: suspension z_s - z_u, seat z_f - z_s, tyre z_u (- r).
        let suspension = nalgebra::Vector3::new(-1.0, 1.0, 0.0);
        let seat = nalgebra::Vector3::new(0.0, -1.0, 1.0);
        let tyre = nalgebra::Vector3::new(1.0, 0.0, 0.0);
        let mass = Matrix3::from_diagonal(&nalgebra::Vector3::new(
            self.unsprung_mass,
            self.sprung_mass,
            self.seat_mass,
        ));
        let stiffness = suspension * suspension.transpose() * self.suspension_stiffness
            + seat * seat.transpose() * self.seat_stiffness
            + tyre * tyre.transpose() * self.tyre_stiffness;
        let damping = suspension * suspension.transpose() * self.suspension_damping
            + seat * seat.transpose() * self.seat_damping;
        let input = Matrix3x2::new(self.tyre_stiffness, 0.0, 0.0, 0.0, 0.0, 1.0);
        state_space_from_second_order::<3, 6, 2>(&mass, &damping, &stiffness, &input)
            .expect("positive masses give a regular mass matrix")
    }
}

/// The quarter car on its road: state and exact stepping. The time is the caller's (the FMU's
/// one clock): [`QuarterCarSimulator::step`] steps from a given `t`, and the outputs and
/// derivatives are evaluated at a given `t`, so a Model Exchange master's `fmi2SetTime` and a
/// Co-Simulation master's communication points drive the same road.
///
/// Hold order over a step: the generated road (iso8608, sine, bump) is known at both ends of
/// the step and enters with a first-order hold (linear between them); the load and an external
/// road height are known at the start only and are held (zero-order hold). Both are exact for
/// the linear dynamics. No allocation after construction.
#[derive(Clone, Debug)]
pub struct QuarterCarSimulator {
    params: QuarterCarParams,
    road: Road,
    system: LinearSystem<QUARTER_CAR_STATES, QUARTER_CAR_INPUTS, 10>,
    x: QuarterCarState,
    /// The time of the cached generated road height `road_cached` (the end of the last step).
    road_time: f64,
    /// The generated road height at `road_time`.
    road_cached: f64,
}

impl QuarterCarSimulator {
    /// The quarter car at rest in static equilibrium (x = 0) on the road of `road` (the road
    /// starts at time 0).
    pub fn new(params: &QuarterCarParams, road: &RoadParams) -> Result<Self, ParamError> {
        params.validate()?;
        let road = Road::new(road)?;
        let (a, b) = params.state_space();
        let road_cached = road.height(0.0);
        Ok(QuarterCarSimulator {
            params: *params,
            road,
            system: LinearSystem::new(a, b),
            x: QuarterCarState::zeros(),
            road_time: 0.0,
            road_cached,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &QuarterCarParams {
        &self.params
    }

    /// The road.
    pub fn road(&self) -> &Road {
        &self.road
    }

    /// The linear system (A, B and the discretisation cache).
    pub fn system(&self) -> &LinearSystem<QUARTER_CAR_STATES, QUARTER_CAR_INPUTS, 10> {
        &self.system
    }

    /// The state `[z_u, z_s, z_f, z_u', z_s', z_f']`.
    pub fn state(&self) -> &QuarterCarState {
        &self.x
    }

    /// Replaces the state (restoring a saved FMU state, or Model Exchange's
    /// `fmi2SetContinuousStates`).
    pub fn set_state(&mut self, x: QuarterCarState) {
        self.x = x;
    }

    /// The generated road height at `t` (the cached value at the end of the last step).
    fn generated(&self, t: f64) -> f64 {
        if t == self.road_time {
            self.road_cached
        } else {
            self.road.height(t)
        }
    }

    /// The road height under the tyre at `t`: the generated one, or `external` in external
    /// mode.
    pub fn road_height(&self, t: f64, external: f64) -> f64 {
        if self.road.is_external() {
            external
        } else {
            self.generated(t)
        }
    }

    fn input(&self, road: f64, loads: &SeatLoads) -> SVector<f64, QUARTER_CAR_INPUTS> {
        SVector::<f64, QUARTER_CAR_INPUTS>::new(road, loads.fz)
    }

    /// Advances from `t` by `h` (> 0, finite) with `loads` and the external road height held.
    pub fn step(&mut self, t: f64, h: f64, loads: &SeatLoads, external_road: f64) {
        let end = t + h;
        let generated_end = self.road.height(end);
        let road_end = if self.road.is_external() {
            external_road
        } else {
            generated_end
        };
        let u0 = self.input(self.road_height(t, external_road), loads);
        let u1 = self.input(road_end, loads);
        self.x = self.system.step(&self.x, &u0, &u1, h);
        self.road_time = end;
        self.road_cached = generated_end;
    }

    /// The state derivative at `t` for the given load and external road height.
    pub fn derivative(&self, t: f64, loads: &SeatLoads, external_road: f64) -> QuarterCarState {
        self.system.derivative(
            &self.x,
            &self.input(self.road_height(t, external_road), loads),
        )
    }

    /// The seat motion at `t`: seat_z and its rate from the state, seat_az from the seat
    /// frame's equation with the current load; the fore-and-aft and pitch entries are 0.
    pub fn seat_motion(&self, t: f64, loads: &SeatLoads, external_road: f64) -> SeatMotion {
        let xd = self.derivative(t, loads, external_road);
        SeatMotion {
            z: self.x[2],
            vz: self.x[5],
            az: xd[5],
            ..SeatMotion::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::RoadMode;
    use nalgebra::Complex;
    use std::f64::consts::PI;

    fn road(mode: RoadMode) -> RoadParams {
        RoadParams {
            mode,
            ..RoadParams::defaults()
        }
    }

    #[test]
    fn matrices_of_the_defaults_match_hand_derived_values() {
        let (a, b) = QuarterCarParams::DEFAULT.state_space();
        // m_u = 40, m_s = 300, m_f = 10, k_s = 2e4, c_s = 1500, k_t = 2e5, k_f = 1e6,
        // c_f = 2000.
        #[rustfmt::skip]
        let expected_a = QuarterCarA::from_row_slice(&[
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            -(2e5 + 2e4) / 40.0, 2e4 / 40.0, 0.0, -1500.0 / 40.0, 1500.0 / 40.0, 0.0,
            2e4 / 300.0, -(2e4 + 1e6) / 300.0, 1e6 / 300.0,
            1500.0 / 300.0, -(1500.0 + 2000.0) / 300.0, 2000.0 / 300.0,
            0.0, 1e6 / 10.0, -1e6 / 10.0, 0.0, 2000.0 / 10.0, -2000.0 / 10.0,
        ]);
        #[rustfmt::skip]
        let expected_b = QuarterCarB::from_row_slice(&[
            0.0, 0.0,
            0.0, 0.0,
            0.0, 0.0,
            2e5 / 40.0, 0.0,
            0.0, 0.0,
            0.0, 1.0 / 10.0,
        ]);
        assert!((a - expected_a).abs().max() < 1e-9, "{a}");
        assert!((b - expected_b).abs().max() < 1e-12, "{b}");
    }

    #[test]
    fn static_deflection_under_a_constant_seat_load_is_load_over_series_stiffness() {
        let p = QuarterCarParams::DEFAULT;
        let mut sim = QuarterCarSimulator::new(&p, &road(RoadMode::External)).expect("valid");
        let loads = SeatLoads {
            fz: -750.0,
            ..SeatLoads::default()
        };
        // Equilibrium of the matrices.
        let eq = sim
            .system()
            .equilibrium(&SVector::<f64, 2>::new(0.0, loads.fz))
            .expect("regular");
        let seat = loads.fz * p.series_compliance();
        assert!((eq[2] - seat).abs() < 1e-12 * seat.abs());
        assert!((eq[0] - loads.fz / p.tyre_stiffness).abs() < 1e-12);
        assert!((eq[1] - loads.fz * (1.0 / 2e5 + 1.0 / 2e4)).abs() < 1e-12);
        // And the stepping converges there (large exact steps).
        for k in 0..50 {
            sim.step(k as f64, 1.0, &loads, 0.0);
        }
        let motion = sim.seat_motion(50.0, &loads, 0.0);
        assert!((motion.z - seat).abs() < 1e-9 * seat.abs(), "{}", motion.z);
        assert!(motion.vz.abs() < 1e-12 && motion.az.abs() < 1e-9);
        // Hand value: 750 N (1/2e5 + 1/2e4 + 1/1e6) = 42.0 mm down.
        assert!((seat + 0.04200).abs() < 1e-9);
    }

    /// Road-to-seat transmissibility by impedances, from the top down: seat frame on the seat
    /// suspension, sprung mass carrying it, unsprung mass on the tyre (independent of the
    /// state-space assembly).
    fn road_to_seat(p: &QuarterCarParams, f: f64) -> Complex<f64> {
        let w = 2.0 * PI * f;
        let j = Complex::new(0.0, 1.0);
        let seat_link = p.seat_stiffness + j * w * p.seat_damping;
        let frame_over_sprung = seat_link / (seat_link - w * w * p.seat_mass);
        let seat_dynamic_stiffness = seat_link * (1.0 - frame_over_sprung);
        let suspension = p.suspension_stiffness + j * w * p.suspension_damping;
        let sprung_over_unsprung =
            suspension / (suspension + seat_dynamic_stiffness - w * w * p.sprung_mass);
        let suspension_dynamic_stiffness = suspension * (1.0 - sprung_over_unsprung);
        let unsprung_over_road = p.tyre_stiffness
            / (p.tyre_stiffness + suspension_dynamic_stiffness - w * w * p.unsprung_mass);
        unsprung_over_road * sprung_over_unsprung * frame_over_sprung
    }

    #[test]
    fn frequency_response_road_to_seat_matches_the_analytic_transfer_function() {
        for p in [
            QuarterCarParams::DEFAULT,
            QuarterCarParams {
                seat_mass: 15.0,
                seat_stiffness: 8_000.0,
                seat_damping: 400.0,
                ..QuarterCarParams::DEFAULT
            },
        ] {
            for f in [0.5, 1.3, 3.0, 9.0, 20.0] {
                let amplitude = 0.01;
                let params = RoadParams {
                    mode: RoadMode::Sine,
                    sine_amplitude: amplitude,
                    sine_frequency: f,
                    ..RoadParams::defaults()
                };
                let mut sim = QuarterCarSimulator::new(&p, &params).expect("valid");
                let loads = SeatLoads::default();
                // About 5e-4 s steps, a whole number per period; settle for 12 s (the
                // slowest mode decays at about 2.4 /s), then project 20 periods onto sin and
                // cos.
                let per_period = (1.0 / (f * 5e-4)).round() as usize;
                let h = 1.0 / (f * per_period as f64);
                let settle = (12.0 / h) as usize;
                let (mut in_phase, mut quadrature) = (0.0, 0.0);
                let mut t = 0.0;
                for _ in 0..settle {
                    sim.step(t, h, &loads, 0.0);
                    t += h;
                }
                let n = 20 * per_period;
                for _ in 0..n {
                    sim.step(t, h, &loads, 0.0);
                    t += h;
                    let phase = 2.0 * PI * f * t;
                    let z = sim.seat_motion(t, &loads, 0.0).z;
                    in_phase += z * phase.sin();
                    quadrature += z * phase.cos();
                }
                let measured = Complex::new(in_phase, quadrature) * (2.0 / n as f64) / amplitude;
                let expected = road_to_seat(&p, f);
                let error = (measured - expected).norm() / expected.norm();
                println!(
                    "k_f {:.0}: f {f} Hz: |T| {:.5} (analytic {:.5}), error {:.2e}",
                    p.seat_stiffness,
                    measured.norm(),
                    expected.norm(),
                    error
                );
                assert!(error < 2e-3, "f = {f}: {measured} vs {expected}");
            }
        }
    }

    /// End to end (road generator, hold, dynamics): the seat acceleration rms on the class C
    /// road at 20 m/s against the spectral integral of |w^2 T(f)|^2 Gd(f / v) / v over the band.
    #[test]
    fn seat_acceleration_rms_on_the_iso_road_matches_the_spectral_integral() {
        let p = QuarterCarParams::DEFAULT;
        let road = RoadParams::defaults();
        let v = road.speed;
        let (f_lo, f_hi) = (road.n_min * v, road.n_max * v);
        let n = 100_000;
        let df = (f_hi - f_lo) / n as f64;
        let expected_variance: f64 = (0..n)
            .map(|i| {
                let f = f_lo + (i as f64 + 0.5) * df;
                let w2 = (2.0 * PI * f).powi(2);
                let temporal_psd = crate::road::iso8608_psd(road.class.gd_n0(), f / v) / v;
                (road_to_seat(&p, f) * w2).norm_sqr() * temporal_psd * df
            })
            .sum();
        let mut sim = QuarterCarSimulator::new(&p, &road).expect("valid");
        let h = 2e-3;
        let loads = SeatLoads::default();
        let (mut sum_sq, mut count) = (0.0, 0);
        let mut t = 0.0;
        for k in 0..100_000 {
            sim.step(t, h, &loads, 0.0);
            t += h;
            if k >= 1_000 {
                sum_sq += sim.seat_motion(t, &loads, 0.0).az.powi(2);
                count += 1;
            }
        }
        let (rms, expected) = ((sum_sq / count as f64).sqrt(), expected_variance.sqrt());
        println!("class C, 20 m/s: seat_az rms {rms:.4} m/s2, spectral {expected:.4} m/s2");
        assert!((rms / expected - 1.0).abs() < 0.03, "{rms} vs {expected}");
    }

    #[test]
    fn first_order_hold_step_matches_fine_rk4_with_the_road_ramp() {
        let mut sim = QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &road(RoadMode::Sine))
            .expect("valid");
        let x0 = QuarterCarState::from_column_slice(&[1e-3, -2e-3, 5e-4, 0.1, -0.05, 0.2]);
        let (a, b) = (*sim.system().a(), *sim.system().b());
        let h = 2e-3;
        let u0 = SVector::<f64, 2>::new(0.004, -30.0);
        let u1 = SVector::<f64, 2>::new(-0.002, -30.0);
        let exact = sim.system.step(&x0, &u0, &u1, h);
        let x = crate::discretise::rk4(&a, &b, &x0, &u0, &u1, h, 4000);
        assert!((exact - x).norm() < 1e-10 * x.norm(), "{exact} vs {x}");
    }

    #[test]
    fn seat_acceleration_feeds_through_from_the_load_only() {
        let sim = QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &road(RoadMode::External))
            .expect("valid");
        let load = |fz| SeatLoads {
            fz,
            ..SeatLoads::default()
        };
        let still = sim.seat_motion(0.0, &load(0.0), 0.03);
        assert_eq!(still.az, 0.0); // the road acts on the unsprung mass only
        let pushed = sim.seat_motion(0.0, &load(50.0), 0.03);
        assert!((pushed.az - 50.0 / 10.0).abs() < 1e-12);
        assert_eq!((pushed.z, pushed.vz), (0.0, 0.0));
        assert_eq!((pushed.x, pushed.pitch, pushed.ax), (0.0, 0.0, 0.0));
    }

    #[test]
    fn a_restored_state_continues_identically() {
        let mut a = QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &RoadParams::defaults())
            .expect("valid");
        let loads = SeatLoads {
            fz: 12.0,
            ..SeatLoads::default()
        };
        let mut t = 0.0;
        for _ in 0..700 {
            a.step(t, 1e-3, &loads, 0.0);
            t += 1e-3;
        }
        let mut b = QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &RoadParams::defaults())
            .expect("valid");
        b.set_state(*a.state());
        for _ in 0..300 {
            a.step(t, 1e-3, &loads, 0.0);
            b.step(t, 1e-3, &loads, 0.0);
            t += 1e-3;
        }
        assert_eq!(a.state(), b.state());
    }

    #[test]
    fn bad_parameters_are_refused_with_their_name() {
        let good = QuarterCarParams::DEFAULT.to_values();
        for (index, value, name) in [
            (0, 0.0, "sprung_mass"),
            (1, -40.0, "unsprung_mass"),
            (2, f64::NAN, "suspension_stiffness"),
            (3, -1.0, "suspension_damping"),
            (4, 0.0, "tyre_stiffness"),
            (5, 0.0, "seat_mass"),
            (6, f64::INFINITY, "seat_stiffness"),
            (7, -2.0, "seat_damping"),
        ] {
            let mut v = good;
            v[index] = value;
            let e = QuarterCarParams::from_values(&v).expect_err("refused");
            assert_eq!(e.parameter, name);
            assert!(
                e.to_string().starts_with(&format!("parameter {name} = ")),
                "{e}"
            );
        }
        let bad_speed = RoadParams {
            speed: -1.0,
            ..RoadParams::defaults()
        };
        let e =
            QuarterCarSimulator::new(&QuarterCarParams::DEFAULT, &bad_speed).expect_err("refused");
        assert_eq!(e.parameter, "speed");
        // Zero damping is allowed.
        let undamped = QuarterCarParams {
            suspension_damping: 0.0,
            seat_damping: 0.0,
            ..QuarterCarParams::DEFAULT
        };
        assert!(QuarterCarSimulator::new(&undamped, &RoadParams::defaults()).is_ok());
    }

    #[test]
    fn parameter_table_matches_the_defaults() {
        let values = QuarterCarParams::DEFAULT.to_values();
        for (spec, v) in QUARTER_CAR_PARAMETERS.iter().zip(values) {
            assert_eq!(spec.default, v, "{}", spec.name);
        }
    }
}
