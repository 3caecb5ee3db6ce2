//! The `PolePlacementController` FMU: the multivariable pole-placement controller of
//! docs/controller.md as an FMI 2.0 Co-Simulation FMU.
//!
//! This crate is only the variable table and a thin [`Model`] implementation: the gain is
//! designed at initialisation by `seatvib-control` from the controller's own copy of the plant
//! parameters (set both FMUs alike, or differently to model a mismatch); each step evaluates
//! u = -Kp (q - T ub) - Kv q' with per-axis saturation. The FMI API is `seatvib-fmi`'s.

mod observer;

use observer::{Observer, ObserverVars};
use seatvib_control::{design, optimised_design, rule_poles, ControlLaw, Placement, PoleSpec};
use seatvib_fmi::{
    Capabilities, DefaultExperiment, EnumType, Known, Model, ModelInfo, TableBuilder, Unknown,
    VarType, Variability, Variable as Var,
};
use seatvib_fmu_shared::ports;
use seatvib_model::{Complex, LinearModel, Params, N_PARAMS, PARAMETERS};

mod saturation;
use saturation::Branches;

static POLE_MODE: EnumType = EnumType {
    name: "PoleMode",
    items: &[
        (
            "rule",
            "wn_i = pole_scale |lambda_i|, damping pole_damping (docs/controller.md section 3)",
        ),
        ("explicit", "the ten poles pole_re[i] + j pole_im[i]"),
        (
            "optimised",
            "a fixed gain minimising the B6 comfort under B7's actuator limits, designed on \
             the default occupant (scripts/generate/optimise_design.py); its poles are reported",
        ),
    ],
};

static PLACEMENT: EnumType = EnumType {
    name: "Placement",
    items: &[
        (
            "modal",
            "keep the body's damped mode shapes (docs/controller.md section 4; default)",
        ),
        (
            "robust",
            "best-conditioned eigenvectors, Tits-Yang class (for comparison)",
        ),
    ],
};

const STATE_NAMES: [(&str, &str); 10] = [
    ("x1", "m"),
    ("z1", "m"),
    ("theta1", "rad"),
    ("theta2", "rad"),
    ("s3", "m"),
    ("x1_dot", "m/s"),
    ("z1_dot", "m/s"),
    ("theta1_dot", "rad/s"),
    ("theta2_dot", "rad/s"),
    ("s3_dot", "m/s"),
];

const SEAT_NAMES: [(&str, &str, &str); 3] = [
    (
        ports::SEAT_X.name,
        ports::SEAT_X.unit,
        "Seat fore-and-aft displacement (the plant's input seat_x)",
    ),
    (
        ports::SEAT_Z.name,
        ports::SEAT_Z.unit,
        "Seat vertical displacement (the plant's input seat_z)",
    ),
    (
        ports::SEAT_PITCH.name,
        ports::SEAT_PITCH.unit,
        "Seat pitch (the plant's input seat_pitch)",
    ),
];

const ACTUATORS: [(&str, &str, &str); 3] = [
    (
        ports::ACTUATOR_FX.name,
        ports::ACTUATOR_FX.unit,
        "Fore-and-aft actuator force on body 1 (wire to the plant's input Fx)",
    ),
    (
        ports::ACTUATOR_FZ.name,
        ports::ACTUATOR_FZ.unit,
        "Vertical actuator force on body 1 (wire to the plant's input Fz)",
    ),
    (
        ports::ACTUATOR_MY.name,
        ports::ACTUATOR_MY.unit,
        "Pitch actuator moment on body 1 (wire to the plant's input My)",
    ),
];

/// Default actuator limit: large enough never to clip in the linear range.
const NO_LIMIT: f64 = 1e6;

/// The value references of the controller's variables (each the first of a block).
#[derive(Clone, Debug)]
pub struct ControllerVars {
    params: usize,
    pole_scale: usize,
    pole_damping: usize,
    pole_mode: usize,
    placement: usize,
    pole_re: usize,
    pole_im: usize,
    limits: usize,
    enabled: usize,
    states: usize,
    seat: usize,
    forces: usize,
    saturated: usize,
    gain: usize,
    cl_pole_re: usize,
    cl_pole_im: usize,
    observer: ObserverVars,
}

/// The controller model behind the FMU: the designed control law.
#[derive(Clone, Debug)]
pub struct Controller {
    law: ControlLaw,
    /// At the last evaluation: the controller was enabled, and which axes were clipped (the
    /// partial derivatives of a clipped or disabled axis are 0).
    enabled: bool,
    clipped: [bool; 3],
    /// ME: the saturation branches frozen between events (see [`saturation`]).
    branches: Branches,
    /// `feedback = observer`: the estimator (None: full-state feedback).
    observer: Option<Observer>,
}

