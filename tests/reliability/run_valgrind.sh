#!/usr/bin/env bash
# valgrind memcheck of the packaged FMUs (bounded: a few minutes on 2 cores).
#
#   tests/reliability/run_valgrind.sh
#
# 1. The fuzzer's corpus: `fmi-fuzz --no-fork --sequences $VALGRIND_SEQUENCES` (default 300
#    per FMU of build/fmus, seed 1) under memcheck with --leak-check=full; any memcheck error or
#    definitely-lost block fails (valgrind exit code 99). The fuzzer's own oracle failures are
#    printed but judged by the fuzz step, not here.
# 2. A full fmpy closed-loop run of plant + controller (tests/reliability/valgrind_fmpy.sh).
# 3. fmpy over the four FMI 3.0 archives, CS and ME (tests/reliability/valgrind_fmi3.sh).
# Logs: build/valgrind/. Needs build/fmus (scripts/build_fmus.sh) and .venv (scripts/setup.sh).
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
OUT="$ROOT/build/valgrind"
mkdir -p "$OUT"
SEQUENCES="${VALGRIND_SEQUENCES:-300}"

if ! command -v valgrind >/dev/null 2>&1; then
    echo "run_valgrind: valgrind is missing: apt-get install -y valgrind" >&2
    exit 2
fi
cargo build --release --quiet -p seatvib-reliability --bin fmi-fuzz || exit 1
target_dir="${CARGO_TARGET_DIR:-$ROOT/target}"

failed=0
echo "==> valgrind: fmi-fuzz --no-fork --sequences $SEQUENCES (per FMU)"
timeout 300 valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
    --show-leak-kinds=definite --errors-for-leak-kinds=definite --keep-debuginfo=yes \
    --num-callers=30 --log-file="$OUT/fuzz.valgrind.log" \
    "$target_dir/release/fmi-fuzz" --no-fork --sequences "$SEQUENCES" --seed 1 \
    --call-timeout-ms 120000 >"$OUT/fuzz.stdout" 2>&1
rc=$?
grep -E '^  [A-Za-z0-9]+: [0-9]+ sequences' "$OUT/fuzz.stdout" || true
errors=$(grep -Eo 'ERROR SUMMARY: [0-9]+ errors' "$OUT/fuzz.valgrind.log" | grep -Eo '[0-9]+' | head -1)
lost=$(grep -Eo 'definitely lost: [0-9,]+ bytes' "$OUT/fuzz.valgrind.log" | grep -Eo '[0-9,]+' | head -1)
echo "valgrind fuzz: ${errors:-?} errors, ${lost:-0} bytes definitely lost (log: $OUT/fuzz.valgrind.log)"
case "$rc" in
    0) ;;
    1) echo "valgrind fuzz: memcheck clean; the fuzzer reported oracle failures (see the fuzz step / $OUT/fuzz.stdout)" ;;
    99) echo "valgrind fuzz: FAILED (memcheck errors or leaks)"; failed=1 ;;
    124) echo "valgrind fuzz: FAILED (timed out)"; failed=1 ;;
    *) echo "valgrind fuzz: FAILED (exit $rc)"; failed=1 ;;
esac

echo "==> valgrind: fmpy closed loop"
if ! timeout 300 bash tests/reliability/valgrind_fmpy.sh; then
    failed=1
fi
echo "==> valgrind: fmpy over the FMI 3.0 archives (CS and ME)"
if ! timeout 300 bash tests/reliability/valgrind_fmi3.sh; then
    failed=1
fi
if [ "$failed" -eq 0 ]; then
    echo "run_valgrind: ok"
else
    echo "run_valgrind: FAILED"
fi
exit "$failed"
