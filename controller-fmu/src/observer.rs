//! `feedback = observer`: the controller's variables and run-time state for output feedback
//! (a Kalman predictor, `seatvib_control::observer`).
//!
//! In observer mode the controller reads the seat-pan accelerometers (`seat_ax`, `seat_az`,
//! `seat_pitch_acc`), the seat-pan load cells (`seat_Fx`, `seat_Fz`, `seat_My`: the plant's
//! outputs of those names, the load of the body on the seat including the actuator reaction;
//! the observer adds back the force it commanded) and, with `use_theta1_dot`, the trunk rate
//! gyro `theta1_dot`. It reads no other body state and no seat displacement. The forces at a
//! communication point are the law at the a-priori estimate (no direct feed-through from any
//! input, so the load cells, which depend on the forces, make no algebraic loop); `fmi2DoStep`
//! then updates the estimate once with the inputs at the start of the step.
//!
//! The filter is designed at `fmi2ExitInitializationMode` for `observer_h` (its poles are
//! reported as `obs_pole_re/im`) and again on the first step of any other size; the last
//! [`CACHE_SIZE`] designs are kept, so a step at a seen h allocates nothing.

use seatvib_fmu_shared::ports;
use std::sync::Arc;

use nalgebra::{SVector, Vector3};
use seatvib_control::observer::{EstVector, N_ESTIMATOR, N_MEASUREMENTS};
use seatvib_control::{design_observer, ControlLaw, DiscreteObserver, NoiseLevels, Sensors};
use seatvib_fmi::{EnumType, TableBuilder, VarType, Variable as Var};
use seatvib_model::{LinearModel, Vec10};

/// The `feedback` parameter's type.
pub static FEEDBACK: EnumType = EnumType {
    name: "Feedback",
    items: &[
        (
            "full_state",
            "the ten plant states and the seat displacements are inputs (default)",
        ),
        (
            "observer",
            "a Kalman predictor estimates them from seat accelerometers, seat load cells and \
             optionally a trunk gyro",
        ),
    ],
};

/// Designs kept per instance (step sizes).
pub const CACHE_SIZE: usize = 4;
/// Longest step the filter is designed for (s): a longer communication step is divided into
/// equal sub-steps of at most this, the measurement used in the first.
pub const MAX_DESIGN_STEP: f64 = 0.05;
/// Longest communication step accepted in observer mode (s): 20 000 sub-steps.
pub const MAX_STEP: f64 = 1000.0;
/// Shortest step that updates the estimate (s): a shorter one leaves it as it is.
pub const MIN_DESIGN_STEP: f64 = 1e-6;
/// Relative difference of step sizes treated as the same step (as the plant's cache).
const SAME_STEP_RELATIVE: f64 = 1e-13;
/// Bytes of the saved estimate.
pub(crate) const STATE_BYTES: usize = 8 * N_ESTIMATOR;

/// (name, unit, default, description) of the noise-level parameters, in [`NoiseLevels`] order.
const NOISE_PARAMETERS: [(&str, &str, f64, &str); 11] = [
    (
        "obs_load_force_noise",
        "N",
        NoiseLevels::DEFAULT.load_force,
        "Observer: rms noise of the load cells seat_Fx, seat_Fz (per sample at 1 kHz)",
    ),
    (
        "obs_load_moment_noise",
        "N.m",
        NoiseLevels::DEFAULT.load_moment,
        "Observer: rms noise of the load cell seat_My (per sample at 1 kHz)",
    ),
    (
        "obs_gyro_noise",
        "rad/s",
        NoiseLevels::DEFAULT.gyro,
        "Observer: rms noise of the trunk gyro theta1_dot (per sample at 1 kHz)",
    ),
    (
        "obs_acc_noise",
        "m/s2",
        NoiseLevels::DEFAULT.acc,
        "Observer: rms noise of the accelerometers seat_ax, seat_az (per sample at 1 kHz)",
    ),
    (
        "obs_pitch_acc_noise",
        "rad/s2",
        NoiseLevels::DEFAULT.pitch_acc,
        "Observer: rms noise of seat_pitch_acc (per sample at 1 kHz)",
    ),
    (
        "obs_seat_travel",
        "m",
        NoiseLevels::DEFAULT.seat_travel,
        "Observer: rms seat travel of the pseudo-measurement xs = zs = 0 (sets how slowly the \
         estimate forgets absolute seat displacement)",
    ),
    (
        "obs_seat_tilt",
        "rad",
        NoiseLevels::DEFAULT.seat_tilt,
        "Observer: rms seat tilt of the pseudo-measurement thetas = 0",
    ),
    (
        "obs_body_force",
        "N",
        NoiseLevels::DEFAULT.body_force,
        "Observer: rms unmeasured force on body 1, Fx and Fz directions (process noise, per \
         sample at 1 kHz)",
    ),
    (
        "obs_body_moment",
        "N.m",
        NoiseLevels::DEFAULT.body_moment,
        "Observer: rms unmeasured moment on body 1 (process noise, per sample at 1 kHz)",
    ),
    (
        "obs_bias_drift",
        "m/s2",
        NoiseLevels::DEFAULT.bias_drift,
        "Observer: random-walk rate of the seat_ax, seat_az biases (rms change in 1 s)",
    ),
    (
        "obs_pitch_bias_drift",
        "rad/s2",
        NoiseLevels::DEFAULT.pitch_bias_drift,
        "Observer: random-walk rate of the seat_pitch_acc bias (rms change in 1 s)",
    ),
];

