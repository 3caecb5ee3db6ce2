"""The FMI 3.0 archives (build/fmus/fmi3, issue 16): the same binaries as the FMI 2.0 archives,
seen through fmpy's FMI 3.0 importer.

* fmpy validate_fmu (schema, names, ModelStructure) is clean for all four;
* fmpy simulate_fmu of the FMI 3.0 FMU (Co-Simulation) equals the FMI 2.0 FMU on the same
  inputs to 1e-12, and Model Exchange (CVode) agrees with it to the solver tolerance;
* wrong order, bad values and the unsupported parts of FMI 3.0 are refused with fmi3Error and a
  message through the FMI 3.0 logMessage callback;
* FMU state get/set and serialize/deserialize round trips continue bit for bit;
* fmi3GetAdjointDerivative is J^T seed of the same partials as fmi3GetDirectionalDerivative;
* the FMI 3.0-only variables `time` and `event_indicators` read what the FMU computes.
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

from support import REPO, require_fmu
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu
from seatvib import fmu as front

IDS = ["SeatedBody5DOF", "PolePlacementController", "QuarterCarSeat", "HalfCarSeat"]
FMI3_DIR = REPO / "build" / "fmus" / "fmi3"
FMI3_ERROR = 3

# amplitude of the test input per unit: small enough for every model's plausible range
AMPLITUDE = {"m": 0.005, "rad": 0.005, "m/s": 0.05, "rad/s": 0.05, "N": 100.0, "N.m": 10.0}


def fmi3_path(model_id: str):
    path = FMI3_DIR / f"{model_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build and package it first with `bash scripts/build_fmus.sh`")
    return path


def test_validate_fmu_is_clean():
    for model_id in IDS:
        path = fmi3_path(model_id)
        assert validate_fmu(str(path)) == [], model_id
        md = read_model_description(str(path))
        assert md.fmiVersion == "3.0"
        md2 = read_model_description(str(require_fmu(model_id)))
        # one table: the same instantiation token and value references as FMI 2.0
        assert md.instantiationToken == md2.guid
        vr2 = {v.name: v.valueReference for v in md2.modelVariables}
        vr3 = {v.name: v.valueReference for v in md.modelVariables}
        arrays = {v.name for v in md.modelVariables if v.dimensions} - {"event_indicators"}
        # scalars keep their FMI 2.0 value references; array elements name[i] are read through
        # the FMI 3.0 array `name`
        scalars = {n for n in vr2 if n.split("[")[0] not in arrays}
        assert {n: vr3[n] for n in scalars} == {n: vr2[n] for n in scalars}
        extra = {"time", "event_indicators"} if model_id == "PolePlacementController" else {"time"}
        assert set(vr3) - set(vr2) == extra | arrays
        committed = (REPO / "modelDescription" / "fmi3" / f"{model_id}.xml").read_text(encoding="utf-8")
        assert 'hasEventMode="false"' in committed and 'canReturnEarlyAfterIntermediateUpdate="false"' in committed


def inputs(md, t: np.ndarray, constant: bool = False) -> np.ndarray | None:
    """Sines on every continuous Float64 input (a different frequency each), or steps at t = 0
    (`constant`: the same signal for a sampled CS master and a continuous ME solver), as fmpy's
    input array."""
    names = [v for v in md.modelVariables if v.causality == "input" and v.variability == "continuous"
             and v.type in ("Real", "Float64")]
    if not names:
        return None
    rows = [t]
    for k, v in enumerate(names):
        a = AMPLITUDE.get(front.variable_unit(v), 1e-3)
        if constant:
            rows.append(np.full_like(t, a * (0.5 + 0.1 * k)))
        else:
            rows.append(a * np.sin(2 * np.pi * (0.7 + 0.9 * k) * t))
    return np.array(list(zip(*rows)), dtype=[("time", float)] + [(v.name, float) for v in names])


def outputs(md) -> list[str]:
    return [v.name for v in md.modelVariables if v.causality == "output"]


@pytest.mark.parametrize("model_id", IDS)
def test_co_simulation_equals_fmi2(model_id):
    path2, path3 = require_fmu(model_id), fmi3_path(model_id)
    md = read_model_description(str(path2))
    t = np.arange(0.0, 2.0 + 1e-9, 1e-3)
    signal = inputs(md, t)
    names = outputs(md)
    common = dict(stop_time=2.0, step_size=1e-3, output_interval=1e-3, input=signal, output=names)
    r2 = simulate_fmu(str(path2), **common)
    r3 = simulate_fmu(str(path3), **common)
    assert len(r2) == len(r3) > 1000
    worst = max(float(np.max(np.abs(r3[n].astype(float) - r2[n].astype(float)))) for n in names)
    scale = max(float(np.max(np.abs(r2[n].astype(float)))) for n in names)
    print(f"{model_id}: FMI 3.0 CS vs FMI 2.0 CS, {len(names)} outputs, max |diff| {worst:.3g} "
          f"(largest output {scale:.3g})")
    assert worst <= 1e-12 * max(scale, 1.0)


@pytest.mark.parametrize("model_id", IDS)
def test_model_exchange_agrees_with_co_simulation(model_id):
    """FMI 3.0 ME under CVode equals FMI 2.0 ME under the same solver (the same model code behind
    either API), and agrees with FMI 3.0 CS on step inputs to the solver tolerance."""
    path2, path3 = require_fmu(model_id), fmi3_path(model_id)
    md = read_model_description(str(path2))
    t = np.arange(0.0, 1.0 + 1e-9, 1e-3)
    names = [n for n in outputs(md)
             if next(v for v in md.modelVariables if v.name == n).type in ("Real", "Float64")]
    for constant in (False, True):
        signal = inputs(md, t, constant)
        solver = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10 if constant else 1e-8,
                      stop_time=1.0,
                      output_interval=1e-3, input=signal, output=names)
        me3 = simulate_fmu(str(path3), **solver)
        me2 = simulate_fmu(str(path2), **solver)
        n = min(len(me3), len(me2))
        scale = max(float(np.max(np.abs(me3[name][:n]))) for name in names) or 1.0
        same_api = max(float(np.max(np.abs(me3[name][:n] - me2[name][:n]))) for name in names)
        assert same_api <= 1e-9 * scale, (constant, same_api)
        if not constant:
            print(f"{model_id}: FMI 3.0 ME vs FMI 2.0 ME (CVode, sine inputs): max |diff| {same_api:.3g}")
            continue
        cs3 = simulate_fmu(str(path3), stop_time=1.0, step_size=1e-3, output_interval=1e-3, input=signal,
                           output=names)
        n = min(len(me3), len(cs3))
        vs_cs = max(float(np.max(np.abs(me3[name][:n] - cs3[name][:n]))) for name in names)
        print(f"{model_id}: FMI 3.0 ME (CVode rtol 1e-10) vs FMI 3.0 CS (h = 1 ms), step inputs: max "
              f"|diff| {vs_cs:.3g} (largest output {scale:.3g})")
        # The plant and the controller step exactly (held inputs); a vehicle's CS step integrates
        # its internal road excitation with its own fixed-step scheme at h = 1 ms, so it agrees
        # with the adaptive ME solution only to that scheme's accuracy.
        bound = 2e-3 if model_id in ("QuarterCarSeat", "HalfCarSeat") else 1e-6
        assert vs_cs <= bound * scale


class Log:
    """An FMI 3.0 logMessage callback that keeps every message."""

    def __init__(self):
        self.messages: list[tuple[int, str]] = []
        self.callback = fmi3LogMessageCallback(self._log)

    def _log(self, _env, status, _category, message):
        self.messages.append((status, message.decode()))

    def last(self) -> str:
        return self.messages[-1][1] if self.messages else ""


def slave(model_id: str, log: Log, name: str = "s") -> FMU3Slave:
    path = fmi3_path(model_id)
    md = read_model_description(str(path))
    s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=front.extracted(path),
                  modelIdentifier=model_id, instanceName=name)
    s.instantiate(logMessage=log._log)
    # fmpy wraps the python function; keep ours alive as well
    s._seatvib_log = log
    return s


def vr_of(model_id: str, name: str) -> int:
    md = read_model_description(str(fmi3_path(model_id)))
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def refused(call, log: Log, *needles: str):
    before = len(log.messages)
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == FMI3_ERROR
    text = " ".join(m for _, m in log.messages[before:])
    for needle in needles:
        assert needle in text, f"{needle!r} not in {text!r}"


def test_refusals_through_the_fmi3_logger():
    model_id = "SeatedBody5DOF"
    log = Log()
    s = slave(model_id, log)
    lib = s._functions
    seat_z = vr_of(model_id, "seat_z")
    z1 = vr_of(model_id, "z1")
    # wrong order: no step before initialisation, no get in Instantiated
    refused(lambda: s.doStep(0.0, 1e-3), log, "fmi3DoStep: illegal call sequence", "Instantiated")
    refused(lambda: s.getFloat64([z1]), log, "fmi3GetFloat64: illegal call sequence")
    s.enterInitializationMode(startTime=0.0, stopTime=1.0)
    refused(lambda: s.setFloat64([seat_z], [float("nan")]), log, "fmi3SetFloat64", "must be finite")
    refused(lambda: s.setFloat64([seat_z], [1e6]), log, "above its maximum")
    refused(lambda: s.setFloat64([10_000], [0.0]), log, "unknown value reference 10000")
    refused(lambda: s.getInt32([z1]), log, "is a Real, not a Int32")
    s.exitInitializationMode()
    # nValues must match the value references
    vrs = (ctypes.c_uint32 * 1)(z1)
    vals = (ctypes.c_double * 2)()
    assert lib["fmi3GetFloat64"](s.component, vrs, 1, vals, 2) == FMI3_ERROR
    assert "nValues is 2" in log.last()
    # the FMU's time is the one clock; stopTime of fmi3EnterInitializationMode holds
    refused(lambda: s.doStep(0.5, 1e-3), log, "fmi3DoStep: currentCommunicationPoint 0.5")
    refused(lambda: s.doStep(0.0, 2.0), log, "goes past stopTime 1", "fmi3EnterInitializationMode")
    refused(lambda: s.doStep(0.0, -1.0), log, "communicationStepSize must be finite and > 0")
    # the unsupported parts of FMI 3.0 say so
    refused(lambda: s.enterEventMode(), log, "no event mode in Co-Simulation")
    refused(lambda: s.enterStepMode(), log, "fmi3EnterStepMode: not supported")
    refused(lambda: s.enterConfigurationMode(), log, "no structural parameters")
    refused(lambda: s.getOutputDerivatives([z1], [1]), log, "maxOutputDerivativeOrder is 0")
    assert lib["fmi3EvaluateDiscreteStates"](s.component) == FMI3_ERROR
    assert "no clocks" in log.last()
    # ME-only functions on a CS instance
    n = ctypes.c_size_t()
    assert lib["fmi3GetNumberOfContinuousStates"](s.component, ctypes.byref(n)) == FMI3_ERROR
    assert "not a function of CoSimulation" in log.last()
    # NULL out-arguments of fmi3DoStep
    flag, last = ctypes.c_bool(), ctypes.c_double()
    st = lib["fmi3DoStep"](s.component, 0.0, 1e-3, True, None, ctypes.byref(flag), ctypes.byref(flag),
                           ctypes.byref(last))
    assert st == FMI3_ERROR and "eventHandlingNeeded must not be NULL" in log.last()
    # and after all that the instance still steps
    s.doStep(0.0, 1e-3)
    assert s.getFloat64([vr_of(model_id, "time")]) == [pytest.approx(1e-3, abs=1e-15)]
    assert all(status == FMI3_ERROR for status, _ in log.messages)
    assert not any("fmi2" in m for _, m in log.messages), [m for _, m in log.messages if "fmi2" in m]
    s.terminate()
    s.freeInstance()


def test_instantiation_refusals():
    model_id = "PolePlacementController"
    path = fmi3_path(model_id)
    md = read_model_description(str(path))
    log = Log()
    for token, event_mode, needle in (("{00000000-0000-0000-0000-000000000000}", False, "wrong instantiationToken"),
                                      (md.instantiationToken, True, "eventModeUsed is true")):
        s = FMU3Slave(guid=token, unzipDirectory=front.extracted(path), modelIdentifier=model_id,
                      instanceName="x")
        with pytest.raises(Exception, match="Failed to instantiate"):
            s.instantiate(eventModeUsed=event_mode, logMessage=log._log)
        assert needle in log.last()
        s.freeLibrary()
    lib = ctypes.CDLL(str(front.extracted(path)) + f"/binaries/x86_64-linux/{model_id}.so")
    lib.fmi3InstantiateScheduledExecution.restype = ctypes.c_void_p
    inst = lib.fmi3InstantiateScheduledExecution(b"x", md.instantiationToken.encode(), None, False, False,
                                                 None, log.callback, None, None, None)
    assert inst is None and "does not support scheduled execution" in log.last()


def run_steps(s: FMU3Slave, vr_in: int, vr_out: list[int], t: float, n: int, h: float = 1e-3):
    out = []
    for k in range(n):
        s.setFloat64([vr_in], [0.004 * np.sin(2 * np.pi * 4.8 * (t + k * h))])
        s.doStep(t + k * h, h)
        out.append(s.getFloat64(vr_out))
    return np.array(out)


def test_fmu_state_round_trip():
    model_id = "SeatedBody5DOF"
    log = Log()
    s = slave(model_id, log)
    seat_z = vr_of(model_id, "seat_z")
    outs = [vr_of(model_id, n) for n in ("z1", "head_az", "seat_Fz")]
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    run_steps(s, seat_z, outs, 0.0, 200)
    state = s.getFMUState()
    first = run_steps(s, seat_z, outs, 0.2, 300)
    s.setFMUState(state)
    again = run_steps(s, seat_z, outs, 0.2, 300)
    assert np.array_equal(first, again)
    # serialized into another instance: the same continuation, bit for bit
    blob = s.serializeFMUState(state)
    other = slave(model_id, log, "other")
    restored = other.deserializeFMUState(blob)
    other.setFMUState(restored)
    assert np.array_equal(run_steps(other, seat_z, outs, 0.2, 300), first)
    # corrupt bytes are refused with the reason
    bad = bytearray(blob)
    bad[-20] ^= 0xFF
    refused(lambda: other.deserializeFMUState(bytes(bad)), log, "fmi3DeserializeFMUState", "checksum")
    s.freeFMUState(state)
    other.freeFMUState(restored)
    for inst in (s, other):
        inst.terminate()
        inst.freeInstance()


def me_instance(model_id: str, log: Log) -> FMU3Model:
    path = fmi3_path(model_id)
    md = read_model_description(str(path))
    m = FMU3Model(guid=md.instantiationToken, unzipDirectory=front.extracted(path),
                  modelIdentifier=model_id, instanceName="me")
    m.instantiate(logMessage=log._log)
    m.enterInitializationMode(startTime=0.0)
    m.exitInitializationMode()
    return m


@pytest.mark.parametrize("model_id", IDS)
def test_adjoint_is_the_transpose_of_the_directional_derivative(model_id):
    md = read_model_description(str(fmi3_path(model_id)))
    log = Log()
    m = me_instance(model_id, log)
    lib = m._functions
    unknowns = [u.variable.valueReference for u in md.outputs if u.variable.type == "Float64"]
    unknowns += [u.variable.valueReference for u in md.derivatives]
    knowns = [v.valueReference for v in md.modelVariables if v.causality == "input" and v.type == "Float64"]
    knowns += [u.variable.derivative.valueReference for u in md.derivatives]
    nu, nk = len(unknowns), len(knowns)
    cu, ck = (ctypes.c_uint32 * nu)(*unknowns), (ctypes.c_uint32 * nk)(*knowns)
    jac = np.zeros((nu, nk))
    for j in range(nk):
        seed = (ctypes.c_double * nk)(*np.eye(nk)[j])
        out = (ctypes.c_double * nu)()
        assert lib["fmi3GetDirectionalDerivative"](m.component, cu, nu, ck, nk, seed, nk, out, nu) == 0
        jac[:, j] = out
    rng = np.random.default_rng(16)
    for _ in range(3):
        w = rng.standard_normal(nu)
        out = (ctypes.c_double * nk)()
        assert lib["fmi3GetAdjointDerivative"](m.component, cu, nu, ck, nk, (ctypes.c_double * nu)(*w), nu,
                                               out, nk) == 0
        expected = jac.T @ w
        assert np.allclose(np.array(out), expected, rtol=1e-13, atol=1e-13 * np.abs(jac).max())
    assert np.abs(jac).max() > 0
    # sizes are checked
    out = (ctypes.c_double * nk)()
    assert lib["fmi3GetAdjointDerivative"](m.component, cu, nu, ck, nk, (ctypes.c_double * nu)(), nu - 1,
                                           out, nk) == FMI3_ERROR
    assert "nSeed" in log.last()
    m.terminate()
    m.freeInstance()


def test_fmi3_only_variables_read_the_fmu():
    model_id = "PolePlacementController"
    md = read_model_description(str(fmi3_path(model_id)))
    log = Log()
    m = me_instance(model_id, log)
    nz = m.getNumberOfEventIndicators()
    assert nz == md.numberOfEventIndicators == 3
    assert m.getNumberOfContinuousStates() == len(md.derivatives)
    m.updateDiscreteStates()
    m.enterContinuousTimeMode()
    m.setTime(0.25)
    z = (ctypes.c_double * nz)()
    m.getEventIndicators(z, nz)
    ei = next(v for v in md.modelVariables if v.name == "event_indicators")
    time = next(v for v in md.modelVariables if v.name == "time")
    values = m.getFloat64([time.valueReference, ei.valueReference], nValues=1 + nz)
    assert values[0] == 0.25
    assert values[1:] == list(z)
    refused(lambda: m.setFloat64([time.valueReference], [1.0]), log, "cannot set 'time'")
    m.terminate()
    m.freeInstance()


@pytest.mark.parametrize("interface", front.INTERFACES)
def test_front_opens_fmi3(interface):
    """seatvib.fmu dispatches FMI 3.0 archives to its FMI 3.0 classes, with the same methods."""
    path3, path2 = fmi3_path("SeatedBody5DOF"), require_fmu("SeatedBody5DOF")
    with front.open_instance(path3, "x3", interface) as i3, front.open_instance(path2, "x2", interface) as i2:
        assert type(i3) is (front.Slave3 if interface == front.CO_SIMULATION else front.MEInstance3)
        for inst in (i3, i2):
            inst.start({"m1": 50.0})
        names = ["z1", "seat_Fz"]
        if interface == front.CO_SIMULATION:
            p3, p2 = i3.port(["seat_z"]), i2.port(["seat_z"])
            for k in range(50):
                for inst, port in ((i3, p3), (i2, p2)):
                    inst.put(port, [0.003 * np.sin(0.2 * k)])
                    inst.step(k * 1e-3, 1e-3)
            assert np.array_equal(i3.get(names), i2.get(names))
        else:
            assert i3.nx == i2.nx and i3.nz == i2.nz == 0
            assert np.array_equal(i3.states(), i2.states())
            assert np.array_equal(i3.derivatives(), i2.derivatives())
            assert i3.completed_integrator_step() is False


def test_terminals_declare_the_seat_and_actuator_ports():
    """terminalsAndIcons.xml is valid against the FMI 3.0 schema, and a port's members are
    outputs on one side and inputs on the other (vehicle -> plant seat motion, plant -> vehicle
    loads, controller -> plant actuator loads)."""
    import zipfile
    from pathlib import Path

    import fmpy
    from lxml import etree

    schema = etree.XMLSchema(file=str(Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"))
    ports = {}
    for model_id in IDS:
        with zipfile.ZipFile(fmi3_path(model_id)) as z:
            doc = etree.fromstring(z.read("terminalsAndIcons/terminalsAndIcons.xml"))
        schema.assertValid(doc)
        md = read_model_description(str(fmi3_path(model_id)))
        causality = {v.name: v.causality for v in md.modelVariables}
        for terminal in doc.iter("Terminal"):
            members = {m.get("memberName"): causality[m.get("variableName")]
                       for m in terminal.iter("TerminalMemberVariable")}
            assert terminal.get("matchingRule") == "bus"
            ports.setdefault(terminal.get("name"), {})[model_id] = members
    assert set(ports["seat"]) == {"SeatedBody5DOF", "QuarterCarSeat", "HalfCarSeat"}
    assert set(ports["actuator"]) == {"SeatedBody5DOF", "PolePlacementController"}
    flip = {"input": "output", "output": "input"}
    for vehicle in ("QuarterCarSeat", "HalfCarSeat"):
        plant, veh = ports["seat"]["SeatedBody5DOF"], ports["seat"][vehicle]
        assert set(plant) == set(veh)
        assert all(veh[m] == flip[plant[m]] for m in plant), (vehicle, plant, veh)
    plant, ctrl = ports["actuator"]["SeatedBody5DOF"], ports["actuator"]["PolePlacementController"]
    assert all(ctrl[m] == "output" and plant[m] == "input" for m in plant)


def test_pole_arrays_read_and_write_the_fmi2_scalars():
    """The FMI 3.0 arrays pole_re, cl_pole_re, ... hold the FMI 2.0 scalars pole_re[1..10], ...:
    read through one fmi3GetFloat64, written all or nothing through one fmi3SetFloat64."""
    model_id = "PolePlacementController"
    md3 = read_model_description(str(fmi3_path(model_id)))
    md2 = read_model_description(str(require_fmu(model_id)))
    arrays = {v.name: v for v in md3.modelVariables if v.dimensions and v.name != "event_indicators"}
    # the observer's poles (issue 15) are uniform runs too: 19-element arrays
    assert set(arrays) == {"pole_re", "pole_im", "cl_pole_re", "cl_pole_im", "obs_pole_re", "obs_pole_im"}
    sizes = {n: [int(d.start) for d in v.dimensions if d.start is not None] for n, v in arrays.items()}
    assert sizes == {"pole_re": [10], "pole_im": [10], "cl_pole_re": [10], "cl_pole_im": [10],
                     "obs_pole_re": [19], "obs_pole_im": [19]}, sizes
    log = Log()
    s = slave(model_id, log)
    s.enterInitializationMode(startTime=0.0)
    pole_re = arrays["pole_re"]
    start = [float(x) for x in str(pole_re.start).split()]
    assert len(start) == 10
    new = [x * 1.1 for x in start]
    s.setFloat64([pole_re.valueReference], new)
    assert s.getFloat64([pole_re.valueReference], nValues=10) == new
    bad = list(new)
    bad[3] = float("nan")
    refused(lambda: s.setFloat64([pole_re.valueReference], bad), log, "pole_re[4]", "must be finite")
    assert s.getFloat64([pole_re.valueReference], nValues=10) == new  # nothing was set
    s.exitInitializationMode()
    # the achieved poles: the array equals its scalars read one by one
    vr2 = {v.name: v.valueReference for v in md2.modelVariables}
    for name in ("cl_pole_re", "cl_pole_im"):
        whole = s.getFloat64([arrays[name].valueReference], nValues=10)
        assert len(whole) == 10 and any(x != 0 for x in whole) or name == "cl_pole_im"
        lib = s._functions
        for k in range(10):
            one = (ctypes.c_double * 1)()
            assert lib["fmi3GetFloat64"](s.component, (ctypes.c_uint32 * 1)(vr2[f"{name}[{k + 1}]"]), 1, one, 1) == 0
            assert one[0] == whole[k]
    s.terminate()
    s.freeInstance()
