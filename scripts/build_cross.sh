#!/usr/bin/env bash
# Builds the FMU crates for the other platforms with Debian's rustc-web and the prebuilt
# standard libraries of scripts/setup_cross.sh (~/.cache/seatvib/toolchains), and puts each FMU's binary where
# scripts/build_fmus.sh --cross picks it up:
#
#   build/cross/win64/<ID>.dll          x86_64-pc-windows-gnu (mingw-w64 linker); also the
#                                       FMI 3.0 x86_64-windows binary (the same file)
#   build/cross/x86_64-darwin/<ID>.dylib, build/cross/aarch64-darwin/<ID>.dylib
#                                       linked by ld64.lld (scripts/ld64_cc.sh): install name
#                                       <ID>.dylib, exports = the fmi2/fmi3 set, arm64 ad-hoc
#                                       signed by the linker
#   build/cross/darwin64/<ID>.dylib     the universal (x86_64 + arm64) dylib of FMI 2.0 (llvm-lipo)
#   build/cross/aarch64-linux/lib<crate>.so
#                                       aarch64-unknown-linux-gnu.2.17 (cargo-zigbuild), for the
#                                       qemu-user numerics test only (not shipped)
#
#   bash scripts/build_cross.sh [windows] [macos] [aarch64-linux]     (default: all)
#
# No path of this machine reaches a binary: the checkout, the cargo home and the toolchain
# folder are remapped (the standard library was remapped when setup_cross.sh built it). The
# cargo target folder is <CARGO_TARGET_DIR or target>/cross. Each step prints its time.
# Environment: CARGO_TARGET_DIR, SEATVIB_VENV (zig, cargo-zigbuild), SEATVIB_TOOLCHAINS.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tc="${SEATVIB_TOOLCHAINS:-${XDG_CACHE_HOME:-$HOME/.cache}/seatvib/toolchains}"
venv="${SEATVIB_VENV:-$root/.venv}"
target_dir="${CARGO_TARGET_DIR:-$root/target}/cross"
out="$root/build/cross"
parts=("$@")
[ "${#parts[@]}" -gt 0 ] || parts=(windows macos aarch64-linux)

if [ ! -x "$tc/bin/cargo" ] || [ ! -d "$tc/sysroot/lib/rustlib" ]; then
    echo "build_cross: no cross toolchain in $tc: run bash scripts/setup_cross.sh" >&2
    exit 1
fi
log() { printf '[build-cross] %s\n' "$*"; }
step_start=0
step() { step_start=$(date +%s); log "$*"; }
step_done() { log "  ... $(( $(date +%s) - step_start )) s"; }

log "compiler: $("$tc/bin/rustc" --version) (Debian rustc-web $(cat "$tc/VERSION"))"
# The host tools (packager, build scripts) stay rustup's; only the FMU crates are cross-built.
fmu_tool_dir="${CARGO_TARGET_DIR:-$root/target}/debug"
cargo build --quiet -p seatvib-model-description --bin seatvib-fmu
mapfile -t entries < <("$fmu_tool_dir/seatvib-fmu" list --crates)
build_args=()
for entry in "${entries[@]}"; do
    build_args+=(-p "${entry#* }")
done

cargo_home="${CARGO_HOME:-$HOME/.cargo}"
export PATH="$tc/bin:$venv/bin:$PATH"
export RUSTC="$tc/bin/rustc"
rustflags=(
    "--sysroot=$tc/sysroot"
    "--remap-path-prefix=$root=/seatvib"
    "--remap-path-prefix=$cargo_home=/cargo"
    "--remap-path-prefix=$tc=/toolchain"
)
encoded_flags() { (IFS=$'\x1f'; printf '%s' "$*"); }

# --- Windows ---------------------------------------------------------------------------------
build_windows() {
    local triple=x86_64-pc-windows-gnu
    step "windows: cargo build --target $triple (${#entries[@]} FMUs)"
    # --no-insert-timestamp: the PE header's TimeDateStamp is 0, so the DLL is reproducible.
    CARGO_ENCODED_RUSTFLAGS="$(encoded_flags "${rustflags[@]}" -Clink-arg=-Wl,--no-insert-timestamp)" \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
        CARGO_TARGET_DIR="$target_dir" \
        cargo build --quiet --release --target "$triple" "${build_args[@]}"
    mkdir -p "$out/win64"
    for entry in "${entries[@]}"; do
        local id="${entry%% *}" crate="${entry#* }"
        # strip: the debug sections hold nothing a user needs (and mingw's ld leaves COFF
        # symbol tables behind).
        x86_64-w64-mingw32-strip -o "$out/win64/$id.dll" \
            "$target_dir/$triple/release/${crate//-/_}.dll"
    done
    step_done
}

