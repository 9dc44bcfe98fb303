#!/usr/bin/env bash
# README command 1: build, run the default case prm/quickstart.prm (a capsule
# in shear) on 2 MPI ranks, and show its results: the log on screen, the
# summary, and the plot results/quickstart/capsule.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir="${CAPSULE_BUILD_DIR:-build}"
mpirun --allow-run-as-root --oversubscribe -np 2 \
  "$build_dir"/capsule-ft prm/quickstart.prm
# Debian's python3 has python3-matplotlib; a pyenv python3 earlier on PATH may not.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" scripts/plot_capsule.py results/quickstart || true
echo "Open results/quickstart/membrane.pvd (membrane tensions) and fluid.xdmf (velocity, pressure, indicator) in ParaView."
