#!/usr/bin/env bash
# Packs a CUDA build for a bare GPU machine: the binaries plus every shared library they need
# beyond glibc and the CUDA runtime, in .device/ (ignored by git). There:
#   export LD_LIBRARY_PATH=$PWD/.device/lib:$LD_LIBRARY_PATH; .device/bin/mpsk --version
# Regression tests take MPSK_BINARY, MPSK_SOURCE_DIR and MPSK_WORK_DIR from the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/cuda-hopper}
mkdir -p .device/bin .device/lib
cp "$build/mpsk" "$build/tests/mpsk_unit_tests" "$build/tests/mpsk_regression_tests" .device/bin/
ldd "$build/mpsk" | awk '/=>/ {print $3}' |
  grep -v -E '/(libc|libm|libdl|libpthread|librt)\.so|libcudart' |
  while read -r lib; do cp -L "$lib" .device/lib/; done
du -sh .device
