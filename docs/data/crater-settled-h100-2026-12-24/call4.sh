#!/usr/bin/env bash
# call 4 (2026-12-24, seventh session): the final code's CUDA unit tests, the coarse drop's
# regression test (the pool before contact), a benchmark record with the roof, and copy-kernel
# variants (a throwaway build of mpsk_bench) to find what caps Kokkos 3.4's RangePolicy copy.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
xz -dc .device/variants.xz > $d/bin/mpsk_bench_variants; chmod +x $d/bin/mpsk_bench_variants
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$B/mpsk" --version
MPSK_COPY_VARIANTS=1 "$B/mpsk_bench_variants" x 2>&1 | tail -n 2
MPSK_COPY_VARIANTS=1 "$B/mpsk_bench_variants" x 2>&1 | tail -n 2
echo "== bench study, $(left) s left"
timeout 90 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 10 --warmup 3 --label study > "$OUT/bench_study.json" 2> "$OUT/bench_study.err"
echo "exit $?"; python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print({k: r[k] for k in ['seconds_per_step','cg_iterations_mean','copy_bandwidth','deep_copy_bandwidth','read_bandwidth','roof_bandwidth','spmv_bandwidth','spmv_over_floor']})" "$OUT/bench_study.json"
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 200 "$B/mpsk_unit_tests" > "$OUT/suite_unit.log" 2>&1; echo "exit $?"
tail -n 3 "$OUT/suite_unit.log"; grep -E "FAILED|Failure" -A3 "$OUT/suite_unit.log" | head -20
grep -E "^\[       OK \] (Probes|CostModel)" "$OUT/suite_unit.log"
echo "== regression DropletImpact, $(left) s left"
mkdir -p /tmp/rw
MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/rw timeout 200 "$B/mpsk_regression_tests" --gtest_filter='DropletImpact.*' > "$OUT/suite_regression_droplet.log" 2>&1; echo "exit $?"
grep -E "pool before|coarse drop|OK|FAILED|Failure" "$OUT/suite_regression_droplet.log" | head
echo "== done, $(left) s left"
