//! The `HalfCarSeat` vehicle FMU: a pitch-plane half car with the seat on the body and a
//! built-in road, as an FMI 2.0 Co-Simulation and Model Exchange FMU meeting seatvib's seat
//! port.
//!
//! This crate is only the variable table and a thin [`Model`] implementation over
//! [`seatvib_vehicle::HalfCarSimulator`]; the FMI API is `seatvib-fmi`'s, the math and the
//! road are `seatvib-vehicle`'s. Built as a cdylib it is the FMU binary; as an rlib it gives
//! the modelDescription writer the table ([`description`]) and the documentation prose
//! ([`documentation_html`]).
//!
//! The seat port: outputs `seat_x seat_z seat_pitch seat_vx seat_vz seat_pitch_rate` (the
//! plant's seat inputs; states, no direct feedthrough) and `seat_ax seat_az seat_pitch_acc`
//! (absolute seat accelerations, feeding through from the loads), inputs `seat_Fx seat_Fz
//! seat_My` (the plant's seat-load outputs), all acting at the seat point on the body.

use seatvib_fmi::{
    Capabilities, DefaultExperiment, EnumType, Known, Model, ModelInfo, TableBuilder, Unknown,
    VarType, Variable as Var,
};
use seatvib_fmu_shared::ports;
use seatvib_vehicle::doc::{parameter_table_rows, road_section_html};
use seatvib_vehicle::{
    HalfCarParams, HalfCarSimulator, HalfCarState, ParamKind, ParamSpec, RoadParams, SeatLoads,
    HALF_CAR_PARAMETERS, HALF_CAR_STATES, N_HALF_CAR_PARAMS, N_ROAD_PARAMS, ROAD_CLASS_ITEMS,
    ROAD_CLASS_TYPE, ROAD_MODE_ITEMS, ROAD_MODE_TYPE, ROAD_PARAMETERS,
};

static ROAD_MODE: EnumType = EnumType {
    name: ROAD_MODE_TYPE,
    items: ROAD_MODE_ITEMS,
};

static ROAD_CLASS: EnumType = EnumType {
    name: ROAD_CLASS_TYPE,
    items: ROAD_CLASS_ITEMS,
};

/// The FMU parameter of a table row.
fn parameter(spec: &ParamSpec) -> Var {
    let var = Var::parameter(spec.name, spec.default, spec.unit, spec.description);
    match spec.kind {
        ParamKind::Real => match spec.unit {
            Some("m") => var.with_display_unit("mm"),
            _ => var,
        },
        ParamKind::Integer => var.with_type(VarType::Integer),
        ParamKind::Enumeration(name) if name == ROAD_MODE_TYPE => {
            var.with_type(VarType::Enumeration(&ROAD_MODE))
        }
        ParamKind::Enumeration(_) => var.with_type(VarType::Enumeration(&ROAD_CLASS)),
    }
}

/// Which inputs an output feeds through from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Feedthrough {
    /// None: a function of the state (and time) only.
    None,
    /// The three seat loads.
    Loads,
    /// The external front road height.
    FrontRoad,
    /// The external rear road height.
    RearRoad,
}

