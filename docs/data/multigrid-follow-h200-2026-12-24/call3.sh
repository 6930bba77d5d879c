#!/usr/bin/env bash
# call 3: the prolongator filter (0 = none, 0.3) with the hierarchy followed and rebuilt when its
# extra iterations pass 110; then R/l0 = 8 with the faster
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((590 - (SECONDS - T0))); }
[ -x .device/bin/mpsk ] || tar -C .device -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
best=""; bestt=1e9
for th in 0 0.3; do
  tag=theta${th}_amortized110
  echo "== study 40 ms: $tag, $(left) s left"; date +%s
  MPSK_AMG_PROLONGATOR_STRENGTH=$th MPSK_AMG_AMORTIZE=110 timeout 100 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/s_$tag --set simulation.end_time=0.04 \
    --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_$tag.log" 2>&1
  echo "exit $?"; tail -6 "$OUT/study_$tag.log" | cut -c1-400
  gzip -c /tmp/s_$tag/timeseries.csv > "$OUT/study_${tag}_timeseries.csv.gz"; rm -rf /tmp/s_$tag
  t=$(grep -o "in [0-9.]* s wall" "$OUT/study_$tag.log" | grep -o "[0-9.]*")
  if python3 -c "import sys; sys.exit(0 if $t < $bestt else 1)"; then best=$th; bestt=$t; fi
done
echo "== crater R/l0 = 8, filter $best, amortized 110, $(left) s left"; date +%s
MPSK_AMG_PROLONGATOR_STRENGTH=$best MPSK_AMG_AMORTIZE=110 timeout $(($(left) - 10)) "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r8 --set simulation.l0=0.000125 \
  --set simulation.dt=3.125e-5 --set simulation.end_time=0.023 --set output.interval=0.001 \
  --set output.progress_interval=30 > "$OUT/crater_r8_theta$best.log" 2>&1
echo "exit $?"; tail -7 "$OUT/crater_r8_theta$best.log" | cut -c1-400
gzip -c /tmp/r8/timeseries.csv > "$OUT/crater_r8_theta${best}_timeseries.csv.gz"
date +%s
