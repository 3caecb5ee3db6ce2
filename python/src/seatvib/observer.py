"""Independent numpy/scipy reference for the controller's observer mode (feedback = observer)
and the fmpy master loop that runs it, shared by tests/python/test_observer.py and
scripts/generate/observer_plot.py.

Reference: from the reference data's A, Bw, Bu and parameters (seatvib.lti), the
documented estimator of crates/control/src/observer.rs (module doc) re-built here:
    z = [x (10); ub (3); vb (3); b (3)],  x' = A x + Bw [ub; vb] + Bu u,  ub' = vb,
    vb' = a - b,  b' = 0,  discretised exactly with a and u held: z+ = F z + Ga a + Gu u,
    y = [seat_Fx + Fx, seat_Fz + Fz, seat_My + My, theta1', 0, 0, 0] = H z + noise,
noise levels per sample at 1 kHz (covariances scaled by 1 ms / h), the predictor gain
L = F P H^T (H P H^T + R)^-1 with P from scipy.linalg.solve_discrete_are, and the law
u = -K z[:10] + Kp T z[10:13] with the gain K the FMU reports.

The sampled closed loop with the plant FMU (exact ZOH of the plant, seat w = [ub; ub'] held):
    x+ = Ad x + Bwd w + Bud u,   u = -Kz z,   Kz = [K, -Kp T, 0, 0],
    y  = Hx x + Hw w,            z+ = F z + Ga a + Gu u + L (y - H z).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sl

from . import cosim
from . import lti as rl
from .interface import ACTUATORS, PLANT_OUTPUTS, SEAT_INPUTS

H_REF = 1e-3
FEEDBACK_OBSERVER = 2
ACCELEROMETERS = ["seat_ax", "seat_az", "seat_pitch_acc"]
LOAD_CELLS = ["seat_Fx", "seat_Fz", "seat_My"]
OBSERVER_INPUTS = ACCELEROMETERS + LOAD_CELLS + ["theta1_dot"]
SENSOR_SWITCHES = ["use_seat_Fx", "use_seat_Fz", "use_seat_My", "use_theta1_dot"]
NOISE_NAMES = ["obs_load_force_noise", "obs_load_moment_noise", "obs_gyro_noise", "obs_acc_noise",
               "obs_pitch_acc_noise", "obs_seat_travel", "obs_seat_tilt", "obs_body_force",
               "obs_body_moment", "obs_bias_drift", "obs_pitch_bias_drift"]
ESTIMATES = ["est_x1_rel", "est_z1_rel", "est_theta1_rel", "est_theta2_rel", "est_s3",
             "est_bias_ax", "est_bias_az", "est_bias_pitch_acc"]
POLE_RE = [f"obs_pole_re[{i + 1}]" for i in range(19)]
POLE_IM = [f"obs_pole_im[{i + 1}]" for i in range(19)]


def expm_hold(a: np.ndarray, b: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """(F, G) of x' = a x + b v exactly discretised at step h with v held over the step:
    the blocks of expm([[a h, b h], [0, 0]])."""
    n, m = b.shape
    big = np.zeros((n + m, n + m))
    big[:n, :n] = a * h
    big[:n, n:] = b * h
    e = sl.expm(big)
    return e[:n, :n], e[:n, n:]


@dataclass
class ObserverLoop:
    """The observer at step h and its sampled closed loop with the plant (module doc)."""

    lti: rl.Lti
    K: np.ndarray
    h: float
    F: np.ndarray
    Ga: np.ndarray
    Gu: np.ndarray
    H: np.ndarray
    L: np.ndarray
    Kz: np.ndarray
    Ad: np.ndarray
    Bwd: np.ndarray
    Bud: np.ndarray
    Hx: np.ndarray
    Hw: np.ndarray
    continuous: tuple = ()

    @classmethod
    def design(cls, lti: rl.Lti, K: np.ndarray, h: float, noise: dict, sensors) -> "ObserverLoop":
        """noise: the FMU parameters NOISE_NAMES by name; sensors: the four SENSOR_SWITCHES."""
        A, Bw, Bu, p = lti.A, lti.Bw, lti.Bu, lti.p
        n, i3 = 19, np.eye(3)
        Ac = np.zeros((n, n))
        Ac[:10, :10], Ac[:10, 10:16] = A, Bw
        Ac[10:13, 13:16], Ac[13:16, 16:19] = i3, -i3
        Bc = np.zeros((n, 6))
        Bc[13:16, :3], Bc[:10, 3:] = i3, Bu
        F, G = expm_hold(Ac, Bc, h)
        Ga, Gu = G[:, :3], G[:, 3:]
        H = np.zeros((7, n))
        Hx = np.zeros((7, 10))
        Hw = np.zeros((7, 6))
        for i, (k, c) in enumerate([(p["kx"], p["cx"]), (p["kz"], p["cz"]), (p["ktheta"], p["ctheta"])]):
            Hx[i, i], Hx[i, 5 + i], Hw[i, i], Hw[i, 3 + i] = k, c, -k, -c
            if sensors[i]:
                H[i, i], H[i, 5 + i], H[i, 10 + i], H[i, 13 + i] = k, c, -k, -c
        Hx[3, 7] = 1.0
        if sensors[3]:
            H[3, 7] = 1.0
        H[4:7, 10:13] = i3
        s = H_REF / h
        nz = noise
        levels = [nz["obs_load_force_noise"], nz["obs_load_force_noise"], nz["obs_load_moment_noise"],
                  nz["obs_gyro_noise"], nz["obs_seat_travel"], nz["obs_seat_travel"], nz["obs_seat_tilt"]]
        used = list(sensors) + [True] * 3
        R = np.diag([lv * lv * s if u else 1.0 for lv, u in zip(levels, used)])
        acc = np.diag([nz["obs_acc_noise"] ** 2] * 2 + [nz["obs_pitch_acc_noise"] ** 2]) * s
        load = np.diag([nz["obs_body_force"] ** 2] * 2 + [nz["obs_body_moment"] ** 2]) * s
        Q = Ga @ acc @ Ga.T + Gu @ load @ Gu.T
        Q[16:19, 16:19] += np.diag([nz["obs_bias_drift"] ** 2] * 2 + [nz["obs_pitch_bias_drift"] ** 2]) * h
        P = sl.solve_discrete_are(F.T, H.T, Q, R)
        L = F @ P @ H.T @ np.linalg.inv(H @ P @ H.T + R)
        for j in range(4):
            if not sensors[j]:
                L[:, j] = 0.0
        # the measurement the FMU forms: disabled sensors read 0
        Hx[[j for j in range(4) if not sensors[j]]] = 0.0
        Hw[[j for j in range(4) if not sensors[j]]] = 0.0
        Kz = np.zeros((3, n))
        Kz[:, :10] = K
        Kz[:, 10:13] = -K[:, :5] @ rl.T
        Ad, Bwd, Bud = lti.zoh(h)
        loop = cls(lti, K, h, F, Ga, Gu, H, L, Kz, Ad, Bwd, Bud, Hx, Hw)
        # the continuous-time limit h -> 0 (the same noise densities): the Kalman-Bucy filter
        Qc = Bc[:, :3] @ (acc / s) @ Bc[:, :3].T + Bc[:, 3:] @ (load / s) @ Bc[:, 3:].T
        Qc[16:19, 16:19] += np.diag([nz["obs_bias_drift"] ** 2] * 2 + [nz["obs_pitch_bias_drift"] ** 2])
        Rc = R / s
        for j in range(4):
            if not used[j]:
                Rc[j, j] = 1.0
        Pc = sl.solve_continuous_are(Ac.T, H.T, Qc, Rc)
        loop.continuous = (Ac, Bc, Pc @ H.T @ np.linalg.inv(Rc))
        return loop

    def continuous_response(self, f_hz) -> np.ndarray:
        """(nf, 7, 3) like rl.Lti.response: the continuous loop with the Kalman-Bucy observer
        (the limit of the sampled loop as h -> 0)."""
        Ac, Bc, Lc = self.continuous
        A, Bw, Bu = self.lti.A, self.lti.Bw, self.lti.Bu
        Acl = np.block([[A, -Bu @ self.Kz],
                        [Lc @ self.Hx, Ac - Bc[:, 3:] @ self.Kz - Lc @ self.H]])
        Bcl = np.block([[Bw, np.zeros((10, 3))], [Lc @ self.Hw, Bc[:, :3]]])
        f_hz = np.atleast_1d(np.asarray(f_hz, dtype=float))
        out = np.empty((len(f_hz), 7, 3), dtype=complex)
        eye = np.eye(29)
        for k, f in enumerate(f_hz):
            sj = 2j * np.pi * f
            inp = np.vstack([np.eye(3), sj * np.eye(3), sj * sj * np.eye(3)])
            X = np.linalg.solve(sj * eye - Acl, Bcl @ inp)
            qdd = (Acl @ X + Bcl @ inp)[5:10]
            out[k, :5] = X[:5]
            out[k, 5:] = self.lti.H @ qdd
        return out

    def continuous_transmissibility(self, f_hz) -> np.ndarray:
        mag = np.abs(self.continuous_response(f_hz))
        w2 = (2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))) ** 2
        mag[:, 5:] /= w2[:, None, None]
        return mag

    def observer_poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.F - self.L @ self.H)

    def closed_loop(self, Ad=None, Bwd=None, Bud=None, Hx=None, Hw=None):
        """(Acl, Bcl) of X+ = Acl X + Bcl [w; a], X = [x; z] (plant matrices overridable: a
        plant other than the design model)."""
        Ad = self.Ad if Ad is None else Ad
        Bwd = self.Bwd if Bwd is None else Bwd
        Bud = self.Bud if Bud is None else Bud
        Hx = self.Hx if Hx is None else Hx
        Hw = self.Hw if Hw is None else Hw
        top = np.hstack([Ad, -Bud @ self.Kz])
        bot = np.hstack([self.L @ Hx, self.F - self.Gu @ self.Kz - self.L @ self.H])
        Bcl = np.vstack([np.hstack([Bwd, np.zeros((10, 3))]), np.hstack([self.L @ Hw, self.Ga])])
        return np.vstack([top, bot]), Bcl

    def response(self, f_hz) -> np.ndarray:
        """(nf, 7, 3) complex amplitudes of the sampled loop (Gauss-Seidel, accelerations read
        with the inputs of the step) per unit seat displacement: DOFs, head accelerations (the
        seat moves with w = [e_j; j w e_j], a = -w^2 e_j; rl.Lti.discrete_response's layout)."""
        Acl, Bcl = self.closed_loop()
        A, Bw, Bu = self.lti.A, self.lti.Bw, self.lti.Bu
        f_hz = np.atleast_1d(np.asarray(f_hz, dtype=float))
        out = np.empty((len(f_hz), 7, 3), dtype=complex)
        eye = np.eye(29)
        for k, f in enumerate(f_hz):
            w = 2 * np.pi * f
            z = np.exp(1j * w * self.h)
            Wm = np.vstack([np.eye(3), 1j * w * np.eye(3)])
            inp = np.vstack([Wm, -(w * w) * np.eye(3)])
            X = np.linalg.solve(z * eye - Acl, Bcl @ inp)
            U = -self.Kz @ X[10:]
            qdd = (A @ X[:10] + Bw @ Wm + Bu @ U)[5:]
            out[k, :5] = X[:5]
            out[k, 5:] = self.lti.H @ qdd
        return out

    def transmissibility(self, f_hz) -> np.ndarray:
        mag = np.abs(self.response(f_hz))
        w2 = (2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))) ** 2
        mag[:, 5:] /= w2[:, None, None]
        return mag

    def static_gain(self) -> np.ndarray:
        """(5, 3) q per unit constant seat displacement (a = 0, rates 0)."""
        Acl, Bcl = self.closed_loop()
        inp = np.vstack([np.eye(3), np.zeros((6, 3))])
        return np.linalg.solve(np.eye(29) - Acl, Bcl @ inp)[:5]

    def simulate(self, W: np.ndarray, acc: np.ndarray, noise_y=None, noise_a=None):
        """The sampled loop from rest: (x (N, 10), z (N, 19), u (N, 3)) at t_k."""
        n = len(W)
        x, z = np.zeros(10), np.zeros(19)
        X, Z, U = np.empty((n, 10)), np.empty((n, 19)), np.empty((n, 3))
        for k in range(n):
            u = -self.Kz @ z
            X[k], Z[k], U[k] = x, z, u
            y = self.Hx @ x + self.Hw @ W[k]
            a = acc[k]
            if noise_y is not None:
                y[:4] += noise_y[k]
                a = a + noise_a[k]
            z = self.F @ z + self.Ga @ a + self.Gu @ u + self.L @ (y - self.H @ z)
            x = self.Ad @ x + self.Bwd @ W[k] + self.Bud @ u
        return X, Z, U


