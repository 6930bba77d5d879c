// pressure.solver = "cg": Kokkos Kernels' CRS matrix with mpsk's preconditioned CG.
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

ModelEntry cgSolverEntry() {
  ModelEntry e{
      "cg",
      [](DeckSection& s, Deck& d) {
        d.solver = "cg";
        // The measured best on both backends (perf/README.md): on one H200 Jacobi is 1.40x faster
        // per step than the polynomial on the study scene; on two CPU cores 1.21x on the coarse
        // drop and 1.31x on the 1.2e5-particle tank (2026-12-20, three alternating runs each): the
        // polynomial's extra products cost more than the dot products it saves.
        d.preconditioner =
            s.choice("preconditioner", "jacobi", {"jacobi", "polynomial", "sgs", "amg", "none"});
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
