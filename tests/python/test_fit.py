"""`seatvib fit`, the .ssv presets and the calibrated occupant (issue 13).

References independent of the code under test: the ISO 5982:2001 Annex C mean transmissibility
and the Fairley & Griffin single-DOF + non-moving-mass apparent mass are written here from the
formulas of the issue; the preset's targets are measured through the plant FMU (fmpy, the
preset's values as start values); the controller bars B1 and B8 reuse reference_lti (numpy on
the calibrated model's A, Bu, Bw from seatvib.frequency, which test_analysis checks against
reference.json).
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from lxml import etree

from seatvib import lti as rl
from support import REPO
from seatvib import cosim
from seatvib import fit as F
from seatvib.frequency import LinearModel
from seatvib.interface import HEAD_POINT_PARAMETERS, PARAMETERS
from seatvib.ssv import SSV_NS, SsvError, plant_params, read_ssv, validate_ssv, write_ssv

pytestmark = pytest.mark.timeout(300)

PRESET = REPO / "python" / "src" / "seatvib" / "data" / "presets" / "iso5982-mean.ssv"
DEFAULT_PRESET = PRESET.with_name("spec-default.ssv")
F_BAND = np.geomspace(0.5, 20.0, 200)


# ---- the references, from the formulas ----------------------------------------------------


def iso_h(f):
    """ISO 5982:2001 Table C.1 column H: H = 275 P/Q, s = j f."""
    s = 1j * np.asarray(f, dtype=float)
    p = (s**2 + 13.16 * s + 149.65) * (s**2 + 4.24 * s + 38.0) * (s**2 + 3.62 * s + 9.83)
    q = (s**2 + 28.21 * s + 324) * (s**2 + 10.69 * s + 121) * (s**2 + 3.67 * s + 30.25) * (
        s**2 + 3.78 * s + 12.96)
    return 275 * p / q


def fg_normalised(f, alpha):
    """Single DOF (5 Hz, zeta 0.475) plus a non-moving mass fraction alpha, / |value at 0.5 Hz|."""
    def m(x):
        r = np.asarray(x, dtype=float) / 5.0
        return alpha + (1 - alpha) * (1 + 2j * 0.475 * r) / (1 - r * r + 2j * 0.475 * r)
    return m(f) / abs(m(0.5))


def test_iso_reference_check_values():
    h = np.abs(iso_h([4.0, 5.0]))
    print(f"|H(4)| = {h[0]:.4f} (standard 1.45), |H(5)| = {h[1]:.4f} (1.47)")
    # the standard prints two digits; the rational function gives 1.472 and 1.465
    assert h[0] == pytest.approx(1.45, abs=0.025)
    assert h[1] == pytest.approx(1.47, abs=0.01)
    assert np.allclose(F.iso5982_mean(F_BAND), iso_h(F_BAND), rtol=1e-14)


def test_fairley_griffin_band():
    f = np.geomspace(2, 8, 4001)
    peaks = [(f[np.argmax(np.abs(fg_normalised(f, a)))], np.abs(fg_normalised(f, a)).max())
             for a in F.FG_FRACTIONS]
    print("band ends (f, peak):", peaks)
    for fp, vp in peaks:
        assert 1.30 <= vp <= 1.51 and 4.0 <= fp <= 4.4
    t = F.apparent_mass_band_target()
    for a in np.linspace(*F.FG_FRACTIONS, 4):
        g = fg_normalised(t.f, a)
        # inside the band (sampled at 57 fractions: between samples within 1e-3)
        assert np.all(np.abs(g) >= t.mod_lo * (1 - 1e-3)) and np.all(np.abs(g) <= t.mod_hi * (1 + 1e-3))
        assert np.abs(t.residuals(g)).max() < 1e-3
    assert np.abs(t.residuals(1.2 * fg_normalised(t.f, 0.0))).max() > 0.01


# ---- synthetic recovery ------------------------------------------------------------------------------

SYNTH = ["kz", "cz", "kv", "cv", "kh", "ch"]


def _true_params(seed):
    rng = np.random.default_rng(seed)
    p = F.default_params()
    for k in SYNTH:
        p[k] *= rng.uniform(0.8, 1.2)
    return p


def _synthetic(tmp_path, p, noise: bool, seed=1):
    rng = np.random.default_rng(seed)
    model = LinearModel.from_params(p)
    f = np.geomspace(0.5, 20, 50)
    paths = {}
    for q in ("apparent_mass_z", "transmissibility_head_z", "apparent_mass_x"):
        g = F.response(model, q, f)
        if noise:
            g = g * (1 + 0.02 * rng.standard_normal(len(f))) * np.exp(1j * np.radians(2 * rng.standard_normal(len(f))))
        paths[q] = F.write_measurement(tmp_path / f"{q}.csv", f, g)
    return [F.csv_target(q, path) for q, path in paths.items()]


def test_fit_noisy_synthetic_recovers_the_response(tmp_path):
    truth = _true_params(7)
    res = F.fit(_synthetic(tmp_path, truth, noise=True), SYNTH)
    true_m, fit_m = LinearModel.from_params(truth), LinearModel.from_params(res.params)
    worst = {}
    for q in ("apparent_mass_z", "transmissibility_head_z", "apparent_mass_x"):
        a, b = F.response(true_m, q, F_BAND), F.response(fit_m, q, F_BAND)
        worst[q] = float(np.max(np.abs(b - a) / np.abs(a)))
    rel = {k: res.params[k] / truth[k] - 1 for k in SYNTH}
    print("max relative response error:", worst, "\nparameter errors:", rel, "\nstderr:", dict(zip(SYNTH, res.stderr)))
    assert max(worst.values()) <= 0.03
    # the standard errors are of the right size: each error within 4 of them
    for k, se in zip(SYNTH, res.stderr):
        assert abs(res.params[k] - truth[k]) <= 4 * se, k


def test_fit_noiseless_recovers_the_parameters(tmp_path):
    truth = _true_params(11)
    res = F.fit(_synthetic(tmp_path, truth, noise=False), SYNTH)
    rel = {k: abs(res.params[k] / truth[k] - 1) for k in SYNTH}
    print("relative parameter errors:", rel)
    assert max(rel.values()) <= 1e-4


def test_fit_rejects_invalid_candidates_and_refuses_an_invalid_start():
    p = F.default_params()
    p["kh"] = 0.9 * F.default_params()["m2"] * 9.81 * p["hz"]  # the head tips over
    assert "kh" in F.check_params(p)
    with pytest.raises(ValueError, match="start parameter set is invalid"):
        F.fit([F.iso5982_target()], ["kz"], start=p)
    # bounds reaching into the unstable region: the fit counts rejections, returns a valid set
    res = F.fit([F.iso5982_target()], ["kh"], bounds={"kh": (1.0, 60.0)})
    assert F.check_params(res.params) is None


def test_python_rules_agree_with_the_plant_fmu(plant_fmu):
    base = F.default_params()
    cases = [dict(base), {**base, "kz": -1.0}, {**base, "m3": 1e-4}, {**base, "ex": 0.5},
             {**base, "kh": 5.0}, {**base, "ktheta": 10.0}, {**base, "cv": 0.0},
             {**base, "head_point_x": 0.1}, {**base, "g": -1.0}]
    with F.FmuValidator(plant_fmu) as fmu_check:
        for p in cases:
            a, b = F.check_params(p), fmu_check(p)
            print(a, "|", b)
            assert (a is None) == (b is None), p


# ---- bad measurement files -------------------------------------------------------------------------

BAD = {
    "missing column": ("frequency_hz,modulus\n1,2\n2,3\n", "line 1", "phase_deg"),
    "non-monotone": ("frequency_hz,modulus,phase_deg\n1,2,0\n3,2,0\n2,2,0\n", "line 4", "increase"),
    "negative": ("frequency_hz,modulus,phase_deg\n-1,2,0\n2,2,0\n", "line 2", "> 0"),
    "NaN": ("frequency_hz,modulus,phase_deg\n1,2,0\n2,nan,0\n", "line 3", "finite"),
    "text": ("frequency_hz,modulus,phase_deg\n1,2,0\n2,abc,0\n", "line 3", "not a number"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_csv_is_refused_with_the_line(tmp_path, case):
    text, line, why = BAD[case]
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(F.CsvError) as e:
        F.csv_target("apparent_mass_z", path)
    print(e.value)
    assert line in str(e.value) and why in str(e.value) and "bad.csv" in str(e.value)
    cli = subprocess.run([sys.executable, "-m", "seatvib.cli", "fit", "--fit", "kz", "--target",
                          f"apparent_mass_z={path}", "--out", str(tmp_path / "o")],
                         capture_output=True, text=True)
    assert cli.returncode != 0 and line in cli.stderr, cli.stderr


# ---- the .ssv files ----------------------------------------------------------------------------------


def test_presets_are_valid_ssp_parameter_sets():
    for path in (PRESET, DEFAULT_PRESET):
        validate_ssv(path)
        root = etree.parse(str(path)).getroot()
        assert root.tag == f"{{{SSV_NS}}}ParameterSet" and root.get("version") == "1.0"
        values = plant_params(path)
        assert sorted(values) == sorted(PARAMETERS + HEAD_POINT_PARAMETERS)
    assert read_ssv(DEFAULT_PRESET) == F.default_params()


def test_ssv_refuses_bad_files(tmp_path):
    p = write_ssv(tmp_path / "x.ssv", {"kz": 1.0}, "x")
    text = p.read_text()
    for bad in (text.replace('unit="N/m"', 'unit="N/mm"'), text.replace('version="1.0"', ""),
                text.replace(SSV_NS, "urn:other"), text.replace('value="1.0"', 'value="NaN"')):
        q = tmp_path / "bad.ssv"
        q.write_text(bad)
        with pytest.raises(SsvError):
            validate_ssv(q)
    with pytest.raises(SsvError, match="no parameters"):
        plant_params(write_ssv(tmp_path / "y.ssv", {"kzz": 1.0}, "y", units={}))


def test_preset_works_with_fmpy_simulate_fmu(plant_fmu):
    from fmpy import simulate_fmu

    t = np.arange(0, 2, 1e-3)
    seat = np.array(list(zip(t, 0.005 * np.sin(2 * np.pi * 4 * t), 0.005 * 2 * np.pi * 4 * np.cos(2 * np.pi * 4 * t))),
                    dtype=[("time", float), ("seat_z", float), ("seat_vz", float)])
    runs = [simulate_fmu(str(plant_fmu), input=seat, output=["z1", "head_az"], stop_time=2, step_size=1e-3,
                         start_values=sv) for sv in ({}, read_ssv(PRESET))]
    assert np.all(np.isfinite(runs[1]["head_az"]))
    assert np.abs(runs[1]["head_az"] - runs[0]["head_az"]).max() > 0.01


def test_ssp_with_params_binds_the_preset(tmp_path, plant_fmu):
    from seatvib.ssp import main, read_parameters

    main(["--vehicle", "quarter", "--out", str(tmp_path / "q.ssp"), "--params", str(PRESET)])
    got = read_parameters(tmp_path / "q.ssp")
    want = read_ssv(PRESET)
    assert got["plant"] == want
    assert {k: got["controller"][k] for k in PARAMETERS} == {k: want[k] for k in PARAMETERS}
    assert "head_point_x" not in got["controller"]


def test_cli_fit_writes_ssv_plot_and_table(tmp_path):
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "seatvib.cli", "fit", "--fit", "kz,cz", "--target", "iso5982",
                        "--out", str(out)], capture_output=True, text=True, timeout=120)
    print(r.stdout)
    assert r.returncode == 0, r.stderr
    assert "stderr" in r.stdout and "iso5982" in r.stdout
    values = plant_params(out.with_suffix(".ssv"))
    assert values["kz"] != F.default_params()["kz"]
    assert out.with_suffix(".png").stat().st_size > 10_000


# ---- the calibrated preset meets the targets ------------------------------------------------------


def test_preset_targets_analytic():
    p = read_ssv(PRESET)
    iso = F.iso_summary(p)
    am = F.apparent_mass_summary(p)
    print(iso, am)
    assert iso["rms"] <= 0.05
    assert abs(iso["H4"] - 1.45) <= 0.05 and abs(iso["H5"] - 1.47) <= 0.05
    assert 1.3 <= am["am_z_peak"] <= 1.55 and 4.0 <= am["am_z_peak_f_Hz"] <= 5.5
    assert len(am["am_x_peaks_below_3Hz"]) >= 2
    # and the default is as the issue describes it
    d = F.iso_summary(F.default_params())
    assert d["rms"] == pytest.approx(0.089, abs=5e-4)


def test_preset_targets_through_the_fmu(plant_fmu):
    """|H| and the apparent mass measured by simulation in the plant FMU with the preset's start
    values (multisine seat motion, h = 1 ms), against the references written above."""
    p = read_ssv(PRESET)
    freqs = np.geomspace(0.5, 20, 30)
    m = cosim.measure_frf(plant_fmu, 1, freqs, 1e-3, plant_params=p)
    w2 = (2 * math.pi * m.f) ** 2
    h = np.abs(m["head_az"]) / w2
    rms = float(np.sqrt(np.mean((h - np.abs(iso_h(m.f))) ** 2)))
    am = np.abs(m["seat_Fz"]) / w2
    pk = m4 = None
    m45 = cosim.measure_frf(plant_fmu, 1, [0.5, 4.0, 5.0], 1e-3, plant_params=p)
    h45 = np.abs(m45["head_az"][1:]) / (2 * math.pi * m45.f[1:]) ** 2
    fam = np.arange(30, 56) / 10.0  # 3.0-5.5 Hz in 0.1 Hz lines
    mam = cosim.measure_frf(plant_fmu, 1, np.concatenate([[0.5], fam]), 1e-3, plant_params=p)
    norm = np.abs(mam["seat_Fz"]) / (2 * math.pi * mam.f) ** 2
    norm = norm[1:] / norm[0]
    pk, m4 = norm.max(), mam.f[1:][np.argmax(norm)]
    print(f"through the FMU: rms |H - ISO| over {len(m.f)} log-spaced lines {rms:.4f}; |H(4)| {h45[0]:.4f}, "
          f"|H(5)| {h45[1]:.4f}; normalised AM peak {pk:.4f} at {m4:.1f} Hz; AM(0.5 Hz) {am[0]:.2f} kg")
    assert rms <= 0.05
    assert abs(h45[0] - 1.45) <= 0.05 and abs(h45[1] - 1.47) <= 0.05
    assert 1.3 <= pk <= 1.55 and 4.0 <= m4 <= 5.5
    # and the FMU's head output point is the preset's: the analytic response at the head point
    an = np.abs(F.response(LinearModel.from_params(p), "transmissibility_head_z", m.f))
    assert np.max(np.abs(h - an) / an) < 0.01


def _local_peaks(f, v):
    return [(f[i], v[i]) for i in range(1, len(v) - 1) if v[i] > v[i - 1] and v[i] >= v[i + 1]]


def test_preset_fore_aft_apparent_mass_two_peaks_through_the_fmu(plant_fmu):
    """The fore-aft apparent mass |seat_Fx / seat_ax| measured in the plant FMU (fore-aft
    multisine, 0.05 Hz lines 0.3-3 Hz) has two local peaks below 3 Hz, as the SPEC default has."""
    p = read_ssv(PRESET)
    freqs = np.arange(6, 61) / 20.0
    m = cosim.measure_frf(plant_fmu, 0, freqs, 1e-3, plant_params=p, period=20.0)
    am = np.abs(m["seat_Fx"]) / (2 * math.pi * m.f) ** 2
    peaks = _local_peaks(m.f, am)
    print("fore-aft apparent-mass peaks below 3 Hz through the FMU:", [(round(f, 2), round(v, 1)) for f, v in peaks])
    an = np.abs(F.response(LinearModel.from_params(p), "apparent_mass_x", m.f))
    assert np.max(np.abs(am - an) / an) < 0.01
    assert len(peaks) >= 2 and all(f < 3.0 for f, _ in peaks)
    # the second is a real peak: at least 1 % above the dip before it
    (f1, v1), (f2, v2) = peaks[:2]
    dip = am[(m.f > f1) & (m.f < f2)].min()
    assert v2 >= 1.01 * dip


def test_default_head_outputs_unchanged_through_the_fmu(plant_fmu):
    """head_point_x = head_point_z = 0 (the start values) gives exactly the head-centre output."""
    from fmpy import simulate_fmu

    t = np.arange(0, 1, 1e-3)
    seat = np.array(list(zip(t, 0.005 * np.sin(2 * np.pi * 5 * t), 0.005 * 2 * np.pi * 5 * np.cos(2 * np.pi * 5 * t))),
                    dtype=[("time", float), ("seat_z", float), ("seat_vz", float)])
    kw = dict(input=seat, output=["head_az", "head_ax", "z1_ddot", "theta1_ddot", "theta2_ddot", "x1_ddot"],
              stop_time=1, step_size=1e-3)
    r0 = simulate_fmu(str(plant_fmu), **kw)
    d = F.default_params()
    az = r0["z1_ddot"] - d["nx"] * r0["theta1_ddot"] - d["hx"] * r0["theta2_ddot"]
    assert np.array_equal(r0["head_az"], az)
    r1 = simulate_fmu(str(plant_fmu), start_values={"head_point_x": 0.08}, **kw)
    assert np.allclose(r1["head_az"], az - 0.08 * r0["theta2_ddot"], rtol=0, atol=1e-12)
    assert np.array_equal(r1["head_ax"], r0["head_ax"])


# ---- the controller designed on the calibrated occupant ----------------------------------------


def _calibrated_design(controller_fmu):
    """(lti, K): the calibrated occupant's model and the gain the controller FMU designs on it."""
    p = read_ssv(PRESET)
    model = LinearModel.from_params(p)
    lti = rl.Lti(model.A, model.Bu, model.Bw, model.M, model.K, model.C, model.params, {})
    with cosim.Slave(controller_fmu, "controller") as c:
        c.start({k: p[k] for k in PARAMETERS})
        K = cosim.controller_gain(c)
    return lti, K


