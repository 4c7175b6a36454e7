#!/bin/bash
# SPHERIC Test 10's lateral impact as an ensemble: RUNS runs of spheric_test10_lateral.yaml on
# one grid, their still-water depths spread evenly over 93 mm +- SPREAD/2 (default 0.2 mm, well
# inside what a filled model tank holds to), then each sensor's first impact in every run and
# the ensemble's mean and spread (tools/impact). The first impact's peak is sensitive to small
# differences in the start, as the experiments' 100 repeats are (37 +- 7 mbar): a converged
# comparison is of the ensemble's statistics, grid by grid (docs/validation.md, "Impact
# pressure: SPHERIC Test 10"). The sensors stay at the nominal still level, 93 mm, as on the
# experiments' wall.
#
# Usage: cases/tank/spheric_test10_ensemble.sh CELL_MM RUNS OUT [SPREAD_MM] [--set KEY=VALUE ...]
#   CELL_MM: the cell size, 4, 2, 1 or 0.5 (225 x 127 to 1800 x 1016 cells);
#   OUT/run_<n>/ holds each run; OUT/impacts.txt the table. A finished run (its OUT/run_<n>/done)
#   is kept and an interrupted one resumed from its checkpoint, so the same command continues
#   an interrupted ensemble.
#   Further --set options go to every run (for example --set solver.max_dt=6.25e-05).
# Runs with build/openmp/src/shipslosh, or $SHIPSLOSH when set.
set -euo pipefail

if [ $# -lt 3 ]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  exit 2
fi
cell_mm=$1 runs=$2 out=$3
shift 3
spread_mm=0.2
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then
  spread_mm=$1
  shift
fi
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
shipslosh=${SHIPSLOSH:-$root/build/openmp/src/shipslosh}
if [ ! -x "$shipslosh" ]; then
  echo "spheric_test10_ensemble: no $shipslosh (build it first)" >&2
  exit 2
fi

# The grid: the tank is 900 x 508 mm.
read -r ny nz < <(python3 -c "
c = float('$cell_mm')
if c <= 0: raise SystemExit('spheric_test10_ensemble: CELL_MM must be positive')
print(round(900 / c), round(508 / c))")
if ! [ "$runs" -ge 1 ] 2>/dev/null; then
  echo "spheric_test10_ensemble: RUNS must be 1 or more" >&2
  exit 2
fi

mkdir -p "$out"
results=()
for ((n = 0; n < runs; ++n)); do
  # Depth n of RUNS, evenly over [93 - spread/2, 93 + spread/2] mm (93 mm for a single run).
  filling=$(python3 -c "
runs, n, spread = $runs, $n, float('$spread_mm')
depth = 93 + (spread * (n / (runs - 1) - 0.5) if runs > 1 else 0)
print(f'{depth / 508:.15f}')")
  dir=$out/run_$n
  results+=("$dir/results.h5")
  if [ -f "$dir/done" ]; then
    echo "run $n of $runs: kept ($dir)"
    continue
  fi
  resume=()
  if [ -f "$dir/checkpoint.h5" ]; then
    resume=(--resume)
  fi
  echo "run $n of $runs: ${ny} x ${nz} cells, filling $filling ${resume[*]}"
  "$shipslosh" tank "$here/spheric_test10_lateral.yaml" --out "$dir" "${resume[@]}" \
    --set "tank.cells=[1, $ny, $nz]" --set "tank.filling=$filling" "$@"
  touch "$dir/done"
done

# The first impact on each wall: starboard's first bore arrives at 2.3-2.4 s and port's at
# 3.3-3.4 s; a bore that stays under 20 mbar counts with its largest 2 ms mean.
{
  "$root/tools/impact" "${results[@]}" --probe starboard_sensor --after 2.0 --before 2.8
  "$root/tools/impact" "${results[@]}" --probe port_sensor --after 2.9 --before 3.6
} | tee "$out/impacts.txt"
