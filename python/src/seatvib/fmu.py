"""Opening an FMU instance, for any interface the FMU declares: the one place that knows fmpy's
FMI classes and the FMI C symbols (the master loops of `seatvib.master` and the rest of the
package work on the instances made here).

* `open_instance(fmu, name, interface)`: dispatches on the modelDescription's ``fmiVersion`` and
  the interface. FMI 2.0 Co-Simulation -> `Slave` (fmpy ``FMU2Slave``: ``step``), FMI 2.0 Model
  Exchange -> `MEInstance` (fmpy ``FMU2Model``: time, continuous states, derivatives, event
  indicators, the event-mode calls). FMI 3.0 Co-Simulation -> `Slave3` (fmpy ``FMU3Slave``,
  fmi3DoStep), FMI 3.0 Model Exchange -> `MEInstance3` (fmpy ``FMU3Model``): the same methods,
  so the master loops of `seatvib.master` run either standard unchanged.
* Both share `FmuInstance`: the lifecycle (``instantiate``, ``initialize``, ``start``, ``free``,
  a context manager), values by name with their FMI types (``set``, ``get``, ``set_values``) and
  fast access through preallocated ctypes `Port` arrays (``put``, ``fetch``: fmi2SetReal /
  fmi2GetReal straight on the arrays, the calls fmpy's setReal/getReal make without rebuilding
  the arrays every step).

FMU files are extracted once per process into a temporary folder (removed at exit), so Dask
workers each extract their own copy; every class also accepts an already extracted folder.
"""

from __future__ import annotations

import atexit
import ctypes
import os
import shutil
import tempfile
import threading
from pathlib import Path

import numpy as np

import fmpy
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Model, FMU3Slave

from .resources import MissingFmuError, build_hint

FMI2_WARNING = 1
FMI2_ERROR = 3
BUILD_HINT = "build and package the FMUs first: bash scripts/build_fmus.sh"
CO_SIMULATION = "CoSimulation"
MODEL_EXCHANGE = "ModelExchange"
INTERFACES = (CO_SIMULATION, MODEL_EXCHANGE)

# ---- the FMUs' log messages -------------------------------------------------------------------
# The instances opened without their own callbacks log through `_LOG_CALLBACKS`: every message is
# kept (the last `_LOG_KEEP`) so that a refusal can be reported with the FMU's own reason
# (`FmuCallError`), and printed as fmpy prints them unless `echo_log(False)` (the `seatvib`
# command, which reports the reason once itself).

_LOG_KEEP = 64
_log_records: list[tuple[str, int, str, str]] = []  # (instance name, status, category, message)
_echo = [True, True]  # print messages; print those with status error or fatal too
_STATUS = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]


def echo_log(on: bool, errors: bool = True) -> None:
    """Print the FMUs' log messages as they come (default) or only keep them; `errors` false
    keeps the error and fatal ones without printing them (a caller that reports them itself
    through `FmuCallError`)."""
    _echo[0] = bool(on)
    _echo[1] = bool(errors)


def _text(b) -> str:
    return b.decode("utf-8", "replace") if isinstance(b, bytes) else str(b or "")


def _record(instance: str, status: int, category, message) -> None:
    msg = _text(message)
    with _lock:
        _log_records.append((instance, int(status), _text(category), msg))
        del _log_records[:-_LOG_KEEP]
    if _echo[0] and (_echo[1] or status < FMI2_ERROR):
        label = _STATUS[status] if 0 <= status < len(_STATUS) else str(status)
        print(f"[{label}] {msg}")


def _fmi2_logger(env, instance_name, status, category, message):
    _record(_text(instance_name), status, category, message)


def last_error(instance: str) -> str | None:
    """The last message logged with status error or fatal by the instance named `instance`."""
    with _lock:
        for name, status, _, msg in reversed(_log_records):
            if name == instance and status >= FMI2_ERROR:
                return msg
    return None


_LOG_CALLBACKS = fmi2CallbackFunctions()
_LOG_CALLBACKS.logger = fmi2CallbackLoggerTYPE(_fmi2_logger)
_LOG_CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
_LOG_CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
try:  # fmpy's native proxy formats the variadic arguments of an FMI 2.0 log message
    from fmpy.logging import addLoggerProxy

    addLoggerProxy(ctypes.byref(_LOG_CALLBACKS))
except Exception:  # noqa: BLE001 - without it the message text is passed unformatted
    pass