def test_controller_bar_b8_on_the_calibrated_occupant(controller_fmu):
    lti, K = _calibrated_design(controller_fmu)
    G0 = lti.static_gain(K)
    err = np.abs(G0[:, :2] - rl.T[:, :2]).max()
    print(f"B8: max |G(0)[:, xs zs] - T| = {err:.2e}")
    assert err < 1e-9


def test_controller_bar_b1_on_the_calibrated_occupant(controller_fmu):
    """docs/controller.md bar B1 with the gain the controller FMU designs on the preset: every one of
    the 21 transmissibility peaks >= 2 dB lower closed loop than open loop."""
    lti, K = _calibrated_design(controller_fmu)
    change, ol, cl = rl.peak_changes_db(lti, K, rl.band(2001))
    print("B1 on the calibrated occupant, peak change closed vs open loop [dB], 0.2-20 Hz:")
    print(f"{'':>8}  " + "  ".join(f"{s:>7}" for s in rl.SEAT))
    for i, out in enumerate(rl.OUTPUTS7):
        print(f"{out:>8}: " + "  ".join(f"{change[i, j]:+7.2f}" for j in range(3)))
    print(f"worst B1 channel {change.max():+.2f} dB")
    assert change.max() <= -2.0


def test_python_design_rule_equals_the_controller_fmu_on_the_calibrated_occupant(controller_fmu):
    """seatvib.design (used by the fit's b1 target) designs the gain the controller FMU reports."""
    from seatvib import design

    lti, K = _calibrated_design(controller_fmu)
    K_py = design.rule_gain(LinearModel.from_params(read_ssv(PRESET)))
    err = np.linalg.norm(K_py - K) / np.linalg.norm(K)
    print(f"|K_design - K_fmu| / |K_fmu| = {err:.2e}")
    assert err < 1e-8
    ch = design.b1_changes(LinearModel.from_params(read_ssv(PRESET)), f=rl.band(2001))
    ref, _, _ = rl.peak_changes_db(lti, K, rl.band(2001))
    assert np.abs(ch - ref).max() < 1e-9


