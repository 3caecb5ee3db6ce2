"""Helpers of the Python tests of the packaged FMUs (imported as `support`; conftest.py holds
only the fixtures, built on these).

The tests load `build/fmus/*.fmu` (made by scripts/build_fmus.sh) and compare them with
independent references computed here from the reference data (`seatvib/data/reference.json` in
the package, provenance tests/data/README.md) with scipy, never with numbers produced by the
project's own Rust code. The FMUs' variable names come from the `seatvib` package
(seatvib.interface), its instances and master loops from seatvib.cosim (the package is installed
into .venv by scripts/setup.sh; otherwise the source tree is used).
"""

from __future__ import annotations

import contextlib
import itertools
import json
import math
import sys
from ctypes import byref, c_void_p
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

import fmpy
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

REPO = Path(__file__).resolve().parents[2]
try:
    import seatvib  # noqa: F401
except ImportError:  # not installed into the venv: use the source tree
    sys.path.insert(0, str(REPO / "python" / "src"))
    SEATVIB_INSTALLED = False
else:
    SEATVIB_INSTALLED = True

from seatvib import cosim  # noqa: E402

# the FMUs' public interface (issue 2), one definition in the package: INPUTS is the order of
# the reference's input vector v = [w; u] = [xs zs thetas xs' zs' thetas' Fx Fz My]
from seatvib.interface import (  # noqa: E402,F401 - re-exported to the test modules
    ACTUATORS,
    CONTROLLER_ID,
    HEAD,
    INPUTS,
    LOADS,
    PARAMETERS,
    PLANT_ID,
    SEAT_INPUTS,
    STATES,
    Q,
)
from seatvib.interface import ACCELERATIONS as QDD  # noqa: E402,F401
from seatvib.interface import PLANT_OUTPUTS as OUTPUTS  # noqa: E402,F401

FMU_DIR = cosim.DEFAULT_FMU_DIR  # build/fmus of this repository
# the one copy of the reference data, inside the package (provenance: tests/data/README.md)
REFERENCE_JSON = REPO / "python" / "src" / "seatvib" / "data" / "reference.json"
RESULTS_DIR = REPO / "build" / "test-results"

FMI2_ERROR = 3
FMI2_COSIMULATION = 1
FMI2_MODEL_EXCHANGE = 0


# ---- log capture ------------------------------------------------------------------------------
# fmpy's native logger proxy (fmpy/logging) formats the FMU's variadic message and forwards it to
# ONE process-wide Python logger, so a single Python logger dispatches the records to the instance
# they belong to by componentEnvironment (which the FMU must pass back unchanged).


@dataclass
class LogRecord:
    env: int | None
    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        return f"[{self.instance} status={self.status} {self.category}] {self.message}"


_SINKS: dict[int | None, list[LogRecord]] = {}
UNROUTED: list[LogRecord] = []
_env_ids = itertools.count(0x5EA7_0000)


def _decode(b: bytes | None) -> str:
    return "" if b is None else b.decode("utf-8", errors="replace")


def _py_logger(env, instance_name, status, category, message):
    rec = LogRecord(env, _decode(instance_name), int(status), _decode(category), _decode(message))
    _SINKS.get(env, UNROUTED).append(rec)
    print(f"FMU log: {rec}")


_C_LOGGER = fmi2CallbackLoggerTYPE(_py_logger)
_C_CALLOC = fmi2CallbackAllocateMemoryTYPE(calloc)
_C_FREE = fmi2CallbackFreeMemoryTYPE(free)


def make_callbacks(env: int) -> fmi2CallbackFunctions:
    """An fmi2CallbackFunctions struct whose logger records into the sink of `env`."""
    from fmpy.logging import addLoggerProxy

    cb = fmi2CallbackFunctions()
    cb.logger = _C_LOGGER
    cb.allocateMemory = _C_CALLOC
    cb.freeMemory = _C_FREE
    # stepFinished stays NULL (no asynchronous doStep)
    cb.componentEnvironment = c_void_p(env)
    addLoggerProxy(byref(cb))
    return cb


def new_log_sink() -> tuple[int, list[LogRecord]]:
    env = next(_env_ids)
    sink: list[LogRecord] = []
    _SINKS[env] = sink
    return env, sink


# ---- an FMU instance driven the way a master does -------------------------------------------


