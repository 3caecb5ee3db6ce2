//! The plant simulator that the plant FMU wraps.

use crate::linear::{mat_vec_sum, InputVec, LinearModel, Vec10, Vec5, N_DOF, N_INPUTS, N_STATES};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError, Weak};

use crate::zoh::{SharedZohs, ZohCache};

/// Rows of the padded acceleration block: the five q'' rows and one zero row, so that each
/// column is 48 bytes (three 16-byte SSE2 lanes).
const ACC_ROWS: usize = 6;

/// The lower half of [A B] (the rows that give q''), copied column by column into one
/// contiguous, 16-byte aligned block with a zero sixth row, followed by the ten parameters of
/// the head accelerations and seat loads: the step path reads these 1 KiB instead of the
/// strided lower halves of A and B and the parameter set.
#[derive(Clone, Debug, PartialEq)]
#[repr(C, align(16))]
struct AccelerationRows {
    /// Column j: rows 5..10 of A (j < 10) or of B (j >= 10), then 0.
    cols: [[f64; ACC_ROWS]; N_STATES + N_INPUTS],
    /// nx, nz, hx, hz of [`LinearModel::head_acceleration`].
    head: [f64; 4],
    /// kx, kz, ktheta, cx, cz, ctheta of [`LinearModel::seat_loads`].
    seat: [f64; 6],
}

impl AccelerationRows {
    fn new(model: &LinearModel) -> Self {
        let mut cols = [[0.0; ACC_ROWS]; N_STATES + N_INPUTS];
        for (j, col) in cols.iter_mut().enumerate() {
            for (i, c) in col.iter_mut().take(N_DOF).enumerate() {
                *c = if j < N_STATES {
                    model.a[(N_DOF + i, j)]
                } else {
                    model.b[(N_DOF + i, j - N_STATES)]
                };
            }
        }
        let p = &model.params;
        AccelerationRows {
            cols,
            head: [p.nx, p.nz, p.hx, p.hz],
            seat: [p.kx, p.kz, p.ktheta, p.cx, p.cz, p.ctheta],
        }
    }

    /// [`LinearModel::head_acceleration`], the same arithmetic.
    #[inline(always)]
    fn head_acceleration(&self, qdd: &Vec5) -> (f64, f64) {
        let [nx, nz, hx, hz] = self.head;
        let ax = qdd[0] + nz * qdd[2] + hz * qdd[3];
        let az = qdd[1] - nx * qdd[2] - hx * qdd[3];
        (ax, az)
    }

    /// [`LinearModel::seat_loads`], the same arithmetic.
    #[inline(always)]
    fn seat_loads(&self, x: &Vec10, v: &InputVec) -> [f64; 3] {
        let [kx, kz, ktheta, cx, cz, ctheta] = self.seat;
        let fx = kx * (x[0] - v[0]) + cx * (x[5] - v[3]) - v[6];
        let fz = kz * (x[1] - v[1]) + cz * (x[6] - v[4]) - v[7];
        let my = ktheta * (x[2] - v[2]) + ctheta * (x[7] - v[5]) - v[8];
        [fx, fz, my]
    }

    /// q'' = A_lower x + B_lower v, bit-identical to [`LinearModel::accelerations`].
    #[inline(always)]
    fn accelerations(&self, x: &Vec10, v: &InputVec) -> Vec5 {
        let flat = self.cols.as_flattened();
        let (a, b) = flat.split_at(N_STATES * ACC_ROWS);
        let mut out = [0.0; ACC_ROWS];
        mat_vec_sum::<ACC_ROWS, ACC_ROWS, N_STATES, N_INPUTS>(
            a,
            x.as_slice(),
            b,
            v.as_slice(),
            &mut out,
        );
        Vec5::from_column_slice(&out[..N_DOF])
    }
}

/// What a simulator derives from its model and never changes: the model, the step path's
/// acceleration rows and the store of discretisations. Shared (behind an `Arc`) by every
/// simulator of a bit-identical model in the process, so that N instances with the same
/// parameters read one copy of the ~2.5 KiB of matrices per step instead of N copies.
#[derive(Debug)]
struct Core {
    /// The q'' rows of (model.a, model.b) and the output parameters, laid out for the step.
    acc: AccelerationRows,
    /// The linear model being simulated.
    model: LinearModel,
    /// Its discretisations per step size.
    zohs: Arc<SharedZohs>,
}

