// The coarse drop-impact deck (l0 = 0.5 mm, R/l0 = 2) through the binary, to just past the
// crater's maximum: no NaN, no solver failure, no particle lost (exit code 0), and a maximum crater
// depth within the measurement's band at this resolution: 4.115 mm +- 24 % at R/l0 = 2, from the
// convergence study's first-order envelope (tests/regression/crater_band.hpp).
#include "regression/crater_band.hpp"
#include "regression/run_mpsk.hpp"

#include <cmath>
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
  // R/l0 = 2: the drop's 1 mm radius over the deck's l0 = 0.5 mm.
  const test::CraterBand band = test::craterBand(2.0);
  std::printf("band at R/l0 = 2: %.3f-%.3f mm (4.115 mm +- %.1f %%)\n", band.lower_mm,
              band.upper_mm, 100.0 * band.relative);
  EXPECT_GT(step_max_mm, band.lower_mm);
  EXPECT_LT(step_max_mm, band.upper_mm);
  // The deepest point comes after contact: the drop's lowest point falls 9 mm from 1.93 m/s.
  const double g = 9.81, u0 = 1.93, gap = 0.009;
  EXPECT_GT(step_at, (std::sqrt(u0 * u0 + 2.0 * g * gap) - u0) / g); // 4.55 ms
}

} // namespace
