"""The PolePlacementController in observer mode (feedback = observer): output feedback from
seat accelerometers and seat load cells through a Kalman predictor (issue 15, part 1).

References (observer_reference.py): the estimator rebuilt in numpy from python/src/seatvib/data/reference.json
and the documented formulas, its gain from scipy.linalg.solve_discrete_are; the sampled closed
loop assembled from those matrices and the gain the FMU reports; the skyhook damper of
docs/controller.md section 5 evaluated in numpy. Measured through the FMUs in fmpy: B6 (class-C
road at 20 m/s through the QuarterCarSeat FMU, 30 s, h = 1 ms, statistics from 2 s, seeds 0-4)
and B7 for open loop, full-state feedback, the observer (noise-free, and with 1 % sensor noise
plus a 0.5 m/s2 accelerometer bias) and the skyhook damper; the estimate over 600 s with noise
and bias.
"""

from __future__ import annotations

import numpy as np
import pytest

from seatvib import lti as rl
from closed_loop import fmus, make_controller, start_quiet  # noqa: F401 - fixtures
from support import assert_logged, expect_refusal
from seatvib.observer import (
    ESTIMATES,
    NOISE_NAMES,
    POLE_IM,
    POLE_RE,
    SENSOR_SWITCHES,
    ObserverLoop,
    observer_params,
    run_observer_loop,
    run_skyhook,
)
from seatvib import cosim, iso2631
from seatvib.comfort import B6_CHANNELS
from seatvib.frequency import LinearModel as PyModel
from seatvib.interface import PARAMETERS

pytestmark = pytest.mark.timeout(120)

H = 1e-3
SEEDS = range(5)
DURATION, SKIP = 30.0, 2.0
B6_FULL_STATE_TOLERANCE = 0.10  # observer reductions within 10 % (relative) of full state
NOISY_TOLERANCE = 0.20  # with noise and bias: within 20 % of noise-free
NOISE_FRACTION, ACC_BIAS = 0.01, 0.5


@pytest.fixture(scope="module")
def lti() -> rl.Lti:
    return rl.load()


@pytest.fixture(scope="module")
def defaults(fmus) -> dict:
    return cosim.start_values(fmus.ctrl_path)


@pytest.fixture(scope="module")
def gain(fmus) -> np.ndarray:
    ctrl = start_quiet(fmus.controller("gain"))
    try:
        return cosim.controller_gain(ctrl)
    finally:
        ctrl.free()


@pytest.fixture(scope="module")
def reference_loop(lti, gain, defaults) -> ObserverLoop:
    noise = {n: defaults[n] for n in NOISE_NAMES}
    sensors = [bool(defaults[s]) for s in SENSOR_SWITCHES]
    assert sensors == [True, True, True, False], "documented default sensor set"
    return ObserverLoop.design(lti, gain, H, noise, sensors)


def reported_observer_poles(ctrl) -> np.ndarray:
    return ctrl.get(POLE_RE) + 1j * ctrl.get(POLE_IM)


def match(got, want) -> float:
    """Largest |got_i - want_j| over a greedy one-to-one matching (absolute: z-plane poles)."""
    got = list(np.asarray(got, dtype=complex))
    worst = 0.0
    for w in np.asarray(want, dtype=complex):
        j = int(np.argmin([abs(g - w) for g in got]))
        worst = max(worst, abs(got[j] - w))
        got.pop(j)
    return worst


# ---- design: poles, separation, B1, B8, B9 ---------------------------------------------------------


