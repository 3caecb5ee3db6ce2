"""The master loops over seatvib FMU instances (opened by `seatvib.fmu`): the one home of the
package's and the tests' fixed-step masters.

Co-Simulation, fixed communication step h (the plant integrates its linear model exactly with
the inputs held over each step, a zero-order hold):

* `plant_loop` / `run_plant`: the plant alone with a prescribed seat motion (and optional
  actuator loads).
* `ClosedLoop` / `run_closed_loop`: plant + `PolePlacementController`, Gauss-Seidel. For step i
  at t_i:

  1. set the plant's seat inputs w_i (seat motion sampled at t_i);
  2. read the plant's states x_i (no direct feed-through: valid before the actuator inputs);
  3. set the controller's inputs (x_i and the seat displacements ub_i), read its outputs
     u_i = -Kp (q_i - T ub_i) - Kv q'_i (direct feed-through, evaluated on get);
  4. set the plant's actuator inputs u_i, read the plant's outputs y_i (accelerations, head
     accelerations and seat loads: consistent with x_i, w_i and u_i at the same instant);
  5. doStep(t_i, h) on the controller (static, nothing to integrate) and on the plant, which holds
     w_i and u_i over [t_i, t_i + h].

  The sampled closed loop is x_{i+1} = Ad x_i + Bwd w_i + Bud (-K x_i + Kp T ub_i): the
  controller's outputs depend on its inputs directly and the plant's state outputs do not
  depend on the plant's inputs, so this order has no algebraic loop.

  With ``seat_mid`` given (the seat motion at t_i + h/2), the seat inputs are set a second time
  to w(t_i + h/2) just before doStep: the recorded row still has w(t_i) with the outputs computed
  from it, but the input held over the step is the midpoint value ("midpoint hold"), which makes
  the sampled plant second-order accurate in h instead of first-order (a plain hold of w(t_i)
  acts as a half-step input delay: at h = 1 ms it moves the vertical apparent mass peak by 2 %;
  the midpoint hold leaves 0.03 %).

  So the controller acts as a sampled-data law with a zero-order hold; recorded row i holds the
  state, inputs and outputs all at t_i (no half-step offset between states and inputs, which would
  bias accelerations). The exact discrete-time counterpart is
  `frequency.LinearModel.discrete_frf(..., gain=K)`. A `ClosedLoop` keeps its time between
  calls of `run`, so a run can be continued after changing a tunable parameter (``Fz_max``,
  ``enabled``) or an FMU state.

* `run_system`: vehicle -> plant <-> controller with the seat load back to the vehicle,
  Gauss-Seidel or Jacobi (the orders and the sampled system are in `seatvib.system`'s
  docstring, whose `simulate` sets the instances up and records the result).

Model Exchange:

* `rk4_events`: a fixed-step classical RK4 over the master's own state vector with state
  events. After each step the event indicators are compared with those at the start of the
  step; on a sign change the event is located by bisection on the step fraction (each trial
  point is an RK4 step of that fraction from the start of the step, so the located point lies
  on the integrator's own trajectory), to `event_tol` seconds, at the right end of the final
  bracket (where the sign has changed, as CVode reports roots); the event is handled there and
  the step finished from it, so the output grid stays t_k = t0 + k h.
* `SeatSystemME`: the ME instances of vehicle, plant and (optional) controller as one ODE
  X = [x_vehicle; x_plant] with every coupling resolved at every stage (the seat motion and the
  plant's states have no direct feedthrough, so one pass vehicle -> plant -> controller ->
  plant -> vehicle is exact); its event handler is the FMI 2.0 event mode of every instance
  (fmi2EnterEventMode, fmi2NewDiscreteStates until done, fmi2EnterContinuousTimeMode).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .fmu import MEInstance, Slave
from .interface import (
    ACTUATORS,
    CONTROLLER_INPUTS,
    GAIN_NAMES,
    PLANT_OUTPUTS,
    POLE_IM_NAMES,
    POLE_RE_NAMES,
    SATURATED,
    SEAT_INPUTS,
    SEAT_LOADS,
    SEAT_MOTION,
    SEAT_POSITIONS,
    STATES,
)

SCHEMES = ("gauss-seidel", "jacobi")


def controller_gain(ctrl: Slave) -> np.ndarray:
    """The controller's designed gain K (3 x 10) as it reports it (K[row,column])."""
    return ctrl.get(GAIN_NAMES).reshape(3, 10)


