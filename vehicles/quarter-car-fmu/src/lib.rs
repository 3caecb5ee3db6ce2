//! The `QuarterCarSeat` vehicle FMU: a quarter car with a suspended seat frame and a built-in
//! road, as an FMI 2.0 Co-Simulation FMU meeting seatvib's seat port.
//!
//! This crate is only the variable table and a thin [`Model`] implementation over
//! [`seatvib_vehicle::QuarterCarSimulator`]; the FMI API is `seatvib-fmi`'s, the math and the
//! road are `seatvib-vehicle`'s. Built as a cdylib it is the FMU binary; as an rlib it gives
//! the modelDescription writer the table ([`description`]) and the documentation prose
//! ([`documentation_html`]).
//!
//! The seat port: outputs `seat_x seat_z seat_pitch seat_vx seat_vz seat_pitch_rate` (the
//! plant's seat inputs; states, no direct feedthrough) and `seat_ax seat_az seat_pitch_acc`
//! (absolute seat accelerations; seat_az feeds through from seat_Fz), inputs `seat_Fx seat_Fz
//! seat_My` (the plant's seat-load outputs).

use seatvib_fmi::{
    Capabilities, DefaultExperiment, EnumType, Known, Model, ModelInfo, TableBuilder, Unknown,
    VarType, Variable as Var,
};
use seatvib_fmu_shared::ports;
use seatvib_vehicle::doc::{parameter_table_rows, road_section_html};
use seatvib_vehicle::{
    ParamKind, ParamSpec, QuarterCarParams, QuarterCarSimulator, QuarterCarState, RoadParams,
    SeatLoads, N_QUARTER_CAR_PARAMS, N_ROAD_PARAMS, QUARTER_CAR_PARAMETERS, QUARTER_CAR_STATES,
    ROAD_CLASS_ITEMS, ROAD_CLASS_TYPE, ROAD_MODE_ITEMS, ROAD_MODE_TYPE, ROAD_PARAMETERS,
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

/// The output block, in value-reference order: (name, unit, description).
const OUTPUTS: [(&str, &str, &str); 15] = [
    (
        ports::SEAT_X.name,
        ports::SEAT_X.unit,
        "Seat fore-and-aft displacement (always 0: no fore-and-aft freedom)",
    ),
    (
        ports::SEAT_Z.name,
        ports::SEAT_Z.unit,
        "Seat vertical displacement (up +): the seat frame",
    ),
    (
        ports::SEAT_PITCH.name,
        ports::SEAT_PITCH.unit,
        "Seat pitch (always 0: no pitch freedom)",
    ),
    (
        ports::SEAT_VX.name,
        ports::SEAT_VX.unit,
        "Seat fore-and-aft velocity (always 0)",
    ),
    (
        ports::SEAT_VZ.name,
        ports::SEAT_VZ.unit,
        "Seat vertical velocity",
    ),
    (
        ports::SEAT_PITCH_RATE.name,
        ports::SEAT_PITCH_RATE.unit,
        "Seat pitch rate (always 0)",
    ),
    (
        ports::SEAT_AX.name,
        ports::SEAT_AX.unit,
        "Absolute seat fore-and-aft acceleration (always 0)",
    ),
    (
        ports::SEAT_AZ.name,
        ports::SEAT_AZ.unit,
        "Absolute seat vertical acceleration (without g; feeds through from seat_Fz)",
    ),
    (
        ports::SEAT_PITCH_ACC.name,
        ports::SEAT_PITCH_ACC.unit,
        "Seat pitch acceleration (always 0)",
    ),
    (
        "road_z_front",
        "m",
        "Road height under the tyre (generated, or road_z in external mode)",
    ),
    (
        "sprung_z",
        "m",
        "Sprung mass (cab floor) vertical displacement",
    ),
    ("unsprung_z", "m", "Unsprung mass vertical displacement"),
    (
        "sprung_az",
        "m/s2",
        "Absolute sprung mass vertical acceleration",
    ),
    (
        "suspension_deflection",
        "m",
        "Suspension deflection sprung_z - unsprung_z (extension +)",
    ),
    (
        "seat_suspension_deflection",
        "m",
        "Seat suspension deflection seat_z - sprung_z (extension +)",
    ),
];

/// Value references of the quarter-car FMU's variables (each the first of a block).
#[derive(Clone, Debug)]
pub struct QuarterCarVars {
    vehicle_params: usize,
    road_params: usize,
    seat_fx: usize,
    seat_fz: usize,
    seat_my: usize,
    road_z: usize,
    outputs: usize,
    road_gd_n0: usize,
    road_rms: usize,
    /// Model Exchange: the rates and the acceleration of the states that are no outputs.
    unsprung_vz: usize,
    sprung_vz: usize,
    unsprung_az: usize,
}

/// Positions in the output block (see [`OUTPUTS`]).
const SEAT_Z: usize = 1;
const SEAT_VZ: usize = 4;
const SEAT_AZ: usize = 7;
const SPRUNG_Z: usize = 10;
const UNSPRUNG_Z: usize = 11;
const SPRUNG_AZ: usize = 12;

/// The quarter-car model behind the FMU.
#[derive(Clone, Debug)]
pub struct QuarterCarSeat {
    sim: QuarterCarSimulator,
}

impl QuarterCarSeat {
    fn loads(vars: &QuarterCarVars, values: &[f64]) -> SeatLoads {
        SeatLoads {
            fx: values[vars.seat_fx],
            fz: values[vars.seat_fz],
            my: values[vars.seat_my],
        }
    }

    /// The output block as the linear function of the state `x`, its derivative `xd` and the
    /// road height (the seat motion of [`QuarterCarSimulator::seat_motion`]: seat_z = z_f,
    /// seat_vz = z_f', seat_az = z_f''; the fore-and-aft and pitch entries are 0).
    fn output_block(x: &QuarterCarState, xd: &QuarterCarState, road: f64) -> [f64; 15] {
        [
            0.0,
            x[2],
            0.0,
            0.0,
            x[5],
            0.0,
            0.0,
            xd[5],
            0.0,
            road,
            x[1],
            x[0],
            xd[4],
            x[1] - x[0],
            x[2] - x[1],
        ]
    }

    fn write_outputs(&self, vars: &QuarterCarVars, values: &mut [f64], t: f64) {
        let loads = Self::loads(vars, values);
        let external = values[vars.road_z];
        let x = self.sim.state();
        let xd = self.sim.derivative(t, &loads, external);
        let out = Self::output_block(x, &xd, self.sim.road_height(t, external));
        values[vars.outputs..vars.outputs + OUTPUTS.len()].copy_from_slice(&out);
        values[vars.unsprung_vz] = x[3];
        values[vars.sprung_vz] = x[4];
        values[vars.unsprung_az] = xd[3];
    }
}

/// The enumeration types the variables use.
const ENUM_TYPES: &[&EnumType] = &[&ROAD_MODE, &ROAD_CLASS];

impl Model for QuarterCarSeat {
    type Vars = QuarterCarVars;

    const INFO: ModelInfo = seatvib_fmu_shared::model_info(
        "QuarterCarSeat",
        "Quarter car (unsprung mass on the tyre, sprung cab floor on the \
                      suspension, seat frame on a seat suspension) on a built-in road (ISO \
                      8608 class A-H, sine, half-cosine bump or external input): the \
                      occupant's seat load in, the seat motion out (seatvib seat port). \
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

    /// x = [z_u, z_s, z_f, z_u', z_s', z_f']: unsprung_z, sprung_z, seat_z, unsprung_vz,
    /// sprung_vz, seat_vz.
    fn state_vars(v: &QuarterCarVars) -> Vec<usize> {
        let o = v.outputs;
        vec![
            o + UNSPRUNG_Z,
            o + SPRUNG_Z,
            o + SEAT_Z,
            v.unsprung_vz,
            v.sprung_vz,
            o + SEAT_VZ,
        ]
    }

    /// x' = [z_u', z_s', z_f', z_u'', z_s'', z_f'']: unsprung_vz, sprung_vz, seat_vz,
    /// unsprung_az, sprung_az, seat_az.
    fn derivative_vars(v: &QuarterCarVars) -> Vec<usize> {
        let o = v.outputs;
        vec![
            v.unsprung_vz,
            v.sprung_vz,
            o + SEAT_VZ,
            v.unsprung_az,
            o + SPRUNG_AZ,
            o + SEAT_AZ,
        ]
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.sim.state().as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.sim.set_state(QuarterCarState::from_column_slice(x));
    }

    /// x' = A x + B [r(t), seat_Fz] with the built-in road at `t` (or the input road_z).
    fn derivatives(&self, vars: &QuarterCarVars, values: &[f64], t: f64, dx: &mut [f64]) {
        let xd = self
            .sim
            .derivative(t, &Self::loads(vars, values), values[vars.road_z]);
        dx.copy_from_slice(xd.as_slice());
    }

    /// Exact partials from A and B: the known's column (e_j, A e_j, no road) for state j,
    /// (0, B e_i, road) for an input; the unknown's entry of the (linear) outputs or of x'.
    /// `None` where the partial is 0 (ModelStructure lists the nonzero ones).
    fn partial(&self, vars: &QuarterCarVars, unknown: Unknown, known: Known) -> Option<f64> {
        let (a, b) = (self.sim.system().a(), self.sim.system().b());
        let mut x = QuarterCarState::zeros();
        let (xd, road) = match known {
            Known::State(j) => {
                x[j] = 1.0;
                (a.column(j).into_owned(), 0.0)
            }
            Known::Input(vr) if vr == vars.seat_fz => (b.column(1).into_owned(), 0.0),
            Known::Input(vr) if vr == vars.road_z && self.sim.road().is_external() => {
                (b.column(0).into_owned(), 1.0)
            }
            Known::Input(_) => return None,
        };
        let value = match unknown {
            Unknown::Derivative(i) => xd[i],
            Unknown::Output(vr) => {
                let o = vr
                    .checked_sub(vars.outputs)
                    .filter(|&o| o < OUTPUTS.len())?;
                Self::output_block(&x, &xd, road)[o]
            }
        };
        (value != 0.0).then_some(value)
    }

    fn declare(t: &mut TableBuilder) -> QuarterCarVars {
        let vehicle_params = t.add_all(QUARTER_CAR_PARAMETERS.iter().map(parameter));
        let road_params = t.add_all(ROAD_PARAMETERS.iter().map(parameter));
        let seat_fx = t.add(Var::input(
            ports::SEAT_FX.name,
            0.0,
            Some(ports::SEAT_FX.unit),
            "Occupant's fore-and-aft load on the seat (plant output seat_Fx); accepted, not \
             used: a quarter car has no fore-and-aft freedom",
        ));
        let seat_fz = t.add(Var::input(
            ports::SEAT_FZ.name,
            0.0,
            Some(ports::SEAT_FZ.unit),
            "Occupant's dynamic vertical load on the seat along +Z (plant output seat_Fz); \
             acts on the seat frame",
        ));
        let seat_my = t.add(Var::input(
            ports::SEAT_MY.name,
            0.0,
            Some(ports::SEAT_MY.unit),
            "Occupant's pitch moment on the seat (plant output seat_My); accepted, not used: \
             a quarter car has no pitch freedom",
        ));
        let road_z = t.add(
            Var::input(
                "road_z",
                0.0,
                Some("m"),
                "External mode: road height under the tyre (held over each step)",
            )
            .with_display_unit("mm"),
        );
        let outputs = t.add_all(OUTPUTS.iter().map(|&(name, unit, description)| {
            let var = Var::output(name, Some(unit), description);
            let var = if name == ports::SEAT_AZ.name {
                var.with_dependencies(&[seat_fz])
            } else if name == "road_z_front" {
                var.with_dependencies(&[road_z])
            } else {
                var
            };
            match unit {
                "m" => var.with_display_unit("mm"),
                "rad" => var.with_display_unit("deg"),
                "m/s2" => var.with_display_unit("g"),
                _ => var,
            }
        }));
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
        let unsprung_vz = t.add(Var::local(
            "unsprung_vz",
            Some("m/s"),
            "Unsprung mass vertical velocity (a continuous state in Model Exchange)",
        ));
        let sprung_vz = t.add(Var::local(
            "sprung_vz",
            Some("m/s"),
            "Sprung mass vertical velocity (a continuous state in Model Exchange)",
        ));
        let unsprung_az = t.add(
            Var::local(
                "unsprung_az",
                Some("m/s2"),
                "Absolute unsprung mass vertical acceleration (the derivative of unsprung_vz)",
            )
            .with_dependencies(&[road_z]),
        );
        QuarterCarVars {
            unsprung_vz,
            sprung_vz,
            unsprung_az,
            vehicle_params,
            road_params,
            seat_fx,
            seat_fz,
            seat_my,
            road_z,
            outputs,
            road_gd_n0,
            road_rms,
        }
    }

    fn initialize(vars: &QuarterCarVars, values: &mut [f64]) -> Result<Self, String> {
        let vehicle: &[f64; N_QUARTER_CAR_PARAMS] = values
            [vars.vehicle_params..vars.vehicle_params + N_QUARTER_CAR_PARAMS]
            .try_into()
            .expect("the vehicle parameter block");
        let road: &[f64; N_ROAD_PARAMS] = values
            [vars.road_params..vars.road_params + N_ROAD_PARAMS]
            .try_into()
            .expect("the road parameter block");
        let vehicle = QuarterCarParams::from_values(vehicle).map_err(|e| e.to_string())?;
        let road = RoadParams::from_values(road).map_err(|e| e.to_string())?;
        let sim = QuarterCarSimulator::new(&vehicle, &road).map_err(|e| e.to_string())?;
        values[vars.road_gd_n0] = road.class.gd_n0();
        values[vars.road_rms] = road.iso8608_rms();
        let model = QuarterCarSeat { sim };
        model.write_outputs(vars, values, 0.0);
        Ok(model)
    }

    fn calculate_outputs(&mut self, vars: &QuarterCarVars, values: &mut [f64], t: f64) {
        self.write_outputs(vars, values, t);
    }

    fn do_step(
        &mut self,
        vars: &QuarterCarVars,
        values: &mut [f64],
        t: f64,
        h: f64,
    ) -> Result<(), String> {
        let loads = Self::loads(vars, values);
        let before = *self.sim.state();
        self.sim.step(t, h, &loads, values[vars.road_z]);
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
        let numbers: [f64; QUARTER_CAR_STATES] = seatvib_fmu_shared::state::load_f64s(
            bytes,
            "quarter-car",
            &format!("{QUARTER_CAR_STATES} states, f64; the time is the FMU's"),
        )?;
        let x = QuarterCarState::from_column_slice(&numbers);
        self.sim.set_state(x);
        Ok(())
    }
}

seatvib_fmi::export_fmu!(QuarterCarSeat);

/// The OSP-IS variable groups (rendered to `<ID>_OspModelDescription.xml`).
pub mod osp;

/// Model-specific documentation for documentation/index.html: conventions, the seat port,
/// the equations, the road, the parameters with their defaults and where they come from.
pub fn documentation_html() -> String {
    format!(
        "<h2>Conventions and the seat port</h2>\n<p>docs/model.md section 1 signs: X forward, Z up, \
         pitch about +Y positive for a forward lean. All states are perturbations from the \
         static equilibrium in which the occupant's weight is carried. Outputs seat_x, seat_z, \
         seat_pitch, seat_vx, seat_vz, seat_pitch_rate (wire to the plant's inputs of the same \
         names) are states: they do not depend directly on any input, so vehicle -&gt; plant \
         -&gt; controller has no algebraic loop. seat_ax, seat_az, seat_pitch_acc are the \
         absolute seat accelerations for ISO 2631 evaluation; seat_az depends directly on \
         seat_Fz (declared). Inputs seat_Fx, seat_Fz, seat_My are the occupant's dynamic load \
         on the seat (wire from the plant's outputs of the same names): seat_Fz is the force \
         of the body on the seat along +Z and acts on the seat frame. A quarter car has no \
         fore-and-aft or pitch freedom: seat_x, seat_pitch and their rates and accelerations \
         are 0, and seat_Fx and seat_My are accepted but not used.</p>\n\
         <h2>Model</h2>\n<p>Unsprung mass m_u on the tyre spring k_t (point contact, no tyre \
         damping), sprung mass m_s (cab floor) on the suspension k_s, c_s, seat frame m_f on \
         the seat suspension k_f, c_f:</p>\n<pre>\n\
         m_u z_u'' = k_t (r - z_u) - k_s (z_u - z_s) - c_s (z_u' - z_s')\n\
         m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s') - k_f (z_s - z_f) - c_f (z_s' - z_f')\n\
         m_f z_f'' = k_f (z_s - z_f) + c_f (z_s' - z_f') + seat_Fz\n</pre>\n\
         <p>seat_z = z_f. Static check: a constant seat_Fz = F moves the seat by \
         F (1/k_t + 1/k_s + 1/k_f).</p>\n\
         <h2>Seat suspension</h2>\n<p>The default seat mount is stiff (seat frame 10 kg on \
         1e6 N/m and 2000 N s/m: a mode near 50 Hz, damping ratio about 0.3), so the seat moves \
         with the sprung mass below about 20 Hz: the set-up of docs/controller.md B6 (the body on \
         the sprung mass of the 300 kg / 40 kg quarter car). For a typical passive suspension \
         seat set seat_mass = 15 kg, seat_stiffness = 8000 N/m, seat_damping = 400 N s/m \
         (about 1.5 Hz with a 75 kg occupant, damping ratio about 0.25; assumed order of \
         magnitude of a mechanical truck seat, not a sourced product). In co-simulation with \
         the seated body the occupant's load is held over each communication step, and on the \
         light seat frame this shows most in the unweighted seat_az: measured on the class C \
         road at 20 m/s (rms over 2-12 s, default parameters, Gauss-Seidel vehicle then \
         plant) 1.60, 1.49, 1.43, 1.40 m/s2 at h = 2, 1, 0.5, 0.25 ms (first order in h), \
         while the sprung-mass rms changes by 0.2 % between 1 and 0.25 ms.</p>\n\
         {road}\
         <h2>Parameters and where the defaults come from</h2>\n\
         <table><tr><th>name</th><th>default</th><th>unit</th><th>description</th>\
         <th>source</th></tr>\n{vehicle}{road_rows}</table>\n\
         <h2>Refused parameter sets</h2><p>At fmi2ExitInitializationMode: masses and \
         stiffnesses must be finite and &gt; 0, dampings finite and &gt;= 0; road_mode and \
         road_class must be items of their types; speed finite and &gt; 0 in iso8608 and bump \
         modes; 0 &lt; n_min &lt; n_max; road_lines_per_octave 1..1024 (at most 20000 lines); \
         road_fade_in_length, bump_position, sine_frequency &gt;= 0; bump_length &gt; 0. A \
         refused set returns fmi2Error with a message naming the parameter; the instance stays \
         in initialization mode.</p>\n",
        road = road_section_html("the tyre"),
        vehicle = parameter_table_rows(&QUARTER_CAR_PARAMETERS),
        road_rows = parameter_table_rows(&ROAD_PARAMETERS),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use seatvib_fmi::{describe_with_vars, Causality};

    fn start_values() -> (QuarterCarVars, Vec<f64>) {
        let (description, vars) = describe_with_vars::<QuarterCarSeat>();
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
        for (name, unit) in [("seat_Fx", "N"), ("seat_Fz", "N"), ("seat_My", "N.m")] {
            assert_eq!(var(name).causality, Causality::Input);
            assert_eq!(var(name).unit, Some(unit));
        }
        assert_eq!(var("seat_az").depends_on, vec![vr("seat_Fz")]);
        assert!(var("seat_ax").depends_on.is_empty());
        assert_eq!(var("road_z_front").depends_on, vec![vr("road_z")]);
        assert_eq!(desc.info.model_identifier, "QuarterCarSeat");
        let mut names: Vec<_> = desc.variables.iter().map(|v| v.name.clone()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), desc.variables.len(), "names are unique");
    }

    #[test]
    fn default_model_runs_the_class_c_road_through_the_model_interface() {
        let (vars, mut values) = start_values();
        let mut model = QuarterCarSeat::initialize(&vars, &mut values).expect("defaults valid");
        assert_eq!(values[vr("road_Gd_n0")], 256e-6);
        assert!((values[vr("road_rms")] - 0.015_22).abs() < 1e-4);
        let h = 1e-3;
        let (mut sum_sq, mut sprung_sq, mut n) = (0.0, 0.0, 0);
        for k in 0..10_000 {
            model
                .do_step(&vars, &mut values, k as f64 * h, h)
                .expect("step");
            if k >= 2_000 {
                sum_sq += values[vr("seat_az")].powi(2);
                sprung_sq += values[vr("sprung_az")].powi(2);
                n += 1;
            }
            assert_eq!(values[vr("seat_x")], 0.0);
            assert_eq!(values[vr("seat_pitch")], 0.0);
        }
        let rms = (sum_sq / n as f64).sqrt();
        let sprung_rms = (sprung_sq / n as f64).sqrt();
        println!(
            "class C, 20 m/s, unweighted rms over 2-10 s: seat_az {rms:.3} m/s2, sprung_az \
             {sprung_rms:.3} m/s2"
        );
        assert!(rms > 0.2 && rms < 3.0, "{rms}");
        // The seat follows the sprung mass closely with the stiff default mount.
        assert!(values[vr("seat_suspension_deflection")].abs() < 1e-4);
    }

    #[test]
    fn constant_seat_load_gives_the_series_static_deflection() {
        let (vars, mut values) = start_values();
        values[vr("road_mode")] = 4.0; // external
        let mut model = QuarterCarSeat::initialize(&vars, &mut values).expect("valid");
        values[vr("seat_Fz")] = 500.0;
        for k in 0..40 {
            model
                .do_step(&vars, &mut values, k as f64 * 0.5, 0.5)
                .expect("step");
        }
        let expected = 500.0 * (1.0 / 2e5 + 1.0 / 2e4 + 1.0 / 1e6);
        assert!((values[vr("seat_z")] - expected).abs() < 1e-9 * expected);
        assert!(values[vr("seat_az")].abs() < 1e-6);
    }

    #[test]
    fn external_road_moves_the_car_and_is_reported() {
        let (vars, mut values) = start_values();
        values[vr("road_mode")] = 4.0;
        let mut model = QuarterCarSeat::initialize(&vars, &mut values).expect("valid");
        values[vr("road_z")] = 0.02;
        model.calculate_outputs(&vars, &mut values, 0.0);
        assert_eq!(values[vr("road_z_front")], 0.02);
        for k in 0..20 {
            model
                .do_step(&vars, &mut values, k as f64 * 1.0, 1.0)
                .expect("step");
        }
        assert!((values[vr("seat_z")] - 0.02).abs() < 1e-9);
    }

    #[test]
    fn saved_state_restores_the_trajectory() {
        let (vars, mut values) = start_values();
        let mut model = QuarterCarSeat::initialize(&vars, &mut values).expect("valid");
        for k in 0..500 {
            model
                .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                .expect("step");
        }
        let mut bytes = Vec::new();
        model.save_state(&mut bytes);
        let mut copy_values = values.clone();
        let mut copy = QuarterCarSeat::initialize(&vars, &mut copy_values).expect("valid");
        copy.load_state(&bytes).expect("restore");
        for k in 500..1000 {
            model
                .do_step(&vars, &mut values, k as f64 * 1e-3, 1e-3)
                .expect("step");
            copy.do_step(&vars, &mut copy_values, k as f64 * 1e-3, 1e-3)
                .expect("step");
        }
        assert_eq!(values, copy_values);
        assert!(copy.load_state(&bytes[..10]).is_err());
    }

    #[test]
    fn bad_parameters_are_refused_naming_the_parameter() {
        for (name, value) in [
            ("sprung_mass", 0.0),
            ("unsprung_mass", -1.0),
            ("seat_mass", 0.0),
            ("speed", 0.0),
            ("n_min", 5.0),
            ("road_class", 9.0),
            ("road_class", 0.0),
            ("road_mode", 7.0),
        ] {
            let (vars, mut values) = start_values();
            values[vr(name)] = value;
            let e = QuarterCarSeat::initialize(&vars, &mut values).expect_err(name);
            assert!(e.contains(name), "{name}: {e}");
        }
        // speed <= 0 in bump mode refused, accepted in sine mode.
        let (vars, mut values) = start_values();
        values[vr("speed")] = -1.0;
        values[vr("road_mode")] = 3.0;
        assert!(QuarterCarSeat::initialize(&vars, &mut values).is_err());
        values[vr("road_mode")] = 2.0;
        assert!(QuarterCarSeat::initialize(&vars, &mut values).is_ok());
    }

    #[test]
    fn documentation_lists_every_parameter() {
        let html = documentation_html();
        for p in QUARTER_CAR_PARAMETERS.iter().chain(ROAD_PARAMETERS.iter()) {
            assert!(html.contains(&format!("<td>{}</td>", p.name)), "{}", p.name);
        }
    }
}
