// `mpsk check`'s cost estimate: step counts for fixed and adaptive time steps, particle-steps,
// CG iterations growing as N_fluid^(1/d) and falling with a stronger preconditioner, wall time
// only where measured figures exist (no timing is asserted).
#include "mpsk/cost_model.hpp"
#include "mpsk/deck_parser.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  const CostEstimate fixed = estimateRunCost(tank(), c, 1.0, "OpenMP", 2);
  EXPECT_EQ(fixed.steps, 1000);
  EXPECT_DOUBLE_EQ(fixed.particle_steps, 800.0 * 1000);
  // Courant 0.2 at 4 m/s: dt = 0.2 * 0.01 / 4 = 5e-4 s, 2000 steps.
  const CostEstimate adaptive =
      estimateRunCost(tank({"simulation.courant=0.2"}), c, 4.0, "OpenMP", 2);
  EXPECT_EQ(adaptive.steps, 2000);
  // Four times the fluid in 2D: twice the iterations; polynomial needs fewer than Jacobi.
  const SceneCounts fine{1600, 600, 200};
  const CostEstimate more = estimateRunCost(tank(), fine, 1.0, "OpenMP", 2);
  EXPECT_NEAR(more.cg_iterations / fixed.cg_iterations, 2.0, 1e-12);
  const CostEstimate jacobi =
      estimateRunCost(tank({"pressure.preconditioner=\"jacobi\""}), c, 1.0, "OpenMP", 2);
  EXPECT_LT(fixed.cg_iterations, jacobi.cg_iterations);
  ASSERT_TRUE(fixed.seconds);
  EXPECT_GT(*fixed.seconds, 0.0);
  // One thread is slower than two, by the measured speed-up.
  const CostEstimate one = estimateRunCost(tank(), c, 1.0, "OpenMP", 1);
  EXPECT_NEAR(*one.seconds / *fixed.seconds, 1.48, 1e-9);
}

TEST(CostModel, NoWallTimeWithoutMeasuredFigures) {
  const CostEstimate hip = estimateRunCost(tank(), SceneCounts{400, 300, 100}, 1.0, "HIP", 1);
  EXPECT_FALSE(hip.seconds);
  EXPECT_NE(hip.basis.find("no measured figures"), std::string::npos);
}

// CUDA: the one measured H100 run, the study scene at 5.8 steps per second.
TEST(CostModel, CudaFromTheMeasuredStudyRun) {
  const SceneCounts c{547360, 134882, 216243};
  const CostEstimate cuda = estimateRunCost(tank(), c, 1.0, "Cuda", 1);
  ASSERT_TRUE(cuda.seconds);
  EXPECT_NEAR(*cuda.seconds / cuda.steps, 1.0 / 5.8, 1e-9);
  EXPECT_NE(cuda.basis.find("H100"), std::string::npos);
}

} // namespace
