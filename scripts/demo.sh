#!/usr/bin/env bash
# The README's main command: from a fresh clone, build everything and run the demo.
#
#   bash scripts/demo.sh                          # half car, class-C road at 20 m/s, 30 s
#   bash scripts/demo.sh --vehicle quarter --duration 5 --out build/results
#   bash scripts/demo.sh --vehicle path/to/MyVehicle.fmu   # any seat-port vehicle FMU
#
# Steps: scripts/setup.sh (Debian packages and the pinned .venv), scripts/build_fmus.sh (the
# FMUs into build/fmus), then `seatvib demo` (python/src/seatvib/demo.py; the same as an installed
# wheel's command) with the arguments given here (open loop and closed loop through the vehicle,
# the table on stdout, PNG plots in build/results/).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

start=$(date +%s)
echo "[demo.sh] setup (Debian packages, .venv; the demo needs no cross toolchain) ..."
SEATVIB_SETUP_CROSS=0 bash scripts/setup.sh
echo "[demo.sh] building and packaging the FMUs ..."
bash scripts/build_fmus.sh
echo "[demo.sh] ready after $(( $(date +%s) - start )) s; running the demo ..."
exec .venv/bin/seatvib demo "$@"
