#!/usr/bin/env bash
# call 5 (2026-12-25): wip at 7fab99d on one H100: the study scene's 40 ms and R/l0 = 8 from the lattice.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; rm -rf $d; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w5; rm -rf $W; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w5; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), r['cg_iterations_mean'], 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'], 'roof', r['roof_bandwidth'], {k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
A8="--set simulation.l0=0.000125 --set simulation.dt=3.125e-5 --set simulation.end_time=0.023"
go() { # name timeout args
  local n=$1 t=$2; shift 2
  [ "$(left)" -gt 40 ] || { echo "== $n skipped, $(left) s left"; return; }
  [ "$t" -lt "$(($(left) - 15))" ] || t=$(($(left) - 15))
  echo "== $n, $(left) s left, timeout $t"
  echo "+ mpsk run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 --set output.progress_interval=100 $*" > $W/$n.log
  ( time timeout "$t" "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 --set output.progress_interval=100 "$@" ) >> $W/$n.log 2>&1
  echo "exit $?" >> $W/$n.log
  grep -E "crater:|^mpsk: done|multigrid|phase|^real|^exit" $W/$n.log | cut -c1-250
  cp /tmp/r/$n/crater.csv $W/${n}_crater.csv 2>/dev/null; gzip -c /tmp/r/$n/timeseries.csv > $W/${n}_timeseries.csv.gz 2>/dev/null
  rm -rf /tmp/r/$n; pack
}
go study40 120 --set simulation.end_time=0.04
go r8 300 $A8
echo "== done, $(left) s left"
