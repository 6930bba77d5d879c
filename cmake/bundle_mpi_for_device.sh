#!/usr/bin/env bash
# Packs the CUDA + MPI build (preset cuda-hopper-mpi, target mpsk) with Debian's OpenMPI runtime
# for a bare GPU machine into .device/bundle-mpi.tar.xz: mpirun, orted, the MCA components that
# need nothing beyond shared memory and TCP (no UCX, libfabric, verbs or PSM), PMIx's plugins,
# the help texts, and every shared library they and mpsk need beyond glibc and the CUDA driver.
# perf/gpu_session.sh mpi unpacks it into .device/mpi and sets the relocation variables
# (OPAL_PREFIX, PMIX_PREFIX) that make OpenMPI look there instead of /usr.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/cuda-hopper-mpi}
arch=x86_64-linux-gnu
stage=$build/device-bundle-mpi
rm -rf "$stage"
ompi=$stage/prefix/lib/$arch/openmpi/lib/openmpi3 # where OPAL_PREFIX=prefix makes OpenMPI look
pmix=$stage/pmix2/lib/pmix                         # where PMIX_PREFIX=pmix2 does
mkdir -p "$stage/bin" "$stage/lib" "$ompi" "$pmix" "$stage/prefix/share" "$stage/pmix2/share"
cp "$build/mpsk" "$stage/bin/mpsk"
cp -L /usr/bin/orterun "$stage/bin/mpirun"
cp /usr/bin/orted "$stage/bin/"
for c in /usr/lib/$arch/openmpi/lib/openmpi3/*.so; do
  case $(basename "$c") in *ucx* | *ofi* | *openib* | *psm* | *verbs* | *java*) continue ;; esac
  cp "$c" "$ompi/"
done
cp /usr/lib/$arch/pmix2/lib/pmix/*.so "$pmix/"
cp -r /usr/share/openmpi "$stage/prefix/share/"
cp -r /usr/lib/$arch/pmix2/share/pmix "$stage/pmix2/share/"
# Every library the binaries and components load, except glibc's and the CUDA runtime's.
for f in "$stage"/bin/* "$ompi"/*.so "$pmix"/*.so; do ldd "$f" 2>/dev/null || true; done |
  awk '/=>/ && $3 ~ /^\// {print $3}' | sort -u |
  grep -v -E '/(libc|libm|libdl|libpthread|librt|libcuda)\.so|libcudart' |
  while read -r lib; do cp -L "$lib" "$stage/lib/"; done
mkdir -p .device
tar -C "$stage" -cJf .device/bundle-mpi.tar.xz .
du -sh .device/bundle-mpi.tar.xz
