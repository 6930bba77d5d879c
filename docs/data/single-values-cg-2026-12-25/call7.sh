#!/usr/bin/env bash
# call 7 (2026-12-25, fourth session): main at 8c69e2b (98fad04's code) on one H100: the CUDA unit
# tests, the 2D hydrostatic regression tests (the higher-order Laplacian's among them), and the
# hydrostatic 3D tank at 1.2e5 (twice), 7.0e5, 4.8e6 and 1.0e7 particles plus the study scene's
# bench, so that issue 28's flatness reads on one H100 in one call. PART=a: suites and the three
# small benches; PART=b: 4.8e6, 1.0e7 and the study bench.
set -u
# Once the new build's bundle is here, part a is call 8 (its A/B matters more than this series).
[ "${PART:-a}" = a ] && [ -f .device/bundle_new.tar.xz ] && exec bash .device/call8.sh
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
rm -rf .device/new; mkdir -p .device/new; tar -C .device/new -mxJf .device/bundle.tar.xz
W=/tmp/w7; mkdir -p $W
run() { LD_LIBRARY_PATH=$PWD/.device/new/lib "$@"; }
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; run .device/new/bin/mpsk --version; } | tee $W/gpu_${PART:-a}.txt
pack() { tar -C /tmp -czf "$OUT/call_files.tgz" w7; }
show() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); s=r['phases']['solve']['seconds_per_step']; print(sys.argv[1].split('/')[-1], r['particles'], round(r['seconds_per_step'],6), round(r['seconds_per_particle_step']*1e9,2), 'ns', r['cg_iterations_mean'], 'solve', round(s,6), 'outside ns', round((r['seconds_per_step']-s)/r['particles']*1e9,2), 'mem', r['memory_measured_bytes'], r['memory_estimated_bytes'])" "$1"; }
bench() { # name, timeout, deck, args...
  local n=$1 t=$2; shift 2
  echo "== bench $n, $(left) s left"
  run timeout $t .device/new/bin/mpsk_bench "$@" --label $n > $W/bench_$n.json 2> $W/bench_$n.err; echo "exit $?"; show $W/bench_$n.json
  pack
}
if [ "${PART:-a}" = a ]; then
  echo "== unit, $(left) s left"
  MPSK_SOURCE_DIR=$PWD run timeout 150 .device/new/bin/mpsk_unit_tests > $W/suite_unit.log 2>&1; echo "exit $?"
  tail -n 2 $W/suite_unit.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_unit.log | head -20
  echo "== regression Hydrostatic.Column2D*, $(left) s left"
  MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg MPSK_BINARY=$PWD/.device/new/bin/mpsk run timeout 150 .device/new/bin/mpsk_regression_tests --gtest_filter='Hydrostatic.Column2D*' > $W/suite_hydrostatic2d.log 2>&1; echo "exit $?"
  grep -E "^hydro|bottom|RMS|PASSED|FAILED|OK \]" $W/suite_hydrostatic2d.log | head -20
  pack
  bench tank_0.005_a 60 inputs/hydrostatic_3d.toml --set simulation.l0=0.005 --steps 10 --warmup 3
  bench tank_0.005_b 60 inputs/hydrostatic_3d.toml --set simulation.l0=0.005 --steps 10 --warmup 3
  bench tank_0.0025 120 inputs/hydrostatic_3d.toml --set simulation.l0=0.0025 --steps 10 --warmup 3 --memory-report
else
  bench tank_0.00125 150 inputs/hydrostatic_3d.toml --set simulation.l0=0.00125 --steps 10 --warmup 3 --memory-report
  bench tank_0.0009615384615384616 240 inputs/hydrostatic_3d.toml --set simulation.l0=0.0009615384615384616 --steps 10 --warmup 3 --memory-report
  bench study 120 inputs/droplet_impact.toml --steps 20 --warmup 5
fi
echo "== done, $(left) s left"
