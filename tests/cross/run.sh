#!/usr/bin/env bash
# Cross-platform bit-identity tests: the same C master (tests/cross/master.c) runs every FMU's
# reference run (Co-Simulation; Model Exchange for the plant) and the closed loops (plant +
# controller + quarter car, plant + controller + half car) through
#   - the Linux .so of the archives (the master built by gcc, natively),
#   - the Windows DLLs of the same archives (the master built by mingw-w64, under wine),
#   - the aarch64-linux .so of build/cross/aarch64-linux (the master built by zig cc, under
#     qemu-user; only when that folder exists),
# with the FMI 2.0 and the FMI 3.0 archives, and every platform's output must equal the Linux
# one byte for byte (every output at every step, as the bits of the doubles).
# The macOS dylibs cannot run here: tests/elf-check checks them statically.
#
#   bash tests/cross/run.sh [FMU dir, default build/fmus (FMI 3.0: <dir>/fmi3)]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
here="$root/tests/cross"
fmus="${1:-$root/build/fmus}"
venv="${SEATVIB_VENV:-$root/.venv}"
work="$(mktemp -d /tmp/seatvib-cross.XXXXXX)"
cleanup() {
    local rc=$?
    # stop this prefix's wineserver (it keeps files open) before removing the prefix
    WINEPREFIX="$work/wineprefix" wineserver -k 2>/dev/null || true
    WINEPREFIX="$work/wineprefix" wineserver -w 2>/dev/null || true
    rm -rf "$work" 2>/dev/null || true
    exit "$rc"
}
trap cleanup EXIT
steps=1000
failed=0

cflags=(-O2 -std=c11 -Wall -Wextra -Werror -ffp-contract=off)
gcc "${cflags[@]}" -o "$work/master" "$here/master.c" -ldl
x86_64-w64-mingw32-gcc "${cflags[@]}" -static-libgcc -o "$work/master.exe" "$here/master.c"
x86_64-w64-mingw32-gcc -O2 -shared -o "$work/bcryptprimitives.dll" "$here/bcryptprimitives.c" -lbcrypt
aarch64=0
if [ -d "$root/build/cross/aarch64-linux" ] && command -v qemu-aarch64 >/dev/null; then
    aarch64=1
    "$venv/bin/python" -m ziglang cc -target aarch64-linux-gnu.2.17 "${cflags[@]}" \
        -o "$work/master-aarch64" "$here/master.c" -ldl
fi

export WINEPREFIX="$work/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
start=$(date +%s)
wineboot --init >/dev/null 2>&1 || true
echo "cross: wine prefix ready in $(( $(date +%s) - start )) s ($(wine --version))"

# name | fmi | FMU specs (relative to the FMU dir of that FMI version)
runs=(
    "plant-cs|SeatedBody5DOF.fmu"
    "plant-me|SeatedBody5DOF.fmu:ME"
    "controller|PolePlacementController.fmu"
    "quarter-car|QuarterCarSeat.fmu"
    "half-car|HalfCarSeat.fmu"
    "loop-quarter|SeatedBody5DOF.fmu PolePlacementController.fmu QuarterCarSeat.fmu"
    "loop-half|SeatedBody5DOF.fmu PolePlacementController.fmu HalfCarSeat.fmu"
)
for fmi in 2 3; do
    dir="$fmus"
    [ "$fmi" = 2 ] || dir="$fmus/fmi3"
    for run in "${runs[@]}"; do
        name="${run%%|*}"
        specs=()
        for s in ${run#*|}; do specs+=("$dir/$s"); done
        tag="fmi$fmi-$name"
        python3 "$here/plan.py" --fmi "$fmi" --platform linux64 --steps "$steps" \
            --lib-dir "$work/$tag/linux" --out "$work/$tag/linux.plan" "${specs[@]}"
        python3 "$here/plan.py" --fmi "$fmi" --platform win64 --steps "$steps" \
            --lib-dir "$work/$tag/win" --out "$work/$tag/win.plan" "${specs[@]}"
        "$work/master" "$work/$tag/linux.plan" >"$work/$tag/linux.out"
        platforms=(win64)
        win_plan="Z:$work/$tag/win.plan"
        (cd "$work" && wine ./master.exe "${win_plan//\//\\}") \
            >"$work/$tag/win64.out" 2>"$work/$tag/win64.err" || {
            echo "  $tag: the Windows run FAILED:"; tail -n 5 "$work/$tag/win64.err"; failed=1; continue
        }
        if [ "$aarch64" = 1 ]; then
            platforms+=(aarch64)
            python3 "$here/plan.py" --fmi "$fmi" --platform aarch64-linux --steps "$steps" \
                --aarch64-dir "$root/build/cross/aarch64-linux" \
                --lib-dir "$work/$tag/aarch64" --out "$work/$tag/aarch64.plan" "${specs[@]}"
            qemu-aarch64 -L /usr/aarch64-linux-gnu "$work/master-aarch64" "$work/$tag/aarch64.plan" \
                >"$work/$tag/aarch64.out" 2>"$work/$tag/aarch64.err" || {
                echo "  $tag: the aarch64 run FAILED:"; tail -n 5 "$work/$tag/aarch64.err"; failed=1; continue
            }
        fi
        for p in "${platforms[@]}"; do
            if cmp -s "$work/$tag/linux.out" "$work/$tag/$p.out"; then
                echo "  $tag: $p = linux64 bit for bit ($steps steps, $(( $(head -n 1 "$work/$tag/linux.out" | wc -w) - 1 )) outputs)"
            else
                failed=1
                echo "  $tag: $p DIFFERS from linux64; first differing line:"
                cmp "$work/$tag/linux.out" "$work/$tag/$p.out" | head -n 1
            fi
        done
    done
done
if [ "$failed" -ne 0 ]; then
    echo "cross: FAILED"
    exit 1
fi
echo "cross: every platform bit-identical to linux64"
exit 0
