// `mpsk check`'s cost estimate: step counts for fixed and adaptive time steps, particle-steps,
// CG iterations growing as N_fluid^(1/d) and falling with a stronger preconditioner, wall time
// only where measured figures exist (no timing is asserted).
#include "mpsk/app/cost_model.hpp"
#include "mpsk/io/deck_parser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace {

using namespace mpsk;

Deck tank(const std::vector<std::string>& overrides = {}) {
  const std::string text = R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 1.0
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.2, 0.2]
)";
  return parseDeck(text, "cost.toml", overrides);
}

TEST(CostModel, StepsParticleStepsAndIterations) {
  const SceneCounts c{400, 300, 100};
  const std::string polynomial = "pressure.preconditioner=\"polynomial\"";
  const CostEstimate fixed = estimateRunCost(tank({polynomial}), c, 1.0, "OpenMP", 2);
  EXPECT_EQ(fixed.steps, 1000);
  EXPECT_DOUBLE_EQ(fixed.particle_steps, 800.0 * 1000);
  // Courant 0.2 at 4 m/s: dt = 0.2 * 0.01 / 4 = 5e-4 s, 2000 steps.
  const CostEstimate adaptive =
      estimateRunCost(tank({"simulation.courant=0.2", polynomial}), c, 4.0, "OpenMP", 2);
  EXPECT_EQ(adaptive.steps, 2000);
  // Four times the fluid in 2D: twice the iterations; polynomial needs fewer than Jacobi.
  const SceneCounts fine{1600, 600, 200};
  const CostEstimate more = estimateRunCost(tank({polynomial}), fine, 1.0, "OpenMP", 2);
  EXPECT_NEAR(more.cg_iterations / fixed.cg_iterations, 2.0, 1e-12);
  const CostEstimate jacobi =
      estimateRunCost(tank({"pressure.preconditioner=\"jacobi\""}), c, 1.0, "OpenMP", 2);
  EXPECT_LT(fixed.cg_iterations, jacobi.cg_iterations);
  ASSERT_TRUE(fixed.seconds);
  EXPECT_GT(*fixed.seconds, 0.0);
  // One thread is slower than two, and no more than twice as slow.
  const CostEstimate one = estimateRunCost(tank({polynomial}), c, 1.0, "OpenMP", 1);
  EXPECT_GT(*one.seconds, *fixed.seconds);
  EXPECT_LE(*one.seconds, 2.0 * *fixed.seconds);
  // Two ranks of one thread count as two threads, and say so.
  const CostEstimate ranks = estimateRunCost(tank({polynomial}), c, 1.0, "OpenMP", 1, 2);
  EXPECT_NEAR(*ranks.seconds / *fixed.seconds, 1.0, 1e-9);
  EXPECT_NE(ranks.basis.find("2 ranks counted as threads"), std::string::npos) << ranks.basis;
}

// The multigrid's iterations are measured flat in the scene's size (7-12 from 2.3e4 to 7e5
// particles, perf/README.md): 16x the fluid leaves the estimate's iterations as they were, where
// Jacobi's grow 4x in 2D.
TEST(CostModel, MultigridIterationsDoNotGrowWithTheScene) {
  const std::string amg = "pressure.preconditioner=\"amg\"";
  const CostEstimate small =
      estimateRunCost(tank({amg}), SceneCounts{400, 300, 100}, 1.0, "OpenMP", 2);
  const CostEstimate large =
      estimateRunCost(tank({amg}), SceneCounts{6400, 1200, 400}, 1.0, "OpenMP", 2);
  EXPECT_DOUBLE_EQ(small.cg_iterations, large.cg_iterations);
  const CostEstimate jacobi = estimateRunCost(tank({"pressure.preconditioner=\"jacobi\""}),
                                              SceneCounts{6400, 1200, 400}, 1.0, "OpenMP", 2);
  EXPECT_LT(large.cg_iterations, jacobi.cg_iterations);
}

TEST(CostModel, NoWallTimeWithoutMeasuredFigures) {
  const CostEstimate hip = estimateRunCost(tank(), SceneCounts{400, 300, 100}, 1.0, "HIP", 1);
  EXPECT_FALSE(hip.seconds);
  EXPECT_NE(hip.basis.find("no measured figures"), std::string::npos);
}

