"""The coupled system as ONE continuous linear state space (numpy/scipy): the reference that the
co-simulation of `seatvib.system` converges to as the communication step h -> 0.

Pieces (none of them taken from the project's Rust code):

* the vehicle from its documented equations (crates/vehicle/src/quarter_car.rs and the
  QuarterCarSeat FMU's documentation), with the parameter values read from the vehicle FMU's
  modelDescription start values (overridable), e.g. the quarter car
  ``x_v = [z_u, z_s, z_f, z_u', z_s', z_f']``::

      m_u z_u'' = k_t (r - z_u) - k_s (z_u - z_s) - c_s (z_u' - z_s')
      m_s z_s'' = k_s (z_u - z_s) + c_s (z_u' - z_s') - k_f (z_s - z_f) - c_f (z_s' - z_f')
      m_f z_f'' = k_f (z_s - z_f) + c_f (z_s' - z_f') + seat_Fz

  with seat_z = z_f, seat_vz = z_f' (seat_x = seat_pitch = 0);
* the seated body: A, Bu, Bw of python/src/seatvib/data/reference.json (x' = A x + Bw w + Bu u) and its
  seat loads (docs/model.md section 3) ``L = [kx (x1-xs) + cx (x1'-xs') - Fx, kz (z1-zs) + cz (z1'-zs')
  - Fz, ktheta (theta1-thetas) + ctheta (theta1'-thetas') - My]`` with the parameters of
  reference.json;
* the controller's law ``u = -K x + Kp T ub`` (docs/controller.md section 2) with the gain K the
  controller FMU reports (K[row,column]); K = 0 is the open loop.

With s = C_s x_v the seat motion, the loads L = C_l x + D_l s - u and u = -K x + Kp T s_pos::

    x_v' = A_v x_v + B_r r(t) + B_L L
    x'   = A x + Bw s + Bu u

is linear in X = [x_v; x] with the road r(t) as its only input. `Monolithic.simulate` integrates
it with scipy.signal.lsim (exact matrix exponential for an input that is linear between the
samples of a fine grid, default dt = 1e-4 s; for the sine and bump roads the interpolation
error is below 1e-6 relative) and returns the signal names of `seatvib.system.simulate`.

Roads: the vehicle FMU's sine and half-cosine bump modes are evaluated analytically (their
documented formulas); the ISO 8608 mode is sampled from the vehicle FMU's own ``road_z_front``
output (the road does not depend on the loads), or any callable r(t) may be given.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.signal

from . import cosim
from .frequency import DEFAULT_REFERENCE as REFERENCE_JSON
from .frequency import T_MAP
from .interface import (ACCELERATIONS, ACTUATORS, HEAD, LOADS, ROAD_MODES, SEAT_ACCELERATIONS, SEAT_MOTION,
                        STATES, STROKES)


# ---- the seated body --------------------------------------------------------------------------


@dataclass
class Body:
    A: np.ndarray
    Bu: np.ndarray
    Bw: np.ndarray
    p: dict

    @classmethod
    def from_reference(cls, path=None) -> "Body":
        path = Path(path) if path is not None else REFERENCE_JSON
        if not path.is_file():
            raise FileNotFoundError(f"{path} not found (tests/data/README.md says what it is)")
        d = json.loads(path.read_text())
        return cls(np.array(d["A"], float), np.array(d["Bu"], float), np.array(d["Bw"], float),
                   dict(d["parameters"]))

    def loads(self) -> tuple[np.ndarray, np.ndarray]:
        """(C_l (3x10), D_l (3x6)): L = C_l x + D_l w - u."""
        p = self.p
        k = [p["kx"], p["kz"], p["ktheta"]]
        c = [p["cx"], p["cz"], p["ctheta"]]
        C = np.zeros((3, 10))
        D = np.zeros((3, 6))
        for i in range(3):
            C[i, i], C[i, 5 + i] = k[i], c[i]
            D[i, i], D[i, 3 + i] = -k[i], -c[i]
        return C, D

    def head(self) -> np.ndarray:
        """(2x5): [head_ax, head_az] = H q'' (linearised, as in docs/controller.md section 5)."""
        p = self.p
        return np.array([[1, 0, p["nz"], p["hz"], 0], [0, 1, -p["nx"], -p["hx"], 0]], float)


# ---- vehicles ---------------------------------------------------------------------------------


@dataclass
class Vehicle:
    """A linear vehicle: x_v' = A x_v + B_r r + B_L L; seat motion s = C_s x_v; names of the
    states; `road` maps time (array) to the road input (len(t), n_r)."""

    A: np.ndarray
    B_r: np.ndarray
    B_L: np.ndarray
    C_s: np.ndarray
    state_names: list[str]
    road: object
    # extra outputs: name -> ("x" | "xd", [(state index, coefficient), ...]): a combination of the
    # vehicle's states ("x") or of their derivatives ("xd")
    outputs: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)


def _bump(xi, height, length):
    xi = np.asarray(xi, float)
    inside = (xi >= 0.0) & (xi <= length)
    return np.where(inside, height * np.sin(np.pi * np.clip(xi, 0.0, length) / length), 0.0)


def road_function(params: dict, fmu=None):
    """The road height r(t) (vectorised) of the vehicle FMU's road parameters (road_mode etc.):
    sine and bump analytically; iso8608 sampled from the FMU itself on demand."""
    mode = ROAD_MODES.get(int(params.get("road_mode", 1)), "?")
    if mode == "sine":
        a, f = params["sine_amplitude"], params["sine_frequency"]
        return lambda t: a * np.sin(2 * math.pi * f * np.asarray(t, float))
    if mode == "bump":
        v, pos = params["speed"], params["bump_position"]
        height, length = params["bump_height"], params["bump_length"]
        return lambda t: np.where(np.asarray(t) < 0, 0.0, _bump(v * np.asarray(t, float) - pos, height, length))
    if mode == "iso8608":
        if fmu is None:
            raise ValueError("the ISO 8608 road is sampled from the vehicle FMU: pass fmu")
        return FmuRoad(fmu, params)
    raise ValueError(f"road_mode {mode}: give the road as a callable r(t)")


class FmuRoad:
    """r(t) sampled from the vehicle FMU's road_z_front output on the grid of the call (the
    FMU alone, no load; its road is a function of time only)."""

    def __init__(self, fmu, params: dict):
        self.fmu = fmu
        self.params = params

    def __call__(self, t):
        t = np.asarray(t, float)
        dt = float(t[1] - t[0])
        out = np.empty(len(t))
        with cosim.Slave(self.fmu, "road") as veh:
            md = cosim.model_description(self.fmu)
            settable = {v.name for v in md.modelVariables if v.causality == "parameter"}
            veh.start({k: v for k, v in self.params.items() if k in settable})
            port = veh.port(["road_z_front"])
            out[0] = veh.fetch(port)[0]
            for i in range(1, len(t)):
                veh.step(t[i - 1], dt)
                out[i] = veh.fetch(port)[0]
        return out


QUARTER_CAR_PARAMETERS = ["unsprung_mass", "sprung_mass", "seat_mass", "suspension_stiffness",
                          "suspension_damping", "tyre_stiffness", "seat_stiffness", "seat_damping"]


def quarter_car(fmu, params: dict | None = None, road=None) -> Vehicle:
    """The QuarterCarSeat equations with the FMU's start values (overridden by `params`)."""
    p = cosim.start_values(fmu)
    missing = [n for n in QUARTER_CAR_PARAMETERS if n not in p]
    if missing:
        raise ValueError(f"{fmu} is not a QuarterCarSeat (no parameters {missing})")
    p.update(params or {})
    mu, ms, mf = p["unsprung_mass"], p["sprung_mass"], p["seat_mass"]
    ks, cs, kt = p["suspension_stiffness"], p["suspension_damping"], p["tyre_stiffness"]
    kf, cf = p["seat_stiffness"], p["seat_damping"]
    M = np.diag([mu, ms, mf])
    Kq = np.array([[kt + ks, -ks, 0], [-ks, ks + kf, -kf], [0, -kf, kf]], float)
    Cq = np.array([[cs, -cs, 0], [-cs, cs + cf, -cf], [0, -cf, cf]], float)
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Mi @ Kq, -Mi @ Cq]])
    B_r = np.zeros((6, 1))
    B_r[3, 0] = kt / mu
    B_L = np.zeros((6, 3))
    B_L[5, 1] = 1.0 / mf  # the occupant's vertical load acts on the seat frame
    C_s = np.zeros((6, 6))
    C_s[1, 2] = 1.0  # seat_z = z_f
    C_s[4, 5] = 1.0  # seat_vz = z_f'
    r = road_function(p, fmu) if road is None else road
    outputs = {"unsprung_z": ("x", [(0, 1.0)]), "sprung_z": ("x", [(1, 1.0)]),
               "sprung_az": ("xd", [(4, 1.0)]), "seat_az": ("xd", [(5, 1.0)]),
               "suspension_deflection": ("x", [(1, 1.0), (0, -1.0)]),
               "seat_suspension_deflection": ("x", [(2, 1.0), (1, -1.0)])}
    return Vehicle(A, B_r, B_L, C_s, ["z_u", "z_s", "z_f", "z_u_dot", "z_s_dot", "z_f_dot"],
                   _as_matrix_road(r), outputs, p)


