#!/usr/bin/env bash
# Installs what is missing, then configures and builds CapsuleFT in Release
# in build/ (or $CAPSULE_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
build_dir="${CAPSULE_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "${CAPSULE_JOBS:-2}"
