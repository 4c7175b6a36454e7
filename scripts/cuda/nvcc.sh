#!/usr/bin/env bash
# The C++ compiler of every CUDA build (the Kokkos one in scripts/setup.sh and the `cuda`
# preset): Kokkos' nvcc_wrapper over Debian's nvcc 11.8 with g++-11 as the host compiler.
# - The CUDA 13 some machines carry under /usr/local/cuda (with links in /usr/local/bin) has no
#   Kokkos that supports it: the toolkit is named here, /usr/local/cuda* leaves PATH and /usr/bin
#   comes first, since nvcc 11.8 takes ptxas, fatbinary and nvlink from PATH (CUDA 13's ptxas
#   knows no sm_35, nvcc_wrapper's default, and writes images CUDA 11.8's tools cannot read).
# - Kokkos_ARCH_AMPERE80 gives sm_80; sm_90 code is added for Hopper, since Kokkos 3.4 aborts at
#   start-up when its kernels' major compute capability is not the device's (PTX for 8.0 would
#   JIT on a 9.0 device, but reports 8.0). nvcc_wrapper refuses a second architecture flag, so
#   it travels in NVCC_APPEND_FLAGS, which nvcc reads itself.
# - The device code is stored compressed (-Xfatbin=-compress-all; the driver unpacks it at load):
#   the sloshing core's object 13.4 -> 9.1 MB, which keeps the GPU bundle within its 60 MiB.
# Each setting may be overridden from the environment.
set -euo pipefail
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
project_root=$(cd "$script_dir/../.." && pwd)
deps_dir=${SHIPSLOSH_DEPS_DIR:-$project_root/.deps}
wrapper=${SHIPSLOSH_NVCC_WRAPPER:-$deps_dir/kokkos-cuda/bin/nvcc_wrapper}
PATH=$(printf '%s' "$PATH" | tr ':' '\n' | { grep -v '^/usr/local/cuda' || true; } | paste -sd: -)
export PATH=/usr/bin:$PATH
LIBRARY_PATH=$(printf '%s' "${LIBRARY_PATH:-}" | tr ':' '\n' | { grep -v '^/usr/local/cuda' || true; } | paste -sd: -)
export LIBRARY_PATH
unset CUDA_HOME CUDA_PATH
export CUDA_ROOT=${SHIPSLOSH_CUDA_ROOT:-/usr/lib/nvidia-cuda-toolkit}
export NVCC_WRAPPER_DEFAULT_COMPILER=${SHIPSLOSH_CUDA_HOST_COMPILER:-g++-11}
export NVCC_APPEND_FLAGS="${NVCC_APPEND_FLAGS:-} ${SHIPSLOSH_CUDA_EXTRA_ARCH:--gencode=arch=compute_90,code=sm_90} -Xfatbin=-compress-all"
exec "$wrapper" "$@"
