# The deck fuzzer builds on its own with clang (libFuzzer), from the deck's sources alone: the
# parser and the models' entries (src/config/) never touch Kokkos, so no Kokkos build for clang
# is needed.
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build/fuzz
cmake_minimum_required(VERSION 3.16)
project(mpsk_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tomlplusplus REQUIRED)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
file(GLOB_RECURSE deck_sources ${root}/src/config/*.cpp)
add_executable(mpsk_deck_fuzzer deck_fuzzer.cpp ${root}/src/io/deck_parser.cpp ${deck_sources})
target_include_directories(mpsk_deck_fuzzer PRIVATE ${root}/include)
target_link_libraries(mpsk_deck_fuzzer PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(mpsk_deck_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                                                -fno-sanitize-recover=undefined)
target_link_options(mpsk_deck_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
