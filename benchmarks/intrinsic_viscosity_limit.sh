#!/usr/bin/env bash
# The intrinsic viscosity's limit Delta -> 0 (issue 32). At small epsilon a
# membrane without bending buckles at the mesh scale once the fluid grid
# resolves it (the paper's Figs. 9-10): on grids finer than R/Delta 12.8
# D_xy and the particle stress of the bending-free runs of
# benchmarks/intrinsic_viscosity.sh drift in time. Here a small bending
# modulus, E_b = 0.002 (two thousandths of the in-plane stiffness at the
# capsule's scale, far below what would change a near-rigid capsule's
# stresslet), keeps the buckles away, and the membrane (icosphere level 5,
# 10242 nodes) keeps its edges below the spacing down to R/Delta 19.2.
# One NH capsule, epsilon 0.0375, lambda = 1, Stokes shear between walls,
# staggered grid, divergence-conforming kernel, AB2, dt 4e-3 (the bending
# limit at R/Delta 19.2 is 4.4e-3), to gamma_dot t = 3, means over [2, 3]
# and, to show the state is steady, over [1, 2). Box L x L x L/2, L = 10 at
# R/Delta 6.4, 9.6, 12.8, 16, 19.2, and L = 15 at R/Delta 12.8 for the
# box's share at a fine spacing. Extrapolated to Delta -> 0 with the order
# observed on the three finest grids, and linearly on the two finest.
# Writes doc/benchmarks/intrinsic_viscosity_limit.md.
# Usage: benchmarks/intrinsic_viscosity_limit.sh   (CAPSULE_RUNS=2: two runs at a time)
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmarks/common.sh
work=$(mktemp -d)
out=doc/benchmarks/intrinsic_viscosity_limit.md
mkdir -p doc/benchmarks
# case_run L_N: one run in $work/L_N.
case_run() {
  local L=${1%_*} n=${1#*_} dir="$work/$1"
  mkdir -p "$dir"
  cat > "$dir/case.prm" <<PRM
include $PWD/benchmarks/cases/stokes_shear.prm
set Output folder = $dir/out
set Log every     = 50
subsection Membrane
  set Icosphere level  = 5
  set Capillary number = 0.0375
  set Bending modulus  = 0.002
end
subsection Fluid
  set Box extent = $L, $L, $(awk -v L="$L" 'BEGIN {print L / 2}')
  set Cells      = $n, $n, $((n / 2))
  set Time step  = 4e-3
  set End time   = 3
end
PRM
  "$exe" --overwrite "$dir/case.prm" > "$dir/log"
}
run_parallel case_run 10_64 10_96 10_128 10_160 10_192 15_192
/usr/bin/python3 - "$work" "$out" <<'PY'
import sys, datetime
import numpy as np
work, out = sys.argv[1], sys.argv[2]
rows, series = [], []
for L, n in [(10, 64), (10, 96), (10, 128), (10, 160), (10, 192), (15, 192)]:
    folder = f"{work}/{L}_{n}/out"
    r = np.genfromtxt(folder + "/rheology.csv", delimiter=",", skip_header=1)
    c = np.genfromtxt(folder + "/capsule.csv", delimiter=",", skip_header=1)
    summary = open(folder + "/summary.txt").read()
    phi = float(summary.split(" at phi ")[1].split(",")[0])
    late, early = r[r[:, 0] >= 2 - 1e-9], r[(r[:, 0] >= 1 - 1e-9) & (r[:, 0] < 2 - 1e-9)]
    mu, mu_early = (late[:, 1].mean() - 1) / phi, (early[:, 1].mean() - 1) / phi
    walls = (late[:, 2].mean() - 1) / phi
    d = c[c[:, 0] >= 2 - 1e-9, 1].mean()
    h = L / n
    rows.append(f"| {L} | {1 / h:.1f} | {phi:.6f} | {mu:.4f} | {walls:.4f} | {mu_early:.4f} | {d:.5f} |")
    if L == 10:
        series.append((h, mu))
h, v = np.array(series).T
# The order observed on the three finest spacings, and the limit with it.
r = (v[-3] - v[-2]) / (v[-2] - v[-1])
orders = np.linspace(0.3, 4, 3701)
ratio = (h[-3] ** orders - h[-2] ** orders) / (h[-2] ** orders - h[-1] ** orders)
p = orders[np.argmin(abs(ratio - r))]
limit = v[-1] - (v[-2] - v[-1]) / (h[-2] ** p - h[-1] ** p) * h[-1] ** p
linear = v[-1] - (v[-2] - v[-1]) / (h[-2] - h[-1]) * h[-1]
box = [float(x.split("|")[4]) for x in rows if x.startswith("| 15 ")][0] / \
      [float(x.split("|")[4]) for x in rows if x.startswith("| 10 | 12.8")][0]
with open(out, "w") as f:
    f.write("# Intrinsic viscosity: the limit of fine spacing\n\n")
    f.write(f"Written by `benchmarks/intrinsic_viscosity_limit.sh` on {datetime.date.today()}.\n")
    f.write("One Neo-Hookean capsule, epsilon 0.0375, lambda = 1, bending modulus\n"
            "E_b = 0.002, icosphere level 5 (10242 nodes), Stokes simple shear between\n"
            "walls, staggered grid, divergence-conforming kernel, Adams-Bashforth 2,\n"
            "dt 4e-3, to gamma_dot t = 3; box L x L x L/2. [mu] = (mu_r - 1)/phi from\n"
            "the particle stress (and from the walls), means over t in [2, 3], and\n"
            "over [1, 2) to show the state is steady.\n\n")
    f.write("| L | R/Delta | phi | [mu], t in [2, 3] | [mu] from the walls | [mu], t in [1, 2) | D_xy, t in [2, 3] |\n")
    f.write("| --- | --- | --- | --- | --- | --- | --- |\n")
    f.write("\n".join(rows) + "\n\n")
    f.write(f"- L = 10, Delta -> 0: {limit:.4f} with the order {p:.2f} observed on R/Delta 12.8, 16, 19.2; "
            f"{linear:.4f} linear in Delta on R/Delta 16, 19.2.\n")
    f.write(f"- The box at R/Delta 12.8: [mu](L = 15) / [mu](L = 10) = {box:.4f}.\n")
    f.write(f"- Unbounded, Delta -> 0 (the two extrapolations times the box factor): "
            f"{min(limit, linear) * box:.4f} to {max(limit, linear) * box:.4f}; rigid sphere 5/2.\n")
PY
rm -rf "$work"
cat "$out"
