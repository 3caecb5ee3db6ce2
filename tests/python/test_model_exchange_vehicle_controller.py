"""QuarterCarSeat and PolePlacementController as FMI 2.0 Model Exchange FMUs (issue 12).

References independent of the code under test: the quarter car's A, B written out here from its
documented equations (the FMU documentation / crates/vehicle/src/quarter_car.rs docstring) with
the parameters read from the modelDescription start values; the controller's law
u = -K (x - [T s; 0]) (docs/controller.md section 2) with the gain K the FMU reports. Plus central
finite differences through the FMU, and 0 where ModelStructure declares no dependency."""

from __future__ import annotations

import numpy as np
import pytest

import fmpy
from fmpy.validation import validate_fmu

from support import require_fmu
from seatvib import fmu

QC = "QuarterCarSeat"
CTRL = "PolePlacementController"


def _ME(model_id: str, tmp_path=None, start: dict | None = None) -> fmu.MEInstance:
    """A seatvib.fmu Model Exchange instance of `model_id`, started with the start values
    `start` (it is in continuous-time mode)."""
    return fmu.open_instance(require_fmu(model_id), "me", fmu.MODEL_EXCHANGE).start(start)


def quarter_car_matrices(p):
    """A (6x6), B (6x2, u = [road, seat_Fz]) of the documented equations."""
    mu, ms, mf = p["unsprung_mass"], p["sprung_mass"], p["seat_mass"]
    ks, cs, kt = p["suspension_stiffness"], p["suspension_damping"], p["tyre_stiffness"]
    kf, cf = p["seat_stiffness"], p["seat_damping"]
    A = np.zeros((6, 6))
    A[0, 3] = A[1, 4] = A[2, 5] = 1.0
    # m_u z_u'' = k_t (r - z_u) - k_s (z_u - z_s) - c_s (z_u' - z_s')
    A[3] = [-(kt + ks) / mu, ks / mu, 0, -cs / mu, cs / mu, 0]
    # m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s') - k_f (z_s - z_f) - c_f (z_s' - z_f')
    A[4] = [ks / ms, -(ks + kf) / ms, kf / ms, cs / ms, -(cs + cf) / ms, cf / ms]
    # m_f z_f'' = k_f (z_s - z_f) + c_f (z_s' - z_f') + Fz
    A[5] = [0, kf / mf, -kf / mf, 0, cf / mf, -cf / mf]
    B = np.zeros((6, 2))
    B[3, 0] = kt / mu
    B[5, 1] = 1.0 / mf
    return A, B


QC_PARAMS = ["sprung_mass", "unsprung_mass", "suspension_stiffness", "suspension_damping",
             "tyre_stiffness", "seat_mass", "seat_stiffness", "seat_damping"]


def _dd(me, unknowns, knowns):
    J = np.zeros((len(unknowns), len(knowns)))
    for j, k in enumerate(knowns):
        J[:, j] = me.fmu.getDirectionalDerivative(unknowns, [k], [1.0])
    return J


@pytest.mark.parametrize("model_id", ["SeatedBody5DOF", QC, CTRL, "HalfCarSeat"])
def test_fmpy_validate_is_clean(model_id):
    problems = validate_fmu(str(require_fmu(model_id)))
    assert problems == [], problems


@pytest.mark.parametrize("model_id", [QC, CTRL])
def test_both_interfaces_declared(model_id):
    md = fmpy.read_model_description(str(require_fmu(model_id)))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.providesDirectionalDerivative


