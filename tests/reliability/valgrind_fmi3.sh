#!/usr/bin/env bash
# valgrind memcheck over the FMI 3.0 archives (build/fmus/fmi3) driven by fmpy (issue 16).
#
#   tests/reliability/valgrind_fmi3.sh [STEPS]        (default 200 CS steps per FMU)
#
# Runs tests/reliability/valgrind_fmi3.py under valgrind with PYTHONMALLOC=malloc (XML to
# build/valgrind/fmi3.xml). As in valgrind_fmpy.sh, only errors and definitely-lost leaks with a
# frame in an FMU binary (.../binaries/x86_64-linux/*.so) are judged; exits non-zero if there
# is any, or if the run failed. Environment: PYTHON (default .venv/bin/python), SEATVIB_FMU_DIR
# (default build/fmus; the FMI 3.0 archives are in its fmi3/).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
PY="${PYTHON:-$ROOT/.venv/bin/python}"
FMU_DIR="${SEATVIB_FMU_DIR:-$ROOT/build/fmus}/fmi3"
STEPS="${1:-200}"
OUT="$ROOT/build/valgrind"
mkdir -p "$OUT"
XML="$OUT/fmi3.xml"

command -v valgrind >/dev/null 2>&1 || { echo "valgrind_fmi3: valgrind is missing" >&2; exit 2; }
[ -d "$FMU_DIR" ] || { echo "valgrind_fmi3: $FMU_DIR missing (run scripts/build_fmus.sh)" >&2; exit 2; }

set +e
PYTHONMALLOC=malloc valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite \
    --errors-for-leak-kinds=definite --keep-debuginfo=yes --num-callers=40 \
    --xml=yes --xml-file="$XML" \
    "$PY" tests/reliability/valgrind_fmi3.py "$FMU_DIR" "$STEPS" >"$OUT/fmi3.stdout" 2>"$OUT/fmi3.stderr"
rc=$?
set -e
tail -n 1 "$OUT/fmi3.stdout" || true
if [ "$rc" -ne 0 ]; then
    echo "valgrind_fmi3: the fmpy run failed (exit $rc); see $OUT/fmi3.stderr" >&2
    tail -n 20 "$OUT/fmi3.stderr" >&2 || true
    exit 1
fi

"$PY" - "$XML" <<'PY'
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
judged, lost = [], 0
for err in root.iter("error"):
    kind = err.findtext("kind", "")
    frames = [(f.findtext("obj", ""), f.findtext("fn", "?")) for f in err.iter("frame")]
    if not any("/binaries/x86_64-linux/" in obj for obj, _ in frames):
        continue
    if kind.startswith("Leak_") and kind != "Leak_DefinitelyLost":
        continue
    if kind == "Leak_DefinitelyLost" and err.find("xwhat") is not None:
        lost += int(err.find("xwhat").findtext("leakedbytes", "0"))
    judged.append((kind, frames))
for kind, frames in judged[:10]:
    print(f"  {kind}:")
    for obj, fn in frames[:12]:
        print(f"      {fn}  ({obj.rsplit('/', 1)[-1]})")
errors = sum(1 for k, _ in judged if not k.startswith("Leak_"))
print(f"valgrind_fmi3: {errors} memcheck errors and {lost} bytes definitely lost with an FMU frame")
sys.exit(1 if judged else 0)
PY
