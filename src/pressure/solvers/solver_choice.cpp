#include "mpsk/pressure/solvers/solver_choice.hpp"

#ifdef MPSK_ENABLE_MPI
#include "mpsk/pressure/solvers/hypre_solver.hpp"
#endif

namespace mpsk {

std::unique_ptr<PressureSolver> makePressureSolver(const Deck& d) {
#ifdef MPSK_ENABLE_MPI // the parser refuses "hypre-amg" in a build without it
  if (d.solver == "hypre-amg")
    return makeHypreAmgSolver({d.amg_strong_threshold, d.amg_aggressive_levels}, d.tolerance,
                              d.max_iterations);
#endif
  return makeCgSolver({d.preconditioner, d.polynomial_degree}, d.tolerance, d.max_iterations);
}

} // namespace mpsk
