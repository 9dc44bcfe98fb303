#!/usr/bin/env bash
# README command 2: build and run every test (labels unit, regression, mpi).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir="${CAPSULE_BUILD_DIR:-build}"
cd "$build_dir"
ctest --output-on-failure -j "${CAPSULE_JOBS:-2}" "$@"
