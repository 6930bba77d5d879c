#!/usr/bin/env bash
# call 4 (2026-12-25): wip at 7fab99d (the pair search's scratch in passes of 2^20 rows, the
# multigrid's single values made after its products): the 9.15e6 tank timed with its memory
# report, the study bench, the CUDA unit, regression and stability suites.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; rm -rf $d; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w4; rm -rf $W; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w4; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), r['cg_iterations_mean'], 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'], 'roof', r['roof_bandwidth'], {k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
echo "== bench tank 1 mm, $(left) s left"
timeout 120 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.001 --steps 10 --warmup 3 --memory-report --label tank1mm > $W/bench_tank1mm.json 2> $W/bench_tank1mm.err; echo "exit $?"; show $W/bench_tank1mm.json
pack
echo "== bench study, $(left) s left"
timeout 90 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --memory-report --label study > $W/bench_study.json 2> $W/bench_study.err; echo "exit $?"; show $W/bench_study.json
echo "== unit, $(left) s left"
MPSK_SOURCE_DIR=$PWD timeout 100 "$B/mpsk_unit_tests" > $W/suite_unit.log 2>&1; echo "exit $?"
tail -n 3 $W/suite_unit.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_unit.log | head -20; grep -E "OK \] (Memory|Neighbours|Multigrid)" $W/suite_unit.log | head -40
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
