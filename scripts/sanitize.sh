#!/usr/bin/env bash
# Builds CapsuleFT with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/ (or $CAPSULE_SANITIZE_DIR) and runs the unit tests and the
# malformed-input corpus under them (ctest -L unit, -R malformed_inputs).
# Any report fails the run: UBSan does not recover, ASan stops at the first
# error. Leak detection is off: every test executable, even one that builds
# no CapsuleFT object, reports the same 3347 allocations (117 kB) at exit,
# made by the static initializers of Trilinos (Stokhos) and by Open MPI
# components that are unloaded before LeakSanitizer can name them, so no
# suppression file can tell them from a leak of ours.
# Takes about 50 minutes on 2 cores. Result: doc/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
dir="${CAPSULE_SANITIZE_DIR:-build-sanitize}"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCAPSULE_SANITIZE=ON
cmake --build "$dir" -j "${CAPSULE_JOBS:-2}"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$dir"
ctest -L unit --output-on-failure -j 2 --timeout 1500
ctest -R malformed_inputs --output-on-failure --timeout 1500