# --- macOS -----------------------------------------------------------------------------------
# Linked by Debian's ld64.lld through scripts/ld64_cc.sh (zig's Mach-O linker ignores rustc's
# exported-symbols list and exports ~1,900 std symbols): exports exactly the fmi2/fmi3 set, the
# install name <ID>.dylib, and on arm64 the linker's own ad-hoc signature, valid as nothing
# edits the file afterwards (llvm-lipo only places the slices side by side). libSystem's stub
# comes from zig's bundled darwin libc (the venv's ziglang wheel).
build_macos() {
    local arch triple min sdk="$tc/macos-sdk" zig_darwin names=""
    zig_darwin="$("$venv/bin/python" -c 'import ziglang, os; print(os.path.join(os.path.dirname(ziglang.__file__), "lib", "libc", "darwin"))')"
    mkdir -p "$sdk/usr/lib"
    cp "$zig_darwin/libSystem.tbd" "$sdk/usr/lib/libSystem.tbd"
    ln -sf libSystem.tbd "$sdk/usr/lib/libc.tbd"
    ln -sf libSystem.tbd "$sdk/usr/lib/libm.tbd"
    for entry in "${entries[@]}"; do
        local id="${entry%% *}" crate="${entry#* }"
        names+="lib${crate//-/_}.dylib=$id.dylib "
    done
    for arch in x86_64 aarch64; do
        triple="$arch-apple-darwin"
        if [ "$arch" = aarch64 ]; then min=11.0; else min=10.13; fi
        step "macos: cargo build --target $triple (ld64.lld, minimum macOS $min)"
        local upper="${triple//-/_}"
        env MACOSX_DEPLOYMENT_TARGET="$min" SDKROOT="$sdk" SEATVIB_MACOS_SDK="$sdk" \
            SEATVIB_INSTALL_NAMES="$names" \
            "CARGO_TARGET_${upper^^}_LINKER=$root/scripts/ld64_cc.sh" \
            CARGO_ENCODED_RUSTFLAGS="$(encoded_flags "${rustflags[@]}")" \
            CARGO_TARGET_DIR="$target_dir" \
            cargo build --quiet --release --target "$triple" "${build_args[@]}"
        mkdir -p "$out/$arch-darwin"
        for entry in "${entries[@]}"; do
            local id="${entry%% *}" crate="${entry#* }"
            cp "$target_dir/$triple/release/lib${crate//-/_}.dylib" "$out/$arch-darwin/$id.dylib"
        done
        step_done
    done
    step "macos: universal darwin64 dylibs (llvm-lipo)"
    mkdir -p "$out/darwin64"
    for entry in "${entries[@]}"; do
        local id="${entry%% *}"
        llvm-lipo -create "$out/x86_64-darwin/$id.dylib" "$out/aarch64-darwin/$id.dylib" \
            -output "$out/darwin64/$id.dylib"
    done
    step_done
}

# --- aarch64 Linux (the qemu-user numerics test) ---------------------------------------------
build_aarch64_linux() {
    local triple=aarch64-unknown-linux-gnu
    step "aarch64-linux: cargo zigbuild --target $triple.2.17"
    CARGO_ENCODED_RUSTFLAGS="$(encoded_flags "${rustflags[@]}")" \
        CARGO_TARGET_DIR="$target_dir" \
        cargo zigbuild --quiet --release --target "$triple.2.17" "${build_args[@]}"
    mkdir -p "$out/aarch64-linux"
    for entry in "${entries[@]}"; do
        local id="${entry%% *}" crate="${entry#* }"
        cp "$target_dir/$triple/release/lib${crate//-/_}.so" "$out/aarch64-linux/$id.so"
    done
    step_done
}

for part in "${parts[@]}"; do
    case "$part" in
        windows) build_windows ;;
        macos) build_macos ;;
        aarch64-linux) build_aarch64_linux ;;
        *) echo "build_cross: unknown part $part (windows, macos, aarch64-linux)" >&2; exit 2 ;;
    esac
done
