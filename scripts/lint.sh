#!/usr/bin/env bash
# The tree against the repository's .clang-format (every C++ file), and the host code against
# .clang-tidy (bugprone, performance, functions of at most 150 lines), on the compile commands
# of an OpenMP build. Installs the two tools first (setup.sh --lint).
# Usage: scripts/lint.sh [--fix]   (--fix: reformat in place instead of checking)
set -euo pipefail
project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_root"
fix=0
[ "${1:-}" = "--fix" ] && fix=1
bash scripts/setup.sh --lint >/dev/null

mapfile -t sources < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [ "$fix" -eq 1 ]; then
  clang-format -i "${sources[@]}"
  echo "lint: formatted ${#sources[@]} files"
  exit 0
fi
if ! clang-format --dry-run --Werror "${sources[@]}" 2>/tmp/shipslosh-format.$$; then
  head -n 40 /tmp/shipslosh-format.$$ >&2
  rm -f /tmp/shipslosh-format.$$
  echo "lint: files differ from .clang-format; scripts/lint.sh --fix reformats them" >&2
  exit 1
fi
rm -f /tmp/shipslosh-format.$$
echo "lint: ${#sources[@]} files formatted as .clang-format says"

# Host code: what shipslosh_host compiles with the host compiler alone (the panel drivers are
# kernel code, docs/architecture.md), and the CLI.
[ -f build/openmp/compile_commands.json ] || bash scripts/build.sh openmp
mapfile -t host < <(python3 - <<'PY'
import json
seen = set()
for entry in json.load(open("build/openmp/compile_commands.json")):
    f = entry["file"]
    if "/src/host/" in f and not f.endswith(("hydro/radiation.cpp", "hydro/rankine_solver.cpp")):
        seen.add(f)
print("\n".join(sorted(seen)))
PY
)
log=$(mktemp)
if ! printf '%s\n' "${host[@]}" | xargs -P "$(nproc)" -n 1 clang-tidy -p build/openmp --quiet >"$log" 2>/dev/null; then
  grep -E "warning:|error:|note: .*threshold" "$log" | head -n 40 >&2
  rm -f "$log"
  echo "lint: clang-tidy found problems in the host code (.clang-tidy)" >&2
  exit 1
fi
rm -f "$log"
echo "lint: clang-tidy clean on ${#host[@]} host files"

# Kernel code and the panel drivers: only the size of functions (at most 150 lines, as for the
# host code), over every kernel header the kernels' translation units instantiate.
mapfile -t kernel < <(python3 - <<'PY'
import json
seen = set()
for entry in json.load(open("build/openmp/compile_commands.json")):
    f = entry["file"]
    if "/src/kernels/" in f or f.endswith(("hydro/radiation.cpp", "hydro/rankine_solver.cpp")):
        seen.add(f)
print("\n".join(sorted(seen)))
PY
)
log=$(mktemp)
if ! printf '%s\n' "${kernel[@]}" | xargs -P "$(nproc)" -n 1 clang-tidy -p build/openmp --quiet \
     --checks='-*,readability-function-size' --warnings-as-errors='*' --header-filter='src/.*' \
     >"$log" 2>/dev/null; then
  grep -E "warning:|error:|note: .*threshold" "$log" | sort -u | head -n 40 >&2
  rm -f "$log"
  echo "lint: functions over 150 lines in the kernel code" >&2
  exit 1
fi
rm -f "$log"
echo "lint: no function over 150 lines in ${#kernel[@]} kernel files"
