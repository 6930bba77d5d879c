#!/usr/bin/env bash
# Installs mpsk's Debian packages and builds Kokkos + Kokkos Kernels 3.4.1 from Debian's
# trilinos 13.2.0 source package into a cache outside the checkout (reused when present).
#
#   cmake/setup_dependencies.sh [FLAVOUR ...]
#
# FLAVOUR: openmp (default), openmp-debug (Kokkos bounds checking), cuda-sm90 (Hopper, H100),
#          cuda-sm61 (Pascal, TITAN X; needs a CUDA <= 12 toolkit, CUDA 13 cannot target it),
#          kokkos46-openmp (upstream Kokkos 4.6 for the compatibility check: built from the
#          release tarballs of $MPSK_THIRD_PARTY, default ../shared/third-party beside the
#          checkout; exits 3 when they are not there).
# Prefixes land in $HOME/.cache/mpsk/kokkos-3.4.1-FLAVOUR (kokkos-4.6-openmp), where
# CMakePresets.json looks.
set -euo pipefail

DEPS_DIR=$HOME/.cache/mpsk # CMakePresets.json looks here
TRILINOS_VERSION=13.2.0-4
KOKKOS_VERSION=3.4.1
JOBS=${MPSK_JOBS:-$(nproc)}
flavours=("$@")
[ ${#flavours[@]} -gt 0 ] || flavours=(openmp)

log() { printf '[setup] %s\n' "$*" >&2; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

install_debian_packages() {
  local pkgs=(libhdf5-dev libcli11-dev libtomlplusplus-dev libgtest-dev cmake g++ ninja-build
    python3-matplotlib python3-h5py python3-numpy dpkg-dev clang-14 libclang-rt-14-dev
    libadmesh-dev libhypre-dev libopenmpi-dev openmpi-bin) # ADMesh: STL; the last three: MPI
  local missing=()
  for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return
  log "installing Debian packages: ${missing[*]}"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# apt needs a deb-src entry for `apt-get source`: derive it from the existing deb entries.
ensure_deb_src() {
  local list=/etc/apt/sources.list.d/mpsk-deb-src.sources
  grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ && return
  grep -qs '^deb-src' /etc/apt/sources.list && return
  log "adding deb-src entries derived from /etc/apt/sources.list.d/debian.sources"
  sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | as_root tee "$list" >/dev/null
  as_root apt-get update -qq
}

fetch_kokkos_sources() {
  local src="$DEPS_DIR/src/trilinos-$TRILINOS_VERSION"
  if [ -f "$src/.extracted" ]; then echo "$src"; return; fi
  ensure_deb_src
  mkdir -p "$DEPS_DIR/src/download"
  (cd "$DEPS_DIR/src/download" && apt-get source --download-only "trilinos=$TRILINOS_VERSION" >&2)
  local tarball
  tarball=$(ls "$DEPS_DIR"/src/download/trilinos_*.orig.tar.* | head -n1)
  local top
  top=$(tar tf "$tarball" | head -n1 | cut -d/ -f1)
  log "extracting packages/kokkos and packages/kokkos-kernels from $(basename "$tarball")"
  rm -rf "$src" && mkdir -p "$src"
  tar xf "$tarball" -C "$src" --strip-components=1 "$top/packages/kokkos" "$top/packages/kokkos-kernels"
  touch "$src/.extracted"
  echo "$src"
}

# The three CUDA 13 fixes of DEPENDENCIES.md plus a HOPPER90 arch option, on a private copy.
patch_kokkos_for_cuda() {
  local kokkos=$1 arch=$2
  sed -i "s/^default_arch=\"sm_35\"/default_arch=\"$arch\"/" "$kokkos/bin/nvcc_wrapper"
  # CUDA 13's __half conversions break half_t: exclude the CUDA half implementation as on Kepler.
  sed -i 's/!(defined(KOKKOS_ARCH_KEPLER) ||/!(defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ARCH_KEPLER) ||/' \
    "$kokkos/core/src/Cuda/Kokkos_Cuda_Half.hpp"
  grep -q '(defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ARCH_KEPLER)' "$kokkos/core/src/Cuda/Kokkos_Cuda_Half.hpp" ||
    { log "could not patch Kokkos_Cuda_Half.hpp"; exit 1; }
  # cudaMemPrefetchAsync takes a cudaMemLocation and flags since CUDA 13.
  python3 - "$kokkos/core/src/Cuda/Kokkos_CudaSpace.cpp" <<'EOF'
import re, sys
path = sys.argv[1]
text = open(path).read()
pattern = re.compile(r'(\s*)(CUDA_SAFE_CALL\(\s*cudaMemPrefetchAsync\((.*?)\)\);)', re.S)
m = pattern.search(text)
if not m:
    sys.exit("cudaMemPrefetchAsync call not found")
args = [a.strip() for a in m.group(3).split(',')]
ptr, size, dev, stream = args
new = (f"{m.group(1)}#if CUDART_VERSION >= 13000{m.group(1)}cudaMemLocation mpsk_loc{{}};"
       f"{m.group(1)}mpsk_loc.type = cudaMemLocationTypeDevice;{m.group(1)}mpsk_loc.id = {dev};"
       f"{m.group(1)}CUDA_SAFE_CALL(cudaMemPrefetchAsync({ptr}, {size}, mpsk_loc, 0, {stream}));"
       f"{m.group(1)}#else{m.group(1)}{m.group(2)}{m.group(1)}#endif")
open(path, 'w').write(text[:m.start()] + new + text[m.end():])
EOF
  # Hopper option: same grouping as AMPERE80.
  local archc="$kokkos/cmake/kokkos_arch.cmake"
  if ! grep -q HOPPER90 "$archc"; then
    sed -i 's/^\(KOKKOS_ARCH_OPTION(AMPERE86 .*\)$/\1\nKOKKOS_ARCH_OPTION(HOPPER90       GPU      "NVIDIA Hopper generation CC 9.0")/' "$archc"
    sed -i 's/^\(CHECK_CUDA_ARCH(AMPERE86 *sm_86)\)$/\1\nCHECK_CUDA_ARCH(HOPPER90  sm_90)/' "$archc"
    sed -i 's/IF (KOKKOS_ARCH_AMPERE80 OR KOKKOS_ARCH_AMPERE86)/IF (KOKKOS_ARCH_AMPERE80 OR KOKKOS_ARCH_AMPERE86 OR KOKKOS_ARCH_HOPPER90)/' "$archc"
    sed -i 's/^\(#cmakedefine KOKKOS_ARCH_AMPERE86\)$/\1\n#cmakedefine KOKKOS_ARCH_HOPPER90/' \
      "$kokkos/cmake/KokkosCore_config.h.in"
    grep -q 'CHECK_CUDA_ARCH(HOPPER90' "$archc" || { log "could not add HOPPER90 to $archc"; exit 1; }
  fi
}

# Two fixes to Kokkos Kernels 3.4.1; DIR: the sources or an installed include/. It buckets a
# reverse map (the Gauss-Seidel colouring) with a shift of ceil(log2(n / 1024)), negative below
# 512 rows: undefined behaviour (UBSan), hit by small SGS blocks. Clamp it at 0, what the
# bucketing means there.
patch_kokkos_kernels() {
  local dir=$1 f
  local unpatched='lno_t (ceil(log(double (num_forward_elements) / scale_size)/log(2)))'
  for f in $(grep -rlF "$unpatched;" "$dir" --include='KokkosKernels_*Utils.hpp' || true); do
    sed -i "s|$unpatched;|double (num_forward_elements) > scale_size ? $unpatched : 0; // mpsk: never negative|" "$f"
  done
  ! grep -rqF "$unpatched;" "$dir" --include='KokkosKernels_*Utils.hpp' ||
    { log "could not patch the reverse map in $dir"; exit 1; }
  # Its hash-map accumulator (SpGEMM) takes the code path for GPUs whose warp lanes run
  # independently only on Volta; Turing, Ampere and Hopper run them so too, and there the other
  # path read out of bounds and the multigrid's set-up hung (an H200, 2026-12-23). Upstream's fix
  # (kokkos-kernels PR 1927, Trilinos PR 12097) widens the same guards.
  local volta='defined(KOKKOS_ARCH_VOLTA) || defined(KOKKOS_ARCH_VOLTA70) || defined(KOKKOS_ARCH_VOLTA72)'
  local later='defined(KOKKOS_ARCH_TURING75) || defined(KOKKOS_ARCH_AMPERE80) || defined(KOKKOS_ARCH_AMPERE86) || defined(KOKKOS_ARCH_HOPPER90)'
  for f in $(grep -rlF "$volta" "$dir" --include='KokkosKernels_HashmapAccumulator.hpp' \
    --include='KokkosSparse_spgemm_impl_compression.hpp' || true); do
    sed -i "s/$volta *\$/$volta || $later/" "$f"
  done
  ! grep -rqE "VOLTA72\) *\$" "$dir" --include='KokkosKernels_HashmapAccumulator.hpp' \
    --include='KokkosSparse_spgemm_impl_compression.hpp' ||
    { log "could not widen the independent-lanes guards in $dir"; exit 1; }
}

build_flavour() {
  local flavour=$1 src=$2
  local prefix="$DEPS_DIR/kokkos-$KOKKOS_VERSION-$flavour"
  if [ -f "$prefix/.complete" ]; then
    patch_kokkos_kernels "$prefix/include" # header-only kernels: a cache from before the fix
    log "$flavour: cached at $prefix"
    return
  fi
  local work="$DEPS_DIR/build/$flavour"
  rm -rf "$work" "$prefix" && mkdir -p "$work"
  cp -r "$src/packages/kokkos" "$work/kokkos-src"
  local kopts=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON
    -DCMAKE_INSTALL_PREFIX="$prefix" -DBUILD_SHARED_LIBS=OFF -DCMAKE_POSITION_INDEPENDENT_CODE=ON)
  local cxx=g++
  case $flavour in
  openmp) kopts+=(-DKokkos_ENABLE_OPENMP=ON) ;;
  openmp-debug)
    kopts+=(-DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_DEBUG=ON -DKokkos_ENABLE_DEBUG_BOUNDS_CHECK=ON)
    kopts[0]=-DCMAKE_BUILD_TYPE=RelWithDebInfo
    ;;
  cuda-sm90 | cuda-sm61)
    local sm=${flavour#cuda-} arch
    [ "$sm" = sm90 ] && arch=HOPPER90 || arch=PASCAL61
    patch_kokkos_for_cuda "$work/kokkos-src" "sm_${sm#sm}"
    cxx="$work/kokkos-src/bin/nvcc_wrapper"
    export NVCC_WRAPPER_DEFAULT_COMPILER=g++
    kopts+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON
      "-DKokkos_ARCH_$arch=ON")
    ;;
  *) log "unknown flavour '$flavour' (expected openmp, openmp-debug, cuda-sm90, cuda-sm61)"; exit 2 ;;
  esac
  log "$flavour: building Kokkos $KOKKOS_VERSION"
  cmake -S "$work/kokkos-src" -B "$work/kokkos-build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" "${kopts[@]}" >"$work/kokkos.log"
  cmake --build "$work/kokkos-build" -j "$JOBS" >>"$work/kokkos.log"
  cmake --install "$work/kokkos-build" >>"$work/kokkos.log"
  # The installed wrapper is the patched copy; later builds use it as their compiler.
  [ "$cxx" != g++ ] && cxx="$prefix/bin/nvcc_wrapper"
  log "$flavour: building Kokkos Kernels $KOKKOS_VERSION (no ETI: header-instantiated kernels)"
  patch_kokkos_kernels "$src/packages/kokkos-kernels/src"
  local kkopts=()
  for opt in $(grep -ho 'KokkosKernels_INST_[A-Z0-9_]*' "$src/packages/kokkos-kernels/cmake/kokkoskernels_eti"*.cmake \
    "$src/packages/kokkos-kernels/CMakeLists.txt" 2>/dev/null | sort -u); do
    kkopts+=("-D$opt=OFF")
  done
  cmake -S "$src/packages/kokkos-kernels" -B "$work/kk-build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" -DKokkos_ROOT="$prefix" \
    -DKokkosKernels_ENABLE_TPL_CUSPARSE=OFF -DKokkosKernels_ENABLE_TPL_CUBLAS=OFF \
    -DKokkosKernels_ENABLE_TESTS=OFF -DKokkosKernels_ENABLE_EXAMPLES=OFF "${kkopts[@]}" >"$work/kk.log"
  cmake --build "$work/kk-build" -j "$JOBS" >>"$work/kk.log"
  cmake --install "$work/kk-build" >>"$work/kk.log"
  touch "$prefix/.complete"
  rm -rf "$work/kokkos-build" "$work/kk-build"
  log "$flavour: installed at $prefix"
}

