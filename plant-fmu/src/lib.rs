//! The `SeatedBody5DOF` plant FMU: the 5-DOF seated human body of docs/model.md as an FMI 2.0
//! Co-Simulation FMU.
//!
//! This crate is only the variable table and a thin [`Model`] implementation over
//! [`seatvib_model::PlantSimulator`]; the FMI API is `seatvib-fmi`'s, the math is
//! `seatvib-model`'s. Built as a cdylib it is the FMU binary; as an rlib it gives the
//! modelDescription writer the table ([`description`]) and the documentation prose
//! ([`documentation_html`]).

use seatvib_fmi::{
    Capabilities, DefaultExperiment, Known, Model, ModelInfo, TableBuilder, Unknown, VarType,
    Variable as Var,
};
use seatvib_fmu_shared::ports;
use seatvib_model::{
    HeadPoint, InputVec, LinearModel, Params, PlantSimulator, SeatInput, Vec10, Vec5,
    HEAD_POINT_PARAMETERS, N_PARAMS, N_SEAT_DISPLACEMENTS, PARAMETERS,
};

/// The integrated seat displacements: (name, unit, display unit, the input velocity).
const INTEGRATED: [(&str, &str, &str, &str); N_SEAT_DISPLACEMENTS] = [
    ("seat_x_integrated", "m", "mm", ports::SEAT_VX.name),
    ("seat_z_integrated", "m", "mm", ports::SEAT_VZ.name),
    (
        "seat_pitch_integrated",
        "rad",
        "deg",
        ports::SEAT_PITCH_RATE.name,
    ),
];

/// Number of continuous states in Model Exchange: the body's ten and the three integrated
/// seat displacements.
const N_ME_STATES: usize = 10 + N_SEAT_DISPLACEMENTS;

/// Names, units, display units and descriptions of the nine inputs, in the order of the
/// model's input vector v = [xs, zs, thetas, xs', zs', thetas', Fx, Fz, My].
const INPUTS: [(&str, &str, Option<&str>, &str); 9] = [
    (
        ports::SEAT_X.name,
        ports::SEAT_X.unit,
        Some("mm"),
        "Seat fore-and-aft displacement at O (forward +)",
    ),
    (
        ports::SEAT_Z.name,
        ports::SEAT_Z.unit,
        Some("mm"),
        "Seat vertical displacement at O (up +)",
    ),
    (
        ports::SEAT_PITCH.name,
        ports::SEAT_PITCH.unit,
        Some("deg"),
        "Seat pitch about O (forward lean +)",
    ),
    (
        ports::SEAT_VX.name,
        ports::SEAT_VX.unit,
        None,
        "Seat fore-and-aft velocity (derivative of seat_x)",
    ),
    (
        ports::SEAT_VZ.name,
        ports::SEAT_VZ.unit,
        None,
        "Seat vertical velocity (derivative of seat_z)",
    ),
    (
        ports::SEAT_PITCH_RATE.name,
        ports::SEAT_PITCH_RATE.unit,
        None,
        "Seat pitch rate (derivative of seat_pitch)",
    ),
    (
        ports::ACTUATOR_FX.name,
        ports::ACTUATOR_FX.unit,
        None,
        "Actuator fore-and-aft force on body 1 at P1 (reaction on the seat)",
    ),
    (
        ports::ACTUATOR_FZ.name,
        ports::ACTUATOR_FZ.unit,
        None,
        "Actuator vertical force on body 1 at P1 (reaction on the seat)",
    ),
    (
        ports::ACTUATOR_MY.name,
        ports::ACTUATOR_MY.unit,
        None,
        "Actuator pitch moment on body 1 (reaction on the seat)",
    ),
];

/// Names, units and display units of the five generalised coordinates q.
const DOFS: [(&str, &str, &str, &str); 5] = [
    (
        "x1",
        "m",
        "mm",
        "fore-and-aft displacement of the seat contact point P1",
    ),
    ("z1", "m", "mm", "vertical displacement of P1"),
    (
        "theta1",
        "rad",
        "deg",
        "pitch of body 1 (femur, pelvis, vertebra), forward +",
    ),
    (
        "theta2",
        "rad",
        "deg",
        "pitch of the head and neck, forward +",
    ),
    (
        "s3",
        "m",
        "mm",
        "viscera displacement along its axis in body 1",
    ),
];

