#include "mpsk/app/cost_model.hpp"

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

// CUDA, H200 (perf/baselines/cuda-h200.json, 2026-12-15): everything but CG 27-49 ns per
// particle-step (31 on the study scene), one Jacobi-CG iteration 0.7 ns per particle on the study
// scene (1.2 at 1e5 particles, launch-bound). Relative to Jacobi there: iterations x 0.54 / 0.63
// and cost per iteration x 2.7 / 22 (polynomial degree 2, sgs).
constexpr double cuda_explicit = 3.1e-8;
constexpr double cuda_iteration = 7.0e-10;

// HYPRE PCG + BoomerAMG (MPI builds; one rank, one thread, on the host whatever the backend),
// per fluid particle (free-surface and dummy rows are solved directly, outside the AMG; per
// particle of any type the coarse drop, 36 % fluid, cost half what the tanks, 55-73 %, did):
// hydrostatic 3D 1.2e5-7.0e5 particles and the coarse drop on the 2-core machine (perf/README.md,
// 2026-12-16): 7.6-11.5 iterations, set-up 4.7-6.6 us, one iteration 1.05-1.64 us per fluid
// particle; 2D tanks 5-7 iterations.
constexpr double amg_setup = 5.7e-6;
constexpr double amg_iteration = 1.5e-6;

struct Preconditioner {
  double iterations, cost;
};

Preconditioner relativeToJacobi(const Deck& deck, bool gpu) {
  const double degree = deck.polynomial_degree / 2.0;
  if (deck.preconditioner == "polynomial")
    return gpu ? Preconditioner{0.54 / degree, 2.7 * degree}
               : Preconditioner{0.51 / degree, 2.1 * degree};
  if (deck.preconditioner == "sgs")
    return gpu ? Preconditioner{0.63, 22.0} : Preconditioner{0.65, 6.8};
  if (deck.preconditioner == "none")
    return {1.0, 0.9};
  return {1.0, 1.0};
}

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
  const Preconditioner pc = relativeToJacobi(deck, backend == "Cuda");
  e.cg_iterations = jacobi_iterations * pc.iterations *
                    std::pow(double(std::max(1L, counts.fluid)), 1.0 / deck.dim);
  if (deck.solver == "hypre-amg") {
    e.cg_iterations = deck.dim == 3 ? 11.0 : 6.0;
    // HYPRE runs one host thread a rank; the rest of the step as the backend runs it.
    const double others =
        backend == "Cuda" ? cuda_explicit : openmp_explicit * parallel(threads * ranks);
    const double fluid_share = double(counts.fluid) / double(std::max(1L, counts.total()));
    const double amg = fluid_share * (amg_setup + e.cg_iterations * amg_iteration) *
                       parallel(2 * ranks) / parallel(2);
    e.seconds = e.particle_steps * (others + amg);
    std::ostringstream s;
    s << "HYPRE PCG + BoomerAMG on one host thread a rank, measured on the 2-core machine "
         "(perf/README.md): "
      << amg_setup * 1e6 << " us per fluid particle a step of set-up, " << amg_iteration * 1e6
      << " us per fluid particle per iteration, about " << e.cg_iterations
      << " iterations whatever the size; the rest of the step as measured for " << backend
      << on_ranks << "; expect a factor 2 either way";
    e.basis = s.str();
    return e;
  }
  if (host) {
    const double t = openmp_explicit + e.cg_iterations * openmp_iteration * pc.cost;
    e.seconds = e.particle_steps * t * parallel(threads * ranks);
    std::ostringstream s;
    s << "OpenMP figures measured at 2 threads on a 2-core machine (perf/README.md): "
      << openmp_explicit * 1e6 << " us per particle-step outside CG, "
      << openmp_iteration * pc.cost * 1e9 << " ns per particle per CG iteration ("
      << deck.preconditioner << ")" << on_ranks << "; expect a factor 2 either way";
    e.basis = s.str();
  } else if (backend == "Cuda") {
    e.seconds = e.particle_steps * (cuda_explicit + e.cg_iterations * cuda_iteration * pc.cost);
    std::ostringstream s;
    s << "CUDA figures measured on one H200 (perf/README.md): " << cuda_explicit * 1e9
      << " ns per particle-step outside CG, " << cuda_iteration * pc.cost * 1e9
      << " ns per particle per CG iteration (" << deck.preconditioner
      << "); scenes under ~1e5 particles are launch-bound and slower" << on_ranks
      << "; expect a factor 2 either way";
    e.basis = s.str();
  } else {
    e.basis = "no measured figures for the " + backend +
              " backend yet (perf/README.md): run perf/run_benchmarks.py --backend cuda";
  }
  return e;
}

} // namespace mpsk