# Upstream Kokkos 4.6.01 and Kokkos Kernels 4.6.02 (OpenMP + Serial, double only, no TPLs), the
# build ../shared/third-party/README.md describes: does mpsk still build and pass against current
# Kokkos ("Kokkos 3.4+ or 4.x").
build_kokkos46() {
  local prefix="$DEPS_DIR/kokkos-4.6-openmp"
  if [ -f "$prefix/.complete" ]; then log "kokkos46-openmp: cached at $prefix"; return; fi
  local here tp
  here=$(cd "$(dirname "$0")/.." && pwd)
  tp=${MPSK_THIRD_PARTY:-$here/../shared/third-party}
  if [ ! -f "$tp/kokkos-4.6.01.tar.xz" ] || [ ! -f "$tp/kokkos-kernels-4.6.02.tar.xz" ]; then
    log "kokkos46-openmp: no Kokkos 4.6 tarballs in $tp (set MPSK_THIRD_PARTY)"
    exit 3
  fi
  local work="$DEPS_DIR/build/kokkos46-openmp"
  rm -rf "$work" "$prefix" && mkdir -p "$work/kokkos-src" "$work/kk-src"
  tar xJf "$tp/kokkos-4.6.01.tar.xz" -C "$work/kokkos-src" --strip-components=1
  tar xJf "$tp/kokkos-kernels-4.6.02.tar.xz" -C "$work/kk-src" --strip-components=1
  log "kokkos46-openmp: building Kokkos 4.6.01"
  cmake -S "$work/kokkos-src" -B "$work/kokkos-build" -G Ninja -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON \
    -DKokkos_ENABLE_OPENMP=ON -DCMAKE_INSTALL_PREFIX="$prefix" -DBUILD_SHARED_LIBS=OFF \
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON >"$work/kokkos.log"
  cmake --build "$work/kokkos-build" -j "$JOBS" >>"$work/kokkos.log"
  cmake --install "$work/kokkos-build" >>"$work/kokkos.log"
  log "kokkos46-openmp: building Kokkos Kernels 4.6.02"
  cmake -S "$work/kk-src" -B "$work/kk-build" -G Ninja -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" -DKokkos_ROOT="$prefix" \
    -DKokkosKernels_INST_DOUBLE=ON -DKokkosKernels_ADD_DEFAULT_ETI=OFF \
    -DKokkosKernels_ENABLE_TPL_BLAS=OFF -DKokkosKernels_ENABLE_TPL_LAPACK=OFF \
    -DKokkosKernels_ENABLE_TESTS=OFF -DKokkosKernels_ENABLE_EXAMPLES=OFF >"$work/kk.log"
  cmake --build "$work/kk-build" -j "$JOBS" >>"$work/kk.log"
  cmake --install "$work/kk-build" >>"$work/kk.log"
  touch "$prefix/.complete"
  rm -rf "$work"
  log "kokkos46-openmp: installed at $prefix"
}

install_debian_packages
src=""
for f in "${flavours[@]}"; do
  if [ "$f" = kokkos46-openmp ]; then
    build_kokkos46
  else
    [ -n "$src" ] || src=$(fetch_kokkos_sources)
    build_flavour "$f" "$src"
  fi
done
