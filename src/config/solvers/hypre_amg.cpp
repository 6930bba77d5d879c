// pressure.solver = "hypre-amg": HYPRE's PCG preconditioned by BoomerAMG (MPI builds).
#include "mpsk/config/model_entry.hpp"

#include <sstream>

namespace mpsk {

ModelEntry hypreAmgSolverEntry() {
  ModelEntry e{
      "hypre-amg",
      [](DeckSection& s, Deck& d) {
#ifndef MPSK_ENABLE_MPI
        s.fail("solver", "\"cg\" (this mpsk was built without MPSK_ENABLE_MPI, so without HYPRE)");
#endif
        d.solver = "hypre-amg";
        // A CG preconditioner's keys are refused as cg's (BoomerAMG is the preconditioner).
        d.amg_strong_threshold = s.real("amg_strong_threshold", d.dim == 3 ? 0.5 : 0.25, 0.0, 1.0,
                                        true, "BoomerAMG's strength threshold in (0, 1)");
        // Measured: in 3D aggressive coarsening of the finest level halves the set-up at equal
        // iterations; in 2D it doubles the iterations.
        d.amg_aggressive_levels = s.integer("amg_aggressive_levels", d.dim == 3 ? 1 : 0, 0, 10,
                                            "a number of levels in [0, 10]");
      },
      [](const Deck& d) { return d.solver == "hypre-amg"; },
      [](const Deck& d) {
        std::ostringstream s;
        s << "HYPRE PCG + BoomerAMG (strong threshold " << d.amg_strong_threshold << ")";
        return s.str();
      }};
  e.keys = {"amg_strong_threshold", "amg_aggressive_levels"};
  return e;
}

} // namespace mpsk
