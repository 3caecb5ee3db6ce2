"""`seatvib fit`: calibrate the occupant's parameters to measured or published frequency responses.

Any subset of the plant's 26 model parameters (and the two head-point offsets
``head_point_x``, ``head_point_z``, which move where ``head_ax``/``head_az`` are taken) is
fitted with ``scipy.optimize.least_squares`` (trust-region reflective, within bounds) to one or
more weighted targets, on the analytic frequency responses of `seatvib.frequency` at the
targets' frequencies.

Targets
-------
* ``iso5982``: ISO 5982:2001 Annex C, Table C.1 (column H), the mean seat-to-head vertical
  transmissibility of seated adults (49-93 kg, upright, no backrest, 0.5-20 Hz), the rational
  function `iso5982_mean` (modulus and phase), at log-spaced frequencies;
* ``am-band``: the normalised vertical apparent mass of Fairley & Griffin (1989, 60 subjects),
  fitted there by a single-degree-of-freedom model (fn = 5 Hz, damping ratio 0.475) plus a
  non-moving mass: `fairley_griffin` over the non-moving-mass fractions 0-0.28 spans the
  published band (normalised peak 1.32-1.49 at 4.1-4.3 Hz). The target is the band itself:
  inside it the residual is zero; the model is normalised by its own 0.5 Hz value;
* ``b1``: bar B1 of docs/controller.md for the default controller designed on the candidate (every
  one of the 21 closed-loop transmissibility peaks at least 2 dB, plus a margin, below the
  open-loop one; `ControllerBarTarget`, `seatvib.design`): zero residual when met;
* ``two-peaks[:QUANTITY]``: QUANTITY (default apparent_mass_x) keeps two local peaks below
  3 Hz, the second at least 1 % above the dips beside it (`TwoPeaksTarget`);
* ``QUANTITY=FILE.csv``: a user's measurement, columns ``frequency_hz,modulus,phase_deg``
  (a header line with these names, then one row per frequency, increasing, > 0), modulus in SI
  units, for one of `QUANTITIES`.

Residuals: for each target and frequency, ``log(|G| / |T|)`` (modulus, dimensionless: 0.02 is
2 %) and the wrapped phase difference in radians, each block scaled by ``sqrt(weight / n)`` so a
target's weight does not depend on how many frequencies it has. A band contributes only its
distance outside the band.

Validity: every candidate the optimiser evaluates is checked first (`check_params`, the rules
of the plant's own validation at fmi2ExitInitializationMode: finite, positive masses, inertias,
springs and dampers, the mass floor, a unit viscera axis, the inverted-pendulum conditions and
positive definite M and K); with ``validator="fmu"`` the plant FMU itself is asked (an instance
is reset and re-initialised with the candidate; a refusal at fmi2ExitInitializationMode rejects
it). A rejected candidate gets a large constant residual, so the optimiser backs off; the
number of rejections is reported, and the final set is checked again and refused if invalid.

Result: the fitted values with standard errors from the Jacobian at the solution
(``s^2 (J^T J)^-1``, s^2 the residual variance), the residual per target before and after, a
plot (`plot_fit`) and an SSP 1.0 .ssv (`seatvib.ssv.write_ssv`).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.optimize

from .frequency import LinearModel
from .interface import HEAD_POINT_PARAMETERS, PARAMETERS

# ---- the parameter table (units and validity rules, as the plant FMU declares them) ----------

PARAMETER_UNITS = {
    "m1": "kg", "m2": "kg", "m3": "kg", "J1": "kg.m2", "J2": "kg.m2",
    "d1x": "m", "d1z": "m", "nx": "m", "nz": "m", "hx": "m", "hz": "m", "vx": "m", "vz": "m",
    "ex": None, "ez": None,
    "kx": "N/m", "kz": "N/m", "ktheta": "N.m/rad", "kh": "N.m/rad", "kv": "N/m",
    "cx": "N.s/m", "cz": "N.s/m", "ctheta": "N.m.s/rad", "ch": "N.m.s/rad", "cv": "N.s/m",
    "g": "m/s2", "head_point_x": "m", "head_point_z": "m",
}
FITTABLE = list(PARAMETERS) + list(HEAD_POINT_PARAMETERS)
POSITIVE = ["m1", "m2", "m3", "J1", "J2", "kx", "kz", "ktheta", "kh", "kv",
            "cx", "cz", "ctheta", "ch", "cv"]
MIN_INERTIA = 1e-3  # the plant's plausibility floor for masses and inertias
AXIS_TOLERANCE = 1e-9

BAND_HZ = (0.5, 20.0)
DEFAULT_N_FREQ = 60  # log-spaced frequencies of the built-in targets


def check_params(p: dict) -> str | None:
    """None if the plant would accept the parameter set `p` at fmi2ExitInitializationMode,
    else the reason. The rules of the plant's validation (docs/model.md section 3, README "Numerics"),
    in its order."""
    for k in FITTABLE:
        v = p.get(k, 0.0)
        if not math.isfinite(v):
            return f"{k} = {v} is not finite"
    for k in POSITIVE:
        if p[k] <= 0.0:
            return f"{k} = {p[k]} must be > 0"
    for k in POSITIVE[:5]:
        if p[k] < MIN_INERTIA:
            return f"{k} = {p[k]} is below {MIN_INERTIA}"
    if p["g"] < 0.0:
        return f"g = {p['g']} must be >= 0"
    if abs(math.hypot(p["ex"], p["ez"]) - 1.0) > AXIS_TOLERANCE:
        return f"(ex, ez) = ({p['ex']}, {p['ez']}) is not a unit vector"
    sx = p["m1"] * p["d1z"] + p["m2"] * p["nz"] + p["m3"] * p["vz"]
    if p["ktheta"] + p["kh"] <= p["g"] * sx:
        return f"ktheta + kh = {p['ktheta'] + p['kh']} must exceed g Sx = {p['g'] * sx}"
    if p["kh"] <= p["g"] * p["m2"] * p["hz"]:
        return f"kh = {p['kh']} must exceed g m2 hz = {p['g'] * p['m2'] * p['hz']}"
    model = LinearModel.from_params(p)
    for name, mat in (("mass matrix M", model.M), ("stiffness matrix K", model.K)):
        try:
            np.linalg.cholesky(mat)
        except np.linalg.LinAlgError:
            return f"the {name} is not positive definite"
    return None


class FmuValidator:
    """Asks the plant FMU itself: one instance, reset and re-initialised per candidate; a
    refusal at fmi2ExitInitializationMode (fmi2Error) rejects the set. Use as a context
    manager, or call `close`."""

    def __init__(self, plant_fmu):
        from . import cosim

        self.slave = cosim.Slave(plant_fmu, "fit-validator", callbacks=None, logging_on=False)
        self.slave.instantiate()
        self.calls = 0

    def __call__(self, p: dict) -> str | None:
        from fmpy.fmi1 import FMICallException

        s = self.slave
        self.calls += 1
        s.fmu.reset()
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.set_values({k: float(v) for k, v in p.items() if k in s.vr})
        try:
            s.fmu.exitInitializationMode()
        except FMICallException as e:
            return f"the plant FMU refused it at fmi2ExitInitializationMode ({e})"
        return None

    def close(self):
        self.slave.terminate_on_free = False
        self.slave.free()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ---- quantities ------------------------------------------------------------------------------

# name -> (seat direction 0 xs 1 zs 2 thetas, channel of seatvib.frequency, apparent mass?, unit)
QUANTITIES = {
    "apparent_mass_z": (1, "seat_Fz", True, "kg"),
    "apparent_mass_x": (0, "seat_Fx", True, "kg"),
    "transmissibility_head_z": (1, "head_z", False, "1"),
    "transmissibility_head_x": (0, "head_x", False, "1"),
    "transmissibility_head_pitch": (2, "theta2", False, "1"),
    "cross_apparent_mass_xz": (1, "seat_Fx", True, "kg"),
}
QUANTITY_HELP = {
    "apparent_mass_z": "vertical force of the body on the seat per vertical seat acceleration",
    "apparent_mass_x": "fore-and-aft force per fore-and-aft seat acceleration",
    "transmissibility_head_z": "head-point vertical per seat vertical motion",
    "transmissibility_head_x": "head-point fore-and-aft per seat fore-and-aft motion",
    "transmissibility_head_pitch": "head pitch per seat pitch",
    "cross_apparent_mass_xz": "fore-and-aft force per vertical seat acceleration",
}


def response(model: LinearModel, quantity: str, f) -> np.ndarray:
    """Complex open-loop response of `quantity` (see QUANTITIES) at frequencies f (Hz)."""
    if quantity not in QUANTITIES:
        raise ValueError(f"unknown quantity {quantity!r}; one of {', '.join(QUANTITIES)}")
    j, channel, mass, _ = QUANTITIES[quantity]
    f = np.atleast_1d(np.asarray(f, dtype=float))
    out = model.transmissibility(f, j)[channel]
    if mass:
        out = out / (2 * math.pi * f) ** 2
    return out


# ---- built-in references -----------------------------------------------------------------------


def iso5982_mean(f) -> np.ndarray:
    """ISO 5982:2001 Annex C, Table C.1 column H: the mean seat-to-head vertical transmissibility
    H(s) = 275 P(s)/Q(s), s = j f (f in Hz)."""
    s = 1j * np.asarray(f, dtype=float)
    P = (s**2 + 13.16 * s + 149.65) * (s**2 + 4.24 * s + 38.0) * (s**2 + 3.62 * s + 9.83)
    Q = ((s**2 + 28.21 * s + 324) * (s**2 + 10.69 * s + 121) * (s**2 + 3.67 * s + 30.25)
         * (s**2 + 3.78 * s + 12.96))
    return 275 * P / Q


FG_FN_HZ = 5.0
FG_ZETA = 0.475
FG_FRACTIONS = (0.0, 0.28)  # non-moving mass fractions spanning the published peak band


def fairley_griffin(f, fraction: float, fn: float = FG_FN_HZ, zeta: float = FG_ZETA) -> np.ndarray:
    """Normalised vertical apparent mass of a single-DOF model (fn, zeta) plus a non-moving mass
    (`fraction` of the total), divided by the modulus of its value at 0.5 Hz."""
    def m(x):
        r = np.asarray(x, dtype=float) / fn
        sdof = (1 + 2j * zeta * r) / (1 - r**2 + 2j * zeta * r)
        return fraction + (1 - fraction) * sdof
    return m(f) / abs(m(0.5))


# ---- targets -----------------------------------------------------------------------------------


@dataclass
class Target:
    """One fit target: a quantity at frequencies `f`, either a complex curve `value` or a band
    (`mod_lo`..`mod_hi`, `phase_lo`..`phase_hi` in radians). `normalise_at`: the model is divided
    by the modulus of its own value at that frequency (a normalised measurement)."""

    name: str
    quantity: str
    f: np.ndarray
    value: np.ndarray | None = None
    mod_lo: np.ndarray | None = None
    mod_hi: np.ndarray | None = None
    phase_lo: np.ndarray | None = None
    phase_hi: np.ndarray | None = None
    weight: float = 1.0
    phase_weight: float = 1.0
    normalise_at: float | None = None

    @property
    def is_band(self) -> bool:
        return self.value is None

    @property
    def n_residuals(self) -> int:
        return 2 * len(self.f)

    def evaluate(self, model: LinearModel) -> np.ndarray:
        """The weighted residual vector of `model`."""
        return self.residuals(self.model_response(model))

    def misfit(self, model: LinearModel) -> dict:
        return self.deviation(self.model_response(model))

    def model_response(self, model: LinearModel) -> np.ndarray:
        g = response(model, self.quantity, self.f)
        if self.normalise_at is not None:
            g = g / abs(response(model, self.quantity, [self.normalise_at])[0])
        return g

    def residuals(self, g: np.ndarray) -> np.ndarray:
        """The weighted residual vector (modulus block, phase block) of the response g."""
        n = len(self.f)
        lm = np.log(np.abs(g))
        ph = np.angle(g)
        if self.is_band:
            rm = lm - np.clip(lm, np.log(self.mod_lo), np.log(self.mod_hi))
            # the phase band as an interval around its middle (wrapped)
            mid = 0.5 * (self.phase_lo + self.phase_hi)
            half = 0.5 * (self.phase_hi - self.phase_lo)
            d = np.angle(np.exp(1j * (ph - mid)))
            rp = d - np.clip(d, -half, half)
        else:
            rm = lm - np.log(np.abs(self.value))
            rp = np.angle(g / self.value)
        return np.concatenate([math.sqrt(self.weight / n) * rm,
                               math.sqrt(self.weight * self.phase_weight / n) * rp])

    def deviation(self, g: np.ndarray) -> dict:
        """Readable misfit of the response g: rms of |g| - |target| (target units; for a band the
        distance outside it), rms relative modulus error, rms phase error in degrees."""
        if self.is_band:
            a = np.abs(g)
            dm = a - np.clip(a, self.mod_lo, self.mod_hi)
            ref = np.clip(a, self.mod_lo, self.mod_hi)
            mid = 0.5 * (self.phase_lo + self.phase_hi)
            half = 0.5 * (self.phase_hi - self.phase_lo)
            d = np.angle(np.exp(1j * (np.angle(g) - mid)))
            dp = d - np.clip(d, -half, half)
        else:
            dm = np.abs(g) - np.abs(self.value)
            ref = np.abs(self.value)
            dp = np.angle(g / self.value)
        return {"rms_modulus": float(np.sqrt(np.mean(dm**2))),
                "rms_relative": float(np.sqrt(np.mean((dm / ref) ** 2))),
                "rms_phase_deg": float(np.degrees(np.sqrt(np.mean(dp**2))))}


def log_frequencies(n: int = DEFAULT_N_FREQ, band=BAND_HZ) -> np.ndarray:
    return np.geomspace(band[0], band[1], n)


def iso5982_target(weight: float = 1.0, n: int = DEFAULT_N_FREQ, phase_weight: float = 1.0) -> Target:
    """The ISO 5982 mean seat-to-head vertical transmissibility, 0.5-20 Hz, log-spaced."""
    f = log_frequencies(n)
    return Target("iso5982", "transmissibility_head_z", f, value=iso5982_mean(f), weight=weight,
                  phase_weight=phase_weight)


def apparent_mass_band_target(weight: float = 1.0, n: int = DEFAULT_N_FREQ,
                              fractions=FG_FRACTIONS, phase_weight: float = 1.0) -> Target:
    """The Fairley & Griffin normalised vertical apparent-mass band: at each frequency the range
    (modulus and phase) of `fairley_griffin` over the non-moving-mass fractions."""
    f = log_frequencies(n)
    curves = np.array([fairley_griffin(f, a) for a in np.linspace(fractions[0], fractions[1], 57)])
    mod, ph = np.abs(curves), np.angle(curves)
    return Target("am-band", "apparent_mass_z", f, mod_lo=mod.min(0), mod_hi=mod.max(0),
                  phase_lo=ph.min(0), phase_hi=ph.max(0), weight=weight, phase_weight=phase_weight,
                  normalise_at=0.5)


@dataclass
class ControllerBarTarget:
    """Bar B1 of docs/controller.md as a fit target (``b1``): the default controller design
    (`seatvib.design.rule_gain`, pole rule `scale`, `zeta`) on the candidate occupant must lower
    the peak of each of the 21 transmissibility channels by at least 2 dB. Residuals: per
    channel the excess of its change over ``-2 dB - margin_db`` (zero when met), in nepers,
    scaled by sqrt(weight / 21). Its misfit's ``rms_modulus`` is the worst channel's excess over
    the bar in dB (0 = met), ``worst_change_dB`` the worst change itself."""

    weight: float = 1.0
    margin_db: float = 0.3
    scale: float = 1.2
    zeta: float = 0.75
    name: str = "b1"
    quantity: str = "controller_b1"
    phase_weight: float = 0.0
    f: np.ndarray = field(default_factory=lambda: np.geomspace(0.2, 20.0, 300))
    normalise_at: float | None = None

    n_residuals = 21

    def changes(self, model: LinearModel) -> np.ndarray:
        from . import design

        return design.b1_changes(model, f=self.f, scale=self.scale, zeta=self.zeta)

    def evaluate(self, model: LinearModel) -> np.ndarray:
        from . import design

        try:
            ch = self.changes(model).ravel()
        except np.linalg.LinAlgError:
            return np.full(self.n_residuals, REJECTED_RESIDUAL)
        excess = np.maximum(0.0, ch - (design.B1_BAR_DB - self.margin_db)) / (20 / math.log(10))
        return math.sqrt(self.weight / self.n_residuals) * excess

    def misfit(self, model: LinearModel) -> dict:
        from . import design

        worst = float(self.changes(model).max())
        return {"rms_modulus": max(0.0, worst - design.B1_BAR_DB), "rms_relative": float("nan"),
                "rms_phase_deg": float("nan"), "worst_change_dB": worst}


@dataclass
class TwoPeaksTarget:
    """``two-peaks:QUANTITY`` (default apparent_mass_x): the modulus of QUANTITY must have two
    local peaks in ``band`` (default 0.3-3 Hz), the second at least ``margin`` (relative) above
    the dip on either side of it. The prominence of the second peak is the largest, over
    frequencies b after the highest peak, of min(rise to b from the lowest point since the
    highest peak, fall from b to the lowest point after b) / |G(b)|. Residual:
    sqrt(weight) * max(0, margin - prominence) (zero when met); its misfit's ``rms_modulus``
    is that shortfall, ``prominence`` and ``second_peak_Hz`` the values."""

    quantity: str = "apparent_mass_x"
    weight: float = 1.0
    margin: float = 0.01
    band: tuple = (0.3, 3.0)
    n: int = 300
    phase_weight: float = 0.0
    normalise_at: float | None = None

    n_residuals = 1

    @property
    def name(self) -> str:
        return f"two-peaks:{self.quantity}"

    @property
    def f(self) -> np.ndarray:
        return np.geomspace(self.band[0], self.band[1], self.n)

    def prominence(self, model: LinearModel) -> tuple[float, float]:
        f = self.f
        g = np.abs(response(model, self.quantity, f))
        i1 = int(np.argmax(g))
        if i1 >= len(g) - 2:
            return 0.0, float("nan")
        run_min = np.minimum.accumulate(g[i1:])[1:-1]           # lowest since the highest peak
        after_min = np.minimum.accumulate(g[::-1])[::-1][i1 + 1:-1]  # lowest from b on
        gb = g[i1 + 1:-1]
        v = np.minimum(gb - run_min, gb - after_min) / gb
        k = int(np.argmax(v))
        return float(v[k]), float(f[i1 + 1 + k])

    def evaluate(self, model: LinearModel) -> np.ndarray:
        return np.array([math.sqrt(self.weight) * max(0.0, self.margin - self.prominence(model)[0])])

    def misfit(self, model: LinearModel) -> dict:
        pr, fb = self.prominence(model)
        return {"rms_modulus": max(0.0, self.margin - pr), "rms_relative": float("nan"),
                "rms_phase_deg": float("nan"), "prominence": pr, "second_peak_Hz": fb}


class CsvError(ValueError):
    """A measurement file seatvib fit cannot use; the message names the file and line."""


CSV_COLUMNS = ("frequency_hz", "modulus", "phase_deg")


def read_measurement(path) -> tuple[np.ndarray, np.ndarray]:
    """(f, complex response) from a CSV with header columns frequency_hz, modulus, phase_deg
    (others ignored). Refuses, naming the line: a missing column, a non-number, NaN or
    infinity, a frequency <= 0 or not strictly increasing, a modulus <= 0, fewer than 2 rows."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as e:
        raise CsvError(f"{path}: cannot read: {e}") from e
    lines = text.splitlines()
    rows = list(csv.reader(lines))
    first = next((i for i, r in enumerate(rows) if any(c.strip() for c in r)), None)
    if first is None:
        raise CsvError(f"{path}: empty file (need a header {','.join(CSV_COLUMNS)})")
    header = [c.strip().lower() for c in rows[first]]
    missing = [c for c in CSV_COLUMNS if c not in header]
    if missing:
        raise CsvError(f"{path}, line {first + 1}: header {','.join(rows[first])!r} lacks column(s) "
                       f"{', '.join(missing)} (need {','.join(CSV_COLUMNS)})")
    idx = [header.index(c) for c in CSV_COLUMNS]
    f, mod, ph = [], [], []
    for i in range(first + 1, len(rows)):
        r = rows[i]
        line = i + 1
        if not any(c.strip() for c in r) or r[0].lstrip().startswith("#"):
            continue
        if len(r) < len(header):
            raise CsvError(f"{path}, line {line}: {len(r)} fields, the header has {len(header)}")
        vals = []
        for c, k in zip(CSV_COLUMNS, idx):
            raw = r[k].strip()
            try:
                v = float(raw)
            except ValueError:
                raise CsvError(f"{path}, line {line}: {c} = {raw!r} is not a number") from None
            if not math.isfinite(v):
                raise CsvError(f"{path}, line {line}: {c} = {raw!r} is not a finite number")
            vals.append(v)
        if vals[0] <= 0:
            raise CsvError(f"{path}, line {line}: frequency_hz = {vals[0]:g} must be > 0")
        if f and vals[0] <= f[-1]:
            raise CsvError(f"{path}, line {line}: frequency_hz = {vals[0]:g} is not above the previous "
                           f"{f[-1]:g} (frequencies must increase strictly)")
        if vals[1] <= 0:
            raise CsvError(f"{path}, line {line}: modulus = {vals[1]:g} must be > 0")
        f.append(vals[0])
        mod.append(vals[1])
        ph.append(vals[2])
    if len(f) < 2:
        raise CsvError(f"{path}: {len(f)} data row(s), need at least 2")
    f, mod, ph = np.array(f), np.array(mod), np.array(ph)
    return f, mod * np.exp(1j * np.radians(ph))


