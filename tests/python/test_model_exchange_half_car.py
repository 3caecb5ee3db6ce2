"""HalfCarSeat as an FMI 2.0 Model Exchange FMU (issue 12), as QuarterCarSeat's tests.

References independent of the code under test: the half car's A, B written out here row by row
from its documented equations (the FMU documentation / crates/vehicle/src/half_car.rs docstring)
with the parameters read from the modelDescription start values, the seat point's kinematics
(seat_x = h theta, seat_z = z - x_seat theta), central finite differences through the FMU, 0 where
ModelStructure declares no dependency, and the FMU itself as Co-Simulation."""

from __future__ import annotations

import numpy as np
import pytest

import fmpy

from support import require_fmu
from test_model_exchange_vehicle_controller import _ME, _dd, check_against_structure_and_differences

HC = "HalfCarSeat"

HC_PARAMS = ["body_mass", "body_pitch_inertia", "front_axle_to_cg", "rear_axle_to_cg",
             "front_unsprung_mass", "rear_unsprung_mass", "front_suspension_stiffness",
             "front_suspension_damping", "rear_suspension_stiffness", "rear_suspension_damping",
             "front_tyre_stiffness", "rear_tyre_stiffness", "seat_ahead_of_cg", "seat_above_cg"]

STATES = ["body_z", "body_pitch", "front_unsprung_z", "rear_unsprung_z",
          "body_vz", "body_pitch_rate", "front_unsprung_vz", "rear_unsprung_vz"]


def half_car_matrices(p):
    """A (8x8), B (8x5, u = [r_f, r_r, Fx, Fz, My]) of the documented equations, for
    x = [z, theta, z_uf, z_ur, z', theta', z_uf', z_ur']:

        d_f = z - a theta - z_uf,  F_f = -k_f d_f - c_f d_f'
        d_r = z + b theta - z_ur,  F_r = -k_r d_r - c_r d_r'
        m z''       = F_f + F_r + Fz
        J theta''   = -a F_f + b F_r + h_seat Fx - x_seat Fz + My
        m_uf z_uf'' = -F_f + k_tf (r_f - z_uf)
        m_ur z_ur'' = -F_r + k_tr (r_r - z_ur)
    """
    m, J = p["body_mass"], p["body_pitch_inertia"]
    a, b = p["front_axle_to_cg"], p["rear_axle_to_cg"]
    muf, mur = p["front_unsprung_mass"], p["rear_unsprung_mass"]
    kf, cf = p["front_suspension_stiffness"], p["front_suspension_damping"]
    kr, cr = p["rear_suspension_stiffness"], p["rear_suspension_damping"]
    ktf, ktr = p["front_tyre_stiffness"], p["rear_tyre_stiffness"]
    xs, hs = p["seat_ahead_of_cg"], p["seat_above_cg"]
    # F_f and F_r as rows over x (position part, then rate part).
    Ff = np.array([-kf, kf * a, kf, 0, -cf, cf * a, cf, 0])
    Fr = np.array([-kr, -kr * b, 0, kr, -cr, -cr * b, 0, cr])
    A = np.zeros((8, 8))
    A[0, 4] = A[1, 5] = A[2, 6] = A[3, 7] = 1.0
    A[4] = (Ff + Fr) / m
    A[5] = (-a * Ff + b * Fr) / J
    A[6] = (-Ff - ktf * np.eye(8)[2]) / muf
    A[7] = (-Fr - ktr * np.eye(8)[3]) / mur
    B = np.zeros((8, 5))
    B[4, 3] = 1.0 / m
    B[5, 2], B[5, 3], B[5, 4] = hs / J, -xs / J, 1.0 / J
    B[6, 0] = ktf / muf
    B[7, 1] = ktr / mur
    return A, B


def _setup(tmp_path, start):
    me = _ME(HC, tmp_path, start)
    p = {n: me.start_value(n) for n in HC_PARAMS}
    return me, p


def test_half_car_declares_both_interfaces_and_its_states():
    md = fmpy.read_model_description(str(require_fmu(HC)))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.providesDirectionalDerivative
    assert [d.variable.derivative.name for d in md.derivatives] == STATES
    assert [d.variable.name for d in md.derivatives] == STATES[4:] + [
        "body_az", "body_pitch_acc", "front_unsprung_az", "rear_unsprung_az"]