class FmuCallError(FMICallException):
    """An FMI call that returned error or fatal, with the FMU's own logged reason (if any) and
    the model it came from: ``str(e)`` is one line such as "PolePlacementController refused
    fmi2ExitInitializationMode: design model: parameter kz = -5 must be > 0 (...)"."""

    def __init__(self, model: str, function: str, status: int, reason: str | None):
        super().__init__(function=function, status=status)
        self.model = model
        self.reason = reason

    def __str__(self) -> str:
        if self.reason:
            reason = self.reason
            prefix = f"{self.function}: "
            if reason.startswith(prefix):
                reason = reason[len(prefix):]
            return f"{self.model} refused {self.function}: {reason}"
        return f"{self.model}: {self.function} failed with status {self.status}"


# ---- extraction (once per process) ----------------------------------------------------------

_lock = threading.Lock()
_extracted: dict[tuple, str] = {}
_descriptions: dict[str, object] = {}
_tmp_root: list[str] = []


def _cleanup():
    for d in _tmp_root:
        shutil.rmtree(d, ignore_errors=True)


def extracted(fmu) -> str:
    """The folder the FMU `fmu` (a .fmu file or an extracted folder) is unpacked in."""
    path = Path(fmu).resolve()
    if path.is_dir():
        return str(path)
    if not path.is_file():
        raise MissingFmuError(f"{path} not found: {build_hint(path.parent)}")
    st = path.stat()
    key = (str(path), st.st_mtime_ns, st.st_size, os.getpid())
    with _lock:
        if key not in _extracted:
            if not _tmp_root or not os.path.isdir(_tmp_root[0]):
                _tmp_root[:] = [tempfile.mkdtemp(prefix=f"seatvib-fmus-{os.getpid()}-")]
                atexit.register(_cleanup)
            target = tempfile.mkdtemp(prefix=path.stem + "-", dir=_tmp_root[0])
            _extracted[key] = fmpy.extract(str(path), unzipdir=target)
        return _extracted[key]


def model_description(fmu):
    d = extracted(fmu)
    with _lock:
        if d not in _descriptions:
            _descriptions[d] = fmpy.read_model_description(d)
        return _descriptions[d]


def variable_unit(v) -> str | None:
    """The unit of a model variable (fmpy ScalarVariable): its own, else its declared type's."""
    unit = getattr(v, "unit", None)
    if unit is None and getattr(v, "declaredType", None) is not None:
        unit = getattr(v.declaredType, "unit", None)
    return unit


def start_values(fmu, causality: str = "parameter") -> dict[str, float]:
    """Start values of the FMU's variables of the given causality (default: its parameters), as
    numbers: Real, Integer and Enumeration as floats, Boolean as 1.0 / 0.0."""
    out = {}
    for v in model_description(fmu).modelVariables:
        if v.causality != causality or v.start is None:
            continue
        if v.type == "Boolean":
            out[v.name] = float(str(v.start).lower() in ("true", "1"))
        elif v.type in ("Real", "Integer", "Enumeration"):
            out[v.name] = float(v.start)
    return out


def interfaces(fmu) -> list[str]:
    """The interfaces the FMU declares ("CoSimulation", "ModelExchange")."""
    md = model_description(fmu)
    return [name for name, element in ((CO_SIMULATION, md.coSimulation), (MODEL_EXCHANGE, md.modelExchange))
            if element is not None]


def model_identifier(fmu, interface: str | None = None) -> str:
    """The modelIdentifier of `interface` (default: the first one the FMU declares)."""
    md = model_description(fmu)
    element = {CO_SIMULATION: md.coSimulation, MODEL_EXCHANGE: md.modelExchange}
    for name in ([interface] if interface else INTERFACES):
        if element.get(name) is not None:
            return element[name].modelIdentifier
    raise ValueError(f"{fmu}: no {interface or 'FMI'} interface declared")


# ---- one instance ---------------------------------------------------------------------------


class Port:
    """Preallocated value references and values for a fixed list of Real variables."""

    def __init__(self, instance: "FmuInstance", names):
        self.names = list(names)
        n = len(self.names)
        self.n = n
        self.vr = (ctypes.c_uint * n)(*instance.vrs(self.names))
        self.val = (ctypes.c_double * n)()
        self.array = np.ctypeslib.as_array(self.val)


