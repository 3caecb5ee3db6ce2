"""The in-tree build backend (python/backend/seatvib_backend.py): the wheel's platform tag from the
FMU archives' binaries/ folders, and the refusal to build without FMUs (no FMU build needed)."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import zipfile

import pytest

from support import REPO

spec = importlib.util.spec_from_file_location("seatvib_backend", REPO / "python" / "backend" / "seatvib_backend.py")
backend = importlib.util.module_from_spec(spec)
spec.loader.exec_module(backend)


def archive(path, *binaries):
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("modelDescription.xml", "<fmiModelDescription/>")
        for b in binaries:
            z.writestr(f"binaries/{b}", b"\0")
    return path


@pytest.mark.parametrize("fmi2, fmi3, tag", [
    (["linux64/A.so"], ["x86_64-linux/A.so"], "manylinux2014_x86_64"),
    (["linux64/A.so", "win64/A.dll"], ["x86_64-linux/A.so", "x86_64-windows/A.dll"],
     "manylinux2014_x86_64.win_amd64"),
    (["linux64/A.so", "win64/A.dll", "darwin64/A.dylib"],
     ["x86_64-linux/A.so", "x86_64-windows/A.dll", "x86_64-darwin/A.dylib"], "any"),
    # one archive without Windows: only what every archive covers
    (["linux64/A.so", "win64/A.dll", "darwin64/A.dylib"], ["x86_64-linux/A.so", "x86_64-darwin/A.dylib"],
     "macosx_10_12_x86_64.manylinux2014_x86_64"),
])
def test_the_platform_tag_follows_the_binaries_of_every_archive(tmp_path, fmi2, fmi3, tag):
    a2 = archive(tmp_path / "A.fmu", *fmi2)
    a3 = archive(tmp_path / "fmi3" / "A.fmu", *fmi3)
    assert backend.platform_tag([a2, a3]) == tag


def test_archives_without_a_common_platform_are_refused(tmp_path):
    a2 = archive(tmp_path / "A.fmu", "win64/A.dll")
    a3 = archive(tmp_path / "fmi3" / "A.fmu", "x86_64-linux/A.so")
    with pytest.raises(backend.BuildError, match="share no binary platform"):
        backend.platform_tag([a2, a3])


def test_pip_wheel_without_fmus_refuses_with_what_to_run(tmp_path):
    (tmp_path / "empty").mkdir()
    env = {**os.environ, "SEATVIB_WHEEL_FMUS": str(tmp_path / "empty")}
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--disable-pip-version-check", "--no-input",
                           "--no-deps", "--no-build-isolation", "-w", str(tmp_path / "out"), str(REPO)],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode != 0
    assert "seatvib wheel: " in proc.stdout + proc.stderr
    assert "bash scripts/build_fmus.sh" in proc.stdout + proc.stderr
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
