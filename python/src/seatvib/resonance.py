"""Resonance runs through the FMUs: a seat sine at a frequency (an open-loop natural frequency,
typically) through the closed loop plant + controller (seatvib.master.ClosedLoop, Gauss-Seidel
at h = 1 ms) or the plant alone (seatvib.master.plant_loop), from rest, and the steady-state
phasors of the five DOFs and the head accelerations fitted over the last whole periods
(seatvib.lti.fit_sinusoid). Used by scripts/generate/resonance_table.py and by the tests
(tests/python/closed_loop.py, which opens the instances with FMU logging on).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import cosim, master
from .interface import ACTUATORS, HEAD, Q
from .lti import fit_sinusoid, last_periods

DIRECTIONS = ["xs", "zs", "thetas"]
# 5 mm (xs, zs) / 5 mrad (thetas)
AMPLITUDE = {"xs": 5e-3, "zs": 5e-3, "thetas": 5e-3}
H = 1e-3
RECORD = Q + HEAD


# ---- FMU access -------------------------------------------------------------------------------


@dataclass
class Fmus:
    """The plant and controller FMUs (seatvib.fmu extracts each once per process)."""

    plant_path: Path
    ctrl_path: Path

    @classmethod
    def from_dir(cls, fmu_dir=None) -> "Fmus":
        return cls(*cosim.plant_and_controller(fmu_dir))

    def plant(self, name: str = "plant") -> cosim.Slave:
        return cosim.Slave(self.plant_path, name)

    def controller(self, name: str = "controller") -> cosim.Slave:
        return cosim.Slave(self.ctrl_path, name)


def quiet(inst: cosim.Slave) -> cosim.Slave:
    """Turns off the per-call trace (category logAll) of an instantiated FMU; refusals
    (logStatusError) and events are still logged."""
    inst.fmu.setDebugLogging(False, ["logAll"])
    return inst


def start_quiet(inst: cosim.Slave, params: dict | None = None) -> cosim.Slave:
    """instantiate, logAll off, setupExperiment, enterInitializationMode, the start values
    `params` (any FMI type), exitInitializationMode."""
    return quiet(inst.instantiate()).initialize(params)


def start_loop(fmus: Fmus, plant_params=None, ctrl_params=None) -> master.ClosedLoop:
    """A plant and a controller instance, both initialised, as a seatvib.master.ClosedLoop at t = 0."""
    plant = start_quiet(fmus.plant(), plant_params)
    ctrl = start_quiet(fmus.controller(), ctrl_params)
    return master.ClosedLoop(plant, ctrl)


def free_loop(loop: master.ClosedLoop):
    for inst in (loop.ctrl, loop.plant):
        try:
            inst.free()
        except Exception as e:  # noqa: BLE001 - free the other one too
            print(f"freeing {inst.name} failed: {e}")


# ---- seat motion ------------------------------------------------------------------------------


def seat_sine(direction: str, f_hz: float, amplitude: float, t: np.ndarray) -> np.ndarray:
    """(len(t), 6) seat motion w = (xs, zs, thetas, xs', zs', thetas'): a sine in one direction,
    position and exact rate, w = Re(W e^{j w t}) with W_pos = -j a (a sin(w t))."""
    pos, vel = cosim.multisine(t, [f_hz], [amplitude], [0.0])
    return cosim.seat_from_displacement(t, pos, vel, DIRECTIONS.index(direction))


SINE_PHASOR = -1j  # a sin(w t) = Re(-j a e^{j w t})


# ---- resonance runs ---------------------------------------------------------------------------


def amplitudes(run: master.Record, f_hz: float, t_from: float, decays=None) -> np.ndarray:
    """(7,) complex phasors (RECORD order) of the sampled outputs, fitted by least squares over
    the last whole number of periods after t_from (optionally with known transient modes)."""
    m = last_periods(run.t, f_hz, t_from)
    return np.array([fit_sinusoid(run.t[m], run[n][m], f_hz, decays) for n in RECORD])


def resonance_case(fmus: Fmus, direction: str, f_hz: float, duration: float = 6.0,
                   t_fit: float = 3.0, h: float = H, decays=None, ctrl_params=None) -> dict:
    """Closed-loop run from rest with a seat sine (AMPLITUDE) in `direction` at f_hz.
    Returns phasors per unit seat displacement (7,) and peak |u| over the fitted window (3,)."""
    n = int(round(duration / h))
    t = np.arange(n) * h
    a = AMPLITUDE[direction]
    W = seat_sine(direction, f_hz, a, t)
    loop = start_loop(fmus, ctrl_params=ctrl_params)
    try:
        run = loop.run(W, h)
    finally:
        free_loop(loop)
    m = run.t >= t_fit
    return {
        "phasor": amplitudes(run, f_hz, t_fit, decays) / (SINE_PHASOR * a),
        "peak_u": np.abs(run.columns(ACTUATORS)[m]).max(axis=0),
        "run": run,
    }


def open_loop_case(fmus: Fmus, direction: str, f_hz: float, duration: float = 12.0,
                   t_fit: float = 6.0, h: float = H, decays=None) -> dict:
    n = int(round(duration / h))
    t = np.arange(n) * h
    a = AMPLITUDE[direction]
    W = seat_sine(direction, f_hz, a, t)
    plant = fmus.plant("plant_ol")
    try:
        run = master.plant_loop(start_quiet(plant), W, h)
    finally:
        plant.free()
    return {"phasor": amplitudes(run, f_hz, t_fit, decays) / (SINE_PHASOR * a), "run": run}
