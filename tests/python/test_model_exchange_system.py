"""A monolithic Model Exchange run of QuarterCarSeat + SeatedBody5DOF + PolePlacementController
with a small ME master of our own (fixed-step RK4 over the three FMUs' fmi2GetDerivatives, all
couplings resolved at every stage) against seatvib.monolithic, next to the co-simulation
(Gauss-Seidel) error, which is first order in h (issue 12)."""

from __future__ import annotations

from ctypes import c_double

import numpy as np
import pytest

import fmpy
from fmpy.fmi2 import FMU2Model

from conftest import rel_err, require_fmu
from seatvib import monolithic, system
from test_system import BUMP, CHANNELS, CONVERGENCE_T

SEAT = ["seat_x", "seat_z", "seat_pitch", "seat_vx", "seat_vz", "seat_pitch_rate"]
LOADS = ["seat_Fx", "seat_Fz", "seat_My"]
FORCES = ["Fx", "Fz", "My"]
PLANT_STATES = ["x1", "z1", "theta1", "theta2", "s3", "x1_dot", "z1_dot", "theta1_dot",
                "theta2_dot", "s3_dot"]


class _Model:
    def __init__(self, model_id, tmp_path, start=None):
        path = require_fmu(model_id)
        self.md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        unzip = fmpy.extract(str(path), str(tmp_path / model_id))
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=unzip,
                             modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName=model_id)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (start or {}).items():
            v = next(v for v in self.md.modelVariables if v.name == name)
            (self.fmu.setReal if v.type == "Real" else self.fmu.setInteger)([v.valueReference], [value])
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        self.nx = len(self.md.derivatives)
        self.buf = (c_double * max(self.nx, 1))()

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def states(self):
        self.fmu.getContinuousStates(self.buf, self.nx)
        return np.array(self.buf[: self.nx])

    def set_states(self, x):
        self.fmu.setContinuousStates((c_double * self.nx)(*x), self.nx)

    def derivatives(self):
        self.fmu.getDerivatives(self.buf, self.nx)
        return np.array(self.buf[: self.nx])


def me_run(tmp_path, h, t_end):
    veh = _Model("QuarterCarSeat", tmp_path, BUMP)
    plant = _Model("SeatedBody5DOF", tmp_path)
    ctrl = _Model("PolePlacementController", tmp_path)
    nv = veh.nx

    def couple(t, X):
        for m in (veh, plant, ctrl):
            m.fmu.setTime(t)
        veh.set_states(X[:nv])
        plant.set_states(X[nv:])
        seat = veh.get(SEAT)  # states only: no dependency on the loads
        plant.set(SEAT, seat)
        ctrl.set(PLANT_STATES, plant.get(PLANT_STATES))
        ctrl.set(["seat_x", "seat_z", "seat_pitch"], seat[:3])
        plant.set(FORCES, ctrl.get(FORCES))
        veh.set(LOADS, plant.get(LOADS))

    def rhs(t, X):
        couple(t, X)
        return np.concatenate([veh.derivatives(), plant.derivatives()])

    names = ["seat_z", "seat_vz", "sprung_z"]
    X = np.concatenate([veh.states(), plant.states()])
    n = int(round(t_end / h))
    out = {k: [] for k in CHANNELS}
    t_grid = np.arange(n + 1) * h

    def record(t, X):
        couple(t, X)
        for k, v in zip(names, veh.get(names)):
            out[k].append(v)
        pn = [c for c in CHANNELS if c not in names and c not in FORCES]
        for k, v in zip(pn, plant.get(pn)):
            out[k].append(v)
        for k, v in zip(FORCES, ctrl.get(FORCES)):
            out[k].append(v)

    record(0.0, X)
    for i in range(n):
        t = i * h
        k1 = rhs(t, X)
        k2 = rhs(t + h / 2, X + h / 2 * k1)
        k3 = rhs(t + h / 2, X + h / 2 * k2)
        k4 = rhs(t + h, X + h * k3)
        X = X + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        record(t + h, X)
    for m in (veh, plant, ctrl):
        m.fmu.terminate()
        m.fmu.freeInstance()
    return t_grid, {k: np.array(v) for k, v in out.items()}


@pytest.mark.timeout(300)
def test_monolithic_me_run_has_no_coupling_error_unlike_co_simulation(tmp_path):
    vfmu = str(require_fmu("QuarterCarSeat"))
    ctrl = str(require_fmu("PolePlacementController"))
    mono = monolithic.quarter_car_system(vfmu, closed_loop=True, vehicle_params=BUMP, controller_fmu=ctrl)
    ref = mono.simulate(CONVERGENCE_T, dt=1e-4)
    rows = []
    for h in [4e-3, 2e-3, 1e-3]:
        cs = system.simulate(vfmu, CONVERGENCE_T, h, closed_loop=True, vehicle_params=BUMP,
                             scheme="gauss-seidel")
        s = monolithic.sample(ref, cs.t)
        cs_err = max(rel_err(cs[n], s[n]) for n in CHANNELS)
        t, me = me_run(tmp_path, h, CONVERGENCE_T)
        s = monolithic.sample(ref, t)
        me_err = max(rel_err(me[n], s[n]) for n in CHANNELS)
        rows.append((h, cs_err, me_err))
    print("\n  h      CS Gauss-Seidel error   ME (RK4 over fmi2GetDerivatives) error")
    for h, c, m in rows:
        print(f"  {h:.0e}  {c:.3e}               {m:.3e}")
    for h, c, m in rows:
        # No coupling error: what is left is RK4's own truncation error (4th order in h, down
        # to the reference's accuracy: lsim at dt = 1e-4 of a linearly interpolated road), far
        # below the co-simulation's first-order coupling error at every h.
        assert m < c / 100, (h, c, m)
    assert rows[-1][2] < 1e-5, rows
    assert rows[-1][1] < rows[0][1] / 3  # the CS error falls (first order)
