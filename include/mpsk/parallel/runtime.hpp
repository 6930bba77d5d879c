#pragma once
// Process-wide start and stop of the libraries a run uses: MPI and HYPRE in MPI builds, then
// Kokkos (which removes the --kokkos-* flags it understands from argv).
#include <string>

namespace mpsk {

class Runtime {
public:
  Runtime(int& argc, char**& argv);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // This process's rank and the number of ranks (0 and 1 without MPI).
  static int rank();
  static int ranks();
  // Ends every rank with `code` when several run (one failed while the others wait on it).
  static void abort(int code);
  // The GPU each rank runs on (Kokkos picks the node-local rank modulo the GPUs of the node),
  // e.g. "CUDA devices 0, 1, 0, 1"; empty on a host backend. Collective on several ranks.
  static std::string devices();
};

// True when this binary was built with MPSK_ENABLE_MPI (HYPRE solvers available).
bool builtWithMpi();

} // namespace mpsk
