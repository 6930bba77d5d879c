#include "mpsk/parallel/runtime.hpp"

#include <Kokkos_Core.hpp>

#include <vector>

#ifdef MPSK_ENABLE_MPI
#include <HYPRE_utilities.h>
#include <mpi.h>
#endif

namespace mpsk {

Runtime::Runtime(int& argc, char**& argv) {
#ifdef MPSK_ENABLE_MPI
  MPI_Init(&argc, &argv);
  HYPRE_Init();
#endif
  Kokkos::initialize(argc, argv);
}

Runtime::~Runtime() {
  Kokkos::finalize();
#ifdef MPSK_ENABLE_MPI
  HYPRE_Finalize();
  MPI_Finalize();
#endif
}

int Runtime::rank() {
#ifdef MPSK_ENABLE_MPI
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
#else
  return 0;
#endif
}

int Runtime::ranks() {
#ifdef MPSK_ENABLE_MPI
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
#else
  return 1;
#endif
}

void Runtime::abort(int code) {
#ifdef MPSK_ENABLE_MPI
  if (ranks() > 1)
    MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

std::string Runtime::devices() {
#ifdef KOKKOS_ENABLE_CUDA
  int mine = Kokkos::Cuda().cuda_device();
#else
  int mine = -1;
#endif
  std::vector<int> all(ranks(), mine);
#ifdef MPSK_ENABLE_MPI
  MPI_Allgather(&mine, 1, MPI_INT, all.data(), 1, MPI_INT, MPI_COMM_WORLD);
#endif
  if (mine < 0)
    return "";
  std::string s = all.size() > 1 ? "CUDA devices " : "CUDA device ";
  for (std::size_t r = 0; r < all.size(); ++r)
    s += (r ? ", " : "") + std::to_string(all[r]);
  return s;
}

bool builtWithMpi() {
#ifdef MPSK_ENABLE_MPI
  return true;
#else
  return false;
#endif
}

} // namespace mpsk
