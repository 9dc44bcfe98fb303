#!/usr/bin/env bash
# README command 1: build, run the default case prm/quickstart.prm (a capsule
# in shear) on 2 MPI ranks, and show its results: the log on screen, the
# summary, and the plot results/quickstart/capsule.png. Running it again
# replaces results/quickstart (--overwrite).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
build_dir="${CAPSULE_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
# Only the executable: scripts/test.sh builds the tests.
cmake --build "$build_dir" --target capsule-ft -j "${CAPSULE_JOBS:-2}"
mpirun --allow-run-as-root --oversubscribe -np 2 \
  "$build_dir"/capsule-ft --overwrite prm/quickstart.prm
# Debian's python3 has python3-matplotlib; a pyenv python3 earlier on PATH may not.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" scripts/plot_capsule.py results/quickstart || true
echo "Open results/quickstart/membrane.pvd (membrane tensions) and fluid.xdmf (velocity, pressure, indicator) in ParaView."
