#!/usr/bin/env bash
# README command 1: build, run the default case prm/quickstart.prm, and show
# its results (table on screen, plot in results/quickstart/deformation.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir="${CAPSULE_BUILD_DIR:-build}"
"$build_dir"/capsule-ft prm/quickstart.prm
# Debian's python3 has python3-matplotlib; a pyenv python3 earlier on PATH may not.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" scripts/plot_deformation.py results/quickstart || true
echo "Open results/quickstart/membrane.pvd in ParaView for the tension maps."