def observer_params(extra: dict | None = None) -> dict:
    out = {"feedback": FEEDBACK_OBSERVER}
    out.update(extra or {})
    return out


def run_observer_loop(plant: cosim.Slave, ctrl: cosim.Slave, seat: np.ndarray, acc: np.ndarray,
                      h: float, noise_y=None, noise_a=None, t0: float = 0.0,
                      estimates: bool = False) -> cosim.Record:
    """Gauss-Seidel master over an initialised plant and observer-mode controller, step i at
    t_i: set the plant's seat inputs w_i; read the controller's forces u_i (a function of its
    estimate only); set them on the plant and read its outputs (states, accelerations, head
    accelerations, seat loads, consistent at t_i); give the controller the accelerometers
    acc_i (+ noise_a_i), the load cells seat_F*_i and theta1_dot_i (+ noise_y_i); doStep both.
    The record holds the seat motion, the forces, the plant outputs (and the controller's
    estimate outputs)."""
    n = len(seat)
    p_seat, p_act, p_out = plant.port(SEAT_INPUTS), plant.port(ACTUATORS), plant.port(PLANT_OUTPUTS)
    c_in, c_out = ctrl.port(OBSERVER_INPUTS), ctrl.port(ACTUATORS)
    c_est = ctrl.port(ESTIMATES)
    i_loads = [PLANT_OUTPUTS.index(s) for s in LOAD_CELLS + ["theta1_dot"]]
    data = np.empty((n, 3 + len(PLANT_OUTPUTS) + (len(ESTIMATES) if estimates else 0)))
    cin = np.empty(7)
    no = 3 + len(PLANT_OUTPUTS)
    for i in range(n):
        plant.put(p_seat, seat[i])
        u = ctrl.fetch(c_out)
        data[i, :3] = u
        if estimates:
            data[i, no:] = ctrl.fetch(c_est)
        plant.put(p_act, data[i, :3])
        y = plant.fetch(p_out)
        data[i, 3:no] = y
        cin[:3] = acc[i]
        cin[3:] = y[i_loads]
        if noise_y is not None:
            cin[:3] += noise_a[i]
            cin[3:] += noise_y[i]
        ctrl.put(c_in, cin)
        t = t0 + i * h
        ctrl.step(t, h)
        plant.step(t, h)
    names = SEAT_INPUTS + ACTUATORS + PLANT_OUTPUTS + (ESTIMATES if estimates else [])
    return cosim.Record(t0 + np.arange(n) * h, names, np.hstack([seat, data]), h)


def run_skyhook(plant: cosim.Slave, seat: np.ndarray, h: float, c=(564.0, 2285.0, 72.5)) -> cosim.Record:
    """The diagonal skyhook damper of docs/controller.md section 5 (Fx = -564 x1', Fz = -2285 z1',
    My = -72.5 theta1', absolute rates), evaluated here in numpy from the plant's rates at t_i
    and applied over step i (the same Gauss-Seidel order as the FMU controller)."""
    n = len(seat)
    p_seat, p_act, p_out = plant.port(SEAT_INPUTS), plant.port(ACTUATORS), plant.port(PLANT_OUTPUTS)
    p_rates = plant.port(["x1_dot", "z1_dot", "theta1_dot"])
    c = np.asarray(c, dtype=float)
    data = np.empty((n, 3 + len(PLANT_OUTPUTS)))
    for i in range(n):
        plant.put(p_seat, seat[i])
        u = -c * plant.fetch(p_rates)
        plant.put(p_act, u)
        data[i, :3] = u
        data[i, 3:] = plant.fetch(p_out)
        plant.step(i * h, h)
    return cosim.Record(np.arange(n) * h, SEAT_INPUTS + ACTUATORS + PLANT_OUTPUTS,
                        np.hstack([seat, data]), h)
