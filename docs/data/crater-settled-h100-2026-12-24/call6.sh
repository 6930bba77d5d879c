#!/usr/bin/env bash
# call 6 (2026-12-24, seventh session): the final code's CUDA regression and stability suites.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-540} - (SECONDS - T0))); }
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$B/mpsk" --version
for s in regression stability; do
  echo "== $s, $(left) s left"
  mkdir -p /tmp/w_$s
  MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/w_$s timeout $( [ $s = regression ] && echo $(( $(left) / 2 )) || echo $(( $(left) - 10 )) ) \
    "$B/mpsk_${s}_tests" > "$OUT/suite_$s.log" 2>&1; echo "exit $?"
  tail -n 3 "$OUT/suite_$s.log"; grep -E "^\[  FAILED|Failure" -A3 "$OUT/suite_$s.log" | head -20
done
echo "== done, $(left) s left"
