//! Output feedback for the seat: a discrete steady-state Kalman predictor that estimates what
//! the law u = -Kp (q - T ub) - Kv q' needs from the signals a real active seat has.
//!
//! Sensors: the seat-pan accelerometers (seat_ax, seat_az, seat_pitch_acc; a measured input of
//! the model, with a bias per axis), the seat-pan load cells (seat_Fx, seat_Fz, seat_My: the
//! plant's dynamic seat loads kx (x1-xs) + cx (x1'-xs') - Fx, ...; the controller adds its own
//! commanded force back, so the measurement is the seat spring + damper load), optionally a
//! trunk rate gyro (theta1', absolute). No body state and no seat displacement is measured.
//!
//! Estimator state z (19) = [x (10): q, q' of the design model, absolute; ub (3): seat
//! displacement xs zs thetas; vb (3): seat velocity; b (3): accelerometer biases], the
//! continuous model
//! ```text
//! x' = A x + Bw [ub; vb] + Bu u,   ub' = vb,   vb' = a - b,   b' = 0
//! ```
//! discretised exactly over the step h with the measured accelerations a and the commanded
//! forces u held (z+ = F z + Ga a + Gu u; F, Ga, Gu from the exponential of the 25 x 25
//! augmented matrix; the x block of F is exp(A h) and Gu's is the plant's ZOH Bud). The seat
//! moves smoothly within the step in this model. (A model with the seat motion [ub; vb] held
//! over the step, as the plant FMU integrates it, would let the filter read the absolute seat
//! velocity from the hold's half-step lag of the body behind the seat: an artefact of the
//! co-simulation that made the slowest filter pole depend on h, -0.12 1/s at h = 1 ms against
//! -0.22 1/s at 0.1 ms. This one gives the same filter, the continuous Kalman-Bucy one, at
//! every h.)
//! Measurements y (7): the three load cells (spring + damper, i.e. seat load + own command),
//! the gyro, and a pseudo-measurement ub = 0 (a seat travels a bounded distance: this is what
//! keeps the integrated seat motion from drifting; its noise `seat_travel`/`seat_tilt` sets
//! how slowly the estimate forgets absolute seat displacement). A disabled sensor gets a zero
//! row and its column of L is zero.
//!
//! Noise levels are per-sample rms at the reference rate 1 kHz ([`REFERENCE_STEP`]); at another
//! step h the covariances are scaled by (1 ms / h), i.e. white noise of the same spectral
//! density, so the filter tends to the same continuous-time filter whatever h. The process noise
//! is the accelerometer noise (entering through the seat states), a force/moment disturbance
//! on body 1 (what the load cells and accelerometers do not measure: model error) and a random
//! walk of the biases (`bias_drift` rms per square-root second).
//!
//! The predictor form z_{k+1} = F z_k + Ga a_k + Gu u_k + L (y_k - H z_k) is used, with
//! u_k = law(z_k) (the a-priori estimate): the forces do not depend directly on the load-cell
//! readings, which themselves depend directly on the forces (no algebraic loop). Closed loop
//! with the plant: eig = eig(Ad - Bud K) and eig(F - L H) (separation).

use nalgebra::{Complex, SMatrix, SVector, Schur};
use seatvib_model::LinearModel;

use crate::dare::kalman_predictor;
use crate::linalg::{fmt_c, modulus, null_vector, EPS, MAX_NITER};
use crate::{modal, DesignError};

/// Estimator state dimension: 10 plant states, seat displacement, seat velocity, biases.
pub const N_ESTIMATOR: usize = 19;
/// Size of the matrix whose exponential discretises the estimator model (states + a + u).
const N_AUGMENTED: usize = N_ESTIMATOR + 6;
/// Measurement dimension: three load cells, the gyro, the three pseudo-measurements.
pub const N_MEASUREMENTS: usize = 7;
/// The sample step the noise levels are quoted at (s).
pub const REFERENCE_STEP: f64 = 1e-3;
/// A mode is seen by a sensor if |H_j v| > this times ||H_j|| ||v|| (v its eigenvector).
pub const OBSERVABLE_TOLERANCE: f64 = 1e-9;

