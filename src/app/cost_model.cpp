#include "mpsk/app/cost_model.hpp"

#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mpsk {

namespace {

// OpenMP, 2 threads, 2-core build machine (perf/baselines/openmp-2core.json, 2026-12-14/15):
// everything but the pressure solve 2.0-3.3 us per particle-step. The solvers' own figures are in
// their files (pressure/solvers/solver_registry.hpp).
constexpr double openmp_explicit = 2.5e-6;
constexpr double openmp_threads = 2.0;
constexpr double thread_speedup = 1.48; // 1 -> 2 threads, 2.3e4-particle tank

// CUDA: everything but the solve, 27-49 ns per particle-step on one H200 (perf/baselines/
// cuda-h200.json, 2026-12-15); since the row lanes 21.1 (4.8e6-particle tank) and 24.3 ns (study
// scene) on one H100 (mpsk_bench, 2026-12-24, docs/data/crater-settled-h100-2026-12-24/).
constexpr double cuda_explicit = 2.4e-8;

} // namespace

CostEstimate estimateRunCost(const Deck& deck, const SceneCounts& counts, double speed,
                             const std::string& backend, int threads, int ranks) {
  ranks = std::max(1, ranks);
  const bool host = backend == "OpenMP" || backend == "Serial";
  // Measured at 2 threads; other counts scaled by the measured 1 -> 2 thread speed-up. Ranks of
  // one thread each scale alike (coarse drop on 2 cores: 2 ranks against 1, 1.46x with AMG,
  // 1.76x with CG + polynomial; docs/decomposition.md).
  const auto parallel = [](double workers) {
    return std::pow(openmp_threads / std::max(1.0, workers),
                    std::log(thread_speedup) / std::log(2.0));
  };
  const std::string on_ranks =
      ranks > 1 ? (host ? "; " + std::to_string(ranks) + " ranks counted as threads"
                        : "; one GPU's figures: " + std::to_string(ranks) + " ranks not modelled")
                : std::string();
  CostEstimate e;
  double dt = deck.dt;
  if (deck.courant && speed > 0.0)
    dt = std::min(dt, *deck.courant * deck.l0 / speed);
  e.steps = std::max(1L, std::lround(std::ceil(deck.end_time / dt - 1e-9)));
  e.particle_steps = double(e.steps) * double(counts.total());
  const SolveCost solve =
      pressureSolverModel(deck.solver).cost(deck, {counts, backend == "Cuda", host});
  e.cg_iterations = solve.iterations;
  if (solve.one_host_thread_a_rank) {
    // The rest of the step as the backend runs it.
    const double others =
        backend == "Cuda" ? cuda_explicit : openmp_explicit * parallel(threads * ranks);
    e.seconds = e.particle_steps * (others + solve.seconds * parallel(2 * ranks) / parallel(2));
    e.basis = solve.basis + "; the rest of the step as measured for " + backend + on_ranks +
              "; expect a factor 2 either way";
    return e;
  }
  if (host) {
    e.seconds = e.particle_steps * (openmp_explicit + solve.seconds) * parallel(threads * ranks);
    std::ostringstream s;
    s << "OpenMP figures measured at 2 threads on a 2-core machine (perf/README.md): "
      << openmp_explicit * 1e6 << " us per particle-step outside CG, " << solve.basis << on_ranks
      << "; expect a factor 2 either way";
    e.basis = s.str();
  } else if (backend == "Cuda") {
    e.seconds = e.particle_steps * (cuda_explicit + solve.seconds);
    std::ostringstream s;
    s << "CUDA figures measured on one H200 and one H100 (perf/README.md): " << cuda_explicit * 1e9
      << " ns per particle-step outside CG, " << solve.basis
      << "; scenes under ~1e5 particles are launch-bound and slower" << on_ranks
      << "; expect a factor 2 either way";
    e.basis = s.str();
  } else {
    e.basis = "no measured figures for the " + backend +
              " backend yet (perf/README.md): run perf/run_benchmarks.py --backend cuda";
  }
  return e;
}

} // namespace mpsk
