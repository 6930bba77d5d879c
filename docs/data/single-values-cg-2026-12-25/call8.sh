#!/usr/bin/env bash
# call 8 (2026-12-25, fourth session): CG's products from the multigrid's single values ("new",
# .device/bundle_new.tar.xz) against the bundle of 8c69e2b ("old", .device/bundle.tar.xz), one card,
# one process order: the new build's CUDA unit tests and 2D hydrostatic regression tests, the
# study scene's bench and the 4.8e6 tank's bench alternated old/new twice, then the study's 40 ms
# with each build.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
for v in new old; do
  rm -rf .device/$v; mkdir -p .device/$v
  f=.device/bundle.tar.xz; [ $v = new ] && f=.device/bundle_new.tar.xz
  tar -C .device/$v -mxJf $f
done
W=/tmp/w8; mkdir -p $W
run() { local v=$1; shift; LD_LIBRARY_PATH=$PWD/.device/$v/lib "$@"; }
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; run new .device/new/bin/mpsk --version; run old .device/old/bin/mpsk --version; } | tee $W/gpu.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w8; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), round(r['seconds_per_particle_step']*1e9,2), 'ns', r['cg_iterations_mean'], 'solve', round(s,6), 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'])" "$1"; }
echo "== unit (new), $(left) s left"
MPSK_SOURCE_DIR=$PWD run new timeout 150 .device/new/bin/mpsk_unit_tests > $W/suite_unit.log 2>&1; echo "exit $?"
tail -n 2 $W/suite_unit.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_unit.log | head -20
grep -E "CG iterations, finest level single" $W/suite_unit.log
echo "== regression Hydrostatic.Column2D* (new), $(left) s left"
MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg MPSK_BINARY=$PWD/.device/new/bin/mpsk run new timeout 120 .device/new/bin/mpsk_regression_tests --gtest_filter='Hydrostatic.Column2D*' > $W/suite_hydrostatic2d.log 2>&1; echo "exit $?"
grep -E "PASSED|FAILED|OK \]" $W/suite_hydrostatic2d.log | head
pack
for pass in 1 2; do
  for v in old new; do
    n=study_${v}_$pass; echo "== bench $n, $(left) s left"
    run $v timeout 90 .device/$v/bin/mpsk_bench inputs/droplet_impact.toml --steps 20 --warmup 5 --label $n > $W/bench_$n.json 2> $W/bench_$n.err; echo "exit $?"; show $W/bench_$n.json
  done
  pack
done
for v in old new; do
  n=tank125_$v; echo "== bench $n, $(left) s left"
  run $v timeout 120 .device/$v/bin/mpsk_bench inputs/hydrostatic_3d.toml --set simulation.l0=0.00125 --steps 10 --warmup 3 --memory-report --label $n > $W/bench_$n.json 2> $W/bench_$n.err; echo "exit $?"; show $W/bench_$n.json
  pack
done
go() { local v=$1 n=$2 need=$3; shift 3
  if [ $(left) -gt $need ]; then
    echo "== $n, $(left) s left"
    echo "+ mpsk run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 --set output.progress_interval=100 $*" > $W/$n.log
    ( time run $v timeout $(( $(left) - 10 )) .device/$v/bin/mpsk run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 --set output.progress_interval=100 "$@" ) >> $W/$n.log 2>&1
    echo "exit $?" >> $W/$n.log
    grep -E "^crater:|^mpsk: done|^real|removed|^exit" $W/$n.log | cut -c1-330
    cp /tmp/r/$n/crater.csv $W/${n}_crater.csv 2>/dev/null; gzip -c /tmp/r/$n/timeseries.csv > $W/${n}_timeseries.csv.gz 2>/dev/null
    pack
  else echo "== $n skipped, $(left) s left"; fi
}
go new study40_new 60 --set simulation.end_time=0.04
go old study40_old 60 --set simulation.end_time=0.04
echo "== done, $(left) s left"