@pytest.mark.parametrize("offsets", [None, (0.35, -0.1)])
def test_half_car_derivatives_and_jacobian_equal_the_equations(tmp_path, offsets):
    start = {"road_mode": 4}  # external: road_z and road_z_rear_input are inputs
    if offsets:
        start.update(seat_ahead_of_cg=offsets[0], seat_above_cg=offsets[1])
    me, p = _setup(tmp_path, start)
    p.update(start)
    try:
        A, B = half_car_matrices(p)
        states = [d.variable.derivative.valueReference for d in me.md.derivatives]
        ders = [d.variable.valueReference for d in me.md.derivatives]
        inputs = [me.vr[n] for n in ["road_z", "road_z_rear_input", "seat_Fx", "seat_Fz", "seat_My"]]
        rng = np.random.default_rng(7)
        x = rng.normal(size=8) * [1e-3, 1e-3, 1e-3, 1e-3, 0.1, 0.1, 0.1, 0.1]
        u = np.array([0.01, -0.005, 30.0, -40.0, 12.0])
        me.set_states(x)
        me.fmu.setReal(inputs, list(u))
        assert np.array_equal(me.states(), x)
        dx = me.derivatives()
        ref = A @ x + B @ u
        err_dx = np.max(np.abs(dx - ref)) / np.max(np.abs(ref))
        JA, JB = _dd(me, ders, states), _dd(me, ders, inputs)
        err_a = np.max(np.abs(JA - A)) / np.max(np.abs(A))
        err_b = np.max(np.abs(JB - B)) / np.max(np.abs(B))
        print(f"half car {offsets}: derivatives {err_dx:.1e}, dx/dx {err_a:.1e}, dx/du {err_b:.1e} "
              "(relative to the largest entry)")
        assert err_dx < 1e-12 and err_a < 1e-12 and err_b < 1e-12
        # The locals: the rates are the states, the accelerations x'[4..8].
        acc = me.fmu.getReal([me.vr[n] for n in ["body_az", "body_pitch_acc", "front_unsprung_az",
                                                 "rear_unsprung_az"]])
        assert np.allclose(acc, ref[4:], rtol=1e-12, atol=0)
        # Outputs: the seat point's kinematics and the deflections, as rows over x and u.
        xs, hs, a, b = p["seat_ahead_of_cg"], p["seat_above_cg"], p["front_axle_to_cg"], p["rear_axle_to_cg"]
        e = np.eye(8)
        zero = np.zeros(5)
        out = {
            "seat_x": (hs * e[1], zero),
            "seat_z": (e[0] - xs * e[1], zero),
            "seat_vz": (e[4] - xs * e[5], zero),
            "seat_pitch_rate": (e[5], zero),
            "seat_ax": (hs * A[5], hs * B[5]),
            "seat_az": (A[4] - xs * A[5], B[4] - xs * B[5]),
            "seat_pitch_acc": (A[5], B[5]),
            "front_suspension_deflection": (e[0] - a * e[1] - e[2], zero),
            "rear_suspension_deflection": (e[0] + b * e[1] - e[3], zero),
            "road_z_front": (np.zeros(8), np.eye(5)[0]),
            "road_z_rear": (np.zeros(8), np.eye(5)[1]),
        }
        for name, (c, d) in out.items():
            got = me.fmu.getReal([me.vr[name]])[0]
            assert abs(got - (c @ x + d @ u)) <= 1e-12 * max(1.0, abs(got)), (name, got)
            got_c = _dd(me, [me.vr[name]], states)[0]
            got_d = _dd(me, [me.vr[name]], inputs)[0]
            assert np.allclose(got_c, c, rtol=1e-12, atol=1e-15 * np.max(np.abs(c))), (name, got_c, c)
            assert np.allclose(got_d, d, rtol=1e-12, atol=0), (name, got_d, d)
    finally:
        me.free()


def test_half_car_directional_derivatives_follow_model_structure_and_finite_differences(tmp_path):
    me = _ME(HC, tmp_path, {"road_mode": 4})
    try:
        pairs, zeros, worst = check_against_structure_and_differences(me, seed=11)
        assert pairs > 80 and zeros > 50 and worst < 1e-6
    finally:
        me.free()


def test_half_car_built_in_road_is_a_function_of_time_with_the_rear_delay(tmp_path):
    me, p = _setup(tmp_path, {"road_mode": 2})  # sine road
    try:
        delay = me.fmu.getReal([me.vr["rear_wheel_delay"]])[0]
        assert abs(delay - (p["front_axle_to_cg"] + p["rear_axle_to_cg"]) / me.start_value("speed")) < 1e-15
        A, B = half_car_matrices(p)
        rng = np.random.default_rng(2)
        x = rng.normal(size=8) * 1e-3
        me.set_states(x)
        loads = [me.vr[n] for n in ["seat_Fx", "seat_Fz", "seat_My"]]
        me.fmu.setReal(loads, [5.0, -20.0, 3.0])
        fronts = {}
        for t in [0.3, 0.3 + delay, 0.71, 0.71 + delay]:
            me.fmu.setTime(t)
            rf, rr = me.fmu.getReal([me.vr["road_z_front"], me.vr["road_z_rear"]])
            fronts[t] = rf
            u = np.array([rf, rr, 5.0, -20.0, 3.0])
            ref = A @ x + B @ u
            dx = me.derivatives()
            assert np.max(np.abs(dx - ref)) <= 1e-12 * np.max(np.abs(ref)), t
        for t0 in [0.3, 0.71]:
            me.fmu.setTime(t0 + delay)
            rr = me.fmu.getReal([me.vr["road_z_rear"]])[0]
            assert abs(fronts[t0]) > 1e-4
            assert abs(rr - fronts[t0]) <= 1e-12, (t0, rr, fronts[t0])
        # Built-in road: no dependency on the external road inputs.
        ders = [d.variable.valueReference for d in me.md.derivatives]
        assert me.fmu.getDirectionalDerivative(ders, [me.vr["road_z"]], [1.0]) == [0.0] * 8
    finally:
        me.free()


@pytest.mark.parametrize("mode", [2, 3])  # sine, half-cosine bump (front then rear)
def test_fmpy_simulates_half_car_as_model_exchange_like_co_simulation(mode):
    hc = str(require_fmu(HC))
    start = {"road_mode": mode, "speed": 10.0}
    outputs = ["seat_z", "seat_pitch", "rear_unsprung_z"]
    me = fmpy.simulate_fmu(hc, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                           stop_time=2.5, output_interval=1e-3, start_values=start, output=outputs)
    cs = fmpy.simulate_fmu(hc, fmi_type="CoSimulation", stop_time=2.5, output_interval=1e-3,
                           start_values=start, output=outputs)
    worst = 0.0
    for name in outputs:
        y_me = np.interp(cs["time"], me["time"], me[name])
        scale = np.max(np.abs(cs[name]))
        assert scale > 1e-5, name
        worst = max(worst, np.max(np.abs(y_me - cs[name])) / scale)
    print(f"half car, road_mode {mode}: ME (CVode 1e-10) vs CS (h = 1 ms) worst {worst:.1e} relative")
    assert worst < 1e-3
