"""The seatvib FMUs' paths, the seat excitations they are driven with and the frequency
responses measured through them; the fmpy code of the package builds on `seatvib.fmu` (opening
an instance of any interface: `Slave` for Co-Simulation, `MEInstance` for Model Exchange) and
`seatvib.master` (the master loops: `plant_loop`, `run_plant`, `ClosedLoop`, `run_closed_loop`,
`run_system`, the ME RK4 loop), whose names are re-exported here. `seatvib.system` (vehicle ->
plant <-> controller), `report`, `sweep`, `monolithic`, `ssp` and the Python tests use them.

The seat excitation on a road, `road_seat_motion`, runs the QuarterCarSeat FMU alone (its own
ISO 8608 road generator and quarter car), one way: the seat load is not fed back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .fmu import (  # noqa: F401 - re-exported: the package's users import them from here
    BUILD_HINT,
    FMI2_WARNING,
    MEInstance,
    Port,
    Slave,
    extracted,
    model_description,
    open_instance,
    start_values,
    variable_unit,
)
from .master import (  # noqa: F401 - re-exported
    ClosedLoop,
    Record,
    controller_gain,
    controller_poles,
    plant_loop,
    run_closed_loop,
    run_plant,
)
from .interface import CONTROLLER_ID, PLANT_ID, SEAT_INPUTS, SEAT_MOTION, VEHICLES, iso8608_road
from .resources import MissingFmuError, build_hint, default_fmu_dir

# The FMU folder at import (seatvib.resources.default_fmu_dir: $SEATVIB_FMU_DIR, the wheel's
# data/fmus, a source checkout's build/fmus); `fmu_dir()` looks again on every call.
DEFAULT_FMU_DIR = default_fmu_dir()

# ---- where the FMUs are ----------------------------------------------------------------------


def fmu_dir(path=None) -> Path:
    """The folder of the packaged FMUs: `path`, else $SEATVIB_FMU_DIR, else the installed
    wheel's FMUs, else a source checkout's build/fmus (seatvib.resources)."""
    if path is not None:
        return Path(path)
    return default_fmu_dir()


def plant_and_controller(fmus=None) -> tuple[Path, Path]:
    """(plant, controller) .fmu paths in the FMU folder `fmus` (see `fmu_dir`); both must exist."""
    d = fmu_dir(fmus)
    plant, ctrl = d / f"{PLANT_ID}.fmu", d / f"{CONTROLLER_ID}.fmu"
    for p in (plant, ctrl):
        if not p.is_file():
            raise MissingFmuError(f"{p} not found: {build_hint(d)}")
    return plant, ctrl


def vehicle_fmu(vehicle, fmus=None) -> Path:
    """The .fmu of `vehicle`: "quarter" or "half" (QuarterCarSeat.fmu, HalfCarSeat.fmu in the
    FMU folder `fmus`), a model identifier in that folder, or a path to any .fmu."""
    spec = str(vehicle)
    known = spec in VEHICLES or spec in VEHICLES.values()
    if known:
        path = fmu_dir(fmus) / f"{VEHICLES.get(spec, spec)}.fmu"
    else:
        path = Path(spec)
        if path.suffix != ".fmu" and not path.is_dir():
            raise ValueError(f"vehicle must be 'quarter', 'half' or a path to an .fmu, got {spec!r}")
    if not path.exists():
        if known:
            raise MissingFmuError(f"vehicle FMU {path} not found: {build_hint(path.parent)}")
        raise FileNotFoundError(f"vehicle FMU {path} not found (no such file)")
    return path


# ---- instances (seatvib.fmu) and master loops (seatvib.master), re-exported here --------------

# ---- excitations ------------------------------------------------------------------------------


def seat_from_displacement(t, pos, vel, direction: int) -> np.ndarray:
    """(N, 6) seat motion with displacement `pos` and its exact rate `vel` in one direction."""
    out = np.zeros((len(t), 6))
    out[:, direction] = pos
    out[:, 3 + direction] = vel
    return out


def multisine(t, freqs, amps, phases):
    """Sum of sines and its exact derivative."""
    t = np.asarray(t)[:, None]
    w = 2 * math.pi * np.asarray(freqs)[None, :]
    arg = w * t + np.asarray(phases)[None, :]
    a = np.asarray(amps)[None, :]
    return (a * np.sin(arg)).sum(axis=1), (a * w * np.cos(arg)).sum(axis=1)


def schroeder_phases(n: int) -> np.ndarray:
    """Schroeder phases: a low-crest-factor multisine."""
    k = np.arange(1, n + 1)
    return -math.pi * k * (k - 1) / n


ROAD_OUTPUTS = SEAT_MOTION + ["road_z_front", "seat_az"]


def road_seat_motion(duration: float, h: float, speed: float = 20.0, road_class: str = "C",
                     seed: int = 0, vehicle="quarter", fmus=None, vehicle_params: dict | None = None):
    """(seat (N, 6), road (N,), seat vertical acceleration (N,)) at t_i = i h, N = round(duration
    / h): an ISO 8608 road of `road_class` at `speed` m/s (profile `seed`) through the
    QuarterCarSeat FMU (`vehicle`: "quarter" in the FMU folder `fmus`, or a path to a seat-port
    FMU with the same road parameters), run alone and one way: the seat load stays 0, so the seat
    moves with the sprung mass on the FMU's default stiff seat mount (docs/controller.md B6). The
    columns are the FMU's seat_x ... seat_pitch_rate (exact at the sample instants: the FMU
    discretises exactly, the road with a first-order hold), road_z_front and seat_az.
    `vehicle_params` overrides other FMU parameters. The car starts at rest in equilibrium and
    the road fades in over the FMU's road_fade_in_length (10 m: 0.5 s at 20 m/s); skip the start
    (~2 s: the fade and the quarter car's decay) in stationary statistics."""
    n = int(round(duration / h))
    params = iso8608_road(road_class, speed, seed)
    params.update(vehicle_params or {})
    with Slave(vehicle_fmu(vehicle, fmus), "vehicle") as veh:
        veh.start(params)
        port = veh.port(ROAD_OUTPUTS)
        out = np.empty((n, len(ROAD_OUTPUTS)))
        for i in range(n):
            out[i] = veh.fetch(port)
            veh.step(i * h, h)
    return out[:, :6].copy(), out[:, 6].copy(), out[:, 7].copy()


# ---- frequency responses measured through the FMUs ---------------------------------------------


@dataclass
class MeasuredFRF:
    """Responses per unit seat displacement measured through the FMUs at frequencies `f`
    (complex; keys: the states, accelerations, head accelerations, seat loads, Fx/Fz/My, and
    head_x/head_z = head acceleration / (-w^2))."""

    f: np.ndarray
    direction: int
    closed_loop: bool
    h: float
    values: dict
    gain: np.ndarray | None = None
    hold: str = "midpoint"

    def __getitem__(self, key):
        return self.values[key]


def measure_frf(plant_fmu, direction: int, freqs, h: float = 1e-3, controller_fmu=None,
                plant_params: dict | None = None, controller_params: dict | None = None,
                period: float = 10.0, settle_periods: int = 2, accel: float = 0.3,
                hold: str = "midpoint") -> MeasuredFRF:
    """Periodic multisine seat motion in one direction (every frequency a multiple of 1/period,
    Schroeder phases, displacement amplitude accel / w^2 so that each line has the seat
    acceleration amplitude `accel`), run for settle_periods + 1 periods; the responses are the
    DFT lines of the last period divided by the seat displacement's. In periodic steady state the
    sampled response is exactly periodic, so there is no leakage: the only differences from the
    analytic steady state are the transient left after the settling periods (open loop the slowest
    mode decays as exp(-1.3 t): 2e-6 after 10 s) and the zero-order hold of the inputs (see
    frequency.LinearModel.discrete_frf with the same `hold`). hold = "midpoint" (default) holds
    the seat motion at t_i + h/2 over each step (see the module docstring), "sample" at t_i.
    The period is rounded to a whole number of steps."""
    n_per = int(round(period / h))
    period = n_per * h
    k = np.unique(np.round(np.asarray(freqs, dtype=float) * period).astype(int))
    k = k[k > 0]
    f = k / period
    w = 2 * math.pi * f
    amps = accel / w**2
    n = n_per * (settle_periods + 1)
    t = np.arange(n) * h
    phases = schroeder_phases(len(f))
    seat = seat_from_displacement(t, *multisine(t, f, amps, phases), direction)
    if hold == "midpoint":
        mid = seat_from_displacement(t, *multisine(t + h / 2, f, amps, phases), direction)
    elif hold == "sample":
        mid = None
    else:
        raise ValueError(f"hold must be 'sample' or 'midpoint', got {hold!r}")
    if controller_fmu is None:
        rec = run_plant(plant_fmu, seat, h, plant_params, seat_mid=mid)
        gain = None
    else:
        rec = run_closed_loop(plant_fmu, controller_fmu, seat, h, plant_params, controller_params,
                              seat_mid=mid)
        gain = rec.meta["K"]
    last = slice(n - n_per, n)
    basis = np.exp(-2j * math.pi * np.outer(np.arange(n_per), k) / n_per)  # (n_per, nk)
    U = rec.data[last, direction] @ basis
    values = {}
    for j, name in enumerate(rec.names):
        if name in SEAT_INPUTS:
            continue
        values[name] = (rec.data[last, j] @ basis) / U
    # head-centre displacement per seat displacement from the FMU's own head accelerations
    for acc, disp in (("head_ax", "head_x"), ("head_az", "head_z")):
        if acc in values:
            values[disp] = values[acc] / (-(w * w))
    return MeasuredFRF(f, direction, controller_fmu is not None, h, values, gain, hold)


def period_through(f: float, h: float, approx_period: float = 10.0) -> float:
    """A period (a whole number of steps h, about approx_period) of which f is almost exactly a
    harmonic: the measured line then falls on f to within f h / (2 period)."""
    k = max(1, int(round(f * approx_period)))
    n = int(round(k / (f * h)))
    return n * h


def measure_peak(plant_fmu, direction: int, f_peak: float, h: float = 1e-3, controller_fmu=None,
                 approx_period: float = 20.0, **kw) -> MeasuredFRF:
    """Three lines: f_peak (hit to within f h / (2 period)) and its neighbours +-1/period, to
    measure a peak value through the FMU and confirm that it is a local maximum there."""
    period = period_through(f_peak, h, approx_period)
    k = int(round(f_peak * period))
    return measure_frf(plant_fmu, direction, np.array([k - 1, k, k + 1]) / period, h,
                       controller_fmu, period=period, **kw)
