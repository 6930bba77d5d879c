#!/usr/bin/env bash
# One entry point for a fresh machine: installs dependencies (cached), builds the OpenMP release
# preset, then runs a deck or the test suite.
#
#   cmake/quickstart.sh run DECK [mpsk run options]   e.g. run inputs/dam_break_2d.toml
#   cmake/quickstart.sh test [ctest options]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
what=${1:-}
[ -n "$what" ] && shift || true
case $what in
run | test) ;;
*) echo "usage: $0 run DECK [options] | test [ctest options]" >&2; exit 1 ;;
esac
cmake/setup_dependencies.sh openmp
cmake --preset openmp-release >/dev/null
cmake --build --preset openmp-release
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-$(nproc)}
if [ "$what" = run ]; then
  exec build/openmp-release/mpsk run "$@"
else
  exec ctest --preset openmp-release "$@"
fi
