"""The coupled system vehicle -> plant <-> controller, with the occupant's load back to the
vehicle: a fixed-step fmpy master over three `seatvib.fmu.Slave` instances (the FMU paths are
those of `seatvib.cosim`, the loop itself is `seatvib.master.run_system`; the names those of
`seatvib.interface`).

Components and connections (the same as the SSP of `seatvib.ssp`)
----------------------------------------------------------------
* vehicle (`QuarterCarSeat`, `HalfCarSeat` or any FMU that implements the seat port): outputs
  the seat motion ``seat_x seat_z seat_pitch seat_vx seat_vz seat_pitch_rate`` (and, optionally,
  ``seat_ax seat_az seat_pitch_acc``), takes the occupant's load ``seat_Fx seat_Fz seat_My``;
* plant (`SeatedBody5DOF`): seat motion and actuator loads ``Fx Fz My`` in; the ten states, the
  accelerations, head accelerations and seat loads out;
* controller (`PolePlacementController`): the plant's ten states and the seat displacements
  ``seat_x seat_z seat_pitch`` in, ``Fx Fz My`` out.

    vehicle.seat_*  -> plant.seat_*  and  controller.seat_x/z/pitch
    plant.x1 ... s3_dot -> controller.x1 ... s3_dot
    controller.Fx/Fz/My -> plant.Fx/Fz/My
    plant.seat_Fx/Fz/My -> vehicle.seat_Fx/Fz/My

Open loop: the controller's Boolean parameter ``enabled`` = false (it outputs zero), or no
controller instance at all (``controller=False``: the plant's actuator inputs stay 0). Both give
the same result.

Master algorithm: Gauss-Seidel (``scheme="gauss-seidel"``, the default)
---------------------------------------------------------------------
Fixed communication step h; at t_k every FMU holds its inputs constant over [t_k, t_k + h]
(zero-order hold; the FMUs integrate their linear dynamics exactly for held inputs). After the
initialisation the snapshot at t_0 is made consistent (seat motion -> controller -> plant loads
-> vehicle). Then for k = 0, 1, ...:

1. **vehicle step** doStep(t_k, h) with the loads L_k held  -> vehicle state at t_{k+1};
2. **plant inputs**: the vehicle's seat motion s_{k+1} (just computed) and the controller's
   forces u_k (set at the end of the previous step);
3. **plant step** doStep(t_k, h), holding s_{k+1} and u_k -> plant state x_{k+1};
4. **controller inputs**: doStep(t_k, h) of the controller (a static law: nothing to
   integrate), then its inputs x_{k+1} and ub_{k+1} = (seat_x, seat_z, seat_pitch) of s_{k+1};
   **evaluate** u_{k+1} = -Kp (q_{k+1} - T ub_{k+1}) - Kv q'_{k+1} (fmi2GetReal: the law feeds
   through);
5. the plant's actuator inputs u_{k+1}; the plant's seat loads L_{k+1} = L(x_{k+1}, s_{k+1},
   u_{k+1}) become the **vehicle's seat-load inputs**;
6. record row k+1: every output of the three FMUs at t_{k+1}, each evaluated with the inputs
   of t_{k+1} (seat accelerations with L_{k+1}, plant accelerations with s_{k+1}, u_{k+1}), so
   a row is one consistent instant.

The sampled system is

    v_{k+1} = Phi v_k + Gamma_L L_k + (road, first-order hold inside the vehicle)
    x_{k+1} = Ad x_k + Bwd s_{k+1} + Bud u_k,         s = seat motion of v
    u_{k+1} = law(x_{k+1}, s_{k+1}),                  L_{k+1} = L(x_{k+1}, s_{k+1}, u_{k+1}).

Why there is no algebraic loop: the vehicle's seat-motion outputs are functions of its state
only (no direct feedthrough from seat_F*: declared in its ModelStructure, checked by
`check_seat_port`), and the plant's ten state outputs are functions of its state only. So s_{k+1}
is known after the vehicle step without the loads, x_{k+1} after the plant step without u, and u
and L are explicit functions of (x, s): every value is computed once per step, no iteration. The
coupling error is that of the holds: L over the vehicle step and u over the plant step are
values from the start of the step, s over the plant step the value at its end, so the scheme
converges with order 1 in h (measured in tests/python/test_system.py against the monolithic
model of `seatvib.monolithic`).

Jacobi (``scheme="jacobi"``): what libcosim, ecos and fmpy's `simulate_ssp` do. Every FMU
steps from the values read after the previous step: the plant gets s_k and u_{k-1} (one step of
actuator delay), the vehicle gets the plant's loads as output after its previous step. Also
first order, with a different error constant; this master reproduces those masters to
round-off, which is how the tests compare them.

Results
-------
`simulate` returns a `SystemResult`: ``data`` is a structured numpy array with one field per
recorded signal (``time``, the vehicle's outputs by their names, the plant's outputs, the
controller's ``Fx Fz My`` (zeros without a controller) and the relative strokes ``stroke_x =
x1 - seat_x``, ``stroke_z = z1 - seat_z``, ``stroke_pitch = theta1 - seat_pitch``); a vehicle
output whose name collides with a plant name is recorded as ``vehicle.<name>``.
``result["z1"]`` gives a column, ``result.as_dict()`` all of them.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field

import numpy as np

from . import cosim, fmu, master
from .cosim import Slave, plant_and_controller, vehicle_fmu
from .interface import (
    ACTUATORS,
    PLANT_OUTPUTS,
    SEAT_ACCELERATIONS,
    SEAT_LOADS,
    SEAT_MOTION,
    SEAT_PORT_UNITS,
    SEAT_POSITIONS,
    STROKES,
)
from .master import SCHEMES


# ---- the seat port contract ------------------------------------------------------------------


class SeatPortError(ValueError):
    """A vehicle FMU does not implement the seat port."""


@dataclass
class SeatPort:
    """What a vehicle FMU offers beyond the required seat port."""

    model_identifier: str
    accelerations: list[str]  # the optional seat_ax seat_az seat_pitch_acc it has
    outputs: list[str]  # all its Real outputs, in value-reference order
    warnings: list[str] = field(default_factory=list)


def check_seat_port(fmu_path, interface: str = fmu.CO_SIMULATION) -> SeatPort:
    """Checks that the FMU `fmu_path` implements the seat port for `interface` (the master's:
    "CoSimulation", default, or "ModelExchange"): FMI 2.0 with that interface; Real outputs
    seat_x seat_z seat_pitch seat_vx seat_vz seat_pitch_rate; Real inputs seat_Fx seat_Fz seat_My;
    units as the plant's where the FMU declares units; the six seat-motion outputs without
    direct feedthrough from the load inputs (declared dependencies). An output whose
    dependencies are not declared at all is accepted with a warning (FMI 2.0 then means "may
    depend on every input"; the master never iterates, so such a vehicle is coupled with the
    loads of the start of the step). Raises SeatPortError listing every problem."""
    md = cosim.model_description(fmu_path)
    problems: list[str] = []
    warnings: list[str] = []
    if md.fmiVersion != "2.0":
        problems.append(f"FMI version {md.fmiVersion}, need 2.0")
    if interface not in fmu.interfaces(fmu_path):
        problems.append(f"no {interface} interface")
    by_name = {v.name: v for v in md.modelVariables}
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]

    def check(name: str, causality: str, required: bool = True) -> bool:
        v = by_name.get(name)
        if v is None:
            if required:
                problems.append(f"missing {causality} {name}")
            return False
        if v.causality != causality:
            problems.append(f"{name} has causality {v.causality}, need {causality}")
        if v.type != "Real":
            problems.append(f"{name} is {v.type}, need Real")
        unit = cosim.variable_unit(v)
        if unit and unit != SEAT_PORT_UNITS[name]:
            problems.append(f"{name} has unit {unit}, need {SEAT_PORT_UNITS[name]}")
        return True

    for n in SEAT_MOTION:
        check(n, "output")
    for n in SEAT_LOADS:
        check(n, "input")
    accelerations = [n for n in SEAT_ACCELERATIONS if check(n, "output", required=False)]
    unknowns = {u.variable.name: u for u in (md.outputs or [])}
    loads = {by_name[n] for n in SEAT_LOADS if n in by_name}
    for n in SEAT_MOTION:
        if n not in by_name:
            continue
        u = unknowns.get(n)
        if u is None or u.dependencies is None:
            warnings.append(f"{n}: dependencies not declared (FMI 2.0: may depend on all inputs)")
        elif loads & set(u.dependencies):
            problems.append(f"{n} feeds through from the seat loads (declared dependencies): an "
                            "algebraic loop with the plant's seat loads")
    if problems:
        raise SeatPortError(f"{fmu_path}: not a seat-port vehicle FMU: " + "; ".join(problems))
    ident = fmu.model_identifier(fmu_path, interface)
    return SeatPort(ident, accelerations, outputs, warnings)


def _check_names(slave: Slave, params: dict | None, what: str):
    unknown = [k for k in (params or {}) if k not in slave.vr]
    if unknown:
        raise ValueError(f"{what} has no variables {unknown}")


# ---- results ---------------------------------------------------------------------------------


@dataclass
class SystemResult:
    """Time histories of one run: `data` is a structured array (field ``time`` first)."""

    data: np.ndarray
    meta: dict = field(default_factory=dict)

    @property
    def names(self) -> list[str]:
        return list(self.data.dtype.names)

    @property
    def t(self) -> np.ndarray:
        return self.data["time"]

    @property
    def h(self) -> float:
        return float(self.meta["h"])

    @property
    def fs(self) -> float:
        return 1.0 / self.h

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def __contains__(self, name: str) -> bool:
        return name in self.data.dtype.names

    def as_dict(self) -> dict[str, np.ndarray]:
        return {n: np.asarray(self.data[n]) for n in self.data.dtype.names}


def _structured(names: list[str], columns: np.ndarray) -> np.ndarray:
    arr = np.empty(columns.shape[0], dtype=[(n, np.float64) for n in names])
    for j, n in enumerate(names):
        arr[n] = columns[:, j]
    return arr


# ---- the master --------------------------------------------------------------------------------


def simulate(vehicle="half", duration: float = 30.0, h: float = 1e-3, closed_loop: bool = True,
             controller: bool = True, vehicle_params: dict | None = None,
             plant_params: dict | None = None, controller_params: dict | None = None,
             fmus=None, scheme: str = "gauss-seidel", progress=None,
             plant_fmu=None, controller_fmu=None) -> SystemResult:
    """Runs the coupled system for `duration` s with communication step `h`.

    vehicle: "quarter", "half" or a path to a seat-port FMU; vehicle_params, plant_params,
    controller_params: start values by name (Enumerations and Integers as numbers, Booleans as
    bool). The controller's design model gets the plant's parameters unless controller_params
    names them itself (a deliberate mismatch). closed_loop=False sets the controller's
    `enabled` to false; controller=False runs without a controller instance. scheme:
    "gauss-seidel" (default, the order of the module docstring) or "jacobi". progress: called
    as progress(fraction) about every 2 % of the steps.

    Returns rows at t_0 = 0, h, ..., n h with n = round(duration / h)."""
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
    if not (h > 0 and math.isfinite(h)):
        raise ValueError(f"h must be > 0, got {h}")
    n = int(round(duration / h))
    if n < 1:
        raise ValueError(f"duration {duration} s is shorter than one step of {h} s")
    vfmu = vehicle_fmu(vehicle, fmus)
    if plant_fmu is None or (controller and controller_fmu is None):
        pf, cf = plant_and_controller(fmus)
        plant_fmu = plant_fmu or pf
        controller_fmu = controller_fmu or cf
    port = check_seat_port(vfmu)
    cparams = {}
    if controller:
        # the design model follows the plant unless the caller says otherwise
        cparams.update({k: v for k, v in (plant_params or {}).items()})
        cparams.update(controller_params or {})
        cparams["enabled"] = bool(closed_loop) and bool(cparams.get("enabled", True))

    v_out_names = port.outputs
    plant_names = set(PLANT_OUTPUTS) | set(ACTUATORS)
    v_rec_names = [f"vehicle.{n}" if n in plant_names else n for n in v_out_names]
    names = ["time"] + v_rec_names + list(PLANT_OUTPUTS) + list(ACTUATORS) + list(STROKES)
    rows = np.zeros((n + 1, len(names)))
    nv, npl = len(v_out_names), len(PLANT_OUTPUTS)
    iv, ip, iu = 1, 1 + nv, 1 + nv + npl
    istroke = iu + 3
    seat_in_rec = [v_rec_names.index(s) for s in SEAT_POSITIONS]
    plant_idx = {nm: j for j, nm in enumerate(PLANT_OUTPUTS)}

    started = _time.perf_counter()
    slaves: list[Slave] = []
    try:
        veh = Slave(vfmu, "vehicle")
        slaves.append(veh)
        _check_names(veh, vehicle_params, f"vehicle {port.model_identifier}")
        plant = Slave(plant_fmu, "plant")
        slaves.append(plant)
        _check_names(plant, plant_params, "the plant")
        ctrl = None
        if controller:
            ctrl = Slave(controller_fmu, "controller")
            slaves.append(ctrl)
            _check_names(ctrl, cparams, "the controller")
        veh.start(vehicle_params)
        plant.start(plant_params)
        meta = {"h": h, "n_steps": n, "scheme": scheme, "closed_loop": bool(closed_loop and controller),
                "controller": bool(controller), "vehicle": str(vehicle), "vehicle_fmu": str(vfmu),
                "vehicle_id": port.model_identifier, "seat_port": port,
                "warnings": list(port.warnings), "vehicle_params": dict(vehicle_params or {}),
                "plant_params": dict(plant_params or {}), "controller_params": cparams}
        if ctrl is not None:
            ctrl.start(cparams)
            meta["K"] = cosim.controller_gain(ctrl)
            meta["poles"] = cosim.controller_poles(ctrl)

        V, Y, U = master.run_system(veh, plant, ctrl, v_out_names, n, h, scheme, progress)
        rows[:, iv:ip] = V
        rows[:, ip:iu] = Y
        rows[:, iu:istroke] = U
    finally:
        for sl in reversed(slaves):
            try:
                sl.free()
            except Exception:  # noqa: BLE001 - free the others too
                pass
    rows[:, 0] = np.arange(n + 1) * h
    for j, (name, (body, seat)) in enumerate(STROKES.items()):
        rows[:, istroke + j] = rows[:, ip + plant_idx[body]] - rows[:, 1 + seat_in_rec[SEAT_POSITIONS.index(seat)]]
    meta["wall_time_s"] = _time.perf_counter() - started
    return SystemResult(_structured(names, rows), meta)


def simulate_open_and_closed(vehicle="half", duration: float = 30.0, h: float = 1e-3,
                             progress=None, **kw) -> tuple[SystemResult, SystemResult]:
    """The same run open loop (controller disabled) and closed loop. progress(label, fraction)."""
    def prog(label):
        return None if progress is None else (lambda f: progress(label, f))

    ol = simulate(vehicle, duration, h, closed_loop=False, progress=prog("open loop"), **kw)
    cl = simulate(vehicle, duration, h, closed_loop=True, progress=prog("closed loop"), **kw)
    return ol, cl


__all__ = ["SCHEMES", "SeatPort", "SeatPortError", "SystemResult", "check_seat_port", "simulate",
           "simulate_open_and_closed"]