/// The output block, in value-reference order: (name, unit, feedthrough, description).
const OUTPUTS: [(&str, &str, Feedthrough, &str); 17] = [
    (
        ports::SEAT_X.name,
        ports::SEAT_X.unit,
        Feedthrough::None,
        "Seat fore-and-aft displacement (forward +): seat_above_cg * body_pitch",
    ),
    (
        ports::SEAT_Z.name,
        ports::SEAT_Z.unit,
        Feedthrough::None,
        "Seat vertical displacement (up +): body_z - seat_ahead_of_cg * body_pitch",
    ),
    (
        ports::SEAT_PITCH.name,
        ports::SEAT_PITCH.unit,
        Feedthrough::None,
        "Seat pitch (forward lean +): body_pitch",
    ),
    (
        ports::SEAT_VX.name,
        ports::SEAT_VX.unit,
        Feedthrough::None,
        "Seat fore-and-aft velocity",
    ),
    (
        ports::SEAT_VZ.name,
        ports::SEAT_VZ.unit,
        Feedthrough::None,
        "Seat vertical velocity",
    ),
    (
        ports::SEAT_PITCH_RATE.name,
        ports::SEAT_PITCH_RATE.unit,
        Feedthrough::None,
        "Seat pitch rate",
    ),
    (
        ports::SEAT_AX.name,
        ports::SEAT_AX.unit,
        Feedthrough::Loads,
        "Absolute seat fore-and-aft acceleration (linearised)",
    ),
    (
        ports::SEAT_AZ.name,
        ports::SEAT_AZ.unit,
        Feedthrough::Loads,
        "Absolute seat vertical acceleration (without g)",
    ),
    (
        ports::SEAT_PITCH_ACC.name,
        ports::SEAT_PITCH_ACC.unit,
        Feedthrough::Loads,
        "Seat pitch acceleration",
    ),
    (
        "road_z_front",
        "m",
        Feedthrough::FrontRoad,
        "Road height under the front wheel (generated, or road_z in external mode)",
    ),
    (
        "road_z_rear",
        "m",
        Feedthrough::RearRoad,
        "Road height under the rear wheel (the front road wheelbase / speed earlier, or \
         road_z_rear_input in external mode)",
    ),
    (
        "body_z",
        "m",
        Feedthrough::None,
        "Body heave at the centre of gravity (up +)",
    ),
    (
        "body_pitch",
        "rad",
        Feedthrough::None,
        "Body pitch (forward lean, nose down +)",
    ),
    (
        "front_unsprung_z",
        "m",
        Feedthrough::None,
        "Front axle vertical displacement",
    ),
    (
        "rear_unsprung_z",
        "m",
        Feedthrough::None,
        "Rear axle vertical displacement",
    ),
    (
        "front_suspension_deflection",
        "m",
        Feedthrough::None,
        "Front suspension deflection body_z - a body_pitch - front_unsprung_z (extension +)",
    ),
    (
        "rear_suspension_deflection",
        "m",
        Feedthrough::None,
        "Rear suspension deflection body_z + b body_pitch - rear_unsprung_z (extension +)",
    ),
];

/// Value references of the half-car FMU's variables (each the first of a block).
#[derive(Clone, Debug)]
pub struct HalfCarVars {
    vehicle_params: usize,
    road_params: usize,
    seat_fx: usize,
    seat_fz: usize,
    seat_my: usize,
    road_z: usize,
    road_z_rear_input: usize,
    outputs: usize,
    road_gd_n0: usize,
    road_rms: usize,
    wheelbase: usize,
    rear_wheel_delay: usize,
    /// Model Exchange: the rates of the states (x[4..8]) and their derivatives, appended after
    /// the CS table so that no earlier value reference moves.
    rates: usize,
    accelerations: usize,
}

/// Positions in the output block (see [`OUTPUTS`]) of the states x[0..4].
const BODY_Z: usize = 11;

/// The Model Exchange locals appended at the end of the table: the rates x[4..8] (continuous
/// states) and the accelerations x'[4..8] (their derivatives): (name, unit, description).
const RATES: [(&str, &str, &str); 4] = [
    (
        "body_vz",
        "m/s",
        "Body heave velocity at the centre of gravity (a continuous state in Model Exchange)",
    ),
    (
        "body_pitch_rate",
        "rad/s",
        "Body pitch rate (a continuous state in Model Exchange)",
    ),
    (
        "front_unsprung_vz",
        "m/s",
        "Front axle vertical velocity (a continuous state in Model Exchange)",
    ),
    (
        "rear_unsprung_vz",
        "m/s",
        "Rear axle vertical velocity (a continuous state in Model Exchange)",
    ),
];

/// See [`RATES`]: the derivatives of the rates (absolute accelerations, without g).
const ACCELERATIONS: [(&str, &str, &str); 4] = [
    (
        "body_az",
        "m/s2",
        "Absolute body heave acceleration at the centre of gravity (the derivative of body_vz)",
    ),
    (
        "body_pitch_acc",
        "rad/s2",
        "Body pitch acceleration (the derivative of body_pitch_rate)",
    ),
    (
        "front_unsprung_az",
        "m/s2",
        "Absolute front axle vertical acceleration (the derivative of front_unsprung_vz)",
    ),
    (
        "rear_unsprung_az",
        "m/s2",
        "Absolute rear axle vertical acceleration (the derivative of rear_unsprung_vz)",
    ),
];

