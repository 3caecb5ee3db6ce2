"""Reference runs of every FMU: the bit-identity record of tests/data/reference_runs.json.

For each FMU (the shipped ones of build/fmus and the test-only build/test-fmus/PowerBondVehicle)
this runs, through fmpy's FMI 2.0 Co-Simulation interface,
- ``default``: the model description's DefaultExperiment (start, stop, step) with every parameter
  and input at its start value;
- ``driven``: the same, every Real input driven by a deterministic signal (input k at
  ``1e-3 * (k + 1) * sin(2 pi (0.7 + 0.3 k) t)``, set before each step), so the stepping of the
  inputs (the plant's zero-order hold, the controller's observer) is exercised too;
and records, per run and output variable, the SHA-256 of the output's value after every step
(little-endian IEEE 754 doubles, step 0 = after initialization) and the exact values (float.hex)
every 500 steps and at the end. It also records each FMU's GUID (FMI 2.0) / instantiationToken
(FMI 3.0, build/fmus/fmi3) and every variable's value reference and causality.

  .venv/bin/python scripts/generate/reference_runs.py                 rewrite the record from
                                                                       build/ (or --fmu-dir)
  .venv/bin/python scripts/generate/reference_runs.py --check         compare build/ with it

The record was first written from the baseline binaries (see ``provenance`` in the file): a change
that legitimately alters the numbers (another libm, a new algorithm) regenerates it in a reviewed
commit; any other difference is a regression. tests/python/test_reference_runs.py runs --check.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RECORD = ROOT / "tests" / "data" / "reference_runs.json"
SAMPLE_EVERY = 500


def fmu_paths(build: Path) -> dict[str, tuple[Path, Path | None]]:
    """Model identifier -> (FMI 2.0 archive, FMI 3.0 archive or None) under ``build``."""
    out: dict[str, tuple[Path, Path | None]] = {}
    for fmu in sorted((build / "fmus").glob("*.fmu")):
        fmi3 = build / "fmus" / "fmi3" / fmu.name
        out[fmu.stem] = (fmu, fmi3 if fmi3.is_file() else None)
    for fmu in sorted((build / "test-fmus").glob("*.fmu")):
        out[fmu.stem] = (fmu, None)
    return out


def description(fmu: Path) -> ET.Element:
    with zipfile.ZipFile(fmu) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def interface(fmu2: Path, fmu3: Path | None) -> dict:
    """GUIDs and every variable's value reference and causality."""
    root = description(fmu2)
    variables = {
        v.get("name"): [int(v.get("valueReference")), v.get("causality", "local")]
        for v in root.iter("ScalarVariable")
    }
    out = {"guid": root.get("guid"), "variables": variables}
    if fmu3 is not None:
        root3 = description(fmu3)
        out["instantiationToken"] = root3.get("instantiationToken")
        out["variables_fmi3"] = {
            v.get("name"): [int(v.get("valueReference")), v.get("causality", "local")]
            for v in root3.find("ModelVariables")
        }
    return out


