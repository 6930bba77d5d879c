#!/usr/bin/env bash
# call 4 (2026-12-24, fifth session): row lanes kept only where a row is written (compaction,
# PPE fill) and the cell-skipping pair search: CUDA unit tests, the study scene new against main
# (old bundle) on the same card, then R/l0 = 8's 23 ms with the new build
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-340} - (SECONDS - T0))); }
for b in new old; do
  d=.device/$b; mkdir -p $d
  [ -x $d/bin/mpsk ] || tar -C $d -mxJf .device/bundle_$b.tar.xz
done
export LD_LIBRARY_PATH=$PWD/.device/new/lib:${LD_LIBRARY_PATH:-}
N=$PWD/.device/new/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$N/mpsk" --version
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 120 "$N/mpsk_unit_tests" > "$OUT/suite_unit.log" 2>&1; echo "exit $?"; tail -n 2 "$OUT/suite_unit.log"
grep -E "FAILED|Failure" -A3 "$OUT/suite_unit.log" | head -20
for b in new old; do
  B=$PWD/.device/$b/bin
  echo "== bench study $b, $(left) s left"
  timeout 60 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --kernel-report --label study_$b > "$OUT/bench_study_$b.json" 2> "$OUT/kernels_study_$b.txt"; echo "exit $?"
  head -n 12 "$OUT/kernels_study_$b.txt"
done
for b in new old; do
  B=$PWD/.device/$b/bin
  [ "$(left)" -gt 60 ] || break
  echo "== study 40 ms $b, $(left) s left"
  timeout 100 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/s_$b --set simulation.end_time=0.04 \
    --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_$b.log" 2>&1
  echo "exit $?"; tail -n 6 "$OUT/study_$b.log" | cut -c1-400
done
[ "$(left)" -gt 100 ] || exit 0
echo "== crater R/l0 = 8, new, $(left) s left"
timeout $(($(left) - 5)) "$N/mpsk" run inputs/droplet_impact.toml -o /tmp/r8_new --set simulation.l0=0.000125 \
  --set simulation.dt=3.125e-5 --set simulation.end_time=0.023 --set output.interval=0.001 \
  --set output.progress_interval=30 > "$OUT/crater_r8_new.log" 2>&1
echo "exit $?"; tail -n 7 "$OUT/crater_r8_new.log" | cut -c1-400
