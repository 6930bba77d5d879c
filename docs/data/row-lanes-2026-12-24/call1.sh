#!/usr/bin/env bash
# call 1 (2026-12-24 fifth session): fenced time per kernel on the study scene and at R/l0 = 8
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
[ -x .device/bin/mpsk ] || tar -C .device -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
which nsys ncu 2>&1 | head -2; ls -d /usr/local/cuda*/ 2>/dev/null
echo "== study scene, kernel report"
timeout 200 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --kernel-report --label study > "$OUT/kernels_study.json" 2> "$OUT/kernels_study.txt"
echo "exit $?"; head -c 600 "$OUT/kernels_study.json"; echo
echo "== study scene, plain"
timeout 200 "$B/mpsk_bench" inputs/droplet_impact.toml --steps 20 --warmup 5 --label study > "$OUT/plain_study.json" 2>&1
echo "exit $?"
echo "== R/l0 = 8, kernel report"
timeout 300 "$B/mpsk_bench" inputs/droplet_impact.toml --set simulation.l0=0.000125 --set simulation.dt=3.125e-5 --steps 10 --warmup 3 --kernel-report --label r8 > "$OUT/kernels_r8.json" 2> "$OUT/kernels_r8.txt"
echo "exit $?"
head -40 "$OUT/kernels_study.txt"
