// pressure.solver = "cg": Kokkos Kernels' CRS matrix with mpsk's preconditioned CG.
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

namespace {
// The measured best of each backend (perf/README.md): the multigrid. On two CPU cores its solve
// is 1.8x Jacobi's on the coarse drop and 2.3x on the 1.2e5-particle tank; on one H200 it took
// the study scene's 40 ms in 55.0 s against Jacobi's 94.3 (2026-12-24). On a GPU its products
// add in a fixed order (the dense accumulator, rows sorted), so its runs repeat bit for bit (one
// H100, 2026-12-24, docs/data/multigrid-cuda-h100-2026-12-24/).
const char* const default_preconditioner = "amg";
} // namespace

ModelEntry cgSolverEntry() {
  ModelEntry e{
      "cg",
      [](DeckSection& s, Deck& d) {
        d.solver = "cg";
        d.preconditioner = s.choice("preconditioner", default_preconditioner,
                                    {"jacobi", "polynomial", "sgs", "amg", "none"});
        d.polynomial_degree = s.integer("polynomial_degree", 2, 2, 16, "an even degree in [2, 16]");
        // amg: its finest level's residuals, and CG's products and true residual with them, from
        // the matrix's values rounded to single precision (sums and vectors in double).
        if (s.has("multigrid_values")) // absent: the backend's choice, made where it is known
          d.multigrid_values = s.choice("multigrid_values", "double", {"single", "double"});
        if (d.polynomial_degree % 2 != 0) // odd degrees lose definiteness where D^-1 A reaches 2
          s.fail("polynomial_degree",
                 "an even degree in [2, 16] (odd degrees are not positive definite)");
      },
      [](const Deck& d) { return d.solver == "cg"; },
      [](const Deck& d) { return "CG (" + d.preconditioner + ")"; }};
  e.keys = {"preconditioner", "polynomial_degree", "multigrid_values"};
  return e;
}

} // namespace mpsk
