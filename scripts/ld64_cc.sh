#!/usr/bin/env bash
# The macOS linker of scripts/build_cross.sh: takes the cc-style command line rustc gives an
# apple target's linker and runs LLVM's Mach-O linker (Debian's ld64.lld) with it. Unlike zig's
# Mach-O linker, ld64.lld honours rustc's -exported_symbols_list (only the fmi2*/fmi3* functions
# are exported), and it writes the arm64 ad-hoc code signature itself, as the last edit of the
# file (with -install_name set here the dylib needs no later edit).
#
# Environment (set by build_cross.sh):
#   SEATVIB_MACOS_SDK       folder with usr/lib/libSystem.tbd (the stub of zig's bundled darwin
#                           libc, libc.tbd and libm.tbd linking to it: on macOS both are libSystem)
#   SEATVIB_INSTALL_NAMES   "lib<crate>.dylib=<ID>.dylib ..." the install name of each output
#   SEATVIB_LD64            the linker (default ld64.lld-22)
set -euo pipefail
sdk="${SEATVIB_MACOS_SDK:?SEATVIB_MACOS_SDK not set}"
args=()
min=""
out=""
expand() {
    # rustc passes @<file> when the command line is long: one argument a line.
    local a
    for a in "$@"; do
        if [[ "$a" == @* ]] && [ -f "${a#@}" ]; then
            local line lines=()
            while IFS= read -r line || [ -n "$line" ]; do lines+=("$line"); done <"${a#@}"
            expand "${lines[@]}"
        else
            flat+=("$a")
        fi
    done
}
flat=()
expand "$@"
set -- "${flat[@]}"
while [ $# -gt 0 ]; do
    a="$1"
    shift
    case "$a" in
        -arch) args+=(-arch "$1"); shift ;;
        -mmacosx-version-min=*) min="${a#*=}" ;;
        -dynamiclib | -shared) args+=(-dylib) ;;
        -nodefaultlibs | -fuse-ld=* | -m64) ;;
        -o) out="$1"; args+=(-o "$1"); shift ;;
        -Wl,*)
            IFS=, read -r -a parts <<<"${a#-Wl,}"
            args+=("${parts[@]}")
            ;;
        -isysroot) shift ;;
        -target | --target) shift ;;
        -*) case "$a" in
                -l* | -L* | -framework) args+=("$a") ;;
                *) echo "ld64_cc: unexpected option $a (not passed to ld64.lld)" >&2; exit 1 ;;
            esac ;;
        *) args+=("$a") ;;
    esac
done
[ -n "$min" ] || { echo "ld64_cc: no -mmacosx-version-min in the command line" >&2; exit 1; }
name=""
for pair in ${SEATVIB_INSTALL_NAMES:-}; do
    if [ "${pair%%=*}" = "$(basename "$out")" ]; then
        name="${pair#*=}"
    fi
done
[ -n "$name" ] || name="$(basename "$out")"
exec "${SEATVIB_LD64:-ld64.lld-22}" -platform_version macos "$min" "$min" -syslibroot "$sdk" \
    -install_name "$name" "${args[@]}"
