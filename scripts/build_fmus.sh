#!/usr/bin/env bash
# Builds the seatvib FMUs and packages them as FMI 2.0 and FMI 3.0 (CS + ME) archives.
#
#   scripts/build_fmus.sh            -> build/fmus/<ModelIdentifier>.fmu (FMI 2.0) and
#                                       build/fmus/fmi3/<ModelIdentifier>.fmu (FMI 3.0), shipped
#   scripts/build_fmus.sh --native   -> build/fmus-native/[fmi3/]<ModelIdentifier>.fmu (comparison only)
#
# Both archives of an FMU hold the same shared library (one build, one ELF check): it exports
# the fmi2* and the fmi3* functions.
#
# The FMUs are those of modelDescription/fmus.txt (the one list), read through
# `seatvib-fmu list --crates` (the shipped ones) and `seatvib-fmu list --crates --test` (the
# test-only ones, e.g. tests/power-bond-vehicle: into build/test-fmus/<ID>.fmu, FMI 2.0 only,
# build/test-fmus-native/ with --native). Each is packaged by its crate's own entry,
# `cargo run -p <crate> --example package -- package ...` (the packager links no FMU).
#
# Shipped build (default): the FMU crates (each a cdylib) are built by cargo-zigbuild for the
# target x86_64-unknown-linux-gnu.2.17, so the binaries run on glibc >= 2.17 (RHEL/CentOS 7 and
# later, the manylinux2014 baseline); zig and cargo-zigbuild come pinned from scripts/setup.sh
# (.venv). The libraries land in target/x86_64-unknown-linux-gnu/release/lib<crate>.so; their
# rustc flags remap the checkout and the cargo registry paths (--remap-path-prefix), so no path
# of this machine ends up in a binary. Then each FMU crate's package entry
# (examples/package.rs over seatvib_model_description::entry) zips modelDescription.xml (rendered from the crate's variable
# table), binaries/linux64/<ModelIdentifier>.so and documentation/index.html, and
# scripts/doc_plots.py (with .venv/bin/python) simulates each FMU with its default parameters and
# adds documentation/reference_run.png, the plot index.html shows. The entry also
# writes the FMU's OSP-IS variable groups next to it, build/fmus/<ModelIdentifier>_OspModelDescription.xml
# (where libcosim looks for it; the committed copy is modelDescription/<ID>_OspModelDescription.xml).
# build/ is git-ignored.
#
# --native: the same FMUs built by plain `cargo build --release` against this machine's glibc
# (target/release), packaged into build/fmus-native/ without the plot: what the tests and the
# benchmark compare the shipped binaries with. Never shipped.
#
# Reproducible: SOURCE_DATE_EPOCH (default: the commit time, `git log -1 --format=%ct`, when
# this is a git checkout) stamps generationDateAndTime and every zip entry; the same commit gives
# byte-identical .fmu files from any checkout path (scripts/check_reproducible.sh tests it).
#
# Environment: CARGO_TARGET_DIR is honoured; SEATVIB_VENV (default <checkout>/.venv) is the venv
# with zig, cargo-zigbuild, fmpy and matplotlib.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mode=portable
# --cross (or SEATVIB_CROSS=1): the shipped archives also carry the Windows and macOS binaries
# of scripts/build_cross.sh (binaries/win64 + darwin64, FMI 3.0 x86_64-windows, x86_64-darwin,
# aarch64-darwin); the toolchain comes from scripts/setup_cross.sh.
cross="${SEATVIB_CROSS:-0}"
case "${1:-}" in
    "") ;;
    --native) mode=native ;;
    --cross) cross=1 ;;
    *) echo "usage: scripts/build_fmus.sh [--native | --cross]" >&2; exit 2 ;;
esac
target_dir="${CARGO_TARGET_DIR:-$root/target}"
venv="${SEATVIB_VENV:-$root/.venv}"
triple=x86_64-unknown-linux-gnu
glibc=2.17

if [ -z "${SOURCE_DATE_EPOCH:-}" ] && git -C "$root" rev-parse --git-dir >/dev/null 2>&1; then
    SOURCE_DATE_EPOCH="$(git -C "$root" log -1 --format=%ct)"
fi
if [ -n "${SOURCE_DATE_EPOCH:-}" ]; then
    export SOURCE_DATE_EPOCH
fi

# The list tool (a host tool, dev profile: the same artefacts as `cargo test` builds) and the
# lists of FMUs: shipped and test-only.
cargo build --quiet -p seatvib-model-description --bin seatvib-fmu
fmu_tool="$target_dir/debug/seatvib-fmu"
mapfile -t entries < <("$fmu_tool" list --crates)
mapfile -t test_entries < <("$fmu_tool" list --crates --test)
if [ "${#entries[@]}" -eq 0 ]; then
    echo "build_fmus: seatvib-fmu list --crates printed no FMU" >&2
    exit 1
