// pressure.solver = "cg": Kokkos Kernels' CRS matrix with mpsk's preconditioned CG.
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

namespace {
// The measured best of each backend (perf/README.md). On the host the multigrid: on two CPU
// cores its solve is 1.8x Jacobi's on the coarse drop and 2.3x on the 1.2e5-particle tank. On
// CUDA Jacobi: the multigrid took the study scene's 40 ms in 55.0 s against Jacobi's 94.3 on one
// H200 (2026-12-24), but its runs there differ at round-off from run to run (Kokkos Kernels'
// SpGEMM sums in the order its threads arrive), which the bitwise restart tests refuse.
#ifdef MPSK_CUDA_DEFAULTS
const char* const default_preconditioner = "jacobi";
#else
const char* const default_preconditioner = "amg";
#endif
} // namespace

ModelEntry cgSolverEntry() {
  ModelEntry e{
      "cg",
      [](DeckSection& s, Deck& d) {
        d.solver = "cg";
        d.preconditioner = s.choice("preconditioner", default_preconditioner,
                                    {"jacobi", "polynomial", "sgs", "amg", "none"});
        d.polynomial_degree = s.integer("polynomial_degree", 2, 2, 16, "an even degree in [2, 16]");
        if (d.polynomial_degree % 2 != 0) // odd degrees lose definiteness where D^-1 A reaches 2
          s.fail("polynomial_degree",
                 "an even degree in [2, 16] (odd degrees are not positive definite)");
      },
      [](const Deck& d) { return d.solver == "cg"; },
      [](const Deck& d) { return "CG (" + d.preconditioner + ")"; }};
  e.keys = {"preconditioner", "polynomial_degree"};
  return e;
}

} // namespace mpsk
