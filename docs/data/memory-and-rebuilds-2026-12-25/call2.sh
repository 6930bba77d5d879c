#!/usr/bin/env bash
# call 2 (2026-12-25): main at d29a63b: the study scene at R/l0 = 8 from the lattice, 23 ms.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
d=.device/new; mkdir -p $d; [ -x $d/bin/mpsk ] || tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w2; rm -rf $W; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
A8="--set simulation.l0=0.000125 --set simulation.dt=3.125e-5 --set simulation.end_time=0.023"
echo "+ mpsk run inputs/droplet_impact.toml -o /tmp/r/r8 --set output.interval=0.004 --set output.progress_interval=100 $A8" > $W/r8.log
( time timeout 400 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r/r8 --set output.interval=0.004 --set output.progress_interval=100 $A8 ) >> $W/r8.log 2>&1
echo "exit $?" >> $W/r8.log
grep -E "^crater:|^mpsk: done|^real|removed|^exit" $W/r8.log | cut -c1-330
cp /tmp/r/r8/crater.csv $W/r8_crater.csv; gzip -c /tmp/r/r8/timeseries.csv > $W/r8_timeseries.csv.gz
tar -C /tmp -czf "$OUT/call_files.tgz" w2