class Instance(cosim.Slave):
    """A seatvib.cosim.Slave (one FMU2Slave instance with name-based and fast access: vrs,
    set/get by name with the variables' FMI types, start/initialize, ports, step) with FMU
    logging on into its own log sink. `fmu`: a .fmu or an extracted folder. `free` frees the
    instance without fmi2Terminate (the tests drive the state machine themselves)."""

    terminate_on_free = False

    def __init__(self, fmu, name: str = "plant"):
        env, log = new_log_sink()
        super().__init__(fmu, name, callbacks=make_callbacks(env), logging_on=True)
        self.env, self.log = env, log

    def mark(self) -> int:
        """Index into self.log; messages()[mark:] are the ones logged after this call."""
        return len(self.log)

    def messages(self, since: int = 0) -> list[str]:
        return [r.message for r in self.log[since:]]


def expect_refusal(fn, *args, **kwargs) -> FMICallException:
    """Calls fn, which must raise fmpy's FMICallException with status fmi2Error."""
    with pytest.raises(FMICallException) as exc:
        fn(*args, **kwargs)
    assert exc.value.status == FMI2_ERROR, f"{exc.value}: expected status fmi2Error (3)"
    return exc.value


def assert_logged(inst: Instance, since: int, *words: str):
    """Some message logged since `since` with status fmi2Error or worse contains one of `words`
    (case-insensitive)."""
    msgs = [r.message for r in inst.log[since:] if r.status >= FMI2_ERROR]
    low = [m.lower() for m in msgs]
    assert any(w.lower() in m for m in low for w in words), (
        f"no error message containing any of {words!r}; error messages: {msgs!r}; "
        f"all: {inst.messages(since)!r}; "
        f"last unrouted (wrong componentEnvironment?): {[str(r) for r in UNROUTED[-10:]]!r}"
    )


def run_master(inst: Instance, V: np.ndarray, h: float, t0: float = 0.0, i0: int = 0):
    """The plain master loop. For step i: set inputs V[i], read all outputs (x_i with v_i),
    doStep(t_i, h), read all outputs again (x_{i+1} with v_i still held).
    Returns (at_set, after_step), arrays of shape (len(V), len(OUTPUTS))."""
    in_vr = inst.vrs(INPUTS)
    out_vr = inst.vrs(OUTPUTS)
    n = len(V)
    at_set = np.empty((n, len(OUTPUTS)))
    after = np.empty((n, len(OUTPUTS)))
    fmu = inst.fmu
    for k in range(n):
        i = i0 + k
        fmu.setReal(in_vr, list(V[k]))
        at_set[k] = fmu.getReal(out_vr)
        fmu.doStep(t0 + i * h, h)
        after[k] = fmu.getReal(out_vr)
    return at_set, after


# ---- inputs ---------------------------------------------------------------------------------
# Multisine seat motion (frequency Hz, amplitude, phase rad), 0.5-15 Hz in each direction.
SEAT_SINES = {
    "seat_x": [(0.5, 4e-3, 0.1), (1.3, 3e-3, 1.1), (4.1, 1.5e-3, 2.3), (9.7, 4e-4, 0.4), (14.6, 2e-4, 1.9)],
    "seat_z": [(0.7, 3e-3, 0.5), (2.9, 2e-3, 2.8), (4.8, 1.5e-3, 0.2), (8.9, 5e-4, 1.3), (15.0, 2e-4, 2.2)],
    "seat_pitch": [(0.6, 0.01, 0.9), (2.4, 6e-3, 0.0), (6.2, 2e-3, 1.6), (11.3, 6e-4, 2.7)],
}
ACTUATOR_SIGMA = {"Fx": 20.0, "Fz": 50.0, "My": 5.0}


def seat_motion(t: np.ndarray) -> np.ndarray:
    """(len(t), 6): xs zs thetas and their exact time derivatives."""
    pos = np.zeros((len(t), 3))
    vel = np.zeros((len(t), 3))
    for j, name in enumerate(["seat_x", "seat_z", "seat_pitch"]):
        for f, a, p in SEAT_SINES[name]:
            w = 2 * math.pi * f
            pos[:, j] += a * np.sin(w * t + p)
            vel[:, j] += a * w * np.cos(w * t + p)
    return np.hstack([pos, vel])


