//! `PowerBondVehicle`: a test-only vehicle FMU of power-bond kind, written for the tests of the
//! plant's `seat_input = velocity` mode (issue 14). Not shipped (listed as `test` in
//! modelDescription/fmus.txt); scripts/build_fmus.sh packages it into build/test-fmus/ with its
//! package entry, like every FMU crate.
//!
//! A chassis mass on a suspension spring-damper to a wheel mass on a tyre spring to the road,
//! with the port of a force/velocity (power-bond) vehicle: input `force`, outputs `velocity`
//! and `acceleration` of the chassis, and no position output. Every vertical quantity is
//! positive DOWN, the convention of the force input of the OSP quarter-truck chassis that
//! issue 14 coupled to (force positive down; velocity and acceleration on the same axis, so
//! force times velocity is the power into the chassis). Perturbations from the static
//! equilibrium without the occupant (no gravity term): the occupant's weight enters through
//! `force` (the plant's `seat_load_on_vehicle_z_down` with `seat_load_includes_static`).
//!
//! Exact zero-order-hold stepping (matrix exponential of [[A, B], [0, 0]] h, cached for the
//! last step size); Co-Simulation only.

use nalgebra::{SMatrix, SVector};
use seatvib_fmi::{DefaultExperiment, Model, ModelInfo, TableBuilder, Variable as Var};

/// States x = [z_c, z_w, v_c, v_w]: chassis and wheel displacement and velocity (down +).
type State = SVector<f64, 4>;
/// Inputs u = [force, road displacement] (down +).
type Input = SVector<f64, 2>;
type Mat4 = SMatrix<f64, 4, 4>;
type Mat4x2 = SMatrix<f64, 4, 2>;

/// The parameters: (name, default, unit, description).
const PARAMETERS: [(&str, f64, &str, &str); 6] = [
    ("chassis_mass", 300.0, "kg", "Chassis (sprung) mass"),
    ("wheel_mass", 40.0, "kg", "Wheel (unsprung) mass"),
    (
        "suspension_stiffness",
        20_000.0,
        "N/m",
        "Suspension spring between chassis and wheel",
    ),
    (
        "suspension_damping",
        1_500.0,
        "N.s/m",
        "Suspension damper between chassis and wheel",
    ),
    (
        "tyre_stiffness",
        200_000.0,
        "N/m",
        "Tyre spring between wheel and road (point contact, no tyre damping)",
    ),
    (
        "initial_chassis_velocity",
        0.0,
        "m/s",
        "Chassis velocity at the start (positive down); displacements start at 0",
    ),
];

/// Value references of the vehicle's variables.
#[derive(Clone, Debug)]
pub struct Vars {
    params: usize,
    force: usize,
    road: usize,
    velocity: usize,
    acceleration: usize,
}

/// The validated parameters.
#[derive(Clone, Copy, Debug)]
struct Params {
    chassis_mass: f64,
    wheel_mass: f64,
    suspension_stiffness: f64,
    suspension_damping: f64,
    tyre_stiffness: f64,
    initial_chassis_velocity: f64,
}

impl Params {
    fn from_values(v: &[f64]) -> Result<Params, String> {
        for (i, &(name, _, _, _)) in PARAMETERS.iter().enumerate() {
            let value = v[i];
            if !value.is_finite() {
                return Err(format!("{name} = {value} must be finite"));
            }
            let positive = i != 3 && i != 5;
            if positive && value <= 0.0 {
                return Err(format!("{name} = {value} must be > 0"));
            }
            if i == 3 && value < 0.0 {
                return Err(format!("{name} = {value} must be >= 0"));
            }
        }
        Ok(Params {
            chassis_mass: v[0],
            wheel_mass: v[1],
            suspension_stiffness: v[2],
            suspension_damping: v[3],
            tyre_stiffness: v[4],
            initial_chassis_velocity: v[5],
        })
    }

