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
  ASSERT_EQ(crater.columns, (std::vector<std::string>{
                                "time", "step", "crater_depth", "crater_floor_z",
                                "kinetic_energy_below_surface", "kinetic_energy_above_surface"}));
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

  // The pool waits at rest for the drop: issue 25's target, its kinetic energy before contact
  // below 1 % of the drop's (the probe's largest ratio over the steps before contact).
  // Contact is the first step with falling fluid within 1.5 l0 of the top layer's centres,
  // 7 mm - l0/2 + 1.5 l0 = 7.5 mm. The drop's lowest particle starts in (16, 16.5] mm (lattice
  // points inside the sphere, l0 = 0.5 mm), so it falls 8.5-9 mm from 1.93 m/s: 4.35-4.55 ms.
  // Air drag (about 1.2 m/s^2 on this drop) delays it by under 0.01 ms, and detection comes
  // within one step (0.05 ms); a bound of 4.3-4.7 ms leaves 0.05-0.1 ms for the drop's own
  // relaxation. Earlier means pool fluid taken for the drop, later a drop slowed by the air.
  const auto pool = log.find("crater: pool kinetic energy before contact at most ");
  ASSERT_NE(pool, std::string::npos) << log;
  double pool_percent = 0.0, pool_at = 0.0, contact_at = 0.0;
  ASSERT_EQ(std::sscanf(log.c_str() + pool,
                        "crater: pool kinetic energy before contact at most %lf %% of the falling "
                        "fluid's (at t = %lf s; contact, falling fluid within 1.5 l0 of the top "
                        "layer, at t = %lf s)",
                        &pool_percent, &pool_at, &contact_at),
            3)
      << log.substr(pool, 200);
  std::printf("pool before contact: kinetic energy at most %.3f %% of the drop's (%.2f ms), "
              "contact at %.2f ms\n",
              pool_percent, 1e3 * pool_at, 1e3 * contact_at);
  EXPECT_LT(pool_percent, 1.0);
  EXPECT_GT(contact_at, 4.3e-3);
  EXPECT_LT(contact_at, 4.7e-3);
  EXPECT_LT(pool_at, contact_at);
}

} // namespace
