#!/usr/bin/env bash
# The whole NH lambda = 1 sweep in Stokes flow, extrapolated (issue 30's
# goal: under an hour on two cores, an error bar <= 1%; doc/validation.md):
# eps 0.0375, 0.075, 0.15, 0.3, 0.6 at h = 10R/64 and 10R/96 in the
# 10R x 20R x 10R box (benchmarks/study/nh_sweep.runs), and at the two
# smallest eps, whose finest grids buckle without bending, also 64, 96 and
# 128 cells with a small bending modulus E_b = 0.002 to t = 4; two runs at a
# time on one rank each, longest first. Then benchmarks/study/nh_sweep_fit.py
# prints D_xy at h -> 0 and in the unbounded problem with error bars from
# the two grids, benchmarks/study/bending_limit_fit.py the two smallest eps
# through the bending route (three grids, E_b's effect divided out), and
# the wall time of the whole. Runs already in the store are kept (delete
# them to time the sweep again).
# Usage: benchmarks/nh_sweep.sh [STORE]   (default results/nh_sweep)
# Environment: CAPSULE_RUNS runs at a time (default 2), CAPSULE_FT an
# executable instead of building build/capsule-ft.
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmarks/common.sh
store=$(realpath -m "${1:-results/nh_sweep}")
mkdir -p "$store"
export CAPSULE_RUNS=${CAPSULE_RUNS:-2}
one() {
  python3 benchmarks/study/run.py benchmarks/study/nh_sweep.runs "$store" \
    --exe "$exe" --only "$1" > "$store/$1.log" 2>&1
}
start=$(date +%s)
run_parallel one ns_e0.0375_96 ns_e0.075_128_eb0.002 ns_e0.0375_128_eb0.002 \
  ns_e0.075_96 ns_e0.075_96_eb0.002 ns_e0.0375_96_eb0.002 ns_e0.0375_64 \
  ns_e0.15_96 ns_e0.075_64 ns_e0.6_96 ns_e0.3_96 ns_e0.075_64_eb0.002 \
  ns_e0.0375_64_eb0.002 ns_e0.15_64 ns_e0.3_64 ns_e0.6_64
echo "sweep: $(( ($(date +%s) - start) / 60 )) min wall time, $CAPSULE_RUNS runs at a time"
cd benchmarks/study
python3 nh_sweep_fit.py "$store" \
  --x-period ../../doc/benchmarks/x_period ../../doc/benchmarks/stokes_grid \
  --check ../../doc/benchmarks/stokes_grid
python3 bending_limit_fit.py "$store" --cells 64 96 128 \
  --x-period ../../doc/benchmarks/nh_sweep