/// The key of a model in the registry: the bits of its parameters and of A and B (a model's
/// results depend on nothing else).
fn registry_key(model: &LinearModel) -> Box<[u64]> {
    let params = model.params.to_array();
    params
        .iter()
        .chain(model.a.iter())
        .chain(model.b.iter())
        .map(|x| x.to_bits())
        .collect()
}

/// The registry: key to core, held weakly (a core lives while a simulator or an FMU state copy
/// uses it, and removes its entry when dropped). `None` when empty, so that nothing stays
/// allocated once the last simulator is gone (an FMU library unloaded then leaks nothing).
type Registry = Option<HashMap<Box<[u64]>, Weak<Core>>>;

/// The process-wide registry of cores.
static CORES: Mutex<Registry> = Mutex::new(None);

/// The registry, taken even if a panicking holder poisoned it (entries are inserted and
/// removed whole, so it is always consistent).
fn registry() -> MutexGuard<'static, Registry> {
    CORES.lock().unwrap_or_else(PoisonError::into_inner)
}

impl Core {
    /// The core of `model`: the registered one for a bit-identical model, or a new one.
    fn shared(model: LinearModel) -> Arc<Core> {
        let key = registry_key(&model);
        let mut cores = registry();
        let map = cores.get_or_insert_with(HashMap::new);
        if let Some(core) = map.get(&key).and_then(Weak::upgrade) {
            return core;
        }
        let core = Arc::new(Core {
            acc: AccelerationRows::new(&model),
            zohs: Arc::new(SharedZohs::new(&model.a, &model.b)),
            model,
        });
        map.insert(key, Arc::downgrade(&core));
        core
    }
}

impl Drop for Core {
    /// Removes the entries of cores nobody uses (this one among them) from the registry.
    fn drop(&mut self) {
        let mut cores = registry();
        if let Some(map) = cores.as_mut() {
            map.retain(|_, core| core.strong_count() > 0);
            if map.is_empty() {
                *cores = None;
            }
        }
    }
}

/// Number of seat displacements the simulator integrates (xs, zs, thetas).
pub const N_SEAT_DISPLACEMENTS: usize = 3;

/// Where the body's seat displacements come from.
///
/// In both modes the simulator integrates the seat velocities it is given into the seat
/// displacements `seat` (`seat' = [xs', zs', thetas']`, exact for velocities held over the
/// step: the displacement ramps linearly within the step). Only in [`SeatInput::Velocity`]
/// does the body see them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SeatInput {
    /// The input vector's seat displacements drive the body (the plant's original
    /// behaviour; bit-identical to it).
    #[default]
    DisplacementAndVelocity,
    /// The integrated seat displacements drive the body; the input vector's seat
    /// displacements are ignored. Per step of length h with the velocity r held, the seat is
    /// at p + r t for t in [0, h] (p its integrated displacement at the start of the step),
    /// and the body's state is advanced exactly for that piecewise-linear seat motion
    /// (`ad x + bd [p; r; u] + ramp r`, see [`crate::Zoh::ramp`]).
    Velocity,
}

impl SeatInput {
    /// The mode of the plant FMU's Integer parameter `seat_input`: 1 =
    /// displacement_and_velocity, 2 = velocity (an Integer rather than an Enumeration because
    /// libcosim 0.11, the OSP master, drops FMI 2.0 Enumeration variables).
    pub fn from_code(value: f64) -> Result<SeatInput, String> {
        match value {
            1.0 => Ok(SeatInput::DisplacementAndVelocity),
            2.0 => Ok(SeatInput::Velocity),
            v => Err(format!(
                "seat_input = {v} is not a seat input mode (1 = displacement_and_velocity, \
                 2 = velocity)"
            )),
        }
    }
}

/// The plant simulator the FMU wraps: the state x (perturbation from static equilibrium,
/// x = [q; q']), the integrated seat displacements, a small cache of discretisations per step
/// size, and the model data shared with every simulator of a bit-identical model (immutable,
/// so sharing changes no result: each simulator's state and cache are its own).
#[derive(Clone, Debug)]
#[repr(C)]
pub struct PlantSimulator {
    /// The state x = [x1, z1, theta1, theta2, s3, and their rates], from static equilibrium.
    pub x: Vec10,
    /// The integrated seat displacements [xs, zs, thetas] (the integral of the seat
    /// velocities given to the steps, from 0 at equilibrium); they drive the body only in
    /// [`SeatInput::Velocity`].
    pub seat: [f64; N_SEAT_DISPLACEMENTS],
    /// Where the body's seat displacements come from.
    seat_input: SeatInput,
    /// Discretisations of (model.a, model.b) per step size, in front of the shared store.
    cache: ZohCache,
    /// The model and what the step reads of it, shared.
    core: Arc<Core>,
}

