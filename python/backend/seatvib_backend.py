"""The in-tree build backend of the seatvib wheel (PEP 517, ``[build-system] backend-path``):
setuptools' backend, with the FMUs put into the wheel.

``pip install .`` or ``pip wheel .`` in a source checkout builds a wheel that carries the
package, its data (presets, reference.json, the FMU and port tables) and the FMUs that
``bash scripts/build_fmus.sh`` wrote into build/fmus: every ``<ID>.fmu`` (FMI 2.0), its
``<ID>_OspModelDescription.xml`` and ``fmi3/<ID>.fmu`` (FMI 3.0), under ``seatvib/data/fmus/``.
Without them it refuses, naming what to run (``bash scripts/build_fmus.sh``, or
``bash scripts/release.sh``, which builds everything and writes the wheel into dist/).
``$SEATVIB_WHEEL_FMUS`` names another folder laid out like build/fmus.

The wheel is built from a temporary copy of pyproject.toml and python/src (the checkout gets no
build/ or .egg-info litter and never holds staged FMUs), then tagged for the platforms the FMU
binaries cover: ``py3-none-any`` when every archive carries Linux, Windows and macOS binaries,
else the covered platforms' tags (Linux only: ``py3-none-manylinux2014_x86_64``, the binaries'
glibc 2.17 baseline). The wheel's zip entries are sorted and stamped with $SOURCE_DATE_EPOCH
(default 1980-01-01), so the same inputs give the same bytes.

``pip install -e .`` (scripts/setup.sh) is setuptools' editable install: no FMUs are copied,
the package finds the checkout's build/fmus itself (seatvib.resources).
"""

from __future__ import annotations

import base64
import hashlib
import os
import shutil
import sys
import tempfile
import time
import zipfile
from pathlib import Path

from setuptools import build_meta as _setuptools

ROOT = Path(__file__).resolve().parents[2]
FMU_ENV = "SEATVIB_WHEEL_FMUS"

# FMU binaries/ folder -> (operating system, wheel platform tag of that binary)
FMI2_PLATFORMS = {"linux64": ("linux", "manylinux2014_x86_64"), "win64": ("windows", "win_amd64"),
                  "darwin64": ("darwin", "macosx_10_12_x86_64")}
FMI3_PLATFORMS = {"x86_64-linux": ("linux", "manylinux2014_x86_64"), "x86_64-windows": ("windows", "win_amd64"),
                  "x86_64-darwin": ("darwin", "macosx_10_12_x86_64"), "aarch64-darwin": ("darwin", "macosx_11_0_arm64")}
EVERY_OS = {"linux", "windows", "darwin"}

# the hooks setuptools implements unchanged
get_requires_for_build_wheel = _setuptools.get_requires_for_build_wheel
get_requires_for_build_sdist = _setuptools.get_requires_for_build_sdist
get_requires_for_build_editable = _setuptools.get_requires_for_build_editable
prepare_metadata_for_build_editable = _setuptools.prepare_metadata_for_build_editable
build_editable = _setuptools.build_editable
prepare_metadata_for_build_wheel = _setuptools.prepare_metadata_for_build_wheel


class BuildError(Exception):
    """What keeps the wheel from being built, in one line."""


def _refuse(message: str):
    print(f"seatvib wheel: {message}", file=sys.stderr)
    raise SystemExit(1)


def fmu_source() -> Path:
    env = os.environ.get(FMU_ENV)
    return Path(env) if env else ROOT / "build" / "fmus"