def test_preset_geometry_is_plausible():
    """The calibrated occupant stays near the SPEC adult: stiffnesses and dampers within 30 %,
    body geometry within 4 cm, the head measurement point within 10 cm of the head centre G2."""
    p, d = read_ssv(PRESET), F.default_params()
    for k in ("kx", "kz", "ktheta", "kh", "kv", "cx", "cz", "ctheta", "ch", "cv"):
        assert abs(p[k] / d[k] - 1) <= 0.30 + 1e-9, k
    for k in ("m1", "m2", "m3", "J1", "J2", "ex", "ez", "g"):
        assert p[k] == d[k], k
    for k in ("d1x", "d1z", "nx", "nz", "hx", "hz", "vx", "vz"):
        assert abs(p[k] - d[k]) <= 0.04 + 1e-9, k
    assert math.hypot(p["head_point_x"], p["head_point_z"]) <= 0.10


def test_fit_two_peaks_target():
    t = F.parse_target("two-peaks@5")
    assert isinstance(t, F.TwoPeaksTarget) and t.weight == 5
    good = LinearModel.from_params(read_ssv(PRESET))
    assert t.evaluate(good)[0] == 0.0 and t.misfit(good)["prominence"] >= 0.01
    # the SPEC default's second fore-aft peak is a shallow one (prominence below the 1 % margin)
    pr, f2 = t.prominence(LinearModel.from_params(F.default_params()))
    assert 0 < pr < 0.01 and 2.0 < f2 < 2.3


# the first calibration (commit 4658d63): every response target met, B1 failed on 6 channels
FIRST_CALIBRATION = {"kz": 79141.245, "cz": 1887.98, "kv": 14216.95, "cv": 145.407, "kh": 45.6434,
                     "ch": 1.42605, "nx": -0.0546737, "hx": -0.0930495, "head_point_x": 0.113172}


def test_b1_target_is_zero_when_met_and_penalises_a_failing_occupant():
    t = F.ControllerBarTarget()
    good = LinearModel.from_params(F.default_params())
    assert np.all(t.evaluate(good) == 0.0) and t.misfit(good)["rms_modulus"] == 0.0
    bad = LinearModel.from_params({**F.default_params(), **FIRST_CALIBRATION})
    m = t.misfit(bad)
    print(m)
    assert m["worst_change_dB"] == pytest.approx(17.9, abs=0.2)
    assert np.count_nonzero(t.evaluate(bad)) >= 6
    assert isinstance(F.parse_target("b1@3"), F.ControllerBarTarget)
