#!/bin/bash
# Kill and resume: a run killed with SIGKILL at a random step and resumed
# with --resume reproduces the uninterrupted run; so does a run stopped by
# SIGTERM, which must exit with code 3 after writing a checkpoint. The final checkpoints
# (fluid fields, node positions, Adams-Bashforth history, tank-treading
# tracker, every sample of D_xy and theta) agree to 1e-10 relative (or
# TOLERANCE),
# capsule.csv has the same rows, and every output file is complete. A
# folder whose lock another run holds is refused with exit code 2.
# On the adaptive mesh (data/resume_adaptive.prm) the mesh and fluid fields
# are p4est's files beside the checkpoint: the membrane state and every
# sample that depend on them are compared, and only the last checkpoint's
# mesh files may remain.
# Usage: run_resume_test.sh CAPSULE_FT CHECKPOINT_DIFF MPIEXEC NP WORK_DIR
#        [PRM_TEMPLATE, default data/resume.prm] [TOLERANCE, default 1e-10]
set -euo pipefail
exe=$1 compare=$2 mpiexec=$3 np=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
template=${6:-$here/data/resume.prm}
tolerance=${7:-1e-10}
rm -rf "$work" && mkdir -p "$work"
run() {
  if [ "$np" -gt 1 ]; then
    "$mpiexec" --allow-run-as-root --oversubscribe -np "$np" "$exe" "$@"
  else
    "$exe" "$@"
  fi
}
for name in reference killed terminated; do
  sed "s#OUTPUT#$work/$name#" "$template" > "$work/$name.prm"
done
run "$work/reference.prm" > "$work/reference.log"

# A folder that another run writes into (its lock held here by flock(1))
# is refused before anything in it is touched.
status=0
flock "$work/reference/.capsule-ft.lock" bash -c "$(declare -f run); \
  exe='$exe' mpiexec='$mpiexec' np=$np; run --resume '$work/reference.prm'" \
  > "$work/locked.log" 2>&1 || status=$?
if [ "$status" -ne 2 ] || ! grep -q "another run is writing" "$work/locked.log"; then
  echo "a locked folder was not refused (exit status $status)"
  cat "$work/locked.log"; exit 1
fi

# The killed run, in its own process group so that SIGKILL reaches mpirun
# and every rank at once. It dies at a random logged step between the
# first checkpoint (step 20) and step 255, before the last checkpoint of
# the shortest case (data/resume_suspension.prm: 300 steps, a checkpoint
# every 20): a later target may never be logged, or the kill may come
# after the final checkpoint, and the test would fail for want of a kill.
target=$(( 25 + 5 * (RANDOM % 47) ))
setsid bash -c "$(declare -f run); exe='$exe' mpiexec='$mpiexec' np=$np; \
  run '$work/killed.prm'" > "$work/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  if grep -qE "^step +$target " "$work/killed.log"; then break; fi
  sleep 0.05
done
# mpirun starts each rank in a process group of its own, and ranks outlive
# a killed mpirun for seconds: the whole session goes, and is gone before
# the resume.
kill -KILL -- -"$pid" 2> /dev/null || true
pkill -KILL -s "$pid" 2> /dev/null || true
status=0; wait "$pid" || status=$?
while pgrep -s "$pid" > /dev/null; do sleep 0.05; done
last=$(grep -E "^step" "$work/killed.log" | tail -1 | awk '{print $2}')
echo "killed at logged step $last (target $target), exit status $status"
if grep -q "^Results are in" "$work/killed.log"; then
  echo "the run finished before it was killed"; exit 1
fi

# Adaptive mesh files that no checkpoint names, as a kill between a
# checkpoint and the removal of the mesh files it superseded leaves them:
# the resumed run removes them (the listing below compares).
if ls "$work/killed" | grep -q '^checkpoint_mesh_'; then
  touch "$work/killed/checkpoint_mesh_999999.info" \
        "$work/killed/checkpoint_mesh_999999_fixed.data"
fi
run --resume "$work/killed.prm" > "$work/resumed.log"
grep -m1 "^Resuming" "$work/resumed.log"