/// Unit of gain entry (row, column): actuator unit per state unit.
fn gain_unit(row: usize, col: usize) -> &'static str {
    let moment = row == 2;
    let angle = matches!(col % 5, 2 | 3);
    let rate = col >= 5;
    match (moment, angle, rate) {
        (false, false, false) => "N/m",
        (false, true, false) => "N/rad",
        (false, false, true) => "N.s/m",
        (false, true, true) => "N.s/rad",
        (true, false, false) => "N.m/m",
        (true, true, false) => "N.m/rad",
        (true, false, true) => "N.m.s/m",
        (true, true, true) => "N.m.s/rad",
    }
}

impl Controller {
    fn evaluate(&mut self, v: &ControllerVars, values: &mut [f64], t: f64) {
        let enabled = values[v.enabled] != 0.0;
        // The limits are tunable: the law always uses the current ones (updated in place).
        self.law
            .limits
            .copy_from_slice(&values[v.limits..v.limits + 3]);
        let x = seatvib_model::Vec10::from_column_slice(&values[v.states..v.states + 10]);
        let seat = nalgebra_vector3(&values[v.seat..v.seat + 3]);
        if let Some(observer) = &self.observer {
            observer.write_estimates(&v.observer, values);
        }
        let (forces, clipped) = if !enabled {
            ([0.0; 3], [false; 3])
        } else if let Some(observer) = self.observer.as_mut() {
            observer.forces_at(&self.law, t)
        } else {
            self.branches.evaluate(&self.law, &x, &seat)
        };
        values[v.forces..v.forces + 3].copy_from_slice(&forces);
        self.enabled = enabled;
        self.clipped = clipped;
        for (i, &c) in clipped.iter().enumerate() {
            values[v.saturated + i] = f64::from(u8::from(c));
        }
    }
}

/// The switch, the plant state and the seat displacement from the value array.
fn inputs_of(
    v: &ControllerVars,
    values: &[f64],
) -> (bool, seatvib_model::Vec10, nalgebra::Vector3<f64>) {
    let x = seatvib_model::Vec10::from_column_slice(&values[v.states..v.states + 10]);
    (
        values[v.enabled] != 0.0,
        x,
        nalgebra_vector3(&values[v.seat..v.seat + 3]),
    )
}

/// The law with the current (tunable) limits.
fn with_limits(law: &ControlLaw, v: &ControllerVars, values: &[f64]) -> ControlLaw {
    let mut limits = [0.0; 3];
    limits.copy_from_slice(&values[v.limits..v.limits + 3]);
    ControlLaw { limits, ..*law }
}

fn nalgebra_vector3(s: &[f64]) -> nalgebra::Vector3<f64> {
    nalgebra::Vector3::new(s[0], s[1], s[2])
}

/// The enumeration types the variables use.
const ENUM_TYPES: &[&EnumType] = &[&POLE_MODE, &PLACEMENT, &observer::FEEDBACK];

impl Model for Controller {
    type Vars = ControllerVars;