/// (name, unit, description) of the accelerometer inputs.
const ACC_INPUTS: [(&str, &str, &str); 3] = [
    (
        ports::SEAT_AX.name,
        ports::SEAT_AX.unit,
        "Seat-pan fore-and-aft acceleration (observer mode; the vehicle's output seat_ax)",
    ),
    (
        ports::SEAT_AZ.name,
        ports::SEAT_AZ.unit,
        "Seat-pan vertical acceleration (observer mode; the vehicle's output seat_az)",
    ),
    (
        ports::SEAT_PITCH_ACC.name,
        ports::SEAT_PITCH_ACC.unit,
        "Seat-pan pitch acceleration (observer mode; the vehicle's output seat_pitch_acc)",
    ),
];

/// (name, unit, description) of the load-cell inputs.
const LOAD_INPUTS: [(&str, &str, &str); 3] = [
    (
        ports::SEAT_FX.name,
        ports::SEAT_FX.unit,
        "Seat load cell, fore-and-aft (observer mode; the plant's output seat_Fx)",
    ),
    (
        ports::SEAT_FZ.name,
        ports::SEAT_FZ.unit,
        "Seat load cell, vertical, dynamic part (observer mode; the plant's output seat_Fz)",
    ),
    (
        ports::SEAT_MY.name,
        ports::SEAT_MY.unit,
        "Seat load cell, pitch moment (observer mode; the plant's output seat_My)",
    ),
];

/// The value references of the observer's variables (each the first of a block).
#[derive(Clone, Debug)]
pub struct ObserverVars {
    feedback: usize,
    use_sensor: usize,
    noise: usize,
    observer_h: usize,
    acc: usize,
    loads: usize,
    pole_re: usize,
    pole_im: usize,
    estimates: usize,
}

/// (name, unit) of the estimate outputs: relative displacements q^ - T ub^, then the biases.
const ESTIMATE_OUTPUTS: [(&str, &str); 8] = [
    ("est_x1_rel", "m"),
    ("est_z1_rel", "m"),
    ("est_theta1_rel", "rad"),
    ("est_theta2_rel", "rad"),
    ("est_s3", "m"),
    ("est_bias_ax", "m/s2"),
    ("est_bias_az", "m/s2"),
    ("est_bias_pitch_acc", "rad/s2"),
];

