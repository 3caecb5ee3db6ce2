//! The `SeatedBody5DOF` plant FMU: the 5-DOF seated human body of SPEC.md as an FMI 2.0
//! Co-Simulation FMU.
//!
//! This crate is only the variable table and a thin [`Model`] implementation over
//! [`seatvib_model::PlantSimulator`]; the FMI API is `seatvib-fmi2`'s, the math is
//! `seatvib-model`'s. Built as a cdylib it is the FMU binary; as an rlib it gives the
//! modelDescription writer the table ([`description`]) and the documentation prose
//! ([`documentation_html`]).

use seatvib_fmi2::{
    Capabilities, DefaultExperiment, Known, Model, ModelInfo, TableBuilder, Unknown,
    Variable as Var,
};
use seatvib_model::{
    HeadPoint, InputVec, LinearModel, Params, PlantSimulator, Vec10, Vec5, HEAD_POINT_PARAMETERS,
    N_PARAMS, PARAMETERS,
};

/// Names, units, display units and descriptions of the nine inputs, in the order of the
/// model's input vector v = [xs, zs, thetas, xs', zs', thetas', Fx, Fz, My].
const INPUTS: [(&str, &str, Option<&str>, &str); 9] = [
    (
        "seat_x",
        "m",
        Some("mm"),
        "Seat fore-and-aft displacement at O (forward +)",
    ),
    (
        "seat_z",
        "m",
        Some("mm"),
        "Seat vertical displacement at O (up +)",
    ),
    (
        "seat_pitch",
        "rad",
        Some("deg"),
        "Seat pitch about O (forward lean +)",
    ),
    (
        "seat_vx",
        "m/s",
        None,
        "Seat fore-and-aft velocity (derivative of seat_x)",
    ),
    (
        "seat_vz",
        "m/s",
        None,
        "Seat vertical velocity (derivative of seat_z)",
    ),
    (
        "seat_pitch_rate",
        "rad/s",
        None,
        "Seat pitch rate (derivative of seat_pitch)",
    ),
    (
        "Fx",
        "N",
        None,
        "Actuator fore-and-aft force on body 1 at P1 (reaction on the seat)",
    ),
    (
        "Fz",
        "N",
        None,
        "Actuator vertical force on body 1 at P1 (reaction on the seat)",
    ),
    (
        "My",
        "N.m",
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
}

/// Number of outputs (one block of value references, see [`PlantVars`]).
const N_OUTPUTS: usize = 20;

/// The plant model behind the FMU.
#[derive(Clone, Debug)]
pub struct Plant {
    sim: PlantSimulator,
    /// Where on the head `head_ax`, `head_az` are taken (default: the centre G2).
    head_point: HeadPoint,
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
    }
}

