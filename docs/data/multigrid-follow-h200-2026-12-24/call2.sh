#!/usr/bin/env bash
# call 2 of 2026-12-24 (fourth session): the hierarchy followed through sorts and removals, and
# when to rebuild it, on the study scene's 40 ms; then the converged crater (R/l0 = 8)
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-590} - (SECONDS - T0))); }
[ -x .device/bin/mpsk ] || tar -C .device -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$B/mpsk" --version
study() { # tag, then env assignments
  tag=$1; shift
  echo "== study 40 ms: $tag ($*), $(left) s left"; date +%s
  env "$@" timeout 100 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/s_$tag --set simulation.end_time=0.04 \
    --set output.interval=0.01 --set output.progress_interval=10 > "$OUT/study_$tag.log" 2>&1
  echo "exit $?"; tail -6 "$OUT/study_$tag.log" | cut -c1-400
  cp /tmp/s_$tag/crater.csv "$OUT/study_${tag}_crater.csv"; gzip -c /tmp/s_$tag/timeseries.csv > "$OUT/study_${tag}_timeseries.csv.gz"; rm -rf /tmp/s_$tag
}
for v in ${VARIANTS:-rebuilt:MPSK_AMG_NO_FOLLOW=1 followed:X=1 amortized50:MPSK_AMG_AMORTIZE=50}; do
  study ${v%%:*} ${v#*:}
done
if [ "$(left)" -gt 200 ]; then
  echo "== crater R/l0 = 8 (${R8_ENV:-default}), $(left) s left"; date +%s
  env ${R8_ENV:-X=1} timeout $(($(left) - 10)) "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r8 --set simulation.l0=0.000125 \
    --set simulation.dt=3.125e-5 --set simulation.end_time=0.023 --set output.interval=0.001 \
    --set output.progress_interval=30 > "$OUT/crater_r8.log" 2>&1
  echo "exit $?"; tail -7 "$OUT/crater_r8.log" | cut -c1-400
  cp /tmp/r8/crater.csv "$OUT/crater_r8_crater.csv"; gzip -c /tmp/r8/timeseries.csv > "$OUT/crater_r8_timeseries.csv.gz"
fi
date +%s
