#!/usr/bin/env bash
# Installs everything shipslosh needs on Debian 12 (bookworm): Debian packages, and Kokkos 3.4.01
# (OpenMP + Serial) built from Debian's trilinos source package into an ignored prefix.
# `setup.sh --cuda` also installs Debian's CUDA 11.8 toolkit with g++-11 and builds a second
# Kokkos (Cuda + Serial, sm_80 and sm_90 code) into .deps/kokkos-cuda for the `cuda` preset.
# `setup.sh --lint` also installs clang-format and clang-tidy (scripts/lint.sh, run by CI).
# `setup.sh --bench` also installs OpenBLAS, the BLAS-rate reference the panel benchmark times.
# Idempotent and quiet when there is nothing to do. See docs/dependencies.md for why.
set -euo pipefail

with_cuda=0
with_lint=0
with_bench=0
for arg in "$@"; do
  case "$arg" in
    --cuda) with_cuda=1 ;;
    --lint) with_lint=1 ;;
    --bench) with_bench=1 ;;
    -h|--help) sed -n '2,8p' "$0" | cut -c3-; exit 0 ;;
    *) echo "setup: unknown option '$arg' (known: --cuda, --lint, --bench)" >&2; exit 2 ;;
  esac
done

project_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
deps_dir=${SHIPSLOSH_DEPS_DIR:-$project_root/.deps}
kokkos_prefix=$deps_dir/kokkos
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"

log() { printf 'setup: %s\n' "$*"; }

packages=(build-essential cmake git pkg-config ca-certificates dpkg-dev xz-utils
          libeigen3-dev libhdf5-dev hdf5-tools libyaml-cpp-dev libcli11-dev
          libopenmpi-dev openmpi-bin
          python3 python3-h5py python3-matplotlib python3-numpy python3-yaml)
backports_packages=(libcatch2-dev)
[ "$with_lint" -eq 0 ] || packages+=(clang-format clang-tidy)
[ "$with_bench" -eq 0 ] || packages+=(libopenblas0-pthread)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
need_catch=0
dpkg-query -W -f='${Version}' libcatch2-dev 2>/dev/null | grep -q '^3' || need_catch=1

# Extra apt sources (bookworm-backports for Catch2 v3, deb-src for trilinos), derived from the
# mirror already configured on this machine so that no host name is written anywhere.
extra_sources=/etc/apt/sources.list.d/shipslosh.sources
configured_mirror() {
  local uris=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    uris=$(awk '/^URIs:/{u=$2} /^Suites:/{ if ($0 ~ /bookworm( |$)/ && $0 !~ /security/) {print u; exit} }' \
           /etc/apt/sources.list.d/debian.sources)
  fi
  if [ -z "$uris" ] && [ -f /etc/apt/sources.list ]; then
    uris=$(awk '$1=="deb" && $3=="bookworm" {print $2; exit}' /etc/apt/sources.list)
  fi
  [ -n "$uris" ] || { echo "setup: cannot find the configured Debian mirror" >&2; exit 1; }
  printf '%s' "$uris"
}
ensure_extra_sources() {
  [ -f "$extra_sources" ] && return 0
  local uris
  uris=$(configured_mirror)
  log "adding bookworm-backports and deb-src entries for the configured mirror"
  $sudo_cmd tee "$extra_sources" >/dev/null <<SRC
Types: deb
URIs: $uris
Suites: bookworm-backports
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb-src
URIs: $uris
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt_updated=0
}

