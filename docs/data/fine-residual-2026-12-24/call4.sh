#!/usr/bin/env bash
# call 4 (2026-12-24, sixth session, the same H200 as calls 1-3): the CUDA + MPI build
# (cmake/bundle_mpi_for_device.sh of build/cuda-hopper-mpi at de8dc0a) on 1, 2 and 4 ranks
# sharing the card, with perf/gpu_session.sh as fixed after call 3 (a bare machine's OpenMPI
# cannot start a singleton: `mpsk compare` and the one-rank restart now run under mpirun -np 1).
mkdir -p .device/new && tar -C .device/new -mxJf .device/bundle_new.tar.xz
MPI_SECONDS=100 bash perf/gpu_session.sh mpi
