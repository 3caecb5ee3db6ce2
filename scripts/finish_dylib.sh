#!/usr/bin/env bash
# Finishes one macOS dylib linked by cargo-zigbuild (scripts/build_cross.sh):
#   finish_dylib.sh <in.dylib> <out.dylib> <install name>
# 1. install name: zig writes the absolute output path of the build; it becomes the bare
#    <ID>.dylib (no @rpath, no folder: masters dlopen the file by its path);
# 2. the linker's ad-hoc signature is invalid after that edit, so the slice is signed again,
#    ad hoc, with rcodesign (.toolchains/rcodesign, from the apple-codesign crate), as the last
#    edit of the file. Without rcodesign the arm64 slice stays unsigned-valid and
#    tests/elf-check reports it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tc="${SEATVIB_TOOLCHAINS:-$root/.toolchains}"
in="$1" out="$2" name="$3"
tmp="$out.tmp"
cp "$in" "$tmp"
"$tc/bin/llvm-install-name-tool" -id "$name" "$tmp"
rcodesign="$tc/rcodesign/bin/rcodesign"
if [ -x "$rcodesign" ]; then
    # --code-signature-flags none + a fixed identifier: the signature is a function of the bytes.
    "$rcodesign" sign --binary-identifier "${name%.dylib}" "$tmp" >/dev/null 2>&1 || {
        echo "finish_dylib: rcodesign sign $tmp failed" >&2
        "$rcodesign" sign --binary-identifier "${name%.dylib}" "$tmp" >&2
        exit 1
    }
else
    echo "finish_dylib: WARNING: $rcodesign missing (bash scripts/setup_cross.sh): $out is not re-signed" >&2
fi
mv "$tmp" "$out"