class FmuInstance:
    """One FMI 2.0 instance (an fmpy FMU2Slave or FMU2Model) with name-based and fast access;
    see the module docstring. Made by `open_instance` or the subclasses directly.

    `fmu`: a .fmu file or an extracted folder. `callbacks`, `logging_on`: passed to fmpy's
    instantiate (default: fmpy's logger, FMU logging off). `free` terminates the instance first
    unless `terminate_on_free` is false (a master that drives the state machine itself), and
    only when that is a legal call: after a completed initialization and no failed call (an
    instance refused in initialization mode, or one whose call returned error, is freed without
    fmi2Terminate)."""

    terminate_on_free = True
    interface = CO_SIMULATION
    _fmpy_class = FMU2Slave

    def __init__(self, fmu, name: str = "instance", callbacks=None, logging_on: bool = False):
        self.unzipdir = extracted(fmu)
        self.md = model_description(fmu)
        self.name = name
        self.callbacks = callbacks
        self.logging_on = logging_on
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.type = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = self._fmpy_class(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=model_identifier(fmu, self.interface),
            instanceName=name,
        )
        self._bind()
        self.instantiated = False
        self.initialized = False
        self.failed = False
        self.freed = False

    def _bind(self):
        fn = self.fmu._functions
        self._set = fn["fmi2SetReal"]
        self._get = fn["fmi2GetReal"]

    # lifecycle
    def _call(self, fn, *args, **kwargs):
        """`fn(*args)` (an fmpy method); a failed call marks the instance failed and raises
        FmuCallError with the FMU's logged reason."""
        try:
            return fn(*args, **kwargs)
        except FMICallException as e:
            self.failed = True
            if isinstance(e, FmuCallError):
                raise
            raise FmuCallError(self.md.modelName, e.function, e.status, last_error(self.name)) from e

    def instantiate(self) -> "FmuInstance":
        self.fmu.instantiate(callbacks=self.callbacks or _LOG_CALLBACKS, loggingOn=self.logging_on)
        self.instantiated = True
        return self

    def initialize(self, params: dict | None = None, t0: float = 0.0) -> "FmuInstance":
        """setupExperiment(t0), enterInitializationMode, the start values `params` (by name, any
        type), exitInitializationMode."""
        self._call(self.fmu.setupExperiment, startTime=t0)
        self._call(self.fmu.enterInitializationMode)
        if params:
            self._call(self.set_values, params)
        self._call(self.fmu.exitInitializationMode)
        self.initialized = True
        return self

    def start(self, params: dict | None = None, t0: float = 0.0) -> "FmuInstance":
        return self.instantiate().initialize(params, t0)

    def free(self):
        if self.freed:
            return
        self.freed = True
        if self.instantiated and self.fmu.component is not None:
            try:
                # fmi2Terminate is legal only after initialization and before any failed call
                if self.terminate_on_free and self.initialized and not self.failed:
                    self.fmu.terminate()
            finally:
                self.fmu.freeInstance()  # also unloads (dlclose) this instance's library handle
        else:
            self.fmu.freeLibrary()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if isinstance(exc[1], FMICallException):
            self.failed = True  # the FMU may be in its error state: no fmi2Terminate
        try:
            self.free()
        except Exception:  # noqa: BLE001 - never mask the original error
            if exc[0] is None:
                raise

    def _fail(self, function: str, status: int):
        self.failed = True
        raise FmuCallError(self.md.modelName, function, status, last_error(self.name))

    # values by name
    def vrs(self, names) -> list[int]:
        return [self.vr[n] for n in names]

    def start_value(self, name: str) -> float:
        """The modelDescription start value of `name` as a number."""
        v = next(v for v in self.md.modelVariables if v.name == name)
        return float(v.start)

    def set(self, names, values):
        """Sets variables by name with their FMI type: one fmi2SetReal for all the Reals (then
        one fmi2SetBoolean, one fmi2SetInteger for Integers and Enumerations)."""
        typed: dict[str, tuple[list, list]] = {"Real": ([], []), "Boolean": ([], []), "Integer": ([], [])}
        for name, value in zip(names, values):
            kind = self.type[name]
            kind = "Integer" if kind == "Enumeration" else kind
            if kind not in typed:
                raise TypeError(f"{self.name}: {name} is a {kind} variable, not settable here")
            typed[kind][0].append(self.vr[name])
            typed[kind][1].append(value)
        vr, v = typed["Real"]
        if vr:
            self.fmu.setReal(vr, [float(x) for x in v])
        vr, v = typed["Boolean"]
        if vr:
            self.fmu.setBoolean(vr, [bool(x) for x in v])
        vr, v = typed["Integer"]
        if vr:
            self.fmu.setInteger(vr, [int(x) for x in v])

    def set_values(self, values: dict):
        self.set(list(values), list(values.values()))

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal(self.vrs(names)), dtype=float)

    # fast access through preallocated ports
    def port(self, names) -> Port:
        return Port(self, names)

    def put(self, port: Port, values):
        port.array[:] = values
        st = self._set(self.fmu.component, port.vr, port.n, port.val)
        if st > FMI2_WARNING:
            self._fail("fmi2SetReal", st)

    def fetch(self, port: Port) -> np.ndarray:
        st = self._get(self.fmu.component, port.vr, port.n, port.val)
        if st > FMI2_WARNING:
            self._fail("fmi2GetReal", st)
        return port.array