    /// x' = a x + b u.
    fn system(&self) -> (Mat4, Mat4x2) {
        let (mc, mw) = (self.chassis_mass, self.wheel_mass);
        let (ks, cs, kt) = (
            self.suspension_stiffness,
            self.suspension_damping,
            self.tyre_stiffness,
        );
        #[rustfmt::skip]
        let a = Mat4::new(
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            -ks / mc, ks / mc, -cs / mc, cs / mc,
            ks / mw, -(ks + kt) / mw, cs / mw, -cs / mw,
        );
        #[rustfmt::skip]
        let b = Mat4x2::new(
            0.0, 0.0,
            0.0, 0.0,
            1.0 / mc, 0.0,
            0.0, kt / mw,
        );
        (a, b)
    }
}

/// The test vehicle behind the FMU.
#[derive(Clone, Debug)]
pub struct PowerBondVehicle {
    a: Mat4,
    b: Mat4x2,
    x: State,
    /// The last discretisation (h, Ad, Bd).
    zoh: (f64, Mat4, Mat4x2),
}

impl PowerBondVehicle {
    fn input(vars: &Vars, values: &[f64]) -> Input {
        Input::new(values[vars.force], values[vars.road])
    }

    fn write_outputs(&self, vars: &Vars, values: &mut [f64]) {
        let u = Self::input(vars, values);
        let xd = self.a * self.x + self.b * u;
        values[vars.velocity] = self.x[2];
        values[vars.acceleration] = xd[2];
    }

    /// Ad, Bd of step h from the exponential of the augmented 6x6 matrix.
    fn discretise(&mut self, h: f64) {
        if self.zoh.0 == h {
            return;
        }
        let mut m = SMatrix::<f64, 6, 6>::zeros();
        m.fixed_view_mut::<4, 4>(0, 0).copy_from(&(self.a * h));
        m.fixed_view_mut::<4, 2>(0, 4).copy_from(&(self.b * h));
        let e = m.exp();
        self.zoh = (
            h,
            e.fixed_view::<4, 4>(0, 0).into_owned(),
            e.fixed_view::<4, 2>(0, 4).into_owned(),
        );
    }
}

impl Model for PowerBondVehicle {
    type Vars = Vars;

    const INFO: ModelInfo = seatvib_fmu_shared::model_info(
        "PowerBondVehicle",
        "Test vehicle of power-bond kind (not shipped): chassis on a suspension \
                      to a wheel on a tyre to the road; input force, outputs velocity and \
                      acceleration of the chassis, all positive down. Linear, exact stepping.",
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
        },
        &[],
    );

    fn declare(t: &mut TableBuilder) -> Vars {
        let params = t.add_all(
            PARAMETERS
                .iter()
                .map(|&(name, start, unit, what)| Var::parameter(name, start, Some(unit), what)),
        );
        let force = t.add(Var::input(
            "force",
            0.0,
            Some("N"),
            "Force on the chassis, positive DOWN (wire the plant's seat_load_on_vehicle_z_down)",
        ));
        let road = t.add(
            Var::input(
                "road_displacement",
                0.0,
                Some("m"),
                "Road displacement under the tyre, positive DOWN, held over each step",
            )
            .with_display_unit("mm"),
        );
        let velocity = t.add(Var::output(
            "velocity",
            Some("m/s"),
            "Chassis velocity, positive DOWN (a state: no direct feedthrough); the plant's \
             seat_vz = -velocity",
        ));
        let acceleration = t.add(
            Var::output(
                "acceleration",
                Some("m/s2"),
                "Chassis acceleration, positive DOWN (without g; feeds through from force)",
            )
            .with_dependencies(&[force]),
        );
        Vars {
            params,
            force,
            road,
            velocity,
            acceleration,
        }
    }

    fn initialize(vars: &Vars, values: &mut [f64]) -> Result<Self, String> {
        let p = Params::from_values(&values[vars.params..vars.params + PARAMETERS.len()])?;
        let (a, b) = p.system();
        let vehicle = PowerBondVehicle {
            a,
            b,
            x: State::new(0.0, 0.0, p.initial_chassis_velocity, 0.0),
            zoh: (f64::NAN, Mat4::zeros(), Mat4x2::zeros()),
        };
        vehicle.write_outputs(vars, values);
        Ok(vehicle)
    }

    fn calculate_outputs(&mut self, vars: &Vars, values: &mut [f64], _t: f64) {
        self.write_outputs(vars, values);
    }

    fn do_step(&mut self, vars: &Vars, values: &mut [f64], _t: f64, h: f64) -> Result<(), String> {
        self.discretise(h);
        let u = Self::input(vars, values);
        let x = self.zoh.1 * self.x + self.zoh.2 * u;
        if !x.iter().all(|s| s.is_finite()) {
            return Err("the vehicle state is no longer finite".into());
        }
        self.x = x;
        self.write_outputs(vars, values);
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        seatvib_fmu_shared::state::save_f64s(out, self.x.iter());
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let numbers: [f64; 4] = seatvib_fmu_shared::state::load_f64s(bytes, "vehicle", "4 f64")?;
        self.x = State::from(numbers);
        Ok(())
    }
}

