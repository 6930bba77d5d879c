#!/usr/bin/env bash
# One batch of GPU work on a bare machine that received the bundle of cmake/bundle_for_device.sh
# (call with carry [".device"]).
#   perf/gpu_session.sh tests   the CUDA unit and regression tests, a frame for the CUDA/OpenMP
#                               comparison, the run summary of hydrostatic_3d
#   perf/gpu_session.sh bench   perf/run_benchmarks.py --backend cuda (OPTIONS after the word)
#   perf/gpu_session.sh study   the drop-impact scene at full resolution (Table 1), to 40 ms
#   perf/gpu_session.sh all     study, tests and a short bench in one call (< 600 s)
# Results land in $OUT.
set -u
OUT=${OUT:-/tmp/mpsk-gpu}
mkdir -p "$OUT"
[ -f .device/bundle.tar.xz ] && tar -C .device -xJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
what=${1:-tests}
shift || true
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
ldd "$B/mpsk" | grep -i "not found"
"$B/mpsk" --version
case $what in
tests)
  echo "== unit"
  MPSK_SOURCE_DIR=$PWD timeout "${UNIT_SECONDS:-150}" "$B/mpsk_unit_tests" > "$OUT/unit.log" 2>&1
  echo "unit exit $?"
  grep -E "^\[  FAILED|PASSED|tests ran" "$OUT/unit.log"
  echo "== regression"
  MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg \
    timeout "${REGRESSION_SECONDS:-200}" "$B/mpsk_regression_tests" > "$OUT/regression.log" 2>&1
  echo "regression exit $?"
  grep -E "^\[  FAILED|PASSED|tests ran|hydrostatic|dam break|drop impact|noise" "$OUT/regression.log"
  echo "== hydrostatic_2d frame (compare with OpenMP)"
  "$B/mpsk" run inputs/hydrostatic_2d.toml -o "$OUT/h2d" --set output.interval=1.0 \
    --set output.progress_interval=0 | tail -2
  rm -f "$OUT/h2d/frame_000000.h5" "$OUT"/h2d/*.csv "$OUT"/h2d/*.xdmf
  ;;
bench)
  python3 perf/run_benchmarks.py --backend cuda --bench "$B/mpsk_bench" --out "$OUT" "$@"
  ;;
study)
  # 1 ms frames (the crater's maximum lasts a few ms); a frame is ~60 MB, over the 16 MiB that
  # comes back, so the slice pictures and a slab of the deepest frame are made here.
  every=${STUDY_INTERVAL:-0.001}
  timeout "${STUDY_SECONDS:-560}" "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/df \
    --set simulation.end_time=${STUDY_END:-0.04} --set output.interval=$every \
    --set output.progress_interval=30 "$@"
  echo "exit $?"
  tail -4 /tmp/df/timeseries.csv
  for f in crater.csv timeseries.csv; do cp /tmp/df/$f "$OUT/full_$f"; done
  deepest=$(python3 -c "import csv; r=max(csv.DictReader(open('/tmp/df/crater.csv')), key=lambda r: float(r['crater_depth']) if r['crater_depth'] != 'nan' else -1); print(round(float(r['time']) / $every))")
  frame=/tmp/df/frame_$(printf %06d "$deepest").h5
  echo "deepest frame $deepest"
  python3 docs/plot_slice.py "$frame" "$OUT/slice_speed.png" --field speed --slab "$OUT/slab.h5"
  python3 docs/plot_slice.py "$OUT/slab.h5" "$OUT/slice_pressure.png" --field pressure
  ;;
all)
  start=$SECONDS
  # The study first (the crater and the step time at full resolution are what is owed most).
  STUDY_SECONDS=${STUDY_SECONDS:-200} bash "$0" study
  UNIT_SECONDS=${UNIT_SECONDS:-60} REGRESSION_SECONDS=${REGRESSION_SECONDS:-120} bash "$0" tests
  left=$((${ALL_SECONDS:-540} - (SECONDS - start)))
  echo "== bench ($left s left)"
  timeout $left python3 perf/run_benchmarks.py --backend cuda --bench "$B/mpsk_bench" \
    --out "$OUT" --steps 5 "$@"
  rm -f "$OUT/results.csv"
  ;;
esac