def run(fmu: Path, driven: bool) -> dict:
    """One Co-Simulation run of the DefaultExperiment; see the module doc."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    from fmpy.model_description import read_model_description

    md = read_model_description(str(fmu))
    exp = md.defaultExperiment
    start, stop, step = float(exp.startTime), float(exp.stopTime), float(exp.stepSize)
    n_steps = round((stop - start) / step)
    outputs = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    inputs = [v for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    unzipdir = extract(str(fmu))
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="reference",
    )
    slave.instantiate()
    out_refs = [v.valueReference for v in outputs]
    in_refs = [v.valueReference for v in inputs]

    def drive(t: float) -> None:
        if driven and in_refs:
            values = [
                1e-3 * (k + 1) * math.sin(2 * math.pi * (0.7 + 0.3 * k) * t)
                for k in range(len(in_refs))
            ]
            slave.setReal(in_refs, values)

    hashes = [hashlib.sha256() for _ in outputs]
    samples: list[list[str]] = [[] for _ in outputs]

    def record(i: int) -> None:
        values = slave.getReal(out_refs) if out_refs else []
        for k, value in enumerate(values):
            hashes[k].update(struct.pack("<d", value))
            if i % SAMPLE_EVERY == 0 or i == n_steps:
                samples[k].append(float(value).hex())

    try:
        slave.setupExperiment(startTime=start, stopTime=stop)
        slave.enterInitializationMode()
        drive(start)
        slave.exitInitializationMode()
        record(0)
        for i in range(n_steps):
            t = start + i * step
            drive(t)
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            record(i + 1)
        slave.terminate()
    finally:
        slave.freeInstance()
    return {
        "start": start,
        "stop": stop,
        "step": step,
        "steps": n_steps,
        "sample_every": SAMPLE_EVERY,
        "outputs": {
            v.name: {"sha256": h.hexdigest(), "samples": s}
            for v, h, s in zip(outputs, hashes, samples)
        },
    }


def record_all(build: Path) -> dict:
    fmus = {}
    for name, (fmu2, fmu3) in fmu_paths(build).items():
        print(f"reference_runs: {name}", file=sys.stderr)
        fmus[name] = {
            "interface": interface(fmu2, fmu3),
            "runs": {"default": run(fmu2, False), "driven": run(fmu2, True)},
        }
    return fmus


def differences(expected: dict, actual: dict) -> list[str]:
    """Human-readable differences between two records' ``fmus`` maps."""
    out = []
    for name in sorted(set(expected) | set(actual)):
        if name not in actual:
            out.append(f"{name}: not built")
            continue
        if name not in expected:
            out.append(f"{name}: not in the record")
            continue
        e, a = expected[name], actual[name]
        for key in sorted(set(e["interface"]) | set(a["interface"])):
            if e["interface"].get(key) != a["interface"].get(key):
                out.append(f"{name}: interface {key} differs")
        for run_name, e_run in e["runs"].items():
            a_run = a["runs"].get(run_name, {})
            for field in ("start", "stop", "step", "steps"):
                if e_run[field] != a_run.get(field):
                    out.append(f"{name} {run_name}: {field} {e_run[field]} != {a_run.get(field)}")
            a_out = a_run.get("outputs", {})
            for var, e_var in e_run["outputs"].items():
                a_var = a_out.get(var)
                if a_var is None:
                    out.append(f"{name} {run_name}: output {var} missing")
                elif a_var != e_var:
                    first = next(
                        (
                            (i * SAMPLE_EVERY, x, y)
                            for i, (x, y) in enumerate(zip(e_var["samples"], a_var["samples"]))
                            if x != y
                        ),
                        None,
                    )
                    where = f" (first sampled difference: step {first[0]}: {first[1]} != {first[2]})" if first else ""
                    out.append(f"{name} {run_name}: output {var} differs{where}")
            for var in sorted(set(a_out) - set(e_run["outputs"])):
                out.append(f"{name} {run_name}: new output {var}")
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", type=Path, default=ROOT / "build",
                        help="folder with fmus/, fmus/fmi3/ and test-fmus/ (default: build/)")
    parser.add_argument("--check", action="store_true",
                        help="compare with tests/data/reference_runs.json instead of writing it")
    parser.add_argument("--commit", help="provenance: the commit the binaries were built from "
                        "(default: git rev-parse HEAD of the checkout)")
    args = parser.parse_args()
    if not (args.build / "fmus").is_dir():
        print(f"reference_runs: {args.build / 'fmus'} not found: run scripts/build_fmus.sh", file=sys.stderr)
        return 2
    fmus = record_all(args.build)
    if args.check:
        expected = json.loads(RECORD.read_text())["fmus"]
        diff = differences(expected, fmus)
        for line in diff:
            print(line)
        if diff:
            print("reference_runs: the FMUs' runs differ from tests/data/reference_runs.json; if the "
                  "change is meant, regenerate it: .venv/bin/python scripts/generate/reference_runs.py",
                  file=sys.stderr)
            return 1
        print("reference_runs: all FMUs bit-identical to tests/data/reference_runs.json")
        return 0
    import fmpy
    import numpy

    commit = args.commit or subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True, check=True
    ).stdout.strip()
    record = {
        "provenance": {
            "what": "scripts/generate/reference_runs.py: see its module doc",
            "binaries": "build/fmus/*.fmu, build/fmus/fmi3/*.fmu, build/test-fmus/*.fmu, built by "
                        "scripts/build_fmus.sh from the commit below",
            "commit": commit,
            "command": ".venv/bin/python scripts/generate/reference_runs.py "
                       f"--build {args.build} --commit {commit}",
            "fmpy": fmpy.__version__,
            "numpy": numpy.__version__,
        },
        "fmus": fmus,
    }
    RECORD.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
    print(f"wrote {RECORD}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
