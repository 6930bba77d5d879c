#!/usr/bin/env bash
# One batch of GPU work on a bare machine that received the bundle of cmake/bundle_for_device.sh
# (call with carry [".device"]).
#   perf/gpu_session.sh tests   the CUDA unit and regression tests, a frame for the CUDA/OpenMP
#                               comparison, the run summary of hydrostatic_3d
#   perf/gpu_session.sh bench   perf/run_benchmarks.py --backend cuda (OPTIONS after the word)
#   perf/gpu_session.sh study   the drop-impact scene at full resolution (Table 1), to 40 ms
#   perf/gpu_session.sh craters study at full resolution, sigma x10 and l0 = 0.25 mm
#   perf/gpu_session.sh mpi     the CUDA + MPI build (cmake/bundle_mpi_for_device.sh, carried in
#                               .device too) on 1, 2 and 4 ranks sharing the GPU: frames compared
#                               with one rank's, the halo's share of the run (host-staged);
#                               MPI_EXTRAS=0 skips the ring, per-rank output and direct checks
#   perf/gpu_session.sh scaling the MPI bundle on 1, 2, 4, 8 ranks of a machine with several
#                               GPUs, one a rank: perf/scaling.py on the study scene
#   perf/gpu_session.sh multigrid the solver unit tests, then the coarse and the full drop and
#                               hydrostatic 3D from 1.2e5 to 9e6 particles (l0=0.001 matches
#                               1.25 mm too) with Jacobi and with
#                               the multigrid (pressure.preconditioner = "amg"), one record each
#   perf/gpu_session.sh all     study, tests and a short bench in one call (< 600 s)
# Results land in $OUT.
set -u
OUT=${OUT:-/tmp/mpsk-gpu}
mkdir -p "$OUT"
# unpacked once per machine (the modes below call this script again)
[ -f .device/bundle.tar.xz ] && [ ! .device/bin/mpsk -nt .device/bundle.tar.xz ] &&
  tar -C .device -mxJf .device/bundle.tar.xz # -m: the binary is newer than the bundle then