def test_observer_poles_and_separation(make_controller, reference_loop, lti, gain):
    ctrl = start_quiet(make_controller(), observer_params())
    reported = reported_observer_poles(ctrl)
    assert np.allclose(cosim.controller_gain(ctrl), gain, rtol=0, atol=0), "same law as full state"
    want = reference_loop.observer_poles()
    e_obs = match(reported, want)
    # sorted by modulus (slowest first), conjugate pairs adjacent
    assert np.all(np.diff(np.abs(reported)) <= 1e-15)
    assert np.abs(reported).max() < 1.0
    # the closed loop assembled from the plant's ZOH and the reference observer
    Acl, _ = reference_loop.closed_loop()
    cl = np.linalg.eigvals(Acl)
    controller_poles = lti.discrete_poles(gain, H)
    e_sep = match(cl, np.concatenate([controller_poles, reported]))
    slow = np.log(reported[:4]) / H
    print(f"observer poles vs scipy design: {e_obs:.1e}; closed loop vs controller U observer "
          f"poles: {e_sep:.1e}; slowest observer poles (continuous equivalent) {np.round(slow, 4)}")
    assert e_obs <= 1e-8
    assert e_sep <= 1e-8


def test_b1_and_b8_with_the_observer(reference_loop, lti, gain):
    """B1 as docs/controller.md computes it, in continuous time: the loop with the observer's h -> 0
    limit (the Kalman-Bucy filter of the same noise densities; the FMU's discrete filter tends
    to it, its slowest poles agree to 1e-3 at h = 1 ms). At h = 1 ms the sampled loops (open,
    full state, observer) are compared too: the observer's peaks within 0.5 dB of full state's
    (the sampled loop itself misses B1 on head_az/zs already with full-state feedback, -0.6 dB:
    held inputs, docs/controller.md B7's remark). B8 on the sampled loop."""
    f = rl.band(3001)
    ol = lti.transmissibility(None, f).max(axis=0)
    full = lti.transmissibility(gain, f).max(axis=0)
    obs = reference_loop.continuous_transmissibility(f).max(axis=0)
    change, change_full = 20 * np.log10(obs / ol), 20 * np.log10(full / ol)
    # sampled at h
    w2 = ((2 * np.pi * f) ** 2)[:, None, None]
    ol_d = np.abs(lti.discrete_response(None, f, H))
    full_d = np.abs(lti.discrete_response(gain, f, H))
    ol_d[:, 5:] /= w2
    full_d[:, 5:] /= w2
    obs_d = reference_loop.transmissibility(f)
    sampled = 20 * np.log10(obs_d.max(axis=0) / ol_d.max(axis=0))
    sampled_full = 20 * np.log10(full_d.max(axis=0) / ol_d.max(axis=0))
    print("peak change vs open loop, continuous: observer (full state); sampled at 1 ms: observer (full state)")
    for i, out in enumerate(rl.OUTPUTS7):
        print(f"{out:>8}: " + "  ".join(
            f"{rl.SEAT[j]} {change[i, j]:+6.2f} ({change_full[i, j]:+6.2f}) | {sampled[i, j]:+6.2f} "
            f"({sampled_full[i, j]:+6.2f})" for j in range(3)))
    assert change.max() <= -2.0, f"B1: worst channel {change.max():+.2f} dB"
    assert np.abs(sampled - sampled_full).max() <= 0.5
    G0 = reference_loop.static_gain()
    err = np.abs(G0[:, :2] - rl.T[:, :2]).max()
    print(f"B8: max |G(0)[:, xs zs] - T| = {err:.2e}")
    assert err < 1e-9


