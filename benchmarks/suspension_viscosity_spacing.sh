#!/usr/bin/env bash
# The relative viscosity of the random suspensions of
# benchmarks/suspension_viscosity.sh against the grid spacing (issue 32):
# phi = 0.1 and 0.2, the capsules of that script's random placement (seed
# 1, drawn at 64 x 64 x 32, whose contact gap sets it) written to a capsule
# list, so that every grid holds the same suspension; 2562 nodes per
# capsule (undeformed edges below the spacing on every grid), R/Delta
# 6.4, 9.6, 12.8; Stokes shear, staggered grid, to gamma_dot t = 10, means
# over [5, 10].
# mu_r - 1 is extrapolated to Delta -> 0 by a + b Delta^p through the
# three grids and linearly through the two finest. Writes
# doc/benchmarks/suspension_viscosity_spacing.md and
# doc/suspension_viscosity_spacing.png (benchmarks/plot_suspension_spacing.py).
# Usage: benchmarks/suspension_viscosity_spacing.sh
#        (CAPSULE_RUNS=2 runs two at a time)
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmarks/common.sh
work=$(mktemp -d)
out=doc/benchmarks/suspension_viscosity_spacing.md
mkdir -p doc/benchmarks

# case_file NAME CELLS PLACEMENT: the case of run NAME at CELLS, its
# capsules from PLACEMENT (subsection Capsules' entries).
case_file() {
  cat > "$work/$1.prm" <<PRM
include $PWD/benchmarks/cases/stokes_shear.prm
set Output folder = $work/$1
subsection Membrane
  set Capillary number = 0.1
end
subsection Capsules
  $3
end
subsection Fluid
  set Box extent = 10, 10, 5
  set Cells      = $2
  set End time   = 10
end
subsection Front tracking
  set Averaging window = 0.5
end
PRM
}

# The placements: the centroids at t = 0 of a random placement at 64 cells.
for phi in 0.1 0.2; do
  case_file "place_$phi" "64, 64, 32" \
    "set Number of capsules = 0
  set Volume fraction = $phi"
  "$exe" --overwrite --steps 1 "$work/place_$phi.prm" > "$work/place_$phi.log"
  /usr/bin/python3 - "$work/place_$phi/capsules.csv" "$work/list_$phi.csv" <<'PY'
import sys, numpy as np
c = np.genfromtxt(sys.argv[1], delimiter=",", skip_header=1)
start = c[c[:, 1] == 0.]
with open(sys.argv[2], "w") as f:
    f.write("x,y,z,radius\n")
    for row in start:
        f.write(f"{row[9]:.12g},{row[10]:.12g},{row[11]:.12g},1\n")
PY
done

declare -A cells=([64]="64, 64, 32" [96]="96, 96, 48" [128]="128, 128, 64")
runs=()
for phi in 0.1 0.2; do
  for n in 64 96 128; do
    case_file "run_${phi}_$n" "${cells[$n]}" \
      "set Capsule list = $work/list_$phi.csv"
    runs+=("run_${phi}_$n")
  done
done
one_run() {
  "$exe" --overwrite "$work/$1.prm" > "$work/$1.log"
}
run_parallel one_run "${runs[@]}"

/usr/bin/python3 - "$work" "$out" <<'PY'
import sys, datetime
import numpy as np
sys.path.insert(0, "benchmarks")
from plot_suspension_spacing import extrapolate
work, out = sys.argv[1], sys.argv[2]
lines = [
    "# Relative viscosity of the random suspensions against the spacing",
    "",
    f"Written by `benchmarks/suspension_viscosity_spacing.sh` on "
    f"{datetime.date.today()}.",
    "Neo-Hookean capsules, epsilon 0.1, lambda 1, icosphere level 4 (2562",
    "nodes), the random placement of benchmarks/suspension_viscosity.sh (seed",
    "1, drawn at 64 x 64 x 32) as a capsule list, 10 x 10 x 5 box between walls",
    "at y = +-5R, Stokes shear, staggered grid, divergence-conforming kernel,",
    "AB2, dt 5e-3, to gamma_dot t = 10; means over t in [5, 10].",
    "",
    "| phi | capsules | R/Delta | mu_r (particle stress) | mu_r (walls) "
    "| N1 / (mu gamma_dot) | N2 / (mu gamma_dot) | mean D_xy | s / step |",
    "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
]
limits = []
for phi in ("0.1", "0.2"):
    excess = []
    for n in (64, 96, 128):
        folder = f"{work}/run_{phi}_{n}"
        r = np.genfromtxt(folder + "/rheology.csv", delimiter=",", skip_header=1)
        c = np.genfromtxt(folder + "/capsules.csv", delimiter=",", skip_header=1)
        late = r[r[:, 0] >= 5. - 1e-9]
        m = late[:, 1:].mean(axis=0)
        summary = open(folder + "/summary.txt").read()
        volume_fraction = float(summary.split(" at phi ")[1].split(",")[0])
        step = float(summary.split("time per step")[1].split()[0])
        d = c[c[:, 1] >= 5. - 1e-9, 2].mean()
        capsules = int(c[:, 0].max())
        lines.append(f"| {volume_fraction:.4f} | {capsules} | {n / 10.:.1f} "
                     f"| {m[0]:.5f} | {m[1]:.5f} | {m[2]:.5f} | {m[3]:.5f} "
                     f"| {d:.4f} | {step:.3f} |")
        excess.append(m[0] - 1.)
    h = np.array([10. / 64, 10. / 96, 10. / 128])
    e = np.array(excess)
    linear, fit = extrapolate(h, e)
    text = ("no order in (0.2, 4) fits the three grids" if fit is None else
            f"order {fit[0]:.2f}: mu_r {1 + fit[1]:.4f}")
    limits.append(f"- phi {volume_fraction:.4f}, Delta -> 0: linear on the "
                  f"two finest grids mu_r {1 + linear:.4f}; {text}; the "
                  f"coarsest grid's excess is {e[0] / linear:.3f} times the "
                  f"linear limit's.")
lines += [""] + limits
open(out, "w").write("\n".join(lines) + "\n")
PY
/usr/bin/python3 benchmarks/plot_suspension_spacing.py "$out" \
  doc/suspension_viscosity_spacing.png
rm -rf "$work"
cat "$out"
