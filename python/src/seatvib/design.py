"""The controller's design rule in Python, for fitting an occupant the controller must still serve.

docs/controller.md sections 3 and 4, on a `seatvib.frequency.LinearModel`: the pole rule (each
open-loop mode's natural frequency times ``scale``, damping ratio ``zeta``) and the modal
placement (each target pole keeps the mass-weighted closest achievable shape to the damped
open-loop eigenvector of its mode), giving K = [Kp Kv] (3 x 10) as the PolePlacementController
FMU designs it on the same occupant (tests/python/test_fit.py compares the two). And bar B1
(section 6): the change of the peak transmissibility of the 21 channels (five DOFs and the
head-centre accelerations, per seat direction, 0.2-20 Hz), closed vs open loop, in dB; the bar
is that every one is <= -2 dB.

`seatvib fit` uses this for its ``b1`` target (`seatvib.fit.ControllerBarTarget`): a calibration
that reproduces the published responses but on which the default controller amplifies a channel
is worth little to this project.
"""

from __future__ import annotations

import numpy as np

from .frequency import T_MAP, LinearModel

B1_BAND_HZ = (0.2, 20.0)
B1_BAR_DB = -2.0
CHANNELS7 = ["x1", "z1", "theta1", "theta2", "s3", "head_ax", "head_az"]


def _upper_modes(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    lam, vec = np.linalg.eig(A)
    idx = [i for i in range(len(lam)) if lam[i].imag > 0]
    idx.sort(key=lambda i: abs(lam[i]))
    return lam[idx], vec[:, idx]


def rule_poles(model: LinearModel, scale: float = 1.2, zeta: float = 0.75) -> np.ndarray:
    """Upper-half-plane target poles of the rule, ordered like the open-loop modes by |lambda|."""
    lam, _ = _upper_modes(model.A)
    wn = scale * np.abs(lam)
    return -zeta * wn + 1j * wn * np.sqrt(1 - zeta**2)


def modal_gain(model: LinearModel, poles_upper) -> np.ndarray:
    """K (3 x 10) of the modal placement of docs/controller.md section 4 for the upper-half-plane
    target poles `poles_upper` (one per open-loop mode, in the order of `rule_poles`). `model`
    needs only A, M, C and K: `seatvib.lti.Lti.modal_gain` places through this too."""
    lam, vec = _upper_modes(model.A)
    S = np.zeros((5, 3))
    S[0, 0] = S[1, 1] = S[2, 2] = 1.0
    L = np.linalg.cholesky(model.M)
    cols_v, cols_w = [], []
    for i, p in enumerate(poles_upper):
        G = np.linalg.solve(p**2 * model.M + p * model.C + model.K, S)
        z, *_ = np.linalg.lstsq(L.T @ G, L.T @ vec[:5, i], rcond=None)
        phi = G @ z
        for pp, ph, zz in ((p, phi, z), (np.conj(p), np.conj(phi), np.conj(z))):
            cols_v.append(np.concatenate([ph, pp * ph]))
            cols_w.append(zz)
    V = np.array(cols_v).T
    W = np.array(cols_w).T
    return -np.real(W @ np.linalg.inv(V))


def rule_gain(model: LinearModel, scale: float = 1.2, zeta: float = 0.75) -> np.ndarray:
    """The default design: `modal_gain` at the rule's poles."""
    return modal_gain(model, rule_poles(model, scale, zeta))


def transmissibility7(model: LinearModel, gain, f) -> np.ndarray:
    """(len(f), 7, 3) moduli of the B1 channels: the DOFs per seat displacement and the
    head-centre accelerations (G2, not the head measurement point) per seat acceleration."""
    A = model.A if gain is None else model.A - model.Bu @ gain
    Bw = model.Bw if gain is None else model.Bw + np.hstack(
        [model.Bu @ gain[:, :5] @ T_MAP, np.zeros((10, 3))])
    p = model.params
    H = np.array([[1.0, 0.0, p["nz"], p["hz"], 0.0], [0.0, 1.0, -p["nx"], -p["hx"], 0.0]])
    f = np.atleast_1d(np.asarray(f, dtype=float))
    s = 2j * np.pi * f
    n = A.shape[0]
    lhs = s[:, None, None] * np.eye(n)[None] - A[None]
    rhs = Bw[None, :, :3] + s[:, None, None] * Bw[None, :, 3:]  # w = [e_j; s e_j]
    X = np.linalg.solve(lhs, rhs)[:, :5]
    out = np.empty((len(f), 7, 3))
    out[:, :5] = np.abs(X)
    out[:, 5:] = np.abs(H @ X)  # head acceleration / seat acceleration = displacement ratio
    return out


def b1_changes(model: LinearModel, gain=None, f=None, scale: float = 1.2,
               zeta: float = 0.75) -> np.ndarray:
    """(7, 3) peak change closed vs open loop [dB] of the B1 channels (rows CHANNELS7, columns
    xs zs thetas) over `f` (default 400 log-spaced frequencies over 0.2-20 Hz); `gain` default:
    the rule's design on `model`."""
    f = np.geomspace(*B1_BAND_HZ, 400) if f is None else f
    gain = rule_gain(model, scale, zeta) if gain is None else gain
    ol = transmissibility7(model, None, f).max(axis=0)
    cl = transmissibility7(model, gain, f).max(axis=0)
    return 20 * np.log10(cl / ol)
