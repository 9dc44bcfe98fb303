#!/usr/bin/env bash
# The dilute limit of the suspension's viscosity (issue 32): one
# Neo-Hookean capsule (2562 nodes) in Stokes shear between walls, in boxes
# L x L x L/2 (periodic x, z; walls at y = +-L/2) for L = 10, 15, 20 at one
# spacing (R/Delta 6.4), for two capillary numbers. Each run's relative
# viscosity from the particle stress and from the walls (rheology.csv,
# means over gamma_dot t in [6, 8]), the intrinsic viscosity
# (mu_r - 1)/phi, and its extrapolation to an unbounded fluid by a fit
# a + b phi over the three boxes (the images' and walls' stresslet
# corrections scale as (R/L)^3, i.e. as phi). Then, at L = 10 and the
# smaller capillary number, the spacing series R/Delta = 6.4, 9.6, 12.8:
# the kernel's smearing makes the capsule act larger than R, and the
# stresslet grows with the third power of its size. Rigid spheres: 5/2.
# Writes doc/benchmarks/intrinsic_viscosity.md.
# Usage: benchmarks/intrinsic_viscosity.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmarks/common.sh
work=$(mktemp -d)
out=doc/benchmarks/intrinsic_viscosity.md
mkdir -p doc/benchmarks
tmp="$out.partial"
{
  echo "# Intrinsic viscosity of a dilute capsule suspension"
  echo
  echo "Written by \`benchmarks/intrinsic_viscosity.sh\` on $(date -u +%Y-%m-%d)."
  echo "One Neo-Hookean capsule, lambda = 1, icosphere level 4, Stokes simple shear,"
  echo "staggered grid, divergence-conforming kernel, Adams-Bashforth 2, dt 5e-3, to"
  echo "gamma_dot t = 8; box L x L x L/2 at R/Delta = 6.4 (the box series), and at"
  echo "L = 10 for R/Delta = 6.4, 9.6, 12.8 (the spacing series); means over t in"
  echo "[6, 8]."
  echo
  echo "| epsilon | L | Delta / R | phi | mu_r (particle stress) | mu_r (walls) | [mu] = (mu_r - 1)/phi | N1/(mu gamma_dot phi) | N2/(mu gamma_dot phi) | steady D_xy |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
} > "$tmp"
fits=""
# run EPS L N: one case with N cells along x; appends its row, sets row.
run() {
  local eps=$1 L=$2 n=$3
    cat > "$work/case.prm" <<PRM
include $PWD/benchmarks/cases/stokes_shear.prm
set Output folder = $work/out
subsection Membrane
  set Capillary number = $eps
end
subsection Fluid
  set Box extent = $L, $L, $((L / 2))
  set Cells      = $n, $n, $((n / 2))
  set End time   = 8
end
subsection Front tracking
  set Averaging window = 0.25
end
PRM
    "$exe" --overwrite "$work/case.prm" > "$work/log"
    row=$(/usr/bin/python3 - "$work/out" "$L" "$eps" "$n" <<'PY'
import sys, numpy as np
folder, L, eps, n = sys.argv[1], float(sys.argv[2]), sys.argv[3], int(sys.argv[4])
r = np.genfromtxt(folder + "/rheology.csv", delimiter=",", skip_header=1)
c = np.genfromtxt(folder + "/capsule.csv", delimiter=",", skip_header=1)
late = r[r[:, 0] >= 6. - 1e-9]
# The summary's volume fraction: the capsule's reference volume over the box.
summary = open(folder + "/summary.txt").read()
phi = float(summary.split(" at phi ")[1].split(",")[0])
mu_s, mu_w = late[:, 1].mean(), late[:, 2].mean()
n1, n2 = late[:, 3].mean(), late[:, 4].mean()
d = c[c[:, 0] >= 6. - 1e-9, 1].mean()
print(f"| {eps} | {L:g} | {L / n / 1.:.4f} | {phi:.5f} | {mu_s:.6f} | {mu_w:.6f} | {(mu_s - 1) / phi:.4f} | {n1 / phi:.4f} | {n2 / phi:.4f} | {d:.4f} |")
print(f"POINT {phi} {(mu_s - 1) / phi}")
PY
)
    echo "$row" | grep -v '^POINT' >> "$tmp"
}
for eps in 0.0375 0.15; do
  points=""
  for L in 10 15 20; do
    run "$eps" "$L" $((L * 64 / 10))
    points="$points $(echo "$row" | awk '/^POINT/ {print $2 "," $3}')"
  done
  fit=$(/usr/bin/python3 -c "
import numpy as np
p = np.array([[float(v) for v in s.split(',')] for s in '$points'.split()])
b, a = np.polyfit(p[:, 0], p[:, 1], 1)
print(f'epsilon $eps: [mu] -> {a:.4f} + {b:.1f} phi (fit over the three boxes; unbounded limit {a:.4f})')")
  fits="$fits\n- $fit"
done
# The spacing series at L = 10.
spacing=""
for n in 64 96 128; do
  run 0.0375 10 "$n"
  spacing="$spacing $(echo "$row" | awk -v h="$(awk -v n="$n" 'BEGIN {print 10 / n}')" '/^POINT/ {print h "," $3}')"
done
fit=$(/usr/bin/python3 -c "
import numpy as np
p = np.array([[float(v) for v in s.split(',')] for s in '$spacing'.split()])
b, a = np.polyfit(p[:, 0], p[:, 1], 1)
c, bq, aq = np.polyfit(p[:, 0], p[:, 1], 2)
print(f'epsilon 0.0375, L = 10: [mu] -> {a:.4f} + {b:.3f} Delta/R as Delta -> 0 (linear fit over R/Delta 6.4, 9.6, 12.8; quadratic: {aq:.4f})')")
fits="$fits\n- $fit"
printf "\n%b\n" "$fits" >> "$tmp"
mv "$tmp" "$out"
rm -rf "$work"
cat "$out"