def _as_matrix_road(r):
    def road(t):
        v = np.asarray(r(t), float)
        return v.reshape(len(t), -1)
    return road


# ---- the assembled system -----------------------------------------------------------------------


def controller_gain(controller_fmu=None, controller_params: dict | None = None) -> np.ndarray:
    """The gain K (3 x 10) the controller FMU reports after initialisation."""
    if controller_fmu is None:
        controller_fmu = cosim.plant_and_controller()[1]
    with cosim.Slave(controller_fmu, "controller") as c:
        c.start(controller_params)
        return cosim.controller_gain(c)


@dataclass
class Monolithic:
    vehicle: Vehicle
    body: Body
    K: np.ndarray  # (3, 10); zeros: open loop

    @property
    def n_v(self) -> int:
        return self.vehicle.A.shape[0]

    def matrices(self):
        """(A_full, B_full, outputs) of X = [x_v; x]; outputs maps name -> (row of X, row of
        the road input) such that y = row_X @ X + row_r @ r."""
        veh, body, K = self.vehicle, self.body, self.K
        nv = self.n_v
        Cl, Dl = body.loads()
        Kp = K[:, :5]
        Cs = veh.C_s
        Gs = Kp @ T_MAP @ Cs[:3]  # u = -K x + Gs x_v
        # u = U_v x_v + U_x x ; s = Cs x_v ; L = Cl x + Dl s - u
        U_v, U_x = Gs, -K
        L_v, L_x = Dl @ Cs - U_v, Cl - U_x
        A = np.block([
            [veh.A + veh.B_L @ L_v, veh.B_L @ L_x],
            [body.Bw @ Cs + body.Bu @ U_v, body.A + body.Bu @ U_x],
        ])
        nr = veh.B_r.shape[1]
        B = np.vstack([veh.B_r, np.zeros((10, nr))])
        n = nv + 10
        out = {}
        zero_r = np.zeros(nr)

        def put(name, row, rrow=None):
            out[name] = (np.asarray(row, float), zero_r if rrow is None else np.asarray(rrow, float))

        for i, nm in enumerate(SEAT_MOTION):
            put(nm, np.concatenate([Cs[i], np.zeros(10)]))
        for i, nm in enumerate(STATES):
            e = np.zeros(n)
            e[nv + i] = 1.0
            put(nm, e)
        for i, nm in enumerate(ACTUATORS):
            put(nm, np.concatenate([U_v[i], U_x[i]]))
        for i, nm in enumerate(LOADS):
            put(nm, np.concatenate([L_v[i], L_x[i]]))
        # absolute accelerations: rows 5..9 of x' (and of x_v' for the vehicle)
        qdd = A[nv + 5:nv + 10]
        qdd_r = B[nv + 5:nv + 10]
        for i, nm in enumerate(ACCELERATIONS):
            put(nm, qdd[i], qdd_r[i])
        H = body.head()
        for i, nm in enumerate(HEAD):
            put(nm, H[i] @ qdd, H[i] @ qdd_r)
        # seat accelerations: the derivative of the seat velocity outputs
        for i, nm in enumerate(SEAT_ACCELERATIONS):
            row = np.concatenate([Cs[3 + i], np.zeros(10)])
            put(nm, row @ A, row @ B)
        for nm, (kind, coeffs) in veh.outputs.items():
            if nm in out:
                continue
            e = np.zeros(n)
            for idx, c in coeffs:
                e[idx] = c
            if kind == "xd":  # a combination of state derivatives
                put(nm, e @ A, e @ B)
            else:
                put(nm, e)
        for nm, (a, b) in STROKES.items():
            put(nm, out[a][0] - out[b][0])
        return A, B, out

    def poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.matrices()[0])

    def simulate(self, t_end: float, dt: float = 1e-4, names=None) -> dict[str, np.ndarray]:
        """From rest (X = 0, the road 0 at t <= 0) to t_end on the grid k dt: {name: array},
        with "time". Exact for a road linear between the grid points (scipy.signal.lsim, first-
        order hold)."""
        A, B, out = self.matrices()
        n = int(round(t_end / dt))
        t = np.arange(n + 1) * dt
        r = self.vehicle.road(t)
        names = list(out) if names is None else list(names)
        C = np.array([out[nm][0] for nm in names])
        D = np.array([out[nm][1] for nm in names])
        _, y, _ = scipy.signal.lsim((A, B, C, D), r, t, interp=True)
        y = np.asarray(y).reshape(len(t), len(names))
        res = {"time": t}
        for j, nm in enumerate(names):
            res[nm] = y[:, j]
        return res


def quarter_car_system(vehicle_fmu, closed_loop: bool = True, vehicle_params: dict | None = None,
                       controller_fmu=None, controller_params: dict | None = None, road=None,
                       reference=None) -> Monolithic:
    """QuarterCarSeat + seated body (+ controller) as one state space."""
    veh = quarter_car(vehicle_fmu, vehicle_params, road)
    body = Body.from_reference(reference)
    K = controller_gain(controller_fmu, controller_params) if closed_loop else np.zeros((3, 10))
    return Monolithic(veh, body, K)


def sample(reference: dict, t: np.ndarray) -> dict[str, np.ndarray]:
    """The reference at the instants t (which must lie on its grid)."""
    tr = reference["time"]
    dt = tr[1] - tr[0]
    idx = np.rint(np.asarray(t) / dt).astype(int)
    if np.max(np.abs(tr[idx] - t)) > 1e-9 * max(1.0, float(np.max(t))):
        raise ValueError("the instants are not on the reference grid")
    return {k: v[idx] for k, v in reference.items()}


__all__ = ["Body", "Vehicle", "Monolithic", "quarter_car", "quarter_car_system", "road_function",
           "controller_gain", "sample"]
