"""ISO 2631-1 frequency weightings and metrics of seatvib.iso2631 (no FMU needed).

The weighting factors below are ISO 2631-1:1997 Table 3 (principal weightings Wk, Wd, Wf) and
Table 4 (additional weighting We), factors x 1000 at the nominal one-third-octave band
frequencies, as reproduced in public transcriptions of the tables (three independent ones agree
on every value used here). The standard computes them from the analogue filters of its Annex A
at the *nominal* frequencies (at the exact centres 10^(n/10) Hz Wk differs by up to 1.4 % at
80 Hz), so the comparison is at the nominal frequencies.

Wd at 10 Hz is printed as 212 in Table 3; the normative filter gives 201.7, and so does We at
5 Hz (202 in Table 4), which is the same transition curve one octave lower (We: f3 = f4 = 1 Hz,
Wd: 2 Hz) with the band limits far away. The test checks both facts instead of the misprint.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import support  # noqa: F401 - puts the seatvib package on sys.path if it is not installed
from seatvib import iso2631 as iso

NOMINAL = [0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0,
           20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0]
# ISO 2631-1:1997 Table 3, Wk (z-axis, seat surface), x 1000, 0.5-80 Hz
TABLE_WK = [418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054, 1036, 988, 902, 768, 636,
            513, 405, 314, 246, 186, 132]
# ISO 2631-1:1997 Table 3, Wd (x and y axes), x 1000, 0.5-80 Hz (10 Hz: printed 212, see above)
TABLE_WD = [853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512, 409, 323, 253, 212, 161, 125, 100,
            80.0, 63.2, 49.4, 38.8, 29.5, 21.1]
# ISO 2631-1:1997 Table 4, We (rotational, seat surface), x 1000, 0.5-80 Hz
TABLE_WE = [862, 939, 941, 880, 772, 632, 512, 409, 323, 253, 202, 160, 125, 100, 80.1, 62.5, 50.0,
            39.9, 31.6, 24.7, 19.4, 14.8, 10.5]
# ISO 2631-1:1997 Table 3, Wf (motion sickness), x 1000, 0.02-4 Hz
NOMINAL_WF = [0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4,
              0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0]
TABLE_WF = [24.2, 37.7, 59.7, 97.1, 157, 267, 461, 695, 895, 1006, 992, 854, 619, 384, 224, 116,
            53.0, 23.5, 9.98, 3.77, 1.55, 0.64, 0.25, 0.097]
WD_MISPRINT_HZ = 10.0


def _errors(name, freqs, table):
    got = iso.weighting_magnitude(name, freqs)
    return np.abs(got / (np.array(table) / 1000.0) - 1.0)


def test_wk_matches_table_3_within_1_percent():
    err = _errors("Wk", NOMINAL, TABLE_WK)
    print(f"Wk max deviation from Table 3 over 0.5-80 Hz: {100 * err.max():.3f} %")
    assert err.max() < 0.01, dict(zip(NOMINAL, np.round(100 * err, 3)))


def test_wd_matches_table_3_within_1_percent_except_the_misprint():
    err = _errors("Wd", NOMINAL, TABLE_WD)
    i10 = NOMINAL.index(WD_MISPRINT_HZ)
    ok = np.delete(err, i10)
    print(f"Wd max deviation from Table 3 (without 10 Hz): {100 * ok.max():.3f} %")
    assert ok.max() < 0.01, dict(zip(NOMINAL, np.round(100 * err, 3)))
    wd10 = float(iso.weighting_magnitude("Wd", WD_MISPRINT_HZ))
    we5 = float(iso.weighting_magnitude("We", 5.0))
    assert abs(wd10 - 0.2017) < 5e-4 and abs(wd10 - we5) / we5 < 2e-3
    assert abs(we5 - 0.202) / 0.202 < 0.01  # Table 4's value for the same curve
    assert abs(wd10 - 0.212) / 0.212 > 0.04  # the printed 212 is not what the filter gives


def test_we_matches_table_4_within_1_percent():
    err = _errors("We", NOMINAL, TABLE_WE)
    print(f"We max deviation from Table 4 over 0.5-80 Hz: {100 * err.max():.3f} %")
    assert err.max() < 0.01


def test_wf_matches_table_3_within_1_percent():
    err = _errors("Wf", NOMINAL_WF, TABLE_WF)
    print(f"Wf max deviation from Table 3 over 0.02-4 Hz: {100 * err.max():.3f} %")
    assert err.max() < 0.01


def test_factored_and_polynomial_forms_agree():
    f = np.geomspace(0.05, 200, 50)
    for name in ("Wk", "Wd", "We", "Wf", "Wc", "Wj"):
        num, den = iso.weighting_tf(name)
        s = 2j * math.pi * f
        poly = np.polyval(num, s) / np.polyval(den, s)
        np.testing.assert_allclose(iso.weighting_response(name, f), poly, rtol=1e-9)


def test_weighting_structure():
    # Wk: upward step 0.5 -> 1 (w5^2/w6^2 = (2.37/3.35)^2 below f5); band limits -> 0 at both ends
    p = iso.WEIGHTINGS["Wk"]
    assert (p.f5 / p.f6) ** 2 == pytest.approx(0.5005, abs=1e-4)
    assert iso.weighting_magnitude("Wk", 1e-3) < 1e-4 and iso.weighting_magnitude("Wk", 1e4) < 1e-4
    # Wd ~ 1 in the acceleration region
    assert iso.weighting_magnitude("Wd", 1.0) == pytest.approx(1.011, abs=2e-3)


# ---- metrics on analytic signals -----------------------------------------------------------------

FS = 1000.0


def _sine(A, f, T, fs=FS, phase=0.0):
    t = np.arange(int(round(T * fs))) / fs
    return t, A * np.sin(2 * math.pi * f * t + phase)


def test_rms_vdv_crest_of_a_sine():
    A, f, T = 1.7, 2.0, 8.0  # a whole number of periods, 500 samples per period
    _, a = _sine(A, f, T)
    assert iso.rms(a) == pytest.approx(A / math.sqrt(2), rel=1e-12)
    # VDV = (int (A sin)^4 dt)^(1/4) = (3/8 A^4 T)^(1/4)  (mean of sin^4 is 3/8)
    assert iso.vdv(a, FS) == pytest.approx((3.0 / 8.0 * A**4 * T) ** 0.25, rel=1e-12)
    # crest factor: the samples hit the peaks exactly (f divides fs / 4)
    assert iso.crest_factor(a) == pytest.approx(math.sqrt(2), rel=1e-12)


def test_running_rms_and_mtvv_of_a_sine():
    A, f = 0.8, 3.0  # 1 s holds 3 whole periods: every 1 s window has rms A / sqrt(2)
    _, a = _sine(A, f, 6.0, phase=0.3)
    r = iso.running_rms(a, FS, 1.0)
    assert len(r) == len(a) - 1000 + 1
    np.testing.assert_allclose(r, A / math.sqrt(2), rtol=1e-9)
    assert iso.mtvv(a, FS) == pytest.approx(A / math.sqrt(2), rel=1e-9)
    # a 1 s burst of twice the amplitude inside a long record: MTVV sees it, the rms much less
    b = a.copy()
    b[2000:3000] *= 2
    assert iso.mtvv(b, FS) == pytest.approx(2 * A / math.sqrt(2), rel=1e-9)
    assert iso.rms(b) < 1.3 * A / math.sqrt(2)


@pytest.mark.parametrize("name", ["Wk", "Wd", "We"])
@pytest.mark.parametrize("f", [0.5, 1.0, 4.0, 8.0, 16.0])
def test_weighted_rms_of_a_sine(name, f):
    """After the filter's transient, a_w of A sin(2 pi f t) is |W(f)| A / sqrt(2): exactly with
    the FFT method, within the triangle-hold interpolation error sinc^2(f/fs) - 1 with the
    time-domain method."""
    A, T, skip = 2.0, 40.0, 20.0
    _, a = _sine(A, f, T)
    want = float(iso.weighting_magnitude(name, f)) * A / math.sqrt(2)
    got_fft = iso.weighted_rms(a, FS, name, method="fft", skip_s=skip)
    assert got_fft == pytest.approx(want, rel=1e-6)
    got_foh = iso.weighted_rms(a, FS, name, method="foh", skip_s=skip)
    x = math.pi * f / FS
    expected_foh = (math.sin(x) / x) ** 2  # linear interpolation of a sampled sine
    assert got_foh / want == pytest.approx(expected_foh, abs=2e-5)


def test_bilinear_is_exact_at_the_prewarp_frequency():
    A, f = 1.0, 8.0
    _, a = _sine(A, f, 40.0)
    want = float(iso.weighting_magnitude("Wk", f)) * A / math.sqrt(2)
    got = float(iso.rms(iso.weight(a, FS, "Wk", method="bilinear", prewarp_hz=f)[20000:]))
    assert got == pytest.approx(want, rel=1e-6)


def test_weighting_methods_agree_on_a_broadband_record():
    rng = np.random.default_rng(3)
    a = rng.standard_normal(40000)
    # band limit the record well below Nyquist so that the interpolation error of foh is small
    import scipy.signal

    a = scipy.signal.sosfiltfilt(scipy.signal.butter(8, 20.0, fs=FS, output="sos"), a)
    y_fft = iso.weight(a, FS, "Wk", method="fft")
    y_foh = iso.weight(a, FS, "Wk", method="foh")
    assert iso.rms(y_foh - y_fft) / iso.rms(y_fft) < 5e-3


def test_vibration_total_value_with_the_seat_factors():
    aw = {"x": 0.3, "y": 0.2, "z": 0.5}
    # health, seated (clause 7.2.3): kx = ky = 1.4, kz = 1
    assert iso.vibration_total_value(aw, "health_seated") == pytest.approx(
        math.sqrt((1.4 * 0.3) ** 2 + (1.4 * 0.2) ** 2 + 0.5**2))
    # comfort, seat surface (clause 8.2.2): all translational factors 1
    assert iso.vibration_total_value(aw, "comfort_seat") == pytest.approx(math.sqrt(0.3**2 + 0.2**2 + 0.5**2))
    assert iso.FACTORS["comfort_seat"]["ry"] == 0.40
    assert iso.comfort_reaction(0.2) == "not uncomfortable"
    assert iso.comfort_reaction(1.2) == "uncomfortable"


def test_evaluate_returns_all_metrics():
    _, a = _sine(1.0, 4.0, 12.0)
    ev = iso.evaluate(a, FS, "Wk", skip_s=4.0)
    w = float(iso.weighting_magnitude("Wk", 4.0))
    assert ev.rms == pytest.approx(w / math.sqrt(2), rel=1e-5)
    assert ev.mtvv == pytest.approx(w / math.sqrt(2), rel=1e-4)
    assert ev.crest == pytest.approx(math.sqrt(2), rel=1e-3)
    assert ev.vdv == pytest.approx((3.0 / 8.0 * w**4 * 8.0) ** 0.25, rel=1e-4)
    assert ev.mtvv_ratio == pytest.approx(1.0, rel=1e-4)


def _uncached_weighted_rms(a, fs, name, skip_s=0.0):
    """The fft weighting without the response cache: the response evaluated afresh at every bin,
    one record per call, the same real-arithmetic product as iso2631 (numpy's complex multiply
    differs by an ulp depending on memory alignment, see iso2631._complex_product)."""
    a = np.asarray(a, dtype=float)
    n = a.shape[-1]
    nfft = 1 << int(math.ceil(math.log2(max(2 * n, 2))))
    X = np.fft.rfft(a, n=nfft)
    f = np.fft.rfftfreq(nfft, d=1.0 / fs)
    W = iso.weighting_response(name, f)
    P = np.empty_like(X)
    P.real = X.real * W.real - X.imag * W.imag
    P.imag = X.real * W.imag + X.imag * W.real
    aw = np.fft.irfft(P, n=nfft)[:n]
    aw = aw[int(round(skip_s * fs)):]
    return float(np.sqrt(np.mean(aw * aw))), aw


def test_cached_vectorised_weighting_equals_uncached_bit_for_bit():
    rng = np.random.default_rng(24)
    fs = 1000.0
    t = np.arange(3001) / fs
    signals = np.stack([rng.standard_normal(t.size),
                        np.sin(2 * math.pi * 4.0 * t) + 0.3 * np.sin(2 * math.pi * 31.0 * t),
                        np.cumsum(rng.standard_normal(t.size)) * 1e-2,
                        np.where(t > 1.0, 1.0, 0.0)])
    for name in ("Wk", "Wd", "We", "Wf"):
        for skip in (0.0, 0.5):
            expected = [_uncached_weighted_rms(s, fs, name, skip) for s in signals]
            batch = iso.weighted_rms(signals, fs, name, skip_s=skip)
            for i, (value, aw) in enumerate(expected):
                # The cached 1-D path and every row of the 2-D call equal the uncached value exactly.
                assert iso.weighted_rms(signals[i], fs, name, skip_s=skip) == value
                assert batch[i] == value
                assert iso.vdv(aw, fs) == float((np.sum(aw**4) / fs) ** 0.25)
            weighted = iso.weight(signals, fs, name)[:, int(round(skip * fs)):]
            vdvs = iso.vdv(weighted, fs)
            assert [vdvs[i] for i in range(len(signals))] == [iso.vdv(w, fs) for w in weighted]
    # A 30 s record at 1 kHz (65,536-point transforms), where numpy's complex multiply had given
    # values an ulp apart depending on memory alignment: equal, also row by row in a batch.
    long = rng.standard_normal((3, 30001))
    expected = [_uncached_weighted_rms(s, fs, "Wk", 2.0)[0] for s in long]
    assert [iso.weighted_rms(s, fs, "Wk", skip_s=2.0) for s in long] == expected
    assert list(iso.weighted_rms(long, fs, "Wk", skip_s=2.0)) == expected
    # The cached response is shared and read-only.
    r = iso.fft_weighting_response("Wk", 8192, fs)
    assert r is iso.fft_weighting_response("Wk", 8192, fs) and not r.flags.writeable
    with pytest.raises(ValueError, match="unknown weighting"):
        iso.weighted_rms(signals[0], fs, "Wz")
    with pytest.raises(ValueError, match="records x time"):
        iso.weighted_rms(np.zeros((2, 2, 8)), fs, "Wk")
