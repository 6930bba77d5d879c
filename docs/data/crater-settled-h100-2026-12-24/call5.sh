#!/usr/bin/env bash
# call 5 (2026-12-24, seventh session): the hydrostatic 3D tank at l0 = 1 mm (9.15e6 particles),
# timed (mpsk_bench) and with the kernel report, for issue 28's 20 ns outside the solve at 1e7.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
"$B/mpsk" --version
keys() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print({k: r[k] for k in ['particles','seconds_per_step','seconds_per_particle_step','cg_iterations_mean','roof_bandwidth','spmv_bandwidth','memory_measured_bytes','memory_estimated_bytes']}); print({k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
echo "== bench tank l0 = 1 mm, $(left) s left"
timeout 200 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.001 --steps 10 --warmup 3 --label tank_l0=1mm > "$OUT/bench_tank1mm.json" 2> "$OUT/bench_tank1mm.err"
echo "exit $?"; keys "$OUT/bench_tank1mm.json"; tail -n 3 "$OUT/bench_tank1mm.err"
echo "== kernel report, tank l0 = 1 mm, $(left) s left"
timeout 200 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.001 --steps 5 --warmup 2 --kernel-report --label tank_l0=1mm_kernels > "$OUT/bench_tank1mm_kernels.json" 2> "$OUT/kernels_tank1mm.txt"
echo "exit $?"; head -n 30 "$OUT/kernels_tank1mm.txt"
echo "== kernel report, tank l0 = 1.25 mm, $(left) s left"
timeout 150 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.00125 --steps 5 --warmup 2 --kernel-report --label tank_l0=1.25mm_kernels > "$OUT/bench_tank125_kernels.json" 2> "$OUT/kernels_tank125.txt"
echo "exit $?"; head -n 22 "$OUT/kernels_tank125.txt"
echo "== done, $(left) s left"
