"""seatvib.exposure and `seatvib exposure` on their own: closed forms, the ISO 2631-5:2018 worked
example, the "does not apply" case, bad CSV input (one line, no traceback) and the JSON output.
The comparison with phonometry is tests/python/test_exposure_peer.py."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from seatvib import cli, iso2631
from seatvib import exposure as ex


def test_time_to_action_and_limit_closed_form():
    for a in (0.2, 0.5, 0.77, 1.6):
        for v in (ex.A8_ACTION, ex.A8_LIMIT):
            t = ex.time_to_a8(v, a)
            assert t == pytest.approx(8 * 3600 * (v / a) ** 2, rel=1e-15)
            assert ex.a8(a, t) == pytest.approx(v, rel=1e-14)  # A(8) reaches the value exactly then
    for vdv, tm in ((3.0, 600.0), (12.0, 7200.0)):
        for v in (ex.VDV_ACTION, ex.VDV_LIMIT):
            t = ex.time_to_vdv(v, vdv, tm)
            assert t == pytest.approx(tm * (v / vdv) ** 4, rel=1e-15)
            assert ex.vdv_for_duration(vdv, tm, t) == pytest.approx(v, rel=1e-14)
    assert ex.time_to_a8(0.5, 0.0) == math.inf


def test_a8_of_several_exposures_and_the_dominant_axis():
    # 0.6 m/s2 for 4 h and 0.3 m/s2 for 2 h: A(8) = sqrt(0.6^2 4/8 + 0.3^2 2/8)
    assert ex.a8_combined([0.6, 0.3], [4 * 3600, 2 * 3600]) == pytest.approx(math.sqrt(0.18 + 0.0225), rel=1e-15)
    assert ex.dominant({"x": 0.4, "y": 0.1, "z": 0.5}) == ("x", pytest.approx(0.56))
    assert ex.dominant({"x": 0.3, "y": 0.1, "z": 0.5}) == ("z", 0.5)
    s = ex.summary([{"a_w_dominant": 0.6, "duration_s": 4 * 3600, "a8": ex.a8(0.6, 4 * 3600)},
                    {"a_w_dominant": 0.2, "duration_s": 2 * 3600, "a8": ex.a8(0.2, 2 * 3600)}])
    assert s["a8_zone"] == "below the action value"
    assert s["hgcz_a8"] == "below the caution zone"
    # the day's mix keeps its proportions: scaled by the time to action it reaches 0.5
    assert ex.a8(s["a_w_equivalent"], s["time_to_a8_action_s"]) == pytest.approx(0.5, rel=1e-14)


def test_worked_example_of_iso_2631_5():
    # docs/seat-test.md section 4: 5 peaks of 40 m/s2 a day: D_z 55.97 m/s2, S_d 1.62 MPa,
    # R 1.22, about 37 %. The example's age and years are not in our source: 13 years of 240
    # days from age 20 is one scenario that gives its R.
    dz = ex.dose([40.0] * 5)
    assert dz == pytest.approx(1.07 * 40 * 5 ** (1 / 6), rel=1e-15)
    assert round(dz, 2) == 55.97
    sd = ex.MZ["male"] * ex.daily_dose(dz, 1.0, 1.0)
    assert round(sd, 2) == 1.62
    r = ex.stress_ratio(sd, start_age=20, years=13, days_per_year=240)
    assert round(r, 2) == 1.22
    assert round(100 * ex.injury_probability(r)) == 37
    # Table C.2: the Weibull curve gives 10 / 50 / 90 % at its R values (to their 2-3 digits)
    for sex in ("male", "female"):
        for r_p, p in zip(ex.RISK_R[sex], (0.1, 0.5, 0.9)):
            assert ex.injury_probability(r_p, sex) == pytest.approx(p, abs=0.01)


def test_seat_to_spine_transfer_function():
    h = np.abs(ex.spine_response_function([0.0, 2.0, 5.0]))
    assert h[0] == 1.0
    assert h[1] == pytest.approx(1.06, abs=0.01)
    assert h[2] == pytest.approx(1.54, abs=0.01)


def test_conditioning_filters_are_butterworth():
    f = np.array([0.01, 80.0])
    s = 2j * math.pi * f
    assert abs(ex._butterworth(s[:1], 2 * math.pi * 0.01, 2, True)[0]) == pytest.approx(2 ** -0.5, rel=1e-12)
    assert abs(ex._butterworth(s[1:], 2 * math.pi * 80.0, 4, False)[0]) == pytest.approx(2 ** -0.5, rel=1e-12)


def _write(path, header, rows):
    path.write_text(header + "\n" + "\n".join(",".join(str(v) for v in r) for r in rows) + "\n")
    return path


def test_does_not_apply_below_one_g(tmp_path, capsys):
    fs = 200.0
    t = np.arange(int(30 * fs)) / fs
    z = 2.0 * np.sin(2 * math.pi * 4.0 * t)
    sh = ex.shocks(z, fs, daily_s=3600)
    assert not sh.applies and "ISO 2631-5 does not apply" in sh.note
    f = _write(tmp_path / "calm.csv", "t,z", zip(t, z))
    assert cli.main(["exposure", "--input", str(f), "--duration", "1h"]) == 0
    assert "ISO 2631-5 does not apply" in capsys.readouterr().out


def test_sine_a_w_and_json(tmp_path):
    # a sine of amplitude A at f on each axis: a_w = A |W(f)| / sqrt 2 (away from the start)
    fs, seconds = 500.0, 40.0
    t = np.arange(int(seconds * fs)) / fs
    amp = {"x": 0.5, "y": 0.3, "z": 0.8}
    freq = {"x": 1.6, "y": 3.15, "z": 5.0}
    cols = {a: amp[a] * np.sin(2 * math.pi * freq[a] * t) for a in "xyz"}
    f = _write(tmp_path / "three.csv", "time_s,ax,ay,az", zip(t, cols["x"], cols["y"], cols["z"]))
    out = tmp_path / "e.json"
    assert cli.main(["exposure", "--input", str(f), "--duration", "6h", "--exposure", "0.4:90min",
                     "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    rec = res["exposures"][0]
    for a in "xyz":
        w = iso2631.SEAT_WEIGHTINGS[a]
        want = amp[a] * iso2631.weighting_magnitude(w, freq[a]) / math.sqrt(2)
        assert rec["axes"][a]["a_w"] == pytest.approx(want, rel=5e-3)  # the filter's start transient
    dom_ax, dom = ex.dominant({a: rec["axes"][a]["a_w"] for a in "xyz"})
    assert rec["dominant_axis"] == dom_ax and rec["a8"] == pytest.approx(ex.a8(dom, 6 * 3600), rel=1e-14)
    tot = res["total"]
    assert tot["a8"] == pytest.approx(math.hypot(rec["a8"], ex.a8(0.4, 5400)), rel=1e-14)
    assert "vdv" not in tot  # the --exposure value carries no VDV
    assert "0.45-0.9" in tot["hgcz_set"] and "0.47-0.93" in tot["hgcz_other_set"]


@pytest.mark.parametrize("body, where", [
    ("t,z\n0,0.1\n0.01,abc\n", "line 3: z = 'abc' is not a number"),
    ("t,z\n0,0.1\n0.01,0.2,0.3\n", "line 3: 3 fields, the header has 2"),
    ("t,x,y\n0,1,2\n", "line 1: 3 columns"),
    ("t,z\n0,0.1\n0.01,nan\n", "line 3: z = 'nan' is not a finite number"),
    ("t,z\n0,0.1\n0,0.2\n", "line 3: time 0 s is not after the previous 0 s"),
    ("t,z\n" + "".join(f"{0.01 * i if i != 10 else 0.1005},0\n" for i in range(40)), "line 12: time step"),
    ("t,z\n0,1\n0.01,1\n", "2 samples; at least 16"),
])
def test_bad_csv_is_one_line(tmp_path, capsys, body, where):
    f = tmp_path / "bad.csv"
    f.write_text(body)
    assert cli.main(["exposure", "--input", str(f), "--duration", "2h"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"seatvib exposure: {f}") and where in err, err
    assert "\n" not in err and "Traceback" not in err


@pytest.mark.parametrize("argv, where", [
    (["--exposure", "0.5"], "expected A_W:DURATION"),
    (["--exposure", "0.5:4 days"], "expected a number with h, min or s"),
    (["--exposure", "0.5:0h"], "must be > 0"),
    ([], "nothing to evaluate"),
    (["--input", "missing.csv"], "missing.csv"),
])
def test_bad_options_are_one_line(capsys, argv, where):
    assert cli.main(["exposure", *argv]) == 1
    err = capsys.readouterr().err.strip()
    assert where in err and "\n" not in err, err


def test_durations_must_match_records(tmp_path, capsys):
    f = _write(tmp_path / "ok.csv", "t,z", [(i / 100, 0.1 * math.sin(i)) for i in range(100)])
    assert cli.main(["exposure", "--input", str(f)]) == 1
    assert "1 record(s) (--input, --simulate) but 0 --duration" in capsys.readouterr().err


def test_stress_model_exhausted_is_refused():
    with pytest.raises(ex.ExposureError, match="strength model"):
        ex.stress_ratio(1.0, start_age=60, years=70, days_per_year=200)
    for bad in ({"years": 0}, {"days_per_year": 0.0}, {"start_age": -1.0}):
        kw = dict({"start_age": 20.0, "years": 10, "days_per_year": 200.0}, **bad)
        with pytest.raises(ex.ExposureError, match="Annex C needs"):
            ex.stress_ratio(1.0, **kw)


def test_simulated_run_uses_the_comfort_seat_signal(tmp_path):
    """--simulate evaluates the quarter car's seat z, the signal `seatvib comfort` rates as seat_az."""
    from support import require_fmu

    from seatvib import cosim

    fmu = require_fmu("QuarterCarSeat")
    out = tmp_path / "sim.json"
    assert cli.main(["exposure", "--simulate", "--fmu-dir", str(fmu.parent), "--seconds", "6", "--skip", "2",
                     "--road-class", "D", "--duration", "2h", "--json", str(out)]) == 0
    rec = json.loads(out.read_text())["exposures"][0]
    _, _, seat_az = cosim.road_seat_motion(6.0, 1e-3, 20.0, "D", 0, fmus=fmu.parent)
    want = iso2631.evaluate(seat_az - seat_az.mean(), 1000.0, "Wk", skip_s=2.0)
    assert rec["axes"]["z"]["a_w"] == pytest.approx(want.rms, rel=1e-12)
    assert rec["measured_s"] == pytest.approx(4.0)
    assert rec["a8"] == pytest.approx(ex.a8(want.rms, 7200), rel=1e-12)


