// The coarse drop-impact deck (l0 = 0.5 mm, R/l0 = 2) through the binary, to just past the
// crater's maximum: no NaN, no solver failure, no particle lost (exit code 0), and a maximum crater
// depth within the band this resolution gives (measured 3.58 mm at 15.8 ms with the open-to-air
// probe; 6.0 mm before it, the bottom of the drop's 2 l0-wide wake; the experiment's 4.115 mm,
// docs/validation.md).
#include "regression/run_mpsk.hpp"

#include <cstdio>
#include <limits>

namespace {

using namespace mpsk;

TEST(DropletImpact, CoarseDeckDigsACraterWithinBand) {
  const auto run = test::runDeck("inputs/droplet_impact_coarse.toml", "droplet_impact_coarse",
                                 "--set simulation.end_time=0.02 --set output.interval=0.002");
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  const test::Csv crater = test::readCsv(run.directory / "crater.csv");
  ASSERT_EQ(crater.columns,
            (std::vector<std::string>{"time", "step", "crater_depth", "crater_floor_z"}));
  double max_depth = -std::numeric_limits<double>::infinity(), at = 0.0;
  const auto t = crater.column("time"), depth = crater.column("crater_depth");
  for (std::size_t k = 0; k < t.size(); ++k)
    if (depth[k] > max_depth) {
      max_depth = depth[k];
      at = t[k];
    }
  // The run's summary holds the per-step maximum; frames (every 2 ms) may fall either side of it.
  const std::string log = test::logOf(run);
  const auto pos = log.find("crater: maximum depth ");
  ASSERT_NE(pos, std::string::npos) << log;
  double step_max_mm = 0.0, step_at = 0.0;
  ASSERT_EQ(std::sscanf(log.c_str() + pos, "crater: maximum depth %lf mm at t = %lf s",
                        &step_max_mm, &step_at),
            2);
  std::printf("coarse drop impact: maximum crater depth %.3f mm at %.1f ms (per step), %.3f mm at "
              "%.1f ms (frames)\n",
              step_max_mm, 1e3 * step_at, 1e3 * max_depth, 1e3 * at);
  EXPECT_GE(step_max_mm, 1e3 * max_depth - 1e-3); // printed to 4 digits
  EXPECT_GT(step_max_mm, 3.0);
  EXPECT_LT(step_max_mm, 4.2);
  EXPECT_GT(step_at, 0.008); // after contact at ~5 ms
}

} // namespace