/// The half-car model behind the FMU.
#[derive(Clone, Debug)]
pub struct HalfCarSeat {
    sim: HalfCarSimulator,
}

impl HalfCarSeat {
    fn loads(vars: &HalfCarVars, values: &[f64]) -> SeatLoads {
        SeatLoads {
            fx: values[vars.seat_fx],
            fz: values[vars.seat_fz],
            my: values[vars.seat_my],
        }
    }

    fn external_road(vars: &HalfCarVars, values: &[f64]) -> [f64; 2] {
        [values[vars.road_z], values[vars.road_z_rear_input]]
    }

    /// The output block as the linear function of the state `x`, its derivative `xd` and the
    /// [front, rear] road heights (the seat point's kinematics of
    /// [`HalfCarParams::seat_motion`] and the deflections).
    fn output_block(
        p: &HalfCarParams,
        x: &HalfCarState,
        xd: &HalfCarState,
        road: [f64; 2],
    ) -> [f64; 17] {
        let m = p.seat_motion(x, xd);
        [
            m.x,
            m.z,
            m.pitch,
            m.vx,
            m.vz,
            m.pitch_rate,
            m.ax,
            m.az,
            m.pitch_acc,
            road[0],
            road[1],
            x[0],
            x[1],
            x[2],
            x[3],
            x[0] - p.front_axle_to_cg * x[1] - x[2],
            x[0] + p.rear_axle_to_cg * x[1] - x[3],
        ]
    }

    fn write_outputs(&self, vars: &HalfCarVars, values: &mut [f64], t: f64) {
        let loads = Self::loads(vars, values);
        let external = Self::external_road(vars, values);
        let road = self.sim.road_heights(t, external);
        let x = self.sim.state();
        let xd = self.sim.derivative(t, &loads, external);
        let out = Self::output_block(self.sim.params(), x, &xd, road);
        values[vars.outputs..vars.outputs + OUTPUTS.len()].copy_from_slice(&out);
        for i in 0..RATES.len() {
            values[vars.rates + i] = x[4 + i];
            values[vars.accelerations + i] = xd[4 + i];
        }
    }
}

/// The enumeration types the variables use.
const ENUM_TYPES: &[&EnumType] = &[&ROAD_MODE, &ROAD_CLASS];

impl Model for HalfCarSeat {
    type Vars = HalfCarVars;

