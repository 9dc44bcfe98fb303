#!/usr/bin/env bash
# Time per step against the number of capsules on one grid (issue 32):
# 1, 8, 27 and 64 randomly placed Neo-Hookean capsules (icosphere level 4,
# 2562 nodes each: 164k nodes at 64) in a 16 x 16 x 8 box at 128 x 128 x 64
# (R/Delta = 8), Stokes shear on the staggered grid with the
# divergence-conforming kernel, on one rank and on two (the ranks split the
# capsules' forces, interpolation and node updates; every rank spreads every
# node and, on this grid, solves its share of the Stokes modes); the wall
# time per step over STEPS steps (set-up excluded) with its TimerOutput
# breakdown (rank 0) and the peak memory (of rank 0 under mpirun: the
# largest of the launched processes as /usr/bin/time sees mpirun's);
# then 64 capsules on the adaptive mesh at the same finest spacing.
# Writes doc/benchmarks/suspension_cost.md.
# Usage: benchmarks/suspension_cost.sh [STEPS]   (default 10)
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmarks/common.sh
steps="${1:-10}"
work=$(mktemp -d)
out=doc/benchmarks/suspension_cost.md
mkdir -p doc/benchmarks
tmp="$out.partial"
{
  echo "# Suspension step timings"
  echo
  echo "Written by \`benchmarks/suspension_cost.sh $steps\` on $(date -u +%Y-%m-%d), $(nproc) cores"
  echo "($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'))."
  echo "Box 16 x 16 x 8 at 128 x 128 x 64 (R/Delta 8), Stokes simple shear, staggered"
  echo "grid, divergence-conforming B-spline kernel, Adams-Bashforth 2, dt 5e-3,"
  echo "Neo-Hookean epsilon 0.1, icosphere level 4 (2562 nodes per capsule), random"
  echo "placement (seed 1), contact on. Wall time per step over $steps steps"
  echo "(set-up excluded) from summary.txt; peak resident memory from /usr/bin/time."
  echo "Goal: a 64-capsule step under 1 s on this machine."
  echo
  echo "| capsules | ranks | nodes | s / step | Stokes solve | membrane force | kernel weights, spreading | interpolation, advance | peak memory (one process) |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
} > "$tmp"
# The seconds per step of a breakdown line of summary.txt.
section() { awk -v s="$1" 'index($0, "  " s) == 1 {print $(NF-3)}' "$work/out/summary.txt"; }
for n in 1 8 27 64; do
  cat > "$work/case.prm" <<PRM
include $PWD/benchmarks/cases/stokes_shear.prm
set Output folder = $work/out
set Log every     = $steps
subsection Membrane
  set Capillary number = 0.1
end
subsection Capsules
  set Number of capsules = $n
end
subsection Fluid
  set Box extent = 16, 16, 8
  set Cells      = 128, 128, 64
  set End time   = 1
end
PRM
  for ranks in 1 2; do
    launch=()
    [[ $ranks = 1 ]] || launch=(mpirun --allow-run-as-root --oversubscribe -np "$ranks")
    /usr/bin/time -f "%M" -o "$work/memory" "${launch[@]}" "$exe" --overwrite --steps "$steps" "$work/case.prm" > "$work/log"
    nodes=$(grep -oE "[0-9]+ nodes" "$work/log" | head -1 | cut -d' ' -f1)
    per_step=$(awk '/^time per step/ {print $4}' "$work/out/summary.txt")
    memory=$(awk '{printf "%.2f GB", $1 / 1048576}' "$work/memory")
    echo "| $n | $ranks | $nodes | $per_step | $(section "Stokes solve") | $(section "membrane force") | $(section "kernel weights, spreading") | $(section "interpolation, advance") | $memory |" >> "$tmp"
  done
done
# The adaptive mesh at the same finest spacing: 32 x 32 x 16 coarse cells,
# two levels refined in the band around every capsule, the cosine kernel
# (the adaptive coupling's), two ranks. Its first step builds the band;
# the time per step of the last steps is printed by the progress line.
cat > "$work/case.prm" <<PRM
set Problem       = capsule in flow
set Output folder = $work/out
set Log every     = 1
subsection Membrane
  set Icosphere level  = 4
  set Capillary number = 0.1
end
subsection Capsules
  set Number of capsules = 64
end
subsection Fluid
  set Flow regime      = Stokes
  set Box extent       = 16, 16, 8
  set Cells            = 32, 32, 16
  set Grid arrangement = adaptive
  subsection Adaptive mesh
    set Finest level = 2
  end
  set Time step        = 5e-3
  set End time         = 1
end
subsection Front tracking
  set Kernel                   = cosine
  set Node advection           = Adams-Bashforth 2
  set Membrane output interval = 0
  set Fluid output interval    = 0
end
PRM
/usr/bin/time -f "%M" -o "$work/memory" mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" --overwrite --steps "$steps" "$work/case.prm" > "$work/log"
{
  echo
  echo "Adaptive mesh, 64 capsules, two ranks: $(grep -m1 -oE '[0-9]+ cells, [0-9]+ vertices per component' "$work/log"),"
  echo "finest h 0.125 (R/Delta 8), cosine kernel, $(grep -m1 -oE '[0-9]+ re-meshes' "$work/out/summary.txt") after the first step's band."
  echo "Mean over $steps steps $(awk '/^time per step/ {print $4}' "$work/out/summary.txt") s per step, the first step's band included. Per step on rank 0"
  echo "(sections may nest: a re-mesh rebuilds the Stokes solver): re-mesh $(section "re-mesh"), Stokes solve $(section "Stokes solve"),"
  echo "membrane force $(section "membrane force"), kernel weights and spreading $(section "kernel weights, spreading"),"
  echo "interpolation and advance $(section "interpolation, advance") s. GMRES iterations per step: $(awk '$1 == "step" && $2 > 1 {printf "%s ", $12}' "$work/log")."
  echo "Peak memory $(awk '{printf "%.2f GB", $1 / 1048576}' "$work/memory") (one process)."
} >> "$tmp"
mv "$tmp" "$out"
rm -rf "$work"
cat "$out"
