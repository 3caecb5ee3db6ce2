//! The master loops that the `native-master` binary times and the smoke test runs: each FMU
//! alone, the plant + controller loop, and the vehicle + plant + controller loop.

use std::rc::Rc;
use std::time::Instant;

use crate::fmu::{Fmu, FmuError, Instance};
use crate::stats::Summary;

/// The plant's model identifier.
pub const PLANT: &str = "SeatedBody5DOF";
/// The controller's model identifier.
pub const CONTROLLER: &str = "PolePlacementController";
/// The vehicle FMUs' model identifiers (benchmarked when their archives exist).
pub const VEHICLES: [&str; 2] = ["QuarterCarSeat", "HalfCarSeat"];

/// The plant's ten state outputs (also the controller's state inputs).
pub const STATES: [&str; 10] = [
    "x1",
    "z1",
    "theta1",
    "theta2",
    "s3",
    "x1_dot",
    "z1_dot",
    "theta1_dot",
    "theta2_dot",
    "s3_dot",
];
/// The plant's seat-motion inputs.
pub const SEAT_MOTION: [&str; 6] = [
    "seat_x",
    "seat_z",
    "seat_pitch",
    "seat_vx",
    "seat_vz",
    "seat_pitch_rate",
];
/// The actuator loads: controller outputs, plant inputs.
pub const ACTUATORS: [&str; 3] = ["Fx", "Fz", "My"];
/// The plant outputs other than the states.
pub const PLANT_OTHER_OUTPUTS: [&str; 10] = [
    "x1_ddot",
    "z1_ddot",
    "theta1_ddot",
    "theta2_ddot",
    "s3_ddot",
    "head_ax",
    "head_az",
    "seat_Fx",
    "seat_Fz",
    "seat_My",
];

/// Times `steps` calls of `step(k)` (k counting on across runs), `runs` times after one
/// warm-up run; returns ns per call of each run.
pub fn time_runs(
    runs: usize,
    steps: usize,
    mut step: impl FnMut(usize) -> Result<(), FmuError>,
) -> Result<Summary, FmuError> {
    let mut k = 0;
    let mut per_call = Vec::with_capacity(runs);
    for run in 0..=runs {
        let start = Instant::now();
        for _ in 0..steps {
            step(k)?;
            k += 1;
        }
        let ns = start.elapsed().as_nanos() as f64 / steps as f64;
        if run > 0 {
            per_call.push(ns);
        }
    }
    Ok(Summary::of(&per_call))
}

/// Steps in the precomputed input tables (the loops cycle through them, so the master's own
/// work per step is a table read, not trigonometry).
pub const TABLE_STEPS: usize = 4096;

/// The benchmark seat motion ([`crate::seat_motion`]) of steps 0..[`TABLE_STEPS`].
pub fn motion_table(h: f64) -> Vec<[f64; 6]> {
    (0..TABLE_STEPS).map(|k| crate::seat_motion(k, h)).collect()
}

/// The Real inputs and outputs of an FMU and its input values of steps 0..[`TABLE_STEPS`],
/// computed once and shared by every [`Single`] instance of that FMU.
pub struct SingleTable {
    in_vrs: Vec<u32>,
    /// Input values of steps 0..TABLE_STEPS, row after row.
    in_table: Vec<f64>,
    out_vrs: Vec<u32>,
}

impl SingleTable {
    /// The table of `fmu` at step size `h`: the plant gets the benchmark seat motion and no
    /// actuator load; any other FMU a small sine per input (a millimetre, a milliradian or a
    /// newton in SI units).
    pub fn new(fmu: &Fmu, h: f64) -> Rc<SingleTable> {
        let real = |c: &str| -> Vec<u32> {
            fmu.variables
                .iter()
                .filter(|v| v.causality == c && v.var_type == crate::fmu::VarType::Real)
                .map(|v| v.vr)
                .collect()
        };
        let in_vrs = real("input");
        let out_vrs = real("output");
        let n = in_vrs.len();
        let mut in_table = vec![0.0; n * TABLE_STEPS];
        let is_plant = fmu.model_identifier == PLANT;
        for (k, values) in in_table.chunks_mut(n.max(1)).enumerate().take(TABLE_STEPS) {
            if is_plant {
                values[..6].copy_from_slice(&crate::seat_motion(k, h));
            } else {
                for (i, v) in values.iter_mut().enumerate() {
                    let phase = i as f64 * 0.7;
                    *v = 1e-3 * (2.0 * std::f64::consts::PI * 1.5 * k as f64 * h + phase).sin();
                }
            }
        }
        Rc::new(SingleTable {
            in_vrs,
            in_table,
            out_vrs,
        })
    }
}

/// One FMU driven alone with all its Real inputs set and all its Real outputs read each step.
pub struct Single<'a> {
    /// The instance.
    pub inst: Instance<'a>,
    table: Rc<SingleTable>,
    /// The outputs read at the last step.
    pub out_values: Vec<f64>,
    h: f64,
}