/// Names of the body sensors in measurement order (the FMU's input names).
pub const SENSOR_NAMES: [&str; 4] = ["seat_Fx", "seat_Fz", "seat_My", "theta1_dot"];

/// Estimator state matrix.
pub type EstMatrix = SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR>;
/// Estimator state vector.
pub type EstVector = SVector<f64, N_ESTIMATOR>;

/// Which body sensors the observer uses (the accelerometers are always used).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sensors {
    /// Load cells seat_Fx, seat_Fz, seat_My and the trunk gyro theta1', in that order.
    pub enabled: [bool; 4],
}

impl Sensors {
    /// Default: the three load cells, no gyro.
    pub const DEFAULT: Sensors = Sensors {
        enabled: [true, true, true, false],
    };
}

/// Noise levels of the Kalman design (per-sample rms at 1 kHz, see the module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseLevels {
    /// Load cells seat_Fx, seat_Fz (N).
    pub load_force: f64,
    /// Load cell seat_My (N m).
    pub load_moment: f64,
    /// Trunk rate gyro (rad/s).
    pub gyro: f64,
    /// Accelerometers seat_ax, seat_az (m/s2).
    pub acc: f64,
    /// Accelerometer seat_pitch_acc (rad/s2).
    pub pitch_acc: f64,
    /// Pseudo-measurement ub = 0 for xs and zs: the seat's travel (m).
    pub seat_travel: f64,
    /// Pseudo-measurement for thetas: the seat's tilt range (rad).
    pub seat_tilt: f64,
    /// Unmeasured force disturbance on body 1, Fx and Fz directions (N).
    pub body_force: f64,
    /// Unmeasured moment disturbance on body 1 (N m).
    pub body_moment: f64,
    /// Random-walk rate of the seat_ax, seat_az biases (m/s2 per square-root second).
    pub bias_drift: f64,
    /// Random-walk rate of the seat_pitch_acc bias (rad/s2 per square-root second).
    pub pitch_bias_drift: f64,
}

impl NoiseLevels {
    /// The documented defaults: MEMS-class accelerometers (0.02 m/s2 rms at 1 kHz, about
    /// 90 ug/sqrt(Hz)), load cells of 0.5 N / 0.05 N m rms, a gyro of 1 mrad/s rms, 0.2 m / 0.05
    /// rad of seat travel, 1 N / 0.1 N m of unmodelled load, biases drifting 1e-3 per sqrt(s).
    /// On the B6 road they give every comfort channel within 1 % of full-state feedback.
    pub const DEFAULT: NoiseLevels = NoiseLevels {
        load_force: 0.5,
        load_moment: 0.05,
        gyro: 1e-3,
        acc: 0.02,
        pitch_acc: 0.02,
        seat_travel: 0.2,
        seat_tilt: 0.05,
        body_force: 1.0,
        body_moment: 0.1,
        bias_drift: 1e-3,
        pitch_bias_drift: 1e-3,
    };

    /// (name, value) of every level, for messages.
    fn named(&self) -> [(&'static str, f64); 11] {
        [
            ("load_force", self.load_force),
            ("load_moment", self.load_moment),
            ("gyro", self.gyro),
            ("acc", self.acc),
            ("pitch_acc", self.pitch_acc),
            ("seat_travel", self.seat_travel),
            ("seat_tilt", self.seat_tilt),
            ("body_force", self.body_force),
            ("body_moment", self.body_moment),
            ("bias_drift", self.bias_drift),
            ("pitch_bias_drift", self.pitch_bias_drift),
        ]
    }
}

/// The observer at one step size: everything a step needs, precomputed.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscreteObserver {
    /// The step size (s).
    pub h: f64,
    /// Model transition matrix F (19 x 19).
    pub f: EstMatrix,
    /// Measurement matrix H (7 x 19; zero rows for disabled sensors).
    pub h_matrix: SMatrix<f64, N_MEASUREMENTS, N_ESTIMATOR>,
    /// Error dynamics F - L H.
    pub f_error: EstMatrix,
    /// Input matrix of the measured seat accelerations.
    pub g_acc: SMatrix<f64, N_ESTIMATOR, 3>,
    /// Input matrix of the commanded forces.
    pub g_force: SMatrix<f64, N_ESTIMATOR, 3>,
    /// Kalman predictor gain L (19 x 7).
    pub l: SMatrix<f64, N_ESTIMATOR, N_MEASUREMENTS>,
    /// eig(F - L H), sorted by modulus descending (slowest first), each complex pair as the
    /// member with positive imaginary part, then its conjugate.
    pub poles: [Complex<f64>; N_ESTIMATOR],
}

