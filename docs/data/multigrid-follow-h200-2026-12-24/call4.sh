#!/usr/bin/env bash
# call 4: R/l0 = 8 with the hierarchy followed (what lands) and rebuilt at sorts and removals (main)
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((590 - (SECONDS - T0))); }
[ -x .device/bin/mpsk ] || tar -C .device -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
for v in followed:X=1 rebuilt:MPSK_AMG_NO_FOLLOW=1; do
  tag=${v%%:*}
  echo "== crater R/l0 = 8, $tag, $(left) s left"; date +%s
  env ${v#*:} timeout $(($(left) - 5)) "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r8_$tag --set simulation.l0=0.000125 \
    --set simulation.dt=3.125e-5 --set simulation.end_time=0.023 --set output.interval=0.001 \
    --set output.progress_interval=30 > "$OUT/crater_r8_$tag.log" 2>&1
  echo "exit $?"; tail -7 "$OUT/crater_r8_$tag.log" | cut -c1-400
  gzip -c /tmp/r8_$tag/timeseries.csv > "$OUT/crater_r8_${tag}_timeseries.csv.gz"; cp /tmp/r8_$tag/crater.csv "$OUT/crater_r8_${tag}_crater.csv"; rm -rf /tmp/r8_$tag
done
date +%s