    const INFO: ModelInfo = seatvib_fmu_shared::model_info(
        "HalfCarSeat",
        "Pitch-plane half car (body heave and pitch, front and rear axle on \
                      suspensions and tyres, the rear wheel seeing the front road wheelbase / \
                      speed later) with the seat at a point on the body, on a built-in road \
                      (ISO 8608 class A-H, sine, half-cosine bump or external inputs): the \
                      occupant's seat loads in, the seat motion out (seatvib seat port). \
                      Linear, exact stepping.",
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 30.0,
            step_size: 1e-3,
        },
        ENUM_TYPES,
    );

    const CAPABILITIES: Capabilities = Capabilities {
        model_exchange: true,
        directional_derivatives: true,
        ..Capabilities::CO_SIMULATION
    };

    /// x = [z, theta, z_uf, z_ur, z', theta', z_uf', z_ur']: body_z, body_pitch,
    /// front_unsprung_z, rear_unsprung_z (outputs), body_vz, body_pitch_rate,
    /// front_unsprung_vz, rear_unsprung_vz (locals).
    fn state_vars(v: &HalfCarVars) -> Vec<usize> {
        (0..4)
            .map(|i| v.outputs + BODY_Z + i)
            .chain((0..4).map(|i| v.rates + i))
            .collect()
    }

    /// x' = [z', theta', z_uf', z_ur', z'', theta'', z_uf'', z_ur'']: the rates, then
    /// body_az, body_pitch_acc, front_unsprung_az, rear_unsprung_az.
    fn derivative_vars(v: &HalfCarVars) -> Vec<usize> {
        (0..4)
            .map(|i| v.rates + i)
            .chain((0..4).map(|i| v.accelerations + i))
            .collect()
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.sim.state().as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.sim.set_state(HalfCarState::from_column_slice(x));
    }

    /// x' = A x + B [r_f(t), r_r(t), Fx, Fz, My]: the built-in road at `t` (front) and
    /// `t - rear_wheel_delay` (rear), or the inputs road_z, road_z_rear_input.
    fn derivatives(&self, vars: &HalfCarVars, values: &[f64], t: f64, dx: &mut [f64]) {
        let xd = self.sim.derivative(
            t,
            &Self::loads(vars, values),
            Self::external_road(vars, values),
        );
        dx.copy_from_slice(xd.as_slice());
    }

    /// Exact partials from A and B: the known's column (e_j, A e_j, no road) for state j,
    /// (0, B e_i, the road's unit vector for an external road input) for input i; the
    /// unknown's entry of the (linear) output block or of x'. `None` where the partial is 0
    /// (ModelStructure lists the nonzero ones).
    fn partial(&self, vars: &HalfCarVars, unknown: Unknown, known: Known) -> Option<f64> {
        let (a, b) = (self.sim.system().a(), self.sim.system().b());
        let external = self.sim.road().is_external();
        let mut x = HalfCarState::zeros();
        let mut road = [0.0; 2];
        let xd = match known {
            Known::State(j) => {
                x[j] = 1.0;
                a.column(j).into_owned()
            }
            Known::Input(vr) if vr == vars.seat_fx => b.column(2).into_owned(),
            Known::Input(vr) if vr == vars.seat_fz => b.column(3).into_owned(),
            Known::Input(vr) if vr == vars.seat_my => b.column(4).into_owned(),
            Known::Input(vr) if vr == vars.road_z && external => {
                road[0] = 1.0;
                b.column(0).into_owned()
            }
            Known::Input(vr) if vr == vars.road_z_rear_input && external => {
                road[1] = 1.0;
                b.column(1).into_owned()
            }
            Known::Input(_) => return None,
        };
        let value = match unknown {
            Unknown::Derivative(i) => xd[i],
            Unknown::Output(vr) => {
                let o = vr
                    .checked_sub(vars.outputs)
                    .filter(|&o| o < OUTPUTS.len())?;
                Self::output_block(self.sim.params(), &x, &xd, road)[o]
            }
        };
        (value != 0.0).then_some(value)
    }

    fn declare(t: &mut TableBuilder) -> HalfCarVars {
        let vehicle_params = t.add_all(HALF_CAR_PARAMETERS.iter().map(parameter));
        let road_params = t.add_all(ROAD_PARAMETERS.iter().map(parameter));
        let seat_fx = t.add(Var::input(
            ports::SEAT_FX.name,
            0.0,
            Some(ports::SEAT_FX.unit),
            "Occupant's dynamic fore-and-aft load on the seat along +X (plant output seat_Fx); \
             acts on the body at the seat point (through its moment: the body has no \
             fore-and-aft freedom)",
        ));
        let seat_fz = t.add(Var::input(
            ports::SEAT_FZ.name,
            0.0,
            Some(ports::SEAT_FZ.unit),
            "Occupant's dynamic vertical load on the seat along +Z (plant output seat_Fz); \
             acts on the body at the seat point",
        ));
        let seat_my = t.add(Var::input(
            ports::SEAT_MY.name,
            0.0,
            Some(ports::SEAT_MY.unit),
            "Occupant's dynamic pitch moment on the seat about +Y (plant output seat_My); acts \
             on the body",
        ));
        let road_z = t.add(
            Var::input(
                "road_z",
                0.0,
                Some("m"),
                "External mode: road height under the front wheel (held over each step)",
            )
            .with_display_unit("mm"),
        );
        let road_z_rear_input = t.add(
            Var::input(
                "road_z_rear_input",
                0.0,
                Some("m"),
                "External mode: road height under the rear wheel (held over each step; feed \
                 it the front road delayed by wheelbase / speed for a single track)",
            )
            .with_display_unit("mm"),
        );
        let loads = [seat_fx, seat_fz, seat_my];
        let outputs = t.add_all(
            OUTPUTS
                .iter()
                .map(|&(name, unit, feedthrough, description)| {
                    let var = Var::output(name, Some(unit), description);
                    let var = match feedthrough {
                        Feedthrough::None => var,
                        Feedthrough::Loads => var.with_dependencies(&loads),
                        Feedthrough::FrontRoad => var.with_dependencies(&[road_z]),
                        Feedthrough::RearRoad => var.with_dependencies(&[road_z_rear_input]),
                    };
                    match unit {
                        "m" => var.with_display_unit("mm"),
                        "rad" => var.with_display_unit("deg"),
                        "m/s2" => var.with_display_unit("g"),
                        _ => var,
                    }
                }),
        );
        let road_gd_n0 = t.add(Var::calculated_parameter(
            "road_Gd_n0",
            Some("m3"),
            "ISO 8608 Gd(n0) of road_class at n0 = 0.1 cycles/m",
        ));
        let road_rms = t.add(
            Var::calculated_parameter(
                "road_rms",
                Some("m"),
                "Standard deviation of the ISO 8608 road of road_class over n_min..n_max",
            )
            .with_display_unit("mm"),
        );
        let wheelbase = t.add(Var::calculated_parameter(
            "wheelbase",
            Some("m"),
            "Wheelbase front_axle_to_cg + rear_axle_to_cg",
        ));
        let rear_wheel_delay = t.add(
            Var::calculated_parameter(
                "rear_wheel_delay",
                Some("s"),
                "Delay of the rear wheel's road behind the front wheel's: wheelbase / speed \
                 (0 in external mode with speed <= 0)",
            )
            .with_display_unit("ms"),
        );
        let rates = t.add_all(
            RATES
                .iter()
                .map(|&(name, unit, description)| Var::local(name, Some(unit), description)),
        );
        // Input dependencies of the accelerations (B's nonzero rows): the loads act on the
        // body, each road on its axle.
        let accelerations = t.add_all(ACCELERATIONS.iter().enumerate().map(
            |(i, &(name, unit, description))| {
                let var = Var::local(name, Some(unit), description);
                match i {
                    0 => var.with_dependencies(&[seat_fz]),
                    1 => var.with_dependencies(&loads),
                    2 => var.with_dependencies(&[road_z]),
                    _ => var.with_dependencies(&[road_z_rear_input]),
                }
            },
        ));
        HalfCarVars {
            rates,
            accelerations,
            vehicle_params,
            road_params,
            seat_fx,
            seat_fz,
            seat_my,
            road_z,
            road_z_rear_input,
            outputs,
            road_gd_n0,
            road_rms,
            wheelbase,
            rear_wheel_delay,
        }
    }

    fn initialize(vars: &HalfCarVars, values: &mut [f64]) -> Result<Self, String> {
        let vehicle: &[f64; N_HALF_CAR_PARAMS] = values
            [vars.vehicle_params..vars.vehicle_params + N_HALF_CAR_PARAMS]
            .try_into()
            .expect("the vehicle parameter block");
        let road: &[f64; N_ROAD_PARAMS] = values
            [vars.road_params..vars.road_params + N_ROAD_PARAMS]
            .try_into()
            .expect("the road parameter block");
        let vehicle = HalfCarParams::from_values(vehicle).map_err(|e| e.to_string())?;
        let road = RoadParams::from_values(road).map_err(|e| e.to_string())?;
        let sim = HalfCarSimulator::new(&vehicle, &road).map_err(|e| e.to_string())?;
        values[vars.road_gd_n0] = road.class.gd_n0();
        values[vars.road_rms] = road.iso8608_rms();
        values[vars.wheelbase] = vehicle.wheelbase();
        values[vars.rear_wheel_delay] = sim.rear_delay();
        let model = HalfCarSeat { sim };
        model.write_outputs(vars, values, 0.0);
        Ok(model)
    }

    fn calculate_outputs(&mut self, vars: &HalfCarVars, values: &mut [f64], t: f64) {
        self.write_outputs(vars, values, t);
    }

    fn do_step(
        &mut self,
        vars: &HalfCarVars,
        values: &mut [f64],
        t: f64,
        h: f64,
    ) -> Result<(), String> {
        let loads = Self::loads(vars, values);
        let external = Self::external_road(vars, values);
        let before = *self.sim.state();
        self.sim.step(t, h, &loads, external);
        if !self.sim.state().iter().all(|s| s.is_finite()) {
            self.sim.set_state(before);
            return Err("the vehicle state is no longer finite (non-finite inputs?)".into());
        }
        self.write_outputs(vars, values, t + h);
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        seatvib_fmu_shared::state::save_f64s(out, self.sim.state().iter());
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let numbers: [f64; HALF_CAR_STATES] = seatvib_fmu_shared::state::load_f64s(
            bytes,
            "half-car",
            &format!("{HALF_CAR_STATES} states, f64; the time is the FMU's"),
        )?;
        let x = HalfCarState::from_column_slice(&numbers);
        self.sim.set_state(x);
        Ok(())
    }
}

