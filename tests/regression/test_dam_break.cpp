// Dam break 2D through the binary: surge front x/a against t sqrt(2g/a), Martin & Moyce (1952),
// Phil. Trans. R. Soc. A 244, Fig. 3, n^2 = 2, a = 2.25 in (as digitized in PySPH's
// examples/db_exp_data.py), and the residual column's height against t sqrt(g/a), the same
// paper's tables (docs/data/martin_moyce1952_column_height.csv).
#include "regression/run_mpsk.hpp"

#include <cmath>

namespace {

using namespace mpsk;

struct Point {
  double T, Z;
};
const Point martin_moyce[] = {
    {0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}};

TEST(DamBreak, SurgeFrontAndColumnHeightFollowMartinMoyce) {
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

  // The residual column: the deck's gauge 2.5 l0 from the left wall, H = depth / (n^2 a) against
  // tau = t sqrt(g/a) (n^2 = 2), every point of Martin & Moyce's table the run reaches.
  const test::Csv gauge = test::readCsv(run.directory / "column_height.csv");
  const auto t = gauge.column("time"), depth = gauge.column("depth");
  ASSERT_GT(t.size(), 100u);
  ASSERT_NEAR(depth.front(), 2.0 * a, 1e-9); // a still column reads its height
  auto heightAt = [&](double tau) {
    const double time = tau / std::sqrt(g / a);
    for (std::size_t k = 1; k < t.size(); ++k)
      if (t[k] >= time)
        return (depth[k - 1] + (time - t[k - 1]) / (t[k] - t[k - 1]) * (depth[k] - depth[k - 1])) /
               (2.0 * a);
    return depth.back() / (2.0 * a);
  };
  // The bound: the table's own precision (heights to 0.005, times to 0.005 at slopes up to
  // 0.4: 0.007 in all) plus the discretisation error at l0 = a/20, estimated as first order from
  // the runs at a/20 and a/40 (2026-12-22, docs/data/dam_break_column_height_openmp.csv): their
  // difference is at most 0.029 over the table's points to tau = 2.7, so the error at a/20 is
  // about twice that, 0.058. The a/40 run itself lies within 0.032 of the table.
  const double bound = 0.007 + 0.058;
  const Point column[] = {{0.56, 0.94}, {0.77, 0.89}, {0.93, 0.83}, {1.08, 0.78},
                          {1.28, 0.72}, {1.46, 0.67}, {1.66, 0.61}, {1.84, 0.56},
                          {2.00, 0.50}, {2.21, 0.44}, {2.45, 0.39}, {2.70, 0.33}};
  double worst_h = 0.0;
  for (const Point& p : column) { // (tau, H)
    ASSERT_LE(p.T / std::sqrt(g / a), t.back());
    const double h = heightAt(p.T);
    std::printf("dam break: tau = %.2f  column height %.3f  measured %.2f  difference %+.3f\n", p.T,
                h, p.Z, h - p.Z);
    worst_h = std::max(worst_h, std::abs(h - p.Z));
    EXPECT_LT(std::abs(h - p.Z), bound) << "tau = " << p.T;
  }
  std::printf("dam break: worst column height difference %.3f of n^2 a (bound %.3f)\n", worst_h,
              bound);
}

} // namespace