def test_quarter_car_derivatives_and_jacobian_equal_the_equations(tmp_path):
    me = _ME(QC, tmp_path, {"road_mode": 4})  # external road: road_z is an input
    try:
        p = {n: me.start_value(n) for n in QC_PARAMS}
        A, B = quarter_car_matrices(p)
        states = [d.variable.derivative.valueReference for d in me.md.derivatives]
        ders = [d.variable.valueReference for d in me.md.derivatives]
        names = [d.variable.derivative.name for d in me.md.derivatives]
        assert names == ["unsprung_z", "sprung_z", "seat_z", "unsprung_vz", "sprung_vz", "seat_vz"]
        inputs = [me.vr["road_z"], me.vr["seat_Fz"]]
        # fmi2GetDerivatives at a random state and input against A x + B u.
        rng = np.random.default_rng(3)
        x = rng.normal(size=6) * [1e-3, 1e-3, 1e-3, 0.1, 0.1, 0.1]
        u = np.array([0.01, -40.0])
        me.set_states(x)
        me.fmu.setReal(inputs, list(u))
        dx = me.derivatives()
        ref = A @ x + B @ u
        err_dx = np.max(np.abs(dx - ref)) / np.max(np.abs(ref))
        JA = _dd(me, ders, states)
        JB = _dd(me, ders, inputs)
        err_a = np.max(np.abs(JA - A)) / np.max(np.abs(A))
        err_b = np.max(np.abs(JB - B)) / np.max(np.abs(B))
        print(f"quarter car: derivatives {err_dx:.1e}, dx/dx {err_a:.1e}, dx/du {err_b:.1e} "
              "(relative to the largest entry)")
        assert err_dx < 1e-12 and err_a < 1e-12 and err_b < 1e-12
        # Outputs: seat_az = row 5 of A x + B u, sprung_az row 4, deflections, seat_z.
        out = {"seat_az": (A[5], B[5]), "sprung_az": (A[4], B[4]),
               "suspension_deflection": (np.eye(6)[1] - np.eye(6)[0], np.zeros(2)),
               "seat_z": (np.eye(6)[2], np.zeros(2)), "road_z_front": (np.zeros(6), np.array([1.0, 0]))}
        for name, (c, d) in out.items():
            got_c = _dd(me, [me.vr[name]], states)[0]
            got_d = _dd(me, [me.vr[name]], inputs)[0]
            assert np.allclose(got_c, c, rtol=1e-12, atol=0), (name, got_c, c)
            assert np.allclose(got_d, d, rtol=1e-12, atol=0), (name, got_d, d)
    finally:
        me.free()


def _structure(md):
    """{unknown vr: set of known vrs} of Outputs and Derivatives."""
    deps = {}
    for u in list(md.outputs) + list(md.derivatives):
        deps[u.variable.valueReference] = {k.valueReference for k in (u.dependencies or [])}
    return deps


def check_against_structure_and_differences(me, seed: int) -> tuple[int, int, float]:
    """Every (unknown, known) pair of ME instance `me` at a random point (states and Real
    inputs ~1e-3, `seed`): an undeclared pair must give exactly 0, a declared one is compared
    with a central difference through the FMU. Returns (declared pairs, undeclared pairs,
    worst |FD - DD| / max(|DD|, 1))."""
    md = me.md
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    ders = [d.variable.valueReference for d in md.derivatives]
    reals_in = [v.valueReference for v in md.modelVariables
                if v.causality == "input" and v.type == "Real"]
    knowns = states + reals_in
    rng = np.random.default_rng(seed)
    x0 = rng.normal(size=len(states)) * 1e-3
    u0 = rng.normal(size=len(reals_in)) * 1e-3

    def at(xs, us):
        if states:
            me.set_states(xs)
        me.fmu.setReal(reals_in, list(us))

    at(x0, u0)
    deps = _structure(md)
    unknowns = [u for u in deps if md.modelVariables[u].type == "Real"]
    worst, zeros, pairs = 0.0, 0, 0
    for un in unknowns:
        for k in knowns:
            dd = me.fmu.getDirectionalDerivative([un], [k], [1.0])[0]
            if k not in deps[un]:
                assert dd == 0.0, (md.modelVariables[un].name, md.modelVariables[k].name, dd)
                zeros += 1
                continue
            pairs += 1
            # Central difference through the FMU (linear, so any step is exact to rounding).
            eps = 1e-6
            vals = []
            for sgn in (1, -1):
                xs, us = x0.copy(), u0.copy()
                if k in states:
                    xs[states.index(k)] += sgn * eps
                else:
                    us[reals_in.index(k)] += sgn * eps
                at(xs, us)
                if un in ders:
                    vals.append(me.derivatives()[ders.index(un)])
                else:
                    vals.append(me.fmu.getReal([un])[0])
            at(x0, u0)
            fd = (vals[0] - vals[1]) / (2 * eps)
            worst = max(worst, abs(fd - dd) / max(abs(dd), 1.0))
    print(f"{me.md.modelName}: {pairs} declared pairs, worst |FD - DD| / max(|DD|, 1) = {worst:.1e}; "
          f"{zeros} undeclared pairs exactly 0")
    return pairs, zeros, worst


