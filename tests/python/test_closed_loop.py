"""The closed loop SeatedBody5DOF + PolePlacementController in fmpy and in libcosim.

Resonance runs: a seat sine of 5 mm (xs, zs) or 5 mrad (thetas) at each of the five open-loop
natural frequencies in each seat direction (15 runs). The frequencies are the UNDAMPED natural
frequencies of docs/model.md section 5 (generalised eigenproblem of K and M: 0.9452, 2.4492, 3.7681,
6.1743, 8.9778 Hz), recomputed here from reference.json's K and M.

What the prediction is, and why it is the discrete one. The master loop (seatvib.master.ClosedLoop,
set up by closed_loop.py) runs at
h = 1e-3 with every input held over the step: the plant integrates exactly with a zero-order
hold, and u_k = -K x_k + Kp T ub_k is applied over the whole step k. The measured samples are
therefore exactly those of
    x_{k+1} = (Ad - Bud K) x_k + (Bwd + Bud Kp T [I 0]) w_k     (Ad, Bwd, Bud = ZOH of A, Bw, Bu)
and the steady-state amplitudes agree with that system's frequency response (computed in numpy
from reference.json's A, Bu, Bw and the gain the FMU reports, reference_lti.discrete_response)
to ~1e-10; the test asks for 1e-3. The continuous frequency response of A - Bu K is NOT a 1 %
reference at h = 1e-3 for a physical reason: the held feedback acts like a delay of h/2 inside a
loop whose poles reach 64 rad/s, and the head accelerations of the cross-axis channels are small
differences of large terms, so the sampled loop differs from the continuous one by up to ~4 % on
the DOFs and ~17 % (complex) on small head-acceleration channels. As a check of the discrete
reference itself, it converges to the continuous response at h = 1e-6.
"""

from __future__ import annotations

import numpy as np
import pytest

from seatvib import lti as rl
from closed_loop import (  # noqa: F401 - fixtures
    AMPLITUDE,
    DIRECTIONS,
    H,
    RECORD,
    SINE_PHASOR,
    amplitudes,
    fmus,
    free_loop,
    open_loop_case,
    resonance_case,
    run_libcosim,
    seat_sine,
    start_loop,
    start_quiet,
)
from support import ACTUATORS, OUTPUTS, STATES, Reference
from seatvib import master
from seatvib.interface import SATURATED, SEAT_POSITIONS

pytestmark = pytest.mark.timeout(60)  # tests with more work carry their own marker

SPEC_FN_HZ = [0.9452, 2.4492, 3.7681, 6.1743, 8.9778]
CASES = [(d, i) for i in range(5) for d in DIRECTIONS]
CASE_IDS = [f"{d}-f{i + 1}" for d, i in CASES]
CL_DURATION, CL_FIT_FROM = 6.0, 3.0  # slowest closed-loop pole -5.36/s: e^-16 by 3 s
OL_DURATION, OL_FIT_FROM = 8.0, 2.0  # open loop: fitted with its own transient modes
RESONANT_DB = 1.0  # a channel resonates at f_n if its open-loop |T(f_n)| is within 1 dB of its peak
B4_DB = -2.5


@pytest.fixture(scope="module")
def lti() -> rl.Lti:
    return rl.load()


@pytest.fixture(scope="module")
def gain(fmus) -> np.ndarray:
    ctrl = start_quiet(fmus.controller("gain_probe"))
    try:
        return master.controller_gain(ctrl)
    finally:
        ctrl.free()


@pytest.fixture(scope="module")
def freqs(lti) -> np.ndarray:
    return lti.undamped_natural_frequencies()


@pytest.fixture(scope="module")
def measured(fmus, lti, freqs):
    """Lazily measured resonance cases: (direction, i) -> {"cl": ..., "ol": ...}."""
    cache: dict = {}
    ol_modes = np.linalg.eigvals(lti.A)  # the ZOH plant's modes are exactly e^{lambda h}

    def get(direction: str, i: int) -> dict:
        key = (direction, i)
        if key not in cache:
            f = freqs[i]
            cache[key] = {
                "cl": resonance_case(fmus, direction, f, CL_DURATION, CL_FIT_FROM),
                "ol": open_loop_case(fmus, direction, f, OL_DURATION, OL_FIT_FROM,
                                     decays=ol_modes),
            }
        return cache[key]

    return get