impl<'a> Single<'a> {
    /// Starts an instance of `fmu` with default parameters (and its own input table).
    pub fn new(fmu: &'a Fmu, h: f64) -> Result<Self, FmuError> {
        Single::with_table(fmu, SingleTable::new(fmu, h), h)
    }

    /// Starts an instance of `fmu` with default parameters, sharing `table` (made by
    /// [`SingleTable::new`] for the same FMU and h).
    pub fn with_table(fmu: &'a Fmu, table: Rc<SingleTable>, h: f64) -> Result<Self, FmuError> {
        Single::with_params(fmu, table, h, &[])
    }

    /// As [`Single::with_table`], with these parameters set before initialisation.
    pub fn with_params(
        fmu: &'a Fmu,
        table: Rc<SingleTable>,
        h: f64,
        params: &[(&str, f64)],
    ) -> Result<Self, FmuError> {
        Ok(Single {
            inst: fmu.start(&format!("{}-single", fmu.model_identifier), params)?,
            out_values: vec![0.0; table.out_vrs.len()],
            table,
            h,
        })
    }

    /// `fmi2DoStep` only (inputs as last set).
    #[inline]
    pub fn do_step(&mut self) -> Result<(), FmuError> {
        self.inst.do_step(self.h)
    }

    /// setReal of every Real input, doStep, getReal of every Real output.
    pub fn set_step_get(&mut self, k: usize) -> Result<(), FmuError> {
        let t = &*self.table;
        let n = t.in_vrs.len();
        let at = (k % TABLE_STEPS) * n;
        self.inst.set_real(&t.in_vrs, &t.in_table[at..at + n])?;
        self.inst.do_step(self.h)?;
        self.inst.get_real(&t.out_vrs, &mut self.out_values)
    }
}

/// The plant + controller loop (Gauss-Seidel, fixed h), the same sequence of calls as
/// `scripts/bench/fmpy_loop.py`: per step k,
/// plant getReal(states) -> controller setReal(states, seat position) -> controller
/// getReal(Fx Fz My) -> controller doStep -> plant setReal(seat motion, Fx Fz My) -> plant
/// getReal(accelerations, head, seat loads) -> plant doStep. Seven FMI calls.
pub struct ClosedLoop<'a> {
    /// The plant instance.
    pub plant: Instance<'a>,
    /// The controller instance.
    pub ctrl: Instance<'a>,
    p_states: Vec<u32>,
    p_inputs: Vec<u32>,
    p_other: Vec<u32>,
    c_inputs: Vec<u32>,
    c_outputs: Vec<u32>,
    /// The plant states read at the last step.
    pub states: [f64; 10],
    c_in: [f64; 13],
    /// The controller outputs of the last step.
    pub forces: [f64; 3],
    p_in: [f64; 9],
    /// The plant's other outputs read at the last step.
    pub other: [f64; 10],
    motion: Vec<[f64; 6]>,
    h: f64,
}

impl<'a> ClosedLoop<'a> {
    /// Starts both with default parameters.
    pub fn new(plant: &'a Fmu, ctrl: &'a Fmu, h: f64) -> Result<Self, FmuError> {
        let mut c_in_names: Vec<&str> = STATES.to_vec();
        c_in_names.extend_from_slice(&SEAT_MOTION[..3]);
        let mut p_in_names: Vec<&str> = SEAT_MOTION.to_vec();
        p_in_names.extend_from_slice(&ACTUATORS);
        Ok(ClosedLoop {
            p_states: plant.vrs(&STATES)?,
            p_inputs: plant.vrs(&p_in_names)?,
            p_other: plant.vrs(&PLANT_OTHER_OUTPUTS)?,
            c_inputs: ctrl.vrs(&c_in_names)?,
            c_outputs: ctrl.vrs(&ACTUATORS)?,
            plant: plant.start("plant", &[])?,
            ctrl: ctrl.start("controller", &[])?,
            states: [0.0; 10],
            c_in: [0.0; 13],
            forces: [0.0; 3],
            p_in: [0.0; 9],
            other: [0.0; 10],
            motion: motion_table(h),
            h,
        })
    }

    /// One loop step with the seat motion `w` = [xs, zs, thetas, xs', zs', thetas'].
    #[inline]
    pub fn step_with(&mut self, w: &[f64; 6]) -> Result<(), FmuError> {
        self.plant.get_real(&self.p_states, &mut self.states)?;
        self.c_in[..10].copy_from_slice(&self.states);
        self.c_in[10..].copy_from_slice(&w[..3]);
        self.ctrl.set_real(&self.c_inputs, &self.c_in)?;
        self.ctrl.get_real(&self.c_outputs, &mut self.forces)?;
        self.ctrl.do_step(self.h)?;
        self.p_in[..6].copy_from_slice(w);
        self.p_in[6..].copy_from_slice(&self.forces);
        self.plant.set_real(&self.p_inputs, &self.p_in)?;
        self.plant.get_real(&self.p_other, &mut self.other)?;
        self.plant.do_step(self.h)
    }

