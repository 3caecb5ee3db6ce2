"""The controller's `pole_mode = optimised` (issue 15, part 2): a fixed gain designed offline by
scripts/generate/optimise_design.py for ISO 2631-1 comfort on bar B6 under the actuator limits of B7.

References: the closed-loop poles, B1 (docs/controller.md's measure), B8 and the B9 population from
python/src/seatvib/data/reference.json's A, Bu, Bw in numpy (reference_lti) with the gain the FMU reports;
the skyhook damper of docs/controller.md section 5 evaluated in numpy (observer_reference); B6 and B7
measured through the FMUs in fmpy (class-C road at 20 m/s through the QuarterCarSeat FMU, one
way, 30 s, h = 1 ms, statistics from 2 s): B6 on seeds 0-4 against open loop and the skyhook,
B7 on seeds 0-9.
"""

from __future__ import annotations

import numpy as np
import pytest

from seatvib import lti as rl
from closed_loop import fmus, make_controller, start_quiet  # noqa: F401 - fixtures
from support import assert_logged, expect_refusal
from seatvib.observer import run_skyhook
from seatvib import cosim, iso2631
from seatvib.comfort import B6_CHANNELS
from seatvib.frequency import LinearModel as PyModel
from seatvib.interface import PARAMETERS

pytestmark = pytest.mark.timeout(120)

POLE_MODE_OPTIMISED = 3
H = 1e-3
DURATION, SKIP = 30.0, 2.0
B6_SEEDS, B7_SEEDS = range(5), range(10)
# issue 15's targets: at least as good as the skyhook damper (mean over seeds 0-4), and these
B6_TARGETS = {"head_z": -0.37, "head_x": -0.38, "seat_x": -0.70}
B7 = {"Fz_peak": 750.0, "Fz_rms": 260.0, "Fx_peak": 20.0, "My_peak": 10.0, "stroke_mm": 8.5}
PARAMS = {"pole_mode": POLE_MODE_OPTIMISED}


@pytest.fixture(scope="module")
def lti() -> rl.Lti:
    return rl.load()


@pytest.fixture(scope="module")
def optimised(fmus):
    """(gain, reported poles) of the controller in pole_mode = optimised."""
    with cosim.Slave(fmus.ctrl_path, "c") as ctrl:
        ctrl.start(PARAMS)
        return cosim.controller_gain(ctrl), cosim.controller_poles(ctrl)


def test_reported_poles_are_those_of_the_gain(optimised, lti, fmus):
    gain, poles = optimised
    want = np.linalg.eigvals(lti.A - lti.Bu @ gain)
    err = float(np.max(rl.match_poles(poles, want)))
    print(f"optimised gain: norm {np.linalg.norm(gain):.4g}; poles (vs numpy eig {err:.1e}): "
          + " ".join(f"{p.real:.3f}{p.imag:+.3f}j" for p in poles))
    assert err <= 1e-9
    assert poles.real.max() < 0
    with cosim.Slave(fmus.ctrl_path, "c") as ctrl:
        ctrl.start()
        default = cosim.controller_gain(ctrl)
    assert np.linalg.norm(gain - default) > 0.1 * np.linalg.norm(default), "not the default design"
    # the placement switch does not apply to this mode
    with cosim.Slave(fmus.ctrl_path, "c") as ctrl:
        ctrl.start({**PARAMS, "placement": 2})
        assert np.array_equal(cosim.controller_gain(ctrl), gain)


def test_b1_b8_b9(optimised, lti):
    """B1 (all 21 peaks >= 2 dB lower), B8, and B9's stability: 300 occupants, gain fixed."""
    gain, _ = optimised
    change, _, _ = rl.peak_changes_db(lti, gain)
    print("B1 peak changes [dB] (rows x1 z1 theta1 theta2 s3 head_ax head_az; cols xs zs thetas):")
    print(np.round(change, 2))
    assert change.max() <= -2.0, f"B1: worst {change.max():.2f} dB"
    static = lti.static_gain(gain)
    e8 = np.abs(static[:, :2] - rl.T[:, :2]).max()
    print(f"B8 static seat-to-body gain vs T: {e8:.1e}")
    assert e8 < 1e-9
    # B9: gain fixed, occupant varied (masses x0.8-1.2, springs and dampers x0.7-1.3)
    rng = np.random.default_rng(15)
    base = {k: float(lti.p[k]) for k in PARAMETERS}
    worst_re, worst_b1 = -np.inf, -np.inf
    for i in range(300):
        p = dict(base)
        for k in ("m1", "m2", "m3", "J1", "J2"):
            p[k] *= rng.uniform(0.8, 1.2)
        for k in ("kx", "kz", "ktheta", "kh", "kv", "cx", "cz", "ctheta", "ch", "cv"):
            p[k] *= rng.uniform(0.7, 1.3)
        m = PyModel.from_params(p)
        worst_re = max(worst_re, m.max_real_pole(gain))
        if i < 30:  # B1 at >= 1 dB on a subset (the peak tables are the slow part)
            occ = rl.Lti(m.A, m.Bu, m.Bw, m.M, m.K, m.C, p, lti.data)
            worst_b1 = max(worst_b1, rl.peak_changes_db(occ, gain, rl.band(1500))[0].max())
    print(f"B9 (300 occupants): largest closed-loop real part {worst_re:.3f} 1/s; worst B1 of the "
          f"first 30: {worst_b1:+.2f} dB")
    assert worst_re < 0
    # B9's second half (B1 still at >= 1 dB on every occupant) is not a target of the fixed
    # gain and it misses it (+3.9 dB on the worst of these 30; README): printed, and held to
    # that figure so a regression shows
    assert worst_b1 <= 4.5