impl Model for Plant {
    type Vars = PlantVars;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SeatedBody5DOF",
        description: "5-DOF seated human body (femur/pelvis/vertebra, head, viscera) in the \
                      sagittal plane: seat motion and actuator loads in, body motion and seat \
                      loads out. Linearised about static equilibrium, exact zero-order-hold \
                      stepping.",
        version: env!("CARGO_PKG_VERSION"),
        author: "seatvib developers",
        license: "MIT OR Apache-2.0",
        copyright: "seatvib developers",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
        },
        enum_types: &[],
    };

    const CAPABILITIES: Capabilities = Capabilities {
        model_exchange: true,
        directional_derivatives: true,
        ..Capabilities::CO_SIMULATION
    };

    /// The ten states x = [q; q'] are the outputs x1 .. s3_dot.
    fn state_vars(vars: &PlantVars) -> Vec<usize> {
        (vars.outputs..vars.outputs + 10).collect()
    }

    /// der(q) = q' (the outputs x1_dot ..), der(q') = q'' (the outputs x1_ddot ..).
    fn derivative_vars(vars: &PlantVars) -> Vec<usize> {
        (vars.outputs + 5..vars.outputs + 15).collect()
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.sim.x.as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.sim.x.as_mut_slice().copy_from_slice(x);
    }

    fn derivatives(&self, vars: &PlantVars, values: &[f64], _t: f64, dx: &mut [f64]) {
        let v = Self::input_vector(vars, values);
        let qdd = self.sim.accelerations(&v);
        dx[..5].copy_from_slice(&self.sim.x.as_slice()[5..]);
        dx[5..].copy_from_slice(qdd.as_slice());
    }

    fn partial(&self, vars: &PlantVars, unknown: Unknown, known: Known) -> Option<f64> {
        let m = self.sim.model();
        // The row of x' = A x + B v, or of an output y = C x + D v.
        let input = |vr: usize| vr.checked_sub(vars.inputs).filter(|&i| i < 9);
        let state_row = |row: usize| -> Option<f64> {
            match known {
                Known::State(j) => (m.a[(row, j)] != 0.0 || row >= 5).then_some(m.a[(row, j)]),
                Known::Input(vr) => {
                    let i = input(vr)?;
                    (row >= 5).then_some(m.b[(row, i)])
                }
            }
        };
        let output = match unknown {
            Unknown::Derivative(i) => return state_row(i),
            Unknown::Output(vr) => vr.checked_sub(vars.outputs).filter(|&o| o < N_OUTPUTS)?,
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
            // seat loads: k (x - xs) + c (x' - xs') - F, per axis a = 0, 1, 2.
            _ => {
                let a = output - 17;
                let p = &m.params;
                let (k, c) = [(p.kx, p.cx), (p.kz, p.cz), (p.ktheta, p.ctheta)][a];
                match known {
                    Known::State(j) if j == a => Some(k),
                    Known::State(j) if j == a + 5 => Some(c),
                    Known::Input(vr) => match input(vr)? {
                        i if i == a => Some(-k),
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
                "seat_Fx",
                Some("N"),
                "Fore-and-aft force of the body on the seat at O: kx (x1-xs) + cx (x1'-xs') - Fx",
            )
            .with_dependencies(&[seat(0), seat(3), seat(6)]),
        );
        t.add(
            Var::output(
                "seat_Fz",
                Some("N"),
                "Vertical force of the body on the seat at O, dynamic part (without the weight \
                 m_t g): kz (z1-zs) + cz (z1'-zs') - Fz",
            )
            .with_dependencies(&[seat(1), seat(4), seat(7)]),
        );
        t.add(
            Var::output(
                "seat_My",
                Some("N.m"),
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
        PlantVars {
            params,
            inputs,
            outputs: positions,
            head_point,
        }
    }

    fn initialize(vars: &PlantVars, values: &mut [f64]) -> Result<Self, String> {
        let mut array = [0.0; N_PARAMS];
        array.copy_from_slice(&values[vars.params..vars.params + N_PARAMS]);
        let params = Params::from_array(&array);
        let model = LinearModel::new(&params).map_err(|e| e.to_string())?;
        let mut offsets = [0.0; 2];
        offsets.copy_from_slice(&values[vars.head_point..vars.head_point + 2]);
        let plant = Plant {
            sim: PlantSimulator::new(model),
            head_point: HeadPoint::from_array(&offsets)?,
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

    fn save_state(&self, out: &mut Vec<u8>) {
        for s in self.sim.x.iter() {
            out.extend_from_slice(&s.to_le_bytes());
        }
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() != 80 {
            return Err(format!(
                "plant state must be 80 bytes (10 f64), got {}",
                bytes.len()
            ));
        }
        let mut x = Vec10::zeros();
        for (i, chunk) in bytes.chunks_exact(8).enumerate() {
            let value = f64::from_le_bytes(chunk.try_into().expect("8 bytes"));
            if !value.is_finite() {
                return Err(format!("plant state entry {i} is not finite"));
            }
            x[i] = value;
        }
        self.sim.set_state(x);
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

seatvib_fmi2::export_fmu!(Plant);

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
         match ISO 5982 seat-to-head transmissibility.</p>\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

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