seatvib_fmi::export_fmu!(PowerBondVehicle);

/// The OSP-IS variable groups (rendered to `PowerBondVehicle_OspModelDescription.xml`).
pub mod osp;

/// The documentation page's model section.
pub fn documentation_html() -> String {
    "<h2>Test vehicle of power-bond kind (not shipped)</h2>\n<p>All vertical quantities \
     positive DOWN (the OSP quarter-truck chassis convention of issue 14), from the static \
     equilibrium without the occupant:</p>\n<pre>\n\
     m_c v_c' = force - k_s (z_c - z_w) - c_s (v_c - v_w)\n\
     m_w v_w' = k_s (z_c - z_w) + c_s (v_c - v_w) - k_t (z_w - road_displacement)\n</pre>\n\
     <p>Outputs: velocity = v_c, acceleration = v_c' (no position). Coupled to the \
     SeatedBody5DOF plant with seat_input = velocity: plant seat_vz = -velocity, vehicle \
     force = plant seat_load_on_vehicle_z_down (with seat_load_includes_static for the \
     occupant's weight).</p>\n"
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use seatvib_fmi::describe_with_vars;

    /// A constant force F: the static deflection F (1/k_s + 1/k_t); the outputs are the
    /// chassis velocity and acceleration.
    #[test]
    fn constant_force_gives_the_series_deflection() {
        let (description, vars) = describe_with_vars::<PowerBondVehicle>();
        let mut values = description.start_values();
        let mut vehicle = PowerBondVehicle::initialize(&vars, &mut values).expect("valid");
        values[vars.force] = 500.0;
        vehicle.calculate_outputs(&vars, &mut values, 0.0);
        assert_eq!(values[vars.acceleration], 500.0 / 300.0);
        for k in 0..40 {
            vehicle
                .do_step(&vars, &mut values, k as f64 * 0.5, 0.5)
                .expect("step");
        }
        let want = 500.0 * (1.0 / 2e4 + 1.0 / 2e5);
        assert!((vehicle.x[0] - want).abs() < 1e-9 * want);
        assert!(values[vars.velocity].abs() < 1e-9);
    }

    #[test]
    fn bad_parameters_are_refused_naming_them() {
        let (description, vars) = describe_with_vars::<PowerBondVehicle>();
        for (i, bad) in [(0, 0.0), (1, -1.0), (2, f64::NAN), (3, -1.0), (4, 0.0)] {
            let mut values = description.start_values();
            values[vars.params + i] = bad;
            let e = PowerBondVehicle::initialize(&vars, &mut values).expect_err("refused");
            assert!(e.contains(PARAMETERS[i].0), "{e}");
        }
    }
}
