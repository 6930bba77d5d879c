#!/usr/bin/env bash
# call 3 (2026-12-24, sixth session): the finest residual's lanes a row (32 as landed in call 1's
# build, 16 and 8: variant mpsk_bench binaries of the same code), then perf/gpu_session.sh mpi.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
mkdir -p .device/new .device/var
tar -C .device/new -mxJf .device/bundle_new.tar.xz
tar -C .device/var -mxJf .device/variants.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/new/lib:${LD_LIBRARY_PATH:-}
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
for v in 32 16 8; do
  B=$PWD/.device/var/l$v; [ $v = 32 ] && B=$PWD/.device/new/bin
  echo "== bench study, $v lanes a row"
  timeout 80 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --kernel-report \
    --label study_lanes$v > "$OUT/bench_study_lanes$v.json" 2> "$OUT/kernels_study_lanes$v.txt"
  echo "exit $?"; grep -E "fineResidual|Dynamic" "$OUT/kernels_study_lanes$v.txt"
  grep -o '"seconds_per_step": [0-9.e-]*' "$OUT/bench_study_lanes$v.json"
done
echo "== perf/gpu_session.sh mpi"
MPI_SECONDS=100 bash perf/gpu_session.sh mpi
