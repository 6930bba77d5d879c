// GoogleTest entry point: Kokkos (and MPI in MPI builds) live for the whole test run.
#include "mpsk/parallel/runtime.hpp"

#include <gtest/gtest.h>

#include <cstring>

int main(int argc, char* argv[]) {
  // Listing tests (ctest discovery at build time) must work on a machine without a GPU.
  bool listing = false;
  for (int i = 1; i < argc; ++i)
    listing = listing || std::strcmp(argv[i], "--gtest_list_tests") == 0;
  ::testing::InitGoogleTest(&argc, argv);
  if (listing)
    return RUN_ALL_TESTS();
  const mpsk::Runtime runtime(argc, argv);
  return RUN_ALL_TESTS();
}
