#pragma once
// The PPE solved by HYPRE (MPI builds only): PCG preconditioned by one BoomerAMG V-cycle, so the
// iteration count stays nearly flat as l0 falls, where Jacobi-preconditioned CG's grows as 1/l0.
#include "mpsk/pressure/solvers/pressure_solver.hpp"

#include <memory>

namespace mpsk {

struct AmgSettings {
  double strong_threshold = 0.25; // BoomerAMG's strength of connection (0.25 2D, 0.5 3D usual)
  int aggressive_levels = 0;      // levels coarsened aggressively (3D: 1 halves set-up time)
};

// The matrix is copied to the host (Debian's HYPRE runs on CPUs); rows that hold only their
// diagonal (free-surface and dummy particles) are solved directly and kept out of the AMG.
std::unique_ptr<PressureSolver> makeHypreAmgSolver(const AmgSettings& amg, double tolerance,
                                                   int max_iterations);

} // namespace mpsk
