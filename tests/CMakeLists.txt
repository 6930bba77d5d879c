find_package(GTest REQUIRED)

# One unit-test executable for the enabled default backend; OpenMP runs it at 1 and 2 threads.
add_executable(mpsk_unit_tests
  test_main.cpp
  unit/test_lattice.cpp
  unit/test_operators.cpp
  unit/test_neighbours.cpp
  unit/test_row_lanes.cpp
  unit/test_particle_fields.cpp
  unit/test_solver.cpp
  unit/test_multigrid.cpp
  unit/test_deck.cpp
  unit/test_output.cpp
  unit/test_surface_tension.cpp
  unit/test_surface_curvature.cpp
  unit/test_probes.cpp
  unit/test_sensors.cpp
  unit/test_stl.cpp
  unit/test_effects_cost.cpp
  unit/test_models.cpp
  unit/test_memory.cpp
  unit/test_cost_model.cpp
  unit/test_registries.cpp
  unit/test_boundaries.cpp)
if(MPSK_ENABLE_MPI)
  target_sources(mpsk_unit_tests PRIVATE unit/test_hypre.cpp unit/test_decomposition.cpp)
endif()
target_link_libraries(mpsk_unit_tests PRIVATE mpsk_core GTest::gtest)
target_include_directories(mpsk_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mpsk_unit_tests PRIVATE MPSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(Kokkos_ENABLE_OPENMP)
  foreach(threads 1 2)
    add_test(NAME unit.openmp.${threads}threads
             COMMAND mpsk_unit_tests --kokkos-threads=${threads})
    set_tests_properties(unit.openmp.${threads}threads PROPERTIES LABELS "unit")
  endforeach()
elseif(Kokkos_ENABLE_CUDA)
  add_test(NAME unit.cuda COMMAND mpsk_unit_tests)
  set_tests_properties(unit.cuda PROPERTIES LABELS "unit")
else()
  add_test(NAME unit.serial COMMAND mpsk_unit_tests)
  set_tests_properties(unit.serial PROPERTIES LABELS "unit")
endif()
if(MPSK_ENABLE_MPI) # the unit tests that need several ranks (the others skip them as singletons)
  foreach(ranks 2 3 4)
    set(filter *OnSeveralRanks*)
    if(ranks EQUAL 2)
      set(filter *OnTwoRanks*:*OnSeveralRanks*)
    endif()
    add_test(NAME unit.mpi.${ranks}ranks
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np ${ranks}
                     $<TARGET_FILE:mpsk_unit_tests> --gtest_filter=${filter})
    set_tests_properties(unit.mpi.${ranks}ranks PROPERTIES LABELS "unit" TIMEOUT 300
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endif()

# A GoogleTest executable that runs the mpsk binary on decks; its tests carry LABEL.
function(mpsk_binary_tests target label)
  add_executable(${target} test_main.cpp ${ARGN})
  target_link_libraries(${target} PRIVATE mpsk_core GTest::gtest)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    MPSK_BINARY="$<TARGET_FILE:mpsk>" MPSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MPSK_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/${label}")
  add_dependencies(${target} mpsk)
  gtest_discover_tests(${target} TEST_PREFIX "${label}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${label}" ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 1200
                                  PROCESSORS 2)
endfunction()

# Regression runs of the mpsk binary on the shipped decks, compared with analytic results and
# measurements.
mpsk_binary_tests(mpsk_regression_tests regression
  regression/test_hydrostatic.cpp regression/test_dam_break.cpp regression/test_lobovsky.cpp regression/test_droplet_impact.cpp
  regression/test_restart.cpp regression/test_escape.cpp regression/test_poiseuille.cpp
  regression/test_static_drop.cpp regression/test_compare.cpp regression/test_cli.cpp
  regression/test_settle.cpp)
if(MPSK_ENABLE_MPI)
  # 1-4 ranks of this machine through mpirun.
  target_sources(mpsk_regression_tests PRIVATE regression/test_decomposition.cpp)
  target_compile_definitions(mpsk_regression_tests PRIVATE MPSK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# The stability suite: hard cases (fast impacts, slams, fragments, long runs) through the binary.
mpsk_binary_tests(mpsk_stability_tests stability stability/test_stability.cpp)

# Known limits: physics bounds today's code does not meet (docs/stability.md). They fail by design
# and stay out of the default test preset; `ctest --preset known-limits` runs them.
mpsk_binary_tests(mpsk_known_limit_tests known_limit known_limits/test_known_limits.cpp)

# Broken decks: each names in its first line the message it must produce; exit code 2.
file(GLOB bad_decks ${CMAKE_CURRENT_SOURCE_DIR}/decks/bad/*.toml ${CMAKE_CURRENT_SOURCE_DIR}/decks/bad/*.bin)
# A deck over the 1 MiB limit is generated rather than stored.
string(REPEAT "# padding xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\n" 12000 padding)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/decks/huge_file.toml
     "# expect: the deck is [0-9]+ bytes; decks are at most 1048576 bytes\n${padding}")
list(APPEND bad_decks ${CMAKE_CURRENT_BINARY_DIR}/decks/huge_file.toml)
foreach(deck ${bad_decks})
  get_filename_component(name ${deck} NAME_WE)
  add_test(NAME deck.bad.${name}
           COMMAND ${CMAKE_COMMAND} -DMPSK=$<TARGET_FILE:mpsk> -DDECK=${deck}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_deck.cmake)
  set_tests_properties(deck.bad.${name} PROPERTIES LABELS "deck")
endforeach()

# A directory named as the deck says so.
add_test(NAME deck.bad.directory
         COMMAND ${CMAKE_COMMAND} -DMPSK=$<TARGET_FILE:mpsk> -DDECK=${PROJECT_SOURCE_DIR}/inputs
                 "-DEXPECT=inputs: is a directory: expected a deck file"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_deck.cmake)
set_tests_properties(deck.bad.directory PROPERTIES LABELS "deck")

# The benchmark driver's record is self-consistent (phases add up, floors bound the phases, the
# memory estimate covers the allocation); no timing is asserted.
if(MPSK_ENABLE_BENCHMARKS)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME perf.bench_record
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/perf/check_bench_record.py
                     $<TARGET_FILE:mpsk_bench> ${PROJECT_SOURCE_DIR}/inputs/hydrostatic_3d.toml)
    set_tests_properties(perf.bench_record PROPERTIES LABELS "perf" ENVIRONMENT "OMP_NUM_THREADS=2")
  endif()
endif()

# A fixed time step beyond the Courant, viscous or capillary limit is warned about by mpsk check.
add_test(NAME deck.warn.fixed_dt_courant
         COMMAND mpsk check ${PROJECT_SOURCE_DIR}/inputs/droplet_impact_coarse.toml
                 --set simulation.dt=1e-3)
set_tests_properties(deck.warn.fixed_dt_courant PROPERTIES LABELS "deck"
                     PASS_REGULAR_EXPRESSION "warning +fixed dt = 0.001 s gives Courant [0-9.]+ at the initial speed 1.93")
add_test(NAME deck.warn.fixed_dt_capillary
         COMMAND mpsk check ${CMAKE_CURRENT_SOURCE_DIR}/decks/restart_2d.toml
                 --set simulation.dt=0.02)
set_tests_properties(deck.warn.fixed_dt_capillary PROPERTIES LABELS "deck"
                     PASS_REGULAR_EXPRESSION "warning +fixed dt = 0.02 s exceeds the capillary limit")

# Output that would swamp a disk: 1e-9 s frames of a 2 s dam break.
add_test(NAME deck.warn.output_volume
         COMMAND mpsk check ${PROJECT_SOURCE_DIR}/inputs/dam_break_2d.toml
                 --set output.interval=1e-9)
set_tests_properties(deck.warn.output_volume PROPERTIES LABELS "deck"
                     PASS_REGULAR_EXPRESSION "warning +output.interval = 1e-09 s writes [0-9]+ frames of [0-9.]+ MiB, [0-9.e+]+ GiB in all")

# The include graph flows one way through the folders (cmake/check_layers.py lists the layers).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME static.layers
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/check_layers.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(static.layers PROPERTIES LABELS "static")
endif()

# The time-series plotter (docs/plot_series.py) where Debian's matplotlib is there to run it.
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE no_matplotlib
                OUTPUT_QUIET ERROR_QUIET)
if(no_matplotlib EQUAL 0)
  add_test(NAME scripts.plot_series
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_series.py)
  set_tests_properties(scripts.plot_series PROPERTIES LABELS "static")
endif()

# The docs' data-backed figures agree with their data files (docs/check_figures.py, issue 29).
add_test(NAME static.doc_figures
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/docs/check_figures.py ${PROJECT_SOURCE_DIR})
set_tests_properties(static.doc_figures PROPERTIES LABELS "static")
