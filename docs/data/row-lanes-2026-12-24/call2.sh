#!/usr/bin/env bash
# call 2 (2026-12-24, fifth session): the CUDA suites with row lanes, then the study scene's
# 40 ms and fixed-step benchmarks with the kernel report, new against main (old bundle), same card
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-590} - (SECONDS - T0))); }
for b in new old; do
  d=.device/$b; mkdir -p $d
  [ -x $d/bin/mpsk ] || tar -C $d -mxJf .device/bundle_$b.tar.xz
done
export LD_LIBRARY_PATH=$PWD/.device/new/lib:${LD_LIBRARY_PATH:-}
N=$PWD/.device/new/bin O=$PWD/.device/old/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$N/mpsk" --version
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 120 "$N/mpsk_unit_tests" > "$OUT/suite_unit.log" 2>&1; echo "exit $?"; tail -3 "$OUT/suite_unit.log"
grep -E "FAILED|Failure" "$OUT/suite_unit.log" | head -20
echo "== regression, $(left) s left"
MPSK_BINARY="$N/mpsk" MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg timeout 200 "$N/mpsk_regression_tests" > "$OUT/suite_regression.log" 2>&1; echo "exit $?"; tail -3 "$OUT/suite_regression.log"
grep -E "FAILED|Failure" "$OUT/suite_regression.log" | head -20
echo "== stability, $(left) s left"
MPSK_BINARY="$N/mpsk" MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/stab timeout 100 "$N/mpsk_stability_tests" > "$OUT/suite_stability.log" 2>&1; echo "exit $?"; tail -3 "$OUT/suite_stability.log"
for b in new old; do
  B=$PWD/.device/$b/bin
  echo "== bench study $b, $(left) s left"
  timeout 60 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --label study_$b > "$OUT/bench_study_$b.json" 2>&1; echo "exit $?"
  timeout 60 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --kernel-report --label study_$b > /dev/null 2> "$OUT/kernels_study_$b.txt"; echo "exit $?"
  head -14 "$OUT/kernels_study_$b.txt"
done
for b in new old; do
  B=$PWD/.device/$b/bin
  [ "$(left)" -gt 75 ] || break
  echo "== study 40 ms $b, $(left) s left"
  timeout 100 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/s_$b --set simulation.end_time=0.04 \
    --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_$b.log" 2>&1
  echo "exit $?"; tail -6 "$OUT/study_$b.log" | cut -c1-400
  cp /tmp/s_$b/crater.csv "$OUT/study_${b}_crater.csv"
done
"$N/mpsk" compare /tmp/s_old/frame_000004.h5 /tmp/s_new/frame_000004.h5 2>&1 | tail -2