apt_updated=1
need_kokkos=0
[ -f "$kokkos_prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ] || \
  [ -f "$kokkos_prefix/lib64/cmake/Kokkos/KokkosConfig.cmake" ] || need_kokkos=1

if [ ${#missing[@]} -gt 0 ] || [ $need_catch -eq 1 ] || [ $need_kokkos -eq 1 ]; then
  [ -f "$extra_sources" ] || { ensure_extra_sources; }
  log "apt-get update"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get update -qq
fi
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ $need_catch -eq 1 ]; then
  log "installing Catch2 v3 from bookworm-backports"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    -t bookworm-backports "${backports_packages[@]}" >/dev/null
fi

if [ $need_kokkos -eq 1 ]; then
  src_dir=$deps_dir/src
  mkdir -p "$src_dir"
  tarball=$(ls "$src_dir"/trilinos_*.orig.tar.* 2>/dev/null | head -n 1 || true)
  if [ -z "$tarball" ]; then
    log "downloading Debian's trilinos source package (about 170 MB, once)"
    (cd "$src_dir" && apt-get source --download-only trilinos >/dev/null 2>&1 || true)
    tarball=$(ls "$src_dir"/trilinos_*.orig.tar.* 2>/dev/null | head -n 1 || true)
    [ -n "$tarball" ] || { echo "setup: could not download the trilinos source package" >&2; exit 1; }
  fi
  if [ ! -f "$src_dir/kokkos/CMakeLists.txt" ]; then
    log "extracting packages/kokkos from $(basename "$tarball")"
    rm -rf "$src_dir/kokkos" "$src_dir/extract"
    mkdir -p "$src_dir/extract"
    tar -xf "$tarball" -C "$src_dir/extract" --wildcards '*/packages/kokkos/*'
    mv "$src_dir"/extract/*/packages/kokkos "$src_dir/kokkos"
    rm -rf "$src_dir/extract"
  fi
  log "building Kokkos (OpenMP + Serial) into $kokkos_prefix"
  cmake -S "$src_dir/kokkos" -B "$src_dir/kokkos-build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON \
    -DCMAKE_INSTALL_PREFIX="$kokkos_prefix" -DCMAKE_POSITION_INDEPENDENT_CODE=ON >/dev/null
  cmake --build "$src_dir/kokkos-build" -j "$(nproc)" >/dev/null
  cmake --install "$src_dir/kokkos-build" >/dev/null
  rm -rf "$src_dir/kokkos-build"
  log "Kokkos installed"
fi

[ $with_cuda -eq 1 ] || exit 0

# CUDA: Debian's toolkit lives in non-free, and its driver library (libcuda1: needed to link, not
# to run, where the GPU machine's driver brings its own) pulls nvidia-support from contrib.
nonfree_sources=/etc/apt/sources.list.d/shipslosh-nonfree.sources
cuda_packages=(nvidia-cuda-toolkit g++-11)
cuda_missing=()
for p in "${cuda_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || cuda_missing+=("$p")
done
if [ ${#cuda_missing[@]} -gt 0 ]; then
  if [ ! -f "$nonfree_sources" ]; then
    log "adding the contrib and non-free components of the configured mirror"
    $sudo_cmd tee "$nonfree_sources" >/dev/null <<SRC
Types: deb
URIs: $(configured_mirror)
Suites: bookworm
Components: contrib non-free
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  fi
  log "apt-get update"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  log "installing ${cuda_missing[*]} (about 1.6 GB to download, once)"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${cuda_missing[@]}" >/dev/null
fi

# Kokkos with CUDA, compiled through scripts/cuda/nvcc.sh (nvcc 11.8, g++-11, sm_90 code beside
# Kokkos_ARCH_AMPERE80's sm_80: Kokkos 3.4 has no Hopper option and refuses to start on a GPU
# whose major compute capability its own kernels were not compiled for). Shared libraries, as
# the cuda preset builds its own: each binary then carries only its own device code, not a
# copy of every kernel (scripts/gpu_bundle.sh packs them all).
cuda_prefix=$deps_dir/kokkos-cuda
if [ ! -f "$cuda_prefix/lib/libkokkoscore.so" ] && [ ! -f "$cuda_prefix/lib64/libkokkoscore.so" ]; then
  src_dir=$deps_dir/src
  build_dir=$src_dir/kokkos-cuda-build
  cuda_log=$deps_dir/kokkos-cuda.log
  log "building Kokkos (Cuda + Serial, sm_80 + sm_90) into $cuda_prefix (log: $cuda_log)"
  rm -rf "$build_dir" "$cuda_prefix"
  export SHIPSLOSH_NVCC_WRAPPER=$src_dir/kokkos/bin/nvcc_wrapper
  # CMake's FindCUDAToolkit takes the first nvcc on PATH: Debian's, not /usr/local/cuda's.
  PATH=/usr/bin:$(printf '%s' "$PATH" | tr ':' '\n' | { grep -v '^/usr/local/cuda' || true; } | paste -sd: -)
  export PATH
  unset CUDA_PATH CUDA_HOME
  if ! { cmake -S "$src_dir/kokkos" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
           -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_COMPILER="$project_root/scripts/cuda/nvcc.sh" \
           -DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ENABLE_SERIAL=ON \
           -DKokkos_ARCH_AMPERE80=ON -DCMAKE_INSTALL_PREFIX="$cuda_prefix" \
           -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DBUILD_SHARED_LIBS=ON &&
         cmake --build "$build_dir" -j "$(nproc)" && cmake --install "$build_dir"; } \
       >"$cuda_log" 2>&1; then
    tail -n 30 "$cuda_log" >&2
    echo "setup: the CUDA Kokkos build failed, see $cuda_log" >&2
    exit 1
  fi
  rm -rf "$build_dir"
  log "Kokkos with CUDA installed"
fi