export LD_LIBRARY_PATH=$PWD/.device/lib:${LD_LIBRARY_PATH:-}
B=$PWD/.device/bin
what=${1:-tests}
shift || true
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
ldd "$B/mpsk" | grep -i "not found"
"$B/mpsk" --version
case $what in
tests)
  echo "== unit"
  MPSK_SOURCE_DIR=$PWD timeout "${UNIT_SECONDS:-150}" "$B/mpsk_unit_tests" > "$OUT/unit.log" 2>&1
  echo "unit exit $?"
  grep -E "^\[  FAILED|PASSED|tests ran" "$OUT/unit.log"
  echo "== regression"
  MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/reg \
    timeout "${REGRESSION_SECONDS:-200}" "$B/mpsk_regression_tests" > "$OUT/regression.log" 2>&1
  echo "regression exit $?"
  grep -E "^\[  FAILED|PASSED|tests ran|hydrostatic|dam break|drop impact|noise" "$OUT/regression.log"
  echo "== stability"
  MPSK_BINARY=$B/mpsk MPSK_SOURCE_DIR=$PWD MPSK_WORK_DIR=/tmp/stab \
    timeout "${STABILITY_SECONDS:-200}" "$B/mpsk_stability_tests" > "$OUT/stability.log" 2>&1
  echo "stability exit $?"
  grep -E "^\[  FAILED|PASSED|tests ran|peak|crater|energy" "$OUT/stability.log"
  echo "== hydrostatic_2d frame (compare with OpenMP)"
  "$B/mpsk" run inputs/hydrostatic_2d.toml -o "$OUT/h2d" --set output.interval=1.0 \
    --set output.progress_interval=0 | tail -2
  rm -f "$OUT/h2d/frame_000000.h5" "$OUT"/h2d/*.csv "$OUT"/h2d/*.xdmf
  ;;
multigrid)
  echo "== solver unit tests"
  MPSK_SOURCE_DIR=$PWD timeout 120 "$B/mpsk_unit_tests" \
    --gtest_filter='Multigrid.*:PressureSolver.*:Memory.*:CostModel.*' > "$OUT/unit_solvers.log" 2>&1
  echo "unit exit $?"
  grep -E "^\[  FAILED|PASSED|tests ran|CG iterations" "$OUT/unit_solvers.log"
  for only in droplet ${MG_TANKS:-l0=0.005 l0=0.0025 l0=0.001}; do
    timeout "${MG_SECONDS:-150}" python3 perf/run_benchmarks.py --backend cuda --bench "$B/mpsk_bench" \
      --out "$OUT/mg_${only//=/_}" --preconditioners jacobi amg --tank-preconditioners amg \
      --only "$only" --steps "${MG_STEPS:-10}"
  done
  ;;
bench)
  python3 perf/run_benchmarks.py --backend cuda --bench "$B/mpsk_bench" --out "$OUT" "$@"
  ;;
study)
  # 1 ms frames (the crater's maximum lasts a few ms); a frame is ~60 MB, over the 16 MiB that
  # comes back, so the slice pictures and a slab of the deepest frame are made here.
  # STUDY_TAG names the files in $OUT (several studies in one call).
  every=${STUDY_INTERVAL:-0.001}
  tag=${STUDY_TAG:-full}
  dir=/tmp/df_$tag
  timeout "${STUDY_SECONDS:-560}" "$B/mpsk" run inputs/droplet_impact.toml -o $dir \
    --set simulation.end_time=${STUDY_END:-0.04} --set output.interval=$every \
    --set output.progress_interval=30 "$@" 2>&1 | tee "$OUT/${tag}_run.log"
  echo "exit ${PIPESTATUS[0]}"
  tail -4 $dir/timeseries.csv
  for f in crater.csv timeseries.csv; do cp $dir/$f "$OUT/${tag}_$f"; done
  deepest=$(python3 -c "import csv; r=max(csv.DictReader(open('$dir/crater.csv')), key=lambda r: float(r['crater_depth']) if r['crater_depth'] != 'nan' else -1); print(round(float(r['time']) / $every))")
  frame=$dir/frame_$(printf %06d "$deepest").h5
  echo "deepest frame $deepest"
  python3 docs/plot_slice.py "$frame" "$OUT/${tag}_slice_speed.png" --field speed --slab "$OUT/${tag}_slab.h5"
  python3 docs/plot_slice.py "$OUT/${tag}_slab.h5" "$OUT/${tag}_slice_pressure.png" --field pressure
  rm -rf $dir
  ;;
craters)
  # The crater at full resolution (40 ms), the tenfold sigma (25 ms) and l0 = 0.25 mm (20 ms).
  STUDY_SECONDS=240 bash "$0" study
  STUDY_TAG=sigma10 STUDY_END=0.025 STUDY_SECONDS=120 bash "$0" study \
    --set effects.surface_tension.sigma=0.02361
  STUDY_TAG=l0_0.25mm STUDY_END=0.02 STUDY_SECONDS=90 bash "$0" study --set simulation.l0=0.00025
  ;;
mpi | scaling)
  M=$PWD/.device/mpi
  [ -x "$M/bin/mpsk" ] || { mkdir -p "$M" && tar -C "$M" -xJf .device/bundle-mpi.tar.xz; }
  # Debian's OpenMPI and PMIx relocated to the bundle; shared memory and TCP only.
  export OPAL_PREFIX=$M/prefix PMIX_PREFIX=$M/pmix2 PMIX_MCA_mca_base_component_path=$M/pmix2/lib/pmix
  export LD_LIBRARY_PATH=$M/lib:$LD_LIBRARY_PATH PATH=$M/bin:$PATH
  export OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader,tcp OMPI_MCA_osc=sm,rdma OMPI_MCA_mtl=^ofi
  export OMPI_MCA_btl_base_warn_component_unused=0 OMPI_MCA_plm_rsh_agent=false
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
  # One process, under mpirun: a bare machine's OpenMPI cannot start a singleton (it looks for
  # orted outside the bundle, and MPI_Init fails).
  one() { mpirun -np 1 --oversubscribe --bind-to none "$M/bin/mpsk" "$@"; }
  ldd "$M/bin/mpsk" | grep -i "not found"
  one --version
  if [ "$what" = scaling ]; then
    # Several GPUs: one a rank (Kokkos takes the node-local rank modulo the GPUs; the run
    # prints where each rank ran). The study scene against mpsk's CG on one GPU.
    nvidia-smi -L
    python3 perf/scaling.py --mpsk "$M/bin/mpsk" --ranks "${SCALING_RANKS:-1,2,4,8}" \
      --deck "${SCALING_DECK:-inputs/droplet_impact.toml}" --end-time "${SCALING_END:-0.0005}" \
      --cg jacobi,polynomial --cg-threads 1 --solvers "${SCALING_SOLVERS:-hypre-amg,jacobi}" \
      --out "$OUT/scaling_gpu.csv" "$@"
    exit
  fi
  deck=${MPI_DECK:-inputs/droplet_impact_coarse.toml}
  end=${MPI_END:-0.002}
  # HYPRE (on the host) and mpsk's CG (on the device, over the ranks), each against its one rank.
  for solver in ${MPI_SOLVERS:-hypre-amg cg}; do
    for n in ${MPI_RANKS:-1 2 4}; do
      echo "== $solver, $n ranks: $deck to $end s"
      log="$OUT/mpi_${solver}_${n}ranks.log"
      timeout "${MPI_SECONDS:-150}" mpirun -np $n --oversubscribe --bind-to none "$M/bin/mpsk" \
        run $deck -o /tmp/mpi_${solver}_$n --set pressure.solver="\"$solver\"" \
        --set simulation.reorder_interval=0 --set simulation.end_time=$end \
        --set output.interval=$end --set output.progress_interval=0 "$@" > "$log" 2>&1
      echo "exit $?"
      grep -E "MPI ranks|done:|phase|halo|crater:|balance:" "$log"
      last=$(ls /tmp/mpi_${solver}_$n/frame_*.h5 | tail -1)
      [ $n != 1 ] && one compare "$(ls /tmp/mpi_${solver}_1/frame_*.h5 | tail -1)" "$last"
    done
  done
  [ "${MPI_EXTRAS:-1}" = 0 ] && exit # the solver comparison only (a short call)
  echo "== a ring of slabs: the dam break on a floor periodic along x, cut along x, 1 and 3 ranks"
  ring="--set simulation.periodic=[true,false] --set simulation.domain_min=[0.0,-0.05]
    --set simulation.domain_max=[0.4,0.4] --set simulation.end_time=0.1
    --set simulation.reorder_interval=0 --set output.progress_interval=0 --slab-axis x"
  for n in 1 3; do
    timeout 60 mpirun -np $n --oversubscribe --bind-to none "$M/bin/mpsk" run \
      inputs/dam_break_2d.toml -o /tmp/mpi_ring_$n $ring > "$OUT/mpi_ring_${n}ranks.log" 2>&1
    echo "exit $?"
    grep -E "slabs|done:" "$OUT/mpi_ring_${n}ranks.log"
  done
  one compare "$(ls /tmp/mpi_ring_1/frame_*.h5 | tail -1)" \
    "$(ls /tmp/mpi_ring_3/frame_*.h5 | tail -1)"
  echo "== frames and checkpoints a piece a rank: the dam break on 2 ranks to 0.05 s, on 1 to 0.1 s"
  pieces="--set simulation.reorder_interval=0 --set output.progress_interval=0"
  timeout 60 mpirun -np 2 --oversubscribe --bind-to none "$M/bin/mpsk" run inputs/dam_break_2d.toml \
    -o /tmp/mpi_pieces $pieces --set output.frames='"per_rank"' --set simulation.end_time=0.05 \
    > "$OUT/mpi_pieces.log" 2>&1
  echo "exit $?"
  ls /tmp/mpi_pieces | grep -c rank
  timeout 60 mpirun -np 1 --oversubscribe --bind-to none "$M/bin/mpsk" run --restart /tmp/mpi_pieces/checkpoint.h5 \
    --set simulation.end_time=0.1 >> "$OUT/mpi_pieces.log" 2>&1
  echo "exit $?"
  timeout 60 mpirun -np 1 --oversubscribe --bind-to none "$M/bin/mpsk" run inputs/dam_break_2d.toml -o /tmp/mpi_whole $pieces \
    --set simulation.end_time=0.1 > /dev/null 2>&1
  grep -E "done:" "$OUT/mpi_pieces.log"
  one compare "$(ls /tmp/mpi_whole/frame_*.h5 | tail -1)" \
    "$(ls /tmp/mpi_pieces/frame_0*.h5 | grep -v rank | tail -1)"
  echo "== --halo-transfer direct (refused unless this OpenMPI reads CUDA memory)"
  timeout 60 mpirun -np 2 --oversubscribe --bind-to none "$M/bin/mpsk" run $deck -o /tmp/mpi_d \
    --set pressure.solver='"hypre-amg"' --set simulation.end_time=$end --halo-transfer direct 2>&1 |
    tail -3
  ;;
all)
  start=$SECONDS
  # The study first (the crater and the step time at full resolution are what is owed most).
  STUDY_SECONDS=${STUDY_SECONDS:-200} bash "$0" study
  UNIT_SECONDS=${UNIT_SECONDS:-60} REGRESSION_SECONDS=${REGRESSION_SECONDS:-120} bash "$0" tests
  left=$((${ALL_SECONDS:-540} - (SECONDS - start)))
  echo "== bench ($left s left)"
  timeout $left python3 perf/run_benchmarks.py --backend cuda --bench "$B/mpsk_bench" \
    --out "$OUT" --steps 5 "$@"
  rm -f "$OUT/results.csv"
  ;;
esac
