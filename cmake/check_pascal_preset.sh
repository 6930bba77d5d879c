#!/usr/bin/env bash
# What can be checked of the TITAN X (Pascal, sm_61) build on a machine whose CUDA toolkit cannot
# target it (CUDA 13 dropped sm_61): the preset's cache variables, the Kokkos architecture the
# setup script selects for it, the nvcc flag Kokkos derives from that, and the toolkit's answer.
# With a CUDA <= 12 toolkit it says so and prints the two commands that build for real.
set -euo pipefail
cd "$(dirname "$0")/.."
fail() { echo "check_pascal_preset: FAIL: $*"; exit 1; }
ok() { echo "check_pascal_preset: ok: $*"; }

# 1. The preset builds against the sm_61 flavour of Kokkos, through its nvcc_wrapper.
preset=$(python3 - <<'PY'
import json
p = {c["name"]: c for c in json.load(open("CMakePresets.json"))["configurePresets"]}["cuda-pascal"]
v = p["cacheVariables"]
print(v["Kokkos_ROOT"], v["CMAKE_CXX_COMPILER"], v["CMAKE_BUILD_TYPE"])
PY
)
read -r root cxx type <<<"$preset"
[[ $root == *"/kokkos-3.4.1-cuda-sm61" ]] || fail "cuda-pascal Kokkos_ROOT is $root"
[[ $cxx == "$root/bin/nvcc_wrapper" ]] || fail "cuda-pascal compiler is $cxx"
[[ $type == Release ]] || fail "cuda-pascal build type is $type"
ok "preset cuda-pascal: Kokkos_ROOT=$root, CMAKE_CXX_COMPILER=$cxx, $type"

# 2. The setup script's cuda-sm61 flavour turns on Kokkos_ARCH_PASCAL61 and makes sm_61 the
#    wrapper's default architecture (the same code path that built and ran cuda-sm90).
grep -q '\[ "$sm" = sm90 \] && arch=HOPPER90 || arch=PASCAL61' cmake/setup_dependencies.sh ||
  fail "setup_dependencies.sh no longer maps cuda-sm61 to Kokkos_ARCH_PASCAL61"
grep -q 'patch_kokkos_for_cuda "$work/kokkos-src" "sm_${sm#sm}"' cmake/setup_dependencies.sh ||
  fail "setup_dependencies.sh no longer sets the wrapper's default arch from the flavour"
ok "setup_dependencies.sh cuda-sm61: -DKokkos_ARCH_PASCAL61=ON, nvcc_wrapper default_arch=sm_61"

# 3. Kokkos 3.4.1 (Debian's trilinos source) turns PASCAL61 into -arch=sm_61.
arch_cmake=$(ls "${MPSK_DEPS_DIR:-$HOME/.cache/mpsk}"/src/trilinos-*/packages/kokkos/cmake/kokkos_arch.cmake 2>/dev/null | head -1 || true)
if [ -n "$arch_cmake" ]; then
  grep -Eq 'CHECK_CUDA_ARCH\(PASCAL61 +sm_61\)' "$arch_cmake" || fail "$arch_cmake lacks PASCAL61 -> sm_61"
  ok "Kokkos maps PASCAL61 to nvcc -arch=sm_61 ($arch_cmake)"
else
  echo "check_pascal_preset: skipped: Kokkos sources not unpacked (run cmake/setup_dependencies.sh)"
fi

# 4. The toolkit: can it compile for sm_61?
if command -v nvcc >/dev/null; then
  tmp=$(mktemp -d)
  echo '__global__ void k() {}' >"$tmp/k.cu"
  if nvcc -arch=sm_61 -c "$tmp/k.cu" -o "$tmp/k.o" 2>"$tmp/err"; then
    ok "$(nvcc --version | tail -1): compiles sm_61; build for real with
    cmake/setup_dependencies.sh cuda-sm61 && cmake --preset cuda-pascal && cmake --build build/cuda-pascal"
  else
    echo "check_pascal_preset: expected: $(nvcc --version | grep release | sed 's/.*release/CUDA/') cannot target the TITAN X: $(head -1 "$tmp/err")"
    echo "check_pascal_preset: the Pascal build needs a CUDA <= 12 toolkit (see perf/README.md)"
  fi
  rm -rf "$tmp"
fi