/// The value references of the plant's variables (each the first of a block).
#[derive(Clone, Debug)]
pub struct PlantVars {
    params: usize,
    inputs: usize,
    /// The first of the twenty outputs, declared as one block: positions (5), rates (5),
    /// accelerations (5), head_ax, head_az, seat loads (3).
    outputs: usize,
    /// The two head-point parameters ([`HEAD_POINT_PARAMETERS`]), declared after the outputs
    /// so that every other value reference is what it was before they existed.
    head_point: usize,
    /// The `seat_input` Integer parameter (declared after the head point, like every
    /// later variable, so no earlier value reference moves).
    seat_input: usize,
    /// The first of the three integrated seat displacements (outputs; states in ME).
    integrated: usize,
    /// The first of their three derivatives (locals equal to the seat velocity inputs; the
    /// state derivatives in ME).
    integrated_rates: usize,
    /// Calculated parameters `seated_mass`, `static_seat_Fz`, `static_seat_My` (a block).
    seated_mass: usize,
    /// Boolean parameter `seat_load_includes_static`.
    includes_static: usize,
    /// The first of the three outputs `seat_load_on_vehicle_*` (a block).
    vehicle_loads: usize,
}

/// The occupant's load on the seat in a vehicle frame with z down (x forward, y right, z
/// down; pitch positive nose-up): (name, unit, sign relative to the plant's seat load,
/// description).
const VEHICLE_LOADS: [(&str, &str, f64, &str); 3] = [
    (
        "seat_load_on_vehicle_x",
        "N",
        1.0,
        "Fore-and-aft force the occupant applies to the seat structure, in the vehicle's \
         frame (x forward, y right, z down): +seat_Fx (forward +), plus the static part (0)",
    ),
    (
        "seat_load_on_vehicle_z_down",
        "N",
        -1.0,
        "Vertical force the occupant applies to the seat structure, in the vehicle's frame \
         (positive down): -seat_Fz, plus seated_mass g when seat_load_includes_static; wire \
         to a vehicle force input that is positive down (e.g. a power-bond chassis)",
    ),
    (
        "seat_load_on_vehicle_My_nose_up",
        "N.m",
        -1.0,
        "Pitch moment the occupant applies to the seat structure about the vehicle's +y axis \
         (right) in the vehicle's frame (z down; positive nose-up): -seat_My, minus \
         static_seat_My when seat_load_includes_static",
    ),
];

/// Number of outputs (one block of value references, see [`PlantVars`]).
const N_OUTPUTS: usize = 20;

/// The plant model behind the FMU.
#[derive(Clone, Debug)]
pub struct Plant {
    sim: PlantSimulator,
    /// Where on the head `head_ax`, `head_az` are taken (default: the centre G2).
    head_point: HeadPoint,
    /// The static seat loads [Fx, Fz, My] added to `seat_load_on_vehicle_*` (the model's
    /// [`Params::static_seat_loads`] when `seat_load_includes_static`, else zeros).
    static_loads: [f64; 3],
}

fn rate_unit(unit: &str) -> &'static str {
    if unit == "rad" {
        "rad/s"
    } else {
        "m/s"
    }
}

fn acceleration_unit(unit: &str) -> &'static str {
    if unit == "rad" {
        "rad/s2"
    } else {
        "m/s2"
    }
}

impl Plant {
    fn input_vector(vars: &PlantVars, values: &[f64]) -> InputVec {
        InputVec::from_column_slice(&values[vars.inputs..vars.inputs + 9])
    }

    fn write_outputs(&self, vars: &PlantVars, values: &mut [f64], v: &InputVec) {
        let qdd = self.sim.accelerations(v);
        self.write_outputs_with(vars, values, v, &qdd);
    }

    /// Writes the outputs given the accelerations q'' at the current state.
    #[inline]
    fn write_outputs_with(&self, vars: &PlantVars, values: &mut [f64], v: &InputVec, qdd: &Vec5) {
        let x = &self.sim.x;
        let (head_ax, head_az) = self
            .head_point
            .acceleration(self.sim.head_acceleration(qdd), qdd);
        let loads = self.sim.seat_loads(v);
        let out = &mut values[vars.outputs..vars.outputs + N_OUTPUTS];
        out[..10].copy_from_slice(x.as_slice());
        out[10..15].copy_from_slice(qdd.as_slice());
        out[15] = head_ax;
        out[16] = head_az;
        out[17..].copy_from_slice(&loads);
        values[vars.integrated..vars.integrated + N_SEAT_DISPLACEMENTS]
            .copy_from_slice(&self.sim.seat);
        values[vars.integrated_rates..vars.integrated_rates + N_SEAT_DISPLACEMENTS]
            .copy_from_slice(&v.as_slice()[3..6]);
        for (i, (_, _, sign, _)) in VEHICLE_LOADS.iter().enumerate() {
            values[vars.vehicle_loads + i] = sign * (loads[i] + self.static_loads[i]);
        }
    }
}

