#!/bin/bash
# cases/tank/spheric_test10_ensemble.sh on a coarse grid (16 mm, 56 x 32 cells, probes at 2 kHz
# and steps of 0.5 ms to be quick; the extra --set options reach every run), two runs: the
# runs' still depths are 93 -+ 0.1 mm, the table has both sensors' ensemble rows, and a second
# call keeps the finished runs (their results untouched) and writes the same table.
# Usage: test_ensemble_script.sh SCRIPT SHIPSLOSH WORK_DIR
set -euo pipefail
script=$1 shipslosh=$2 out=$3/test10_ensemble
rm -rf "$out"
coarse=(--set solver.max_dt=0.0005 --set output.probe_interval=0.0005)
fail() { echo "test_ensemble_script: $*" >&2; exit 1; }

ensemble() { SHIPSLOSH=$shipslosh "$script" 16 2 "$out" "${coarse[@]}" > "$out.log" 2>&1; }
ensemble || { cat "$out.log"; fail "the first call failed"; }
for n in 0 1; do
  [ -f "$out/run_$n/done" ] && [ -f "$out/run_$n/results.h5" ] || fail "run $n did not finish"
  grep -q "cells: \[1, 56, 32\]" "$out/run_$n/case.effective.yaml" || fail "run $n: not on 56 x 32"
  grep -q "max_dt: 0.0005" "$out/run_$n/case.effective.yaml" || fail "run $n: no --set passed on"
done
depth() { awk '/^  filling:/ { printf "%.4f", $2 * 508 }' "$out/run_$1/case.effective.yaml"; }
[ "$(depth 0)" = "92.9000" ] && [ "$(depth 1)" = "93.1000" ] ||
  fail "still depths $(depth 0), $(depth 1) mm, not 92.9 and 93.1"
[ "$(grep -c '^ensemble of 2 runs' "$out/impacts.txt")" = 2 ] || fail "not two ensemble tables"
grep -q "^tank/starboard_sensor *2 " "$out/impacts.txt" || fail "no starboard ensemble row"
grep -q "^tank/port_sensor *2 " "$out/impacts.txt" || fail "no port ensemble row"

cp "$out/impacts.txt" "$out.first"
stamp=$(stat -c %Y.%s "$out/run_0/results.h5")
ensemble || fail "the second call failed"
[ "$(grep -c '^run [01] of 2: kept' "$out.log")" = 2 ] || fail "the finished runs were not kept"
[ "$(stat -c %Y.%s "$out/run_0/results.h5")" = "$stamp" ] || fail "a kept run was written again"
cmp -s "$out/impacts.txt" "$out.first" || fail "the second table differs"
echo "test_ensemble_script: passed"
