# Benchmark driver for the performance regression runs (perf/README.md).
add_executable(mpsk_bench bench.cpp)
target_link_libraries(mpsk_bench PRIVATE mpsk_core CLI11::CLI11)
