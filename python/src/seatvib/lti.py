"""Independent frequency-domain reference for the controller and the closed loop (numpy/scipy):
the reference LTI model of the tests and of the generators in scripts/generate/.

Everything here is computed from the reference data (`seatvib/data/reference.json`, provenance
tests/data/README.md) (A, Bu, Bw, M, K, C and the
parameters) and from a gain matrix K = [Kp Kv] (3 x 10) that the caller supplies (usually the one
the controller FMU reports), never from the project's Rust code.

Conventions (docs/controller.md sections 2 and 5):
- state x = [q; q'], q = [x1 z1 theta1 theta2 s3]; seat w = [ub; ub'], ub = [xs zs thetas].
- law u = -Kp (q - T ub) - Kv q' = -K x + Kp T ub, so the closed loop is
      x' = (A - Bu K) x + (Bw + Bu Kp T [I 0]) w.
- the seven "outputs" of a seat-to-body channel: the five DOFs q and the linearised head-centre
  accelerations head-x = x1 + nz theta1 + hz theta2, head-z = z1 - nx theta1 - hx theta2 (second
  derivatives). Transmissibility: q per unit seat displacement; head acceleration per unit seat
  acceleration (which equals head displacement per unit seat displacement).
- seat input j moves with a consistent rate: w = [e_j; s e_j] in the frequency domain.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from . import design
from .resources import REFERENCE_JSON

SEAT = ["xs", "zs", "thetas"]
DOFS = ["x1", "z1", "theta1", "theta2", "s3"]
OUTPUTS7 = DOFS + ["head_ax", "head_az"]
# rigid-seat map: rows x1 z1 theta1 theta2 s3, columns xs zs thetas
T = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], [0, 0, 0]], dtype=float)
E_POS = np.hstack([np.eye(3), np.zeros((3, 3))])  # ub = E_POS w
BAND_HZ = (0.2, 20.0)


@dataclass
class Lti:
    A: np.ndarray
    Bu: np.ndarray
    Bw: np.ndarray
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    p: dict
    data: dict

    # ---- structure -------------------------------------------------------------------------
    @property
    def H(self) -> np.ndarray:
        """(2, 5) linearised head-centre position rows (x and z) in terms of q."""
        p = self.p
        return np.array(
            [[1.0, 0.0, p["nz"], p["hz"], 0.0], [0.0, 1.0, -p["nx"], -p["hx"], 0.0]]
        )

    @property
    def S(self) -> np.ndarray:
        s = np.zeros((5, 3))
        s[0, 0] = s[1, 1] = s[2, 2] = 1.0
        return s

    def closed_loop(self, gain) -> tuple[np.ndarray, np.ndarray]:
        """(Acl, Bcl) of x' = Acl x + Bcl w for u = -K x + Kp T ub (open loop for gain None)."""
        if gain is None:
            return self.A.copy(), self.Bw.copy()
        gain = np.asarray(gain, dtype=float)
        return self.A - self.Bu @ gain, self.Bw + self.Bu @ gain[:, :5] @ T @ E_POS

    def undamped_natural_frequencies(self) -> np.ndarray:
        w2 = scipy.linalg.eigh(self.K, self.M, eigvals_only=True)
        return np.sqrt(np.sort(w2)) / (2 * np.pi)

    def open_loop_upper_poles(self) -> np.ndarray:
        lam = np.linalg.eigvals(self.A)
        up = lam[lam.imag > 0]
        return up[np.argsort(np.abs(up))]

    # ---- continuous frequency response ---------------------------------------------------------
    def response(self, gain, f_hz) -> np.ndarray:
        """(nf, 7, 3) complex: outputs OUTPUTS7 per unit seat displacement of each seat input,
        the head rows as accelerations (m/s^2 per m or rad of seat displacement)."""
        Acl, Bcl = self.closed_loop(gain)
        f_hz = np.atleast_1d(np.asarray(f_hz, dtype=float))
        out = np.empty((len(f_hz), 7, 3), dtype=complex)
        eye = np.eye(10)
        for k, f in enumerate(f_hz):
            s = 2j * np.pi * f
            Wm = np.vstack([np.eye(3), s * np.eye(3)])
            rhs = Bcl @ Wm
            X = np.linalg.solve(s * eye - Acl, rhs)
            qdd = (Acl @ X + rhs)[5:]
            out[k, :5] = X[:5]
            out[k, 5:] = self.H @ qdd
        return out

    def transmissibility(self, gain, f_hz) -> np.ndarray:
        """(nf, 7, 3) magnitudes: DOF per seat displacement, head acceleration per seat
        acceleration (the head rows divided by omega^2)."""
        r = self.response(gain, f_hz)
        w2 = (2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))) ** 2
        mag = np.abs(r)
        mag[:, 5:] /= w2[:, None, None]
        return mag

    def static_gain(self, gain) -> np.ndarray:
        """(5, 3): steady-state q per unit constant seat displacement (rates zero)."""
        Acl, Bcl = self.closed_loop(gain)
        return np.linalg.solve(-Acl, Bcl @ np.vstack([np.eye(3), np.zeros((3, 3))]))[:5]

    # ---- the sampled loop (what an FMI master with step h realises) ----------------------------
    def zoh(self, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Exact zero-order-hold discretisation: (Ad, Bwd, Bud)."""
        n = 10
        aug = np.zeros((19, 19))
        aug[:n, :n] = self.A
        aug[:n, n : n + 6] = self.Bw
        aug[:n, n + 6 :] = self.Bu
        e = scipy.linalg.expm(aug * h)
        return e[:n, :n], e[:n, n : n + 6], e[:n, n + 6 :]

    def discrete_response(self, gain, f_hz, h: float, delay: int = 0,
                          acc_inputs: str = "current") -> np.ndarray:
        """(nf, 7, 3) complex steady-state amplitudes of the SAMPLED sequences of a master loop
        with step h, seat w_k = Re(W e^{j w t_k}) with W = [e_j; j w e_j] (position and rate
        sampled consistently at t_k and held over the step, as the plant FMU does).

        delay = 0: Gauss-Seidel order (u_k = -K x_k + Kp T ub_k applied over step k);
        delay = 1: Jacobi order (u_{k-1} applied over step k, as a parallel master does).
        Head rows: acc_inputs = "current": the acceleration output at t_k evaluated with the
        inputs of step k, H [A x_k + Bw w_k + Bu u_k]_(5:) (what a master reads after setting
        the inputs of step k); "previous": evaluated at t_k with the inputs still held from
        step k-1, H [A x_k + Bw w_{k-1} + Bu u_{k-1}]_(5:) (what a master reads right after
        the step, before setting new inputs)."""
        Ad, Bwd, Bud = self.zoh(h)
        gain = np.zeros((3, 10)) if gain is None else np.asarray(gain, dtype=float)
        Kp_T = gain[:, :5] @ T
        f_hz = np.atleast_1d(np.asarray(f_hz, dtype=float))
        out = np.empty((len(f_hz), 7, 3), dtype=complex)
        for k, f in enumerate(f_hz):
            w = 2 * np.pi * f
            z = np.exp(1j * w * h)
            Wm = np.vstack([np.eye(3), 1j * w * np.eye(3)])
            d = z ** (-delay)
            # z X = Ad X + Bwd W + Bud d U,  U = -K X + Kp T Ub
            lhs = z * np.eye(10) - Ad + d * Bud @ gain
            X = np.linalg.solve(lhs, Bwd @ Wm + d * Bud @ Kp_T @ E_POS @ Wm)
            U = d * (-gain @ X + Kp_T @ E_POS @ Wm)  # the force applied over step k
            held = 1.0 if acc_inputs == "current" else 1.0 / z
            qdd = (self.A @ X + held * (self.Bw @ Wm + self.Bu @ U))[5:]
            out[k, :5] = X[:5]
            out[k, 5:] = self.H @ qdd
        return out

    def discrete_poles(self, gain, h: float) -> np.ndarray:
        """Eigenvalues of the Gauss-Seidel sampled closed loop x_{k+1} = (Ad - Bud K) x_k."""
        Ad, _, Bud = self.zoh(h)
        gain = np.zeros((3, 10)) if gain is None else np.asarray(gain, dtype=float)
        return np.linalg.eigvals(Ad - Bud @ gain)

    # ---- docs/controller.md section 4, in numpy (an independent re-implementation) -----------------
    def rule_poles(self, scale: float = 1.2, zeta: float = 0.75) -> np.ndarray:
        """[p1, conj p1, ..., p5, conj p5] of the pole rule (section 3)."""
        out = []
        for lam in self.open_loop_upper_poles():
            wn = scale * abs(lam)
            p = complex(-zeta * wn, wn * np.sqrt(1 - zeta**2))
            out += [p, p.conjugate()]
        return np.array(out)

    def modal_gain(self, poles_upper) -> np.ndarray:
        """Modal placement (section 4): each target pole p_i (upper half plane, ordered like the
        open-loop modes by |lambda|) keeps the mass-weighted closest achievable shape to the
        damped open-loop eigenvector of mode i. Returns K (3 x 10)."""
        # the same placement as the `seatvib fit` design rule: one implementation of it
        return design.modal_gain(self, poles_upper)


def load() -> Lti:
    data = json.loads(REFERENCE_JSON.read_text())
    arr = {k: np.array(data[k], dtype=float) for k in ("A", "Bu", "Bw", "M", "K", "C")}
    return Lti(arr["A"], arr["Bu"], arr["Bw"], arr["M"], arr["K"], arr["C"],
               dict(data["parameters"]), data)


# ---- bars and peak tables ------------------------------------------------------------------------

def band(n: int = 6001) -> np.ndarray:
    return np.geomspace(BAND_HZ[0], BAND_HZ[1], n)


def peak_changes_db(lti: Lti, gain, f_hz=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(change_db, ol_peak, cl_peak), each (7, 3): per channel 20 log10(max_f |T_cl| /
    max_f |T_ol|) over the band."""
    f_hz = band() if f_hz is None else f_hz
    ol = lti.transmissibility(None, f_hz).max(axis=0)
    cl = lti.transmissibility(gain, f_hz).max(axis=0)
    return 20 * np.log10(cl / ol), ol, cl


def match_poles(got, want) -> np.ndarray:
    """Greedy one-to-one matching: the max relative error |got_i - want_j| / |want_j|."""
    got = list(np.asarray(got, dtype=complex))
    errs = []
    for w in np.asarray(want, dtype=complex):
        j = int(np.argmin([abs(g - w) for g in got]))
        errs.append(abs(got[j] - w) / abs(w))
        got.pop(j)
    return np.array(errs)


def fit_sinusoid(t: np.ndarray, y: np.ndarray, f_hz: float, decays=None) -> complex:
    """Least-squares complex amplitude Y with y(t) ~ Re(Y e^{j 2 pi f t}) (+ a constant, + any
    given transient modes: complex continuous-time exponents s with basis Re/Im e^{s t})."""
    w = 2 * np.pi * f_hz
    cols = [np.cos(w * t), -np.sin(w * t), np.ones_like(t)]
    for s in decays if decays is not None else []:
        e = np.exp(s * (t - t[0]))
        cols += [e.real, e.imag] if abs(np.imag(s)) > 0 else [e.real]
    basis = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return complex(coef[0], coef[1])


def last_periods(t: np.ndarray, f_hz: float, t_from: float) -> np.ndarray:
    """Boolean mask of the samples of the last whole number of periods after t_from."""
    period = 1.0 / f_hz
    t_end = t[-1]
    n = int(np.floor((t_end - t_from) / period))
    if n < 1:
        raise ValueError(f"less than one period of {f_hz} Hz in [{t_from}, {t_end}]")
    start = t_end - n * period
    return t >= start - 1e-12
