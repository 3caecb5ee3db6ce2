#!/usr/bin/env bash
# Installs what building and testing seatvib needs on a fresh Debian machine that has Rust and
# CPython 3.11: the Debian packages (libclang-dev, for the `fmi` crate's bindgen) and a Python
# virtual environment at .venv with the exact pins of scripts/requirements.txt, plus the portable
# build's toolchain of scripts/requirements-build.txt (zig from the `ziglang` wheel and
# cargo-zigbuild, both hash-pinned; .venv/bin/cargo-zigbuild, `.venv/bin/python -m ziglang`).
# Then the cross toolchain (scripts/setup_cross.sh: Debian's rustc-web into ~/.cache/seatvib/toolchains)
# and the peer venv .venv-peer (scripts/setup_peer.sh: Python 3.13 with phonometry, for the exposure tests).
# Idempotent: apt runs only for missing packages, pip only when a requirements file changed.
# Environment: PYTHON (default: python3.11, else python3).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

log() { printf '[setup] %s\n' "$*"; }

# --- Debian packages -------------------------------------------------------------------------
# libclang-dev: bindgen of the rust-fmi `fmi` crate (import tests); libtbb12: ecospy's native library.
APT_PACKAGES=(libclang-dev libtbb12)
missing=()
for pkg in "${APT_PACKAGES[@]}"; do
    if ! dpkg -s "$pkg" >/dev/null 2>&1; then
        missing+=("$pkg")
    fi
done
if [ "${#missing[@]}" -eq 0 ]; then
    log "Debian packages present: ${APT_PACKAGES[*]}"
elif ! command -v dpkg >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    log "WARNING: no dpkg/apt-get here; install by hand: ${missing[*]}"
elif [ "$(id -u)" -ne 0 ]; then
    log "WARNING: not root, skipping apt; install by hand: sudo apt-get install -y ${missing[*]}"
else
    log "installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y --no-install-recommends "${missing[@]}"
fi

# --- Cross toolchain (Windows, macOS, aarch64 Linux binaries) ---------------------------------
# Debian's rustc-web and the cross standard libraries, built once into ~/.cache/seatvib/toolchains
# (see the script): ~3 s when present, ~5-10 min cold on 2 cores. SEATVIB_SETUP_CROSS=0 skips it
# (scripts/demo.sh does: the demo runs the Linux binaries only).
if [ "${SEATVIB_SETUP_CROSS:-1}" = 1 ]; then
    bash "$ROOT/scripts/setup_cross.sh"
fi

# --- Peer venv (.venv-peer: Python 3.13 + phonometry, the exposure tests' reference) -----------
# scripts/setup_peer.sh; without a Python 3.13 it says so and setup goes on: the exposure peer
# tests (tests/python/test_exposure_peer.py) then fail with the same message.
if ! bash "$ROOT/scripts/setup_peer.sh"; then
    log "WARNING: the peer venv .venv-peer is missing (see above); the exposure peer tests will fail"
fi

# --- Python virtual environment --------------------------------------------------------------
REQ="$ROOT/scripts/requirements.txt"
REQ_BUILD="$ROOT/scripts/requirements-build.txt"
VENV="$ROOT/.venv"
STAMP="$VENV/.requirements.sha256"

if [ -n "${PYTHON:-}" ]; then
    py="$PYTHON"
elif command -v python3.11 >/dev/null 2>&1; then
    py=python3.11
else
    py=python3
fi

want="$(cat "$REQ" "$REQ_BUILD" "$ROOT/pyproject.toml" | sha256sum | cut -d' ' -f1)"
have="$(cat "$STAMP" 2>/dev/null || true)"
if [ -x "$VENV/bin/python" ] && [ "$want" = "$have" ]; then
    log "venv up to date: $VENV"
    exit 0
fi

if [ ! -x "$VENV/bin/python" ]; then
    log "creating venv $VENV with $("$py" --version 2>&1)"
    "$py" -m venv "$VENV"
fi
log "installing $REQ into $VENV"
"$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q -r "$REQ"
log "installing $REQ_BUILD (zig, cargo-zigbuild) into $VENV"
"$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q --require-hashes \
    --only-binary :all: -r "$REQ_BUILD"
# The project's own Python front (python/src/seatvib, the `seatvib` command), editable: it reads
# its data from python/src/seatvib/data and the FMUs from build/fmus (seatvib.resources). The
# wheel (with the FMUs inside) is scripts/release.sh's, or `pip wheel .` after build_fmus.sh.
"$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q --no-deps --no-build-isolation -e "$ROOT"
# libcosimpy ships a prebuilt libcosimc.so: check that it loads and runs here.
"$VENV/bin/python" - <<'PY'
import fmpy, numpy, scipy, pytest  # noqa: F401
from libcosimpy.CosimExecution import CosimExecution
ex = CosimExecution.from_step_size(1_000_000)
assert ex.num_slaves() == 0
print(f"[setup] fmpy {fmpy.__version__}, numpy {numpy.__version__}, scipy {scipy.__version__}, libcosimpy OK")
PY
# The portable toolchain runs offline here: zig and cargo-zigbuild report their versions.
log "zig $("$VENV/bin/python" -m ziglang version), $("$VENV/bin/cargo-zigbuild" --version)"
echo "$want" >"$STAMP"
log "venv ready: $VENV"