class Slave(FmuInstance):
    """An FMI 2.0 Co-Simulation instance (fmpy FMU2Slave): `step` is fmi2DoStep."""

    def __init__(self, fmu, name: str = "instance", callbacks=None, logging_on: bool = False):
        super().__init__(fmu, name, callbacks, logging_on)
        self._step = self.fmu._functions["fmi2DoStep"]

    def step(self, t: float, h: float):
        st = self._step(self.fmu.component, t, h, 1)
        if st > FMI2_WARNING:
            self._fail("fmi2DoStep", st)


class MEInstance(FmuInstance):
    """An FMI 2.0 Model Exchange instance (fmpy FMU2Model). `initialize` ends in continuous-time
    mode (after the initial event iteration); the master integrates the `nx` states and watches
    the `nz` event indicators, and handles an event with `event_update(t)`."""

    interface = MODEL_EXCHANGE
    _fmpy_class = FMU2Model

    def __init__(self, fmu, name: str = "instance", callbacks=None, logging_on: bool = False):
        super().__init__(fmu, name, callbacks, logging_on)
        self.nx = len(self.md.derivatives)
        self.nz = int(self.md.numberOfEventIndicators or 0)
        self._x = (ctypes.c_double * max(self.nx, 1))()
        self._z = (ctypes.c_double * max(self.nz, 1))()

    def initialize(self, params: dict | None = None, t0: float = 0.0) -> "MEInstance":
        super().initialize(params, t0)
        self.new_discrete_states()
        self.fmu.enterContinuousTimeMode()
        return self

    def set_time(self, t: float):
        self.fmu.setTime(t)

    def states(self) -> np.ndarray:
        self.fmu.getContinuousStates(self._x, self.nx)
        return np.array(self._x[: self.nx])

    def set_states(self, x):
        self.fmu.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx)

    def derivatives(self) -> np.ndarray:
        self.fmu.getDerivatives(self._x, self.nx)
        return np.array(self._x[: self.nx])

    def event_indicators(self) -> np.ndarray:
        self.fmu.getEventIndicators(self._z, self.nz)
        return np.array(self._z[: self.nz])

    def new_discrete_states(self):
        """fmi2NewDiscreteStates until no further iteration is needed."""
        while True:
            needed, terminate, *_ = self.fmu.newDiscreteStates()
            if terminate:
                raise RuntimeError(f"{self.name}: the FMU requested termination at an event")
            if not needed:
                return

    def enter_event_mode(self):
        self.fmu.enterEventMode()

    def enter_continuous_time_mode(self):
        self.fmu.enterContinuousTimeMode()

    def completed_integrator_step(self) -> bool:
        """fmi2CompletedIntegratorStep; True if the FMU asks for an event."""
        enter_event_mode, terminate = self.fmu.completedIntegratorStep()
        if terminate:
            raise RuntimeError(f"{self.name}: the FMU requested termination")
        return bool(enter_event_mode)