impl Model for Plant {
    type Vars = PlantVars;

    const INFO: ModelInfo = seatvib_fmu_shared::model_info(
        "SeatedBody5DOF",
        "5-DOF seated human body (femur/pelvis/vertebra, head, viscera) in the \
                      sagittal plane: seat motion and actuator loads in, body motion and seat \
                      loads out. Linearised about static equilibrium, exact zero-order-hold \
                      stepping.",
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
        },
        &[],
    );

    const CAPABILITIES: Capabilities = Capabilities {
        model_exchange: true,
        directional_derivatives: true,
        ..Capabilities::CO_SIMULATION
    };

    /// The thirteen states: x = [q; q'] (the outputs x1 .. s3_dot), then the integrated seat
    /// displacements (the outputs seat_x_integrated ..), in both seat_input modes (the count
    /// is fixed by modelDescription.xml; they drive the body only in velocity mode).
    fn state_vars(vars: &PlantVars) -> Vec<usize> {
        (vars.outputs..vars.outputs + 10)
            .chain(vars.integrated..vars.integrated + N_SEAT_DISPLACEMENTS)
            .collect()
    }

    /// der(q) = q' (the outputs x1_dot ..), der(q') = q'' (the outputs x1_ddot ..), der(seat
    /// displacement) = seat velocity input (the locals seat_x_integrated_dot ..).
    fn derivative_vars(vars: &PlantVars) -> Vec<usize> {
        (vars.outputs + 5..vars.outputs + 15)
            .chain(vars.integrated_rates..vars.integrated_rates + N_SEAT_DISPLACEMENTS)
            .collect()
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x[..10].copy_from_slice(self.sim.x.as_slice());
        x[10..N_ME_STATES].copy_from_slice(&self.sim.seat);
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.sim.x.as_mut_slice().copy_from_slice(&x[..10]);
        self.sim.seat.copy_from_slice(&x[10..N_ME_STATES]);
    }

    fn derivatives(&self, vars: &PlantVars, values: &[f64], _t: f64, dx: &mut [f64]) {
        let v = Self::input_vector(vars, values);
        let qdd = self.sim.accelerations(&v);
        dx[..5].copy_from_slice(&self.sim.x.as_slice()[5..]);
        dx[5..10].copy_from_slice(qdd.as_slice());
        dx[10..N_ME_STATES].copy_from_slice(&v.as_slice()[3..6]);
    }

    /// Exact partials, with the same sparsity in both seat_input modes (ModelStructure is
    /// fixed): the body sees the effective input v_e = [p; r; u], p the seat displacement
    /// inputs (displacement_and_velocity) or the integrated seat states 10..13 (velocity).
    /// A pair that is structural in one mode only answers 0.0 in the other.
    fn partial(&self, vars: &PlantVars, unknown: Unknown, known: Known) -> Option<f64> {
        let m = self.sim.model();
        let velocity = self.sim.seat_input() == SeatInput::Velocity;
        let input = |vr: usize| vr.checked_sub(vars.inputs).filter(|&i| i < 9);
        // d v_e[i] / d (seat displacement input i), d v_e[i] / d (integrated state i), i < 3.
        let (by_input, by_state) = if velocity { (0.0, 1.0) } else { (1.0, 0.0) };
        // The row of x' = A x + B v_e, or of an output y = C x + D v_e.
        let state_row = |row: usize| -> Option<f64> {
            match known {
                Known::State(j) if j < 10 => {
                    (m.a[(row, j)] != 0.0 || row >= 5).then_some(m.a[(row, j)])
                }
                Known::State(j) => (row >= 5).then_some(m.b[(row, j - 10)] * by_state),
                Known::Input(vr) => {
                    let i = input(vr)?;
                    let scale = if i < 3 { by_input } else { 1.0 };
                    (row >= 5).then_some(m.b[(row, i)] * scale)
                }
            }
        };
        let integrated = |vr: usize| {
            vr.checked_sub(vars.integrated)
                .filter(|&i| i < N_SEAT_DISPLACEMENTS)
        };
        let output = match unknown {
            Unknown::Derivative(i) if i < 10 => return state_row(i),
            // der(seat displacement i) = seat velocity input i.
            Unknown::Derivative(i) => {
                return match known {
                    Known::Input(vr) if input(vr) == Some(3 + i - 10) => Some(1.0),
                    _ => None,
                };
            }
            Unknown::Output(vr) => match integrated(vr) {
                Some(i) => return (known == Known::State(10 + i)).then_some(1.0),
                None => match vr.checked_sub(vars.vehicle_loads).filter(|&o| o < 3) {
                    // seat_load_on_vehicle_*: sign times the seat load (the static part is
                    // constant).
                    Some(o) => {
                        let seat_load = Unknown::Output(vars.outputs + 17 + o);
                        return self
                            .partial(vars, seat_load, known)
                            .map(|d| VEHICLE_LOADS[o].2 * d);
                    }
                    None => vr.checked_sub(vars.outputs).filter(|&o| o < N_OUTPUTS)?,
                },
            },
        };
        match output {
            // Positions and rates are states: no feedthrough.
            0..=9 => match known {
                Known::State(j) => (j == output).then_some(1.0),
                Known::Input(_) => None,
            },
            // Accelerations: the lower rows of A and B.
            10..=14 => state_row(output - 5),
            // head_ax = x1'' + nz theta1'' + (hz + head_point_z) theta2'',
            // head_az = z1'' - nx theta1'' - (hx + head_point_x) theta2'' (G2 plus HeadPoint).
            15 | 16 => {
                let p = &m.params;
                let point = &self.head_point;
                let w = if output == 15 {
                    [(5, 1.0), (7, p.nz), (8, p.hz + point.z)]
                } else {
                    [(6, 1.0), (7, -p.nx), (8, -p.hx - point.x)]
                };
                let mut sum = 0.0;
                for (row, c) in w {
                    sum += c * state_row(row)?;
                }
                Some(sum)
            }
            // seat loads: k (x - xs) + c (x' - xs') - F, per axis a = 0, 1, 2 (xs: the
            // input or the integrated state).
            _ => {
                let a = output - 17;
                let p = &m.params;
                let (k, c) = [(p.kx, p.cx), (p.kz, p.cz), (p.ktheta, p.ctheta)][a];
                match known {
                    Known::State(j) if j == a => Some(k),
                    Known::State(j) if j == a + 5 => Some(c),
                    Known::State(j) if j == a + 10 => Some(-k * by_state),
                    Known::Input(vr) => match input(vr)? {
                        i if i == a => Some(-k * by_input),
                        i if i == a + 3 => Some(-c),
                        i if i == a + 6 => Some(-1.0),
                        _ => None,
                    },
                    Known::State(_) => None,
                }
            }
        }
    }

    fn declare(t: &mut TableBuilder) -> PlantVars {
        let params = t.add_all(
            PARAMETERS
                .iter()
                .map(|p| Var::parameter(p.name, p.default, p.unit, p.description)),
        );
        let inputs = t.add_all(INPUTS.iter().map(|&(name, unit, display, description)| {
            let v = Var::input(name, 0.0, Some(unit), description);
            match display {
                Some(d) => v.with_display_unit(d),
                None => v,
            }
        }));
        let seat = |i: usize| inputs + i;
        let all_inputs: Vec<usize> = (0..9).map(seat).collect();
        let positions = t.add_all(DOFS.iter().map(|&(name, unit, display, what)| {
            Var::output(
                name,
                Some(unit),
                format!("{} {what} (from static equilibrium)", name),
            )
            .with_display_unit(display)
        }));
        let rates = t.add_all(DOFS.iter().map(|&(name, unit, _, what)| {
            Var::output(
                format!("{name}_dot"),
                Some(rate_unit(unit)),
                format!("Rate of {what}"),
            )
        }));
        let accelerations = t.add_all(DOFS.iter().map(|&(name, unit, _, what)| {
            Var::output(
                format!("{name}_ddot"),
                Some(acceleration_unit(unit)),
                format!("Absolute acceleration of {what}"),
            )
            .with_dependencies(&all_inputs)
        }));
        let head = t.add(
            Var::output(
                "head_ax",
                Some("m/s2"),
                "Absolute fore-and-aft acceleration of the head point (linearised; G2 unless \
                 head_point_x, head_point_z move it)",
            )
            .with_display_unit("g")
            .with_dependencies(&all_inputs),
        );
        t.add(
            Var::output(
                "head_az",
                Some("m/s2"),
                "Absolute vertical acceleration of the head point (linearised, without g; G2 \
                 unless head_point_x, head_point_z move it)",
            )
            .with_display_unit("g")
            .with_dependencies(&all_inputs),
        );
        // Each seat load feeds through from its own seat displacement, rate and actuator load.
        let seat_loads = t.add(
            Var::output(
                ports::SEAT_FX.name,
                Some(ports::SEAT_FX.unit),
                "Fore-and-aft force of the body on the seat at O: kx (x1-xs) + cx (x1'-xs') - Fx",
            )
            .with_dependencies(&[seat(0), seat(3), seat(6)]),
        );
        t.add(
            Var::output(
                ports::SEAT_FZ.name,
                Some(ports::SEAT_FZ.unit),
                "Vertical force of the body on the seat at O, dynamic part (without the weight \
                 m_t g): kz (z1-zs) + cz (z1'-zs') - Fz",
            )
            .with_dependencies(&[seat(1), seat(4), seat(7)]),
        );
        t.add(
            Var::output(
                ports::SEAT_MY.name,
                Some(ports::SEAT_MY.unit),
                "Pitch moment of the body on the seat about O, dynamic part: ktheta (theta1 - \
                 thetas) + ctheta (theta1' - thetas') - My",
            )
            .with_dependencies(&[seat(2), seat(5), seat(8)]),
        );
        // write_outputs_with writes the outputs as one block.
        assert!(
            rates == positions + 5
                && accelerations == rates + 5
                && head == accelerations + 5
                && seat_loads == head + 2
                && t.len() == positions + N_OUTPUTS,
            "the plant's outputs must be declared as one block"
        );
        let head_point = t.add_all(
            HEAD_POINT_PARAMETERS
                .iter()
                .map(|p| Var::parameter(p.name, p.default, p.unit, p.description)),
        );
        let seat_input = t.add(
            Var::parameter(
                "seat_input",
                1.0,
                None,
                "Where the seat displacements come from: displacement_and_velocity (1, \
                 default): the inputs seat_x, seat_z, seat_pitch and their rates; velocity (2): \
                 only seat_vx, seat_vz, seat_pitch_rate, integrated by the plant exactly for \
                 velocities held over each step (the seat ramps within the step; the \
                 displacement inputs are ignored); for force/velocity (power-bond) vehicles. \
                 An Integer, not an Enumeration: libcosim 0.11 (OSP) drops FMI 2.0 Enumeration \
                 variables, and OSP is where power-bond vehicles live",
            )
            .with_type(VarType::Integer)
            .with_range(Some(1.0), Some(2.0)),
        );
        let integrated = t.add_all(INTEGRATED.iter().map(|&(name, unit, display, rate)| {
            Var::output(
                name,
                Some(unit),
                format!(
                    "Integral of {rate} from 0 at initialization (the seat displacement the \
                     body sees in seat_input = velocity; a state in Model Exchange)"
                ),
            )
            .with_display_unit(display)
        }));
        let integrated_rates = t.add_all(INTEGRATED.iter().map(|&(name, unit, _, rate)| {
            Var::local(
                format!("{name}_dot"),
                Some(rate_unit(unit)),
                format!("Derivative of {name}: the input {rate}"),
            )
            .with_dependencies(&[inputs + INPUTS.iter().position(|i| i.0 == rate).expect("rate")])
        }));
        let seated_mass = t.add(Var::calculated_parameter(
            "seated_mass",
            Some("kg"),
            "Mass the seat supports: m1 + m2 + m3 (the whole model; no backrest or footrest \
             carries any of it)",
        ));
        t.add(Var::calculated_parameter(
            "static_seat_Fz",
            Some("N"),
            "Static vertical load of the body on the seat along +Z: -seated_mass g (the \
             weight, pushing the seat down); seat_Fz is the dynamic part on top of it",
        ));
        t.add(Var::calculated_parameter(
            "static_seat_My",
            Some("N.m"),
            "Static pitch moment of the body on the seat about O (+Y, forward lean +): g (m1 \
             d1x + m2 (nx + hx) + m3 vx); seat_My is the dynamic part on top of it",
        ));
        let includes_static = t.add(
            Var::parameter(
                "seat_load_includes_static",
                0.0,
                None,
                "seat_load_on_vehicle_* include the static load (the occupant's weight and its \
                 moment: for a vehicle modelled about its equilibrium without the occupant); \
                 false (default): dynamic part only, like seat_Fx, seat_Fz, seat_My",
            )
            .with_type(VarType::Boolean),
        );
        let vehicle_loads = t.add_all(VEHICLE_LOADS.iter().enumerate().map(
            |(a, &(name, unit, _, description))| {
                Var::output(name, Some(unit), description).with_dependencies(&[
                    seat(a),
                    seat(a + 3),
                    seat(a + 6),
                ])
            },
        ));
        PlantVars {
            params,
            inputs,
            outputs: positions,
            head_point,
            seat_input,
            integrated,
            integrated_rates,
            seated_mass,
            includes_static,
            vehicle_loads,
        }
    }

    fn initialize(vars: &PlantVars, values: &mut [f64]) -> Result<Self, String> {
        let mut array = [0.0; N_PARAMS];
        array.copy_from_slice(&values[vars.params..vars.params + N_PARAMS]);
        let params = Params::from_array(&array);
        let model = LinearModel::new(&params).map_err(|e| e.to_string())?;
        let mut offsets = [0.0; 2];
        offsets.copy_from_slice(&values[vars.head_point..vars.head_point + 2]);
        let seat_input = SeatInput::from_code(values[vars.seat_input])?;
        let static_loads = params.static_seat_loads();
        values[vars.seated_mass] = params.seated_mass();
        values[vars.seated_mass + 1] = static_loads[1];
        values[vars.seated_mass + 2] = static_loads[2];
        let plant = Plant {
            sim: PlantSimulator::with_seat_input(model, seat_input),
            head_point: HeadPoint::from_array(&offsets)?,
            static_loads: if values[vars.includes_static] != 0.0 {
                static_loads
            } else {
                [0.0; 3]
            },
        };
        let v = Self::input_vector(vars, values);
        plant.write_outputs(vars, values, &v);
        Ok(plant)
    }

    fn calculate_outputs(&mut self, vars: &PlantVars, values: &mut [f64], _t: f64) {
        let v = Self::input_vector(vars, values);
        self.write_outputs(vars, values, &v);
    }

    fn do_step(
        &mut self,
        vars: &PlantVars,
        values: &mut [f64],
        _t: f64,
        h: f64,
    ) -> Result<(), String> {
        let v = Self::input_vector(vars, values);
        // The state is only advanced when the new one is finite.
        let Some(qdd) = wide::step_checked(&mut self.sim, &v, h) else {
            return Err(
                "the body state is no longer finite (inputs far outside the linear range?)".into(),
            );
        };
        self.write_outputs_with(vars, values, &v, &qdd);
        Ok(())
    }

    /// The body state x (10 f64), then the integrated seat displacements (3 f64).
    fn save_state(&self, out: &mut Vec<u8>) {
        seatvib_fmu_shared::state::save_f64s(out, self.sim.x.iter().chain(&self.sim.seat));
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let numbers: [f64; N_ME_STATES] = seatvib_fmu_shared::state::load_f64s(
            bytes,
            "plant",
            "10 body states and 3 integrated seat displacements, f64",
        )?;
        self.sim.set_state(Vec10::from_column_slice(&numbers[..10]));
        self.sim.seat.copy_from_slice(&numbers[10..]);
        Ok(())
    }
}

