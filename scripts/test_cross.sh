#!/usr/bin/env bash
# The cross-platform steps, for scripts/test.sh (or by hand), each timed:
#   1. setup-cross    scripts/setup_cross.sh (Debian rustc-web + the cross sysroots; idempotent)
#   2. build-fmus     scripts/build_fmus.sh --cross (the shipped archives with the Linux, Windows
#                     and macOS binaries) -- skipped with --no-build (test.sh already built them
#                     with --cross)
#   3. build-aarch64  scripts/build_cross.sh aarch64-linux (the qemu-user numerics test only)
#   4. binary-check   fmu-elf-check on build/fmus and build/fmus/fmi3 (ELF, PE and Mach-O rules)
#   5. run-cross      tests/cross/run.sh (wine and qemu-user runs bit for bit against linux64)
# Every step runs even if an earlier one failed (but nothing runs after a failed setup); the exit
# status is non-zero if any failed.
#
#   bash scripts/test_cross.sh [--no-build]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build=1
[ "${1:-}" = --no-build ] && build=0

declare -a names=() results=() times=()
failed=0
run_step() {
    local name="$1" start rc
    shift
    printf '\n==> cross %s: %s\n' "$name" "$*"
    start=$(date +%s)
    set +e
    "$@"
    rc=$?
    set -e
    names+=("$name")
    times+=("$(( $(date +%s) - start ))s")
    if [ "$rc" -eq 0 ]; then results+=(ok); else results+=("FAILED (exit $rc)"); failed=1; fi
}
summary() {
    printf '\n==> cross summary\n'
    local i
    for i in "${!names[@]}"; do
        printf '  %-8s %-14s %s\n' "${times[$i]}" "${names[$i]}" "${results[$i]}"
    done
}

run_step setup-cross bash scripts/setup_cross.sh
if [ "$failed" -ne 0 ]; then
    summary
    exit 1
fi
if [ "$build" = 1 ]; then
    run_step build-fmus bash scripts/build_fmus.sh --cross
fi
run_step build-aarch64 bash scripts/build_cross.sh aarch64-linux
run_step binary-check cargo run --quiet -p seatvib-elf-check --bin fmu-elf-check -- build/fmus build/fmus/fmi3
run_step run-cross bash tests/cross/run.sh
summary
[ "$failed" -eq 0 ]
