#!/usr/bin/env bash
# Sets up the cross-compilation toolchain of the Windows, macOS and aarch64-Linux binaries, from
# Debian's packages and the crate registry only, into the toolchain cache TC
# (~/.cache/seatvib/toolchains; below, .toolchains/ stands for it):
#
#   .toolchains/rust-web/          Debian's rustc-web + cargo-web + libstd-rust-web + rust-web-src
#                                  (apt-get download + dpkg-deb -x: they conflict with rustup's
#                                  packages, so they are never installed system-wide)
#   .toolchains/bin/               rustc, cargo wrappers (the compiler's librustc_driver lives in
#                                  the extracted tree), rust-objcopy, llvm-lipo, ... (symlinks)
#   .toolchains/sysroot/           the standard library of every cross target, built ONCE from
#                                  rust-web-src (-Zbuild-std) and then reused through --sysroot
#                                  by every build (also the reproducibility check's second build)
#   .toolchains/VERSION            the rustc-web version in use (printed by every cross build)
#
# System packages (apt-get install): libllvm22 (the compiler's LLVM), lld-22 (ld64.lld, the macOS
# linker: scripts/ld64_cc.sh), gcc-mingw-w64-x86-64 (the
# Windows linker), libgit2-1.5 (cargo-web), wine + wine64 (the Windows tests), qemu-user +
# libc6-arm64-cross (the aarch64 tests: the master runs on the aarch64 glibc), llvm
# (llvm-lipo, llvm-objcopy, llvm-install-name-tool for the macOS dylibs).
#
# Debian's security suite serves only its newest rustc-web: the version got is checked against
# RUST_WEB_EXPECTED (the one the README records) and a different one is reported loudly (the
# build goes on with it). Idempotent: nothing is downloaded or rebuilt when present and current.
#
#   bash scripts/setup_cross.sh            (called by scripts/setup.sh; ~8-10 min cold on 2 cores)
#
# Environment: SEATVIB_TOOLCHAINS (default ${XDG_CACHE_HOME:-~/.cache}/seatvib/toolchains),
# SEATVIB_CROSS_TARGETS.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# A per-user cache shared by every checkout of this machine, like pip's and cargo's: nothing in
# it depends on the checkout (the sysroots remap every path), so a second clone, the
# reproducibility check's copy and CI reuse it instead of building the standard libraries again.
TC="${SEATVIB_TOOLCHAINS:-${XDG_CACHE_HOME:-$HOME/.cache}/seatvib/toolchains}"
# The rustc-web version the README's compiler record names.
RUST_WEB_EXPECTED="1.96.0+dfsg1-1~deb12u2"
# Every cross target whose standard library goes into the shared sysroot.
# SEATVIB_CROSS_TARGETS (space-separated) limits them, e.g. without aarch64-unknown-linux-gnu
# (only the qemu-user test needs it) to save its ~2-4 min cold.
read -r -a CROSS_TARGETS <<<"${SEATVIB_CROSS_TARGETS:-x86_64-pc-windows-gnu x86_64-apple-darwin aarch64-apple-darwin aarch64-unknown-linux-gnu}"
# Minimum macOS versions (LC_BUILD_VERSION minos) of the dylibs: Big Sur for arm64 (the first
# macOS on Apple Silicon), High Sierra for x86_64.
export SEATVIB_MACOS_MIN_AARCH64=11.0 SEATVIB_MACOS_MIN_X86_64=10.13

log() { printf '[setup-cross] %s\n' "$*"; }

# --- Debian system packages ------------------------------------------------------------------
APT_PACKAGES=(libllvm22 lld-22 libgit2-1.5 gcc-mingw-w64-x86-64 wine wine64 qemu-user libc6-arm64-cross llvm)
missing=()
for pkg in "${APT_PACKAGES[@]}"; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if [ "${#missing[@]}" -gt 0 ]; then
    if [ "$(id -u)" -ne 0 ]; then
        log "ERROR: not root; install by hand: sudo apt-get install -y ${missing[*]}" >&2
        exit 1
    fi
    log "installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y --no-install-recommends "${missing[@]}" >/dev/null ||
        { apt-get update >/dev/null && apt-get install -y --no-install-recommends "${missing[@]}" >/dev/null; }
fi
log "Debian packages: $(dpkg-query -W -f '${Package} ${Version}, ' "${APT_PACKAGES[@]}")"

# --- Debian's rustc-web, extracted ----------------------------------------------------------
candidate="$(apt-cache policy rustc-web | awk '/Candidate:/ { print $2 }')"
if [ -z "$candidate" ] || [ "$candidate" = "(none)" ]; then
    apt-get update >/dev/null
    candidate="$(apt-cache policy rustc-web | awk '/Candidate:/ { print $2 }')"
fi
# The runtime std package is named by the minor version (libstd-rust-web-1.96): take the one
# libstd-rust-web-dev depends on, so a newer rustc-web still finds its own.
std_runtime="$(apt-cache depends "libstd-rust-web-dev=$candidate" 2>/dev/null |
    awk '/Depends: libstd-rust-web-1/ { print $2; exit }')"
RUST_DEBS=(rustc-web cargo-web libstd-rust-web-dev "${std_runtime:-libstd-rust-web-1.96}" rust-web-src)
if [ "$candidate" != "$RUST_WEB_EXPECTED" ]; then
    log "NOTE: Debian serves rustc-web $candidate, the README records $RUST_WEB_EXPECTED:" \
        "the cross binaries will be built by $candidate (update the record if it passes)"
