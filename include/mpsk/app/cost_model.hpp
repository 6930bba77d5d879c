#pragma once
// What a run will cost before it runs: steps, particle-steps and the expected wall time on the
// current backend, from figures measured by perf/run_benchmarks.py (perf/README.md).
#include "mpsk/config/deck.hpp"
#include "mpsk/scene/geometry.hpp"

#include <optional>
#include <string>

namespace mpsk {

struct CostEstimate {
  long steps = 0; // to end_time; adaptive dt: at the Courant limit of `speed`
  double particle_steps = 0.0;
  double cg_iterations = 0.0;    // per step, from the fluid count and the preconditioner
  std::optional<double> seconds; // expected wall time; none without measured figures
  std::string basis;             // where the figures come from
};

// `speed`: the largest speed expected (the initial speed plus a fall over the fluid's height);
// `backend`, `threads`: Kokkos's default execution space and its concurrency (per rank);
// `ranks`: MPI ranks of a decomposed run (on a host backend they count as threads do).
CostEstimate estimateRunCost(const Deck& deck, const SceneCounts& counts, double speed,
                             const std::string& backend, int threads, int ranks = 1);

} // namespace mpsk
