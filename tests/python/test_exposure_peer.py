"""seatvib.exposure against an independent implementation, phonometry 4.0.0rc1 (MIT; its
vibration/human modules: Directive 2002/44/EC A(8), ISO 2631-1 weighting and VDV, ISO 2631-5:2018).

phonometry needs Python >= 3.13 and this test suite runs on 3.11, so phonometry runs in the peer
venv .venv-peer (scripts/setup_peer.sh) in a subprocess: the inputs go in as JSON on stdin, its
results come back as JSON. Without the peer venv the tests fail (CI must run them) with the
reason and the command that builds it.

Arithmetic (given a_w values, durations, peaks) must agree to 1e-9 relative; whole chains from
a time signal to 0.1 %, and the named causes of the differences are checked separately:
* weighting: phonometry multiplies the record's FFT circularly (the record wraps), seatvib
  zero-pads (linear filtering from rest); on a record that starts and ends at rest they agree.
* ISO 2631-5: seatvib applies the clause 5.1 conditioning (mean removal, 0.01 Hz high pass,
  80 Hz low pass) before the seat-to-spine function, phonometry takes the input as already
  conditioned. On the same input (conditioning=False) the chains agree to 1e-6; with it D_z
  differs by about 0.5 % on five 40 m/s2 shocks, all of it from the mean removal and the high
  pass's slow tail (the 80 Hz low pass alone: < 0.1 %). The standard prescribes the
  conditioning, so the command's default keeps it.
"""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from seatvib import exposure as ex
from seatvib import iso2631

ROOT = Path(__file__).resolve().parents[2]
PEER_PY = ROOT / ".venv-peer" / "bin" / "python"

PEER_SCRIPT = r"""
import json, sys
import numpy as np
from phonometry.vibration.human import exposure as e, multiple_shock as m

out = {}
for name, task in json.load(sys.stdin).items():
    kind = task["kind"]
    if kind == "a8":
        parts = [e.daily_exposure(e.wbv_exposure_basis(*axes), t) for axes, t in zip(task["axes"], task["durations_s"])]
        out[name] = {"bases": [e.wbv_exposure_basis(*axes) for axes in task["axes"]], "parts": parts,
                     "a8": e.combine_partial_exposures(parts)}
    elif kind == "vdv":
        x = [np.asarray(p) for p in task["parts"]]
        out[name] = {"parts": [e.vibration_dose_value(p, task["fs"]) for p in x],
                     "whole": e.vibration_dose_value(np.concatenate(x), task["fs"])}
    elif kind == "shock_arithmetic":
        dz = m.dose_from_peaks(task["peaks"])
        dzd = m.daily_dose(dz, task["daily_s"], task["measured_s"])
        sd = m.compression_dose(dzd, mz=m.MZ_MALE if task["sex"] == "male" else m.MZ_FEMALE)
        r = m.injury_risk(sd, start_age=task["start_age"], years=task["years"],
                          days_per_year=task["days_per_year"], sex=task["sex"])
        multi = m.daily_dose_multi(task["multi_dz"], task["multi_td"], task["multi_tm"])
        out[name] = {"dz": dz, "dzd": dzd, "sd": sd, "r": r, "p": float(m.injury_probability(r, sex=task["sex"])),
                     "multi": multi}
    elif kind == "weighted":
        a = np.asarray(task["a"])
        aw = e.apply_weighting(a, task["fs"], name=task["weighting"])
        out[name] = {"rms": float(np.sqrt(np.mean(aw**2))), "vdv": e.vibration_dose_value(aw, task["fs"])}
    elif kind == "spine":
        a = np.asarray(task["a"])
        resp = m.spinal_response(a, task["fs"])
        peaks = m.response_peaks(resp)
        h = m.seat_to_spine_transfer(np.asarray(task["f"]))
        out[name] = {"dz": m.dose_from_peaks(peaks), "nbig": int(np.sum(peaks > 1.0)), "max": float(resp.max()),
                     "h_re": h.real.tolist(), "h_im": h.imag.tolist()}
json.dump(out, sys.stdout)
"""


