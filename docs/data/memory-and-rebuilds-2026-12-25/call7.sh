#!/usr/bin/env bash
# call 7 (2026-12-25): wip with the row blocks' column count fixed: the CUDA unit tests.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
d=.device/new; rm -rf $d; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin W=/tmp/w7; rm -rf $W; mkdir -p $W
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader; "$B/mpsk" --version; } | tee $W/gpu.txt
MPSK_SOURCE_DIR=$PWD timeout 60 "$B/mpsk_unit_tests" > $W/suite_unit.log 2>&1; echo "exit $?"
tail -n 2 $W/suite_unit.log; grep -E "^\[  FAILED|Failure" -A3 $W/suite_unit.log | head -20; grep -E "OK \] Multigrid.Galerkin" $W/suite_unit.log
tar -C /tmp -czf "$OUT/call_files.tgz" w7
