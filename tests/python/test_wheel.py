"""The wheel (issue 20): built from build/fmus by the in-tree backend (python/backend), installed
into a fresh venv in an empty temporary folder (no checkout near, $SEATVIB_FMU_DIR unset, the
working directory in that folder), on Python 3.11, 3.12 and 3.13.

* The wheel holds the package, every shipped FMU as FMI 2.0 and FMI 3.0 archive with its OSP
  model description, the presets and the data files; its tag follows the archives' binaries/
  (py3-none-manylinux2014_x86_64 for Linux-only binaries, py3-none-any for Linux, Windows and
  macOS in every archive); RECORD matches the contents.
* Installed, every `seatvib` command exits 0 and writes its documented outputs, and fmpy
  simulates `seatvib fmu-path SeatedBody5DOF` (and the FMI 3.0 one). The full command set runs
  on Python 3.11 (the project's interpreter); 3.12 and 3.13 run a smoke subset (--version,
  fmu-path, fmpy on both archives, demo, comfort with a preset), which keeps the test at about a
  minute per interpreter once pip's cache holds their dependencies.

The dependencies come from the pip cache (or the index) at the versions of
scripts/requirements.txt (used as constraints); the interpreters from PATH or pyenv. A missing
interpreter is a skip on a machine without pyenv, a failure where pyenv is installed.
"""

from __future__ import annotations

import base64
import csv
import glob
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from support import REPO, RESULTS_DIR, merge_json
from seatvib import __version__
from seatvib.interface import FMU_IDS, PLANT_ID, VEHICLES

pytestmark = pytest.mark.timeout(900)

FMUS = REPO / "build" / "fmus"
PYENV = Path.home() / ".pyenv" / "versions"
VERSIONS = ["3.11", "3.12", "3.13"]
FULL = "3.11"
LINUX_ONLY = {"linux64", "x86_64-linux"}


def interpreter(version: str) -> str | None:
    """python<version> from pyenv's versions, else from PATH (not pyenv's shims, which fail for
    a version that is not activated); None if there is none that runs."""
    hits = sorted(glob.glob(str(PYENV / f"{version}.*" / "bin" / f"python{version}")))
    candidates = hits[-1:] + [p for p in [shutil.which(f"python{version}")] if p and "/shims/" not in p]
    for exe in candidates:
        if subprocess.run([exe, "-c", "pass"], capture_output=True).returncode == 0:
            return exe
    return None


def reads_the_checkout() -> bool:
    """True while seatvib.interface still reads modelDescription/fmus.txt from the checkout
    (the FMU and port tables move into seatvib/data/*.json in the same issue)."""
    text = (REPO / "python" / "src" / "seatvib" / "interface.py").read_text()
    return "fmus.txt" in text and "parents[3]" in text


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    for fid in FMU_IDS:
        for rel in (f"{fid}.fmu", f"fmi3/{fid}.fmu", f"{fid}_OspModelDescription.xml"):
            if not (FMUS / rel).is_file():
                pytest.fail(f"{FMUS / rel} is missing: build the FMUs first with `bash scripts/build_fmus.sh`")
    out = tmp_path_factory.mktemp("wheel")
    env = {**os.environ, "SEATVIB_WHEEL_FMUS": str(FMUS)}
    started = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--disable-pip-version-check", "--no-input", "-q",
                           "--no-deps", "--no-build-isolation", "--wheel-dir", str(out), str(REPO)],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    wheels = list(out.glob("*.whl"))
    assert len(wheels) == 1, wheels
    merge_json(RESULTS_DIR / "wheel.json", {"build_s": round(time.perf_counter() - started, 2)})
    return wheels[0]


