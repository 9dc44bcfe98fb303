#!/bin/bash
# The executable under mpirun -np 2 equals the serial run to solver
# tolerance: every column of capsule.csv (D_xy, theta, L, B, W, V/V0,
# centroid, tensions, tracked node) agrees to 1e-8 relative to the column's
# scale, and both runs wrote the same files.
# Usage: run_mpi_test.sh CAPSULE_FT MPIEXEC WORK_DIR
set -euo pipefail
exe=$1 mpiexec=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
for run in serial parallel; do
  sed "s#OUTPUT#$work/$run#" "$here/data/short_shear.prm" > "$work/$run.prm"
done
"$exe" "$work/serial.prm" > "$work/serial.log"
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$exe" \
  "$work/parallel.prm" > "$work/parallel.log"
diff <(cd "$work/serial" && ls) <(cd "$work/parallel" && ls)
awk -F, '
  FNR == 1 { next }
  NR == FNR { for (c = 1; c <= NF; ++c) a[FNR, c] = $c; rows = FNR; next }
  { for (c = 1; c <= NF; ++c) {
      d = a[FNR, c] - $c; if (d < 0) d = -d
      s = a[FNR, c]; if (s < 0) s = -s; if (s < 1) s = 1
      if (d / s > worst) worst = d / s } ; n = FNR }
  END {
    if (n != rows || n < 10) { print "row count differs or too small: " rows " vs " n; exit 1 }
    printf "%d rows, largest relative difference %.3g\n", n, worst
    exit (worst < 1e-8 ? 0 : 1) }' \
  "$work/serial/capsule.csv" "$work/parallel/capsule.csv"
