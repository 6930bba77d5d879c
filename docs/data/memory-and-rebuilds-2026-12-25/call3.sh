#!/usr/bin/env bash
# call 3 (2026-12-25): wip at 794f007 (the pair search's scratch in passes of 2^20 rows, the
# multigrid rebuilt once its extra iterations reach a build's cost): the 9.15e6 tank timed with
# its memory report, the study bench, the study's 40 ms, R/l0 = 8.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; rm -rf $d; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w3; rm -rf $W; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w3; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), r['cg_iterations_mean'], 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'], 'roof', r['roof_bandwidth'], {k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
echo "== bench tank 1 mm, $(left) s left"
timeout 120 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.001 --steps 10 --warmup 3 --memory-report --label tank1mm > $W/bench_tank1mm.json 2> $W/bench_tank1mm.err; echo "exit $?"; show $W/bench_tank1mm.json
grep "memory at peak" $W/bench_tank1mm.err | sort -k6 -g -r -t' ' | head -3
pack
echo "== bench study, $(left) s left"
timeout 90 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --label study > $W/bench_study.json 2> $W/bench_study.err; echo "exit $?"; show $W/bench_study.json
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