def test_b9_population_stays_stable(reference_loop, lti):
    """Observer and gain fixed (designed on the default occupant), the plant varied: masses
    x0.8-1.2, every spring and damper x0.7-1.3, 300 samples; the sampled closed loop with the
    observer is stable for all of them."""
    rng = np.random.default_rng(15)
    base = {k: float(lti.p[k]) for k in PARAMETERS}
    worst = 0.0
    for _ in range(300):
        p = dict(base)
        for k in ("m1", "m2", "m3", "J1", "J2"):
            p[k] *= rng.uniform(0.8, 1.2)
        for k in ("kx", "kz", "ktheta", "kh", "kv", "cx", "cz", "ctheta", "ch", "cv"):
            p[k] *= rng.uniform(0.7, 1.3)
        m = PyModel.from_params(p)
        Ad, Bd = _zoh(m.A, np.hstack([m.Bw, m.Bu]), H)
        Hx = reference_loop.Hx.copy()
        Hw = reference_loop.Hw.copy()
        for i, (k, c) in enumerate([("kx", "cx"), ("kz", "cz"), ("ktheta", "ctheta")]):
            Hx[i, i], Hx[i, 5 + i], Hw[i, i], Hw[i, 3 + i] = p[k], p[c], -p[k], -p[c]
        Acl, _ = reference_loop.closed_loop(Ad, Bd[:, :6], Bd[:, 6:], Hx, Hw)
        worst = max(worst, np.abs(np.linalg.eigvals(Acl)).max())
    print(f"B9 population (300): largest closed-loop |z| = {worst:.6f}")
    assert worst < 1.0


def _zoh(a, b, h):
    from seatvib.observer import expm_hold

    return expm_hold(a, b, h)


# ---- the FMU equals the reference loop ------------------------------------------------------------


def test_fmu_loop_equals_the_sampled_reference(fmus, reference_loop):
    """A 4 s seat motion in all three directions (two sines each) through plant + observer-mode
    controller in fmpy: states and forces equal the reference loop's simulation (the FMU's gain
    from its own Riccati solver, the reference's from scipy: they differ by ~5e-7)."""
    n = 4000
    t = np.arange(n) * H
    W = np.zeros((n, 6))
    acc = np.zeros((n, 3))
    for j, (f1, f2, a) in enumerate([(0.9, 3.1, 4e-3), (1.3, 5.2, 5e-3), (0.7, 2.3, 4e-3)]):
        for f in (f1, f2):
            w = 2 * np.pi * f
            W[:, j] += a * np.sin(w * t)
            W[:, 3 + j] += a * w * np.cos(w * t)
            acc[:, j] += -a * w * w * np.sin(w * t)
    with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "ctrl") as ctrl:
        plant.start()
        ctrl.start(observer_params())
        run = run_observer_loop(plant, ctrl, W, acc, H)
    X, _, U = reference_loop.simulate(W, acc)
    from seatvib.interface import STATES

    ex = np.abs(run.columns(STATES) - X).max(axis=0) / np.abs(X).max(axis=0)
    eu = np.abs(run.columns(["Fx", "Fz", "My"]) - U).max(axis=0) / np.abs(U).max(axis=0)
    print(f"FMU vs reference loop: states {ex.max():.1e}, forces {eu.max():.1e} (relative to "
          f"each signal's peak); peak forces {np.abs(U).max(axis=0).round(2)}")
    assert ex.max() < 1e-5 and eu.max() < 1e-5


# ---- B6 / B7 through the FMUs ---------------------------------------------------------------------


def _b6(records: dict, i0: int) -> dict:
    out = {}
    for name, rec in records.items():
        out[name] = {key: iso2631.weighted_rms(rec[sig], 1 / H, w, skip_s=SKIP)
                     for key, sig, w in B6_CHANNELS}
    return out


def _b7(rec, i0: int) -> dict:
    u = rec.columns(["Fx", "Fz", "My"])[i0:]
    return {"Fx_peak": np.abs(u[:, 0]).max(), "Fz_peak": np.abs(u[:, 1]).max(),
            "Fz_rms": np.sqrt(np.mean(u[:, 1] ** 2)), "My_peak": np.abs(u[:, 2]).max(),
            "stroke_mm": 1e3 * np.abs(rec["z1"][i0:] - rec["seat_z"][i0:]).max()}