fi
have="$(cat "$TC/VERSION" 2>/dev/null || true)"
if [ "$have" != "$candidate" ]; then
    log "fetching rustc-web $candidate (${RUST_DEBS[*]})"
    rm -rf "$TC/rust-web" "$TC/debs" "$TC/sysroot" "$TC/VERSION"
    mkdir -p "$TC/debs" "$TC/rust-web"
    # libstd-rust-web-1.96 is versioned by name: take the one rustc-web's std depends on.
    (cd "$TC/debs" && apt-get download "${RUST_DEBS[@]/%/=$candidate}" 2>/dev/null) ||
        (cd "$TC/debs" && apt-get download "${RUST_DEBS[@]}")
    for deb in "$TC"/debs/*.deb; do
        dpkg-deb -x "$deb" "$TC/rust-web"
    done
    rm -rf "$TC/debs"
    echo "$candidate" >"$TC/VERSION"
fi

# Wrappers: the compiler finds its librustc_driver in the extracted tree.
mkdir -p "$TC/bin"
for tool in rustc cargo rustdoc; do
    cat >"$TC/bin/$tool" <<EOF
#!/bin/sh
LD_LIBRARY_PATH="$TC/rust-web/usr/lib/x86_64-linux-gnu\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}" exec "$TC/rust-web/usr/bin/$tool" "\$@"
EOF
    chmod +x "$TC/bin/$tool"
done
# cargo-zigbuild's macOS path runs rust-objcopy; the dylibs are finished with Debian's LLVM.
ln -sf "$(command -v llvm-objcopy)" "$TC/bin/rust-objcopy"
for tool in lipo install-name-tool otool nm objcopy readobj; do
    ln -sf "$(ls /usr/bin/llvm-$tool-[0-9]* | sort -V | tail -n 1)" "$TC/bin/llvm-$tool"
done
rustc_version="$("$TC/bin/rustc" --version)"
log "cross compiler: $rustc_version (Debian rustc-web $candidate), $("$TC/bin/cargo" --version)"

# --- The standard library of each cross target, built once ----------------------------------
# A library crate with no code and the workspace's release profile (opt-level 3, unwinding
# panics) builds std with -Zbuild-std; its rlibs are then copied into the sysroot. The std
# source and the registry paths are remapped, so no path of this machine reaches a binary.
src="$(ls -d "$TC"/rust-web/usr/src/rustc-* | head -n 1)"
cargo_home="${CARGO_HOME:-$HOME/.cargo}"
std_version="$(basename "$src")"
std_rustflags=(
    "--remap-path-prefix=$TC=/toolchain"
    "--remap-path-prefix=$cargo_home=/cargo"
    "--remap-path-prefix=$TC/rust-web/usr/lib/rustlib/src/rust=/rustc/$std_version"
    "--remap-path-prefix=$src=/rustc/$std_version"
    # The FMU crates are linked with thin LTO: the std rlibs carry bitcode for it.
    "-Cembed-bitcode=yes"
)
std_stamp_want="$(printf '%s\n' "$candidate" "${std_rustflags[@]}" "$SEATVIB_MACOS_MIN_AARCH64" "$SEATVIB_MACOS_MIN_X86_64" | sha256sum | cut -c1-16)"
build_dir="$TC/sysroot-build"
mkdir -p "$build_dir/src"
cat >"$build_dir/Cargo.toml" <<'EOF'
[package]
name = "seatvib-sysroot"
version = "0.0.0"
edition = "2021"
publish = false

[workspace]

[lib]
path = "src/lib.rs"

[profile.release]
panic = "unwind"
opt-level = 3
debug = false
EOF
echo '#![no_std]' >"$build_dir/src/lib.rs"
for target in "${CROSS_TARGETS[@]}"; do
    dest="$TC/sysroot/lib/rustlib/$target/lib"
    if [ "$(cat "$dest/.stamp" 2>/dev/null || true)" = "$std_stamp_want" ]; then
        log "sysroot $target: present"
        continue
    fi
    start=$(date +%s)
    rm -rf "$dest"
    encoded="$(IFS=$'\x1f'; printf '%s' "${std_rustflags[*]}")"
    (cd "$build_dir" && env RUSTC="$TC/bin/rustc" RUSTC_BOOTSTRAP=1 \
        CARGO_ENCODED_RUSTFLAGS="$encoded" CARGO_TARGET_DIR="$build_dir/target" \
        MACOSX_DEPLOYMENT_TARGET="$([ "$target" = aarch64-apple-darwin ] && echo "$SEATVIB_MACOS_MIN_AARCH64" || echo "$SEATVIB_MACOS_MIN_X86_64")" \
        "$TC/bin/cargo" build --quiet --release --target "$target" \
        -Zbuild-std=std,panic_abort,panic_unwind)
    mkdir -p "$dest"
    find "$build_dir/target/$target/release/deps" -name '*.rlib' ! -name 'libseatvib_sysroot-*' \
        -exec cp {} "$dest/" \;
    echo "$std_stamp_want" >"$dest/.stamp"
    log "sysroot $target: built in $(( $(date +%s) - start )) s ($(ls "$dest"/*.rlib | wc -l) rlibs)"
done
rm -rf "$build_dir/target"
log "cross toolchain ready: $TC"
