#!/usr/bin/env bash
# call 1 (2026-12-24, sixth session): the multigrid's finest residuals from mpsk's own product,
# its values in single or double precision, against what landed (b4c5f92: Kokkos Kernels'
# product), on one card: the CUDA unit tests, the kernel report of the study scene, its 40 ms,
# then R/l0 = 8's 23 ms with the new default.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-580} - (SECONDS - T0))); }
for b in new landed; do
  d=.device/$b; mkdir -p $d
  [ -x $d/bin/mpsk ] || tar -C $d -mxJf .device/bundle_$b.tar.xz
done
export LD_LIBRARY_PATH=$PWD/.device/new/lib:${LD_LIBRARY_PATH:-}
N=$PWD/.device/new/bin L=$PWD/.device/landed/bin
DOUBLE='pressure.multigrid_values="double"'
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$N/mpsk" --version
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 150 "$N/mpsk_unit_tests" > "$OUT/suite_unit.log" 2>&1; echo "exit $?"
tail -n 2 "$OUT/suite_unit.log"; grep -E "FAILED|Failure" -A3 "$OUT/suite_unit.log" | head -20
grep -E "finest level single|RowLanes|FinestResidual" "$OUT/suite_unit.log" | head -12
bench() { # name binary [--set ...]
  local name=$1 bin=$2; shift 2
  echo "== bench study $name, $(left) s left"
  timeout 80 "$bin/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --kernel-report \
    --label study_$name "$@" > "$OUT/bench_study_$name.json" 2> "$OUT/kernels_study_$name.txt"
  echo "exit $?"; head -n 8 "$OUT/kernels_study_$name.txt"
}
bench landed "$L"
bench single "$N"
bench double "$N" --set "$DOUBLE"
study() { # name binary [--set ...]
  local name=$1 bin=$2; shift 2
  [ "$(left)" -gt 70 ] || return
  echo "== study 40 ms $name, $(left) s left"
  timeout 100 "$bin/mpsk" run inputs/droplet_impact.toml -o /tmp/s_$name --set simulation.end_time=0.04 \
    --set output.interval=0.01 --set output.progress_interval=10 "$@" > "$OUT/study_$name.log" 2>&1
  echo "exit $?"; tail -n 6 "$OUT/study_$name.log" | cut -c1-400
  cp /tmp/s_$name/crater.csv "$OUT/study_${name}_crater.csv" 2>/dev/null
}
study landed "$L"
study single "$N"
"$N/mpsk" compare /tmp/s_landed/frame_000004.h5 /tmp/s_single/frame_000004.h5 2>&1 | tail -n 3
[ "$(left)" -gt 150 ] || exit 0
echo "== crater R/l0 = 8, new, $(left) s left"
timeout $(($(left) - 5)) "$N/mpsk" run inputs/droplet_impact.toml -o /tmp/r8 --set simulation.l0=0.000125 \
  --set simulation.dt=3.125e-5 --set simulation.end_time=0.023 --set output.interval=0.001 \
  --set output.progress_interval=30 > "$OUT/crater_r8_single.log" 2>&1
echo "exit $?"; tail -n 7 "$OUT/crater_r8_single.log" | cut -c1-400
cp /tmp/r8/crater.csv "$OUT/crater_r8_single_crater.csv" 2>/dev/null