@pytest.fixture(scope="module")
def road_runs(fmus):
    """Per seed: the records open loop, full state, observer, noisy observer, skyhook."""
    runs = {}
    for seed in SEEDS:
        seat, _, seat_az = cosim.road_seat_motion(DURATION, H, seed=seed, fmus=fmus.plant_path.parent)
        acc = np.zeros((len(seat), 3))
        acc[:, 1] = seat_az
        recs = {}
        recs["open"] = cosim.run_plant(fmus.plant_path, seat, H)
        recs["full"] = cosim.run_closed_loop(fmus.plant_path, fmus.ctrl_path, seat, H)
        with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "c") as ctrl:
            plant.start()
            ctrl.start(observer_params())
            recs["observer"] = run_observer_loop(plant, ctrl, seat, acc, H)
        # 1 % white sensor noise (of each signal's rms in the noise-free observer run) and a
        # 0.5 m/s2 (rad/s2) bias on every accelerometer
        rng = np.random.default_rng(100 + seed)
        clean = recs["observer"]
        sig = np.sqrt(np.mean(clean.columns(["seat_Fx", "seat_Fz", "seat_My", "theta1_dot"]) ** 2, axis=0))
        acc_rms = np.full(3, np.sqrt(np.mean(seat_az**2)))
        n = len(seat)
        noise_y = rng.standard_normal((n, 4)) * sig * NOISE_FRACTION
        noise_a = rng.standard_normal((n, 3)) * acc_rms * NOISE_FRACTION + ACC_BIAS
        with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "c") as ctrl:
            plant.start()
            ctrl.start(observer_params())
            recs["noisy"] = run_observer_loop(plant, ctrl, seat, acc, H, noise_y, noise_a)
        with cosim.Slave(fmus.plant_path, "plant") as plant:
            plant.start()
            recs["skyhook"] = run_skyhook(plant, seat, H)
        runs[seed] = recs
    return runs


@pytest.mark.timeout(300)
def test_b6_b7_observer_against_full_state_and_skyhook(road_runs):
    i0 = int(round(SKIP / H))
    loops = ["full", "observer", "noisy", "skyhook"]
    failures = []
    table = {loop: {key: [] for key, _, _ in B6_CHANNELS} for loop in loops}
    b7 = {loop: [] for loop in loops}
    for seed, recs in road_runs.items():
        aw = _b6(recs, i0)
        for loop in loops:
            for key, _, _ in B6_CHANNELS:
                table[loop][key].append(1 - aw[loop][key] / aw["open"][key])
            b7[loop].append(_b7(recs[loop], i0))
        for key, _, _ in B6_CHANNELS:
            r_full, r_obs, r_noisy = (table[loop][key][-1] for loop in ("full", "observer", "noisy"))
            if abs(r_obs - r_full) > B6_FULL_STATE_TOLERANCE * r_full:
                failures.append(f"seed {seed} {key}: observer {r_obs:.1%} vs full state {r_full:.1%}")
            if abs(r_noisy - r_obs) > NOISY_TOLERANCE * r_obs:
                failures.append(f"seed {seed} {key}: noisy {r_noisy:.1%} vs noise-free {r_obs:.1%}")
    print("B6 reductions, mean over seeds 0-4 (min .. max):")
    print(f"{'channel':12} " + " ".join(f"{loop:>22}" for loop in loops))
    for key, _, w in B6_CHANNELS:
        cells = []
        for loop in loops:
            v = np.array(table[loop][key]) * 100
            cells.append(f"{v.mean():6.1f} ({v.min():5.1f}..{v.max():5.1f})")
        print(f"{key + ' ' + w:12} " + " ".join(f"{c:>22}" for c in cells))
    print("B7 (worst over seeds):")
    for loop in loops:
        worst = {k: max(d[k] for d in b7[loop]) for k in b7[loop][0]}
        print(f"  {loop:9} " + ", ".join(f"{k} {v:.1f}" for k, v in worst.items()))
    dev = max(abs(o - f) / f for key, _, _ in B6_CHANNELS
              for o, f in zip(table["observer"][key], table["full"][key]))
    dev_noisy = max(abs(o - f) / f for key, _, _ in B6_CHANNELS
                    for o, f in zip(table["noisy"][key], table["observer"][key]))
    print(f"largest relative difference of a reduction: observer vs full state {dev:.1%}, "
          f"noisy vs noise-free observer {dev_noisy:.1%}")
    assert not failures, failures
    # B7 (noise-free observer): the bars that full-state feedback meets on every seed (rms Fz,
    # |Fx|, |My|) hold absolutely; peak Fz and stroke, which full-state feedback itself exceeds
    # on some seeds (766 N, 8.6 mm on seed 0), within 10 % of full state seed by seed. (With
    # sensor noise |Fx| may pass 20 N: printed above, not a bar of the noisy case.)
    for loop in ("observer",):
        for seed, (d, ref) in enumerate(zip(b7[loop], b7["full"])):
            assert d["Fz_rms"] <= 260 and d["Fx_peak"] <= 20 and d["My_peak"] <= 10, (loop, seed, d)
            assert d["Fz_peak"] <= max(750.0, 1.1 * ref["Fz_peak"]), (loop, seed, d, ref)
            assert d["stroke_mm"] <= max(8.5, 1.1 * ref["stroke_mm"]), (loop, seed, d, ref)