impl DiscreteObserver {
    /// One predictor step: z+ = (F - L H) z + Ga a + Gu u + L y.
    #[inline]
    pub fn step(
        &self,
        z: &EstVector,
        acc: &SVector<f64, 3>,
        force: &SVector<f64, 3>,
        y: &SVector<f64, N_MEASUREMENTS>,
    ) -> EstVector {
        self.f_error * z + self.g_acc * acc + self.g_force * force + self.l * y
    }
}

/// The measurement matrix H (7 x 19) of the sensor set (module doc).
pub fn measurement_matrix(
    model: &LinearModel,
    sensors: &Sensors,
) -> SMatrix<f64, N_MEASUREMENTS, N_ESTIMATOR> {
    let p = &model.params;
    let mut h = SMatrix::<f64, N_MEASUREMENTS, N_ESTIMATOR>::zeros();
    for (i, (k, c)) in [(p.kx, p.cx), (p.kz, p.cz), (p.ktheta, p.ctheta)]
        .into_iter()
        .enumerate()
    {
        if sensors.enabled[i] {
            h[(i, i)] = k;
            h[(i, 10 + i)] = -k;
            h[(i, 5 + i)] = c;
            h[(i, 13 + i)] = -c;
        }
    }
    if sensors.enabled[3] {
        h[(3, 7)] = 1.0;
    }
    for i in 0..3 {
        h[(4 + i, 10 + i)] = 1.0;
    }
    h
}

/// Checks that the enabled body sensors observe each of the five open-loop body modes (the
/// seat and bias states are always observable through the pseudo-measurement and the
/// accelerometer model; an eigenvector of the augmented model is either a body mode [v; 0] or
/// a static seat displacement, which the pseudo-measurement sees). A mode is seen by sensor j
/// if |H_j v| > 1e-9 ||H_j|| ||v||. The error names the modes no enabled sensor sees and the
/// disabled sensors that would see them.
pub fn check_observability(model: &LinearModel, sensors: &Sensors) -> Result<(), DesignError> {
    if !sensors.enabled.iter().any(|&e| e) {
        return Err(DesignError::new(format!(
            "observer: no body sensor is enabled, the body state is unobservable from the seat \
             accelerometers alone; enable at least one of {}",
            option_names(&[0, 1, 2, 3])
        )));
    }
    let all = measurement_matrix(model, &Sensors { enabled: [true; 4] });
    let modes = modal::open_loop_pairs(model)?;
    let mut missing = Vec::new();
    for (i, lam) in modes.iter().enumerate() {
        let v = null_vector(
            &model.a,
            *lam,
            &format!("eigenvector of open-loop mode {}", i + 1),
        )?;
        let mut seen_by = Vec::new();
        for j in 0..4 {
            let row = all.fixed_view::<1, 10>(j, 0).into_owned();
            let mut hv = Complex::new(0.0, 0.0);
            for k in 0..10 {
                hv += v[k] * row[k];
            }
            if modulus(hv) > OBSERVABLE_TOLERANCE * row.norm() * v.norm() {
                seen_by.push(j);
            }
        }
        if !seen_by.iter().any(|&j| sensors.enabled[j]) {
            missing.push((i, *lam, seen_by));
        }
    }
    if missing.is_empty() {
        return Ok(());
    }
    let enabled: Vec<usize> = (0..4).filter(|&j| sensors.enabled[j]).collect();
    let parts: Vec<String> = missing
        .iter()
        .map(|(i, lam, seen_by)| {
            let hint = if seen_by.is_empty() {
                "no available sensor sees it".to_string()
            } else {
                format!("enable {}", option_names(seen_by))
            };
            format!(
                "open-loop mode {} ({:.4} Hz, eigenvalue {}): {hint}",
                i + 1,
                modulus(*lam) / (2.0 * std::f64::consts::PI),
                fmt_c(*lam)
            )
        })
        .collect();
    Err(DesignError::new(format!(
        "observer: the sensor set {{seat accelerometers, {}}} is unobservable: {}",
        enabled
            .iter()
            .map(|&j| SENSOR_NAMES[j])
            .collect::<Vec<_>>()
            .join(", "),
        parts.join("; ")
    )))
}