def test_the_days_shock_dose_over_two_records(tmp_path, capsys):
    """Two shock records: the day's D_zd is Formula 5 over both, and S_d, R, P follow from it."""
    fs = 1000.0
    t = np.arange(int(20 * fs)) / fs
    files, want = [], []
    for amp, hours in ((30.0, 2.0), (45.0, 1.0)):
        z = np.zeros_like(t)
        m = (t >= 5.0) & (t < 5.05)
        z[m] = amp * np.sin(np.pi * (t[m] - 5.0) / 0.05)
        files += ["--input", str(_write(tmp_path / f"s{amp:g}.csv", "t,z", zip(t, z))), "--duration", f"{hours:g}h"]
        want.append((ex.shocks(z, fs, hours * 3600).dz, hours * 3600, t.size / fs))
    out = tmp_path / "day.json"
    assert cli.main(["exposure", *files, "--json", str(out)]) == 0
    assert "the day over 2 record(s)" in capsys.readouterr().out
    day = json.loads(out.read_text())["total"]["shocks"]
    dzd = ex.daily_dose_combined(*zip(*want))
    assert day["dzd"] == pytest.approx(dzd, rel=1e-12)
    assert dzd == pytest.approx(sum(d**6 * td / tm for d, td, tm in want) ** (1 / 6), rel=1e-14)
    assert day["r"] == pytest.approx(ex.stress_ratio(0.029 * dzd, 20, 40, 240), rel=1e-12)