POLE_MODE_OPTIMISED = 3  # pole_mode item of the optimised gain (tests/python/test_optimised_design.py)


@pytest.mark.timeout(300)
def test_observer_with_the_optimised_gain_meets_b7_and_tracks_full_state(fmus):
    """The observer feeding the optimised gain (pole_mode = optimised): B7 absolutely on seeds
    0-4 (the bars the default gain's full-state loop itself misses on two seeds), and every B6
    reduction within 10 % (relative) of the optimised gain with full-state feedback."""
    i0 = int(round(SKIP / H))
    optimised = {"pole_mode": POLE_MODE_OPTIMISED}
    failures = []
    for seed in SEEDS:
        seat, _, seat_az = cosim.road_seat_motion(DURATION, H, seed=seed, fmus=fmus.plant_path.parent)
        acc = np.zeros((len(seat), 3))
        acc[:, 1] = seat_az
        recs = {"open": cosim.run_plant(fmus.plant_path, seat, H),
                "full": cosim.run_closed_loop(fmus.plant_path, fmus.ctrl_path, seat, H,
                                              controller_params=optimised)}
        with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "c") as ctrl:
            plant.start()
            ctrl.start(observer_params(optimised))
            recs["observer"] = run_observer_loop(plant, ctrl, seat, acc, H)
        aw = _b6(recs, i0)
        d = _b7(recs["observer"], i0)
        print(f"seed {seed}: observer + optimised gain B7 " + ", ".join(f"{k} {v:.1f}" for k, v in d.items())
              + "; B6 " + ", ".join(f"{key} {1 - aw['observer'][key] / aw['open'][key]:.1%} "
                                    f"(full {1 - aw['full'][key] / aw['open'][key]:.1%})"
                                    for key, _, _ in B6_CHANNELS))
        if not (d["Fz_peak"] <= 750 and d["Fz_rms"] <= 260 and d["Fx_peak"] <= 20
                and d["My_peak"] <= 10 and d["stroke_mm"] <= 8.5):
            failures.append(f"seed {seed}: B7 {d}")
        for key, _, _ in B6_CHANNELS:
            r_full = 1 - aw["full"][key] / aw["open"][key]
            r_obs = 1 - aw["observer"][key] / aw["open"][key]
            if abs(r_obs - r_full) > B6_FULL_STATE_TOLERANCE * r_full:
                failures.append(f"seed {seed} {key}: observer {r_obs:.1%} vs full state {r_full:.1%}")
    assert not failures, failures