/// "use_seat_Fx (seat_Fx), ..." for sensors `idx`.
fn option_names(idx: &[usize]) -> String {
    idx.iter()
        .map(|&j| format!("{} (use_{})", SENSOR_NAMES[j], SENSOR_NAMES[j]))
        .collect::<Vec<_>>()
        .join(" or ")
}

/// The matrices of the Kalman design at step `h` (module doc): model F, Ga, Gu,
/// measurement H, process noise Q, measurement noise R.
#[derive(Clone, Debug, PartialEq)]
pub struct KalmanProblem {
    /// Transition matrix F.
    pub f: EstMatrix,
    /// Input matrix of the measured seat accelerations.
    pub g_acc: SMatrix<f64, N_ESTIMATOR, 3>,
    /// Input matrix of the commanded forces.
    pub g_force: SMatrix<f64, N_ESTIMATOR, 3>,
    /// Measurement matrix H.
    pub h_matrix: SMatrix<f64, N_MEASUREMENTS, N_ESTIMATOR>,
    /// Process noise covariance Q.
    pub q: EstMatrix,
    /// Measurement noise covariance R (diagonal; 1 for a disabled sensor).
    pub r: SMatrix<f64, N_MEASUREMENTS, N_MEASUREMENTS>,
}

/// Builds the [`KalmanProblem`] for step `h`, refusing noise levels and a step that are not
/// finite and positive (no observability check: see [`check_observability`]).
pub fn kalman_problem(
    model: &LinearModel,
    sensors: &Sensors,
    noise: &NoiseLevels,
    h: f64,
) -> Result<KalmanProblem, DesignError> {
    crate::linalg::check_model(model)?;
    for (name, value) in noise.named() {
        if !(value.is_finite() && value > 0.0) {
            return Err(DesignError::new(format!(
                "observer noise level {name} must be a finite number > 0, got {value}"
            )));
        }
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(DesignError::new(format!(
            "observer step size must be finite and > 0, got {h}"
        )));
    }
    // The continuous model x' = A x + Bw [ub; vb] + Bu u, ub' = vb, vb' = a - b, b' = 0,
    // discretised exactly with a and u held over the step: the exponential of
    // [[Ac, Bc], [0, 0]] h (25 x 25).
    let mut augmented = SMatrix::<f64, N_AUGMENTED, N_AUGMENTED>::zeros();
    augmented
        .fixed_view_mut::<10, 10>(0, 0)
        .copy_from(&(model.a * h));
    augmented
        .fixed_view_mut::<10, 6>(0, 10)
        .copy_from(&(model.bw * h));
    augmented
        .fixed_view_mut::<10, 3>(0, N_ESTIMATOR + 3)
        .copy_from(&(model.bu * h));
    for i in 0..3 {
        augmented[(10 + i, 13 + i)] = h;
        augmented[(13 + i, 16 + i)] = -h;
        augmented[(13 + i, N_ESTIMATOR + i)] = h;
    }
    let exponential = augmented.exp();
    let f: EstMatrix = exponential
        .fixed_view::<N_ESTIMATOR, N_ESTIMATOR>(0, 0)
        .into_owned();
    let g_acc = exponential
        .fixed_view::<N_ESTIMATOR, 3>(0, N_ESTIMATOR)
        .into_owned();
    let g_force = exponential
        .fixed_view::<N_ESTIMATOR, 3>(0, N_ESTIMATOR + 3)
        .into_owned();
    let h_matrix = measurement_matrix(model, sensors);
    let scale = REFERENCE_STEP / h;
    let n = noise;
    let mut r = SMatrix::<f64, N_MEASUREMENTS, N_MEASUREMENTS>::zeros();
    let r_levels = [
        n.load_force,
        n.load_force,
        n.load_moment,
        n.gyro,
        n.seat_travel,
        n.seat_travel,
        n.seat_tilt,
    ];
    for (i, level) in r_levels.iter().enumerate() {
        // a disabled sensor: unit variance on a zero row (no information, no gain)
        let used = i >= 4 || sensors.enabled[i];
        r[(i, i)] = if used { level * level * scale } else { 1.0 };
    }
    let acc_var = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::<f64, 3>::new(
        n.acc * n.acc * scale,
        n.acc * n.acc * scale,
        n.pitch_acc * n.pitch_acc * scale,
    ));
    let load_var = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::<f64, 3>::new(
        n.body_force * n.body_force * scale,
        n.body_force * n.body_force * scale,
        n.body_moment * n.body_moment * scale,
    ));
    let mut q = g_acc * acc_var * g_acc.transpose() + g_force * load_var * g_force.transpose();
    q[(16, 16)] += n.bias_drift * n.bias_drift * h;
    q[(17, 17)] += n.bias_drift * n.bias_drift * h;
    q[(18, 18)] += n.pitch_bias_drift * n.pitch_bias_drift * h;
    Ok(KalmanProblem {
        f,
        g_acc,
        g_force,
        h_matrix,
        q,
        r,
    })
}

