"""The plant as Model Exchange under a smooth (multisine) seat input, integrated by fmpy's CVode
at rtol 1e-10, against the exact analytic response of the reference A, B (issue 12).

fmpy's `simulate_fmu` applies table inputs only between its output points, so CVode would see
a piecewise-constant input and the comparison would measure fmpy's input handling, not the
FMU. Here fmpy's own `CVodeSolver` drives the FMU2Model instance, and the time callback it calls
before every right-hand-side evaluation also sets the seat inputs to the multisine at that
instant: the solver integrates the true smooth input.

Reference (independent of the code under test): for x' = A x + B v(t) with v(t) = sum_k
Re(V_k e^{j w_k t}), the exact solution is x(t) = x_p(t) + e^{A t} (x(0) - x_p(0)) with the
particular solution x_p(t) = sum_k Re((j w_k I - A)^{-1} B V_k e^{j w_k t}); A, B from
python/src/seatvib/data/reference.json, e^{A t} by scipy's expm.
"""

from __future__ import annotations

from ctypes import c_double

import numpy as np
import scipy.linalg
from fmpy.fmi2 import FMU2Model
from fmpy.sundials import CVodeSolver

from support import INPUTS, STATES

# Seat multisine: per seat direction (xs, zs, thetas) amplitude [m or rad] and frequency [Hz],
# phases fixed; rates are the exact time derivatives. Actuator loads: one sine each [N, N m].
SEAT_SINES = [  # (input index of the displacement, amplitude, frequency Hz, phase rad)
    (0, 4e-3, 0.9, 0.3), (0, 2e-3, 3.1, 1.1),
    (1, 5e-3, 4.8, 0.0), (1, 1.5e-3, 8.2, 2.0),
    (2, 5e-3, 1.7, 0.7), (2, 1e-3, 6.0, 1.9),
]
LOAD_SINES = [(6, 20.0, 2.3, 0.4), (7, 60.0, 5.5, 1.3), (8, 4.0, 1.2, 2.6)]
DURATION = 3.0
DT_OUT = 0.01


def _phasors() -> list[tuple[float, np.ndarray]]:
    """(w, V) pairs with v(t) = sum Re(V e^{j w t}) over the 9 plant inputs."""
    out = []
    for i, amp, f, ph in SEAT_SINES:
        w = 2 * np.pi * f
        V = np.zeros(9, complex)
        V[i] = amp * np.exp(1j * ph)           # displacement
        V[i + 3] = 1j * w * amp * np.exp(1j * ph)  # its rate
        out.append((w, V))
    for i, amp, f, ph in LOAD_SINES:
        V = np.zeros(9, complex)
        V[i] = amp * np.exp(1j * ph)
        out.append((2 * np.pi * f, V))
    return out


def _input(t: float, phasors) -> np.ndarray:
    return sum((V * np.exp(1j * w * t)).real for w, V in phasors)


def _exact(A: np.ndarray, B: np.ndarray, t: np.ndarray, phasors) -> np.ndarray:
    """x(t) from rest for the multisine input, exactly (see the module docstring)."""
    n = A.shape[0]
    P = [(w, np.linalg.solve(1j * w * np.eye(n) - A, B @ V)) for w, V in phasors]

    def particular(tt):
        return sum((X * np.exp(1j * w * tt)).real for w, X in P)

    x0p = particular(0.0)
    return np.array([particular(tt) + scipy.linalg.expm(A * tt) @ (-x0p) for tt in t])


def test_fmpy_cvode_multisine_equals_the_exact_response(plant_dir, plant_md, reference):
    md = plant_md
    vr = {v.name: v.valueReference for v in md.modelVariables}
    in_vr = [vr[n] for n in INPUTS]
    nx = len(md.derivatives)
    assert nx == 13  # the body's ten and the three integrated seat displacements (issue 14)
    phasors = _phasors()

    fmu = FMU2Model(guid=md.guid, unzipDirectory=plant_dir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="multisine")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setReal(in_vr, list(_input(0.0, phasors)))
        fmu.exitInitializationMode()
        fmu.newDiscreteStates()
        fmu.enterContinuousTimeMode()
        evaluations = [0]

        def set_time(t):
            # fmpy calls this before every right-hand side: the inputs follow the multisine.
            evaluations[0] += 1
            fmu.setTime(t)
            fmu.setReal(in_vr, list(_input(t, phasors)))

        solver = CVodeSolver(
            nx=nx, nz=0,
            get_x=fmu.getContinuousStates, set_x=fmu.setContinuousStates,
            get_dx=fmu.getDerivatives, get_z=fmu.getEventIndicators,
            get_nominals=fmu.getNominalsOfContinuousStates, set_time=set_time,
            input=None, startTime=0.0, maxStep=DT_OUT, relativeTolerance=1e-10,
            maxNumSteps=100_000,
        )
        t_grid = np.round(np.arange(0.0, DURATION + DT_OUT / 2, DT_OUT), 12)
        states = [np.zeros(nx)]
        buf = (c_double * nx)()
        t = 0.0
        for t_next in t_grid[1:]:
            _, _, t = solver.step(t, float(t_next))
            assert abs(t - t_next) < 1e-12, (t, t_next)
            fmu.getContinuousStates(buf, nx)
            states.append(np.array(buf))
        fmu.terminate()
    finally:
        fmu.freeInstance()

    got = np.array(states)
    X = _exact(reference.A, reference.B, t_grid, phasors)
    errs = {s: float(np.max(np.abs(got[:, j] - X[:, j])) / np.max(np.abs(X[:, j])))
            for j, s in enumerate(STATES)}
    print(f"ME multisine (fmpy CVode rtol 1e-10, {evaluations[0]} rhs) vs exact, worst relative "
          f"error {max(errs.values()):.2e}:", {k: f"{v:.1e}" for k, v in errs.items()})
    assert min(np.max(np.abs(X), axis=0)) > 0, "every state is excited"
    assert max(errs.values()) <= 1e-7, errs
