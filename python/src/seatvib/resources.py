"""Where the package's data lives: the FMU archives, the occupant presets and the reference data.

Everything the package reads at run time is inside it, under ``seatvib/data/``:

* ``data/presets/*.ssv``: the occupant parameter sets (SSP 1.0), `preset` / `presets`;
* ``data/reference.json``: the default parameter set and the matrices computed from it
  independently of this project's code (provenance: tests/data/README.md), `reference_json`;
* ``data/fmus/<ID>.fmu`` (FMI 2.0), ``data/fmus/<ID>_OspModelDescription.xml`` (OSP-IS) and
  ``data/fmus/fmi3/<ID>.fmu`` (FMI 3.0): in an installed wheel only (the wheel build copies
  build/fmus there; a source checkout never holds them, see `fmu_dir`).

The FMU folder (`fmu_dir`) is, in this order: an explicit path, ``$SEATVIB_FMU_DIR``, the
wheel's ``data/fmus``, and in a source checkout (an editable install, ``pip install -e .``) the
checkout's ``build/fmus`` that ``bash scripts/build_fmus.sh`` writes: the one development
fallback, used only when this file sits in ``<checkout>/python/src/seatvib/``.
"""

from __future__ import annotations

import os
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
PACKAGED_FMUS = DATA / "fmus"
PRESETS = DATA / "presets"
REFERENCE_JSON = DATA / "reference.json"
ENV_FMU_DIR = "SEATVIB_FMU_DIR"


class MissingFmuError(FileNotFoundError):
    """An FMU archive that is not where the package looks for it (the message says what to run)."""


def checkout_root() -> Path | None:
    """The source checkout this package is in (``<root>/python/src/seatvib``), else None."""
    root = Path(__file__).resolve().parents[3]
    if (root / "Cargo.toml").is_file() and (root / "python" / "src" / "seatvib").is_dir():
        return root
    return None


def _has_fmus(folder: Path) -> bool:
    return folder.is_dir() and any(folder.glob("*.fmu"))


def default_fmu_dir() -> Path:
    """The FMU folder when none is given: ``$SEATVIB_FMU_DIR``, the wheel's ``data/fmus``, a
    source checkout's ``build/fmus`` (see the module docstring)."""
    env = os.environ.get(ENV_FMU_DIR)
    if env:
        return Path(env)
    if _has_fmus(PACKAGED_FMUS):
        return PACKAGED_FMUS
    root = checkout_root()
    if root is not None:
        return root / "build" / "fmus"
    return PACKAGED_FMUS


def fmu_dir(path=None) -> Path:
    """The folder of the FMI 2.0 archives: `path`, else `default_fmu_dir()`."""
    return Path(path) if path is not None else default_fmu_dir()


def build_hint(folder: Path | None = None) -> str:
    """What to run when an FMU is missing from `folder` (default: the default FMU folder)."""
    folder = fmu_dir(folder)
    if os.environ.get(ENV_FMU_DIR) and folder == Path(os.environ[ENV_FMU_DIR]):
        return f"${ENV_FMU_DIR} = {folder}: point it at a folder of built FMUs, or unset it"
    root = checkout_root()
    if root is not None and folder.resolve() == (root / "build" / "fmus").resolve():
        return "build and package the FMUs first: bash scripts/build_fmus.sh"
    if folder.resolve() == PACKAGED_FMUS.resolve():
        return "this seatvib install carries no FMUs: install the wheel that scripts/release.sh writes"
    return "pass --fmu-dir with a folder of built FMUs (bash scripts/build_fmus.sh writes build/fmus)"


def fmu_path(model_id: str, fmi3: bool = False, fmus=None) -> Path:
    """The .fmu archive of `model_id` (e.g. "SeatedBody5DOF"): FMI 2.0, or FMI 3.0 with
    `fmi3` (the ``fmi3/`` subfolder), in `fmus` (default `default_fmu_dir()`). Raises
    MissingFmuError (one line naming the file and what to run) if it is not there. The path can
    be handed to fmpy: ``fmpy.simulate_fmu(seatvib.fmu_path("SeatedBody5DOF"))``."""
    name = str(model_id)
    if name.endswith(".fmu"):
        name = name[:-4]
    folder = fmu_dir(fmus)
    path = (folder / "fmi3" if fmi3 else folder) / f"{name}.fmu"
    if not path.is_file():
        from .interface import FMU_IDS

        if name not in FMU_IDS:
            # a name we do not ship: the folder may be fine, the name is what is wrong
            raise MissingFmuError(
                f"{path} not found: no FMU named {name!r} there "
                f"(the shipped FMUs are {', '.join(FMU_IDS)})")
        raise MissingFmuError(f"{path} not found: {build_hint(folder)}")
    return path


def presets() -> dict[str, Path]:
    """{preset name: .ssv path} of the packaged occupant presets."""
    return {p.stem: p for p in sorted(PRESETS.glob("*.ssv"))}


def preset(name_or_path) -> Path:
    """An .ssv path: `name_or_path` itself if that file exists, else the packaged preset of that
    name (``iso5982-mean`` or ``iso5982-mean.ssv``). Unknown: the path unchanged (the reader then
    reports it missing)."""
    path = Path(name_or_path)
    if path.exists():
        return path
    stem = path.name[:-4] if path.name.endswith(".ssv") else path.name
    if path.parent == Path(".") or path.parent.name == "presets":
        return presets().get(stem, path)
    return path


def reference_json() -> Path:
    """The packaged reference data (tests/data/README.md has its provenance)."""
    return REFERENCE_JSON
