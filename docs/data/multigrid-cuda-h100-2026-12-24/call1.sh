#!/usr/bin/env bash
# call 1 of 2026-12-24 (third session): filtered prolongator + deterministic GPU products, amg as CUDA default
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
tar -C .device -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$B/mpsk" --version
echo "== unit"; date +%s
MPSK_SOURCE_DIR=$PWD timeout 150 "$B/mpsk_unit_tests" > "$OUT/unit.log" 2>&1; echo "unit exit $?"
grep -E "^\[  FAILED|PASSED|accumulator|measured .* MiB" "$OUT/unit.log"
echo "== study scene, 3 steps from cold, each accumulator, memory report"; date +%s
for acc in dense hashed; do
  MPSK_AMG_ACCUMULATOR=$acc timeout 90 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 3 --warmup 0 \
    --memory-report --label study_cold_$acc > "$OUT/bench_cold_$acc.txt" 2>&1
  echo "$acc exit $?"; grep -E "memory|peak" "$OUT/bench_cold_$acc.txt" | head -12; tail -1 "$OUT/bench_cold_$acc.txt" | cut -c1-600
done
echo "== coarse drop to 5 ms twice: bit for bit?"; date +%s
for k in 1 2; do timeout 60 "$B/mpsk" run inputs/droplet_impact_coarse.toml -o /tmp/cd$k --set simulation.end_time=0.005 \
  --set output.interval=0.005 --set output.progress_interval=0 > "$OUT/coarse_$k.log" 2>&1; echo "run $k exit $?"; tail -3 "$OUT/coarse_$k.log"; done
"$B/mpsk" compare "$(ls /tmp/cd1/frame_*.h5 | tail -1)" "$(ls /tmp/cd2/frame_*.h5 | tail -1)"
echo "== study scene 40 ms, amg default (dense, filtered)"; date +%s
timeout 150 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/study --set simulation.end_time=0.04 \
  --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_amg.log" 2>&1
echo "study exit $?"; tail -5 "$OUT/study_amg.log"
cp /tmp/study/crater.csv "$OUT/study_amg_crater.csv"; gzip -c /tmp/study/timeseries.csv > "$OUT/study_amg_timeseries.csv.gz"; rm -rf /tmp/study
echo "== study scene 40 ms, the previous multigrid (hashed, unfiltered)"; date +%s
MPSK_AMG_ACCUMULATOR=hashed MPSK_AMG_UNFILTERED=1 timeout 120 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/study0 --set simulation.end_time=0.04 \
  --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_amg_previous.log" 2>&1
echo "study exit $?"; tail -5 "$OUT/study_amg_previous.log"
cp /tmp/study0/crater.csv "$OUT/study_amg_previous_crater.csv"; rm -rf /tmp/study0
echo "== regression"; date +%s
MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg timeout 100 "$B/mpsk_regression_tests" --gtest_filter="Restart.*:Hydrostatic.*" > "$OUT/regression.log" 2>&1
echo "regression exit $?"; grep -E "^\[  FAILED|PASSED|tests ran" "$OUT/regression.log"
date +%s