impl PlantSimulator {
    /// A simulator at static equilibrium (x = 0) taking the seat displacements as inputs
    /// ([`SeatInput::DisplacementAndVelocity`]).
    pub fn new(model: LinearModel) -> Self {
        Self::with_seat_input(model, SeatInput::DisplacementAndVelocity)
    }

    /// A simulator at static equilibrium (x = 0, seat displacements 0) in the given mode.
    pub fn with_seat_input(model: LinearModel, seat_input: SeatInput) -> Self {
        let core = Core::shared(model);
        PlantSimulator {
            cache: ZohCache::with_store(Arc::clone(&core.zohs)),
            core,
            x: Vec10::zeros(),
            seat: [0.0; N_SEAT_DISPLACEMENTS],
            seat_input,
        }
    }

    /// Where the body's seat displacements come from.
    #[inline]
    pub fn seat_input(&self) -> SeatInput {
        self.seat_input
    }

    /// The input vector the body sees for the given one: `v` itself, or in
    /// [`SeatInput::Velocity`] `v` with its seat displacements replaced by the integrated ones.
    #[inline(always)]
    pub fn effective_input(&self, v: &InputVec) -> InputVec {
        let mut effective = *v;
        if self.seat_input == SeatInput::Velocity {
            effective.as_mut_slice()[..N_SEAT_DISPLACEMENTS].copy_from_slice(&self.seat);
        }
        effective
    }

    /// The state, integrated seat displacements and effective input after a step of `h`
    /// with `v` held (not stored).
    #[inline(always)]
    fn advance(&mut self, v: &InputVec, h: f64) -> (Vec10, [f64; N_SEAT_DISPLACEMENTS], InputVec) {
        let mut seat = self.seat;
        for (i, s) in seat.iter_mut().enumerate() {
            *s += h * v[N_SEAT_DISPLACEMENTS + i];
        }
        match self.seat_input {
            SeatInput::DisplacementAndVelocity => (self.cache.get(h).step(&self.x, v), seat, *v),
            SeatInput::Velocity => {
                let start = self.effective_input(v);
                let x = self.cache.get(h).step_ramped(&self.x, &start);
                let mut end = start;
                end.as_mut_slice()[..N_SEAT_DISPLACEMENTS].copy_from_slice(&seat);
                (x, seat, end)
            }
        }
    }

    /// True if `self` and `other` share their model data (bit-identical models).
    pub fn shares_model_with(&self, other: &PlantSimulator) -> bool {
        Arc::ptr_eq(&self.core, &other.core)
    }

    /// Advances the state by `h` seconds with the input `v` = [xs, zs, thetas, xs', zs',
    /// thetas', Fx, Fz, My] held constant (exact zero-order hold; in [`SeatInput::Velocity`]
    /// the seat displacements of `v` are replaced by the integrated ones, which ramp over the
    /// step). No heap allocation; the discretisation for a new `h` is computed once and
    /// cached. A non-finite `h` makes the state NaN: the caller checks its arguments.
    #[inline]
    pub fn step(&mut self, v: &InputVec, h: f64) {
        let (x, seat, _) = self.advance(v, h);
        self.x = x;
        self.seat = seat;
    }

    /// [`PlantSimulator::step`] and then [`PlantSimulator::accelerations`] at the new state,
    /// in one pass (the plant FMU's step path; bit-identical to the two calls). If the new
    /// state would not be finite the state is left unchanged and `None` is returned.
    /// Always inlined, so that a caller compiled for wider vector registers vectorises it so.
    #[inline(always)]
    pub fn step_checked(&mut self, v: &InputVec, h: f64) -> Option<Vec5> {
        let (x, seat, end) = self.advance(v, h);
        // x * 0 is 0 for a finite x and NaN otherwise: one vectorised test for all thirteen.
        let probe = x.iter().chain(&seat).fold(0.0, |acc, s| acc + s * 0.0);
        if probe != 0.0 {
            return None;
        }
        self.x = x;
        self.seat = seat;
        Some(self.core.acc.accelerations(&x, &end))
    }

    /// The linear model being simulated.
    #[inline]
    pub fn model(&self) -> &LinearModel {
        &self.core.model
    }

    /// The current state.
    #[inline]
    pub fn state(&self) -> &Vec10 {
        &self.x
    }

    /// Replaces the current state.
    pub fn set_state(&mut self, x: Vec10) {
        self.x = x;
    }