def controller_poles(ctrl: Slave) -> np.ndarray:
    """The closed-loop poles the controller reports (cl_pole_re/im[1..10])."""
    return ctrl.get(POLE_RE_NAMES) + 1j * ctrl.get(POLE_IM_NAMES)


# ---- records --------------------------------------------------------------------------------


@dataclass
class Record:
    """Time history: row i holds every recorded variable at t_i (inputs and outputs alike)."""

    t: np.ndarray
    names: list[str]
    data: np.ndarray
    h: float
    meta: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[:, self.names.index(name)]

    def columns(self, names) -> np.ndarray:
        """(N, len(names)): the recorded columns of `names`, in that order."""
        return self.data[:, [self.names.index(n) for n in names]]

    @property
    def fs(self) -> float:
        return 1.0 / self.h


def _check_seat(seat) -> np.ndarray:
    seat = np.asarray(seat, dtype=float)
    if seat.ndim != 2 or seat.shape[1] != 6:
        raise ValueError(f"seat motion must be (N, 6) [xs zs thetas xs' zs' thetas'], got {seat.shape}")
    return seat


# ---- the plant alone --------------------------------------------------------------------------


def plant_loop(plant: Slave, seat, h: float, actuators=None, outputs=PLANT_OUTPUTS, t0: float = 0.0,
               seat_mid=None) -> Record:
    """len(seat) steps of an initialised plant instance from t0: for each step set w_i (and u_i),
    read the outputs (consistent at t_i), [set w(t_i + h/2) when seat_mid is given,]
    doStep(t_i, h)."""
    seat = _check_seat(seat)
    mid = None if seat_mid is None else _check_seat(seat_mid)
    n = len(seat)
    act = np.zeros((n, 3)) if actuators is None else np.asarray(actuators, dtype=float)
    V = np.hstack([seat, act])
    pin = plant.port(SEAT_INPUTS + ACTUATORS)
    pseat = plant.port(SEAT_INPUTS)
    pout = plant.port(outputs)
    data = np.empty((n, len(outputs)))
    for i in range(n):
        plant.put(pin, V[i])
        data[i] = plant.fetch(pout)
        if mid is not None:
            plant.put(pseat, mid[i])
        plant.step(t0 + i * h, h)
    names = SEAT_INPUTS + ACTUATORS + list(outputs)
    return Record(t0 + np.arange(n) * h, names, np.hstack([V, data]), h)


def run_plant(plant_fmu, seat, h: float, params: dict | None = None, actuators=None,
              outputs=PLANT_OUTPUTS, t0: float = 0.0, seat_mid=None) -> Record:
    """`plant_loop` on a new plant instance with the start values `params`."""
    with Slave(plant_fmu, "plant") as plant:
        plant.start(params, t0)
        return plant_loop(plant, seat, h, actuators, outputs, t0, seat_mid)


# ---- plant + controller ---------------------------------------------------------------------


