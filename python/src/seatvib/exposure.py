"""Daily whole-body vibration exposure (Directive 2002/44/EC) and repeated shocks (ISO 2631-5:2018).

The facts this module builds on, with their sources, are in docs/seat-test.md sections 3 and 4;
the command is `seatvib exposure` (docs/analysis.md).

Daily exposure (Directive 2002/44/EC, Art. 3 and Annex B; ISO 2631-1:1997 clause 7 and Annex B)
------------------------------------------------------------------------------------------------
* a_w per axis: the ISO 2631-1 weightings of :mod:`seatvib.iso2631` (Wd for x and y, Wk for z).
* The dominant axis: max(1.4 a_wx, 1.4 a_wy, a_wz) (clause 7.2.3 factors; the Directive takes
  the highest axis, not the vector sum). VDV likewise: max(1.4 VDV_x, 1.4 VDV_y, VDV_z).
* A(8) = a sqrt(T / 8 h); several exposures: A(8) = sqrt(sum A_i(8)^2).
* VDV of an exposure of duration T measured over t: VDV (T / t)^(1/4); several:
  (sum VDV_i^4)^(1/4).
* Action / limit values: A(8) 0.5 / 1.15 m/s^2, VDV 9.1 / 21 m/s^1.75. Time to reach a value
  v at magnitude a: T = 8 h (v / a)^2; at a VDV measured over t: T = t (v / VDV)^4.
* Health guidance caution zone (ISO 2631-1 Annex B): the boundary set used here is the one of
  ISO 2631-1 Annex B equation (B.1) as quoted by secondary sources, 0.45-0.9 m/s^2 at 8 h
  (a_w T^(1/2) constant, so compared on A(8)) and VDV 8.5-17 m/s^1.75 (equation (B.2)).
  The other set in use (the EU good-practice guide) puts it at 0.47-0.93 m/s^2; it is reported
  as `other_set`, not used.

Repeated shocks (ISO 2631-5:2018, clause 5 and Annex C)
--------------------------------------------------------
* Conditioning (clause 5.1): the record's mean removed (the gravity of a DC-coupled
  accelerometer), then a 2nd-order Butterworth high pass at 0.01 Hz and a 4th-order Butterworth
  low pass at 80 Hz, applied as their exact analogue responses on a zero-padded FFT (linear,
  not circular, filtering). phonometry leaves the conditioning to its caller; on the same
  conditioned input the two agree (tests/python/test_exposure_peer.py). The high pass matters:
  after each shock it leaves a slow tail (time constant ~16 s) that lowers the following peaks,
  0.5 % of D_z for five 40 m/s^2 shocks 4 s apart.
* Applicability: the method is for shocks whose band-limited peaks exceed 9.81 m/s^2 (taken
  here on |a|, either sign); below that the result says "ISO 2631-5 does not apply".
* Seat-to-spine transfer function (clause 5.2, Formula 1): one complex zero pair and six
  complex pole pairs, H(s) = (1 + 2 z0 s/w0 + (s/w0)^2) / prod_k (1 + 2 zk s/wk + (s/wk)^2),
  |H(0)| = 1. The (w, zeta) pairs are the ones phonometry publishes as the standard's (MIT,
  phonometry/vibration/human/multiple_shock.py, `_TRANSFER_ZERO`, `_TRANSFER_POLES`); checked
  against the public description |H(2 Hz)| ~ 1.06, |H(5 Hz)| ~ 1.54 (tests).
* Positive peaks: the maximum of the response between consecutive zero crossings (clause 5.3).
* D_z = 1.07 (sum A_i^6)^(1/6) (Formula 3); D_zd = D_z (t_d / t_m)^(1/6) (Formula 4).
* S_d = m_z D_zd, m_z = 0.029 MPa/(m/s^2) (82 kg male) or 0.025 (64 kg female) (Formula C.1/C.2).
* R = [sum_{i=0}^{n-1} (S_d N^(1/6) / (S_u(b + i) - S_stat))^6]^(1/6), S_u = 6.75 - S_age (b + i)
  MPa with S_age 0.052 (male) / 0.039 (female) MPa/year, S_stat = 9.81 m_z (Formula C.3/C.4).
* P = 1 - exp(-(R / alpha)^beta), (alpha, beta) = (1.613, 2.799) male, (0.959, 3.709) female
  (Formula C.5, Table C.1); R for 10 / 50 / 90 % risk: male 0.72 / 1.42 / 2.17, female
  0.52 / 0.87 / 1.20 (Table C.2). Annex C constants as published by phonometry (same file).
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import iso2631

T0_S = 8.0 * 3600.0  # A(8) reference duration (Directive 2002/44/EC Annex B; ISO 2631-1 B.1)

# Directive 2002/44/EC Art. 3(2): whole-body exposure action and limit values.
A8_ACTION, A8_LIMIT = 0.5, 1.15  # m/s^2
VDV_ACTION, VDV_LIMIT = 9.1, 21.0  # m/s^1.75

# ISO 2631-1:1997 Annex B health guidance caution zone at 8 h (the set used) and the other set.
HGCZ_A8 = (0.45, 0.9)
HGCZ_A8_OTHER = (0.47, 0.93)
HGCZ_VDV = (8.5, 17.0)
HGCZ_SET = "ISO 2631-1 Annex B eq. (B.1)/(B.2) as quoted by secondary sources: 0.45-0.9 m/s2 at 8 h, VDV 8.5-17 m/s1.75"
HGCZ_OTHER = "EU good-practice guide set: 0.47-0.93 m/s2 at 8 h (not used)"

HEALTH_FACTORS = iso2631.FACTORS["health_seated"]  # x, y 1.4; z 1.0 (ISO 2631-1 clause 7.2.3)

# ISO 2631-5:2018 clause 5.2 Formula 1 (values as published by phonometry, see the docstring):
# (w rad/s, zeta) of the numerator's complex zero pair and the six denominator pole pairs.
SPINE_ZERO = (34.0, 0.35)
SPINE_POLES = ((31.0, 0.21), (230.0, 0.88), (260.0, 0.80), (320.0, 0.40), (380.0, 0.75), (420.0, 0.65))
DOSE_FACTOR = 1.07  # Formula 3
SHOCK_THRESHOLD = 9.81  # m/s^2: clause 1 / 5, band-limited peaks above 1 g
SHOCK_VALID_MAX = 137.3  # m/s^2: upper limit of validity
CONDITION_HP_HZ, CONDITION_LP_HZ = 0.01, 80.0  # clause 5.1 conditioning filters

# Annex C: stress conversion m_z (C.2), strength intercept and age slope (C.4), Weibull (Table C.1),
# R at 10/50/90 % (Table C.2).
MZ = {"male": 0.029, "female": 0.025}  # MPa/(m/s^2)
STRENGTH_INTERCEPT = 6.75  # MPa
STRENGTH_AGE_SLOPE = {"male": 0.052, "female": 0.039}  # MPa/year
WEIBULL = {"male": (1.613, 2.799), "female": (0.959, 3.709)}
RISK_R = {"male": (0.72, 1.42, 2.17), "female": (0.52, 0.87, 1.20)}
GRAVITY = 9.81


class ExposureError(ValueError):
    """Input `seatvib exposure` cannot use; the message names the file and line or the option."""


# ---- daily exposure arithmetic -------------------------------------------------------------------


def dominant(values: dict[str, float]) -> tuple[str, float]:
    """(axis, k a) of the largest health-weighted axis value, k = 1.4 for x and y, 1 for z."""
    ax = max(values, key=lambda a: HEALTH_FACTORS[a] * values[a])
    return ax, HEALTH_FACTORS[ax] * values[ax]


def a8(a_w: float, duration_s: float) -> float:
    """A(8) = a_w sqrt(T / 8 h) of one exposure."""
    return a_w * math.sqrt(duration_s / T0_S)


def a8_combined(magnitudes, durations_s) -> float:
    """A(8) = sqrt(sum_i A_i(8)^2) of several exposures (magnitude a_i for T_i seconds)."""
    return math.sqrt(math.fsum(a8(a, t) ** 2 for a, t in zip(magnitudes, durations_s, strict=True)))


def vdv_for_duration(vdv_measured: float, measured_s: float, duration_s: float) -> float:
    """VDV of an exposure of duration T from the VDV of a t-second record: VDV (T/t)^(1/4)."""
    return vdv_measured * (duration_s / measured_s) ** 0.25


def vdv_combined(vdvs) -> float:
    """(sum VDV_i^4)^(1/4)."""
    return math.fsum(v**4 for v in vdvs) ** 0.25


def time_to_a8(value: float, a_w: float) -> float:
    """Seconds at magnitude a_w until A(8) reaches value: 8 h (value / a_w)^2 (inf for a_w = 0)."""
    return T0_S * (value / a_w) ** 2 if a_w > 0 else math.inf


def time_to_vdv(value: float, vdv_measured: float, measured_s: float) -> float:
    """Seconds until the VDV reaches value, at a VDV of vdv_measured per measured_s: t (v/VDV)^4."""
    return measured_s * (value / vdv_measured) ** 4 if vdv_measured > 0 else math.inf


def zone(value: float, lower: float, upper: float, below: str, inside: str, above: str) -> str:
    return below if value < lower else inside if value <= upper else above


# ---- ISO 2631-5:2018 -----------------------------------------------------------------------------


def spine_response_function(f) -> np.ndarray:
    """Seat-to-spine transfer function H(j 2 pi f) (clause 5.2 Formula 1), f in Hz."""
    s = 2j * math.pi * np.asarray(f, dtype=float)
    w0, z0 = SPINE_ZERO
    h = 1.0 + 2.0 * z0 * s / w0 + (s / w0) ** 2
    for wk, zk in SPINE_POLES:
        h = h / (1.0 + 2.0 * zk * s / wk + (s / wk) ** 2)
    return h


def _butterworth(s: np.ndarray, wc: float, order: int, high: bool) -> np.ndarray:
    """Analogue Butterworth response at s (rad/s), even order, as second-order sections with the
    Butterworth Q values 1 / (2 sin((2k + 1) pi / (2 order)))."""
    out = np.ones_like(s)
    for k in range(order // 2):
        q = 1.0 / (2.0 * math.sin((2 * k + 1) * math.pi / (2 * order)))
        den = s * s + wc * s / q + wc * wc
        out = out * ((s * s) if high else wc * wc) / den
    return out


def _fft_filter(a: np.ndarray, fs: float, response) -> np.ndarray:
    """Linear filtering with an analogue response: zero padding to >= 2 n, like iso2631.weight."""
    n = a.size
    nfft = 1 << int(math.ceil(math.log2(max(2 * n, 2))))
    f = np.fft.rfftfreq(nfft, d=1.0 / fs)
    return np.fft.irfft(np.fft.rfft(a, n=nfft) * response(f), n=nfft)[:n]


def condition(a, fs: float) -> np.ndarray:
    """Clause 5.1 conditioning: 2nd-order Butterworth high pass 0.01 Hz, 4th-order low pass 80 Hz."""
    def resp(f):
        s = 2j * math.pi * f
        return _butterworth(s, 2 * math.pi * CONDITION_HP_HZ, 2, True) * _butterworth(
            s, 2 * math.pi * CONDITION_LP_HZ, 4, False)
    return _fft_filter(np.asarray(a, dtype=float), fs, resp)


def spinal_response(a, fs: float) -> np.ndarray:
    """A_z(t): the (conditioned) seat acceleration through the seat-to-spine function (Formula 2)."""
    return _fft_filter(np.asarray(a, dtype=float), fs, spine_response_function)


def positive_peaks(x) -> np.ndarray:
    """The maximum of each run of positive samples (between consecutive zero crossings)."""
    x = np.asarray(x, dtype=float)
    pos = np.concatenate([[False], x > 0.0, [False]])
    starts = np.flatnonzero(~pos[:-1] & pos[1:])
    return np.maximum.reduceat(x, starts) if starts.size else np.array([])


def dose(peaks) -> float:
    """D_z = 1.07 (sum A_i^6)^(1/6) (Formula 3)."""
    p = np.asarray(peaks, dtype=float)
    return DOSE_FACTOR * math.fsum(p**6) ** (1.0 / 6.0) if p.size else 0.0


def daily_dose(dz: float, daily_s: float, measured_s: float) -> float:
    """D_zd = D_z (t_d / t_m)^(1/6) (Formula 4)."""
    return dz * (daily_s / measured_s) ** (1.0 / 6.0)


def daily_dose_combined(doses, daily_s, measured_s) -> float:
    """D_zd of several conditions: [sum_j D_zj^6 t_dj / t_mj]^(1/6) (Formula 5)."""
    return math.fsum(d**6 * td / tm for d, td, tm in zip(doses, daily_s, measured_s, strict=True)) ** (1.0 / 6.0)


def stress_ratio(sd: float, start_age: float, years: int, days_per_year: float, sex: str = "male") -> float:
    """R of Annex C Formula C.3/C.4 (see the module docstring)."""
    if not (years >= 1 and days_per_year > 0 and math.isfinite(days_per_year) and start_age >= 0):
        raise ExposureError(f"ISO 2631-5 Annex C needs --years >= 1, --days-per-year > 0 and --start-age >= 0 "
                            f"(got {years}, {days_per_year:g}, {start_age:g})")
    mz = MZ[sex]
    strength = [STRENGTH_INTERCEPT - STRENGTH_AGE_SLOPE[sex] * (start_age + i) - GRAVITY * mz for i in range(years)]
    if min(strength) <= 0.0:
        raise ExposureError(f"--start-age {start_age:g} and --years {years}: the spine's strength model "
                            "(ISO 2631-5 Annex C Formula C.4) is exhausted within the exposure; shorten it")
    num = sd * days_per_year ** (1.0 / 6.0)
    return math.fsum((num / s) ** 6 for s in strength) ** (1.0 / 6.0)


def injury_probability(r: float, sex: str = "male") -> float:
    """P = 1 - exp(-(R/alpha)^beta) (Formula C.5, Table C.1)."""
    alpha, beta = WEIBULL[sex]
    return 1.0 - math.exp(-((max(r, 0.0) / alpha) ** beta))


@dataclass
class ShockResult:
    applies: bool
    band_limited_peak: float
    peaks: int = 0
    dz: float = 0.0
    dzd: float = 0.0
    sd: float = 0.0
    r: float = 0.0
    probability: float = 0.0
    note: str = ""

    def as_dict(self) -> dict:
        return dict(self.__dict__)


def shocks(az, fs: float, daily_s: float, start_age: float = 20.0, years: int = 40,
           days_per_year: float = 240.0, sex: str = "male", conditioning: bool = True) -> ShockResult:
    """The ISO 2631-5:2018 chain on a vertical seat acceleration record (m/s^2). `conditioning`:
    remove the record's mean (a DC-coupled accelerometer's gravity) and apply the clause 5.1
    filters; False takes the record as already conditioned (phonometry's convention)."""
    az = np.asarray(az, dtype=float)
    cond = condition(az - az.mean(), fs) if conditioning else az
    top = float(np.max(np.abs(cond)))
    if top <= SHOCK_THRESHOLD:
        return ShockResult(False, top, note=f"ISO 2631-5 does not apply: no band-limited peak exceeds "
                                            f"{SHOCK_THRESHOLD} m/s2 (largest {top:.3g} m/s2)")
    peaks = positive_peaks(spinal_response(cond, fs))
    dz = dose(peaks)
    dzd = daily_dose(dz, daily_s, az.size / fs)
    sd = MZ[sex] * dzd
    r = stress_ratio(sd, start_age, years, days_per_year, sex)
    note = "" if top <= SHOCK_VALID_MAX else f"peak {top:.4g} m/s2 above the method's validity limit {SHOCK_VALID_MAX}"
    return ShockResult(True, top, int(peaks.size), dz, dzd, sd, r, injury_probability(r, sex), note)


# ---- inputs --------------------------------------------------------------------------------------

_DURATION = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(h|min|m|s)?\s*$")
_UNIT_S = {"h": 3600.0, None: 3600.0, "min": 60.0, "m": 60.0, "s": 1.0}


def parse_duration(text: str) -> float:
    """'4h', '30min', '90s' or a bare number of hours -> seconds (> 0)."""
    m = _DURATION.match(text)
    if not m:
        raise ExposureError(f"duration {text!r}: expected a number with h, min or s (e.g. 4h, 30min)")
    v = float(m.group(1)) * _UNIT_S[m.group(2)]
    if not (v > 0 and math.isfinite(v)):
        raise ExposureError(f"duration {text!r} must be > 0")
    return v


def parse_exposure(text: str) -> tuple[float, float]:
    """'a_w:hours' (a_w in m/s^2 on the dominant axis, duration as in parse_duration) -> (a_w, s)."""
    a, sep, d = text.partition(":")
    try:
        aw = float(a)
    except ValueError:
        aw = math.nan
    if not sep or not (math.isfinite(aw) and aw >= 0):
        raise ExposureError(f"--exposure {text!r}: expected A_W:DURATION with A_W >= 0 m/s2 (e.g. 0.6:4h)")
    return aw, parse_duration(d)


@dataclass
class Record:
    """A seat acceleration record: per-axis samples at fs."""

    source: str
    fs: float
    axes: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def seconds(self) -> float:
        return next(iter(self.axes.values())).size / self.fs


def read_csv(path: Path) -> Record:
    """A header line, then time in s and one (z) or three (x, y, z) acceleration columns in m/s^2,
    uniformly sampled."""
    path = Path(path)
    with open(path, newline="") as fh:
        rows = [(i + 1, r) for i, r in enumerate(csv.reader(fh)) if r and any(c.strip() for c in r)]
    if not rows:
        raise ExposureError(f"{path}: empty file (expected a header line, then time and acceleration columns)")
    hline, header = rows[0]
    ncol = len(header)
    if ncol not in (2, 4):
        raise ExposureError(f"{path}, line {hline}: {ncol} columns; expected time and 1 (z) or 3 (x, y, z) "
                            "acceleration columns")
    data = []
    for line, r in rows[1:]:
        if len(r) != ncol:
            raise ExposureError(f"{path}, line {line}: {len(r)} fields, the header has {ncol}")
        vals = []
        for name, raw in zip(header, r):
            try:
                v = float(raw)
            except ValueError:
                raise ExposureError(f"{path}, line {line}: {name.strip()} = {raw.strip()!r} is not a number") from None
            if not math.isfinite(v):
                raise ExposureError(f"{path}, line {line}: {name.strip()} = {raw.strip()!r} is not a finite number")
            vals.append(v)
        if data and not vals[0] > data[-1][0]:
            raise ExposureError(f"{path}, line {line}: time {vals[0]:g} s is not after the previous {data[-1][0]:g} s")
        data.append(vals)
    if len(data) < 16:
        raise ExposureError(f"{path}: {len(data)} samples; at least 16 are needed")
    arr = np.array(data)
    dt = np.diff(arr[:, 0])
    h = float(np.mean(dt))
    bad = np.flatnonzero(np.abs(dt - h) > 1e-6 * h + 1e-9)
    if bad.size:
        i = int(bad[0])
        raise ExposureError(f"{path}, line {rows[i + 2][0]}: time step {dt[i]:g} s differs from the mean "
                            f"{h:g} s; the record must be uniformly sampled")
    names = ["z"] if ncol == 2 else ["x", "y", "z"]
    return Record(str(path), 1.0 / h, {a: arr[:, j + 1] for j, a in enumerate(names)})


# ---- the evaluation ------------------------------------------------------------------------------


def evaluate_record(rec: Record, duration_s: float, skip_s: float = 0.0, **shock_kw) -> dict:
    """a_w and VDV per axis, the dominant axis, A(8) and VDV for duration_s, the shock chain."""
    i0 = int(round(skip_s * rec.fs))
    axes = {}
    for ax, a in rec.axes.items():
        w = iso2631.SEAT_WEIGHTINGS[ax]
        aw = iso2631.weight(a - a.mean(), rec.fs, w)[i0:]
        if aw.size < 2:
            raise ExposureError(f"{rec.source}: --skip {skip_s:g} s leaves no samples")
        axes[ax] = {"weighting": w, "a_w": float(iso2631.rms(aw)), "vdv": iso2631.vdv(aw, rec.fs),
                    "k": HEALTH_FACTORS[ax]}
    t_meas = (rec.axes["z"].size - i0) / rec.fs
    dom_ax, dom = dominant({a: v["a_w"] for a, v in axes.items()})
    vdv_ax, vdv_dom = dominant({a: v["vdv"] for a, v in axes.items()})
    z = rec.axes["z"][i0:]
    sh = shocks(z, rec.fs, duration_s, **shock_kw)
    return {"source": rec.source, "fs_hz": rec.fs, "measured_s": t_meas, "duration_s": duration_s,
            "axes": axes, "dominant_axis": dom_ax, "a_w_dominant": dom, "a8": a8(dom, duration_s),
            "vdv_axis": vdv_ax, "vdv_measured": vdv_dom,
            "vdv_exposure": vdv_for_duration(vdv_dom, t_meas, duration_s), "shocks": sh.as_dict()}


def summary(exposures: list[dict], start_age: float = 20.0, years: int = 40, days_per_year: float = 240.0,
            sex: str = "male") -> dict:
    """Combined A(8), daily VDV, action/limit values, times to reach them and the caution zone,
    and the day's ISO 2631-5 dose over the records where it applies (Formula 5). Each exposure has
    a_w_dominant and duration_s, and (from a record) vdv_measured, measured_s and shocks."""
    a8_total = math.sqrt(math.fsum(e["a8"] ** 2 for e in exposures))
    total_s = math.fsum(e["duration_s"] for e in exposures)
    # the equivalent constant magnitude over the day's exposure time, for the times to reach
    a_eq = a8_total * math.sqrt(T0_S / total_s)
    out = {"a8": a8_total, "exposure_s": total_s, "a_w_equivalent": a_eq,
           "a8_action": A8_ACTION, "a8_limit": A8_LIMIT,
           "a8_zone": "above the limit value" if a8_total >= A8_LIMIT else
           "above the action value" if a8_total >= A8_ACTION else "below the action value",
           "time_to_a8_action_s": time_to_a8(A8_ACTION, a_eq), "time_to_a8_limit_s": time_to_a8(A8_LIMIT, a_eq),
           "hgcz_set": HGCZ_SET, "hgcz_other_set": HGCZ_OTHER,
           "hgcz_a8": zone(a8_total, *HGCZ_A8, "below the caution zone", "in the caution zone",
                           "above the caution zone (health risks likely)")}
    with_vdv = [e for e in exposures if "vdv_measured" in e]
    if with_vdv and len(with_vdv) == len(exposures):
        vdv_day = vdv_combined(e["vdv_exposure"] for e in exposures)
        # the day's VDV grows as (T/T_day)^(1/4): time to reach v from the whole day's rate
        out.update({"vdv": vdv_day, "vdv_action": VDV_ACTION, "vdv_limit": VDV_LIMIT,
                    "vdv_zone": "above the limit value" if vdv_day >= VDV_LIMIT else
                    "above the action value" if vdv_day >= VDV_ACTION else "below the action value",
                    "time_to_vdv_action_s": time_to_vdv(VDV_ACTION, vdv_day, total_s),
                    "time_to_vdv_limit_s": time_to_vdv(VDV_LIMIT, vdv_day, total_s),
                    "vdv8": vdv_for_duration(vdv_day, total_s, T0_S),
                    "hgcz_vdv": zone(vdv_day, *HGCZ_VDV, "below the caution zone", "in the caution zone",
                                     "above the caution zone (health risks likely)")})
    shocked = [e for e in exposures if e.get("shocks", {}).get("applies")]
    if shocked:
        dzd = daily_dose_combined([e["shocks"]["dz"] for e in shocked], [e["duration_s"] for e in shocked],
                                  [e["measured_s"] for e in shocked])
        sd = MZ[sex] * dzd
        r = stress_ratio(sd, start_age, years, days_per_year, sex)
        out["shocks"] = {"records": len(shocked), "dzd": dzd, "sd": sd, "r": r,
                         "probability": injury_probability(r, sex), "r_10_50_90_percent": RISK_R[sex]}
    return out
