"""ISO 2631-1:1997 whole-body vibration evaluation: frequency weightings and metrics.

Frequency weightings
--------------------
Each weighting is the standard's analogue filter (ISO 2631-1:1997 Annex A, Table A.2; the same
parameters are in ISO 8041:2005 Table 3 / ISO 8041-1:2017), a cascade of

* band limiting, 2nd-order Butterworth (Q1 = Q2 = 1/sqrt(2)):
  ``Hh(s) = s^2 / (s^2 + w1 s / Q1 + w1^2)`` (high pass at f1) and
  ``Hl(s) = w2^2 / (s^2 + w2 s / Q2 + w2^2)`` (low pass at f2),
* acceleration-velocity transition (proportional to acceleration below f4, to velocity above):
  ``Ht(s) = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)`` (``f3 = inf``: numerator 1),
* upward step (Wk, Wf):
  ``Hs(s) = (1 + s / (Q5 w5) + s^2 / w5^2) / (1 + s / (Q6 w6) + s^2 / w6^2) * (w5 / w6)^2``,
  so the step is 0.5 below f5 and 1 above f6 for Wk (the (w5/w6)^2 factor belongs to the
  numerator's normalisation: written with monic polynomials it is
  ``(s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2)``),

and the gain K (1 for all the weightings here). ``W = K Hh Hl Ht Hs``, w = 2 pi f.

Applying a weighting to a time history (:func:`weight`)
-------------------------------------------------------
``method="fft"`` (default, for records): the record is zero-padded to at least twice its length,
multiplied by the exact analogue ``W(j 2 pi f)`` at every FFT bin and transformed back. This is
linear (not circular) filtering with the exact analogue frequency response, including the
analogue filter's start transient; it assumes the signal is band limited below fs/2 (true of the
FMU outputs, whose content is far below the 500 Hz Nyquist frequency of the 1 ms step).
``method="foh"`` (streaming): the analogue filter is discretised exactly for a signal that is
piecewise linear between the samples (the triangle-hold equivalent, as scipy's
``cont2discrete(method="foh")``), i.e. the discrete filter's output at the sample instants *is* the analogue filter's
output for the linearly interpolated input. Causal, streaming, with the analogue filter's own
start-up transient. Its only error is the interpolation of the input: a sampled sine of frequency
f is seen with amplitude ``sinc^2(f/fs)`` (-0.13 % at f/fs = 0.02, -1 % at f/fs = 0.055), so keep
fs >= 20 x the highest frequency that matters (-2.1 % at 80 Hz with fs = 1 kHz, where Wk is
already down to 0.13). Implemented as a sum of exactly discretised first-order modes (partial
fractions of the factored W), which stays well conditioned where an 8th-order polynomial would not.
``method="bilinear"``: Tustin with pre-warping at ``prewarp_hz`` (default 4 Hz), for comparison
with instruments that use it (frequency-warping error elsewhere).

Metrics
-------
weighted rms (eq. 1), running rms with linear integration over tau = 1 s and its maximum MTVV
(eq. 2/3), VDV ``(int a_w^4 dt)^(1/4)`` (eq. 5), crest factor ``max|a_w| / a_w,rms``, and the point
vibration total value ``sqrt(sum k_i^2 a_wi^2)`` (eq. 8/9) with the multiplying factors of clauses
7.2.3 (health, seated) and 8.2.2-8.2.3 (comfort).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import scipy.signal

INF = math.inf


@dataclass(frozen=True)
class Weighting:
    """Parameters of one ISO 2631-1 / ISO 8041 frequency weighting (frequencies in Hz)."""

    name: str
    f1: float
    f2: float
    f3: float
    f4: float
    Q4: float
    f5: float = INF
    Q5: float = 1.0
    f6: float = INF
    Q6: float = 1.0
    K: float = 1.0
    Q1: float = 1.0 / math.sqrt(2.0)
    Q2: float = 1.0 / math.sqrt(2.0)
    use: str = ""


# ISO 2631-1:1997 Table A.2 (= ISO 8041:2005 Table 3). Checked against the ISO 8041 table as
# reproduced in the Larson Davis HVM200 manual (Table 3.1 "Parameters and transfer functions of
# the frequency weightings (source: ISO 8041)").
WEIGHTINGS: dict[str, Weighting] = {
    "Wk": Weighting("Wk", 0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91,
                    use="z on the seat surface, standing, recumbent (health, comfort, perception)"),
    "Wd": Weighting("Wd", 0.4, 100.0, 2.0, 2.0, 0.63,
                    use="x and y (horizontal) on the seat surface, standing, recumbent"),
    "We": Weighting("We", 0.4, 100.0, 1.0, 1.0, 0.63,
                    use="rotational rx, ry, rz on the seat surface (comfort); input rad/s2"),
    "Wc": Weighting("Wc", 0.4, 100.0, 8.0, 8.0, 0.63, use="x on the seat-back"),
    "Wj": Weighting("Wj", 0.4, 100.0, INF, INF, 1.0, 3.75, 0.91, 5.32, 0.91,
                    use="x under the head, recumbent"),
    "Wf": Weighting("Wf", 0.08, 0.63, INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80,
                    use="z, motion sickness"),
}


def _quad(w: float, q: float) -> np.ndarray:
    """s^2 + w/q s + w^2 (descending powers of s)."""
    return np.array([1.0, w / q, w * w])


def _quad_roots(w: float, q: float) -> np.ndarray:
    return np.roots(_quad(w, q)).astype(complex)


def weighting_zpk(name: str) -> tuple[np.ndarray, np.ndarray, float]:
    """Zeros, poles (rad/s) and gain k of the analogue weighting, W(s) = k prod(s - z) / prod(s - p),
    built section by section (no polynomial expansion)."""
    p = WEIGHTINGS[name]
    tp = 2.0 * math.pi
    w1, w2, w3, w4, w5, w6 = (tp * f for f in (p.f1, p.f2, p.f3, p.f4, p.f5, p.f6))
    zeros: list[complex] = [0.0, 0.0]  # high pass s^2
    poles = list(_quad_roots(w1, p.Q1))
    k = p.K
    if math.isfinite(w2):
        poles += list(_quad_roots(w2, p.Q2))
        k *= w2 * w2
    if math.isfinite(w4):
        poles += list(_quad_roots(w4, p.Q4))
        k *= w4 * w4
        if math.isfinite(w3):
            zeros.append(-w3)
            k /= w3
    if math.isfinite(w5):
        zeros += list(_quad_roots(w5, p.Q5))
        poles += list(_quad_roots(w6, p.Q6))
    return np.array(zeros, dtype=complex), np.array(poles, dtype=complex), float(k)


def weighting_tf(name: str) -> tuple[np.ndarray, np.ndarray]:
    """(num, den) of the analogue weighting in descending powers of s (for display; the filters
    use the factored form)."""
    z, p, k = weighting_zpk(name)
    return k * np.real(np.poly(z)), np.real(np.poly(p))


def weighting_response(name: str, f) -> np.ndarray:
    """Complex analogue response W(j 2 pi f) (f in Hz, array-like)."""
    z, p, k = weighting_zpk(name)
    s = 2j * math.pi * np.asarray(f, dtype=float)[..., None]
    return k * np.prod(s - z, axis=-1) / np.prod(s - p, axis=-1)


def weighting_magnitude(name: str, f) -> np.ndarray:
    return np.abs(weighting_response(name, f))


def _foh_modal(name: str, fs: float):
    """Partial fractions W(s) = sum r_i / (s - p_i) (all weightings are strictly proper with
    distinct poles) and the exact first-order-hold recursion of each mode:
    xi_{k+1} = E xi_k + b0 u_k + b1 u_{k+1},  E = exp(p T),
    b0 = int_0^T e^{p(T-t)} (1 - t/T) dt,  b1 = int_0^T e^{p(T-t)} t/T dt."""
    z, p, k = weighting_zpk(name)
    if len(z) >= len(p):
        raise ValueError(f"{name} is not strictly proper")
    T = 1.0 / fs
    modes = []
    for i, pi in enumerate(p):
        others = np.delete(p, i)
        r = k * np.prod(pi - z) / np.prod(pi - others)
        pT = pi * T
        em1 = np.expm1(pT)
        E = em1 + 1.0
        i0 = em1 / pi
        i1 = (em1 - pT) / (pi * pi * T)
        modes.append((r, E, i0 - i1, i1))
    return modes


@functools.lru_cache(maxsize=32)
def fft_weighting_response(name: str, nfft: int, fs: float) -> np.ndarray:
    """W(j 2 pi f) at the rfft bins of an nfft-point transform at fs Hz, computed once per
    (weighting, nfft, fs) and shared (read-only: the cached array must not be changed).

    The response over nfft/2 + 1 bins (32,769 for a 30 s record at 1 kHz) cost more than the
    transforms themselves; the cache holds at most 32 responses (about 0.5 MB each at that size).
    """
    if name not in WEIGHTINGS:
        raise ValueError(f"unknown weighting {name!r} ({', '.join(WEIGHTINGS)})")
    response = weighting_response(name, np.fft.rfftfreq(nfft, d=1.0 / fs))
    response.flags.writeable = False
    return response


def _complex_product(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """x * w written out in real arithmetic. numpy's complex multiply rounds differently (by an
    ulp) on its SIMD and scalar paths, and which one runs depends on the arrays' memory alignment,
    so the same record could weigh differently from call to call or row to row; the real
    multiplies and adds are correctly rounded on every path, so this product is reproducible."""
    out = np.empty(np.broadcast_shapes(x.shape, w.shape), dtype=complex)
    out.real = x.real * w.real - x.imag * w.imag
    out.imag = x.real * w.imag + x.imag * w.real
    return out


def weight(a, fs: float, name: str, method: str = "fft", prewarp_hz: float = 4.0, axis: int = -1):
    """Frequency-weighted time history of acceleration samples `a` (sampled at fs Hz; the filter
    starts at rest, the signal is taken as zero before the record). See the module docstring for
    the methods."""
    x = np.moveaxis(np.asarray(a, dtype=float), axis, -1)
    if method == "foh":
        # Sum of first-order complex modes (a conjugate pair gives twice the real part of one,
        # but summing all modes and taking the real part is simpler and as exact).
        y = np.zeros(x.shape, dtype=complex)
        for r, E, b0, b1 in _foh_modal(name, fs):
            # lfilter: s_k = E s_{k-1} + b1 u_k + b0 u_{k-1} = xi at sample k (u_{-1} = 0).
            y += r * scipy.signal.lfilter([b1, b0], [1.0, -E], x, axis=-1)
        out = y.real
    elif method == "fft":
        n = x.shape[-1]
        nfft = 1 << int(math.ceil(math.log2(max(2 * n, 2))))
        X = np.fft.rfft(x, n=nfft, axis=-1)
        out = np.fft.irfft(_complex_product(X, fft_weighting_response(name, nfft, fs)),
                           n=nfft, axis=-1)[..., :n]
    elif method == "bilinear":
        z, p, k = weighting_zpk(name)
        wp = 2.0 * math.pi * prewarp_hz
        # s = 2 fs_eff (z - 1)/(z + 1) with fs_eff chosen so that the warped response equals the
        # analogue one at prewarp_hz.
        fs_eff = wp / (2.0 * math.tan(wp / (2.0 * fs)))
        zd, pd, kd = scipy.signal.bilinear_zpk(z, p, k, fs_eff)
        out = scipy.signal.sosfilt(scipy.signal.zpk2sos(zd, pd, kd), x, axis=-1)
    else:
        raise ValueError(f"unknown weighting method {method!r} (foh, fft, bilinear)")
    return np.moveaxis(out, -1, axis)


# ---- metrics ------------------------------------------------------------------------------------


def rms(a, axis: int = -1) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    return np.sqrt(np.mean(a * a, axis=axis))


def weighted_rms(a, fs: float, name: str, method: str = "fft", skip_s: float = 0.0):
    """a_w = rms of the weighted signal (eq. 1), optionally skipping the first skip_s seconds.

    `a` is one record (a float is returned) or a 2-D array (records x time, an array of one a_w
    per record is returned, each equal bit for bit to the 1-D call on its row)."""
    a = np.asarray(a, dtype=float)
    if a.ndim not in (1, 2):
        raise ValueError(f"weighted_rms takes one record or records x time, got shape {a.shape}")
    aw = weight(a, fs, name, method, axis=-1)
    values = rms(aw[..., int(round(skip_s * fs)):], axis=-1)
    return float(values) if a.ndim == 1 else values


def running_rms(aw, fs: float, tau: float = 1.0) -> np.ndarray:
    """Running rms with linear integration over the last tau seconds (eq. 2), one value per
    sample from the first full window on: [1/tau int_{t-tau}^{t} a_w^2]^(1/2)."""
    aw = np.asarray(aw, dtype=float)
    m = int(round(tau * fs))
    if m < 1 or m > len(aw):
        raise ValueError(f"integration time {tau} s needs 1..{len(aw)} samples, got {m}")
    c = np.concatenate([[0.0], np.cumsum(aw * aw)])
    return np.sqrt(np.maximum(c[m:] - c[:-m], 0.0) / m)


def mtvv(aw, fs: float, tau: float = 1.0) -> float:
    """Maximum transient vibration value: max of the 1 s running rms (eq. 3)."""
    return float(np.max(running_rms(aw, fs, tau)))


def vdv(aw, fs: float):
    """Fourth-power vibration dose value (int a_w^4 dt)^(1/4), rectangle rule (eq. 5), m/s^1.75.

    `aw` is one weighted record (a float is returned) or records x time (an array, one VDV per
    record, each equal bit for bit to the 1-D call on its row)."""
    aw = np.asarray(aw, dtype=float)
    values = (np.sum(aw**4, axis=-1) / fs) ** 0.25
    return float(values) if aw.ndim <= 1 else values


def crest_factor(aw) -> float:
    aw = np.asarray(aw, dtype=float)
    r = float(rms(aw))
    return float(np.max(np.abs(aw)) / r) if r > 0 else 0.0


# Multiplying factors (ISO 2631-1:1997): health, seated, clause 7.2.3; comfort clause 8.2.2/8.2.3
# (seat surface translational and rotational in m/rad, seat-back, feet).
FACTORS = {
    "health_seated": {"x": 1.4, "y": 1.4, "z": 1.0},
    "comfort_seat": {"x": 1.0, "y": 1.0, "z": 1.0, "rx": 0.63, "ry": 0.40, "rz": 0.20},
    "comfort_seat_back": {"x": 0.8, "y": 0.5, "z": 0.4},
    "comfort_feet": {"x": 0.25, "y": 0.25, "z": 0.4},
}

# The weighting each axis uses at the seat surface (seated), clause 7 and 8.
SEAT_WEIGHTINGS = {"x": "Wd", "y": "Wd", "z": "Wk", "rx": "We", "ry": "We", "rz": "We"}


def vibration_total_value(aw: dict[str, float], factors: dict[str, float] | str = "health_seated") -> float:
    """Point vibration total value sqrt(sum_i k_i^2 a_wi^2) over the axes given in `aw`
    (eq. 9 and its rotational analogue); `factors` is a dict or a key of FACTORS."""
    k = FACTORS[factors] if isinstance(factors, str) else factors
    return float(math.sqrt(sum((k[ax] * v) ** 2 for ax, v in aw.items())))


# ISO 2631-1:1997 Annex C.2.3: likely reactions of passengers to the overall vibration total value.
COMFORT_SCALE = [
    (0.315, "not uncomfortable"),
    (0.63, "a little uncomfortable"),
    (1.0, "fairly uncomfortable"),
    (1.6, "uncomfortable"),
    (2.5, "very uncomfortable"),
    (INF, "extremely uncomfortable"),
]


def comfort_reaction(av: float) -> str:
    """The Annex C reaction band of a vibration total value (the bands overlap in the standard;
    this returns the band whose upper limit is first above av)."""
    for limit, label in COMFORT_SCALE:
        if av < limit:
            return label
    return COMFORT_SCALE[-1][1]


@dataclass
class Evaluation:
    """ISO 2631-1 evaluation of one weighted time history."""

    weighting: str
    rms: float
    mtvv: float
    vdv: float
    crest: float

    @property
    def mtvv_ratio(self) -> float:
        return self.mtvv / self.rms if self.rms > 0 else 0.0

    duration: float = 0.0

    @property
    def vdv_ratio(self) -> float:
        """VDV / (a_w T^(1/4)); the basic (rms) method suffices below 1.75 (clause 6.3.3)."""
        d = self.rms * self.duration**0.25
        return self.vdv / d if d > 0 else 0.0


def evaluate(a, fs: float, name: str, method: str = "fft", skip_s: float = 0.0) -> Evaluation:
    aw = weight(a, fs, name, method)[int(round(skip_s * fs)):]
    return Evaluation(name, float(rms(aw)), mtvv(aw, fs) if len(aw) >= fs else float("nan"),
                      vdv(aw, fs), crest_factor(aw), len(aw) / fs)


def third_octave_centres(lo: float = 0.5, hi: float = 80.0) -> np.ndarray:
    """Exact one-third-octave centre frequencies 10^(n/10) Hz between lo and hi (IEC 61260)."""
    n = np.arange(math.floor(10 * math.log10(lo)) - 1, math.ceil(10 * math.log10(hi)) + 2)
    f = 10.0 ** (n / 10.0)
    return f[(f >= lo * 0.99) & (f <= hi * 1.01)]


# ISO 2631-1:1997 Table 3 (Wk, Wd) and Table 4 (We): weighting factors x 1000 at the nominal
# one-third-octave frequencies 0.5-80 Hz (for plots; the tests keep their own cited copy).
# The Wd value 212 at 10 Hz is a known misprint of the table: the analogue filter (the
# normative definition) gives 201.7, as does We at 5 Hz (the same curve an octave lower).
NOMINAL_THIRD_OCTAVES = [0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0,
                         12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0]
TABLE_FACTORS_X1000 = {
    "Wk": [418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054, 1036, 988, 902, 768, 636,
           513, 405, 314, 246, 186, 132],
    "Wd": [853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512, 409, 323, 253, 212, 161, 125, 100,
           80.0, 63.2, 49.4, 38.8, 29.5, 21.1],
    "We": [862, 939, 941, 880, 772, 632, 512, 409, 323, 253, 202, 160, 125, 100, 80.1, 62.5, 50.0,
           39.9, 31.6, 24.7, 19.4, 14.8, 10.5],
}


def table_points(name: str) -> tuple[np.ndarray, np.ndarray]:
    return np.array(NOMINAL_THIRD_OCTAVES), np.array(TABLE_FACTORS_X1000[name]) / 1000.0