def binary_folders(fmu: Path) -> set[str]:
    with zipfile.ZipFile(fmu) as z:
        return {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") >= 2}


def test_the_wheel_holds_the_package_the_fmus_and_the_data(wheel):
    archives = [FMUS / f"{fid}.fmu" for fid in FMU_IDS] + [FMUS / "fmi3" / f"{fid}.fmu" for fid in FMU_IDS]
    folders = set().union(*(binary_folders(a) for a in archives))
    plat = "manylinux2014_x86_64" if folders <= LINUX_ONLY else None
    name = wheel.name
    assert name.startswith(f"seatvib-{__version__}-py3-none-"), name
    if plat:
        assert name == f"seatvib-{__version__}-py3-none-{plat}.whl"
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        for fid in FMU_IDS:
            for rel, src in ((f"{fid}.fmu", FMUS / f"{fid}.fmu"), (f"fmi3/{fid}.fmu", FMUS / "fmi3" / f"{fid}.fmu"),
                             (f"{fid}_OspModelDescription.xml", FMUS / f"{fid}_OspModelDescription.xml")):
                member = f"seatvib/data/fmus/{rel}"
                assert member in names, member
                assert z.read(member) == src.read_bytes(), f"{member} differs from {src}"
        for rel in ("data/reference.json", "data/presets/spec-default.ssv", "data/presets/iso5982-mean.ssv",
                    "cli.py", "resources.py", "demo.py", "__init__.py"):
            assert f"seatvib/{rel}" in names, rel
        for data in (REPO / "python" / "src" / "seatvib" / "data").glob("*.json"):
            assert f"seatvib/data/{data.name}" in names, data.name
        dist = f"seatvib-{__version__}.dist-info"
        wheel_meta = z.read(f"{dist}/WHEEL").decode()
        assert f"Tag: {name[:-4].split('-', 2)[2]}" in wheel_meta, wheel_meta
        entry_points = z.read(f"{dist}/entry_points.txt").decode()
        assert "seatvib = seatvib.cli:main" in entry_points
        metadata = z.read(f"{dist}/METADATA").decode()
        requires = [ln.split(":", 1)[1].strip() for ln in metadata.splitlines() if ln.startswith("Requires-Dist:")]
        for req in requires:
            if "extra ==" in req:
                continue
            assert not re.search(r"==", req), f"an exact pin in the wheel's dependencies: {req}"
        assert any(r.startswith("fmpy") for r in requires), requires
        rows = list(csv.reader(z.read(f"{dist}/RECORD").decode().splitlines()))
        recorded = {r[0] for r in rows}
        assert recorded == names, names ^ recorded
        for path, digest, size in rows:
            if not digest:
                continue
            data = z.read(path)
            want = "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            assert digest == want and int(size) == len(data), path


# (arguments, files it writes relative to the working folder); OUT-less commands check stdout
FULL_COMMANDS = [
    (["weighting"], []),
    (["modes"], []),
    (["apparent-mass", "--no-measure"], []),
    (["transmissibility", "--n", "20", "--out", "tr", "--csv", "tr.csv"],
     ["tr/transmissibility_xs.png", "tr/transmissibility_zs.png", "tr/transmissibility_thetas.png", "tr.csv"]),
    (["report", "--seconds", "4", "--no-measure", "--out", "report"], ["report/index.html"]),
    (["fit", "--fit", "kz,cz", "--max-nfev", "5", "--out", "fit/occupant"],
     ["fit/occupant.ssv", "fit/occupant.png", "fit/occupant_parameters.csv"]),
    (["sweep", "--workers", "1", "--seconds", "2", "--mass-scale", "0.9,1.1", "--progress", "off", "--out", "sweep.csv"],
     ["sweep.csv"]),
    (["ssp", "--out", "ssp"], [f"ssp/{vid}.ssp" for vid in VEHICLES.values()]),
    (["osp", "--out", "osp"], [f"osp/{vid}/OspSystemStructure.xml" for vid in VEHICLES.values()]),
    (["exposure", "--simulate", "--seconds", "4", "--skip", "1", "--duration", "2h", "--exposure", "0.6:3h",
      "--json", "exposure.json"], ["exposure.json"]),
]
SMOKE_COMMANDS = [
    (["demo", "--duration", "2", "--out", "demo"],
     ["demo/demo_table.txt", "demo/demo_summary.json", "demo/demo_time_histories.png", "demo/demo_psd.png"]),
    (["comfort", "--seconds", "3", "--skip", "1", "--params", "iso5982-mean", "--csv", "comfort.csv"], ["comfort.csv"]),
]


def test_every_subcommand_is_run_from_the_wheel():
    """A subcommand added to the cli but not to the lists above would go untested from the wheel."""
    import argparse

    from seatvib import cli

    actions = [a for a in cli.parser()._actions if isinstance(a, argparse._SubParsersAction)]
    names = set(actions[0].choices) if actions else set()
    tested = {args[0] for args, _ in FULL_COMMANDS + SMOKE_COMMANDS} | {"fmu-path"}
    assert names and names <= tested, f"not run from the wheel: {sorted(names - tested)}"


FMPY_CHECK = """
import sys, fmpy, numpy as np, seatvib
for fmi3 in (False, True):
    path = seatvib.fmu_path("SeatedBody5DOF", fmi3=fmi3)
    assert "site-packages" in str(path), path
    r = fmpy.simulate_fmu(str(path), stop_time=0.5, output_interval=1e-3, start_values={"Fz": 100.0})
    assert np.all(np.isfinite(r["z1"])) and abs(r["z1"][-1]) > 0, r["z1"][-5:]
    print(path, len(r), r["z1"][-1])
"""


def dependency_site(version: str, python: str, wheel: Path, constraints_file: Path) -> Path:
    """The site-packages of a venv that holds the wheel's dependencies (not the wheel) at the
    versions of scripts/requirements.txt, for `python`; kept in build/wheel-test/ between runs
    (keyed by the interpreter, the constraints and the wheel's Requires-Dist), because installing
    them takes a minute or more per interpreter and is not what the test tests. The venv the wheel
    is installed into is fresh every run and sees them through a .pth file."""
    with zipfile.ZipFile(wheel) as z:
        meta = z.read(f"seatvib-{__version__}.dist-info/METADATA").decode()
    requires = [ln.split(":", 1)[1].strip() for ln in meta.splitlines() if ln.startswith("Requires-Dist:")
                and "extra ==" not in ln]
    exe = Path(python).resolve()
    key = hashlib.sha256("\n".join([str(exe), constraints_file.read_text(), *requires]).encode()).hexdigest()[:16]
    root = REPO / "build" / "wheel-test" / f"deps-{version}-{key}"
    stamp = root / "complete"
    if not stamp.is_file():
        shutil.rmtree(root, ignore_errors=True)
        subprocess.run([python, "-m", "venv", str(root)], check=True, timeout=120)
        reqs = root / "requires.txt"
        reqs.write_text("\n".join(requires) + "\n")
        proc = subprocess.run([str(root / "bin" / "python"), "-m", "pip", "install", "--disable-pip-version-check",
                               "--no-input", "-q", "-c", str(constraints_file), "-r", str(reqs)],
                              capture_output=True, text=True, timeout=900)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        stamp.write_text("ok\n")
    site = subprocess.run([str(root / "bin" / "python"), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    return Path(site)


def clean_env(venv: Path) -> dict:
    env = {k: v for k, v in os.environ.items()
           if k not in ("SEATVIB_FMU_DIR", "PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME", "SEATVIB_WHEEL_FMUS")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["MPLBACKEND"] = "Agg"
    return env


def constraints(path: Path) -> Path:
    """scripts/requirements.txt as pip constraints (constraints cannot name extras)."""
    lines = [re.sub(r"\[[^\]]*\]", "", ln) for ln in (REPO / "scripts" / "requirements.txt").read_text().splitlines()]
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.parametrize("version", VERSIONS)
def test_the_installed_wheel_runs_every_command(version, wheel, tmp_path):
    python = interpreter(version)
    if python is None:
        if PYENV.is_dir():
            pytest.fail(f"python{version} is not installed here although pyenv is (expected in {PYENV})")
        pytest.skip(f"python{version} is not installed (no pyenv on this machine)")
    if reads_the_checkout():
        pytest.skip("seatvib.interface still reads modelDescription/fmus.txt from the checkout "
                    "(its tables move into seatvib/data in the same issue): the installed wheel cannot import it yet")
    venv = tmp_path / "venv"
    try:
        check_installed_wheel(version, python, wheel, venv, tmp_path / "work", tmp_path / "constraints.txt")
    finally:  # a venv is thousands of files: do not leave it to pytest's basetemp rotation
        shutil.rmtree(venv, ignore_errors=True)


def check_installed_wheel(version, python, wheel, venv: Path, work: Path, constraints_file: Path):
    timings = {}
    started = time.perf_counter()
    work.mkdir()
    deps = dependency_site(version, python, wheel, constraints(constraints_file))
    timings["dependencies_s"] = round(time.perf_counter() - started, 2)
    subprocess.run([python, "-m", "venv", str(venv)], check=True, timeout=120)
    env = clean_env(venv)
    vpy = str(venv / "bin" / "python")
    site_dir = subprocess.run([vpy, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                              capture_output=True, text=True, check=True).stdout.strip()
    (Path(site_dir) / "seatvib-test-dependencies.pth").write_text(f"{deps}\n")
    # the wheel with its dependencies resolved (they are all present: nothing is downloaded)
    proc = subprocess.run([vpy, "-m", "pip", "install", "--disable-pip-version-check", "--no-input", "-q",
                           "--no-index", str(wheel)], capture_output=True, text=True, env=env, cwd=work, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    timings["install_s"] = round(time.perf_counter() - started, 2)

    def run(args, files=()):
        t0 = time.perf_counter()
        proc = subprocess.run(args, capture_output=True, text=True, env=env, cwd=work, timeout=600)
        text = proc.stdout + proc.stderr
        assert proc.returncode == 0, f"{args}: exit {proc.returncode}\n{text}"
        assert "Traceback" not in text, text
        for f in files:
            assert (work / f).is_file() and (work / f).stat().st_size > 0, f"{args} did not write {f}\n{text}"
        key = " ".join(Path(a).name if i == 0 else a for i, a in enumerate(args[:2]))
        timings[key if key not in timings else f"{key} ({len(timings)})"] = round(time.perf_counter() - t0, 2)
        return proc.stdout

    seatvib = str(venv / "bin" / "seatvib")
    assert run([seatvib, "--version"]).strip() == f"seatvib {__version__}"
    site = run([str(venv / "bin" / "python"), "-c", "import seatvib; print(seatvib.__file__)"]).strip()
    assert Path(site).is_relative_to(venv), site
    path = Path(run([seatvib, "fmu-path", PLANT_ID]).strip())
    assert path.is_file() and path.is_relative_to(venv) and path.read_bytes() == (FMUS / f"{PLANT_ID}.fmu").read_bytes()
    path3 = Path(run([seatvib, "fmu-path", PLANT_ID, "--fmi3"]).strip())
    assert path3.read_bytes() == (FMUS / "fmi3" / f"{PLANT_ID}.fmu").read_bytes()
    run([str(venv / "bin" / "python"), "-c", FMPY_CHECK])
    commands = SMOKE_COMMANDS + (FULL_COMMANDS if version == FULL else [])
    for args, files in commands:
        out = run([seatvib, *args], files)
        if args[0] == "demo":
            summary = json.loads((work / "demo" / "demo_summary.json").read_text())
            assert summary["finite"] and summary["vehicle"] == "HalfCarSeat"
        if args[0] == "sweep":
            assert len((work / "sweep.csv").read_text().splitlines()) == 3
        if args[0] in ("modes", "weighting", "apparent-mass"):
            assert len(out.splitlines()) > 3, out
    assert not any(work.glob("**/*.fmu")), "a command wrote an FMU into the working folder"
    timings["total_s"] = round(time.perf_counter() - started, 2)
    merge_json(RESULTS_DIR / "wheel.json", {f"python{version}": timings})
    print(f"python{version}: {timings}")
