"""The documentation. The FMUs': each .fmu carries documentation/index.html (the FMU crate's package entry,
modelDescription/src/doc.rs) with the variable table and a reference-run plot,
documentation/reference_run.png (added by scripts/doc_plots.py, run by scripts/build_fmus.sh),
and the rewritten archive still validates clean with fmpy. The repository's: README.md and
docs/*.md link only to tracked files and existing anchors, and name no Markdown file the
repository does not track (the end of this file).
"""

from __future__ import annotations

import html
import importlib.util
import io
import re
import shutil
import struct
import subprocess
import zipfile
from pathlib import PurePosixPath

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


# ---- the repository's own documentation: README.md and docs/*.md -------------------------------
#
# Every relative link points to a tracked file (and, with #anchor, to a heading of it that
# exists, by GitHub's anchor rule); no page names a Markdown file the repository does not track
# (the specification the docs replace stays outside); the README stays one short page.

README_MAX_LINES = 200
FENCE = re.compile(r"^\s*(```|~~~)")
INLINE_CODE = re.compile(r"(`+)(.+?)\1")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
HTML_ANCHOR = re.compile(r"""<a\s+(?:name|id)=["']([^"']+)["']""")
MD_NAME = re.compile(r"(?<![\w./-])((?:[\w.-]+/)*[\w.-]+\.md)\b")
# names of generated (git-ignored) outputs, and placeholders of the command lines
OUTPUT_PREFIXES = ("build/", "dist/", "OUT/", "out/")


def _tracked() -> set[str]:
    out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True).stdout
    return set(out.splitlines())


def _doc_pages(tracked: set[str]) -> list[str]:
    return sorted(p for p in tracked if p == "README.md" or (p.startswith("docs/") and p.endswith(".md")))


def _prose_lines(text: str):
    """(line number, line) outside fenced code blocks."""
    fenced = False
    for n, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield n, line


