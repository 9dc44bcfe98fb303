#!/usr/bin/env bash
# Builds CapsuleFT with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/ (or $CAPSULE_SANITIZE_DIR) and runs the unit tests and the
# malformed-input corpus under them (ctest -L unit, -R malformed_inputs). Any report fails the
# run: UBSan does not recover, ASan stops at the first error. Leaks inside
# Open MPI, hwloc and PMIx (allocated once at MPI_Init, never freed) are
# suppressed by scripts/lsan.supp; leaks in CapsuleFT are not.
# Takes about 25 minutes on 2 cores. Result: doc/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
dir="${CAPSULE_SANITIZE_DIR:-build-sanitize}"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCAPSULE_SANITIZE=ON
cmake --build "$dir" -j "${CAPSULE_JOBS:-2}"
export ASAN_OPTIONS="abort_on_error=0:halt_on_error=1:detect_leaks=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$dir"
ctest -L unit --output-on-failure -j 2 --timeout 1500
ctest -R malformed_inputs --output-on-failure --timeout 1500