def peer(tasks: dict) -> dict:
    if not PEER_PY.exists():
        check = subprocess.run(["bash", str(ROOT / "scripts" / "setup_peer.sh"), "--check"], capture_output=True,
                               text=True)
        pytest.fail(f"{PEER_PY} is missing: run `bash scripts/setup_peer.sh` (CPython >= 3.13, phonometry==4.0.0rc1, "
                    f"numpy). It says:\n{check.stdout.strip()}", pytrace=False)
    proc = subprocess.run([str(PEER_PY), "-c", PEER_SCRIPT], input=json.dumps(tasks), capture_output=True,
                          text=True, timeout=300)
    if proc.returncode:
        pytest.fail(f"the phonometry peer script failed:\n{proc.stderr}", pytrace=False)
    return json.loads(proc.stdout)


def rel(a, b) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


def test_peer_is_phonometry_4_0_0rc1():
    if not PEER_PY.exists():
        peer({})
    v = subprocess.run([str(PEER_PY), "-c", "import phonometry; print(phonometry.__version__)"],
                       capture_output=True, text=True, check=True).stdout.strip()
    assert v == "4.0.0rc1"


def test_arithmetic_equals_peer():
    axes = [(0.31, 0.22, 0.48), (0.12, 0.45, 0.51), (0.05, 0.04, 0.93)]
    durs = [3.5 * 3600, 2.25 * 3600, 1800.0]
    peaks = [12.0, 40.0, 40.0, 25.5, 61.3, 40.0, 9.9]
    shock = {"peaks": peaks, "daily_s": 6 * 3600, "measured_s": 600.0, "start_age": 22.0, "years": 30,
             "days_per_year": 220.0, "multi_dz": [30.0, 55.5, 12.25], "multi_td": [7200.0, 3600.0, 900.0],
             "multi_tm": [300.0, 600.0, 120.0]}
    rng = np.random.default_rng(7)
    parts = [rng.normal(0, s, n).tolist() for s, n in ((0.5, 3000), (1.2, 1500), (0.2, 5000))]
    res = peer({"a8": {"kind": "a8", "axes": axes, "durations_s": durs},
                "vdv": {"kind": "vdv", "parts": parts, "fs": 200.0},
                "male": dict(shock, kind="shock_arithmetic", sex="male"),
                "female": dict(shock, kind="shock_arithmetic", sex="female")})
    bases = [ex.dominant(dict(zip("xyz", a)))[1] for a in axes]
    for mine, theirs in zip(bases, res["a8"]["bases"]):
        assert rel(mine, theirs) < 1e-12
    for a, t, theirs in zip(bases, durs, res["a8"]["parts"]):
        assert rel(ex.a8(a, t), theirs) < 1e-12
    assert rel(ex.a8_combined(bases, durs), res["a8"]["a8"]) < 1e-9
    # VDV sums: the fourth-power sum of the parts' VDVs (theirs) is the VDV of the whole record
    assert rel(ex.vdv_combined(res["vdv"]["parts"]), res["vdv"]["whole"]) < 1e-9
    for p, theirs in zip(parts, res["vdv"]["parts"]):
        assert rel(iso2631.vdv(p, 200.0), theirs) < 1e-12
    for sex in ("male", "female"):
        t = res[sex]
        dz = ex.dose(peaks)
        dzd = ex.daily_dose(dz, shock["daily_s"], shock["measured_s"])
        sd = ex.MZ[sex] * dzd
        r = ex.stress_ratio(sd, shock["start_age"], shock["years"], shock["days_per_year"], sex)
        mine = {"dz": dz, "dzd": dzd, "sd": sd, "r": r, "p": ex.injury_probability(r, sex)}
        mine["multi"] = ex.daily_dose_combined(shock["multi_dz"], shock["multi_td"], shock["multi_tm"])
        for k, v in mine.items():
            assert rel(v, t[k]) < 1e-9, (sex, k, v, t[k])


