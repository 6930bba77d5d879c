#!/usr/bin/env bash
# Builds the deck fuzzer with clang and runs it for a bounded time, seeded with every shipped and
# every malformed deck. Prints executions and crashes; exits non-zero if it found a crash (the
# reproducer is kept in build/fuzz/crashes/).
#   tests/fuzz/run_fuzzer.sh [SECONDS=60]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
cxx=$(command -v clang++ || command -v clang++-14)
cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
cmake --build build/fuzz >/dev/null
corpus=build/fuzz/corpus
mkdir -p "$corpus" build/fuzz/crashes
cp inputs/*.toml inputs/analytic/*.toml tests/decks/bad/* "$corpus/"
log=build/fuzz/fuzz.log
set +e
build/fuzz/mpsk_deck_fuzzer "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
  -rss_limit_mb=2048 -artifact_prefix=build/fuzz/crashes/ -print_final_stats=1 >"$log" 2>&1
status=$?
set -e
runs=$(grep -Eo 'Done [0-9]+ runs' "$log" | grep -Eo '[0-9]+' || echo "?")
crashes=$(ls build/fuzz/crashes | wc -l)
echo "deck fuzzer: $runs executions in $seconds s, corpus $(ls "$corpus" | wc -l) inputs, $crashes crashes"
if [ $status -ne 0 ] || [ "$crashes" -ne 0 ]; then
  tail -40 "$log"
  exit 1
fi
