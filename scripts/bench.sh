#!/usr/bin/env bash
# The benchmarks of issue 6: builds in release, runs everything, prints ONE table.
#
#   bash scripts/bench.sh            -> the table on stdout; raw results in build/bench/
#
# Steps: package the FMUs (scripts/build_fmus.sh: the shipped glibc 2.17 build in build/fmus, and
# --native: the host-glibc build in build/fmus-native); the native master over the packaged
# .fmu files (crates/bench, bin native-master: each FMU, the plant as ME (fmi2SetContinuousStates
# + fmi2GetDerivatives), the loops, 1-1000 instances, variable
# step, the RK4 peer, and the doStep time of each shipped FMU beside its native build); the Criterion benches (model step, initialisation); the fmpy loop with the
# Rust plant and with the PythonFMU peer built into build/bench/ (scripts/bench/fmpy_loop.py);
# then scripts/bench/table.py prints the table with the machine (nproc, CPU, rustc).
# Needs the venv of scripts/setup.sh with pythonfmu installed. Takes about 3-5 minutes on the
# 2-core machine (plus compilation); not a test: numbers are printed and compared with the
# targets, nothing fails on a slow machine. Run it on a quiet machine: the load average at the
# start is printed with the machine.
#
# Environment: BENCH_RUNS (default 7) timed runs per number of the native master;
# CARGO_TARGET_DIR is honoured.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="$ROOT/build/bench"
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"
RUNS="${BENCH_RUNS:-7}"
PY="$ROOT/.venv/bin/python"
mkdir -p "$OUT"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

log() { printf '[bench] %s\n' "$*" >&2; }

if [ ! -x "$PY" ]; then
    echo "bench.sh: $PY missing: run bash scripts/setup.sh first" >&2
    exit 1
fi
if ! "$PY" -c 'import pythonfmu' 2>/dev/null; then
    echo "bench.sh: pythonfmu is not installed in .venv (scripts/requirements.txt pins it)" >&2
    exit 1
fi

machine=(
    "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(rustc --version)"
    "load average at start: $(cut -d' ' -f1-3 /proc/loadavg); commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
)

log "building the FMUs and the bench (release)"
bash scripts/build_fmus.sh >&2
bash scripts/build_fmus.sh --native >&2
cargo build --release -p seatvib-bench --bin native-master >&2
cargo bench -p seatvib-bench --no-run >&2

log "native master ($RUNS runs per number)"
"$TARGET_DIR/release/native-master" --runs "$RUNS" --fmu-dir "$ROOT/build/fmus" \
    --native-dir "$ROOT/build/fmus-native" >"$OUT/native.tsv"

log "Criterion benches"
rm -rf "$TARGET_DIR/criterion"
cargo bench -p seatvib-bench --bench model_step --bench vehicle_step --bench initialisation -- \
    --warm-up-time 1 --measurement-time 2 >"$OUT/criterion.log" 2>&1

log "fmpy loop (Rust FMUs and the PythonFMU peer)"
value_of() { awk -F'\t' -v name="$1" '$1 == "ROW" && $2 == name { print $3 }' "$OUT/native.tsv"; }
native_loop="$(value_of 'plant + controller loop: one step (7 FMI calls)')"
native_plant="$(value_of "plant + controller loop: the plant's 4 calls of a step")"
# numpy's OpenBLAS at its best for the peer: no forced core type, one thread.
env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS=1 \
    "$PY" scripts/bench/fmpy_loop.py --fmu-dir "$ROOT/build/fmus" --bench-dir "$OUT" \
    --build-peer --native-loop-ns "$native_loop" --native-plant-ns "$native_plant" \
    >"$OUT/fmpy.tsv"

args=()
for m in "${machine[@]}"; do
    args+=(--machine "$m")
done
"$PY" scripts/bench/table.py "$OUT/native.tsv" "$OUT/fmpy.tsv" \
    --criterion "$TARGET_DIR/criterion" "${args[@]}" | tee "$OUT/table.md"