def github_anchor(heading: str) -> str:
    """The anchor GitHub gives a Markdown heading (before the -1, -2 suffixes of repeats)."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link keeps its text
    text = text.replace("`", "").strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)  # punctuation goes, letters, digits, _ and - stay
    return text.replace(" ", "-")


def anchors(text: str) -> set[str]:
    """Every anchor of a Markdown page: headings (repeats numbered as GitHub does), HTML anchors."""
    seen: dict[str, int] = {}
    out: set[str] = set()
    for _, line in _prose_lines(text):
        m = HEADING.match(line)
        if m:
            a = github_anchor(m.group(2))
            k = seen.get(a, 0)
            seen[a] = k + 1
            out.add(a if k == 0 else f"{a}-{k}")
        out.update(HTML_ANCHOR.findall(line))
    return out


def links(text: str):
    """(line number, target) of every Markdown link and image outside code."""
    for n, line in _prose_lines(text):
        for target in LINK.findall(INLINE_CODE.sub("", line)):
            yield n, target


def broken_links(page: str, text: str, tracked: set[str], read) -> list[str]:
    """The relative links of `page` (a repository path) that do not resolve."""
    problems = []
    tracked_dirs = {str(d) for p in tracked for d in PurePosixPath(p).parents}
    for n, target in links(text):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # https:, mailto:
            continue
        path, _, anchor = target.partition("#")
        if path:
            parts: list[str] = []
            for part in (PurePosixPath(page).parent / path).parts:
                if part == "..":
                    if not parts:
                        problems.append(f"{page}:{n}: {target} leaves the repository")
                        break
                    parts.pop()
                elif part != ".":
                    parts.append(part)
            else:
                resolved = "/".join(parts)
                if resolved not in tracked and resolved.rstrip("/") not in tracked_dirs:
                    problems.append(f"{page}:{n}: {target} -> {resolved} is not a tracked file")
                    continue
        else:
            resolved = page
        if anchor:
            if not resolved.endswith(".md"):
                problems.append(f"{page}:{n}: {target}: an anchor into a file that is not Markdown")
            elif anchor not in anchors(read(resolved)):
                problems.append(f"{page}:{n}: {target}: no heading with anchor #{anchor} in {resolved}")
    return problems


def untracked_md_names(page: str, text: str, tracked: set[str]) -> list[str]:
    """Names of Markdown files in `page` that the repository does not track (e.g. a specification
    kept outside it). A name counts as tracked if it resolves from the page or from the root, or is
    the file name of a tracked file; generated outputs (build/, dist/) are allowed."""
    names = {PurePosixPath(p).name for p in tracked}
    problems = []
    for n, line in enumerate(text.splitlines(), 1):
        for name in MD_NAME.findall(line):
            if name.startswith(OUTPUT_PREFIXES):
                continue
            here = str(PurePosixPath(page).parent / name)
            if name in tracked or here in tracked or ("/" not in name and name in names):
                continue
            if name.startswith("../") and _normalised(here) in tracked:
                continue
            problems.append(f"{page}:{n}: names {name}, which is not in the repository")
    return problems


def _normalised(path: str) -> str:
    parts: list[str] = []
    for part in PurePosixPath(path).parts:
        if part == "..":
            if parts:
                parts.pop()
        elif part != ".":
            parts.append(part)
    return "/".join(parts)


def test_the_link_checker_finds_what_it_should():
    assert github_anchor("FMI 3.0") == "fmi-30"
    assert github_anchor("Model Exchange or Co-Simulation?") == "model-exchange-or-co-simulation"
    assert github_anchor("Comfort by ISO 2631-1 (`.venv/bin/seatvib comfort`)") == \
        "comfort-by-iso-2631-1-venvbinseatvib-comfort"
    assert github_anchor("3. Linearised model (the source paper's form)") == \
        "3-linearised-model-the-source-papers-form"
    page = "# T\n## A b\n## A b\n```sh\n# not a heading [x](nowhere.md)\n```\n`[y](nowhere.md)`\n"
    assert anchors(page) == {"t", "a-b", "a-b-1"}
    assert list(links(page)) == []
    tracked = {"README.md", "docs/a.md", "docs/p.png", "src/x.rs"}
    pages = {"docs/a.md": "# Here\n", "README.md": "# R\n"}
    good = ("[a](a.md) [h](a.md#here) ![p](p.png) [s](../src/x.rs) [d](../src) [r](../README.md#r) "
            "[self](#here) [w](https://example.org/x.md)\n# Here\n")
    assert broken_links("docs/a.md", good, tracked, pages.__getitem__) == []
    bad = "[m](missing.md) [x](a.md#nope) [o](../../out.md) [n](p.png#z)\n"
    found = broken_links("docs/a.md", bad, tracked, pages.__getitem__)
    assert len(found) == 4, found
    assert untracked_md_names("docs/a.md", "see a.md, ../README.md, build/x.md\n", tracked) == []
    assert len(untracked_md_names("docs/a.md", "see OUTSIDE.md section 3\n", tracked)) == 1


def test_readme_and_docs_links_resolve():
    tracked = _tracked()
    pages = _doc_pages(tracked)
    assert "README.md" in pages and len(pages) > 5, pages

    def read(path: str) -> str:
        return (REPO / path).read_text(encoding="utf-8")

    problems = []
    for page in pages:
        problems += broken_links(page, read(page), tracked, read)
    assert problems == [], "\n".join(problems)


def test_readme_and_docs_name_no_untracked_markdown_file():
    tracked = _tracked()
    problems = []
    for page in _doc_pages(tracked):
        problems += untracked_md_names(page, (REPO / page).read_text(encoding="utf-8"), tracked)
    assert problems == [], "\n".join(problems)


def test_readme_is_one_short_page_that_points_into_docs():
    text = (REPO / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= README_MAX_LINES, len(text.splitlines())
    first_screen = "\n".join(text.splitlines()[:40])
    for command in ("bash scripts/demo.sh", "bash scripts/test.sh"):
        assert command in first_screen, f"{command} not on the README's first screen"
    targets = {t.partition("#")[0] for _, t in links(text)}
    for page in _doc_pages(_tracked()):
        if page != "README.md":
            assert page in targets, f"README.md does not point to {page}"
