#!/usr/bin/env bash
# Configures and builds one preset (default: openmp) quietly; the full log stays in build/.
# Usage: scripts/build.sh [preset] [extra cmake -D options...]
set -euo pipefail
project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_root"
preset=${1:-openmp}
shift || true
mkdir -p build
log=build/$preset.log
echo "build: configuring and building the '$preset' preset (log: $log)"
if ! { cmake --preset "$preset" "$@" && cmake --build --preset "$preset" -j "$(nproc)"; } >"$log" 2>&1; then
  tail -n 40 "$log" >&2
  echo "build: failed, see $log" >&2
  exit 1
fi