@pytest.mark.parametrize("model_id,start", [(QC, {"road_mode": 4}), (CTRL, {})])
def test_directional_derivatives_follow_model_structure_and_finite_differences(model_id, start, tmp_path):
    me = _ME(model_id, tmp_path, start)
    try:
        pairs, _, worst = check_against_structure_and_differences(me, seed=5)
        assert pairs > 0 and worst < 1e-6
    finally:
        me.free()


def test_controller_jacobian_is_the_gain(tmp_path):
    me = _ME(CTRL, tmp_path)
    try:
        K = np.array([[me.fmu.getReal([me.vr[f"K[{r + 1},{c + 1}]"]])[0] for c in range(10)]
                      for r in range(3)])
        inputs = [v.valueReference for v in me.md.modelVariables if v.causality == "input"]
        forces = [me.vr[n] for n in ("Fx", "Fz", "My")]
        J = _dd(me, forces, inputs)
        T = np.zeros((10, 3))
        T[0, 0] = T[1, 1] = T[2, 2] = T[3, 2] = 1.0  # x1 <- xs, z1 <- zs, theta1, theta2 <- thetas
        # the 13 full-state inputs, then the observer-mode inputs (seat accelerations, seat
        # loads), on which the forces do not depend in full-state mode
        ref = np.hstack([-K, K @ T, np.zeros((3, len(inputs) - 13))])
        assert np.max(np.abs(J - ref)) <= 1e-12 * np.max(np.abs(K))
        # the other Real outputs (the observer's estimates) depend on no input
        others = [v.valueReference for v in me.md.modelVariables if v.causality == "output"
                  and v.type == "Real" and v.name not in ("Fx", "Fz", "My")]
        assert np.all(_dd(me, others, inputs) == 0.0)
    finally:
        me.free()


def test_fmpy_simulates_quarter_car_and_controller_as_model_exchange():
    # Quarter car on its built-in sine road: CVode vs the FMU as CS (first-order hold of the
    # road over 1 ms steps, exact for the linear dynamics up to the road's curvature).
    qc = str(require_fmu(QC))
    start = {"road_mode": 2}
    me = fmpy.simulate_fmu(qc, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                           stop_time=2.0, output_interval=1e-3, start_values=start,
                           output=["seat_z", "sprung_z"])
    cs = fmpy.simulate_fmu(qc, fmi_type="CoSimulation", stop_time=2.0, output_interval=1e-3,
                           start_values=start, output=["seat_z", "sprung_z"])
    z_me = np.interp(cs["time"], me["time"], me["seat_z"])
    err = np.max(np.abs(z_me - cs["seat_z"])) / np.max(np.abs(cs["seat_z"]))
    print(f"quarter car, sine road: ME (CVode 1e-10) vs CS (h = 1 ms) seat_z {err:.1e} relative")
    assert np.max(np.abs(cs["seat_z"])) > 1e-4 and err < 1e-4
    ctrl = fmpy.simulate_fmu(str(require_fmu(CTRL)), fmi_type="ModelExchange", stop_time=1.0)
    assert len(ctrl) > 1
