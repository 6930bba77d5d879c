#!/usr/bin/env bash
# call 1 (2026-12-25): main at d29a63b (the half-cutoff cells on a GPU): CUDA suites, the study
# bench, the 9.15e6-particle tank timed, the study's 40 ms.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), r['cg_iterations_mean'], 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'], 'roof', r['roof_bandwidth'], {k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
echo "== bench study, $(left) s left"
timeout 90 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --label study > $W/bench_study.json 2> $W/bench_study.err; echo "exit $?"; show $W/bench_study.json
echo "== bench tank 1 mm, $(left) s left"
timeout 120 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.001 --steps 10 --warmup 3 --label tank1mm > $W/bench_tank1mm.json 2> $W/bench_tank1mm.err; echo "exit $?"; show $W/bench_tank1mm.json
pack
echo "== study 40 ms, $(left) s left"
( time timeout 120 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r/s40 --set simulation.end_time=0.04 --set output.interval=0.004 --set output.progress_interval=100 ) > $W/study40.log 2>&1; echo "exit $?" >> $W/study40.log
grep -E "^crater:|^mpsk: done|^real|^exit" $W/study40.log | cut -c1-300; cp /tmp/r/s40/timeseries.csv $W/study40_timeseries.csv 2>/dev/null; gzip -f $W/study40_timeseries.csv; rm -rf /tmp/r
pack
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 100 "$B/mpsk_unit_tests" > $W/suite_unit.log 2>&1; echo "exit $?"
tail -n 3 $W/suite_unit.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_unit.log | head -20
pack
for s in regression stability; do
  echo "== $s, $(left) s left"
  mkdir -p /tmp/w_$s
  MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/w_$s timeout $(( $(left) - 15 )) \
    "$B/mpsk_${s}_tests" > $W/suite_$s.log 2>&1; echo "exit $?"
  tail -n 3 $W/suite_$s.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_$s.log | head -20
  pack
done
echo "== done, $(left) s left"