def rel_err(got: np.ndarray, want: np.ndarray) -> np.ndarray:
    return np.abs(got - want) / np.abs(want)


def test_natural_frequencies_are_spec_section_5(freqs, lti):
    assert np.allclose(freqs, SPEC_FN_HZ, atol=5e-5 + 1e-9), freqs
    assert np.allclose(freqs, lti.data["undamped_natural_frequencies_Hz"], rtol=1e-9)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("direction,i", CASES, ids=CASE_IDS)
def test_fmpy_closed_loop_matches_prediction(direction, i, measured, lti, gain, freqs):
    f = freqs[i]
    j = DIRECTIONS.index(direction)
    m = measured(direction, i)
    cl, ol = m["cl"]["phasor"], m["ol"]["phasor"]
    pred_cl = lti.discrete_response(gain, [f], H)[0][:, j]
    pred_ol = lti.discrete_response(None, [f], H)[0][:, j]
    cont_cl = lti.response(gain, [f])[0][:, j]
    e_cl, e_ol, e_cont = rel_err(cl, pred_cl), rel_err(ol, pred_ol), rel_err(pred_cl, cont_cl)
    print(f"{direction} at {f:.4f} Hz: |measured - predicted| / |predicted|  closed loop "
          f"{e_cl.max():.1e}, open loop {e_ol.max():.1e}; sampled vs continuous prediction "
          f"{e_cont.max():.1%}")
    for k, name in enumerate(RECORD):
        print(f"  {name:8} OL {abs(ol[k]):.5g} CL {abs(cl[k]):.5g} (predicted {abs(pred_cl[k]):.5g},"
              f" continuous {abs(cont_cl[k]):.5g})")
    bad = [RECORD[k] for k in range(7) if e_cl[k] > 1e-3]
    assert not bad, f"closed loop differs from the prediction (> 0.1 %) in {bad}: {e_cl}"
    bad = [RECORD[k] for k in range(7) if e_ol[k] > 1e-3]
    assert not bad, f"open loop differs from the prediction (> 0.1 %) in {bad}: {e_ol}"
    # the discrete reference itself converges to the continuous response as h -> 0
    fine = lti.discrete_response(gain, [f], 1e-6)[0][:, j]
    assert rel_err(fine, cont_cl).max() < 1e-3, "discrete reference does not converge"


@pytest.mark.timeout(120)
def test_closed_loop_lower_on_resonant_channels(measured, lti, freqs):
    """B4 measured: at each natural frequency where a channel resonates (its open-loop |T| there is
    within 1 dB of its own 0.2-20 Hz peak), the FMU closed loop is >= 2.5 dB below open loop."""
    ol_peak = lti.transmissibility(None, rl.band()).max(axis=0)
    ol_at = lti.transmissibility(None, freqs)
    checked, failed = [], []
    for direction, i in CASES:
        j = DIRECTIONS.index(direction)
        m = measured(direction, i)
        for k, name in enumerate(RECORD):
            if 20 * np.log10(ol_at[i, k, j] / ol_peak[k, j]) < -RESONANT_DB:
                continue
            db = 20 * np.log10(abs(m["cl"]["phasor"][k]) / abs(m["ol"]["phasor"][k]))
            checked.append((freqs[i], direction, name, db))
            if db > B4_DB:
                failed.append(checked[-1])
    for f, d, name, db in checked:
        print(f"{f:.4f} Hz {d:6} {name:8} {db:+6.2f} dB")
    modes_hit = {round(c[0], 6) for c in checked}
    assert len(modes_hit) == 5, "every natural frequency should make some channel resonate"
    assert len(checked) >= 15, checked
    assert not failed, f"closed loop not >= 2.5 dB below open loop: {failed}"


# ---- libcosim ------------------------------------------------------------------------------------


