"""The plant as an FMI 2.0 Model Exchange FMU (issue 12): fmpy's CVode run against the exact
response from the reference matrices, CS vs ME with the same held inputs, and the exact
directional derivatives against A, B (reference.json) and C, D (written out here from the
reference parameters), and a central finite difference through the FMU.

The ME states are the body's ten x = [q; q'] and the three integrated seat displacements
(seat_x_integrated ..., derivative the seat velocity inputs; issue 14), in both seat_input
modes: the reference A, B, C, D are extended to them here (in velocity mode the body sees the
integrated states instead of the displacement inputs).

The references are independent of the code under test: scipy's matrix exponential of the
reference A, B, and the output equations transcribed from SPEC (head and seat loads)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp

import fmpy
from fmpy.fmi2 import FMU2Slave

from support import INPUTS, OUTPUTS, STATES
from seatvib import fmu

H = 1e-3
# the three integrated seat displacements: ME states 10..12 (issue 14)
INTEGRATED = ["seat_x_integrated", "seat_z_integrated", "seat_pitch_integrated"]
ME_STATES = STATES + INTEGRATED
# the occupant's load in a z-down vehicle frame and its sign against seat_Fx, seat_Fz, seat_My
VEHICLE_LOADS = {"seat_load_on_vehicle_x": ("seat_Fx", 1.0),
                 "seat_load_on_vehicle_z_down": ("seat_Fz", -1.0),
                 "seat_load_on_vehicle_My_nose_up": ("seat_My", -1.0)}
VELOCITY_MODE = 2  # seat_input = velocity


def _rel(err: np.ndarray, ref: np.ndarray) -> float:
    return float(np.max(np.abs(err)) / max(np.max(np.abs(ref)), 1e-300))


def test_fmpy_cvode_model_exchange_equals_the_exact_response(plant_fmu, reference):
    """fmpy simulate_fmu as ModelExchange (CVode, rtol 1e-10): the step response to constant
    seat displacements, rates and actuator loads from rest vs the exact response
    expm(A t) of the reference. (fmpy applies table inputs only at output points and CVode
    steps past them, so a time-varying table is not integrated exactly by fmpy itself; the
    multisine case is test_cs_and_me_agree_with_held_inputs with an exact-hold driver.)"""
    dt = 1e-3
    t = np.arange(0.0, 2.0 + dt / 2, dt)
    v = np.array([3e-3, 5e-3, 0.01, 1e-3, -2e-3, 5e-3, 20.0, 50.0, 5.0])
    table = np.zeros(2, dtype=[("time", float)] + [(n, float) for n in INPUTS])
    table["time"] = [0.0, 2.0]
    for j, n in enumerate(INPUTS):
        table[n] = v[j]
    res = fmpy.simulate_fmu(
        str(plant_fmu),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        stop_time=2.0,
        output_interval=dt,
        input=table,
        output=STATES,
    )
    X = reference.simulate(np.tile(v, (len(t) - 1, 1)), dt)
    got = np.column_stack([np.interp(t, res["time"], res[s]) for s in STATES])
    errs = {s: _rel(got[:, j] - X[:, j], X[:, j]) for j, s in enumerate(STATES)}
    print("ME (CVode rtol 1e-10) vs exact, max relative error per state:", errs)
    assert max(errs.values()) <= 1e-7, errs


def _ME(unzipdir: str, parameters: dict | None = None) -> fmu.MEInstance:
    """A seatvib.fmu Model Exchange instance of the plant in continuous-time mode, with the
    Real start values `parameters` (kept as `.parameters`) and the value references of its
    inputs (`.in_vr`)."""
    me = fmu.open_instance(unzipdir, "me", fmu.MODEL_EXCHANGE).start(parameters)
    me.parameters = dict(parameters or {})
    me.in_vr = me.vrs(INPUTS)
    return me


def _rhs(me: fmu.MEInstance):
    def rhs(t, x):
        me.set_time(t)
        me.set_states(x)
        return me.derivatives()
    return rhs


def test_cs_and_me_agree_with_held_inputs(plant_dir, plant_md):
    """Inputs held over each 1 ms step (the CS contract): the CS FMU's exact hold step and
    an ME integration of the same FMU (scipy DOP853 at rtol 1e-12 per step) agree."""
    from support import make_inputs

    V = make_inputs(H, 0.5, seed=7)
    md = plant_md
    vr = {v.name: v.valueReference for v in md.modelVariables}
    cs = FMU2Slave(
        guid=md.guid, unzipDirectory=plant_dir, modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="cs",
    )
    cs.instantiate()
    cs.setupExperiment(startTime=0.0)
    cs.enterInitializationMode()
    cs.exitInitializationMode()
    me = _ME(plant_dir)
    state_vr = [vr[s] for s in STATES]
    x = me.states()
    worst = 0.0
    scale = 0.0
    for i, v in enumerate(V):
        cs.setReal([vr[n] for n in INPUTS], list(v))
        cs.doStep(i * H, H)
        me.fmu.setReal(me.in_vr, list(v))
        sol = solve_ivp(_rhs(me), (i * H, (i + 1) * H), x, method="DOP853", rtol=1e-12, atol=1e-15)
        x = sol.y[:, -1]
        x_cs = np.array(cs.getReal(state_vr))
        worst = max(worst, float(np.max(np.abs(x[:10] - x_cs))))
        scale = max(scale, float(np.max(np.abs(x_cs))))
    me.free()
    cs.terminate()
    cs.freeInstance()
    print(f"CS vs ME over {len(V)} held steps: max |dx| = {worst:.3e}, relative {worst / scale:.3e}")
    assert worst / scale <= 1e-9


# ---- directional derivatives ---------------------------------------------------------------


def _state_matrices(reference, velocity: bool):
    """(A13, B13) of the 13 ME states [x; p] (p the integrated seat displacements) over the
    inputs v = INPUTS: p' = the seat velocity inputs; the body's x' = A x + B v_e with v_e the
    inputs, or in velocity mode the inputs with their displacements replaced by p."""
    A, B = reference.A, reference.B
    A13 = np.zeros((13, 13))
    B13 = np.zeros((13, 9))
    A13[:10, :10] = A
    B13[:10] = B
    if velocity:
        A13[:10, 10:] = B[:, :3]
        B13[:10, :3] = 0.0
    B13[10:, 3:6] = np.eye(3)
    return A13, B13


def _output_matrices(reference, head_point: dict | None = None, velocity: bool = False):
    """C, D of the plant's outputs OUTPUTS + INTEGRATED + VEHICLE_LOADS over the ME states
    ME_STATES and
    v = INPUTS, from SPEC's equations with the reference parameters (rows in that order);
    `head_point` holds head_point_x/z when the head output point is off G2; `velocity`: the
    seat_input = velocity mode (the seat displacement the body sees is the integrated state)."""
    head_point = head_point or {}
    p = reference.p
    A, B = _state_matrices(reference, velocity)
    C = np.zeros((len(OUTPUTS) + 6, 13))
    D = np.zeros((len(OUTPUTS) + 6, 9))
    C[:10, :10] = np.eye(10)
    C[len(OUTPUTS):len(OUTPUTS) + 3, 10:] = np.eye(3)
    C[10:15], D[10:15] = A[5:10], B[5:10]
    head = {
        # G2 plus the head point (head axes): z adds fore-aft, x subtracts vertically.
        "head_ax": [(0, 1.0), (2, p["nz"]), (3, p["hz"] + head_point.get("head_point_z", 0.0))],
        "head_az": [(1, 1.0), (2, -p["nx"]), (3, -p["hx"] - head_point.get("head_point_x", 0.0))],
    }
    for name, terms in head.items():
        r = OUTPUTS.index(name)
        for q, c in terms:
            C[r] += c * A[5 + q]
            D[r] += c * B[5 + q]
    for a, (name, k, c) in enumerate(
        [("seat_Fx", "kx", "cx"), ("seat_Fz", "kz", "cz"), ("seat_My", "ktheta", "ctheta")]
    ):
        r = OUTPUTS.index(name)
        C[r, a], C[r, a + 5] = p[k], p[c]
        D[r, a + 3], D[r, a + 6] = -p[c], -1.0
        if velocity:
            C[r, 10 + a] = -p[k]
        else:
            D[r, a] = -p[k]
    for i, (seat_load, sign) in enumerate(VEHICLE_LOADS.values()):
        r = OUTPUTS.index(seat_load)
        C[len(OUTPUTS) + 3 + i] = sign * C[r]
        D[len(OUTPUTS) + 3 + i] = sign * D[r]
    return C, D


def _jacobian(fmu, unknowns, knowns):
    J = np.zeros((len(unknowns), len(knowns)))
    for j, k in enumerate(knowns):
        J[:, j] = fmu.getDirectionalDerivative(unknowns, [k], [1.0])
    return J


# The head output point at G2 (default) and off it (the calibrated preset moves it ~7 cm), and
# the seat_input = velocity mode (issue 14).
HEAD_POINTS = [{}, {"head_point_x": 0.08, "head_point_z": -0.05}]
ME_CASES = HEAD_POINTS + [{"seat_input": VELOCITY_MODE, "head_point_x": 0.08}]


def test_the_states_are_the_body_and_the_integrated_seat(plant_md):
    names = [d.variable.derivative.name for d in plant_md.derivatives]
    assert names == ME_STATES, names


@pytest.fixture(params=ME_CASES, ids=["head-at-G2", "head-point-offset", "velocity-mode"])
def me_plant(request, plant_dir, plant_md):
    me = _ME(plant_dir, request.param)
    rng = np.random.default_rng(3)
    me.set_states(rng.standard_normal(me.nx) * 1e-2)
    me.fmu.setReal(me.in_vr, list(rng.standard_normal(9) * 1e-2))
    yield me
    me.free()


def test_directional_derivatives_equal_the_reference_matrices(me_plant, plant_md, reference):
    md, vr = plant_md, me_plant.vr
    states = [vr[s] for s in ME_STATES]
    inputs = [vr[n] for n in INPUTS]
    ders = [d.variable.valueReference for d in md.derivatives]
    outs = [vr[n] for n in OUTPUTS + INTEGRATED + list(VEHICLE_LOADS)]
    head_point = {k: v for k, v in me_plant.parameters.items() if k.startswith("head_point")}
    velocity = me_plant.parameters.get("seat_input") == VELOCITY_MODE
    A13, B13 = _state_matrices(reference, velocity)
    C, D = _output_matrices(reference, head_point, velocity)
    checks = {
        "A": (_jacobian(me_plant.fmu, ders, states), A13),
        "B": (_jacobian(me_plant.fmu, ders, inputs), B13),
        "C": (_jacobian(me_plant.fmu, outs, states), C),
        "D": (_jacobian(me_plant.fmu, outs, inputs), D),
    }
    errs = {k: _rel(got - ref, ref) for k, (got, ref) in checks.items()}
    print("directional derivatives vs reference, max relative error:", errs)
    assert max(errs.values()) <= 1e-12, errs


def test_directional_derivatives_follow_model_structure_and_finite_differences(me_plant, plant_md):
    """Every (unknown, known) pair: a declared dependency equals a central difference through
    the FMU to 1e-6 (relative to the row's scale); an undeclared one is exactly zero."""
    md, fmu, vr = plant_md, me_plant.fmu, me_plant.vr
    nx = me_plant.nx
    states = [vr[s] for s in ME_STATES]
    knowns = states + me_plant.in_vr
    x0 = me_plant.states()
    u0 = np.array(fmu.getReal(me_plant.in_vr))
    out_names = [u.variable.name for u in md.outputs]

    def evaluate(dx, du):
        me_plant.set_states(x0 + dx)
        fmu.setReal(me_plant.in_vr, list(u0 + du))
        return me_plant.derivatives(), np.array(fmu.getReal([vr[n] for n in out_names]))

    der_vrs = [d.variable.valueReference for d in md.derivatives]
    e = 1e-6
    # Central differences of every derivative and output along every known, once.
    fd_der = np.zeros((nx, len(knowns)))
    fd_out = np.zeros((len(out_names), len(knowns)))
    for j in range(len(knowns)):
        dx, du = np.zeros(nx), np.zeros(9)
        if j < nx:
            dx[j] = e
        else:
            du[j - nx] = e
        (dp, yp), (dm, ym) = evaluate(dx, du), evaluate(-dx, -du)
        fd_der[:, j] = (dp - dm) / (2 * e)
        fd_out[:, j] = (yp - ym) / (2 * e)
    evaluate(np.zeros(nx), np.zeros(9))
    rows = [(u, fd_der[der_vrs.index(u.variable.valueReference)]) for u in md.derivatives]
    rows += [(u, fd_out[out_names.index(u.variable.name)]) for u in md.outputs]
    pairs = 0
    for unknown, fd in rows:
        var = unknown.variable
        declared = {d.valueReference for d in (unknown.dependencies or [])}
        got = np.array([fmu.getDirectionalDerivative([var.valueReference], [k], [1.0])[0] for k in knowns])
        scale = max(float(np.max(np.abs(got))), 1.0)
        for j, k in enumerate(knowns):
            if k in declared:
                pairs += 1
                assert abs(got[j] - fd[j]) <= 1e-6 * scale, (var.name, k, got[j], fd[j])
            else:
                assert got[j] == 0.0, f"d {var.name} / d vr {k} = {got[j]}: no dependency declared"
    print(f"{pairs} declared (unknown, known) pairs match central differences to 1e-6")
    assert pairs > 0


def test_directional_derivative_refuses_non_unknowns_and_non_knowns(me_plant, plant_md):
    from fmpy.fmi1 import FMICallException

    vr = me_plant.vr
    param = next(v.valueReference for v in plant_md.modelVariables if v.causality == "parameter")
    with pytest.raises(FMICallException):
        me_plant.fmu.getDirectionalDerivative([vr["z1_ddot"]], [param], [1.0])
    with pytest.raises(FMICallException):
        me_plant.fmu.getDirectionalDerivative([param], [vr["seat_z"]], [1.0])