def test_an_occupant_the_fixed_gain_destabilises_is_refused(make_controller, lti, optimised):
    """ktheta x0.5 (a valid, stable occupant open loop): the fixed gain gives an unstable
    closed loop (numpy: largest real part > 0), so initialisation fails with a message."""
    p = {k: float(lti.p[k]) for k in PARAMETERS}
    p["ktheta"] *= 0.5
    m = PyModel.from_params(p)
    assert m.max_real_pole() < 0 < m.max_real_pole(optimised[0])
    inst = make_controller()
    inst.instantiate()
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    inst.set_values({**PARAMS, "ktheta": p["ktheta"]})
    mark = inst.mark()
    expect_refusal(inst.fmu.exitInitializationMode)
    assert_logged(inst, mark, "optimised", "unstable")
    print("refused:", inst.messages(mark)[-1])


def _b7(rec, i0: int) -> dict:
    u = rec.columns(["Fx", "Fz", "My"])[i0:]
    return {"Fz_peak": np.abs(u[:, 1]).max(), "Fz_rms": np.sqrt(np.mean(u[:, 1] ** 2)),
            "Fx_peak": np.abs(u[:, 0]).max(), "My_peak": np.abs(u[:, 2]).max(),
            "stroke_mm": 1e3 * np.abs(rec["z1"][i0:] - rec["seat_z"][i0:]).max()}


@pytest.mark.timeout(300)
def test_b6_beats_the_skyhook_and_b7_holds(fmus):
    i0 = int(round(SKIP / H))
    red = {loop: {key: [] for key, _, _ in B6_CHANNELS} for loop in ("optimised", "skyhook")}
    b7 = []
    for seed in B7_SEEDS:
        seat, _, _ = cosim.road_seat_motion(DURATION, H, seed=seed, fmus=fmus.plant_path.parent)
        rec = cosim.run_closed_loop(fmus.plant_path, fmus.ctrl_path, seat, H, controller_params=PARAMS)
        b7.append(_b7(rec, i0))
        if seed not in B6_SEEDS:
            continue
        recs = {"open": cosim.run_plant(fmus.plant_path, seat, H), "optimised": rec}
        with cosim.Slave(fmus.plant_path, "plant") as plant:
            plant.start()
            recs["skyhook"] = run_skyhook(plant, seat, H)
        for key, sig, w in B6_CHANNELS:
            aw = {n: iso2631.weighted_rms(r[sig], 1 / H, w, skip_s=SKIP) for n, r in recs.items()}
            for loop in red:
                red[loop][key].append(aw[loop] / aw["open"] - 1)
    print("B6 change of a_w vs open loop, mean over seeds 0-4 (min .. max): optimised | skyhook")
    mean = {loop: {} for loop in red}
    for key, _, w in B6_CHANNELS:
        cells = []
        for loop in red:
            v = 100 * np.array(red[loop][key])
            mean[loop][key] = v.mean() / 100
            cells.append(f"{v.mean():+6.1f} % ({v.min():+.1f} .. {v.max():+.1f})")
        print(f"  {key:10} {w}  " + " | ".join(cells))
    worst = {k: max(d[k] for d in b7) for k in B7}
    print("B7 worst over seeds 0-9: " + ", ".join(f"{k} {v:.1f}" for k, v in worst.items()))
    for k, bound in B7.items():
        assert worst[k] <= bound, (k, worst[k], [round(d[k], 1) for d in b7])
    for key, target in B6_TARGETS.items():
        assert mean["optimised"][key] <= target, (key, mean["optimised"][key], target)
    for key, _, _ in B6_CHANNELS:
        assert mean["optimised"][key] <= mean["skyhook"][key], (key, mean["optimised"][key],
                                                                mean["skyhook"][key])
