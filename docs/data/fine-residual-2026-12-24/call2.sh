#!/usr/bin/env bash
# call 2 (2026-12-24, sixth session, the same H200 as call 1, still warm): the CUDA regression and
# stability suites with call 1's new build, then the study scene's 40 ms again with the new build
# (double, then single) and with what landed, to see the run-to-run spread.
set -u
for b in new landed; do mkdir -p .device/$b; tar -C .device/$b -mxJf .device/bundle_$b.tar.xz; done
export LD_LIBRARY_PATH=$PWD/.device/new/lib; N=$PWD/.device/new/bin; L=$PWD/.device/landed/bin
nvidia-smi --query-gpu=name --format=csv,noheader
echo "== regression"
MPSK_BINARY="$N/mpsk" MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg timeout 220 "$N/mpsk_regression_tests" > $OUT/suite_regression.log 2>&1
echo "exit $?"; tail -n 3 $OUT/suite_regression.log; grep -E "FAILED|Failure" -A3 $OUT/suite_regression.log | head
echo "== stability"
MPSK_BINARY="$N/mpsk" MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/stab timeout 120 "$N/mpsk_stability_tests" > $OUT/suite_stability.log 2>&1
echo "exit $?"; tail -n 3 $OUT/suite_stability.log
for v in double single landed; do
  B=$N; S=(); [ $v = double ] && S=(--set 'pressure.multigrid_values="double"'); [ $v = landed ] && B=$L
  echo "== study $v"
  timeout 100 $B/mpsk run inputs/droplet_impact.toml -o /tmp/t_$v --set simulation.end_time=0.04 \
    --set output.interval=0.01 --set output.progress_interval=100 "${S[@]}" > $OUT/study2_$v.log 2>&1
  echo "exit $?"; grep -E "done:|crater:" $OUT/study2_$v.log | cut -c1-200
done
