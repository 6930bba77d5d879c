// Dam break 2D through the binary: surge front x/a against t sqrt(2g/a), Martin & Moyce (1952),
// Phil. Trans. R. Soc. A 244, Fig. 3, n^2 = 2, a = 2.25 in (as digitized in PySPH's
// examples/db_exp_data.py).
#include "regression/run_mpsk.hpp"

#include <cmath>

namespace {

using namespace mpsk;

struct Point {
  double T, Z;
};
const Point martin_moyce[] = {
    {0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}};

TEST(DamBreak, SurgeFrontFollowsMartinMoyce) {
  const auto run = test::runDeck("inputs/dam_break_2d.toml", "dam_break_2d");
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  const double a = 0.1, g = 9.81, width = 0.4;
  std::vector<Point> front;
  for (const auto& path : run.frames) {
    const FrameData f = readFrameHdf5(path.string());
    double x_front = 0.0;
    for (std::size_t i = 0; i < f.count(); ++i)
      if (f.type[i] == 0 && f.position[2 * i + 1] < 2.0 * f.l0)
        x_front = std::max(x_front, f.position[2 * i] + 0.5 * f.l0);
    front.push_back({f.time * std::sqrt(2.0 * g / a), x_front / a});
  }
  ASSERT_GE(front.back().T, 3.0); // stable to t sqrt(2g/a) >= 3
  auto zAt = [&](double T) {
    for (std::size_t k = 1; k < front.size(); ++k)
      if (front[k].T >= T) {
        const double s = (T - front[k - 1].T) / (front[k].T - front[k - 1].T);
        return front[k - 1].Z + s * (front[k].Z - front[k - 1].Z);
      }
    return front.back().Z;
  };
  double worst = 0.0;
  for (const Point& p : martin_moyce) {
    if (p.Z > width / a - 0.2)
      continue; // the front has reached the far wall
    const double err = zAt(p.T) / p.Z - 1.0;
    std::printf("dam break: T = %.3f  Z = %.3f  measured %.3f  error %+.1f %%\n", p.T, zAt(p.T),
                p.Z, 100.0 * err);
    worst = std::max(worst, std::abs(err));
    // The simulated front leads the measurement by 12-19 % at l0 = a/10, a/20 and a/40 alike
    // (docs/validation-core.md): a model-experiment gap (gate lift, floor friction), not a
    // discretisation error, so the bound is 25 %.
    EXPECT_LT(std::abs(err), 0.25) << "T = " << p.T;
  }
  std::printf("dam break: worst front error %.1f %%\n", 100.0 * worst);
  EXPECT_NEAR(front.back().Z, width / a, 0.1); // the surge reaches the far wall
}

} // namespace
