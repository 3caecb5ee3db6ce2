#!/usr/bin/env bash
# The project's test command (README, and CI through .ci/run):
#   setup (apt + .venv + the pinned zig / cargo-zigbuild + the cross toolchain of
#   scripts/setup_cross.sh), rustfmt check, clippy -D warnings, build + package the shipped FMUs
#   (Linux glibc 2.17, Windows and macOS binaries in every archive, build/fmus) and the native
#   comparison build (build/fmus-native), the binary check of the shipped binaries
#   (fmu-elf-check: ELF glibc <= 2.17, NEEDED, no RPATH/RUNPATH; PE system-only imports; Mach-O
#   libSystem only, install names, minimum macOS, arm64 signature; exports = the declared FMI
#   interfaces, no build path), cargo test (unit + integration; the fmi-import test loads
#   build/fmus/*.fmu), the fuzzer and a bounded hostile-handle fuzz run, valgrind (all on the
#   shipped binaries of build/fmus), the cross-platform runs (the Windows DLLs under wine and an
#   aarch64 build under qemu-user, bit for bit against the Linux libraries), pytest (incl.
#   shipped vs native bit for bit, the wheel in fresh venvs), and the reproducible-packaging check
#   (a second build, Windows and macOS binaries included, from a copy of the checkout at another
#   path must give byte-identical .fmu files).
# Every step runs even if an earlier one failed (except setup); the exit status is non-zero if any
# step failed, and a summary of the steps is printed at the end.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

declare -a names=() results=() times=()
failed=0

run_step() {
    local name="$1"
    shift
    local start end rc
    printf '\n==> %s: %s\n' "$name" "$*"
    start=$(date +%s)
    set +e
    "$@"
    rc=$?
    set -e
    end=$(date +%s)
    names+=("$name")
    times+=("$((end - start))s")
    if [ "$rc" -eq 0 ]; then
        results+=("ok")
    else
        results+=("FAILED (exit $rc)")
        failed=1
    fi
    return 0
}

summary() {
    printf '\n==> summary\n'
    local i
    for i in "${!names[@]}"; do
        printf '  %-8s %-18s %s\n' "${times[$i]}" "${names[$i]}" "${results[$i]}"
    done
    if [ "$failed" -eq 0 ]; then
        echo "test.sh: all steps ok"
    else
        echo "test.sh: SOME STEPS FAILED"
    fi
}

# Setup first: nothing else can run without it.
run_step setup bash scripts/setup.sh
if [ "$failed" -ne 0 ]; then
    summary
    exit 1
fi

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

run_step rustfmt cargo fmt --all -- --check
run_step clippy cargo clippy --workspace --all-targets -- -D warnings
run_step build-fmus bash scripts/build_fmus.sh --cross
run_step build-native bash scripts/build_fmus.sh --native
run_step elf-check cargo run --quiet -p seatvib-elf-check --bin fmu-elf-check -- build/fmus build/fmus/fmi3
run_step cargo-test cargo test --workspace --no-fail-fast
# Reliability (issue 7): the call-sequence fuzzer over every shipped FMU of build/fmus (bounded:
# ~20 s per FMU), a bounded run with hostile handles (other FMUs' component and FMU-state
# pointers; ~10 s per FMU), and valgrind memcheck over the fuzz corpus and an fmpy closed loop.
run_step fuzz cargo run --release --quiet -p seatvib-reliability --bin fmi-fuzz -- --seconds 20
run_step fuzz-hostile cargo run --release --quiet -p seatvib-reliability --bin fmi-fuzz -- \
    --hostile-handles --seconds 10 --seed 2
run_step valgrind bash tests/reliability/run_valgrind.sh
# Cross-platform numerics (issue 21): an aarch64-linux build (not shipped) for qemu-user, then
# the same C master on every FMU through the Linux .so, the Windows DLLs (wine) and the aarch64
# .so (qemu-user), bit for bit (scripts/test_cross.sh is the by-hand driver of the same).
run_step build-aarch64 bash scripts/build_cross.sh aarch64-linux
run_step cross-runs bash tests/cross/run.sh

mkdir -p build/test-results
pytest_step() {
    local rc=0
    .venv/bin/python -m pytest tests/python -q -rfEs -p no:cacheprovider \
        --junitxml=build/test-results/pytest.xml || rc=$?
    if [ "$rc" -eq 5 ]; then
        echo "pytest collected no test: treated as a failure"
    fi
    return "$rc"
}
run_step pytest pytest_step
run_step reproducible env SEATVIB_CROSS=1 bash scripts/check_reproducible.sh

summary
exit "$failed"