    const INFO: ModelInfo = seatvib_fmu_shared::model_info(
        "PolePlacementController",
        "Multivariable pole-placement controller for the 5-DOF seated body: relative \
                      displacement and absolute velocity feedback from seat actuators (Fx, Fz, \
                      My), gain designed at initialisation by modal placement (docs/controller.md).",
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
        },
        ENUM_TYPES,
    );

    /// Model Exchange with no continuous states: the forces are a direct (static) function
    /// of the inputs. In ME the saturation is a discrete state with one event indicator per
    /// axis, z_i = limit_i - |unclipped u_i| ([`saturation`]): the branches and the
    /// `*_saturated` flags change only in event mode.
    const CAPABILITIES: Capabilities = Capabilities {
        model_exchange: true,
        directional_derivatives: true,
        event_indicators: saturation::N_INDICATORS,
        ..Capabilities::CO_SIMULATION
    };

    fn event_indicators(&self, v: &ControllerVars, values: &[f64], _t: f64, z: &mut [f64]) {
        let (enabled, x, seat) = inputs_of(v, values);
        Branches::indicators(&with_limits(&self.law, v, values), enabled, &x, &seat, z);
    }

    fn update_discrete_states(&mut self, v: &ControllerVars, values: &[f64], _t: f64) {
        let (enabled, x, seat) = inputs_of(v, values);
        let law = with_limits(&self.law, v, values);
        self.branches.update(&law, enabled, &x, &seat);
    }

    /// The observer is a discrete-time estimator that fmi2DoStep advances: in Model Exchange
    /// no step ever comes, so `feedback = observer` is refused there (full state is static and
    /// serves both interfaces).
    fn check_interface(
        &self,
        _v: &ControllerVars,
        _values: &[f64],
        interface: seatvib_fmi::machine::Interface,
    ) -> Result<(), String> {
        if self.observer.is_some() && interface == seatvib_fmi::machine::Interface::ModelExchange {
            return Err(
                "feedback = observer (2) is a discrete-time estimator advanced by \
                        fmi2DoStep, so it runs in Co-Simulation only; in Model Exchange use \
                        feedback = full_state (1)"
                    .to_string(),
            );
        }
        Ok(())
    }

    /// d force / d input of the law u = -K (x - [T s; 0]) (T: x1 <- xs, z1 <- zs, theta1 and
    /// theta2 <- thetas), 0 on an axis that is clipped or when the controller is disabled.
    fn partial(&self, v: &ControllerVars, unknown: Unknown, known: Known) -> Option<f64> {
        let Unknown::Output(out) = unknown else {
            return None;
        };
        let axis = out.checked_sub(v.forces).filter(|&i| i < 3)?;
        let Known::Input(input) = known else {
            return None;
        };
        // observer mode: the forces depend on the estimate only, on no input directly
        let active = self.enabled && !self.clipped[axis] && self.observer.is_none();
        let k = |col: usize| self.law.gain[(axis, col)];
        let value = if let Some(j) = input.checked_sub(v.states).filter(|&j| j < 10) {
            -k(j)
        } else {
            match input.checked_sub(v.seat).filter(|&j| j < 3)? {
                0 => k(0),
                1 => k(1),
                _ => k(2) + k(3),
            }
        };
        Some(if active { value } else { 0.0 })
    }

    fn declare(t: &mut TableBuilder) -> ControllerVars {
        let params = t.add_all(PARAMETERS.iter().map(|p| {
            Var::parameter(
                p.name,
                p.default,
                p.unit,
                format!("Design model: {}", p.description),
            )
        }));
        let pole_scale = t.add(
            Var::parameter(
                "pole_scale",
                1.2,
                None,
                "Pole rule: closed-loop natural frequency / open-loop |lambda_i|",
            )
            .with_range(Some(0.0), None),
        );
        let pole_damping = t.add(
            Var::parameter(
                "pole_damping",
                0.75,
                None,
                "Pole rule: closed-loop damping ratio",
            )
            .with_range(Some(0.0), Some(1.0)),
        );
        let pole_mode = t.add(
            Var::parameter(
                "pole_mode",
                1.0,
                None,
                "How the closed-loop poles are chosen",
            )
            .with_type(VarType::Enumeration(&POLE_MODE)),
        );
        let placement = t.add(
            Var::parameter(
                "placement",
                1.0,
                None,
                "Eigenvector choice of the placement",
            )
            .with_type(VarType::Enumeration(&PLACEMENT)),
        );
        // The explicit poles start at the default rule's poles of the default model.
        let default_poles = LinearModel::new(&Params::DEFAULT)
            .ok()
            .and_then(|m| rule_poles(&m, 1.2, 0.75).ok())
            .unwrap_or([Complex::new(-1.0, 1.0); 10]);
        let pole_re = t.add_all((0..10).map(|i| {
            Var::parameter(
                format!("pole_re[{}]", i + 1),
                default_poles[i].re,
                Some("1/s"),
                format!("Explicit pole {} (pole_mode = explicit): real part", i + 1),
            )
        }));
        let pole_im = t.add_all((0..10).map(|i| {
            Var::parameter(
                format!("pole_im[{}]", i + 1),
                default_poles[i].im,
                Some("1/s"),
                format!("Explicit pole {}: imaginary part", i + 1),
            )
        }));
        let limits = t.add_all(ACTUATORS.iter().map(|&(name, unit, _)| {
            Var::parameter(
                format!("{name}_max"),
                NO_LIMIT,
                Some(unit),
                format!("Actuator limit: |{name}| is clipped to this value (tunable)"),
            )
            .with_variability(Variability::Tunable)
            .with_range(Some(0.0), None)
        }));
        let enabled = t.add(
            Var::parameter(
                "enabled",
                1.0,
                None,
                "Controller on (true) or off (false: zero output); tunable between steps",
            )
            .with_type(VarType::Boolean)
            .with_variability(Variability::Tunable),
        );
        let states = t.add_all(STATE_NAMES.iter().map(|&(name, unit)| {
            let v = Var::input(
                name,
                0.0,
                Some(unit),
                format!("Plant state {name} (wire from the plant's output {name})"),
            );
            match unit {
                "m" => v.with_display_unit("mm"),
                "rad" => v.with_display_unit("deg"),
                _ => v,
            }
        }));
        let seat = t.add_all(
            SEAT_NAMES
                .iter()
                .map(|&(name, unit, description)| Var::input(name, 0.0, Some(unit), description)),
        );
        let inputs: Vec<usize> = (states..states + 10).chain(seat..seat + 3).collect();
        let forces = t.add_all(ACTUATORS.iter().map(|&(name, unit, description)| {
            Var::output(name, Some(unit), description).with_dependencies(&inputs)
        }));
        let saturated = t.add_all(ACTUATORS.iter().map(|&(name, _, _)| {
            Var::output(
                format!("{name}_saturated"),
                None,
                format!("{name} is clipped at {name}_max"),
            )
            .with_type(VarType::Boolean)
            .with_dependencies(&inputs)
        }));
        let gain = t.add_all((0..30).map(|k| {
            let (row, col) = (k / 10, k % 10);
            Var::calculated_parameter(
                format!("K[{},{}]", row + 1, col + 1),
                Some(gain_unit(row, col)),
                format!(
                    "Designed gain: {} per {} ({})",
                    ACTUATORS[row].0,
                    STATE_NAMES[col].0,
                    if col < 5 {
                        "relative to the rigid seat motion"
                    } else {
                        "absolute"
                    }
                ),
            )
        }));
        let cl_pole_re = t.add_all((0..10).map(|i| {
            Var::calculated_parameter(
                format!("cl_pole_re[{}]", i + 1),
                Some("1/s"),
                format!("Achieved closed-loop pole {}: real part", i + 1),
            )
        }));
        let cl_pole_im = t.add_all((0..10).map(|i| {
            Var::calculated_parameter(
                format!("cl_pole_im[{}]", i + 1),
                Some("1/s"),
                format!("Achieved closed-loop pole {}: imaginary part", i + 1),
            )
        }));
        let observer = observer::declare(t);
        ControllerVars {
            params,
            pole_scale,
            pole_damping,
            pole_mode,
            placement,
            pole_re,
            pole_im,
            limits,
            enabled,
            states,
            seat,
            forces,
            saturated,
            gain,
            cl_pole_re,
            cl_pole_im,
            observer,
        }
    }

    fn initialize(v: &ControllerVars, values: &mut [f64]) -> Result<Self, String> {
        let mut array = [0.0; N_PARAMS];
        array.copy_from_slice(&values[v.params..v.params + N_PARAMS]);
        let model = LinearModel::new(&Params::from_array(&array))
            .map_err(|e| format!("design model: {e}"))?;
        let poles = if values[v.pole_mode] == 1.0 {
            PoleSpec::Rule {
                scale: values[v.pole_scale],
                damping: values[v.pole_damping],
            }
        } else {
            let mut p = [Complex::new(0.0, 0.0); 10];
            for (i, pole) in p.iter_mut().enumerate() {
                *pole = Complex::new(values[v.pole_re + i], values[v.pole_im + i]);
            }
            PoleSpec::Explicit(p)
        };
        let placement = if values[v.placement] == 1.0 {
            Placement::Modal
        } else {
            Placement::Robust
        };
        let designed = if values[v.pole_mode] == 3.0 {
            // pole_mode = optimised: a fixed gain, `placement` and the poles do not apply
            optimised_design(&model).map_err(|e| e.to_string())?
        } else {
            design(&model, &poles, placement).map_err(|e| match poles {
                PoleSpec::Explicit(_) => {
                    format!("explicit poles (pole i = pole_re[i] + j pole_im[i]): {e}")
                }
                PoleSpec::Rule { .. } => format!("design (pole_scale, pole_damping): {e}"),
            })?
        };
        for (k, g) in values[v.gain..v.gain + 30].iter_mut().enumerate() {
            *g = designed.gain[(k / 10, k % 10)];
        }
        for i in 0..10 {
            values[v.cl_pole_re + i] = designed.achieved[i].re;
            values[v.cl_pole_im + i] = designed.achieved[i].im;
        }
        let mut limits = [0.0; 3];
        limits.copy_from_slice(&values[v.limits..v.limits + 3]);
        let law = ControlLaw::try_new(designed.gain, limits).map_err(|e| e.to_string())?;
        let observer = Observer::initialize(&v.observer, values, &model)?;
        let mut controller = Controller {
            law,
            enabled: false,
            clipped: [false; 3],
            branches: Branches::default(),
            observer,
        };
        controller.calculate_outputs(v, values, 0.0);
        if let Some(observer) = controller.observer.as_mut() {
            // the layer evaluates the outputs at the FMU's start time next: the estimate's time
            observer.clear_time();
        }
        Ok(controller)
    }

    fn calculate_outputs(&mut self, v: &ControllerVars, values: &mut [f64], t: f64) {
        self.evaluate(v, values, t);
    }

    fn do_step(
        &mut self,
        v: &ControllerVars,
        values: &mut [f64],
        t: f64,
        h: f64,
    ) -> Result<(), String> {
        if let Some(observer) = self.observer.as_mut() {
            // the forces output over the step: the law at the a-priori estimate, now limits
            let forces = if values[v.enabled] != 0.0 {
                observer.forces(&self.law).0
            } else {
                [0.0; 3]
            };
            let theta1_dot = values[v.states + 7];
            observer.step(&v.observer, values, &forces, theta1_dot, h)?;
            observer.set_time(t + h);
        }
        // Full state: a static law, the output at the end of the step is the law at the held
        // inputs. Observer: the law at the updated estimate.
        self.evaluate(v, values, t + h);
        Ok(())
    }

    /// The dynamic state: the observer's estimate (observer mode), then ME's saturation
    /// branches (3 bytes in ME, none in CS).
    fn save_state(&self, out: &mut Vec<u8>) {
        if let Some(observer) = &self.observer {
            observer.save(out);
        }
        self.branches.save(out);
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let branches = match self.observer.as_mut() {
            Some(observer) => {
                let n = observer::STATE_BYTES.min(bytes.len());
                observer.load(&bytes[..n])?;
                &bytes[n..]
            }
            None => bytes,
        };
        self.branches = Branches::load(branches)?;
        Ok(())
    }
}