class ClosedLoop:
    """An initialised plant and controller instance stepped Gauss-Seidel in the order of the
    module docstring. `t` is the time of the next step; each `run` continues from it."""

    def __init__(self, plant: Slave, ctrl: Slave, outputs=PLANT_OUTPUTS, t0: float = 0.0):
        self.plant = plant
        self.ctrl = ctrl
        self.outputs = list(outputs)
        self.t = t0
        self.gain = controller_gain(ctrl)
        self.poles = controller_poles(ctrl)
        self._p_seat = plant.port(SEAT_INPUTS)
        self._p_states = plant.port(STATES)
        self._p_act = plant.port(ACTUATORS)
        self._p_out = plant.port(self.outputs)
        self._c_in = ctrl.port(CONTROLLER_INPUTS)
        self._c_out = ctrl.port(ACTUATORS)
        self._c_sat = ctrl.vrs(SATURATED)

    def set_enabled(self, on: bool):
        """Between steps: switch the controller on or off (its tunable Boolean `enabled`)."""
        self.ctrl.set_values({"enabled": bool(on)})

    def run(self, seat, h: float, seat_mid=None, flags: bool = False) -> Record:
        """len(seat) steps from `t`; seat[i] = seat motion at t_i. The record holds the seat
        motion, the forces u_i, the plant's `outputs` and, with `flags`, the controller's
        saturation flags (Fx_saturated ... as 0.0 / 1.0); meta: the gain K and poles."""
        seat = _check_seat(seat)
        mid = None if seat_mid is None else _check_seat(seat_mid)
        n = len(seat)
        plant, ctrl = self.plant, self.ctrl
        p_seat, p_states, p_act, p_out = self._p_seat, self._p_states, self._p_act, self._p_out
        c_in, c_out = self._c_in, self._c_out
        nout = len(self.outputs)
        data = np.empty((n, 3 + nout + (3 if flags else 0)))
        cin = np.empty(len(CONTROLLER_INPUTS))
        t0 = self.t
        for i in range(n):
            w = seat[i]
            plant.put(p_seat, w)                       # 1
            cin[:10] = plant.fetch(p_states)           # 2
            cin[10:] = w[:3]
            ctrl.put(c_in, cin)                        # 3
            u = ctrl.fetch(c_out)
            if flags:
                data[i, 3 + nout:] = ctrl.fmu.getBoolean(self._c_sat)
            plant.put(p_act, u)                        # 4
            data[i, :3] = u
            data[i, 3:3 + nout] = plant.fetch(p_out)
            if mid is not None:
                plant.put(p_seat, mid[i])
            t = t0 + i * h
            ctrl.step(t, h)                            # 5
            plant.step(t, h)
        self.t = t0 + n * h
        names = SEAT_INPUTS + ACTUATORS + self.outputs + (SATURATED if flags else [])
        return Record(t0 + np.arange(n) * h, names, np.hstack([seat, data]), h,
                      {"K": self.gain, "poles": self.poles})


def run_closed_loop(plant_fmu, controller_fmu, seat, h: float, plant_params: dict | None = None,
                    controller_params: dict | None = None, enabled: bool = True,
                    outputs=PLANT_OUTPUTS, t0: float = 0.0, seat_mid=None) -> Record:
    """`ClosedLoop.run` on new plant and controller instances with the start values
    `plant_params` and `controller_params` (`enabled` unless they set it). The record's meta
    holds the controller's reported gain K and closed-loop poles."""
    cparams = dict(controller_params or {})
    cparams.setdefault("enabled", bool(enabled))
    with Slave(plant_fmu, "plant") as plant, Slave(controller_fmu, "controller") as ctrl:
        plant.start(plant_params, t0)
        ctrl.start(cparams, t0)
        return ClosedLoop(plant, ctrl, outputs, t0).run(seat, h, seat_mid)




# ---- vehicle -> plant <-> controller, co-simulation ---------------------------------------------