seatvib_fmi::export_fmu!(HalfCarSeat);

/// The OSP-IS variable groups (rendered to `<ID>_OspModelDescription.xml`).
pub mod osp;

/// Model-specific documentation for documentation/index.html: conventions, the seat port,
/// the equations, the road, the parameters with their defaults and where they come from.
pub fn documentation_html() -> String {
    format!(
        "<h2>Conventions and the seat port</h2>\n<p>docs/model.md section 1 signs: X forward, Z up, \
         pitch about +Y positive for a forward lean (nose down). All states are perturbations \
         from the static equilibrium in which the occupant's weight is carried. Outputs \
         seat_x, seat_z, seat_pitch, seat_vx, seat_vz, seat_pitch_rate (wire to the plant's \
         inputs of the same names) are functions of the state only: no direct feedthrough, so \
         vehicle -&gt; plant -&gt; controller has no algebraic loop. seat_ax, seat_az, \
         seat_pitch_acc are the absolute seat accelerations for ISO 2631 evaluation and \
         depend directly on the three seat loads (declared). Inputs seat_Fx, seat_Fz, seat_My \
         (wire from the plant's outputs of the same names) are the occupant's dynamic load on \
         the seat: the force of the body on the seat along +X and +Z and its moment about +Y; \
         they act on the vehicle body at the seat point.</p>\n\
         <h2>Model</h2>\n<p>Rigid body (mass m, pitch inertia J about G) on a front axle a \
         ahead of G and a rear axle b behind it; each axle an unsprung mass on a tyre spring \
         (point contact, no tyre damping) under a suspension spring and damper. Heave z up, \
         pitch theta nose down +, so the front suspension top moves by z - a theta, the rear \
         by z + b theta:</p>\n<pre>\n\
         d_f = z - a theta - z_uf,  F_f = -k_f d_f - c_f d_f'\n\
         d_r = z + b theta - z_ur,  F_r = -k_r d_r - c_r d_r'\n\
         m z''       = F_f + F_r + seat_Fz\n\
         J theta''   = -a F_f + b F_r + h_seat seat_Fx - x_seat seat_Fz + seat_My\n\
         m_uf z_uf'' = -F_f + k_tf (r_f - z_uf)\n\
         m_ur z_ur'' = -F_r + k_tr (r_r - z_ur)\n</pre>\n\
         <p>The seat point O is fixed on the body at x_seat = seat_ahead_of_cg ahead of G and \
         h_seat = seat_above_cg above it (linearised kinematics): seat_x = h_seat theta (a \
         point above G moves forward when the body leans forward), seat_z = z - x_seat theta \
         (a point ahead of G moves down), seat_pitch = theta. The body has no fore-and-aft \
         freedom (constant speed): seat_Fx acts through its moment only. The rear wheel sees \
         the front wheel's road wheelbase / speed later (rear_wheel_delay). In external mode \
         both wheel heights are inputs, road_z (front) and road_z_rear_input (rear): this \
         keeps the FMU exact for any step size and lets a road source supply two tracks; to \
         model one track, feed road_z_rear_input with road_z delayed by wheelbase / \
         speed.</p>\n\
         <h2>Defaults</h2>\n<p>A mid-size car: the docs/controller.md B6 quarter car lumped per \
         axle (body 4 x 300 kg, each axle 2 x the quarter car's unsprung mass, springs, \
         dampers and tyres), wheelbase 2.7 m with G 1.2 m behind the front axle (assumed), \
         pitch inertia from a dynamic index J / (m a b) = 1 (assumed), ride frequencies about \
         1.2 Hz front and 1.4 Hz rear, seat 0.2 m ahead of and 0.3 m above G (assumed).</p>\n\
         {road}\
         <h2>Parameters and where the defaults come from</h2>\n\
         <table><tr><th>name</th><th>default</th><th>unit</th><th>description</th>\
         <th>source</th></tr>\n{vehicle}{road_rows}</table>\n\
         <h2>Refused parameter sets</h2><p>At fmi2ExitInitializationMode: masses, inertia, \
         axle distances and stiffnesses must be finite and &gt; 0, dampings finite and &gt;= \
         0, seat offsets finite; road_mode and road_class must be items of their types; speed \
         finite, and &gt; 0 except in external mode (the rear wheel's delay); 0 &lt; n_min \
         &lt; n_max; road_lines_per_octave 1..1024 (at most 20000 lines); \
         road_fade_in_length, bump_position, sine_frequency &gt;= 0; bump_length &gt; 0. A \
         refused set returns fmi2Error with a message naming the parameter; the instance stays \
         in initialization mode.</p>\n",
        road =
            road_section_html("the front wheel (the rear wheel sees it wheelbase / speed later)"),
        vehicle = parameter_table_rows(&HALF_CAR_PARAMETERS),
        road_rows = parameter_table_rows(&ROAD_PARAMETERS),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use seatvib_fmi::{describe_with_vars, Causality};

    fn start_values() -> (HalfCarVars, Vec<f64>) {
        let (description, vars) = describe_with_vars::<HalfCarSeat>();
        (vars, description.start_values())
    }

    /// The value reference of a variable.
    fn vr(name: &str) -> usize {
        description()
            .value_reference(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    #[test]
    fn seat_port_names_units_and_feedthrough() {
        let desc = description();
        let var = |name: &str| &desc.variables[vr(name)];
        for (name, unit) in [
            ("seat_x", "m"),
            ("seat_z", "m"),
            ("seat_pitch", "rad"),
            ("seat_vx", "m/s"),
            ("seat_vz", "m/s"),
            ("seat_pitch_rate", "rad/s"),
        ] {
            let v = var(name);
            assert_eq!(v.causality, Causality::Output, "{name}");
            assert_eq!(v.unit, Some(unit), "{name}");
            assert!(v.depends_on.is_empty(), "{name} must not feed through");
        }
        let loads = vec![vr("seat_Fx"), vr("seat_Fz"), vr("seat_My")];
        for (name, unit) in [("seat_Fx", "N"), ("seat_Fz", "N"), ("seat_My", "N.m")] {
            assert_eq!(var(name).causality, Causality::Input);
            assert_eq!(var(name).unit, Some(unit));
        }
        for name in ["seat_ax", "seat_az", "seat_pitch_acc"] {
            assert_eq!(var(name).depends_on, loads, "{name}");
        }
        assert_eq!(var("road_z_rear").depends_on, vec![vr("road_z_rear_input")]);
        assert_eq!(desc.info.model_identifier, "HalfCarSeat");
        let mut names: Vec<_> = desc.variables.iter().map(|v| v.name.clone()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), desc.variables.len(), "names are unique");
    }

    #[test]
    fn default_model_runs_and_all_seat_coordinates_move() {
        let (vars, mut values) = start_values();
        let mut model = HalfCarSeat::initialize(&vars, &mut values).expect("defaults valid");
        assert!((values[vr("rear_wheel_delay")] - 2.7 / 20.0).abs() < 1e-15);
        assert!((values[vr("wheelbase")] - 2.7).abs() < 1e-15);
        let mut peak = [0.0f64; 3];
        for k in 0..5_000 {
            model
                .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                .expect("step");
            for (p, name) in peak.iter_mut().zip(["seat_x", "seat_z", "seat_pitch"]) {
                *p = p.max(values[vr(name)].abs());
            }
            // The kinematics of the seat point.
            let theta = values[vr("body_pitch")];
            assert!((values[vr("seat_x")] - 0.3 * theta).abs() < 1e-15);
            assert!((values[vr("seat_z")] - (values[vr("body_z")] - 0.2 * theta)).abs() < 1e-15);
        }
        println!("class C, 20 m/s, 5 s: peak |seat_x| {:.2e} m, |seat_z| {:.2e} m, |seat_pitch| {:.2e} rad", peak[0], peak[1], peak[2]);
        assert!(peak.iter().all(|&p| p > 1e-5), "{peak:?}");
    }

    #[test]
    fn bump_reaches_the_rear_wheel_later_through_the_fmu_outputs() {
        let (vars, mut values) = start_values();
        values[vr("road_mode")] = 3.0;
        values[vr("speed")] = 10.0;
        let mut model = HalfCarSeat::initialize(&vars, &mut values).expect("valid");
        let (mut front_t, mut rear_t) = (None, None);
        for k in 0..3_000 {
            model
                .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                .expect("step");
            let t = (k + 1) as f64 * 1e-3;
            if values[vr("road_z_front")] > 0.0 && front_t.is_none() {
                front_t = Some(t);
            }
            if values[vr("road_z_rear")] > 0.0 && rear_t.is_none() {
                rear_t = Some(t);
            }
        }
        let (f, r) = (front_t.expect("front"), rear_t.expect("rear"));
        // bump at 10 m: 1.0 s; rear 0.27 s later
        assert!(
            (f - 1.0).abs() < 1.5e-3 && (r - f - 0.27).abs() < 1.5e-3,
            "{f} {r}"
        );
    }

    #[test]
    fn saved_state_restores_the_trajectory() {
        let (vars, mut values) = start_values();
        let mut model = HalfCarSeat::initialize(&vars, &mut values).expect("valid");
        for k in 0..500 {
            model
                .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                .expect("step");
        }
        let mut bytes = Vec::new();
        model.save_state(&mut bytes);
        let mut copy_values = values.clone();
        let mut copy = HalfCarSeat::initialize(&vars, &mut copy_values).expect("valid");
        copy.load_state(&bytes).expect("restore");
        for k in 500..1000 {
            model
                .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                .expect("step");
            copy.do_step(&vars, &mut copy_values, k as f64 * 1e-3, 1e-3)
                .expect("step");
        }
        assert_eq!(values, copy_values);
        assert!(copy.load_state(&[0u8; 8]).is_err());
    }

    #[test]
    fn bad_parameters_are_refused_naming_the_parameter() {
        for (name, value) in [
            ("body_mass", 0.0),
            ("body_pitch_inertia", -1.0),
            ("front_unsprung_mass", 0.0),
            ("rear_axle_to_cg", 0.0),
            ("speed", 0.0),
            ("n_max", 0.005),
            ("road_class", 9.0),
        ] {
            let (vars, mut values) = start_values();
            values[vr(name)] = value;
            let e = HalfCarSeat::initialize(&vars, &mut values).expect_err(name);
            assert!(e.contains(name), "{name}: {e}");
        }
        // speed 0 refused in sine mode (rear delay), accepted in external mode.
        let (vars, mut values) = start_values();
        values[vr("speed")] = 0.0;
        values[vr("road_mode")] = 2.0;
        let e = HalfCarSeat::initialize(&vars, &mut values).expect_err("sine at 0 m/s");
        assert!(e.contains("speed"), "{e}");
        values[vr("road_mode")] = 4.0;
        assert!(HalfCarSeat::initialize(&vars, &mut values).is_ok());
    }

    #[test]
    fn documentation_lists_every_parameter() {
        let html = documentation_html();
        for p in HALF_CAR_PARAMETERS.iter().chain(ROAD_PARAMETERS.iter()) {
            assert!(html.contains(&format!("<td>{}</td>", p.name)), "{}", p.name);
        }
    }
}
