"""The linearised 5-DOF seated body of docs/model.md (section 3) in Python, and its frequency responses.

This is an independent implementation of the SPEC formulas (no number comes from the project's
Rust code): `LinearModel.from_params` builds M, C, K, Kb, Cb, S and the state space
``x' = A x + Bu u + Bw w`` (x = [q; q'], q = [x1, z1, theta1, theta2, s3], w = [xs, zs, thetas,
xs', zs', thetas'], u = [Fx, Fz, My]); `LinearModel.from_reference` takes A, Bu, Bw from
seatvib/data/reference.json (copied from the project spec; tests/data/README.md).

Frequency responses are per unit seat *displacement* amplitude in one seat direction j (0 xs,
1 zs, 2 thetas) with the consistent rate: ``w = [e_j; s e_j]``. The closed loop is the
controller's law ``u = -Kp (q - T ub) - Kv q' = -K x + Kp T ub`` (docs/controller.md section 2), so

    open loop:    X(s) = (sI - A)^-1 Bw [e_j; s e_j]
    closed loop:  X(s) = (sI - A + Bu K)^-1 (Bw [e_j; s e_j] + Bu Kp T e_j)

Outputs (`channels`): the five q's, the linearised head-point displacements
head_x = x1 + nz theta1 + (hz + pz) theta2, head_z = z1 - nx theta1 - (hx + px) theta2 (px, pz =
the parameters head_point_x, head_point_z: the point's offsets from the head centre G2 along the
head axes; 0 by default, and then hx + 0.0 = hx, so the default channels are exactly the
head-centre ones), and the seat loads
(force/moment of the body on the seat, the plant's seat_Fx, seat_Fz, seat_My):
``kx (x1 - xs) + cx (x1' - xs') - Fx`` etc., the absolute accelerations ``x1_ddot``...
``s3_ddot`` and the head-centre accelerations ``head_ax``, ``head_az``. A ratio of displacements equals the ratio of
accelerations at the same frequency, so these are also acceleration transmissibilities.

Apparent mass: the force the seat (and the actuators, which react on it) apply to the body is
``-seat_F``; divided by the seat acceleration ``-w^2`` per unit displacement this is
``M_app = seat_F / w^2`` (-> m_t as w -> 0). `apparent_mass` returns it for x and z, and the
apparent inertia for pitch (seat_My / w^2 per unit thetas).

`discrete_frf` is the exact response of the same system stepped with a zero-order hold of
step h on sampled position and velocity inputs (what the plant FMU computes): the continuous
response differs from it by the hold (about a half-step delay of the input; amplitude effects of
order (w h)^2).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.linalg
import scipy.optimize

from .interface import LOADS as LOAD_CHANNELS
from .interface import HEAD_POINT_PARAMETERS, PARAMETERS
from .interface import Q as Q_NAMES
from .resources import REFERENCE_JSON

SEAT_DIRECTIONS = ["xs", "zs", "thetas"]
OUTPUT_CHANNELS = Q_NAMES + ["head_x", "head_z"]

# Rigid-seat map (docs/controller.md section 2): rows x1 z1 theta1 theta2 s3, columns xs zs thetas.
T_MAP = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], [0, 0, 0]], dtype=float)

# The independent reference values the tests compare against (packaged; provenance:
# tests/data/README.md).
DEFAULT_REFERENCE = REFERENCE_JSON


def unit(direction) -> int:
    if isinstance(direction, str):
        return SEAT_DIRECTIONS.index(direction)
    return int(direction)


@dataclass
class LinearModel:
    params: dict
    A: np.ndarray
    Bu: np.ndarray
    Bw: np.ndarray
    M: np.ndarray | None = None
    K: np.ndarray | None = None
    C: np.ndarray | None = None
    extra: dict = field(default_factory=dict)

    # ---- construction ------------------------------------------------------------------------
    @classmethod
    def from_params(cls, params: dict) -> "LinearModel":
        """docs/model.md section 3, term by term. `params` needs the 26 PARAMETERS; the head-point
        offsets HEAD_POINT_PARAMETERS are optional (default 0: the head centre G2)."""
        p = {k: float(params[k]) for k in PARAMETERS}
        p.update({k: float(params.get(k, 0.0)) for k in HEAD_POINT_PARAMETERS})
        m1, m2, m3 = p["m1"], p["m2"], p["m3"]
        d1x, d1z, nx, nz = p["d1x"], p["d1z"], p["nx"], p["nz"]
        hx, hz, vx, vz, ex, ez = p["hx"], p["hz"], p["vx"], p["vz"], p["ex"], p["ez"]
        g = p["g"]
        mt = m1 + m2 + m3
        Sx = m1 * d1z + m2 * nz + m3 * vz
        Sz = -(m1 * d1x + m2 * nx + m3 * vx)
        JP = p["J1"] + m1 * (d1x**2 + d1z**2) + m2 * (nx**2 + nz**2) + m3 * (vx**2 + vz**2)
        M = np.array(
            [
                [mt, 0, Sx, m2 * hz, m3 * ex],
                [0, mt, Sz, -m2 * hx, m3 * ez],
                [Sx, Sz, JP, m2 * (hx * nx + hz * nz), m3 * (ex * vz - ez * vx)],
                [m2 * hz, -m2 * hx, m2 * (hx * nx + hz * nz), p["J2"] + m2 * (hx**2 + hz**2), 0],
                [m3 * ex, m3 * ez, m3 * (ex * vz - ez * vx), 0, m3 * (ex**2 + ez**2)],
            ]
        )

        def pattern(a, b, c, d, e):
            return np.array(
                [
                    [a, 0, 0, 0, 0],
                    [0, b, 0, 0, 0],
                    [0, 0, c + d, -d, 0],
                    [0, 0, -d, d, 0],
                    [0, 0, 0, 0, e],
                ]
            )

        Ks = pattern(p["kx"], p["kz"], p["ktheta"], p["kh"], p["kv"])
        Kg = np.zeros((5, 5))
        Kg[2, 2] = -g * Sx
        Kg[3, 3] = -g * m2 * hz
        Kg[2, 4] = Kg[4, 2] = -g * m3 * ex
        K = Ks + Kg
        C = pattern(p["cx"], p["cz"], p["ctheta"], p["ch"], p["cv"])
        Kb = np.zeros((5, 3))
        Cb = np.zeros((5, 3))
        Kb[0, 0], Kb[1, 1], Kb[2, 2] = p["kx"], p["kz"], p["ktheta"]
        Cb[0, 0], Cb[1, 1], Cb[2, 2] = p["cx"], p["cz"], p["ctheta"]
        S = np.zeros((5, 3))
        S[0, 0] = S[1, 1] = S[2, 2] = 1.0
        Minv = np.linalg.inv(M)
        Z, I = np.zeros((5, 5)), np.eye(5)
        A = np.block([[Z, I], [-Minv @ K, -Minv @ C]])
        Bu = np.vstack([np.zeros((5, 3)), Minv @ S])
        Bw = np.vstack([np.zeros((5, 6)), Minv @ np.hstack([Kb, Cb])])
        return cls(p, A, Bu, Bw, M, K, C, {"Kb": Kb, "Cb": Cb, "Kg": Kg, "mt": mt})

    @classmethod
    def from_reference(cls, reference: dict | str | Path | None = None) -> "LinearModel":
        """A, Bu, Bw (and M, K, C) exactly as stored in reference.json."""
        if reference is None:
            reference = DEFAULT_REFERENCE
        if not isinstance(reference, dict):
            reference = json.loads(Path(reference).read_text())
        arr = {k: np.array(reference[k], dtype=float) for k in ("A", "Bu", "Bw", "M", "K", "C")}
        return cls(
            dict(reference["parameters"]), arr["A"], arr["Bu"], arr["Bw"], arr["M"], arr["K"], arr["C"]
        )

    # ---- properties ----------------------------------------------------------------------------
    def poles(self, gain: np.ndarray | None = None) -> np.ndarray:
        A = self.A if gain is None else self.A - self.Bu @ gain
        ev = np.linalg.eigvals(A)
        return ev[np.argsort(np.abs(ev))]

    def undamped_frequencies(self) -> np.ndarray:
        w2 = scipy.linalg.eigh(self.K, self.M, eigvals_only=True)
        return np.sqrt(np.sort(w2)) / (2 * math.pi)

    def max_real_pole(self, gain: np.ndarray | None = None) -> float:
        return float(np.max(self.poles(gain).real))

    # ---- frequency responses ---------------------------------------------------------------------
    def _excitation(self, s: complex, j: int, gain: np.ndarray | None) -> np.ndarray:
        e = np.zeros(3)
        e[j] = 1.0
        b = self.Bw @ np.concatenate([e, s * e])
        if gain is not None:
            b = b + self.Bu @ (gain[:, :5] @ (T_MAP @ e))
        return b

    def frf(self, f, direction, gain: np.ndarray | None = None) -> np.ndarray:
        """State response X (len(f), 10) per unit seat displacement in `direction`; `gain` = the
        controller's K (3 x 10) for the closed loop, None for the open loop."""
        j = unit(direction)
        A = self.A if gain is None else self.A - self.Bu @ gain
        n = A.shape[0]
        out = np.empty((len(np.atleast_1d(f)), n), dtype=complex)
        for k, fk in enumerate(np.atleast_1d(f)):
            s = 2j * math.pi * fk
            out[k] = np.linalg.solve(s * np.eye(n) - A, self._excitation(s, j, gain))
        return out

    def discrete_frf(self, f, direction, h: float, gain: np.ndarray | None = None,
                     hold: str = "sample") -> np.ndarray:
        """Steady-state response at the sample instants of the system stepped exactly with a
        zero-order hold (step h) on the seat position/velocity (and, closed loop, on the
        controller force computed from the state and seat position at the step start).
        hold = "sample": the seat input held over [t_i, t_i + h] is its value at t_i;
        hold = "midpoint": it is its value at t_i + h/2 (cosim's hold="midpoint")."""
        j = unit(direction)
        n, m = self.A.shape[0], 9
        B = np.hstack([self.Bw, self.Bu])
        aug = np.zeros((n + m, n + m))
        aug[:n, :n] = self.A
        aug[:n, n:] = B
        E = scipy.linalg.expm(aug * h)
        Ad, Bd = E[:n, :n], E[:n, n:]
        Bdw, Bdu = Bd[:, :6], Bd[:, 6:]
        Acl = Ad if gain is None else Ad - Bdu @ gain
        out = np.empty((len(np.atleast_1d(f)), n), dtype=complex)
        e = np.zeros(3)
        e[j] = 1.0
        for k, fk in enumerate(np.atleast_1d(f)):
            s = 2j * math.pi * fk
            shift = np.exp(s * h / 2) if hold == "midpoint" else 1.0
            b = Bdw @ np.concatenate([e, s * e]) * shift
            if gain is not None:
                b = b + Bdu @ (gain[:, :5] @ (T_MAP @ e))
            out[k] = np.linalg.solve(np.exp(s * h) * np.eye(n) - Acl, b)
        return out

    def channels(self, X: np.ndarray, f, direction, gain: np.ndarray | None = None) -> dict:
        """Output channels (see the module docstring) from state responses X (len(f), 10)."""
        p = self.params
        j = unit(direction)
        f = np.atleast_1d(np.asarray(f, dtype=float))
        s = 2j * math.pi * f
        q, qd = X[:, :5], X[:, 5:]
        out = {name: q[:, i] for i, name in enumerate(Q_NAMES)}
        hx, hz = self.head_point_arms()
        out["head_x"] = q[:, 0] + p["nz"] * q[:, 2] + hz * q[:, 3]
        out["head_z"] = q[:, 1] - p["nx"] * q[:, 2] - hx * q[:, 3]
        e = np.zeros(3)
        e[j] = 1.0
        u = np.zeros((len(f), 3), dtype=complex)
        if gain is not None:
            u = -(X @ gain.T) + (gain[:, :5] @ (T_MAP @ e))[None, :]
        for i, (kn, cn) in enumerate([("kx", "cx"), ("kz", "cz"), ("ktheta", "ctheta")]):
            rel = q[:, i] - e[i]
            rel_d = qd[:, i] - s * e[i]
            out[LOAD_CHANNELS[i]] = p[kn] * rel + p[cn] * rel_d - u[:, i]
        for i, name in enumerate(["Fx", "Fz", "My"]):
            out[name] = u[:, i]
        # absolute accelerations from the state equation at the same instant (for the continuous
        # response this is s^2 q; for the discrete one it is what the FMU outputs at t_i)
        v = np.zeros((len(f), 6), dtype=complex)
        v[:, j] = 1.0
        v[:, 3 + j] = s
        qdd = (X @ self.A.T + v @ self.Bw.T + u @ self.Bu.T)[:, 5:]
        for i, name in enumerate(Q_NAMES):
            out[name + "_ddot"] = qdd[:, i]
        out["head_ax"] = qdd[:, 0] + p["nz"] * qdd[:, 2] + hz * qdd[:, 3]
        out["head_az"] = qdd[:, 1] - p["nx"] * qdd[:, 2] - hx * qdd[:, 3]
        return out

    def head_point_arms(self) -> tuple[float, float]:
        """(hx + head_point_x, hz + head_point_z): the head point's offsets from the neck pivot
        N in head axes (the lever arms of theta2 in head_z and head_x)."""
        p = self.params
        return (p["hx"] + p.get("head_point_x", 0.0), p["hz"] + p.get("head_point_z", 0.0))

    def transmissibility(self, f, direction, gain=None) -> dict:
        X = self.frf(f, direction, gain)
        return self.channels(X, f, direction, gain)

    def apparent_mass(self, f, direction, gain=None) -> np.ndarray:
        """Complex apparent mass (kg; kg m^2 for pitch) along the seat direction itself."""
        j = unit(direction)
        ch = self.transmissibility(f, j, gain)[LOAD_CHANNELS[j]]
        w = 2 * math.pi * np.atleast_1d(np.asarray(f, dtype=float))
        return ch / (w * w)

    # ---- peaks -------------------------------------------------------------------------------------
    def peak(self, fun, lo: float, hi: float, n: int = 400) -> tuple[float, float]:
        """(f, value) of the maximum of the real function fun(f) over [lo, hi]: a log grid, then a
        bounded scalar refinement around the best grid point."""
        grid = np.geomspace(lo, hi, n)
        vals = np.array([fun(fk) for fk in grid])
        i = int(np.argmax(vals))
        a, b = grid[max(i - 1, 0)], grid[min(i + 1, n - 1)]
        res = scipy.optimize.minimize_scalar(lambda x: -fun(x), bounds=(a, b), method="bounded",
                                             options={"xatol": 1e-7})
        if res.success and -res.fun >= vals[i]:
            return float(res.x), float(-res.fun)
        return float(grid[i]), float(vals[i])

    def local_peaks(self, fun, lo: float, hi: float, n: int = 800) -> list[tuple[float, float]]:
        grid = np.geomspace(lo, hi, n)
        vals = np.array([fun(fk) for fk in grid])
        peaks = []
        for i in range(1, n - 1):
            if vals[i] > vals[i - 1] and vals[i] >= vals[i + 1]:
                a, b = grid[i - 1], grid[i + 1]
                res = scipy.optimize.minimize_scalar(lambda x: -fun(x), bounds=(a, b), method="bounded",
                                                     options={"xatol": 1e-7})
                peaks.append((float(res.x), float(-res.fun)))
        return peaks


