#!/usr/bin/env bash
# The main job on the built-in default case: installs what is missing, builds, runs the
# anti-roll-tank study (cases/art/art.yaml: the hull's hydrodynamic database, then the ship in
# regular beam seas at 11 frequencies with the tank frozen and coupled, all in one batch) and
# plots the RAOs, the roll-moment histories and a tank snapshot into out/art/.
set -euo pipefail
project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_root"
bash scripts/setup.sh
bash scripts/build.sh openmp
out=${SHIPSLOSH_OUT:-out/art}
export OMP_PROC_BIND=${OMP_PROC_BIND:-false}
./build/openmp/src/shipslosh run cases/art/art.yaml --out "$out" "$@"
/usr/bin/python3 tools/plot "$out/results.h5" --out "$out"
echo "done: results in $out (results.h5, hydro/hydro.h5, PNG plots)"
