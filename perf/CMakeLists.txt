# benchmarks: see perf/README.md
