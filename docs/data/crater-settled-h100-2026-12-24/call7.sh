#!/usr/bin/env bash
# call 7 (2026-12-24, seventh session): the pair search on cells of half the
# cutoff with a 5-cell stencil (branch wip/subcells) against main's, same card, same process order.
set -u
OUT=${OUT:-/tmp/o}; mkdir -p "$OUT"
d=.device/new; mkdir -p $d; tar -C $d -mxJf .device/bundle.tar.xz
xz -dc .device/subcells.xz > $d/bin/mpsk_bench_subcells; chmod +x $d/bin/mpsk_bench_subcells
export LD_LIBRARY_PATH=$PWD/$d/lib:${LD_LIBRARY_PATH:-}
B=$PWD/$d/bin
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
K="mpsk::Neighbours::gatherPairs|mpsk::Neighbours::compactPairs|sortCells|cellOffsets|countPerCell|fillCells"
for v in main subcells; do
  b=$B/mpsk_bench; [ $v = subcells ] && b=$B/mpsk_bench_subcells
  echo "== $v study kernels"
  timeout 60 $b inputs/droplet_impact.toml --steps 5 --warmup 2 --kernel-report > /dev/null 2> $OUT/k_study_$v.txt; echo "exit $?"
  grep -E "$K" $OUT/k_study_$v.txt
  echo "== $v tank 1.25 mm timed"
  timeout 90 $b inputs/hydrostatic_3d.toml --set simulation.l0=0.00125 --steps 10 --warmup 3 > $OUT/b_tank_$v.json 2>/dev/null; echo "exit $?"
  python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(r['seconds_per_step'], r['cg_iterations_mean'], r['neighbour_pairs'], {k: round(v['seconds_per_step'],6) for k,v in r['phases'].items()})" $OUT/b_tank_$v.json
done
