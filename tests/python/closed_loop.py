"""The test-specific parts of the closed-loop runs: the resonance runs of seatvib.resonance
with instances that log (support's Instance), the shared fixtures, and the same loop in a
second master, libcosim.

The fmpy master loops themselves are the package's (seatvib.master, Gauss-Seidel at fixed step
h): `master.ClosedLoop` (plant + controller; the sampled closed loop is
x_{k+1} = Ad x_k + Bwd w_k + Bud (-K x_k + Kp T ub_k)) and `master.plant_loop` (the plant alone),
both recording row k at t_k with the inputs of step k.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

import fmpy
from support import ACTUATORS, FMU_DIR, HEAD, OUTPUTS, SEAT_INPUTS, STATES, Instance, Q, instances
from seatvib import cosim, master, resonance
from seatvib.interface import SEAT_POSITIONS
from seatvib.resonance import (  # noqa: F401 - re-exported to the test modules
    AMPLITUDE,
    DIRECTIONS,
    H,
    RECORD,
    SINE_PHASOR,
    amplitudes,
    free_loop,
    open_loop_case,
    quiet,
    resonance_case,
    seat_sine,
    start_loop,
    start_quiet,
)


@dataclass
class Fmus(resonance.Fmus):
    """seatvib.resonance.Fmus whose instances log (support.Instance)."""

    @classmethod
    def from_dir(cls, fmu_dir: Path = FMU_DIR) -> "Fmus":
        return cls(*cosim.plant_and_controller(fmu_dir))

    def plant(self, name: str = "plant") -> Instance:
        return Instance(self.plant_path, name)

    def controller(self, name: str = "controller") -> Instance:
        return Instance(self.ctrl_path, name)


# ---- pytest fixtures shared by the test modules (import them there) ----------------------------


@pytest.fixture(scope="session")
def fmus(plant_fmu, controller_fmu) -> Fmus:
    """Both FMUs (fails, not skips, when the controller FMU is not built)."""
    return Fmus(plant_fmu, controller_fmu)


@pytest.fixture
def make_controller(fmus):
    with instances(fmus.ctrl_path, "controller") as factory:
        yield factory


# ---- the same loop in libcosim (Open Simulation Platform, libcosimpy) --------------------------


def run_libcosim(plant_fmu: Path, ctrl_fmu: Path, W: np.ndarray, h: float = H,
                 ctrl_params: dict | None = None) -> master.Record:
    """Plant and controller as two local slaves of one libcosim CosimExecution, connected by
    value reference (plant x1 ... s3_dot -> controller inputs of the same names; controller
    Fx Fz My -> plant inputs); the prescribed seat motion W[k] is written before step k by an
    override manipulator (plant seat_x ... seat_pitch_rate and controller seat_x seat_z
    seat_pitch); a last-value observer reads the values after each step.

    libcosim's fixed-step algorithm is a Jacobi scheme: all slaves step from the values
    transferred after the previous step. So the controller computes u_k from x_k and ub_k during
    step k, but the plant receives it for step k+1:
        x_{k+1} = Ad x_k + Bwd w_k + Bud u_{k-1},
    one step of actuator delay compared with the Gauss-Seidel loop of seatvib.master. The
    returned record (the layout of master.ClosedLoop's) holds the values observed after step k,
    i.e. at t_{k+1} (the plant's accelerations there are evaluated with the inputs still held
    from step k)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    pmd = fmpy.read_model_description(str(plant_fmu))
    cmd = fmpy.read_model_description(str(ctrl_fmu))
    pvr = {v.name: v.valueReference for v in pmd.modelVariables}
    cvr = {v.name: v.valueReference for v in cmd.modelVariables}
    ctype = {v.name: v.type for v in cmd.modelVariables}
    step_ns = int(round(h * 1e9))
    assert abs(step_ns * 1e-9 - h) < 1e-15, "libcosim steps in whole nanoseconds"
    ex = CosimExecution.from_step_size(step_ns)
    ip = ex.add_local_slave(CosimLocalSlave(str(plant_fmu), "plant"))
    ic = ex.add_local_slave(CosimLocalSlave(str(ctrl_fmu), "controller"))
    if ip < 0 or ic < 0:
        raise RuntimeError(f"libcosim could not load the FMUs (slave indices {ip}, {ic})")
    for n in STATES:
        if ex.connect_real_variables(ip, pvr[n], ic, cvr[n]) != 0:
            raise RuntimeError(f"connect plant.{n} -> controller.{n} failed")
    for n in ACTUATORS:
        if ex.connect_real_variables(ic, cvr[n], ip, pvr[n]) != 0:
            raise RuntimeError(f"connect controller.{n} -> plant.{n} failed")
    for name, value in (ctrl_params or {}).items():
        if ctype[name] in ("Integer", "Enumeration"):
            ok = ex.integer_initial_value(ic, cvr[name], int(value))
        elif ctype[name] == "Boolean":
            ok = ex.boolean_initial_value(ic, cvr[name], bool(value))
        else:
            ok = ex.real_initial_value(ic, cvr[name], float(value))
        if not ok:
            raise RuntimeError(f"libcosim refused the initial value {name} = {value}")
    man = CosimManipulator.create_override()
    ex.add_manipulator(man)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)

    p_seat = [pvr[n] for n in SEAT_INPUTS]
    c_seat = [cvr[n] for n in SEAT_POSITIONS]
    p_out = [pvr[n] for n in OUTPUTS]
    c_out = [cvr[n] for n in ACTUATORS]
    n = len(W)
    data = np.empty((n, 3 + len(p_out)))
    for k in range(n):
        w = [float(v) for v in W[k]]
        if not (man.slave_real_values(ip, p_seat, w) and man.slave_real_values(ic, c_seat, w[:3])):
            raise RuntimeError("override manipulator refused the seat values")
        if not ex.step(1):
            raise RuntimeError(f"libcosim step {k} failed: {ex.status()}")
        data[k, :3] = obs.last_real_values(ic, c_out)
        data[k, 3:] = obs.last_real_values(ip, p_out)
    t_end = ex.status().current_time * 1e-9
    if abs(t_end - n * h) > 1e-9:
        raise RuntimeError(f"libcosim ended at {t_end}, expected {n * h}")
    t = (np.arange(n) + 1) * h
    names = SEAT_INPUTS + ACTUATORS + OUTPUTS
    return master.Record(t, names, np.hstack([np.asarray(W, dtype=float), data]), h)
