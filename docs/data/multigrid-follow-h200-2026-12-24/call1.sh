#!/usr/bin/env bash
# call 1 of 2026-12-24 (fourth session): the owed CUDA suites with amg as CUDA's default, then the
# study scene with a softer prolongator filter (MPSK_AMG_PROLONGATOR_STRENGTH, a temporary switch)
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
tar -C .device -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$B/mpsk" --version
echo "== unit"; date +%s
MPSK_SOURCE_DIR=$PWD timeout 130 "$B/mpsk_unit_tests" > "$OUT/unit.log" 2>&1; echo "unit exit $?"
grep -E "^\[  FAILED|PASSED|tests ran|measured .* MiB" "$OUT/unit.log" | head -20
echo "== regression"; date +%s
MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg timeout 170 "$B/mpsk_regression_tests" > "$OUT/regression.log" 2>&1
echo "regression exit $?"; grep -E "^\[  FAILED|PASSED|tests ran|^\[       OK" "$OUT/regression.log" | cut -c1-150
echo "== stability"; date +%s
MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/stab timeout 150 "$B/mpsk_stability_tests" > "$OUT/stability.log" 2>&1
echo "stability exit $?"; grep -E "^\[  FAILED|PASSED|tests ran|^\[       OK" "$OUT/stability.log" | cut -c1-150
echo "== study scene 40 ms, prolongator filter 0.3 ($(left) s left)"; date +%s
MPSK_AMG_PROLONGATOR_STRENGTH=0.3 timeout $(($(left) - 5)) "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/study3 --set simulation.end_time=0.04 \
  --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_theta03.log" 2>&1
echo "study exit $?"; tail -6 "$OUT/study_theta03.log"
cp /tmp/study3/crater.csv "$OUT/study_theta03_crater.csv"; gzip -c /tmp/study3/timeseries.csv > "$OUT/study_theta03_timeseries.csv.gz"
date +%s