/// Designs the steady-state Kalman predictor for step `h` (see the module doc): builds the
/// [`KalmanProblem`] (refusing bad noise levels or h), checks observability
/// ([`check_observability`]), solves the filter Riccati equation
/// ([`crate::solve_discrete_are`]) and returns the gain and the observer poles. Allocates
/// (messages, the eigen-decomposition); call it at initialisation or on a new step size, not
/// per step.
pub fn design_observer(
    model: &LinearModel,
    sensors: &Sensors,
    noise: &NoiseLevels,
    h: f64,
) -> Result<DiscreteObserver, DesignError> {
    let problem = kalman_problem(model, sensors, noise, h)?;
    check_observability(model, sensors)?;
    let KalmanProblem {
        f,
        g_acc,
        g_force,
        h_matrix,
        q,
        r,
    } = problem;
    let (_, mut l) = kalman_predictor(&f, &h_matrix, &q, &r)
        .map_err(|e| DesignError::new(format!("observer at h = {h} s: {e}")))?;
    for (j, &on) in sensors.enabled.iter().enumerate() {
        if !on {
            l.column_mut(j).fill(0.0);
        }
    }
    let f_error = f - l * h_matrix;
    let poles = sorted_eigenvalues(&f_error)?;
    if let Some(p) = poles.iter().find(|p| !(modulus(**p) < 1.0)) {
        return Err(DesignError::new(format!(
            "observer at h = {h} s: the error dynamics are not stable (pole {} of modulus \
             {:.9})",
            fmt_c(*p),
            modulus(*p)
        )));
    }
    Ok(DiscreteObserver {
        h,
        f,
        h_matrix,
        f_error,
        g_acc,
        g_force,
        l,
        poles,
    })
}

/// Eigenvalues of a 19 x 19 matrix, sorted as [`DiscreteObserver::poles`] documents.
fn sorted_eigenvalues(m: &EstMatrix) -> Result<[Complex<f64>; N_ESTIMATOR], DesignError> {
    if m.iter().any(|v| !v.is_finite()) {
        return Err(DesignError::new(
            "observer: the error dynamics F - L H have non-finite entries",
        ));
    }
    let schur = Schur::try_new(*m, EPS, MAX_NITER).ok_or_else(|| {
        DesignError::new("observer poles: the Schur decomposition did not converge")
    })?;
    let e = schur.complex_eigenvalues();
    let mut out = [Complex::new(0.0, 0.0); N_ESTIMATOR];
    for (o, z) in out.iter_mut().zip(e.iter()) {
        // the real Schur form gives exact conjugates; clean signed zeros of real poles
        *o = if z.im == 0.0 {
            Complex::new(z.re, 0.0)
        } else {
            *z
        };
    }
    out.sort_by(|a, b| {
        modulus(*b)
            .total_cmp(&modulus(*a))
            .then(a.im.abs().total_cmp(&b.im.abs()))
            .then(b.im.total_cmp(&a.im))
    });
    Ok(out)
}