seatvib_fmi::export_fmu!(Controller);

/// The OSP-IS variable groups (rendered to `<ID>_OspModelDescription.xml`).
pub mod osp;

/// Model-specific documentation for documentation/index.html.
pub fn documentation_html() -> String {
    "<h2>Control law</h2>\n<p>u = -Kp (q - T ub) - Kv q' with q = [x1, z1, theta1, theta2, s3] \
     the plant's displacements, q' their rates, ub = [seat_x, seat_z, seat_pitch] and T the \
     rigid-seat map (x1 and z1 follow xs and zs, both pitches follow thetas). Feeding back \
     relative displacement means quasi-static seat motion is not fought: the static \
     seat-to-body gain is exactly T. Each axis is clipped to Fx_max, Fz_max, My_max; \
     enabled = false gives zero output.</p>\n\
     <h2>Design (at fmi2ExitInitializationMode)</h2>\n<p>From its own copy of the 26 plant \
     parameters the controller builds A and Bu, takes the poles from the rule (open-loop mode \
     i gets wn_i = pole_scale |lambda_i| at damping pole_damping; defaults 1.2 and 0.75) or \
     the explicit pole_re/pole_im (five conjugate pairs, stable, distinct), and places them \
     by modal placement: each closed-loop eigenvector is the achievable one closest, in the \
     mass-weighted norm, to the damped open-loop mode shape. placement = robust uses the \
     best-conditioned eigenvectors instead (known to amplify cross-axis channels). The \
     achieved poles are verified to 1e-9 relative and reported as cl_pole_re/cl_pole_im; \
     the gain as K[row,column]. pole_mode = optimised instead applies a fixed gain chosen \
     offline (scripts/generate/optimise_design.py) for ISO 2631-1 comfort on a class-C road under the \
     actuator limits, designed on the default occupant; its poles eig(A - Bu K) are \
     reported, and an occupant on which it is unstable is refused.</p>\n\
     <h2>Limits</h2><p>Full-state feedback assumes all five relative displacements and \
     absolute velocities are measured, the viscera included; a real system needs an \
     observer (feedback = observer, below). Strokes of millimetres to centimetres are \
     beyond piezo-stack travel.</p>\n"
        .to_string()
        + saturation::DOCUMENTATION_HTML
        + &observer::documentation_html()
}
