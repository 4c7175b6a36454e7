#!/usr/bin/env bash
# The main job on the built-in default case: installs what is missing, builds, runs the forced
# sway of a 2-D tank (cases/tank/sway_2d.yaml) and plots the result into out/sway_2d/.
set -euo pipefail
project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_root"
bash scripts/setup.sh
bash scripts/build.sh openmp
out=${SHIPSLOSH_OUT:-out/sway_2d}
export OMP_PROC_BIND=${OMP_PROC_BIND:-false}
./build/openmp/src/shipslosh tank cases/tank/sway_2d.yaml --out "$out" "$@"
/usr/bin/python3 tools/plot "$out/results.h5" --out "$out"
echo "done: results in $out (results.h5, results.xdmf for ParaView, PNG plots)"
