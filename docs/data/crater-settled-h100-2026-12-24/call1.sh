#!/usr/bin/env bash
# call 1 (2026-12-24, seventh session): the benchmark's bandwidth yardsticks (its copy kernel,
# Kokkos::deep_copy, a read-only sum, PyTorch's copy), the study scene and the 4.8e6-particle tank
# timed for the cost model, then the study scene at R/l0 = 4, 5, 6 with and without a settled pool
# (settle = { time = 0.02, damping_time = 0.002 }), the pool's kinetic energy before contact from
# the crater probe.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
T0=$SECONDS
left() { echo $((${CALL_SECONDS:-585} - (SECONDS - T0))); }
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.memory,clocks.max.sm --format=csv,noheader
"$B/mpsk" --version
echo "== torch copy, $(left) s left"
timeout 60 python3 - <<'PY' 2>&1 | tail -n 3
import torch
n = 256 * 1024 * 1024 // 8
a = torch.empty(n, dtype=torch.float64, device="cuda"); b = torch.ones(n, dtype=torch.float64, device="cuda")
best = 1e9
for r in range(12):
    s, e = torch.cuda.Event(enable_timing=True), torch.cuda.Event(enable_timing=True)
    s.record(); a.copy_(b); e.record(); torch.cuda.synchronize(); best = min(best, s.elapsed_time(e) / 1e3)
print(f"torch copy 2 x 256 MiB: {2 * 8 * n / best / 1e9:.1f} GB/s")
best = 1e9
for r in range(12):
    s, e = torch.cuda.Event(enable_timing=True), torch.cuda.Event(enable_timing=True)
    s.record(); x = b.sum(); e.record(); torch.cuda.synchronize(); best = min(best, s.elapsed_time(e) / 1e3)
print(f"torch sum 256 MiB: {8 * n / best / 1e9:.1f} GB/s")
PY
keys() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print({k: r[k] for k in ['particles','seconds_per_step','seconds_per_particle_step','cg_iterations_mean','copy_bandwidth','deep_copy_bandwidth','read_bandwidth','spmv_bandwidth','memory_measured_bytes']}); print({k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" "$1"; }
echo "== bench study, $(left) s left"
timeout 90 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --label study > "$OUT/bench_study.json" 2> "$OUT/bench_study.err"
echo "exit $?"; keys "$OUT/bench_study.json"
echo "== bench tank l0 = 1.25 mm, $(left) s left"
timeout 120 "$B/mpsk_bench" inputs/hydrostatic_3d.toml --set simulation.l0=0.00125 --steps 10 --warmup 3 --label tank_l0=1.25mm > "$OUT/bench_tank.json" 2> "$OUT/bench_tank.err"
echo "exit $?"; keys "$OUT/bench_tank.json"
SETTLE='settle={time=0.02,damping_time=0.002}'
go() { # name timeout [--set ...]
  local n=$1 t=$2; shift 2
  [ "$(left)" -gt "$t" ] || { echo "== $n skipped, $(left) s left"; return; }
  echo "== $n, $(left) s left"
  ( time timeout "$t" "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/r/$n --set output.interval=0.004 \
    --set output.progress_interval=50 "$@" ) > "$OUT/${n}.log" 2>&1
  echo "exit $?"; grep -E "^crater|steps|CG|settl|^real|removed" "$OUT/${n}.log" | tail -n 9 | cut -c1-300
  cp /tmp/r/$n/crater.csv "$OUT/${n}_crater.csv" 2>/dev/null
  gzip -c /tmp/r/$n/timeseries.csv > "$OUT/${n}_timeseries.csv.gz" 2>/dev/null
  rm -rf /tmp/r/$n/frame_*.h5
}
A4="--set simulation.l0=0.00025 --set simulation.dt=6.25e-5 --set simulation.end_time=0.024"
A5="--set simulation.end_time=0.024"
A6="--set simulation.l0=1.6666666666666667e-4 --set simulation.dt=4.16667e-5 --set simulation.end_time=0.023"
go r4 60 $A4
go r4s 90 $A4 --set "$SETTLE"
go r5 120 --set simulation.end_time=0.04
go r5s 120 $A5 --set "$SETTLE"
go r6 150 $A6
go r6s 200 $A6 --set "$SETTLE"
echo "== done, $(left) s left"
