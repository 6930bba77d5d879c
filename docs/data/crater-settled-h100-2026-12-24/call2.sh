#!/usr/bin/env bash
# call 2 (2026-12-24, seventh session): the study scene at R/l0 = 4, 5, 6 with and without a
# settled pool (settle = { time = 0.02, damping_time = 0.002 }), the pool's kinetic energy before
# contact from the crater probe (the falling fluid told by its speed); every file in one archive.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
SETTLE='settle={time=0.02,damping_time=0.002}'
go() { # name timeout [--set ...]
  local n=$1 t=$2; shift 2
  [ "$(left)" -gt 40 ] || { echo "== $n skipped, $(left) s left"; return; }
  [ "$t" -lt "$(($(left) - 15))" ] || t=$(($(left) - 15))
  echo "== $n, $(left) s left, timeout $t"
  echo "+ mpsk run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 $*" > $W/$n.log
  ( time timeout "$t" "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 \
    --set output.progress_interval=100 "$@" ) >> $W/$n.log 2>&1
  echo "exit $?" >> $W/$n.log
  grep -E "^crater:|^mpsk: done|^mpsk: settled|^real|removed|^exit" $W/$n.log | cut -c1-330
  cp /tmp/r/$n/crater.csv $W/${n}_crater.csv 2>/dev/null
  gzip -c /tmp/r/$n/timeseries.csv > $W/${n}_timeseries.csv.gz 2>/dev/null
  cp /tmp/r/$n/probes.csv $W/${n}_probes.csv 2>/dev/null
  rm -rf /tmp/r/$n
  tar -C /tmp -czf "$OUT/call_files.tgz" w
}
A4="--set simulation.l0=0.00025 --set simulation.dt=6.25e-5 --set simulation.end_time=0.024"
A5="--set simulation.end_time=0.024"
A6="--set simulation.l0=1.6666666666666667e-4 --set simulation.dt=4.16667e-5 --set simulation.end_time=0.023"
A8="--set simulation.l0=0.000125 --set simulation.dt=3.125e-5 --set simulation.end_time=0.023"
case ${1:-low} in
low)
  go r4 60 $A4; go r4s 90 $A4 --set "$SETTLE"
  go r5 90 $A5; go r5s 120 $A5 --set "$SETTLE"
  go r6 150 $A6; go r6s 200 $A6 --set "$SETTLE" ;;
r8)
  go r8 230 $A8; go r8s 400 $A8 --set "$SETTLE" ;;
esac
echo "== done, $(left) s left"
