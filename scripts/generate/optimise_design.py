"""Offline design of the controller's `pole_mode = optimised` gain (issue 15, part 2).

The gain K (3 x 10, the law u = -Kp (q - T ub) - Kv q' of docs/controller.md section 2) is chosen
by minimising the ISO 2631-1 weighted accelerations of bar B6 in the frequency domain, subject
to the actuator limits of bar B7, on the default occupant (seatvib/data/reference.json):

- Road: ISO 8608 class C (Gd(n0) = 256e-6 m3, n0 = 0.1 cycles/m, waviness 2) at 20 m/s over
  the generator's band n = 0.011 .. 2.83 cycles/m, temporal PSD Gd(f / v) / v.
- Quarter car (the QuarterCarSeat FMU's defaults, one way: the seat load does not act on it):
  tyre 200 kN/m, unsprung 40 kg, suspension 20 kN/m and 1.5 kN s/m, sprung 300 kg, seat frame
  10 kg on a 1e6 N/m, 2000 N s/m mount; the seat vertical displacement zs per unit road height
  is the exact transfer function of that chain.
- Occupant: the exact continuous closed loop X(s) = (sI - A + Bu K)^-1 (Bw [e_z; s e_z] +
  Bu Kp T e_z) (seatvib.frequency.LinearModel.channels gives every output).
- Cost: the sum over the five B6 channels (seat contact Wk / Wd, head Wk / Wd / We) of
  log(a_w closed / a_w open), a_w^2 = integral |W(f)|^2 |H(f)|^2 G_zs(f) df (0.1-80 Hz).
- Constraints (B7 and a peak proxy): sigma(Fz) <= FZ_SIGMA_MAX (750 N / 3.75: the time-domain
  peak of 28 s at 1 kHz is 3.3-3.6 sigma on seeds 0-9), sigma(Fx) <= 20 N / 4.5,
  sigma(My) <= 10 N m / 4.5, sigma(z1 - zs) <= 8.5 mm / 3.75, every closed-loop pole with
  Re < -0.5 1/s, on 60 occupants of bar B9's population (gain fixed) Re < -0.3 1/s, and bar B1 (every one of the 21 seat-to-output peaks over 0.2-20 Hz at least
  2.3 dB below open loop) as a penalty.
- Start: the diagonal skyhook damper of docs/controller.md section 5 (Kp = 0, Kv = diag(564, 2285,
  72.5) on x1', z1', theta1'), which is a gain of this form. B8 (static seat-to-body gain = T)
  holds for every K of this form.

Run: `.venv/bin/python scripts/generate/optimise_design.py` (about 5 minutes) prints the design, its
frequency-domain B6/B7 numbers, the Pareto front against the sigma(Fz) bound (`--pareto`) and
the Rust constant to paste into crates/control/src/optimised.rs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import scipy.optimize

ROOT = Path(__file__).resolve().parents[2]

from seatvib.frequency import T_MAP, LinearModel  # noqa: E402
from seatvib.iso2631 import weighting_magnitude  # noqa: E402

SPEED = 20.0
GD_N0, N0 = 256e-6, 0.1
N_MIN, N_MAX = 0.011, 2.83
QUARTER_CAR = dict(ms=300.0, mu=40.0, ks=20e3, cs=1.5e3, kt=200e3, mseat=10.0, kseat=1e6, cseat=2e3)
SKYHOOK = np.zeros((3, 10))
SKYHOOK[0, 5], SKYHOOK[1, 6], SKYHOOK[2, 7] = 564.0, 2285.0, 72.5
# (key, output channel, weighting)
B6 = [("seat_z", "z1_ddot", "Wk"), ("seat_x", "x1_ddot", "Wd"), ("head_z", "head_az", "Wk"),
      ("head_x", "head_ax", "Wd"), ("head_pitch", "theta2_ddot", "We")]
PEAK_FACTOR = 3.75
FZ_SIGMA_MAX = 750.0 / PEAK_FACTOR
STROKE_SIGMA_MAX = 8.5e-3 / PEAK_FACTOR
FX_SIGMA_MAX, MY_SIGMA_MAX = 20.0 / 4.5, 10.0 / 4.5
B1_MARGIN_DB = 2.3
MIN_DECAY = 0.5
POPULATION, POPULATION_DECAY = 60, 0.3


def seat_psd(f: np.ndarray) -> np.ndarray:
    """One-sided PSD of the seat vertical displacement zs (m^2/Hz) on the class-C road."""
    q = QUARTER_CAR
    M = np.diag([q["mu"], q["ms"], q["mseat"]])
    K = np.array([[q["kt"] + q["ks"], -q["ks"], 0], [-q["ks"], q["ks"] + q["kseat"], -q["kseat"]],
                  [0, -q["kseat"], q["kseat"]]])
    C = np.array([[q["cs"], -q["cs"], 0], [-q["cs"], q["cs"] + q["cseat"], -q["cseat"]],
                  [0, -q["cseat"], q["cseat"]]])
    s = 2j * np.pi * f
    Z = s[:, None, None] ** 2 * M + s[:, None, None] * C + K
    rhs = np.zeros((len(f), 3, 1))
    rhs[:, 0, 0] = q["kt"]
    H = np.linalg.solve(Z, rhs)[:, 2, 0]
    n = f / SPEED
    road = np.where((n >= N_MIN) & (n <= N_MAX), GD_N0 * (N0 / n) ** 2 / SPEED, 0.0)
    return np.abs(H) ** 2 * road


def population(base: dict, n: int = POPULATION, seed: int = 0) -> list:
    """(A, Bu) of `n` occupants around `base` (bar B9: masses and inertias x0.8-1.2, every
    spring and damper x0.7-1.3; seed 0, not the tests' seed)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        p = dict(base)
        for k in ("m1", "m2", "m3", "J1", "J2"):
            p[k] *= rng.uniform(0.8, 1.2)
        for k in ("kx", "kz", "ktheta", "kh", "kv", "cx", "cz", "ctheta", "ch", "cv"):
            p[k] *= rng.uniform(0.7, 1.3)
        m = LinearModel.from_params(p)
        out.append((m.A, m.Bu))
    return out


class Problem:
    """The frequency-domain B6/B7 evaluation of a gain on the default occupant."""

    def __init__(self, nf: int = 800):
        self.model = LinearModel.from_reference()
        self.f = np.geomspace(0.1, 80.0, nf)
        df = np.gradient(self.f)
        self.dg = seat_psd(self.f) * df  # PSD x df: sum(|H|^2 dg) = variance
        self.w2 = {w: weighting_magnitude(w, self.f) ** 2 for w in ("Wk", "Wd", "We")}
        self.fb1 = np.geomspace(0.2, 20.0, 800)
        self.open = self.evaluate(None)
        self.b1_open = self.peaks(None)
        self.population = population(self.model.params)

    def states(self, gain, f, direction: int) -> np.ndarray:
        """X (nf, 10) per unit seat displacement in `direction`, by the eigen-decomposition of
        the closed loop: X = V diag(1 / (s - lambda)) V^-1 (b0 + s b1)."""
        m = self.model
        A = m.A if gain is None else m.A - m.Bu @ gain
        e = np.zeros(3)
        e[direction] = 1.0
        b0 = m.Bw[:, direction].copy()
        if gain is not None:
            b0 += m.Bu @ (gain[:, :5] @ (T_MAP @ e))
        b1 = m.Bw[:, 3 + direction]
        lam, V = np.linalg.eig(A)
        c0, c1 = np.linalg.solve(V, b0), np.linalg.solve(V, b1)
        s = 2j * np.pi * f[:, None]
        return ((c0[None] + s * c1[None]) / (s - lam[None])) @ V.T

    def evaluate(self, gain) -> dict:
        X = self.states(gain, self.f, 1)
        s = 2j * np.pi * self.f
        p = self.model.params
        qdd = s[:, None] * X[:, 5:]
        sig = {"z1_ddot": qdd[:, 1], "x1_ddot": qdd[:, 0], "theta2_ddot": qdd[:, 3],
               "head_ax": qdd[:, 0] + p["nz"] * qdd[:, 2] + p["hz"] * qdd[:, 3],
               "head_az": qdd[:, 1] - p["nx"] * qdd[:, 2] - p["hx"] * qdd[:, 3]}
        out = {key: float(np.sqrt(np.sum(np.abs(sig[name]) ** 2 * self.w2[w] * self.dg)))
               for key, name, w in B6}
        u = np.zeros((len(self.f), 3), dtype=complex)
        if gain is not None:
            u = -(X @ gain.T) + gain[:, 1][None, :]  # Kp T e_z = column z1 of Kp
        for i, name in enumerate(("Fx", "Fz", "My")):
            out[name] = float(np.sqrt(np.sum(np.abs(u[:, i]) ** 2 * self.dg)))
        out["stroke"] = float(np.sqrt(np.sum(np.abs(X[:, 1] - 1.0) ** 2 * self.dg)))
        return out

    def peaks(self, gain) -> np.ndarray:
        """(21,) peak transmissibilities over 0.2-20 Hz: inputs xs, zs, thetas; outputs the five
        DOFs and the head accelerations per seat acceleration (= head displacement per seat
        displacement; docs/controller.md B1)."""
        p = self.model.params
        H = np.array([[1.0, 0.0, p["nz"], p["hz"], 0.0], [0.0, 1.0, -p["nx"], -p["hx"], 0.0]])
        out = []
        for j in range(3):
            q = self.states(gain, self.fb1, j)[:, :5]
            out.append(np.abs(q).max(axis=0))
            out.append(np.abs(q @ H.T).max(axis=0))
        return np.concatenate(out)

    def b1_db(self, gain) -> np.ndarray:
        return 20 * np.log10(self.peaks(gain) / self.b1_open)

    def reductions(self, ev: dict) -> dict:
        return {key: ev[key] / self.open[key] - 1.0 for key, _, _ in B6}


def pack(gain: np.ndarray) -> np.ndarray:
    return gain.ravel() / SCALE.ravel()


def unpack(x: np.ndarray) -> np.ndarray:
    return x.reshape(3, 10) * SCALE


# parameter scaling: a unit step of x changes a gain entry by about its typical size
SCALE = np.array([[500.0] * 5 + [100.0] * 5, [3000.0] * 5 + [500.0] * 5, [50.0] * 5 + [10.0] * 5])


def cost(x, prob: Problem, fz_sigma_max: float, weights=None) -> float:
    gain = unpack(x)
    poles = np.linalg.eigvals(prob.model.A - prob.model.Bu @ gain)
    worst = poles.real.max()
    if worst > -MIN_DECAY:
        return 1e3 + 1e2 * (worst + MIN_DECAY)
    ev = prob.evaluate(gain)
    weights = weights or {key: 1.0 for key, _, _ in B6}
    j = sum(weights[key] * np.log(ev[key] / prob.open[key]) for key, _, _ in B6)
    pen = 0.0
    for value, bound in ((ev["Fz"], fz_sigma_max), (ev["Fx"], FX_SIGMA_MAX), (ev["My"], MY_SIGMA_MAX),
                         (ev["stroke"], STROKE_SIGMA_MAX)):
        pen += max(0.0, value / bound - 1.0) ** 2
    robust = max(np.linalg.eigvals(a - bu @ gain).real.max() for a, bu in prob.population)
    pen += max(0.0, robust + POPULATION_DECAY) ** 2
    b1 = prob.b1_db(gain)
    pen += np.sum(np.maximum(0.0, b1 + B1_MARGIN_DB) ** 2) * 0.01
    return float(j + 1e3 * pen)


def optimise(prob: Problem, fz_sigma_max: float, start: np.ndarray, iters: int = 300) -> np.ndarray:
    """L-BFGS-B on the penalised cost (finite-difference gradients; about 15000 evaluations,
    5 minutes, for iters = 300)."""
    res = scipy.optimize.minimize(cost, pack(start), args=(prob, fz_sigma_max), method="L-BFGS-B",
                                  options={"maxiter": iters, "eps": 1e-6})
    return unpack(res.x)


def report(prob: Problem, name: str, gain) -> str:
    ev = prob.evaluate(gain)
    red = prob.reductions(ev)
    b1 = prob.b1_db(gain)
    cells = " ".join(f"{key} {100 * r:+.1f}%" for key, r in red.items())
    return (f"{name:10} {cells} | sigma Fz {ev['Fz']:.1f} N Fx {ev['Fx']:.2f} N My {ev['My']:.2f} N m "
            f"stroke {1e3 * ev['stroke']:.2f} mm | B1 worst {b1.max():+.2f} dB | B9 sample: "
            f"largest Re {max(np.linalg.eigvals(a - bu @ gain).real.max() for a, bu in prob.population):+.3f}")


def rust_constant(gain) -> str:
    rows = []
    for r in range(3):
        rows.append("    " + ", ".join(f"{v:.9e}" for v in gain[r]) + ",")
    return "pub const OPTIMISED_GAIN: [f64; 30] = [\n" + "\n".join(rows) + "\n];"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fz-sigma", type=float, default=FZ_SIGMA_MAX, help="bound on sigma(Fz), N")
    ap.add_argument("--pareto", action="store_true", help="also sweep the sigma(Fz) bound")
    ap.add_argument("--out", type=Path, default=ROOT / "build" / "results" / "optimised_gain.txt")
    args = ap.parse_args()
    prob = Problem()
    print("open loop a_w (frequency domain): " + ", ".join(f"{k} {prob.open[k]:.3f}" for k, _, _ in B6))
    print(report(prob, "skyhook", SKYHOOK))
    gain = optimise(prob, args.fz_sigma, SKYHOOK)
    print(report(prob, "optimised", gain))
    poles = np.linalg.eigvals(prob.model.A - prob.model.Bu @ gain)
    poles = poles[np.argsort(np.abs(poles))]
    print("closed-loop poles:", " ".join(f"{p.real:.4f}{p.imag:+.4f}j" for p in poles))
    text = rust_constant(gain)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text + "\n")
    np.save(args.out.with_suffix(".npy"), gain)
    if args.pareto:
        print("Pareto front (bound on sigma Fz -> reductions):")
        g = gain
        for bound in (180.0, 190.0, 200.0, 210.0, 220.0, 240.0):
            g = optimise(prob, bound, g, iters=60)
            print(f"  sigma Fz <= {bound:5.0f} N: " + report(prob, "", g))
    return 0


if __name__ == "__main__":
    sys.exit(main())