def _at_rest(x: np.ndarray, fs: float, pad_s: float = 20.0) -> np.ndarray:
    """A record that starts and ends at rest (Hann-tapered, zero padding): circular and linear
    filtering then see the same signal."""
    w = np.hanning(x.size)
    z = np.zeros(int(pad_s * fs))
    return np.concatenate([z, x * w, z])


def test_weighted_rms_and_vdv_chain_within_0_1_percent():
    fs = 500.0
    rng = np.random.default_rng(3)
    tasks, mine = {}, {}
    for name, w in (("Wk", "Wk"), ("Wd", "Wd")):
        a = _at_rest(rng.normal(0, 1.0, int(60 * fs)), fs)
        tasks[name] = {"kind": "weighted", "a": a.tolist(), "fs": fs, "weighting": w}
        aw = iso2631.weight(a, fs, w)
        mine[name] = {"rms": float(iso2631.rms(aw)), "vdv": iso2631.vdv(aw, fs)}
    res = peer(tasks)
    for name in tasks:
        for k in ("rms", "vdv"):
            # the brief's bar is 0.1 %; on a record at rest the two agree to ~1e-10 (the FFT length)
            assert rel(mine[name][k], res[name][k]) < 1e-7, (name, k, mine[name][k], res[name][k])


def _shock_record(fs: float) -> np.ndarray:
    """Five half-sine shocks of 40 m/s2 and 50 ms (smooth, well inside 80 Hz) with rest between."""
    t = np.arange(int(30 * fs)) / fs
    a = np.zeros_like(t)
    for k in range(5):
        t0 = 5.0 + 4.0 * k
        m = (t >= t0) & (t < t0 + 0.05)
        a[m] = 40.0 * np.sin(np.pi * (t[m] - t0) / 0.05)
    return a


def test_spinal_response_and_dose_chain():
    fs = 2000.0
    a = _shock_record(fs)
    f = np.geomspace(0.1, 200.0, 40)
    res = peer({"shock": {"kind": "spine", "a": a.tolist(), "fs": fs, "f": f.tolist()}})["shock"]
    # the transfer function itself (clause 5.2 Formula 1): the same coefficients
    h = np.array(res["h_re"]) + 1j * np.array(res["h_im"])
    assert np.max(np.abs(ex.spine_response_function(f) - h) / np.abs(h)) < 1e-12
    # the record taken as conditioned (phonometry's convention): the same chain (transfer
    # function, positive peaks, dose), linear vs circular filtering of a record at rest
    same = ex.shocks(a, fs, daily_s=a.size / fs, conditioning=False)
    assert same.applies and rel(same.dz, res["dz"]) < 1e-6
    # (the peak counts differ in round-off crossings of the rest between shocks; the peaks that
    # matter, above 1 m/s2, are the same)
    assert int(np.sum(ex.positive_peaks(ex.spinal_response(a, fs)) > 1.0)) == res["nbig"]
    # the command's chain adds the clause 5.1 conditioning, which phonometry leaves to its caller:
    # D_z differs by about 0.5 %, and the cause is the 0.01 Hz high pass (its tail after each
    # shock lowers the next peaks) and the mean removal, not the 80 Hz low pass or the rest.
    chain = ex.shocks(a, fs, daily_s=a.size / fs)
    assert chain.applies
    d = rel(chain.dz, res["dz"])
    assert 1e-3 < d < 1e-2, d

    def dose_of(x):
        return ex.dose(ex.positive_peaks(ex.spinal_response(x, fs)))

    lp = ex._fft_filter(a, fs, lambda f: ex._butterworth(2j * math.pi * f, 2 * math.pi * 80.0, 4, False))
    assert rel(dose_of(lp), res["dz"]) < 1e-3  # the low pass alone: within 0.1 %
    hp_and_mean = ex._fft_filter(a - a.mean(), fs,
                                 lambda f: ex._butterworth(2j * math.pi * f, 2 * math.pi * 0.01, 2, True))
    assert rel(dose_of(hp_and_mean), chain.dz) < 1e-3  # mean + high pass: the whole difference
