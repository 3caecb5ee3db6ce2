"""The pytest fixtures of the Python tests (the helpers they are built on are in support.py,
which the test modules import), and the default per-test timeout."""

from __future__ import annotations

from pathlib import Path

import fmpy
import pytest

from support import (
    CONTROLLER_ID,
    PLANT_ID,
    RESULTS_DIR,
    Reference,
    fmu_path,
    instances,
    load_reference,
    merge_json,
    require_fmu,
)


@pytest.fixture(scope="session")
def reference() -> Reference:
    return load_reference()


@pytest.fixture(scope="session")
def plant_fmu() -> Path:
    return require_fmu(PLANT_ID)


@pytest.fixture(scope="session")
def controller_fmu() -> Path:
    """The controller's .fmu (fails when it is not built)."""
    return require_fmu(CONTROLLER_ID)


@pytest.fixture(scope="session")
def plant_md(plant_fmu):
    return fmpy.read_model_description(str(plant_fmu))


@pytest.fixture(scope="session")
def plant_dir(plant_fmu, tmp_path_factory) -> str:
    return fmpy.extract(str(plant_fmu), unzipdir=str(tmp_path_factory.mktemp("plant_fmu")))


@pytest.fixture(scope="session")
def controller_dir(tmp_path_factory):
    """(unzipdir, model description) of the controller FMU, or None if it is not built yet."""
    path = fmu_path(CONTROLLER_ID)
    if not path.is_file():
        return None
    md = fmpy.read_model_description(str(path))
    return fmpy.extract(str(path), unzipdir=str(tmp_path_factory.mktemp("ctrl_fmu"))), md


@pytest.fixture
def make_plant(plant_dir):
    """Factory of plant instances; all are freed at teardown."""
    with instances(plant_dir, "plant") as factory:
        yield factory


@pytest.fixture(scope="session")
def error_report():
    report: dict = {}
    yield report
    if report:
        out = RESULTS_DIR / "plant_errors.json"
        merge_json(out, report)
        print(f"\nmeasured errors written to {out}")


# ---- a hang fails: default per-test timeout (pytest-timeout) ---------------------------------

DEFAULT_TIMEOUT_S = 300


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.get_closest_marker("timeout") is None:
            item.add_marker(pytest.mark.timeout(DEFAULT_TIMEOUT_S))