def make_inputs(h: float, duration: float, seed: int = 2, t0: float = 0.0) -> np.ndarray:
    """(N, 9) inputs held over each step: seat multisine sampled at t_i, random actuator loads."""
    n = int(round(duration / h))
    t = t0 + np.arange(n) * h
    rng = np.random.default_rng(seed)
    act = rng.standard_normal((n, 3)) * np.array([ACTUATOR_SIGMA[k] for k in ACTUATORS])
    return np.hstack([seat_motion(t), act])


# ---- the independent reference ----------------------------------------------------------------


@dataclass
class Reference:
    data: dict
    A: np.ndarray
    Bu: np.ndarray
    Bw: np.ndarray
    B: np.ndarray  # [Bw Bu], columns in INPUTS order
    p: dict = field(default_factory=dict)

    def zoh(self, h: float) -> tuple[np.ndarray, np.ndarray]:
        """Exact zero-order-hold discretisation: expm([[A, B], [0, 0]] h)."""
        n, m = self.B.shape
        aug = np.zeros((n + m, n + m))
        aug[:n, :n] = self.A
        aug[:n, n:] = self.B
        e = scipy.linalg.expm(aug * h)
        return e[:n, :n], e[:n, n:]

    def simulate(self, V: np.ndarray, h: float, x0=None) -> np.ndarray:
        """States x_0 .. x_N (N+1, 10) for inputs V held over each step."""
        Ad, Bd = self.zoh(h)
        X = np.zeros((len(V) + 1, self.A.shape[0]))
        if x0 is not None:
            X[0] = x0
        for i in range(len(V)):
            X[i + 1] = Ad @ X[i] + Bd @ V[i]
        return X

    def derivative(self, X: np.ndarray, V: np.ndarray) -> np.ndarray:
        return X @ self.A.T + V @ self.B.T


def load_reference() -> Reference:
    """The reference data as a `Reference` (the test fails if the file is missing)."""
    if not REFERENCE_JSON.is_file():
        pytest.fail(f"reference data missing: {REFERENCE_JSON} (tests/data/README.md)")
    data = json.loads(REFERENCE_JSON.read_text())
    A = np.array(data["A"], dtype=float)
    Bu = np.array(data["Bu"], dtype=float)
    Bw = np.array(data["Bw"], dtype=float)
    assert A.shape == (10, 10) and Bu.shape == (10, 3) and Bw.shape == (10, 6)
    return Reference(data, A, Bu, Bw, np.hstack([Bw, Bu]), dict(data["parameters"]))


# ---- FMU fixtures -------------------------------------------------------------------------------


def fmu_path(model_id: str) -> Path:
    return FMU_DIR / f"{model_id}.fmu"


def require_fmu(model_id: str) -> Path:
    """build/fmus/<model_id>.fmu; the test fails (not skips) when it is not built."""
    path = fmu_path(model_id)
    if not path.is_file():
        pytest.fail(f"{path} is missing: build and package it first with `bash scripts/build_fmus.sh`")
    return path


@contextlib.contextmanager
def instances(fmu, default_name: str):
    """A factory of Instances of `fmu` (a .fmu or an extracted folder); all of them are freed
    when the block ends (a fixture's teardown), the last made first."""
    made: list[Instance] = []

    def factory(name: str = default_name) -> Instance:
        inst = Instance(fmu, name)
        made.append(inst)
        return inst

    try:
        yield factory
    finally:
        for inst in reversed(made):
            try:
                inst.free()
            except Exception as e:  # noqa: BLE001 - teardown must free the others too
                print(f"freeing {inst.name} failed: {e}")


# ---- measured errors, written to build/test-results/*.json --------------------------------


def merge_json(path: Path, updates: dict):
    """Adds `updates` to the JSON object in `path` (created, or replaced when unreadable)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    old = {}
    if path.is_file():
        try:
            old = json.loads(path.read_text())
        except ValueError:
            old = {}
    old.update(updates)
    path.write_text(json.dumps(old, indent=2, sort_keys=True) + "\n")


def rel_err(got, want) -> float:
    """max |got - want| / max |want| (the absolute error where want is all zero)."""
    scale = float(np.max(np.abs(want)))
    err = float(np.max(np.abs(np.asarray(got) - np.asarray(want))))
    return err / scale if scale > 0 else err


def rel_errors(got: np.ndarray, want: np.ndarray, names) -> dict[str, float]:
    """rel_err per column."""
    return {n: rel_err(got[:, j], want[:, j]) for j, n in enumerate(names)}


# ---- a hang fails: default per-test timeout (pytest-timeout) ---------------------------------
