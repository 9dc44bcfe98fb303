#!/usr/bin/env bash
# Relative viscosity against volume fraction (issue 32): random
# suspensions of Neo-Hookean capsules (epsilon 0.1, 642 nodes each) at
# phi = 0.05, 0.1, 0.15, 0.2 in a 10 x 10 x 5 box between walls at
# y = +-5 R (periodic x, z) at 64 x 64 x 32, Stokes shear on the staggered
# grid, to gamma_dot t = 10; the relative viscosity from the particle
# stress and from the walls, N1 and N2, means over t in [5, 10], next to
# Einstein's 1 + 5/2 phi and Batchelor & Green's 1 + 5/2 phi + 6.2 phi^2
# for rigid spheres (references of shape, not of value: the capsules
# deform and tank-tread, and the walls confine them). Writes
# doc/benchmarks/suspension_viscosity.md and doc/suspension_viscosity.png.
# Usage: benchmarks/suspension_viscosity.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmarks/common.sh
work=$(mktemp -d)
out=doc/benchmarks/suspension_viscosity.md
mkdir -p doc/benchmarks
tmp="$out.partial"
{
  echo "# Relative viscosity of a capsule suspension against volume fraction"
  echo
  echo "Written by \`benchmarks/suspension_viscosity.sh\` on $(date -u +%Y-%m-%d)."
  echo "Neo-Hookean capsules, epsilon 0.1, lambda 1, icosphere level 3, placed at"
  echo "random (seed 1) in a 10 x 10 x 5 box (periodic x, z; walls at y = +-5R) at"
  echo "64 x 64 x 32 (R/Delta 6.4), Stokes simple shear, staggered grid,"
  echo "divergence-conforming kernel, AB2, dt 5e-3, to gamma_dot t = 10; means over"
  echo "t in [5, 10]."
  echo
  echo "| phi | capsules | mu_r (particle stress) | mu_r (walls) | N1 / (mu gamma_dot) | N2 / (mu gamma_dot) | mean steady D_xy |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
} > "$tmp"
rows=""
for phi in 0.05 0.1 0.15 0.2; do
  cat > "$work/case.prm" <<PRM
include $PWD/benchmarks/cases/stokes_shear.prm
set Output folder = $work/out
subsection Membrane
  set Icosphere level  = 3
  set Capillary number = 0.1
end
subsection Capsules
  set Number of capsules = 0
  set Volume fraction    = $phi
end
subsection Fluid
  set Box extent = 10, 10, 5
  set Cells      = 64, 64, 32
  set End time   = 10
end
subsection Front tracking
  set Averaging window = 0.5
end
PRM
  "$exe" --overwrite "$work/case.prm" > "$work/log"
  row=$(/usr/bin/python3 - "$work/out" <<'PY'
import sys, numpy as np
folder = sys.argv[1]
r = np.genfromtxt(folder + "/rheology.csv", delimiter=",", skip_header=1)
c = np.genfromtxt(folder + "/capsules.csv", delimiter=",", skip_header=1)
late = r[r[:, 0] >= 5. - 1e-9]
summary = open(folder + "/summary.txt").read()
phi = float(summary.split(" at phi ")[1].split(",")[0])
n = int(c[:, 0].max())
d = c[c[:, 1] >= 5. - 1e-9, 2].mean()
m = late[:, 1:].mean(axis=0)
print(f"| {phi:.4f} | {n} | {m[0]:.5f} | {m[1]:.5f} | {m[2]:.5f} | {m[3]:.5f} | {d:.4f} |")
print(f"POINT {phi} {m[0]} {m[1]}")
PY
)
  echo "$row" | grep -v '^POINT' >> "$tmp"
  rows="$rows;$(echo "$row" | awk '/^POINT/ {print $2 "," $3 "," $4}')"
done
mv "$tmp" "$out"
/usr/bin/python3 - "$rows" <<'PY'
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
p = np.array([[float(v) for v in s.split(",")] for s in sys.argv[1].split(";") if s])
f = np.linspace(0, 0.22, 50)
plt.figure(figsize=(5.5, 4))
plt.plot(f, 1 + 2.5 * f, "k:", label="Einstein 1 + 5φ/2 (rigid spheres)")
plt.plot(f, 1 + 2.5 * f + 6.2 * f * f, "k--", label="Batchelor & Green + 6.2φ² (rigid)")
plt.plot(p[:, 0], p[:, 1], "o-", label="capsules ε 0.1: particle stress")
plt.plot(p[:, 0], p[:, 2], "x", ms=9, label="capsules ε 0.1: walls")
plt.xlabel("volume fraction φ")
plt.ylabel("relative viscosity")
plt.legend(fontsize=8)
plt.tight_layout()
plt.savefig("doc/suspension_viscosity.png", dpi=120)
PY
rm -rf "$work"
cat "$out"