/// Declares the observer's variables (after the controller's own ones).
pub fn declare(t: &mut TableBuilder) -> ObserverVars {
    let feedback = t.add(
        Var::parameter(
            "feedback",
            1.0,
            None,
            "What the law is fed: the plant states (full_state) or an observer's estimate",
        )
        .with_type(VarType::Enumeration(&FEEDBACK)),
    );
    let use_sensor = t.add_all(
        [
            ("use_seat_Fx", true, "Observer uses the load cell seat_Fx"),
            ("use_seat_Fz", true, "Observer uses the load cell seat_Fz"),
            ("use_seat_My", true, "Observer uses the load cell seat_My"),
            (
                "use_theta1_dot",
                false,
                "Observer uses a trunk rate gyro: the input theta1_dot (absolute pitch rate of \
                 body 1)",
            ),
        ]
        .map(|(name, on, description)| {
            Var::parameter(name, f64::from(u8::from(on)), None, description)
                .with_type(VarType::Boolean)
        }),
    );
    let noise = t.add_all(NOISE_PARAMETERS.map(|(name, unit, default, description)| {
        Var::parameter(name, default, Some(unit), description).with_range(Some(0.0), None)
    }));
    let observer_h = t.add(
        Var::parameter(
            "observer_h",
            1e-3,
            Some("s"),
            "Step size the observer is designed for at initialisation (its poles obs_pole_re/im \
             are for this h; a step of another size designs for that size)",
        )
        .with_range(Some(MIN_DESIGN_STEP), Some(MAX_DESIGN_STEP)),
    );
    let acc = t.add_all(
        ACC_INPUTS.map(|(name, unit, description)| Var::input(name, 0.0, Some(unit), description)),
    );
    let loads = t.add_all(
        LOAD_INPUTS.map(|(name, unit, description)| Var::input(name, 0.0, Some(unit), description)),
    );
    let pole_re = t.add_all((0..N_ESTIMATOR).map(|i| {
        Var::calculated_parameter(
            format!("obs_pole_re[{}]", i + 1),
            None,
            format!(
                "Observer pole {} (discrete, z-plane, at observer_h): real part; sorted by \
                 modulus, slowest first; 0 in full_state mode",
                i + 1
            ),
        )
    }));
    let pole_im = t.add_all((0..N_ESTIMATOR).map(|i| {
        Var::calculated_parameter(
            format!("obs_pole_im[{}]", i + 1),
            None,
            format!("Observer pole {} (z-plane): imaginary part", i + 1),
        )
    }));
    let estimates = t.add_all(ESTIMATE_OUTPUTS.map(|(name, unit)| {
        Var::output(
            name,
            Some(unit),
            format!(
                "Observer estimate {}: {} (0 in full_state mode; depends on no input directly)",
                name.trim_start_matches("est_"),
                if name.contains("bias") {
                    "accelerometer bias"
                } else {
                    "displacement relative to the rigid seat motion, q - T ub"
                }
            ),
        )
    }));
    ObserverVars {
        feedback,
        estimates,
        use_sensor,
        noise,
        observer_h,
        acc,
        loads,
        pole_re,
        pole_im,
    }
}

/// The observer's run-time state: the estimate and the designs per step size.
#[derive(Clone, Debug)]
pub struct Observer {
    model: Arc<LinearModel>,
    sensors: Sensors,
    noise: NoiseLevels,
    /// Designs by step size (`None`: empty slot), LRU.
    designs: [Option<Arc<DiscreteObserver>>; CACHE_SIZE],
    last_used: [u64; CACHE_SIZE],
    clock: u64,
    last: usize,
    /// The a-priori estimate z = [x; ub; vb; b] at the FMU's current time.
    estimate: EstVector,
    /// The FMU time the estimate is for (`None` until the first output evaluation).
    time: Option<f64>,
}

impl Observer {
    /// Observer mode requested by the parameters in `values`?
    pub fn requested(v: &ObserverVars, values: &[f64]) -> bool {
        values[v.feedback] == 2.0
    }