"$compare" "$work/reference/checkpoint.h5" "$work/killed/checkpoint.h5" "$tolerance"

# SIGTERM to every rank, as a batch scheduler sends it (mpirun, when it is
# signalled itself, forwards the signal about a second later and reports
# its own exit code 1): a clean stop with exit code 3.
if [ "$np" -gt 1 ]; then
  "$mpiexec" --allow-run-as-root --oversubscribe -np "$np" "$exe" \
    "$work/terminated.prm" > "$work/terminated.log" 2>&1 &
else
  "$exe" "$work/terminated.prm" > "$work/terminated.log" 2>&1 &
fi
pid=$!
target=$(( 25 + 5 * (RANDOM % 40) ))
for _ in $(seq 1 1200); do
  if grep -qE "^step +$target " "$work/terminated.log"; then break; fi
  sleep 0.05
done
if [ "$np" -gt 1 ]; then pkill -TERM -P "$pid"; else kill -TERM "$pid"; fi
status=0; wait "$pid" || status=$?
echo "SIGTERM after logged step $target: exit status $status"
if [ "$status" -ne 3 ]; then
  cat "$work/terminated.log"; exit 1
fi
grep -q "^Stopped by SIGTERM after step" "$work/terminated.log"
grep -q "Continue with: capsule-ft --resume" "$work/terminated.log"
run --resume "$work/terminated.prm" > "$work/terminated_resumed.log"
"$compare" "$work/reference/checkpoint.h5" "$work/terminated/checkpoint.h5" \
  "$tolerance" | tail -1

# The same files, no leftovers of an interrupted write (of the adaptive
# mesh's checkpoint files only the last one's), complete XML, and
# capsule.csv with the reference's rows (written with 10 digits).
diff <(cd "$work/reference" && ls) <(cd "$work/killed" && ls)
python3 - "$work/reference" "$work/killed" "$tolerance" <<'PY'
import csv, glob, os, sys
import xml.etree.ElementTree as ET
reference, killed = sys.argv[1:3]
# capsule.csv has 10 digits: 1e-9 at least.
tolerance = max(1e-9, float(sys.argv[3]))
for path in glob.glob(os.path.join(killed, "*.pvd")) + \
        glob.glob(os.path.join(killed, "*.vtu")) + \
        glob.glob(os.path.join(killed, "*.xdmf")):
    ET.parse(path)
for pvd in glob.glob(os.path.join(killed, "*.pvd")):
    for d in ET.parse(pvd).getroot().iter("DataSet"):
        assert os.path.exists(os.path.join(killed, d.get("file"))), d.get("file")
rows = [list(csv.reader(open(os.path.join(f, "capsule.csv"))))
        for f in (reference, killed)]
assert rows[0][0] == rows[1][0], "headers differ"
assert len(rows[0]) == len(rows[1]), f"{len(rows[0])} against {len(rows[1])} rows"
worst = 0
for a, b in zip(rows[0][1:], rows[1][1:]):
    for x, y in zip(a, b):
        worst = max(worst, abs(float(x) - float(y)) / max(1, abs(float(x))))
print(f"capsule.csv: {len(rows[0]) - 1} rows, largest relative difference {worst:.3g}")
assert worst < tolerance
PY

# --overwrite replaces the earlier run's results: after a shorter run no
# file of the longer one remains (a stale snapshot, its summary), and a
# file that is not a result stays.
touch "$work/reference/membrane_9999.vtu" "$work/reference/fluid_9999.h5" \
      "$work/reference/notes.txt"
run --overwrite --steps 2 "$work/reference.prm" > "$work/overwrite.log"
if ls "$work/reference" | grep -q 9999; then
  echo "--overwrite left a snapshot of the earlier run"; exit 1
fi
test -f "$work/reference/notes.txt" || { echo "--overwrite removed notes.txt"; exit 1; }
grep -q "^steps  *2$" "$work/reference/summary.txt" ||
  { echo "summary.txt is not the new run's"; exit 1; }
echo "--overwrite: earlier results replaced, other files kept"
