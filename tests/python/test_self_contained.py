"""The repository is self-contained: no tracked file reads a path outside the checkout.

Users clone the repository alone, so a build step, test or script that reaches for a file beside
the checkout (the project specification folder, a sibling repository, a developer's home) passes
on a developer's machine and fails on theirs. This test reads every tracked source, script and
build file and resolves each path expression it can recognise against the file's own location:

* Python: ``Path(__file__)`` with ``.parent`` / ``.parents[N]``, names bound to the repository
  root followed by ``.parent``, and string literals with ``..`` components (relative to the file);
* Rust: ``concat!(env!("CARGO_MANIFEST_DIR"), "...")`` and string literals with ``..``
  components (relative to the crate), ``include_str!`` / ``include_bytes!`` (relative to the file);
* shell: ``$(dirname "${BASH_SOURCE[0]}")/...``, ``$ROOT/...`` (the repository root) and
  ``..`` words;
* TOML: ``path = "..."`` (relative to the manifest);
* everywhere: absolute paths into a workspace or home folder.

A path that resolves outside the repository is a failure naming the file, the line and the path.
The scanner is tested on snippets of each kind first, so the check itself can fail.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path, PurePosixPath

REPO = Path(__file__).resolve().parents[2]

SCANNED_SUFFIXES = {".py", ".rs", ".sh", ".toml", ".cfg", ".txt", ".yml", ".yaml"}
SCANNED_NAMES = {"run", "Makefile"}  # .ci/run
# Absolute locations that exist only on a developer's machine.
ABSOLUTE = re.compile(r"""(?<![\w.])(/work/|/root/|/home/\w+|~/)""")
DOTDOT_STRING = re.compile(r"""["']((?:[^"'\s]*/)?\.\.(?:/[^"'\s]*)?)["']""")
PY_FILE_PARENTS = re.compile(
    r"""Path\(__file__\)(?:\.resolve\(\))?((?:\.parent(?!s))*)(?:\.parents\[(\d+)\])?((?:\.parent(?!s))*)""")
PY_ROOT_NAME = re.compile(r"""^(\w+)\s*=\s*Path\(__file__\)""", re.M)
RS_MANIFEST = re.compile(r"""env!\(\s*"CARGO_MANIFEST_DIR"\s*\)\s*,\s*"([^"]*)\"""")
RS_INCLUDE = re.compile(r"""include_(?:str|bytes)!\(\s*"([^"]+)"\s*\)""")
SH_DIRNAME = re.compile(r"""\$\(dirname "\$\{BASH_SOURCE\[0\]\}"\)/([^"\s)]*)""")
SH_ROOT = re.compile(r"""\$\{?(?:ROOT|root|REPO|repo)\}?"?/([^"\s;)]*)""")
SH_DOTDOT_WORD = re.compile(r"""(?:^|[\s=])(\.\.(?:/[^"'\s;)]*)?)""")
TOML_PATH = re.compile(r"""\bpath\s*=\s*"([^"]+)\"""")


def _inside(path: PurePosixPath, root: PurePosixPath) -> bool:
    parts: list[str] = []
    for part in path.parts:
        if part == "..":
            if not parts:
                return False
            parts.pop()
        elif part not in ("", "."):
            parts.append(part)
    resolved = PurePosixPath("/", *parts)
    return resolved == root or root in resolved.parents


def _strip_comment(line: str, suffix: str) -> str:
    """The code of a line without a whole-line comment (prose may name outside paths)."""
    stripped = line.lstrip()
    if suffix == ".rs" and stripped.startswith("//"):
        return ""
    if suffix in (".py", ".sh", ".toml", ".cfg", ".txt", ".yml", ".yaml", "") and stripped.startswith("#"):
        return ""
    return line


def find_escapes(rel_path: str, text: str, root: PurePosixPath = PurePosixPath("/repo")) -> list[str]:
    """Every path in `text` (the file `rel_path` of a repository at `root`) that leaves `root`."""
    file = root / rel_path
    here = file.parent
    suffix = file.suffix
    crate = here
    problems: list[str] = []

    def check(line_no: int, base: PurePosixPath, rel: str, what: str) -> None:
        target = PurePosixPath(rel) if rel.startswith("/") else base / rel
        if not _inside(target, root):
            problems.append(f"{rel_path}:{line_no}: {what} {rel!r} resolves outside the repository")

    root_names: set[str] = set()
    if suffix == ".py":
        for m in PY_ROOT_NAME.finditer(text):
            # NAME = Path(__file__)...: is NAME the repository root?
            line = text[m.start():text.find("\n", m.start())]
            pm = PY_FILE_PARENTS.search(line)
            if pm and _py_base(file, pm) == root:
                root_names.add(m.group(1))
    manifest_lines: set[int] = set()
    if suffix == ".rs":
        crate = _crate_dir(rel_path, root)
        # concat!(env!("CARGO_MANIFEST_DIR"), "...") may span lines: match on the whole text
        for m in RS_MANIFEST.finditer(text):
            no = text.count("\n", 0, m.start(1)) + 1
            manifest_lines.add(no)
            check(no, crate, m.group(1).lstrip("/"), "CARGO_MANIFEST_DIR path")

    in_docstring = False
    for no, raw in enumerate(text.splitlines(), start=1):
        line = _strip_comment(raw, suffix if suffix else "")
        if suffix == ".py":
            # docstrings are prose: skip lines inside triple-quoted blocks that start a line
            quotes = line.count('"""') + line.count("'''")
            if in_docstring or (quotes and line.lstrip().startswith(('"""', "'''"))):
                if quotes % 2 == 1:
                    in_docstring = not in_docstring
                continue
        if not line.strip():
            continue
        for m in ABSOLUTE.finditer(line):
            problems.append(f"{rel_path}:{no}: absolute machine path {m.group(1)!r}")
        if suffix == ".py":
            for m in PY_FILE_PARENTS.finditer(line):
                if not m.group(1) and not m.group(2) and not m.group(3):
                    continue
                base = _py_base(file, m)
                if not _inside(base, root):
                    problems.append(f"{rel_path}:{no}: Path(__file__) parents reach {str(base)!r}, outside the repository")
            for name in root_names:
                if re.search(rf"\b{name}\.parent\b", line):
                    problems.append(f"{rel_path}:{no}: {name}.parent is the folder outside the repository")
            for m in DOTDOT_STRING.finditer(line):
                check(no, here, m.group(1), "path")
        elif suffix == ".rs":
            for m in RS_INCLUDE.finditer(line):
                check(no, here, m.group(1), "included file")
            if no not in manifest_lines:
                for m in DOTDOT_STRING.finditer(line):
                    check(no, crate, m.group(1), "path")
        elif suffix == ".sh" or suffix == "":
            for m in SH_DIRNAME.finditer(line):
                check(no, here, m.group(1), "script-relative path")
            for m in SH_ROOT.finditer(line):
                check(no, root, m.group(1), "repository path")
            if not SH_DIRNAME.search(line):
                for m in SH_DOTDOT_WORD.finditer(line):
                    check(no, here, m.group(1), "relative path")
        elif suffix == ".toml":
            for m in TOML_PATH.finditer(line):
                check(no, here, m.group(1), "manifest path")
    return problems


