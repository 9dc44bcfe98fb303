#!/usr/bin/env bash
# Times the whole front-tracking step (membrane force, spreading, fluid,
# interpolation, advance) at the paper's resolution: 96x96x48 grid, 2562
# membrane nodes, gamma_dot dt = 5e-4, NH epsilon = 0.3, for each pressure
# solver, serial and mpirun -np 2. Writes doc/benchmarks/capsule_step.md.
# Usage: benchmarks/capsule_step.sh [STEPS]   (default 40)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
steps="${1:-40}"
exe="$PWD/${CAPSULE_BUILD_DIR:-build}/capsule-ft"
work=$(mktemp -d)
out=doc/benchmarks/capsule_step.md
mkdir -p doc/benchmarks
tmp="$out.partial"
{
  echo "# Capsule step timings"
  echo
  echo "Written by \`benchmarks/capsule_step.sh $steps\` on $(date -u +%Y-%m-%d), $(nproc) cores"
  echo "($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'))."
  echo "The paper's resolution: box 10 x 10 x 5 at 96 x 96 x 48, icosphere level 4"
  echo "(2562 nodes), simple shear, Re = 0.1, dt = 5e-4, Neo-Hookean epsilon = 0.3,"
  echo "cosine kernel, ADI. Wall time per step over $steps steps (set-up excluded),"
  echo "from summary.txt. Goals: well under 0.3 s with the Trilinos finite-element"
  echo "pressure, under 0.05 s with the fastest option; the 2008 paper: 3.5 s."
  echo
  echo "| pressure | ranks | s / step |"
  echo "| --- | --- | --- |"
} > "$tmp"
for pressure in "finite difference FFT" "finite difference" "finite element"; do
  for np in 1 2; do
    cat > "$work/case.prm" <<PRM
set Problem       = capsule in flow
set Output folder = $work/out
set Log every     = $steps
subsection Membrane
  set Icosphere level  = 4
  set Capillary number = 0.3
end
subsection Fluid
  set Cells           = 96, 96, 48
  set Time step       = 5e-4
  set End time        = $(python3 -c "print($steps * 5e-4)")
  set Pressure solver = $pressure
end
subsection Front tracking
  set Membrane output interval = 0
  set Fluid output interval    = 0
end
PRM
    if [ "$np" = 1 ]; then
      "$exe" "$work/case.prm" > "$work/log"
    else
      mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" "$work/case.prm" > "$work/log"
    fi
    t=$(awk '/^time per step/ {print $4}' "$work/out/summary.txt")
    echo "| $pressure | $np | $t |" | tee -a "$tmp"
  done
done
rm -rf "$work"
mv "$tmp" "$out"
echo "wrote $out"
