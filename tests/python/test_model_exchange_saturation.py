"""The controller's actuator saturation in Model Exchange (issue 12): a discrete state with one
event indicator per axis, z_i = limit_i - |u_i| (u the unclipped law), so the `*_saturated`
Booleans and the branch of the clipped law change only in event mode and the outputs are smooth
in continuous-time mode.

References independent of the code under test: the crossing time of a piecewise-linear input in
closed form; the clipped law u = clip(-K (x - [T s; 0])) with the gain K the FMU reports
(docs/controller.md section 2); the same FMU as Co-Simulation; and, for vehicle + plant + controller,
a saturated monolithic model written here from seatvib.monolithic's vehicle and body matrices,
integrated by scipy (DOP853, rtol 1e-12) with its own event location."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import fmpy
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from support import assert_logged, make_callbacks, new_log_sink, rel_err, require_fmu
from seatvib import fmu, master, monolithic, system
from seatvib.frequency import T_MAP
from test_system import BUMP

CTRL = "PolePlacementController"
F_MAX = 100.0


def _gain(path) -> np.ndarray:
    with fmu.open_instance(path, "gain") as c:
        c.start()
        return master.controller_gain(c)


def test_controller_declares_one_event_indicator_per_axis_and_validates():
    path = require_fmu(CTRL)
    md = fmpy.read_model_description(str(path))
    assert md.numberOfEventIndicators == 3
    assert md.modelExchange is not None and md.coSimulation is not None
    assert validate_fmu(str(path)) == []


def test_fmpy_cvode_locates_the_saturation_events_at_the_analytic_crossing_times():
    """z1_dot a triangle (piecewise linear, as fmpy interpolates its input table), so
    Fz = -K[2,7] z1_dot crosses +-F_MAX at closed-form instants; CVode's root finding on the
    event indicators must find them, the flag may change only there, and every recorded output
    equals the clipped law (= the FMU as Co-Simulation) at its instant."""
    path = require_fmu(CTRL)
    k = _gain(path)[1, 6]  # Fz per z1_dot
    c = 1.0
    u = np.array([(0.0, 0.0), (1.0, c), (3.0, -c), (4.0, 0.0)],
                 dtype=[("time", float), ("z1_dot", float)])
    res = fmpy.simulate_fmu(str(path), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                            input=u, stop_time=4.0, output_interval=1e-3, start_values={"Fz_max": F_MAX},
                            record_events=True, output=["Fz", "Fz_saturated", "Fx_saturated", "z1_dot"])
    t, sat = res["time"], res["Fz_saturated"].astype(bool)
    changes = np.nonzero(sat[1:] != sat[:-1])[0]
    # |z1_dot| = F_MAX / |k| on each ramp of slope +-c
    a = F_MAX / abs(k) / c
    want = np.array([a, 2 - a, 2 + a, 4 - a])
    got = t[changes + 1]
    print(f"saturation events at {got}; analytic {want}; max |dt| = {np.max(np.abs(got - want)):.1e} s")
    assert len(changes) == 4 and np.all(sat[changes + 1] == [True, False, True, False])
    # the flag changes only at an event instant: the two rows of the event have the same time
    assert np.all(t[changes] == t[changes + 1])
    assert np.max(np.abs(got - want)) < 1e-9
    assert not res["Fx_saturated"].any()
    # every row equals the Co-Simulation law at its inputs (the event rows to the located
    # crossing, within 1e-9 of the limit)
    with fmu.open_instance(path, "cs") as cs:
        cs.start({"Fz_max": F_MAX})
        ref = np.empty(len(t))
        for i, zd in enumerate(res["z1_dot"]):
            cs.set(["z1_dot"], [zd])
            ref[i] = cs.get(["Fz"])[0]
    err = np.max(np.abs(res["Fz"] - ref))
    print(f"ME outputs vs the FMU as CS at the same inputs: max |dFz| = {err:.1e} N")
    assert err <= 1e-7 * F_MAX and np.max(np.abs(res["Fz"])) == pytest.approx(F_MAX, abs=1e-6)


def test_saturation_branch_is_frozen_in_continuous_time_mode(tmp_path):
    path = require_fmu(CTRL)
    env, log = new_log_sink()
    me = fmu.MEInstance(path, "me", callbacks=make_callbacks(env), logging_on=True)
    me.log = log

    def state():
        fz = me.get(["Fz"])[0]
        flag = me.fmu.getBoolean([me.vr["Fz_saturated"]])[0]
        dd = me.fmu.getDirectionalDerivative([me.vr["Fz"]], [me.vr["z1_dot"]], [1.0])[0]
        return fz, flag, dd, me.event_indicators()[1]

    try:
        me.instantiate()
        me.fmu.setDebugLogging(False, ["logAll"])
        k = None
        me.fmu.setupExperiment(startTime=0.0)
        me.fmu.enterInitializationMode()
        me.set_values({"Fz_max": F_MAX, "z1_dot": -0.05})
        k = me.fmu.getReal([me.vr["K[2,7]"]])[0]
        me.fmu.exitInitializationMode()  # branch from the inputs: Fz_raw = 0.05 k > F_MAX
        me.new_discrete_states()
        me.enter_continuous_time_mode()
        fz, flag, dd, z = state()
        assert (fz, flag, dd) == (F_MAX, True, 0.0) and z == pytest.approx(F_MAX - 0.05 * k)
        # back inside the range and beyond the other limit: frozen until the next event
        for zd in (-0.001, 0.05):
            me.set(["z1_dot"], [zd])
            fz, flag, dd, z = state()
            assert (fz, flag, dd) == (F_MAX, True, 0.0)
            assert z == pytest.approx(F_MAX - abs(zd * k))
        me.enter_event_mode()
        me.new_discrete_states()
        assert state()[:3] == (-F_MAX, True, 0.0)
        me.set(["z1_dot"], [-0.001])
        assert state()[:3] == (-F_MAX, True, 0.0)  # event mode too: only NewDiscreteStates
        me.new_discrete_states()
        fz, flag, dd, z = state()
        assert fz == pytest.approx(0.001 * k, rel=1e-15) and not flag and dd == -k
        # serialized FMU states carry the branch
        me.set(["z1_dot"], [-0.05])
        me.new_discrete_states()
        saved = me.fmu.serializeFMUstate(me.fmu.getFMUstate())
        me.set(["z1_dot"], [-0.001])
        me.new_discrete_states()
        st = me.fmu.deSerializeFMUstate(saved)
        me.fmu.setFMUstate(st)
        me.fmu.freeFMUstate(st)
        assert state()[:3] == (F_MAX, True, 0.0)
        # wrong sizes are refused with a message
        import ctypes
        buf = (ctypes.c_double * 4)()
        for n in (2, 4):
            mark = len(log)
            with pytest.raises(FMICallException):
                me.fmu.getEventIndicators(buf, n)
            assert any("numberOfEventIndicators" in r.message for r in log[mark:]), [r.message for r in log[mark:]]
        me.enter_continuous_time_mode()
    finally:
        me.free()


# ---- vehicle + plant + controller, saturated ---------------------------------------------------


def _saturated_reference(vfmu, K, limits, t_end, t_grid):
    """The coupled system of seatvib.monolithic's pieces with u = clip(-K x + Kp T Cs x_v) per
    axis, integrated piecewise between its own saturation events (solve_ivp DOP853 with event
    functions limit_i - |u_i|). Returns (states on t_grid, u on t_grid, event times)."""
    veh = monolithic.quarter_car(vfmu, BUMP)
    body = monolithic.Body.from_reference()
    Cl, Dl = body.loads()
    Cs = veh.C_s
    Gs = K[:, :5] @ T_MAP @ Cs[:3]
    nv = veh.A.shape[0]

    def raw(X):
        return Gs @ X[:nv] - K @ X[nv:]

    def rhs_with(branch):
        def f(t, X):
            u = np.where(branch == 0, raw(X), branch * limits)
            xv, x = X[:nv], X[nv:]
            s = Cs @ xv
            L = Cl @ x + Dl @ s - u
            r = veh.road(np.array([t]))[0]
            return np.concatenate([veh.A @ xv + veh.B_r @ r + veh.B_L @ L,
                                   body.A @ x + body.Bw @ s + body.Bu @ u])
        return f

    def events_for(i, saturated):
        def e(t, X):
            return limits[i] - abs(raw(X)[i])
        e.terminal = True
        # a free axis saturates where z falls through 0, a saturated one frees where it rises
        e.direction = 1.0 if saturated else -1.0
        return e

    X = np.zeros(nv + 10)
    t = 0.0
    branch = np.zeros(3)
    out_x = np.full((len(t_grid), nv + 10), np.nan)
    out_u = np.full((len(t_grid), 3), np.nan)
    events = []
    while t < t_end:
        assert len(events) < 100, "reference: too many saturation events"
        f = rhs_with(branch.copy())
        sel = (t_grid >= t) & (t_grid <= t_end)
        sol = solve_ivp(f, (t, t_end), X, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True,
                        events=[events_for(i, branch[i] != 0) for i in range(3)], max_step=1e-3)
        t_stop = sol.t[-1]
        sel &= t_grid <= t_stop
        if sel.any():
            out_x[sel] = sol.sol(t_grid[sel]).T
            b = branch.copy()
            out_u[sel] = np.array([np.where(b == 0, raw(xx), b * limits) for xx in out_x[sel]])
        if sol.status != 1:
            break
        X = sol.y[:, -1]
        t = t_stop
        for i in range(3):
            if sol.t_events[i].size:
                u_raw = raw(X)[i]
                branch[i] = np.sign(u_raw) if branch[i] == 0 else 0.0
                events.append(t)
    return out_x, out_u, np.array(events)


@pytest.mark.timeout(300)
def test_me_rk4_master_with_events_equals_the_saturated_monolithic_reference():
    """Quarter car + plant + controller on the 50 mm bump with Fz clipped at 40 % of its
    unsaturated peak: the ME RK4 master of seatvib.master (event location by bisection on the
    controller's indicators) against the saturated reference; the flags change only at the
    located events, which fall on the reference's to the integration error."""
    vfmu = require_fmu("QuarterCarSeat")
    pfmu, cfmu = require_fmu("SeatedBody5DOF"), require_fmu(CTRL)
    K = _gain(cfmu)
    t_end, h = 1.6, 1e-3
    n = int(round(t_end / h))
    t_grid = np.arange(n + 1) * h
    free_x, free_u, _ = _saturated_reference(vfmu, K, np.full(3, 1e12), t_end, t_grid)
    fz_max = 0.4 * np.max(np.abs(free_u[:, 1]))
    limits = np.array([1e6, fz_max, 1e6])
    ref_x, ref_u, ref_events = _saturated_reference(vfmu, K, limits, t_end, t_grid)

    opened = [fmu.open_instance(p, name, fmu.MODEL_EXCHANGE)
              for p, name in ((vfmu, "vehicle"), (pfmu, "plant"), (cfmu, "controller"))]
    veh, plant, ctrl = opened
    try:
        veh.start(BUMP)
        plant.start()
        ctrl.start({"Fz_max": fz_max})
        coupled = master.SeatSystemME(veh, plant, ctrl)
        X = np.zeros((n + 1, veh.nx + plant.nx))
        U = np.zeros((n + 1, 3))
        flags = np.zeros((n + 1, 3), dtype=bool)

        def record(k, t, x):
            X[k] = x
            U[k] = ctrl.get(["Fx", "Fz", "My"])
            flags[k] = ctrl.fmu.getBoolean(ctrl.vrs(["Fx_saturated", "Fz_saturated", "My_saturated"]))

        _, events = coupled.run(h, n, record)
    finally:
        for m in reversed(opened):
            m.free()
    t_ev = np.array([e.t for e in events])
    print(f"Fz_max = {fz_max:.1f} N; {len(events)} ME events at {np.round(t_ev, 6)}; reference "
          f"{np.round(ref_events, 6)}")
    assert len(ref_events) >= 2 and len(t_ev) == len(ref_events)
    dt_ev = np.max(np.abs(t_ev - ref_events))
    # the plant's ME states are its 10 body states then the 3 integrated seat displacements
    # (issue 14; unused by the body in its default seat_input mode): compare the body's
    err_x = rel_err(X[:, :ref_x.shape[1]], ref_x)
    err_u = rel_err(U[:, 1], ref_u[:, 1])
    print(f"event times vs reference: max |dt| = {dt_ev:.1e} s; states {err_x:.1e}, Fz {err_u:.1e} relative")
    assert dt_ev < 1e-6
    assert err_x < 1e-5 and err_u < 1e-5
    # the flags change only across a grid interval that holds a located event
    for k in np.nonzero(np.any(flags[1:] != flags[:-1], axis=1))[0]:
        assert np.any((t_ev > t_grid[k]) & (t_ev <= t_grid[k + 1])), t_grid[k]
    assert flags[:, 1].any() and not flags[:, [0, 2]].any()
    # the Fz output is the limit wherever the flag is set
    assert np.all(np.abs(np.abs(U[flags[:, 1], 1]) - fz_max) == 0.0)
    # co-simulation at the same h: first-order coupling error, far above ME's
    cs = system.simulate(str(vfmu), t_end, h, closed_loop=True, vehicle_params=BUMP,
                         controller_params={"Fz_max": fz_max}, scheme="gauss-seidel")
    cs_err = rel_err(cs["Fz"], ref_u[:, 1])
    print(f"CS Gauss-Seidel at h = {h}: Fz {cs_err:.1e} relative")
    assert err_u < cs_err / 100
