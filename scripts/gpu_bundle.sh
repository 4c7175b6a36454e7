#!/usr/bin/env bash
# Packs the CUDA build (build/cuda: `scripts/setup.sh --cuda && scripts/build.sh cuda`) into DIR,
# a folder that runs on a machine with nothing but an NVIDIA driver:
#   DIR/bin       shipslosh, the test and benchmark binaries (stripped of host symbols)
#   DIR/lib       every shared library they load that a bare Debian does not have, except
#                 libcuda (the driver's own)
#   DIR/repo      the cases and test data the tests and the default case read
#   DIR/check.sh  runs the unit and validation tests on Cuda, `shipslosh bench` and the default
#                 case, writing all results into one folder (its argument, default DIR/results)
# Usage: scripts/gpu_bundle.sh DIR [BUILD_DIR]
set -euo pipefail
project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ $# -ge 1 ] || { echo "usage: scripts/gpu_bundle.sh DIR [BUILD_DIR]" >&2; exit 2; }
bundle=$1
build=${2:-$project_root/build/cuda}
limit_mib=60

[ -x "$build/src/shipslosh" ] || { echo "gpu_bundle: no $build/src/shipslosh; build the cuda preset first" >&2; exit 2; }
grep -q '^#define KOKKOS_ENABLE_CUDA' "$(grep -m1 '^Kokkos_DIR:' "$build/CMakeCache.txt" | cut -d= -f2)/../../../include/KokkosCore_config.h" \
  || { echo "gpu_bundle: $build is not a CUDA build" >&2; exit 2; }

rm -rf "$bundle"
mkdir -p "$bundle/bin" "$bundle/lib" "$bundle/repo/tests"
binaries=("$build/src/shipslosh")
for b in "$build"/tests/test_* "$build"/benchmarks/bench_*; do
  [ -f "$b" ] && [ -x "$b" ] && binaries+=("$b")
done
for b in "${binaries[@]}"; do
  strip --strip-unneeded -o "$bundle/bin/$(basename "$b")" "$b"
done

# The libraries a bare system lacks: everything the loader resolves but the C library itself
# (libc, libm, the loader: they must match the machine's kernel interface) and the driver's libcuda.
system_library='^(linux-vdso|ld-linux|libc\.so|libm\.so|libpthread\.so|libdl\.so|librt\.so|libcuda\.so)'
for b in "${binaries[@]}"; do
  ldd "$b" | awk '/=> \// {print $1, $3}'
done | sort -u | while read -r name path; do
  if ! printf '%s\n' "$name" | grep -Eq "$system_library"; then
    cp -L "$path" "$bundle/lib/$name"
  fi
done
strip --strip-unneeded "$bundle"/lib/* 2>/dev/null || true

cp -r "$project_root/cases" "$bundle/repo/cases"
cp -r "$project_root/tests/data" "$bundle/repo/tests/data"
cp -r "$project_root/tools" "$bundle/repo/tools"
git -C "$project_root" rev-parse HEAD > "$bundle/COMMIT" 2>/dev/null || echo unknown > "$bundle/COMMIT"

cat > "$bundle/check.sh" <<'CHECK'
#!/usr/bin/env bash
# Runs the bundle's tests, benchmark and default case on this machine's GPU; everything it
# writes goes under one folder (the argument, default ./results next to this script).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
results=${1:-$here/results}
mkdir -p "$results"
export LD_LIBRARY_PATH=$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export SHIPSLOSH_SOURCE_DIR=$here/repo SHIPSLOSH_EXE=$here/bin/shipslosh
export OMP_PROC_BIND=false
cd "$here/repo"
summary=$results/summary.txt
: > "$summary"
step() {  # step NAME COMMAND...: runs it, keeps its output and its exit code
  local name=$1; shift
  local start=$(date +%s)
  "$@" > "$results/$name.log" 2>&1
  local rc=$?
  printf '%-28s exit %3d  %5d s\n' "$name" "$rc" "$(( $(date +%s) - start ))" | tee -a "$summary"
}
{ nvidia-smi || true; cat "$here/COMMIT"; } > "$results/machine.txt" 2>&1
step version "$here/bin/shipslosh" --version
for t in "$here"/bin/test_*; do
  name=$(basename "$t")
  [ "$name" = test_slow ] && continue
  step "$name" "$t" --reporter console --reporter "junit::out=$results/$name.xml"
done
step bench "$here/bin/shipslosh" bench --out "$results/bench"
step default_case "$here/bin/shipslosh" run cases/art/art.yaml --out "$results/art"
echo "check: results in $results" | tee -a "$summary"
CHECK
chmod +x "$bundle/check.sh"

size_mib=$(( $(du -sb "$bundle" | cut -f1) / 1048576 ))
echo "gpu_bundle: $bundle holds ${#binaries[@]} binaries and $(ls "$bundle/lib" | wc -l) libraries, ${size_mib} MiB"
if [ "$size_mib" -gt "$limit_mib" ]; then
  echo "gpu_bundle: larger than ${limit_mib} MiB" >&2
  exit 1
fi
