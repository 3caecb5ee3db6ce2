"""Transmissibility and apparent mass measured THROUGH the FMUs (the seatvib package), compared with
the analytic frequency response of reference.json's A, Bu, Bw (open loop) and of A - Bu K with the
gain K the controller FMU reports (closed loop, u = -Kp (q - T ub) - Kv q').

Why two comparisons per case. The plant steps its linear model exactly with the inputs held
over each communication step (zero-order hold). Its response to a sampled sine is therefore
exactly the response of the discrete-time system x_{i+1} = Ad x_i + Bd w_i (checked to 1e-8
against `discrete_frf`, built here from reference.json alone), and differs from the continuous
response by the hold:
* a plain hold of w(t_i) acts as a half-step input delay; at h = 1 ms this moves the relative
  seat-to-body displacement, so the vertical apparent-mass peak, by 2 %. The measurement
  therefore holds the seat motion at mid-step, w(t_i + h/2), over [t_i, t_i + h] while still
  reading the outputs with w(t_i) (cosim "midpoint hold"): second order in h, 0.05 % from the
  continuous response at h = 1 ms;
* closed loop, the controller's force is also held over each step (a sampled-data loop): with
  the high velocity gains the loop at h = 1 ms differs from A - Bu K by up to 3-6 % at 20 Hz, so
  the closed-loop comparison with the continuous response uses h = 0.25 ms (< 1 %).
The errors are max over frequency of | |T_fmu| - |T| | / max |T| per channel (a channel's
error relative to its own peak), written to build/test-results/plant_errors.json.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from support import CONTROLLER_ID, HEAD, REPO, Q
from seatvib import cosim
from seatvib.frequency import LOAD_CHANNELS, SEAT_DIRECTIONS, LinearModel

CHANNELS = Q + HEAD
FREQS = np.geomspace(0.3, 20.0, 36)

# docs/model.md section 5: apparent-mass peaks of the default set
SPEC_PEAKS = [("zs", 4.77, 81.3), ("xs", 0.89, 124.9), ("xs", 2.16, 24.0)]


@pytest.fixture(scope="module")
def ref(reference) -> LinearModel:
    return LinearModel.from_reference(reference.data)


def _max_rel(meas, ana):
    return float(np.max(np.abs(np.abs(meas) - np.abs(ana))) / np.max(np.abs(ana)))


def _max_rel_complex(meas, ana):
    return float(np.max(np.abs(meas - ana)) / np.max(np.abs(ana)))


def _within_one_percent_of_continuous(what: str, key: str, errs: dict, error_report):
    """Prints and reports the per-channel errors against the continuous response; all < 1 %."""
    print(f"{what}: " + ", ".join(f"{k} {v:.1e}" for k, v in errs.items()))
    error_report[key] = max(errs.values())
    assert max(errs.values()) < 0.01, errs


def test_python_model_matches_reference(ref, reference):
    """frequency.LinearModel.from_params (the SPEC formulas) reproduces reference.json."""
    mp = LinearModel.from_params(reference.p)
    for name in ("A", "Bu", "Bw"):
        a, b = getattr(mp, name), getattr(ref, name)
        assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b)), name
    np.testing.assert_allclose(mp.undamped_frequencies(), reference.data["undamped_natural_frequencies_Hz"], rtol=1e-9)


@pytest.mark.parametrize("direction", SEAT_DIRECTIONS)
def test_open_loop_transmissibility_through_the_plant(plant_dir, ref, direction, error_report):
    j = SEAT_DIRECTIONS.index(direction)
    m = cosim.measure_frf(plant_dir, j, FREQS, h=1e-3)
    cont = ref.channels(ref.frf(m.f, j), m.f, j)
    disc = ref.channels(ref.discrete_frf(m.f, j, 1e-3, hold="midpoint"), m.f, j)
    own_load = LOAD_CHANNELS[j]
    errs = {}
    for ch in CHANNELS + [own_load]:
        errs[ch] = _max_rel(m[ch], cont[ch])
        assert _max_rel_complex(m[ch], disc[ch]) < 1e-8, f"{ch}/{direction}: FMU differs from the exact ZOH response"
    _within_one_percent_of_continuous(f"open loop, {direction}: FMU vs continuous max rel error per channel",
                                      f"analysis.open_loop_frf.{direction}", errs, error_report)


@pytest.mark.parametrize("direction", SEAT_DIRECTIONS)
def test_closed_loop_transmissibility_through_plant_and_controller(plant_dir, controller_fmu, ref,
                                                                    direction, error_report):
    j = SEAT_DIRECTIONS.index(direction)
    h = 2.5e-4
    m = cosim.measure_frf(plant_dir, j, FREQS, h=h, controller_fmu=controller_fmu, period=5.0, settle_periods=1)
    K = m.gain
    assert K.shape == (3, 10) and np.all(np.isfinite(K))
    cont = ref.channels(ref.frf(m.f, j, K), m.f, j, K)
    disc = ref.channels(ref.discrete_frf(m.f, j, h, K, hold="midpoint"), m.f, j, K)
    errs = {}
    for ch in CHANNELS + [LOAD_CHANNELS[j], "Fx", "Fz", "My"]:
        if ch in ("Fx", "Fz", "My"):
            assert _max_rel_complex(m[ch], disc[ch]) < 1e-8, ch
            continue
        errs[ch] = _max_rel(m[ch], cont[ch])
        assert _max_rel_complex(m[ch], disc[ch]) < 1e-8, f"{ch}/{direction}: co-simulation differs from the sampled loop"
    _within_one_percent_of_continuous(f"closed loop (h = {h} s), {direction}: FMU vs continuous A - Bu K max rel error",
                                      f"analysis.closed_loop_frf.{direction}", errs, error_report)


def test_controller_reports_its_poles(controller_fmu, ref):
    with cosim.Slave(controller_fmu, "controller") as c:
        c.start()
        K = cosim.controller_gain(c)
        reported = cosim.controller_poles(c)
    achieved = ref.poles(K)
    for p in reported:
        assert np.min(np.abs(achieved - p)) <= 1e-6 * abs(p)
    assert ref.max_real_pole(K) < 0


@pytest.mark.parametrize("direction,f_spec,mass_spec", SPEC_PEAKS)
def test_apparent_mass_peaks_through_the_plant(plant_dir, ref, direction, f_spec, mass_spec, error_report):
    """docs/model.md section 5's peaks: the analytic peak frequency, then the FMU measured there and at
    +-1/period (it must be a local maximum of the FMU's response too). Apparent mass = the force
    the seat applies to the body (-seat_F, seat_F being the body's load on the seat) per seat
    acceleration, magnitudes."""
    j = SEAT_DIRECTIONS.index(direction)
    fun = lambda x: abs(ref.apparent_mass(x, j)[0])  # noqa: E731
    peaks = ref.local_peaks(fun, 0.3, 20.0)
    fp, vp = min(peaks, key=lambda p: abs(p[0] - f_spec))
    assert abs(fp - f_spec) < 0.01 and abs(vp - mass_spec) < 0.05
    m = cosim.measure_peak(plant_dir, j, fp, h=1e-3)
    am = np.abs(m[LOAD_CHANNELS[j]]) / (2 * math.pi * m.f) ** 2
    print(f"apparent mass {direction}: FMU {am[1]:.3f} kg at {m.f[1]:.4f} Hz (neighbours {am[0]:.3f}, "
          f"{am[2]:.3f}); analytic {vp:.3f} kg at {fp:.4f} Hz; SPEC {mass_spec} kg at {f_spec} Hz")
    error_report[f"analysis.apparent_mass_peak.{direction}.{f_spec}"] = float(am[1] / vp - 1)
    assert am[1] >= am[0] and am[1] >= am[2]
    assert abs(am[1] / vp - 1) < 1e-3
    assert abs(am[1] - mass_spec) < 0.06
    # sign convention: seat_F is the body's load on the seat; at low frequency the body moves
    # with the seat, so the seat pushes it with m_t a_s: -seat_F / a_s -> +m_t
    low = ref.apparent_mass(0.05, j)[0]
    if direction != "thetas":
        assert low.real == pytest.approx(ref.params["m1"] + ref.params["m2"] + ref.params["m3"], rel=2e-2)


def test_report_writes_a_self_contained_folder(tmp_path, plant_fmu, controller_fmu):
    from seatvib.report import build_report

    fmu_dir = plant_fmu.parent
    if not (fmu_dir / f"{CONTROLLER_ID}.fmu").is_file():
        pytest.skip("controller FMU not in the plant's folder")
    index = build_report(tmp_path / "report", fmu_dir, seconds=4.0, measure=False, resonance_md=None,
                         log=lambda *a: None)
    text = index.read_text()
    pngs = sorted(p.name for p in (tmp_path / "report").glob("*.png"))
    assert {"transmissibility_xs.png", "transmissibility_zs.png", "transmissibility_thetas.png",
            "apparent_mass.png", "road_time.png", "road_psd.png", "weightings.png"} <= set(pngs)
    for name in pngs:
        assert f'src="{name}"' in text or name == "peaks_table.png"
        assert (tmp_path / "report" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((tmp_path / "report" / "summary.json").read_text())
    rows = {r["signal"]: r for r in summary["comfort"]}
    assert rows["z1_ddot"]["aw_closed"] < rows["z1_ddot"]["aw_open"]


def test_cli_help_lists_the_commands():
    env_path = str(REPO / "python" / "src")
    out = subprocess.run([sys.executable, "-c", f"import sys; sys.path.insert(0, {env_path!r}); "
                          "from seatvib.cli import main; main(['--help'])"],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    for cmd in ("report", "sweep", "transmissibility", "comfort", "apparent-mass", "modes", "weighting"):
        assert cmd in out.stdout
    from seatvib.cli import parser

    for cmd in ("report", "sweep", "transmissibility", "comfort", "apparent-mass", "modes"):
        sub = parser().parse_args([cmd] + (["--random", "2"] if cmd == "sweep" else []))
        assert hasattr(sub, "fmu_dir")


# ISO 8608 octave bands of spatial frequency (cycles/m): centres 2^k / 64, k = 0 ... 7
ISO8608_OCTAVE_BANDS = [(c / math.sqrt(2), c * math.sqrt(2)) for c in (2.0**k / 64 for k in range(8))]


def iso8608_band_variance(gd_n0: float, n_lo: float, n_hi: float) -> float:
    """ISO 8608: Gd(n) = Gd(n0) (n / n0)^-2 with n0 = 0.1 cycles/m, integrated over [n_lo, n_hi]."""
    return gd_n0 * 0.1**2 * (1 / n_lo - 1 / n_hi)


def test_iso8608_road_of_the_quarter_car_fmu_has_the_class_psd():
    """The road the comfort analyses use (cosim.road_seat_motion: the QuarterCarSeat FMU's
    road_z_front): over a long run (2^18 steps of 0.125 m of road, 32.8 km at 20 m/s, after the
    10 m fade-in) the variance in every ISO 8608 octave band (Hann-windowed one-sided
    periodogram) is within 10 % of the integral of the class's PSD over the band (class C:
    Gd(n0) = 256e-6 m^3); the FMU reports the class's rms over 0.011-2.83 cycles/m; the class
    steps by 4 in Gd, 2 in rms (same seed, same profile)."""
    speed, h = 20.0, 6.25e-3  # 0.125 m per step: Nyquist 4 cycles/m > n_max = 2.83 cycles/m
    n, skip = 1 << 18, 160
    window = 0.5 * (1 - np.cos(2 * np.pi * np.arange(n) / n))
    n_spatial = np.fft.rfftfreq(n, d=speed * h)
    for seed in (0, 1):
        _, road, _ = cosim.road_seat_motion((n + skip) * h, h, speed=speed, road_class="C", seed=seed)
        z = road[skip:]
        assert len(z) == n
        power = 2 * np.abs(np.fft.rfft(z * window)) ** 2 / (n * np.sum(window**2))
        errors = {}
        for lo, hi in ISO8608_OCTAVE_BANDS:
            band = (n_spatial >= lo) & (n_spatial < hi)
            errors[f"{lo:.4f}-{hi:.4f}"] = float(power[band].sum() / iso8608_band_variance(256e-6, lo, hi) - 1)
        print(f"seed {seed}: octave-band variance vs ISO 8608 class C: "
              + ", ".join(f"{k} {100 * v:+.1f} %" for k, v in errors.items()))
        assert max(abs(e) for e in errors.values()) < 0.10, errors
    with cosim.Slave(cosim.vehicle_fmu("quarter"), "road") as veh:
        veh.start({"road_class": 3})
        rms = veh.get(["road_rms"])[0]
    assert rms == pytest.approx(math.sqrt(iso8608_band_variance(256e-6, 0.011, 2.83)), rel=1e-9)
    # the class steps by 4 in Gd, 2 in rms
    zc = cosim.road_seat_motion(20.0, 1e-3, road_class="C", seed=3)[1]
    zd = cosim.road_seat_motion(20.0, 1e-3, road_class="D", seed=3)[1]
    assert np.std(zd) / np.std(zc) == pytest.approx(2.0, rel=1e-12)
