"""Bit identity of every FMU's reference runs (issue 20: moving code changes no numerics).

Runs scripts/generate/reference_runs.py's runs on the built FMUs of this checkout (build/fmus,
build/fmus/fmi3, build/test-fmus: scripts/build_fmus.sh) and compares them with the committed
record tests/data/reference_runs.json (written from the baseline binaries; its ``provenance``
says which): every output of every step (SHA-256 of the doubles, and exact samples), the GUIDs,
instantiation tokens and value references. A change meant to alter the numbers regenerates the
record (the command is in the failure message) in a reviewed commit.
"""

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GENERATOR = ROOT / "scripts" / "generate" / "reference_runs.py"


def load_generator():
    spec = importlib.util.spec_from_file_location("reference_runs", GENERATOR)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_fmu_runs_bit_identical_to_the_record():
    gen = load_generator()
    build = ROOT / "build"
    record = json.loads(gen.RECORD.read_text())["fmus"]
    built = gen.fmu_paths(build)
    missing = sorted(set(record) - set(built))
    if missing:
        pytest.fail(f"not built: {', '.join(missing)}: run bash scripts/build_fmus.sh")
    diff = gen.differences(record, gen.record_all(build))
    assert not diff, (
        "the FMUs differ from tests/data/reference_runs.json:\n"
        + "\n".join(diff[:40])
        + "\nif the change is meant, regenerate the record from the new binaries: "
        ".venv/bin/python scripts/generate/reference_runs.py --commit <commit>"
    )


def test_a_changed_output_is_reported():
    # the comparison itself can fail: one flipped sample and one changed value reference
    gen = load_generator()
    record = json.loads(gen.RECORD.read_text())["fmus"]
    changed = json.loads(json.dumps(record))
    run = changed["SeatedBody5DOF"]["runs"]["driven"]["outputs"]
    name = sorted(run)[0]
    run[name]["samples"][3] = (1.0).hex()
    run[name]["sha256"] = "0" * 64
    variables = changed["SeatedBody5DOF"]["interface"]["variables"]
    variables["m1"] = [variables["m1"][0] + 1000, variables["m1"][1]]
    diff = gen.differences(record, changed)
    assert any(f"output {name} differs (first sampled difference: step 1500" in d for d in diff), diff
    assert any("interface variables differs" in d for d in diff), diff
