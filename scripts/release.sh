#!/usr/bin/env bash
# The release bundle: dist/seatvib-<version>/ with the four shipped .fmu (FMI 2.0; glibc 2.17
# Linux binaries, reproducible archives), each with its OSP-IS <ID>_OspModelDescription.xml next to it
# (as build/fmus has it), their FMI 3.0 archives in fmi3/ (the same binaries), the .ssp files of the
# coupled systems (seatvib ssp), their OspSystemStructure.xml (seatvib osp:
# osp/<vehicle>/OspSystemStructure.xml, the FMU sources ../../<ID>.fmu), a short user README
# (scripts/release/README.md), the Python wheel seatvib-<version>-py3-none-<platform>.whl (the
# package with its data and these FMI 2.0 and 3.0 archives, built by the in-tree backend
# python/backend/seatvib_backend.py; <platform> manylinux2014_x86_64 while the archives hold Linux
# binaries only, any once every archive carries Linux, Windows and macOS ones) and SHA256SUMS.
#
#   bash scripts/release.sh          -> dist/seatvib-<version>/ (dist/ is git-ignored)
#
# <version> is [workspace.package] version of Cargo.toml (the FMUs' `version` and
# `generationTool` carry the same). Steps: setup, build_fmus.sh, the ELF check of the shipped
# binaries (fmu-elf-check: a release never ships a binary that breaks the rules), the SSPs, the
# README, SHA256SUMS.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
version="$(sed -n '/^\[workspace.package\]/,/^\[/ s/^version *= *"\(.*\)"/\1/p' Cargo.toml)"
if [ -z "$version" ]; then
    echo "release: no [workspace.package] version in Cargo.toml" >&2
    exit 1
fi
out="$ROOT/dist/seatvib-$version"

bash scripts/setup.sh
bash scripts/build_fmus.sh --cross
cargo run --quiet -p seatvib-elf-check --bin fmu-elf-check -- build/fmus build/fmus/fmi3

rm -rf "$out"
mkdir -p "$out/ssp" "$out/fmi3"
mapfile -t ids < <(awk '!/^#/ && $4 == "shipped" { print $1 }' modelDescription/fmus.txt)
for id in "${ids[@]}"; do
    cp "build/fmus/$id.fmu" "build/fmus/${id}_OspModelDescription.xml" "$out/"
    cp "build/fmus/fmi3/$id.fmu" "$out/fmi3/"
done
.venv/bin/seatvib ssp --fmu-dir build/fmus --out "$out/ssp"
# written against the bundle's own FMUs, so the relative sources point into the bundle
.venv/bin/seatvib osp --fmu-dir "$out" --out "$out/osp"
sed "s/@VERSION@/$version/g" scripts/release/README.md >"$out/README.md"
# the wheel, from the same build/fmus (the backend refuses if an FMU is missing)
SEATVIB_WHEEL_FMUS="$ROOT/build/fmus" .venv/bin/python -m pip wheel --disable-pip-version-check --no-input -q \
    --no-deps --no-build-isolation --wheel-dir "$out" "$ROOT"
wheels=("$out"/seatvib-"$version"-*.whl)
if [ "${#wheels[@]}" -ne 1 ] || [ ! -f "${wheels[0]}" ]; then
    echo "release: expected one seatvib-$version-*.whl in $out" >&2
    exit 1
fi
# and beside the bundle, where `pip install dist/seatvib-*.whl` finds it
rm -f "$ROOT"/dist/seatvib-*.whl
cp "${wheels[0]}" "$ROOT/dist/"
(cd "$out" && find . -type f ! -name SHA256SUMS -printf '%P\n' | LC_ALL=C sort | xargs sha256sum >SHA256SUMS)

echo "release: $out"
echo "wheel:   $ROOT/dist/$(basename "${wheels[0]}")"
(cd "$out" && cat SHA256SUMS)