// CUDA: the H200 figures; on the study scene's counts with Jacobi the estimate must land within
// a factor 2 of the measured 0.105 s per step (perf/README.md), and SGS must cost more.
TEST(CostModel, CudaFromTheMeasuredFigures) {
  const auto study = [](const std::string& preconditioner) {
    const std::string text = R"(
[simulation]
dim = 3
l0 = 0.0002
dt = 5e-5
end_time = 0.04
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.025, 0.025, 0.007]
)";
    return parseDeck(text, "study.toml", {"pressure.preconditioner=\"" + preconditioner + "\""});
  };
  const SceneCounts c{538652, 134882, 224951}; // the study scene: fluid, wall, dummy
  const CostEstimate cuda = estimateRunCost(study("jacobi"), c, 1.0, "Cuda", 1);
  EXPECT_EQ(cuda.steps, 800);
  ASSERT_TRUE(cuda.seconds);
  const double per_step = *cuda.seconds / cuda.steps;
  EXPECT_GT(per_step, 0.105 / 2);
  EXPECT_LT(per_step, 0.105 * 2);
  EXPECT_NE(cuda.basis.find("H200"), std::string::npos);
  const CostEstimate sgs = estimateRunCost(study("sgs"), c, 1.0, "Cuda", 1);
  EXPECT_GT(*sgs.seconds, *cuda.seconds);
}

// The multigrid on CUDA, fitted to three runs on one H100 (2026-12-24,
// docs/data/crater-settled-h100-2026-12-24/): the study scene's first 40 ms in 41.74 s (800 steps,
// 898,485 particles, 11.7 iterations a step), R/l0 = 8's 23 ms in 140.77 s (736 steps, 3,118,603
// particles, 13.3 iterations) and the hydrostatic 3D tank at l0 = 1.25 mm (4,838,660 particles,
// 42.9 ns per particle-step, 8.1 iterations). The model holds one flat count, 10, for all of them,
// 19 % above the tank's and 25 % below R/l0 = 8's; its cost per iteration, 2.8 ns, is within 7 %
// of each run's (2.60-2.89) and its 24 ns outside the solve within 13 % (21.1-24.3): each run
// within 35 % per step.
TEST(CostModel, CudaMultigridFromTheMeasuredFigures) {
  const auto deck = [](double l0, double dt, double end_time) {
    std::ostringstream t;
    t << "[simulation]\ndim = 3\nl0 = " << l0 << "\ndt = " << dt << "\nend_time = " << end_time
      << "\n[pressure]\npreconditioner = \"amg\"\n[[geometry.fluid]]\nshape = \"box\"\n"
      << "min = [0.0, 0.0, 0.0]\nmax = [0.025, 0.025, 0.007]\n";
    return parseDeck(t.str(), "amg.toml");
  };
  const SceneCounts study{547360, 134882, 216243}, r8{2242103, 341792, 534708},
      tank{4096000, 364832, 377824};
  const CostEstimate e = estimateRunCost(deck(0.0002, 5e-5, 0.04), study, 1.0, "Cuda", 1);
  ASSERT_TRUE(e.seconds);
  EXPECT_EQ(e.steps, 800);
  EXPECT_NEAR(*e.seconds / 41.74, 1.0, 0.35);
  EXPECT_NEAR(e.cg_iterations, 10.0, 1e-9);
  const CostEstimate f = estimateRunCost(deck(0.000125, 3.125e-5, 0.023), r8, 1.0, "Cuda", 1);
  ASSERT_TRUE(f.seconds);
  EXPECT_EQ(f.steps, 736);
  EXPECT_NEAR(*f.seconds / 140.77, 1.0, 0.35);
  const CostEstimate t = estimateRunCost(deck(0.00125, 5e-5, 0.04), tank, 1.0, "Cuda", 1);
  ASSERT_TRUE(t.seconds);
  EXPECT_NEAR(*t.seconds / t.particle_steps / 42.9e-9, 1.0, 0.35);
  EXPECT_EQ(t.basis.find("measured on the other backend"), std::string::npos) << t.basis;
}

