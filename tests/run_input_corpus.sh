#!/bin/bash
# The malformed-input corpus (tests/malformed_inputs): every case exits with
# code 2 and a message on stderr that contains the case's '# expect:' text,
# before any time step, and leaves no output folder behind (or, for a case
# that sets one up, leaves it as it was).
# A case is a parameter file; in it OUTPUT stands for its output folder and
# HERE for the corpus folder. '# args:' adds command-line options, '# setup:'
# prepares the folder: 'results' (an earlier run's summary.txt) or
# 'garbage-checkpoint' (a checkpoint.h5 that is not HDF5).
# Usage: run_input_corpus.sh CAPSULE_FT CORPUS_DIR WORK_DIR
set -uo pipefail
exe=$1 corpus=$(cd "$2" && pwd) work=$3
rm -rf "$work" && mkdir -p "$work"
n=0 failed=0
for case in "$corpus"/*.prm; do
  name=$(basename "$case" .prm)
  out="$work/$name"
  sed -e "s#OUTPUT#$out#" -e "s#HERE#$corpus#" "$case" > "$work/$name.prm"
  expect=$(sed -n 's/^# expect: //p' "$case")
  args=$(sed -n 's/^# args: //p' "$case")
  setup=$(sed -n 's/^# setup: //p' "$case")
  case "$setup" in
    results) mkdir -p "$out" && echo "an earlier run" > "$out/summary.txt" ;;
    garbage-checkpoint) mkdir -p "$out" && echo "not HDF5" > "$out/checkpoint.h5" ;;
  esac
  before=$( [ -d "$out" ] && (cd "$out" && ls -lA --time-style=+%s.%N && md5sum *) )
  # shellcheck disable=SC2086
  "$exe" $args "$work/$name.prm" > "$work/$name.out" 2> "$work/$name.err"
  status=$?
  n=$((n + 1))
  problem=""
  [ "$status" -eq 2 ] || problem="exit $status, not 2"
  [ -n "$expect" ] || problem="$problem; the case has no '# expect:' line"
  grep -qF -- "$expect" "$work/$name.err" || problem="$problem; the message lacks <$expect>"
  ! grep -qE "^step " "$work/$name.out" || problem="$problem; it took time steps"
  after=$( [ -d "$out" ] && (cd "$out" && ls -lA --time-style=+%s.%N && md5sum *) )
  [ "$before" = "$after" ] || problem="$problem; the output folder changed"
  if [ -n "$problem" ]; then
    failed=$((failed + 1))
    echo "FAIL $name: ${problem#; }"
    sed 's/^/     /' "$work/$name.err" | head -5
  else
    echo "ok   $name: $(head -c 160 "$work/$name.err" | tr '\n' ' ')"
  fi
done
echo "$n inputs, $failed failed"
[ "$n" -ge 40 ] && [ "$failed" -eq 0 ]