@pytest.mark.timeout(150)
def test_libcosim_closed_loop_same_result(fmus, measured, lti, gain, freqs):
    """The same loop in libcosim: all 15 cases. libcosim's fixed-step master is a Jacobi scheme
    (the controller's output reaches the plant one step later), so it is compared with (a) the
    exact prediction of that delayed sampled loop, to 1e-3, and (b) the fmpy Gauss-Seidel
    results, within the predicted effect of the one-step delay (+ 1e-3): at most 6 % in
    amplitude here."""
    worst_pred, worst_fmpy = 0.0, 0.0
    for direction, i in CASES:
        f = freqs[i]
        j = DIRECTIONS.index(direction)
        a = AMPLITUDE[direction]
        n = int(round(CL_DURATION / H))
        W = seat_sine(direction, f, a, np.arange(n) * H)
        run = run_libcosim(fmus.plant_path, fmus.ctrl_path, W, H)
        ph = amplitudes(run, f, CL_FIT_FROM) / (SINE_PHASOR * a)
        jac = lti.discrete_response(gain, [f], H, delay=1, acc_inputs="previous")[0][:, j]
        gs = lti.discrete_response(gain, [f], H, delay=0)[0][:, j]
        e_pred = rel_err(ph, jac)
        fm = measured(direction, i)["cl"]["phasor"]
        # the five DOFs against fmpy (head accelerations are read at other instants of the
        # step by the two masters, so they are compared with the prediction only)
        amp_diff = np.abs(np.abs(ph[:5]) / np.abs(fm[:5]) - 1)
        jac_dofs = lti.discrete_response(gain, [f], H, delay=1)[0][:5, j]
        bound = rel_err(jac_dofs, gs[:5]) + 1e-3
        print(f"{direction} {f:.4f} Hz: libcosim vs Jacobi prediction {e_pred.max():.1e}; "
              f"DOFs vs fmpy amplitude {amp_diff.max():.2%} (delay effect predicted "
              f"{(bound - 1e-3).max():.2%})")
        worst_pred = max(worst_pred, e_pred.max())
        worst_fmpy = max(worst_fmpy, amp_diff.max())
        assert e_pred.max() <= 1e-3, f"libcosim vs delayed-loop prediction: {e_pred}"
        assert np.all(rel_err(ph[:5], fm[:5]) <= bound), (rel_err(ph[:5], fm[:5]), bound)
        assert amp_diff.max() <= 0.06
        assert np.abs(run.columns(ACTUATORS)).max() > 0, "libcosim: the controller did not act"
    print(f"worst: vs prediction {worst_pred:.1e}, vs fmpy {worst_fmpy:.2%}")


# ---- saturation and switching off ----------------------------------------------------------------


@pytest.mark.timeout(60)
def test_fz_saturation(fmus, gain, freqs):
    """Fz_max = 50 N: |Fz| never exceeds it, Fz_saturated is true exactly while clipping, Fx and My
    are the unclipped law. The unclipped law is recomputed in numpy from the inputs the controller
    received: u = -K x + Kp T ub."""
    f = freqs[0]  # zs 5 mm at 0.945 Hz: the unclipped Fz peaks near 67 N
    n = 3000
    W = seat_sine("zs", f, AMPLITUDE["zs"], np.arange(n) * H)
    loop = start_loop(fmus, ctrl_params={"Fz_max": 50.0})
    try:
        run = loop.run(W, H, flags=True)
        # tunable: lift the limit between steps, nothing clips any more
        loop.ctrl.fmu.setReal(loop.ctrl.vrs(["Fz_max"]), [1e6])
        W2 = seat_sine("zs", f, AMPLITUDE["zs"], loop.t + np.arange(500) * H)
        run2 = loop.run(W2, H, flags=True)
    finally:
        free_loop(loop)
    x, u, ub = run.columns(STATES), run.columns(ACTUATORS), run.columns(SEAT_POSITIONS)
    sat = run.columns(SATURATED).astype(bool)
    law = -x @ gain.T + (gain[:, :5] @ rl.T @ ub.T).T
    fz = u[:, 1]
    clipping = np.abs(law[:, 1]) > 50.0
    print(f"Fz unclipped peak {np.abs(law[:, 1]).max():.1f} N, clipped {clipping.mean():.0%} of "
          f"the steps; max |Fz| {np.abs(fz).max():.6f} N")
    assert np.abs(fz).max() <= 50.0
    assert 0.2 < clipping.mean() < 0.8, "the case should clip Fz part of the time"
    assert np.array_equal(sat[:, 1], clipping), "Fz_saturated is not 'clipping now'"
    assert np.allclose(fz, np.clip(law[:, 1], -50, 50), rtol=1e-9, atol=1e-9)
    assert np.allclose(u[:, [0, 2]], law[:, [0, 2]], rtol=1e-9, atol=1e-9)
    assert not sat[:, [0, 2]].any()
    assert np.abs(fz[clipping]).min() == pytest.approx(50.0)
    q = np.abs(x[:, :5])
    assert q[2000:].max() <= 1.01 * q[1000:2000].max() and q.max() < 0.05, "not bounded"
    u2 = run2.columns(ACTUATORS)
    law2 = -run2.columns(STATES) @ gain.T + (gain[:, :5] @ rl.T @ run2.columns(SEAT_POSITIONS).T).T
    assert not run2.columns(SATURATED).astype(bool).any()
    assert np.allclose(u2, law2, rtol=1e-9, atol=1e-9)
    assert np.abs(u2[:, 1]).max() > 50.0


