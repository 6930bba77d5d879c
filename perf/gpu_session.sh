#!/usr/bin/env bash
# One batch of GPU work on a bare machine that received the bundle of cmake/bundle_for_device.sh:
# the CUDA unit and regression tests, a frame for the CUDA/OpenMP comparison, timings of
# hydrostatic_3d and of the drop-impact scene at both resolutions. Results land in $OUT.
set -u
OUT=${OUT:-/tmp/mpsk-gpu}
mkdir -p "$OUT"
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
nvidia-smi -L
ldd "$B/mpsk" | grep -i "not found"
"$B/mpsk" --version
echo "== unit"; "$B/mpsk_unit_tests" 2>&1 | tail -4
echo "== regression"
MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg "$B/mpsk_regression_tests" 2>&1 |
  grep -E "hydrostatic|dam break|drop impact|noise|OK|FAILED|PASSED"
echo "== hydrostatic_2d frame (compare with OpenMP)"
"$B/mpsk" run inputs/hydrostatic_2d.toml -o "$OUT/h2d" --set output.interval=1.0 --set output.progress_interval=0
rm -f "$OUT/h2d/frame_000000.h5"
echo "== hydrostatic_3d"; "$B/mpsk" run inputs/hydrostatic_3d.toml -o /tmp/h3d --set output.progress_interval=0
echo "== droplet coarse"
"$B/mpsk" run inputs/droplet_impact_coarse.toml -o /tmp/dc --set output.progress_interval=30
cp /tmp/dc/crater.csv "$OUT/crater_coarse_gpu.csv"
echo "== droplet full"
timeout 330 "$B/mpsk" run inputs/droplet_impact.toml -o /tmp/df --set output.interval=0.005 --set output.progress_interval=20
echo "exit $?"
cp /tmp/df/crater.csv "$OUT/crater_full_gpu.csv"; cp /tmp/df/timeseries.csv "$OUT/timeseries_full_gpu.csv"
