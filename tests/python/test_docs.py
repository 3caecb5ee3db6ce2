"""The FMUs' documentation: each .fmu carries documentation/index.html (seatvib-fmu package,
modelDescription/src/doc.rs) with the variable table and a reference-run plot,
documentation/reference_run.png (added by scripts/doc_plots.py, run by scripts/build_fmus.sh),
and the rewritten archive still validates clean with fmpy.
"""

from __future__ import annotations

import html
import importlib.util
import io
import shutil
import struct
import zipfile

import pytest

import fmpy
import fmpy.validation

from support import CONTROLLER_ID, PLANT_ID, REPO, require_fmu
from seatvib.interface import VEHICLES

MODELS = [PLANT_ID, CONTROLLER_ID, *VEHICLES.values()]
INDEX = "documentation/index.html"
PNG = "documentation/reference_run.png"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _doc_plots():
    spec = importlib.util.spec_from_file_location("doc_plots", REPO / "scripts" / "doc_plots.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def png_size(data: bytes) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    assert data[:8] == PNG_SIGNATURE, "not a PNG (signature)"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13, "PNG without a leading IHDR chunk"
    return struct.unpack(">II", data[16:24])


@pytest.mark.parametrize("model_id", MODELS)
def test_documentation_page_and_plot(model_id):
    path = require_fmu(model_id)
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        assert len(names) == len(set(names)), f"duplicate archive members: {names}"
        assert INDEX in names and PNG in names, (
            f"{path.name}: {names}; the plot is added by scripts/doc_plots.py (scripts/build_fmus.sh "
            "with the venv)")
        assert all(i.compress_type == zipfile.ZIP_DEFLATED for i in z.infolist())
        assert z.testzip() is None
        page = z.read(INDEX).decode("utf-8")
        png = z.read(PNG)

    assert '<h2>Reference run</h2>' in page
    assert '<img src="reference_run.png"' in page

    w, h = png_size(png)
    assert 600 <= w <= 1600 and 300 <= h <= 1000, (w, h)
    assert 5_000 < len(png) < 300_000, len(png)
    try:
        from PIL import Image
    except ImportError:  # pragma: no cover - Pillow comes with matplotlib
        pass
    else:
        with Image.open(io.BytesIO(png)) as im:
            im.verify()

    md = fmpy.read_model_description(str(path))
    assert md.coSimulation.modelIdentifier == model_id
    for v in md.modelVariables:
        assert f"<code>{html.escape(v.name)}</code>" in page, f"{v.name} missing from {INDEX}"

    problems = fmpy.validation.validate_fmu(str(path))
    assert problems == [], f"fmpy.validation.validate_fmu({path.name}): {problems}"


def test_adding_the_plot_keeps_the_other_members(tmp_path):
    """doc_plots.add_member: the other members keep their content, date, mode and compression;
    adding again replaces the plot (one member, no duplicate)."""
    src = require_fmu(VEHICLES["quarter"])
    fmu = tmp_path / src.name
    shutil.copy(src, fmu)
    doc_plots = _doc_plots()

    def members(p):
        with zipfile.ZipFile(p) as z:
            return {i.filename: (z.read(i), i.date_time, i.external_attr, i.compress_type)
                    for i in z.infolist()}

    before = members(fmu)
    fake = PNG_SIGNATURE + b"first"
    for png in (fake, PNG_SIGNATURE + b"second"):
        doc_plots.add_member(fmu, png)
        after = members(fmu)
        assert after[PNG][0] == png
        assert after[PNG][3] == zipfile.ZIP_DEFLATED
        assert {k: v for k, v in after.items() if k != PNG} == {k: v for k, v in before.items() if k != PNG}
    assert not list(tmp_path.glob(".*.tmp")), "temporary archive left behind"