@pytest.mark.timeout(60)
def test_disable_at_5s_returns_to_open_loop(fmus, lti, gain, freqs):
    """`enabled` set to false (setBoolean between steps) at t = 5 s: from then on the forces are
    zero and the plant outputs equal (a) a plant-only run started from the plant's FMU state at
    5 s with the same seat motion, (b) the reference open-loop ZOH simulation from the state at
    5 s, and (c) the steady-state amplitudes tend to the open-loop prediction."""
    f = freqs[0]
    d = "xs"
    j = DIRECTIONS.index(d)
    a = AMPLITUDE[d]
    n1, n2 = 5000, 4000
    W = seat_sine(d, f, a, np.arange(n1 + n2) * H)
    loop = start_loop(fmus)
    try:
        before = loop.run(W[:n1], H)
        t_switch = loop.t
        state = loop.plant.fmu.getFMUstate()
        loop.set_enabled(False)
        after = loop.run(W[n1:], H)
        # (a) the same plant instance restored to 5 s, driven alone with Fx = Fz = My = 0
        loop.plant.fmu.setFMUstate(state)
        loop.plant.fmu.freeFMUstate(state)
        alone = master.plant_loop(loop.plant, W[n1:], H, t0=t_switch)
    finally:
        free_loop(loop)
    after_x, alone_x = after.columns(STATES), alone.columns(STATES)
    assert t_switch == pytest.approx(5.0, abs=1e-9)
    assert np.abs(before.columns(ACTUATORS)[-1000:]).max() > 1.0, "the controller should act before the switch"
    assert np.all(after.columns(ACTUATORS) == 0.0), "forces must be exactly zero while disabled"
    assert np.array_equal(after_x, alone_x) or np.allclose(after_x, alone_x, rtol=0, atol=1e-15)
    assert np.allclose(after.columns(OUTPUTS), alone.columns(OUTPUTS), rtol=0, atol=1e-12)
    # (b) the independent reference: ZOH simulation of the open-loop plant from x(5 s)
    ref = Reference(lti.data, lti.A, lti.Bu, lti.Bw, np.hstack([lti.Bw, lti.Bu]))
    V = np.hstack([W[n1:], np.zeros((n2, 3))])
    X_ref = ref.simulate(V, H, x0=after_x[0])[:-1]
    scale = np.abs(X_ref).max(axis=0)
    err = (np.abs(after_x - X_ref) / scale).max()
    print(f"after the switch: max |x - x_ref| / max |x_ref| = {err:.1e}")
    assert err < 1e-9
    # (c) steady state: fitted with the open-loop transient modes, equal to the prediction
    ph = amplitudes(after, f, t_switch + 1.0, decays=np.linalg.eigvals(lti.A)) / (SINE_PHASOR * a)
    pred_ol = lti.discrete_response(None, [f], H)[0][:, j]
    pred_cl = lti.discrete_response(gain, [f], H)[0][:, j]
    e = rel_err(ph, pred_ol)
    print(f"after the switch vs open-loop steady state: {e.max():.1e}; closed-loop head_ax "
          f"{abs(pred_cl[5]):.4g} -> open-loop {abs(ph[5]):.4g} m/s^2 per m")
    assert e.max() < 1e-3
    assert abs(ph[5]) > 2 * abs(pred_cl[5]), "head_ax should rise back to its open-loop level"