    /// Only the plant's four calls of a loop step (getReal states, setReal, getReal other
    /// outputs, doStep), with the controller's last forces: what the plant costs the loop.
    #[inline]
    pub fn plant_calls(&mut self, k: usize) -> Result<(), FmuError> {
        let w = self.motion[k % TABLE_STEPS];
        self.plant.get_real(&self.p_states, &mut self.states)?;
        self.p_in[..6].copy_from_slice(&w);
        self.p_in[6..].copy_from_slice(&self.forces);
        self.plant.set_real(&self.p_inputs, &self.p_in)?;
        self.plant.get_real(&self.p_other, &mut self.other)?;
        self.plant.do_step(self.h)
    }

    /// One loop step with the benchmark seat motion of step `k`.
    #[inline]
    pub fn step(&mut self, k: usize) -> Result<(), FmuError> {
        let w = self.motion[k % TABLE_STEPS];
        self.step_with(&w)
    }

    /// True if every value read so far is finite.
    pub fn all_finite(&self) -> bool {
        self.states
            .iter()
            .chain(self.forces.iter())
            .chain(self.other.iter())
            .all(|v| v.is_finite())
    }
}

/// A vehicle FMU in front of the plant + controller loop: each step the vehicle's outputs
/// whose names are plant inputs (the seat port) drive the plant, and the plant's outputs whose
/// names are vehicle inputs (the seat loads) are fed back with one step's delay.
pub struct VehicleLoop<'a> {
    /// The vehicle instance.
    pub vehicle: Instance<'a>,
    /// The plant + controller loop behind it.
    pub inner: ClosedLoop<'a>,
    v_out: Vec<u32>,
    /// Where each vehicle output goes in the seat motion (index into [`SEAT_MOTION`]).
    v_out_slot: Vec<usize>,
    v_out_values: Vec<f64>,
    v_in: Vec<u32>,
    /// Where each vehicle input comes from in the plant's other outputs.
    v_in_slot: Vec<usize>,
    v_in_values: Vec<f64>,
    h: f64,
}

impl<'a> VehicleLoop<'a> {
    /// Starts all three with default parameters; fails if the vehicle has no seat-motion
    /// output named like a plant input.
    pub fn new(vehicle: &'a Fmu, plant: &'a Fmu, ctrl: &'a Fmu, h: f64) -> Result<Self, FmuError> {
        let mut v_out = Vec::new();
        let mut v_out_slot = Vec::new();
        for (slot, name) in SEAT_MOTION.iter().enumerate() {
            if let Ok(v) = vehicle.variable(name) {
                if v.causality == "output" {
                    v_out.push(v.vr);
                    v_out_slot.push(slot);
                }
            }
        }
        if v_out.is_empty() {
            return Err(FmuError(format!(
                "{}: no output named like a plant seat input ({})",
                vehicle.model_identifier,
                SEAT_MOTION.join(", ")
            )));
        }
        let mut v_in = Vec::new();
        let mut v_in_slot = Vec::new();
        for (slot, name) in PLANT_OTHER_OUTPUTS.iter().enumerate() {
            if let Ok(v) = vehicle.variable(name) {
                if v.causality == "input" {
                    v_in.push(v.vr);
                    v_in_slot.push(slot);
                }
            }
        }
        Ok(VehicleLoop {
            vehicle: vehicle.start("vehicle", &[])?,
            inner: ClosedLoop::new(plant, ctrl, h)?,
            v_out_values: vec![0.0; v_out.len()],
            v_out,
            v_out_slot,
            v_in_values: vec![0.0; v_in.len()],
            v_in,
            v_in_slot,
            h,
        })
    }

    /// One step: vehicle getReal(seat port) -> [vehicle setReal(seat loads)] -> vehicle
    /// doStep -> the plant + controller step.
    #[inline]
    pub fn step(&mut self) -> Result<(), FmuError> {
        self.vehicle.get_real(&self.v_out, &mut self.v_out_values)?;
        if !self.v_in.is_empty() {
            for (value, &slot) in self.v_in_values.iter_mut().zip(&self.v_in_slot) {
                *value = self.inner.other[slot];
            }
            self.vehicle.set_real(&self.v_in, &self.v_in_values)?;
        }
        self.vehicle.do_step(self.h)?;
        let mut w = [0.0; 6];
        for (&value, &slot) in self.v_out_values.iter().zip(&self.v_out_slot) {
            w[slot] = value;
        }
        self.inner.step_with(&w)
    }

    /// True if every value read so far is finite.
    pub fn all_finite(&self) -> bool {
        self.inner.all_finite() && self.v_out_values.iter().all(|v| v.is_finite())
    }
}