class _Fmi3:
    """What an FMI 3.0 instance does differently from FMI 2.0 (mixed into `Slave3` and
    `MEInstance3`): the experiment goes with fmi3EnterInitializationMode, values are Float64,
    Int32, Int64 (Enumerations) and Boolean, and the fast ports call fmi3SetFloat64 /
    fmi3GetFloat64. `callbacks` is an fmpy ``logMessage`` function (instance environment,
    status, category, message) or None for fmpy's printer."""

    def _bind(self):
        fn = self.fmu._functions
        set64, get64 = fn["fmi3SetFloat64"], fn["fmi3GetFloat64"]
        self._set = lambda c, vr, n, val: set64(c, vr, n, val, n)
        self._get = lambda c, vr, n, val: get64(c, vr, n, val, n)

    def instantiate(self):
        name = self.name

        def keep(env, status, category, message):
            _record(name, status, category, message)

        self.fmu.instantiate(loggingOn=self.logging_on, logMessage=self.callbacks or keep)
        self.instantiated = True
        return self

    def initialize(self, params: dict | None = None, t0: float = 0.0):
        self._call(self.fmu.enterInitializationMode, startTime=t0)
        if params:
            self._call(self.set_values, params)
        self._call(self.fmu.exitInitializationMode)
        self.initialized = True
        return self

    def set(self, names, values):
        typed: dict[str, tuple[list, list]] = {k: ([], []) for k in ("Float64", "Boolean", "Int32", "Enumeration")}
        for name, value in zip(names, values):
            kind = self.type[name]
            if kind not in typed:
                raise TypeError(f"{self.name}: {name} is a {kind} variable, not settable here")
            typed[kind][0].append(self.vr[name])
            typed[kind][1].append(value)
        for kind, setter, convert in (("Float64", self.fmu.setFloat64, float), ("Boolean", self.fmu.setBoolean, bool),
                                      ("Int32", self.fmu.setInt32, int), ("Enumeration", self.fmu.setInt64, int)):
            vr, v = typed[kind]
            if vr:
                setter(vr, [convert(x) for x in v])

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getFloat64(self.vrs(names)), dtype=float)


class Slave3(_Fmi3, Slave):
    """An FMI 3.0 Co-Simulation instance (fmpy FMU3Slave): `step` is fmi3DoStep."""

    _fmpy_class = FMU3Slave

    def __init__(self, fmu, name: str = "instance", callbacks=None, logging_on: bool = False):
        FmuInstance.__init__(self, fmu, name, callbacks, logging_on)
        self._step3 = self.fmu._functions["fmi3DoStep"]
        self._flags = [ctypes.c_bool() for _ in range(3)]
        self._last = ctypes.c_double()

    def step(self, t: float, h: float):
        event, term, early = (ctypes.byref(f) for f in self._flags)
        st = self._step3(self.fmu.component, t, h, True, event, term, early, ctypes.byref(self._last))
        if st > FMI2_WARNING:
            self._fail("fmi3DoStep", st)


class MEInstance3(_Fmi3, MEInstance):
    """An FMI 3.0 Model Exchange instance (fmpy FMU3Model), with `MEInstance`'s methods."""

    _fmpy_class = FMU3Model

    def initialize(self, params: dict | None = None, t0: float = 0.0) -> "MEInstance3":
        _Fmi3.initialize(self, params, t0)
        self.new_discrete_states()
        self.fmu.enterContinuousTimeMode()
        return self

    def derivatives(self) -> np.ndarray:
        self.fmu.getContinuousStateDerivatives(self._x, self.nx)
        return np.array(self._x[: self.nx])

    def new_discrete_states(self):
        """fmi3UpdateDiscreteStates until no further update is needed."""
        while True:
            needed, terminate, *_ = self.fmu.updateDiscreteStates()
            if terminate:
                raise RuntimeError(f"{self.name}: the FMU requested termination at an event")
            if not needed:
                return


def open_instance(fmu, name: str = "instance", interface: str = CO_SIMULATION, callbacks=None,
                  logging_on: bool = False) -> FmuInstance:
    """An instance of `fmu` for `interface` ("CoSimulation" or "ModelExchange"), not yet
    instantiated (call ``start`` or ``instantiate`` + ``initialize``). Dispatches on the FMU's
    fmiVersion; refuses an interface the FMU does not declare."""
    if interface not in INTERFACES:
        raise ValueError(f"interface must be one of {INTERFACES}, got {interface!r}")
    md = model_description(fmu)
    if md.fmiVersion not in ("2.0", "3.0"):
        raise ValueError(f"{fmu}: FMI version {md.fmiVersion}, need 2.0 or 3.0")
    if interface not in interfaces(fmu):
        raise ValueError(f"{fmu}: no {interface} interface declared (it has {interfaces(fmu)})")
    if md.fmiVersion == "3.0":
        cls = Slave3 if interface == CO_SIMULATION else MEInstance3
    else:
        cls = Slave if interface == CO_SIMULATION else MEInstance
    return cls(fmu, name, callbacks=callbacks, logging_on=logging_on)


__all__ = ["BUILD_HINT", "CO_SIMULATION", "FmuCallError", "echo_log", "last_error", "MODEL_EXCHANGE", "INTERFACES", "FmuInstance", "MEInstance",
           "MEInstance3", "Port", "Slave", "Slave3", "extracted", "interfaces", "model_description", "model_identifier",
           "open_instance", "start_values", "variable_unit"]
