"""The four FMI 3.0 archives (build/fmus/fmi3) through fmpy's FMU3Slave and FMU3Model, for
valgrind memcheck (run by tests/reliability/valgrind_fmi3.sh under PYTHONMALLOC=malloc).

Per FMU: Co-Simulation (instantiate, fmi3EnterInitializationMode, STEPS x fmi3SetFloat64 of
every Float64 input + fmi3DoStep + fmi3GetFloat64 of every Float64 output and the FMI 3.0-only
variables, FMU state get/set/serialize/deserialize/free, refused calls: NaN, wrong order, event
mode, clocks, a wrong nValues), then Model Exchange (fmi3UpdateDiscreteStates, continuous-time
mode, ME_STEPS explicit Euler steps of fmi3SetTime + fmi3GetContinuousStateDerivatives +
fmi3SetContinuousStates + fmi3GetEventIndicators + fmi3CompletedIntegratorStep,
fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative), terminate, free, unload.

Usage: python valgrind_fmi3.py [FMU3_DIR] [STEPS]
"""

from __future__ import annotations

import ctypes
import math
import shutil
import sys
import tempfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "build" / "fmus" / "fmi3"
STEPS = int(sys.argv[2]) if len(sys.argv) > 2 else 200
ME_STEPS = max(STEPS // 3, 10)
IDS = ["SeatedBody5DOF", "PolePlacementController", "QuarterCarSeat", "HalfCarSeat"]
refusals = 0


def quiet(*_):
    pass


def refuse(call):
    global refusals
    try:
        call()
    except FMICallException:
        refusals += 1
        return
    raise AssertionError("call was not refused")


def floats(md, causality):
    return [v.valueReference for v in md.modelVariables
            if v.causality == causality and v.type == "Float64" and not v.dimensions]


def co_simulation(md, unzip, model_id):
    s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=unzip, modelIdentifier=model_id,
                  instanceName="cs")
    s.instantiate(logMessage=quiet)
    refuse(lambda: s.doStep(0.0, 1e-3))
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    inputs, outputs = floats(md, "input"), floats(md, "output")
    extra = [v.valueReference for v in md.modelVariables if v.name == "time" or v.dimensions]
    n_extra = sum(max(1, math.prod(d.start for d in v.dimensions) if v.dimensions else 1)
                  for v in md.modelVariables if v.valueReference in extra)
    state = None
    for k in range(STEPS):
        if inputs:
            s.setFloat64(inputs, [1e-3 * math.sin(0.05 * k + j) for j in range(len(inputs))])
        s.doStep(k * 1e-3, 1e-3)
        s.getFloat64(outputs)
        if extra and k % 50 == 0:
            s.getFloat64(extra, nValues=int(n_extra))
        if k == STEPS // 2:
            state = s.getFMUState()
    blob = s.serializeFMUState(state)
    s.setFMUState(state)
    restored = s.deserializeFMUState(blob)
    s.setFMUState(restored)
    s.freeFMUState(restored)
    s.freeFMUState(state)
    if inputs:
        refuse(lambda: s.setFloat64(inputs[:1], [float("nan")]))
    refuse(lambda: s.enterEventMode())
    refuse(lambda: s.enterStepMode())
    lib = s._functions
    assert lib["fmi3EvaluateDiscreteStates"](s.component) == 3
    vals = (ctypes.c_double * 2)()
    assert lib["fmi3GetFloat64"](s.component, (ctypes.c_uint32 * 1)(outputs[0]), 1, vals, 2) == 3
    s.terminate()
    s.freeInstance()


def model_exchange(md, unzip, model_id):
    m = FMU3Model(guid=md.instantiationToken, unzipDirectory=unzip, modelIdentifier=model_id,
                  instanceName="me")
    m.instantiate(logMessage=quiet)
    m.enterInitializationMode(startTime=0.0)
    m.exitInitializationMode()
    m.updateDiscreteStates()
    m.enterContinuousTimeMode()
    nx, nz = m.getNumberOfContinuousStates(), m.getNumberOfEventIndicators()
    x = (ctypes.c_double * max(nx, 1))()
    dx = (ctypes.c_double * max(nx, 1))()
    z = (ctypes.c_double * max(nz, 1))()
    m.getContinuousStates(x, nx)
    h = 1e-4
    for k in range(ME_STEPS):
        m.setTime(k * h)
        m.getContinuousStateDerivatives(dx, nx)
        for i in range(nx):
            x[i] += h * dx[i]
        m.setContinuousStates(x, nx)
        m.getEventIndicators(z, nz)
        m.completedIntegratorStep()
    refuse(lambda: m.getContinuousStateDerivatives(dx, nx + 1))
    unknowns = [u.variable.valueReference for u in md.derivatives][:3]
    knowns = [u.variable.derivative.valueReference for u in md.derivatives][:2]
    if unknowns and knowns:
        lib = m._functions
        cu, ck = (ctypes.c_uint32 * len(unknowns))(*unknowns), (ctypes.c_uint32 * len(knowns))(*knowns)
        seed_k, out_u = (ctypes.c_double * len(knowns))(1.0, 0.5), (ctypes.c_double * len(unknowns))()
        assert lib["fmi3GetDirectionalDerivative"](m.component, cu, len(unknowns), ck, len(knowns), seed_k,
                                                   len(knowns), out_u, len(unknowns)) == 0
        seed_u, out_k = (ctypes.c_double * len(unknowns))(1.0, -1.0, 2.0), (ctypes.c_double * len(knowns))()
        assert lib["fmi3GetAdjointDerivative"](m.component, cu, len(unknowns), ck, len(knowns), seed_u,
                                               len(unknowns), out_k, len(knowns)) == 0
    m.enterEventMode()
    m.updateDiscreteStates()
    m.enterContinuousTimeMode()
    m.terminate()
    m.freeInstance()


def main():
    for model_id in IDS:
        path = FMU_DIR / f"{model_id}.fmu"
        md = read_model_description(str(path))
        unzip = extract(str(path), unzipdir=tempfile.mkdtemp(prefix="seatvib-vg3-"))
        try:
            co_simulation(md, unzip, model_id)
            model_exchange(md, unzip, model_id)
        finally:
            shutil.rmtree(unzip, ignore_errors=True)
    print(f"valgrind_fmi3: {len(IDS)} FMUs, {STEPS} CS steps and {ME_STEPS} ME steps each, "
          f"{refusals} refused calls")


if __name__ == "__main__":
    main()