/// The step path compiled a second time for 256-bit AVX registers and chosen at run time.
///
/// The math is `PlantSimulator::step_checked` (inlined here), separate IEEE multiplies and
/// adds in a fixed order (Rust never contracts them into FMAs), so both versions give
/// bit-identical results; AVX halves the instruction count of the matrix-vector products
/// (three-operand forms, four lanes). Without AVX the baseline (SSE2) version runs.
mod wide {
    use seatvib_model::{InputVec, PlantSimulator, Vec5};

    /// `sim.step_checked(v, h)`, with AVX when the processor has it.
    #[inline]
    pub fn step_checked(sim: &mut PlantSimulator, v: &InputVec, h: f64) -> Option<Vec5> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the processor supports AVX (checked just above).
            return unsafe { step_checked_avx(sim, v, h) };
        }
        sim.step_checked(v, h)
    }

    /// # Safety
    /// Only on a processor with AVX.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn step_checked_avx(sim: &mut PlantSimulator, v: &InputVec, h: f64) -> Option<Vec5> {
        sim.step_checked(v, h)
    }
}

seatvib_fmi::export_fmu!(Plant);

/// The OSP-IS variable groups (rendered to `<ID>_OspModelDescription.xml`).
pub mod osp;

/// Model-specific documentation for documentation/index.html: the parameter provenance table
/// and the conventions a user needs.
pub fn documentation_html() -> String {
    let mut rows = String::new();
    for p in PARAMETERS.iter().chain(HEAD_POINT_PARAMETERS.iter()) {
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            p.name,
            p.default,
            p.unit.unwrap_or("1"),
            p.origin.label(),
            p.description
        ));
    }
    format!(
        "<h2>Conventions</h2>\n<p>Planar (sagittal) model. X forward, Z up, pitch positive \
         forward. All states are perturbations from static equilibrium; seat loads are the \
         dynamic load of the body on the seat (add the weight m_t g for absolute loads). \
         Inputs are held constant over each communication step and the linear model is \
         integrated exactly (zero-order hold, matrix exponential cached per step size).</p>\n\
         <h2>Default parameters and where they come from</h2>\n\
         <p>The original paper's parameter table is not available; the defaults are a \
         documented substitute for a 75 kg male derived from published anthropometry, with \
         seat stiffnesses tuned to the usual seated-body resonances. Every parameter can be \
         set without rebuilding.</p>\n\
         <table><tr><th>name</th><th>default</th><th>unit</th><th>origin</th>\
         <th>description</th></tr>\n{rows}</table>\n\
         <h2>Refused parameter sets</h2><p>At fmi2ExitInitializationMode the parameters are \
         checked: finite, positive masses, inertias, springs and dampers, a unit viscera \
         axis, and open-loop stability (ktheta + kh &gt; g Sx and kh &gt; g m2 hz). A refused \
         set returns fmi2Error with a message naming the parameter; the instance stays in \
         initialization mode so the value can be corrected.</p>\n\
         <h2>Head measurement point</h2><p>head_ax and head_az are the accelerations of a \
         point at head_point_x (forward), head_point_z (upward) from the head centre G2 along \
         the head axes, e.g. a bite bar; both default to 0 (G2), which changes nothing. They \
         change no dynamics. A calibrated set (presets/iso5982-mean.ssv) moves the point to \
         match ISO 5982 seat-to-head transmissibility.</p>\n\
         <h2>Seat input modes (seat_input)</h2><p>displacement_and_velocity (default): the \
         seat displacements seat_x, seat_z, seat_pitch and the velocities seat_vx, seat_vz, \
         seat_pitch_rate are inputs, each held over the step. velocity: for vehicles that give \
         a velocity only (force/velocity power bonds: OSP LinearMechanicalPort, 20-sim, \
         Modelica flanges): the plant reads seat_vx, seat_vz, seat_pitch_rate only and \
         integrates them itself into seat_x_integrated, seat_z_integrated, \
         seat_pitch_integrated (0 at initialization, saved and restored with the FMU state). \
         Exact means: with the velocity r held over a step of length h, the seat moves as \
         p + r t, t in [0, h] (piecewise linear, continuous), and the body state at the end of \
         the step is the exact solution for that motion (matrix exponential of the body plus \
         a seat integrator). Seat accelerations are not taken (no first-order hold): the held \
         velocity keeps displacement and velocity consistent, and a power-bond vehicle gives \
         its velocity, not its acceleration, at the port. In Model Exchange the three \
         integrated displacements are always continuous states with derivative the seat \
         velocity inputs; in displacement_and_velocity mode they only integrate the velocity \
         inputs (a diagnostic) and the body does not see them.</p>\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use seatvib_fmi::describe_with_vars;

    fn start(seat_input: f64) -> (PlantVars, Vec<f64>, Plant) {
        let (description, vars) = describe_with_vars::<Plant>();
        let mut values = description.start_values();
        values[vars.seat_input] = seat_input;
        let plant = Plant::initialize(&vars, &mut values).expect("valid");
        (vars, values, plant)
    }

    /// Velocity mode through the model interface: the integrated displacements are outputs,
    /// drive the body (the displacement inputs change nothing), and are saved and restored.
    #[test]
    fn velocity_mode_integrates_saves_and_restores_the_seat() {
        let (vars, mut values, mut plant) = start(2.0);
        assert_eq!(values[vars.integrated + 1], 0.0);
        let h = 1e-3;
        for k in 0..300 {
            values[vars.inputs + 4] = 0.1 * (k as f64 * 0.05).sin();
            values[vars.inputs + 1] = 1e3; // ignored in velocity mode
            plant
                .do_step(&vars, &mut values, k as f64 * h, h)
                .expect("step");
        }
        let integral: f64 = (0..300).map(|k| h * 0.1 * (k as f64 * 0.05).sin()).sum();
        assert!((values[vars.integrated + 1] - integral).abs() <= 1e-15);
        assert!(
            values[vars.outputs + 1].abs() < 0.1,
            "z1 follows the integral, not 1e3"
        );
        let mut bytes = Vec::new();
        plant.save_state(&mut bytes);
        assert_eq!(bytes.len(), 8 * N_ME_STATES);
        let mut copy_values = values.clone();
        let mut copy = Plant::initialize(&vars, &mut copy_values).expect("valid");
        copy.load_state(&bytes).expect("restore");
        for k in 300..400 {
            plant
                .do_step(&vars, &mut values, k as f64 * h, h)
                .expect("step");
            copy.do_step(&vars, &mut copy_values, k as f64 * h, h)
                .expect("step");
        }
        assert_eq!(values, copy_values);
        assert!(copy.load_state(&bytes[..80]).is_err());
    }

    /// seat_load_on_vehicle_* are the seat loads with the z-down signs, plus the static load
    /// when asked; the calculated parameters are the model's.
    #[test]
    fn vehicle_frame_loads_and_static_load() {
        let (description, vars) = describe_with_vars::<Plant>();
        for includes in [0.0, 1.0] {
            let mut values = description.start_values();
            values[vars.includes_static] = includes;
            let mut plant = Plant::initialize(&vars, &mut values).expect("valid");
            let m_t = Params::DEFAULT.m1 + Params::DEFAULT.m2 + Params::DEFAULT.m3;
            assert_eq!(values[vars.seated_mass], m_t);
            assert_eq!(values[vars.seated_mass + 1], -m_t * Params::DEFAULT.g);
            assert!(
                values[vars.seated_mass + 2] > 0.0,
                "the weight acts forward of P1"
            );
            for k in 0..50 {
                values[vars.inputs + 1] = 1e-3 * (k as f64 * 0.1).sin();
                values[vars.inputs + 4] = 1e-2 * (k as f64 * 0.1).cos();
                values[vars.inputs + 7] = 5.0;
                plant
                    .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                    .expect("step");
            }
            let seat = |a: usize| values[vars.outputs + 17 + a];
            let vehicle = |a: usize| values[vars.vehicle_loads + a];
            let static_z = includes * m_t * Params::DEFAULT.g;
            let static_my = includes * values[vars.seated_mass + 2];
            assert_eq!(vehicle(0), seat(0));
            assert_eq!(vehicle(1), -(seat(1) - includes * m_t * Params::DEFAULT.g));
            assert!((vehicle(1) - (-seat(1) + static_z)).abs() <= 1e-12 * static_z.max(1.0));
            assert_eq!(vehicle(2), -(seat(2) + static_my));
        }
    }

    #[test]
    fn a_seat_input_outside_its_two_modes_is_refused() {
        let (description, vars) = describe_with_vars::<Plant>();
        for bad in [0.0, 3.0] {
            let mut values = description.start_values();
            values[vars.seat_input] = bad;
            let e = Plant::initialize(&vars, &mut values).expect_err("refused");
            assert!(e.contains("seat_input"), "{e}");
        }
    }

    /// The run-time chosen (AVX where available) step is bit-identical to the baseline one.
    #[test]
    fn wide_step_is_bit_identical_to_the_baseline() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        let mut wide_sim = PlantSimulator::new(model.clone());
        let mut base_sim = PlantSimulator::new(model);
        for k in 0..500 {
            let t = k as f64 * 1e-3;
            let v = InputVec::from_fn(|i, _| {
                let w = (i + 1) as f64 * 3.7;
                if i < 6 {
                    5e-3 * (w * t).sin()
                } else {
                    20.0 * (w * t).cos()
                }
            });
            let h = if k % 50 == 49 { 2e-3 } else { 1e-3 };
            let a = wide::step_checked(&mut wide_sim, &v, h).expect("finite");
            let b = base_sim.step_checked(&v, h).expect("finite");
            for i in 0..5 {
                assert_eq!(a[i].to_bits(), b[i].to_bits(), "q'' {i} at step {k}");
            }
            for i in 0..10 {
                assert_eq!(
                    wide_sim.x[i].to_bits(),
                    base_sim.x[i].to_bits(),
                    "x {i} at step {k}"
                );
            }
        }
    }
}