def write_measurement(path, f, value) -> Path:
    """Writes a response as the CSV `read_measurement` reads (phase in degrees)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_COLUMNS)
        for fk, g in zip(f, value):
            w.writerow([repr(float(fk)), repr(float(abs(g))), repr(float(np.degrees(np.angle(g))))])
    return path


def csv_target(quantity: str, path, weight: float = 1.0, phase_weight: float = 1.0) -> Target:
    if quantity not in QUANTITIES:
        raise ValueError(f"unknown quantity {quantity!r}; one of {', '.join(QUANTITIES)}")
    f, value = read_measurement(path)
    return Target(f"{quantity}={Path(path).name}", quantity, f, value=value, weight=weight,
                  phase_weight=phase_weight)


def keep_target(quantity: str, params: dict | None = None, weight: float = 1.0,
                n: int = DEFAULT_N_FREQ) -> Target:
    """Keep `quantity` as the start model (`params`, default the SPEC occupant) has it, 0.5-20
    Hz: a regularising target that stops a fit aimed at one direction from spoiling another
    (e.g. ``keep:apparent_mass_x`` keeps the two fore-aft apparent-mass peaks)."""
    f = log_frequencies(n)
    model = LinearModel.from_params(default_params() if params is None else params)
    return Target(f"keep:{quantity}", quantity, f, value=response(model, quantity, f), weight=weight)


def parse_target(spec: str, start: dict | None = None, phase_weight: float = 1.0) -> Target:
    """`iso5982`, `am-band`, `b1` (docs/controller.md bar B1 for the default controller designed on
    the candidate, `ControllerBarTarget`), `keep:QUANTITY` (its response in the start set
    `start`) or `QUANTITY=FILE.csv`, each optionally `@WEIGHT` or `@WEIGHT,PHASE_WEIGHT` (the phase
    residuals' weight relative to the modulus ones; default `phase_weight`)."""
    body, _, w = spec.rpartition("@") if "@" in spec else (spec, "", "")
    try:
        ws = [float(x) for x in w.split(",")] if w else []
    except ValueError:
        raise ValueError(f"target {spec!r}: expected @WEIGHT or @WEIGHT,PHASE_WEIGHT") from None
    weight = ws[0] if ws else 1.0
    pw = ws[1] if len(ws) > 1 else phase_weight
    if len(ws) > 2 or weight <= 0 or pw < 0 or not math.isfinite(weight + pw):
        raise ValueError(f"target {spec!r}: weight must be > 0 and the phase weight >= 0")
    t = _parse_body(body, spec, start, weight)
    if isinstance(t, Target):
        t.phase_weight = pw
    return t


def _parse_body(body: str, spec: str, start, weight: float) -> Target:
    if body == "iso5982":
        return iso5982_target(weight)
    if body in ("am-band", "fairley-griffin"):
        return apparent_mass_band_target(weight)
    if body == "b1":
        return ControllerBarTarget(weight=weight)
    if body.startswith("two-peaks"):
        q = body.partition(":")[2] or "apparent_mass_x"
        if q not in QUANTITIES:
            raise ValueError(f"target {spec!r}: unknown quantity {q!r}; one of {', '.join(QUANTITIES)}")
        return TwoPeaksTarget(quantity=q, weight=weight)
    if body.startswith("keep:"):
        return keep_target(body[5:], start, weight)
    q, eq, path = body.partition("=")
    if not eq:
        raise ValueError(f"target {spec!r}: expected iso5982, am-band, b1, keep:QUANTITY or QUANTITY=FILE.csv "
                         f"(QUANTITY one of {', '.join(QUANTITIES)})")
    return csv_target(q, path, weight)


# ---- the fit -------------------------------------------------------------------------------------


def default_bounds(name: str, start: float) -> tuple[float, float]:
    """Default search interval of a parameter: 1/5 to 5 times the start value for positive
    ones (masses, inertias, springs, dampers), +-0.15 m for the head point, start -+ 0.2 m for
    the other offsets, 5-15 m/s2 for g, [-1, 1] for a viscera-axis component."""
    if name in POSITIVE:
        return start / 5.0, start * 5.0
    if name in HEAD_POINT_PARAMETERS:
        return -0.15, 0.15
    if name in ("ex", "ez"):
        return -1.0, 1.0
    if name == "g":
        return 5.0, 15.0
    return start - 0.2, start + 0.2


@dataclass
class FitResult:
    names: list
    start: dict
    params: dict
    values: np.ndarray
    stderr: np.ndarray
    targets: list
    before: list
    after: list
    evaluations: int
    rejected: int
    success: bool
    message: str
    cost: float
    validator: str = "rules"
    extra: dict = field(default_factory=dict)

    def table(self) -> list[dict]:
        return [{"parameter": n, "unit": PARAMETER_UNITS.get(n) or "1", "start": self.start[n],
                 "fitted": float(v), "stderr": float(s),
                 "rel_stderr": float(s / abs(v)) if v != 0 else float("nan")}
                for n, v, s in zip(self.names, self.values, self.stderr)]

    def residual_table(self) -> list[dict]:
        rows = []
        for t, b, a in zip(self.targets, self.before, self.after):
            rows.append({"target": t.name, "quantity": t.quantity, "weight": t.weight,
                         "rms_modulus_before": b["rms_modulus"], "rms_modulus_after": a["rms_modulus"],
                         "rms_rel_after": a["rms_relative"], "rms_phase_deg_before": b["rms_phase_deg"],
                         "rms_phase_deg_after": a["rms_phase_deg"]})
        return rows


REJECTED_RESIDUAL = 10.0  # per entry, for a candidate the validation refuses


def _apply(params: dict, names, values) -> dict:
    """params with the fitted values set; fitting ex (ez) keeps the axis a unit vector by
    setting the other component to +sqrt(1 - ex^2) with the sign it had."""
    p = dict(params)
    for n, v in zip(names, values):
        p[n] = float(v)
    for a, b in (("ex", "ez"), ("ez", "ex")):
        if a in names:
            sign = 1.0 if params[b] >= 0 else -1.0
            p[b] = sign * math.sqrt(max(0.0, 1.0 - p[a] ** 2))
    return p


def fit(targets, names, start: dict | None = None, bounds: dict | None = None,
        validator=None, max_nfev: int = 2000, tol: float = 1e-12) -> FitResult:
    """Fits the parameters `names` (a subset of FITTABLE) to `targets` from `start` (default:
    SPEC defaults from python/src/seatvib/data/reference.json via the plant's start values; head point 0).
    `bounds`: {name: (lo, hi)} overriding `default_bounds`. `validator`: None (`check_params`,
    the plant's rules) or a callable p -> None | reason (e.g. `FmuValidator`)."""
    names = list(names)
    unknown = [n for n in names if n not in FITTABLE]
    if unknown:
        raise ValueError(f"cannot fit {unknown}: the plant's parameters are {', '.join(FITTABLE)}")
    if len(set(names)) != len(names):
        raise ValueError(f"a parameter is named twice in {names}")
    if "ex" in names and "ez" in names:
        raise ValueError("fit ex or ez, not both: the other follows from |(ex, ez)| = 1")
    if not names:
        raise ValueError("no parameters to fit")
    if not targets:
        raise ValueError("no targets")
    start = dict(default_params() if start is None else start)
    for k in HEAD_POINT_PARAMETERS:
        start.setdefault(k, 0.0)
    check = validator or check_params
    reason = check(start)
    if reason:
        raise ValueError(f"the start parameter set is invalid: {reason}")
    lo, hi = [], []
    for n in names:
        a, b = (bounds or {}).get(n, default_bounds(n, start[n]))
        if not a < b:
            raise ValueError(f"bounds of {n}: {a} is not below {b}")
        if not a <= start[n] <= b:
            raise ValueError(f"{n}: start value {start[n]} is outside its bounds [{a}, {b}]")
        lo.append(a)
        hi.append(b)
    # scaled variables: value = x * scale
    scale = np.array([abs(start[n]) if start[n] != 0 else max(abs(a), abs(b)) / 10
                      for n, a, b in zip(names, lo, hi)])
    x0 = np.array([start[n] for n in names]) / scale
    lb, ub = np.array(lo) / scale, np.array(hi) / scale
    x0 = np.clip(x0, lb, ub)
    m_res = sum(t.n_residuals for t in targets)
    counters = {"evaluations": 0, "rejected": 0}

    def residuals(x):
        counters["evaluations"] += 1
        p = _apply(start, names, x * scale)
        if check(p) is not None:
            counters["rejected"] += 1
            return np.full(m_res, REJECTED_RESIDUAL)
        model = LinearModel.from_params(p)
        return np.concatenate([t.evaluate(model) for t in targets])

    model0 = LinearModel.from_params(start)
    before = [t.misfit(model0) for t in targets]
    res = scipy.optimize.least_squares(residuals, x0, bounds=(lb, ub), method="trf",
                                       x_scale="jac", ftol=tol, xtol=tol, gtol=tol,
                                       max_nfev=max_nfev)
    params = _apply(start, names, res.x * scale)
    reason = check(params)
    if reason:
        raise RuntimeError(f"the fitted parameter set is invalid: {reason}")
    model = LinearModel.from_params(params)
    after = [t.misfit(model) for t in targets]
    se = standard_errors(res.jac, res.fun, res.active_mask) * scale
    return FitResult(names, start, params, res.x * scale, se, list(targets), before, after,
                     counters["evaluations"], counters["rejected"], bool(res.success), res.message,
                     float(res.cost), "fmu" if isinstance(validator, FmuValidator) else "rules")


def standard_errors(J: np.ndarray, r: np.ndarray, active=None) -> np.ndarray:
    """Standard errors of the (scaled) fitted variables from the Jacobian J of the residuals r
    at the solution: sqrt(diag(s^2 (J^T J)^-1)), s^2 = |r|^2 / (m - n), over the variables not
    held at a bound (`active` != 0: reported as nan); a variable the targets do not determine
    (a zero or dependent column of J) gets inf."""
    n = J.shape[1]
    free = np.ones(n, bool) if active is None else np.asarray(active) == 0
    se = np.full(n, np.nan)
    if not free.any():
        return se
    Jf = J[:, free]
    s2 = float(r @ r) / max(J.shape[0] - int(free.sum()), 1)
    u, sv, vt = np.linalg.svd(Jf, full_matrices=False)
    ok = sv > sv[0] * 1e-10 if sv.size and sv[0] > 0 else np.zeros_like(sv, bool)
    var = np.sum((vt[ok].T / sv[ok]) ** 2, axis=1) * s2
    # a direction left out (singular) makes every variable it touches undetermined
    if (~ok).any():
        bad = np.any(np.abs(vt[~ok]) > 1e-6, axis=0)
        var[bad] = np.inf
    se[free] = np.sqrt(var)
    return se


def default_params() -> dict:
    """The SPEC default occupant (python/src/seatvib/data/reference.json's parameters, which equal the plant
    FMU's start values) with the head point at G2."""
    import json

    from .frequency import DEFAULT_REFERENCE

    p = dict(json.loads(Path(DEFAULT_REFERENCE).read_text())["parameters"])
    p = {k: float(p[k]) for k in PARAMETERS}
    p.update({k: 0.0 for k in HEAD_POINT_PARAMETERS})
    return p


# ---- summaries used by the README, the CLI and the tests ----------------------------------------


def iso_summary(params: dict, n: int = 200) -> dict:
    """ISO 5982 comparison of the head-point vertical transmissibility: rms |H| deviation over
    0.5-20 Hz (n log-spaced frequencies), |H| at 4 and 5 Hz, and the peak."""
    model = LinearModel.from_params(params)
    f = log_frequencies(n)
    h = np.abs(response(model, "transmissibility_head_z", f))
    iso = np.abs(iso5982_mean(f))
    h45 = np.abs(response(model, "transmissibility_head_z", [4.0, 5.0]))
    fp, hp = model.peak(lambda x: abs(response(model, "transmissibility_head_z", [x])[0]), 1.0, 20.0)
    return {"rms": float(np.sqrt(np.mean((h - iso) ** 2))), "H4": float(h45[0]), "H5": float(h45[1]),
            "peak": hp, "peak_f_Hz": fp}


def apparent_mass_summary(params: dict) -> dict:
    """Normalised vertical apparent-mass peak (by its 0.5 Hz value) and the fore-aft apparent
    mass peaks below 3 Hz."""
    model = LinearModel.from_params(params)
    m05 = abs(model.apparent_mass([0.5], 1)[0])
    fz, vz = model.peak(lambda x: abs(model.apparent_mass([x], 1)[0]) / m05, 1.0, 20.0)
    xpeaks = model.local_peaks(lambda x: abs(model.apparent_mass([x], 0)[0]), 0.3, 20.0)
    return {"am_z_peak": vz, "am_z_peak_f_Hz": fz,
            "am_x_peaks_below_3Hz": [(f, v) for f, v in xpeaks if f < 3.0]}


# ---- plot -----------------------------------------------------------------------------------------


def plot_fit(path, result: FitResult) -> Path:
    """Modulus and phase of each target: the target (curve or band), the model before and
    after the fit."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = [t for t in result.targets if isinstance(t, Target)]
    n = len(curves)
    fig, axes = plt.subplots(2, n, figsize=(5.2 * n, 6.4), squeeze=False, sharex="col")
    m0 = LinearModel.from_params(result.start)
    m1 = LinearModel.from_params(result.params)
    for k, t in enumerate(curves):
        f = np.geomspace(t.f[0], t.f[-1], 300)
        tt = Target(t.name, t.quantity, f, normalise_at=t.normalise_at)
        g0, g1 = tt.model_response(m0), tt.model_response(m1)
        am, ap = axes[0, k], axes[1, k]
        if t.is_band:
            am.fill_between(t.f, t.mod_lo, t.mod_hi, color="0.8", label="target band")
            ap.fill_between(t.f, np.degrees(t.phase_lo), np.degrees(t.phase_hi), color="0.8")
        else:
            am.plot(t.f, np.abs(t.value), "ko", ms=3, label="target")
            ap.plot(t.f, np.degrees(np.angle(t.value)), "ko", ms=3)
        am.plot(f, np.abs(g0), "C0--", label="before")
        am.plot(f, np.abs(g1), "C3-", label="after")
        ap.plot(f, np.degrees(np.angle(g0)), "C0--")
        ap.plot(f, np.degrees(np.angle(g1)), "C3-")
        unit = QUANTITIES[t.quantity][3]
        norm = " (normalised)" if t.normalise_at else ""
        am.set_title(f"{t.name}: {t.quantity}{norm}", fontsize=9)
        am.set_ylabel(f"modulus [{unit if not t.normalise_at else '1'}]")
        ap.set_ylabel("phase [deg]")
        ap.set_xlabel("frequency [Hz]")
        for a in (am, ap):
            a.set_xscale("log")
            a.grid(True, which="both", alpha=0.3)
        am.legend(fontsize=8)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_presets(path, presets: dict) -> Path:
    """The README figure: |H| and phase of the head-point vertical transmissibility against the
    ISO 5982 mean, and the normalised vertical apparent mass against the Fairley & Griffin band,
    for each preset ({label: params})."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f = np.geomspace(0.5, 20, 300)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    iso = iso5982_mean(f)
    ax[0].plot(f, np.abs(iso), "k-", lw=2.5, label="ISO 5982 mean")
    ax[1].plot(f, np.degrees(np.angle(iso)), "k-", lw=2.5)
    band = apparent_mass_band_target(n=300)
    ax[2].fill_between(band.f, band.mod_lo, band.mod_hi, color="0.8", label="Fairley & Griffin band")
    for k, (label, p) in enumerate(presets.items()):
        m = LinearModel.from_params(p)
        h = response(m, "transmissibility_head_z", f)
        s = iso_summary(p)
        ax[0].plot(f, np.abs(h), f"C{k}-", label=f"{label} (rms {s['rms']:.3f})")
        ax[1].plot(f, np.degrees(np.angle(h)), f"C{k}-")
        ax[2].plot(band.f, np.abs(band.model_response(m)), f"C{k}-", label=label)
    ax[0].set_ylabel("|head_z / seat_z|")
    ax[1].set_ylabel("phase [deg]")
    ax[2].set_ylabel("apparent mass / value at 0.5 Hz")
    for a, title in zip(ax, ("seat-to-head vertical transmissibility", "its phase",
                             "normalised vertical apparent mass")):
        a.set_xscale("log")
        a.set_xlabel("frequency [Hz]")
        a.set_title(title, fontsize=10)
        a.grid(True, which="both", alpha=0.3)
    ax[0].legend(fontsize=8)
    ax[2].legend(fontsize=8)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