@pytest.mark.timeout(120)
def test_no_drift_over_600_s_with_noise_and_bias(fmus):
    """600 s at h = 1 ms with the seat at rest, 1 % noise (of the B6 signal levels: 2 N, 0.3 N,
    0.01 N m, 0.012 m/s2) on every sensor and a 0.5 m/s2 (rad/s2) bias on every accelerometer:
    the estimated relative displacements stay bounded (no growth from the first to the last
    100 s; below 1 mm / 1 mrad) and the bias estimates converge to the bias."""
    n = 600_000
    rng = np.random.default_rng(7)
    seat = np.zeros((n, 6))
    acc = np.zeros((n, 3))
    noise_y = rng.standard_normal((n, 4)) * np.array([0.3, 2.0, 0.01, 1e-3])
    noise_a = rng.standard_normal((n, 3)) * 0.012 + ACC_BIAS
    with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "c") as ctrl:
        plant.start()
        ctrl.start(observer_params())
        rec = run_observer_loop(plant, ctrl, seat, acc, H, noise_y, noise_a, estimates=True)
    est = rec.columns(ESTIMATES)
    first, last = slice(20_000, 120_000), slice(n - 100_000, n)
    peak_first = np.abs(est[first, :5]).max(axis=0)
    peak_last = np.abs(est[last, :5]).max(axis=0)
    bias = est[last, 5:].mean(axis=0)
    print(f"|estimated relative displacement| peak 20-120 s {peak_first}, last 100 s {peak_last}; "
          f"bias estimate {bias} (true {ACC_BIAS}); true |z1 - zs| peak "
          f"{np.abs(rec['z1'][last]).max():.2e} m; |Fz| peak {np.abs(rec['Fz'][last]).max():.2f} N")
    assert np.all(peak_last <= 1.5 * peak_first + 1e-6), "the estimate grows"
    assert peak_last.max() < 1e-3
    assert np.allclose(bias, ACC_BIAS, rtol=0.05)


# ---- FMU state, refusals, Model Exchange -----------------------------------------------------------


def test_fmu_state_and_serialization_include_the_estimate(fmus):
    n = 1500
    t = np.arange(2 * n) * H
    W = np.zeros((2 * n, 6))
    W[:, 1] = 5e-3 * np.sin(2 * np.pi * 1.5 * t)
    W[:, 4] = 5e-3 * 2 * np.pi * 1.5 * np.cos(2 * np.pi * 1.5 * t)
    acc = np.zeros((2 * n, 3))
    acc[:, 1] = -5e-3 * (2 * np.pi * 1.5) ** 2 * np.sin(2 * np.pi * 1.5 * t)
    with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "c") as ctrl:
        plant.start()
        ctrl.start(observer_params())
        run_observer_loop(plant, ctrl, W[:n], acc[:n], H, estimates=True)
        ps, cs = plant.fmu.getFMUstate(), ctrl.fmu.getFMUstate()
        blob = ctrl.fmu.serializeFMUstate(cs)
        a = run_observer_loop(plant, ctrl, W[n:], acc[n:], H, t0=n * H, estimates=True)
        plant.fmu.setFMUstate(ps)
        ctrl.fmu.setFMUstate(cs)
        b = run_observer_loop(plant, ctrl, W[n:], acc[n:], H, t0=n * H, estimates=True)
        plant.fmu.setFMUstate(ps)
        with cosim.Slave(fmus.ctrl_path, "c2") as other:
            other.start(observer_params())
            restored = other.fmu.deSerializeFMUstate(blob)
            other.fmu.setFMUstate(restored)
            c = run_observer_loop(plant, other, W[n:], acc[n:], H, t0=n * H, estimates=True)
            other.fmu.freeFMUstate(restored)
        plant.fmu.freeFMUstate(ps)
        ctrl.fmu.freeFMUstate(cs)
    assert np.abs(a.columns(ESTIMATES)[0]).max() > 0, "the estimate should be nonzero at the save"
    assert np.array_equal(a.data, b.data), "setFMUstate did not restore the estimate"
    assert np.array_equal(a.data, c.data), "serialisation did not carry the estimate"
    print(f"restored runs identical; serialized state {len(blob)} bytes")


