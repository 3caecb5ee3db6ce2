"""Writes a plan for tests/cross/master.c from packaged .fmu archives.

    python3 plan.py --fmi 2|3 --platform linux64|win64|aarch64-linux --steps N \
        --lib-dir DIR --out PLAN FMU[:ME] [FMU[:ME] ...]

Each FMU's binary for the platform is extracted from the archive into DIR (aarch64-linux comes
from build/cross/aarch64-linux, it is not shipped), every Real/Float64 output is recorded,
every input is driven by the master's excitation unless an output of another FMU of the run
has the same name (then they are connected: plant + controller + vehicle close the loop by
name, as the project's SSP system does). The step size is the DefaultExperiment's.
Only the Python standard library: the test runs without the venv.
"""

import argparse
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

FOLDERS = {
    (2, "linux64"): ("linux64", "so"),
    (3, "linux64"): ("x86_64-linux", "so"),
    (2, "win64"): ("win64", "dll"),
    (3, "win64"): ("x86_64-windows", "dll"),
}


def variables(root, fmi):
    """(name, valueReference, causality) of the Real (FMI 2.0) / Float64 (FMI 3.0) variables."""
    if fmi == 2:
        for sv in root.iter("ScalarVariable"):
            if sv.find("Real") is not None:
                yield sv.get("name"), int(sv.get("valueReference")), sv.get("causality", "local")
    else:
        for v in root.find("ModelVariables"):
            if v.tag == "Float64":
                yield v.get("name"), int(v.get("valueReference")), v.get("causality", "local")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmi", type=int, choices=(2, 3), required=True)
    ap.add_argument("--platform", choices=("linux64", "win64", "aarch64-linux"), required=True)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--lib-dir", type=Path, required=True)
    ap.add_argument("--aarch64-dir", type=Path, default=Path("build/cross/aarch64-linux"))
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("fmus", nargs="+")
    a = ap.parse_args()
    a.lib_dir.mkdir(parents=True, exist_ok=True)
    lines, outputs, inputs, step = [], [], [], None
    for index, spec in enumerate(a.fmus):
        path, _, kind = spec.partition(":")
        kind = kind or "CS"
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
            iface = root.find("ModelExchange" if kind == "ME" else "CoSimulation")
            if iface is None:
                sys.exit(f"plan: {path} has no {kind} interface")
            mid = iface.get("modelIdentifier")
            if a.platform == "aarch64-linux":
                lib = (a.aarch64_dir / f"{mid}.so").resolve()
                if not lib.is_file():
                    sys.exit(f"plan: {lib} missing: run scripts/build_cross.sh aarch64-linux")
            else:
                folder, ext = FOLDERS[(a.fmi, a.platform)]
                member = f"binaries/{folder}/{mid}.{ext}"
                if member not in z.namelist():
                    sys.exit(f"plan: {path} has no {member}")
                lib = (a.lib_dir / f"{mid}.{ext}").resolve()
                lib.write_bytes(z.read(member))
        token = root.get("guid") if a.fmi == 2 else root.get("instantiationToken")
        if kind == "ME":
            if a.fmi == 2:
                n_states = len(root.find("ModelStructure").find("Derivatives"))
            else:
                n_states = len(root.find("ModelStructure").findall("ContinuousStateDerivative"))
        else:
            n_states = 0
        lib_text = str(lib)
        if a.platform == "win64":
            lib_text = "Z:" + lib_text.replace("/", "\\")
        lines.append(f"fmu {a.fmi} {kind} {lib_text} {token} {n_states} -")
        de = root.find("DefaultExperiment")
        if step is None and de is not None and de.get("stepSize"):
            step = float(de.get("stepSize"))
        for name, vr, causality in variables(root, a.fmi):
            if causality == "output":
                outputs.append((index, name, vr))
            elif causality == "input":
                inputs.append((index, name, vr))
    lines += [f"out {i} {vr}" for i, _, vr in outputs]
    lines += [f"in {i} {vr}" for i, _, vr in inputs]
    for ti, name, tvr in inputs:
        for fi, oname, fvr in outputs:
            if oname == name and fi != ti:
                lines.append(f"connect {fi} {fvr} {ti} {tvr}")
    lines.append(f"run {step or 1e-3!r} {a.steps}")
    a.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
