#!/usr/bin/env bash
# Reproducible packaging check: the .fmu files of build/fmus and build/fmus/fmi3 (scripts/build_fmus.sh from this
# checkout) are rebuilt from a copy of the checkout at another path, with its own cargo target
# folder, and must be byte-identical; and no path of this machine (the checkout, the copy, the
# cargo home, the home folder) may appear in a shipped binary.
#
#   bash scripts/check_reproducible.sh        (after scripts/build_fmus.sh; ~2-4 min on 2 cores)
#
# The copy holds the tracked files as they are in the working tree (git ls-files), so it checks
# what is about to be committed. Both builds use the same SOURCE_DATE_EPOCH (the commit time,
# as build_fmus.sh does by default) and the venv of this checkout (zig, cargo-zigbuild, fmpy,
# matplotlib). Environment: SEATVIB_REPRO_KEEP=1 keeps the copy (printed) for inspection.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
shipped="$ROOT/build/fmus"
mapfile -t ids < <(awk '!/^#/ && $4 == "shipped" { print $1 }' modelDescription/fmus.txt)
for id in "${ids[@]}"; do
    [ -f "$shipped/$id.fmu" ] || { echo "check_reproducible: $shipped/$id.fmu missing: run scripts/build_fmus.sh" >&2; exit 2; }
done

SOURCE_DATE_EPOCH="${SOURCE_DATE_EPOCH:-$(git log -1 --format=%ct)}"
export SOURCE_DATE_EPOCH
tmp="$(mktemp -d /tmp/seatvib-repro.XXXXXX)"
if [ "${SEATVIB_REPRO_KEEP:-0}" = 1 ]; then
    echo "check_reproducible: keeping $tmp"
else
    trap 'rm -rf "$tmp"' EXIT
fi
copy="$tmp/elsewhere/seatvib-copy"
mkdir -p "$copy"
git ls-files -z --cached --exclude-standard | while IFS= read -r -d '' f; do
    # tracked files deleted in the working tree are skipped
    [ -e "$f" ] && printf '%s\0' "$f"
done | tar --null -T - -cf - | tar -xf - -C "$copy"

echo "check_reproducible: second build in $copy (target $tmp/target, SOURCE_DATE_EPOCH=$SOURCE_DATE_EPOCH)"
start=$(date +%s)
(cd "$copy" && env CARGO_TARGET_DIR="$tmp/target" SEATVIB_VENV="$ROOT/.venv" \
    bash scripts/build_fmus.sh) >"$tmp/build.log" 2>&1 || {
    tail -n 30 "$tmp/build.log" >&2
    echo "check_reproducible: FAILED: the second build failed" >&2
    exit 1
}
echo "check_reproducible: second build took $(( $(date +%s) - start )) s"

failed=0
for rel in "${ids[@]}" "${ids[@]/#/fmi3/}"; do  # the FMI 2.0 archives and the FMI 3.0 ones
    id="$rel"
    a="$shipped/$rel.fmu"
    b="$copy/build/fmus/$rel.fmu"
    if cmp -s "$a" "$b"; then
        echo "  $id.fmu identical  sha256 $(sha256sum "$a" | cut -c1-16)...  $(stat -c %s "$a") bytes"
    else
        failed=1
        echo "  $id.fmu DIFFERS between the two builds; differing members:"
        "$ROOT/.venv/bin/python" - "$a" "$b" <<'PY'
import sys, zipfile
a, b = (zipfile.ZipFile(p) for p in sys.argv[1:3])
na, nb = [i.filename for i in a.infolist()], [i.filename for i in b.infolist()]
if na != nb:
    print(f"    member lists differ: {na} vs {nb}")
for n in sorted(set(na) & set(nb)):
    ia, ib = a.getinfo(n), b.getinfo(n)
    if a.read(n) != b.read(n):
        print(f"    {n}: content differs")
    elif (ia.date_time, ia.external_attr, ia.compress_type) != (ib.date_time, ib.external_attr, ib.compress_type):
        print(f"    {n}: zip metadata differs")
PY
    fi
done

# No machine path in a shipped binary.
cargo_home="${CARGO_HOME:-$HOME/.cargo}"
"$ROOT/.venv/bin/python" - "$shipped" "$ROOT" "$copy" "$tmp" "$cargo_home" "$HOME" <<'PY' || failed=1
import sys, zipfile
from pathlib import Path
shipped, *paths = sys.argv[1:]
needles = sorted({p.encode() for p in paths if p and p != "/"}, key=len, reverse=True)
bad = 0
for fmu in sorted(Path(shipped).glob("*.fmu")) + sorted(Path(shipped).glob("fmi3/*.fmu")):
    with zipfile.ZipFile(fmu) as z:
        for n in z.namelist():
            if not n.startswith("binaries/"):
                continue
            data = z.read(n)
            for needle in needles:
                if needle in data:
                    print(f"  {fmu.name} {n}: contains the path {needle.decode()}")
                    bad = 1
print("  no checkout, copy, cargo-home or home path in any shipped binary" if not bad else "  FAILED: machine paths in shipped binaries")
sys.exit(bad)
PY

if [ "$failed" -eq 0 ]; then
    echo "check_reproducible: ok (${#ids[@]} FMI 2.0 and ${#ids[@]} FMI 3.0 archives byte-identical from another path and target dir)"
else
    echo "check_reproducible: FAILED"
fi
exit "$failed"