def mode_table(model: LinearModel, gain: np.ndarray | None = None) -> list[dict]:
    """Upper-half-plane poles (ordered by |lambda|): pole, natural frequency (Hz), damping ratio."""
    ev = model.poles(gain)
    rows = []
    for lam in ev:
        if lam.imag > 0:
            wn = abs(lam)
            rows.append({"re": lam.real, "im": lam.imag, "fn_Hz": wn / (2 * math.pi), "zeta": -lam.real / wn})
    return rows


def peak_table(model: LinearModel, gain: np.ndarray, lo: float = 0.2, hi: float = 20.0, n: int = 300) -> list[dict]:
    """Peak seat-displacement transmissibility of each (input, output) channel over [lo, hi] Hz,
    open loop and closed loop, and the change in dB (docs/controller.md bar B1 uses these 21 channels)."""
    f = np.geomspace(lo, hi, n)
    rows = []
    for j, d in enumerate(SEAT_DIRECTIONS):
        ol = model.transmissibility(f, j)
        cl = model.transmissibility(f, j, gain)
        for ch in OUTPUT_CHANNELS:
            a, b = np.abs(ol[ch]), np.abs(cl[ch])
            ia, ib = int(np.argmax(a)), int(np.argmax(b))
            rows.append({
                "input": d, "output": ch,
                "open_peak": float(a[ia]), "open_f_Hz": float(f[ia]),
                "closed_peak": float(b[ib]), "closed_f_Hz": float(f[ib]),
                "change_dB": float(20 * math.log10(b[ib] / a[ia])) if a[ia] > 0 and b[ib] > 0 else 0.0,
            })
    return rows
