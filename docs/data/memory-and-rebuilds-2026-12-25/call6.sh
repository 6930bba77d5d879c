#!/usr/bin/env bash
# call 6 (2026-12-25): wip at the Galerkin product in row blocks: the 9.15e6 tank timed with its
# memory report, the CUDA unit tests, R/l0 = 8 (3.1e6 particles: three blocks).
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-330} - (SECONDS - T0))); }
d=.device/new; rm -rf $d; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w6; rm -rf $W; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w6; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), r['cg_iterations_mean'], 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'], {k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
echo "== bench tank 1 mm, $(left) s left"
timeout 120 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.001 --steps 10 --warmup 3 --memory-report --label tank1mm > $W/bench_tank1mm.json 2> $W/bench_tank1mm.err; echo "exit $?"; show $W/bench_tank1mm.json
pack
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 60 "$B/mpsk_unit_tests" > $W/suite_unit.log 2>&1; echo "exit $?"
tail -n 2 $W/suite_unit.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_unit.log | head -20; grep -E "OK \] Multigrid.Galerkin" $W/suite_unit.log
pack
n=r8; t=$(( $(left) - 10 ))
if [ $t -gt 150 ]; then
  echo "== $n, $(left) s left, timeout $t"
  ( time timeout "$t" "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 --set output.progress_interval=100 --set simulation.l0=0.000125 --set simulation.dt=3.125e-5 --set simulation.end_time=0.023 ) > $W/$n.log 2>&1
  echo "exit $?" >> $W/$n.log
  grep -E "crater:|^mpsk: done|multigrid|phase|^real|^exit" $W/$n.log | cut -c1-250
  cp /tmp/r/$n/crater.csv $W/${n}_crater.csv 2>/dev/null; gzip -c /tmp/r/$n/timeseries.csv > $W/${n}_timeseries.csv.gz 2>/dev/null
  pack
else echo "== r8 skipped, $(left) s left"; fi
echo "== done, $(left) s left"
