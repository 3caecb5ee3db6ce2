"""Closed-loop plant + controller run through fmpy's FMU2Slave, for valgrind memcheck.

Run by tests/reliability/valgrind_fmpy.sh under valgrind (PYTHONMALLOC=malloc). It loads
build/fmus/SeatedBody5DOF.fmu and build/fmus/PolePlacementController.fmu, wires them as the
project's Gauss-Seidel master does (plant states -> controller, controller forces -> plant),
steps STEPS times with a seat motion, exercises FMU state get/set/serialize/deserialize/free,
makes refused calls (so the error path and its logging run), then terminates, frees the
instances and unloads the libraries. Then a Model Exchange loop through fmpy's FMU2Model for
every FMU of FMU_DIR that declares <ModelExchange>: initialization, event mode,
fmi2NewDiscreteStates, continuous-time mode, ME_STEPS (STEPS / 3, so the run under valgrind stays
within its time limit) explicit Euler steps of fmi2SetTime +
fmi2GetDerivatives + fmi2SetContinuousStates + fmi2CompletedIntegratorStep (with
fmi2GetContinuousStates, fmi2GetNominalsOfContinuousStates, fmi2GetEventIndicators (every step, nz
from the modelDescription) and a
refused wrong-length fmi2GetDerivatives), an event-mode round trip, terminate and free.

Usage: python valgrind_fmpy.py [FMU_DIR] [STEPS]
"""

from __future__ import annotations

import math
import shutil
import sys
import tempfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from ctypes import c_double

from fmpy.fmi2 import FMU2Model, FMU2Slave

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "build" / "fmus"
STEPS = int(sys.argv[2]) if len(sys.argv) > 2 else 300
ME_STEPS = max(STEPS // 3, 10)
PLANT = "SeatedBody5DOF"
CONTROLLER = "PolePlacementController"


def load(fmu_id: str, workdir: Path, name: str):
    path = FMU_DIR / f"{fmu_id}.fmu"
    md = read_model_description(str(path))
    unzipdir = extract(str(path), unzipdir=str(workdir / fmu_id))
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    causality = {v.name: v.causality for v in md.modelVariables}
    return slave, vrs, causality


def model_exchange_loop(workdir: Path) -> tuple[int, int]:
    """The ME loop over every FMU of FMU_DIR that declares ME: (FMUs run, refused calls)."""
    run, refused, h = 0, 0, 1e-4
    for path in sorted(FMU_DIR.glob("*.fmu")):
        md = read_model_description(str(path))
        if md.modelExchange is None:
            continue
        unzipdir = extract(str(path), unzipdir=str(workdir / ("me-" + path.stem)))
        fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                        modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
        fmu.instantiate(loggingOn=True)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.newDiscreteStates()
        fmu.enterContinuousTimeMode()
        nx = len(md.derivatives)
        n = max(nx, 1)
        x, dx, nominal = (c_double * n)(), (c_double * n)(), (c_double * n)()
        inputs = [v.valueReference for v in md.modelVariables
                  if v.causality == "input" and v.type == "Real"]
        outputs = [v.valueReference for v in md.modelVariables
                   if v.causality == "output" and v.type == "Real"]
        fmu.getContinuousStates(x, nx)
        fmu.getNominalsOfContinuousStates(nominal, nx)
        nz = int(md.numberOfEventIndicators or 0)
        z = (c_double * max(nz, 1))()
        fmu.getEventIndicators(z, nz)
        for k in range(ME_STEPS):
            t = k * h
            fmu.setTime(t)
            if inputs:
                fmu.setReal(inputs, [1e-3 * math.sin(20.0 * t + i) for i in range(len(inputs))])
            fmu.getDerivatives(dx, nx)
            for i in range(nx):
                x[i] += h * dx[i]
            fmu.setContinuousStates(x, nx)
            fmu.getReal(outputs)
            fmu.getEventIndicators(z, nz)
            fmu.completedIntegratorStep()
            if k == ME_STEPS // 2:
                fmu.enterEventMode()
                fmu.newDiscreteStates()
                fmu.enterContinuousTimeMode()
                try:
                    fmu.getDerivatives(dx, nx + 1)
                except FMICallException:
                    refused += 1
        fmu.terminate()
        fmu.freeInstance()
        run += 1
    return run, refused


def main() -> int:
    workdir = Path(tempfile.mkdtemp(prefix="seatvib-valgrind-"))
    try:
        plant, pv, pc = load(PLANT, workdir, "plant")
        ctrl, cv, cc = load(CONTROLLER, workdir, "controller")
        h = 1e-3
        for fmu in (plant, ctrl):
            fmu.instantiate(loggingOn=True)
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        states = [n for n in cv if cc[n] == "input" and n in pv and pc[n] == "output"]
        seat_ctrl = [n for n in ("seat_x", "seat_z", "seat_pitch") if n in cv]
        forces = [n for n in ("Fx", "Fz", "My") if n in cv and n in pv]
        seat_plant = ["seat_x", "seat_z", "seat_pitch", "seat_vx", "seat_vz", "seat_pitch_rate"]
        refused = 0
        saved = None
        for k in range(STEPS):
            t = k * h
            zs = 5e-3 * math.sin(2 * math.pi * 4.0 * t)
            vz = 5e-3 * 2 * math.pi * 4.0 * math.cos(2 * math.pi * 4.0 * t)
            seat = {"seat_x": 0.0, "seat_z": zs, "seat_pitch": 0.0,
                    "seat_vx": 0.0, "seat_vz": vz, "seat_pitch_rate": 0.0}
            x = plant.getReal([pv[n] for n in states])
            ctrl.setReal([cv[n] for n in states] + [cv[n] for n in seat_ctrl],
                         list(x) + [seat[n] for n in seat_ctrl])
            u = ctrl.getReal([cv[n] for n in forces])
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            plant.setReal([pv[n] for n in seat_plant] + [pv[n] for n in forces],
                          [seat[n] for n in seat_plant] + list(u))
            plant.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            if k == STEPS // 3:
                saved = plant.getFMUState()
                data = plant.serializeFMUstate(saved)
                copy = plant.deSerializeFMUstate(data)
                plant.setFMUState(copy)
                plant.freeFMUState(copy)
            if k % 50 == 0:
                for call in (
                    lambda: plant.doStep(currentCommunicationPoint=t + 1.0,
                                         communicationStepSize=h),
                    lambda: ctrl.setReal([cv["Fx_max"]] if "Fx_max" in cv else [10**6],
                                         [float("nan")]),
                    lambda: plant.deSerializeFMUstate(b"not a state"),
                ):
                    try:
                        call()
                    except FMICallException:
                        refused += 1
        if saved is not None:
            plant.setFMUState(saved)
            plant.freeFMUState(saved)
        for fmu in (plant, ctrl):
            fmu.terminate()
            fmu.freeInstance()
        print(f"valgrind_fmpy: {STEPS} closed-loop steps, {refused} refused calls, done")
        me_run, me_refused = model_exchange_loop(workdir)
        print(f"valgrind_fmpy: Model Exchange loop ({ME_STEPS} Euler steps over fmi2GetDerivatives) "
              f"on {me_run} FMUs, {me_refused} refused calls, done")
        return 0 if refused > 0 and me_run == 4 and me_refused == me_run else 1
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