def shipped_ids() -> list[str] | None:
    """The model identifiers of the package's FMU list (seatvib.interface.FMU_IDS), or None
    when the module cannot be loaded on its own."""
    import importlib.util

    path = ROOT / "python" / "src" / "seatvib" / "interface.py"
    try:
        spec = importlib.util.spec_from_file_location("_seatvib_interface", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return list(mod.FMU_IDS)
    except Exception:  # noqa: BLE001 - fall back to the FMUs that are there
        return None


def fmu_files(src: Path) -> list[tuple[Path, str]]:
    """(file, path under seatvib/data/fmus/) of every FMU file the wheel carries; raises
    BuildError naming the first one missing."""
    hint = ("run `bash scripts/build_fmus.sh` first (or `bash scripts/release.sh`, which builds "
            "the FMUs and writes the wheel into dist/)")
    ids = shipped_ids() or sorted(p.stem for p in src.glob("*.fmu"))
    if not ids:
        raise BuildError(f"no FMUs in {src} to put into the wheel: {hint}")
    out = []
    for fid in ids:
        for rel in (f"{fid}.fmu", f"{fid}_OspModelDescription.xml", f"fmi3/{fid}.fmu"):
            if not (src / rel).is_file():
                raise BuildError(f"{src / rel} is missing: {hint}")
            out.append((src / rel, rel))
    return out


def platform_tag(archives: list[Path]) -> str:
    """The wheel platform tag the FMU binaries allow: "any" when every archive has Linux,
    Windows and macOS binaries, else the tags of the platforms every archive covers."""
    common: dict[str, str] | None = None
    for fmu in archives:
        table = FMI3_PLATFORMS if fmu.parent.name == "fmi3" else FMI2_PLATFORMS
        with zipfile.ZipFile(fmu) as z:
            folders = {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") >= 2}
        have = {table[f][1]: table[f][0] for f in folders if f in table}
        common = have if common is None else {t: o for t, o in common.items() if t in have}
    if not common:
        raise BuildError("the FMU archives share no binary platform: cannot tag the wheel")
    if EVERY_OS <= set(common.values()):
        return "any"
    return ".".join(sorted(common))


def _record_hash(data: bytes) -> str:
    return "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()


def retag(wheel: Path, plat: str) -> Path:
    """Rewrites `wheel` (py3-none-any from setuptools) as py3-none-`plat`: the WHEEL file's Tag,
    RECORD, the file name; entries sorted and stamped with $SOURCE_DATE_EPOCH."""
    name, version = wheel.name.split("-")[:2]
    target = wheel.with_name(f"{name}-{version}-py3-none-{plat}.whl")
    epoch = int(os.environ.get("SOURCE_DATE_EPOCH", "315532800"))
    stamp = time.gmtime(max(epoch, 315532800))[:6]
    with zipfile.ZipFile(wheel) as z:
        entries = {i.filename: (z.read(i), i.external_attr) for i in z.infolist() if not i.is_dir()}
    dist_info = next(n.split("/")[0] for n in entries if n.endswith(".dist-info/WHEEL"))
    wheel_meta, attr = entries[f"{dist_info}/WHEEL"]
    lines = [ln for ln in wheel_meta.decode().splitlines() if not ln.startswith("Tag:")]
    lines.append(f"Tag: py3-none-{plat}")
    entries[f"{dist_info}/WHEEL"] = (("\n".join(lines) + "\n").encode(), attr)
    record_name = f"{dist_info}/RECORD"
    names = sorted(n for n in entries if n != record_name)
    record = "".join(f"{n},{_record_hash(entries[n][0])},{len(entries[n][0])}\n" for n in names)
    record += f"{record_name},,\n"
    entries[record_name] = (record.encode(), entries.get(record_name, (b"", 0o644 << 16))[1])
    tmp = target.with_name(target.name + ".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for n in names + [record_name]:
            data, attr = entries[n]
            info = zipfile.ZipInfo(n, date_time=stamp)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = attr or (0o644 << 16)
            z.writestr(info, data)
    wheel.unlink()
    tmp.replace(target)
    return target


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    src = fmu_source()
    try:
        files = fmu_files(src)
        plat = platform_tag([f for f, rel in files if rel.endswith(".fmu")])
    except BuildError as e:
        _refuse(str(e))
    wheel_directory = Path(wheel_directory).resolve()
    here = Path.cwd()
    with tempfile.TemporaryDirectory(prefix="seatvib-wheel-") as tmp:
        tree = Path(tmp)
        shutil.copy2(ROOT / "pyproject.toml", tree / "pyproject.toml")
        for extra in ("README.md",):
            if (ROOT / extra).is_file():
                shutil.copy2(ROOT / extra, tree / extra)
        shutil.copytree(ROOT / "python" / "src", tree / "python" / "src", symlinks=False,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "fmus"))
        staged = tree / "python" / "src" / "seatvib" / "data" / "fmus"
        for f, rel in files:
            (staged / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, staged / rel)
        os.chdir(tree)
        try:
            built = _setuptools.build_wheel(str(tree / "dist"), config_settings, None)
        finally:
            os.chdir(here)
        wheel = retag(tree / "dist" / built, plat)
        wheel_directory.mkdir(parents=True, exist_ok=True)
        shutil.copy2(wheel, wheel_directory / wheel.name)
    return wheel.name


def build_sdist(sdist_directory, config_settings=None):
    _refuse("no source distribution: the wheel carries built FMUs; build it in a checkout with "
            "`bash scripts/release.sh` (or `pip wheel .` after `bash scripts/build_fmus.sh`)")