    /// Builds the observer from the parameters in `values` (design model `model`), designs it
    /// at `observer_h` and writes its poles; in full_state mode writes zeros and returns None.
    pub fn initialize(
        v: &ObserverVars,
        values: &mut [f64],
        model: &LinearModel,
    ) -> Result<Option<Observer>, String> {
        if !Self::requested(v, values) {
            values[v.pole_re..v.pole_re + N_ESTIMATOR].fill(0.0);
            values[v.pole_im..v.pole_im + N_ESTIMATOR].fill(0.0);
            return Ok(None);
        }
        let mut enabled = [false; 4];
        for (j, e) in enabled.iter_mut().enumerate() {
            *e = values[v.use_sensor + j] != 0.0;
        }
        let n = &values[v.noise..v.noise + NOISE_PARAMETERS.len()];
        let noise = NoiseLevels {
            load_force: n[0],
            load_moment: n[1],
            gyro: n[2],
            acc: n[3],
            pitch_acc: n[4],
            seat_travel: n[5],
            seat_tilt: n[6],
            body_force: n[7],
            body_moment: n[8],
            bias_drift: n[9],
            pitch_bias_drift: n[10],
        };
        for (j, (name, ..)) in NOISE_PARAMETERS.iter().enumerate() {
            if !(n[j].is_finite() && n[j] > 0.0) {
                return Err(format!(
                    "{name} = {}: an observer noise level must be a finite number > 0",
                    n[j]
                ));
            }
        }
        let h = values[v.observer_h];
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("observer_h = {h}: must be a finite step size > 0"));
        }
        let sensors = Sensors { enabled };
        let design = design_observer(model, &sensors, &noise, h).map_err(|e| e.to_string())?;
        for (i, p) in design.poles.iter().enumerate() {
            values[v.pole_re + i] = p.re;
            values[v.pole_im + i] = p.im;
        }
        let mut designs: [Option<Arc<DiscreteObserver>>; CACHE_SIZE] = Default::default();
        designs[0] = Some(Arc::new(design));
        Ok(Some(Observer {
            model: Arc::new(model.clone()),
            sensors,
            noise,
            designs,
            last_used: [0; CACHE_SIZE],
            clock: 0,
            last: 0,
            estimate: EstVector::zeros(),
            time: None,
        }))
    }

    /// The forces at FMU time `t`: the law at the estimate, u = -Kp (q^ - T ub^) - Kv q^'.
    /// NaN if `t` is past the estimate's time (a Model Exchange master advancing time without
    /// fmi2DoStep: the estimate cannot follow).
    #[inline]
    pub fn forces_at(&mut self, law: &ControlLaw, t: f64) -> ([f64; 3], [bool; 3]) {
        let time = *self.time.get_or_insert(t);
        if t > time + 1e-9 * time.abs().max(1.0) {
            return ([f64::NAN; 3], [false; 3]);
        }
        self.forces(law)
    }

    /// The law at the current estimate: u = -Kp (q^ - T ub^) - Kv q^'.
    #[inline]
    pub fn forces(&self, law: &ControlLaw) -> ([f64; 3], [bool; 3]) {
        let x = Vec10::from_fn(|i, _| self.estimate[i]);
        let ub = Vector3::new(self.estimate[10], self.estimate[11], self.estimate[12]);
        law.evaluate(&x, &ub)
    }

    /// Writes the estimate outputs: q^ - T ub^ (5) and the biases (3).
    pub fn write_estimates(&self, v: &ObserverVars, values: &mut [f64]) {
        let z = &self.estimate;
        let rel = [
            z[0] - z[10],
            z[1] - z[11],
            z[2] - z[12],
            z[3] - z[12],
            z[4],
            z[16],
            z[17],
            z[18],
        ];
        values[v.estimates..v.estimates + 8].copy_from_slice(&rel);
    }

    fn same_step(stored: &Option<Arc<DiscreteObserver>>, h: f64) -> bool {
        stored
            .as_ref()
            .is_some_and(|d| (d.h - h).abs() <= SAME_STEP_RELATIVE * h.abs())
    }

    /// The slot of the design for `h`, designing it on a miss (allocates only then).
    fn slot_for(&mut self, h: f64) -> Result<usize, String> {
        self.clock += 1;
        let slot = if Self::same_step(&self.designs[self.last], h) {
            self.last
        } else {
            self.lookup(h)?
        };
        self.last = slot;
        self.last_used[slot] = self.clock;
        Ok(slot)
    }

    #[cold]
    #[inline(never)]
    fn lookup(&mut self, h: f64) -> Result<usize, String> {
        if let Some(hit) = self.designs.iter().position(|d| Self::same_step(d, h)) {
            return Ok(hit);
        }
        let design = design_observer(&self.model, &self.sensors, &self.noise, h)
            .map_err(|e| format!("observer design for the step size {h} s: {e}"))?;
        let slot = self
            .designs
            .iter()
            .position(Option::is_none)
            .unwrap_or_else(|| {
                (0..CACHE_SIZE)
                    .min_by_key(|&i| self.last_used[i])
                    .unwrap_or(0)
            });
        self.designs[slot] = Some(Arc::new(design));
        Ok(slot)
    }

    /// One predictor update over the step `h` with the inputs in `values` at the start of the
    /// step and the forces `forces` the controller output over it. A step longer than
    /// [`MAX_DESIGN_STEP`] runs as n equal sub-steps (the measurement update in the first, then
    /// predictions with the same held accelerations and forces); one shorter than
    /// [`MIN_DESIGN_STEP`] leaves the estimate unchanged; one longer than [`MAX_STEP`] is
    /// refused.
    pub fn step(
        &mut self,
        v: &ObserverVars,
        values: &[f64],
        forces: &[f64; 3],
        theta1_dot: f64,
        h: f64,
    ) -> Result<(), String> {
        if h < MIN_DESIGN_STEP {
            return Ok(());
        }
        if h > MAX_STEP {
            return Err(format!(
                "observer mode: the step size {h} s is longer than {MAX_STEP} s (the estimator \
                 runs sub-steps of at most {MAX_DESIGN_STEP} s)"
            ));
        }
        let n = if h > MAX_DESIGN_STEP {
            (h / MAX_DESIGN_STEP).ceil()
        } else {
            1.0
        };
        let h_sub = h / n;
        let slot = self.slot_for(h_sub)?;
        let Some(design) = self.designs[slot].as_ref() else {
            return Err("observer: internal error, no design for the step".to_string());
        };
        let acc = SVector::<f64, 3>::from_column_slice(&values[v.acc..v.acc + 3]);
        let u = SVector::<f64, 3>::from_column_slice(forces);
        let mut y = SVector::<f64, N_MEASUREMENTS>::zeros();
        for i in 0..3 {
            if self.sensors.enabled[i] {
                // the load cell reads spring + damper minus the actuator: add the command back
                y[i] = values[v.loads + i] + forces[i];
            }
        }
        if self.sensors.enabled[3] {
            y[3] = theta1_dot;
        }
        // y[4..7] = 0: the pseudo-measurement of the seat displacement
        let mut z = design.step(&self.estimate, &acc, &u, &y);
        let drive = design.g_acc * acc + design.g_force * u;
        for _ in 1..(n as u64) {
            z = design.f * z + drive;
        }
        self.estimate = z;
        Ok(())
    }

    /// Forgets the estimate's time: the next output evaluation sets it.
    pub fn clear_time(&mut self) {
        self.time = None;
    }

    /// Marks the estimate as being for FMU time `t` (after a step to `t`).
    pub fn set_time(&mut self, t: f64) {
        self.time = Some(t);
    }

    /// Appends the estimate (19 little-endian f64).
    pub fn save(&self, out: &mut Vec<u8>) {
        seatvib_fmu_shared::state::save_f64s(out, self.estimate.iter());
    }

    /// Restores what [`Observer::save`] wrote.
    pub fn load(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() != STATE_BYTES {
            return Err(format!(
                "the observer state is {STATE_BYTES} bytes (19 numbers), got {}",
                bytes.len()
            ));
        }
        let mut z = EstVector::zeros();
        for (i, chunk) in bytes.chunks_exact(8).enumerate() {
            let mut b = [0u8; 8];
            b.copy_from_slice(chunk);
            let x = f64::from_le_bytes(b);
            if !x.is_finite() {
                return Err(format!("observer state entry {i} is not finite: {x}"));
            }
            z[i] = x;
        }
        self.estimate = z;
        Ok(())
    }
}

