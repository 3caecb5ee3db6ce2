"""The multi-platform archives of `scripts/build_fmus.sh --cross` (issue 21, docs/platforms.md):
every FMI 2.0 archive carries linux64, win64 and darwin64 binaries, every FMI 3.0 archive
x86_64-linux, x86_64-windows, x86_64-darwin and aarch64-darwin, fmpy sees those platforms and
its validation finds no problem. Skipped when build/fmus was built without --cross.
(The binaries themselves are checked by tests/elf-check and run by tests/cross/run.sh.)
"""

import zipfile

import pytest
from fmpy import supported_platforms
from fmpy.validation import validate_fmu

from support import FMU_DIR

IDS = ["SeatedBody5DOF", "PolePlacementController", "QuarterCarSeat", "HalfCarSeat"]
PLATFORMS = {
    2: {"linux64": "so", "win64": "dll", "darwin64": "dylib"},
    3: {"x86_64-linux": "so", "x86_64-windows": "dll", "x86_64-darwin": "dylib", "aarch64-darwin": "dylib"},
}


def archive(fmi, model_id):
    path = (FMU_DIR if fmi == 2 else FMU_DIR / "fmi3") / f"{model_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} missing: run scripts/build_fmus.sh --cross")
    with zipfile.ZipFile(path) as z:
        if not any(n.endswith(".dll") for n in z.namelist()):
            pytest.skip(f"{path.name} built without --cross (no Windows binary)")
    return path


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("model_id", IDS)
def test_every_platform_binary_is_in_the_archive(fmi, model_id):
    path = archive(fmi, model_id)
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
    for platform, ext in PLATFORMS[fmi].items():
        assert f"binaries/{platform}/{model_id}.{ext}" in names, (path, platform)
    binaries = {n.split("/")[1] for n in names if n.startswith("binaries/") and n.count("/") == 2}
    assert binaries == set(PLATFORMS[fmi]), binaries


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("model_id", IDS)
def test_fmpy_sees_the_platforms_and_validates(fmi, model_id):
    path = archive(fmi, model_id)
    # fmpy names the FMI 3.0 platform tuples by the FMI 2.0 names too
    platforms = set(supported_platforms(str(path)))
    assert {"linux64", "win64", "darwin64"} <= platforms, platforms
    assert validate_fmu(str(path)) == [], path