fi
build_args=()
for entry in "${entries[@]}" "${test_entries[@]}"; do
    build_args+=(-p "${entry#* }")
done

# The package entry of an FMU crate (dev profile, a host tool like the list tool).
package_fmu() {
    local crate="$1"
    shift
    cargo run --quiet -p "$crate" --example package -- package "$@"
}

if [ "$mode" = portable ]; then
    out="$root/build/fmus"
    lib_dir="$target_dir/$triple/release"
    if [ ! -x "$venv/bin/cargo-zigbuild" ]; then
        echo "build_fmus: $venv/bin/cargo-zigbuild missing: run bash scripts/setup.sh first" >&2
        exit 1
    fi
    # cargo-zigbuild runs zig as `python3 -m ziglang` from the venv.
    export PATH="$venv/bin:$PATH"
    cargo_home="${CARGO_HOME:-$HOME/.cargo}"
    # Only the target artefacts get these flags (with --target, cargo does not pass RUSTFLAGS to
    # build scripts), so the host tools and the native build are not rebuilt by them.
    rustflags=(
        "--remap-path-prefix=$root=/seatvib"
        "--remap-path-prefix=$cargo_home=/cargo"
    )
    encoded="$(IFS=$'\x1f'; printf '%s' "${rustflags[*]}")"
    CARGO_ENCODED_RUSTFLAGS="$encoded" \
        cargo zigbuild --release --target "$triple.$glibc" "${build_args[@]}"
else
    out="$root/build/fmus-native"
    lib_dir="$target_dir/release"
    cargo build --release "${build_args[@]}"
fi

cross_args2=()
cross_args3=()
if [ "$mode" = portable ] && [ "$cross" = 1 ]; then
    bash "$root/scripts/build_cross.sh" windows macos
fi
mkdir -p "$out"
fmu_files=()
fmu3_files=()
for entry in "${entries[@]}"; do
    id="${entry%% *}"
    crate="${entry#* }"
    if [ "$mode" = portable ] && [ "$cross" = 1 ]; then
        c="$root/build/cross"
        cross_args2=(--add-binary "win64=$c/win64/$id.dll" --add-binary "darwin64=$c/darwin64/$id.dylib")
        cross_args3=(--add-binary "x86_64-windows=$c/win64/$id.dll"
            --add-binary "x86_64-darwin=$c/x86_64-darwin/$id.dylib"
            --add-binary "aarch64-darwin=$c/aarch64-darwin/$id.dylib")
    fi
    package_fmu "$crate" --lib "$lib_dir/lib${crate//-/_}.so" --out "$out" "${cross_args2[@]}"
    fmu_files+=("$out/$id.fmu")
    # The FMI 3.0 archive of the same library (it exports the fmi2 and the fmi3 functions).
    package_fmu "$crate" --fmi 3 --lib "$lib_dir/lib${crate//-/_}.so" --out "$out/fmi3" \
        "${cross_args3[@]}"
    fmu3_files+=("$out/fmi3/$id.fmu")
done

# The test-only FMUs: the same build (portable or native), FMI 2.0 archives only.
if [ "$mode" = portable ]; then
    test_out="$root/build/test-fmus"
else
    test_out="$root/build/test-fmus-native"
fi
for entry in "${test_entries[@]}"; do
    crate="${entry#* }"
    package_fmu "$crate" --lib "$lib_dir/lib${crate//-/_}.so" --out "$test_out"
done

if [ "$mode" = native ]; then
    exit 0
fi
# The reference-run plot of each documentation page (needs fmpy and matplotlib from the venv).
py="$venv/bin/python"
if [ -x "$py" ]; then
    "$py" "$root/scripts/doc_plots.py" "${fmu_files[@]}"
    # The FMI 3.0 archives get the same plot (the same binary and model), copied from the FMI
    # 2.0 archive with doc_plots' own deterministic member insertion.
    "$py" - "${fmu_files[@]}" <<'PY'
import sys, zipfile
from pathlib import Path
sys.path.insert(0, str(Path("scripts").resolve()))
import doc_plots
for fmu2 in map(Path, sys.argv[1:]):
    with zipfile.ZipFile(fmu2) as z:
        if doc_plots.MEMBER not in z.namelist():
            continue
        png = z.read(doc_plots.MEMBER)
    doc_plots.add_member(fmu2.parent / "fmi3" / fmu2.name, png)
PY
else
    echo "warning: $py not found: documentation/reference_run.png was NOT added to the FMUs" \
        "(their documentation/index.html shows a missing image); run scripts/setup.sh, then" \
        "scripts/build_fmus.sh again" >&2
fi