/// The documentation section of the observer (documentation/index.html).
pub fn documentation_html() -> String {
    "<h2>Output feedback (feedback = observer)</h2>\n<p>A discrete steady-state Kalman \
     predictor estimates the law's inputs (relative displacements, absolute velocities) from \
     the signals an active seat has: the seat-pan accelerometers seat_ax, seat_az, \
     seat_pitch_acc (a measured input of the model, one bias state each), the seat-pan load \
     cells seat_Fx, seat_Fz, seat_My (wire them from the plant's outputs; the observer adds \
     back the force it commanded) and, with use_theta1_dot, a trunk rate gyro theta1_dot. No \
     other input is read. Estimator state: the ten plant states, seat displacement, seat \
     velocity, three accelerometer biases (19); a pseudo-measurement seat displacement = 0 \
     with rms obs_seat_travel / obs_seat_tilt keeps the integrated seat motion from \
     drifting. The continuous model is discretised exactly with the accelerations and forces \
     held over the step; the filter is designed at initialisation for observer_h and again at \
     the first step of another size (4 sizes cached). Noise levels are per-sample rms at 1 kHz \
     (scaled as white noise of the same density at other step sizes). The forces at a \
     communication point are the law at the a-priori estimate (no direct feed-through, so no \
     algebraic loop with the load cells); fmi2DoStep updates the estimate once. The observer \
     poles (z-plane at observer_h, slowest first) are reported as obs_pole_re/obs_pole_im; \
     with the plant the closed-loop poles are the controller's (sampled) and the observer's \
     (separation). At initialisation a sensor set that cannot observe a body mode is refused \
     with the modes and the sensors that would see them. The estimate is part of the FMU \
     state (get/set and serialisation). Co-Simulation only: a Model Exchange master never \
     calls fmi2DoStep, so a Model Exchange instance in observer mode is refused at \
     fmi2ExitInitializationMode.</p>\n"
        .to_string()
}