def _refused_at_exit(inst, params: dict, *words: str) -> str:
    inst.instantiate()
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    inst.set_values(params)
    mark = inst.mark()
    expect_refusal(inst.fmu.exitInitializationMode)
    assert_logged(inst, mark, *words)
    msg = inst.messages(mark)[-1]
    print("refused:", msg)
    return msg


def test_unobservable_sensor_sets_are_refused(make_controller):
    none = {s: False for s in SENSOR_SWITCHES}
    msg = _refused_at_exit(make_controller(), observer_params(none), "no body sensor")
    for s in SENSOR_SWITCHES:
        assert s in msg
    # a design model whose vertical and fore-aft/pitch motions decouple, only seat_Fz on
    decoupled = {"d1x": 0.0, "nx": 0.0, "vx": 0.0, "hx": 0.0, "ex": 0.0, "ez": 1.0,
                 "use_seat_Fx": False, "use_seat_My": False}
    inst = make_controller("c2")
    msg = _refused_at_exit(inst, observer_params(decoupled), "unobservable")
    assert msg.count("open-loop mode") == 3 and "use_seat_My" in msg, msg
    # the master corrects the set and initialises
    inst.set_values({"use_seat_My": True})
    inst.fmu.exitInitializationMode()
    assert np.abs(reported_observer_poles(inst)).max() < 1.0


def test_bad_noise_level_is_refused(make_controller):
    _refused_at_exit(make_controller(), observer_params({"obs_seat_travel": 0.0}), "obs_seat_travel")


def test_full_state_mode_reports_no_observer(make_controller):
    ctrl = start_quiet(make_controller())
    assert np.all(reported_observer_poles(ctrl) == 0)
    assert np.all(ctrl.get(ESTIMATES) == 0)


def test_start_time_and_model_exchange(fmus):
    """A start time other than 0 is fine (CS); Model Exchange never calls fmi2DoStep, so
    observer mode (a discrete-time estimator) is refused there at fmi2ExitInitializationMode
    with fmi2Error and a message through the logger, while full-state ME is unaffected."""
    with cosim.Slave(fmus.plant_path, "plant") as plant, cosim.Slave(fmus.ctrl_path, "c") as ctrl:
        plant.start(t0=5.0)
        ctrl.start(observer_params(), t0=5.0)
        W = np.zeros((100, 6))
        W[:, 1] = 1e-3
        rec = run_observer_loop(plant, ctrl, W, np.zeros((100, 3)), H, t0=5.0)
    assert np.all(np.isfinite(rec.columns(["Fx", "Fz", "My"])))
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Model

    md = cosim.model_description(fmus.ctrl_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    for feedback in (1, 2):
        from support import make_callbacks, new_log_sink

        env, sink = new_log_sink()
        me = FMU2Model(guid=md.guid, unzipDirectory=cosim.extracted(fmus.ctrl_path),
                       modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
        callbacks = make_callbacks(env)
        me.instantiate(callbacks=callbacks, loggingOn=True)
        try:
            me.setupExperiment(startTime=0.0)
            me.enterInitializationMode()
            me.setInteger([vr["feedback"]], [feedback])
            if feedback == 2:
                with pytest.raises(FMICallException):
                    me.exitInitializationMode()
                text = " ".join(r.message for r in sink if r.status >= 3)
                print(f"ME feedback=observer refused: {text}")
                assert "Co-Simulation only" in text and "feedback" in text, text
                continue
            me.exitInitializationMode()
            me.enterContinuousTimeMode()
            me.setReal([vr["seat_z"], vr["z1"]], [1e-3, 2e-3])
            at0 = me.getReal([vr["Fz"]])[0]
            me.setTime(0.01)
            at1 = me.getReal([vr["Fz"]])[0]
            assert np.isfinite(at0) and at1 == at0  # static law, held inputs
            me.terminate()
        finally:
            me.freeInstance()  # the refused instance stays in initialization mode: no terminate
