#!/usr/bin/env bash
# The peer venv .venv-peer for the exposure tests (tests/python/test_exposure_peer.py): CPython
# 3.13 with phonometry 4.0.0rc1 (MIT, PyPI; its vibration/human modules implement Directive
# 2002/44/EC A(8) and ISO 2631-5:2018; the pre-release is the first with them), numpy and scipy.
# The tests run phonometry there in a subprocess and compare it with seatvib.exposure.
# Finds python3.13 on PATH, else under pyenv (~/.pyenv/versions/3.13.*); PYTHON313 overrides.
# Without it, prints why and exits 1 (the peer tests then fail with the same message).
# Idempotent: pip runs only when the pins below change. `--check`: only report which Python 3.13
# it would use (exit 1 with the reason when there is none); the peer tests quote it on failure.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv-peer"
STAMP="$VENV/.peer.pins"
# numpy and scipy pinned to the oldest releases phonometry 4.0.0rc1 accepts (unpinned they would come
# as pre-releases under the --pre that phonometry needs).
PINS=("phonometry==4.0.0rc1" "numpy==2.5.2" "scipy==1.18.1")

log() { printf '[setup-peer] %s\n' "$*"; }

works() { "$1" -c 'import sys; assert sys.version_info[:2] >= (3, 13)' >/dev/null 2>&1; }
py=""
# PATH's python3.13 may be a pyenv shim that refuses when 3.13 is not the selected version, so
# each candidate is tried, not just found.
for cand in ${PYTHON313:+"$PYTHON313"} "$(command -v python3.13 || true)" \
        "${PYENV_ROOT:-$HOME/.pyenv}"/versions/3.13*/bin/python3.13; do
    if [ -n "$cand" ] && [ -x "$cand" ] && works "$cand"; then py="$cand"; break; fi
done
if [ -z "$py" ]; then
    log "ERROR: no working CPython >= 3.13 found (PYTHON313, python3.13 on PATH, pyenv's versions/3.13*);"
    log "       the peer venv $VENV (phonometry needs Python >= 3.13) is not built and the"
    log "       exposure peer tests will fail. Install Python 3.13 (e.g. pyenv install 3.13) and rerun."
    exit 1
fi

if [ "${1:-}" = --check ]; then
    log "would use $py ($("$py" --version 2>&1)); peer venv $VENV $([ -x "$VENV/bin/python" ] && echo present || echo missing)"
    exit 0
fi

want="${PINS[*]}"
if [ -x "$VENV/bin/python" ] && [ "$(cat "$STAMP" 2>/dev/null || true)" = "$want" ]; then
    log "peer venv up to date: $VENV"
    exit 0
fi
if [ ! -x "$VENV/bin/python" ]; then
    log "creating $VENV with $("$py" --version 2>&1)"
    "$py" -m venv "$VENV"
fi
log "installing ${PINS[*]} into $VENV"
"$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q --pre "${PINS[@]}"
"$VENV/bin/python" -c 'import phonometry, numpy; print("[setup-peer] phonometry", phonometry.__version__, "numpy", numpy.__version__)'
echo "$want" >"$STAMP"
log "peer venv ready: $VENV"