    /// Returns to static equilibrium (x = 0, integrated seat displacements 0).
    pub fn reset(&mut self) {
        self.x = Vec10::zeros();
        self.seat = [0.0; N_SEAT_DISPLACEMENTS];
    }

    /// Generalised accelerations q'' at the current state for input `v` (in
    /// [`SeatInput::Velocity`] with the integrated seat displacements).
    #[inline]
    pub fn accelerations(&self, v: &InputVec) -> Vec5 {
        self.core
            .acc
            .accelerations(&self.x, &self.effective_input(v))
    }

    /// [`LinearModel::head_acceleration`] of the model (bit-identical), from the step path's
    /// compact copy of its parameters.
    #[inline]
    pub fn head_acceleration(&self, qdd: &Vec5) -> (f64, f64) {
        self.core.acc.head_acceleration(qdd)
    }

    /// [`LinearModel::seat_loads`] of the model at the current state (bit-identical), from
    /// the step path's compact copy of its parameters (in [`SeatInput::Velocity`] with the
    /// integrated seat displacements).
    #[inline]
    pub fn seat_loads(&self, v: &InputVec) -> [f64; 3] {
        self.core.acc.seat_loads(&self.x, &self.effective_input(v))
    }

    /// Number of step sizes whose discretisation is cached.
    pub fn cached_step_sizes(&self) -> usize {
        self.cache.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Params, Zoh};

    #[test]
    fn identical_models_share_their_data_and_others_do_not() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        let first = PlantSimulator::new(model.clone());
        let second = PlantSimulator::new(model.clone());
        assert!(first.shares_model_with(&second));
        assert!(first.shares_model_with(&first.clone()));
        let mut heavier = Params::DEFAULT;
        heavier.m1 *= 1.0 + f64::EPSILON;
        let other = PlantSimulator::new(LinearModel::new(&heavier).expect("valid"));
        assert!(!first.shares_model_with(&other));
        assert_eq!(other.model().params.m1, heavier.m1);
    }

    #[test]
    fn sharing_changes_no_result() {
        // Two simulators of one model with different step-size histories, against the plain
        // discretisation computed here: every state bit-identical.
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        let mut first = PlantSimulator::new(model.clone());
        let mut second = PlantSimulator::new(model.clone());
        let mut x_first = Vec10::zeros();
        let mut x_second = Vec10::zeros();
        for k in 0..200 {
            let v = InputVec::from_fn(|i, _| ((i * 5 + k) as f64 * 0.31).sin() * 1e-2);
            let h_first = 1e-3 * (1 + k % 3) as f64;
            let h_second = 1e-3 * (1 + k % 11) as f64;
            first.step(&v, h_first);
            second.step(&v, h_second);
            x_first = Zoh::new(&model.a, &model.b, h_first).step(&x_first, &v);
            x_second = Zoh::new(&model.a, &model.b, h_second).step(&x_second, &v);
            assert_eq!(*first.state(), x_first, "step {k}");
            assert_eq!(*second.state(), x_second, "step {k}");
        }
    }

    #[test]
    fn a_non_finite_step_leaves_the_state() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        let mut sim = PlantSimulator::new(model);
        let v = InputVec::from_element(1e-3);
        sim.step_checked(&v, 1e-3).expect("finite");
        let before = *sim.state();
        let mut bad = v;
        bad[7] = f64::INFINITY;
        assert!(sim.step_checked(&bad, 1e-3).is_none());
        bad[7] = f64::NAN;
        assert!(sim.step_checked(&bad, 1e-3).is_none());
        assert_eq!(*sim.state(), before);
    }

    #[test]
    fn accelerations_are_the_models_bit_for_bit() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        let mut sim = PlantSimulator::new(model.clone());
        for k in 0..50 {
            let v = InputVec::from_fn(|i, _| ((i * 7 + k) as f64 * 0.29).sin() * 1e-2);
            let mut plain = sim.clone();
            plain.step(&v, 1e-3);
            let fused = sim.step_checked(&v, 1e-3).expect("finite");
            assert_eq!(sim.state(), plain.state());
            let got = sim.accelerations(&v);
            let want = model.accelerations(sim.state(), &v);
            for i in 0..N_DOF {
                assert_eq!(got[i].to_bits(), want[i].to_bits(), "step {k}, row {i}");
                assert_eq!(fused[i].to_bits(), want[i].to_bits(), "step {k}, row {i}");
            }
            assert_eq!(sim.head_acceleration(&got), model.head_acceleration(&got));
            assert_eq!(sim.seat_loads(&v), model.seat_loads(sim.state(), &v));
        }
    }
}
