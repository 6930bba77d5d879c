#include "mpsk/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mpsk {

namespace {

// OpenMP, 2 threads, 2-core build machine (perf/baselines/openmp-2core.json, 2026-12-14/15):
// everything but CG 2.0-3.3 us per particle-step; one CG iteration 29-38 ns per particle with
// Jacobi; Jacobi iterations ~ 2.1 N_fluid^(1/d) (2D tank 400-1600 fluid: 2.2-1.9; 3D tanks 8e3-1e6:
// 2.4-2.1; coarse drop 1.8). The other preconditioners relative to Jacobi, measured on the same
// scenes: iterations x 0.51 / 0.65 / 1.0 and cost per iteration x 2.1 / 6.8 / 0.9 (polynomial
// degree 2, sgs recoloured every step, none).
constexpr double openmp_explicit = 2.5e-6;
constexpr double openmp_iteration = 3.4e-8;
constexpr double jacobi_iterations = 2.1;
constexpr double openmp_threads = 2.0;
constexpr double thread_speedup = 1.48; // 1 -> 2 threads, 2.3e4-particle tank

// CUDA, H100: the study scene (inputs/droplet_impact.toml) to 22 ms, 2026-12-15.
constexpr double cuda_study_step = 1.0 / 5.8; // s per step
constexpr double cuda_study_particles = 898485.0;
constexpr double cuda_study_iterations = 82.7;

struct Preconditioner {
  double iterations, cost;
};

Preconditioner relativeToJacobi(const Deck& deck) {
  if (deck.preconditioner == "polynomial")
    return {0.51 * 2.0 / deck.polynomial_degree, 2.1 * deck.polynomial_degree / 2.0};
  if (deck.preconditioner == "sgs")
    return {0.65, 6.8};
  if (deck.preconditioner == "none")
    return {1.0, 0.9};
  return {1.0, 1.0};
}

} // namespace

CostEstimate estimateRunCost(const Deck& deck, const SceneCounts& counts, double speed,
                             const std::string& backend, int threads) {
  CostEstimate e;
  double dt = deck.dt;
  if (deck.courant && speed > 0.0)
    dt = std::min(dt, *deck.courant * deck.l0 / speed);
  e.steps = std::max(1L, std::lround(std::ceil(deck.end_time / dt - 1e-9)));
  e.particle_steps = double(e.steps) * double(counts.total());
  const Preconditioner pc = relativeToJacobi(deck);
  e.cg_iterations = jacobi_iterations * pc.iterations *
                    std::pow(double(std::max(1L, counts.fluid)), 1.0 / deck.dim);
  if (backend == "OpenMP" || backend == "Serial") {
    const double t = openmp_explicit + e.cg_iterations * openmp_iteration * pc.cost;
    // Measured at 2 threads; other counts scaled by the measured 1 -> 2 thread speed-up.
    const double scale =
        std::pow(openmp_threads / std::max(1, threads), std::log(thread_speedup) / std::log(2.0));
    e.seconds = e.particle_steps * t * scale;
    std::ostringstream s;
    s << "OpenMP figures measured at 2 threads on a 2-core machine (perf/README.md): "
      << openmp_explicit * 1e6 << " us per particle-step outside CG, "
      << openmp_iteration * pc.cost * 1e9 << " ns per particle per CG iteration ("
      << deck.preconditioner << "); expect a factor 2 either way";
    e.basis = s.str();
  } else if (backend == "Cuda") {
    // One measured run so far (H100, 2026-12-15): the study scene, 898,485 particles, 440 steps
    // at 5.8 steps/s with CG 82.7 iterations mean (polynomial): the whole step, not yet per phase.
    const double t = cuda_study_step / cuda_study_particles;
    e.seconds = e.particle_steps * t;
    std::ostringstream s;
    s << "one measured H100 run (perf/README.md): the study scene at " << t * 1e6
      << " us per particle-step with " << cuda_study_iterations
      << " CG iterations per step; scenes with other iteration counts differ, no per-phase "
         "figures yet";
    e.basis = s.str();
  } else {
    e.basis = "no measured figures for the " + backend +
              " backend yet (perf/README.md): run perf/run_benchmarks.py --backend cuda";
  }
  return e;
}

} // namespace mpsk