def _py_base(file: PurePosixPath, m: re.Match) -> PurePosixPath:
    """The folder a `Path(__file__)` chain (a PY_FILE_PARENTS match) names."""
    base = file
    if m.group(2) is not None:
        n = int(m.group(2))
        base = file.parents[n] if n < len(file.parents) else PurePosixPath("/")
    for _ in range(m.group(1).count(".parent") + m.group(3).count(".parent")):
        base = base.parent
    return base


def _crate_dir(rel_path: str, root: PurePosixPath) -> PurePosixPath:
    """The folder of the nearest Cargo.toml above a Rust file (CARGO_MANIFEST_DIR)."""
    d = REPO / rel_path
    for parent in d.parents:
        if (parent / "Cargo.toml").is_file():
            return root / parent.relative_to(REPO) if parent != REPO else root
        if parent == REPO:
            break
    return root


def tracked_files() -> list[str]:
    out = subprocess.run(["git", "ls-files"], cwd=REPO, check=True, capture_output=True, text=True)
    files = []
    for name in out.stdout.splitlines():
        p = PurePosixPath(name)
        if p.suffix in SCANNED_SUFFIXES or p.name in SCANNED_NAMES:
            files.append(name)
    return files


# ---- the scanner catches each kind of escape ---------------------------------------------------
# Written with the parent step split so that this file does not itself read outside.
UP = ".."


def test_scanner_catches_python_escapes():
    py = (f'REPO = Path(__file__).resolve().parents[2]\nX = REPO.parent / "spec" / "ref.json"\n'
          f'Y = Path(__file__).resolve().parents[9]\nZ = open("{UP}/{UP}/{UP}/spec/ref.json")\n')
    found = find_escapes("tests/python/t.py", py)
    assert any("REPO.parent" in p for p in found), found
    assert any("parents reach" in p for p in found), found
    assert any("spec/ref.json" in p for p in found), found
    ok = 'REPO = Path(__file__).resolve().parents[2]\nD = REPO / "tests" / "data"\nE = open("../data/x")\n'
    assert find_escapes("tests/python/t.py", ok) == []


def test_scanner_catches_rust_shell_toml_and_absolute_escapes():
    rs = f'const P: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/{UP}/{UP}/{UP}/spec/ref.json");\n'
    assert find_escapes("crates/model/tests/common/mod.rs", rs), "Rust CARGO_MANIFEST_DIR escape"
    rs_ok = 'const P: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/reference.json");\n'
    assert find_escapes("crates/model/tests/common/mod.rs", rs_ok) == []
    sh = f'ROOT="$(cd "$(dirname "${{BASH_SOURCE[0]}}")/{UP}" && pwd)"\ncat "$ROOT/{UP}/spec/x"\n'
    assert find_escapes("scripts/x.sh", sh), "shell $ROOT escape"
    sh2 = f'cd "$(dirname "${{BASH_SOURCE[0]}}")/{UP}/{UP}"\n'
    assert find_escapes("scripts/x.sh", sh2), "shell dirname escape"
    toml = f'dep = {{ path = "{UP}/{UP}/{UP}/other" }}\n'
    assert find_escapes("crates/model/Cargo.toml", toml), "TOML path escape"
    assert find_escapes("scripts/x.py", 'p = "/work/spec/ref.json"\n'), "absolute path"
    assert find_escapes("scripts/x.sh", 'cat ~/notes\n'), "home path"


def test_no_tracked_file_reads_outside_the_repository():
    files = tracked_files()
    assert len(files) > 50, f"only {len(files)} tracked files found: is this a git checkout?"
    problems: list[str] = []
    for name in files:
        if name == "tests/python/test_self_contained.py":
            continue  # its snippets are the escapes it looks for
        text = (REPO / name).read_text(errors="replace")
        problems += find_escapes(name, text)
    assert not problems, "files that read outside the repository:\n" + "\n".join(problems)