// Runs the model was not fitted to: its CUDA figures come from the study scene at R/l0 = 5 on
// one H200 (2026-12-15); the same card ran R/l0 = 6 and 8 with main at babf219 on 2026-12-20
// (docs/data/crater-h200-2026-12-20/: 1,445,895 and 3,118,603 particles, 552 and 736 steps in
// 120 s and 415 s, frames included). The model's accuracy, from the spread of the figures it was
// fitted on: Jacobi iterations 1.8-2.4 N_fluid^(1/3) against its 2.1 (+-15 %) and the time per
// iteration and particle +-15 % over the fitted scenes, so +-30 % per step.
TEST(CostModel, CudaEstimateHoldsOnRunsItWasNotFittedTo) {
  struct Run {
    double l0, dt, end_time, wall;
    long fluid, total; // fluid: the pool's lattice plus the drop's volume 4/3 pi (R/l0)^3
  };
  for (const Run& r : {Run{1.0 / 6000.0, 4.16667e-5, 0.023, 120.0, 150L * 150 * 42 + 905, 1445895},
                       Run{0.000125, 3.125e-5, 0.023, 415.0, 200L * 200 * 56 + 2145, 3118603}}) {
    std::ostringstream t;
    t << "[simulation]\ndim = 3\nl0 = " << r.l0 << "\ndt = " << r.dt
      << "\nend_time = " << r.end_time
      << "\n[[geometry.fluid]]\nshape = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [0.025, 0.025, "
         "0.007]\n";
    const Deck d = parseDeck(t.str(), "study.toml", {"pressure.preconditioner=\"jacobi\""});
    const SceneCounts c{r.fluid, r.total - r.fluid, 0};
    const CostEstimate e = estimateRunCost(d, c, 1.0, "Cuda", 1);
    ASSERT_TRUE(e.seconds);
    std::printf("R/l0 %.0f: estimated %.3g s, measured %.3g s (%ld steps)\n", 0.001 / r.l0,
                *e.seconds, r.wall, e.steps);
    EXPECT_NEAR(*e.seconds / r.wall, 1.0, 0.30) << "l0 " << r.l0;
  }
}

#ifdef MPSK_ENABLE_MPI
// A 3D box of fluid solved by HYPRE's AMG; the tests give the particle counts themselves.
Deck hypreDeck(double l0, double dt, double end_time, double side) {
  std::ostringstream t;
  t << "[simulation]\ndim = 3\nl0 = " << l0 << "\ndt = " << dt << "\nend_time = " << end_time
    << "\n[pressure]\nsolver = \"hypre-amg\"\n[[geometry.fluid]]\nshape = \"box\"\n"
    << "min = [0.0, 0.0, 0.0]\nmax = [" << side << ", " << side << ", " << side << "]\n";
  return parseDeck(t.str(), "amg.toml");
}

// HYPRE's AMG: the same iterations at any size, and the hydrostatic 3D tank at l0 = 2.5 mm
// (704,256 particles, 512,000 fluid) within a factor 2 of its measured 13.8 s per step.
TEST(CostModel, HypreAmgFromTheMeasuredFigures) {
  const Deck d = hypreDeck(0.0025, 1e-3, 0.01, 0.2);
  const SceneCounts big{512000, 96128, 96128}, small{64000, 25728, 25728};
  const CostEstimate e = estimateRunCost(d, big, 1.0, "OpenMP", 2);
  EXPECT_DOUBLE_EQ(e.cg_iterations, estimateRunCost(d, small, 1.0, "OpenMP", 2).cg_iterations);
  ASSERT_TRUE(e.seconds);
  const double per_step = *e.seconds / e.steps;
  EXPECT_GT(per_step, 13.8 / 2);
  EXPECT_LT(per_step, 13.8 * 2);
  EXPECT_NE(e.basis.find("BoomerAMG"), std::string::npos);
  // On two ranks (one thread each) HYPRE's share runs 1.48x faster, as measured.
  const CostEstimate two = estimateRunCost(d, big, 1.0, "OpenMP", 1, 2);
  EXPECT_LT(*two.seconds, *e.seconds);
  EXPECT_GT(*two.seconds, *e.seconds / 1.48 - 1e-9);
}

// AMG works on the fluid rows: the drop-impact scenes (36 % and 61 % fluid) within 1.3x of the
// seconds per step measured on one rank of one thread (docs/decomposition.md: coarse 0.955 s,
// full 13.3 s; priced per particle of any type, the coarse one came out 1.9x high).
TEST(CostModel, HypreAmgPricesTheFluidRowsOfTheDropScenes) {
  const Deck d = hypreDeck(0.0005, 5e-5, 0.0005, 0.01); // the counts below stand for the scene
  const SceneCounts coarse{35027, 22472, 39528}, full{547360, 134882, 216243};
  for (const auto& [counts, measured] : {std::pair{coarse, 0.955}, std::pair{full, 13.3}}) {
    const CostEstimate e = estimateRunCost(d, counts, 1.0, "OpenMP", 1);
    ASSERT_TRUE(e.seconds);
    const double per_step = *e.seconds / e.steps;
    EXPECT_GT(per_step, measured / 1.3) << counts.total();
    EXPECT_LT(per_step, measured * 1.3) << counts.total();
  }
}
#endif

} // namespace