def run_system(veh: Slave, plant: Slave, ctrl: Slave | None, vehicle_outputs, n: int, h: float,
               scheme: str = "gauss-seidel", progress=None):
    """n steps of the coupled system from t = 0 (initialised instances; `ctrl` None: no
    controller, the actuator inputs stay 0) in the order of `scheme` (seatvib.system's
    docstring). Returns (V, Y, U): the vehicle's `vehicle_outputs`, the plant's PLANT_OUTPUTS
    and the forces, rows 0..n at t_k = k h (row 0 the consistent snapshot at t = 0).
    progress(fraction) about every 2 % of the steps."""
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
    vehicle_outputs = list(vehicle_outputs)
    npl = len(PLANT_OUTPUTS)
    V = np.zeros((n + 1, len(vehicle_outputs)))
    Y = np.zeros((n + 1, npl))
    U = np.zeros((n + 1, 3))
    v_seat = veh.port(SEAT_MOTION)
    v_loads = veh.port(SEAT_LOADS)
    v_all = veh.port(vehicle_outputs)
    p_seat = plant.port(SEAT_MOTION)
    p_act = plant.port(ACTUATORS)
    p_states = plant.port(STATES)
    p_all = plant.port(PLANT_OUTPUTS)
    if ctrl is not None:
        c_in = ctrl.port(CONTROLLER_INPUTS)
        c_out = ctrl.port(ACTUATORS)
    cin = np.zeros(len(CONTROLLER_INPUTS))
    u = np.zeros(3)
    every = max(1, n // 50)

    # consistent snapshot at t_0
    s = veh.fetch(v_seat).copy()
    plant.put(p_seat, s)
    if ctrl is not None:
        cin[:10] = plant.fetch(p_states)
        cin[10:] = s[:3]
        ctrl.put(c_in, cin)
        u = ctrl.fetch(c_out).copy()
    plant.put(p_act, u)
    y = plant.fetch(p_all)
    veh.put(v_loads, y[npl - 3:])
    V[0] = veh.fetch(v_all)
    Y[0] = y
    U[0] = u

    if scheme == "gauss-seidel":
        for k in range(n):
            t = k * h
            veh.step(t, h)                              # 1 vehicle step (L_k held)
            s = veh.fetch(v_seat)                       #   s_{k+1}: states only
            plant.put(p_seat, s)                        # 2 plant inputs s_{k+1}, u_k
            plant.step(t, h)                            # 3 plant step
            if ctrl is not None:
                ctrl.step(t, h)                         # 4 controller step (static law)
                cin[:10] = plant.fetch(p_states)        #   inputs x_{k+1}, ub_{k+1}
                cin[10:] = s[:3]
                ctrl.put(c_in, cin)
                u = ctrl.fetch(c_out)                   #   evaluate u_{k+1}
                plant.put(p_act, u)                     # 5 plant actuator inputs
            y = plant.fetch(p_all)                      #   loads L_{k+1} (and all outputs)
            veh.put(v_loads, y[npl - 3:])               #   -> vehicle seat-load inputs
            V[k + 1] = veh.fetch(v_all)                 # 6 record t_{k+1}
            Y[k + 1] = y
            U[k + 1] = u
            if progress is not None and (k + 1) % every == 0:
                progress((k + 1) / n)
    else:
        # Jacobi: each FMU steps from the outputs the others had after the previous step
        # (read right after their doStep, before any new input is set), as libcosim, ecos
        # and fmpy.ssp do. The recorded row k+1 holds those post-step outputs.
        vs = V[0][[vehicle_outputs.index(m) for m in SEAT_MOTION]].copy()
        xs_ = np.array([Y[0][PLANT_OUTPUTS.index(m)] for m in STATES])
        loads = Y[0][npl - 3:].copy()
        uu = u.copy()
        for k in range(n):
            t = k * h
            plant.put(p_seat, vs)
            plant.put(p_act, uu)
            veh.put(v_loads, loads)
            if ctrl is not None:
                cin[:10] = xs_
                cin[10:] = vs[:3]
                ctrl.put(c_in, cin)
            veh.step(t, h)
            plant.step(t, h)
            if ctrl is not None:
                ctrl.step(t, h)
            V[k + 1] = veh.fetch(v_all)
            y = plant.fetch(p_all)
            Y[k + 1] = y
            if ctrl is not None:
                uu = ctrl.fetch(c_out).copy()
            U[k + 1] = uu
            vs = veh.fetch(v_seat).copy()
            xs_ = y[:10].copy()
            loads = y[npl - 3:].copy()
            if progress is not None and (k + 1) % every == 0:
                progress((k + 1) / n)
    return V, Y, U


# ---- Model Exchange: fixed-step RK4 with state events --------------------------------------------


@dataclass
class Event:
    """A located state event: its time and the indicators that changed sign."""

    t: float
    indicators: list[int]


def _rk4(rhs, t: float, X: np.ndarray, h: float) -> np.ndarray:
    k1 = rhs(t, X)
    k2 = rhs(t + h / 2, X + h / 2 * k1)
    k3 = rhs(t + h / 2, X + h / 2 * k2)
    k4 = rhs(t + h, X + h * k3)
    return X + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def _crossed(z0: np.ndarray, z1: np.ndarray) -> np.ndarray:
    return np.nonzero((z0 > 0) != (z1 > 0))[0]


def rk4_events(rhs, X0, h: float, n: int, indicators=None, on_event=None, record=None,
               t0: float = 0.0, event_tol: float = 1e-12) -> tuple[np.ndarray, list[Event]]:
    """n RK4 steps of X' = rhs(t, X) from (t0, X0), see the module docstring. indicators(t, X)
    -> the event indicators (None: no events); on_event(t, X) handles an event at a located
    point; record(k, t, X) is called at every grid point t_k (k = 0..n). Returns the state at
    t0 + n h and the located events."""
    X = np.asarray(X0, dtype=float).copy()
    events: list[Event] = []
    if record is not None:
        record(0, t0, X)
    z = None if indicators is None else np.asarray(indicators(t0, X), dtype=float)
    for k in range(n):
        t, t_end = t0 + k * h, t0 + (k + 1) * h
        dt = h
        while True:
            X1 = _rk4(rhs, t, X, dt)
            if z is None or not z.size:
                break
            z1 = np.asarray(indicators(t_end, X1), dtype=float)
            if not _crossed(z, z1).size:
                z = z1
                break
            lo, hi = 0.0, 1.0  # fractions of dt: no crossing at lo, a crossing at hi
            X_hi, z_hi = X1, z1
            while (hi - lo) * dt > event_tol:
                mid = 0.5 * (lo + hi)
                X_mid = _rk4(rhs, t, X, mid * dt)
                z_mid = np.asarray(indicators(t + mid * dt, X_mid), dtype=float)
                if _crossed(z, z_mid).size:
                    hi, X_hi, z_hi = mid, X_mid, z_mid
                else:
                    lo = mid
            t_e = t + hi * dt
            events.append(Event(t_e, [int(i) for i in _crossed(z, z_hi)]))
            if on_event is not None:
                on_event(t_e, X_hi)
            X = X_hi
            z = np.asarray(indicators(t_e, X), dtype=float)
            t, dt = t_e, t_end - t_e
            if hi == 1.0:
                X1 = X
                break
        X = X1
        if record is not None:
            record(k + 1, t_end, X)
    return X, events


class SeatSystemME:
    """Vehicle, plant and optional controller ME instances (`seatvib.fmu.MEInstance`, each
    initialised, in continuous-time mode) as one ODE X = [x_vehicle; x_plant]; see the module
    docstring. `couple(t, X)` sets time, states and every coupled input; after it the
    instances' outputs are those of (t, X)."""

    def __init__(self, veh: MEInstance, plant: MEInstance, ctrl: MEInstance | None = None):
        self.veh, self.plant, self.ctrl = veh, plant, ctrl
        self.instances = [m for m in (veh, plant, ctrl) if m is not None]
        self.nv = veh.nx

    def states(self) -> np.ndarray:
        return np.concatenate([self.veh.states(), self.plant.states()])

    def couple(self, t: float, X):
        for m in self.instances:
            m.set_time(t)
        self.veh.set_states(X[:self.nv])
        self.plant.set_states(X[self.nv:])
        self.couple_inputs()

    def couple_inputs(self):
        """Every coupled input from the outputs at the instances' current time and states."""
        veh, plant, ctrl = self.veh, self.plant, self.ctrl
        seat = veh.get(SEAT_MOTION)  # states only: no dependency on the loads
        plant.set(SEAT_MOTION, seat)
        if ctrl is not None:
            ctrl.set(STATES, plant.get(STATES))
            ctrl.set(SEAT_POSITIONS, seat[:3])
            plant.set(ACTUATORS, ctrl.get(ACTUATORS))
        veh.set(SEAT_LOADS, plant.get(SEAT_LOADS))

    def rhs(self, t: float, X) -> np.ndarray:
        self.couple(t, X)
        return np.concatenate([self.veh.derivatives(), self.plant.derivatives()])

    def indicators(self, t: float, X) -> np.ndarray:
        self.couple(t, X)
        return np.concatenate([m.event_indicators() for m in self.instances if m.nz])

    def has_events(self) -> bool:
        return any(m.nz for m in self.instances)

    def on_event(self, t: float, X):
        """FMI 2.0 event mode of every instance at (t, X): time, states and inputs of (t, X)
        (set in continuous-time mode), fmi2EnterEventMode, fmi2NewDiscreteStates until done,
        the couplings again (the controller's new saturation branch changes the plant's
        actuator inputs and so the seat loads), fmi2EnterContinuousTimeMode."""
        self.couple(t, X)
        for m in self.instances:
            m.enter_event_mode()
        for m in self.instances:
            m.new_discrete_states()
        self.couple_inputs()
        for m in self.instances:
            m.enter_continuous_time_mode()

    def run(self, h: float, n: int, record=None, event_tol: float = 1e-12):
        """`rk4_events` from the instances' current states at t = 0; record(k, t, X) is called
        with the couplings of (t, X) set (read any output there). Returns (X_end, events)."""
        def rec(k, t, X):
            self.couple(t, X)
            record(k, t, X)

        return rk4_events(self.rhs, self.states(), h, n,
                          self.indicators if self.has_events() else None, self.on_event,
                          None if record is None else rec, event_tol=event_tol)


__all__ = ["SCHEMES", "ClosedLoop", "Event", "Record", "SeatSystemME", "controller_gain", "controller_poles",
           "plant_loop", "rk4_events", "run_closed_loop", "run_plant", "run_system"]
